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


def random_bell_masks(factor: int, count: int, seed: int, max_tries: int = 200000) -> list[Mask]:
    """Random exact bell-shaped ternary masks with ``(1+z+z^2)^factor`` dividing the symbol.

    Each candidate is ``a = (1+z+z^2)^factor q`` with ``q`` a random symmetric exact polynomial,
    scaled so that the sum rules hold; it is kept when ``a`` is bell-shaped (2.15).

    Parameters
    ----------
    factor : int
        The power of ``1+z+z^2``.
    count : int
        How many masks to return at most.
    seed : int
        Seed of the private :class:`random.Random` (the result is reproducible).
    max_tries : int, optional
        Candidates drawn at most.

    Returns
    -------
    list of Mask
        Up to ``count`` masks (fewer if ``max_tries`` runs out).

    Examples
    --------
    >>> masks = random_bell_masks(1, 2, seed=1)
    >>> len(masks), all(m.is_bell_shaped() and m.factor_power() >= 1 for m in masks)
    (2, True)
    """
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


def test_theorem(
    theorem: int, *, masks: int = 40, data_per_mask: int = 6, steps: int = 3, seed: int = 2014
) -> dict:
    """Check Pitolli's Theorem 1 (monotonicity) or 2 (convexity), as literally stated, on random exact cases.

    For each random bell-shaped mask with factor power ``theorem`` (:func:`random_bell_masks`),
    refine random exact data with ``Delta^theorem lam >= 0`` and record the first case per mask
    where the sign of the differences is not kept.

    Parameters
    ----------
    theorem : int
        1 or 2 (also the order of the differences and the factor power).
    masks : int, optional
        How many random masks.
    data_per_mask : int, optional
        Random data sets per mask (stops at a mask's first counterexample).
    steps : int, optional
        Refinement steps of each case.
    seed : int, optional
        Base seed (masks and data are reproducible).

    Returns
    -------
    dict
        ``masks_tested`` (int), ``cases`` (int), ``counterexamples`` (int, masks with one) and
        ``first`` (the first counterexample: ``mask``, ``data``, ``violation``,
        ``difference_mask_nonnegative``, ``d1_bell_shaped``; or None).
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
                counter.append(
                    {
                        "mask": mask.coefficient_strings(),
                        "data": [format_rational(v) for v in data],
                        "violation": res["first_violation"],
                        "difference_mask_nonnegative": mask.difference_mask(order).is_nonnegative(),
                        "d1_bell_shaped": mask.divided_difference_mask(1).is_bell_shaped(),
                    }
                )
                break
    return {
        "masks_tested": len(pool),
        "cases": cases,
        "counterexamples": len(counter),
        "first": counter[0] if counter else None,
    }


test_theorem.__test__ = False  # a library function, not a pytest test
