"""Shared fixtures and strategies for the test suite."""

from __future__ import annotations

import importlib.util
from fractions import Fraction
from pathlib import Path
from types import ModuleType

import mpmath
import pytest
from hypothesis import settings
from hypothesis import strategies as st

from subdiv.laurent import Laurent, box
from subdiv.mask import Mask

settings.register_profile("ci", max_examples=60, deadline=None, derandomize=True)
settings.load_profile("ci")


def load_script(path: Path, name: str) -> ModuleType:
    """Import a script of the repository that is not part of a package (benchmarks/run.py,
    docs/papers/generate.py) as module ``name``."""
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None, path
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


small_fractions = st.fractions(min_value=-3, max_value=3, max_denominator=12)


@st.composite
def laurent_polys(draw, min_len=1, max_len=6):
    coeffs = draw(st.lists(small_fractions, min_size=min_len, max_size=max_len))
    if all(c == 0 for c in coeffs):
        coeffs[0] = Fraction(1)
    return Laurent(coeffs, draw(st.integers(-4, 4)))


@st.composite
def sum_rule_masks(draw, arity=3, max_extra=4):
    """Random exact masks satisfying the sum rules: box * q with q(1) = 1 times m... exactly."""
    q = draw(st.lists(small_fractions, min_size=1, max_size=max_extra))
    total = sum(q, Fraction(0))
    if total == 0:
        q[0] += 1
        total = sum(q, Fraction(0))
    q = [c / total for c in q]
    sym = box(arity) * Laurent(q, draw(st.integers(-5, 2)))
    return Mask(sym, arity)


@pytest.fixture
def mp_precision():
    """Set mpmath precision for one test and restore it afterwards."""
    saved = mpmath.mp.dps

    def set_dps(dps):
        mpmath.mp.dps = dps

    yield set_dps
    mpmath.mp.dps = saved


@pytest.fixture(scope="session")
def built(tmp_path_factory):
    """One full run of `snakemake --cores 2` in a fresh copy, shared by the workflow tests."""
    from .test_workflow import copy_repo, smk

    repo = copy_repo(tmp_path_factory.mktemp("wf") / "repo")
    res = smk(repo, "--cores", "2")
    assert res.returncode == 0, res.stderr[-3000:]
    return repo
