"""The ``subdiv`` command line: JSON report keys, exit codes, one-line errors."""

import json
import subprocess
import sys

import pytest

from subdiv.cli import main
from subdiv.families import FAMILIES

from .test_families import FAMILY_SAMPLES

B3 = "1/27 4/27 10/27 16/27 19/27 16/27 10/27 4/27 1/27"
REQUIRED_KEYS = {
    "arity",
    "offset",
    "mask",
    "residue_sums",
    "satisfies_sum_rules",
    "symmetric",
    "positive",
    "bell_shaped",
    "interpolatory",
    "factor_power",
    "divided_difference_masks",
    "smoothness",
    "polynomial_generation_degree",
    "polynomial_reproduction_degree",
    "shape_preservation_order",
    "basic_limit_function_at_integers",
}


def run_cli(capsys, *args):
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_analyse_json_b3(capsys):
    code, out, _ = run_cli(capsys, "analyse", "--arity", "3", "--mask", B3, "--json")
    report = json.loads(out)
    assert code == 0 and REQUIRED_KEYS <= set(report)
    assert report["residue_sums"] == ["1", "1", "1"] and report["factor_power"] == 4
    assert report["smoothness"] == {"certified_k": 2, "L": 1, "norm": "1/3"}
    assert report["divided_difference_masks"][0]["coefficients"] == [
        "1/9",
        "1/3",
        "2/3",
        "7/9",
        "2/3",
        "1/3",
        "1/9",
    ]
    assert report["basic_limit_function_at_integers"] == {"x": [1, 2, 3], "values": ["1/6", "2/3", "1/6"]}


def test_analyse_every_named_family(capsys):
    for name, fam in FAMILIES.items():
        args = ["analyse", "--family", name, "--json", "--max-L", "3"]
        for p in fam.params:
            args += ["--param", f"{p}={FAMILY_SAMPLES[p]}"]
        code, out, err = run_cli(capsys, *args)
        report = json.loads(out)
        assert REQUIRED_KEYS <= set(report), name
        assert code == (0 if report["satisfies_sum_rules"] else 2), name


def test_sum_rule_violation_reports_and_exits_2(capsys):
    code, out, err = run_cli(capsys, "analyse", "--mask", "1 2 3", "--json")
    assert code == 2 and json.loads(out)["satisfies_sum_rules"] is False
    assert err.count("\n") == 1 and "cannot converge" in err


@pytest.mark.parametrize("bad", ["1/0 1", "abc", "nan", "inf", "", "1,,x"])
def test_bad_mask_text_is_one_line_exit_2(capsys, bad):
    code, out, err = run_cli(capsys, "analyse", "--mask", bad)
    assert code == 2 and out == "" and err.startswith("subdiv: error:") and err.count("\n") == 1


def test_plot_writes_png(tmp_path, capsys):
    target = tmp_path / "phi.png"
    code, _, _ = run_cli(
        capsys, "plot", "--family", "alshammari", "--param", "psi0=3/7", "-o", str(target), "--level", "3"
    )
    assert code == 0 and target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plot_is_deterministic(tmp_path, capsys):
    paths = [tmp_path / "a.pdf", tmp_path / "b.pdf"]
    for p in paths:
        run_cli(capsys, "plot", "--mask", B3, "-o", str(p), "--level", "3")
    assert paths[0].read_bytes() == paths[1].read_bytes()


def test_console_script_runs_as_module():
    res = subprocess.run(
        [sys.executable, "-m", "subdiv.cli", "analyse", "--mask", "1 1 1"],  # b_0
        capture_output=True,
        text=True,
        check=False,
    )
    assert res.returncode == 0 and "factor power" in res.stdout


def test_bad_rules_name_the_option_or_file_they_came_from(tmp_path, capsys, monkeypatch):
    """A rule error names where the rules were given (``--rules`` or the ``--rules-file`` path), the rule and its text."""
    monkeypatch.chdir(tmp_path)  # a short path: long ones are shortened in messages
    path = "rules.txt"
    (tmp_path / path).write_text("g_{3n} = g_n; g_{3n+1} = x g_n; g_{3n+2} = g_n\n", encoding="utf-8")
    code, out, err = run_cli(capsys, "analyse", "--rules-file", path)
    assert code == 2 and out == "" and err.count("\n") == 1
    assert (
        err.startswith(f"subdiv: error: --rules-file '{path}': rule 2 'g_{{3n+1}} = x g_n': ")
        and "x=VALUE" in err
    )
    code, out, err = run_cli(capsys, "analyse", "--rules", "g_{3n} = g_n")
    assert (
        code == 2
        and out == ""
        and err
        == ("subdiv: error: --rules: no rule for g_{3n+1}, g_{3n+2} (need one rule per residue r = 0..2)\n")
    )
