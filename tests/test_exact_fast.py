"""The integer / python-flint exact paths (subdiv._exact) give exactly the Fraction answers."""

import random
from fractions import Fraction

import pytest

from subdiv import Mask
from subdiv.families import alshammari_rules, bspline, deslauriers_dubuc, four_point_ternary, pitolli_abc
from subdiv.laurent import Laurent, box
from subdiv.polynomials import (
    _reproduces_fraction,
    _reproduction_degree_fraction,
    reproduces,
    reproduction_degree,
)
from subdiv.shape import (
    _differences_keep_sign_fraction,
    _shape_preservation_order_fraction,
    differences_keep_sign,
    keeps_sign,
    shape_preservation_order,
)
from subdiv.smoothness import (
    _certify_smoothness_fraction,
    _smoothness_upper_bound_fraction,
    certify_smoothness,
    smoothness_upper_bound,
    upper_k,
)


def _random_masks(seed: int, count: int):
    rng = random.Random(seed)
    out = []
    for _ in range(count):
        m = rng.choice([2, 3, 3, 3, 4])
        k = rng.randint(0, 4)
        n = rng.randint(1, 5)
        p = [Fraction(rng.randint(-9, 30), rng.choice([1, 2, 3, 7, 8, 9, 16, 27])) for _ in range(n)]
        if rng.random() < 0.5:  # symmetric
            p = p + p[-2::-1]
        poly = box(m) ** k * Laurent(p, rng.randint(-6, 2))
        if poly.is_zero:
            continue
        total = poly(1)
        if total != 0 and rng.random() < 0.8:  # normalise so a(1) = m (sum rules when k >= 1)
            poly = poly * (Fraction(m) / total)
        out.append(Mask(poly, m))
    return out


NAMED = [
    bspline(1),
    bspline(3),
    bspline(2, arity=2),
    alshammari_rules(Fraction(5, 7)),
    alshammari_rules(0),
    alshammari_rules(Fraction(-3, 2)),
    four_point_ternary(Fraction(1, 12)),
    four_point_ternary(0),
    deslauriers_dubuc(4, 3),
    deslauriers_dubuc(6, 2),
    pitolli_abc("1/8", "3/16", "3/8"),
]
MASKS = NAMED + _random_masks(18, 160)


@pytest.mark.parametrize("i", range(len(MASKS)))
def test_fast_exact_equals_fraction_path(i):
    mask = MASKS[i]
    fresh = Mask(mask.symbol, mask.arity)  # no cached integer form
    assert fresh.satisfies_sum_rules() == mask._satisfies_sum_rules_fraction()
    assert fresh.is_bell_shaped() == mask._is_bell_shaped_fraction()
    fp = mask._factor_power_fraction()
    assert fresh.factor_power() == fp
    for k in range(fp + 1):
        assert fresh.quotient_by_box(k) == mask._quotient_by_box_fraction(k)
    for max_L in (1, 3, 4):
        assert certify_smoothness(fresh, max_L) == _certify_smoothness_fraction(mask, max_L)
    assert smoothness_upper_bound(fresh, 3) == _smoothness_upper_bound_fraction(mask, 3)
    assert upper_k(Mask(mask.symbol, mask.arity), 3) == _smoothness_upper_bound_fraction(mask, 3)["upper_k"]
    assert shape_preservation_order(fresh) == _shape_preservation_order_fraction(mask)
    if mask.satisfies_sum_rules():
        assert reproduction_degree(fresh) == _reproduction_degree_fraction(mask)
        for d in range(4):
            assert reproduces(fresh, d) == _reproduces_fraction(mask, d)


@pytest.mark.parametrize("i", range(0, len(MASKS), 3))
def test_fast_keep_sign_equals_fraction_path(i):
    mask = MASKS[i]
    for values, order in (
        ([0, 1, 3, 4, 8, 9, 15, 16, 16, 20], 1),
        (["20", "12", "6", "3", "1", "0", "1/2", "3", "6", "12", "20"], 2),
        ([5, 4, "7/2", 1, 0, -1, "-3/2", -4], 1),
    ):
        data = [Fraction(v) for v in values]
        if len(data) * mask.arity <= len(mask) - mask.arity:
            continue
        try:
            expected = _differences_keep_sign_fraction(mask, data, order, 3, start=-2)
        except Exception as err:  # the fast path must raise the same way
            with pytest.raises(type(err)):
                differences_keep_sign(mask, data, order, 3, start=-2)
            continue
        assert differences_keep_sign(mask, data, order, 3, start=-2) == expected
        assert keeps_sign(Mask(mask.symbol, mask.arity), data, order, 3, start=-2) == expected["kept"]


def test_sweep_rows_equal_on_the_fraction_path():
    """analyse_point gives the same row with every quantity on its Fraction path."""
    from pathlib import Path

    import yaml

    from subdiv._arith import fraction_arithmetic
    from subdiv.repro.sweeps import analyse_point, sweep_points

    cfg = yaml.safe_load(
        (Path(__file__).resolve().parents[1] / "config" / "sweeps.yaml").read_text(encoding="utf-8")
    )
    for name, spec in cfg["sweeps"].items():
        for p in sweep_points(name, spec)[::9][:4]:
            args = (spec["family"], p["params"], spec["compute"], cfg["test_data"], spec.get("max_L", 4))
            fast = analyse_point(*args)
            with fraction_arithmetic():
                slow = analyse_point(*args)
            assert fast == slow, (name, p)
