"""The properties of one mask, computed once for the CLI, the properties tables and the sweeps.

- :func:`mask_properties` -- a :class:`MaskProperties`: every property of a mask, each computed
  on first access and kept (sum rules (Pitolli (2.8)), symmetry, positivity, bell shape (2.15),
  interpolation, factor power, certified smoothness with ``L``, the bound from the other side,
  polynomial generation and reproduction degree, shape-preservation order).  The one place
  where these are computed: ``subdiv analyse``, the workflow's properties tables and its
  parameter sweeps all read them from here.
- :func:`analyse` -- the full report as a JSON-ready dict (adds the divided-difference masks
  (2.14) and ``phi_a`` at the integers).
- :func:`format_report` -- the same as readable text.
"""

from __future__ import annotations

from functools import cached_property
from typing import Any, Callable, Generic, TypeVar

from .errors import SubdivError
from .limit import basic_limit_at_integers, support_of_basic_limit_function
from .mask import Mask
from .polynomials import generation_degree, reproduction_degree
from .rational import format_rational
from .shape import shape_preservation_order
from .smoothness import SmoothnessCertificate, UpperBound, certify_smoothness, smoothness_upper_bound, upper_k

__all__ = ["MaskProperties", "mask_properties", "analyse", "format_report"]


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


def analyse(mask: Mask, *, max_L: int = 8, spectral_length: int = 4,
            progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """All properties of ``mask`` as a JSON-ready dict (exact values as strings).

    Parameters
    ----------
    mask : Mask
    max_L, spectral_length : int
        The settings of the smoothness tests, as for :func:`mask_properties`.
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
    """
    step = progress or (lambda name: None)
    props = mask_properties(mask, max_L=max_L, spectral_length=spectral_length)
    step("factor power and divided-difference masks")
    ddm = []
    for order in range(1, props.factor_power + 1):
        d = mask.divided_difference_mask(order)
        ddm.append({"order": order, "offset": d.offset, "coefficients": d.coefficient_strings(),
                    "bell_shaped": d.is_bell_shaped(), "satisfies_sum_rules": d.satisfies_sum_rules()})
    step(f"smoothness certificate (L <= {max_L})")
    certificate = props.certificate.as_dict()
    step("polynomial generation, reproduction and shape preservation")
    report: dict[str, Any] = {
        "arity": mask.arity,
        "offset": mask.offset,
        "mask": mask.coefficient_strings(),
        "support": list(mask.support),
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
        "polynomial_generation_degree": props.generation_degree,
        "polynomial_reproduction_degree": props.reproduction_degree,
        "shape_preservation_order": props.shape_order,
        "basic_limit_function_support": None,
        "basic_limit_function_at_integers": None,
    }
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


def format_report(report: dict[str, Any]) -> str:
    """Readable multi-line text of an :func:`analyse` report."""
    lines = [
        f"mask (arity {report['arity']}, indices {report['support'][0]}..{report['support'][1]}):",
        "  " + " ".join(report["mask"]),
        f"residue sums          : {', '.join(report['residue_sums'])}",
        f"sum rules (2.8)       : {_yes_no(report['satisfies_sum_rules'])}",
        f"symmetric / positive  : {_yes_no(report['symmetric'])} / {_yes_no(report['positive'])}",
        f"bell-shaped (2.15)    : {_yes_no(report['bell_shaped'])}",
        f"interpolatory         : {_yes_no(report['interpolatory'])}",
        f"factor power          : {report['factor_power']}",
    ]
    for d in report["divided_difference_masks"]:
        lines.append(f"  d^{d['order']} (offset {d['offset']}): {' '.join(d['coefficients'])}"
                     f"{'  [bell-shaped]' if d['bell_shaped'] else ''}")
    s = report["smoothness"]
    if s["certified_k"] >= 0:
        lines.append(f"certified smoothness  : C^{s['certified_k']} (L = {s['L']}, norm {s['norm']} < 1)")
    else:
        lines.append("certified smoothness  : none (not even C^0 certified)")
    if report["smoothness_upper_bound"]:
        u = report["smoothness_upper_bound"]
        lines.append(f"not smoother than     : C^{u['upper_k']} ({u['reason']})")
    lines += [
        f"polynomial generation : degree {report['polynomial_generation_degree']}",
        f"polynomial reproduction: degree {report['polynomial_reproduction_degree']}",
        f"shape-preservation order: {report['shape_preservation_order']}",
    ]
    if report["basic_limit_function_at_integers"] and report["basic_limit_function_at_integers"]["x"]:
        phi = report["basic_limit_function_at_integers"]
        lines.append("phi at integers       : " + ", ".join(f"phi({x}) = {v}" for x, v in zip(phi["x"], phi["values"])))
    if not report["satisfies_sum_rules"]:
        lines.append("WARNING: the mask breaks the sum rules (2.8); the scheme cannot converge.")
    return "\n".join(lines)


def _yes_no(flag: bool) -> str:
    return "yes" if flag else "no"
