"""Project basics: environment.yml and pyproject.toml list the same dependencies; README commands."""

import re
import tomllib
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def _name(req: str) -> str:
    return re.split(r"[<>=!~ ;\[]", req.strip(), maxsplit=1)[0].lower()


def test_environment_yml_matches_pyproject():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = project["optional-dependencies"]
    pip_deps = {
        _name(r): r.replace(" ", "") for r in project["dependencies"] + extras["test"] + extras["bench"]
    }
    env = yaml.safe_load((ROOT / "environment.yml").read_text())
    conda = {
        _name(d): d.replace(" ", "")
        for d in env["dependencies"]
        if isinstance(d, str) and _name(d) not in ("python", "pip")
    }
    assert conda == pip_deps


def test_readme_test_command_is_what_ci_runs():
    readme = (ROOT / "README.md").read_text()
    ci = (ROOT / ".ci" / "run").read_text()
    match = re.search(r"<!-- test-command -->\s*```\w*\n(.+?)\n```", readme, re.S)
    assert match, "README must mark its test command"
    assert match.group(1).strip() in ci


def _lock_pins() -> dict:
    pins = {}
    for line in (ROOT / "requirements.lock").read_text().splitlines():
        m = re.match(r"^([A-Za-z0-9_.\-]+)==([^ \\;]+)", line)
        if m:
            pins[re.sub(r"[-_.]+", "-", m.group(1)).lower()] = m.group(2)
    return pins


def test_lock_file_pins_every_direct_dependency_with_hashes():
    """requirements.lock (pip-compile --generate-hashes, see README) agrees with pyproject.toml."""
    from packaging.requirements import Requirement

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    pins = _lock_pins()
    direct = [Requirement(r) for r in project["dependencies"] + project["optional-dependencies"]["test"]]
    for req in direct:
        name = re.sub(r"[-_.]+", "-", req.name).lower()
        assert name in pins, f"{req.name} is in pyproject.toml but not in requirements.lock"
        assert req.specifier.contains(pins[name], prereleases=True), (
            f"{req.name}=={pins[name]} violates {req.specifier}"
        )
    text = (ROOT / "requirements.lock").read_text()
    blocks = re.split(r"\n(?=[A-Za-z0-9_.\-]+==)", text.split("\n\n", 1)[-1])
    assert all("--hash=sha256:" in b for b in blocks if re.match(r"[A-Za-z0-9_.\-]+==", b))
    assert "--find-links" not in text and "--index-url" not in text  # machine-independent
    assert "--require-hashes -r requirements.lock" in (ROOT / ".ci" / "run").read_text()


# the library's own dependencies; everything the workflow needs is the 'workflow' extra
CORE_DEPENDENCIES = {"numpy", "mpmath", "python-flint", "scipy", "matplotlib", "numba"}
WORKFLOW_STACK = ("snakemake", "jinja2", "yaml", "jsonschema", "pandas", "latex2mathml")


def test_library_dependencies_are_numerics_only_and_test_includes_workflow():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = project["optional-dependencies"]
    assert {_name(r) for r in project["dependencies"]} == CORE_DEPENDENCIES
    assert {"snakemake", "jinja2", "pyyaml", "jsonschema", "latex2mathml"} <= {
        _name(r) for r in extras["workflow"]
    }
    test = {r.replace(" ", "") for r in extras["test"]}
    assert {r.replace(" ", "") for r in extras["workflow"]} <= test, (
        "the 'test' extra must include 'workflow'"
    )
    assert {"ruff", "snakefmt"} <= {_name(r) for r in extras["test"]}


_WITHOUT_WORKFLOW = """
import importlib.abc, sys
BLOCKED = {blocked!r}
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ImportError(f"{{name}} is not installed (blocked by the test)")
        return None
sys.meta_path.insert(0, Block())
import subdiv
from subdiv.cli import main
mask = subdiv.parse_mask("1/27 4/27 10/27 16/27 19/27 16/27 10/27 4/27 1/27")
assert subdiv.certify_smoothness(mask).certified_k == 2
assert subdiv.reproduction_degree(mask) == 1 and subdiv.mask_properties(mask).factor_power == 4
subdiv.plot_basic_limit_function(mask, sys.argv[1], level=3)
assert main(["analyse", "--mask", "1/27 4/27 10/27 16/27 19/27 16/27 10/27 4/27 1/27"]) == 0
loaded = sorted(m for m in sys.modules if m.split(".")[0] in BLOCKED or m.startswith("subdiv.repro"))
assert not loaded, loaded
for name in BLOCKED:  # the hook really blocks: a library that imported one would have failed above
    try:
        __import__(name)
    except ImportError:
        continue
    raise SystemExit(f"{{name}} was importable: the hook does not block it")
print("ok")
"""


def test_library_works_without_the_workflow_extra(tmp_path):
    """``import subdiv``, a certificate, a plot and the CLI with snakemake, jinja2, yaml,
    jsonschema, pandas and latex2mathml made unimportable (an import hook, in a subprocess)."""
    import subprocess
    import sys

    code = _WITHOUT_WORKFLOW.format(blocked=WORKFLOW_STACK)
    res = subprocess.run(
        [sys.executable, "-c", code, str(tmp_path / "phi.png")],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=300,
    )
    assert res.returncode == 0 and res.stdout.strip().endswith("ok"), res.stdout[-2000:] + res.stderr[-2000:]
    assert (tmp_path / "phi.png").stat().st_size > 0
