"""The profile table (chainage | elevation) and the pulley table (name | diameter | wrap) of a
legacy sheet: found by their header row, read down to the first row that does not fit."""

from __future__ import annotations

from typing import Any, Callable, Iterator

from ..layout import quote_sheet
from ..legacy_fields import PROFILE_NAME, PROFILE_X, PROFILE_Y, PULLEY_DIA, PULLEY_NAME, PULLEY_ROLE_WORDS, PULLEY_WRAP
from ..units import UnitError, convert
from .conversion import Found
from .grid import Cell, Grid
from .matching import best_score, fold, label_unit
from .tables import rows_of
from .values import cell_unit

#: what a table found gives: the field, and the cells of the table (no longer labels of single fields)
TableHit = tuple[Found, set[tuple[str, int, int]]]


def _number(cell: Cell | None) -> bool:
    return cell is not None and isinstance(cell.value, (int, float))


def _rows_below(grid: Grid, sheet: str, r: int, cols: tuple[int, ...], ok: Callable[..., bool],
                limit: int) -> Iterator[tuple[int, list[Cell | None]]]:
    """The rows of the table under the header row ``r`` (up to ``limit`` rows down) and their cells in
    ``cols``: the first run of rows whose cells pass ``ok``; empty and other rows before it are skipped."""
    started = False
    for rr in range(r + 1, r + limit):
        cells = [grid.get(sheet, rr, c) for c in cols]
        if all(x is None for x in cells) or not ok(*cells):
            if started:
                break
            continue
        started = True
        yield rr, cells


def _header_row(grid: Grid, words_a, words_b, a_text: bool = False):
    """(sheet, row, cell of a, cell of b, the row's text cells) of the first header row with a label
    of each kind (b right of a) and at least two rows of values below them (a a text when ``a_text``,
    else a number; b a number)."""
    def ok(a: Cell | None, b: Cell | None) -> bool:
        a_ok = (a is not None and isinstance(a.value, str)) if a_text else _number(a)
        return a_ok and _number(b)

    for sheet in grid.sheets:
        for r, row in sorted(rows_of(grid, sheet).items()):
            texts = [x for x in row if isinstance(x.value, str)]
            ca = cb = None
            for cell in texts:
                if ca is None and best_score(cell.text, words_a) >= 0.9:
                    ca = cell
                elif ca is not None and cb is None and best_score(cell.text, words_b) >= 0.9:
                    cb = cell
            if ca is not None and cb is not None and sum(
                    1 for _ in _rows_below(grid, sheet, r, (ca.col, cb.col), ok, 400)) >= 2:
                return sheet, r, ca, cb, texts
    return None


def _column_unit(grid: Grid, head: Cell, sheet: str, row: int) -> str | None:
    """A column's unit: in its header (``Chainage [m]``) or in the cell under it."""
    return label_unit(head.text)[1] or cell_unit(grid.get(sheet, row + 1, head.col))


def _table_cells(sheet: str, head_row: int, cols: list[int], n_rows: int) -> set[tuple[str, int, int]]:
    return {(sheet, rr, c) for rr in range(head_row, head_row + n_rows + 2) for c in cols}


def role(name: str) -> str:
    """A pulley's role from its name (drive, snub, bend, takeup, tail; bend when the name says none)."""
    t = fold(name)
    for word, r in PULLEY_ROLE_WORDS:
        if word in t:
            return r
    return "bend"


def profile_table(grid: Grid, warnings: list[str]) -> TableHit | None:
    hit = _header_row(grid, PROFILE_X, PROFILE_Y)
    if not hit:
        return None
    sheet, r, cx, cy, row_cells = hit
    ux, uy = _column_unit(grid, cx, sheet, r), _column_unit(grid, cy, sheet, r)
    name_col = next((c.col for c in row_cells if c.col not in (cx.col, cy.col) and
                     best_score(c.text, PROFILE_NAME) >= 0.9), None)
    points: list[dict[str, Any]] = []
    for rr, (a, b) in _rows_below(grid, sheet, r, (cx.col, cy.col), lambda a, b: _number(a) and _number(b), 2000):
        try:
            x = convert(float(a.value), ux, "m") if ux else float(a.value)
            y = convert(float(b.value), uy, "m") if uy else float(b.value)
        except UnitError as exc:
            warnings.append(f"{cx.where}: profile unit {exc.found}, expected {exc.expected}")
            break
        p = {"chainage_m": x, "elevation_m": y}
        n = grid.get(sheet, rr, name_col) if name_col else None
        if n is not None and n.value not in (None, ""):
            p["name"] = str(n.value)
        points.append(p)
    if not points:
        return None
    x0 = points[0]["chainage_m"]
    if x0 != 0:
        warnings.append(f"{cx.where}: the profile starts at chainage {x0:g} m; kept as given")
    if not ux or not uy:
        warnings.append(f"{cx.where}: profile table without units; read as m")
    found = Found("profile", points, "m", f"{len(points)} points", f"{quote_sheet(sheet)}!{cx.coord}",
                  f"{cx.text} / {cy.text}", "table")
    return found, _table_cells(sheet, r, [c.col for c in row_cells], len(points) + 1)


def pulley_table(grid: Grid, warnings: list[str]) -> TableHit | None:
    hit = _header_row(grid, PULLEY_NAME, PULLEY_DIA, a_text=True)
    if not hit:
        return None
    sheet, r, cn, cd, row_cells = hit
    ud = _column_unit(grid, cd, sheet, r)
    cw = next((c for c in row_cells if c.col > cn.col and best_score(c.text, PULLEY_WRAP) >= 0.9), None)
    uw = _column_unit(grid, cw, sheet, r) if cw else None
    pulleys: list[dict[str, Any]] = []
    for rr, (n, d) in _rows_below(grid, sheet, r, (cn.col, cd.col), lambda n, d: n is not None and _number(d), 200):
        w = grid.get(sheet, rr, cw.col) if cw else None
        try:
            dia = convert(float(d.value), ud, "mm") if ud else float(d.value)
            wrap = (convert(float(w.value), uw, "deg") if uw else float(w.value)) if _number(w) else None
        except UnitError as exc:
            warnings.append(f"{cd.where}: pulley unit {exc.found}, expected {exc.expected}")
            break
        name = str(n.value).strip()
        pulleys.append({"name": name, "role": role(name), "diameter_mm": dia, "wrap_deg": wrap, "_where": n.where})
    if not pulleys:
        return None
    found = Found("pulleys", pulleys, "mm", f"{len(pulleys)} pulleys", f"{quote_sheet(sheet)}!{cn.coord}",
                  f"{cn.text} / {cd.text}", "table")
    return found, _table_cells(sheet, r, [c.col for c in row_cells], len(pulleys) + 1)
