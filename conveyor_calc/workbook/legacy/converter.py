"""One legacy file to conversions: a grid read, the tables of several conveyors found, and each
conveyor's fields taken (pins of a map file, the profile and pulley tables, every field by its
label, its value and unit converted into the template's unit), then the design mapping."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path
from typing import Any

from ...model.schema import CHOICE, INTEGER, TEXT, FieldSpec
from ..formula import ErrorValue
from ..layout import BLOCK_BY_PATH
from ..legacy_fields import CHOICE_WORDS, LEGACY_SPECS, TARGET_BY_PATH, TARGETS, Target
from ..units import UnitError, convert, display_unit, split_quantity
from .conversion import Conversion, Found
from .design import assess, derive
from .grid import Cell, Grid, read_grid
from .matching import THRESHOLD, field_label, fold, label_score, label_unit
from .profile_pulleys import profile_table, pulley_table
from .tables import conveyor_grid, find_multi_tables
from .values import COVER_PATHS, cell_unit, column_header, cover_pair, is_label, value_right_of


class Converter:
    """One conveyor's fields from a grid: the map file's pins first, then the profile and pulley
    tables, then every other field by its label; then the design mapping (:func:`.design.derive`)."""

    def __init__(self, grid: Grid, pins: dict[str, Any], default_name: str | None = None):
        self.grid = grid
        self.pins = pins
        self.default_name = default_name
        self.conv = Conversion(grid.path)
        self.used_cells: set[tuple[str, int, int]] = set()

    # -- one field ----------------------------------------------------------------------------
    def _take(self, target: Target, label_cell: Cell | None, value_cell: Cell | None, unit_text: str | None,
              how: str, extra: list[Cell] = ()) -> bool:
        spec = target.spec
        path = target.path
        label = label_cell.text if label_cell else ""
        if value_cell is None or value_cell.value is None:
            self.conv.warnings.append(f"{label_cell.where if label_cell else path}: {label!r} has no value next to it")
            return False
        v = value_cell.value
        where = value_cell.where if value_cell.col > 0 else "map file"
        if isinstance(v, ErrorValue):
            f = f" (formula {value_cell.formula})" if value_cell.formula else ""
            self.conv.warnings.append(f"{where} ({label}): the error value {v}{f}; {path} left empty")
            return False
        lab, lab_unit = label_unit(label) if label else ("", None)
        unit = unit_text or lab_unit
        shown = f"{v}" + (f" {unit}" if unit else "")
        if path in COVER_PATHS:
            pair = cover_pair(v) if isinstance(v, str) else None
            if pair is not None:
                return self._take_covers(pair, unit, shown, where, label, label_cell, value_cell, how)
            if path == "legacy.covers":
                self.conv.warnings.append(f"{where} ({label}): found {v!r}, expected the top and bottom cover "
                                          "thicknesses such as '6 + 2' (mm); belt.top_cover_mm and "
                                          "belt.bottom_cover_mm left empty")
                return False
        if spec.kind == TEXT:
            value: Any = str(int(v)) if isinstance(v, float) and v.is_integer() else str(v).strip()
        elif spec.kind == CHOICE:
            value = self._choice(path, spec, v, where, label)
            if value is None:
                return False
        else:
            if isinstance(v, bool):
                self.conv.warnings.append(f"{where} ({label}): found {v}, expected a number; {path} left empty")
                return False
            if isinstance(v, str):
                q = split_quantity(v)
                if q is None:
                    self.conv.warnings.append(f"{where} ({label}): found the text {v!r}, expected a number "
                                              f"({display_unit(spec.unit) or 'no unit'}); {path} left empty")
                    return False
                v, inline = q
                unit = inline or unit
            target_unit = spec.unit or "dimensionless"
            if unit is None:
                if spec.unit:
                    self.conv.warnings.append(f"{where} ({label}): no unit given; read as "
                                              f"{display_unit(spec.unit)}")
                value = float(v)
            else:
                try:
                    value = convert(float(v), unit, target_unit)
                except UnitError as exc:
                    self.conv.warnings.append(f"{where} ({label}): unit {exc.found}, expected {exc.expected}; "
                                              f"{path} left empty")
                    return False
                if path == "belt.rating_kN_m" and fold(unit) in ("piw", "pli", "lb in", "lbs in", "lbf in") and not any(
                        w in fold(label) for w in ("ultimate", "breaking", "bruch")):
                    self.conv.warnings.append(
                        f"{where} ({label}): a belt strength in PIW is often the rated working tension; the "
                        "template wants the breaking strength (CEMA fabric belts: about 10 x the rating)")
            if spec.kind == INTEGER:
                if abs(value - round(value)) > 1e-9:
                    self.conv.warnings.append(f"{where} ({label}): found {value:g}, expected a whole number; "
                                              f"{path} left empty")
                    return False
                value = int(round(value))
        if extra:
            others = ", ".join(f"{column_header(self.grid, x)} {x.coord}={x.value}" for x in extra)
            self.conv.warnings.append(f"{where} ({label}): several values in the row; used "
                                      f"{column_header(self.grid, value_cell)!r} ({value_cell.coord}={value_cell.value}),"
                                      f" not {others} (a --map file can pin another cell)")
        self.conv.found[path] = Found(path, value, display_unit(spec.unit), shown, where, label, how)
        self._use(value_cell, label_cell)
        return True

    def _take_covers(self, pair: tuple[float, float, str | None], unit: str | None, shown: str, where: str,
                     label: str, label_cell: Cell | None, value_cell: Cell, how: str) -> bool:
        """Top and bottom cover from one cell such as ``6 + 2`` (top first, as belt specifications write it)."""
        top, bottom, inline = pair
        unit = inline or unit
        if unit is None:
            self.conv.warnings.append(f"{where} ({label}): no unit given; read as mm")
            unit = "mm"
        try:
            values = (convert(top, unit, "mm"), convert(bottom, unit, "mm"))
        except UnitError as exc:
            self.conv.warnings.append(f"{where} ({label}): unit {exc.found}, expected {exc.expected}; "
                                      "belt.top_cover_mm and belt.bottom_cover_mm left empty")
            return False
        took = False
        for path, value in zip(("belt.top_cover_mm", "belt.bottom_cover_mm"), values):
            if path not in self.conv.found:
                self.conv.found[path] = Found(path, value, "mm", shown, where, label, f"{how} (top + bottom)")
                took = True
        if took:
            self._use(value_cell, label_cell)
        return took

    def _use(self, *cells: Cell | None) -> None:
        """The cells a field was read from are no one else's."""
        self.used_cells.update(c.key for c in cells if c is not None)

    def _choice(self, path: str, spec: FieldSpec, v: Any, where: str, label: str) -> str | None:
        t = fold(str(v))
        if t.replace(" ", "_") in spec.choices:
            return t.replace(" ", "_")
        for word, choice in CHOICE_WORDS.get(path, ()):
            if re.search(rf"\b{re.escape(word)}", t) or (len(word) <= 3 and re.match(rf"^{word}\s*\d", t)):
                return choice
        self.conv.warnings.append(f"{where} ({label}): found {v!r}, expected {spec.expected()}; {path} left empty")
        return None

    # -- all fields ---------------------------------------------------------------------------
    def run(self) -> Conversion:
        conv = self.conv
        conv.warnings += self.grid.notes
        self._apply_pins()
        self._tables()
        labels = [c for c in self.grid.all() if is_label(c) and c.key not in self.used_cells
                  and not self._symbol_cell(c)]
        candidates = []
        for t in TARGETS:
            if t.path in conv.found or t.path in self.pins.get("_pinned", set()):
                continue
            for cell in labels:
                s = label_score(t, cell.text)
                if s >= THRESHOLD:
                    candidates.append((s, t.path, cell))
        candidates.sort(key=lambda x: (-x[0], self.grid.sheets.index(x[2].sheet), x[2].row, x[2].col))
        taken_labels: set[tuple[str, int, int]] = set()
        for s, path, cell in candidates:
            if path in conv.found or cell.key in taken_labels or cell.key in self.used_cells:
                continue
            target = TARGET_BY_PATH[path]
            value, unit, extra = value_right_of(self.grid, cell, target.spec)
            if value is None:
                continue
            if value.key in self.used_cells:
                continue
            if self._take(target, cell, value, unit, f"label {s:.2f}", extra):
                taken_labels.add(cell.key)
        derive(conv, self.default_name, self.grid.path.stem)
        return conv

    def _symbol_cell(self, cell: Cell) -> bool:
        """A short text just right of another text in its row (a symbol column: "B", "v", "Im")."""
        if len(cell.text) > 4 or " " in cell.text:
            return False
        row = self.grid.cells[cell.sheet]
        left = [row[(r, c)] for (r, c) in row if r == cell.row and c < cell.col]
        if not left:
            return False
        prev = max(left, key=lambda x: x.col)
        return isinstance(prev.value, str) and cell.col - prev.end_col <= 1

    def _apply_pins(self) -> None:
        pinned = set()
        for path, label in self.pins.get("labels", {}).items():
            target = _target(path)
            wanted = [label] if isinstance(label, str) else list(label)
            cell = next((c for c in self.grid.all() if is_label(c) and any(
                fold(label_unit(c.text)[0]) == fold(w) or fold(c.text) == fold(w) for w in wanted)), None)
            if cell is None:
                self.conv.warnings.append(f"map: no label {wanted[0]!r} for {path} in this file; matched by labels")
                continue
            pinned.add(path)
            value, unit, extra = value_right_of(self.grid, cell, target.spec)
            self._take(target, cell, value, unit, "map label", extra)
        for path, ref in self.pins.get("cells", {}).items():
            target = _target(path)
            unit = None
            if isinstance(ref, dict):
                unit = ref.get("unit")
                ref = ref.get("cell", "")
            cell = self.grid.find(str(ref))
            if cell is None:
                self.conv.warnings.append(f"map: no cell {ref!r} for {path} in this file; matched by labels")
                continue
            pinned.add(path)
            if unit is None:
                unit = cell_unit(self.grid.get(cell.sheet, cell.row, cell.col + 1))
            self._take(target, None, cell, unit, "map cell")
        for path, spec_value in self.pins.get("values", {}).items():
            target = _target(path)
            pinned.add(path)
            value, unit = (spec_value.get("value"), spec_value.get("unit")) if isinstance(spec_value, dict) \
                else (spec_value, None)
            fake = Cell("(map)", 0, 0, value, 0)
            if self._take(target, None, fake, unit, "map value"):
                self.conv.found[path].source = "map file"
        self.pins["_pinned"] = pinned

    # -- the profile and pulley tables -----------------------------------------------------------
    def _tables(self) -> None:
        for read, path in ((profile_table, "profile"), (pulley_table, "pulleys")):
            hit = read(self.grid, self.conv.warnings)
            if hit:
                self.conv.found[path], cells = hit
                self.used_cells |= cells  # the cells of a table are not labels of single fields


#: how a map file names fields, for its error messages
_FIELDS = ("fields are written as in the TOML format (belt.width_mm) or legacy.* ("
           + ", ".join(sorted(LEGACY_SPECS)) + ")")


def template_target(path: str) -> Target:
    """A template field the converter has no synonyms for, named by a map file (ValueError or
    KeyError when the template has no such field)."""
    section, _, key = path.rpartition(".")
    if section not in BLOCK_BY_PATH or BLOCK_BY_PATH[section].table:
        raise ValueError(f"unknown field {path!r} in the map file; {_FIELDS}")
    BLOCK_BY_PATH[section].spec(key)
    return Target(path, ())


def _target(path: str) -> Target:
    return TARGET_BY_PATH.get(path) or template_target(path)


def _copy(pins: dict[str, Any]) -> dict[str, Any]:
    """A converter's own copy of the pins (it notes in them which fields were pinned)."""
    return {k: dict(v) for k, v in pins.items()}


def load_map(map_path: Path | None) -> dict[str, Any]:
    """A map file's pins (``[labels]``, ``[cells]``, ``[values]``), every field checked; {} without one."""
    if map_path is None:
        return {}
    try:
        data = tomllib.loads(Path(map_path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ValueError(f"{map_path}: no such map file") from None
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ValueError(f"{map_path}: not a valid TOML map file ({exc})") from None
    unknown = set(data) - {"labels", "cells", "values"}
    if unknown:
        raise ValueError(f"{map_path}: unknown table(s) {sorted(unknown)}; expected [labels], [cells], [values]")
    for table in ("labels", "cells", "values"):
        for path in data.get(table, {}):
            if path not in TARGET_BY_PATH:
                try:
                    template_target(path)
                except (ValueError, KeyError):
                    raise ValueError(f"{map_path}: in [{table}], {path!r} is not a field; {_FIELDS}") from None
    return {k: dict(v) for k, v in data.items()}


def conversions(path: Path, pins: dict[str, Any]) -> list[Conversion]:
    """Read one legacy file and find every conveyor in it (no files written).

    A sheet of label/value pairs holds one conveyor; a table of several conveyors (one per
    column under tags such as ``CV-01``, or one per row under a header row of field labels)
    gives one conversion per conveyor, each with its tag.
    """
    path = Path(path)
    grid = read_grid(path)
    tables = find_multi_tables(grid, field_label)
    if not tables:
        return [assess(Converter(grid, _copy(pins)).run(), path)]
    t = tables[0]
    out = []
    for i, (tag, _cell, _items) in enumerate(t.conveyors):
        g = conveyor_grid(grid, t, i)
        default = f"{path.stem}_{tag.replace(' ', '')}" if tag.startswith("row ") else tag
        conv = assess(Converter(g, _copy(pins), default_name=default).run(), path)
        conv.tag = tag
        conv.warnings.insert(0, f"conveyor {tag!r}: {i + 1} of {len(t.conveyors)} in {t.describe()}")
        for other in tables[1:]:
            conv.warnings.append(f"{other.describe()} was not read: one table of conveyors per file is converted")
        out.append(conv)
    return out


def convert_file(path: Path, pins: dict[str, Any]) -> Conversion:
    """Read one legacy sheet and find the design in it (the first conveyor of several; no files written)."""
    return conversions(path, pins)[0]
