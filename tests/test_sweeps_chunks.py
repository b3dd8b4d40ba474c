"""Sweep chunks address the unfiltered grid by index; the aggregate equals the one-piece sweep; the
chunk plan: one chunk per sweep and curve at the default scale, the configured chunks at ``large``."""

import csv
import io
import itertools
from pathlib import Path

import pytest

from subdiv.errors import SubdivError
from subdiv.repro.sweeps import Grid, aggregate, chunk_plan, grid_size, n_chunks, run_chunk, sweep_points

ROOT = Path(__file__).resolve().parents[1]

SPEC = {
    "family": "pitolli_abc",
    "fixed": {"zeta": "1/8"},
    "grid": {
        "gamma": {"from": "1/64", "to": "7/64", "step": "1/32"},
        "eta": {"from": "9/64", "to": "31/64", "step": "1/16"},
    },
    "region": "bell_shaped",
    "compute": [
        "sum_rules",
        "bell_shaped",
        "factor_power",
        "smoothness",
        "shape_order",
        {"keeps": ["convex"]},
    ],
    "max_L": 2,
}
TEST_DATA = {"convex": {"order": 2, "steps": 2, "values": [9, 4, 1, 0, 1, 4, 9]}}


def test_index_to_point_is_the_cartesian_product_order():
    grid = Grid("t", SPEC, 2)
    combos = list(
        itertools.product(
            *[list(a) if isinstance(a, list) else [a[i] for i in range(len(a))] for a in grid.axes]
        )
    )
    assert grid.size == len(combos) == grid_size("t", SPEC, 2)
    for i, combo in enumerate(combos):
        assert grid.params(i) == {"zeta": "1/8", "gamma": combo[0], "eta": combo[1]}


def test_chunk_count_ignores_the_region_filter():
    size = grid_size("t", SPEC)
    assert n_chunks(size, 3) == -(-size // 3)
    assert len(sweep_points("t", SPEC)) < size  # the filter drops points, the chunk count does not


@pytest.mark.parametrize("chunk_size", [1, 4, 100])
def test_chunks_aggregate_to_the_same_table_for_any_chunk_size(chunk_size):
    size = grid_size("t", SPEC)
    texts = [run_chunk("t", SPEC, c, chunk_size, 1, TEST_DATA) for c in range(n_chunks(size, chunk_size))]
    table = aggregate(texts[::-1])  # order of the inputs does not matter
    rows = list(csv.DictReader(io.StringIO(table)))
    points = sweep_points("t", SPEC)
    assert [r["point"] for r in rows] == [str(p["id"]) for p in points]
    assert [(r["gamma"], r["eta"]) for r in rows] == [
        (str(p["params"]["gamma"]), str(p["params"]["eta"])) for p in points
    ]
    assert all(r["bell_shaped"] == "true" for r in rows)
    assert table == aggregate([run_chunk("t", SPEC, 0, size, 1, TEST_DATA)])  # the one-piece sweep


def test_sweep_rows_are_the_masks_properties_and_the_region_keeps_exactly_the_bell_shaped_points():
    """Independently of the sweep code: every point of the unfiltered grid built with the family,
    kept iff its mask is bell-shaped, its factor power and sum rules as the mask computes them."""
    from subdiv.families import FAMILIES

    size = grid_size("t", SPEC)
    rows = {
        (r["gamma"], r["eta"]): r
        for r in csv.DictReader(io.StringIO(aggregate([run_chunk("t", SPEC, 0, size, 1, TEST_DATA)])))
    }
    grid = Grid("t", SPEC)
    assert grid.size == size
    kept = 0
    for i in range(size):
        params = grid.params(i)
        mask = FAMILIES[SPEC["family"]](**params)
        row = rows.get((str(params["gamma"]), str(params["eta"])))
        assert (row is not None) == mask.is_bell_shaped(), params
        if row is not None:
            kept += 1
            assert row["factor_power"] == str(mask.factor_power())
            assert row["sum_rules"] == str(mask.satisfies_sum_rules()).lower()
    assert 0 < kept == len(rows) < size


def test_chunk_past_the_grid_and_empty_region_are_errors():
    with pytest.raises(SubdivError, match="chunk 99 is empty"):
        run_chunk("t", SPEC, 99, 4, 1, TEST_DATA)
    header_only = run_chunk("t", {**SPEC, "fixed": {"zeta": "9/10"}}, 0, 100, 1, TEST_DATA)
    assert header_only.count("\n") == 1
    with pytest.raises(SubdivError, match="no point"):
        aggregate([header_only], "t")


def test_chunk_plan_is_one_chunk_without_a_chunk_size_and_partitions_the_grid_with_one():
    assert chunk_plan(37, None) == (37, 1)
    assert chunk_plan(37, 10) == (10, 4)
    size, chunks = chunk_plan(grid_size("t", SPEC), 3)
    indices = [i for c in range(chunks) for i in Grid("t", SPEC).chunk_indices(c, size)]
    assert indices == list(range(grid_size("t", SPEC)))


def _planned(tmp_path, **overrides):
    """The chunk plan of the repository's configs (copied: nothing is written to the checkout)."""
    import shutil

    from subdiv.repro.config import load_yaml
    from subdiv.repro.validate import load_workflow_config

    shutil.copytree(ROOT / "config", tmp_path / "config")
    config = {**load_yaml(tmp_path / "config" / "config.yaml"), **overrides}
    return load_workflow_config(tmp_path, config)


def test_default_scale_is_one_chunk_job_per_sweep_and_curve(tmp_path):
    plan = _planned(tmp_path)
    assert plan["sweep_chunks"] == {name: 1 for name in plan["sweep_sizes"]}
    assert plan["sweep_chunk_sizes"] == plan["sweep_sizes"]
    assert plan["regularity_chunks"] == 1 and plan["regularity_chunk_size"] == plan["regularity"]["points"]


def test_large_scale_and_an_explicit_chunk_size_fan_out_as_configured(tmp_path):
    large = _planned(tmp_path / "large", sweep_scale="large")
    chunk = large["sweeps"]["chunk_size"]
    assert large["sweep_chunks"] == {name: -(-size // chunk) for name, size in large["sweep_sizes"].items()}
    assert max(large["sweep_chunks"].values()) > 1
    reg = large["regularity"]
    assert (large["regularity_chunk_size"], large["regularity_chunks"]) == (
        reg["chunk_size"],
        -(-reg["points"] // reg["chunk_size"]),
    )
    small = _planned(tmp_path / "small", sweep_chunk_size=10)  # the Slurm test's setting, default scale
    assert small["sweep_chunks"] == {name: -(-size // 10) for name, size in small["sweep_sizes"].items()}
    assert small["regularity_chunks"] == 1
