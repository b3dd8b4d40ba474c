"""Atomic, deterministic output files.

- :func:`atomic_write` -- write bytes/text to a temporary file in the target folder, then rename
  (an interrupted job never leaves a partial file under the final name).
- :func:`write_json` -- sorted keys, fixed indentation, trailing newline.
- :func:`write_table` -- one table as ``.csv``, ``.md`` and ``.tex`` (same rows, same order).
- :func:`markdown_table`, :func:`latex_table` -- the text forms.
- :func:`merge_csv_chunks` -- the rows of chunked CSV outputs (sweeps, regularity curves), in order.
- :func:`format_cell` -- the text of one table cell (booleans, exact rationals, lists).
"""

from __future__ import annotations

import json
import os
from fractions import Fraction
from pathlib import Path

from ..rational import format_rational

__all__ = ["atomic_write", "write_json", "write_table", "markdown_table", "latex_table", "csv_table", "format_cell",
           "merge_csv_chunks"]


def atomic_write(path, data) -> Path:
    """Write ``data`` (str or bytes) to ``path`` atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(tmp, mode, **({} if mode == "wb" else {"encoding": "utf-8", "newline": "\n"})) as fh:
        fh.write(data)
    os.replace(tmp, path)
    return path


def write_json(path, obj) -> Path:
    """Deterministic JSON (sorted keys, 2-space indent)."""
    return atomic_write(path, json.dumps(obj, indent=2, sort_keys=True, ensure_ascii=False) + "\n")


def format_cell(value: object, booleans: tuple[str, str] = ("yes", "no")) -> str:
    """Text of one table cell: ``""`` for None, ``booleans[0]``/``[1]`` for True/False, exact
    ``p/q`` for a Fraction, items joined by spaces for a list.

    Examples
    --------
    >>> format_cell([True, None, Fraction(6, 81)]), format_cell(False, ("true", "false"))
    ('yes  2/27', 'false')
    """
    if value is None:
        return ""
    if isinstance(value, bool):
        return booleans[0] if value else booleans[1]
    if isinstance(value, Fraction):
        return format_rational(value)
    if isinstance(value, (list, tuple)):
        return " ".join(format_cell(v, booleans) for v in value)
    return str(value)



def csv_table(columns: list[str], rows: list[list]) -> str:
    """RFC-4180 CSV text with ``\\n`` line ends."""
    import csv
    import io as _io

    buf = _io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([format_cell(v) for v in row])
    return buf.getvalue()


def merge_csv_chunks(chunk_texts: list[str], what: str = "chunks", first: str | None = None
                     ) -> tuple[list[str], list[list[str]]]:
    """Header and rows of CSV chunks (one header each), sorted by the integer first column.

    Raises :class:`~subdiv.errors.SubdivError` when the chunks' headers differ, or when ``first``
    is given and the first column is not named so (chunks of an older format).

    Examples
    --------
    >>> merge_csv_chunks(["i,v\\n2,b\\n", "i,v\\n1,a\\n"])
    (['i', 'v'], [['1', 'a'], ['2', 'b']])
    """
    import csv
    import io

    from ..errors import SubdivError

    header, rows = None, []
    for text in chunk_texts:
        lines = list(csv.reader(io.StringIO(text)))
        if not lines:
            continue
        header = header or lines[0]
        if lines[0] != header or (first is not None and header[0] != first):
            raise SubdivError(f"{what} have different columns; rerun from scratch")
        rows += lines[1:]
    rows.sort(key=lambda r: int(r[0]))
    return header or [], rows


def markdown_table(columns: list[str], rows: list[list]) -> str:
    """GitHub-flavoured Markdown table.

    Examples
    --------
    >>> print(markdown_table(["a", "b"], [[1, "x|y"]]))
    | a | b |
    |---|---|
    | 1 | x\\|y |
    """
    esc = lambda s: format_cell(s).replace("|", "\\|")  # noqa: E731
    lines = ["| " + " | ".join(columns) + " |", "|" + "|".join("---" for _ in columns) + "|"]
    lines += ["| " + " | ".join(esc(v) for v in row) + " |" for row in rows]
    return "\n".join(lines)


_TEX = {"&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_", "{": r"\{", "}": r"\}",
        "~": r"\textasciitilde{}", "^": r"\textasciicircum{}", "\\": r"\textbackslash{}"}


def _tex(value) -> str:
    return "".join(_TEX.get(ch, ch) for ch in format_cell(value))


def latex_table(columns: list[str], rows: list[list], caption: str = "") -> str:
    """A ``tabular`` (booktabs) with an optional caption comment."""
    lines = [f"% {caption}" if caption else "% table", r"\begin{tabular}{" + "l" * len(columns) + "}", r"\toprule",
             " & ".join(_tex(c) for c in columns) + r" \\", r"\midrule"]
    lines += [" & ".join(_tex(v) for v in row) + r" \\" for row in rows]
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines)


def write_table(stem, columns: list[str], rows: list[list], caption: str = "") -> list[Path]:
    """Write ``stem.csv``, ``stem.md`` and ``stem.tex``; returns the paths."""
    stem = Path(stem)
    md = (f"{caption}\n\n" if caption else "") + markdown_table(columns, rows) + "\n"
    return [
        atomic_write(stem.with_suffix(".csv"), csv_table(columns, rows)),
        atomic_write(stem.with_suffix(".md"), md),
        atomic_write(stem.with_suffix(".tex"), latex_table(columns, rows, caption) + "\n"),
    ]
