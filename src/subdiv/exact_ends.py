r"""Exact ends of the smoothness ranges :math:`\{p : \alpha(p) > k\}` of a one-parameter family.

Setting (Alshammari Theorem 4; Pitolli Sect. 5).  For a family whose mask coefficients are affine
in the parameter :math:`p` (``R_A(psi0)``, ``a_{gamma,N}``, the 4-point scheme (5.5)) the matrices
:math:`T_\varepsilon(d_K)(p) = A_\varepsilon + p B_\varepsilon` of the difference scheme
(:func:`subdiv.regularity.difference_matrices`, generic window) are affine in :math:`p`.  On a piece
of the parameter line the joint spectral radius is attained by a fixed product
:math:`T_w`, :math:`|w| = L` (often :math:`L = 1`), so an end of the ``C^k`` range solves
:math:`\rho(T_w(p)) = m^{(K-k)L}`, i.e. (for a real leading eigenvalue)

.. math::

    P_\pm(p) = \det\bigl(T_w(p) \mp m^{(K-k)L} I\bigr) = 0,

a polynomial equation with rational coefficients of degree :math:`\le L \cdot W`.  Its real roots are
isolated exactly (factorisation over :math:`\mathbb{Q}` with python-flint, Sturm sequences and exact
bisection), and every candidate end is then *proven* on both sides with the exact rational JSR
bounds of :func:`subdiv.regularity.regularity_bounds` at rational points (``C^k`` proven just
inside, excluded at -- or just beyond -- the root).

Contents

- :class:`AlgebraicNumber` -- a real algebraic number: minimal polynomial over :math:`\mathbb{Q}` and
  an isolating rational interval (degenerate for a rational number); exact text and 15-digit decimal.
- :func:`real_roots` -- the real roots of a rational polynomial in an interval, exactly isolated.
- :func:`affine_matrices` -- :math:`A_\varepsilon, B_\varepsilon` from three parameter values (checked).
- :func:`threshold_polynomial` -- :math:`P_\pm` of a word by exact interpolation.
- :func:`solve_end` -- the end of a ``C^k`` run between a proven and an unproven parameter.
- :func:`decide` -- ``C^k`` proven, excluded or undecided at one parameter, with its proof text.
- :func:`bounds_at`, :func:`mask_at` -- the mask and its regularity bounds at a parameter, once per
  builder, parameter and process.

Scalar families (``1 x 1`` matrices, three-tap ``d_K``: ``R_A`` and ``a_{gamma,N}``) have
:math:`\operatorname{JSR}(p) = \max_\varepsilon |t_\varepsilon(p)|` identically, so the closed form holds
on the whole parameter line and the end is exact without any gap (``closed_form = "identity"``).
Otherwise the closed form is checked by the two proofs at the sides (``closed_form = "sides"``):
the end lies between the proven-inside point and the root, a gap below ``1e-12``.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass
from decimal import Decimal, localcontext
from fractions import Fraction
from typing import Any

from .errors import SubdivError
from .mask import Mask
from .rational import format_rational
from .regularity import Regularity, difference_matrices, regularity_bounds, smoothness_decision

__all__ = [
    "AlgebraicNumber",
    "real_roots",
    "affine_matrices",
    "generic_samples",
    "threshold_polynomial",
    "solve_end",
    "decide",
    "bounds_at",
    "mask_at",
    "poly_text",
]


def _fq(x: Fraction) -> Any:
    from flint import fmpq

    return fmpq(x.numerator, x.denominator)


def _fr(q: Any) -> Fraction:
    return Fraction(int(q.p), int(q.q))


def poly_text(poly: Any, var: str = "x") -> str:
    """A rational polynomial as primitive integer text, highest power first.

    Examples
    --------
    >>> from flint import fmpq_poly
    >>> poly_text(fmpq_poly([-5, 7]), "psi0")
    '7*psi0 - 5'
    >>> poly_text(fmpq_poly([-2, 0, 1]))
    'x^2 - 2'
    """
    coeffs = [_fr(c) for c in poly.coeffs()]
    den = 1
    for c in coeffs:
        den = den * c.denominator // _gcd(den, c.denominator)
    ints = [int(c * den) for c in coeffs]
    g = 0
    for n in ints:
        g = _gcd(g, abs(n))
    ints = [n // (g or 1) for n in ints]
    if ints and ints[-1] < 0:
        ints = [-n for n in ints]
    terms = []
    for power in range(len(ints) - 1, -1, -1):
        coef = ints[power]
        if coef == 0:
            continue
        mono = "" if power == 0 else var if power == 1 else f"{var}^{power}"
        mag = abs(coef)
        body = str(mag) if not mono else (mono if mag == 1 else f"{mag}*{mono}")
        sign = "-" if coef < 0 else "+"
        terms.append((sign, body))
    if not terms:
        return "0"
    first = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    return " ".join([first] + [f"{s} {b}" for s, b in terms[1:]])


def _gcd(a: int, b: int) -> int:
    while b:
        a, b = b, a % b
    return abs(a)


def _sturm(poly: Any) -> list[Any]:
    seq = [poly, poly.derivative()]
    while not seq[-1].is_zero() and seq[-1].degree() > 0:
        _, r = divmod(seq[-2], seq[-1])
        if r.is_zero():
            break
        seq.append(-r)
    return seq


def _variations(seq: list[Any], x: Fraction) -> int:
    q = _fq(x)
    signs = [v for v in (_fr(p(q)) for p in seq) if v != 0]
    return sum(1 for a, b in zip(signs, signs[1:]) if (a < 0) != (b < 0))


def _sign(poly: Any, x: Fraction) -> int:
    v = _fr(poly(_fq(x)))
    return (v > 0) - (v < 0)


@dataclass(frozen=True)
class AlgebraicNumber:
    """A real algebraic number: ``poly`` (irreducible over Q, a python-flint ``fmpq_poly``) has exactly one
    root in ``[lo, hi]`` (``lo == hi`` for a rational number, ``poly`` then linear).

    Examples
    --------
    >>> from flint import fmpq_poly
    >>> r = real_roots(fmpq_poly([-2, 0, 1]), Fraction(0), Fraction(2))[0]
    >>> r.text("x"), r.decimal()
    ('root of x^2 - 2 in [1.41421356237309, 1.41421356237310]', '1.41421356237310')
    >>> real_roots(fmpq_poly([-5, 7]), Fraction(0), Fraction(1))[0].text()
    '5/7'
    """

    poly: object
    lo: Fraction
    hi: Fraction

    @property
    def rational(self) -> Fraction | None:
        """The value if rational, else ``None``."""
        return self.lo if self.lo == self.hi else None

    def narrowed(self, width: Fraction) -> AlgebraicNumber:
        """The same number with an isolating interval of width ``<= width`` (exact bisection on the sign)."""
        lo, hi = self.lo, self.hi
        if lo == hi:
            return self
        slo = _sign(self.poly, lo)
        while hi - lo > width:
            mid = (lo + hi) / 2
            s = _sign(self.poly, mid)
            if s == 0:  # an irreducible poly of degree >= 2 has no rational root
                return AlgebraicNumber(self.poly, mid, mid)
            if s == slo:
                lo = mid
            else:
                hi = mid
        return AlgebraicNumber(self.poly, lo, hi)

    def decimal(self, digits: int = 15) -> str:
        """The value to ``digits`` significant digits (exact for a rational, from a narrowed interval otherwise)."""
        width = Fraction(1, 10 ** (digits + 6)) * max(Fraction(1), abs(self.lo))
        num = self.narrowed(width)
        value = num.rational if num.rational is not None else (num.lo + num.hi) / 2
        with localcontext() as ctx:
            ctx.prec = digits
            d = Decimal(value.numerator) / Decimal(value.denominator)
        return (
            format(d, f".{digits - 1}e")
            if d != 0 and (abs(d) >= 10**digits or abs(d) < Decimal("1e-5"))
            else _fixed(d, digits)
        )

    def text(self, var: str = "x") -> str:
        """``"p/q"``, or ``"root of <poly> in [a, b]"`` with ``a, b`` 15-digit decimals bracketing the root."""
        if self.rational is not None:
            return format_rational(self.rational)
        lo, hi = self.interval_text()
        return f"root of {poly_text(self.poly, var)} in [{lo}, {hi}]"

    def interval_text(self, digits: int = 15) -> tuple[str, str]:
        """Decimal ends (rounded outward) of an isolating interval narrower than ``10^-(digits-1)``."""
        num = self.narrowed(Fraction(1, 10 ** (digits + 1)) * max(Fraction(1), abs(self.lo)))
        with localcontext() as ctx:
            ctx.prec = digits
            ctx.rounding = "ROUND_FLOOR"
            a = Decimal(num.lo.numerator) / Decimal(num.lo.denominator)
            ctx.rounding = "ROUND_CEILING"
            b = Decimal(num.hi.numerator) / Decimal(num.hi.denominator)
        return _fixed(a, digits), _fixed(b, digits)

    def as_dict(self, var: str = "x") -> dict[str, Any]:
        """JSON form: ``exact`` text, ``decimal``, ``polynomial`` (in ``var``), ``interval`` (exact rationals)."""
        return {
            "exact": self.text(var),
            "decimal": self.decimal(),
            "polynomial": poly_text(self.poly, var),
            "interval": [format_rational(self.lo), format_rational(self.hi)],
            "form": "rational" if self.rational is not None else "algebraic",
        }

    def __lt__(self, other: AlgebraicNumber) -> bool:
        return self.hi < other.lo or (self.hi == other.hi and self.lo < other.lo)


def _fixed(d: Decimal, digits: int) -> str:
    if d == 0:
        return "0"
    exp = d.adjusted()
    return f"{d:.{max(0, digits - 1 - exp)}f}"


def real_roots(poly: Any, lo: Fraction, hi: Fraction) -> list[AlgebraicNumber]:
    """The distinct real roots of a rational polynomial in ``[lo, hi]``, increasing, exactly isolated.

    Examples
    --------
    >>> from flint import fmpq_poly
    >>> [r.text() for r in real_roots(fmpq_poly([0, -1, 0, 1]), Fraction(-2), Fraction(1))]   # x^3 - x
    ['-1', '0', '1']
    """
    from flint import fmpq_poly

    if poly.is_zero():
        raise SubdivError("real_roots: the zero polynomial has every number as a root")
    out: list[AlgebraicNumber] = []
    for fac, _ in poly.factor()[1]:
        fac = fmpq_poly(fac)
        if fac.degree() == 1:
            root = _fr(-fac.coeffs()[0] / fac.coeffs()[1])
            if lo <= root <= hi:
                out.append(AlgebraicNumber(fac, root, root))
            continue
        seq = _sturm(fac)
        stack = [(lo, hi)]
        while stack:
            a, b = stack.pop()
            count = _variations(seq, a) - _variations(seq, b)  # roots in (a, b]
            if count == 0:
                continue
            if count == 1:
                out.append(AlgebraicNumber(fac, a, b))
                continue
            mid = (a + b) / 2
            stack += [(a, mid), (mid, b)]
    return sorted(out)


def affine_matrices(
    build: Callable[[Fraction], Mask], K: int, samples: tuple[Fraction, Fraction, Fraction]
) -> tuple[list[Any], list[Any]]:
    """``(A, B)``: ``T_eps(d_K)(p) = A_eps + p B_eps`` (python-flint ``fmpq_mat``), read off two parameter values
    and checked at a third (all three must share the mask's support and factor power ``>= K + 1``).

    Raises
    ------
    SubdivError
        If the supports differ or the matrices are not affine in ``p``.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> A, B = affine_matrices(alshammari_rules, 3, (Fraction(1, 3), Fraction(1, 2), Fraction(2, 3)))
    >>> [str(b[0, 0]) for b in B], [str(a[0, 0]) for a in A]       # d_3 = (7p-4, 11-14p, 7p-4)/3
    (['7/3', '-14/3', '7/3'], ['-4/3', '11/3', '-4/3'])
    """
    from flint import fmpq, fmpq_mat

    masks = [build(p) for p in samples]
    if len({m.support for m in masks}) != 1:
        raise SubdivError(f"affine_matrices: samples {[str(p) for p in samples]} have different supports")
    mats = []
    for m in masks:
        t, _ = difference_matrices(m, K)
        mats.append([fmpq_mat([[_fq(x) for x in row] for row in e]) for e in t])
    p0, p1, p2 = (fmpq(p.numerator, p.denominator) for p in samples)
    B = [(b - a) / (p1 - p0) for a, b in zip(mats[0], mats[1])]
    A = [a - b * p0 for a, b in zip(mats[0], B)]
    if any(a + b * p2 != c for a, b, c in zip(A, B, mats[2])):
        raise SubdivError("affine_matrices: the difference matrices are not affine in the parameter")
    return A, B


def generic_samples(
    build: Callable[[Fraction], Mask], candidates: list[Fraction]
) -> tuple[Fraction, Fraction, Fraction] | None:
    """Three of ``candidates`` whose masks share the most common support (generic parameters: the
    special ones, where end coefficients vanish, are finitely many), or None.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> [str(p) for p in generic_samples(alshammari_rules, [Fraction(4, 7), Fraction(0), Fraction(1), Fraction(2)])]
    ['0', '1', '2']
    """
    supports = [build(p).support for p in candidates]
    best = max(set(supports), key=lambda s: (supports.count(s), s)) if supports else None
    chosen = [p for p, s in zip(candidates, supports) if s == best][:3]
    return (chosen[0], chosen[1], chosen[2]) if len(chosen) == 3 else None


def threshold_polynomial(A: list[Any], B: list[Any], word: tuple[int, ...], target: Fraction) -> Any:
    """``det(T_w(p) - target I)`` as an ``fmpq_poly`` in ``p`` (exact Newton interpolation, degree ``<= |w| W``).

    Examples
    --------
    >>> from flint import fmpq_mat
    >>> A, B = [fmpq_mat([[-4]])], [fmpq_mat([[7]])]
    >>> poly_text(threshold_polynomial(A, B, (0,), Fraction(3)), "p")   # 7p - 4 - 3
    'p - 1'
    """
    from flint import fmpq, fmpq_mat, fmpq_poly

    width = A[0].nrows()
    degree = len(word) * width
    xs = [fmpq(j) for j in range(degree + 1)]
    tq = _fq(Fraction(target))
    eye = fmpq_mat([[tq if i == j else 0 for j in range(width)] for i in range(width)])

    def value(x: Any) -> Any:
        prod = A[word[0]] + B[word[0]] * x
        for e in word[1:]:
            prod = prod * (A[e] + B[e] * x)
        return (prod - eye).det()

    ys = [value(x) for x in xs]
    # Newton divided differences
    coef = list(ys)
    for j in range(1, len(xs)):
        for i in range(len(xs) - 1, j - 1, -1):
            coef[i] = (coef[i] - coef[i - 1]) / (xs[i] - xs[i - j])
    poly = fmpq_poly([coef[-1]])
    for i in range(len(xs) - 2, -1, -1):
        poly = poly * fmpq_poly([-xs[i], 1]) + coef[i]
    return poly


@functools.lru_cache(maxsize=4096)
def mask_at(build: Callable[[Fraction], Mask], value: Fraction) -> Mask:
    """``build(value)``, once per builder and parameter in a process (see :func:`bounds_at`)."""
    return build(value)


@functools.lru_cache(maxsize=4096)
def bounds_at(build: Callable[[Fraction], Mask], value: Fraction) -> Regularity:
    """:func:`subdiv.regularity.regularity_bounds` of ``build(value)`` (default options), once per
    builder and parameter in a process: a curve meets the same parameter in its scan, on its grid,
    at its range ends and among its special points (``seconds`` is that of the first computation).
    Keyed by the builder itself and the parameter, not by the mask (hashing a mask's rationals costs
    more than it saves on a scalar curve).

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> bounds_at(alshammari_rules, Fraction(5, 7)) is bounds_at(alshammari_rules, Fraction(5, 7))
    True
    """
    return regularity_bounds(mask_at(build, value))


def decide(build: Callable[[Fraction], Mask], value: Fraction, k: int) -> tuple[bool | None, str]:
    """``(verdict, proof text)`` of ``C^k`` at one rational parameter (:func:`subdiv.regularity.smoothness_decision`).

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> decide(alshammari_rules, Fraction(1), 3)                  # Alshammari Theorem 4: alpha(1) = 3
    (False, 'excluded at 1: JSR(T(d_3)) >= 1 >= 3^(3-3) (alpha = 3 exactly)')
    """
    mask = mask_at(build, value)
    fp = mask.factor_power()
    if k >= fp:
        return False, f"excluded at {format_rational(value)}: only {fp} factors (1+z+...+z^(m-1))"
    reg = bounds_at(build, value)
    verdict = smoothness_decision(reg, k, fp)
    m, K = reg.arity, reg.k
    thr = Fraction(m) ** (K - k)
    name = f"JSR(T(d_{K}))"
    at = format_rational(value)
    if verdict is True:
        return True, f"C^{k} proven at {at}: {name} <= {format_rational(reg.upper_q)} < {m}^({K}-{k})"
    if verdict is False:
        tail = f" (alpha = {k} exactly)" if reg.lower_q == reg.upper_q == thr else ""
        return False, f"excluded at {at}: {name} >= {format_rational(reg.lower_q)} >= {m}^({K}-{k}){tail}"
    return (
        None,
        f"undecided at {at}: {format_rational(reg.lower_q)} <= {name} <= {format_rational(reg.upper_q)}",
    )


def solve_end(
    build: Callable[[Fraction], Mask],
    k: int,
    good: Fraction,
    bad: Fraction,
    *,
    words: tuple[tuple[int, ...], ...] = (),
    step: Fraction = Fraction(1, 10**12),
) -> dict[str, Any] | None:
    """The end of a run of ``C^k`` between ``good`` (``C^k`` proven) and ``bad`` (not proven), exactly.

    Candidate ends are the real roots of :func:`threshold_polynomial` for every single matrix and the
    ``words`` given, with both signs, in the half-open interval from ``good`` (excluded) to ``bad``; the
    one nearest ``good`` is the end if the proofs hold: ``C^k`` proven at a rational point inside
    (``step`` away, or the inside end of the isolating interval) and excluded at the root itself when
    it is rational, or at the outside end of its isolating interval otherwise (there ``m^((K-k)L)`` is an
    eigenvalue of ``T_w`` at the root, so the root itself is excluded too).  When the exact check is
    undecided ``step`` from a rational root (two eigenvalues nearly tied), the inside point moves
    tenfold farther, up to ``10^6 step``.

    Returns
    -------
    dict or None
        ``{"end": AlgebraicNumber, "word": w, "sign": +-1, "inside": q, "outside": q, "inside_proof": text,
        "outside_proof": text, "closed_form": "identity" | "sides", "K": K}``; None if no candidate is proven.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules      # Alshammari Theorem 4: C^3 for 4/7 < psi0 < 1
    >>> e = solve_end(alshammari_rules, 3, Fraction(9, 10), Fraction(11, 10))
    >>> e["end"].text("psi0"), e["outside_proof"]
    ('1', 'excluded at 1: JSR(T(d_3)) >= 1 >= 3^(3-3) (alpha = 3 exactly)')
    """
    direction = 1 if bad > good else -1
    lo, hi = min(good, bad), max(good, bad)
    K = build(good).factor_power() - 1
    m = build(good).arity
    samples = generic_samples(build, [lo + (hi - lo) * Fraction(j, 12) for j in range(1, 12)])
    if samples is None:
        return None
    A, B = affine_matrices(build, K, samples)
    scalar = A[0].nrows() == 1
    cands = {(i,) for i in range(len(A))} | set(words)
    found = []
    for w in sorted(cands, key=lambda w: (len(w), w)):
        target = Fraction(m) ** ((K - k) * len(w))
        for sign in (1, -1):
            poly = threshold_polynomial(A, B, w, sign * target)
            if poly.is_zero():
                continue
            for r in real_roots(poly, lo, hi):
                if r.rational is not None and r.rational == good:
                    continue
                found.append((r, w, sign))
    if not found:
        return None
    found.sort(key=lambda t: t[0], reverse=direction < 0)
    for root, w, sign in found:
        if root.rational is not None:
            inside = root.rational - direction * min(step, abs(root.rational - good) / 2)
            outside = root.rational
            num = root
        else:
            num = root.narrowed(step)
            inside, outside = (num.lo, num.hi) if direction > 0 else (num.hi, num.lo)
            if (inside - good) * direction <= 0:
                inside = good
        ok_in, proof_in = decide(build, inside, k)
        if ok_in is None and root.rational is not None:
            # a near-tie of two eigenvalues can defeat the exact polytope check so close to the
            # root: retry farther inside (1e-11 .. 1e-6), keeping the first proven point
            for tenfold in range(1, 7):
                farther = root.rational - direction * min(step * 10**tenfold, abs(root.rational - good) / 2)
                ok_in, proof_in = decide(build, farther, k)
                if ok_in is not None:
                    inside = farther
                    break
        ok_out, proof_out = decide(build, outside, k)
        if ok_in is True and ok_out is False:
            return {
                "end": num,
                "word": w,
                "sign": sign,
                "inside": inside,
                "outside": outside,
                "inside_proof": proof_in,
                "outside_proof": proof_out,
                "K": K,
                "closed_form": "identity" if scalar else "sides",
            }
        break  # the nearest candidate failed: report a bracket instead of a farther root
    return None
