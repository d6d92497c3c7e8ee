"""The look shared by the template and the result sheets: title band, headings, print set-up,
and the page layout of the result sheets (wrapped text's row heights, page breaks)."""

from __future__ import annotations

import math
import re
import textwrap
from typing import Iterable

from openpyxl.styles import Alignment, Border, Font, PatternFill, Side
from openpyxl.utils import get_column_letter
from openpyxl.worksheet.pagebreak import Break
from openpyxl.worksheet.worksheet import Worksheet

DARK = "1F4E78"
MID = "D9E1F2"
LIGHT = "F2F2F2"
GREY = "808080"

FONT = "Calibri"
TITLE_FONT = Font(name=FONT, bold=True, size=14, color=DARK)
BAND_FONT = Font(name=FONT, size=9, color=GREY)
BLOCK_FONT = Font(name=FONT, bold=True, color="FFFFFF")
BLOCK_FILL = PatternFill("solid", fgColor=DARK)
HEAD_FONT = Font(name=FONT, bold=True)
HEAD_FILL = PatternFill("solid", fgColor=MID)
NOTE_FONT = Font(name=FONT, italic=True, size=9, color=GREY)
THIN = Side(style="thin", color="A6A6A6")
BOX = Border(left=THIN, right=THIN, top=THIN, bottom=THIN)
WRAP = Alignment(wrap_text=True, vertical="center")
CENTER_WRAP = Alignment(wrap_text=True, horizontal="center", vertical="center")

PASS_FILL = PatternFill("solid", fgColor="C6EFCE")
PASS_FONT = Font(name=FONT, color="006100", bold=True)
FAIL_FILL = PatternFill("solid", fgColor="FFC7CE")
FAIL_FONT = Font(name=FONT, color="9C0006", bold=True)

#: the built-in Excel cell style for inputs (Excel and LibreOffice know it by name)
INPUT_STYLE = "Input"


def title_band(ws: Worksheet, title: str, band: str) -> None:
    """Row 1: the sheet's title; row 2: the title-block line (text or a formula)."""
    ws["A1"] = title
    ws["A1"].font = TITLE_FONT
    ws["A2"] = band
    ws["A2"].font = BAND_FONT
    ws.row_dimensions[1].height = 22


def block_title(ws: Worksheet, row: int, text: str, width: int, headings: tuple[str, ...] = (),
                col: int = 1) -> None:
    """A dark heading bar across ``width`` columns from ``col``; ``headings`` fill the next columns."""
    for j in range(col, col + width):
        c = ws.cell(row=row, column=j)
        c.fill = BLOCK_FILL
        c.font = BLOCK_FONT
    ws.cell(row=row, column=col, value=text)
    for i, h in enumerate(headings, start=col + 1):
        ws.cell(row=row, column=i, value=h)


def header_cell(ws: Worksheet, row: int, col: int, text: str):
    c = ws.cell(row=row, column=col, value=text)
    c.font = HEAD_FONT
    c.fill = HEAD_FILL
    c.alignment = CENTER_WRAP
    c.border = BOX
    return c


def print_setup(ws: Worksheet, landscape: bool = True) -> None:
    """A4 (fits Letter), landscape, fit to one page wide, file name and page in header/footer."""
    ws.page_setup.paperSize = ws.PAPERSIZE_A4
    ws.page_setup.orientation = "landscape" if landscape else "portrait"
    ws.page_setup.fitToWidth = 1
    ws.page_setup.fitToHeight = 0
    ws.sheet_properties.pageSetUpPr.fitToPage = True
    ws.print_options.horizontalCentered = True
    ws.page_margins.left = ws.page_margins.right = 0.5
    ws.page_margins.top = ws.page_margins.bottom = 0.75
    ws.page_margins.header = ws.page_margins.footer = 0.3
    ws.oddHeader.left.text = "&F"
    ws.oddHeader.left.size = 8
    ws.oddHeader.right.text = "&A"
    ws.oddHeader.right.size = 8
    ws.oddFooter.left.text = "conveyor_calc"
    ws.oddFooter.left.size = 8
    ws.oddFooter.right.text = "Page &P of &N"
    ws.oddFooter.right.size = 8
    ws.print_title_rows = "1:2"


# -- page layout -----------------------------------------------------------------------------
#: A4 landscape less the margins print_setup sets (0.5 in left and right, 0.75 in top and bottom), pt
PRINT_WIDTH_PT = 842.0 - 2 * 36.0
PRINT_HEIGHT_PT = 595.0 - 2 * 54.0
#: a row without a height of its own: openpyxl writes defaultRowHeight 15 (Excel's for 11 pt
#: Calibri), which LibreOffice takes too
ROW_PT = 15.0
#: the width of a digit of the 11 pt default font, px at 96 dpi (Calibri: 7; ECMA-376 §18.3.1.13).
#: Where Calibri is missing (LibreOffice on Linux takes DejaVu Sans, 9.3 px) every column is
#: wider, so a layout that fits Excel's columns fits there too, on a smaller scale
DIGIT_PX = 7.0


def column_px(ws: Worksheet, col: int) -> float:
    """The width of column ``col`` in px at 96 dpi in Excel (8.43 characters when not set)."""
    dim = ws.column_dimensions.get(get_column_letter(col))
    width = dim.width if dim is not None and dim.width else 8.43
    return width * DIGIT_PX


def widths_to(ws: Worksheet, first_col: int, right_px: float, width: float = 14.0) -> int:
    """Give columns ``first_col``.. the ``width`` (the last one between half and 1.5 times
    it), so that they end at ``right_px`` (the right edge of a chart), and the page printed
    one page wide is no wider than what it holds. Returns the last column."""
    x = sum(column_px(ws, c) for c in range(1, first_col))
    col = first_col
    if x >= right_px:
        return first_col - 1
    while True:
        rest = (right_px - x) / DIGIT_PX
        if rest <= 1.5 * width:
            ws.column_dimensions[get_column_letter(col)].width = round(rest + 0.05, 2)
            return col
        ws.column_dimensions[get_column_letter(col)].width = width
        x += width * DIGIT_PX
        col += 1


def fit_scale(ws: Worksheet, last_col: int) -> float:
    """The scale "fit to one page wide" prints columns 1..``last_col`` at (whole percent, at
    most 100 %), as Excel computes it."""
    width_pt = sum(column_px(ws, c) for c in range(1, last_col + 1)) * 0.75
    return min(100, math.floor(100 * PRINT_WIDTH_PT / width_pt)) / 100 if width_pt > 0 else 1.0


def text_lines(text: object, width: float, bold: bool = False, size: float = 11) -> int:
    """Lines ``text`` takes in a wrapped cell ``width`` characters wide: a greedy word wrap at
    1.15 characters of 11 pt text per unit of width (1.05 bold), a character less for the
    cell's padding. Measured on the rendered sheets: a unit of width holds 1.2 characters of
    text, 1.13 bold; the estimate errs to a line too many, not to a line cut off.

    >>> text_lines("concave curve, return: least transient tension (edge buckling)", 40)
    2
    >>> text_lines("drive 1 in (carry strand, chainage 1820 m)", 40), text_lines("", 11)
    (1, 1)
    """
    per_line = max(3, int(width * (1.05 if bold else 1.15) * 11.0 / size) - 1)
    return sum(max(1, len(textwrap.wrap(part, per_line))) for part in str(text).split("\n"))


def line_pt(size: float = 11) -> float:
    """The height of one line of ``size`` pt text in a row (15 pt for 11 pt, as Excel's rows),
    in whole pixels (0.75 pt), as Excel stores a row's height.

    >>> line_pt(11), line_pt(9), line_pt(8)
    (15.0, 12.0, 11.25)
    """
    return max(11.25, round(size * 15.0 / 11.0 / 0.75) * 0.75)


_ALIGNMENTS: dict[tuple, Alignment] = {}


def _alignment(horizontal, vertical, wrap_text, indent) -> Alignment:
    """One Alignment object per look (a few hundred rows are wrapped per workbook)."""
    key = (horizontal, vertical, wrap_text, indent)
    if key not in _ALIGNMENTS:
        _ALIGNMENTS[key] = Alignment(horizontal=horizontal, vertical=vertical, wrap_text=wrap_text, indent=indent)
    return _ALIGNMENTS[key]


def wrap_row(ws: Worksheet, row: int, cols: Iterable[int], widths: dict[int, float] | None = None,
             vertical: str = "top", also: Iterable[int] = ()) -> int:
    """Wrap the text of ``cols`` in ``row`` and make the row tall enough for the longest
    (column widths from the sheet, or ``widths`` for a cell merged across columns); the
    cells of ``also`` take the same vertical alignment. Returns the lines the row holds."""
    cols = list(cols)
    for col in also:
        cell = ws.cell(row=row, column=col)
        a = cell.alignment
        cell.alignment = _alignment(a.horizontal, vertical, a.wrap_text, a.indent)
    lines = 1
    for col in cols:
        cell = ws.cell(row=row, column=col)
        a = cell.alignment
        cell.alignment = _alignment(a.horizontal, vertical or a.vertical, True, a.indent)
        if cell.value is None:
            continue
        dim = ws.column_dimensions.get(get_column_letter(col))
        width = (widths or {}).get(col) or (dim.width if dim is not None and dim.width else 8.43)
        font = cell.font
        lines = max(lines, text_lines(cell.value, width, bool(font.b), font.sz or 11))
    size = max((ws.cell(row=row, column=c).font.sz or 11) for c in cols) if cols else 11
    height = lines * line_pt(size)
    if height > (ws.row_dimensions[row].height or ROW_PT):
        ws.row_dimensions[row].height = height
    return lines


def row_pt(ws: Worksheet, row: int) -> float:
    return ws.row_dimensions[row].height if row in ws.row_dimensions and ws.row_dimensions[row].height \
        else ROW_PT


def rows_pt(ws: Worksheet, first: int, last: int) -> float:
    """The height of rows ``first``..``last``, pt (0 for none)."""
    return sum(row_pt(ws, r) for r in range(first, last + 1))


def _title_rows(ws: Worksheet) -> range:
    m = re.fullmatch(r"\$?(\d+):\$?(\d+)", str(ws.print_title_rows or "").split("!")[-1])
    return range(int(m.group(1)), int(m.group(2)) + 1) if m else range(0)


def paginate(ws: Worksheet, last_row: int, last_col: int, keep: Iterable[tuple[int, int]] = ()) -> list[int]:
    """Page breaks for printing rows 1..``last_row`` one page wide (:func:`print_setup`): a
    break wherever a page is full, and before a block of ``keep`` (first, last row: a chart,
    a table, a table's title with its head and first rows) that would be split by one and
    fits on a page of its own (of blocks from one row, the longest that fits). Every break is a manual one, so Excel and LibreOffice print the same
    pages; the page height is reckoned at Excel's scale, the larger one, so neither printer
    needs a break of its own. Returns the rows the pages start at."""
    scale = fit_scale(ws, last_col)
    titles = sum(row_pt(ws, r) for r in _title_rows(ws))
    first_page = PRINT_HEIGHT_PT / scale * 0.99  # 1 %: the rounding of row heights to pixels
    page = first_page - titles
    blocks: dict[int, list[int]] = {}
    for a, b in keep:
        blocks.setdefault(a, []).append(b)
    starts, used, room = [1], 0.0, first_page
    for r in range(1, last_row + 1):
        h = row_pt(ws, r)
        if r in blocks and used > 0:
            # the longest block from here that fits on a page (a whole table, else its title,
            # head and first rows)
            fitting = [b for b in blocks[r] if rows_pt(ws, r, min(b, last_row)) <= page]
            if fitting and used + rows_pt(ws, r, min(max(fitting), last_row)) > room:
                starts.append(r)
                used, room = 0.0, page
        if used > 0 and used + h > room:
            starts.append(r)
            used, room = 0.0, page
        used += h
    ws.row_breaks.brk = []
    for r in starts[1:]:
        ws.row_breaks.append(Break(id=r - 1))
    return starts
