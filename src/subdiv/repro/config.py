"""Configuration files of the workflow, read with one-line errors.

- :class:`ConfigError` -- ``"<file>: <key path>: <value>: <what is wrong>"``.
- :func:`load_yaml` -- YAML with duplicate keys refused and syntax errors reported by line.
- :func:`validate_schema` -- JSON-schema check (the Snakefile also runs ``snakemake.utils.validate``).
- :func:`require_keys`, :func:`did_you_mean`, :func:`unknown_key` -- small helpers of the one-line errors.
- :func:`build_mask` -- a :class:`~subdiv.mask.Mask` from one ``config/masks.yaml`` entry.
- :func:`load_masks` -- every mask of ``config/masks.yaml``.
- :func:`mask_to_record`, :func:`mask_from_record` -- the exact JSON form used between rules.
- :func:`load_mask_file` -- one such record read back from ``results/masks/<name>.json``.
- :data:`CONFIG_FILES` -- every config file of the workflow and its schema.

The parse-time checks of the whole workflow (:func:`~subdiv.repro.validate.load_workflow_config`,
:func:`~subdiv.repro.validate.check_workflow`, ...) are in :mod:`subdiv.repro.validate`, which
imports this module (not the other way round).
"""

from __future__ import annotations

import functools
import json
from pathlib import Path

import yaml

from ..errors import SubdivError
from ..families import FAMILIES, make_mask
from ..mask import Mask, parse_mask

__all__ = [
    "ConfigError",
    "load_yaml",
    "validate_schema",
    "build_mask",
    "load_masks",
    "mask_to_record",
    "mask_from_record",
    "load_mask_file",
    "require_keys",
    "did_you_mean",
    "CONFIG_FILES",
]


class ConfigError(SubdivError):
    """A user error in a configuration file; the message names file, key and value.

    A :class:`~subdiv.errors.SubdivError`, so the workflow and the CLI report it as one line.
    """


# libyaml's parser when PyYAML was built with it (several times faster at every workflow parse);
# the constructors (and so the duplicate-key check below) are the same Python code either way.
_BaseLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


# budgets of a configuration file: checked before parsing, and while constructing
MAX_CONFIG_BYTES = 1_000_000  # claims.yaml, the largest, is about 175 kB
MAX_CONFIG_NODES = 200_000  # scalars, sequences and mappings of one file


class _UniqueKeyLoader(_BaseLoader):
    """Safe YAML with duplicate keys, aliases (``*name``) and merge keys (``<<``) refused.

    Refusing aliases bounds the constructed data by the file size (no "billion laughs"); the
    node count is capped as well, so nothing a config file says can blow up at parse time."""

    allow_aliases = False

    def construct_object(self, node, deep=False):
        if node in self.constructed_objects or node in self.recursive_objects:
            if not self.allow_aliases:
                raise ConfigError(
                    f"line {node.start_mark.line + 1}: YAML alias of the anchored value here: "
                    f"anchors (&name) and aliases (*name) are not allowed in config files; write the value out"
                )
            return super().construct_object(node, deep=deep)
        self._nodes = getattr(self, "_nodes", 0) + 1
        if self._nodes > MAX_CONFIG_NODES:
            raise ConfigError(
                f"line {node.start_mark.line + 1}: more than {MAX_CONFIG_NODES:,} YAML values: over the limit"
            )
        return super().construct_object(node, deep=deep)


class _SchemaLoader(_UniqueKeyLoader):
    allow_aliases = True


def _construct_mapping(loader, node, deep=False):
    if any(k.tag == "tag:yaml.org,2002:merge" for k, _ in node.value):
        if not loader.allow_aliases:
            key_node = next(k for k, _ in node.value if k.tag == "tag:yaml.org,2002:merge")
            raise ConfigError(
                f"line {key_node.start_mark.line + 1}: YAML merge key '<<': not allowed in config files; "
                f"write the keys out"
            )
        loader.flatten_mapping(node)  # YAML merge keys (<<: *anchor); explicit keys override merged ones
    out = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            hash(key)
        except TypeError:
            raise ConfigError(
                f"line {key_node.start_mark.line + 1}: a mapping key must be a plain value"
            ) from None
        if key in out:
            raise ConfigError(f"line {key_node.start_mark.line + 1}: duplicate key {key!r}")
        out[key] = loader.construct_object(value_node, deep=deep)
    return out


for _loader in (_UniqueKeyLoader, _SchemaLoader):
    _loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def load_yaml(path: str | Path, *, allow_aliases: bool = False) -> object:
    """Parse a YAML configuration file with the workflow's safety rules.

    Parameters
    ----------
    path : str or Path
        The file.
    allow_aliases : bool, optional
        Allow YAML anchors, aliases and merge keys (used for the schema files only);
        default ``False``.

    Returns
    -------
    object
        The parsed document (usually a dict).

    Raises
    ------
    ConfigError
        If the file cannot be read, is over :data:`MAX_CONFIG_BYTES`, is not UTF-8, is malformed
        YAML, has a duplicate key, an alias or merge key (unless allowed), more than
        :data:`MAX_CONFIG_NODES` values, or nests too deeply; the message is one line naming the file.
    """
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > MAX_CONFIG_BYTES:
            raise ConfigError(
                f"{path}: {size:,} bytes: over the limit of {MAX_CONFIG_BYTES:,} bytes for a config file"
            )
        raw = path.read_bytes()
    except OSError as err:
        raise ConfigError(f"{path}: cannot read: {err.strerror}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as err:
        line = raw[: err.start].count(b"\n") + 1
        raise ConfigError(
            f"{path}: line {line}: byte 0x{raw[err.start]:02x} is not UTF-8; save the file as UTF-8"
        ) from None
    try:
        return yaml.load(text, Loader=_SchemaLoader if allow_aliases else _UniqueKeyLoader)
    except ConfigError as err:
        raise ConfigError(f"{path}: {err}") from None
    except RecursionError:
        raise ConfigError(f"{path}: nested too deeply") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        raise ConfigError(f"{path}: malformed YAML: {where}{problem}") from None


def did_you_mean(word: object, choices) -> str:
    """A hint naming the valid key nearest to ``word``.

    Parameters
    ----------
    word : object
        The unknown key (compared as text).
    choices : iterable
        The valid keys.

    Returns
    -------
    str
        ``"; did you mean `zoom`?"`` for the nearest choice (same letters ignoring case first,
        else :func:`difflib.get_close_matches`), or ``""`` if none is close.

    Examples
    --------
    >>> did_you_mean("zom", ["zoom", "grid"])
    '; did you mean `zoom`?'
    >>> did_you_mean("colour", ["zoom", "grid"])
    ''
    """
    import difflib

    choices = [str(c) for c in choices]
    same_letters = [c for c in choices if c.lower() == str(word).lower()]
    if same_letters:
        return f"; did you mean `{same_letters[0]}`?"
    lower = {c.lower(): c for c in choices}
    close = difflib.get_close_matches(str(word).lower(), list(lower), n=1, cutoff=0.5)
    return f"; did you mean `{lower[close[0]]}`?" if close else ""


def unknown_key(source: str | Path, where: str, key: object, allowed) -> ConfigError:
    """The one-line error of a key that is not allowed at ``where``.

    Parameters
    ----------
    source : str or Path
        The config file, first in the message.
    where : str
        Dotted key path of the enclosing mapping (``""`` at top level).
    key : object
        The unknown key.
    allowed : iterable
        The keys allowed there (listed in the message, nearest one suggested).

    Returns
    -------
    ConfigError
        The error, to be raised by the caller.

    Examples
    --------
    >>> print(unknown_key("config.yaml", "figures", "zom", ["zoom", "grid"]))
    config.yaml: figures.zom: unknown key; did you mean `zoom`? (allowed: grid, zoom)
    """
    path = f"{where}.{key}" if where else str(key)
    return ConfigError(
        f"{source}: {path}: unknown key{did_you_mean(key, allowed)} (allowed: {', '.join(sorted(map(str, allowed)))})"
    )


@functools.cache
def _validator(schema_path: str):
    import jsonschema

    return jsonschema.Draft202012Validator(load_yaml(schema_path, allow_aliases=True))


def _path_text(parts) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def validate_schema(data: object, schema_path: str | Path, source: str | Path) -> None:
    """Check ``data`` against a JSON schema, reporting the first error as one line.

    Parameters
    ----------
    data : object
        The parsed config document.
    schema_path : str or Path
        The schema, a YAML file (JSON Schema draft 2020-12; compiled once and cached).
    source : str or Path
        The config file, named in the message.

    Raises
    ------
    ConfigError
        On the first (shallowest) schema error; an unknown key is reported with the nearest
        valid key (``did you mean `zoom`?``).
    """
    validator = _validator(str(schema_path))
    errors = sorted(
        validator.iter_errors(data),
        key=lambda e: (len(list(e.absolute_path)), list(map(str, e.absolute_path))),
    )
    if not errors:
        return
    # the deepest error of a oneOf/anyOf is the one that names the bad key
    err = errors[0]
    while err.context:
        err = sorted(err.context, key=lambda e: -len(list(e.absolute_path)))[0]
    key = _path_text(err.absolute_path) or "(top level)"
    if err.validator == "additionalProperties" and isinstance(err.instance, dict):
        allowed = list(err.schema.get("properties", {}))
        extra = [k for k in err.instance if k not in allowed]
        if extra and allowed:
            raise unknown_key(source, _path_text(err.absolute_path), extra[0], allowed)
    value = err.instance if not isinstance(err.instance, (dict, list)) else type(err.instance).__name__
    raise ConfigError(f"{source}: {key}: {value!r}: {err.message.splitlines()[0][:300]}")


def require_keys(mapping: dict, keys, where: str) -> None:
    """Check that every one of ``keys`` is in ``mapping``.

    Parameters
    ----------
    mapping : dict
        The mapping to check.
    keys : iterable
        The required keys.
    where : str
        Start of the error message (file and key path).

    Raises
    ------
    ConfigError
        For the first missing key.

    Examples
    --------
    >>> require_keys({"a": 1}, ["a", "b"], "config.yaml: x")
    Traceback (most recent call last):
    ...
    subdiv.repro.config.ConfigError: config.yaml: x: missing required key 'b'
    """
    for key in keys:
        if key not in mapping:
            raise ConfigError(f"{where}: missing required key {key!r}")


def build_mask(name: str, spec: dict, source: str | Path = "config/masks.yaml") -> Mask:
    """A mask from one ``config/masks.yaml`` entry.

    Parameters
    ----------
    name : str
        The entry's name (for messages).
    spec : dict
        ``{family, params}`` (a family of :data:`subdiv.families.FAMILIES`, exact parameters as
        quoted text) or ``{coefficients, offset, arity}``.
    source : str or Path, optional
        The file, for messages; default ``"config/masks.yaml"``.

    Returns
    -------
    Mask
        The exact mask.

    Raises
    ------
    ConfigError
        If the entry is not a mapping, names an unknown family, gives a float parameter, has
        neither ``family`` nor ``coefficients``, or the core rejects the mask.

    Examples
    --------
    >>> build_mask("b1", {"coefficients": "1/3 2/3 1 2/3 1/3", "offset": -2}).factor_power()
    2
    """
    where = f"{source}: masks.{name}"
    if not isinstance(spec, dict):
        raise ConfigError(f"{where}: {spec!r}: must be a mapping")
    try:
        if "family" in spec:
            fam = spec["family"]
            if fam not in FAMILIES:
                raise ConfigError(
                    f"{where}.family: {fam!r}: unknown family; known: {', '.join(sorted(FAMILIES))}"
                )
            params = spec.get("params") or {}
            for key, value in params.items():
                if isinstance(value, float):
                    raise ConfigError(
                        f'{where}.params.{key}: {value!r}: write exact numbers as quoted text, e.g. "1/4"'
                    )
            return make_mask(fam, **params)
        if "coefficients" in spec:
            return parse_mask(spec["coefficients"], offset=spec.get("offset", 0), arity=spec.get("arity", 3))
    except ConfigError:
        raise
    except SubdivError as err:
        raise ConfigError(f"{where}: {err}") from None
    raise ConfigError(f"{where}: needs either 'family' (with 'params') or 'coefficients'")


def load_masks(path: str | Path, schema_path: str | Path | None = None) -> dict[str, Mask]:
    """Every mask of ``config/masks.yaml``, each built and checked.

    Parameters
    ----------
    path : str or Path
        The masks file.
    schema_path : str or Path, optional
        Its schema; if given the document is checked against it first.

    Returns
    -------
    dict of str to Mask
        Mask name -> mask, in file order.

    Raises
    ------
    ConfigError
        If the file, the schema check or any entry (see :func:`build_mask`) fails.
    """
    data = load_yaml(path)
    if schema_path is not None:
        validate_schema(data, schema_path, path)
    if not isinstance(data, dict) or "masks" not in data:
        raise ConfigError(f"{path}: top level must be a mapping with key 'masks'")
    return {name: build_mask(name, spec, path) for name, spec in data["masks"].items()}


def mask_to_record(name: str, mask: Mask, spec: dict) -> dict:
    """The exact JSON record of a mask, as written to ``results/masks/<name>.json``.

    Parameters
    ----------
    name : str
        The mask's name.
    mask : Mask
        The mask.
    spec : dict
        Its ``config/masks.yaml`` entry (kept in the record; its ``source`` is copied out).

    Returns
    -------
    dict
        ``name``, ``arity``, ``offset``, ``coefficients`` (exact strings), ``source`` and ``spec``.

    Examples
    --------
    >>> b1 = build_mask("b1", {"coefficients": "1/3 2/3 1 2/3 1/3", "offset": -2})
    >>> record = mask_to_record("b1", b1, {})
    >>> record["coefficients"], record["offset"]
    (['1/3', '2/3', '1', '2/3', '1/3'], -2)
    >>> mask_from_record(record) == b1
    True
    """
    return {
        "name": name,
        "arity": mask.arity,
        "offset": mask.offset,
        "coefficients": mask.coefficient_strings(),
        "source": spec.get("source", ""),
        "spec": spec,
    }


def mask_from_record(record: dict) -> Mask:
    """The mask of a record written by :func:`mask_to_record` (its inverse).

    Parameters
    ----------
    record : dict
        A record with ``coefficients``, ``offset`` and ``arity``.

    Returns
    -------
    Mask
        A mask equal to the one the record was made from.
    """
    return parse_mask(record["coefficients"], offset=record["offset"], arity=record["arity"])


def load_mask_file(path: str | Path) -> tuple[str, Mask, dict]:
    """Read a mask record file ``results/masks/<name>.json``.

    Parameters
    ----------
    path : str or Path
        The JSON file written from :func:`mask_to_record`.

    Returns
    -------
    tuple of (str, Mask, dict)
        ``(name, mask, record)``.
    """
    record = json.loads(Path(path).read_text(encoding="utf-8"))
    return record["name"], mask_from_record(record), record


# ---------------------------------------------------------------------------------------------
# Parse-time checks of the whole workflow configuration: every key closed, every
# cross-reference resolved, every size bounded -- before Snakemake builds a DAG.

# config file -> its schema (every config file of the workflow has one)
CONFIG_FILES = {
    name: f"config/schemas/{name}.schema.yaml"
    for name in ("config", "masks", "claims", "findings", "sweeps", "captions")
}

# keys of a claim (config/claims.yaml) or a finding (config/findings.yaml) that every kind takes
CLAIM_COMMON_KEYS = (
    "id",
    "location",
    "quote",
    "quantity",
    "published",
    "kind",
    "corrected",
    "perturbed",
    "explain",
    "note",
    "evidence",
    "reason",
)
FINDING_COMMON_KEYS = ("id", "topic", "statement", "kind", "expected", "evidence", "note")
