"""Tables of several conveyors in a legacy sheet, and their orientation: a design-basis sheet
(``Item | Unit | CV-01 | CV-02``, one conveyor per column) or a conveyor list (a header row
of field labels, one conveyor per row). Each conveyor is then read from a grid of its own
(:func:`conveyor_grid`), as a label | unit | value sheet."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..layout import quote_sheet
from ..units import is_unit_text
from .grid import Cell, Grid
from .matching import fold
from .values import HEADER_WORDS, cell_unit, is_label

_UNIT_HEADS = {"unit", "units", "einheit", "dimension", "uom", "masseinheit"}
_TAG_LABEL = "Conveyor tag"


@dataclass
class MultiTable:
    """A table holding several conveyors, and each conveyor's (label, unit, value) cells."""

    kind: str  # "columns": one conveyor per column; "rows": a header row, one conveyor per row
    sheet: str
    region: tuple[int, int, int, int]  # first row, last row, first col, last col (1-based, inclusive)
    conveyors: list[tuple[str, Cell | None, list[tuple[Cell, Cell | None, Cell]]]]  # tag, tag cell, items

    @property
    def where(self) -> str:
        from openpyxl.utils import get_column_letter
        r1, _, c1, _ = self.region
        return f"{quote_sheet(self.sheet)}!{get_column_letter(c1)}{r1}"

    def describe(self) -> str:
        how = "one conveyor per column" if self.kind == "columns" else "a header row, one conveyor per row"
        return f"the table at {self.where} ({how}, {len(self.conveyors)} conveyors)"


def rows_of(grid: Grid, sheet: str) -> dict[int, list[Cell]]:
    """The cells of a sheet by row, each row left to right."""
    rows: dict[int, list[Cell]] = {}
    for (r, _c), cell in grid.cells[sheet].items():
        rows.setdefault(r, []).append(cell)
    for r in rows:
        rows[r].sort(key=lambda x: x.col)
    return rows


def _is_value(cell: Cell | None) -> bool:
    return cell is not None and cell.value is not None and not (isinstance(cell.value, str) and not cell.text)


def _column_table(grid: Grid, sheet: str, r: int, row: list[Cell]) -> MultiTable | None:
    """``Item | Unit | CV-01 | CV-02`` at row ``r``: two or more adjacent conveyor columns whose
    cells hold values on most label rows below."""
    cells = grid.cells[sheet]
    texts = [x for x in row if x.text]
    if len(texts) < 2:
        return None
    tags = [x for x in texts if fold(x.text) not in HEADER_WORDS and fold(x.text) not in _UNIT_HEADS
            and not is_unit_text(x.text)]
    # the conveyor columns: a run of adjacent headers right of the label column
    best: list[Cell] = []
    run: list[Cell] = []
    for x in tags:
        if run and x.col - run[-1].end_col > 1:
            best = run if len(run) > len(best) else best
            run = []
        run.append(x)
    best = run if len(run) > len(best) else best
    if len(best) < 2 or best[0].col <= 1:
        return None
    first, last = best[0].col, best[-1].end_col
    # rows of the table: until three empty rows
    rows, gap = [], 0
    for rr in range(r + 1, r + 1000):
        if any((rr, c) in cells for c in range(1, last + 1)):
            rows.append(rr)
            gap = 0
        else:
            gap += 1
            if gap >= 3:
                break
    if len(rows) < 5:
        return None
    left = range(1, first)
    label_col = max(left, key=lambda c: sum(1 for rr in rows if cells.get((rr, c)) is not None
                                            and is_label(cells[(rr, c)])))
    label_rows = [rr for rr in rows if cells.get((rr, label_col)) is not None and is_label(cells[(rr, label_col)])]
    if len(label_rows) < 5:
        return None
    filled = {x.col: sum(1 for rr in label_rows if _is_value(cells.get((rr, x.col)))) for x in best}
    good = [x for x in best if filled[x.col] >= max(5, 0.6 * len(label_rows))]
    if len(good) < 2:
        return None
    unit_col = next((c for c in range(label_col + 1, first) if sum(
        1 for rr in label_rows if cell_unit(cells.get((rr, c))) is not None) >= 0.3 * len(label_rows)), None)
    conveyors = []
    for tag_cell in good:
        items = []
        for rr in label_rows:
            v = cells.get((rr, tag_cell.col))
            if not _is_value(v):
                continue
            u = cells.get((rr, unit_col)) if unit_col else None
            items.append((cells[(rr, label_col)], u if u is not None and u.text else None, v))
        conveyors.append((tag_cell.text, tag_cell, items))
    return MultiTable("columns", sheet, (r, rows[-1], label_col, last), conveyors)


def _row_table(grid: Grid, sheet: str, r: int, row: list[Cell], is_field) -> MultiTable | None:
    """A header row of field labels (``Belt Width (mm)``) and one conveyor per row below it."""
    cells = grid.cells[sheet]
    texts = [x for x in row if x.text]
    if len(texts) < 4:
        return None
    hits = [x for x in texts if is_field(x.text)]
    if len(hits) < 4 or len(hits) < 0.4 * len(texts):
        return None
    cols = [x.col for x in texts]
    rr = r + 1
    units: dict[int, Cell] = {}
    under = [cells.get((rr, c)) for c in cols]
    if sum(1 for u in under if cell_unit(u) is not None) >= 0.5 * len(cols):
        units = {c: u for c, u in zip(cols, under) if u is not None and u.text}
        rr += 1
    data = []
    while True:
        vals = [cells.get((rr, c)) for c in cols]
        n = sum(1 for v in vals if _is_value(v))
        nums = sum(1 for v in vals if v is not None and isinstance(v.value, (int, float))
                   and not isinstance(v.value, bool))
        if n >= 0.5 * len(cols) and nums >= 2:
            data.append(rr)
            rr += 1
        else:
            break
    if not data:
        return None
    name_col = next((x.col for x in texts if is_field(x.text, "conveyor.name")), None)
    conveyors = []
    for dr in data:
        items = []
        for x in texts:
            v = cells.get((dr, x.col))
            if _is_value(v):
                items.append((x, units.get(x.col), v))
        tag_cell = cells.get((dr, name_col)) if name_col else None
        tag = (str(tag_cell.value).strip() if tag_cell is not None and _is_value(tag_cell) else f"row {dr}")
        conveyors.append((tag, tag_cell, items))
    return MultiTable("rows", sheet, (r, data[-1], min(cols), max(x.end_col for x in texts)), conveyors)


def find_multi_tables(grid: Grid, is_field) -> list[MultiTable]:
    """Tables with several conveyors (or a header-row table with one), in sheet order."""
    found = []
    for sheet in grid.sheets:
        rows = rows_of(grid, sheet)
        skip_to = 0
        for r in sorted(rows):
            if r <= skip_to:
                continue
            t = _column_table(grid, sheet, r, rows[r]) or _row_table(grid, sheet, r, rows[r], is_field)
            if t is not None:
                found.append(t)
                skip_to = t.region[1]
    return found


def conveyor_grid(grid: Grid, table: MultiTable, index: int) -> Grid:
    """The grid one conveyor of ``table`` is read from: its cells as a label | unit | value sheet of its
    own (each cell keeping where it is in the file), and the rest of the workbook as it is."""
    tag, tag_cell, items = table.conveyors[index]
    name = f"{table.sheet} [{tag}]"
    own: dict[tuple[int, int], Cell] = {}

    def put(r: int, c: int, src: Cell | None, value: Any = None) -> None:
        real = (src.real or (src.sheet, src.row, src.col)) if src is not None else None
        own[(r, c)] = Cell(name, r, c, src.value if value is None and src is not None else value, c,
                           src.formula if src is not None else None, real)

    k = 1
    if table.kind == "columns":
        put(k, 1, tag_cell, _TAG_LABEL)
        put(k, 3, tag_cell)
        k += 1
    for label, unit, value in items:
        put(k, 1, label)
        if unit is not None:
            put(k, 2, unit)
        put(k, 3, value)
        k += 1
    r1, r2, c1, c2 = table.region
    cells = {s: dict(v) for s, v in grid.cells.items()}
    cells[table.sheet] = {(r, c): x for (r, c), x in cells[table.sheet].items()
                          if not (r1 <= r <= r2 and c1 <= c <= c2)}
    cells[name] = own
    return Grid(grid.path, [name] + list(grid.sheets), cells, list(grid.notes))
