"""A scenario's checks: a verdict bar that nobody can miss and the table of every check.

The words carry the verdict as well as the colours ("FAIL" / "pass", a cross or a tick), so
it reads the same in monochrome (``NO_COLOR``).
"""

from __future__ import annotations

from rich.text import Text
from textual.widgets import DataTable, Static

from .checks import (
    failing_summary, fmt_value, name_cell, rest_width, split_rule, value_rule_cell, value_rule_width,
)

__all__ = ["DynChecksTable", "DynVerdictBar", "failing_first", "fmt_value", "split_rule", "verdict_text"]


def failing_first(checks) -> list:
    return [c for c in checks if not c.passed] + [c for c in checks if c.passed]


def verdict_text(name: str, result, cancelled: bool = False, width: int = 52, lines: int = 3) -> tuple[str, str]:
    """(text, css class) of the verdict bar for one scenario (result None: not run), fitted to
    ``lines`` lines of ``width`` columns (the failing checks in full are on the Checks tab)."""
    if result is None:
        if cancelled:
            return f"{name}: cancelled before the end; no results (press r to run it again)", "-none"
        return f"{name}: not run yet (space selects, r runs)", "-none"
    checks = result.checks
    bad = [c for c in checks if not c.passed]
    if bad:
        head = f"✗ {name} FAILS {len(bad)} of {len(checks)} checks: "
        return failing_summary(head, bad, width, lines, more_hint=" (7 Checks)", cases=False), "-fail"
    return f"✓ {name}: passes all {len(checks)} checks", "-pass"


class DynVerdictBar(Static):
    """Up to three lines above the plots: the shown scenario's verdict, fitted to the width."""

    LINES = 3

    def __init__(self, *args, **kw) -> None:
        super().__init__(*args, **kw)
        self._shown: tuple | None = None
        self._width = 0

    def show(self, name: str, result, cancelled: bool = False) -> None:
        self._shown = (name, result, cancelled)
        # before the first layout: the screen less the 26-column side panel and the padding
        width = self._width = self.content_region.width or max(self.app.size.width - 28, 20)
        text, cls = verdict_text(name, result, cancelled, width, self.LINES)
        self.set_classes(cls)
        self.update(Text(text))  # not markup: a "[...]" in a check's text is text

    def on_resize(self) -> None:
        if self._shown is not None and self.content_region.width != self._width:
            self.show(*self._shown)


class DynChecksTable(DataTable):
    """Every check of the scenario, failing ones first: the verdict, the value over the rule,
    and the check's name over where it is and the rule's note, wrapped in the rest of the
    width (at 80 columns the tab is 54 wide: a name column after the others showed 17
    characters of each name)."""

    def on_mount(self) -> None:
        self.cursor_type = "row"
        self.zebra_stripes = True
        self._result = None
        self._width = 0

    def show(self, result) -> None:
        self._result = result
        self._build()

    def on_resize(self) -> None:
        if self.size.width != self._width:
            self._build()

    def _build(self) -> None:
        result = self._result
        self._width = self.size.width
        checks = list(result.checks) if result is not None else []
        width = self.size.width or max(self.app.size.width - 26, 30)
        vr_w = value_rule_width(checks) if checks else 5
        name_w = rest_width(width, (6, vr_w))
        self.clear(columns=True)
        self.add_column("", width=6)
        self.add_column("value", width=vr_w)
        self.add_column("check  (where, note)", width=name_w)
        for c in failing_first(checks):
            ok = bool(c.passed)
            status = Text("✓ pass", style="bold green") if ok else Text("✗ FAIL", style="bold white on red")
            _, note = split_rule(c.rule, c.unit)
            detail = " · ".join(p for p in (f"at {c.location}" if c.location else "", note) if p)
            self.add_row(status, value_rule_cell(c), name_cell(c.name, detail, "" if ok else "bold"),
                         height=None)
