"""Randomised exact tests of Pitolli's Theorems 1 and 2 *as literally stated*.

- :func:`random_bell_masks` -- random exact masks ``a = (1+z+z^2)^f q`` (``q`` symmetric, scaled
  so the sum rules hold) kept when ``a`` is bell-shaped (2.15); seeded, hence reproducible.
- :func:`test_theorem` -- for Theorem 1 (``f = 1``, monotonicity) or Theorem 2 (``f = 2``,
  convexity): refine random data with ``Delta^l lam >= 0`` exactly and report counterexamples.
"""

from __future__ import annotations

import random
from fractions import Fraction

from ..laurent import Laurent, box
from ..mask import Mask
from ..rational import format_rational
from ..shape import differences_keep_sign

__all__ = ["random_bell_masks", "test_theorem"]


def random_bell_masks(factor: int, count: int, seed: int, max_tries: int = 200000):
    """``count`` random bell-shaped masks with ``(1+z+z^2)^factor`` dividing the symbol."""
    rng = random.Random(seed)
    found = []
    tries = 0
    while len(found) < count and tries < max_tries:
        tries += 1
        half = rng.randint(1, 3)
        q_half = [Fraction(rng.randint(-6, 12), 12) for _ in range(half + 1)]
        q = q_half + q_half[-2::-1]
        total = sum(q, Fraction(0))
        if total <= 0:
            continue
        sym = box(3) ** factor * Laurent([c * 3 / (total * 3**factor) for c in q], 0)
        mask = Mask(sym, 3)
        if mask.is_bell_shaped() and mask.satisfies_sum_rules():
            found.append(mask)
    return found


def _random_data(rng, order: int, n: int):
    """Exact data with ``Delta^order lam >= 0``: ``order`` cumulative sums of nonnegative steps."""
    seq = [Fraction(rng.choice([0, 0, 1, 2, 5]), rng.randint(1, 4)) for _ in range(n)]
    seq[rng.randrange(n)] += 1
    for _ in range(order):
        acc, out = Fraction(0), []
        for v in seq:
            acc += v
            out.append(acc)
        seq = out
    return seq


def test_theorem(theorem: int, *, masks: int = 40, data_per_mask: int = 6, steps: int = 3, seed: int = 2014):
    """Check Pitolli Theorem 1 (``theorem=1``) or 2 (``theorem=2``) on random exact cases.

    Returns ``{"masks_tested", "cases", "counterexamples": [...], "first": {...} | None}``.
    """
    order = theorem  # Theorem 1: monotonicity (first differences); Theorem 2: convexity
    rng = random.Random(seed + theorem)
    pool = random_bell_masks(factor=theorem, count=masks, seed=seed * 10 + theorem)
    counter = []
    cases = 0
    for mask in pool:
        for _ in range(data_per_mask):
            data = _random_data(rng, order, rng.randint(8, 12))
            res = differences_keep_sign(mask, data, order, steps)
            cases += 1
            if res["initial_sign"] == 1 and not res["kept"]:
                counter.append({"mask": mask.coefficient_strings(), "data": [format_rational(v) for v in data],
                                "violation": res["first_violation"],
                                "difference_mask_nonnegative": mask.difference_mask(order).is_nonnegative(),
                                "d1_bell_shaped": mask.divided_difference_mask(1).is_bell_shaped()})
                break
    return {"masks_tested": len(pool), "cases": cases, "counterexamples": len(counter),
            "first": counter[0] if counter else None}
