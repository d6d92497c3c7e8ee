"""The JSON summary: a public contract (keys listed in the README). Add keys; never rename."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Sequence

from ..static.results import CaseResult, Check, StaticResult
from ..verdict import check_record, checks_from_summary, locate, verdict

SCHEMA_VERSION = 1


def _num(x: float | None, scale: float = 1.0, digits: int = 6) -> float | None:
    if x is None or not math.isfinite(x):
        return None
    return round(float(x) / scale, digits)


def case_summary(c: CaseResult) -> dict[str, Any]:
    """The contract keys for one load case by one method (kN, kW, m2; ratios bare)."""
    out: dict[str, Any] = {
        "effective_tension_kN": _num(c.effective_tension_N, 1e3),
        "power_at_pulley_kW": _num(c.power_at_pulley_W, 1e3),
        "motor_power_kW": _num(c.motor_power_W, 1e3),
        "T1_kN": _num(c.T1_N, 1e3),
        "T2_kN": _num(c.T2_N, 1e3),
        "max_tension_kN": _num(c.max_tension_N, 1e3),
        "min_tension_kN": _num(c.min_tension_N, 1e3),
        "takeup_force_kN": _num(c.takeup_force_N, 1e3),
        "main_resistance_kN": _num(c.main_resistance_N, 1e3),
        "secondary_resistance_kN": _num(c.secondary_resistance_N, 1e3),
        "special_resistance_kN": _num(c.special_resistance_N, 1e3),
        "lift_resistance_kN": _num(c.lift_resistance_N, 1e3),
        "slip_margin": _num(c.slip_margin),
        "belt_safety_factor": _num(c.belt_safety_factor),
        "sag_min_tension_carry_kN": _num(c.sag_min_tension_carry_N, 1e3),
        "sag_min_tension_return_kN": _num(c.sag_min_tension_return_N, 1e3),
        # additions beyond the contract
        "effective_tension_start_kN": _num(c.effective_tension_start_N, 1e3),
        "max_tension_start_kN": _num(c.max_tension_start_N, 1e3),
        "slip_margin_start": _num(c.slip_margin_start),
        "belt_safety_factor_start": _num(c.belt_safety_factor_start),
        "takeup_force_required_kN": _num(c.takeup_force_required_N, 1e3),
        "min_tension_carry_kN": _num(c.min_tension_carry_N, 1e3),
        "min_tension_return_kN": _num(c.min_tension_return_N, 1e3),
        "max_sag_ratio_carry": _num(c.max_sag_ratio_carry),
        "max_sag_ratio_return": _num(c.max_sag_ratio_return),
        "equivalent_f": _num(c.equivalent_f),
        "iterations": c.iterations,
        "drives": {d.name: {
            "share": _num(d.share), "force_kN": _num(d.force_N, 1e3), "tight_kN": _num(d.tight_N, 1e3),
            "slack_kN": _num(d.slack_N, 1e3), "slip_margin": _num(d.slip_margin),
            "force_start_kN": _num(d.force_start_N, 1e3), "slip_margin_start": _num(d.slip_margin_start),
        } for d in c.drives},
        "checks": {ch.name: _check_entry(ch) for ch in c.checks},
    }
    if len(c.main_breakdown_N) > 1:
        out["main_resistance_breakdown_kN"] = {k: _num(v, 1e3) for k, v in c.main_breakdown_N.items()}
    return out


def _check_entry(ch: Check) -> dict[str, Any]:
    """A check inside a ``"checks"`` block keyed by name: the contract keys (value, rule, unit,
    passed), then where it belongs (load case, method, scenario, location)."""
    rec = check_record(ch)
    del rec["name"]
    return rec


def build_summary(result: StaticResult, dynamic: dict[str, Any] | None = None,
                  dynamic_results: Any = None, scenarios: Sequence[str] = ()) -> dict[str, Any]:
    """The JSON summary.

    ``dynamic`` is the summarised dynamics (``dynamics.scenarios.summarise``), merged in as
    ``"dynamic"``; ``dynamic_results`` the scenario results themselves, whose checks count
    in the verdict (when only ``dynamic`` is given, its checks are read back from it).
    ``all_checks_passed``, ``"checks"`` and ``"verdict"`` come from :func:`conveyor_calc.verdict.verdict`:
    the governing method's static checks, the design checks and every scenario's checks;
    ``scenarios`` (the design's scenario names) makes those not run the verdict's ``not_run``.
    """
    dyn_checks: Any = dynamic_results if dynamic_results is not None else checks_from_summary(dynamic)
    v = verdict(result, dyn_checks, scenarios)
    cap = result.capacity
    static: dict[str, Any] = {}
    for lc in result.load_cases:
        static[lc] = {}
        for m in result.methods:
            entry = case_summary(result.case(m, lc))
            for ch in result.case(m, lc).checks:
                if ch.name in entry["checks"] and not entry["checks"][ch.name]["location"]:
                    entry["checks"][ch.name]["location"] = locate(ch, result)
            entry["fill_cross_section_m2"] = _num(cap.fill_cross_section_m2)
            entry["filling_ratio"] = _num(cap.filling_ratio)
            static[lc][m] = entry
    out: dict[str, Any] = {
        "conveyor": result.conveyor,
        "schema_version": SCHEMA_VERSION,
        "static": static,
        "capacity": {
            "fill_cross_section_m2": _num(cap.fill_cross_section_m2),
            "surcharge_area_m2": _num(cap.surcharge_area_m2),
            "trough_area_m2": _num(cap.trough_area_m2),
            "usable_width_m": _num(cap.usable_width_m),
            "incline_factor": _num(cap.incline_factor),
            "volume_flow_m3_s": _num(cap.volume_flow_m3_s),
            "max_volume_flow_m3_s": _num(cap.max_volume_flow_m3_s),
            "filling_ratio": _num(cap.filling_ratio),
        },
        "secondary_coefficient_C": _num(result.secondary_coefficient),
        "installed_power_kW": _num(result.installed_power_W, 1e3),
        "speed_m_s": _num(result.speed_m_s),
        "warnings": list(result.warnings),
        "all_checks_passed": v.passed,
        "governing_method": result.governing_method,
        "verdict": v.as_dict(),
        "checks": [check_record(c) for c in v.checks],
    }
    if dynamic is not None:
        out["dynamic"] = _dynamic_with_checks(dynamic, v.checks)
    return out


def _dynamic_with_checks(dynamic: dict[str, Any], checks: tuple[Check, ...]) -> dict[str, Any]:
    """``dynamic[SCENARIO]["checks"]`` in the form of the static ones: every key the dynamics
    wrote is kept, and each check gains its load case, method, scenario and location."""
    by_scenario: dict[str, dict[str, Check]] = {}
    for c in checks:
        if c.scenario:
            by_scenario.setdefault(c.scenario, {})[c.name] = c
    out: dict[str, Any] = {}
    for name, s in dynamic.items():
        s = dict(s)
        own = dict(s.get("checks") or {})
        for cname, c in by_scenario.get(name, {}).items():
            entry = _check_entry(c)
            entry.update(own.get(cname, {}))
            for key in ("load_case", "method", "scenario", "location"):
                entry[key] = entry.get(key) or _check_entry(c)[key]
            own[cname] = entry
        s["checks"] = own
        out[name] = s
    return out


def write_json_atomic(path: str | Path, data: dict[str, Any]) -> None:
    """Write JSON through a temporary file in the same folder, then rename
    (:func:`conveyor_calc.fileguard.write_text`: clear errors for a read-only target or a
    full disk, stale temporary files of a killed run removed)."""
    from ..fileguard import write_text
    text = json.dumps(data, indent=2, allow_nan=False) + "\n"
    write_text(path, text, "--json")
