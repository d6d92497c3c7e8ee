"""Result views: the verdict bar, the summary with "what changed", methods side by side,
checks, tensions per station and load case, warnings, and the tension plot."""

from __future__ import annotations

from typing import Any

from rich.console import Group
from rich.table import Table
from rich.text import Text
from textual.widgets import DataTable, Static

from conveyor_calc.static.results import key_results
from conveyor_calc.verdict import Verdict, describe

from ..compute import SUMMARY_RESULTS, Change
from .checks import (
    failing_summary, name_cell, rest_width, split_rule, value_rule_cell, value_rule_width,
)

LOAD_CASE_SHORT = {"full": "full", "empty": "empty", "inclines_loaded": "inclines", "declines_loaded": "declines"}


class VerdictBar(Static):
    """The verdict of the whole design, static and dynamic, where nobody can miss it.

    Three lines at most (at 80x24 the bar must leave the screen to the form): the text is
    fitted to the bar's width, the failing check's name, value and rule first; every failing
    check in full is the bar's tooltip and on the Checks tab (a click on the bar opens it)."""

    LINES = 3

    def __init__(self, *args: Any, **kw: Any) -> None:
        super().__init__(*args, **kw)
        self._shown: tuple | None = None
        self._width = 0

    def show(self, v: Verdict | None, problems: int = 0, stale_dynamic: bool = False,
             dynamic_count: int = 0, computing: bool = False) -> None:
        self._shown = (v, problems, stale_dynamic, dynamic_count, computing)
        self.remove_class("-pass", "-fail", "-invalid", "-incomplete")
        self.tooltip = None
        if v is None:
            if problems:
                self.add_class("-invalid")
                self.update(Text(f"✗ INVALID DESIGN: {problems} problem{'s' if problems != 1 else ''} "
                                 "(see the Design tab); no results", style="bold"))
            else:
                self.update("… computing" if computing else "no results yet")
            return
        self.add_class(("-pass" if v.complete else "-incomplete") if v.passed else "-fail")
        width = self._width = self.content_region.width or max(self.app.size.width - 2, 20)
        # the input problems first: "these results are not of what you typed" must never be cut off
        prefix = f"{problems} input problem{'s' if problems != 1 else ''}: results of the last valid design · " \
            if problems else ""
        scenarios = f"{dynamic_count} scenario{'s' if dynamic_count != 1 else ''}"
        if v.passed and not v.complete:
            # not a pass yet: the dynamic checks count in the verdict and have not been run
            n = len(v.not_run)
            head = f"… NOT YET A VERDICT: the {v.count} static checks pass"
            tails = (f"; {n} dynamic scenario{'s' if n != 1 else ''} not run ({', '.join(v.not_run)}): "
                     "ctrl+r runs them", f"; {n} dynamic scenario{'s' if n != 1 else ''} not run: ctrl+r",
                     "; dynamics not run: ctrl+r")
            self.update(Text(failing_summary(head, (), width, self.LINES, tails, prefix=prefix), style="bold"))
            return
        if not dynamic_count and v.not_run:  # a failing static check: the scenarios still wait
            n = len(v.not_run)
            tails = (f" · {n} dynamic scenario{'s' if n != 1 else ''} not run (ctrl+r)", " · dynamics not run", "")
        elif not dynamic_count:
            tails = (" · the design has no dynamic scenarios", "")
        elif stale_dynamic:  # said shorter before it goes: results of another design are not to be missed
            tails = (f" · dynamic: {scenarios} (before the last edit: run again, ctrl+r)",
                     f" · dynamic: {scenarios}, before the last edit (ctrl+r)", " · dynamic: out of date (ctrl+r)")
        else:
            tails = (f" · dynamic: {scenarios}", "")
        if v.passed:
            text = failing_summary("✓ " + v.headline(), (), width, self.LINES, tails, prefix=prefix)
        else:
            head = f"✗ FAILS: {len(v.failing)} of {v.count} checks fail: "
            text = failing_summary(head, v.failing, width, self.LINES, tails, more_hint=" (F5 Checks)",
                                   prefix=prefix)
            self.tooltip = "\n".join([f"{len(v.failing)} of {v.count} checks fail (F5 Checks):"]
                                     + [f"✗ {describe(c)}" for c in v.failing[:12]]
                                     + ([f"... and {len(v.failing) - 12} more"] if len(v.failing) > 12 else []))
        self.update(Text(text, style="bold"))

    def on_resize(self) -> None:
        if self._shown is not None and self.content_region.width != self._width:
            self.show(*self._shown)

    def on_click(self) -> None:
        tab = getattr(self.screen, "action_tab", None)
        if tab is not None and self.has_class("-fail"):
            tab("checks")


def summary_renderable(result: Any, changes: list[Change], flips: list[str], methods_note: str,
                       elapsed_ms: float | None) -> Group:
    """The design summary: key results of the governing method per load case, then what changed."""
    gm = result.governing_method
    cap = result.capacity
    head = Text.assemble(
        (f"{result.conveyor}", "bold"), f": governing method {gm}; ",
        f"fill {cap.fill_cross_section_m2:.4f} m2, filling ratio {cap.filling_ratio:.2f}",
        (f", C = {result.secondary_coefficient:.3f}" if result.secondary_coefficient else ""),
        f", installed {result.installed_power_W / 1e3:,.0f} kW at {result.speed_m_s:g} m/s")
    changed = {(c.result.key, c.load_case) for c in changes}
    t = Table(box=None, pad_edge=False, expand=False, header_style="bold")
    t.add_column("quantity")
    t.add_column("unit")
    for lc in result.load_cases:
        t.add_column(LOAD_CASE_SHORT.get(lc, lc), justify="right")
    for k in SUMMARY_RESULTS:
        cells = []
        for lc in result.load_cases:
            c = (k.key, lc) in changed
            cells.append(Text(k.text(result.governing(lc)) + (" *" if c else ""), style="bold" if c else ""))
        t.add_row(k.short, k.unit, *cells)
    parts: list[Any] = [head, t]
    if changes or flips:
        lines = Text("What changed since the previous run (* above):\n", style="bold")
        for f in flips:  # a check that flipped matters most: first
            lines.append(f"  {f}\n", style="bold")
        for c in changes:
            lines.append(f"  {c.text()}\n")
        parts.append(lines)
    else:
        parts.append(Text("What changed: nothing yet (edit an input and the changes show here)", style="dim"))
    note = methods_note + (f" · computed in {elapsed_ms:.0f} ms" if elapsed_ms is not None else "")
    parts.append(Text(note, style="dim"))
    return Group(*parts)


#: the rows of the methods side by side (the core's key results, by key)
METHOD_ROWS = key_results("effective_tension", "main_resistance", "secondary_resistance", "special_resistance",
                          "lift_resistance", "equivalent_f", "motor_power", "T1", "T2", "max_tension",
                          "takeup_force", "slip_margin", "belt_safety_factor")


def methods_renderable(result: Any, load_case: str = "full") -> Group:
    """The methods side by side for one load case."""
    lc = load_case if load_case in result.load_cases else result.load_cases[0]
    t = Table(box=None, header_style="bold")
    t.add_column("quantity")
    t.add_column("unit")
    for m in result.methods:
        t.add_column(m + (" (gov.)" if m == result.governing_method else ""), justify="right")
    for k in METHOD_ROWS:  # a part of a total (the resistances) indented under it
        t.add_row(("  " if k.part_of else "") + k.short, k.unit, *[k.text(result.case(m, lc)) for m in result.methods])
    # the title on a line of its own: as the table's title it wrapped to the table's width (one
    # method: "... (l:" on one line, "next load case)" on the next, at any terminal width)
    return Group(Text(f"Methods side by side, load case {lc} (l: next load case)", style="italic"), t)


def _bulleted(mark: str, items: list[str], style: str = "") -> Table:
    """``mark`` before each item, a wrapped item's lines under its first (a line that went
    on under the mark read as a new item at 80 columns)."""
    t = Table.grid(padding=(0, 1), pad_edge=False)
    t.add_column(width=3, justify="right")
    t.add_column(ratio=1)
    for item in items:
        t.add_row(Text(mark, style=style), Text(item, style=style))
    return t


def warnings_renderable(result: Any, dynamic_cancelled: tuple[str, ...] = ()) -> Text | Group:
    if not result.warnings and not dynamic_cancelled:
        return Text("Warnings: none", style="dim")
    items = list(result.warnings) + [f"dynamic scenario {name!r} was cancelled: its checks are not in the verdict"
                                     for name in dynamic_cancelled]
    return Group(Text("Warnings:", style="bold"), _bulleted("!", items))


def check_detail(c: Any, counts: bool = True) -> str:
    """Where a check belongs, after its name: case or scenario, method, location, the rule's
    note; ``not counted`` first for another method's check."""
    _, note = split_rule(c.rule, c.unit)
    parts = ["not counted" if not counts else "", c.scenario or c.load_case, c.method,
             f"at {c.location}" if c.location else "", note]
    return " · ".join(p for p in parts if p)


class ChecksTable(DataTable):
    """Every check: the ones that decide the verdict first (failing on top), then the other
    methods' checks for comparison.

    Three columns at any width, so nothing is cut at 80: the verdict, the value over the rule,
    and the check's name over where it belongs (case, method, location), wrapped in the rest
    of the line. The columns are sized to the table's width, again when it changes."""

    NAME_HEADER = "check  (case · method · where)"

    def on_mount(self) -> None:
        self.cursor_type = "row"
        self.zebra_stripes = True
        self._source: tuple | None = None
        self._width = 0

    def show(self, v: Verdict | None, all_checks: list, problems: list) -> None:
        """``v`` None: no valid design yet (a new design, a fresh template): the input
        problems alone, so "F5 Checks lists them all" holds before the first result."""
        self._source = (v, list(all_checks), list(problems))
        self._build()

    def on_resize(self) -> None:
        if self._source is not None and self.size.width != self._width:
            self._build()

    def _build(self) -> None:
        v, all_checks, problems = self._source
        rows: list[tuple[Any, bool]] = []
        if v is not None:
            counted = set(map(id, v.checks))
            rows = [(c, True) for c in v.checks]
            rows += [(c, False) for c in all_checks if id(c) not in counted and c.method != v.governing_method]
        # a hidden tab has no size yet: the screen's width until it is shown (then on_resize)
        self._width = self.size.width
        width = self.size.width or self.app.size.width
        mark_w = 5 if problems else 4
        vr_w = value_rule_width([c for c, _ in rows]) if rows else 5
        name_w = rest_width(width, (mark_w, vr_w))
        row = self.cursor_row
        self.clear(columns=True)
        self.add_column("", width=mark_w)
        self.add_column("value", width=vr_w)
        self.add_column(self.NAME_HEADER, width=name_w)
        for p in problems:
            self.add_row(Text("INPUT", style="bold reverse red"), "",
                         name_cell(f"{p.path}: found {p.found}", f"expected {p.expected}", "bold"),
                         height=None)
        for c, counts in rows:
            if c.passed:
                mark = Text("pass", style="green" if counts else "dim green")
            else:
                mark = Text("FAIL", style="bold reverse red" if counts else "red")
            style = ("bold" if not c.passed else "") if counts else "dim"
            self.add_row(mark, value_rule_cell(c), name_cell(c.name, check_detail(c, counts), style),
                         height=None)
        if self.row_count:
            self.move_cursor(row=min(row, self.row_count - 1), animate=False)


class TensionsTable(DataTable):
    """Tensions per station (kN): one column per method and load case."""

    def on_mount(self) -> None:
        self.cursor_type = "cell"
        self.zebra_stripes = True
        # at 80 columns one load case fits beside the station columns: the station's name
        # stays in sight when the arrows scroll the table to the others
        self.fixed_columns = 1

    def show(self, result: Any) -> None:
        columns = result.station_columns()
        self.clear(columns=True)
        cols = list(columns)
        for c in cols:
            label = {"chainage_m": "chainage m", "elevation_m": "elevation m"}.get(c, c)
            if "/" in c:
                m, lc = c.split("/", 1)
                label = f"{m}/{LOAD_CASE_SHORT.get(lc, lc)} kN"
            self.add_column(label, key=c)
        for i in range(len(columns["station"])):
            cells = []
            for c in cols:
                v = columns[c][i]
                if isinstance(v, float):  # numpy float64 is a float
                    cells.append(Text(f"{v:,.1f}", justify="right"))
                else:
                    cells.append(str(v))
            self.add_row(*cells)


def failing_lines(v: Verdict, limit: int = 8) -> Table:
    items = [describe(c) for c in v.failing[:limit]]
    if len(v.failing) > limit:
        items.append(f"... and {len(v.failing) - limit} more (Checks tab)")
    return _bulleted("✗", items, "bold red")
