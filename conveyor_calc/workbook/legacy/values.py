"""A label's value in a legacy sheet: the cell right of it (past symbol and unit cells), its unit,
further values in the row (other load cases), and top + bottom covers written in one cell."""

from __future__ import annotations

import re

from ...model.schema import INTEGER, NUMBER, FieldSpec
from ..formula import ErrorValue
from ..units import is_unit_text, split_quantity
from .grid import Cell, Grid
from .matching import fold


def is_label(cell: Cell) -> bool:
    """A text that may be a label: not a quantity, with a letter in it."""
    t = cell.text
    return bool(t) and not split_quantity(t) and any(ch.isalpha() for ch in t)


def value_right_of(grid: Grid, cell: Cell, spec: FieldSpec) -> tuple[Cell | None, str | None, list[Cell]]:
    """The value cell right of a label (skipping symbols and unit cells), the unit cell's text, and any
    further values in the row (several load cases)."""
    row = grid.cells[cell.sheet]
    cols = sorted(c for (r, c) in row if r == cell.row and c > cell.end_col)
    value: Cell | None = None
    unit: str | None = None
    extra: list[Cell] = []
    skipped: Cell | None = None  # a short text taken for a symbol, shown if no number follows ("N/A")
    for c in cols:
        if c - cell.end_col > 10:
            break
        x = row[(cell.row, c)]
        v = x.value
        if value is None:
            if isinstance(v, ErrorValue):
                value = x
                continue
            if isinstance(v, str):
                t = v.strip()
                if is_unit_text(t) and (spec.kind in (NUMBER, INTEGER) or spec.unit) and not cover_pair(t):
                    unit = t
                    continue
                if spec.kind in (NUMBER, INTEGER):
                    if split_quantity(t):
                        value = x
                        continue
                    if len(t) <= 4 and " " not in t:
                        skipped = skipped or x
                        continue  # a symbol column: B, v, Qm
                    value = x  # text where a number belongs: reported
                    continue
                if fold(t) in HEADER_WORDS:
                    return None, None, []
                value = x
                continue
            value = x
            continue
        # after the value: its unit, then more values of other load cases
        if isinstance(v, str):
            t = v.strip()
            if unit is None and is_unit_text(t) and not extra:
                unit = t
                continue
            if split_quantity(t) is None:
                break
        if isinstance(v, (int, float)) and not isinstance(v, bool) and spec.kind in (NUMBER, INTEGER):
            extra.append(x)
            continue
        if isinstance(v, ErrorValue):
            extra.append(x)
            continue
        break
    if value is None and skipped is not None and spec.kind in (NUMBER, INTEGER):
        value = skipped
    return value, unit, extra


COVER_PATHS = ("legacy.covers", "belt.top_cover_mm", "belt.bottom_cover_mm")
_COVER_PAIR = re.compile(r'^\s*(\d+(?:[.,]\d+)?)\s*(mm|in|")?\s*(?:\+|/|&|and|x|\u00d7)\s*(\d+(?:[.,]\d+)?)\s*'
                         r'(mm|in|")?\s*$', re.IGNORECASE)


def cover_pair(text: str) -> tuple[float, float, str | None] | None:
    """``"6 + 2"`` -> (6, 2, None); ``"1/4 + 1/8 in"`` is not read (fractions), ``"6+2 mm"`` -> (6, 2, "mm").

    >>> cover_pair("6 + 2"), cover_pair("0.25+0.125 in"), cover_pair("6")
    ((6.0, 2.0, None), (0.25, 0.125, 'in'), None)
    """
    m = _COVER_PAIR.match(str(text))
    if not m:
        return None
    unit = m.group(4) or m.group(2)
    unit = "in" if unit == '"' else unit
    return float(m.group(1).replace(",", ".")), float(m.group(3).replace(",", ".")), unit


HEADER_WORDS = {"value", "values", "wert", "werte", "unit", "units", "einheit", "description", "bezeichnung",
                 "remarks", "bemerkung", "symbol", "zeichen"}


def column_header(grid: Grid, cell: Cell) -> str:
    """The nearest text above ``cell`` in its column (a load case's name: Design, Max), else its coordinate."""
    for r in range(cell.row - 1, max(cell.row - 40, 0), -1):
        x = grid.get(cell.sheet, r, cell.col)
        if x is not None and isinstance(x.value, str) and x.value.strip():
            return x.value.strip()
    return cell.coord


def cell_unit(cell: Cell | None) -> str | None:
    """The unit a cell holds (``mm``, ``[t/h]``), else None."""
    return cell.text if cell is not None and cell.text and is_unit_text(cell.text) else None
