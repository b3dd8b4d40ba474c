"""The result tables' text forms (subdiv.repro.io, written by pandas) against independent readers.

- CSV: byte-identical to the standard library's ``csv.writer`` (the project's CSV bytes).
- Markdown: every row splits back, at the unescaped ``|``, into the cells' texts.
- LaTeX: every row has one field per column and no TeX special character left unescaped.
- Chunk merging (sweeps, regularity curves): the cells' text kept as written, rows in order.
"""

from __future__ import annotations

import csv
import io
import re
from fractions import Fraction

import pytest

from subdiv.errors import SubdivError
from subdiv.repro.io import (
    _text_frame,
    csv_table,
    format_cell,
    latex_table,
    markdown_table,
    merge_csv_chunks,
    merge_csv_text,
)
from subdiv.repro.regularity_curves import aggregate

#: cells that need quoting, escaping or exact text: commas, quotes, newlines, pipes, TeX specials,
#: numbers tabulate or pandas would reformat, empty cells, a lone empty cell (CSV writes "")
COLUMNS = ["name", "k_max", "note"]
ROWS = [
    ["b3", Fraction(1, 3), 'a "quoted", comma'],
    ["x|y", "1e5", "0.10"],
    ["", None, "50% of $a_{1}$ & #2 ~ b^c \\ d"],
    [True, False, [Fraction(6, 81), None, 1]],
]


def _stdlib_csv(columns, rows) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(columns)
    writer.writerows([format_cell(v) for v in row] for row in rows)
    return buf.getvalue()


def test_csv_table_bytes_equal_the_csv_module():
    assert csv_table(COLUMNS, ROWS) == _stdlib_csv(COLUMNS, ROWS)
    assert csv_table(["only"], [[""], [None]]) == _stdlib_csv(["only"], [[""], [None]]) == 'only\n""\n""\n'
    assert csv_table(["a", "b"], []) == "a,b\n"
    assert csv_table(["a", "b"], [["line\nbreak", "x"]]) == _stdlib_csv(["a", "b"], [["line\nbreak", "x"]])


def test_markdown_table_rows_split_back_into_the_cells():
    lines = markdown_table(COLUMNS, ROWS).split("\n")
    assert len(lines) == 2 + len(ROWS)
    assert re.fullmatch(r"\|(:-+\|)+", lines[1])

    def cells(line: str) -> list[str]:
        inner = line.strip()[1:-1]
        return [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", inner)]

    assert cells(lines[0]) == COLUMNS
    assert [cells(line) for line in lines[2:]] == [[format_cell(v).strip() for v in row] for row in ROWS]


def test_latex_table_escapes_every_tex_special():
    lines = latex_table(COLUMNS, ROWS, "caption").split("\n")
    assert lines[:3] == ["% caption", r"\begin{tabular}{lll}", r"\toprule"]
    assert lines[4] == r"\midrule" and lines[-2:] == [r"\bottomrule", r"\end{tabular}"]
    body = [lines[3], *lines[5:-2]]
    assert len(body) == 1 + len(ROWS)
    for line in body:
        assert line.endswith(r" \\")
        fields = line[: -len(r" \\")].split(" & ")
        assert len(fields) == len(COLUMNS)
        for field in fields:
            # once the escapes (control words, backslash + special) are removed, no special is left
            # and the formulas ``$...$`` kept as math are cut out, no special is left
            bare = re.sub(r"\$[^$]*\$|\\[A-Za-z]+(\{\})? ?|\\[&%$#_{}]", "", field)
            assert not re.search(r"[&%$#_{}~^\\]", bare), field
    assert r"k\_max" in lines[3] and r"50\% of $a_{1}$ \& \#2" in lines[7]


def test_latex_table_keeps_formulas_as_math_and_escapes_the_rest():
    """``$...$`` in a header or cell stays math; ``_`` and ``&`` outside it are escaped."""
    lines = latex_table(["$x_1$ & x_1", "k"], [["$x_1$ & x_1", "a_b"]], "c").split("\n")
    assert lines[3] == r"$x_1$ \& x\_1 & k \\"
    assert lines[5] == r"$x_1$ \& x\_1 & a\_b \\"
    # a lone dollar is no formula: escaped as before
    assert latex_table(["a"], [["$5 & $x$"]]).split("\n")[4] == r"\midrule"
    assert latex_table(["a"], [["costs $5"]]).split("\n")[5] == r"costs \$5 \\"


def test_latex_table_without_dollar_is_written_as_with_plain_latex_escaping():
    """A table with no ``$`` comes out byte for byte as pandas' ``escape="latex"`` writes it (the
    tables before formulas were kept), ``\\(...\\)`` included."""
    columns = ["name", "k_max", "x \\(y\\)"]
    rows = [row for row in ROWS if "$" not in format_cell(row[2])] + [["5% & #", "\\(a_1\\)", "~^"]]
    frame = _text_frame(columns, rows)
    plain = frame.style.hide(axis="index").format(escape="latex").format_index(escape="latex", axis=1)
    expected = "% cap\n" + plain.to_latex(hrules=True, column_format="lll").rstrip("\n")
    assert latex_table(columns, rows, "cap") == expected
    assert r"5\% \& \#" in expected and r"\textbackslash (a\_1\textbackslash )" in expected


def test_merged_chunks_keep_every_cell_as_text_and_sort_by_point():
    """Cells pandas would parse (NA, nan, 1e5, 0.10, quoted commas, empty) come back as written."""
    rows = [["3", "NA", "1e5"], ["0", "", 'x, "y"'], ["12", "nan", "0.10"], ["1", "true", "-0"]]
    chunks = [_stdlib_csv(["point", "a", "b"], rows[:2]), "", _stdlib_csv(["point", "a", "b"], rows[2:])]
    ordered = sorted(rows, key=lambda r: int(r[0]))
    assert merge_csv_chunks(chunks).values.tolist() == ordered
    assert aggregate(chunks[::-1]) == _stdlib_csv(["point", "a", "b"], ordered)


def test_merged_text_without_pandas_is_pandas_text():
    """merge_csv_text writes what merge_csv_chunks(...).to_csv writes, also for cells with commas,
    quotes, newlines, for equal point numbers (stable) and for chunks it leaves to pandas."""

    def by_pandas(chunks, first=None):
        return merge_csv_chunks(chunks, first=first).to_csv(index=False, lineterminator="\n")

    rows = [
        ["3", "NA", "1e5"],
        ["0", "", 'x, "y"'],
        ["12", "a\nb", " 0.10 "],
        ["3", "true", "-0"],
        ["1", "", ""],
    ]
    header = ["point", "a", "b"]
    cases = [
        [_stdlib_csv(header, rows[:2]), "", _stdlib_csv(header, rows[2:])],
        [_stdlib_csv(header, rows[3:]), _stdlib_csv(header, rows[:3])],
        [_stdlib_csv(header, [])],
        [_stdlib_csv(["point"], [["2"], ["1"]])],
        ["point,a\n2,x\n\n1,y\n"],  # a blank line: pandas skips it
        ["point,point\n1,2\n"],  # repeated names: pandas renames
        ["point,a\r\n1,x\r\n"],
        ["\ufeffpoint,a\n1,x\n"],
    ]
    for chunks in cases:
        assert merge_csv_text(chunks) == by_pandas(chunks), chunks
    assert merge_csv_text(cases[0], first="point") == by_pandas(cases[0], first="point")
    for bad in (["point,a\n1,x\n", "point,b\n2,y\n"], ["p,a\n1,x\n"]):
        with pytest.raises(SubdivError, match="different columns"):
            merge_csv_text(bad, first="point" if len(bad) == 1 else None)
    with pytest.raises(ValueError):
        merge_csv_text(["point,a\nx,1\n"])
