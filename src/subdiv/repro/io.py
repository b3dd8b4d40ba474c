"""Atomic, deterministic output files.

- :func:`atomic_write` -- write bytes/text to a temporary file in the target folder, then rename
  (an interrupted job never leaves a partial file under the final name; a failed write is one
  line ``cannot write <path>: <reason>`` and leaves no temporary file).
- :func:`write_json` -- sorted keys, fixed indentation, trailing newline.
- :func:`write_table` -- one table as ``.csv``, ``.md`` and ``.tex`` (same rows, same order).
- :func:`csv_table`, :func:`markdown_table`, :func:`latex_table` -- the text forms, written by pandas
  (``DataFrame.to_csv``, ``DataFrame.to_markdown`` through tabulate, ``Styler.to_latex``) from a
  frame of text cells (:func:`format_cell`), so pandas never infers or formats a number.
- :func:`merge_csv_chunks` -- the rows of chunked CSV outputs (sweeps, regularity curves), in order, as
  one ``pd.concat`` frame of text; :func:`merge_csv_text` -- the same written back as CSV text,
  without pandas.
- :func:`format_cell` -- the text of one table cell (booleans, exact rationals, lists).
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

from .._atomic import replaced_atomically
from ..rational import format_rational

__all__ = [
    "atomic_write",
    "write_json",
    "write_table",
    "markdown_table",
    "latex_table",
    "csv_table",
    "format_cell",
    "merge_csv_chunks",
    "merge_csv_text",
]


def atomic_write(path: str | Path, data: str | bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file in the same folder, then rename).

    Parameters
    ----------
    path : str or Path
        The target file; missing parent folders are created.
    data : str or bytes
        The content; text is written as UTF-8 with ``\\n`` line ends.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    SubdivError
        ``cannot write <path>: <reason>`` when the disk is full, the folder is not writable, ...;
        the temporary file (named after this host and process) is removed, the target untouched.
    """
    path = Path(path)
    mode = "wb" if isinstance(data, bytes) else "w"
    with replaced_atomically(path) as tmp:
        with open(tmp, mode, **({} if mode == "wb" else {"encoding": "utf-8", "newline": "\n"})) as fh:
            fh.write(data)
    return path


def write_json(path: str | Path, obj: object) -> Path:
    """Write ``obj`` as deterministic JSON (sorted keys, 2-space indent, trailing newline), atomically.

    Parameters
    ----------
    path : str or Path
        The target file.
    obj : object
        Anything :func:`json.dumps` accepts.

    Returns
    -------
    Path
        ``path`` (written by :func:`atomic_write`).
    """
    return atomic_write(path, json.dumps(obj, indent=2, sort_keys=True, ensure_ascii=False) + "\n")


def format_cell(value: object, booleans: tuple[str, str] = ("yes", "no")) -> str:
    """The text of one table cell.

    Parameters
    ----------
    value : object
        ``None``, a bool, a :class:`~fractions.Fraction`, a list/tuple of such, or anything with ``str``.
    booleans : tuple of (str, str), optional
        The texts of True and False; default ``("yes", "no")`` (tables; the sweeps use
        ``("true", "false")``).

    Returns
    -------
    str
        ``""`` for None, ``booleans[0]``/``[1]`` for True/False, exact ``p/q`` for a Fraction,
        the items' texts joined by spaces for a list, else ``str(value)``.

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


def _text_frame(columns: list[str], rows: list[list]):
    """A :class:`pandas.DataFrame` of the cells' texts (:func:`format_cell`), dtype ``object``."""
    import pandas as pd

    return pd.DataFrame([[format_cell(v) for v in row] for row in rows], columns=list(columns), dtype=object)


def csv_table(columns: list[str], rows: list[list]) -> str:
    """RFC-4180 CSV text of a table, with ``\\n`` line ends.

    Parameters
    ----------
    columns : list of str
        The header.
    rows : list of list
        The rows; each cell through :func:`format_cell`.

    Returns
    -------
    str
        The CSV text, header first.

    Examples
    --------
    >>> csv_table(["a", "b"], [[True, "x,y"]])
    'a,b\\nyes,"x,y"\\n'
    """
    return _text_frame(columns, rows).to_csv(index=False, lineterminator="\n")


def merge_csv_chunks(chunk_texts: list[str], what: str = "chunks", first: str | None = None):
    """The rows of CSV chunks (one header each) as one frame of text, sorted by the integer first column.

    Parameters
    ----------
    chunk_texts : list of str
        The CSV text of each chunk (empty chunks are skipped).
    what : str, optional
        What the chunks are, for the error message; default ``"chunks"``.
    first : str, optional
        The expected name of the first column (refuses chunks of an older format).

    Returns
    -------
    pandas.DataFrame
        The chunks' rows (``pd.concat``), every cell the text read (no number or NA parsing), in
        the order of the first column (stable: equal numbers keep the chunks' order); no columns
        if there is no chunk at all.

    Raises
    ------
    SubdivError
        When the chunks' headers differ, or ``first`` is given and the first column is not named so.

    Examples
    --------
    >>> merge_csv_chunks(["i,v\\n2,b\\n", "i,v\\n1,\\n"]).values.tolist()
    [['1', ''], ['2', 'b']]
    """
    import io

    import pandas as pd

    from ..errors import SubdivError

    frames: list[pd.DataFrame] = []
    for text in chunk_texts:
        if not text.strip():
            continue
        frame = pd.read_csv(io.StringIO(text), dtype=str, keep_default_na=False, na_filter=False)
        header = list(frame.columns)
        if (frames and header != list(frames[0].columns)) or (first is not None and header[0] != first):
            raise SubdivError(f"{what} have different columns; rerun from scratch")
        frames.append(frame)
    if not frames:
        return pd.DataFrame()
    merged = pd.concat(frames, ignore_index=True)
    return merged.sort_values(
        merged.columns[0], key=lambda c: c.astype(int), kind="stable", ignore_index=True
    )


def merge_csv_text(chunk_texts: list[str], what: str = "chunks", first: str | None = None) -> str:
    """The text of :func:`merge_csv_chunks` written back as CSV
    (``merge_csv_chunks(...).to_csv(index=False, lineterminator="\\n")``), without pandas.

    The chunks are read and written with the :mod:`csv` module, as pandas reads and writes text
    cells (no number or NA parsing, minimal quoting): a job that only joins chunks -- a
    regularity curve of one chunk -- does not import pandas (~0.3 s).  Chunks that pandas might
    read differently (blank lines, rows of another length, repeated or empty column names, a
    byte-order mark, a first column that is no integer) and the case of no chunk at all go
    through pandas itself.

    Examples
    --------
    >>> merge_csv_text(["i,v\\n2,b\\n", "i,v\\n1,\\n"])
    'i,v\\n1,\\n2,b\\n'
    """
    import csv
    import io

    header: list[str] | None = None
    rows: list[list[str]] = []
    keys: list[int] = []
    for text in chunk_texts:
        if not text.strip():
            continue
        table = list(csv.reader(io.StringIO(text)))
        head, body = table[0], table[1:]
        header = head if header is None else header
        try:
            keys += [int(row[0]) for row in body]
        except (ValueError, IndexError):
            header = None
        if (
            header is None
            or head != header
            or (first is not None and head[:1] != [first])
            or text.startswith("\ufeff")
            or "\r" in text
            or not all(head)
            or len(set(head)) != len(head)
            or any(len(row) != len(head) for row in body)
        ):  # pandas decides: it reads these its own way, or raises
            return merge_csv_chunks(chunk_texts, what, first).to_csv(index=False, lineterminator="\n")
        rows += body
    if header is None:
        return merge_csv_chunks(chunk_texts, what, first).to_csv(index=False, lineterminator="\n")
    order = sorted(range(len(rows)), key=keys.__getitem__)  # stable, as pandas' kind="stable"
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows[i] for i in order)
    return buf.getvalue()


def markdown_table(columns: list[str], rows: list[list]) -> str:
    """A GitHub-flavoured Markdown table (``DataFrame.to_markdown``: tabulate's ``pipe`` format).

    Parameters
    ----------
    columns, rows
        The table, as for :func:`csv_table`; ``|`` in a header or cell is escaped. The cells are
        shown as their text (no number parsing), left-aligned, the columns padded to one width.

    Returns
    -------
    str
        The table, without a trailing newline.

    Examples
    --------
    >>> print(markdown_table(["a", "b"], [[1, "x|y"]]))
    | a   | b    |
    |:----|:-----|
    | 1   | x\\|y |
    """

    def escape(text: str) -> str:
        return text.replace("|", "\\|")

    frame = _text_frame(columns, rows).map(escape)
    frame.columns = [escape(c) for c in frame.columns]
    # disable_numparse: the cells are the text to show (tabulate would reformat "1e5" or "0.10")
    return frame.to_markdown(index=False, disable_numparse=True)


def latex_table(columns: list[str], rows: list[list], caption: str = "") -> str:
    """A booktabs ``tabular`` of a table (``Styler.to_latex``), with the caption as a leading comment.

    Parameters
    ----------
    columns, rows
        The table, as for :func:`csv_table`; a formula ``$...$`` in a header or cell is kept as
        math, TeX specials outside it are escaped (pandas' ``escape="latex-math"``: ``\\&``,
        ``\\_``, ..., ``~`` as ``\\textasciitilde``).  Headers and cells are escaped each with
        ``escape="latex"`` when none of them has a ``$``, so a table without formulas is written
        exactly as before formulas were kept (``latex-math`` also keeps ``\\(...\\)`` and ``\\$``).
    caption : str, optional
        Written as the first line ``% caption`` (``% table`` if empty).

    Returns
    -------
    str
        The LaTeX text, without a trailing newline.

    Examples
    --------
    >>> print(latex_table(["mask", "k_max"], [["b3", Fraction(1, 2)]], "demo"))
    % demo
    \\begin{tabular}{ll}
    \\toprule
    mask & k\\_max \\\\
    \\midrule
    b3 & 1/2 \\\\
    \\bottomrule
    \\end{tabular}
    >>> print("\\n".join(latex_table(["$x_1$ & x_1"], [["$a_{3/128,6}$ of b_3"]]).split("\\n")[3:6]))
    $x_1$ \\& x\\_1 \\\\
    \\midrule
    $a_{3/128,6}$ of b\\_3 \\\\
    """
    frame = _text_frame(columns, rows)
    math_cells = "latex-math" if any("$" in text for text in frame.to_numpy().ravel()) else "latex"
    math_header = "latex-math" if any("$" in text for text in frame.columns) else "latex"
    styler = frame.style.hide(axis="index").format(escape=math_cells).format_index(escape=math_header, axis=1)
    tabular = styler.to_latex(hrules=True, column_format="l" * len(columns))
    return (f"% {caption}" if caption else "% table") + "\n" + tabular.rstrip("\n")


def write_table(stem: str | Path, columns: list[str], rows: list[list], caption: str = "") -> list[Path]:
    """Write one table as ``stem.csv``, ``stem.md`` and ``stem.tex`` (same rows, same order), atomically.

    Parameters
    ----------
    stem : str or Path
        The path without suffix.
    columns, rows
        The table, as for :func:`csv_table`.
    caption : str, optional
        Above the Markdown table and as the LaTeX comment.

    Returns
    -------
    list of Path
        The three paths, in the order csv, md, tex.
    """
    stem = Path(stem)
    md = (f"{caption}\n\n" if caption else "") + markdown_table(columns, rows) + "\n"
    return [
        atomic_write(stem.with_suffix(".csv"), csv_table(columns, rows)),
        atomic_write(stem.with_suffix(".md"), md),
        atomic_write(stem.with_suffix(".tex"), latex_table(columns, rows, caption) + "\n"),
    ]
