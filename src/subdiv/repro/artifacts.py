"""The artifact registry: every figure and table the workflow builds, in one place.

- :class:`Artifact` -- one figure or table of one paper: its kind, outputs, the config section and
  published table it reads, and the function that builds it.
- :class:`Job` -- what a build function receives: the config section, the masks, the published
  table, the output paths (one signature for every artifact).
- :data:`REGISTRY` -- ``(paper, name) -> Artifact`` for every artifact of both papers.
- :func:`artifacts_of` -- the artifacts of one paper (optionally of one kind), in registry order.
- :func:`masks_used` -- names of the masks an artifact's config section mentions (its inputs).
- :func:`names_of_kind`, :func:`check_registry` -- the rules' wildcard constraints, and the
  parse-time check that every entry is usable (build function, config section, published table).
- :func:`run_artifact` -- build one artifact from its config, its mask files and its outputs.

Adding a figure to a paper is one build function, one :class:`Artifact` line here and its config
(``config/README.md``, "Adding a figure or table").  The Snakemake rules (``workflow/rules/
artifacts.smk``) are generic: one ``figure`` rule and one ``table`` rule read this registry.
Build functions are named by text (``"subdiv.repro.pitolli:fig1"``) and imported only when a job
runs, so parsing the workflow never imports matplotlib.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from ..errors import SumRuleError
from ..mask import Mask
from .config import ConfigError, did_you_mean, load_mask_file

REGISTRY_SOURCE = "src/subdiv/repro/artifacts.py"

__all__ = [
    "Artifact",
    "Job",
    "REGISTRY",
    "KIND_OUTPUTS",
    "artifacts_of",
    "check_registry",
    "masks_used",
    "names_of_kind",
    "run_artifact",
]

#: output extensions of each kind (figures add the formats of ``config.yaml: formats``)
KIND_OUTPUTS: dict[str, tuple[str, ...]] = {
    "figure": ("json",),
    "table": ("csv", "md", "tex"),
    "table_with_summary": ("csv", "md", "tex", "json"),
    "table2": ("csv", "md", "tex", "pdf", "png", "fit.json"),
}


@dataclass(frozen=True)
class Job:
    """Everything one build function reads and writes.

    Attributes
    ----------
    spec : mapping
        The artifact's section of ``config/config.yaml`` (``{}`` if it reads none).
    masks : dict of str to Mask
        The masks the section names, built from their exported records (``results/masks/``).
    sources : dict of str to str
        Where each mask is in the paper (its ``source`` in ``config/masks.yaml``).
    published : object
        The artifact's published table of ``config/claims.yaml`` (``tables.<key>``), or ``None``.
    outputs : dict of str to str
        Output paths by key: ``pdf``, ``png``, ``json``, ``csv``, ``md``, ``tex``, ``fit``.
    inputs : list of str
        Other input files (the Table 2 readings).
    max_L : int
        Largest power of the smoothness test (``config.yaml: max_L``).
    max_points : int or None
        Refinements producing more values are refused (``config.yaml: memory.max_points``);
        pass it to every ``refine``/``limit_values`` call (``None``: the library default).
    """

    spec: Mapping[str, Any]
    outputs: Mapping[str, str]
    masks: Mapping[str, Mask] = field(default_factory=dict)
    sources: Mapping[str, str] = field(default_factory=dict)
    published: Any = None
    inputs: tuple[str, ...] = ()
    max_L: int = 8
    max_points: int | None = None

    @property
    def figures(self) -> list[str]:
        """The figure files to write (PDF and/or PNG)."""
        return [self.outputs[k] for k in ("pdf", "png") if k in self.outputs]

    @property
    def summary(self) -> str:
        """The JSON file of the numbers a figure (or table) shows."""
        return self.outputs["json"]

    def write_figure(self, fig: Any, summary: object) -> None:
        """Save ``fig`` to every figure file (then close it) and ``summary`` to the JSON file."""
        from .common import save_all
        from .io import write_json

        save_all(fig, self.figures)
        write_json(self.summary, summary)

    @property
    def stem(self) -> str:
        """A table's path without extension (``write_table`` adds ``.csv``, ``.md``, ``.tex``)."""
        return self.outputs["csv"][: -len(".csv")]


@dataclass(frozen=True)
class Artifact:
    """One figure or table of one paper.

    Attributes
    ----------
    paper, name : str
        ``results/<paper>/<name>.<ext>``; ``name`` is also the key of its caption
        (``config/captions.yaml``) and, unless ``section`` says otherwise, of its config section.
    kind : str
        ``figure``, ``table``, ``table_with_summary`` (a table that also writes a JSON summary)
        or ``table2`` (its own rules: one job per reading, then the table).
    build : str
        ``"module:function"`` of the build function, called with one :class:`Job`.
    section : str or None
        The section of ``config.yaml: <paper>`` the artifact reads; ``None`` for none; default
        ``name``.
    published : str or None
        Key of the published table in ``config/claims.yaml: tables`` printed beside the results.
    """

    paper: str
    name: str
    kind: str
    build: str
    section: str | None = ""
    published: str | None = None

    def __post_init__(self) -> None:
        if self.kind not in KIND_OUTPUTS:
            raise ValueError(
                f"{self.paper}/{self.name}: kind {self.kind!r}: not one of {sorted(KIND_OUTPUTS)}"
            )
        if self.section == "":
            object.__setattr__(self, "section", self.name)

    @property
    def key(self) -> str:
        """``paper/name``: the artifact's path below ``results/`` without extension."""
        return f"{self.paper}/{self.name}"

    def outputs(self, formats: list[str] | tuple[str, ...] = ("pdf", "png")) -> list[str]:
        """Every output path, figure formats first (``formats`` of ``config.yaml``)."""
        exts = [*formats, *KIND_OUTPUTS["figure"]] if self.kind == "figure" else list(KIND_OUTPUTS[self.kind])
        return [
            f"results/{self.key}.{ext}" if ext != "fit.json" else f"results/{self.key}_fit.json"
            for ext in exts
        ]

    def spec(self, config: Mapping[str, Any]) -> Mapping[str, Any]:
        """The config section the artifact reads (``{}`` if it reads none)."""
        return {} if self.section is None else config[self.paper].get(self.section, {})

    def function(self) -> Callable[[Job], None]:
        """The build function (imported now: this loads matplotlib)."""
        module, _, name = self.build.partition(":")
        func: Callable[[Job], None] = getattr(importlib.import_module(module), name)
        return func


_P, _A, _C = "subdiv.repro.pitolli", "subdiv.repro.alshammari", "subdiv.repro.common"
REGISTRY: dict[tuple[str, str], Artifact] = {
    (a.paper, a.name): a
    for a in [
        Artifact("pitolli2014", "fig1", "figure", f"{_P}:fig1"),
        Artifact("pitolli2014", "fig2", "figure", f"{_P}:fig_gamma_curves"),
        Artifact("pitolli2014", "fig3", "figure", f"{_P}:fig_gamma_curves"),
        Artifact("pitolli2014", "fig4", "figure", f"{_P}:fig_gamma_curves"),
        Artifact("pitolli2014", "fig5", "figure", f"{_P}:fig5"),
        Artifact("pitolli2014", "fig6", "figure", f"{_P}:fig6"),
        Artifact(
            "pitolli2014", "table1", "table", f"{_P}:table1", section=None, published="pitolli2014_table1"
        ),
        Artifact("pitolli2014", "table_fig1_signs", "table", f"{_P}:table_fig1_signs", section="fig1"),
        Artifact("pitolli2014", "table_bspline_formulas", "table", f"{_P}:table_bspline_formulas"),
        Artifact(
            "pitolli2014", "table_a_tilde_4_vs_a_gamma_6", "table", f"{_P}:table_a_tilde_4_vs_a_gamma_6"
        ),
        Artifact("pitolli2014", "table_properties", "table", f"{_C}:table_properties"),
        Artifact("alshammari2025", "fig1", "figure", f"{_A}:fig1"),
        Artifact("alshammari2025", "fig2", "figure", f"{_A}:fig2"),
        Artifact("alshammari2025", "fig3", "figure", f"{_A}:fig3"),
        Artifact("alshammari2025", "fig4", "figure", f"{_A}:fig4"),
        Artifact("alshammari2025", "fig5", "figure", f"{_A}:fig_shape"),
        Artifact("alshammari2025", "fig6", "figure", f"{_A}:fig_shape"),
        Artifact("alshammari2025", "table2", "table2", f"{_A}:table2", published="alshammari2025_table2"),
        Artifact(
            "alshammari2025",
            "table1",
            "table",
            f"{_A}:table1",
            section=None,
            published="alshammari2025_table1",
        ),
        Artifact(
            "alshammari2025",
            "table_theorem4",
            "table_with_summary",
            f"{_A}:table_theorem4",
            published="alshammari2025_theorem4",
        ),
        Artifact(
            "alshammari2025",
            "table_examples",
            "table_with_summary",
            f"{_A}:table_examples",
            section=None,
            published="alshammari2025_examples",
        ),
        Artifact("alshammari2025", "table_properties", "table", f"{_C}:table_properties"),
    ]
}


def artifacts_of(paper: str, *kinds: str) -> list[Artifact]:
    """The artifacts of ``paper`` in registry order, only those of ``kinds`` if given.

    Examples
    --------
    >>> [a.name for a in artifacts_of("pitolli2014", "figure")]
    ['fig1', 'fig2', 'fig3', 'fig4', 'fig5', 'fig6']
    """
    return [a for (p, _), a in REGISTRY.items() if p == paper and (not kinds or a.kind in kinds)]


def names_of_kind(*kinds: str) -> list[str]:
    """Sorted names of the artifacts of ``kinds`` in any paper (the rules' wildcard constraints).

    Raises :class:`~subdiv.repro.config.ConfigError` if a name has another kind in another paper:
    the generic rules could not tell which one builds it.
    """
    kind_of: dict[str, str] = {}
    for artifact in REGISTRY.values():
        if kind_of.setdefault(artifact.name, artifact.kind) != artifact.kind:
            raise ConfigError(
                f"{REGISTRY_SOURCE}: artifact name {artifact.name!r} is a {kind_of[artifact.name]} in "
                f"one paper and a {artifact.kind} in another: give one of them another name"
            )
    return sorted(name for name, kind in kind_of.items() if kind in kinds)


def check_registry(config: Mapping[str, Any], published_tables: Mapping[str, Any]) -> None:
    """Every registry entry usable, at parse time: its build function exists (found by reading
    the module's source, nothing imported), its config section is present, its published table
    exists, and no name has two kinds.

    Raises
    ------
    ConfigError
        One line naming the entry and what is wrong.
    """
    import ast
    import importlib.util

    names_of_kind()
    functions_of: dict[str, set[str]] = {}  # module source -> its top-level functions (parsed once)
    for artifact in REGISTRY.values():
        where = f"{REGISTRY_SOURCE}: {artifact.key}"
        module, _, func = artifact.build.partition(":")
        spec = importlib.util.find_spec(module) if module.startswith("subdiv.") else None
        if spec is None or not spec.origin or not func:
            raise ConfigError(
                f"{where}: build {artifact.build!r}: no such module (write 'subdiv.repro.<module>:<function>')"
            )
        if spec.origin not in functions_of:
            with open(spec.origin, encoding="utf-8") as fh:
                tree = ast.parse(fh.read())
            functions_of[spec.origin] = {node.name for node in tree.body if isinstance(node, ast.FunctionDef)}
        if func not in functions_of[spec.origin]:
            raise ConfigError(f"{where}: build {artifact.build!r}: {module} defines no function {func!r}")
        if artifact.section and artifact.section not in config.get(artifact.paper, {}):
            raise ConfigError(
                f"config/config.yaml: {artifact.paper}.{artifact.section}: missing: the artifact "
                f"{artifact.key} reads this section (see config/README.md, 'Adding a figure or table')"
            )
        if artifact.published and artifact.published not in published_tables:
            raise ConfigError(
                f"{where}: published {artifact.published!r}: no such table in config/claims.yaml: tables"
                f"{did_you_mean(artifact.published, sorted(published_tables))}"
            )


def masks_used(spec: object, known: set[str], published: object = None) -> list[str]:
    """Sorted names of known masks mentioned anywhere in ``spec`` (and in a published table).

    Examples
    --------
    >>> masks_used({"curves": [{"mask": "b3"}, {"mask": "b2"}], "title": "x"}, {"b2", "b3", "b4"})
    ['b2', 'b3']
    """
    found = set()

    def walk(obj: object) -> None:
        if isinstance(obj, str):
            if obj in known:
                found.add(obj)
        elif isinstance(obj, dict):
            for v in obj.values():
                walk(v)
        elif isinstance(obj, list):
            for v in obj:
                walk(v)

    walk(spec)
    walk(published)
    return sorted(found)


def run_artifact(
    paper: str,
    name: str,
    spec: Mapping[str, Any],
    mask_files: list[str],
    outputs: Mapping[str, str],
    published: object = None,
    max_L: int = 8,
    inputs: tuple[str, ...] = (),
    max_points: int | None = None,
) -> None:
    """Build one artifact of :data:`REGISTRY`.

    Parameters
    ----------
    paper, name : str
        The artifact (``results/<paper>/<name>.*``).
    spec : mapping
        Its config section.
    mask_files : list of str
        Exported mask records (``results/masks/<mask>.json``) it uses.
    outputs : mapping
        Output paths by key (``pdf``, ``png``, ``json``, ``csv``, ``md``, ``tex``, ``fit``).
    published : object, optional
        Its published table of ``config/claims.yaml``.
    max_L : int, optional
        Largest power of the smoothness test.
    inputs : tuple of str, optional
        Other input files (Table 2: the readings).
    max_points : int, optional
        Budget of every refinement (``config.yaml: memory.max_points``).

    Raises
    ------
    KeyError
        If ``(paper, name)`` is not in the registry.
    SumRuleError
        If a figure would draw the limit of a mask that does not converge.
    """
    try:
        artifact = REGISTRY[paper, name]
    except KeyError:
        known = ", ".join(a.name for a in artifacts_of(paper)) or "none"
        raise KeyError(f"unknown artifact {paper}/{name} (in {REGISTRY_SOURCE}: {known})") from None
    masks, sources = {}, {}
    for path in mask_files:
        mask_name, mask, record = load_mask_file(path)
        masks[mask_name] = mask
        sources[mask_name] = record.get("source", "")
    if artifact.kind == "figure":
        for mask_name, mask in sorted(masks.items()):  # every figure draws limits: convergence is needed
            try:
                mask.require_sum_rules()
            except SumRuleError as err:
                raise SumRuleError(f"mask {mask_name!r} (config/masks.yaml): {err}") from None
    job = Job(
        spec=spec,
        outputs=dict(outputs),
        masks=masks,
        sources=sources,
        published=published,
        inputs=tuple(inputs),
        max_L=max_L,
        max_points=max_points,
    )
    artifact.function()(job)
