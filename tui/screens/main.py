"""The main screen: the verdict bar, then tabs for the editor and the results."""

from __future__ import annotations

import copy
import traceback
from pathlib import Path
from time import perf_counter
from typing import Any

from rich.console import Group
from rich.text import Text
from textual import events, on, work
from textual.app import ComposeResult
from textual.binding import Binding
from textual.message import Message
from textual.containers import VerticalScroll
from textual.screen import Screen
from textual.widgets import Footer, Header, Static, TabbedContent, TabPane, Tabs
from textual.worker import get_current_worker

from conveyor_calc.model import DesignError
from conveyor_calc.verdict import verdict

from .. import compute
from ..document import DesignDocument, validate_mapping
from ..widgets.editor import DesignEdited, DesignTable, Editor, FieldFocused, field_help
from ..widgets.results import (
    ChecksTable, TensionsTable, VerdictBar, failing_lines, methods_renderable, summary_renderable,
    warnings_renderable,
)
from ..widgets.tension_plot import TensionPlot
from .dialogs import ConfirmScreen, EditCellScreen, ExportScreen, MessageScreen, PathScreen

DEBOUNCE_S = 0.15
TABS = ("design", "results", "checks", "tensions", "plot")


def dynamics_screen_class() -> Any:
    """The dynamic-runs screen, or None while it is not part of this build."""
    try:
        from .dynamics import DynamicsScreen
    except ImportError:
        return None
    return DynamicsScreen


def changed_line(items: list[str], width: int, keep: int = 1) -> str:
    """The status line's "changed: a; b; +3 more (F4)" with as many items as fit in ``width``
    columns, so the count of the rest is not the part cut off (at 80 columns it was). The
    first ``keep`` items show whatever the width (a check that flipped and the first key
    result: those matter more than the count)."""
    if not items:
        return ""
    shown: list[str] = []
    for i, item in enumerate(items):
        rest = len(items) - i - 1
        line = "changed: " + "; ".join(shown + [item]) + (f"; +{rest} more (F4)" if rest else "")
        if len(shown) >= keep and len(line) > width:
            break
        shown.append(item)
    rest = len(items) - len(shown)
    return "changed: " + "; ".join(shown) + (f"; +{rest} more (F4)" if rest else "")


def tab_label(key: str, name: str) -> str:
    """A tab's title with its key in front, dimmed ("F4 Results"): at 80 columns the footer has
    no room for F3-F7, and a new user had no way to learn them but the help."""
    return f"[dim]{key}[/dim] {name}"


class MainScreen(Screen):
    BINDINGS = [
        Binding("ctrl+s", "save", "Save"),
        Binding("f2", "save_as", "Save as"),
        Binding("f8", "export", "Export", show=False),
        Binding("ctrl+z", "undo", "Undo"),
        Binding("ctrl+y", "redo", "Redo", show=False),
        Binding("ctrl+r", "dynamics", "Dynamics"),
        Binding("ctrl+t", "toggle_methods", "All methods", show=False),  # (the status line says so)
        Binding("ctrl+o", "open", "Open", show=False),
        Binding("ctrl+g", "groups", "Groups", show=False),
        Binding("l", "next_load_case", "Load case", show=False),
        Binding("f3", "tab('design')", "Design tab", show=False),
        Binding("f4", "tab('results')", "Results tab", show=False),
        Binding("f5", "tab('checks')", "Checks tab", show=False),
        Binding("f6", "tab('tensions')", "Tensions tab", show=False),
        Binding("f7", "tab('plot')", "Plot tab", show=False),
    ]

    def __init__(self, doc: DesignDocument) -> None:
        super().__init__()
        self.doc = doc
        self.design: Any = None  # the last valid design
        self.result: Any = None  # its static result
        self.validation: Any = None
        self.all_methods = False
        self.methods_load_case = "full"
        self.dynamic_results: dict[str, Any] | None = None
        self.dynamic_cancelled: tuple[str, ...] = ()
        self.dynamic_stale = False
        self.elapsed_ms: float | None = None
        self.computing = False
        self.runs = 0  # completed static runs (tests and the benchmark wait on it)
        self._timer: Any = None
        self._generation = 0  # the newest run started; only its result is shown
        self._baseline: Any = None  # the result before the current edit
        self._typing_path: str | None = None
        self._changes: list = []
        self._flips: list = []
        self._design_focus: Any = None  # the editor's widget that had the focus last

    # -- layout -------------------------------------------------------------------------------------
    def compose(self) -> ComposeResult:  # the tabs carry their keys: the footer has no room for F3-F7
        yield Header()
        yield VerdictBar("… computing", id="verdict")
        with TabbedContent(initial="design", id="tabs"):
            with TabPane(tab_label("F3", "Design"), id="design"):
                yield Editor(self.doc, id="editor")
            with TabPane(tab_label("F4", "Results"), id="results"):
                with VerticalScroll(id="results-scroll"):
                    yield Static("", id="summary")
                    yield Static("", id="failing")
                    yield Static("", id="methods")
                    yield Static("", id="warnings")
            with TabPane(tab_label("F5", "Checks"), id="checks"):
                yield ChecksTable(id="checks-table")
            with TabPane(tab_label("F6", "Tensions"), id="tensions"):
                yield TensionsTable(id="tensions-table")
            with TabPane(tab_label("F7", "Plot"), id="plot"):
                yield TensionPlot(id="tension-plot")
        yield Static("", id="status")
        yield Footer()

    def on_mount(self) -> None:
        self._title()
        self.query_one("#groups").focus()
        self.schedule(0.0)

    def action_groups(self) -> None:
        self.action_tab("design")
        self.query_one("#groups").focus()

    def _title(self) -> None:
        self.app.sub_title = self.doc.name + (" •" if self.doc.dirty else "")
        self.title = "conveyor_calc"

    #: what takes the focus when a tab opens (so the keys act on what is shown)
    TAB_FOCUS = {"design": "#groups", "results": "#results-scroll", "checks": "#checks-table",
                 "tensions": "#tensions-table", "plot": "#tension-plot"}

    def action_tab(self, name: str) -> None:
        self.query_one(TabbedContent).active = name
        self._focus_tab(name)

    def _focus_tab(self, name: str) -> None:
        """Focus what the tab shows; back on the Design tab, the field last edited (F4 to look
        at the results and F3 back put the focus on the group list, far from that field)."""
        last = self._design_focus
        if name == "design" and last is not None and last.is_attached and last.display:
            last.focus()
        else:
            self.query_one(self.TAB_FOCUS[name]).focus()

    def on_descendant_focus(self, event: events.DescendantFocus) -> None:
        if any(a.id == "editor" for a in event.widget.ancestors):
            self._design_focus = event.widget

    @on(TabbedContent.TabActivated)
    def _tab_activated(self, event: TabbedContent.TabActivated) -> None:
        name = event.pane.id or ""
        focused = self.app.focused
        pane = event.pane
        if name in self.TAB_FOCUS and (focused is None or pane not in focused.ancestors_with_self):
            if not isinstance(focused, Tabs):
                self._focus_tab(name)

    # -- edits -> recompute ----------------------------------------------------------------------------
    @on(FieldFocused)
    def _field_focused(self, event: FieldFocused) -> None:
        self._typing_path = None

    @on(DesignEdited)
    def _edited(self, event: DesignEdited) -> None:
        event.stop()
        if not (event.typing and event.focus_path == self._typing_path):
            self._baseline = self.result  # "what changed" is against the results before this edit
        self._typing_path = event.focus_path if event.typing else None
        self._title()
        if self.dynamic_results:
            self.dynamic_stale = True
        self.schedule()

    def schedule(self, delay: float = DEBOUNCE_S) -> None:
        """Recompute a moment after the last edit (debounced); a newer run replaces an older one."""
        if self._timer is not None:
            self._timer.stop()
        self.computing = True
        self._status("computing…")
        self._timer = self.set_timer(max(delay, 0.001), self._start_compute)

    def _start_compute(self) -> None:
        self._timer = None
        self._generation += 1
        self._compute(copy.deepcopy(self.doc.mapping), self.all_methods, self._generation)

    @work(thread=True, exclusive=True, group="static")
    def _compute(self, mapping: dict, all_methods: bool, generation: int) -> None:
        worker = get_current_worker()
        t0 = perf_counter()
        v = validate_mapping(mapping)
        result, error = None, None
        if v.ok:
            try:
                result = compute.run(v.design, all_methods)
            except DesignError as exc:
                v.problems = list(exc.problems)
            except Exception:  # an internal failure: shown, never a crash of the screen
                error = traceback.format_exc()
        elapsed = (perf_counter() - t0) * 1e3
        if not worker.is_cancelled:
            self.app.call_from_thread(self._apply, v, result, error, elapsed, generation)

    def _apply(self, v: Any, result: Any, error: str | None, elapsed_ms: float, generation: int) -> None:
        if generation != self._generation:  # a newer run has started: this one is out of date
            return
        self.computing = self._timer is not None
        self.validation = v
        editor = self.query_one(Editor)
        editor.show_problems(v.problems)
        if error:
            self.app.push_screen(MessageScreen("Internal error (please report it with the design file)", error))
        if result is not None:
            prev = self._baseline if self._baseline is not None else self.result
            prev_checks = list(verdict(prev, self.dynamic_results).checks) if prev is not None else []
            self.design, self.result, self.elapsed_ms = v.design, result, elapsed_ms
            self._changes = compute.what_changed(prev, result)
            self._flips = compute.check_flips(prev_checks, list(verdict(result, self.dynamic_results).checks))
        self.runs += 1
        self.refresh_results()

    def refresh_results(self) -> None:
        """Every result view from the current state (static result, dynamic results, problems)."""
        problems = len(self.validation.problems) if self.validation is not None else 0
        bar = self.query_one(VerdictBar)
        if self.result is None:
            bar.show(None, problems, computing=self.computing)
            self.query_one(ChecksTable).show(None, [], self.validation.problems if self.validation else [])
            self._status("fix the problems on the Design tab to see results" if problems else "")
            return
        v = verdict(self.result, self.dynamic_results, [s.name for s in self.design.scenarios])
        bar.show(v, problems, self.dynamic_stale, len(self.dynamic_results or {}))
        note = compute.all_methods_label(self.result, self.all_methods).replace("press m", "press ctrl+t")
        self.query_one("#summary", Static).update(
            summary_renderable(self.result, self._changes, self._flips, note, self.elapsed_ms))
        self.query_one("#failing", Static).update(
            Group(Text("Failing checks (they decide the verdict):", style="bold"), failing_lines(v))
            if v.failing else Text("✓ every check that decides the verdict passes", style="green") if v.complete
            else Text(f"every check run passes; not run yet: {', '.join(v.not_run)} (ctrl+r runs the dynamics, "
                      "whose checks count in the verdict)", style="yellow"))
        self.query_one("#methods", Static).update(methods_renderable(self.result, self.methods_load_case))
        self.query_one("#warnings", Static).update(warnings_renderable(self.result, self.dynamic_cancelled))
        self.query_one(ChecksTable).show(v, list(self.result.checks) + list(self.result.design_checks),
                                         self.validation.problems if self.validation else [])
        self.query_one(TensionsTable).show(self.result)
        self.query_one(TensionPlot).show(self.result)
        if self.computing:
            self._status("computing…")
        elif self._changes or self._flips:
            width = self.query_one("#status").content_region.width or 78
            keep = 2 if self._flips and self._changes else 1
            line = ""
            # the flip and the first change in full, else the change by its percent, else the two
            # without the count of the rest (F4 lists them), else the flip alone: the two in full
            # ran off the line at 100 columns, the count with them
            for short, k, counted in ((False, keep, True), (True, keep, True), (True, keep, False), (True, 1, True)):
                changes = [c.short_text() if short else c.text() for c in self._changes]
                items = self._flips[:1] + changes[:1] + self._flips[1:2] + changes[1:]
                line = changed_line(items if counted else items[:k], width, keep=k)
                if len(line) <= width:
                    break
            self._status(line)
        else:
            note = note.replace("; press ctrl+t to add", "; ctrl+t adds")
            self._status(f"{self.elapsed_ms:.0f} ms · {note}" if self.elapsed_ms is not None else note)

    def _status(self, text: str) -> None:
        self.query_one("#status", Static).update(Text(text))

    # -- table cells ---------------------------------------------------------------------------------------
    @on(DesignTable.EditCell)
    def _edit_cell(self, event: DesignTable.EditCell) -> None:
        table, row, spec = event.table, event.row, event.spec
        where = f"{table.block.path}[{row}].{spec.key}"
        from ..document import show_value
        value = show_value(self.doc.value(table.block.path, spec.key, row))

        def done(text: str | None) -> None:
            if text is None:
                return
            if self.doc.set_text(table.block.path, spec.key, text, row=row):
                table.reload()
                self.post_message(DesignEdited(where))
            table.focus()

        self.app.push_screen(EditCellScreen(where, spec, value, field_help(table.block, spec, row)), done)

    # -- undo / redo ------------------------------------------------------------------------------------------
    def action_undo(self) -> None:
        if self.doc.undo():
            self.query_one(Editor).refresh_values()
            self.post_message(DesignEdited())
        else:
            self.notify("nothing to undo")

    def action_redo(self) -> None:
        if self.doc.redo():
            self.query_one(Editor).refresh_values()
            self.post_message(DesignEdited())
        else:
            self.notify("nothing to redo")

    def action_next_load_case(self) -> None:
        """The methods-side-by-side table shows the next load case."""
        if self.result is None:
            return
        cases = list(self.result.load_cases)
        i = cases.index(self.methods_load_case) if self.methods_load_case in cases else -1
        self.methods_load_case = cases[(i + 1) % len(cases)]
        self.refresh_results()

    def action_toggle_methods(self) -> None:
        self.all_methods = not self.all_methods
        self.notify("all methods side by side on every edit" if self.all_methods
                    else "governing method and ISO 5048 on every edit (ctrl+t: all methods)")
        self.schedule(0.0)

    def action_open(self) -> None:
        self.app.action_start()

    # -- dynamics ----------------------------------------------------------------------------------------------
    def action_dynamics(self) -> None:
        cls = dynamics_screen_class()
        if cls is None:
            self.notify("Dynamic runs: not available yet in this build (the dynamics screen is still being "
                        "built). `conveyor run` runs the scenarios meanwhile.", severity="warning", timeout=6)
            return
        if self.result is None or self.design is None or (self.validation and self.validation.problems):
            self.notify("Dynamic runs need a valid design: fix the problems first", severity="error")
            return
        if not self.design.scenarios:
            self.notify("This design has no [[scenarios]]: add one in the Dynamic analysis group", severity="warning")
            return
        self.app.push_screen(cls(self.design, self.result, results=self.dynamic_results))

    def dynamic_finished(self, results: dict[str, Any], cancelled: tuple[str, ...]) -> None:
        merged = dict(self.dynamic_results or {}) if not self.dynamic_stale else {}
        merged.update(results or {})
        for name in cancelled:
            merged.pop(name, None)
        self.dynamic_results = merged or None
        self.dynamic_cancelled = tuple(cancelled)
        self.dynamic_stale = False
        self.refresh_results()

    # -- saving --------------------------------------------------------------------------------------------------
    def _need_valid(self, what: str) -> bool:
        if self.validation is None or self.validation.problems or self.design is None:
            self.app.cancel_after_save()
            n = len(self.validation.problems) if self.validation else 0
            self.app.push_screen(MessageScreen(f"Cannot {what}", f"The design has {n} problem(s); fix them first "
                                               "(the Design tab and the Checks tab list them). A TOML file can be "
                                               "saved with problems in it."))
            return False
        return True

    def action_save(self) -> None:
        if self.doc.path is not None and self.doc.kind == "toml":
            self._save_toml(self.doc.path)
        elif self.doc.path is not None and self.doc.kind == "xlsx":
            self._save_workbook(self.doc.path)
        else:
            self.action_save_as()

    def _suggest(self, suffix: str) -> str:
        """A default path: the design's own when the type matches, else its name with ``suffix``."""
        base = self.doc.path or Path.cwd() / "new_design.toml"
        return str(base if base.suffix.lower() == suffix else base.with_suffix(suffix))

    def action_save_as(self) -> None:
        def done(path: str | None) -> None:
            if not path:
                self.app.cancel_after_save()
                return
            p = Path(path).expanduser()
            if p.suffix.lower() == ".toml":
                self._save_toml(p)
            elif p.suffix.lower() in (".xlsx", ".xlsm"):
                self._save_workbook(p)
            else:
                self.app.cancel_after_save()
                self.notify(f"{p.name}: expected a .toml, .xlsx or .xlsm file name", severity="error")
        default = self._suggest(".xlsx" if self.doc.kind == "xlsx" else ".toml")
        self.app.push_screen(PathScreen("Save as (.toml or .xlsx)", default,
                                        "A .toml keeps the file's comments; an .xlsx gets the inputs and the result "
                                        "sheets. Enter: save · Escape: cancel"), done)

    def _save_toml(self, path: Path) -> None:
        from .. import saving
        try:
            saving.save_toml(self.doc, path)
        except (OSError, DesignError) as exc:
            self.app.cancel_after_save()
            self.app.push_screen(MessageScreen("Save failed", str(exc)))
            return
        saving.reopen_after_save(self.doc, path)
        self._saved(path)

    def _saved(self, path: Path) -> None:
        from ..recent import add_recent
        add_recent(path)
        self._title()
        self.notify(f"saved {path}")
        self.app.post_message(Saved(path))

    def _save_workbook(self, out: Path) -> None:
        if not self._need_valid("save to a workbook"):
            return
        self.notify(f"saving {out.name}…")
        self._write_workbook(Path(out), self.design, copy.deepcopy(self.dynamic_results))

    @work(thread=True, exclusive=True, group="save")
    def _write_workbook(self, out: Path, design: Any, dynamic: Any) -> None:
        from .. import saving
        try:
            full = compute.run(design, True)
            saving.save_workbook(self.doc, out, design, full, dynamic)
            read = saving.read_back(out)
        except DesignError as exc:
            self.app.call_from_thread(self._save_refused, out, exc.render())
            return
        except OSError as exc:
            self.app.call_from_thread(self._save_refused, out, str(exc))
            return
        self.app.call_from_thread(self._workbook_saved, out, read)

    def _workbook_saved(self, out: Path, read: Any) -> None:
        from .. import saving
        saving.reopen_after_save(self.doc, out, read)
        self._saved(out)

    def _save_refused(self, out: Path, text: str) -> None:
        self.app.cancel_after_save()
        def done(choice: str | None) -> None:
            if choice == "save_as":
                self.action_save_as()
        self.app.push_screen(ConfirmScreen(f"Not saved: {out.name}", text,
                                           [("save_as", "Save as…", "primary"), ("cancel", "Cancel", "default")]),
                             done)

    def action_export(self) -> None:
        def chosen(what: str | None) -> None:
            if what == "toml":
                self.app.push_screen(PathScreen("Export TOML", self._suggest(".toml")),
                                     lambda p: p and self._export("toml", Path(p).expanduser()))
            elif what == "json":
                self.app.push_screen(PathScreen("Export the JSON summary", self._suggest(".json")),
                                     lambda p: p and self._export("json", Path(p).expanduser()))
            elif what == "plots":
                base = (self.doc.path.parent if self.doc.path else Path.cwd()) / "plots"
                self.app.push_screen(PathScreen("Export PNG plots into the folder", str(base)),
                                     lambda p: p and self._export("plots", Path(p).expanduser()))
        self.app.push_screen(ExportScreen(), chosen)

    def _export(self, what: str, path: Path) -> None:
        from .. import saving
        if what == "toml":
            try:
                saving.save_toml(self.doc, path)
            except OSError as exc:
                self.app.push_screen(MessageScreen("Export failed", str(exc)))
                return
            self.notify(f"wrote {path}")
            return
        if not self._need_valid(f"export the {what}"):
            return
        self._export_worker(what, path, self.design, copy.deepcopy(self.dynamic_results))

    @work(thread=True, exclusive=True, group="export")
    def _export_worker(self, what: str, path: Path, design: Any, dynamic: Any) -> None:
        from .. import saving
        try:
            full = compute.run(design, True)
            if what == "json":
                saving.export_json(path, full, dynamic)
                msg = f"wrote {path}"
            else:
                path.mkdir(parents=True, exist_ok=True)
                written = saving.export_plots(path, design, full, dynamic)
                msg = f"wrote {len(written)} plot(s) into {path}"
        except (OSError, DesignError) as exc:
            self.app.call_from_thread(self.app.push_screen, MessageScreen("Export failed", str(exc)))
            return
        self.app.call_from_thread(self.notify, msg)


class Saved(Message):
    """Posted to the app after a successful save (tests wait on it)."""

    def __init__(self, path: Path) -> None:
        super().__init__()
        self.path = path
