"""The artifact registry: one record per figure/table, generic rules, one signature."""

from __future__ import annotations

import inspect
import re
from pathlib import Path

import pytest

from subdiv.repro import artifacts
from subdiv.repro.artifacts import REGISTRY, Artifact, artifacts_of, masks_used, names_of_kind, run_artifact

ROOT = Path(__file__).resolve().parents[1]


def test_every_build_function_takes_one_job():
    for artifact in REGISTRY.values():
        params = list(inspect.signature(artifact.function()).parameters)
        assert params == ["job"], f"{artifact.key}: {artifact.build}{params}"


def test_outputs_follow_the_kind():
    assert REGISTRY["pitolli2014", "fig1"].outputs(["png"]) == [
        "results/pitolli2014/fig1.png",
        "results/pitolli2014/fig1.json",
    ]
    assert REGISTRY["pitolli2014", "table1"].outputs() == [
        f"results/pitolli2014/table1.{e}" for e in ("csv", "md", "tex")
    ]
    assert (
        "results/alshammari2025/table_theorem4.json" in REGISTRY["alshammari2025", "table_theorem4"].outputs()
    )
    assert "results/alshammari2025/table2_fit.json" in REGISTRY["alshammari2025", "table2"].outputs()


def test_generic_rules_can_tell_the_kinds_apart():
    figures, tables = (
        set(names_of_kind("figure")),
        set(names_of_kind("table", "table_with_summary", "table2")),
    )
    assert figures and tables and not figures & tables
    assert {a.name for a in artifacts_of("pitolli2014", "figure")} == {f"fig{i}" for i in range(1, 7)}


def test_a_name_with_two_kinds_is_refused(monkeypatch):
    clash = dict(REGISTRY)
    clash["alshammari2025", "fig1"] = Artifact(
        "alshammari2025", "fig1", "table", "subdiv.repro.alshammari:table1"
    )
    monkeypatch.setattr(artifacts, "REGISTRY", clash)
    with pytest.raises(artifacts.ConfigError, match="'fig1' is a figure in one paper and a table in another"):
        names_of_kind("figure")


def test_unknown_kind_and_artifact_are_refused():
    with pytest.raises(ValueError, match="kind 'movie'"):
        Artifact("pitolli2014", "fig9", "movie", "x:y")
    with pytest.raises(KeyError, match="unknown artifact pitolli2014/fig99"):
        run_artifact("pitolli2014", "fig99", {}, [], {})


def test_section_defaults_to_the_name():
    assert REGISTRY["pitolli2014", "fig2"].section == "fig2"
    assert REGISTRY["pitolli2014", "table_fig1_signs"].section == "fig1"
    assert REGISTRY["pitolli2014", "table1"].spec({"pitolli2014": {"table1": {"x": 1}}}) == {}


def test_masks_used_reads_nested_specs_and_published_tables():
    spec = {"panels": [{"curves": [{"mask": "b3"}]}], "title": "b2 is only text here"}
    assert masks_used(spec, {"b2", "b3", "a"}, {"rows": [{"mask": "a"}]}) == ["a", "b3"]


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda reg: reg.__setitem__(
                ("pitolli2014", "fig2"),
                Artifact("pitolli2014", "fig2", "figure", "subdiv.repro.pitolli:fig_gama"),
            ),
            "subdiv.repro.pitolli defines no function 'fig_gama'",
        ),
        (
            lambda reg: reg.__setitem__(
                ("pitolli2014", "fig2"), Artifact("pitolli2014", "fig2", "figure", "subdiv.repro.nosuch:fig2")
            ),
            "no such module",
        ),
        (
            lambda reg: reg.__setitem__(
                ("pitolli2014", "fig9"),
                Artifact("pitolli2014", "fig9", "figure", "subdiv.repro.pitolli:fig5"),
            ),
            "config/config.yaml: pitolli2014.fig9: missing: the artifact pitolli2014/fig9 reads this section",
        ),
        (
            lambda reg: reg.__setitem__(
                ("pitolli2014", "table1"),
                Artifact(
                    "pitolli2014",
                    "table1",
                    "table",
                    "subdiv.repro.pitolli:table1",
                    section=None,
                    published="pitolli2014_tabel1",
                ),
            ),
            "published 'pitolli2014_tabel1': no such table in config/claims.yaml: tables; did you mean",
        ),
        (
            lambda reg: reg.__setitem__(
                ("alshammari2025", "table_properties"),
                Artifact(
                    "alshammari2025",
                    "table_properties",
                    "table_with_summary",
                    "subdiv.repro.common:table_properties",
                ),
            ),
            "'table_properties' is a table in one paper and a table_with_summary in another",
        ),
    ],
)
def test_registry_mistakes_are_one_line_errors_at_parse_time(monkeypatch, edit, message):
    """A newcomer's slip in the registry is refused when the workflow is parsed (not when a job runs)."""
    from subdiv.repro.config import ConfigError
    from subdiv.repro.validate import load_workflow_config

    load_workflow_config(ROOT)  # the registry as committed passes
    registry = dict(REGISTRY)
    edit(registry)
    monkeypatch.setattr(artifacts, "REGISTRY", registry)
    with pytest.raises(ConfigError, match=re.escape(message)):
        load_workflow_config(ROOT)
