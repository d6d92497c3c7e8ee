"""Small modal dialogs: every one closes with Escape."""

from __future__ import annotations

from rich.console import Group
from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Button, Input, Label, Markdown, Static

from conveyor_calc.model.schema import FieldSpec

from ..document import empty_means, parse_text


class Dialog(ModalScreen):
    BINDINGS = [Binding("escape", "dismiss_none", "Close", show=True)]

    def action_dismiss_none(self) -> None:
        self.dismiss(None)


ARROWS_MOVE_FOCUS = [Binding("down,right", "app.focus_next", "Next", show=False),
                     Binding("up,left", "app.focus_previous", "Previous", show=False)]


class ConfirmScreen(Dialog):
    """A question with buttons; dismisses with the chosen button's id (None on Escape).
    The arrows move between the buttons (keyboard-first: no Tab hunting)."""

    BINDINGS = ARROWS_MOVE_FOCUS

    def __init__(self, title: str, text: str, buttons: list[tuple[str, str, str]]) -> None:
        super().__init__()
        self.title_text, self.text, self.buttons = title, text, buttons

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Label(Text(self.title_text, style="bold"), classes="dialog-title")
            yield Static(self.text, classes="dialog-text")
            with Horizontal(classes="dialog-buttons"):
                for ident, label, variant in self.buttons:
                    yield Button(label, id=ident, variant=variant, compact=True)

    def on_mount(self) -> None:
        self.query(Button).first().focus()

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.dismiss(event.button.id)


class EditCellScreen(Dialog):
    """Edit one table cell: the field's unit and help, the value typed checked as you type."""

    BINDINGS = [Binding("escape", "dismiss_none", "Cancel", show=True)]

    def __init__(self, where: str, spec: FieldSpec, value: str, help_text: str) -> None:
        super().__init__()
        self.where, self.spec, self.value, self.help_text = where, spec, value, help_text

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            unit = f" ({self.spec.unit})" if self.spec.unit else ""
            yield Label(Text(f"{self.where}: {self.spec.title}{unit}", style="bold"), classes="dialog-title")
            yield Static(self.help_text, classes="dialog-text")
            yield Input(self.value, id="cell-input", placeholder=self.spec.expected())
            yield Static("", id="cell-msg")
            # from the field's SPEC row: a required field has no default to fall back on
            yield Static(f"Enter: keep · Escape: cancel · {empty_means(self.spec)}", id="cell-hint", classes="dim")

    def on_mount(self) -> None:
        self.query_one(Input).focus()
        self._check(self.value)

    def on_input_changed(self, event: Input.Changed) -> None:
        self._check(event.value)

    def _check(self, text: str) -> None:
        value = parse_text(self.spec, text)
        msg = ""
        if value is None:
            msg = "required: " + self.spec.expected() if self.spec.required else ""
        else:
            _, err = self.spec.parse(value)
            if err:
                shown = repr(value) if isinstance(value, str) else f"{value:g}" if isinstance(value, float) else value
                msg = f"found {shown}, {err}"
        self.query_one("#cell-msg", Static).update(Text(msg, style="bold red") if msg else Text("ok", style="green"))

    def on_input_submitted(self, event: Input.Submitted) -> None:
        self.dismiss(event.value)


class MessageScreen(Dialog):
    def __init__(self, title: str, text: str) -> None:
        super().__init__()
        self.title_text, self.text = title, text

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Label(Text(self.title_text, style="bold"), classes="dialog-title")
            with VerticalScroll(classes="dialog-scroll"):
                yield Static(self.text)
            yield Button("OK", id="ok", compact=True)

    def on_mount(self) -> None:
        self.query_one(Button).focus()

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.dismiss(None)


#: The help screen's keys: two columns of (section, rows of (keys, what they do)). One row a
#: key and no rule between rows, so an 80x24 terminal shows every key on the first page (a
#: Markdown table showed six a page). ``tests/tui_app/test_qa.py`` checks that every binding of
#: the app, the main screen, the tables and the dynamics screen is listed and in sight.
HELP_KEYS = (
    (
        ("Everywhere", (
            ("F1, ?", "this help"),
            ("ctrl+p", "palette: actions, theme"),
            ("ctrl+s", "save"),
            ("F2", "save as .toml or .xlsx"),
            ("F8", "export TOML, JSON, PNG"),
            ("ctrl+z", "undo"),
            ("ctrl+y", "redo"),
            ("ctrl+r", "dynamic runs"),
            ("ctrl+t", "all methods on each edit"),
            ("ctrl+o", "open another design"),
            ("ctrl+q", "quit (asks if unsaved)"),
            ("Escape", "close a dialog, go back"),
        )),
        ("Tabs", (
            ("F3", "Design: the editor"),
            ("F4", "Results, what changed"),
            ("F5", "Checks, failing first"),
            ("F6", "Tensions per station"),
            ("F7", "Plot along the belt"),
            ("l", "Results: next load case"),
            ("+ -, arrows", "a plot: zoom, pan"),
        )),
    ),
    (
        ("Editor", (
            ("ctrl+g", "the group list"),
            ("Tab, Down", "next field"),
            ("shift+Tab, Up", "previous field"),
            ("Enter", "open a choice list"),
        )),
        ("In a table", (
            ("Enter", "edit the cell"),
            ("a", "add a row"),
            ("x, Delete", "delete the row"),
            ("c", "duplicate the row"),
            ("[, ]", "move the row up, down"),
        )),
        ("Dynamic runs (ctrl+r)", (
            ("space", "select a scenario"),
            ("r", "run the selected ones"),
            ("c", "cancel the run"),
            ("a", "select all, none"),
            ("s", "the station list"),
            ("1 … 7", "tabs Tension … Checks"),
            ("f", "Drive: force or slip"),
            ("w", "plots: the event, whole run"),
        )),
    ),
)

HELP_NOTES = """\
**Editing**: every change is checked as you type with the same messages as
`conveyor check`; the static design is recomputed in the background a moment after you stop
typing. The *Results* tab shows the key numbers of the governing method per load case and
**what changed** since the previous run (e.g. `Effective tension [full] +3.2 %`). The bar
under the title is the **verdict** of the whole design: every check of the governing method,
the design checks and every dynamic scenario's checks.

**Saving**: a TOML file keeps its comments; a workbook gets its inputs and fresh result
sheets. A `•` after the file name in the title means unsaved changes.
"""


def help_column(sections) -> Group:
    """One column of the help's keys: a bold heading, then a key a line (the key cells of a
    column one width, so the actions line up under each other)."""
    parts = []
    key_width = max(len(keys) for _, rows in sections for keys, _ in rows)
    for title, rows in sections:
        parts.append(Text(title, style="bold underline"))
        table = Table(box=None, show_header=False, padding=(0, 1, 0, 0), expand=True)
        table.add_column("key", style="bold", no_wrap=True, width=key_width)
        table.add_column("what", ratio=1)
        for keys, what in rows:
            table.add_row(keys, what)
        parts.append(table)
    return Group(*parts)


class HelpScreen(Dialog):
    BINDINGS = [Binding("escape,f1,question_mark,q", "dismiss_none", "Close", show=True)]

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog help") as box:
            # in the border: the keys get every row inside it
            box.border_title = "Keys · every action is also in the palette (ctrl+p) · Escape closes"
            with VerticalScroll(id="help-scroll"):
                with Horizontal(id="help-keys"):
                    for column in HELP_KEYS:
                        yield Static(help_column(column), classes="help-column")
                yield Markdown(HELP_NOTES, id="help-notes")
                yield Button("Close (Escape)", id="close", compact=True)

    def on_mount(self) -> None:
        self.query_one("#help-scroll").focus()  # arrows and PageUp/PageDown scroll it

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.dismiss(None)


class ExportScreen(Dialog):
    """What to export; dismisses with "toml", "json", "plots" or None. Up/Down choose."""

    BINDINGS = ARROWS_MOVE_FOCUS

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Label(Text("Export", style="bold"), classes="dialog-title")
            yield Button("TOML design (comments kept)", id="toml", compact=True)
            yield Button("JSON summary", id="json", compact=True)
            yield Button("PNG plots (folder)", id="plots", compact=True)
            yield Static("Escape: cancel", classes="dim")

    def on_mount(self) -> None:
        self.query(Button).first().focus()

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.dismiss(event.button.id)


class PathScreen(Dialog):
    """Ask for a file or folder path (typed; Tab completion is the shell's job, not ours)."""

    def __init__(self, title: str, default: str, hint: str = "") -> None:
        super().__init__()
        self.title_text, self.default, self.hint = title, default, hint

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Label(Text(self.title_text, style="bold"), classes="dialog-title")
            yield Input(self.default, id="path-input")
            yield Static(self.hint or "Enter: OK · Escape: cancel", classes="dim")

    def on_mount(self) -> None:
        self.query_one(Input).focus()

    def on_input_submitted(self, event: Input.Submitted) -> None:
        self.dismiss(event.value.strip() or None)

