"""The static design job: every load case by every method, take-up sizing, checks."""

from __future__ import annotations

import math
from typing import Callable


from ..model import LOAD_CASES, Design, DesignError, Problem
from . import slack as slack_belt
from .capacity import capacity
from .checks import belt_safety_factor, sag_ratio
from .loop import CARRY, RETURN, Loop, build_loop
from .tables import C_FACTOR_MAX_LENGTH_M, C_FACTOR_MIN_LENGTH_M, STANDARD_BELT_WIDTHS_M, usable_width_m
from .results import CaseResult, Check, DrivePulleyResult, StaticResult
from .tension import CaseSolver, LoopState


class Unavailable(ValueError):
    """A method cannot run on this design (an input it needs is missing); said plainly."""


def _iso(design: Design):
    from .methods.iso5048 import Iso5048Main
    return Iso5048Main(design)


def _cema(design: Design):
    from .methods.cema import CemaMain, CemaUnavailable
    try:
        return CemaMain(design)
    except CemaUnavailable as exc:
        raise Unavailable(str(exc)) from None


def _analytical(design: Design):
    from .methods.analytical import AnalyticalMain, AnalyticalUnavailable
    try:
        return AnalyticalMain(design)
    except AnalyticalUnavailable as exc:
        raise Unavailable(str(exc)) from None


#: name -> factory; the order is the order of the side-by-side tables
METHODS: dict[str, Callable] = {"iso5048": _iso, "cema": _cema, "analytical": _analytical}
DEFAULT_METHODS: tuple[str, ...] = ("iso5048", "cema", "analytical")


def preflight(d: Design) -> list[Problem]:
    """Inputs that the reference tables must supply and cannot: say so before any run."""
    out: list[Problem] = []
    std = d.standard
    if std.C is None and std.secondary is None and not (C_FACTOR_MIN_LENGTH_M <= d.length_m <= C_FACTOR_MAX_LENGTH_M):
        out.append(Problem("standard.C", "nothing", f"a value of C, or a [standard.secondary] table: the ISO 5048 "
                           f"length table covers {C_FACTOR_MIN_LENGTH_M:g} to {C_FACTOR_MAX_LENGTH_M:g} m and this "
                           f"conveyor is {d.length_m:g} m long"))
    standard_width = any(abs(d.belt.width_m - b) < 0.0005 for b in STANDARD_BELT_WIDTHS_M)
    for key, idl in (("idlers.carry", d.carry_idlers), ("idlers.return", d.return_idlers)):
        if idl.rolls == 3 and idl.roll_length_m is None and not standard_width:
            widths = ", ".join(f"{b * 1000:g}" for b in STANDARD_BELT_WIDTHS_M)
            out.append(Problem(f"{key}.roll_length_mm", "nothing",
                               f"the centre roll length (mm): belt width {d.belt.width_m * 1000:g} mm is not a "
                               f"standard width with a tabulated roll length ({widths} mm)"))
        if idl.rolls == 3 and idl.roll_length_m is not None:
            b = usable_width_m(d.belt.width_m)
            if not idl.roll_length_m < b:
                out.append(Problem(f"{key}.roll_length_mm", f"{idl.roll_length_m * 1000:g}",
                                   f"a centre roll shorter than the usable belt width {b * 1000:.0f} mm"))
    return out


#: the take-up sizing stops within 1 N of the least force; the sized force is that plus
#: this margin, rounded up to a practical step (:func:`practical_takeup_force_N`)
TAKEUP_SIZING_MARGIN_N = 2.0


def practical_takeup_force_N(required_N: float) -> float:
    """The sized take-up force: the least force meeting every requirement plus
    :data:`TAKEUP_SIZING_MARGIN_N`, rounded up to a practical step (0.1 kN below 20 kN,
    0.5 kN below 100 kN, 1 kN above: counterweight blocks and winch set points are chosen
    in such steps; the choice is the project's, the standards leave it open). The sized
    design so passes its own slip and sag checks with a stated margin.

    >>> practical_takeup_force_N(42660.0)   # the ISO 5048 worked example (42.66 kN)
    43000.0
    >>> practical_takeup_force_N(5001.0)
    5100.0
    """
    f = required_N + TAKEUP_SIZING_MARGIN_N
    step = 100.0 if f < 20e3 else 500.0 if f < 100e3 else 1000.0
    return math.ceil(f / step) * step


def _method_for_case(design: Design, name: str, built: dict, loop: Loop, lc: str):
    """The method object for one load case: ``[standard] f_min`` for the ISO 5048 cases where
    low drag governs (``declines_loaded``, and every case whose effective tension with f is
    negative: regenerative, braking or holdback duty), as DIN 22101 and practice do."""
    method = built[name]
    f_min = design.standard.f_min
    if name != "iso5048" or f_min is None:
        return method
    from .methods.iso5048 import Iso5048Main
    if lc == "declines_loaded":
        return Iso5048Main(design, f=f_min)
    probe = CaseSolver(design, loop, method, lc)
    if probe.state(1e6).effective_tension_N < 0:
        return Iso5048Main(design, f=f_min)
    return method


def run_static(design: Design, methods: tuple[str, ...] | None = None,
               load_cases: tuple[str, ...] = LOAD_CASES) -> StaticResult:
    """Static design of ``design`` by each method in ``methods`` (default: all available).

    The governing method (``[design] governing_method``) runs first: it sizes the take-up
    (once, rounded up to a practical step) and gives each load case's starting acceleration;
    every method is then evaluated with that as-built take-up and that acceleration, and
    checks its own requirement against it.
    """
    problems = preflight(design)
    if problems:
        raise DesignError(problems)
    asked = methods is not None
    methods = tuple(methods or DEFAULT_METHODS)
    unknown = [m for m in methods if m not in METHODS]
    if unknown:
        raise ValueError(f"unknown method(s) {unknown}; available: {sorted(METHODS)}")
    notes: list[str] = []
    built = {}
    for name in methods:
        try:
            built[name] = METHODS[name](design)
        except Unavailable as exc:
            if asked:
                raise DesignError([Problem(f"method {name}", "inputs missing", str(exc))]) from None
            notes.append(f"method {name} not run: {exc}")
    methods = tuple(built)
    loop = build_loop(design)
    steepest = max((abs(s.slope_rad) for s in loop.segments if s.kind == "strand" and s.carries_material),
                   default=0.0)
    cap = capacity(design, steepest)
    governing = design.criteria.governing_method
    if governing not in methods:
        notes.append(f"design.governing_method: {governing} was not run; {methods[0]} governs instead")
        governing = methods[0]
    cases: dict[tuple[str, str], CaseResult] = {}
    solvers_by: dict[str, dict[str, CaseSolver]] = {}
    C = None
    accel: dict[str, float] | None = None
    as_built = None
    for name in (governing,) + tuple(m for m in methods if m != governing):
        solvers = {lc: CaseSolver(design, loop, _method_for_case(design, name, built, loop, lc), lc,
                                  None if accel is None else accel[lc]) for lc in load_cases}
        solvers_by[name] = solvers
        if C is None:
            C = next(iter(solvers.values())).C
        held = design.takeup.type == "fixed" or (design.takeup.type == "winch" and design.takeup.hold_when_braking
                                                  and bool(design.brakes))
        required = {lc: s.required_takeup_N(design.takeup.size_for_stopping, held) for lc, s in solvers.items()}
        if as_built is None:
            as_built = _as_built_takeup(design, solvers, required)
        states = _design_states(design, solvers, as_built)
        if accel is None:
            accel = {lc: st.acceleration_m_s2 for lc, (_, st, _) in states.items()}
        for lc, solver in solvers.items():
            run, st, sp = states[lc]
            cases[(name, lc)] = slack_belt.apply(loop, _case_result(design, loop, solver, run, st,
                                                                      required[lc][0], sp=sp))
    from .defaults import assumed_default_warnings
    warnings = notes + list(cap.warnings) + assumed_default_warnings(design, cases, solvers_by, governing)
    warnings += slack_belt.warnings(cases)
    from .design_checks import evaluate_design_checks
    design_checks, check_notes = evaluate_design_checks(design, loop, cases, governing)
    return StaticResult(design.conveyor.name, loop, cap, cases, methods, tuple(load_cases), C,
                        design.installed_power_W, design.belt.speed_m_s, tuple(warnings) + check_notes, governing,
                        design_checks)


def _as_built_takeup(design: Design, solvers: dict[str, CaseSolver],
                     required: dict[str, tuple[float, LoopState, LoopState]]) -> tuple[str, float]:
    """The take-up as built, from the governing method: ("force", N) for gravity and winch
    take-ups (one force in every load case), ("mean", N) for a fixed one (one belt length:
    the same mean tension). Sized ones are rounded up by :func:`practical_takeup_force_N`."""
    given = design.takeup.given_force_N
    if design.takeup.type == "fixed":
        if given is not None:
            ref = solvers.get("full") or next(iter(solvers.values()))
            return "mean", ref.mean_tension_N(ref.state(given))
        mean = 0.0
        for lc, s in solvers.items():
            mean = max(mean, s.mean_tension_N(s.state(required[lc][0], False, required[lc][1].tension_N)))
        return "mean", 0.5 * practical_takeup_force_N(2.0 * mean)
    if given is not None:
        return "force", given
    return "force", practical_takeup_force_N(max(r[0] for r in required.values()))


def _design_states(design: Design, solvers: dict[str, CaseSolver],
                   as_built: tuple[str, float]) -> dict[str, tuple[LoopState, LoopState, LoopState]]:
    """Running, starting and stopping tensions of every load case under the take-up as built.

    A winch take-up that holds during braking (``[takeup] hold_when_braking`` with brakes)
    keeps the belt length through the stop: its stopping state has the running state's mean
    tension, like a fixed take-up's."""
    kind, value = as_built
    if kind == "mean":
        return {lc: tuple(s.state_for_mean_tension(value, mode) for mode in ("run", "start", "stop"))
                for lc, s in solvers.items()}
    held = design.takeup.type == "winch" and design.takeup.hold_when_braking and bool(design.brakes)
    out = {}
    for lc, s in solvers.items():
        # solved from the solver's own first guess, so the iteration count reported is the
        # tension-drag loop's own
        run = s.state(value, "run")
        stop = s.state_for_mean_tension(s.mean_tension_N(run), "stop") if held else s.state(value, "stop")
        out[lc] = (run, s.state(value, "start"), stop)
    return out


def _case_result(design: Design, loop: Loop, solver: CaseSolver, run: LoopState, st: LoopState,
                 required_force_N: float, sp: LoopState | None = None) -> CaseResult:
    d = design
    v = d.belt.speed_m_s
    nodes = loop.nodes
    T, Ts = run.tension_N, st.tension_N
    F_U = run.effective_tension_N
    # drives: motor power through each drive's efficiency, shared by installed power
    motor_W = 0.0
    for dr in d.drives:
        part = F_U * v * dr.installed_power_W / d.installed_power_W
        motor_W += part / dr.efficiency if part >= 0 else part * dr.efficiency
    drives = []
    for (dp, tight, slack, margin), (_, tight_s, slack_s, margin_s) in zip(solver.slip_margins(run),
                                                                          solver.slip_margins(st)):
        drives.append(DrivePulleyResult(dp.name, dp.share, run.drive_N[dp.segment], tight, slack, dp.friction,
                                        dp.wrap_rad, margin, st.drive_N[dp.segment], tight_s, slack_s, margin_s))
    T1 = max(dr.tight_N for dr in drives)
    T2 = min(dr.slack_N for dr in drives)
    slip = min(dr.slip_margin for dr in drives)
    slip_s = min(dr.slip_margin_start for dr in drives)
    carry_nodes = [n.index for n in nodes if n.strand == CARRY]
    return_nodes = [n.index for n in nodes if n.strand == RETURN]
    qB = d.belt.mass_kg_m
    sag_carry = max(solver.sag_requirement_N(i) for i in carry_nodes)
    sag_return = max(solver.sag_requirement_N(i) for i in return_nodes) if return_nodes else 0.0
    min_carry = float(min(T[i] for i in carry_nodes))
    min_return = float(min(T[i] for i in return_nodes)) if return_nodes else math.inf
    # sag at starting and stopping (the accelerating and decelerating belt): the same limits
    Tp = sp.tension_N if sp is not None else T
    need = solver.sag_requirements_N()
    ratios_c, ratios_r = [], []
    for s in loop.segments:
        if s.kind != "strand":
            continue
        t = min(T[s.start], T[s.end])
        q = qB + solver.material_kg_m[s.index] if s.strand == CARRY else qB
        (ratios_c if s.strand == CARRY else ratios_r).append(sag_ratio(s.idlers.spacing_m, q, t))
    main_total = float(run.main_N.sum())
    iso_total = float(solver.iso_main_N.sum())
    f_case = getattr(solver.method, "friction_factor", d.standard.f)
    eq_f = f_case * main_total / iso_total if iso_total > 0 else math.nan
    sf = belt_safety_factor(d.belt.breaking_strength_N, float(T.max()))
    sf_s = belt_safety_factor(d.belt.breaking_strength_N, float(Ts.max()))
    crit = d.criteria
    sf_start_req = crit.start_safety_factor_required or 2.0 / 3.0 * crit.belt_safety_factor_required
    m, lc = solver.method.name, solver.load_case
    checks = [
        Check("drive slip, running", slip, 1.0, "", slip >= 1.0, ">= 1", lc, m),
        Check("drive slip, starting", slip_s, 1.0, "", slip_s >= 1.0, ">= 1", lc, m),
        Check("belt safety factor, running", sf, crit.belt_safety_factor_required, "",
              sf >= crit.belt_safety_factor_required, f">= {crit.belt_safety_factor_required:g}", lc, m),
        Check("belt safety factor, starting", sf_s, sf_start_req, "", sf_s >= sf_start_req,
              f">= {sf_start_req:.3g}", lc, m),
    ]
    # sag: every node against its own requirement (the strand's idler pitch and the material
    # it carries in this load case: an empty incline of a declines-loaded case needs only the
    # empty belt's tension); the check reports the node with the least margin
    for when, Tw in (("", T), ("starting", Ts), ("stopping", Tp)):
        for strand, idx in (("carry", carry_nodes), ("return", return_nodes)):
            if not idx:
                continue
            i = min(idx, key=lambda k: Tw[k] - need[k])
            label = f"sag, {strand} strand{', ' + when if when else ''} (least tension)"
            checks.append(Check(label, float(Tw[i]) / 1e3, float(need[i]) / 1e3, "kN", Tw[i] >= need[i] - 1.0,
                                f">= {need[i] / 1e3:.2f}", lc, m, location=slack_belt.where(loop, i)))
    checks += [
        Check("installed power", abs(motor_W) / 1e3, d.installed_power_W / 1e3, "kW",
              abs(motor_W) <= d.installed_power_W, f"<= {d.installed_power_W / 1e3:.0f}", lc, m),
        Check("take-up force", run.takeup_force_N / 1e3, required_force_N / 1e3, "kN",
              run.takeup_force_N >= required_force_N - 2.0, f">= {required_force_N / 1e3:.2f}", lc, m),
    ]
    parts = {k: float(v.sum()) for k, v in run.main_parts_N.items()}
    return CaseResult(
        method=m, load_case=lc, tension_N=T, tension_start_N=Ts,
        segment_main_N=run.main_N, segment_main_parts_N=run.main_parts_N, segment_secondary_N=run.secondary_N,
        segment_special_N=run.special_N, segment_lift_N=run.lift_N,
        effective_tension_N=F_U, effective_tension_start_N=F_U + float(st.inertia_N.sum()),
        main_resistance_N=main_total, main_breakdown_N=parts,
        secondary_resistance_N=float(run.secondary_N.sum()), special_resistance_N=float(run.special_N.sum()),
        lift_resistance_N=float(run.lift_N.sum()), power_at_pulley_W=F_U * v, motor_power_W=motor_W,
        T1_N=T1, T2_N=T2, max_tension_N=float(T.max()), max_tension_start_N=float(Ts.max()),
        min_tension_N=float(T.min()), takeup_force_N=run.takeup_force_N, takeup_force_required_N=required_force_N,
        slip_margin=slip, slip_margin_start=slip_s, belt_safety_factor=sf, belt_safety_factor_start=sf_s,
        sag_min_tension_carry_N=sag_carry, sag_min_tension_return_N=sag_return,
        min_tension_carry_N=min_carry, min_tension_return_N=min_return,
        max_sag_ratio_carry=max(ratios_c, default=0.0), max_sag_ratio_return=max(ratios_r, default=0.0),
        equivalent_f=eq_f, iterations=run.iterations, drives=tuple(drives), checks=tuple(checks),
        tension_stop_N=Tp, start_acceleration_m_s2=st.acceleration_m_s2,
        stop_acceleration_m_s2=sp.acceleration_m_s2 if sp is not None else math.nan,
        secondary_basis=solver.secondary_basis, explicit_secondary_N=run.explicit_secondary_N,
        coefficient_secondary_N=run.coefficient_secondary_N, loading_inertia_N=solver.loading_inertia_N,
        friction_factor=f_case if solver.method.name == "iso5048" else math.nan,
    )
