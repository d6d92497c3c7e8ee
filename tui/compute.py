"""The static runs the TUI makes, and "what changed" between two runs.

No Textual here. On each edit the TUI runs only the governing method and ISO 5048 (a few
milliseconds on BC101); every method side by side runs on demand (the analytical drag
method alone takes a few hundred milliseconds), so typing stays fast.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from conveyor_calc.static.results import KeyResult, StaticResult, fmt_number, key_results
from conveyor_calc.static.run import DEFAULT_METHODS, run_static


def quick_methods(design: Any) -> tuple[str, ...]:
    """The methods run after every edit: the governing method and ISO 5048."""
    gov = design.criteria.governing_method
    return tuple(dict.fromkeys((gov, "iso5048")))


def run(design: Any, all_methods: bool = False) -> StaticResult:
    """The static design by the quick methods, or by every available method."""
    return run_static(design, None if all_methods else quick_methods(design))


def all_methods_label(result: StaticResult | None, all_methods: bool) -> str:
    if result is None:
        return ""
    if all_methods:
        return f"methods: {', '.join(result.methods)} (all available)"
    rest = [m for m in DEFAULT_METHODS if m not in result.methods]
    return (f"methods: {', '.join(result.methods)} (governing {result.governing_method})"
            + (f"; press m to add {', '.join(rest)}" if rest else ""))


#: the key results the summary shows per load case and "what changed" compares: rows of the
#: core's one table (label, display unit and scale, digits, whether a change is said in percent)
SUMMARY_RESULTS: tuple[KeyResult, ...] = key_results(
    "effective_tension", "power_at_pulley", "motor_power", "T1", "T2", "max_tension", "min_tension",
    "takeup_force", "slip_margin", "slip_margin_start", "belt_safety_factor")


@dataclass(frozen=True)
class Change:
    """One key result that moved between two runs (``old`` and ``new`` in its display unit)."""

    result: KeyResult
    load_case: str
    old: float
    new: float

    @property
    def label(self) -> str:
        return self.result.short

    @property
    def percent(self) -> float | None:
        if self.old == 0 or not (math.isfinite(self.old) and math.isfinite(self.new)):
            return None
        return (self.new - self.old) / abs(self.old) * 100.0

    def text(self) -> str:
        """``Effective tension [full] +3.2 % (1,234.5 -> 1,274.0 kN)`` or ``Slip margin [full] 1.22 -> 1.08``."""
        k = self.result
        unit = f" {k.unit}" if k.unit else ""
        span = f"{fmt_number(self.old, k.digits)} -> {fmt_number(self.new, k.digits)}{unit}"
        if k.relative and self.percent is not None:
            pct = self.percent
            shown = f"{pct:+.1f}" if abs(pct) >= 0.1 or pct == 0 else f"{pct:+.2g}"
            return f"{self.label} [{self.load_case}] {shown} % ({span})"
        return f"{self.label} [{self.load_case}] {span}"

    def short_text(self) -> str:
        """Where a line is short: ``Effective tension [full] +3.2 %`` (a ratio as in :meth:`text`)."""
        if self.result.relative and self.percent is not None:
            return self.text().split(" (", 1)[0]
        return self.text()


def _same(a: float, b: float, digits: int) -> bool:
    if not (math.isfinite(a) and math.isfinite(b)):
        return (math.isfinite(a) == math.isfinite(b)) and (a == b or (math.isnan(a) and math.isnan(b)))
    return round(a, digits) == round(b, digits)


def what_changed(prev: StaticResult | None, new: StaticResult | None) -> list[Change]:
    """Every key result of the governing method that changed (at the digits shown) between runs."""
    if prev is None or new is None:
        return []
    out: list[Change] = []
    for lc in new.load_cases:
        if lc not in prev.load_cases:
            continue
        try:
            a, b = prev.governing(lc), new.governing(lc)
        except KeyError:
            continue
        for k in SUMMARY_RESULTS:
            old, now = k.value(a), k.value(b)
            if not _same(old, now, k.digits):
                out.append(Change(k, lc, old, now))
    return out


def check_flips(prev_checks: list, new_checks: list) -> list[str]:
    """Checks that went from pass to fail or back: ``belt safety factor, running [full]: pass -> FAIL``."""
    def key(c):
        return (c.name, c.load_case, c.method, c.scenario, c.location)
    before = {key(c): c.passed for c in prev_checks}
    out = []
    for c in new_checks:
        was = before.get(key(c))
        if was is not None and was != c.passed:
            where = c.scenario or c.load_case
            out.append(f"{c.name} [{where}]: {'pass -> FAIL' if was else 'FAIL -> pass'}")
    return out
