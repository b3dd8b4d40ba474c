"""subdiv -- exact and high-precision analysis of stationary subdivision schemes.

The numerical core of the *ternary-repro* harness, which reproduces
Pitolli, "Ternary shape-preserving subdivision schemes" (Math. Comput. Simul., 2014) and
Alshammari et al., "A ternary shape-preserving refinement algorithm with fourth order
accuracy" (2025).

Quick start
-----------
>>> import subdiv
>>> b3 = subdiv.parse_mask("1/27 4/27 10/27 16/27 19/27 16/27 10/27 4/27 1/27")
>>> print(b3.symbol)
(1/27)(1 + 4z + 10z^2 + 16z^3 + 19z^4 + 16z^5 + 10z^6 + 4z^7 + z^8)
>>> b3.satisfies_sum_rules(), subdiv.certify_smoothness(b3).certified_k
(True, 2)
>>> fine = subdiv.refine(b3, [0, 1, 4, 9, 16], steps=2)   # lam^2 = S_a^2 lam, exact
>>> fine.level, fine.arity, len(fine.points())
(2, 3, 21)

Everything a user needs is importable from the top level (see ``subdiv.__all__``):

masks
    :class:`Mask`, :func:`parse_mask`, :class:`Laurent`, :func:`box`, and the named families
    of both papers (:func:`bspline`, :func:`pitolli_abc`, :func:`a_gamma_n_symbol`,
    :func:`alshammari_symbol`, :func:`four_point_ternary`, :func:`deslauriers_dubuc`,
    :func:`make_mask`, ...); refinement rules: :func:`mask_from_rules`, :func:`rules_from_mask`,
    :func:`parse_rules` and :func:`format_rules` (the text papers print).
refinement and limits
    :func:`refine`, :func:`refine_polygon`, :class:`Sequence`, :func:`limit_values`,
    :func:`limit_derivative`, :func:`basic_limit_function`.
smoothness and regularity
    :func:`certify_smoothness` (C^k certificates), :func:`holder_regularity` /
    :func:`regularity_bounds` (Hölder exponent from the joint spectral radius, proven bounds).
approximation
    :func:`max_limit_error` (proven maximum error on an interval), :func:`reproduction_degree`,
    :func:`approximation_order`, :func:`mask_properties` (every property, computed once),
    :func:`analyse` (the full property report, with :func:`symbol_factorisation` and
    :func:`holder_exponent`).
plotting
    :func:`plot_basic_limit_function`, :func:`plot_limit_curve`, :func:`save_figure`, ...
    (matplotlib is imported only when one of them is first used).

Names and modules
-----------------
``subdiv.refine`` is the *function* :func:`refine` (as ``from subdiv import refine`` gives),
not the module of the same name.  The module stays importable for its other names:
``from subdiv.refine import Sequence, convolve`` works as before.  Do not write
``import subdiv.refine as m`` (that binds the function); use
``importlib.import_module("subdiv.refine")`` if the module object itself is needed.
Heavy dependencies (scipy, matplotlib, mpmath) are imported lazily, on first use of a name
that needs them.

Layers
------
Every module imports only from its own layer or the layers before it (``tests/test_layers.py``
builds the import graph and fails on any cycle)::

    rational, limits, errors, _arith, _typing,    exact numbers, budgets, exceptions,
    _atomic                                       atomic file writes
    -> laurent                                    symbols
    -> mask, families, rules                      masks, the named masks of the papers, refinement rules
    -> _exact, _kernels                           integer and compiled kernels
    -> refine, limit                              refinement, limit values
    -> smoothness, regularity, exact_ends, supremum, shape, polynomials, derivative
    -> analysis, plotting, budget, latex
    -> cli

``subdiv.repro`` (the workflow layer) sits above all of them and is never imported by the core,
nor are the workflow's libraries (snakemake, jinja2, yaml, jsonschema, pandas).

Modules
-------
rational           exact rationals from and to text; :func:`over_common_denominator`
laurent            exact Laurent polynomials (symbols) and the box factor ``1+z+...+z^(m-1)``
mask               :class:`Mask`: sum rules, symmetry, bell shape, factor power, difference masks
families           named masks of both papers (b_N, a(gamma,zeta,eta), a_{gamma,N}, (5.5), R_A, ...)
rules              refinement rules as text (plain and TeX): read them, print a mask back as rules
refine             refinement of sequences and polygons (float64, Fraction, mpmath)
limit              exact values of limit functions; backward differences
derivative         derivatives of limit functions (through a certified divided-difference scheme)
smoothness         C^k certification, parameter intervals, spectral lower bounds
regularity         Hölder exponents from the joint spectral radius (invariant polytopes)
exact_ends         exact ends of the C^k ranges of one-parameter families, both sides proven
supremum           proven maximum of the approximation error on an interval
polynomials        polynomial generation/reproduction, approximation order
shape              sign preservation of differences (monotonicity, convexity, ...)
analysis           :func:`mask_properties` (computed once), :func:`analyse` with factored symbol and alpha
latex              LaTeX of a mask, its factored symbol and its rules
plotting           deterministic matplotlib figures
cli                the ``subdiv`` command
budget             the command line's cost model: work and memory estimated before computing
errors             the exception types (:class:`SubdivError` and its subclasses)
limits             input and memory budgets, :func:`~subdiv.limits.require_int`
_typing            type aliases of the public signatures
_arith             integer convolution, end-zero stripping, the switch of the integer kernels
_exact             integer kernels over a common denominator (python-flint), small sequence helpers
_atomic            temporary files owned by one process, atomic rename, one-line write errors
_kernels           compiled (numba) refinement of float64 data; unrolled rows generated into a user cache
repro              the reproduction workflow layer (figures, tables, sweeps, report); not imported here
"""

from __future__ import annotations

import importlib
from typing import Any

from .errors import MaskSyntaxError, NotDivisibleError, ResourceError, SubdivError, SumRuleError
from .laurent import Laurent, box
from .mask import Mask, parse_mask
from .rational import format_rational, parse_rational

# bound eagerly: the function ``refine`` must win over the submodule ``subdiv.refine``
# (a lazy ``__getattr__`` would never be consulted once the submodule is imported)
from .refine import Sequence, refine, refine_polygon  # noqa: E402

__version__ = "0.1.0"

#: public name -> module that defines it (imported on first access, PEP 562)
_LAZY = {
    # limits
    "limit_values": "limit",
    "limit_derivative": "derivative",
    "basic_limit_function": "limit",
    "basic_limit_at_integers": "limit",
    # smoothness and regularity
    "certify_smoothness": "smoothness",
    "SmoothnessCertificate": "smoothness",
    "holder_regularity": "regularity",
    "regularity_bounds": "regularity",
    "Regularity": "regularity",
    # approximation
    "max_limit_error": "supremum",
    "SupremumResult": "supremum",
    "SampledFunction": "supremum",
    "power_function": "supremum",
    "reproduces": "polynomials",
    "reproduction_degree": "polynomials",
    "generation_degree": "polynomials",
    "approximation_order": "polynomials",
    "shape_preservation_order": "shape",
    "analyse": "analysis",
    "mask_properties": "analysis",
    "MaskProperties": "analysis",
    "format_report": "analysis",
    "symbol_factorisation": "analysis",
    "holder_exponent": "analysis",
    # families
    "bspline": "families",
    "pitolli_abc": "families",
    "a_tilde": "families",
    "a_gamma_n_symbol": "families",
    "a_gamma_n_coefficients": "families",
    "four_point_ternary": "families",
    "alshammari_symbol": "families",
    "alshammari_rules": "families",
    "deslauriers_dubuc": "families",
    "make_mask": "families",
    "mask_from_rules": "families",
    "rules_from_mask": "families",
    "parse_rules": "rules",
    "format_rules": "rules",
    "FAMILIES": "families",
    # plotting
    "plot_basic_limit_function": "plotting",
    "plot_limit_curve": "plotting",
    "plot_refinement": "plotting",
    "save_figure": "plotting",
    "new_figure": "plotting",
}

__all__ = [
    # masks and symbols
    "Laurent",
    "Mask",
    "box",
    "parse_mask",
    "format_rational",
    "parse_rational",
    # refinement
    "Sequence",
    "refine",
    "refine_polygon",
    # loaded lazily (every key of _LAZY)
    # limits
    "limit_values",
    "limit_derivative",
    "basic_limit_function",
    "basic_limit_at_integers",
    # smoothness and regularity
    "certify_smoothness",
    "SmoothnessCertificate",
    "holder_regularity",
    "regularity_bounds",
    "Regularity",
    # approximation
    "max_limit_error",
    "SupremumResult",
    "SampledFunction",
    "power_function",
    "reproduces",
    "reproduction_degree",
    "generation_degree",
    "approximation_order",
    "shape_preservation_order",
    "analyse",
    "mask_properties",
    "MaskProperties",
    "format_report",
    "symbol_factorisation",
    "holder_exponent",
    # families
    "bspline",
    "pitolli_abc",
    "a_tilde",
    "a_gamma_n_symbol",
    "a_gamma_n_coefficients",
    "four_point_ternary",
    "alshammari_symbol",
    "alshammari_rules",
    "deslauriers_dubuc",
    "make_mask",
    "FAMILIES",
    "mask_from_rules",
    "rules_from_mask",
    "parse_rules",
    "format_rules",
    # plotting
    "plot_basic_limit_function",
    "plot_limit_curve",
    "plot_refinement",
    "save_figure",
    "new_figure",
    # errors
    "SubdivError",
    "MaskSyntaxError",
    "NotDivisibleError",
    "ResourceError",
    "SumRuleError",
    "__version__",
]


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'subdiv' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
