"""Reading a legacy workbook into a grid of cells: ``.xls`` by xlrd, ``.xlsx``/``.xlsm`` by
openpyxl (formulas evaluated when no value is stored), merged ranges, protected sheets and
error values kept as they are."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .. import files
from ..formula import ErrorValue, Evaluator, FormulaError
from ..layout import quote_sheet

SUFFIXES = (".xls", ".xlsx", ".xlsm")


@dataclass
class Cell:
    sheet: str
    row: int
    col: int
    value: Any
    end_col: int  # last column of a merged range (== col otherwise)
    formula: str | None = None
    #: (sheet, row, col) of the cell in the legacy file, for a cell of a rearranged table (one conveyor
    #: of a table with several); None for a cell where it was read
    real: tuple[str, int, int] | None = None

    @property
    def key(self) -> tuple[str, int, int]:
        """Where the cell is in the grid it was read into (the set of cells a conversion used holds these)."""
        return (self.sheet, self.row, self.col)

    @property
    def coord(self) -> str:
        from openpyxl.utils import get_column_letter
        if self.real is not None:
            return f"{get_column_letter(self.real[2])}{self.real[1]}"
        return f"{get_column_letter(self.col)}{self.row}"

    @property
    def where(self) -> str:
        return f"{quote_sheet(self.real[0] if self.real else self.sheet)}!{self.coord}"

    @property
    def text(self) -> str:
        return str(self.value).strip() if isinstance(self.value, str) else ""


@dataclass
class Grid:
    path: Path
    sheets: list[str]
    cells: dict[str, dict[tuple[int, int], Cell]]
    notes: list[str] = field(default_factory=list)  # warnings found while reading (formulas, protection)

    def get(self, sheet: str, row: int, col: int) -> Cell | None:
        return self.cells[sheet].get((row, col))

    def all(self):
        for s in self.sheets:
            yield from sorted(self.cells[s].values(), key=lambda c: (c.row, c.col))

    def find(self, ref: str) -> Cell | None:
        """``Sheet!B7`` (sheet optional: the first sheet)."""
        sheet, _, coord = ref.rpartition("!")
        sheet = sheet.strip("'") or self.sheets[0]
        match = next((s for s in self.sheets if s.lower() == sheet.lower()), None)
        if match is None:
            return None
        m = re.fullmatch(r"\$?([A-Za-z]{1,3})\$?(\d+)", coord.strip())
        if not m:
            return None
        from openpyxl.utils import column_index_from_string
        r, c = int(m.group(2)), column_index_from_string(m.group(1).upper())
        return self.cells[match].get((r, c)) or Cell(match, r, c, None, c)


class ConversionError(Exception):
    """A file that cannot be converted at all (not a workbook, encrypted, unreadable)."""


def read_grid(path: Path) -> Grid:
    kind = files.sniff(path)
    problem = files.file_problem(path, kind, "a spreadsheet (.xls, .xlsx or .xlsm)")
    if problem:
        raise ConversionError(f"found {problem.found}, expected {problem.expected}")
    if kind == "ole":
        return _read_xls(path)
    return _read_xlsx(path)  # an .xlsx saved with the old extension too: read as what it is


def _read_xls(path: Path) -> Grid:
    import xlrd

    try:
        book = xlrd.open_workbook(str(path), formatting_info=True, on_demand=True)
    except xlrd.biffh.XLRDError as exc:
        if "encrypt" in str(exc).lower():
            raise ConversionError("found a password-protected (encrypted) workbook, expected one without a "
                                  "password to open (remove it in Excel and save)") from None
        raise ConversionError(f"found an .xls file xlrd cannot read ({exc}), expected a BIFF8 .xls workbook") from None
    except Exception as exc:
        raise ConversionError(f"found an unreadable .xls file ({type(exc).__name__}: {exc}), expected a workbook") \
            from None
    cells: dict[str, dict[tuple[int, int], Cell]] = {}
    names = []
    for sh in book.sheets():
        names.append(sh.name)
        grid: dict[tuple[int, int], Cell] = {}
        merged_end = {}
        for (r1, r2, c1, c2) in getattr(sh, "merged_cells", []):
            merged_end[(r1, c1)] = c2 - 1
        for r in range(sh.nrows):
            for c in range(sh.ncols):
                cell = sh.cell(r, c)
                if cell.ctype in (xlrd.XL_CELL_EMPTY, xlrd.XL_CELL_BLANK):
                    continue
                if cell.ctype == xlrd.XL_CELL_ERROR:
                    v: Any = ErrorValue(xlrd.error_text_from_code.get(cell.value, "#VALUE!"))
                elif cell.ctype == xlrd.XL_CELL_BOOLEAN:
                    v = bool(cell.value)
                elif cell.ctype == xlrd.XL_CELL_DATE:
                    try:
                        v = xlrd.xldate.xldate_as_datetime(cell.value, book.datemode).date().isoformat()
                    except Exception:
                        v = cell.value
                else:
                    v = cell.value
                if isinstance(v, str) and not v.strip():
                    continue
                grid[(r + 1, c + 1)] = Cell(sh.name, r + 1, c + 1, v, merged_end.get((r, c), c) + 1)
        cells[sh.name] = grid
    book.release_resources()
    return Grid(path, names, cells)


def _read_xlsx(path: Path) -> Grid:
    try:
        wbf = files.load(path, wanted="a spreadsheet (.xls, .xlsx or .xlsm)")
        wbv = files.load(path, data_only=True, wanted="a spreadsheet (.xls, .xlsx or .xlsm)")
    except files.WorkbookError as exc:
        p = exc.problems[0]
        raise ConversionError(f"found {p.found}, expected {p.expected}") from None
    ev = Evaluator(wbf, wbv)
    cells: dict[str, dict[tuple[int, int], Cell]] = {}
    notes = []
    for ws in wbf.worksheets:
        grid: dict[tuple[int, int], Cell] = {}
        merged_end = {}
        for rng in ws.merged_cells.ranges:
            merged_end[(rng.min_row, rng.min_col)] = rng.max_col
        if ws.protection.sheet:
            notes.append(f"sheet {ws.title!r} is protected; it was read, not changed")
        for row in ws.iter_rows():
            for c in row:
                if c.value is None or type(c).__name__ == "MergedCell":
                    continue
                formula = ev.formula(ws.title, c.coordinate)
                try:
                    v = ev.value(ws.title, c.coordinate)
                except FormulaError as exc:
                    v = ErrorValue("#UNEVALUATED")
                    notes.append(f"{exc.where}: the formula {exc.formula} has no stored value and could not be "
                                 f"evaluated ({exc.why})")
                if isinstance(v, str) and not v.strip():
                    continue
                if v is None:
                    continue
                if hasattr(v, "date") and hasattr(v, "hour"):
                    v = v.date().isoformat()
                grid[(c.row, c.column)] = Cell(ws.title, c.row, c.column, v,
                                               merged_end.get((c.row, c.column), c.column), formula)
        cells[ws.title] = grid
    return Grid(path, [ws.title for ws in wbf.worksheets], cells, notes)
