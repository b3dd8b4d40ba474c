"""The captions of `snakemake --report`: every figure, table and sweep renders (jinja2 as Snakemake
sets it up, then docutils) without a reStructuredText warning, and shows the paper's caption."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import jinja2
import pytest
import yaml
from docutils.core import publish_parts
from docutils.utils import SystemMessage
from docutils.writers.html4css1 import Writer

from subdiv.repro.artifacts import REGISTRY

ROOT = Path(__file__).resolve().parents[1]
REPORT = ROOT / "workflow" / "report"
CAPTIONS = yaml.safe_load((ROOT / "config" / "captions.yaml").read_text())
SWEEPS = yaml.safe_load((ROOT / "config" / "sweeps.yaml").read_text())["sweeps"]
CONFIG = {"_captions": CAPTIONS, "_sweeps": SWEEPS}


def render(rst: str, params=None, wildcards=None) -> str:
    env = jinja2.Environment(trim_blocks=True, lstrip_blocks=True)  # as snakemake.report does
    snakemake = SimpleNamespace(
        params=SimpleNamespace(**(params or {})),
        wildcards=SimpleNamespace(**(wildcards or {})),
        config=CONFIG,
    )
    text = env.from_string((REPORT / rst).read_text()).render(snakemake=snakemake)
    # halt on any warning: a caption that breaks reStructuredText fails here
    return publish_parts(text, writer=Writer(), settings_overrides={"report_level": 5, "halt_level": 2})[
        "body"
    ]


ARTIFACTS = [
    ("figure.rst" if a.kind == "figure" else "table.rst", p, {"paper": p, "name": n})
    for (p, n), a in REGISTRY.items()
    if a.kind != "table2"
]


@pytest.mark.parametrize(
    "rst, paper, wildcards", ARTIFACTS, ids=[f"{p}-{w['name']}" for _, p, w in ARTIFACTS]
)
def test_artifact_caption_renders(rst, paper, wildcards):
    """The paper's caption is shown, its ``$...$`` formulas typeset by docutils' math role (no raw TeX)."""
    html = render(rst, {}, wildcards)
    name = wildcards["name"]
    caption = CAPTIONS[paper][name]["caption"]
    assert f"{paper} {name}" in html and "Paper's caption" in html
    plain = caption.split("$")[0][:12]
    assert plain.replace("_", "").replace("*", "") in html.replace("_", "").replace("*", "")
    assert "$" not in html
    if "$" in caption:
        assert 'class="formula"' in html


def test_table2_caption_without_wildcards():
    html = render(
        "table.rst", {"artifact": "alshammari2025/table2"}
    )  # rule alshammari_table2 has no wildcards
    assert "alshammari2025 table2" in html and "Table 2." in html


@pytest.mark.parametrize("sweep", sorted(SWEEPS))
def test_sweep_caption_renders(sweep):
    html = render("sweep.rst", wildcards={"sweep": sweep})
    assert "<li>" in html and SWEEPS[sweep]["family"] in html


@pytest.mark.parametrize("rst", ["workflow.rst", "ledger.rst", "errata.rst", "report.rst"])
def test_static_captions_render(rst):
    assert render(rst)


def test_unescaped_markup_would_be_caught():
    with pytest.raises(SystemMessage):
        publish_parts(
            "curves of S_{a_{gamma,2}} and `x",
            writer=Writer(),
            settings_overrides={"report_level": 5, "halt_level": 2},
        )
