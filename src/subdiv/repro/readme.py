"""Regenerate (or check) the "Findings" section of README.md from the built ledger.

``python -m subdiv.repro.readme [--check] [results_dir]`` reads ``results/claims.csv`` and
``results/findings.csv`` and rewrites the text between the markers of
:data:`subdiv.repro.errata.README_START` / ``README_END`` (``--check``: exit 1 if it differs).

- :func:`section_from_results` -- the generated section for a results directory.
- :func:`replace_section` -- a text with its marked section replaced.
- :func:`main` -- the command line.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

from .errata import README_END, README_START, readme_findings

__all__ = ["section_from_results", "replace_section", "main"]


def _rows(path: Path) -> list[list]:
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.reader(fh))[1:]


def section_from_results(results: Path) -> str:
    """The generated "Findings" section for a results directory.

    Parameters
    ----------
    results : Path
        The directory with ``claims.csv``, ``errata.csv`` and ``findings.csv``.

    Returns
    -------
    str
        The section (see :func:`subdiv.repro.errata.readme_findings`).

    Raises
    ------
    OSError
        If either CSV file cannot be read.
    """
    return readme_findings(
        _rows(results / "claims.csv"), _rows(results / "findings.csv"), _rows(results / "errata.csv")
    )


def replace_section(text: str, section: str) -> str:
    """``text`` with the marked section replaced by ``section``.

    Parameters
    ----------
    text : str
        The README text, containing both markers (the end marker followed by a newline).
    section : str
        The new section, markers included (as from :func:`section_from_results`).

    Returns
    -------
    str
        The new text.

    Raises
    ------
    ValueError
        If a marker is missing.

    Examples
    --------
    >>> text = f"intro\\n{README_START}\\nold\\n{README_END}\\nrest\\n"
    >>> replace_section(text, "NEW\\n")
    'intro\\nNEW\\nrest\\n'
    """
    start, end = text.index(README_START), text.index(README_END) + len(README_END) + 1
    return text[:start] + section + text[end:]


def main(argv: list[str] | None = None) -> int:
    """The command line ``python -m subdiv.repro.readme [--check] [results_dir]``.

    Rewrites the Findings section of the repository's ``README.md`` from ``results_dir``
    (default ``results``); with ``--check`` only compares.

    Parameters
    ----------
    argv : list of str, optional
        The arguments; default ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status: 0, or 1 when ``--check`` finds the section out of date.
    """
    args = list(sys.argv[1:] if argv is None else argv)
    check = "--check" in args
    args = [a for a in args if a != "--check"]
    results = Path(args[0] if args else "results")
    readme = Path(__file__).resolve().parents[3] / "README.md"
    text = readme.read_text(encoding="utf-8")
    new = replace_section(text, section_from_results(results))
    if check:
        if new != text:
            print(
                "README.md: the Findings section differs from the ledger; run python -m subdiv.repro.readme"
            )
            return 1
        return 0
    readme.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
