"""The one verdict of a design: every check, static and dynamic, in one list.

Every front end (CLI, JSON summary, workbook, TUI, batch) reads the verdict from here, so
a failing check can never be shown as a pass in one place and a fail in another.

The static checks of the governing method (``[design] governing_method``) and the design
checks count; the other methods' checks are shown beside them for comparison but do not
decide the verdict. Every dynamic scenario's checks count.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Mapping, Sequence

from .static.results import Check, StaticResult


@dataclass(frozen=True)
class Verdict:
    """All checks that decide the design, failing ones first."""

    checks: tuple[Check, ...]
    governing_method: str
    #: the design's dynamic scenarios whose checks are not in it (not run yet, or skipped):
    #: a verdict that passes without them is not the design's verdict yet
    not_run: tuple[str, ...] = ()

    @property
    def complete(self) -> bool:
        """Every check of the design is in (no scenario left unrun)."""
        return not self.not_run

    @property
    def failing(self) -> tuple[Check, ...]:
        return tuple(c for c in self.checks if not c.passed)

    @property
    def passed(self) -> bool:
        return not self.failing

    @property
    def count(self) -> int:
        return len(self.checks)

    @property
    def failing_names(self) -> tuple[str, ...]:
        """Each failing check in words (name, load case or scenario, where, value against rule)."""
        return tuple(describe(c) for c in self.failing)

    def as_dict(self) -> dict[str, Any]:
        """The ``"verdict"`` block of the JSON summary."""
        return {"passed": self.passed, "checks": self.count, "failing": len(self.failing),
                "failing_names": list(self.failing_names), "governing_method": self.governing_method,
                "headline": self.headline(), "complete": self.complete, "not_run": list(self.not_run)}

    def headline(self) -> str:
        """One line for a summary: ``"FAILS: 3 of 96 checks fail (...)"`` or ``"PASSES: all 96 checks pass"``."""
        if self.passed and self.not_run:
            n = len(self.not_run)
            return (f"INCOMPLETE: all {self.count} checks run pass (governing method {self.governing_method}); "
                    f"{n} dynamic scenario{'s' if n != 1 else ''} not run ({', '.join(self.not_run)})")
        if self.passed:
            return f"PASSES: all {self.count} checks pass (governing method {self.governing_method})"
        names = "; ".join(describe(c) for c in self.failing[:6])
        more = f"; and {len(self.failing) - 6} more" if len(self.failing) > 6 else ""
        return (f"FAILS: {len(self.failing)} of {self.count} checks fail (governing method "
                f"{self.governing_method}): {names}{more}")


def describe(c: Check) -> str:
    """A failing check in words: name, where it belongs, value against the rule."""
    where = c.scenario or c.load_case
    at = f" at {c.location}" if c.location else ""
    return f"{c.name} [{where}]{at}: {c.value:.4g} {c.unit} (rule {c.rule})".replace("  ", " ")


def check_record(c: Check) -> dict[str, Any]:
    """One check as plain data (the JSON ``"checks"`` list, the Checks sheet, the TUI)."""
    value = float(c.value) if c.value is not None and math.isfinite(c.value) else None
    return {"name": c.name, "value": None if value is None else round(value, 6), "rule": c.rule, "unit": c.unit,
            "passed": bool(c.passed), "load_case": c.load_case, "method": c.method, "scenario": c.scenario,
            "location": c.location}


def checks_from_summary(dynamic: Mapping[str, Any] | None) -> dict[str, tuple[Check, ...]]:
    """Checks rebuilt from the JSON ``"dynamic"`` block (scenario -> ``{"checks": {name: {...}}}``),
    for a caller that holds only the summarised dynamics, not the scenario results."""
    out: dict[str, tuple[Check, ...]] = {}
    for name, s in (dynamic or {}).items():
        checks = []
        for cname, c in (s.get("checks") or {}).items():
            v = c.get("value")
            checks.append(Check(cname, math.nan if v is None else float(v), math.nan, c.get("unit", ""),
                                bool(c.get("passed")), c.get("rule", ""), c.get("load_case", s.get("load", "")),
                                c.get("method", s.get("method", "")), name, c.get("location", "")))
        out[name] = tuple(checks)
    return out


def collect_checks(static: StaticResult, dynamic: Mapping[str, Any] | None = None) -> list[Check]:
    """The governing method's static checks, the design checks, then every scenario's checks.

    ``dynamic`` maps a scenario name to its result (anything with a ``checks`` tuple of
    :class:`Check`, or the tuple itself); each check is labelled with its scenario and,
    when the result says (``method``), with the static method its initial state came from.
    """
    out = [c for c in static.checks if c.method in (static.governing_method, "")]
    out += list(static.design_checks)
    for name, res in (dynamic or {}).items():
        if isinstance(res, (tuple, list)):
            checks = tuple(c for c in res if isinstance(c, Check))
        else:
            checks = tuple(getattr(res, "checks", ()) or ())
        method = getattr(res, "method", "")
        for c in checks:
            if not c.scenario:
                c = replace(c, scenario=name)
            if method and c.method in ("", c.scenario):
                # the scenario's own name is not a method: name the method its initial state came from
                c = replace(c, method=method)
            out.append(c)
    return out


def _station(static: StaticResult, index: int) -> str:
    n = static.loop.nodes[index]
    return f"{n.name} (chainage {n.chainage_m:,.0f} m, {n.strand})"


def locate(c: Check, static: StaticResult, scenario: Any = None) -> str:
    """Where on the conveyor a check governs, when the check itself does not say: the
    station of the largest tension (safety factors), of the least tension on the strand
    (sag), the drive pulley with the least margin (slip). "" when it cannot be told."""
    if c.location:
        return c.location
    try:
        if scenario is not None and c.scenario:
            env = scenario.envelope_frame()
            if "safety factor" in c.name:
                i = int(env["max_tension_kN"].astype(float).idxmax())
            elif "sag" in c.name:
                strand = "return" if "return" in c.name else "carry"
                part = env[env["strand"].astype(str) == strand] if "strand" in env.columns else env
                i = int(part["min_tension_kN"].astype(float).idxmin())
            elif "slip" in c.name and getattr(scenario, "slip_margin", None):
                return min(scenario.slip_margin, key=lambda k: float(min(scenario.slip_margin[k])))
            else:
                return ""
            row = env.loc[i]
            name = str(row.get("station", "") or "")
            where = f"chainage {float(row['chainage_m']):,.0f} m, {row['strand']}" if "chainage_m" in env.columns else ""
            return f"{name} ({where})" if name and where else (name or where)
        if c.scenario or not c.method or (c.method, c.load_case) not in static.cases:
            return ""
        case = static.case(c.method, c.load_case)
        nodes = static.loop.nodes
        if c.name.startswith("belt safety factor"):
            T = case.tension_start_N if "starting" in c.name else case.tension_N
            return _station(static, int(T.argmax()))
        if c.name.startswith("sag,"):
            strand = "return" if "return" in c.name else "carry"
            idx = [n.index for n in nodes if n.strand == strand]
            return _station(static, min(idx, key=lambda k: case.tension_N[k]))
        if c.name.startswith("drive slip") and case.drives:
            start = "starting" in c.name
            return min(case.drives, key=lambda d: d.slip_margin_start if start else d.slip_margin).name
    except (AttributeError, KeyError, ValueError, TypeError, IndexError):
        return ""
    return ""


def verdict(static: StaticResult, dynamic: Mapping[str, Any] | None = None,
            scenarios: Sequence[str] = ()) -> Verdict:
    """The verdict of the design: failing checks first, then the rest in their order.
    A check that does not say where it governs is located by :func:`locate`.
    ``scenarios``: the names of the design's dynamic scenarios; those without results in
    ``dynamic`` are the verdict's ``not_run`` (a pass without them is "INCOMPLETE")."""
    checks = collect_checks(static, dynamic)
    dyn = dynamic or {}
    checks = [c if c.location else replace(c, location=locate(c, static, dyn.get(c.scenario) if c.scenario else None))
              for c in checks]
    ordered = [c for c in checks if not c.passed] + [c for c in checks if c.passed]
    done = set(dynamic or ())
    return Verdict(tuple(ordered), static.governing_method, tuple(s for s in scenarios if s not in done))
