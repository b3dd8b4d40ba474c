r"""Hölder regularity of subdivision limits from the joint spectral radius (JSR).

Convention (documented once, used everywhere).  Let :math:`a` be a mask of arity :math:`m` whose
symbol has exactly :math:`p \geq 1` factors :math:`\sigma(z) = 1 + z + \dots + z^{m-1}`.  For
:math:`k \leq p-1` the order-:math:`(k+1)` *difference scheme of the divided-difference scheme* is

.. math::

    d_k(z) = \frac{m^k a(z)}{\sigma(z)^{k+1}} = \frac{1}{m} d^{(k+1)}(z)

(Pitolli (2.14): :math:`d^{(k+1)} = m^{k+1} a / \sigma^{k+1}`;
:func:`~subdiv.smoothness.difference_scheme_for_smoothness`).  :math:`S_{d^{(k)}}` converges -- i.e. the
limit is :math:`C^k` (Pitolli (2.13), Alshammari Theorem 2) -- iff
:math:`\rho_k := \operatorname{JSR}(T_0(d_k), \dots, T_{m-1}(d_k)) < 1`, where
:math:`T_\varepsilon(c) = (c_{m i + \varepsilon - j})_{i,j}` are the matrices of
:func:`~subdiv.smoothness.subdivision_matrices` on the invariant window.  Because
:math:`d_{k+1} = m d_k / \sigma`, the :math:`T_\varepsilon(d_k)` are block triangular with one block
:math:`T_\varepsilon(d_{k+1})/m` and one common eigenvalue :math:`1/m` (the residue sums of :math:`d_k`
are all :math:`1/m` when :math:`\sigma \mid d_k`), so :math:`\rho_k = \max(1/m, \rho_{k+1}/m)`.  Hence
:math:`k - \log_m \rho_k = \min(k+1, \alpha)` with

.. math::

    \alpha = (p-1) - \log_m \rho_{p-1}, \qquad
    C^k \iff \alpha > k \iff \rho_{p-1} < m^{p-1-k}

for every :math:`k \leq p-1` (:math:`C^p` is impossible with only :math:`p` factors).  :math:`\alpha` is
the Hölder exponent of the basic limit function (Rioul 1992; Guglielmi & Protasov 2013, Sect. 6): the
cubic B-spline (:math:`b_3`, :math:`p = 4`) has :math:`\alpha = 3` -- :math:`C^2` with Lipschitz second
derivative, not :math:`C^3`.  So this module always works with :math:`k = p-1` (the smallest window)
unless asked otherwise.

Contents

- :func:`difference_matrices` -- exact (``fractions.Fraction``) and float ``T_eps(d_k)``.
- :func:`lyndon_words` -- words up to rotation, without powers (the pruned product search).
- :func:`spectral_lower` -- ``max rho(T_w)^(1/|w|)`` over Lyndon words ``|w| <= l`` and the maximiser.
- :func:`norm_upper` -- :math:`\min_L \max_{|w| = L} \|T_w\|_\infty^{1/L}`, exact rationals, rounded up.
- :func:`invariant_polytope` -- the invariant-polytope algorithm (Guglielmi & Protasov, Found.
  Comput. Math. 13 (2013); Mejstrik, ACM TOMS 46 (2020)) for a real leading eigenvector: vertices of
  ``absconv(V)`` grown by ``T_i v / rho`` until none falls outside (LP membership, HiGHS).
- :func:`verify_invariant_polytope` -- exact rational proof: every ``T_i v / r`` lies in
  ``s * absconv(V)`` with the exact rational ``s`` returned, so ``JSR <= r s``.
- :func:`jsr_bounds` -- all of the above for a matrix family: :class:`JSRBounds`.
- :func:`regularity_bounds`, :func:`holder_regularity` -- for a mask: :class:`Regularity` with
  ``alpha_lower <= alpha <= alpha_upper``.
- :func:`smoothness_decision` -- ``True`` (``C^k`` proven), ``False`` (excluded) or ``None``.

Honesty of the numbers: ``lower`` is ``rho(T_w)^(1/|w|)`` rounded *down* from a ball enclosure
(python-flint ``arb``) of the exact product's eigenvalues; ``upper`` is an exact rational bound proven
by :func:`verify_invariant_polytope` or :func:`norm_upper`.  ``exact`` is a text only when the
polytope check passes with no slack at a rational ``rho`` (then ``lower == upper``).  ``alpha_*`` are
floats computed from these bounds (rounding ``~1e-15``); decisions use the exact rationals.
"""

from __future__ import annotations

import functools
import math
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from .errors import SubdivError
from .mask import Mask
from .rational import format_rational
from .smoothness import difference_scheme_for_smoothness, subdivision_matrices_exact

if TYPE_CHECKING:  # pragma: no cover
    from flint import acb, arb, fmpq, fmpq_mat

    from ._typing import RationalMatrix

#: LP hints of verify_invariant_polytope: (vertex, matrix) -> float coefficients, or ("vertex", index).
Hints = dict[tuple[int, int], "np.ndarray | tuple[str, int] | None"]

__all__ = [
    "difference_matrices",
    "lyndon_words",
    "spectral_lower",
    "norm_upper",
    "invariant_polytope",
    "verify_invariant_polytope",
    "PolytopeCheck",
    "JSRBounds",
    "jsr_bounds",
    "Regularity",
    "regularity_bounds",
    "holder_regularity",
    "smoothness_decision",
]


# ----------------------------------------------------------------------------- matrices
def difference_matrices(mask: Mask, k: int | None = None) -> tuple[list[list[list[Fraction]]], int]:
    """Exact ``T_eps(d_k)``, ``eps = 0..m-1``, of ``d_k = m^k a / sigma^(k+1)`` and the ``k`` used.

    ``k`` defaults to ``p - 1`` (``p`` = factor power).  Same window and indexing as
    :func:`~subdiv.smoothness.subdivision_matrices`: ``T_eps[i][j] = c_(m i + eps - j)`` with the
    support of ``c`` shifted to ``[0, n]``, ``W = max(1, ceil(n/(m-1)))``.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> mats, k = difference_matrices(bspline(2))          # quadratic B-spline: d_2 = 1
    >>> k, [[[str(x) for x in row] for row in t] for t in mats]
    (2, [[['1']], [['0']], [['0']]])
    """
    mask.require_sum_rules("it has no difference scheme, so no Hölder regularity")
    p = mask.factor_power()
    if k is None:
        k = p - 1
    if isinstance(k, bool) or not isinstance(k, int) or not 0 <= k <= p - 1:
        raise SubdivError(f"k={k!r} is invalid: use an integer in 0..{p - 1} (factor power {p})")
    return subdivision_matrices_exact(difference_scheme_for_smoothness(mask, k)), k


def _floats(mats: list[RationalMatrix]) -> list[np.ndarray]:
    return [np.array([[float(x) for x in row] for row in t], dtype=float) for t in mats]


def _fmpq_mats(mats: list[RationalMatrix]) -> list[fmpq_mat]:
    from flint import fmpq, fmpq_mat

    return [fmpq_mat([[fmpq(x.numerator, x.denominator) for x in row] for row in t]) for t in mats]


def _to_fraction(q: fmpq) -> Fraction:
    return Fraction(int(q.p), int(q.q))


# ----------------------------------------------------------------------------- lower bound
def lyndon_words(alphabet: int, max_length: int) -> Iterator[tuple[int, ...]]:
    """Lyndon words over ``0..alphabet-1`` of length ``<= max_length`` (Duval's algorithm).

    Every product is conjugate to a power of a rotation of a Lyndon word, and
    ``rho`` is invariant under rotation with ``rho(P^j)^(1/(j n)) = rho(P)^(1/n)``: these suffice.

    Examples
    --------
    >>> list(lyndon_words(2, 3))
    [(0,), (0, 0, 1), (0, 1), (0, 1, 1), (1,)]
    """
    w = [-1]
    while w:
        w[-1] += 1
        yield tuple(w)
        base = len(w)
        while len(w) < max_length:
            w.append(w[len(w) - base])
        while w and w[-1] == alphabet - 1:
            w.pop()


def _product(mats: list[np.ndarray], word: tuple[int, ...]) -> np.ndarray:
    out = mats[word[0]]
    for e in word[1:]:
        out = out @ mats[e]
    return out


def spectral_lower(mats_float: list[np.ndarray], max_length: int = 8) -> tuple[float, tuple[int, ...]]:
    """``max rho(T_w)^(1/|w|)`` over Lyndon words ``w`` with ``|w| <= max_length`` (float) and the
    maximiser ``w`` (shortest, then lexicographically first, among values within ``1e-12``).
    ``T_w = T_(w_1) T_(w_2) ... T_(w_n)``.

    Examples
    --------
    >>> t0 = np.array([[1.0, 1.0], [0.0, 1.0]]); t1 = np.array([[1.0, 0.0], [1.0, 1.0]])
    >>> rho, w = spectral_lower([t0, t1], 4)
    >>> round(rho, 9), w                         # rho(T_0 T_1)^(1/2) = golden ratio
    (1.618033989, (0, 1))
    """
    best, arg, _ = _spectral_search(mats_float, max_length)
    return best, arg


@dataclass(frozen=True)
class _ProductLevel:
    """The products of one word length that :func:`_spectral_search` forms (see :func:`_product_plan`)."""

    words: list[tuple[int, ...]]  # the Lyndon words of this length, in the order of lyndon_words
    word_positions: np.ndarray  # where each of them is among the products formed
    prefix_positions: np.ndarray  # per product: its prefix (one letter shorter) among the previous level's
    letters: np.ndarray  # per product: its last letter


@functools.lru_cache(maxsize=16)
def _product_plan(alphabet: int, max_length: int) -> dict[int, _ProductLevel]:
    """Which products ``T_w`` the spectral search needs, length by length, and how to form them.

    At length ``L`` these are the prefixes of length ``L`` of the Lyndon words of length ``>= L``
    (prefixes of prefixes are prefixes, so each is a product of the previous level times a letter),
    in lexicographic order.  The result is shared between calls: do not modify it.

    Examples
    --------
    >>> level = _product_plan(2, 3)[3]
    >>> level.words, level.word_positions.tolist()
    ([(0, 0, 1), (0, 1, 1)], [0, 1])
    >>> _product_plan(2, 3)[2].words, _product_plan(2, 3)[2].letters.tolist()   # (0, 0): for (0, 0, 1)
    ([(0, 1)], [0, 1])
    """

    def frozen(values: list[int]) -> np.ndarray:
        out = np.array(values, dtype=np.intp)
        out.setflags(write=False)
        return out

    all_words = list(lyndon_words(alphabet, max_length))
    plan: dict[int, _ProductLevel] = {}
    previous: dict[tuple[int, ...], int] = {}
    for length in range(1, max_length + 1):
        formed = sorted({w[:length] for w in all_words if len(w) >= length})
        position = {w: j for j, w in enumerate(formed)}
        words = [w for w in all_words if len(w) == length]
        plan[length] = _ProductLevel(
            words,
            frozen([position[w] for w in words]),
            frozen([previous[w[:-1]] for w in formed] if length > 1 else []),
            frozen([w[-1] for w in formed]),
        )
        previous = position
    return plan


def _last_letter_products(
    prefixes: np.ndarray, stack: np.ndarray, prefix_positions: np.ndarray, letters: np.ndarray
) -> np.ndarray:
    """``T_p T_e`` for each ``(prefixes[prefix_positions[j]], stack[letters[j]])``: the same floats as
    the full product table ``np.einsum("aij,bjk->abik", prefixes, stack)`` has for these words
    (the same einsum terms, checked in ``tests/test_regularity.py``)."""
    left, right = prefixes[prefix_positions], stack[letters]
    # einsum's sums, term by term from 0 (so 0 + -0 = 0), as elementwise products: ~5x faster on 2 x 2
    products: np.ndarray = left[:, :, 0, None] * right[:, None, 0, :]
    products += 0.0
    for j in range(1, left.shape[2]):
        products += left[:, :, j, None] * right[:, None, j, :]
    return products


def _may_reach(products: np.ndarray, threshold: float, length: int) -> np.ndarray | None:
    """Positions of the ``products`` whose computed ``max |eigvals|^(1/length)`` may reach
    ``threshold``; ``None`` when that is all of them.

    The others are left out by a bound ``rho(P)^2 <= beta(P)`` with room for rounding: LAPACK's
    eigenvalues of ``P`` are exact ones of some ``P + E``, ``||E||_F <= c(W) eps ||P||_F``
    (backward stability), so each squared modulus is at most ``beta(P + E)``.  In general
    ``beta = ||P||_F^2``, which ``E`` moves by a factor ``1 + 3 c(W) eps``.  For ``2 x 2``
    matrices ``beta = a^2 + d^2 + 2|bc|``, the squared Frobenius norm of ``P`` scaled diagonally
    to ``|b'| = |c'|`` (a similar matrix), far tighter for non-normal ``P``; ``E`` moves it by at
    most ``5 c eps ||P||_F^2``, taken as ``1e-12 ||P||_F^2``.  A product with ``beta`` (so padded)
    below ``threshold^(2 length) (1 - 1e-9)`` in floats thus has its computed value below
    ``threshold`` -- by far more than the roundings of the bound, the power and the root.
    """
    limit = threshold ** (2 * length) * (1 - 1e-9)
    if not 0 < limit < math.inf:
        return None
    squares = np.einsum("aij,aij->a", products, products)
    if products.shape[1:] == (2, 2):
        a, b, c, d = products[:, 0, 0], products[:, 0, 1], products[:, 1, 0], products[:, 1, 1]
        squares = a * a + d * d + 2 * np.abs(b * c) + 1e-12 * squares
    keep = np.flatnonzero(~(squares < limit))  # NaN bounds are kept
    return None if len(keep) == len(products) else keep


def _spectral_search(
    mats_float: list[np.ndarray], max_length: int, ties: int = 6
) -> tuple[float, tuple[int, ...], list[tuple[int, ...]]]:
    """The search of :func:`spectral_lower`, also returning up to ``ties`` other words within ``1e-10``.

    From the second length on, the eigenvalues of a product are computed only if a bound lets it
    reach ``t = (1 - 1e-10)`` times the best value so far (:func:`_may_reach`).  The words left out
    are below ``t``: where a length's maximiser reaches ``t`` it is among the words kept (the same
    one, ties included); where it does not, it cannot beat the best so far either way; and the
    ties of the final best are above ``t``.  So the word, the value and the ties are those of
    computing every word, bit for bit (the eigenvalues of a product do not depend on the others
    computed with it; ``tests/test_regularity.py`` compares both searches).
    """
    mats_float = [np.asarray(t, dtype=float) for t in mats_float]
    m = len(mats_float)
    stack = np.stack(mats_float)  # (m, W, W)
    plan = _product_plan(m, max_length)
    best = -1.0
    arg: tuple[int, ...] = (0,)
    found: list[tuple[float, tuple[int, ...]]] = []
    level = stack  # the products of plan[length] (length 1: every letter)
    for length in range(1, max_length + 1):
        step = plan[length]
        if not step.words and not len(step.letters):
            break
        if length > 1:
            level = _last_letter_products(level, stack, step.prefix_positions, step.letters)
        if not step.words:
            continue
        words = step.words
        products = level[step.word_positions]
        keep = _may_reach(products, best * (1 - 1e-10), length) if best > 0 else None
        if keep is not None:
            if not len(keep):
                continue
            products = products[keep]
            words = [words[j] for j in keep.tolist()]
        rhos = np.max(np.abs(np.linalg.eigvals(products)), axis=1) ** (1.0 / length)
        found += list(zip(rhos.tolist(), words))
        top = int(np.argmax(rhos))
        if rhos[top] > best * (1 + 1e-12) + 1e-300:
            best, arg = float(rhos[top]), words[top]
    near = [w for r, w in found if r >= best * (1 - 1e-10) and w != arg][:ties]
    return best, arg, near


def _rigorous_rho(
    mats_fmpq: list[fmpq_mat], word: tuple[int, ...]
) -> tuple[Fraction, Fraction | None, Fraction | None]:
    """``(lower, exact_or_None, leading_eigenvalue)`` of ``rho(T_w)^(1/|w|)``, exact product.

    ``lower`` is a rational ``<= rho^(1/n)``; ``exact`` is ``rho^(1/n)`` when it is rational and the
    leading eigenvalue (modulus ``rho``) is a rational root of the characteristic polynomial.
    """
    from flint import arb

    prod = mats_fmpq[word[0]]
    for e in word[1:]:
        prod = prod * mats_fmpq[e]
    n = len(word)
    poly = prod.charpoly()
    factors = poly.factor()[1]
    if all(fac.degree() == 1 for fac, _ in factors):
        found = _rational_rho(factors, n)
        if found is not None:
            return found[0], found[0], found[1]
    # the python-flint stub says list[acb]; complex_roots returns (root, multiplicity) pairs
    roots = cast("list[tuple[acb, int]]", poly.complex_roots())
    best = max((abs(r) for r, _ in roots), key=lambda x: float(x.mid()))
    exact = None
    lead = None
    for fac, _ in factors:
        if fac.degree() == 1:
            root = -fac[0] / fac[1]
            lam = abs(_to_fraction(root))
            if lam > 0 and abs(float(lam) - float(best.mid())) <= 1e-9 * max(1.0, float(lam)):
                lead = _to_fraction(root)
                num = _int_root(lam.numerator, n)
                den = _int_root(lam.denominator, n)
                if num is not None and den is not None:
                    exact = Fraction(num, den)
    if exact is not None:
        return exact, exact, lead
    # lower end of the ball of rho, then the n-th root rounded down
    lo = best.lower()
    if lo <= 0:
        return Fraction(0), None, lead
    root_ball = lo ** (arb(1) / n)
    low = _arb_floor(root_ball)
    return low, None, lead


def _rational_rho(factors: list[tuple[Any, int]], n: int) -> tuple[Fraction, Fraction] | None:
    """``(exact, lead)`` of :func:`_rigorous_rho` for a characteristic polynomial with rational
    roots only (``factors`` all linear), without isolating its roots in balls: its loop over the
    factors with the exact largest modulus where it reads the ball's midpoint.  ``None`` where
    that loop finds no exact ``rho^(1/n)``, or a root's distance to the largest modulus is too
    near its ``1e-9`` tolerance for the midpoint (within ~1e-16 of that modulus) not to matter:
    then the balls decide, as before."""
    roots = [_to_fraction(-fac[0] / fac[1]) for fac, _ in factors]
    top = max(abs(x) for x in roots)
    exact = lead = None
    for root in roots:
        lam = abs(root)
        if lam == 0:
            continue
        tol = 1e-9 * max(1.0, float(lam))
        gap = float(top - lam)
        if lam != top and abs(gap - tol) <= 1e-3 * tol:
            return None
        if lam == top or gap <= tol:
            lead = root
            num = _int_root(lam.numerator, n)
            den = _int_root(lam.denominator, n)
            if num is not None and den is not None:
                exact = Fraction(num, den)
    return None if exact is None or lead is None else (exact, lead)


def _int_root(value: int, n: int) -> int | None:
    r = round(value ** (1.0 / n)) if value < 2**1000 else int(math.isqrt(value)) if n == 2 else None
    if r is None:
        return None
    for cand in (r - 1, r, r + 1):
        if cand >= 0 and cand**n == value:
            return cand
    return None


def _arb_floor(x: arb) -> Fraction:
    """A rational ``<= x`` (lower end of an arb ball, exact dyadic)."""
    lo = x.lower()
    man, exp = lo.mid().man_exp()
    return Fraction(int(man)) * Fraction(2) ** int(exp)


# ----------------------------------------------------------------------------- upper bounds
def _root_up(value: Fraction, n: int) -> Fraction:
    """A rational ``r >= value^(1/n)`` close to it (checked exactly)."""
    if value <= 0 or n == 1:
        return max(value, Fraction(0))
    guess = Fraction(float(value) ** (1.0 / n))
    if guess**n == value:
        return guess
    guess *= 1 + Fraction(1, 2**48)
    while guess**n < value:
        guess *= 1 + Fraction(1, 2**40)
    return guess


def norm_upper(mats: list[RationalMatrix], max_length: int = 5) -> tuple[Fraction, int]:
    """``min_(L <= max_length) max_(|w| = L) ||T_w||_inf^(1/L)`` as a proven rational upper bound
    of the JSR, and the ``L`` attaining it (exact products, ``m^L`` of them per ``L``).

    Examples
    --------
    >>> half = [[[Fraction(1, 2)]], [[Fraction(-1, 3)]]]
    >>> norm_upper(half, 2)
    (Fraction(1, 2), 1)
    """
    mq = _fmpq_mats(mats)
    width = mq[0].nrows()
    best, best_l = None, None
    level = [mq[i] for i in range(len(mq))]
    for length in range(1, max_length + 1):
        if length > 1:
            level = [p * t for p in level for t in mq]
        top = max(
            max(sum((abs(_to_fraction(p[i, j])) for j in range(width)), Fraction(0)) for i in range(width))
            for p in level
        )
        bound = _root_up(top, length)
        if best is None or bound < best:
            best, best_l = bound, length
        if len(level) * len(mq) > 20000:
            break
    if best is None or best_l is None:
        raise SubdivError(f"max_length={max_length!r} is invalid: it must be >= 1")
    return best, best_l


_LP_TOLERANCES = {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10}


def _gauge_lp(vertices: np.ndarray, w: np.ndarray) -> tuple[float, np.ndarray | None]:
    """``min sum |lam_j|`` s.t. ``V lam = w`` (HiGHS); ``(inf, None)`` if ``w`` is not in the span.

    Solved as ``min 1^T x`` over ``x = (lam+, lam-) >= 0`` with ``[V, -V] x = w``: the model, the
    options and the acceptance test of ``scipy.optimize.linprog(method="highs")``, so the answers are
    linprog's, bit for bit.

    Examples
    --------
    >>> val, lam = _gauge_lp(np.array([[1.0, 1.0], [1.0, -1.0]]), np.array([1.0, 0.0]))
    >>> val, lam.tolist()
    (1.0, [0.5, 0.5])
    >>> _gauge_lp(np.array([[1.0], [0.0]]), np.array([0.0, 1.0]))
    (inf, None)
    """
    n = vertices.shape[1]
    a_eq = np.hstack([vertices, -vertices])
    solved = _gauge_lp_highs(a_eq, w)
    if solved is None:
        from scipy.optimize import linprog

        res = linprog(
            np.ones(2 * n), A_eq=a_eq, b_eq=w, bounds=(0, None), method="highs", options=_LP_TOLERANCES
        )
        solved = (float(res.fun), res.x) if res.status == 0 else (math.inf, None)
    val, x = solved
    if x is None:
        return math.inf, None
    return val, x[:n] - x[n:]


@functools.cache
def _highs_core() -> Any:
    """SciPy's HiGHS bindings (``scipy.optimize._highspy._core``, private), or ``None`` without them.

    linprog spends most of its time on these small LPs checking inputs and options in Python;
    :func:`_gauge_lp_highs` passes the same model and options to these bindings directly.  The module
    is private, so a SciPy without it (or with other names in it) makes :func:`_gauge_lp` use linprog;
    ``tests/test_regularity.py`` checks that both give the same answers, bit for bit.
    """
    try:
        from scipy.optimize._highspy import _core as core

        options = core.HighsOptions()
        # what linprog(method="highs", options=_LP_TOLERANCES) sets (scipy 1.17 _linprog_highs)
        for key, value in {
            "presolve": "on",
            "highs_debug_level": core.HighsDebugLevel.kHighsDebugLevelNone,
            **_LP_TOLERANCES,
            "log_to_console": False,
            "output_flag": False,
            "simplex_strategy": core.simplex_constants.SimplexStrategy.kSimplexStrategyDual,
        }.items():
            if not hasattr(options, key):
                return None
            setattr(options, key, value)
        for name in ("HighsLp", "_Highs", "HighsStatus", "HighsModelStatus", "MatrixFormat", "kHighsInf"):
            getattr(core, name)
    except (ImportError, AttributeError, TypeError):
        return None
    return core, options


_SOLVERS = threading.local()


def _highs_solver(core: Any, options: Any) -> Any:
    """This thread's HiGHS instance with ``options`` passed once (``None`` if HiGHS refuses them).

    Each model passed replaces the last one and clears its solver state (basis, solution), so a
    solve does not depend on the ones before: the same answers as a new instance each time, bit
    for bit (``tests/test_regularity.py``), without its set-up cost (~0.2 ms of ~0.8 ms per LP).
    """
    highs = getattr(_SOLVERS, "highs", False)
    if highs is False:
        highs = core._Highs()
        if highs.passOptions(options) == core.HighsStatus.kError:
            highs = None
        _SOLVERS.highs = highs
    return highs


def _gauge_lp_highs(a_eq: np.ndarray, b_eq: np.ndarray) -> tuple[float, np.ndarray | None] | None:
    """``(optimum, x)`` of ``min 1^T x, a_eq x = b_eq, x >= 0`` as linprog(method="highs") finds it
    (``(inf, None)`` where linprog's status is not 0), or ``None`` if it must be left to linprog
    (no bindings, or input linprog rejects).
    """
    found = _highs_core()
    a_eq = np.asarray(a_eq, dtype=float)
    b_eq = np.asarray(b_eq, dtype=float).reshape(-1)
    if found is None or not (np.isfinite(a_eq).all() and np.isfinite(b_eq).all()):
        return None
    if a_eq.ndim != 2 or a_eq.shape[0] != b_eq.size or a_eq.shape[1] == 0:
        return None
    core, options = found
    highs = _highs_solver(core, options)
    rows, cols = a_eq.shape
    # the CSC form of scipy.sparse.csc_array(a_eq): nonzeros column by column, rows ascending
    nonzero_cols, nonzero_rows = np.nonzero(a_eq.T)
    lp = core.HighsLp()
    lp.num_col_ = cols
    lp.num_row_ = rows
    lp.a_matrix_.num_col_ = cols
    lp.a_matrix_.num_row_ = rows
    lp.a_matrix_.format_ = core.MatrixFormat.kColwise
    lp.col_cost_ = np.ones(cols)
    lp.col_lower_ = np.zeros(cols)
    lp.col_upper_ = np.full(cols, core.kHighsInf)
    lp.row_lower_ = b_eq
    lp.row_upper_ = b_eq
    lp.a_matrix_.start_ = np.concatenate([[0], np.cumsum(np.bincount(nonzero_cols, minlength=cols))])
    lp.a_matrix_.index_ = nonzero_rows
    lp.a_matrix_.value_ = a_eq.T[nonzero_cols, nonzero_rows]
    if highs is None or highs.passModel(lp) == core.HighsStatus.kError:
        return math.inf, None
    if highs.run() == core.HighsStatus.kError or highs.getModelStatus() != core.HighsModelStatus.kOptimal:
        return math.inf, None
    solution = highs.getSolution()
    x = np.array(solution.col_value)
    fun = highs.getInfo().objective_function_value
    # linprog's _check_result: an "optimal" x off the constraints by more than sqrt(1e-9) * 10 is status 4
    tol = np.sqrt(1e-9) * 10
    residual = b_eq - np.array(solution.row_value)
    if np.isnan(x).any() or np.isnan(fun) or np.isnan(residual).any():
        return math.inf, None
    if not np.all(x >= -tol) or (np.abs(residual) > tol).any():
        return math.inf, None
    return float(fun), x


#: room left to HiGHS's own rounding when :func:`_gauge_plane` predicts its decision
_HIGHS_ROOM = 2e-11
#: more vertices than this: :func:`_gauge_plane` leaves the decision to the LP
_PLANE_VERTICES = 24


def _gauge_plane(
    vertices: list[np.ndarray], w: np.ndarray, threshold: float
) -> tuple[bool, np.ndarray | None] | None:
    """``(optimum <= threshold, lam)`` for the gauge LP of :func:`_gauge_lp` over vectors of the
    plane, decided from its bases; ``None`` where that is too close to call (then the LP is solved).

    A basic solution writes ``w = a v_j + b v_k`` over two independent vertices, and the optimum is
    the least ``|a| + |b|`` over all of them (where every vertex lies on one line through 0: the
    least ``|a|`` with ``w = a v_j``, or no solution off that line).  Each pair's value is known
    within its condition number times a few roundings; the answer is given only when every value
    that could be the optimum lies on the same side of ``threshold`` by more than that and
    ``_HIGHS_ROOM`` besides (what HiGHS's optimum may differ from the exact one by), so it is
    HiGHS's decision (``tests/test_regularity.py`` compares them).  ``lam`` (the pair's ``a, b``
    where ``w`` is inside, else ``None``) only guides :func:`verify_invariant_polytope`.  A
    floating-point choice: it proves nothing.
    """
    count = len(vertices)
    if count > _PLANE_VERTICES:
        return None
    xs = [float(v[0]) for v in vertices]
    ys = [float(v[1]) for v in vertices]
    w0, w1 = float(w[0]), float(w[1])
    if not all(map(math.isfinite, [*xs, *ys, w0, w1])):
        return None  # the LP's input checks answer
    inside: tuple[float, int, int, float, float] | None = None
    outside = True  # every pair's value is certainly above the threshold
    regular = False
    for j in range(count):
        xj, yj = xs[j], ys[j]
        size_j = abs(xj) + abs(yj)
        for k in range(j + 1, count):
            xk, yk = xs[k], ys[k]
            det = xj * yk - xk * yj
            if det == 0:
                outside = False  # a basis HiGHS might still use, nearly singular
                continue
            regular = True
            a = (w0 * yk - w1 * xk) / det
            b = (xj * w1 - yj * w0) / det
            value = abs(a) + abs(b)
            # the 1-norm condition number of [v_j, v_k]: a and b are off by ~ cond * eps relatively
            cond = max(size_j, abs(xk) + abs(yk)) * max(abs(yj) + abs(yk), abs(xj) + abs(xk)) / abs(det)
            slack = value * 1e-13 * cond + _HIGHS_ROOM
            if cond >= 1e8:
                outside = False
                continue
            if value - slack <= threshold:
                outside = False
            if value + slack < threshold and (inside is None or value + slack < inside[0]):
                inside = (value + slack, j, k, a, b)
    if regular:
        if inside is not None:
            lam = np.zeros(count)
            lam[inside[1]], lam[inside[2]] = inside[3], inside[4]
            return True, lam
        return (False, None) if outside else None
    # every vertex on one line through 0 (or zero): w must lie on it too
    scale = 1.0 + math.hypot(w0, w1)
    line: tuple[float, int, float] | None = None
    for j in range(count):
        norm = math.hypot(xs[j], ys[j])
        if norm == 0:
            continue
        off = abs(w0 * ys[j] - w1 * xs[j]) / norm  # distance of w from the line
        if off > 1e-8 * scale:
            return False, None  # far off the line: the LP has no solution
        if off > 1e-14 * scale:
            return None
        coefficient = (w0 * xs[j] + w1 * ys[j]) / (norm * norm)
        if line is None or abs(coefficient) < line[0]:
            line = (abs(coefficient), j, coefficient)
    if line is None:
        return None
    slack = line[0] * 1e-13 + _HIGHS_ROOM
    if line[0] + slack < threshold:
        lam = np.zeros(count)
        lam[line[1]] = line[2]
        return True, lam
    return (False, None) if line[0] - slack > threshold else None


@dataclass
class _Polytope:
    vertices: list[np.ndarray]  # float vectors
    exact: list[list[Fraction]]  # Fraction vectors (exact vertices)
    rho: float
    r: Fraction  # the rational scaling used in the exact check
    closed: bool
    records: Hints = field(default_factory=dict)  # (vertex, i) -> float coefficients over vertices[:len]
    tol: float = 1e-10  # a growth test passes where the gauge is <= 1 + tol
    # the growth tests _gauge_plane decided: (vertex, i) -> (vertices then, image, inside)
    predicted: dict[tuple[int, int], tuple[int, np.ndarray, bool]] = field(default_factory=dict)


def _lp_records(poly: _Polytope) -> Hints | None:
    """The records of the LP growth of ``poly``: its LPs solved where :func:`_gauge_plane` decided,
    on the vertices of that moment (the same inputs, so the same solutions); ``None`` if an LP
    decides otherwise (then the LP growth would give other vertices)."""
    records = dict(poly.records)
    for key, (count, w, inside) in poly.predicted.items():
        val, lam = _gauge_lp(np.array(poly.vertices[:count]).T, w)
        if (val <= 1 + poly.tol) != inside:
            return None
        if inside:
            records[key] = lam
    return records


def _rational_vector(v: np.ndarray, bits: int = 60) -> list[Fraction]:
    return [Fraction(round(float(x) * 2**bits), 2**bits) for x in v]


def invariant_polytope(
    mats: list[RationalMatrix],
    word: tuple[int, ...],
    *,
    max_vertices: int = 200,
    tol: float = 1e-10,
    exact_rho: Fraction | None = None,
    exact_lead: Any = None,
    extra_words: Iterable[tuple[tuple[int, ...], Any]] = (),
    predict: bool = False,
) -> _Polytope | None:
    """Grow ``absconv(V)`` from the leading eigenvector of ``T_w`` (Guglielmi--Protasov).

    ``V`` starts as ``{v}``, ``v`` the real leading eigenvector of ``T_w`` (max-norm 1); each new vertex
    ``u`` contributes ``T_i u / rho`` (``rho = rho(T_w)^(1/|w|)``) for every ``i`` unless its gauge
    (LP: ``min sum |lam|`` with ``V lam = T_i u / rho``) is ``<= 1 + tol``.  If the polytope closes but
    ``V`` spans only an invariant subspace, small coordinate vectors completing a basis are added and
    the growth resumes (the quotient family must then have a smaller JSR).  Returns ``None`` when the
    leading eigenvalue is not real and simple in modulus (complex polytopes are not implemented).

    With ``exact_rho`` (rational ``rho``) and a rational leading eigenvalue ``exact_lead`` of ``T_w``,
    the vertices are kept exact (``v`` from the rational null space, images ``T_i u / rho`` exact), so
    :func:`verify_invariant_polytope` can prove ``JSR = rho`` with no slack.

    ``extra_words``: further products with the same ``rho`` (``(word, exact_lead or None)``); their
    leading eigenvectors are initial vertices too, as in Guglielmi--Protasov for several s.m.p.

    ``predict``: for ``2 x 2`` matrices, decide the growth tests by :func:`_gauge_plane` where it can
    (the LP's decisions: the same vertices) and by the LP elsewhere; the recorded coefficients are
    then not the LP's, which changes nothing where :func:`verify_invariant_polytope` proves ``rho``
    exact (:func:`jsr_bounds` keeps such a polytope only then).

    Examples
    --------
    >>> t0 = [[Fraction(1), Fraction(1)], [Fraction(0), Fraction(1)]]
    >>> t1 = [[Fraction(1), Fraction(0)], [Fraction(1), Fraction(1)]]
    >>> poly = invariant_polytope([t0, t1], (0, 1))
    >>> poly.closed, len(poly.vertices)
    (True, 5)
    >>> invariant_polytope([[[Fraction(0), Fraction(-1)], [Fraction(1), Fraction(0)]]], (0,)) is None  # complex
    True
    """
    fl = _floats(mats)
    width = fl[0].shape[0]
    n = len(word)
    prod = _product(fl, word)
    vals, vecs = np.linalg.eig(prod)
    order = np.argsort(-np.abs(vals))
    lead = vals[order[0]]
    rho_n = abs(lead)
    if rho_n == 0:
        return None
    if abs(lead.imag) > 1e-12 * rho_n or (
        len(vals) > 1
        and abs(abs(vals[order[1]]) - rho_n) <= 1e-9 * rho_n
        and abs(vals[order[1]] - lead) > 1e-9 * rho_n
    ):
        return None
    rho = rho_n ** (1.0 / n)
    v = np.real(vecs[:, order[0]])
    v = v / np.max(np.abs(v))
    v_exact = (
        _exact_eigenvector(mats, word, exact_lead)
        if exact_rho is not None and exact_lead is not None
        else None
    )
    exact_mode = v_exact is not None
    if v_exact is not None:
        v = np.array([float(x) for x in v_exact])
    r = exact_rho if exact_mode and exact_rho is not None else Fraction(rho)
    poly = _Polytope([v], [v_exact if v_exact is not None else _rational_vector(v)], rho, r, False, tol=tol)
    for other, other_lead in extra_words:
        ovals, ovecs = np.linalg.eig(_product(fl, other))
        top = int(np.argmax(np.abs(ovals)))
        if abs(ovals[top].imag) > 1e-12 * abs(ovals[top]):
            continue
        u = np.real(ovecs[:, top])
        u = u / np.max(np.abs(u))
        u_exact = None
        if (
            exact_mode
            and exact_rho is not None
            and other_lead is not None
            and abs(other_lead) == exact_rho ** len(other)
        ):
            u_exact = _exact_eigenvector(mats, other, other_lead)
        if u_exact is not None:
            u = np.array([float(x) for x in u_exact])
        poly.vertices.append(u)
        poly.exact.append(u_exact if u_exact is not None else _rational_vector(u))

    plane = predict and width == 2

    def grow(frontier: list[int]) -> bool:
        while frontier:
            new_frontier = []
            for vi in frontier:
                for i, t in enumerate(fl):
                    w = t @ poly.vertices[vi] / rho
                    decided = _gauge_plane(poly.vertices, w, 1 + tol) if plane else None
                    if decided is None:
                        val, lam = _gauge_lp(np.array(poly.vertices).T, w)
                        decided = val <= 1 + tol, lam
                    else:
                        poly.predicted[(vi, i)] = (len(poly.vertices), w, decided[0])
                    if decided[0]:
                        poly.records[(vi, i)] = decided[1]
                        continue
                    if len(poly.vertices) >= max_vertices:
                        return False
                    poly.vertices.append(w)
                    if exact_mode:
                        poly.exact.append(
                            [
                                sum((mats[i][a][b] * poly.exact[vi][b] for b in range(width)), Fraction(0))
                                / r
                                for a in range(width)
                            ]
                        )
                    else:
                        poly.exact.append(_rational_vector(w))
                    poly.records[(vi, i)] = ("vertex", len(poly.vertices) - 1)
                    new_frontier.append(len(poly.vertices) - 1)
            frontier = new_frontier
        return True

    closed = grow(list(range(len(poly.vertices))))
    if closed:
        rank = np.linalg.matrix_rank(np.array(poly.vertices).T, tol=1e-9)
        if rank < width:
            extra = []
            basis = np.array(poly.vertices).T
            for j in range(width):
                e = np.zeros(width)
                e[j] = 1.0
                trial = np.hstack([basis, e[:, None]])
                if np.linalg.matrix_rank(trial, tol=1e-9) > np.linalg.matrix_rank(basis, tol=1e-9):
                    basis = trial
                    scale = Fraction(1, 1000)
                    poly.vertices.append(e * float(scale))
                    poly.exact.append([scale if a == j else Fraction(0) for a in range(width)])
                    extra.append(len(poly.vertices) - 1)
            closed = grow(extra)
    poly.closed = closed
    return poly


def _exact_eigenvector(
    mats: list[RationalMatrix], word: tuple[int, ...], lead: Fraction
) -> list[Fraction] | None:
    from flint import fmpq, fmpq_mat

    mq = _fmpq_mats(mats)
    prod = mq[word[0]]
    for e in word[1:]:
        prod = prod * mq[e]
    width = prod.nrows()
    shifted = prod - fmpq_mat(
        [
            [fmpq(lead.numerator, lead.denominator) if i == j else 0 for j in range(width)]
            for i in range(width)
        ]
    )
    rref, rank = shifted.rref()
    if rank != width - 1:
        return None
    pivots = []
    row = 0
    for col in range(width):
        if row < rank and rref[row, col] != 0:
            pivots.append(col)
            row += 1
    free = next(c for c in range(width) if c not in pivots)
    vec = [Fraction(0)] * width
    vec[free] = Fraction(1)
    for row, col in enumerate(pivots):
        vec[col] = -_to_fraction(rref[row, free])
    top = max(abs(x) for x in vec)
    return [x / top for x in vec]


@dataclass(frozen=True)
class PolytopeCheck:
    """Exact result of :func:`verify_invariant_polytope`: ``T_i v / r`` lies in ``factor * absconv(V)``
    for every vertex and matrix; ``spans`` -- ``V`` spans the whole space (so the gauge is a norm).
    ``invariant`` means ``spans and factor <= 1``; the proven bound is ``JSR <= r * factor``."""

    spans: bool
    factor: Fraction | None
    r: Fraction

    @property
    def invariant(self) -> bool:
        return self.spans and self.factor is not None and self.factor <= 1

    @property
    def bound(self) -> Fraction | None:
        return None if not self.spans or self.factor is None else self.r * max(self.factor, Fraction(0))


def _exact_coefficients(columns: list[list[fmpq]], w: list[fmpq]) -> list[fmpq] | None:
    """Exact ``mu`` with ``sum mu_j columns[j] = w`` (rref: where the columns are dependent, those
    without a pivot get 0), or ``None`` if ``w`` is not in their span.  In the plane, one nonzero
    column or two independent ones have one solution, found by Cramer's rule (the same rationals)."""
    from flint import fmpq, fmpq_mat

    width = len(w)
    q = len(columns)
    if width == 2 and q == 2:
        (a0, a1), (b0, b1) = columns
        det = a0 * b1 - b0 * a1
        if det != 0:
            return [(w[0] * b1 - w[1] * b0) / det, (a0 * w[1] - a1 * w[0]) / det]
    elif width == 2 and q == 1:
        a0, a1 = columns[0]
        if a0 != 0 or a1 != 0:
            if a0 * w[1] - a1 * w[0] != 0:
                return None
            return [w[0] / a0 if a0 != 0 else w[1] / a1]
    aug = fmpq_mat(width, q + 1, [x for i in range(width) for x in [col[i] for col in columns] + [w[i]]])
    rref, rank = aug.rref()
    mu = [fmpq(0)] * q
    row = 0
    for col in range(q + 1):
        if row < rank and rref[row, col] != 0:
            if col == q:
                return None
            mu[col] = rref[row, q]
            row += 1
    return mu


def _l1(mu: list[fmpq]) -> fmpq:
    from flint import fmpq

    total = fmpq(0)
    for x in mu:
        total += abs(x)
    return total


def _support(lam: np.ndarray | None, count: int) -> list[int]:
    """The indices of ``lam``'s nonzero entries (relative to its largest), largest first
    (``np.argsort`` of ``-|lam|`` padded with zeros to ``count``: its order for ties)."""
    if lam is None:
        return []
    mags = np.abs(np.concatenate([lam, np.zeros(count - len(lam))]))
    if not len(mags):
        return []
    order = np.argsort(-mags)
    kept: list[int] = order[mags[order] > 1e-12 * np.max(mags)].tolist()
    return kept


def _representation_l1(verts: list[list[fmpq]], order: list[int], w: list[fmpq]) -> fmpq | None:
    """``sum |mu_j|`` of the exact coefficients of ``w`` over the vertices ``order`` (completed by
    others if needed), or ``None`` if ``w`` is not in the span of all vertices."""
    chosen = list(order)
    taken = set(chosen)
    rest = [j for j in range(len(verts)) if j not in taken]
    rest.reverse()  # popped from the end: in index order
    while True:
        coeffs = _exact_coefficients([verts[j] for j in chosen], w) if chosen else None
        if coeffs is not None:
            return _l1(coeffs)
        if not rest:
            return None
        chosen.append(rest.pop())


def verify_invariant_polytope(
    mats: list[RationalMatrix], vertices: list[list[Fraction]], r: Fraction, hints: Any = None
) -> PolytopeCheck:
    """Prove with exact rationals that ``T_i (absconv V) subset r s absconv(V)`` and return ``s``.

    For each vertex ``v`` and matrix ``T_i``, ``w = T_i v / r`` is written exactly as
    ``sum mu_j v_j`` -- on the support of a floating-point LP solution (``hints[(v, i)]`` or a new
    LP), completed by further vertices until ``w`` is in their span -- and ``s = max sum |mu_j|``.
    Any such representation bounds the gauge from above, so ``JSR <= r s`` is rigorous whenever
    ``V`` spans the space.  ``s <= 1`` at ``r = rho(T_w)^(1/|w|)`` proves ``JSR = r``.

    Examples
    --------
    >>> t = [[[Fraction(1, 2), Fraction(1, 2)], [Fraction(0), Fraction(1)]]]
    >>> V = [[Fraction(1), Fraction(1)], [Fraction(1), Fraction(-1)]]
    >>> chk = verify_invariant_polytope(t, V, Fraction(1))
    >>> chk.invariant, chk.factor
    (True, Fraction(1, 1))
    >>> verify_invariant_polytope(t, V, Fraction(9, 10)).invariant     # too small a radius
    False
    """
    from flint import fmpq, fmpq_mat

    r = Fraction(r)
    width = len(mats[0])
    exact_vertices = [[Fraction(x) for x in v] for v in vertices]
    # exact rational arithmetic in python-flint: the same rationals as with Fraction, faster
    verts = [[fmpq(x.numerator, x.denominator) for x in v] for v in exact_vertices]
    count = len(verts)
    spans = fmpq_mat(width, count, [verts[j][i] for i in range(width) for j in range(count)]).rank() == width
    mats_q = _fmpq_mats(mats)
    r_q = fmpq(r.numerator, r.denominator)
    hints = hints or {}
    worst = fmpq(0)
    for vi, v in enumerate(verts):
        column = fmpq_mat(width, 1, v)
        for i, t in enumerate(mats_q):
            image = t * column / r_q
            w = [image[a, 0] for a in range(width)]
            hint = hints.get((vi, i))
            candidates = []
            if isinstance(hint, tuple) and hint[0] == "vertex":
                candidates.append([hint[1]])
            else:
                candidates.append(_support(hint, len(verts)))
            best_l1 = None
            for attempt in range(2):
                for order in candidates:
                    l1 = _representation_l1(verts, order, w)
                    if l1 is not None and (best_l1 is None or l1 < best_l1):
                        best_l1 = l1
                if best_l1 is not None and best_l1 <= 1:
                    break
                if attempt == 0:  # a fresh LP against all vertices
                    fl_vertices = np.array([[float(x) for x in v] for v in exact_vertices]).T
                    _, lam = _gauge_lp(fl_vertices, np.array([float(_to_fraction(x)) for x in w]))
                    candidates = [_support(lam, len(verts))]
            if best_l1 is None:
                return PolytopeCheck(spans, None, r)
            worst = max(worst, best_l1)
    return PolytopeCheck(spans, _to_fraction(worst), r)


# ----------------------------------------------------------------------------- driver
@dataclass(frozen=True)
class JSRBounds:
    """Proven bounds ``lower <= JSR <= upper`` of a matrix family (``*_q``: the exact rationals)."""

    lower: float
    upper: float
    lower_q: Fraction
    upper_q: Fraction
    exact: Fraction | None
    product: tuple[int, ...]
    polytope_size: int
    closed: bool
    method: str
    seconds: float


def jsr_bounds(
    mats: list[RationalMatrix], *, max_length: int = 8, max_vertices: int = 200, norm_length: int = 5
) -> JSRBounds:
    """Bounds of ``JSR(T_0, ..., T_(m-1))`` for exact rational matrices (lists of lists of Fractions).

    0. ``1 x 1`` matrices (three-tap ``d_k`` for ``m = 3``): ``JSR = max |t_i|`` exactly (method ``"scalar"``);
    1. candidate: the spectrum-maximising Lyndon word of length ``<= max_length`` (lower bound);
    2. invariant polytope from its leading eigenvector, verified exactly (upper bound; ``exact``
       when it closes at a rational ``rho`` with no slack);
    3. otherwise (or if tighter) norms of products of length ``<= norm_length``.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> mats, k = difference_matrices(alshammari_rules(0), 1)   # R_D (4-point), first differences
    >>> b = jsr_bounds(mats, max_length=4)
    >>> b.method, b.exact, b.product, b.closed          # proven: JSR = 11/27, attained by T_1
    ('polytope', Fraction(11, 27), (1,), True)
    """
    for name, value, low in (
        ("max_length", max_length, 1),
        ("max_vertices", max_vertices, 1),
        ("norm_length", norm_length, 1),
    ):
        if isinstance(value, bool) or not isinstance(value, int) or value < low:
            raise SubdivError(f"{name}={value!r} is invalid: use an integer >= {low}")
    start = time.perf_counter()
    fl = _floats(mats)
    mq = _fmpq_mats(mats)
    if all(not np.any(t) for t in fl):
        z = Fraction(0)
        return JSRBounds(0.0, 0.0, z, z, z, (0,), 0, True, "zero", time.perf_counter() - start)
    if fl[0].shape == (1, 1):  # scalars: ||T_w|| = prod |t| <= rho^n with rho = max |t_i|, attained by T_i
        top = max(range(len(mats)), key=lambda i: (abs(mats[i][0][0]), -i))
        rho = abs(mats[top][0][0])
        return JSRBounds(
            float(rho), float(rho), rho, rho, rho, (top,), 1, True, "scalar", time.perf_counter() - start
        )
    _, word, near = _spectral_search(fl, max_length)
    lower_q, exact_rho, lead = _rigorous_rho(mq, word)
    extra = [(w, _rigorous_rho(mq, w)[2] if exact_rho is not None else None) for w in near]
    upper_q, method, size, closed, exact = None, "norms", 0, False, None

    def grown(predict: bool) -> tuple[_Polytope | None, PolytopeCheck | None]:
        poly = invariant_polytope(
            mats,
            word,
            max_vertices=max_vertices,
            exact_rho=exact_rho,
            exact_lead=lead,
            extra_words=extra,
            predict=predict,
        )
        return poly, None if poly is None else verify_invariant_polytope(
            mats, poly.exact, poly.r, hints=poly.records
        )

    # Where the polytope may prove rho exact, its 2 x 2 growth tests are decided without LPs
    # (_gauge_plane: the LP's decisions, so the same vertices).  That polytope is kept as it is only
    # if the exact proof succeeds -- then the bound is rho itself, whatever guided the proof.  Else
    # the proof is redone with the LP growth's records -- those LPs solved now (_lp_records) --
    # whose solutions guide it and so decide the bound, or, should an LP decide otherwise, the
    # polytope is grown again with the LPs.
    predict = exact_rho is not None and fl[0].shape == (2, 2)
    poly, check = grown(predict)
    if (
        predict
        and poly is not None
        and not (poly.closed and check is not None and check.invariant and check.r == exact_rho)
    ):
        records = _lp_records(poly)
        if records is None:
            poly, check = grown(False)
        else:
            poly.records = records
            check = verify_invariant_polytope(mats, poly.exact, poly.r, hints=records)
    if poly is not None and check is not None:
        size = len(poly.vertices)
        closed = poly.closed
        if check.bound is not None:
            upper_q = check.bound
            method = "polytope" if closed else "polytope (not closed)"
            if closed and exact_rho is not None and check.invariant and check.r == exact_rho:
                exact, upper_q = exact_rho, exact_rho
    if exact is None:
        nb, _ = norm_upper(mats, norm_length)
        if upper_q is None or nb < upper_q:
            upper_q, method = nb, "norms"
    assert lower_q is not None and upper_q is not None  # set above on every path (for the type checker)
    if exact is None:  # keep proven bounds short: outward rounding to 2^-64
        lower_q, upper_q = _round(lower_q, math.floor), _round(upper_q, math.ceil)
    if upper_q < lower_q:  # impossible for proven bounds; guard against a bug, never hide it
        raise AssertionError(f"proven upper bound {upper_q} below lower bound {lower_q}")
    return JSRBounds(
        float(lower_q),
        float(upper_q),
        lower_q,
        upper_q,
        exact,
        word,
        size,
        closed,
        method,
        time.perf_counter() - start,
    )


def _round(q: Fraction, direction: Callable[[Fraction], int]) -> Fraction:
    if q.denominator <= 2**64:
        return q
    return Fraction(direction(q * 2**64), 2**64)


@dataclass(frozen=True)
class Regularity:
    """Hölder regularity ``alpha_lower <= alpha <= alpha_upper`` of a mask (``alpha = k - log_m JSR``).

    ``lower``/``upper`` bound the JSR of ``T_eps(d_k)``; ``exact`` is e.g. ``"3 - log_3(5/3)"`` (with
    ``alpha_exact`` its float) only when proven; ``product`` the spectrum-maximising word.
    """

    lower: float
    upper: float
    exact: str | None
    product: tuple[int, ...]
    polytope_size: int
    seconds: float
    alpha_lower: float
    alpha_upper: float
    method: str
    k: int
    arity: int
    closed: bool
    lower_q: Fraction
    upper_q: Fraction
    alpha_exact: float | None = None
    factor_power: int | None = None

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready form (exact rationals as text)."""
        return {
            "alpha_lower": self.alpha_lower,
            "alpha_upper": self.alpha_upper,
            "exact": self.exact,
            "alpha_exact": self.alpha_exact,
            "jsr_lower": self.lower,
            "jsr_upper": self.upper,
            "jsr_lower_exact": format_rational(self.lower_q),
            "jsr_upper_exact": format_rational(self.upper_q),
            "k": self.k,
            "arity": self.arity,
            "product": list(self.product),
            "polytope_size": self.polytope_size,
            "closed": self.closed,
            "method": self.method,
            "factor_power": self.factor_power,
            "seconds": round(self.seconds, 4),
        }


def _alpha(k: int, m: int, jsr: float) -> float:
    return math.inf if jsr <= 0 else k - math.log(jsr) / math.log(m)


def regularity_bounds(
    mask: Mask, *, k: int | None = None, max_length: int = 8, max_vertices: int = 200, norm_length: int = 5
) -> Regularity:
    """Bounds of the Hölder exponent of the limit of ``S_a`` from ``T_eps(d_k)`` (module docstring).

    Examples
    --------
    >>> from subdiv.families import bspline, alshammari_rules
    >>> r = regularity_bounds(bspline(3))                 # cubic B-spline: alpha = 3 exactly
    >>> r.exact, r.alpha_lower, r.alpha_upper
    ('3 - log_3(1)', 3.0, 3.0)
    >>> regularity_bounds(alshammari_rules("2/3")).exact   # d_3 = (2/9, 5/9, 2/9): 1x1 matrices
    '3 - log_3(5/9)'
    """
    mats, k = difference_matrices(mask, k)
    b = jsr_bounds(mats, max_length=max_length, max_vertices=max_vertices, norm_length=norm_length)
    m = mask.arity
    exact = None if b.exact is None else f"{k} - log_{m}({format_rational(b.exact)})"
    return Regularity(
        b.lower,
        b.upper,
        exact,
        b.product,
        b.polytope_size,
        b.seconds,
        _alpha(k, m, b.upper),
        _alpha(k, m, b.lower),
        b.method,
        k,
        m,
        b.closed,
        b.lower_q,
        b.upper_q,
        None if b.exact is None else _alpha(k, m, float(b.exact)),
        mask.factor_power(),
    )


def holder_regularity(mask: Mask, **kwargs: Any) -> Regularity:
    """Alias of :func:`regularity_bounds` (a shorter name).

    Examples
    --------
    >>> from subdiv.families import a_gamma_n_symbol
    >>> holder_regularity(a_gamma_n_symbol("1/2", 3)).exact     # alpha = N - log_3(max(gamma, 3 - 2 gamma))
    '2 - log_3(2/3)'
    """
    return regularity_bounds(mask, **kwargs)


def smoothness_decision(reg: Regularity, k: int, factor_power: int | None = None) -> bool | None:
    """``True`` if ``C^k`` is proven (``upper < m^(K-k)``, ``K`` the difference order used), ``False``
    if excluded (``lower >= m^(K-k)`` or ``k >= factor_power``, default ``reg.factor_power``), ``None``
    if the bounds straddle it.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> r = regularity_bounds(bspline(3))
    >>> [smoothness_decision(r, k) for k in range(4)]
    [True, True, True, False]
    """
    if factor_power is None:
        factor_power = reg.factor_power
    if factor_power is None:
        raise SubdivError("smoothness_decision needs the factor power of the mask")
    if k >= factor_power:
        return False
    if k > reg.k:
        raise SubdivError(f"k={k} exceeds the difference order {reg.k} of these bounds")
    threshold = Fraction(reg.arity) ** (reg.k - k)
    if reg.upper_q < threshold:
        return True
    if reg.lower_q >= threshold:
        return False
    return None
