"""The design template workbook, generated from the model's SPEC rows.

``build_template()`` makes the empty template (``conveyor template PATH``; the committed
``templates/conveyor_design.xlsx`` is tested to equal it); ``filled_template(mapping)``
makes one filled with a design mapping (display units, as :func:`design_to_dict` gives),
enlarging tables when a design has more rows than the template.

Every input cell is a workbook defined name (see :mod:`.layout`), styled with Excel's
built-in *Input* style, with a data validation (a list for choices, a range for numbers)
and a prompt with its help text.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Mapping

from openpyxl import Workbook
from openpyxl.comments import Comment
from openpyxl.styles import Alignment
from openpyxl.utils import get_column_letter, quote_sheetname, range_boundaries
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.worksheet.datavalidation import DataValidation

from ..model.schema import BOOL, CHOICE, INTEGER, NUMBER, TEXT, FieldSpec
from . import style
from .files import save_workbook
from .layout import (
    COL_LABEL, COL_NOTE, COL_UNIT, COL_VALUE, INFO_SHEET, SECONDARY_SWITCH, SHEETS, Block, Placed, SheetLayout,
    place,
)
from .units import display_unit

#: blocks whose presence is decided by whether anything is filled in: no defaults written
PRESENCE_BY_CONTENT = {"belt.cover_rubber"}

#: the number format of TRUE/FALSE inputs, LibreOffice's own boolean format as it writes it to
#: xlsx: without it LibreOffice (7.4) shows the booleans of a sheet that has a print area as
#: 1 and 0; Excel shows TRUE and FALSE either way
BOOL_FORMAT = '"TRUE";"TRUE";"FALSE"'
#: a number beside a label, a note or a name: in the row's middle, as they are
MIDDLE = Alignment(vertical="center")
#: scalar blocks' columns (label, value, unit, notes): the same total width on every sheet, so
#: that the input sheets print at one scale. A block of text fields only (the title block:
#: project names, descriptions) takes a wider value column from the notes
VALUE_WIDTH, TEXT_VALUE_WIDTH, NOTE_WIDTH, MIN_NOTE_WIDTH = 20, 40, 100, 50
#: a table longer than this prints only part of its rows: its filled rows and SPARE_ROWS blank
#: ones, or TEMPLATE_PRINT_ROWS in the empty template (a page holds about 23 rows of a table
#: with its title and head), so that 50 empty profile rows are not three pages of orange boxes
LONG_TABLE = 20
SPARE_ROWS = 5
TEMPLATE_PRINT_ROWS = 20
#: the width (in characters of the default font, as column widths) an input sheet prints at
#: least: the title band's line of project, conveyor, revision, date, engineer and checker
#: in 9 pt runs to about 140 characters
BAND_WIDTH = 110


def write_template(path: Path) -> None:
    """Write the empty design template to ``path`` (atomically)."""
    save_workbook(build_template(), Path(path))


def build_template(sizes: dict[str, int] | None = None) -> Workbook:
    """The empty template; ``sizes`` (table path -> rows) enlarges tables."""
    wb = Workbook()
    info = wb.active
    info.title = INFO_SHEET
    _info_sheet(info)
    conveyor_refs = _conveyor_refs(sizes)
    for sheet in SHEETS:
        ws = wb.create_sheet(sheet.name)
        _input_sheet(wb, ws, sheet, sizes, conveyor_refs)
    wb.properties.title = "Belt conveyor design input"
    wb.properties.creator = "conveyor_calc"
    wb.calculation.fullCalcOnLoad = True
    return wb


def _conveyor_refs(sizes) -> dict[str, str]:
    """Absolute references of the title-block cells (for the band formula on every sheet)."""
    sheet = SHEETS[0]
    placed = place(sheet, sizes)[0]
    out = {}
    for i, spec in enumerate(placed.block.specs):
        out[spec.key] = f"{quote_sheetname(sheet.name)}!$B${placed.first_row + i}"
    return out


def band_formula(refs: Mapping[str, str]) -> str:
    def part(label: str, key: str, date: bool = False) -> str:
        ref = f'IF({refs[key]}="","",TEXT({refs[key]},"yyyy-mm-dd"))' if date else refs[key]
        return f'"{label}: "&{ref}'
    sep = '&"    |    "&'
    return "=" + sep.join([part("Project", "project"), part("Conveyor", "name"), part("Rev.", "revision"),
                           part("Date", "date", True), part("Engineer", "engineer"), part("Checked", "checker")])


INFO_LINES = (
    ("Belt conveyor design input (conveyor_calc)", "title"),
    ("", ""),
    ("How to use this workbook", "head"),
    ("1. Fill the orange input cells on the sheets Conveyor to Scenarios. Grey notes say what each field is.", ""),
    ("2. Units: the Unit column says what a number is in. You may change it (in, ft, fpm, stph, lb/ft, PIW, hp, "
     "°F ...): the value is converted.", ""),
    ("3. Tables (profile, pulleys, drives, ...): one row per item. Insert rows inside a table to add items; "
     "empty rows are ignored.", ""),
    ("4. Run it:   conveyor run THIS_FILE.xlsx   (or --out RESULTS.xlsx to leave this file as it is).", ""),
    ("5. The result sheets (Design Summary, Static Tensions, Checks, dynamic scenarios) are replaced on every run; "
     "your own sheets and the input sheets are kept.", ""),
    ("", ""),
    ("Notes", "head"),
    ("Every input cell has a defined name (Formulas > Name Manager), e.g. belt.width_mm: the importer finds "
     "inputs by these names, or by their labels if a name was deleted.", ""),
    ("Cells may hold formulas; their values are used. Ranges in the data validations refer to the template "
     "units.", ""),
    ("Required fields say so in their note; empty optional fields take the default given in the note.", ""),
)


def _info_sheet(ws) -> None:
    for i, (text, kind) in enumerate(INFO_LINES, start=1):
        c = ws.cell(row=i, column=1, value=text or None)
        if kind == "title":
            c.font = style.TITLE_FONT
        elif kind == "head":
            c.font = style.HEAD_FONT
    row = len(INFO_LINES) + 2
    ws.cell(row=row, column=1, value="Sheets").font = style.HEAD_FONT
    for sheet in SHEETS:
        row += 1
        ws.cell(row=row, column=1, value=f"{sheet.name}: {sheet.title}")
    ws.column_dimensions["A"].width = 130
    style.print_setup(ws, landscape=True)


def _notes(spec: FieldSpec) -> str:
    """The grey note of a field: required or default, help, accepted values."""
    parts = ["Required" if spec.required else ""]
    if spec.help:
        parts.append(spec.help)
    if spec.kind == CHOICE:
        parts.append("One of: " + ", ".join(spec.choices))
    elif spec.kind in (NUMBER, INTEGER):
        exp = spec.expected().replace(f"({spec.unit})", f"({display_unit(spec.unit)})")
        parts.append(exp[0].upper() + exp[1:])
    elif spec.kind == BOOL:
        parts.append("TRUE or FALSE")
    if not spec.required and spec.default not in (None, "") and spec.kind != TEXT:
        shown = spec.default
        if isinstance(shown, bool):
            shown = "TRUE" if shown else "FALSE"
        unit = display_unit(spec.unit)
        parts.append(f"Default: {shown:g} {unit}".rstrip() if isinstance(shown, float) else f"Default: {shown}")
    parts = [p.rstrip(".") for p in parts if p]
    return ". ".join(parts) + ("." if parts else "")


def _validation(spec: FieldSpec) -> DataValidation:
    prompt = spec.help or spec.expected()
    title = spec.title[:32]
    if spec.kind == CHOICE:
        dv = DataValidation(type="list", formula1='"' + ",".join(spec.choices) + '"', allow_blank=True)
        dv.error = f"Expected {spec.expected()}"
        dv.errorStyle = "stop"
    elif spec.kind == BOOL:
        dv = DataValidation(type="list", formula1='"TRUE,FALSE"', allow_blank=True)
        dv.error = "Expected TRUE or FALSE"
        dv.errorStyle = "stop"
    elif spec.kind in (NUMBER, INTEGER):
        kind = "whole" if spec.kind == INTEGER else "decimal"
        lo, hi = spec.minimum, spec.maximum
        if lo is not None and hi is not None:
            # an exclusive lower limit with an upper one has no Excel operator: "between" is the nearest;
            # the importer applies the exact rule
            dv = DataValidation(type=kind, operator="between", formula1=_num(lo), formula2=_num(hi), allow_blank=True)
        elif lo is not None:
            dv = DataValidation(type=kind, operator="greaterThan" if spec.exclusive_min else "greaterThanOrEqual",
                                formula1=_num(lo), allow_blank=True)
        elif hi is not None:
            dv = DataValidation(type=kind, operator="lessThanOrEqual", formula1=_num(hi), allow_blank=True)
        else:
            dv = DataValidation(type=kind, operator="between", formula1="-1E+30", formula2="1E+30", allow_blank=True)
        dv.error = (f"Expected {spec.expected()}. If you changed the unit, the range still refers to "
                    f"{display_unit(spec.unit) or 'the template unit'}.")[:225]
        dv.errorStyle = "warning"  # a converted unit may take a value outside the template-unit range
    else:
        dv = DataValidation(allow_blank=True)
    dv.errorTitle = "conveyor_calc"
    dv.showErrorMessage = spec.kind != TEXT
    dv.promptTitle = title
    dv.prompt = prompt[:255]
    dv.showInputMessage = True
    return dv


def _num(x: float) -> str:
    return f"{x:g}"


def _add_name(wb: Workbook, name: str, sheet: str, ref: str) -> None:
    wb.defined_names[name] = DefinedName(name, attr_text=f"{quote_sheetname(sheet)}!{ref}")


def _input_sheet(wb: Workbook, ws, sheet: SheetLayout, sizes, conveyor_refs) -> None:
    style.title_band(ws, f"Design input: {sheet.title}", band_formula(conveyor_refs))
    widths: dict[int, float] = {}

    def need(col: int, w: float) -> None:
        widths[col] = max(widths.get(col, 8.0), w)

    for placed in place(sheet, sizes):
        if placed.block.table:
            _table_block(wb, ws, placed, need)
        else:
            _scalar_block(wb, ws, placed, need)
    extra = sum(w for col, w in widths.items() if col > COL_NOTE)
    if extra and COL_NOTE in widths and any(not b.table for b in sheet.blocks):
        # a table wider than the notes' column (the scenarios beside the dynamics settings)
        # takes its columns from the notes, which wrap to more lines, so that the sheet
        # prints at the scale of the others
        widths[COL_NOTE] = max(widths[COL_NOTE] - extra, MIN_NOTE_WIDTH)
    for col, w in widths.items():
        ws.column_dimensions[get_column_letter(col)].width = w
    ws.freeze_panes = "A4"
    style.print_setup(ws, landscape=True)
    for placed in place(sheet, sizes):
        _fit_rows(ws, placed)
    print_layout(ws, sheet, sizes)


def _scalar_block(wb: Workbook, ws, placed: Placed, need) -> None:
    b = placed.block
    style.block_title(ws, placed.title_row, b.title, 4, ("Value", "Unit", "Notes" + (f": {b.note}" if b.note else "")))
    ws.cell(row=placed.title_row, column=COL_LABEL).alignment = style.WRAP
    value_width = TEXT_VALUE_WIDTH if all(s.kind == TEXT for s in b.specs) else VALUE_WIDTH
    need(COL_LABEL, 36)
    need(COL_VALUE, value_width)
    need(COL_UNIT, 10)
    need(COL_NOTE, NOTE_WIDTH - (value_width - VALUE_WIDTH))
    for i, spec in enumerate(b.specs):
        r = placed.first_row + i
        ws.cell(row=r, column=COL_LABEL, value=spec.title).border = style.BOX
        need(COL_LABEL, min(48, len(spec.title) + 4))
        value = ws.cell(row=r, column=COL_VALUE)
        value.style = style.INPUT_STYLE
        if spec.kind == BOOL:
            value.number_format = BOOL_FORMAT
        if b.path not in PRESENCE_BY_CONTENT and not spec.required and spec.default not in (None, ""):
            value.value = spec.default
        if spec is SECONDARY_SWITCH:
            value.value = spec.default
        unit = ws.cell(row=r, column=COL_UNIT)
        if spec.kind in (NUMBER, INTEGER) and spec.unit:
            unit.value = display_unit(spec.unit)
        if spec.kind in (NUMBER, INTEGER):
            unit.style = style.INPUT_STYLE
        else:
            unit.border = style.BOX
        unit.alignment = style.CENTER_WRAP  # "1800 mm", not "1800mm": the number is right-aligned
        note = ws.cell(row=r, column=COL_NOTE, value=_notes(spec) or None)
        note.font = style.NOTE_FONT
        note.border = style.BOX
        note.alignment = style.WRAP
        coord = f"${value.column_letter}${r}"
        _add_name(wb, b.name(spec), ws.title, coord)
        _add_name(wb, b.unit_name(spec), ws.title, f"${unit.column_letter}${r}")
        dv = _validation(spec)
        ws.add_data_validation(dv)
        dv.add(value.coordinate)


def _table_block(wb: Workbook, ws, placed: Placed, need) -> None:
    b = placed.block
    n = len(b.specs)
    style.block_title(ws, placed.title_row, b.title, max(n, 4))
    note = ws.cell(row=placed.note_row, column=1, value=_table_note(b))
    note.font = style.NOTE_FONT
    # across the table, wrapped: a note longer than the table would run past the print area
    ws.merge_cells(start_row=placed.note_row, start_column=1, end_row=placed.note_row, end_column=max(n, 4))
    for j, spec in enumerate(b.specs, start=1):
        head = style.header_cell(ws, placed.header_row, j, spec.title)
        text = _notes(spec)
        expected = spec.expected()
        head.comment = Comment(f"{text} Accepts {expected}.".strip(), "conveyor_calc", width=260, height=110)
        unit = ws.cell(row=placed.unit_row, column=j)
        if spec.kind in (NUMBER, INTEGER) and spec.unit:
            unit.value = display_unit(spec.unit)
        if spec.kind in (NUMBER, INTEGER):
            unit.style = style.INPUT_STYLE
        else:
            unit.border = style.BOX
        unit.alignment = style.CENTER_WRAP
        for r in range(placed.first_row, placed.last_row + 1):
            cell = ws.cell(row=r, column=j)
            cell.style = style.INPUT_STYLE
            if spec.kind == BOOL:
                cell.number_format = BOOL_FORMAT
        col = head.column_letter
        _add_name(wb, b.name(spec), ws.title, f"${col}${placed.first_row}:${col}${placed.last_row}")
        _add_name(wb, b.unit_name(spec), ws.title, f"${col}${placed.unit_row}")
        dv = _validation(spec)
        ws.add_data_validation(dv)
        dv.add(f"{col}{placed.first_row}:{col}{placed.last_row}")
        need(j, _table_width(spec))
    ws.row_dimensions[placed.header_row].height = 45


def _table_width(spec: FieldSpec) -> float:
    """A table column as narrow as its head allows (three lines at most, no word broken; the
    head row is 45 pt) and a choice on one line: the widest table (18 drive columns) prints
    one page wide at a readable scale. Text columns wrap (names, 18 wide)."""
    width = 18.0 if spec.kind == TEXT else 10.0
    words = [w for w in re.split(r"(?<=-)|\s+", spec.title) if w]
    choices = spec.choices if spec.kind == CHOICE else ()

    def fits(w: float) -> bool:
        return (style.text_lines(spec.title, w, bold=True) <= 3
                # a character to spare: a word broken in two is worse than a wider column
                and all(style.text_lines(word + "-", w, bold=True) == 1 for word in words)
                and all(style.text_lines(c, w, size=12) == 1 for c in choices))

    while not fits(width):
        width += 1
    return width


def _table_note(b: Block, printed: int | None = None) -> str:
    """The note under a table's title; a table printed in part says how much is printed (rows
    filled in below it would not be on the paper)."""
    text = b.note or "One row per item; empty rows are ignored."
    if printed is not None:
        text += f" Printed: the first {printed} rows (Page Layout > Print Area for more)."
    return text


def _set_table_note(ws, placed: Placed, printed: int | None) -> None:
    """The note under a table's title, its row as tall as the note wrapped across the table."""
    r = placed.note_row
    ws.cell(row=r, column=1).value = _table_note(placed.block, printed)
    across = sum(style.column_px(ws, c) for c in range(1, max(len(placed.block.specs), 4) + 1)) / style.DIGIT_PX
    ws.row_dimensions[r].height = None
    style.wrap_row(ws, r, (1,), widths={1: across}, vertical="center")


def _fit_rows(ws, placed: Placed) -> None:
    """Rows tall enough for their wrapped text at the columns' widths: a scalar row's label,
    value and note (9 pt notes of two lines would print over each other in a 15 pt row), a
    table's head and its text cells. Heights only grow, so a second call after ``fill``
    makes room for the values."""
    b = placed.block
    if b.table:
        style.wrap_row(ws, placed.header_row, range(1, len(b.specs) + 1), vertical="center")
        text = [j for j, spec in enumerate(b.specs, start=1) if spec.kind == TEXT]
        rest = [j for j, spec in enumerate(b.specs, start=1) if spec.kind != TEXT]
        for r in range(placed.first_row, placed.last_row + 1):
            _wrap_values(ws, r, text, rest)
        return
    style.wrap_row(ws, placed.title_row, (COL_LABEL, COL_NOTE), vertical="center", also=(COL_VALUE, COL_UNIT))
    for i, spec in enumerate(b.specs):
        r = placed.first_row + i
        # the 9 pt note and the 11 pt label each by their own line height
        style.wrap_row(ws, r, (COL_NOTE,), vertical="center")
        style.wrap_row(ws, r, (COL_LABEL,), vertical="center", also=(COL_UNIT,))
        if spec.kind in (TEXT, CHOICE):
            _wrap_values(ws, r, (COL_VALUE,), ())
        else:
            ws.cell(row=r, column=COL_VALUE).alignment = MIDDLE


def _wrap_values(ws, row: int, cols, also) -> None:
    """Text input cells wrap; their row grows for a value that takes more than one line (a
    one-line value of the Input style's 12 pt fits the 15 pt row, as a number does), the
    cells of ``also`` in its middle."""
    cells = [ws.cell(row=row, column=c) for c in cols]
    for c in cells:
        c.alignment = style.WRAP
    for col in also:  # numbers level with the text beside them
        ws.cell(row=row, column=col).alignment = MIDDLE
    long = [c.column for c in cells if c.value is not None and style.text_lines(
        c.value, style.column_px(ws, c.column) / style.DIGIT_PX, size=c.font.sz or 11) > 1]
    if long:
        style.wrap_row(ws, row, long, vertical="center", also=also)


def print_layout(ws, sheet: SheetLayout, sizes: dict[str, int] | None = None,
                 used: Mapping[str, int] | None = None) -> list[str]:
    """The print area of an input sheet and its page breaks; returns the print ranges.

    Every block prints whole but a long table (more than ``LONG_TABLE`` rows): it prints its
    ``used`` rows (table path -> filled rows) and ``SPARE_ROWS`` blank ones, in the empty
    template (``used`` None) its first ``TEMPLATE_PRINT_ROWS``. What follows a shortened
    table is a print range of its own (Excel and LibreOffice start each on a new page, under
    the title rows). A sheet of one range breaks its pages before a block that would be
    split (:func:`.style.paginate`)."""
    placed = place(sheet, sizes)
    last_col = max(max(len(p.block.specs), 4) if p.block.table else COL_NOTE for p in placed)
    spans: list[list[int]] = []  # [first row, last row] of every print range
    keep: list[tuple[int, int]] = []
    start: int | None = 1
    for p in placed:
        end = p.last_row
        if p.block.table:
            n = p.last_row - p.first_row + 1
            if n > LONG_TABLE:
                rows = TEMPLATE_PRINT_ROWS if used is None else used.get(p.block.path, 0) + SPARE_ROWS
                end = p.first_row + min(n, rows) - 1
            _set_table_note(ws, p, end - p.first_row + 1 if end < p.last_row else None)
            keep.append((p.title_row, min(end, p.first_row + 2)))  # title, head and first rows
        keep.append((p.title_row, end))
        if start is None:
            start = p.title_row
        if end < p.last_row:
            spans.append([start, end])
            start = None
        elif p is placed[-1]:
            spans.append([start, end])
    # a narrow sheet prints empty columns too, so that the title band (row 2, a line of the
    # title block's values) is not cut at the table's right edge
    print_col = last_col
    while sum(style.column_px(ws, c) for c in range(1, print_col + 1)) < BAND_WIDTH * style.DIGIT_PX:
        print_col += 1
    col = get_column_letter(print_col)
    ranges = [f"A{a}:{col}{b}" for a, b in spans]
    ws.print_area = ranges
    if len(spans) == 1:
        style.paginate(ws, spans[0][1], print_col, keep)
    else:
        ws.row_breaks.brk = []
    return ranges


def _rows_of_name(wb, name: str) -> tuple[str, int, int, int] | None:
    """(sheet, column, first row, last row) of a defined name over one column, or None."""
    dn = wb.defined_names.get(name)
    if dn is None or "!" not in (dn.attr_text or "") or "," in dn.attr_text:
        return None
    sheet, ref = dn.attr_text.rsplit("!", 1)
    try:
        c1, r1, c2, r2 = range_boundaries(ref.replace("$", ""))
    except (TypeError, ValueError):
        return None
    if c1 != c2 or r1 is None or r2 is None:
        return None
    return sheet.strip("'").replace("''", "'"), c1, r1, r2


def extend_print_areas(wb) -> list[str]:
    """Grow the print range of every long table to its filled rows and ``SPARE_ROWS`` blank
    ones: rows an engineer typed below the printed part of a table (the importer reads them)
    would otherwise be left off the paper that is handed in. Called on every write of the
    results into a workbook (a re-run, a save from the terminal UI).

    Only a print range that ends inside a table (as :func:`print_layout` shortens one) is
    moved, and only down; the table is found by its defined names, so rows inserted above it
    are followed. The note under the table's title says how many rows print now, if it is
    still the template's note. Returns what was extended, for the log ("Profile: rows 8-30")."""
    done = []
    for sheet in SHEETS:
        if sheet.name not in wb.sheetnames:
            continue
        ws = wb[sheet.name]
        areas = [a for a in str(ws.print_area or "").split(",") if a]
        if not areas:
            continue
        bounds = []
        for a in areas:
            try:
                bounds.append(list(range_boundaries(a.rsplit("!", 1)[-1].replace("$", ""))))
            except (TypeError, ValueError):
                bounds = []  # a print area this program did not write: left as it is
                break
        changed = False
        for b in sheet.blocks:
            if not b.table:
                continue
            cols = [_rows_of_name(wb, b.name(spec)) for spec in b.specs]
            ref = cols[0]
            if ref is None or ref[0] != sheet.name:
                continue
            _, _, first, last = ref
            filled = [r for r in range(first, last + 1)
                      if any(c is not None and ws.cell(row=r, column=c[1]).value not in (None, "") for c in cols)]
            if not filled:
                continue
            want = min(last, filled[-1] + SPARE_ROWS)
            for bd in bounds:
                if bd[1] is not None and bd[3] is not None and bd[1] <= first <= bd[3] < want and bd[3] < last:
                    bd[3] = want
                    changed = True
                    done.append(f"{sheet.name}: rows {first}-{want}")
                    placed = Placed(b, first - 4, first, last)
                    note = ws.cell(row=placed.note_row, column=1).value
                    if isinstance(note, str) and note.startswith(_table_note(b)):
                        _set_table_note(ws, placed, want - first + 1 if want < last else None)
        if changed:
            ws.print_area = [f"{get_column_letter(c1)}{r1}:{get_column_letter(c2)}{r2}" for c1, r1, c2, r2 in bounds]
    return done


# -- filling ---------------------------------------------------------------------------------
def _section(mapping: Mapping[str, Any], path: str) -> Any:
    cur: Any = mapping
    for part in path.split("."):
        if not isinstance(cur, Mapping) or part not in cur:
            return None
        cur = cur[part]
    return cur


def block_data(mapping: Mapping[str, Any], block: Block) -> Any:
    """The part of a design mapping a block shows: a dict (scalar) or a list of dicts (table)."""
    if block.path == "belt.cover_rubber.prony":
        pairs = _section(mapping, "belt.cover_rubber.prony") or []
        return [{"relaxation_time_s": p[0], "modulus_MPa": p[1]} for p in pairs]
    data = _section(mapping, block.path)
    if block.path == "belt.cover_rubber" and isinstance(data, Mapping):
        return {k: v for k, v in data.items() if k != "prony"}
    if block.path == "belt" and isinstance(data, Mapping):
        return {k: v for k, v in data.items() if k != "cover_rubber"}
    if block.path == "standard" and isinstance(data, Mapping):
        out = {k: v for k, v in data.items() if k != "secondary"}
        out[SECONDARY_SWITCH.key] = "explicit" if "secondary" in data else "coefficient"
        return out
    return data


def sizes_for(mapping: Mapping[str, Any]) -> dict[str, int]:
    """Table sizes that hold every row of ``mapping`` with a few spare rows."""
    out = {}
    for sheet in SHEETS:
        for b in sheet.blocks:
            if b.table:
                rows = block_data(mapping, b) or []
                if len(rows) + 5 > b.rows:
                    out[b.path] = len(rows) + 5
    return out


def filled_template(mapping: Mapping[str, Any]) -> Workbook:
    """The template filled with a design mapping in display units (the TOML mirror)."""
    sizes = sizes_for(mapping)
    wb = build_template(sizes)
    fill(wb, mapping, sizes)
    return wb


def _cell_value(spec: FieldSpec, v: Any) -> Any:
    if v is None:
        return None
    if spec.kind == INTEGER and isinstance(v, float) and v.is_integer():
        return int(v)
    if spec.kind == NUMBER and isinstance(v, float) and v.is_integer() and abs(v) < 1e15:
        return int(v)
    return v


def fill(wb: Workbook, mapping: Mapping[str, Any], sizes: dict[str, int] | None = None) -> None:
    """Write ``mapping``'s values into a template made with the same ``sizes``."""
    for sheet in SHEETS:
        ws = wb[sheet.name]
        for placed in place(sheet, sizes):
            b = placed.block
            data = block_data(mapping, b)
            if data is None:
                continue
            if b.table:
                for i, item in enumerate(data):
                    r = placed.first_row + i
                    for j, spec in enumerate(b.specs, start=1):
                        ws.cell(row=r, column=j, value=_cell_value(spec, item.get(spec.key)))
            else:
                for i, spec in enumerate(b.specs):
                    if spec.key in data:
                        ws.cell(row=placed.first_row + i, column=COL_VALUE, value=_cell_value(spec, data[spec.key]))
                    elif not spec.required and spec.default is None:
                        ws.cell(row=placed.first_row + i, column=COL_VALUE).value = None
            _fit_rows(ws, placed)
        used = {p.block.path: len(block_data(mapping, p.block) or []) for p in place(sheet, sizes) if p.block.table}
        print_layout(ws, sheet, sizes, used)


# -- comparing workbooks (the committed template against the code) ------------------------------
def signature(wb) -> dict[str, Any]:
    """What makes a template a template: cell values, defined names, validations, styles of
    inputs, and how it prints (print areas, page breaks, column widths, row heights)."""
    sheets = {}
    for ws in wb.worksheets:
        cells = {c.coordinate: c.value for row in ws.iter_rows() for c in row if c.value is not None}
        inputs = sorted(c.coordinate for row in ws.iter_rows() for c in row if c.style == style.INPUT_STYLE)
        dvs = sorted((str(dv.sqref), dv.type or "", dv.operator or "", dv.formula1 or "", dv.formula2 or "",
                      dv.prompt or "") for dv in ws.data_validations.dataValidation)
        sheets[ws.title] = {"cells": cells, "inputs": inputs, "validations": dvs,
                            "print": (ws.page_setup.orientation, ws.page_setup.paperSize, ws.page_setup.fitToWidth,
                                      ws.print_area, sorted(b.id for b in ws.row_breaks.brk)),
                            "widths": {k: d.width for k, d in ws.column_dimensions.items() if d.width},
                            "heights": {r: d.height for r, d in ws.row_dimensions.items() if d.height}}
    names = {n: d.attr_text for n, d in wb.defined_names.items()}
    return {"sheets": [ws.title for ws in wb.worksheets], "by_sheet": sheets, "names": names}
