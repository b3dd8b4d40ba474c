"""Parse-time checks of the whole workflow configuration (the Snakefile calls
:func:`load_workflow_config`).

Every key closed (JSON schemas in ``config/schemas``, and per claim kind here), every
cross-reference resolved (masks, result files, compute names, data sets, captions, families and
their parameters), every caption formula typeset (:func:`subdiv.repro.mathml.to_html`) and every
size bounded (sweep points, chunk jobs, figure values and bytes), before Snakemake builds a DAG; each problem is one :class:`~subdiv.repro.config.ConfigError`
line naming file, key path and value.

- :func:`load_workflow_config` -- load and check every config file once (the Snakefile's entry point).
- :func:`check_workflow` -- the cross-references and budgets of the loaded files.
- :func:`check_claim_args` -- the arguments of each claim or finding against its kind.
- :func:`check_output_directory` -- the output directory is a writable (or creatable) directory.
- :data:`KIND_ARGS`, :data:`MASKS_OF_KINDS`, :data:`PUBLISHED_KEYS` -- what each claim kind takes.
- :data:`MAX_SWEEP_POINTS`, :data:`MAX_CHUNK_JOBS`, :data:`MAX_CLAIM_GRID_POINTS`,
  :data:`DEFAULT_MAX_BYTES` -- the parse-time budgets.
"""

from __future__ import annotations

from pathlib import Path

from .config import (
    CLAIM_COMMON_KEYS,
    CONFIG_FILES,
    FINDING_COMMON_KEYS,
    ConfigError,
    build_mask,
    did_you_mean,
    load_yaml,
    unknown_key,
    validate_schema,
)
from .mathml import to_html

__all__ = [
    "KIND_ARGS",
    "check_claim_args",
    "check_output_directory",
    "check_workflow",
    "load_workflow_config",
]

# kind -> (required arguments, optional arguments): what each checker of the subdiv.repro.checks_*
# modules reads (``claim[...]`` required, ``claim.get(...)`` optional)
KIND_ARGS = {
    "alshammari_identity": (("equation", "grid"), ("rd_printed",)),
    "b0_unique": ((), ()),
    "basic_limit_positive": ((), ("level", "masks")),
    "bell_difference_masks": (("mask", "orders"), ()),
    "coefficients": (("mask",), ("divided_difference",)),
    "condition_a": (("h", "psi0", "y"), ()),
    "condition_m": (("psi0", "y"), ()),
    "convexity_needs_d1_bell": ((), ("masks",)),
    "data_property": (("property", "y"), ()),
    "derivative_identity": (("order",), ("masks",)),
    "difference_factor": (("order",), ("divided", "masks")),
    "divided_symbol": (("beta", "mask"), ()),
    "eq10": (("psi0", "q"), ()),
    "eq11": (("beta", "mask"), ()),
    "eq18": (("psi0",), ()),
    "eq5_tau": (("i0",), ()),
    "factor_power": ((), ("at_least", "family", "grid")),
    "exact_range": (("curve", "k"), ()),
    "exact_range_ends": (("curve", "k"), ()),
    "families_equal": (("a", "b", "grid"), ()),
    "family_property": (("family", "grid", "property"), ()),
    "formulas_equal": (("max_N",), ()),
    "generation_degree": ((), ("family", "grid", "masks")),
    "generation_from_factor": ((), ("masks",)),
    "interval_l1": (("family", "k"), ()),
    "lemma5_zeros": (("mask",), ()),
    "limit_error": (("i0", "psi_rule"), ("tau",)),
    "masks_equal": (("a", "b"), ("up_to_shift",)),
    "one_step_error": (("i0", "psi_rule"), ("tau",)),
    "optimal_shape_order": ((), ("family", "grid")),
    "printed_difference": (("index", "order", "y"), ()),
    "printed_pair": ((), ("data",)),
    "proof_step": (
        ("relation",),
        (
            "assume",
            "c",
            "c_min",
            "count",
            "defs",
            "indices",
            "levels",
            "psi0",
            "readings",
            "sample",
            "seed",
            "var",
        ),
    ),
    "printed_label": (("labels",), ()),
    "quotient_factor": (("box_power", "masks", "order"), ()),
    "bell_shaped_literal": (("family", "grid"), ("fixed", "order")),
    "parameter_exists_shape": (("family", "order", "var"), ("fixed",)),
    "random_bell_step": (("step",), ("count", "factor", "seed")),
    "property": (("masks", "property"), ()),
    "random_alshammari": (("psi_range", "statement"), ("count", "seed", "steps")),
    "random_bell": (("property",), ("count", "factor", "seed")),
    "random_family": (("property",), ("count", "seed")),
    "random_shape": (("order",), ("count", "masks", "seed", "steps")),
    "random_theorem": (("theorem",), ("masks", "seed")),
    "relative_difference": (("a", "b"), ()),
    "reproduction_degree": (("masks",), ()),
    "result_value": (("compare", "result"), ("left", "path", "right")),
    "same_smoothness_as_bspline": (("family", "grid"), ()),
    "samples_function": (("candidate", "x", "y"), ()),
    "shape_kept": (("mask", "order", "steps"), ("data",)),
    "shape_order": ((), ("family", "grid", "masks", "per_point_N_minus_1")),
    "shape_order_at_least": ((), ("family", "grid", "masks")),
    "shape_unconditional": (("order",), ("family", "grid")),
    "smoothness": (("mask",), ()),
    "smoothness_grid": ((), ("family", "fixed", "grid", "masks", "mode")),
    "support_length": ((), ("masks",)),
    "support_within": ((), ("equal", "masks")),
    "table2_orders": (("function",), ()),
    "table2_stated": (("function", "measure", "readings"), ()),
    "table2_closest": (("function", "errors_claim", "orders_claim"), ()),
    "d2_cubic_factor": (("q",), ()),
    "lemma1_scaling": (("variant",), ("i0", "tau")),
    "table2_values": (("function",), ()),
    "theorem1_psi": (("psi0",), ()),
    "unverifiable": ((), ()),
    "vertex_deviation": (("psi0",), ()),
}
# kinds that read their masks from `masks`, `mask` or `family` (+ `grid`): one of them is needed
MASKS_OF_KINDS = frozenset(
    [
        "basic_limit_positive",
        "convexity_needs_d1_bell",
        "derivative_identity",
        "difference_factor",
        "factor_power",
        "generation_degree",
        "generation_from_factor",
        "optimal_shape_order",
        "random_shape",
        "shape_order",
        "shape_order_at_least",
        "shape_unconditional",
        "smoothness_grid",
        "support_length",
        "support_within",
    ]
)

# kinds whose published value is a mapping: its keys
PUBLISHED_KEYS = {"printed_pair": ("first", "second"), "eq18": ("factor", "shift")}

# the masks of these kinds are ``masks: [...]``, ``mask: name`` or ``family`` with ``grid``/``fixed``
_MASK_SOURCE_KEYS = ("mask", "masks", "family", "grid", "fixed")

# budgets of the workflow (parse time)
MAX_SWEEP_POINTS = 100_000  # points of all sweeps together (a point is one exact analysis)
MAX_CHUNK_JOBS = 5_000  # chunk jobs of sweeps and regularity curves (the DAG Snakemake builds)
DEFAULT_MAX_BYTES = 4 << 30  # memory.max_bytes: bytes of exact values one figure may need


def check_claim_args(
    items: list, source: str, list_key: str = "claims", common: tuple = CLAIM_COMMON_KEYS
) -> None:
    """Check that every claim (or finding) has exactly the arguments of its kind.

    An unknown key (a typo) is an error naming the nearest valid key; a missing required key,
    kinds of :data:`MASKS_OF_KINDS` without their masks, and published mappings with other keys
    than :data:`PUBLISHED_KEYS` are errors too.  Unknown kinds are left to
    :func:`subdiv.repro.ledger.check_claim_ids`.

    Parameters
    ----------
    items : list
        The entries of ``claims`` (or ``findings``).
    source : str
        The file, named in errors.
    list_key : str, optional
        ``"claims"`` or ``"findings"``, for the key path in errors.
    common : tuple of str, optional
        The keys every kind takes (:data:`~subdiv.repro.config.CLAIM_COMMON_KEYS` by default,
        :data:`~subdiv.repro.config.FINDING_COMMON_KEYS` for findings).

    Raises
    ------
    ConfigError
        For the first entry that is not a mapping or has a wrong argument.

    Examples
    --------
    >>> check_claim_args([{"id": "x", "kind": "smoothness", "mask": "b3", "published": 2}], "claims.yaml")
    >>> try:
    ...     check_claim_args([{"id": "x", "kind": "smoothness", "mask": "b3", "mas": 1}], "claims.yaml")
    ... except ConfigError as err:
    ...     print(str(err).split(" (allowed")[0])
    claims.yaml: claims[0] (x).mas: unknown key; did you mean `mask`?
    """
    for i, item in enumerate(items):
        if not isinstance(item, dict):
            raise ConfigError(f"{source}: {list_key}[{i}]: {type(item).__name__}: must be a mapping")
        kind = item.get("kind")
        where = f"{list_key}[{i}] ({item.get('id')})"
        if kind not in KIND_ARGS:
            continue  # unknown kinds are reported by check_claim_ids; kinds without a table take the schema's keys
        required, optional = KIND_ARGS[kind]
        allowed = set(common) | set(required) | set(optional)
        if kind in MASKS_OF_KINDS:
            allowed |= set(_MASK_SOURCE_KEYS)
        for key in item:
            if key not in allowed:
                raise unknown_key(source, where, key, sorted(allowed))
        for key in required:
            if key not in item:
                raise ConfigError(
                    f"{source}: {where}: missing key {key!r} (kind {kind!r} needs {', '.join(required)})"
                )
        if kind in MASKS_OF_KINDS and not any(k in item for k in ("mask", "masks", "family")):
            raise ConfigError(
                f"{source}: {where}: kind {kind!r} needs its masks: give 'masks', 'mask' or 'family' with 'grid'"
            )
        if (
            "family" in item
            and "masks" not in item
            and "mask" not in item
            and kind in MASKS_OF_KINDS
            and "grid" not in item
        ):
            raise ConfigError(f"{source}: {where}: kind {kind!r} with 'family' needs 'grid'")
        for field in ("published", "corrected", "perturbed", "expected"):
            value = item.get(field)
            if kind in PUBLISHED_KEYS and isinstance(value, dict):
                keys = PUBLISHED_KEYS[kind]
                for key in value:
                    if key not in keys:
                        raise unknown_key(source, f"{where}.{field}", key, keys)
                for key in keys:
                    if key not in value:
                        raise ConfigError(f"{source}: {where}.{field}: missing key {key!r} (kind {kind!r})")
        if kind == "alshammari_identity":
            grid = item.get("grid")
            if not isinstance(grid, dict) or set(grid) != {"psi0"}:
                bad = next((k for k in (grid or {}) if k != "psi0"), None)
                if bad is not None:
                    raise unknown_key(source, f"{where}.grid", bad, ["psi0"])
                raise ConfigError(f"{source}: {where}.grid: needs 'psi0: [values]'")
        if kind == "result_value":
            need = ("left", "right") if item.get("compare") == "less" else ("path",)
            for key in need:
                if key not in item:
                    raise ConfigError(
                        f"{source}: {where}: missing key {key!r} (result_value with compare {item.get('compare')!r})"
                    )


def _known(source, where, value, known, what) -> None:
    if value not in known:
        raise ConfigError(f"{source}: {where}: {value!r}: no such {what}{did_you_mean(value, known)}")


def _mask_names_in(spec, path):
    """``(key path, mask name)`` of every mask reference of a figure/table spec (by schema position)."""
    if isinstance(spec, dict):
        for key, value in spec.items():
            sub = f"{path}.{key}"
            if key == "mask" and isinstance(value, str):
                yield sub, value
            elif key == "masks" and isinstance(value, list):
                for j, v in enumerate(value):
                    yield f"{sub}[{j}]", v
            elif key == "curves" and isinstance(value, dict):
                for label, v in value.items():
                    yield f"{sub}.{label}", v
            elif key in ("a_tilde_4", "a_gamma_6"):
                yield sub, value
            else:
                yield from _mask_names_in(value, sub)
    elif isinstance(spec, list):
        for j, v in enumerate(spec):
            yield from _mask_names_in(v, f"{path}[{j}]")


def _figure_values(spec: dict) -> int:
    """Upper estimate of the exact values a figure computes (refined points x coordinates)."""
    level = spec.get("level", spec.get("steps", 0))
    if not isinstance(level, int) or level < 0:
        return 0
    n = len(spec.get("polygon") or spec.get("data") or spec.get("x") or [0])
    width = 2 if "polygon" in spec else 1
    curves = spec.get("curves") or {}
    count = max(1, len(curves)) + sum(
        len(p.get("curves", [])) for p in spec.get("panels", []) if isinstance(p, dict)
    )
    # a limit at level L of n points with a mask of support < 40 has at most (n + 40) 3^L points
    return (n + 40) * 3 ** min(level, 60) * width * max(1, count)


MAX_CLAIM_GRID_POINTS = 10_000


def _check_claim_families(src: str, where: str, claim: dict) -> None:
    """Families of a claim exist; ``grid``/``fixed`` keys are parameters of one of them (the
    checkers drop unknown parameters, so a typo there would silently change a result)."""
    from ..families import FAMILIES

    families = []
    if isinstance(claim.get("family"), str):
        _known(src, f"{where}.family", claim["family"], FAMILIES, "family")
        families.append(claim["family"])
    for side in ("a", "b"):
        spec = claim.get(side)
        if isinstance(spec, dict):
            for key in spec:
                if key not in ("family", "fixed"):
                    raise unknown_key(src, f"{where}.{side}", key, ["family", "fixed"])
            if "family" not in spec:
                raise ConfigError(f"{src}: {where}.{side}: missing key 'family'")
            _known(src, f"{where}.{side}.family", spec["family"], FAMILIES, "family")
            families.append(spec["family"])
            for key in spec.get("fixed") or {}:
                if key not in FAMILIES[spec["family"]].params:
                    raise unknown_key(src, f"{where}.{side}.fixed", key, FAMILIES[spec["family"]].params)
    params = sorted({p for f in families for p in FAMILIES[f].params})
    size = 1
    for part in ("grid", "fixed"):
        mapping = claim.get(part)
        if not isinstance(mapping, dict) or not families or claim.get("kind") == "alshammari_identity":
            continue
        for key, values in mapping.items():
            if key not in params:
                raise unknown_key(src, f"{where}.{part}", key, params)
            if part == "grid":
                if not isinstance(values, list) or not values:
                    raise ConfigError(
                        f"{src}: {where}.grid.{key}: {values!r}: must be a non-empty list of values"
                    )
                size *= len(values)
    if size > MAX_CLAIM_GRID_POINTS:
        raise ConfigError(
            f"{src}: {where}.grid: {size:,} points: over the limit of {MAX_CLAIM_GRID_POINTS:,}"
        )


def check_workflow(
    config: dict,
    masks_cfg: dict,
    claims_cfg: dict,
    findings_cfg: dict,
    sweeps_cfg: dict,
    captions: dict,
    *,
    scale: int = 1,
    chunk_size: int | None = None,
) -> dict:
    """Check every cross-reference and budget of the configuration, at parse time.

    Parameters
    ----------
    config : dict
        ``config/config.yaml`` (with Snakemake's ``--config`` overrides).
    masks_cfg, claims_cfg, findings_cfg, sweeps_cfg, captions : dict
        ``config/masks.yaml``, ``claims.yaml``, ``findings.yaml``, ``sweeps.yaml`` and
        ``captions.yaml``, each already schema-checked.
    scale : int, optional
        The sweep step divisor (see :class:`subdiv.repro.sweeps.Grid`).
    chunk_size : int, optional
        Sweep points per chunk job; default the ``chunk_size`` of ``sweeps.yaml``.

    Returns
    -------
    dict of str to int
        Sweep name -> number of grid points.

    Raises
    ------
    ConfigError
        At the first unresolved reference or exceeded budget (file, key path and value in one line).
    """
    from ..errors import SubdivError
    from ..limits import BYTES_PER_VALUE
    from .artifacts import artifacts_of, check_registry
    from .ledger import KINDS, RESULT_FILES, check_claim_ids
    from .sweeps import COMPUTE_KEYS, Grid, n_chunks

    masks_src, claims_src, cfg_src = "config/masks.yaml", "config/claims.yaml", "config/config.yaml"
    known = set(masks_cfg["masks"])
    built = {name: build_mask(name, spec, masks_src) for name, spec in masks_cfg["masks"].items()}

    # claims and findings: ids, kinds, arguments per kind, masks, result files, families
    check_claim_ids(claims_cfg["claims"])
    check_claim_args(claims_cfg["claims"], claims_src)
    check_claim_args(findings_cfg["findings"], "config/findings.yaml", "findings", FINDING_COMMON_KEYS)
    for src, key, items in (
        (claims_src, "claims", claims_cfg["claims"]),
        ("config/findings.yaml", "findings", findings_cfg["findings"]),
    ):
        for i, claim in enumerate(items):
            where = f"{key}[{i}] ({claim.get('id')})"
            if claim.get("kind") not in KINDS:
                raise ConfigError(
                    f"{src}: {where}.kind: {claim.get('kind')!r}: unknown kind{did_you_mean(claim.get('kind'), KINDS)}"
                )
            for k in ("mask", "a", "b"):
                if isinstance(claim.get(k), str):
                    _known(src, f"{where}.{k}", claim[k], known, "mask in config/masks.yaml")
            for j, name in enumerate(claim.get("masks", []) if isinstance(claim.get("masks"), list) else []):
                _known(src, f"{where}.masks[{j}]", name, known, "mask in config/masks.yaml")
            if "result" in claim:
                _known(src, f"{where}.result", claim["result"], RESULT_FILES, "result file")
            _check_claim_families(src, where, claim)
            if claim.get("kind") in ("exact_range", "exact_range_ends"):
                from .regularity_curves import CURVES

                _known(src, f"{where}.curve", claim.get("curve"), CURVES, "regularity curve")
    for row_i, row in enumerate(claims_cfg["tables"]["pitolli2014_table1"]["rows"]):
        _known(
            claims_src,
            f"tables.pitolli2014_table1.rows[{row_i}].mask",
            row["mask"],
            known,
            "mask in config/masks.yaml",
        )

    # config.yaml: precision, masks of every artifact, budgets of every figure
    prec = config["precision"]
    if prec["min_certified_digits"] > prec["dps"]:
        raise ConfigError(
            f"{cfg_src}: precision.min_certified_digits: {prec['min_certified_digits']}: "
            f"cannot exceed precision.dps ({prec['dps']})"
        )
    if prec["report_digits"] > prec["min_certified_digits"]:
        raise ConfigError(
            f"{cfg_src}: precision.report_digits: {prec['report_digits']}: "
            f"must not exceed precision.min_certified_digits ({prec['min_certified_digits']}): "
            f"only certified digits are reported"
        )
    max_points = config["memory"]["max_points"]
    max_bytes = config["memory"].get("max_bytes", DEFAULT_MAX_BYTES)
    check_registry(config, claims_cfg["tables"])  # build functions, sections, published tables
    for paper in config["papers"]:
        for artifact in artifacts_of(paper):
            if artifact.section is None:
                continue
            spec = artifact.spec(config)
            for path, name in _mask_names_in(spec, f"{paper}.{artifact.section}"):
                _known(cfg_src, path, name, known, "mask in config/masks.yaml")
            if artifact.kind == "figure":
                for _, name in _mask_names_in(spec, ""):  # every figure draws limits: convergence is needed
                    try:
                        built[name].require_sum_rules()
                    except SubdivError as err:
                        raise ConfigError(
                            f"{cfg_src}: {artifact.key.replace('/', '.')}: mask {name!r} "
                            f"(config/masks.yaml): {err}"
                        ) from None
                values = _figure_values(spec)
                what = "level" if "level" in spec else "steps"
                if values > max_points:
                    raise ConfigError(
                        f"{cfg_src}: {paper}.{artifact.name}.{what}: {spec.get(what)}: would produce about "
                        f"{values:,} values, over the budget of {max_points:,} (memory.max_points)"
                    )
                if values * BYTES_PER_VALUE > max_bytes:
                    raise ConfigError(
                        f"{cfg_src}: {paper}.{artifact.name}.{what}: {spec.get(what)}: would need about "
                        f"{values * BYTES_PER_VALUE:,} bytes, over the limit of {max_bytes:,} (memory.max_bytes)"
                    )
    for paper in ("pitolli2014", "alshammari2025"):
        used = {a.section for a in artifacts_of(paper) if a.section}
        for section in config[paper]:
            if section not in used:
                raise ConfigError(
                    f"{cfg_src}: {paper}.{section}: no artifact reads this section"
                    f"{did_you_mean(section, sorted(used))}"
                )

    # captions: one per artifact, none for an artifact that does not exist
    for paper in ("pitolli2014", "alshammari2025"):
        names = [a.name for a in artifacts_of(paper)]
        have = captions.get(paper) or {}
        for name in names:
            if name not in have:
                raise ConfigError(
                    f"config/captions.yaml: {paper}.{name}: missing: every figure and table needs "
                    f"'caption' and 'computed'"
                )
        for name in have:
            if name not in names:
                raise ConfigError(
                    f"config/captions.yaml: {paper}.{name}: no such figure or table{did_you_mean(name, names)}"
                )
        for name, fields in have.items():
            for field, text in (fields or {}).items():
                _, failures = to_html(str(text), warn=False)
                if failures:
                    raise ConfigError(
                        f"config/captions.yaml: {paper}.{name}.{field}: formula {failures[0]} "
                        "(the report would show it as TeX source)"
                    )

    # sweeps: families, compute names, test data, plot axes, enabled names, total points, jobs
    sw_src = "config/sweeps.yaml"
    test_data = sweeps_cfg.get("test_data") or {}
    for name, values in test_data.items():
        for j, v in enumerate(values["values"]):
            try:
                from ..rational import parse_rational

                parse_rational(v, what=f"test_data.{name}.values[{j}]")
            except SubdivError as err:
                raise ConfigError(f"{sw_src}: {err}") from None
    sizes, total = {}, 0
    chunk_size = chunk_size or sweeps_cfg["chunk_size"]
    for name, spec in sweeps_cfg["sweeps"].items():
        where = f"sweeps.{name}"
        for j, item in enumerate(spec["compute"]):
            if isinstance(item, str):
                _known(
                    sw_src,
                    f"{where}.compute[{j}]",
                    item,
                    [k for k in COMPUTE_KEYS if k != "keeps"],
                    "compute key",
                )
            else:
                for t, data_name in enumerate(item.get("keeps", [])):
                    _known(
                        sw_src,
                        f"{where}.compute[{j}].keeps[{t}]",
                        data_name,
                        test_data,
                        "data set in test_data",
                    )
        axes = list(spec["grid"])
        for key in ("x", "y", "group"):
            if key in spec.get("plot", {}):
                _known(sw_src, f"{where}.plot.{key}", spec["plot"][key], axes, "grid axis")
        if spec.get("plot", {}).get("kind") == "scatter2d" and "y" not in spec["plot"]:
            raise ConfigError(f"{sw_src}: {where}.plot: kind scatter2d needs 'y'")
        try:
            grid = Grid(name, spec, scale)
        except SubdivError as err:
            raise ConfigError(str(err) if str(err).startswith("config/") else f"{sw_src}: {err}") from None
        sizes[name] = grid.size
        total += grid.size
        if total > MAX_SWEEP_POINTS:
            raise ConfigError(
                f"{sw_src}: {where}.grid: {grid.size:,} points ({total:,} in all sweeps so far): over the "
                f"limit of {MAX_SWEEP_POINTS:,} sweep points"
            )
        # one point of every axis must build a mask (parameter names and values of the family)
        try:
            from ..families import make_mask

            make_mask(spec["family"], **grid.params(0))
        except SubdivError as err:
            raise ConfigError(f"{sw_src}: {where}: first grid point: {err}") from None
    for j, name in enumerate(config.get("sweeps_enabled", [])):
        _known(cfg_src, f"sweeps_enabled[{j}]", name, sweeps_cfg["sweeps"], "sweep in config/sweeps.yaml")
    jobs = sum(n_chunks(n, chunk_size) for n in sizes.values())
    reg = {"points": 500, "chunk_size": 250, **config.get("regularity", {})}
    from .regularity_curves import CURVES

    jobs += len(CURVES) * -(-reg["points"] // reg["chunk_size"])
    if jobs > MAX_CHUNK_JOBS:
        raise ConfigError(
            f"{cfg_src}: sweep_chunk_size/regularity.chunk_size: {jobs:,} chunk jobs: over the limit "
            f"of {MAX_CHUNK_JOBS:,}; use larger chunks"
        )
    return sizes


def load_workflow_config(
    root: str | Path = ".", config: dict | None = None, results: str = "results"
) -> dict:
    """Load and check every config file under ``root`` once (the workflow's parse-time entry point).

    Parameters
    ----------
    root : str or Path
        The checkout (``config/`` and ``config/schemas/`` below it).
    config : dict, optional
        Snakemake's merged config (``config.yaml`` with ``--config`` overrides); default: read
        ``config/config.yaml``.
    results : str
        The output directory, relative to ``root``: it must be a writable directory or creatable.

    Returns
    -------
    dict
        ``config``, ``masks``, ``claims``, ``findings``, ``sweeps``, ``captions`` (the files, each
        schema-checked once; ``sweeps["chunk_size"]`` with its ``--config sweep_chunk_size``
        override), ``sweep_scale`` (grid factor), ``sweep_sizes``, ``sweep_chunk_sizes`` and
        ``sweep_chunks`` (points, points per chunk and chunk jobs per sweep: one chunk at the
        default scale, :func:`subdiv.repro.sweeps.chunk_plan`), ``sweep_names`` (the enabled sweeps,
        in file order), ``regularity`` (``points``, ``chunk_size``), ``regularity_chunk_size`` and
        ``regularity_chunks`` (in effect, per curve), ``regularity_curves`` (names) and ``referee``
        (the errata, notes and coverage of ``config/referee/*.yaml``, :mod:`subdiv.repro.referee`).

    Raises
    ------
    ConfigError
        One line naming the file, key path and value of the first problem found.
    """
    from .referee import check_referee, load_referee
    from .regularity_curves import CURVES
    from .sweeps import chunk_plan

    root = Path(root)
    data = {}
    for name, schema in CONFIG_FILES.items():
        rel = f"config/{name}.yaml"
        loaded = load_yaml(root / rel)
        if name == "config" and config is not None:
            validate_schema(loaded, root / schema, rel)  # the file alone: a problem here is the file's
            loaded = {k: v for k, v in config.items() if not str(k).startswith("_")}
            rel = f"--config (over {rel})"  # what still fails came from a --config override
        validate_schema(loaded, root / schema, rel)
        data[name] = loaded
    cfg, sweeps = data["config"], data["sweeps"]
    scale = sweeps["large_factor"] if cfg.get("sweep_scale", sweeps["sweep_scale"]) == "large" else 1
    chunk = int(cfg.get("sweep_chunk_size", sweeps["chunk_size"]))
    data["sweep_sizes"] = check_workflow(
        cfg,
        data["masks"],
        data["claims"],
        data["findings"],
        sweeps,
        data["captions"],
        scale=scale,
        chunk_size=chunk,
    )
    data["sweep_scale"] = scale
    sweeps["chunk_size"] = chunk
    # one chunk job per sweep and curve at the default scale, the configured chunks at `large`
    # (or with an explicit --config sweep_chunk_size)
    fan_out = scale > 1 or "sweep_chunk_size" in cfg
    plans = {name: chunk_plan(size, chunk if fan_out else None) for name, size in data["sweep_sizes"].items()}
    data["sweep_chunk_sizes"] = {name: plan[0] for name, plan in plans.items()}
    data["sweep_chunks"] = {name: plan[1] for name, plan in plans.items()}
    enabled = cfg.get("sweeps_enabled", list(sweeps["sweeps"]))
    data["sweep_names"] = [name for name in sweeps["sweeps"] if name in enabled]
    data["regularity"] = {"points": 500, "chunk_size": 250, **cfg.get("regularity", {})}
    reg_size, reg_chunks = chunk_plan(
        data["regularity"]["points"], data["regularity"]["chunk_size"] if scale > 1 else None
    )
    data["regularity_chunk_size"], data["regularity_chunks"] = reg_size, reg_chunks
    data["regularity_curves"] = list(CURVES)
    data["referee"] = load_referee(root)
    check_referee(data["referee"], data["claims"]["claims"])
    check_output_directory(root / results, results)
    return data


def check_output_directory(path: str | Path, shown: str = "results") -> None:
    """Refuse an output directory that is a file, is not writable (nor any folder in it), or cannot be created.

    Parameters
    ----------
    path : str or Path
        The directory (it is not created here).
    shown : str, optional
        The path as the user wrote it, for the message.

    Raises
    ------
    ConfigError
        Naming ``shown`` (the path as the user wrote it).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     check_output_directory(pathlib.Path(tmp) / "results")   # creatable: fine
    """
    import os

    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ConfigError(f"{shown}: exists but is not a directory; move it away so results can be written")
    if path.is_dir() and not os.access(path, os.W_OK):
        raise ConfigError(f"{shown}: the output directory is not writable")
    if path.is_dir():  # a job would fail writing into (or creating a folder in) one of its folders
        for sub in sorted(p for p in path.rglob("*") if p.is_dir()):
            if not os.access(sub, os.W_OK | os.X_OK):
                raise ConfigError(
                    f"{shown}/{sub.relative_to(path).as_posix()}: a results folder is not writable "
                    f"(fix its permissions or remove it)"
                )
    parent = path.absolute().parent
    if not path.exists() and not os.access(parent, os.W_OK):
        raise ConfigError(f"{parent}: cannot create the output directory {shown}/ here (not writable)")
