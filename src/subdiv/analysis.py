"""The properties of one mask, computed once for the CLI, the properties tables and the sweeps.

- :func:`mask_properties` -- a :class:`MaskProperties`: every property of a mask, each computed
  on first access and kept (sum rules (Pitolli (2.8)), symmetry, positivity, bell shape (2.15),
  interpolation, factor power, certified smoothness with ``L``, the bound from the other side,
  polynomial generation and reproduction degree, shape-preservation order).  The one place
  where these are computed: ``subdiv analyse``, the workflow's properties tables and its
  parameter sweeps all read them from here.
- :func:`symbol_factorisation` -- a :class:`SymbolFactorisation`: the symbol over the rationals as
  ``c z^s (1+z+...+z^(m-1))^p`` times the irreducible factors of the rest (python-flint).
- :func:`holder_exponent` -- the Hölder exponent ``alpha`` of the limit, as ``subdiv regularity``
  computes it (:func:`subdiv.regularity.regularity_bounds`): exact with its invariant-polytope
  proof, or a certified bracket, said so.
- :func:`analyse` -- the full report as a JSON-ready dict (adds the divided-difference masks
  (2.14), the factored symbol, ``alpha``, the refinement rules and ``phi_a`` at the integers).
- :func:`format_report` -- the same as readable text, each property with one line on what it means.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property
from typing import Any, Generic, TypeVar

from .errors import SubdivError
from .laurent import Laurent, box
from .limit import basic_limit_at_integers, support_of_basic_limit_function
from .mask import Mask
from .polynomials import generation_degree, reproduction_degree
from .rational import format_rational, over_common_denominator
from .shape import shape_preservation_order
from .smoothness import SmoothnessCertificate, UpperBound, certify_smoothness, smoothness_upper_bound, upper_k

__all__ = [
    "MaskProperties",
    "mask_properties",
    "SymbolFactorisation",
    "symbol_factorisation",
    "holder_exponent",
    "analyse",
    "format_report",
]


T = TypeVar("T")


class _OfMask(Generic[T]):
    """A :class:`MaskProperties` attribute computed by ``compute(mask)`` on first read, then kept."""

    def __init__(self, compute: Callable[[Mask], T]) -> None:
        self.compute = compute
        self.__doc__ = f":func:`{compute.__module__}.{compute.__qualname__}` of the mask."

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    def __get__(self, props: MaskProperties, owner: type | None = None) -> T:
        value = self.compute(props.mask)
        props.__dict__[self.name] = value  # later reads find the instance attribute first
        return value


class MaskProperties:
    """The properties of one mask; each is computed when first read, then kept.

    Create with :func:`mask_properties`.  The settings of the two numerical tests are explicit:
    ``max_L`` (largest power ``L`` of the sufficient contractivity test) and
    ``spectral_length`` (longest product of the necessary spectral test).

    Attributes
    ----------
    sum_rules, symmetric, positive, bell_shaped, interpolatory : bool
        The exact predicates of :class:`~subdiv.mask.Mask` (sum rules (2.8), bell shape (2.15), ...).
    factor_power, shape_order, generation_degree, reproduction_degree : int
        Exact invariants (``generation_degree`` and ``reproduction_degree`` are ``-1`` when the
        sum rules fail).
    certificate, upper_bound, upper_k
        Smoothness from both sides, see below.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> props = mask_properties(bspline(3), max_L=8, spectral_length=4)
    >>> props.factor_power, props.certificate.certified_k, props.upper_k, props.reproduction_degree
    (4, 2, 2, 1)
    """

    sum_rules = _OfMask(Mask.satisfies_sum_rules)
    symmetric = _OfMask(Mask.is_symmetric)
    positive = _OfMask(Mask.is_positive)
    bell_shaped = _OfMask(Mask.is_bell_shaped)
    interpolatory = _OfMask(Mask.is_interpolatory)
    factor_power = _OfMask(Mask.factor_power)
    shape_order = _OfMask(shape_preservation_order)
    generation_degree = _OfMask(generation_degree)
    reproduction_degree = _OfMask(reproduction_degree)

    def __init__(self, mask: Mask, *, max_L: int, spectral_length: int) -> None:
        self.mask, self.max_L, self.spectral_length = mask, max_L, spectral_length

    def __repr__(self) -> str:
        return f"MaskProperties({self.mask!r}, max_L={self.max_L}, spectral_length={self.spectral_length})"

    @cached_property
    def certificate(self) -> SmoothnessCertificate:
        """:func:`~subdiv.smoothness.certify_smoothness` with ``L <= max_L``."""
        return certify_smoothness(self.mask, self.max_L)

    @cached_property
    def upper_bound(self) -> UpperBound | None:
        """:func:`~subdiv.smoothness.smoothness_upper_bound` with products of length
        ``<= spectral_length``; ``None`` when the sum rules fail (there is no limit to bound)."""
        return smoothness_upper_bound(self.mask, self.spectral_length) if self.sum_rules else None

    @cached_property
    def upper_k(self) -> int:
        """``upper_bound["upper_k"]`` (``-1`` when the sum rules fail), by the decision alone
        (:func:`~subdiv.smoothness.upper_k`) unless the full bound is already known."""
        if "upper_bound" in self.__dict__:
            bound = self.upper_bound
            return -1 if bound is None else bound["upper_k"]
        return upper_k(self.mask, self.spectral_length)


def mask_properties(mask: Mask, *, max_L: int = 8, spectral_length: int = 4) -> MaskProperties:
    """The properties of ``mask`` (:class:`MaskProperties`), computed as they are read.

    Parameters
    ----------
    mask : Mask
    max_L : int
        Largest power ``L`` tried by :func:`~subdiv.smoothness.certify_smoothness`.
    spectral_length : int
        Longest product in the spectral test of :func:`~subdiv.smoothness.smoothness_upper_bound`
        (``subdiv analyse`` and the properties tables use 4, the sweeps 3).

    Examples
    --------
    >>> from subdiv.families import a_tilde
    >>> props = mask_properties(a_tilde())
    >>> props.bell_shaped, props.shape_order, props.upper_bound["reason"]
    (True, 1, 'symbol has only 1 factors (1+z+...+z^2)')
    """
    return MaskProperties(mask, max_L=max_L, spectral_length=spectral_length)


@dataclass(frozen=True)
class SymbolFactorisation:
    """``a(z) = scalar * z^shift * (1+z+...+z^(m-1))^box_power * prod f_i(z)^(e_i)`` over the rationals.

    ``factors`` are the irreducible factors of the rest ``a(z) / (z^shift box^p)`` over the
    rationals, each a primitive integer polynomial (coefficients low to high, positive leading
    coefficient) with its power ``e_i``, sorted by degree then coefficients.  The rest has no
    factor ``1+z+...+z^(m-1)`` (``box_power`` is the factor power); for composite ``m`` it may
    still share factors with it (``1+z+z^2+z^3 = (1+z)(1+z^2)``).
    """

    scalar: Fraction
    shift: int
    arity: int
    box_power: int
    factors: tuple[tuple[tuple[int, ...], int], ...]

    def expand(self) -> Laurent:
        """The product again, as a Laurent polynomial (equal to the symbol)."""
        out = box(self.arity) ** self.box_power * self.scalar
        for coeffs, power in self.factors:
            out = out * Laurent(list(coeffs), 0) ** power
        return out.shift(self.shift)

    def __str__(self) -> str:
        """``c * z^s * (1 + z + z^2)^p * (f_1)^e_1 * ...`` (``*`` between the parts).

        Examples
        --------
        >>> from subdiv.families import alshammari_rules
        >>> print(symbol_factorisation(alshammari_rules(0)))     # R_D, the ternary 4-point DD scheme
        -1/81 * z^-5 * (1 + z + z^2)^4 * (4 - 11z + 4z^2)
        """
        parts = [format_rational(self.scalar)] if self.scalar != 1 else []
        if self.shift:
            parts.append("z" if self.shift == 1 else f"z^{self.shift}")
        if self.box_power:
            parts.append(f"({box(self.arity)})" + (f"^{self.box_power}" if self.box_power > 1 else ""))
        for coeffs, power in self.factors:
            parts.append(f"({Laurent(list(coeffs), 0)})" + (f"^{power}" if power > 1 else ""))
        return " * ".join(parts) or "1"

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready form (exact rationals and integers as text)."""
        return {
            "text": str(self),
            "scalar": format_rational(self.scalar),
            "shift": self.shift,
            "box": str(box(self.arity)),
            "box_power": self.box_power,
            "factors": [
                {
                    "coefficients": [str(c) for c in coeffs],
                    "power": power,
                    "text": str(Laurent(list(coeffs), 0)),
                }
                for coeffs, power in self.factors
            ],
        }


def symbol_factorisation(mask: Mask) -> SymbolFactorisation:
    """The symbol of ``mask`` factored over the rationals (:class:`SymbolFactorisation`).

    The box part ``(1+z+...+z^(m-1))^p`` is taken out first (``p`` = :meth:`~subdiv.mask.Mask.factor_power`),
    then the rest is factored into irreducibles over the integers (python-flint ``fmpz_poly.factor``)
    and the product is checked against the symbol.

    Examples
    --------
    >>> from subdiv.families import bspline, a_gamma_n_symbol
    >>> print(symbol_factorisation(bspline(3)))             # Pitolli (2.16)
    1/27 * (1 + z + z^2)^4
    >>> print(symbol_factorisation(a_gamma_n_symbol("1/4", 3)))   # Pitolli (5.4): 1/4 + 5/2 z + 1/4 z^2
    1/108 * (1 + z + z^2)^3 * (1 + 10z + z^2)
    """
    from flint import fmpz_poly

    p = mask.factor_power()
    rest = mask.quotient_by_box(p)
    numerators, den = over_common_denominator(rest.coeffs)
    content, found = fmpz_poly(numerators).factor()
    factors = []
    for poly, power in found:
        coeffs = [int(c) for c in poly.coeffs()]
        if coeffs[-1] < 0:  # flint returns primitive factors; make the leading coefficient positive
            coeffs = [-c for c in coeffs]
            content = content * (-1) ** int(power)
        factors.append((tuple(coeffs), int(power)))
    factors.sort(key=lambda item: (len(item[0]), item[0], item[1]))
    result = SymbolFactorisation(Fraction(int(content), den), rest.low, mask.arity, p, tuple(factors))
    if result.expand() != mask.symbol:  # a cheap proof of the factorisation; never hide a bug
        raise AssertionError(f"factorisation {result} does not multiply back to {mask.symbol}")
    return result


def holder_exponent(mask: Mask, *, max_length: int = 8, max_vertices: int = 200) -> dict[str, Any]:
    """The Hölder exponent ``alpha`` of the limit of ``S_a`` as a JSON-ready dict.

    Exactly what ``subdiv regularity`` computes (:func:`subdiv.regularity.regularity_bounds`
    with the same defaults): ``alpha = k - log_m JSR`` of the difference scheme of order
    ``k + 1`` (``k`` = factor power - 1), and the limit is ``C^j`` exactly when ``alpha > j``.
    ``status`` is ``"exact"`` when the invariant polytope closes at a rational ``rho`` with no
    slack (then ``exact`` is e.g. ``"3 - log_3(11/3)"``), ``"bracket"`` when only the certified
    bounds ``alpha_lower <= alpha <= alpha_upper`` are known, and ``"none"`` (with ``note``)
    when there is no limit to measure (the sum rules fail).  No timings (the output is
    deterministic).

    Examples
    --------
    >>> from subdiv.families import bspline, alshammari_rules
    >>> a = holder_exponent(bspline(3))
    >>> a["status"], a["exact"], a["alpha_lower"]
    ('exact', '3 - log_3(1)', 3.0)
    >>> holder_exponent(alshammari_rules(0))["exact"]     # R_D: 4 - log_3(11)
    '3 - log_3(11/3)'
    """
    from .regularity import regularity_bounds

    if not mask.satisfies_sum_rules():
        return {"status": "none", "note": "the sum rules (2.8) fail: no limit function, no Hölder exponent"}
    reg = regularity_bounds(mask, max_length=max_length, max_vertices=max_vertices)
    out = reg.as_dict()
    del out["seconds"], out["arity"], out["factor_power"]
    return {"status": "exact" if reg.exact is not None else "bracket", **out}


def analyse(
    mask: Mask,
    *,
    max_L: int = 8,
    spectral_length: int = 4,
    holder: bool = True,
    progress: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """All properties of ``mask`` as a JSON-ready dict (exact values as strings).

    Parameters
    ----------
    mask : Mask
    max_L, spectral_length : int
        The settings of the smoothness tests, as for :func:`mask_properties`.
    holder : bool
        Compute the Hölder exponent (:func:`holder_exponent`, key ``"holder_exponent"``; a few
        seconds at most for the masks of both papers); ``False`` leaves it ``None``.
    progress : callable, optional
        Called with the name of each step before it starts (``subdiv analyse`` shows the
        steps that take more than a second on stderr).

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> report = analyse(bspline(3))
    >>> report["factor_power"], report["smoothness"]["certified_k"], report["bell_shaped"]
    (4, 2, True)
    >>> report["basic_limit_function_at_integers"]
    {'x': [1, 2, 3], 'values': ['1/6', '2/3', '1/6']}
    >>> report["symbol_factorisation"]["text"], report["holder_exponent"]["exact"]
    ('1/27 * (1 + z + z^2)^4', '3 - log_3(1)')
    >>> report["rules"][0]
    'g_{3n} = 10/27 g_{n-2} + 16/27 g_{n-1} + 1/27 g_{n}'
    """
    from .rules import format_rules

    step = progress or (lambda name: None)
    props = mask_properties(mask, max_L=max_L, spectral_length=spectral_length)
    step("factor power, factored symbol and divided-difference masks")
    ddm = []
    for order in range(1, props.factor_power + 1):
        d = mask.divided_difference_mask(order)
        ddm.append(
            {
                "order": order,
                "offset": d.offset,
                "coefficients": d.coefficient_strings(),
                "bell_shaped": d.is_bell_shaped(),
                "satisfies_sum_rules": d.satisfies_sum_rules(),
            }
        )
    factored = symbol_factorisation(mask).as_dict()
    step(f"smoothness certificate (L <= {max_L})")
    certificate = props.certificate.as_dict()
    step("polynomial generation, reproduction and shape preservation")
    report: dict[str, Any] = {
        "arity": mask.arity,
        "offset": mask.offset,
        "mask": mask.coefficient_strings(),
        "support": list(mask.support),
        "symbol_factorisation": factored,
        "rules": format_rules(mask),
        "residue_sums": [format_rational(s) for s in mask.residue_sums()],
        "satisfies_sum_rules": props.sum_rules,
        "symmetric": props.symmetric,
        "positive": props.positive,
        "bell_shaped": props.bell_shaped,
        "interpolatory": props.interpolatory,
        "factor_power": props.factor_power,
        "divided_difference_masks": ddm,
        "smoothness": certificate,
        "smoothness_upper_bound": None,
        "holder_exponent": None,
        "polynomial_generation_degree": props.generation_degree,
        "polynomial_reproduction_degree": props.reproduction_degree,
        "shape_preservation_order": props.shape_order,
        "basic_limit_function_support": None,
        "basic_limit_function_at_integers": None,
    }
    if holder:
        step("Hölder exponent (joint spectral radius, invariant polytope)")
        report["holder_exponent"] = holder_exponent(mask)
    if props.sum_rules:
        step("smoothness upper bound and phi at the integers")
        upper = props.upper_bound
        assert upper is not None  # the sum rules hold
        report["smoothness_upper_bound"] = {"upper_k": upper["upper_k"], "reason": upper["reason"]}
        lo, hi = support_of_basic_limit_function(mask)
        report["basic_limit_function_support"] = [format_rational(lo), format_rational(hi)]
        try:
            phi = basic_limit_at_integers(mask)
        except SubdivError as err:  # e.g. b_0: phi is a step function, eigenvalue 1 not simple
            report["basic_limit_function_at_integers"] = {"x": [], "values": [], "note": str(err)}
        else:
            report["basic_limit_function_at_integers"] = {
                "x": [int(i) for i in phi.indices()],
                "values": [format_rational(v) for v in phi.values],
            }
    return report


#: width of the property names in :func:`format_report`
_NAME_WIDTH = 26


def _line(name: str, value: str, meaning: str = "") -> list[str]:
    """``name : value`` and, indented below it, what the value means."""
    out = [f"{name:<{_NAME_WIDTH}}: {value}"]
    if meaning:
        out.append(" " * (_NAME_WIDTH + 2) + f"({meaning})")
    return out


def _holder_lines(holder: dict[str, Any] | None, m: int) -> list[str]:
    if holder is None:
        return []
    if holder["status"] in ("none", "skipped"):
        return _line("Hölder exponent alpha", holder["status"], holder["note"])
    meaning = (
        f"alpha = k - log_{m} JSR of the order-(k+1) difference scheme, k = {holder['k']}; "
        "the limit is C^j exactly when alpha > j"
    )
    if holder["status"] == "exact":
        value = f"{holder['exact']} = {holder['alpha_exact']:.6f} (exact: {holder['method']} proof"
        value += f", {holder['polytope_size']} vertices)" if holder["method"].startswith("polytope") else ")"
    else:
        low, high = _distinct_digits(holder["alpha_lower"], holder["alpha_upper"])
        value = (
            f"{low} <= alpha <= {high} (a certified bracket, "
            f"not proven exact; JSR in [{holder['jsr_lower']:.9g}, {holder['jsr_upper']:.9g}], {holder['method']})"
        )
    return _line("Hölder exponent alpha", value, meaning)


def _distinct_digits(low: float, high: float) -> tuple[str, str]:
    """``low`` and ``high`` with the fewest significant digits (at least 6) that tell them apart."""
    for digits in range(6, 18):
        a, b = f"{low:.{digits}g}", f"{high:.{digits}g}"
        if a != b:
            return a, b
    return repr(low), repr(high)


def _shape_meaning(order: int, m: int) -> str:
    box_text = "+".join(["1", "z"] + [f"z^{i}" for i in range(2, m)])
    if order == 0:
        return (
            f"no data-independent guarantee: a(z)/({box_text}) has a negative entry, so S_a need not keep "
            "the sign of the first differences (monotone data may lose monotonicity)"
        )
    kept = {1: "monotone data stay monotone", 2: "monotone and convex data stay so"}.get(
        order, f"the signs of the differences of orders 1..{order} are kept (monotonicity, convexity, ...)"
    )
    return (
        f"a(z)/({box_text})^l >= 0 for l = 1..{order}: S_a keeps the sign of Delta^l of the data for "
        f"l <= {order}: {kept}"
    )


def format_report(report: dict[str, Any]) -> str:
    """Readable multi-line text of an :func:`analyse` report; each property with one line on
    what it means.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> text = format_report(analyse(alshammari_rules(0), max_L=4))
    >>> print(text.splitlines()[2])
    symbol a(z)               : -1/81 * z^-5 * (1 + z + z^2)^4 * (4 - 11z + 4z^2)
    """
    m = report["arity"]
    box_text = report["symbol_factorisation"]["box"]
    lines = [
        f"mask (arity {m}, indices {report['support'][0]}..{report['support'][1]}):",
        "  " + " ".join(report["mask"]),
        *_line(
            "symbol a(z)",
            report["symbol_factorisation"]["text"],
            f"over the rationals: ({box_text})^{report['symbol_factorisation']['box_power']} and the "
            "irreducible rest",
        ),
        "refinement rules (g = old values, indices n; --rules reads them back):",
        *[f"  {rule}" for rule in report["rules"]],
        *_line("residue sums", ", ".join(report["residue_sums"]), f"sum of a_(m i + r) for r = 0..{m - 1}"),
        *_line(
            "sum rules (2.8)",
            _yes_no(report["satisfies_sum_rules"]),
            "every residue sum is 1: constant data stay constant"
            if report["satisfies_sum_rules"]
            else "a residue sum is not 1: the scheme cannot converge",
        ),
        *_line(
            "symmetric / positive",
            f"{_yes_no(report['symmetric'])} / {_yes_no(report['positive'])}",
            f"coefficients {'' if report['symmetric'] else 'not '}palindromic / "
            f"{'every' if report['positive'] else 'not every'} entry on the support > 0",
        ),
        *_line(
            "bell-shaped (2.15)",
            _yes_no(report["bell_shaped"]),
            ("" if report["bell_shaped"] else "not ") + "positive, symmetric, of odd length and strictly "
            "increasing up to the centre",
        ),
        *_line(
            "interpolatory",
            _yes_no(report["interpolatory"]),
            "a rule g_(mn+r) = g_(n+j) keeps the old values: the limit passes through the data"
            if report["interpolatory"]
            else "no rule keeps the old values: the limit only approximates the data",
        ),
        *_line("factor power", str(report["factor_power"]), f"largest p with ({box_text})^p dividing a(z)"),
    ]
    for d in report["divided_difference_masks"]:
        lines.append(
            f"  d^{d['order']} (offset {d['offset']}): {' '.join(d['coefficients'])}"
            f"{'  [bell-shaped]' if d['bell_shaped'] else ''}"
        )
    if report["divided_difference_masks"]:
        lines.append(
            " " * (_NAME_WIDTH + 2) + f"(divided-difference masks d^l = {m}^l a / ({box_text})^l, "
            "Pitolli (2.14))"
        )
    s = report["smoothness"]
    if s["certified_k"] >= 0:
        lines += _line(
            "certified smoothness",
            f"C^{s['certified_k']} (L = {s['L']}, norm {s['norm']} < 1)",
            "proven: the level-L norm of the difference scheme is below 1 (a sufficient test)",
        )
    else:
        lines += _line(
            "certified smoothness",
            "none (not even C^0 certified)",
            "the sufficient norm test failed up to --max-L; this proves nothing either way",
        )
    if report["smoothness_upper_bound"]:
        u = report["smoothness_upper_bound"]
        meaning = f"{u['reason']} (a necessary test)"
        if u["upper_k"] is not None and u["upper_k"] < 0:
            meaning = f"not even continuous: {meaning}"
        lines += _line("not smoother than", f"C^{u['upper_k']}", meaning)
    lines += _holder_lines(report.get("holder_exponent"), m)
    g, r = report["polynomial_generation_degree"], report["polynomial_reproduction_degree"]
    lines += _line(
        "polynomial generation",
        f"degree {g}",
        "none: the sum rules fail"
        if g < 0
        else f"limits of polynomial data of degree <= {g} are polynomials of that degree (p - 1)",
    )
    lines += _line(
        "polynomial reproduction",
        f"degree {r}",
        "none: not even constant data give their constant back"
        if r < 0
        else f"data sampled from a polynomial of degree <= {r} give that polynomial back (shifted by the "
        f"moment centre): approximation order {r + 1}",
    )
    lines += _line(
        "shape-preservation order",
        str(report["shape_preservation_order"]),
        _shape_meaning(report["shape_preservation_order"], m),
    )
    if report["basic_limit_function_at_integers"] and report["basic_limit_function_at_integers"]["x"]:
        phi = report["basic_limit_function_at_integers"]
        lines += _line(
            "phi at integers",
            ", ".join(f"phi({x}) = {v}" for x, v in zip(phi["x"], phi["values"])),
            "exact values of the basic limit function (S_a^infinity of the unit impulse)",
        )
    if not report["satisfies_sum_rules"]:
        lines.append("WARNING: the mask breaks the sum rules (2.8); the scheme cannot converge.")
    return "\n".join(lines)


def _yes_no(flag: bool) -> str:
    return "yes" if flag else "no"
