"""The input workbook as an engineer prints it and hands it in: no note printed over the next
one, no value cut at its column's edge, no page of empty input rows, the title band whole.

The committed template and the BC101 sample (the template filled in) are reopened with
openpyxl and measured in Excel's units, as tests/functional/test_workbook_print.py measures
the result sheets: a column ``w`` wide is ``7 w`` px and holds about ``1.2 w`` characters of
11 pt text (1.13 bold), in proportion for other sizes; a line of ``s`` pt text takes
``15 s / 11`` pt of a row in whole pixels (12 pt for 9 pt text, as Excel's rows of 9 pt
Calibri); a row without a height is 15 pt; printed one page wide, A4
landscape less the margins is 770 x 487 pt.
"""

import math
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import openpyxl
import pytest
from openpyxl.utils import get_column_letter, range_boundaries

from conveyor_calc.formats.toml_io import load_toml
from conveyor_calc.model.build import design_to_dict
from conveyor_calc.model.schema import BOOL
from conveyor_calc.workbook.layout import SHEETS, place
from conveyor_calc.workbook.template import block_data, filled_template

ROOT = Path(__file__).resolve().parents[2]
WORKBOOKS = {"template": ROOT / "templates" / "conveyor_design.xlsx", "bc101": ROOT / "samples" / "bc101.xlsx"}
PAGE_W_PT, PAGE_H_PT = 842 - 72, 595 - 108


@pytest.fixture(scope="module", params=sorted(WORKBOOKS))
def workbook(request):
    return request.param, openpyxl.load_workbook(WORKBOOKS[request.param])


@pytest.fixture(scope="module")
def bc101():
    return design_to_dict(load_toml(ROOT / "samples" / "bc101.toml"))


def width(ws, col: int) -> float:
    dim = ws.column_dimensions.get(get_column_letter(col))
    return dim.width if dim is not None and dim.width else 8.43


def height(ws, row: int) -> float:
    return ws.row_dimensions[row].height or 15.0


def print_ranges(ws) -> list[tuple[int, int, int, int]]:
    """(first col, first row, last col, last row) of every print range; without a print area
    Excel prints the used range."""
    if not ws.print_area:
        return [(1, 1, ws.max_column, ws.max_row)]
    return [range_boundaries(part.split("!")[-1].replace("$", "")) for part in ws.print_area.split(",")]


def printed_rows(ws) -> set[int]:
    return {r for _, a, _, b in print_ranges(ws) for r in range(a, b + 1)}


def last_printed_col(ws) -> int:
    return max(c for _, _, c, _ in print_ranges(ws))


def scale(ws) -> float:
    width_pt = sum(width(ws, c) for c in range(1, last_printed_col(ws) + 1)) * 7 * 0.75
    return min(100, math.floor(100 * PAGE_W_PT / width_pt)) / 100


def room(ws, cell) -> float:
    """The width a text has: its column (or merged columns), and for a text that does not
    wrap and is left-aligned, the empty cells right of it to the print area's edge (Excel
    runs it on over them)."""
    for rng in ws.merged_cells.ranges:
        if cell.coordinate in rng:
            return sum(width(ws, c) for c in range(rng.min_col, rng.max_col + 1))
    w = width(ws, cell.column)
    if not cell.alignment.wrap_text and cell.alignment.horizontal in (None, "general", "left"):
        col = cell.column + 1
        while col <= last_printed_col(ws) and ws.cell(row=cell.row, column=col).value is None:
            w += width(ws, col)
            col += 1
    return w


def lines_needed(text: str, w: float, bold: bool, size: float) -> int:
    per_line = max(1, int(w * (1.13 if bold else 1.2) * 11 / size))
    return sum(max(1, len(textwrap.wrap(part, per_line))) for part in text.split("\n"))


def shown_whole(ws, cell) -> bool:
    """The text of ``cell`` fits its room on one line, or wraps in a row tall enough."""
    size = cell.font.sz or 11
    lines = lines_needed(str(cell.value), room(ws, cell), bool(cell.font.b), size)
    if lines == 1:
        return True
    return bool(cell.alignment.wrap_text) and height(ws, cell.row) >= lines * line_pt(size)


def line_pt(size: float) -> float:
    return math.floor(15 * size / 11 / 0.75) * 0.75


def test_every_printed_text_is_shown_whole(workbook):
    """Notes, labels, values, table heads and notes: each fits its column or wraps in a row
    tall enough (two-line 9 pt notes printed over each other in 15 pt rows; the project and
    description were cut at the Value column)."""
    _, wb = workbook
    for sheet in SHEETS:
        ws = wb[sheet.name]
        rows = printed_rows(ws)
        for row in ws.iter_rows(min_row=3, max_col=last_printed_col(ws)):
            for cell in row:
                if cell.row in rows and isinstance(cell.value, str) and not cell.value.startswith("="):
                    assert shown_whole(ws, cell), (sheet.name, cell.coordinate, cell.value)


def test_the_title_block_values_of_the_sample_are_wrapped_in_their_column():
    ws = openpyxl.load_workbook(WORKBOOKS["bc101"])["Conveyor"]
    description = ws["B11"]
    assert ws["A11"].value == "Description" and description.value.startswith("Face conveyor, Clermont IPCC")
    assert description.alignment.wrap_text and height(ws, 11) >= 2 * line_pt(12)
    assert lines_needed(ws["B5"].value, width(ws, 2), False, 12) == 1  # the project on one line


def test_long_tables_print_their_filled_rows_and_a_few_blank_ones(workbook, bc101):
    """No pages of empty input rows (the carry and return profiles printed 80 of them on
    three pages), and no filled row left out of the print."""
    name, wb = workbook
    for sheet in SHEETS:
        ws = wb[sheet.name]
        rows = printed_rows(ws)
        sizes = {}
        for p in place(sheet):
            if not p.block.table:
                assert set(range(p.title_row, p.last_row + 1)) <= rows, (sheet.name, p.block.path)
                continue
            filled = len(block_data(bc101, p.block) or []) if name == "bc101" else 0
            data = range(p.first_row, p.last_row + 1)
            shown = [r for r in data if r in rows]
            assert {p.title_row, p.header_row, p.unit_row} <= rows
            assert shown == list(data[:len(shown)]) and len(shown) >= filled, (sheet.name, p.block.path)
            blank = len(shown) - filled
            if len(data) > 20:  # a long table
                assert blank <= (20 if name == "template" else 5), (sheet.name, p.block.path, blank)
                sizes[p.block.path] = len(shown)
        if sheet.name == "Profile":
            assert sizes == ({"profile": 20, "return_profile": 20} if name == "template"
                             else {"profile": 6 + 5, "return_profile": 5})


def test_rows_typed_below_the_printed_part_of_a_table_print_after_a_rerun(tmp_path):
    """An engineer types 14 more profile points into BC101's workbook (the sheet printed the
    first 11 rows of the profile) and runs it: the results go into the workbook, the profile
    prints every point and 5 blank rows, the note says so, and the rest prints as before."""
    from conveyor_calc.cli import main
    from conveyor_calc.workbook.reader import read_workbook

    path = tmp_path / "bc101.xlsx"
    shutil.copy(WORKBOOKS["bc101"], path)
    wb = openpyxl.load_workbook(path)
    ws = wb["Profile"]
    before = print_ranges(ws)
    first = next(p for p in place(next(s for s in SHEETS if s.name == "Profile")) if p.block.path == "profile")
    rows = [[ws.cell(row=r, column=c).value for c in range(1, 5)] for r in range(first.first_row, first.first_row + 6)]
    extra = [[650 + 1000 * k / 15, -1.5 + 52.5 * k / 15, None, None] for k in range(1, 15)]  # on the 650-1650 grade
    for i, row in enumerate(rows[:4] + extra + rows[4:]):
        for c, v in enumerate(row, start=1):
            ws.cell(row=first.first_row + i, column=c, value=v)
    wb.save(path)
    assert main(["run", str(path), "--no-dynamics"]) in (0, 1)
    assert len(read_workbook(path).profile) == 20
    wb = openpyxl.load_workbook(path)
    ws = wb["Profile"]
    after = print_ranges(ws)
    assert after[0][3] == first.first_row + 20 + 5 - 1  # 20 points and 5 blank rows
    assert after[1:] == before[1:] and after[0][:3] == before[0][:3]
    assert "Printed: the first 25 rows" in ws.cell(row=first.note_row, column=1).value
    # a second run changes nothing more
    assert main(["run", str(path), "--no-dynamics"]) in (0, 1)
    assert print_ranges(openpyxl.load_workbook(path)["Profile"]) == after


def test_every_printed_page_fits_and_no_table_is_split_by_a_break(workbook):
    """Each print range, cut at the manual breaks, holds no more than a page at Excel's
    fit-to-width scale (neither printer breaks a page of its own), and a break never falls
    inside a table that fits on a page."""
    _, wb = workbook
    page_counts = {}
    for sheet in SHEETS:
        ws = wb[sheet.name]
        assert ws.page_setup.fitToWidth == 1 and ws.page_setup.fitToHeight == 0
        assert ws.print_title_rows.replace("$", "") == "1:2"
        full = PAGE_H_PT / scale(ws)
        titles = height(ws, 1) + height(ws, 2)
        breaks = sorted(b.id for b in ws.row_breaks.brk)
        pages = 0
        for k, (_, first, _, last) in enumerate(print_ranges(ws)):
            ends = [b for b in breaks if first <= b < last] + [last]
            starts = [first] + [b + 1 for b in ends[:-1]]
            for j, (a, b) in enumerate(zip(starts, ends)):
                used = sum(height(ws, r) for r in range(a, b + 1))
                assert used <= full - (titles if k or j else 0.0), (sheet.name, a, b, used, full)
                pages += 1
        page_counts[sheet.name] = pages
        for p in place(sheet):
            if p.block.table:
                end = max(r for r in range(p.first_row, p.last_row + 1) if r in printed_rows(ws))
                if sum(height(ws, r) for r in range(p.title_row, end + 1)) <= full - titles:
                    assert not [b for b in breaks if p.title_row <= b < end], (sheet.name, p.block.path)
    assert page_counts["Profile"] == 2  # carry and return profile, a page each
    assert all(n <= 2 for n in page_counts.values()), page_counts


def test_the_title_band_is_printed_whole(workbook):
    """Row 2 (project, conveyor, revision, date, engineer, checker) runs over the empty cells
    to the print area's edge: on the narrow Profile sheet the print area is wide enough."""
    _, wb = workbook
    conveyor = wb["Conveyor"]
    values = [conveyor.cell(row=r, column=2).value or "" for r in range(5, 11)]
    band = "    |    ".join(f"{label}: {v}" for label, v in zip(
        ("Project", "Conveyor", "Rev.", "Date", "Engineer", "Checked"), values))
    for sheet in SHEETS:
        ws = wb[sheet.name]
        assert ws["A2"].value.startswith('="Project: "&')
        printed = sum(width(ws, c) for c in range(1, last_printed_col(ws) + 1))
        assert lines_needed(band, printed, False, ws["A2"].font.sz) == 1, (sheet.name, printed)


def test_a_long_title_block_and_a_long_profile_still_print_whole():
    """A design with long names and 40 profile points: the values wrap in rows tall enough,
    every point is printed."""
    mapping = design_to_dict(load_toml(ROOT / "samples" / "bc101.toml"))
    mapping["conveyor"]["description"] = "Overland conveyor from the in-pit crusher to the stockpile, " * 3
    mapping["profile"] = [{"chainage_m": 45.0 * i, "elevation_m": 0.5 * i, "name": f"point {i} of the carry strand"}
                          for i in range(41)]
    wb = filled_template(mapping)
    conveyor, profile = wb["Conveyor"], wb["Profile"]
    assert shown_whole(conveyor, conveyor["B11"])
    first = place(SHEETS[4])[0].first_row
    rows = printed_rows(profile)
    assert all(r in rows for r in range(first, first + 41))
    assert all(shown_whole(profile, profile.cell(row=r, column=3)) for r in range(first, first + 41))


def test_boolean_inputs_carry_a_boolean_number_format(workbook):
    """LibreOffice 7.4 shows the booleans of a sheet with a print area as 1 and 0 unless the
    cell has its boolean format; Excel ignores the format."""
    _, wb = workbook
    for sheet in SHEETS:
        ws = wb[sheet.name]
        for p in place(sheet):
            for j, spec in enumerate(p.block.specs):
                if spec.kind != BOOL:
                    continue
                cells = ([ws.cell(row=r, column=j + 1) for r in range(p.first_row, p.last_row + 1)]
                         if p.block.table else [ws.cell(row=p.first_row + j, column=2)])
                assert all(c.number_format == '"TRUE";"TRUE";"FALSE"' for c in cells), (sheet.name, spec.key)


@pytest.mark.skipif(not (shutil.which("soffice") and shutil.which("pdftotext")),
                    reason="LibreOffice (soffice) and poppler are not installed")
def test_libreoffice_prints_the_sample_on_one_page_a_sheet_but_belt_profile_and_standard(tmp_path):
    sys.path.insert(0, str(ROOT / "scripts"))
    import render_workbook

    pdf = render_workbook.to_pdf(WORKBOOKS["bc101"], tmp_path)
    sheets = render_workbook.page_sheets(pdf)
    counts = {s.name: sheets.count(s.name) for s in SHEETS}
    assert counts["Profile"] == 2, counts  # the carry profile, the (empty) return profile
    assert all(counts[s] <= 2 for s in counts) and sum(counts.values()) <= 13, counts
    page = sheets.index("Take-up") + 1
    text = subprocess.run(["pdftotext", "-f", str(page), "-l", str(page), "-layout", str(pdf), "-"],
                          capture_output=True, text=True, check=True).stdout
    holds = next(line for line in text.splitlines() if line.startswith("Winch holds during braking"))
    assert holds.split()[4] == "TRUE", holds  # not 1
