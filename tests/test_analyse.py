r"""``subdiv analyse`` as the analysis page of one scheme: the Hölder exponent, the symbol factored
over the rationals, refinement rules in and out (``--rules``), ``--latex``, the meaning of every
property; and ``plot --derivative 0,1,2`` / ``plot -o x.svg``.

The pinned values are computed independently of the code under test:

- factorisations from the papers' closed forms -- Pitolli (2.16) ``b_3 = (1+z+z^2)^4/27``,
  Pitolli (5.4) ``a_{gamma,N}``, Alshammari (8) ``R_A(psi_0)`` -- and irreducibility of the quadratic
  rest from its discriminant;
- the Hölder exponents by hand from the same closed forms: when the difference scheme
  ``d_k = m^k a/(1+z+z^2)^(k+1)`` has three taps its matrices are ``1 x 1`` and
  ``JSR = max |tap|`` (``alpha = k - log_3 JSR``);
- the rules against exact refinement (:func:`subdiv.refine.refine`) and against the rules as
  printed in the papers (Alshammari (4), Pitolli (5.5)), which are compared with the symbol (8)
  and with the Deslauriers--Dubuc scheme built from Lagrange weights;
- the LaTeX against an evaluation of the formula written here (not by :mod:`subdiv.latex`) and
  against latex2mathml, an independent LaTeX parser.
"""

from __future__ import annotations

import json
import math
import re
from fractions import Fraction

import jsonschema
import latex2mathml.converter
import pytest

from subdiv.analysis import analyse, format_report, holder_exponent, symbol_factorisation
from subdiv.cli import json_schema, main
from subdiv.families import (
    FAMILIES,
    a_gamma_n_symbol,
    alshammari_rules,
    alshammari_symbol,
    bspline,
    deslauriers_dubuc,
    four_point_ternary,
    make_mask,
    mask_from_rules,
    rules_from_mask,
)
from subdiv.latex import mask_latex, rules_latex, scheme_latex, symbol_latex
from subdiv.mask import Mask
from subdiv.refine import refine
from subdiv.rules import format_rules, mask_from_rule_text, parse_rules

B3 = "1/27 4/27 10/27 16/27 19/27 16/27 10/27 4/27 1/27"

#: Alshammari et al. (2025), eq. (4): the rules of R_A as printed (TeX source of the paper)
ALSHAMMARI_RULES_4 = (
    r"$$\begin{cases} g_{3n}^{i+1} = \frac{1}{81}((21\psi_0)g_{n-1}^i + (81 - 42\psi_0)g_n^i + (21\psi_0)g_{n+1}^i), "
    r"\\ g_{3n+1}^{i+1} = \frac{1}{81}((-5 + 14\psi_0)g_{n-1}^i + (60 - 21\psi_0)g_n^i + 30g_{n+1}^i "
    r"+ (-4 + 7\psi_0)g_{n+2}^i), \\ g_{3n+2}^{i+1} = \frac{1}{81}((-4 + 7\psi_0)g_{n-1}^i + 30g_n^i "
    r"+ (60 - 21\psi_0)g_{n+1}^i + (-5 + 14\psi_0)g_{n+2}^i). \end{cases} \quad (4)$$"
)
#: Pitolli (2014), eq. (5.5): the ternary 4-point scheme of Hassan et al. as printed
PITOLLI_RULES_5_5 = (
    r"$$\begin{cases} \lambda_{3\alpha}^{k+1} = \lambda_{\alpha}^k, \\ \lambda_{3\alpha+1}^{k+1} = "
    r"\frac{-1-3\mu}{18} \lambda_{\alpha-1}^k + \frac{13+9\mu}{18} \lambda_{\alpha}^k + \frac{7-9\mu}{18} "
    r"\lambda_{\alpha+1}^k + \frac{-1+3\mu}{18} \lambda_{\alpha+2}^k, \\ \lambda_{3\alpha+2}^{k+1} = "
    r"\frac{-1+3\mu}{18} \lambda_{\alpha-1}^k + \frac{7-9\mu}{18} \lambda_{\alpha}^k + \frac{13+9\mu}{18} "
    r"\lambda_{\alpha+1}^k + \frac{-1-3\mu}{18} \lambda_{\alpha+2}^k. \end{cases} \tag{5.5}$$"
)


def run_cli(capsys, *args):
    try:
        code = main(list(args))
    except SystemExit as exc:  # argparse refuses an option value (one line, status 2)
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


# -- three masks of the literature, values computed by hand from the papers' closed forms --------
def _is_irreducible_quadratic(c0: int, c1: int, c2: int) -> bool:
    disc = c1 * c1 - 4 * c0 * c2
    return disc < 0 or math.isqrt(disc) ** 2 != disc


#: name -> (mask, factorisation, alpha exact text, alpha value, rules as text)
LITERATURE = {
    # Pitolli (2.16), N = 3: b_3 = (1+z+z^2)^4 / 27; d_3 = 27 b_3/(1+z+z^2)^4 = 1: JSR 1, alpha = 3
    "cubic B-spline b_3 (Pitolli (2.16))": (
        bspline(3),
        "1/27 * (1 + z + z^2)^4",
        "3 - log_3(1)",
        3.0,
        [
            "g_{3n} = 10/27 g_{n-2} + 16/27 g_{n-1} + 1/27 g_{n}",
            "g_{3n+1} = 4/27 g_{n-2} + 19/27 g_{n-1} + 4/27 g_{n}",
            "g_{3n+2} = 1/27 g_{n-2} + 16/27 g_{n-1} + 10/27 g_{n}",
        ],
    ),
    # Alshammari (8) at psi_0 = 0 (R_D, the ternary 4-point Deslauriers-Dubuc scheme):
    # (1+z+z^2)^4/81 * (-4 z^-5 + 11 z^-4 - 4 z^-3); d_3 = 27/81 (-4, 11, -4): JSR 11/3
    "4-point Deslauriers-Dubuc R_D (Alshammari (4), (8), psi_0 = 0)": (
        deslauriers_dubuc(4, 3),
        "-1/81 * z^-5 * (1 + z + z^2)^4 * (4 - 11z + 4z^2)",
        "3 - log_3(11/3)",
        4 - math.log(11) / math.log(3),
        [
            "g_{3n} = g_{n}",
            "g_{3n+1} = -5/81 g_{n-1} + 20/27 g_{n} + 10/27 g_{n+1} - 4/81 g_{n+2}",
            "g_{3n+2} = -4/81 g_{n-1} + 10/27 g_{n} + 20/27 g_{n+1} - 5/81 g_{n+2}",
        ],
    ),
    # Pitolli (5.4), gamma = 1/4, N = 3: (1+z+z^2)^3 (1/4 + 5/2 z + 1/4 z^2)/27;
    # d_2 = 9 a/(1+z+z^2)^3 = (1/12, 5/6, 1/12): JSR 5/6
    "a_{1/4,3} (Pitolli (5.4))": (
        a_gamma_n_symbol("1/4", 3),
        "1/108 * (1 + z + z^2)^3 * (1 + 10z + z^2)",
        "2 - log_3(5/6)",
        2 - math.log(5 / 6) / math.log(3),
        # (1+z+z^2)^3 (1 + 10z + z^2) = 1 + 13z + 37z^2 + 70z^3 + 82z^4 + ...: a_(r-3j) by hand
        [
            "g_{3n} = 37/108 g_{n-2} + 35/54 g_{n-1} + 1/108 g_{n}",
            "g_{3n+1} = 13/108 g_{n-2} + 41/54 g_{n-1} + 13/108 g_{n}",
            "g_{3n+2} = 1/108 g_{n-2} + 35/54 g_{n-1} + 37/108 g_{n}",
        ],
    ),
}


def test_the_literature_masks_are_the_papers_closed_forms():
    """The three masks above are what the cited closed forms give (so the pins below are theirs)."""
    b3, rd, agn = (entry[0] for entry in LITERATURE.values())
    assert b3 == Mask.from_coefficients(B3)
    assert rd == alshammari_symbol(0)  # Lagrange weights = Alshammari (8) at psi_0 = 0
    assert _is_irreducible_quadratic(4, -11, 4) and _is_irreducible_quadratic(1, 10, 1)
    assert agn.symbol(2) == Fraction(7**3 * (1 + 20 + 4), 108)


@pytest.mark.parametrize("name", sorted(LITERATURE))
def test_analyse_shows_alpha_factorisation_and_rules(name, capsys):
    mask, factored, exact, alpha, rules = LITERATURE[name]
    code, out, err = run_cli(
        capsys,
        "analyse",
        "--mask",
        " ".join(mask.coefficient_strings()),
        "--offset",
        str(mask.offset),
        "--quiet",
    )
    assert code == 0 and err == ""
    assert f"symbol a(z)               : {factored}\n" in out
    assert f"Hölder exponent alpha     : {exact} = {alpha:.6f} (exact:" in out
    assert "\n".join(f"  {rule}" for rule in rules) in out
    code, out, _ = run_cli(
        capsys,
        "analyse",
        "--mask",
        " ".join(mask.coefficient_strings()),
        "--offset",
        str(mask.offset),
        "--json",
        "--quiet",
    )
    report = json.loads(out)
    jsonschema.validate(report, json_schema("analyse"))
    assert report["symbol_factorisation"]["text"] == factored and report["rules"] == rules
    assert report["holder_exponent"]["status"] == "exact" and report["holder_exponent"]["exact"] == exact
    assert report["holder_exponent"]["alpha_exact"] == pytest.approx(alpha, abs=1e-12)


@pytest.mark.parametrize("name", sorted(LITERATURE))
def test_rules_are_the_refinement_step(name):
    """Applying the printed rules to data gives exactly one refinement step (refine, computed
    by convolution, independently of the rules)."""
    mask = LITERATURE[name][0]
    data = [Fraction(v) for v in (3, -1, 4, 1, -5, 9, 2, -6, 5, 3)]
    fine = refine(mask, data, steps=1, boundary="full")
    values = dict(zip((int(i) for i in fine.indices()), fine.values))
    rules, m = parse_rules("; ".join(LITERATURE[name][4]))
    checked = 0
    for n in range(-20, 30):
        for r, rule in rules.items():
            if all(0 <= n + j < len(data) for j in rule) and m * n + r in values:
                assert sum(w * data[n + j] for j, w in rule.items()) == values[m * n + r]
                checked += 1
    assert checked >= 12


def test_holder_exponent_is_what_subdiv_regularity_computes(capsys):
    """Same numbers as ``subdiv regularity --json`` (same defaults), without the timing."""
    for family, params in (("four_point_ternary", ["mu=7/81"]), ("a_tilde_4", [])):
        args = ["--family", family, *[x for p in params for x in ("--param", p)]]
        _, out, _ = run_cli(capsys, "regularity", *args, "--json")
        reg = json.loads(out)
        _, out, _ = run_cli(capsys, "analyse", *args, "--json", "--quiet", "--max-L", "3")
        holder = json.loads(out)["holder_exponent"]
        for key in (
            "alpha_lower",
            "alpha_upper",
            "exact",
            "jsr_lower_exact",
            "jsr_upper_exact",
            "method",
            "k",
        ):
            assert holder[key] == reg[key], (family, key)
        assert "seconds" not in holder
    # and the number itself, by hand: the 4-point difference matrices of (5.5) have the eigenvalues
    # (3 mu - 1)/2, 9 mu (T_0) and (1 - 9 mu)/2, (3 - 15 mu)/2 (T_1); at mu = 7/81 the largest modulus
    # 23/27 is the JSR (the polytope closes on it), so alpha = 2 - log_3(23/27)
    mu = Fraction(7, 81)
    rho = max(abs(3 * mu - 1) / 2, abs(9 * mu), abs(1 - 9 * mu) / 2, abs(3 - 15 * mu) / 2)
    _, out, _ = run_cli(
        capsys, "analyse", "--family", "four_point_ternary", "--param", "mu=7/81", "--json", "--quiet"
    )
    holder = json.loads(out)["holder_exponent"]
    assert (holder["status"], holder["exact"]) == ("exact", f"2 - log_3({rho})")
    assert holder["alpha_exact"] == pytest.approx(2 - math.log(rho) / math.log(3), abs=1e-12)


def test_unproven_alpha_is_printed_as_a_certified_bracket():
    """Pitolli's a~ (Sect. 3): the polytope does not close at a rational rho -- a bracket, said so."""
    mask = make_mask("a_tilde")
    holder = holder_exponent(mask)
    assert holder["status"] == "bracket" and holder["exact"] is None
    assert 0 < holder["alpha_lower"] <= holder["alpha_upper"] < 1  # C^0 certified, not C^1 (factor power 1)
    line = next(x for x in format_report(analyse(mask, max_L=3)).splitlines() if x.startswith("Hölder"))
    low, high = re.findall(r"\d+\.\d+", line)[:2]
    assert "a certified bracket, not proven exact" in line and float(low) <= float(high)


def test_no_holder_skips_alpha_and_broken_masks_have_none(capsys):
    _, out, _ = run_cli(capsys, "analyse", "--mask", B3, "--json", "--no-holder")
    assert json.loads(out)["holder_exponent"] is None
    code, out, _ = run_cli(capsys, "analyse", "--mask", "1 2 3", "--json")
    report = json.loads(out)
    jsonschema.validate(report, json_schema("analyse"))
    assert code == 2 and report["holder_exponent"]["status"] == "none"


# -- factorisation -----------------------------------------------------------------------------
@pytest.mark.parametrize("psi0", ["0", "1/2", "5/7", "-1/5", "4/7"])
def test_factorisation_of_alshammari_matches_symbol_8(psi0):
    """(8): (1+z+z^2)^4/81 ((7psi-4) z^-3 + (11-14psi) z^-4 + (7psi-4) z^-5); at 4/7 the rest is
    constant and at 5/7 it is (1+z+z^2) itself: b_4 shifted."""
    p = Fraction(psi0)
    f = symbol_factorisation(alshammari_rules(psi0))
    assert f.expand() == alshammari_symbol(psi0).symbol
    rest = [7 * p - 4, 11 - 14 * p, 7 * p - 4]
    if rest[0] == 0:
        assert (f.box_power, f.factors, f.shift, f.scalar) == (4, (), -4, Fraction(3, 81))
    elif psi0 == "5/7":
        assert (f.box_power, f.factors, f.shift, f.scalar) == (5, (), -5, Fraction(1, 81))
    else:
        ((coeffs, power),) = f.factors
        assert f.box_power == 4 and power == 1 and f.shift == -5
        assert [f.scalar * c for c in coeffs] == [c / 81 for c in rest]


def test_factorisation_of_every_named_family_multiplies_back():
    for name, fam in FAMILIES.items():
        params = {p: {"N": 3, "arity": 3, "points": 4}.get(p, "1/4") for p in fam.params}
        mask = make_mask(name, **params)
        f = symbol_factorisation(mask)
        assert f.expand() == mask.symbol and f.box_power == mask.factor_power(), name
        assert all(coeffs[-1] > 0 and math.gcd(*coeffs) == 1 for coeffs, _ in f.factors), name


# -- rules: the papers' printed rules, round trips, errors -------------------------------------
@pytest.mark.parametrize("psi0", ["0", "1/2", "5/7", "-1/5", "3/7"])
def test_alshammari_rules_4_as_printed_give_the_symbol_8(psi0):
    assert mask_from_rule_text(ALSHAMMARI_RULES_4, values={"psi0": psi0}) == alshammari_symbol(psi0)


def test_pitolli_rules_5_5_as_printed():
    """(5.5) at mu = 1/27 is the 4-point Deslauriers-Dubuc scheme (Lagrange weights)."""
    assert mask_from_rule_text(PITOLLI_RULES_5_5, values={"mu": "1/27"}) == deslauriers_dubuc(4, 3)
    assert mask_from_rule_text(PITOLLI_RULES_5_5, values={"mu": "7/81"}) == four_point_ternary("7/81")


def _named_masks():
    for name, fam in sorted(FAMILIES.items()):
        params = {p: {"N": 3, "arity": 3, "points": 4}.get(p, "3/7") for p in fam.params}
        yield name, make_mask(name, **params)
    yield "binary 4-point", deslauriers_dubuc(4, 2)
    yield "quaternary b_2", bspline(2, arity=4)


@pytest.mark.parametrize(("name", "mask"), list(_named_masks()), ids=[n for n, _ in _named_masks()])
def test_rules_round_trip(name, mask):
    """mask -> rules -> text (plain and TeX) -> rules -> mask, exactly."""
    rules = rules_from_mask(mask)
    assert mask_from_rules(rules, mask.arity) == mask
    for tex in (False, True):
        text = "; ".join(format_rules(mask, tex=tex))
        assert parse_rules(text) == (rules, mask.arity)
        assert format_rules(mask_from_rule_text(text), tex=tex) == format_rules(mask, tex=tex)
    assert mask_from_rule_text(rules_latex(mask)) == mask


def test_cli_rules_round_trip(tmp_path, capsys):
    _, out, _ = run_cli(
        capsys, "analyse", "--family", "alshammari", "--param", "psi0=3/7", "--json", "--quiet", "--no-holder"
    )
    first = json.loads(out)
    _, out, _ = run_cli(
        capsys, "analyse", "--rules", "; ".join(first["rules"]), "--json", "--quiet", "--no-holder"
    )
    again = json.loads(out)
    assert (again["mask"], again["offset"], again["rules"]) == (
        first["mask"],
        first["offset"],
        first["rules"],
    )
    path = tmp_path / "rules4.tex"
    path.write_text(ALSHAMMARI_RULES_4, encoding="utf-8")
    _, out, _ = run_cli(
        capsys,
        "analyse",
        "--rules-file",
        str(path),
        "--param",
        "psi0=3/7",
        "--json",
        "--quiet",
        "--no-holder",
    )
    assert json.loads(out)["mask"] == first["mask"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--rules", "g_{3n} = g_n; g_{3n+1} = g_n"], "no rule for g_{3n+2}"),
        (
            ["--rules", "g_{3n} = g_n; g_{3n+1} = g_n g_{n+1}; g_{3n+2} = g_n"],
            "rule 2 'g_{3n+1} = g_n g_{n+1}'",
        ),
        (
            ["--rules", "g_{3n} = g_n; g_{3n+1} = x g_n; g_{3n+2} = g_n"],
            "give its value with --param x=VALUE",
        ),
        (["--rules", "g_{3n} = g_n + 1; g_{3n+1} = g_n; g_{3n+2} = g_n"], "constant term 1"),
        (["--rules", "g_{3n} = g_{2n}; g_{3n+1} = g_n; g_{3n+2} = g_n"], "right-hand index '2n'"),
        (["--rules", "g_{3n} = g_n; g_{2n+1} = g_n"], "arity 2 differs"),
        (["--rules", "g_{3n} = \\frac{1}{0} g_n"], "division by zero"),
        (["--rules", "g_{3n} = g_n", "--mask", "1 1 1"], "give one of --rules, --mask or --family"),
        (["--rules-file", "/nonexistent/rules.txt"], "no such file"),
        (["--mask", B3, "--json", "--latex"], "either --json or --latex"),
    ],
)
def test_bad_rules_are_one_line_errors(args, message, capsys):
    code, out, err = run_cli(capsys, "analyse", *args)
    assert code == 2 and out == "" and err.startswith("subdiv: error:") and err.count("\n") == 1
    assert message in err


# -- LaTeX --------------------------------------------------------------------------------------
def _evaluate_tex(tex: str, z: Fraction) -> Fraction:
    """Evaluate a product/sum formula in plain LaTeX at ``z`` (written here, independently of
    subdiv.latex): \\frac, \\left( \\right), ^{k}, juxtaposition as multiplication."""
    py = tex.replace(r"\left(", "(").replace(r"\right)", ")")
    py = re.sub(r"\\frac\{(\d+)\}\{(\d+)\}", r"F(\1, \2)", py)
    py = re.sub(r"\^\{(-?\d+)\}", r"**(\1)", py).replace("^", "**")
    py = re.sub(r"(?<=[\dz)])\s*(?=[(zF])", "*", py)  # implicit products
    return eval(py, {"F": Fraction, "z": z})  # noqa: S307 -- our own formula, in a test


@pytest.mark.parametrize(("name", "mask"), list(_named_masks()), ids=[n for n, _ in _named_masks()])
def test_symbol_latex_is_the_symbol(name, mask):
    lhs, rhs = symbol_latex(mask).split(" = ")
    assert lhs == "a(z)"
    for z in (Fraction(2), Fraction(-3), Fraction(1, 2), Fraction(-5, 7)):
        assert _evaluate_tex(rhs, z) == mask.symbol(z), (name, z)


@pytest.mark.parametrize("name", sorted(LITERATURE))
def test_latex_output_parses(name, capsys):
    """--latex: three display formulas; latex2mathml (an independent parser) reads each; the
    entries of the mask read back; the rules read back to the mask."""
    mask = LITERATURE[name][0]
    code, out, _ = run_cli(
        capsys,
        "analyse",
        "--mask",
        " ".join(mask.coefficient_strings()),
        "--offset",
        str(mask.offset),
        "--latex",
    )
    assert code == 0 and out == scheme_latex(mask) + "\n"
    formulas = re.findall(r"\\\[ (.*?) \\\]", out, flags=re.S)
    assert formulas == [mask_latex(mask), symbol_latex(mask), rules_latex(mask)]
    for formula in formulas:
        mathml = latex2mathml.converter.convert(formula)
        assert "<math" in mathml and "merror" not in mathml
    entries = re.fullmatch(
        r"\\\{a_\\alpha\\\}_\{\\alpha=(-?\d+)\}\^\{(-?\d+)\} = \\left\\\{(.*)\\right\\\}", formulas[0]
    )
    low, high, body = int(entries[1]), int(entries[2]), entries[3]
    values = [_tex_number(item) for item in body.split(", ")]
    assert (low, high) == mask.support and values == list(mask.coefficients)
    assert mask_from_rule_text(formulas[2]) == mask


def _tex_number(text: str) -> Fraction:
    match = re.fullmatch(r"(-?)\\frac\{(\d+)\}\{(\d+)\}", text)
    if match:
        return Fraction(int(match[2]), int(match[3])) * (-1 if match[1] else 1)
    return Fraction(int(text))


# -- every property says what it means ----------------------------------------------------------
def test_every_property_line_is_explained(capsys):
    _, out, _ = run_cli(capsys, "analyse", "--family", "alshammari", "--param", "psi0=0", "--quiet")
    lines = out.splitlines()
    named = [i for i, line in enumerate(lines) if re.match(r"^[A-Za-zö /()0-9.-]+?\s+: ", line)]
    assert len(named) >= 13
    for i in named:
        assert lines[i + 1].strip().startswith("(") and lines[i + 1].strip().endswith(")"), lines[i]
    text = " ".join(out.split())
    assert "shape-preservation order : 0 (no data-independent guarantee" in text
    assert "the sign of the first differences" in text
    _, out, _ = run_cli(capsys, "analyse", "--mask", "1 1 1", "--quiet")  # b_0: reproduces nothing
    assert "polynomial reproduction   : degree -1" in out and "not even constant data" in out


# -- plot: several derivatives in one figure, SVG ------------------------------------------------
def test_plot_derivatives_in_one_svg_is_deterministic(tmp_path, capsys):
    paths = [tmp_path / "a.svg", tmp_path / "b.svg"]
    for path in paths:
        code, out, _ = run_cli(
            capsys,
            "plot",
            "--family",
            "bspline",
            "--param",
            "N=3",
            "--derivative",
            "0,1,2",
            "--level",
            "3",
            "-o",
            str(path),
        )
        assert code == 0 and out == f"wrote {path}\n"
    data = paths[0].read_bytes()
    assert data == paths[1].read_bytes() and data.startswith(b"<?xml")
    assert b"<dc:date>" not in data and data.count(b'clip-path="url(#') >= 3  # three panels


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("1,1", "given twice"),
        ("x", "give an order 0..8"),
        ("9", "over the limit of 8"),
        ("0,3", "not certified"),
    ],
)
def test_bad_derivative_lists_are_one_line_errors(value, message, tmp_path, capsys):
    target = tmp_path / "x.svg"
    code, out, err = run_cli(
        capsys, "plot", "--mask", B3, "--derivative", value, "--level", "2", "-o", str(target)
    )
    assert code == 2 and err.count("\n") == 1 and message in err and not target.exists()
