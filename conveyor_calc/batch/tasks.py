"""The tasks the executor runs: one design (batch), one point of a sweep, one legacy file
(convert). Each takes one picklable argument and returns a plain dict of text and numbers,
so the result is the same on every executor. Imported once in the fork server
(:mod:`.preload`).
"""

from __future__ import annotations

import io
import math
import time
import traceback
from typing import Any

from .. import cli
from ..model import DesignError
from ..verdict import describe, verdict

#: the key results of a design, by the governing method (the columns of the batch and sweep tables)
RESULT_COLUMNS = ("governing_method", "max_tension_kN", "min_tension_kN", "effective_tension_kN", "power_kW",
                  "motor_power_kW", "takeup_force_kN", "belt_safety_factor", "slip_margin",
                  "dynamic_max_tension_kN", "dynamic_min_tension_kN")


def _r(x: float | None, digits: int = 4) -> float | None:
    if x is None or not isinstance(x, (int, float)) or not math.isfinite(x):
        return None
    return round(float(x), digits)


def key_results(result, dynamic: dict | None) -> dict[str, Any]:
    """The key results by the governing method (``StaticResult.governing``), over all load cases.

    Peak tension: the largest of the load cases' maximum running and starting tensions;
    least tension: the smallest minimum tension; power: the largest power at the pulleys;
    safety factor and slip margin: the smallest (running and starting). Dynamic peak and
    least tension over every scenario, when the scenarios ran.
    """
    cases = [result.governing(lc) for lc in result.load_cases]
    out: dict[str, Any] = {
        "governing_method": result.governing_method,
        "max_tension_kN": _r(max(max(c.max_tension_N, c.max_tension_start_N) for c in cases) / 1e3),
        "min_tension_kN": _r(min(c.min_tension_N for c in cases) / 1e3),
        "effective_tension_kN": _r(max(c.effective_tension_N for c in cases) / 1e3),
        "power_kW": _r(max(c.power_at_pulley_W for c in cases) / 1e3),
        "motor_power_kW": _r(max(c.motor_power_W for c in cases) / 1e3),
        "takeup_force_kN": _r(max(c.takeup_force_N for c in cases) / 1e3),
        "belt_safety_factor": _r(min(min(c.belt_safety_factor, c.belt_safety_factor_start) for c in cases)),
        "slip_margin": _r(min(min(c.slip_margin, c.slip_margin_start) for c in cases)),
        "dynamic_max_tension_kN": None,
        "dynamic_min_tension_kN": None,
    }
    if dynamic:
        out["dynamic_max_tension_kN"] = _r(max(r.max_tension_N for r in dynamic.values()) / 1e3)
        out["dynamic_min_tension_kN"] = _r(min(r.min_tension_N for r in dynamic.values()) / 1e3)
    return out


def verdict_columns(result, dynamic: dict | None, scenarios=()) -> dict[str, Any]:
    """The verdict of one design as batch columns: PASSES, FAILS, or INCOMPLETE (every check
    run passes, but ``scenarios`` of the design were not run, e.g. ``--no-dynamics``)."""
    v = verdict(result, dynamic, scenarios)
    return {"verdict": ("PASSES" if v.complete else "INCOMPLETE") if v.passed else "FAILS", "checks": v.count, "failing": len(v.failing),
            "failing_checks": "; ".join(describe(c) for c in v.failing)}


def _error_row(exc: BaseException) -> tuple[str, str]:
    """(status, text) for an error a task met: the design's own (invalid) or ours (failed)."""
    if isinstance(exc, DesignError):
        return "invalid", exc.render()
    if isinstance(exc, cli.UsageError):
        return "invalid", str(exc)
    if isinstance(exc, OSError) and getattr(exc, "filename", None):  # a file the user must fix, as `run` says
        from ..fileguard import reason
        return "invalid", f"{exc.filename}: {reason(exc)}"
    if isinstance(exc, NotImplementedError):
        return "failed", f"not implemented: {exc}"
    tb = traceback.format_exception(type(exc), exc, exc.__traceback__)
    return "failed", f"internal error: {type(exc).__name__}: {exc} ({tb[-2].strip() if len(tb) > 1 else ''})"


def run_design(job: dict[str, Any]) -> dict[str, Any]:
    """One design of a batch, exactly as ``conveyor run`` runs it (the same function, ``cli.cmd_run``).

    ``job``: ``path``, and optionally ``out`` (results workbook), ``json`` (summary), ``no_dynamics``.
    """
    argv = ["run", str(job["path"]), "--quiet"]
    if job.get("out"):
        argv += ["--out", str(job["out"])]
    if job.get("json"):
        argv += ["--json", str(job["json"])]
    if job.get("no_dynamics"):
        argv.append("--no-dynamics")
    row: dict[str, Any] = {"design": str(job.get("shown", job["path"])), "conveyor": "", "status": "", "verdict": "", "checks": None,
                           "failing": None, "failing_checks": ""}
    row.update({k: None for k in RESULT_COLUMNS})
    row.update({"warnings": 0, "output": "", "error": ""})
    t0 = time.perf_counter()
    keep: dict[str, Any] = {}
    console = cli.Console(file=io.StringIO(), width=200)
    try:
        cli.cmd_run(cli._parser().parse_args(argv), console, keep)
    except BaseException as exc:  # noqa: BLE001 - one design's failure is its row, not the batch's
        row["status"], row["error"] = _error_row(exc)
    else:
        result, dynamic = keep["result"], keep.get("dynamic")
        row["status"] = "done"
        row["conveyor"] = result.conveyor
        row.update(verdict_columns(result, dynamic, [s.name for s in keep["design"].scenarios]))
        row.update(key_results(result, dynamic))
        row["warnings"] = len(result.warnings)
        row["output"] = str(keep.get("out") or "")
    row["seconds"] = round(time.perf_counter() - t0, 3)
    return row


def run_point(job: dict[str, Any]) -> dict[str, Any]:
    """One point of a sweep: the design mapping with the point's values set, static and scenarios.

    ``job``: ``mapping`` (display units, as :func:`design_from_dict` reads), ``values``
    (field path -> value), ``no_dynamics``, ``source``.
    """
    from ..model.build import design_from_dict
    from ..static.run import run_static
    from .fields import set_path

    row: dict[str, Any] = dict(job["values"])
    row.update({"status": "", "verdict": "", "checks": None, "failing": None, "failing_checks": ""})
    row.update({k: None for k in RESULT_COLUMNS})
    row["error"] = ""
    t0 = time.perf_counter()
    try:
        mapping = job["mapping"]
        for path, value in job["values"].items():
            set_path(mapping, path, value)
        design = design_from_dict(mapping, source=job.get("source"))
        result = run_static(design)
        dynamic = None
        if design.scenarios and not job.get("no_dynamics"):
            from ..dynamics.scenarios import run_scenarios
            dynamic = run_scenarios(design, result)
    except BaseException as exc:  # noqa: BLE001
        row["status"], row["error"] = _error_row(exc)
    else:
        row["status"] = "done"
        row.update(verdict_columns(result, dynamic, [s.name for s in design.scenarios]))
        row.update(key_results(result, dynamic))
    row["seconds"] = round(time.perf_counter() - t0, 3)
    return row


def convert_one(job: dict[str, Any]) -> dict[str, Any]:
    """One legacy file of ``convert``: returns the conversion as plain data (see legacy.convert_job)."""
    from ..workbook.legacy import convert_job
    return convert_job(job)


__all__ = ["run_design", "run_point", "convert_one", "key_results", "verdict_columns", "RESULT_COLUMNS"]
