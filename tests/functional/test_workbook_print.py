"""The results workbook as an engineer prints it: no text cut off at a column's edge, no
chart cut by a page break or hidden under another, no page fuller than one page holds, no
table's title alone at a page's foot.

The sheets are reopened with openpyxl and measured in Excel's units: a column ``w`` wide
is ``7 w`` px (a digit of 11 pt Calibri) and holds about ``1.2 w`` characters of 11 pt text
(1.13 bold, measured on the rendered sheets); a row without a height is 15 pt; printed one
page wide, A4 landscape less the margins is 770 x 487 pt.
"""

import math
from pathlib import Path

import openpyxl
import pandas as pd
import pytest
from openpyxl.utils import get_column_letter, range_boundaries

from conveyor_calc.formats.toml_io import load_toml
from conveyor_calc.static.results import Check
from conveyor_calc.static.run import run_static
from conveyor_calc.workbook import charts
from conveyor_calc.workbook.writer import write_results
from tests.functional.test_workbook_verdict import FakeScenario

ROOT = Path(__file__).resolve().parents[2]
PAGE_W_PT, PAGE_H_PT = 842 - 72, 595 - 108

CURVE_CHECKS = (
    Check("concave curve, return: least transient tension (edge buckling)", 134.2, 21.0, "kN", True,
          ">= 21 (edges slack below it at R 1000 m)", "full", "iso5048", "braking",
          "concave curve (chainage 550 m, return)"),
    Check("concave curve, carry: largest transient tension (lift-off)", 238.5, 5679.0, "kN", True,
          "<= 5679 (R q g cos delta, 579 kg/m)", "full", "iso5048", "braking", "chainage 450 m, carry"),
    Check("transient sag, carry (least tension)", 24.9, 71.0, "kN", False, ">= 71.0", "full", "iso5048",
          "braking", "chainage 1120 m (carry)"),
)


class Braking(FakeScenario):
    """A scenario with the drives' time series as the FEM writes them."""

    def time_series_frame(self):
        ts = super().time_series_frame()
        for drive in ("drive 1", "drive 2"):
            ts[f"drive_force_kN@{drive}"] = 150.0 + 0 * ts["time_s"]
            ts[f"drive_torque_kNm@{drive}"] = 12.0 + ts["time_s"] / 10
        return ts


@pytest.fixture(scope="module")
def workbook(tmp_path_factory):
    design = load_toml(ROOT / "samples" / "bc101.toml")
    result = run_static(design, ("iso5048", "cema"))
    out = tmp_path_factory.mktemp("print") / "bc101.xlsx"
    write_results(None, out, design, result, {"braking": Braking("braking", CURVE_CHECKS)})
    return openpyxl.load_workbook(out)


def width(ws, col: int) -> float:
    dim = ws.column_dimensions.get(get_column_letter(col))
    return dim.width if dim is not None and dim.width else 8.43


def height(ws, row: int) -> float:
    return ws.row_dimensions[row].height or 15.0


def merged_width(ws, cell) -> float:
    for rng in ws.merged_cells.ranges:
        if cell.coordinate in rng:
            return sum(width(ws, c) for c in range(rng.min_col, rng.max_col + 1))
    return width(ws, cell.column)


def room(ws, cell) -> float:
    """The width a text has: its column (or merged columns), and for a text that does not wrap
    and is not centred or right-aligned, the empty cells right of it (Excel runs it on over them)."""
    w = merged_width(ws, cell)
    if not cell.alignment.wrap_text and cell.alignment.horizontal in (None, "general", "left"):
        col, last = cell.column + 1, print_box(ws)[0]  # on over the empty cells, to the page's edge
        while col <= last and ws.cell(row=cell.row, column=col).value is None:
            w += width(ws, col)
            col += 1
    return w


def shown_whole(ws, cell) -> bool:
    """The text of ``cell`` fits its column on one line, or wraps in a row tall enough."""
    text = str(cell.value)
    per_line = room(ws, cell) * (1.13 if cell.font.b else 1.2) * 11 / (cell.font.sz or 11)
    if len(text) <= per_line:
        return True
    lines = math.ceil(len(text) / per_line)
    return bool(cell.alignment.wrap_text) and height(ws, cell.row) >= lines * 15 * (cell.font.sz or 11) / 11 - 0.5


def table_rows(ws, title: str):
    """The rows of the table under the block title ``title`` (its head first), to the first empty row."""
    start = next(r[0].row for r in ws.iter_rows() if r[0].value == title)
    rows = []
    for r in ws.iter_rows(min_row=start + (0 if ws.cell(row=start, column=2).value else 1)):
        if r[0].value is None:
            break
        rows.append(r)
    return rows


def print_box(ws) -> tuple[int, int]:
    _, _, last_col, last_row = range_boundaries(ws.print_area.split("!")[-1].replace("$", ""))
    return last_col, last_row


def scale(ws) -> float:
    last_col, _ = print_box(ws)
    width_pt = sum(width(ws, c) for c in range(1, last_col + 1)) * 7 * 0.75
    return min(100, math.floor(100 * PAGE_W_PT / width_pt)) / 100


def pages(ws) -> list[tuple[int, int]]:
    _, last_row = print_box(ws)
    ends = sorted(b.id for b in ws.row_breaks.brk if b.id < last_row) + [last_row]
    return list(zip([1] + [e + 1 for e in ends[:-1]], ends))


def assert_every_page_fits(ws):
    """Printed one page wide, every page (between two manual breaks) holds no more rows
    than fit: neither printer has to break a page of its own."""
    assert ws.page_setup.fitToWidth == 1 and ws.page_setup.fitToHeight == 0
    assert ws.sheet_properties.pageSetUpPr.fitToPage
    room = PAGE_H_PT / scale(ws)
    titles = sum(height(ws, r) for r in range(1, 3)) if ws.print_title_rows else 0.0
    for k, (a, b) in enumerate(pages(ws)):
        used = sum(height(ws, r) for r in range(a, b + 1))
        assert used <= room - (titles if k else 0.0), (ws.title, a, b, used, room)


def title(chart) -> str:
    return chart.title.tx.rich.p[0].r[0].t


def chart_box(ws, chart) -> tuple[int, int, float, float]:
    """(first row, last row, left and right edge in px) of a chart read back, in Excel's row
    heights and column widths."""
    anchor = chart.anchor
    if getattr(anchor, "pos", None) is not None:  # absolute
        top_pt, left_px = anchor.pos.y / 12700, anchor.pos.x / 12700 / 0.75
    else:
        top_pt = sum(height(ws, r) for r in range(1, anchor._from.row + 1))
        left_px = sum(width(ws, c) * 7 for c in range(1, anchor._from.col + 1))
    bottom_pt = top_pt + anchor.ext.cy / 12700
    right_px = left_px + anchor.ext.cx / 12700 / 0.75
    row, y = 1, 0.0
    while y + height(ws, row) <= top_pt:
        y += height(ws, row)
        row += 1
    first = row
    while y + height(ws, row) < bottom_pt:
        y += height(ws, row)
        row += 1
    return first, row, left_px, right_px


# -- the Dyn sheets: the transient curve checks' long names and rules ----------------------------------
def test_the_scenario_checks_show_their_names_places_and_rules_whole(workbook):
    ws = workbook["Dyn braking"]
    rows = table_rows(ws, "Checks of this scenario")
    head = [c.value for c in rows[0]]
    assert head[:5] == ["Checks of this scenario", "Where", "Value", "Rule", "Result"]
    shown = {r[0].value: r for r in rows[1:]}
    for check in CURVE_CHECKS:
        r = shown[check.name]
        assert r[1].value == check.location  # the place: three curves have checks of one name
        assert r[3].value == f"{check.rule} {check.unit}"
        for cell in r[:5]:
            if cell.value is not None:
                assert shown_whole(ws, cell), (cell.coordinate, cell.value)
    assert shown["transient sag, carry (least tension)"][4].value == "FAIL"


def test_no_dyn_chart_is_cut_by_a_page_or_left_out_of_the_print(workbook):
    ws = workbook["Dyn braking"]
    assert_every_page_fits(ws)
    last_col, last_row = print_box(ws)
    right_px = sum(width(ws, c) * 7 for c in range(1, last_col + 1))
    breaks = {b.id for b in ws.row_breaks.brk}
    placed = []
    for chart in ws._charts:
        first, last, left, right = chart_box(ws, chart)
        assert last <= last_row and right <= right_px + 1, title(chart)
        assert not any(first <= b < last for b in breaks), (title(chart), first, last, breaks)
        placed.append((first, last, left, right))
    assert len(placed) == 6  # tension, envelope, take-up travel and tension, drive force and torque
    for i, a in enumerate(placed):  # side by side, never one over another
        for b in placed[i + 1:]:
            assert a[1] < b[0] or b[1] < a[0] or a[3] <= b[2] or b[3] <= a[2], (a, b)
    # the time series and the envelope stay on the sheet, below the print area
    assert next(r[0].row for r in ws.iter_rows() if r[0].value == "Time (s)") > last_row


def test_dyn_chart_titles_and_the_drive_torque_axis(workbook):
    ws = workbook["Dyn braking"]
    titles = {title(c): c for c in ws._charts}
    assert "braking: take-up tension" in titles  # "Take-up" as everywhere else, not "Takeup"
    torque = titles["braking: drive torque at the drives"]
    step, fmt = torque.y_axis.majorUnit, torque.y_axis.number_format.formatCode
    decimals = len(fmt.split(".")[1]) if "." in fmt else 0
    assert round(step, decimals) == pytest.approx(step)  # a 2.5 step is not labelled 3, 8, 13


def test_an_axis_shows_the_decimals_of_its_step():
    wb = openpyxl.Workbook()
    chart = charts.xy_chart(wb.active, "t", "x", "y", [], x_bounds=(0.0, 100.0, 20.0), y_bounds=(0.0, 15.0, 2.5),
                            x_format="0", y_format="#,##0")
    assert chart.y_axis.number_format.formatCode == "#,##0.0" and chart.x_axis.number_format.formatCode == "0"


# -- the Checks sheet ---------------------------------------------------------------------------------
def test_the_checks_sheet_shows_every_cell_whole_and_pages_that_fit(workbook):
    ws = workbook["Checks"]
    last_col, last_row = print_box(ws)
    assert last_col == 8
    heads = [r for r in ws.iter_rows(max_row=last_row) if r[0].value == "Check"]
    assert len(heads) == 2
    for row in ws.iter_rows(min_row=5, max_row=last_row):
        for cell in row:
            if isinstance(cell.value, str):
                assert shown_whole(ws, cell), (cell.coordinate, cell.value)
            elif isinstance(cell.value, float):  # no "###": the number fits its column
                assert len(f"{cell.value:,.2f}") <= width(ws, cell.column), (cell.coordinate, cell.value)
    assert_every_page_fits(ws)
    # a table's title and head start a page rather than end one
    for a, b in pages(ws):
        assert ws.cell(row=b, column=2).value != "Load case or scenario"
        assert not str(ws.cell(row=b, column=1).value or "").startswith(("Checks that decide", "Checks of the other"))


# -- Static Tensions ----------------------------------------------------------------------------------
def test_static_tensions_labels_heads_and_the_two_charts(workbook):
    ws = workbook["Static Tensions"]
    rows = table_rows(ws, "Resistances and power by load case")
    for r in rows:
        for cell in r:
            if isinstance(cell.value, str):
                assert shown_whole(ws, cell), (cell.coordinate, cell.value)
    labels = [r[0].value for r in rows[1:]]
    assert "Effective tension F_U, running" in labels and "  of which main" not in labels
    for r in ws.iter_rows():  # every head of a table: its titles whole ("Declines loaded (ISO 5048)")
        if r[0].value in ("Station", "From", "Line"):
            assert all(shown_whole(ws, c) for c in r if isinstance(c.value, str)), r[0].row
    boxes = {title(c).split(":")[0]: chart_box(ws, c) for c in ws._charts}
    first, last, _, right1 = boxes["BC101"]
    _, _, left2, right2 = boxes["Methods compared"]
    assert left2 >= right1  # the methods compared beside the first chart, not under it
    last_col, _ = print_box(ws)
    assert right2 <= sum(width(ws, c) * 7 for c in range(1, last_col + 1))
    assert_every_page_fits(ws)
    assert not any(first <= b.id < last for b in ws.row_breaks.brk)
    # stations a label's width apart share one label (BC101's loading point is 10 m from the tail)
    named = [r[0].value for r in table_rows(ws, "Stations named on the chart")]  # no head row
    assert "tail / loading point" in named and "loading point" not in named
    # the resistances table is short: on one page, its title with it
    top, bottom = rows[0][0].row - 1, rows[-1][0].row
    assert any(a <= top and bottom <= b for a, b in pages(ws))


def test_the_line_over_the_static_chart_wraps_when_longer_than_the_page(tmp_path):
    design = load_toml(ROOT / "samples" / "downhill_regenerative.toml")
    out = tmp_path / "d.xlsx"
    write_results(None, out, design, run_static(design, ("iso5048",)), None)
    ws = openpyxl.load_workbook(out)["Static Tensions"]
    assert "off the chart" in ws["A4"].value  # a limit far above the tensions, named in words
    assert shown_whole(ws, ws["A4"])


# -- the Design Summary -------------------------------------------------------------------------------
def test_the_summary_page_two_starts_below_its_repeated_title_rows(workbook):
    ws = workbook["Design Summary"]
    (brk,) = ws.row_breaks.brk
    assert all(c.value is None for c in ws[brk.id + 1])  # a blank row, as under the title on page 1
    assert ws.cell(row=brk.id + 2, column=1).value.startswith("Take-up")


def test_wrapped_row_heights_follow_the_column_widths():
    from conveyor_calc.workbook import style
    wb = openpyxl.Workbook()
    ws = wb.active
    ws.column_dimensions["A"].width = 20
    ws["A1"] = "concave curve, return: least transient tension (edge buckling)"
    ws["B1"] = "short"
    lines = style.wrap_row(ws, 1, (1, 2))
    assert lines >= 3 and ws.row_dimensions[1].height == 15 * lines
    assert ws["A1"].alignment.wrap_text and ws["A1"].alignment.vertical == "top"
    assert shown_whole(ws, ws["A1"])


def test_paginate_keeps_a_block_on_one_page():
    from conveyor_calc.workbook import style
    wb = openpyxl.Workbook()
    ws = wb.active
    for c in range(1, 11):
        ws.column_dimensions[get_column_letter(c)].width = 14  # 980 px: printed at 78 %
    style.print_setup(ws)
    rows = 120
    for r in range(1, rows + 1):
        ws.cell(row=r, column=1, value=r)
    ws.print_area = f"A1:J{rows}"
    starts = style.paginate(ws, rows, 10, keep=[(30, 50)])
    assert starts[0] == 1 and 30 in starts  # the block did not fit after row 29's page: it starts one
    assert_every_page_fits(ws)
    frame = pd.DataFrame({"start": starts})
    assert frame["start"].is_monotonic_increasing


def test_every_text_of_the_design_summary_is_shown_whole(workbook):
    ws = workbook["Design Summary"]
    _, last_row = print_box(ws)
    for row in ws.iter_rows(min_row=4, max_row=last_row):
        for cell in row:
            if isinstance(cell.value, str):
                assert shown_whole(ws, cell), (cell.coordinate, cell.value)
