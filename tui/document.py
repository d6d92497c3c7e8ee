"""The design being edited: its mapping, where it came from, undo/redo, validation, saving.

No Textual here: the screens call this, and the tests drive it directly too.

The editor works on the *design mapping* in display units, the same nested mapping the
TOML reader and the workbook importer produce (``{"belt": {"width_mm": 1800}}``), so every
message is the CLI's own: :func:`conveyor_calc.model.build.design_from_dict` validates it.
A TOML design also keeps its :mod:`tomlkit` document, so a save rewrites only the values
that changed and every comment and blank line of the file stays where it was.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import tomlkit

from conveyor_calc.model import DesignError, Problem
from conveyor_calc.model.build import design_from_dict
from conveyor_calc.model.schema import BOOL, INTEGER, NUMBER, FieldSpec
from conveyor_calc.workbook.layout import BLOCK_BY_PATH, SECONDARY_SWITCH, SHEETS, Block

PRONY = "belt.cover_rubber.prony"
UNDO_LIMIT = 200


def editable_specs(block: Block) -> tuple[FieldSpec, ...]:
    """The fields of a block the editor shows (the template's own switch is not a design field)."""
    return tuple(s for s in block.specs if s is not SECONDARY_SWITCH)


def groups() -> list[tuple[str, str, tuple[Block, ...]]]:
    """The editor's groups, as the template groups them: (sheet name, title, blocks)."""
    return [(s.name, s.title, s.blocks) for s in SHEETS]


def parse_text(spec: FieldSpec, text: str) -> Any:
    """What a typed text means for ``spec``: None for empty (the field's default), a number for
    a number field when it reads as one, True/False for a yes/no field; anything else stays the
    text itself, so the design's validation reports it with the CLI's message."""
    t = text.strip()
    if t == "":
        return None
    if spec.kind in (NUMBER, INTEGER):
        try:
            return int(t)
        except ValueError:
            pass
        try:
            v = float(t)
        except ValueError:
            return t
        return v if math.isfinite(v) else t
    if spec.kind == BOOL:
        low = t.lower()
        if low in ("true", "yes", "y", "1", "on"):
            return True
        if low in ("false", "no", "n", "0", "off"):
            return False
        return t
    return t


def show_value(value: Any) -> str:
    """A mapping value as the editor shows it in an input."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:.12g}"
    return str(value)


def default_text(spec: FieldSpec) -> str | None:
    """A field's default as the editor shows it (``1490``), from its SPEC row; None for a
    required field and for one without a default (an empty name is no default to show)."""
    if spec.required or spec.default in (None, ""):
        return None
    return show_value(spec.default)


def empty_means(spec: FieldSpec) -> str:
    """What leaving a field empty does, in words, from its SPEC row: a required field cannot
    be empty; only a field with a default says what the default is."""
    if spec.required:
        return "required: it cannot be empty"
    default = default_text(spec)
    if default is None:
        return "empty: not given (optional)"
    return f"empty: the default, {default}" + (f" {spec.unit}" if spec.unit else "")


def _section(mapping: dict, dotted: str, create: bool = False) -> Any:
    cur: Any = mapping
    for part in dotted.split("."):
        if not isinstance(cur, dict):
            return None
        if part not in cur:
            if not create:
                return None
            cur[part] = {}
        cur = cur[part]
    return cur


@dataclass
class Validation:
    """The outcome of validating the mapping: the design, or every problem."""

    design: Any
    problems: list[Problem]

    @property
    def ok(self) -> bool:
        return self.design is not None and not self.problems


class DesignDocument:
    """A design open in the TUI."""

    def __init__(self, mapping: dict[str, Any], path: Path | None = None, kind: str = "new",
                 toml_doc: Any = None, reader: Any = None) -> None:
        self.mapping = mapping
        self.path = path
        self.kind = kind  # "toml" | "xlsx" | "new"
        self.toml_doc = toml_doc
        self.reader = reader  # the workbook's TemplateReader (cells of every field) for an .xlsx
        self.original = copy.deepcopy(mapping)  # as read from the file (the workbook write-back diffs this)
        self._saved = copy.deepcopy(mapping)
        self._undo: list[dict] = []
        self._redo: list[dict] = []
        self._last_edit: tuple | None = None

    # -- opening ------------------------------------------------------------------------------
    @classmethod
    def open(cls, path: str | Path) -> "DesignDocument":
        """Open a .toml design or a workbook. Raises DesignError when the file cannot be read at
        all (missing, not TOML, not a workbook); a readable file with bad values opens, and the
        problems show in the editor."""
        p = Path(path)
        if p.suffix.lower() in (".xlsx", ".xlsm"):
            from conveyor_calc.workbook.reader import read_mapping
            mapping, reader = read_mapping(p)
            return cls(_plain(mapping), p, "xlsx", reader=reader)
        if p.suffix.lower() != ".toml":
            raise DesignError([Problem(str(p), f"a {p.suffix or 'suffix-less'} file",
                                       "a design file: .toml, .xlsx or .xlsm")])
        try:
            text = p.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise DesignError([Problem(str(p), "no such file", "a TOML design file")]) from None
        except (OSError, UnicodeDecodeError) as exc:
            raise DesignError([Problem(str(p), f"an unreadable file ({exc})", "a UTF-8 TOML design file")]) from None
        try:
            doc = tomlkit.parse(text)
        except tomlkit.exceptions.ParseError as exc:
            raise DesignError([Problem(str(p), f"invalid TOML ({exc})", "a TOML design file")]) from None
        return cls(_plain(doc.unwrap()), p, "toml", toml_doc=doc)

    @classmethod
    def new(cls) -> "DesignDocument":
        """A new design from the template: every section there, every field at its default."""
        mapping: dict[str, Any] = {}
        for b in (b for _, _, blocks in groups() for b in blocks):
            if b.table or not b.required:
                continue
            sec = _section(mapping, b.path, create=True)
            for s in editable_specs(b):
                if s.default is not None:
                    sec[s.key] = s.default
        for path in ("profile", "pulleys", "drives"):
            mapping[path] = []
        doc = cls(mapping, None, "new")
        return doc

    # -- state --------------------------------------------------------------------------------
    @property
    def dirty(self) -> bool:
        return self.mapping != self._saved

    @property
    def name(self) -> str:
        return self.path.name if self.path else "new design"

    def mark_saved(self, path: Path | None = None, kind: str | None = None) -> None:
        if path is not None:
            self.path = Path(path)
        if kind is not None:
            self.kind = kind
        self._saved = copy.deepcopy(self.mapping)

    def _snapshot(self) -> None:
        self._last_edit = None
        self._undo.append(copy.deepcopy(self.mapping))
        del self._undo[:-UNDO_LIMIT]
        self._redo.clear()

    def undo(self) -> bool:
        if not self._undo:
            return False
        self._last_edit = None
        self._redo.append(copy.deepcopy(self.mapping))
        self.mapping = self._undo.pop()
        return True

    def redo(self) -> bool:
        if not self._redo:
            return False
        self._last_edit = None
        self._undo.append(copy.deepcopy(self.mapping))
        self.mapping = self._redo.pop()
        return True

    @property
    def can_undo(self) -> bool:
        return bool(self._undo)

    @property
    def can_redo(self) -> bool:
        return bool(self._redo)

    # -- reading and editing fields ------------------------------------------------------------
    def value(self, block_path: str, key: str, row: int | None = None) -> Any:
        if row is not None:
            rows = self.rows(block_path)
            return rows[row].get(key) if 0 <= row < len(rows) else None
        sec = _section(self.mapping, block_path)
        return sec.get(key) if isinstance(sec, dict) else None

    def set_text(self, block_path: str, key: str, text: str, row: int | None = None, coalesce: bool = False) -> bool:
        """Set a field from what the user typed; returns whether anything changed.

        ``coalesce``: keystrokes into the same field make one undo step."""
        spec = BLOCK_BY_PATH[block_path].spec(key)
        return self.set_value(block_path, key, parse_text(spec, text), row, coalesce)

    def set_value(self, block_path: str, key: str, value: Any, row: int | None = None,
                  coalesce: bool = False) -> bool:
        if row is not None:
            rows = self.rows(block_path)
            holder = rows[row] if 0 <= row < len(rows) else {}
        else:
            sec = _section(self.mapping, block_path)
            holder = sec if isinstance(sec, dict) else {}
        if (value is None and key not in holder) or (key in holder and same_value(holder[key], value)):
            return False
        edit = (block_path, key, row)
        if not (coalesce and self._last_edit == edit and self._undo):
            self._snapshot()
        self._last_edit = edit if coalesce else None
        if row is not None:
            rows = self.rows(block_path)
            if value is None:
                rows[row].pop(key, None)
            else:
                rows[row][key] = value
            self._set_rows(block_path, rows)
            return True
        if value is None:
            sec = _section(self.mapping, block_path)
            if isinstance(sec, dict):
                sec.pop(key, None)
                self._prune(block_path)
            return True
        _section(self.mapping, block_path, create=True)[key] = value
        return True

    def _prune(self, block_path: str) -> None:
        """An optional sub-table left empty is removed (an empty [belt.cover_rubber] is not valid)."""
        block = BLOCK_BY_PATH.get(block_path)
        sec = _section(self.mapping, block_path)
        if block is not None and not block.required and isinstance(sec, dict) and not sec:
            parent, _, leaf = block_path.rpartition(".")
            holder = _section(self.mapping, parent) if parent else self.mapping
            if isinstance(holder, dict):
                holder.pop(leaf, None)

    # -- tables --------------------------------------------------------------------------------
    def rows(self, block_path: str) -> list[dict[str, Any]]:
        """The rows of a table block (copies), each a dict of field -> value."""
        parent, _, leaf = block_path.rpartition(".")
        holder = _section(self.mapping, parent) if parent else self.mapping
        raw = holder.get(leaf) if isinstance(holder, dict) else None
        if not isinstance(raw, list):
            return []
        if block_path == PRONY:
            return [{"relaxation_time_s": p[0], "modulus_MPa": p[1]} if isinstance(p, list) and len(p) == 2
                    else {} for p in raw]
        return [dict(r) if isinstance(r, dict) else {} for r in raw]

    def _set_rows(self, block_path: str, rows: list[dict[str, Any]]) -> None:
        parent, _, leaf = block_path.rpartition(".")
        holder = _section(self.mapping, parent, create=True) if parent else self.mapping
        if block_path == PRONY:
            value: list = [[r.get("relaxation_time_s"), r.get("modulus_MPa")] for r in rows]
        else:
            value = rows
        if not value and not BLOCK_BY_PATH[block_path].required:
            holder.pop(leaf, None)
        else:
            holder[leaf] = value

    def add_row(self, block_path: str, index: int | None = None) -> int:
        """A new empty row after ``index`` (at the end when None); returns its index."""
        rows = self.rows(block_path)
        at = len(rows) if index is None else min(index + 1, len(rows))
        self._snapshot()
        rows.insert(at, {})
        self._set_rows(block_path, rows)
        return at

    def delete_row(self, block_path: str, index: int) -> bool:
        rows = self.rows(block_path)
        if not 0 <= index < len(rows):
            return False
        self._snapshot()
        del rows[index]
        self._set_rows(block_path, rows)
        return True

    def duplicate_row(self, block_path: str, index: int) -> int | None:
        rows = self.rows(block_path)
        if not 0 <= index < len(rows):
            return None
        self._snapshot()
        rows.insert(index + 1, copy.deepcopy(rows[index]))
        self._set_rows(block_path, rows)
        return index + 1

    def move_row(self, block_path: str, index: int, delta: int) -> int | None:
        rows = self.rows(block_path)
        to = index + delta
        if not (0 <= index < len(rows) and 0 <= to < len(rows)):
            return None
        self._snapshot()
        rows[index], rows[to] = rows[to], rows[index]
        self._set_rows(block_path, rows)
        return to

    # -- validation ----------------------------------------------------------------------------
    def validate(self) -> Validation:
        """Build the design from the mapping; every problem, in the CLI's words."""
        return validate_mapping(self.mapping)

    def where(self, path: str) -> str:
        """The workbook cell of a field path (``Belt!C5 (Belt width)``), or "" for a TOML design."""
        if self.reader is None:
            return ""
        w = self.reader.where(path)
        return "" if w == path else w

    # -- saving --------------------------------------------------------------------------------
    def toml_text(self) -> str:
        """The design as TOML: the file's own tomlkit document with the changed values written in
        (comments and layout kept), or a fresh document for a design that did not come from TOML."""
        if self.toml_doc is not None:
            sync_toml(self.toml_doc, self.mapping)
            return tomlkit.dumps(self.toml_doc)
        doc = tomlkit.document()
        doc.add(tomlkit.comment(f"conveyor_calc design, written by the terminal UI from {self.name}"))
        sync_toml(doc, self.mapping)
        return tomlkit.dumps(doc)


def validate_mapping(mapping: dict[str, Any]) -> Validation:
    """Build the design from a mapping as ``conveyor check`` does: every problem, in its words."""
    from conveyor_calc.static.run import preflight
    try:
        design = design_from_dict(mapping)
    except DesignError as exc:
        return Validation(None, list(exc.problems))
    problems = preflight(design)
    return Validation(None if problems else design, problems)


def _plain(obj: Any) -> Any:
    """Plain dicts/lists/scalars (tomlkit items and openpyxl numbers unwrapped)."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if hasattr(obj, "unwrap"):
        return _plain(obj.unwrap())
    return obj


def same_value(a: Any, b: Any) -> bool:
    """Whether two field values are the same input: equal and of one type, except that an int
    and a float of equal value are the same number (the file's ``3.0`` shown as ``3`` in the
    editor is no edit, and saving keeps the file's own text)."""
    if a == b and type(a) is type(b):
        return True
    num = (int, float)
    return (isinstance(a, num) and isinstance(b, num) and not isinstance(a, bool)
            and not isinstance(b, bool) and a == b)


def _is_table_list(v: Any) -> bool:
    return isinstance(v, list) and bool(v) and all(isinstance(x, dict) for x in v)


def sync_toml(container: Any, mapping: dict[str, Any]) -> None:
    """Make a tomlkit container hold ``mapping``, touching only what differs.

    Unchanged values keep their text and trailing comments; a changed scalar is replaced in
    place (tomlkit keeps the comment after it); array-of-tables rows are matched by position.
    """
    for key in [k for k in container if k not in mapping]:
        del container[key]
    for key, val in mapping.items():
        cur = container.get(key) if key in container else None
        if isinstance(val, dict):
            if isinstance(cur, dict):
                sync_toml(cur, val)
            else:
                tbl = tomlkit.table()
                sync_toml(tbl, val)
                container[key] = tbl
        elif _is_table_list(val):
            if isinstance(cur, tomlkit.items.AoT):
                while len(cur) > len(val):
                    del cur[len(cur) - 1]
                for i, row in enumerate(val):
                    if i < len(cur):
                        sync_toml(cur[i], row)
                    else:
                        t = tomlkit.table()
                        sync_toml(t, row)
                        cur.append(t)
            else:
                aot = tomlkit.aot()
                for row in val:
                    t = tomlkit.table()
                    sync_toml(t, row)
                    aot.append(t)
                container[key] = aot
        else:
            if key in container and same_value(_plain(cur), val):
                continue
            container[key] = val
