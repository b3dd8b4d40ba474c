"""Ledger checker kinds for displayed proof steps (see subdiv.repro.ledger).

``proof_step`` checks one displayed relation of a proof -- ``lhs == rhs``, ``lhs <= rhs`` or
``lhs >= rhs`` -- written in a tiny expression language over exact refinement data, at every
sample of a grid of levels ``i``, parameters ``psi0``, constants ``c``, random seeds and indices.
It is written for Alshammari et al. (2025), Sect. 5, whose proofs manipulate the divided
differences (2) of the level-i data ``g^i`` and of ``g^{i+1} = R_A g^i`` (rules (4)).

Each expression is compiled once to a Python function over exact ``fmpq`` rationals (python-flint);
a definition's values are memoised per sample, ``c`` and index.
"""

from __future__ import annotations

import ast
import itertools
import random
from fractions import Fraction
from functools import lru_cache

from flint import fmpq

from ..families import alshammari_b_mask_sect5, alshammari_rules
from ..rational import format_rational, parse_rational
from ..refine import Sequence, refine
from .config import ConfigError

# The paper's own definitions (Alshammari (1), (2)) at level i (lower case: g^i) and level i+1
# (upper case: G = g^{i+1} = R_A g^i; B = R_B g^i with the mask B printed after (15)).
BASE_DEFS = {
    "Dg(n)": "3**i*(g(n)-g(n-1))",
    "D2g(n)": "3**(2*i)*(g(n-1)-2*g(n)+g(n+1))",
    "DG(n)": "3**(i+1)*(G(n)-G(n-1))",
    "D2G(n)": "3**(2*(i+1))*(G(n-1)-2*G(n)+G(n+1))",
    "DB(n)": "3**(i+1)*(B(n)-B(n-1))",
    "D2B(n)": "3**(2*(i+1))*(B(n-1)-2*B(n)+B(n+1))",
    "nD3g(n)": "D3g(n)-D3g(n-1)",  # nabla of (1), unscaled, applied to D^3 g^i
    "nD3G(n)": "D3G(n)-D3G(n-1)",
}

# D^3 is never defined in the paper: the natural readings (each is evidence; see ``readings``)
READINGS = {
    # D applied to D^2 (2): 3^i (D^2 g_n - D^2 g_(n-1)) = 3^3i (g_(n+1) - 3 g_n + 3 g_(n-1) - g_(n-2))
    "D(D2)": {"D3g(n)": "3**i*(D2g(n)-D2g(n-1))", "D3G(n)": "3**(i+1)*(D2G(n)-D2G(n-1))"},
    # D^2 applied to D (2): the same sequence, written the other way round
    "D2(D)": {
        "D3g(n)": "3**(2*i)*(Dg(n-1)-2*Dg(n)+Dg(n+1))",
        "D3G(n)": "3**(2*(i+1))*(DG(n-1)-2*DG(n)+DG(n+1))",
    },
    # forward: the four points n-1 .. n+2
    "forward": {
        "D3g(n)": "3**(3*i)*(g(n+2)-3*g(n+1)+3*g(n)-g(n-1))",
        "D3G(n)": "3**(3*(i+1))*(G(n+2)-3*G(n+1)+3*G(n)-G(n-1))",
    },
    # centred third difference on n-2 .. n+2
    "centred": {
        "D3g(n)": "3**(3*i)*(g(n+2)-2*g(n+1)+2*g(n-1)-g(n-2))/2",
        "D3G(n)": "3**(3*(i+1))*(G(n+2)-2*G(n+1)+2*G(n-1)-G(n-2))/2",
    },
}

# the labelling of (17)/(18): their rules 3n, 3n+1, 3n+2 hold at (4)'s indices 3n-1, 3n, 3n+1, i.e.
# for the level-(i+1) data indexed one place later (G(n-1), B(n-1) in (4)'s indices)
_LABELS_18 = {
    "DG(n)": "3**(i+1)*(G(n-1)-G(n-2))",
    "D2G(n)": "3**(2*(i+1))*(G(n-2)-2*G(n-1)+G(n))",
    "DB(n)": "3**(i+1)*(B(n-1)-B(n-2))",
    "D2B(n)": "3**(2*(i+1))*(B(n-2)-2*B(n-1)+B(n))",
}
for _name in list(READINGS):
    _shifted = dict(_LABELS_18, **READINGS[_name])
    if "DG(" not in READINGS[_name]["D3G(n)"] and "D2G(" not in READINGS[_name]["D3G(n)"]:
        # a reading written on G itself: the level-(i+1) data one index later
        _shifted["D3G(n)"] = READINGS[_name]["D3G(n)"].replace("G(", "Gs(")
        _shifted["Gs(n)"] = "G(n-1)"
    READINGS[_name + "|(18)"] = _shifted
del _name, _shifted

_OPS = {
    ast.Eq: ("==", lambda a, b: a == b),
    ast.LtE: ("<=", lambda a, b: a <= b),
    ast.GtE: (">=", lambda a, b: a >= b),
}
_INFIX = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*"}
_SEQUENCES = ("g", "G", "B")
_SCALARS = ("i", "psi", "c")
_WINDOW = 40  # random level-i data on indices -_WINDOW .. _WINDOW
_ASSUME_RANGE = 12  # assumptions are checked on indices -12 .. 12 (where computable)


class _Missing(Exception):
    """A value outside the data (the index is skipped)."""


def _err(claim, key, value, what):
    return ConfigError(f"config/claims.yaml: {claim['id']}.{key}: {value!r}: {what}")


_COMPILED: dict = {}  # (text, funcs, scalars) -> evaluator: every reading of every claim shares its defs


def _compile(text: str, claim, key: str, funcs: set, scalars: set):
    """:func:`_compile_expression`, once per expression, function names and scalars (errors are not kept)."""
    cache_key = (str(text), frozenset(funcs), frozenset(scalars))
    if cache_key not in _COMPILED:
        if len(_COMPILED) > 4096:
            _COMPILED.clear()
        _COMPILED[cache_key] = _compile_expression(text, claim, key, funcs, scalars)
    return _COMPILED[cache_key]


def _compile_expression(text: str, claim, key: str, funcs: set, scalars: set):
    """Parse ``text`` into an evaluator ``f(x, i, psi, c, F) -> fmpq``; only numbers, + - * / **, unary
    minus, abs(), calls of ``funcs`` and the names ``scalars`` are allowed.

    The expression is compiled once to one Python function (exact ``fmpq`` arithmetic, left operand
    first, as written): ``x`` is the value of the free name (the one of ``scalars`` that is not in
    :data:`_SCALARS`), ``F`` maps a name of ``funcs`` to its function of one index."""
    try:
        tree = ast.parse(str(text), mode="eval").body
    except SyntaxError as err:
        raise _err(claim, key, text, f"not an expression ({err.msg})") from None
    consts: dict = {}
    local = {name: f"s_{name}" for name in _SCALARS}

    def build(node) -> str:
        if (
            isinstance(node, ast.Constant)
            and isinstance(node.value, int)
            and not isinstance(node.value, bool)
        ):
            name = f"k{len(consts)}"
            consts[name] = fmpq(node.value)
            return name
        if isinstance(node, ast.Name):
            if node.id not in scalars:
                raise _err(claim, key, text, f"unknown name {node.id!r} (allowed: {sorted(scalars)})")
            return local.get(node.id, "x")
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            inner = build(node.operand)
            return f"(-{inner})" if isinstance(node.op, ast.USub) else inner
        if isinstance(node, ast.BinOp) and isinstance(
            node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)
        ):
            a, b = build(node.left), build(node.right)
            if isinstance(node.op, ast.Div):
                return f"_div({a}, {b})"
            if isinstance(node.op, ast.Pow):
                return f"_pow({a}, {b})"
            return f"({a} {_INFIX[type(node.op)]} {b})"
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and not node.keywords:
            fname = node.func.id
            args = [build(a) for a in node.args]
            if fname == "abs" and len(args) == 1:
                return f"abs({args[0]})"
            if fname == "max" and args:
                return f"max(({', '.join(args)},))"
            if fname not in funcs:
                raise _err(
                    claim,
                    key,
                    text,
                    f"unknown function {fname!r} (allowed: abs, max, {', '.join(sorted(funcs))})",
                )
            if len(args) != 1:
                raise _err(claim, key, text, f"{fname} takes one index")
            return f"F[{fname!r}]({args[0]})"
        raise _err(claim, key, text, f"{ast.dump(node)[:40]}...: not allowed in the expression language")

    body = build(tree)
    namespace = dict(consts, _div=_div, _pow=_pow)
    exec(f"def evaluate(x, s_i, s_psi, s_c, F):\n    return {body}\n", namespace)  # noqa: S102
    return namespace["evaluate"]


def _div(x, y):
    if y == 0:
        raise _Missing("division by zero")
    return x / y


def _pow(x, y):
    if y.denominator != 1:
        raise ValueError("non-integer power")
    return x ** int(y)


def _parse_def(key: str, claim):
    head = str(key).strip()
    if not (head.endswith(")") and "(" in head):
        raise _err(claim, "defs", key, "a definition is named like 'D3g(n)'")
    name, arg = head[:-1].split("(", 1)
    if not name.isidentifier() or not arg.strip().isidentifier():
        raise _err(claim, "defs", key, "a definition is named like 'D3g(n)'")
    if arg.strip() in _SCALARS:
        raise _err(claim, "defs", key, f"the argument must not be one of the scalars {', '.join(_SCALARS)}")
    return name.strip(), arg.strip()


def _relation(text: str, claim, key: str, funcs: set, scalars: set):
    try:
        tree = ast.parse(str(text), mode="eval").body
    except SyntaxError as err:
        raise _err(claim, key, text, f"not a relation ({err.msg})") from None
    if not (isinstance(tree, ast.Compare) and len(tree.ops) == 1 and type(tree.ops[0]) in _OPS):
        raise _err(claim, key, text, "must be 'lhs == rhs', 'lhs <= rhs' or 'lhs >= rhs'")
    sym, fn = _OPS[type(tree.ops[0])]
    lhs = _compile(ast.unparse(tree.left), claim, key, funcs, scalars)
    rhs = _compile(ast.unparse(tree.comparators[0]), claim, key, funcs, scalars)
    return sym, fn, lhs, rhs


def _sample(kind: str, rng: random.Random) -> list[Fraction]:
    size = 2 * _WINDOW + 1
    if kind == "random":
        return [Fraction(rng.randint(-30, 30), rng.randint(1, 6)) for _ in range(size)]
    incr = [Fraction(rng.randint(1, 30), rng.randint(1, 6)) for _ in range(size)]
    if kind == "increasing":
        return list(itertools.accumulate(incr))
    if kind == "convex":
        return list(itertools.accumulate(itertools.accumulate(incr)))
    raise ValueError(kind)


def _table(seq: Sequence) -> dict:
    return {seq.start + k: v for k, v in enumerate(seq.values)}


@lru_cache(maxsize=256)
def _data_tables(sample: str, seed: int, psi: Fraction) -> dict:
    """The level-i data g (seeded), g^{i+1} = R_A g (rules (4)) and R_B g, by index (shared by every reading)."""
    rng = random.Random(1000 * seed + 7)
    g = Sequence.from_values(_sample(sample, rng), start=-_WINDOW)
    return {
        "g": _table(g),
        "G": _table(refine(alshammari_rules(psi), g, 1)),
        "B": _table(refine(alshammari_b_mask_sect5(), g, 1)),
    }


def _to_fmpq(value: Fraction) -> fmpq:
    return fmpq(value.numerator, value.denominator)


def _to_fraction(value: fmpq) -> Fraction:
    return Fraction(int(value.p), int(value.q))


@lru_cache(maxsize=256)
def _exact_tables(sample: str, seed: int, psi: Fraction) -> dict:
    """:func:`_data_tables` in ``fmpq`` (exact, and much faster to compute with than Fraction)."""
    return {
        name: {k: _to_fmpq(v) for k, v in table.items()}
        for name, table in _data_tables(sample, seed, psi).items()
    }


def _lookup(name: str, table: dict):
    """The function of one index of a sequence (``g``, ``G``, ``B``): its value, _Missing outside the data."""

    def value(idx):
        if idx.denominator != 1:
            raise ValueError(f"non-integer index {idx}")
        try:
            return table[int(idx)]
        except KeyError:
            raise _Missing(name) from None

    return value


def _memoised(evaluate, level: fmpq, psi: fmpq, c: fmpq, functions: dict):
    """The function of one index of a definition at fixed ``i``, ``psi``, ``c``: evaluated once per index
    (a value outside the data is remembered as its _Missing)."""
    memo: dict = {}

    def value(idx):
        if idx.denominator != 1:
            raise ValueError(f"non-integer index {idx}")
        n = int(idx)
        try:
            result = memo[n]
        except KeyError:
            try:
                result = evaluate(idx, level, psi, c, functions)
            except _Missing as err:
                result = err
            memo[n] = result
        if type(result) is _Missing:
            raise result
        return result

    return value


def _functions(tables: dict, compiled: dict, level: fmpq, psi: fmpq, c: fmpq) -> dict:
    """Every callable name of a sample at one ``c``: the sequences (they win over a definition of the same
    name), then the definitions."""
    functions: dict = {name: _lookup(name, table) for name, table in tables.items()}
    for name, (_arg, evaluate) in compiled.items():
        if name not in functions:
            functions[name] = _memoised(evaluate, level, psi, c, functions)
    return functions


def k_proof_step(claim, ctx):
    """One displayed step of a proof (Alshammari (17)-(26), proofs of Lemmas 2, 5 and Theorem 7):
    the relation ``relation`` (``lhs == rhs``, ``<=`` or ``>=``) at every sample.

    The data are ``g(n)`` = level-i data (seeded random exact rationals on -40..40, ``sample``:
    random | increasing | convex), ``G(n)`` = ``R_A g`` (the rules (4), exact, via
    :func:`subdiv.refine.refine` of :func:`subdiv.families.alshammari_rules`) and ``B(n)`` = ``R_B g``
    with the mask B printed after (15).  The paper's divided differences (2) are built in (``Dg``,
    ``D2g``, ``DG``, ``D2G``, ``DB``, ``D2B``; ``nD3g(n) = D3g(n) - D3g(n-1)`` is the nabla of (1));
    ``defs`` adds or overrides operators (``'name(arg)': expression``).  ``D^3`` is not defined in
    the paper: ``readings`` (names of :data:`READINGS` or mappings of defs) are the readings tried;
    the statement counts as holding if it holds under at least one reading, and the computed column
    reports every reading (the first counterexample of each).

    The grid: ``levels`` (i), ``psi0`` (values), ``c`` (values; or ``c_min``: c is the largest value
    of that expression over the assumption window, i.e. the smallest c for which an assumption of
    the form ``X >= Y / c`` holds), seeds ``seed .. seed+count-1``, and the indices ``indices``
    ([lo, hi]) of the free variable ``var`` (default j; indices whose values fall outside the data are
    skipped).  ``assume`` relations (e.g. the induction hypothesis) must hold on indices -12..12 of a
    sample, else the sample is skipped.  A claim no sample tests is a configuration error.

    Returns ``(computed, ok, note)``; ``ok`` is ``holds == published`` (published true/false).
    """
    pub = claim["published"]
    if not isinstance(pub, bool):
        raise _err(claim, "published", pub, "must be true or false for this kind")
    var = str(claim.get("var", "j"))
    user_defs = dict(claim.get("defs") or {})
    raw_readings = claim.get("readings", ["D(D2)"])
    readings = []
    for r in raw_readings:
        if isinstance(r, str):
            if r not in READINGS:
                raise _err(claim, "readings", r, f"unknown reading; known: {', '.join(READINGS)}")
            readings.append((r, READINGS[r]))
        elif isinstance(r, dict) and len(r) == 1:
            ((name, defs),) = r.items()
            readings.append((str(name), dict(defs)))
        else:
            raise _err(claim, "readings", r, "a reading is a name or {name: {defs}}")
    levels = [int(v) for v in claim.get("levels", [0, 1, 2])]
    psis = [parse_rational(v) for v in claim.get("psi0", ["2/7", "4/7", "5/7", "6/7"])]
    cs = [parse_rational(v) for v in claim.get("c", ["1"])]
    lo, hi = (int(v) for v in claim.get("indices", [-4, 4]))
    seeds = range(int(claim.get("seed", 1)), int(claim.get("seed", 1)) + int(claim.get("count", 4)))
    sample = str(claim.get("sample", "random"))
    if sample not in ("random", "increasing", "convex"):
        raise _err(claim, "sample", sample, "use random, increasing or convex")

    if var in _SCALARS:
        raise _err(claim, "var", var, f"must not be one of the scalars {', '.join(_SCALARS)}")
    assume_indices = [fmpq(n) for n in range(-_ASSUME_RANGE, _ASSUME_RANGE + 1)]
    results = []
    tested_total = 0
    for rname, rdefs in readings:
        defs_text = dict(BASE_DEFS)
        defs_text.update(rdefs)
        defs_text.update(user_defs)
        parsed = {}
        for key, body in defs_text.items():
            name, arg = _parse_def(key, claim)
            parsed[name] = (arg, body)
        funcs = set(_SEQUENCES) | set(parsed)
        compiled = {
            name: (arg, _compile(body, claim, "defs", funcs, set(_SCALARS) | {arg}))
            for name, (arg, body) in parsed.items()
        }
        scalars = set(_SCALARS) | {var}
        rel = _relation(claim["relation"], claim, "relation", funcs, scalars)
        assumes = [_relation(a, claim, "assume", funcs, scalars) for a in claim.get("assume", [])]
        c_min = _compile(claim["c_min"], claim, "c_min", funcs, scalars) if claim.get("c_min") else None

        failure, tested = None, 0
        for seed, psi, level in itertools.product(seeds, psis, levels):
            if failure:
                break
            tables = _exact_tables(sample, seed, psi)
            level_q, psi_q = fmpq(level), _to_fmpq(psi)
            by_c: dict = {}  # c -> the functions of every name (a definition's values memoised by index)

            def functions(c, tables=tables, level_q=level_q, psi_q=psi_q, by_c=by_c, compiled=compiled):
                if c not in by_c:
                    by_c[c] = _functions(tables, compiled, level_q, psi_q, c)
                return by_c[c]

            c_values = [_to_fmpq(c) for c in cs]
            if c_min is not None:
                one = fmpq(1)
                funcs_one = functions(one)
                vals = []
                for n in assume_indices:
                    try:
                        vals.append(c_min(n, level_q, psi_q, one, funcs_one))
                    except _Missing:
                        continue
                c_values = [max(vals)] if vals and max(vals) > 0 else []
            for c in c_values:
                funcs_c = functions(c)
                ok_assume = True
                for _sym, fn, lhs, rhs in assumes:
                    for n in assume_indices:
                        try:
                            a, b = lhs(n, level_q, psi_q, c, funcs_c), rhs(n, level_q, psi_q, c, funcs_c)
                        except _Missing:
                            continue
                        if not fn(a, b):
                            ok_assume = False
                            break
                    if not ok_assume:
                        break
                if not ok_assume:
                    continue
                sym, fn, lhs, rhs = rel
                for n in range(lo, hi + 1):
                    n_q = fmpq(n)
                    try:
                        a, b = lhs(n_q, level_q, psi_q, c, funcs_c), rhs(n_q, level_q, psi_q, c, funcs_c)
                    except _Missing:
                        continue
                    tested += 1
                    if not fn(a, b):
                        failure = (level, psi, _to_fraction(c), seed, n, _to_fraction(a), _to_fraction(b))
                        break
                if failure:
                    break
        tested_total += tested
        if failure:
            level, psi, c, seed, n, a, b = failure
            results.append(
                (
                    rname,
                    False,
                    f"`{rname}`: fails at $i = {level}$, $\\psi_0 = {format_rational(psi)}$, "
                    f"$c = {format_rational(c)}$, seed {seed}, ${var} = {n}$: "
                    f"$\\mathrm{{lhs}} = {format_rational(a)}$, $\\mathrm{{rhs}} = {format_rational(b)}$",
                )
            )
        else:
            results.append((rname, tested > 0, f"`{rname}`: holds at {tested} samples"))
    if tested_total == 0:
        raise _err(
            claim,
            "relation",
            claim["relation"],
            "no sample tested it (indices outside the data, or no sample meets 'assume')",
        )
    holds = any(ok for _, ok, _ in results)
    note = "holds if it holds under one reading of $D^3$" if len(readings) > 1 else ""
    return "; ".join(text for _, _, text in results), holds == pub, note


CHECKS: dict = {"proof_step": k_proof_step}
