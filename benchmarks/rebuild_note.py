"""The README's run-time sentence, generated from the last recorded clean rebuild.

``python benchmarks/run.py 3 --record`` measures a clean ``snakemake all`` (section 3), writes
the numbers to ``benchmarks/rebuild.json`` and rewrites the sentence between the README's
``<!-- rebuild-time -->`` markers from them; ``tests/test_docs.py`` checks that the two agree.

- :func:`sentence` -- the sentence for one record.
- :func:`update_readme` -- write a record and the README sentence made from it.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "benchmarks" / "rebuild.json"
START, END = "<!-- rebuild-time -->", "<!-- /rebuild-time -->"
_MARKED = re.compile(re.escape(START) + r".*?" + re.escape(END), re.S)


def _duration(seconds: float) -> str:
    minutes, rest = divmod(round(seconds), 60)
    return f"{minutes} min {rest} s" if minutes else f"{rest} s"


def sentence(record: dict) -> str:
    """The README's sentence (markers included) for a record of ``benchmarks/run.py 3``.

    Examples
    --------
    >>> sentence({"date": "2026-12-18", "cores": 2, "load_before": 0.4, "load_after": 1.4,
    ...           "wall": 74.2, "cpu": 129.5, "jobs": 42, "processes": 44})[22:98]
    'measured 2026-12-18 by `python benchmarks/run.py 3` on a 2-core machine at l'
    """
    return (
        f"{START}measured {record['date']} by `python benchmarks/run.py 3` on a {record['cores']}-core "
        f"machine at load {record['load_before']:.1f}-{record['load_after']:.1f}: "
        f"{_duration(record['wall'])} wall, {record['cpu']:.0f} CPU-s for {record['jobs']} jobs, "
        f"{record['processes']} of them Python processes (the mask exports run inside Snakemake){END}"
    )


def update_readme(record: dict, readme: Path = ROOT / "README.md", path: Path = RECORD) -> None:
    """Write ``record`` to ``benchmarks/rebuild.json`` and the README sentence made from it."""
    path.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    text = readme.read_text(encoding="utf-8")
    if not _MARKED.search(text):
        raise SystemExit(f"error: {readme}: no {START} ... {END} markers to replace")
    readme.write_text(_MARKED.sub(lambda _: sentence(record), text, count=1), encoding="utf-8")


def readme_sentence(readme: Path = ROOT / "README.md") -> str | None:
    """The marked sentence as the README has it (None without markers)."""
    match = _MARKED.search(readme.read_text(encoding="utf-8"))
    return match.group(0) if match else None
