"""The proof-step checker (subdiv.repro.checks_proofs): compiled expressions against a direct computation,
and bad expressions or names as one-line configuration errors naming the key and value."""

from __future__ import annotations

from fractions import Fraction

import pytest

from subdiv.repro.checks_proofs import _data_tables, k_proof_step
from subdiv.repro.config import ConfigError


def _claim(**extra):
    return {"id": "test:proof", "published": True, "kind": "proof_step", **extra}


def test_divided_difference_matches_alshammari_eq2_computed_directly():
    # Alshammari (2): (Dg^i)_n = 3^i (g_n - g_(n-1)); the checker's Dg against the same data by hand
    g = _data_tables("random", 1, Fraction(1, 2))["g"]
    level, n = 2, 3
    direct = 3**level * (g[n] - g[n - 1])
    claim = _claim(relation=f"Dg(j) == {direct.numerator}/{direct.denominator}", levels=[level], psi0=["1/2"])
    claim.update(indices=[n, n], count=1)
    computed, ok, _ = k_proof_step(claim, {})
    assert ok and "holds at 1 samples" in computed
    claim["relation"] = f"Dg(j) == {direct.numerator + 1}/{direct.denominator}"
    computed, ok, _ = k_proof_step(claim, {})
    assert not ok and "fails at $i = 2$" in computed


def test_definitions_are_evaluated_afresh_for_every_level_psi0_and_sample():
    """A user definition F(n) = g(n) - g(n-1) next to the built-in Dg of Alshammari (2) over several
    levels, psi0 and samples (values memoised per index must not leak between them): Dg = 3^i F holds
    everywhere, and Dg = 9 F -- true at level 2 only -- fails at the first level that is not 2."""
    claim = _claim(
        relation="Dg(j) == 3**i*F(j)",
        defs={"F(n)": "g(n)-g(n-1)"},
        levels=[2, 1, 3],
        psi0=["0", "1/2"],
        indices=[-3, 3],
        count=3,
    )
    computed, ok, _ = k_proof_step(claim, {})
    assert ok and f"holds at {3 * 2 * 3 * 7} samples" in computed, computed  # levels x psi0 x seeds x indices
    computed, ok, _ = k_proof_step({**claim, "relation": "Dg(j) == 9*F(j)"}, {})
    assert not ok and "fails at $i = 1$" in computed, computed
    computed, ok, _ = k_proof_step({**claim, "relation": "Dg(j) == 9*F(j)", "levels": [2]}, {})
    assert ok, computed


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ({"relation": "Dg(j) == q"}, r"test:proof\.relation: 'q': unknown name 'q'"),
        ({"relation": "Dg(j) == 1.5"}, r"test:proof\.relation: .*not allowed in the expression language"),
        ({"relation": "Dg(j) == 0", "var": "c"}, r"test:proof\.var: 'c': must not be one of the scalars"),
        ({"relation": "Dg(j) == 0", "defs": {"F(i)": "g(i)"}}, r"test:proof\.defs: 'F\(i\)': the argument"),
    ],
)
def test_bad_expressions_are_config_errors(extra, message):
    with pytest.raises(ConfigError, match=message):
        k_proof_step(_claim(**extra), {})
