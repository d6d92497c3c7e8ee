"""The design editor: the template's groups on the left, the group's fields and tables on the right.

Every field shows its unit and help text from its SPEC row; the messages under a field are
the CLI's own (the design's validation). Tables (profile, pulleys, drives, brakes,
scenarios, ...) are DataTables with keys to add, delete, duplicate and reorder rows.
"""

from __future__ import annotations

import asyncio
import re
from typing import Any

from rich.text import Text
from textual import events, on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.message import Message
from textual.widget import Widget
from textual.widgets import DataTable, Input, Label, OptionList, Select, Static, TextArea
from textual.widgets.option_list import Option

from conveyor_calc.model.schema import BOOL, CHOICE, TEXT, FieldSpec
from conveyor_calc.workbook.layout import Block

from ..document import DesignDocument, default_text, editable_specs, groups, show_value


def field_help(block: Block, spec: FieldSpec, row: int | None = None) -> str:
    where = f"{block.path}[{row}].{spec.key}" if row is not None else f"{block.path}.{spec.key}"
    unit = f" ({spec.unit})" if spec.unit else ""
    shown = default_text(spec)  # an empty name's default '' read "empty = default ."
    default = f"; empty = default {shown}" if shown is not None else ""
    req = "required" if spec.required else "optional"
    return f"{where} — {spec.title}{unit}, {req}: expected {spec.expected()}{default}. {spec.help}".strip()


class DesignEdited(Message):
    """The document changed (a field, a row); the screen recomputes.

    ``typing``: a keystroke into a field; keystrokes into one field are one edit, so "what
    changed" compares with the results from before the first of them."""

    def __init__(self, focus_path: str = "", typing: bool = False) -> None:
        super().__init__()
        self.focus_path = focus_path
        self.typing = typing


class FieldFocused(Message):
    """A field got the focus: the next keystrokes start a new edit."""


class FieldHelp(Message):
    def __init__(self, text: str) -> None:
        super().__init__()
        self.text = text


def move_in_form(widget: Widget, delta: int) -> None:
    """Focus the field ``delta`` places from ``widget`` in the form's focus order, and stay put
    at either end: Down from a group's last field went to the tab bar at the top of the screen
    (and Up from the first to the group list, where the next Up changed the group shown).
    Tab and shift+Tab still leave the form; ctrl+g goes to the group list."""
    form = next((a for a in widget.ancestors if isinstance(a, Form)), None)
    if form is None:
        (widget.screen.focus_next if delta > 0 else widget.screen.focus_previous)()
        return
    chain = [w for w in widget.screen.focus_chain if form in w.ancestors]
    if widget not in chain:
        return
    i = chain.index(widget) + delta
    if 0 <= i < len(chain):
        chain[i].focus()


class FieldInput(Input):
    """One scalar field's input; knows its block and key. Up and Down move between fields."""

    BINDINGS = [Binding("down", "next_field", "Next field", show=False),
                Binding("up", "previous_field", "Previous field", show=False)]

    def __init__(self, block: Block, spec: FieldSpec, value: str, **kw: Any) -> None:
        super().__init__(value=value, compact=True, placeholder=_placeholder(spec), **kw)
        self.block, self.spec = block, spec

    def on_focus(self) -> None:
        self.post_message(FieldFocused())

    def action_next_field(self) -> None:
        move_in_form(self, 1)

    def action_previous_field(self) -> None:
        move_in_form(self, -1)


class FieldSelect(Select):
    """A choice or yes/no field. Up and Down move between fields, as in an input; Enter or
    Space opens the list."""

    BINDINGS = [Binding("enter,space", "show_overlay", "Choose", show=False),
                Binding("down", "next_field", "Next field", show=False),
                Binding("up", "previous_field", "Previous field", show=False)]

    def __init__(self, block: Block, spec: FieldSpec, value: Any, **kw: Any) -> None:
        options = [(c, c) for c in spec.choices] if spec.kind == CHOICE else [("true", "true"), ("false", "false")]
        allowed = {v for _, v in options}
        if isinstance(value, bool):
            value = "true" if value else "false"
        super().__init__(options, value=value if value in allowed else Select.NULL, compact=True,
                         allow_blank=True, prompt=_placeholder(spec) or "(not set)", **kw)
        self.block, self.spec = block, spec

    def action_next_field(self) -> None:
        move_in_form(self, 1)

    def action_previous_field(self) -> None:
        move_in_form(self, -1)


#: TextArea's keys a text field gives up to the screen: F6/F7 (tabs, not select line/all),
#: ctrl+z/ctrl+y (the design's undo, as in every other field), Up/Down (FieldText's own)
_SCREEN_KEYS = {"f6", "f7", "ctrl+z,super+z", "ctrl+y,super+y", "up", "down"}


class FieldText(TextArea, inherit_bindings=False):
    """A text field (description, comments, names): it wraps, so all of a long text can be
    read and edited at 80 columns (an input showed 25 columns of it). One paragraph, as the
    TOML string and the workbook cell are: Enter goes to the next field and a pasted line
    break becomes a space. Up on its first row and Down on its last move between fields, as
    in an input."""

    BINDINGS = [b for b in TextArea.BINDINGS if not (isinstance(b, Binding) and b.key in _SCREEN_KEYS)] + [
        Binding("up", "up_or_previous", "Previous field", show=False),
        Binding("down", "down_or_next", "Next field", show=False),
    ]

    def __init__(self, block: Block, spec: FieldSpec, value: str, **kw: Any) -> None:
        super().__init__(value, soft_wrap=True, compact=True, tab_behavior="focus", show_line_numbers=False,
                         highlight_cursor_line=False, placeholder=_placeholder(spec), **kw)
        self.block, self.spec = block, spec

    def on_focus(self) -> None:
        self.post_message(FieldFocused())

    def _on_key(self, event: events.Key) -> None:
        if event.key == "enter":  # no line break in a one-line value: on to the next field
            event.stop()
            event.prevent_default()
            move_in_form(self, 1)

    def _on_paste(self, event: events.Paste) -> None:
        one_line = re.sub(r"\s*[\r\n]+\s*", " ", event.text)
        if one_line != event.text:
            event.prevent_default()  # TextArea's own paste would keep the line breaks
            if not self.read_only:
                self.move_cursor(self.replace(one_line, *self.selection).end_location)

    def action_up_or_previous(self) -> None:
        if self.navigator.is_first_wrapped_line(self.cursor_location):
            move_in_form(self, -1)
        else:
            self.action_cursor_up()

    def action_down_or_next(self) -> None:
        if self.navigator.is_last_wrapped_line(self.cursor_location):
            move_in_form(self, 1)
        else:
            self.action_cursor_down()


def _placeholder(spec: FieldSpec) -> str:
    default = default_text(spec)
    if default is not None:
        return f"default {default}"
    return "required" if spec.required else ""


def _field_id(block: Block, spec: FieldSpec) -> str:
    return "f-" + f"{block.path}.{spec.key}".replace(".", "--")


class FieldRow(Vertical):
    """Label, value, unit; the problem (if any) under it."""

    def __init__(self, doc: DesignDocument, block: Block, spec: FieldSpec) -> None:
        super().__init__(classes="field-row")
        self.doc, self.block, self.spec = doc, block, spec
        self.path = f"{block.path}.{spec.key}"

    def compose(self) -> ComposeResult:
        value = self.doc.value(self.block.path, self.spec.key)
        text = self.spec.kind == TEXT
        with Horizontal(classes="field-line -text" if text else "field-line"):
            yield Label(self.spec.title, classes="field-label")
            # a field without a unit (names, text, choices) gets the unit's columns too
            cls = "field-value" if self.spec.unit else "field-value -wide"
            if text:  # the rest of the line, wrapped
                yield FieldText(self.block, self.spec, show_value(value), id=_field_id(self.block, self.spec),
                                classes="field-value -text")
            elif self.spec.kind in (CHOICE, BOOL):
                yield FieldSelect(self.block, self.spec, value, id=_field_id(self.block, self.spec), classes=cls)
            else:
                yield FieldInput(self.block, self.spec, show_value(value), id=_field_id(self.block, self.spec),
                                 classes=cls)
            if self.spec.unit:
                yield Label(self.spec.unit, classes="field-unit")
        yield Static("", classes="field-error")

    def refresh_value(self) -> None:
        value = self.doc.value(self.block.path, self.spec.key)
        w = self.query_one(".field-value")
        if isinstance(w, TextArea):
            text = show_value(value)
            if w.text != text:
                with w.prevent(TextArea.Changed):
                    w.load_text(text)
        elif isinstance(w, Input):
            text = show_value(value)
            if w.value != text:
                with w.prevent(Input.Changed):
                    w.value = text
        elif isinstance(w, Select):
            if isinstance(value, bool):
                value = "true" if value else "false"
            with w.prevent(Select.Changed):
                w.value = value if value in {v for _, v in w._options} else Select.NULL

    def on_mount(self) -> None:
        editor = _editor_of(self)
        if editor is not None:
            self.show_problem(editor.problem_text(self.path))

    def show_problem(self, text: str) -> None:
        errs = self.query(".field-error")
        if not errs:
            return
        err = errs.first(Static)
        err.update(text)
        err.display = bool(text)
        self.set_class(bool(text), "-invalid")


class DesignTable(DataTable):
    """A table block: one row per item, one column per field; Enter edits a cell."""

    BINDINGS = [
        Binding("enter", "edit_cell", "Edit", show=True),
        Binding("a", "add_row", "Add row", show=True),
        Binding("x,delete", "delete_row", "Delete row", show=True),
        Binding("c", "duplicate_row", "Duplicate", show=True),
        Binding("ctrl+up,[", "move_row(-1)", "Row up", show=False),
        Binding("ctrl+down,]", "move_row(1)", "Row down", show=False),
    ]

    class EditCell(Message):
        def __init__(self, table: "DesignTable", row: int, spec: FieldSpec) -> None:
            super().__init__()
            self.table, self.row, self.spec = table, row, spec

    def __init__(self, doc: DesignDocument, block: Block, **kw: Any) -> None:
        super().__init__(cursor_type="cell", zebra_stripes=True, **kw)
        self.doc, self.block = doc, block
        self.specs = editable_specs(block)
        self.bad: set[tuple[int, str]] = set()

    def on_mount(self) -> None:
        for s in self.specs:
            self.add_column(s.key, key=s.key)
        editor = _editor_of(self)
        if editor is not None:
            self.bad = editor.bad_cells(self.block.path)
        self.reload()

    def reload(self, keep: tuple[int, int] | None = None) -> None:
        row, col = keep if keep is not None else (self.cursor_row, self.cursor_column)
        self.clear()
        rows = self.doc.rows(self.block.path)
        for i, r in enumerate(rows):
            cells = []
            for s in self.specs:
                text = show_value(r.get(s.key))
                if (i, s.key) in self.bad:
                    cells.append(Text(text or "?", style="bold reverse"))
                else:
                    cells.append(Text(text, style="dim") if not text else text)
            self.add_row(*cells, label=str(i))
        self.show_row_labels = True
        if rows:
            self.move_cursor(row=min(row, len(rows) - 1), column=min(col, len(self.specs) - 1), animate=False)

    def on_focus(self) -> None:
        self._post_help()

    def on_data_table_cell_highlighted(self, event: DataTable.CellHighlighted) -> None:
        # Only the focused table speaks: a table mounted while the group list passes over its
        # group must not leave its help on the line under the form.
        if self.has_focus:
            self._post_help()

    def _post_help(self) -> None:
        if not self.specs:
            return
        col = min(self.cursor_column, len(self.specs) - 1)
        rows = self.doc.rows(self.block.path)
        row = self.cursor_row if rows else None
        tip = "  [Enter edit · a add · x delete · c duplicate · [ ] move]"
        self.post_message(FieldHelp(field_help(self.block, self.specs[col], row) + tip))

    def action_cursor_up(self) -> None:
        """Up on the first row goes to the field above, as from a text field's first line."""
        if self.cursor_row <= 0:
            move_in_form(self, -1)
        else:
            super().action_cursor_up()

    def action_cursor_down(self) -> None:
        if self.cursor_row >= self.row_count - 1:
            move_in_form(self, 1)
        else:
            super().action_cursor_down()

    def action_edit_cell(self) -> None:
        if not self.doc.rows(self.block.path):
            self.action_add_row()
            return
        self.post_message(self.EditCell(self, self.cursor_row, self.specs[self.cursor_column]))

    def _changed(self, row: int) -> None:
        self.reload((row, self.cursor_column))
        self.post_message(DesignEdited(self.block.path))

    def action_add_row(self) -> None:
        rows = self.doc.rows(self.block.path)
        at = self.doc.add_row(self.block.path, self.cursor_row if rows else None)
        self._changed(at)

    def action_delete_row(self) -> None:
        if self.doc.delete_row(self.block.path, self.cursor_row):
            self._changed(max(0, self.cursor_row - 1) if self.cursor_row >= len(self.doc.rows(self.block.path))
                          else self.cursor_row)

    def action_duplicate_row(self) -> None:
        at = self.doc.duplicate_row(self.block.path, self.cursor_row)
        if at is not None:
            self._changed(at)

    def action_move_row(self, delta: int) -> None:
        to = self.doc.move_row(self.block.path, self.cursor_row, delta)
        if to is not None:
            self._changed(to)


def _editor_of(widget: Widget) -> "Editor | None":
    for a in widget.ancestors:
        if isinstance(a, Editor):
            return a
    return None


class BlockView(Vertical):
    """One block of a group: its title, then its fields or its table."""

    def __init__(self, doc: DesignDocument, block: Block) -> None:
        super().__init__(classes="block")
        self.doc, self.block = doc, block

    def compose(self) -> ComposeResult:
        b = self.block
        yield Static(Text(b.title, style="bold"), classes="block-title")
        note = b.note
        if b.path == "standard.secondary":  # the template's switch is the presence of this table here
            note = "Any value here: the secondary resistances are taken from these inputs; all empty: by C"
        if note:
            yield Static(note, classes="block-note")
        if b.table:
            yield DesignTable(self.doc, b, id="t-" + b.path.replace(".", "--"), classes="design-table")
        else:
            for spec in editable_specs(b):
                yield FieldRow(self.doc, b, spec)


class Form(VerticalScroll):
    """The selected group's blocks. Not focusable itself: Tab from the group list goes
    straight to the first field (the fields scroll themselves into view)."""

    can_focus = False


class Editor(Widget):
    """The whole editor: groups, the selected group's blocks, the help line and the problems."""

    def __init__(self, doc: DesignDocument, **kw: Any) -> None:
        super().__init__(**kw)
        self.doc = doc
        self.group_index = 0
        self._shown = -1
        self._lock = asyncio.Lock()
        self.problems: list = []

    def compose(self) -> ComposeResult:
        with Horizontal(id="editor-body"):
            yield OptionList(*[Option(title, id=name) for name, title, _ in groups()], id="groups")
            yield Form(id="form")
        yield Static("", id="field-help")
        yield Static("", id="problems")

    async def on_mount(self) -> None:
        self.query_one("#groups", OptionList).highlighted = 0
        # the help line follows the focus wherever it goes (Tab to the tab bar kept the last
        # field's help under the form, as if that field still had the focus)
        self.watch(self.screen, "focused", self._focus_moved, init=False)
        await self.show_group(0)

    #: the line under the form while the group list has the focus
    GROUPS_HELP = "Up / Down: a group · Enter or Tab: its fields · ctrl+g: back to this list"

    def _focus_moved(self, focused: Widget | None) -> None:
        """The help of the focused field (or of the field whose list is open), the group list's
        keys, or nothing when the focus is outside the editor. A table says its own (per cell)."""
        if focused is None or self not in focused.ancestors:
            self._set_help("")
            return
        for w in focused.ancestors_with_self:
            if isinstance(w, (FieldInput, FieldSelect, FieldText)):
                self._set_help(field_help(w.block, w.spec))
                return
            if isinstance(w, DesignTable):
                return
        self._set_help(self.GROUPS_HELP if focused.id == "groups" else "")

    @on(OptionList.OptionHighlighted, "#groups")
    async def _group_highlighted(self, event: OptionList.OptionHighlighted) -> None:
        if event.option_index != self.group_index:
            await self.show_group(event.option_index)

    @on(OptionList.OptionSelected, "#groups")
    async def _group_selected(self, event: OptionList.OptionSelected) -> None:
        await self.show_group(event.option_index)
        first = self.query("#form Input, #form TextArea, #form Select, #form DataTable")
        if first:
            first.first().focus()

    async def show_group(self, index: int) -> None:
        """Show a group's blocks; quick arrow presses end on the last group asked for."""
        self.group_index = index
        async with self._lock:
            if self.group_index != index or self._shown == index:
                return
            form = self.query_one("#form", VerticalScroll)
            await form.remove_children()
            _, _, blocks = groups()[index]
            await form.mount_all([BlockView(self.doc, b) for b in blocks])
            form.scroll_home(animate=False)
            self._shown = index

    def select_group_of(self, path: str) -> None:
        """Show the group holding a field path (``belt.width_mm``, ``profile[2].chainage_m``)."""
        head = path.split("[")[0]
        for i, (_, _, blocks) in enumerate(groups()):
            if any(head == b.path or head.startswith(b.path + ".") for b in blocks):
                self.query_one("#groups", OptionList).highlighted = i
                return

    def refresh_values(self) -> None:
        """After undo/redo: every widget shows the document's value again."""
        for row in self.query(FieldRow):
            row.refresh_value()
        for t in self.query(DesignTable):
            t.reload()

    # -- edits ------------------------------------------------------------------------------------
    def _typed(self, w, text: str) -> None:
        """A keystroke in a field: into the document (one undo step per run of typing)."""
        if self.doc.set_text(w.block.path, w.spec.key, text, coalesce=True):
            self.post_message(DesignEdited(f"{w.block.path}.{w.spec.key}", typing=True))

    @on(Input.Changed, "FieldInput")
    def _input_changed(self, event: Input.Changed) -> None:
        assert isinstance(event.input, FieldInput)
        self._typed(event.input, event.value)

    @on(TextArea.Changed, "FieldText")
    def _text_changed(self, event: TextArea.Changed) -> None:
        assert isinstance(event.text_area, FieldText)
        self._typed(event.text_area, event.text_area.text)

    @on(Select.Changed, "FieldSelect")
    def _select_changed(self, event: Select.Changed) -> None:
        w = event.select
        assert isinstance(w, FieldSelect)
        value = None if event.value is Select.NULL else event.value
        if w.spec.kind == BOOL and value is not None:
            value = value == "true"
        if self.doc.set_value(w.block.path, w.spec.key, value):
            self.post_message(DesignEdited(f"{w.block.path}.{w.spec.key}"))

    @on(FieldHelp)
    def _help(self, event: FieldHelp) -> None:
        event.stop()
        self._set_help(event.text)

    def _set_help(self, text: str) -> None:
        self.query_one("#field-help", Static).update(Text(text))
        # a longer help takes rows from the form: keep the field it is about in sight
        focused = self.app.focused
        if focused is not None and self in focused.ancestors:
            self.call_after_refresh(focused.scroll_visible, animate=False)

    # -- problems ---------------------------------------------------------------------------------
    def problem_text(self, path: str) -> str:
        return "; ".join(f"found {p.found}, expected {p.expected}" for p in self.problems if p.path == path)

    def bad_cells(self, block_path: str) -> set[tuple[int, str]]:
        bad = set()
        for p in self.problems:
            m = re.match(re.escape(block_path) + r"\[(\d+)\]\.(\w+)$", p.path)
            if m:
                bad.add((int(m.group(1)), m.group(2)))
        return bad

    def show_problems(self, problems: list) -> None:
        self.problems = list(problems)
        for row in self.query(FieldRow):
            row.show_problem(self.problem_text(row.path))
        for t in self.query(DesignTable):
            bad = self.bad_cells(t.block.path)
            if bad != t.bad:
                t.bad = bad
                t.reload()
        box = self.query_one("#problems", Static)
        if not problems:
            box.update(Text("✓ the design is valid", style="green"))
            box.set_class(False, "-bad")
            return
        n = len(problems)
        p = problems[0]
        where = self.doc.where(p.path)
        more = f" (+{n - 1} more: F5 Checks lists them all)" if n > 1 else ""
        lines = [f"✗ {n} problem{'s' if n != 1 else ''}{more}: {p}" + (f"  [{where}]" if where else "")]
        box.update(Text("\n".join(lines), style="bold red"))
        box.set_class(True, "-bad")
