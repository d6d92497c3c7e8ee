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

LOAD_CASE_SHORT = {"full": "full", "empty": "empty", "inclines_loaded": "inclines", "declines_loaded": "declines"}


class VerdictBar(Static):
    """The verdict of the whole design, static and dynamic, where nobody can miss it."""

    def show(self, v: Verdict | None, problems: int = 0, stale_dynamic: bool = False,
             dynamic_count: int = 0, computing: bool = False) -> None:
        self.remove_class("-pass", "-fail", "-invalid")
        if v is None:
            if problems:
                self.add_class("-invalid")
                self.update(Text(f"✗ INVALID DESIGN: {problems} problem{'s' if problems != 1 else ''} "
                                 "(see the Design tab); no results", style="bold"))
            else:
                self.update("… computing" if computing else "no results yet")
            return
        self.add_class("-pass" if v.passed else "-fail")
        if v.passed:
            head = "✓ " + v.headline()
        else:  # the bar stays short at 80 columns: the count, the worst two, the rest on the Checks tab
            n = len(v.failing)
            names = "; ".join(describe(c) for c in v.failing[:2])
            more = f"; +{n - 2} more (F5 Checks)" if n > 2 else ""
            head = f"✗ FAILS: {n} of {v.count} checks fail: {names}{more}"
        dyn = (f" · dynamic: {dynamic_count} scenario{'s' if dynamic_count != 1 else ''}"
               + (" (before the last edit: run again, ctrl+r)" if stale_dynamic else "")) if dynamic_count \
            else " · dynamic: not run (ctrl+r)"
        # the input problems first: at 80 columns the bar's third line is its last, and "these
        # results are not of what you typed" must not be the part that is cut off
        extra = f"{problems} input problem{'s' if problems != 1 else ''}: results of the last valid design · " \
            if problems else ""
        self.update(Text(extra + head + dyn, style="bold"))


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


def methods_renderable(result: Any, load_case: str = "full") -> Table:
    """The methods side by side for one load case."""
    lc = load_case if load_case in result.load_cases else result.load_cases[0]
    t = Table(title=f"Methods side by side, load case {lc} (l: next load case)", title_justify="left", box=None,
              header_style="bold")
    t.add_column("quantity")
    t.add_column("unit")
    for m in result.methods:
        t.add_column(m + (" (gov.)" if m == result.governing_method else ""), justify="right")
    for k in METHOD_ROWS:  # a part of a total (the resistances) indented under it
        t.add_row(("  " if k.part_of else "") + k.short, k.unit, *[k.text(result.case(m, lc)) for m in result.methods])
    return t


def warnings_renderable(result: Any, dynamic_cancelled: tuple[str, ...] = ()) -> Text:
    out = Text()
    if not result.warnings and not dynamic_cancelled:
        out.append("Warnings: none", style="dim")
        return out
    out.append("Warnings:\n", style="bold")
    for w in result.warnings:
        out.append(f"  ! {w}\n")
    for name in dynamic_cancelled:
        out.append(f"  ! dynamic scenario {name!r} was cancelled: its checks are not in the verdict\n")
    return out


class ChecksTable(DataTable):
    """Every check: the ones that decide the verdict first (failing on top), then the other
    methods' checks for comparison."""

    def on_mount(self) -> None:
        self.cursor_type = "row"
        self.zebra_stripes = True
        # the numbers first and narrow, so the check's name stays in sight at 80 columns
        for col, width in (("", 4), ("value", 11), ("rule", 15), ("check", None), ("case / scenario", None),
                           ("method", None), ("where", None)):
            self.add_column(col, width=width)

    def show(self, v: Verdict | None, all_checks: list, problems: list) -> None:
        """``v`` None: no valid design yet (a new design, a fresh template): the input
        problems alone, so "F5 Checks lists them all" holds before the first result."""
        self.clear()
        for p in problems:
            self.add_row(Text("INPUT", style="bold reverse red"), p.found, p.expected, str(p.path), "", "", "")
        if v is None:
            return
        counted = set(map(id, v.checks))
        for c in v.checks:
            self._row(c, True)
        for c in all_checks:
            if id(c) not in counted and c.method != v.governing_method:
                self._row(c, False)

    def _row(self, c: Any, counts: bool) -> None:
        if c.passed:
            mark = Text("pass", style="green" if counts else "dim green")
        else:
            mark = Text("FAIL", style="bold reverse red" if counts else "red")
        value = f"{c.value:.4g} {c.unit}".strip()
        self.add_row(mark, value, f"{c.rule} {c.unit}".strip(),
                     c.name if counts else Text(c.name + " (not counted)", style="dim"),
                     c.scenario or c.load_case, c.method or "-", c.location or "")


class TensionsTable(DataTable):
    """Tensions per station (kN): one column per method and load case."""

    def on_mount(self) -> None:
        self.cursor_type = "cell"
        self.zebra_stripes = True

    def show(self, result: Any) -> None:
        frame = result.to_frame()
        self.clear(columns=True)
        cols = list(frame.columns)
        for c in cols:
            label = c
            if "/" in c:
                m, lc = c.split("/", 1)
                label = f"{m}/{LOAD_CASE_SHORT.get(lc, lc)} kN"
            self.add_column(label, key=c)
        for _, r in frame.iterrows():
            cells = []
            for c in cols:
                v = r[c]
                if isinstance(v, float):
                    cells.append(Text(f"{v:,.1f}", justify="right"))
                else:
                    cells.append(str(v))
            self.add_row(*cells)


def failing_lines(v: Verdict, limit: int = 8) -> Text:
    out = Text()
    for c in v.failing[:limit]:
        out.append(f"  ✗ {describe(c)}\n", style="bold red")
    if len(v.failing) > limit:
        out.append(f"  ... and {len(v.failing) - limit} more (Checks tab)\n", style="bold red")
    return out
