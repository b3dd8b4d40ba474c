"""The referee files: distinct errata, referee notes and the coverage of each paper.

``config/referee/<paper>*.yaml`` (schema ``config/schemas/referee.schema.yaml``) holds, for one
paper, the **errata** -- one entry per distinct defect, with every location where it shows and
the ledger rows it rests on --, a **note** for every mismatch and unverifiable ledger row (the
paper's definition the verdict uses, whether the quote carries the hypothesis, the authors'
strongest rebuttal and why it fails or succeeds) and the **coverage** of the paper: every
checkable statement, section by section, with its ledger rows or the reason it has none.

- :func:`load_referee` -- read and schema-check every referee file; full erratum ids.
- :func:`check_referee` -- structural checks against the claims (ids exist, one erratum per row).
- :func:`assign_errata` -- after the ledger is computed: every mismatch under exactly one
  erratum, every erratum resting on mismatches only; fills the ``class`` and ``erratum`` columns.
- :func:`errata_rows` -- the rows of ``results/errata.csv`` (:data:`ERRATA_COLUMNS`), ordered
  by paper, severity and class.
- :data:`SEVERITIES`, :data:`CLASSES` -- the orders (a wrong theorem before a misprinted digit).

Class decision procedure (``docs/errata.rst``): ``understated`` -- true, and more holds;
``inconsistent`` -- two places of the paper disagree; ``typo`` -- a printed symbol or number is
off and the paper's own method gives ours; ``false`` -- does not hold under the paper's own
definitions and stated setup.
"""

from __future__ import annotations

from pathlib import Path

from .config import ConfigError, load_yaml, validate_schema

__all__ = [
    "ERRATA_COLUMNS",
    "SEVERITIES",
    "CLASSES",
    "load_referee",
    "check_referee",
    "assign_errata",
    "errata_rows",
]

ERRATA_COLUMNS = [
    "id",
    "paper",
    "class",
    "severity",
    "title",
    "locations",
    "statement",
    "correction",
    "evidence",
    "claims",
]
#: most serious first: a false theorem, a wrong proof step, a wrong printed value, a misprint
SEVERITIES = ("statement", "proof", "value", "notation")
CLASSES = ("false", "inconsistent", "typo", "understated")
PAPER_ORDER = ("pitolli2014", "alshammari2025")
SCHEMA = "config/schemas/referee.schema.yaml"


def load_referee(root: str | Path = ".") -> dict:
    """Read every ``config/referee/*.yaml`` of the checkout ``root``.

    Parameters
    ----------
    root : str or Path
        The checkout.

    Returns
    -------
    dict
        ``errata`` (list of dict, ``id`` as ``<paper>:<slug>``, with ``paper`` and ``source``),
        ``notes`` (claim id -> note), ``coverage`` (list of dict with ``paper``) and ``files``
        (the files read, relative to ``root``, sorted).

    Raises
    ------
    ConfigError
        A schema violation, a duplicate erratum id or note, naming the file and key.
    """
    root = Path(root)
    out: dict = {"errata": [], "notes": {}, "coverage": [], "files": []}
    seen: dict[str, str] = {}
    for path in sorted((root / "config" / "referee").glob("*.yaml")):
        rel = path.relative_to(root).as_posix()
        data = load_yaml(path)
        validate_schema(data, root / SCHEMA, rel)
        paper = data["paper"]
        out["files"].append(rel)
        for i, err in enumerate(data["errata"]):
            full = f"{paper}:{err['id']}"
            if full in seen:
                raise ConfigError(
                    f"{rel}: errata[{i}].id: {err['id']!r}: duplicate erratum id (also in {seen[full]})"
                )
            seen[full] = rel
            out["errata"].append({**err, "id": full, "paper": paper, "source": rel})
        for cid, note in data["notes"].items():
            if cid in out["notes"]:
                raise ConfigError(f"{rel}: notes.{cid}: a second note for this row")
            out["notes"][cid] = note
        out["coverage"] += [{**c, "paper": paper, "source": rel} for c in data["coverage"]]
    return out


def check_referee(referee: dict, claims: list[dict]) -> None:
    """Check the referee files against the claims, before anything is computed.

    Every erratum lists existing rows of its own paper, no row is under two errata, every note
    and coverage entry names existing rows.

    Parameters
    ----------
    referee : dict
        From :func:`load_referee`.
    claims : list of dict
        The entries of ``config/claims.yaml``.

    Raises
    ------
    ConfigError
        The first problem, naming the file, the erratum or row and the value.
    """
    ids = {c["id"] for c in claims}
    owner: dict[str, str] = {}
    for err in referee["errata"]:
        for cid in err["claims"]:
            if cid not in ids:
                raise ConfigError(
                    f"{err['source']}: errata {err['id']}: claims: {cid!r}: no such row in config/claims.yaml"
                )
            if cid.split(":")[0] != err["paper"]:
                raise ConfigError(
                    f"{err['source']}: errata {err['id']}: claims: {cid!r}: a row of another paper"
                )
            if cid in owner:
                raise ConfigError(
                    f"{err['source']}: errata {err['id']}: claims: {cid!r}: already under erratum {owner[cid]}"
                )
            owner[cid] = err["id"]
    for cid in referee["notes"]:
        if cid not in ids:
            raise ConfigError(f"config/referee: notes: {cid!r}: no such row in config/claims.yaml")
    for entry in referee["coverage"]:
        for cid in entry.get("claims", []):
            if cid not in ids:
                raise ConfigError(
                    f"{entry['source']}: coverage {entry['section']!r}: claims: {cid!r}: no such row"
                )


def assign_errata(rows: list[dict], referee: dict) -> None:
    """Put every computed mismatch under its erratum; fill ``class`` and ``erratum`` in place.

    Parameters
    ----------
    rows : list of dict
        Ledger rows (``id``, ``verdict``, ``class``, ``erratum``, ...) as computed.
    referee : dict
        From :func:`load_referee` (checked by :func:`check_referee`).

    Raises
    ------
    ConfigError
        A computed mismatch under no erratum, or an erratum listing a row that is not a mismatch.

    Examples
    --------
    >>> ref = {"errata": [{"id": "p:e", "class": "typo", "source": "f", "claims": ["p:x:y"]}]}
    >>> rows = [{"id": "p:x:y", "verdict": "mismatch", "class": "", "erratum": ""}]
    >>> assign_errata(rows, ref); rows[0]["class"], rows[0]["erratum"]
    ('typo', 'p:e')
    """
    owner = {cid: err for err in referee["errata"] for cid in err["claims"]}
    by_id = {r["id"]: r for r in rows}
    for err in referee["errata"]:
        for cid in err["claims"]:
            row = by_id.get(cid)
            if row is not None and row["verdict"] != "mismatch":
                raise ConfigError(
                    f"{err['source']}: errata {err['id']}: claims: {cid}: the computed verdict is "
                    f"{row['verdict']} ({row.get('computed', '')}); an erratum rests on mismatches only"
                )
    for row in rows:
        err = owner.get(row["id"])
        if row["verdict"] == "mismatch":
            if err is None:
                raise ConfigError(
                    f"config/referee: {row['id']}: the computed verdict is mismatch "
                    f"({row.get('computed', '')}) but no erratum lists it; add it to the erratum it shows"
                )
            row["class"], row["erratum"] = err["class"], err["id"]
        else:
            row["class"], row["erratum"] = "", ""


def _erratum_key(err: dict) -> tuple:
    paper = PAPER_ORDER.index(err["paper"]) if err["paper"] in PAPER_ORDER else len(PAPER_ORDER)
    return (paper, SEVERITIES.index(err["severity"]), CLASSES.index(err["class"]), err["id"])


def errata_rows(referee: dict, rows: list[dict]) -> list[list[str]]:
    """The rows of ``results/errata.csv``: the errata whose rows are in the ledger, most serious first.

    Parameters
    ----------
    referee : dict
        From :func:`load_referee`.
    rows : list of dict
        The computed ledger rows (only errata with a row here are listed: a paper left out of the
        run leaves out its errata).

    Returns
    -------
    list of list of str
        In :data:`ERRATA_COLUMNS` order; ``locations`` joined by ``"; "``, ``claims`` by spaces.
    """
    present = {r["id"] for r in rows}
    out = []
    for err in sorted(referee["errata"], key=_erratum_key):
        claims = [c for c in err["claims"] if c in present]
        if not claims:
            continue
        out.append(
            [
                err["id"],
                err["paper"],
                err["class"],
                err["severity"],
                err["title"],
                "; ".join(err["locations"]),
                err["statement"],
                err["correction"],
                err["evidence"],
                " ".join(claims),
            ]
        )
    return out
