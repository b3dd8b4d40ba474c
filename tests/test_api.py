"""The public library surface: top-level names, repr/str, aliases, Sequence placement."""

from __future__ import annotations

import importlib
import inspect
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest

import subdiv
from subdiv import Laurent, Mask, Sequence
from subdiv.families import alshammari_symbol, bspline, four_point_ternary


def test_every_public_name_resolves():
    for name in subdiv.__all__:
        assert hasattr(subdiv, name), name
    assert set(subdiv.__all__) <= set(dir(subdiv))


def test_refine_is_the_function_and_the_module_stays_importable():
    import subdiv.refine  # noqa: F401  (must not rebind the name to the module)

    assert inspect.isfunction(subdiv.refine)
    from subdiv import refine

    assert refine is subdiv.refine
    module = importlib.import_module("subdiv.refine")
    assert module.refine is refine and module.Sequence is Sequence
    from subdiv.refine import convolve, refine_integer  # noqa: F401


def test_top_level_functions_are_the_module_functions():
    from subdiv import limit, plotting, regularity, smoothness, supremum

    assert subdiv.limit_values is limit.limit_values
    assert subdiv.certify_smoothness is smoothness.certify_smoothness
    assert subdiv.holder_regularity is regularity.holder_regularity
    assert subdiv.max_limit_error is supremum.max_limit_error
    assert subdiv.plot_limit_curve is plotting.plot_limit_curve


def test_import_subdiv_stays_light():
    code = "import sys, subdiv; print(sorted(m for m in ('scipy', 'matplotlib', 'numba', 'mpmath') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_unknown_attribute_raises_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        subdiv.nope  # noqa: B018


def test_help_has_an_overview():
    assert "Quick start" in subdiv.__doc__ and "from subdiv import refine" in subdiv.__doc__


@pytest.mark.parametrize(
    "mask",
    [
        bspline(3),
        four_point_ternary(Fraction(7, 81)),
        alshammari_symbol(Fraction(5, 7)),
        bspline(2, arity=2).shifted(-2),
    ],
)
def test_repr_round_trips(mask):
    assert eval(repr(mask), {"Mask": Mask, "Laurent": Laurent}) == mask
    assert eval(repr(mask.symbol), {"Laurent": Laurent}) == mask.symbol


def test_str_reads_like_the_paper():
    assert str(bspline(3).symbol) == "(1/27)(1 + 4z + 10z^2 + 16z^3 + 19z^4 + 16z^5 + 10z^6 + 4z^7 + z^8)"
    assert str(Laurent([-1, 0, 2], low=-1)) == "-z^-1 + 2z"
    assert str(Laurent([3])) == "3"
    assert str(bspline(1)).startswith("a(z) = (1/3)(") and str(bspline(1)).endswith(", arity 3")


def test_coefficient_aliases():
    mask = bspline(2)
    assert mask.coefficients == mask.coeffs == mask.symbol.coefficients == mask.symbol.coeffs
    assert mask.coefficient_strings() == mask.symbol.coefficient_strings()


def test_sequence_knows_where_it_sits():
    mask = bspline(3)
    data = [0, 1, 4, 9, 16, 25]
    fine = subdiv.refine(mask, data, steps=2)
    assert (fine.arity, fine.level) == (3, 2)
    assert fine.points() == fine.points(2, 3) == fine.points(2)
    finer = subdiv.refine(mask, fine, steps=1)
    assert finer.level == 3 and finer.points() == finer.points(3)
    f = subdiv.limit_values(mask, data, level=2)
    assert (f.arity, f.level) == (3, 2) and f.points() == f.points(2)
    d = subdiv.limit_derivative(mask, data, order=1, level=1)
    assert (d.arity, d.level) == (3, 1)
    phi = subdiv.basic_limit_function(mask, level=3)
    assert phi.points() == phi.points(3, 3)
    binary = subdiv.refine(bspline(2, arity=2), [0, 1, 2, 3], steps=1)
    assert binary.points() == [Fraction(int(i), 2) for i in binary.indices()]
    plain = Sequence(np.array([1.0, 2.0]), 3)  # old two-argument construction still works
    assert plain.points(1) == [Fraction(1), Fraction(4, 3)] and plain.arity is None


@pytest.mark.parametrize("package", ["subdiv", "subdiv.repro"])
def test_package_docstring_lists_every_module(package):
    """``help(subdiv)`` and ``help(subdiv.repro)`` name every module of the package."""
    import importlib
    import pkgutil

    pkg = importlib.import_module(package)
    modules = [m.name for m in pkgutil.iter_modules(pkg.__path__) if not m.name.startswith("_")]
    missing = [
        m
        for m in modules
        if not any(
            line.split()[:1] == [m] or f"``{m}``" in line or f":mod:`{m}`" in line or f"{package}.{m}" in line
            for line in pkg.__doc__.splitlines()
        )
    ]
    assert not missing, f"{package} docstring does not list: {missing}"
    # and every module the docstring's module list names exists (no stale entries)
    listed = [
        line.split()[0]
        for line in pkg.__doc__.split("Modules\n-------\n", 1)[-1].splitlines()
        if line[:1].isalpha() or line.startswith("_")
    ]
    every = [m.name for m in pkgutil.iter_modules(pkg.__path__)]
    stale = [name for name in listed if name not in every]
    assert not stale, f"{package} docstring lists modules that do not exist: {stale}"
