"""Transient scenarios on the lumped belt loop: start, stop, braking, emergency stop,
aborted start, restart after braking, hold, VFD controlled stop.

Each scenario starts from the static design of the governing method
(``StaticResult.governing(load_case)``; the running tensions for the events from speed, the
at-rest tensions for a start), builds the drive, brake and take-up behaviour of its kind,
integrates with :func:`.integrator.simulate`, and returns plain data: time histories at the
stations, envelopes along the belt, checks with pass/fail (``Check`` with ``scenario`` and
``location`` set).

Drives (reduced to the belt at their pulley):

- ``vfd``: the speed follows the reference ramp (linear or sinusoidal S-curve) through a PI
  speed controller per drive pulley, with feed-forward of the drive's share of the drag
  (from the holding force at rest to the static drive force by 10 % of the speed: no force
  step at the start) and of the inertia of the whole loop; the force is limited to
  ``torque_limit`` x the rated motor torque. The gain of each drive is its share of
  ``M_loop / 0.5 s`` but at most half the gain at which its own discrete loop (drive mass
  against the impedance of its two strands, zero-order hold over the control interval)
  goes unstable, :func:`stable_speed_gain`.
- ``dol``: the induction motor curve with locked-rotor, pull-up and breakdown torque
  (:func:`.drives.motor_torque_ratio`), linearised about the present speed at every control
  step (force + local slope, so the steep curve near synchronous speed stays stable).
- ``fluid_coupling``: the motor at its rated speed drives the belt through a hydrodynamic
  coupling (:func:`.drives.fluid_coupling_torque_ratio`); the motor's inertia stays behind it.
- trip: the drive force goes to zero. Brakes: full torque through the gear ratio (and the
  gearbox, whose losses add to braking) after ``delay_s`` over ``ramp_s``, against the
  motion, holding at rest (the integrator's implicit Coulomb law). Holdback: a one-way stop
  of the drive pulley in the same implicit projection (zero creep).

Take-up: gravity (constant force; counterweight mass = force / (g x reeving), reflected
through the reeving, plus carriage and pulley), fixed (rigid), winch (the static force,
speed limited, locked from the stop command on when ``hold_when_braking``, as in the
paper's case study); carriage friction; the ends of ``travel_m`` are hard stops.

Drag: the static resistances of each segment at the nodes as Coulomb friction (exact at
rest: a stopped belt is held, with ``[dynamics] breakaway_factor`` x the running drag); the
main resistance follows the belt speed of each node as the analytical drag model's
indentation and idler rolling resistance do (:func:`drag_speed_factors`), and with the
analytical method the flexure part follows the element tensions (it goes as 1/T). Both are
updated every control step.

Damping: Kelvin-Voigt with the belt's loss factor holding at ``[dynamics]
damping_frequency_Hz``, by default the lowest natural frequency of the loop with the drive
pulleys and the take-up held (:func:`dominant_frequency_Hz`): the band where the transient
lives (a loss factor set at 1 Hz would give the 0.1-0.2 Hz modes of a long belt a tenth of
their damping).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable

import numba
import numpy as np
import pandas as pd

from ..model import Belt, Design, G, Scenario
from ..model.schema import spec_of
from ..static.checks import sag_min_tension_N
from ..static.results import Check, StaticResult
from ..static.tension import pulley_mass_kg
from .drives import fluid_coupling_torque_ratio, motor_torque_ratio, speed_reference, synchronous_speed_rpm
from .integrator import (Actuator, ChainModel, ControlState, SimulationResult, SlipDrive, TakeUp,
                         eta_from_loss_factor, simulate)
from .material import LoadLevels, MaterialTracker
from .mesh import Mesh, build_mesh

CONTROL_INTERVAL_S = 0.02  # drives under control (VFD speed loop, DOL curve)
DRAG_UPDATE_INTERVAL_S = 0.1  # only the speed- and tension-dependent drag to update
DAMPING_FREQUENCY_HZ = 1.0  # kept for callers; the default is now the loop's own frequency
STOP_SPEED_FRACTION = 0.01
SPEED_LOOP_TIME_S = 0.5  # closed-loop time constant aimed at by the VFD speed loop
DRAG_SPEED_FRACTIONS = (0.01, 0.05, 0.2, 0.5, 1.0)
MATERIAL_INTERVAL_S = 0.25  # material on the move is advanced at this interval (or CFL 0.5)
#: the time histories of a scenario (every node's displacement and velocity, every element's
#: tension, at the output interval) are kept within this many bytes: a one-hour run at 0.05 s
#: on BC101 would need 1.3 GB; beyond it the output interval is lengthened, with a warning
#: (the envelopes, peaks and their times still see every time step)
HISTORY_BUDGET_BYTES = 256e6


def history_bytes(out_dt: float, duration_s: float, n_nodes: int, n_elements: int) -> float:
    """Bytes of a run's time history at the output interval ``out_dt`` [s]: float64 values,
    2 per node (displacement, velocity), 1 per element (tension), 4 of the take-up, per sample."""
    return 8.0 * (2 * n_nodes + n_elements + 4) * (duration_s / out_dt + 2)


def history_output_interval_s(out_dt: float, duration_s: float, n_nodes: int, n_elements: int,
                              budget_bytes: float = HISTORY_BUDGET_BYTES) -> float:
    """The output interval [s] that keeps the history of a run within ``budget_bytes``:
    ``out_dt`` if it fits, else the next multiple of it that does (float64 histories of
    2 values per node, 1 per element and the take-up's 4 per sample).

    >>> history_output_interval_s(0.05, 60.0, 739, 738)
    0.05
    >>> history_output_interval_s(0.05, 3600.0, 739, 738)   # one hour of BC101: 1.3 GB at 0.05 s
    0.25
    """
    need = history_bytes(out_dt, duration_s, n_nodes, n_elements)
    if need <= budget_bytes:
        return out_dt
    k = math.ceil(need / budget_bytes)
    return round(out_dt * k, 9)


@dataclass
class ScenarioResult:
    """One simulated scenario: histories at the stations, envelopes, checks (SI)."""

    name: str
    kind: str
    load_case: str
    method: str
    mesh: Mesh
    time_s: np.ndarray
    station_tension_N: dict[str, np.ndarray]
    station_velocity_m_s: dict[str, np.ndarray]
    takeup_travel_m: np.ndarray
    takeup_tension_N: np.ndarray
    drive_force_N: dict[str, np.ndarray]
    drive_power_W: dict[str, np.ndarray]
    slip_margin: dict[str, np.ndarray]
    element_tension_N: np.ndarray  # (n_out, elements): every element at every output time
    node_velocity_m_s: np.ndarray  # (n_out, nodes)
    node_displacement_m: np.ndarray  # (n_out, nodes)
    element_T_max_N: np.ndarray
    element_T_min_N: np.ndarray
    element_T_max_time_s: np.ndarray
    element_T_min_time_s: np.ndarray
    event_time_s: float | None
    checks: tuple[Check, ...]
    energy_error: float | None
    sim: SimulationResult = field(repr=False)
    #: assumptions and defaults that changed this result, each naming its field
    warnings: tuple[str, ...] = ()
    #: per drive pulley: motor-shaft torque of all its motors [N m] and relative travel of
    #: the belt against the pulley surface [m] (0 while the belt grips)
    drive_torque_Nm: dict[str, np.ndarray] = field(default_factory=dict)
    drive_slip_travel_m: dict[str, np.ndarray] = field(default_factory=dict)
    #: per drive pulley: its share of the total drive force over time [-]
    drive_share: dict[str, np.ndarray] = field(default_factory=dict)
    #: wave speed per strand for this scenario's load and initial state [m/s]
    wave_speed_m_s: dict[str, float] = field(default_factory=dict)
    damping_frequency_Hz: float = math.nan
    drive_stop_time_s: float | None = None  # the first drive pulley below 1 % of the speed
    rollback_m: float = 0.0  # the largest backward travel of the (first) drive pulley
    belt_rollback_m: float = 0.0  # the largest backward travel of any point of the belt (elastic recoil too)
    takeup_end_stop_s: float = 0.0  # time the carriage spent on an end stop
    events: dict[str, float] = field(default_factory=dict)  # "trip", "brakes set", "at rest", ...
    initial_tension_N: np.ndarray | None = None  # (elements,) at t = 0
    #: material on the move, (n, 5) at the control steps: time [s], on the belt, fed,
    #: discharged over the head, spilled back over the tail [kg]
    material_history: np.ndarray | None = None

    @property
    def max_tension_N(self) -> float:
        return float(self.element_T_max_N.max())

    @property
    def min_tension_N(self) -> float:
        return float(self.element_T_min_N.min())

    @property
    def plot_end_s(self) -> float:
        """End of the time axis that fits the event [s]: the moment the belt is at rest (a
        stop) or at speed (a start) plus 30 % or 5 s, whichever is more, within the run; the
        whole run when neither happens (a hold, a stop that never ends). Every front end's
        plots use it, so a 60 s run whose belt stops at 14 s is not three quarters flat line.

        >>> from types import SimpleNamespace as R
        >>> ScenarioResult.plot_end_s.fget(R(time_s=[0.0, 60.0], events={"trip": 0.0, "at rest": 14.4}))
        19.4
        >>> ScenarioResult.plot_end_s.fget(R(time_s=[0.0, 90.0], events={"at speed": 56.0}))
        72.8
        >>> ScenarioResult.plot_end_s.fget(R(time_s=[0.0, 60.0], events={"trip": 0.0}))
        60.0
        """
        t_end = float(self.time_s[-1])
        ends = [v for k, v in (self.events or {}).items() if k in ("at rest", "at speed")]
        if ends:
            return round(min(t_end, max(1.3 * max(ends), max(ends) + 5.0)), 9)
        return t_end

    @property
    def takeup_travel_range_m(self) -> float:
        return float(self.takeup_travel_m.max() - self.takeup_travel_m.min())

    @property
    def drive_slip_m(self) -> float:
        """The largest relative travel of the belt on any drive pulley [m]."""
        return max((float(np.max(np.abs(s))) for s in self.drive_slip_travel_m.values()), default=0.0)

    def location_of_element(self, j: int) -> str:
        """A station name if element ``j`` is a station's, else ``chainage X m (strand)``."""
        return element_location(self.mesh, int(j))

    def element_strain(self) -> np.ndarray:
        """(n_out, elements) strain of every element from its tension-strain law."""
        out = np.empty_like(self.element_tension_N)
        for k, tab in enumerate(self.mesh.tables):
            sel = self.mesh.table_index == k
            if np.any(sel):
                out[:, sel] = tab.strain(self.element_tension_N[:, sel])
        return out

    def time_series_frame(self) -> pd.DataFrame:
        """Columns: time_s, tension_kN@STATION, velocity_m_s@STATION, takeup_travel_m,
        takeup_tension_kN, drive_force_kN@DRIVE, drive_power_kW@DRIVE, drive_torque_kNm@DRIVE,
        drive_slip_m@DRIVE."""
        data = {"time_s": self.time_s}
        for k, v in self.station_tension_N.items():
            data[f"tension_kN@{k}"] = v / 1e3
        for k, v in self.station_velocity_m_s.items():
            data[f"velocity_m_s@{k}"] = v
        data["takeup_travel_m"] = self.takeup_travel_m
        data["takeup_tension_kN"] = self.takeup_tension_N / 1e3
        for k, v in self.drive_force_N.items():
            data[f"drive_force_kN@{k}"] = v / 1e3
        for k, v in self.drive_power_W.items():
            data[f"drive_power_kW@{k}"] = v / 1e3
        for k, v in self.drive_torque_Nm.items():
            data[f"drive_torque_kNm@{k}"] = v / 1e3
        for k, v in self.drive_slip_travel_m.items():
            data[f"drive_slip_m@{k}"] = v
        return pd.DataFrame(data)

    def envelope_frame(self) -> pd.DataFrame:
        """One row per element: position, static, max and min tension and when."""
        m = self.mesh
        mid_s = 0.5 * (m.chain_s_m[:-1] + m.chain_s_m[1:])
        mid_c = 0.5 * (m.node_chainage_m[:-1] + m.node_chainage_m[1:])
        names = {n: k for k, n in m.stations.items()}
        return pd.DataFrame({
            "station": [names.get(i, "") for i in range(m.n_elements)],
            "distance_m": mid_s,
            "chainage_m": mid_c,
            "strand": m.node_strand[1:],
            "static_tension_kN": m.static_tension_N / 1e3,
            "max_tension_kN": self.element_T_max_N / 1e3,
            "min_tension_kN": self.element_T_min_N / 1e3,
            "max_time_s": self.element_T_max_time_s,
            "min_time_s": self.element_T_min_time_s,
        })


# -- building the model ---------------------------------------------------------------------
def _static_case(result: StaticResult, load_case: str):
    """The governing method's solution (issue 9: one method sizes, judges and starts the
    dynamics)."""
    return result.governing(load_case)


def element_location(mesh: Mesh, j: int) -> str:
    """Station name of element ``j`` (the element a station reads), else its chainage and strand."""
    drive_nodes = {dp.node for dp in mesh.drives}
    for name, node in mesh.stations.items():
        if station_element(mesh, node, drive_nodes) == j:
            return name
    c = 0.5 * (mesh.node_chainage_m[j] + mesh.node_chainage_m[j + 1])
    return f"chainage {c:.0f} m ({mesh.node_strand[j + 1]})"


def at_rest_tensions(mesh: Mesh) -> np.ndarray:
    """Element tensions of the belt standing still before a start: only gravity and the
    take-up act (drag is zero at rest), so the tension rises by the lift from the take-up
    round the loop, and the drive pulleys (held by their brakes or holdbacks) take the lift
    of the material that does not cancel round the closed loop, shared as the drives are."""
    at_drive = _holding_forces(mesh)
    T = np.empty(mesh.n_elements)
    t = 0.5 * mesh.takeup_force_N
    for j in range(mesh.n_elements):
        if j > 0:
            t -= mesh.gravity_N[j] + at_drive.get(j, 0.0)
        T[j] = t
    return np.maximum(T, 0.0)


def _holding_forces(mesh: Mesh) -> dict[int, float]:
    """Force each drive pulley holds at rest (node -> N): its share of the net lift."""
    lift_total = -float(mesh.gravity_N.sum())
    return {dp.node: dp.share * lift_total for dp in mesh.drives}


def takeup_mass_kg(design: Design, force_N: float) -> float:
    """Mass of the take-up reduced to the carriage [kg].

    Gravity: counterweight M = F / (g r) (``mass_kg`` when given), moving r times as far as
    the carriage with reeving r, so it counts M r^2; plus the carriage and the take-up
    pulley (``carriage_mass_kg``, the pulley's mass, default by :func:`pulley_mass_kg`).
    Winch: carriage and pulley (the winch's own inertia is not modelled).

    Hand check (tests/functional/test_dynamics_scenarios.py): 100 kN on the pulley, reeving
    2: M = 100e3 / (9.81 x 2) = 5097 kg, reflected 5097 x 4 = 20387 kg, + 500 kg carriage
    + 1000 kg pulley = 21887 kg.
    """
    tu = design.takeup
    k = [p.name for p in design.pulleys].index(tu.pulley)
    base = tu.carriage_mass_kg + pulley_mass_kg(design, k)
    if tu.type != "gravity":
        return base
    M = tu.mass_kg if tu.mass_kg is not None else force_N / (G * tu.reeving)
    return base + M * tu.reeving ** 2


def _takeup(design: Design, mesh: Mesh, lock_from_s: float | None) -> tuple[TakeUp, list[str]]:
    tu = design.takeup
    warn: list[str] = []
    if tu.type == "fixed":
        return TakeUp(kind="fixed"), warn
    mass = takeup_mass_kg(design, mesh.takeup_force_N)
    u_min, u_max = -math.inf, math.inf
    if tu.travel_m is not None:
        start = tu.start_position_m
        if start is None:
            start = 0.5 * tu.travel_m
            warn.append(f"takeup.start_position_m: not given, the carriage starts at mid-travel "
                        f"({start:g} m of {tu.travel_m:g} m) (assumed)")
        u_min, u_max = -start, tu.travel_m - start
    common = dict(mass=mass, friction=tu.carriage_friction_N, u_min=u_min, u_max=u_max)
    if tu.type == "gravity":
        return TakeUp(kind="gravity", force=mesh.takeup_force_N, **common), warn
    lock = [(lock_from_s, math.inf)] if (lock_from_s is not None and tu.hold_when_braking) else []
    return TakeUp(kind="winch", force=mesh.takeup_force_N, speed_limit=tu.winch_speed_m_s, lock=lock,
                  **common), warn


def _brake_actuators(mesh: Mesh, t_on_s: float, delay_override: float | None = None) -> list[Actuator]:
    acts = []
    for b in mesh.brakes:
        delay = b.delay_s if delay_override is None else delay_override
        t0 = t_on_s + delay
        times = [0.0, t0, t0 + max(b.ramp_s, 1e-6)]
        acts.append(Actuator(node=b.node, kind="brake", times=times, values=[0.0, 0.0, b.force_N]))
    return acts


def _brakes_set_time(mesh: Mesh, t_on_s: float, delay_override: float | None = None) -> float | None:
    if not mesh.brakes:
        return None
    return t_on_s + min(b.delay_s if delay_override is None else delay_override for b in mesh.brakes)


@lru_cache(maxsize=32)
def drag_speed_factors(design: Design) -> tuple[np.ndarray, np.ndarray]:
    """(speeds [m/s], factors (3, n)) of the main resistance against belt speed for the drag
    classes carry loaded, carry empty and return: the analytical drag model's indentation
    plus idler rolling resistance per idler set at that speed over its value at the design
    speed (the flexure parts do not depend on speed). The f-factor methods (ISO 5048, CEMA)
    have no speed law of their own, so their running drag is scaled by the same factors."""
    from ..static.loop import CARRY, RETURN
    from ..static.methods.analytical import AnalyticalMain

    v = design.belt.speed_m_s
    speeds = np.array([f * v for f in DRAG_SPEED_FRACTIONS])
    vals = np.empty((3, speeds.size))
    # the drag model is evaluated on a Design, whose belt speed has a lower bound; below it the
    # drag is held at its value there (the speed law is flat near standstill: idler seal drag)
    v_floor = next(s.minimum for s in spec_of(Belt) if s.attr == "speed_m_s")
    for k, sp in enumerate(speeds):
        d = dataclasses.replace(design, belt=dataclasses.replace(design.belt, speed_m_s=max(float(sp), v_floor)))
        a = AnalyticalMain(d)
        for c, (strand, q) in enumerate(((CARRY, design.material_load_kg_m), (CARRY, 0.0), (RETURN, 0.0))):
            ind, rolling, _ = a._per_set(strand, float(q), 0.0)
            vals[c, k] = ind + rolling
    return speeds, vals / np.maximum(vals[:, -1:], 1e-12)


@numba.njit(cache=True)
def _drag_pass(fixed, dspeed_eff, dspeed, tracked, dependent, tension, floor, flex, v, dclass,
               speeds, factors, slopes, breakaway, phi, coulomb, coulomb_rest):
    """:meth:`DriveController.update_drag` in one pass (a control interval used to spend ~20 us
    in numpy calls here): ``run = fixed [+ dspeed_eff - dspeed] [+ flexure halves]``,
    ``coulomb = max(run - dspeed_eff (1 - phi(|v|)), 0)``, ``coulomb_rest = breakaway run``;
    the flexure part ``flex / max(T, floor)`` of each element goes half to each of its nodes."""
    N = v.shape[0]
    M = tension.shape[0]
    ns = speeds.shape[0]
    for i in range(N):
        r = fixed[i]
        if tracked:
            r += dspeed_eff[i] - dspeed[i]
        coulomb_rest[i] = r  # (scratch: run)
    if dependent:
        for j in range(M):
            coulomb_rest[j] += 0.5 * (flex[j] / max(tension[j], floor[j]))
        for j in range(M):
            coulomb_rest[j + 1] += 0.5 * (flex[j] / max(tension[j], floor[j]))
    for i in range(N):
        r = coulomb_rest[i]
        # phi = np.interp(|v|, speeds, factors[c]) with numpy's own formula (numpy/_core/src/
        # multiarray/compiled_base.c, arr_interp): held at the ends, slope_j (x - xp_j) + fp_j
        # inside, slopes[c, j] = (fp[c, j+1] - fp[c, j]) / (xp[j+1] - xp[j]) precomputed
        x = abs(v[i])
        c = dclass[i]
        if x >= speeds[ns - 1]:
            p = factors[c, ns - 1]
        elif x < speeds[0]:
            p = factors[c, 0]
        else:
            k = 0
            while speeds[k + 1] <= x:  # speeds[k] <= x < speeds[k + 1] (a handful of speeds)
                k += 1
            p = slopes[c, k] * (x - speeds[k]) + factors[c, k]
            if math.isnan(p):
                p = slopes[c, k] * (x - speeds[k + 1]) + factors[c, k + 1]
                if math.isnan(p) and factors[c, k] == factors[c, k + 1]:
                    p = factors[c, k]
        phi[i] = p
        coulomb[i] = max(r - dspeed_eff[i] * (1.0 - p), 0.0)
        coulomb_rest[i] = r * breakaway


def stable_speed_gain(drive_mass_kg: float, impedance_N_s_m: float, interval_s: float) -> float:
    """Largest proportional speed gain [N s/m] for which the sampled speed loop of one drive
    stays stable, with a gain margin of 2.

    The drive pulley (mass m) works into the belt's two strands, seen as their impedance
    Z = sum m' c (a dashpot, physics.md §5), so over one control interval dt its speed obeys
    m v' = F - Z v: with a zero-order hold, v_{n+1} = a v_n + (1 - a) F_n / Z,
    a = exp(-Z dt / m). Proportional control F = k (v_ref - v) puts the pole at a - (1 - a) k / Z,
    inside the unit circle for k < Z (1 + a) / (1 - a); half of that is returned.

    >>> round(stable_speed_gain(1e5, 6e5, 0.02) / 6e5, 3)   # a = 0.887: k < 16.69 Z
    8.343
    """
    a = math.exp(-impedance_N_s_m * interval_s / drive_mass_kg)
    return 0.5 * impedance_N_s_m * (1.0 + a) / max(1.0 - a, 1e-12)


def m0_fraction(mesh: Mesh) -> float:
    """The master's rated force over its share of the total rated force (1 when the shares
    follow the ratings): scales the master's speed-loop force so that master + followers
    deliver the whole loop's force."""
    total = sum(dp.rated_force_N for dp in mesh.drives)
    d0 = mesh.drives[0]
    return (d0.rated_force_N / total) / d0.share if total > 0 and d0.share > 0 else 1.0


def _drive_impedance(mesh: Mesh, node: int) -> float:
    """Impedance sum sqrt(EA m') of the two strands at a node [N s/m]."""
    mpm = mesh.mass_per_m_kg_m
    out = 0.0
    for nb in (node - 1, node + 1):
        if 0 <= nb < mesh.n_nodes:
            out += math.sqrt(mesh.EA_N * float(mpm[nb]))
    return out


class DriveController:
    """Drive forces every control step: VFD speed control, DOL motor curve, fluid couplings,
    trips; and the speed- and tension-dependent drag update."""

    def __init__(self, design: Design, mesh: Mesh, mode: str, *, ramp_s: float = 0.0, s_curve: bool = True,
                 start_at_s: float = 0.0, trip_at_s: float = math.inf, v_start: float = 0.0,
                 v_target: float | None = None, interval_s: float = CONTROL_INTERVAL_S,
                 tracker: MaterialTracker | None = None, feeding_until_s: float = math.inf):
        self.m = mesh
        self.mode = mode  # "run" (hold speed), "start" (ramp from v_start to v_target), "off"
        self.ramp_s, self.s_curve = ramp_s, s_curve
        self.start_at = start_at_s
        self.trip_at = trip_at_s
        self.v_start = v_start
        self.v = design.belt.speed_m_s
        self.v_target = self.v if v_target is None else v_target
        self.total_mass = float(mesh.mass_kg.sum())
        self.F_U = sum(dp.static_force_N for dp in mesh.drives)
        hold = _holding_forces(mesh)
        self.F_hold = np.array([hold.get(dp.node, 0.0) for dp in mesh.drives])
        self.integral = np.zeros(len(mesh.drives))
        self.kp = np.zeros(len(mesh.drives))
        for k, dp in enumerate(mesh.drives):
            wanted = dp.share * self.total_mass / SPEED_LOOP_TIME_S
            self.kp[k] = min(wanted, stable_speed_gain(float(mesh.mass_kg[dp.node]), _drive_impedance(mesh, dp.node),
                                                       interval_s))
        self.ki = self.kp / 2.0
        self.prev_t = None
        self.prev_material_t = None
        self._free_idx = None
        l_min = float(tracker.L.min()) if tracker is not None and tracker.L.size else float(mesh.length_m.min())
        self._material_interval = min(MATERIAL_INTERVAL_S, 0.5 * l_min / self.v)
        self.forces = np.zeros(len(mesh.drives))
        self.dependent = bool(np.any(mesh.flexure_coef_N2 > 0))
        self.speeds, self.factors = drag_speed_factors(design)
        self.breakaway = design.dynamics.breakaway_factor
        self.master_slave = design.dynamics.load_sharing == "master_slave" and len(mesh.drives) > 1
        self._cls = [np.nonzero(mesh.drag_class == c)[0] for c in range(3)]
        self._run = np.empty(mesh.n_nodes)
        self._phi = np.ones(mesh.n_nodes)
        self._dspeed = np.asarray(mesh.drag_speed_N, dtype=float)
        self._floor = np.maximum(mesh.element_tension_floor_N, 1.0)
        self._dspeed_eff = self._dspeed.copy()
        self._fast_drag = None  # decided at the first call (update_drag)
        self.tracker = tracker
        self.feeding_until = feeding_until_s
        self._drive_nodes = np.array([dp.node for dp in mesh.drives], dtype=int)
        inner = [k for k, dp in enumerate(mesh.drives) if 0 < dp.node < mesh.n_nodes - 1]
        self._slip_index = {k: n for n, k in enumerate(inner)}

    def reference(self, t: float) -> float:
        if self.mode == "run":
            return self.v
        if t < self.start_at:
            return self.v_start
        return speed_reference(t - self.start_at, self.ramp_s, self.v_target, self.s_curve, self.v_start)

    def __call__(self, t: float, st: ControlState) -> None:
        dt = CONTROL_INTERVAL_S if self.prev_t is None else max(t - self.prev_t, 1e-9)
        self.prev_t = t
        m = self.m
        master_F = None
        for k, dp in enumerate(m.drives):
            node = dp.node
            st.viscous[node] = 0.0
            if (self.master_slave and k > 0 and master_F is not None and dp.drives[0].control == "vfd"
                    and not (self.mode == "off" or t >= self.trip_at)):
                # torque follower: the master's force per unit of rated force
                limit = dp.drives[0].torque_limit * dp.rated_force_N
                F = min(max(master_F * dp.rated_force_N / m.drives[0].rated_force_N, -limit), limit)
                st.f_ext[node] = F
                self.forces[k] = F
                continue
            if self.mode == "off" or t >= self.trip_at or (self.mode == "start" and t < self.start_at
                                                           + min(dr.delay_s for dr in dp.drives)):
                st.f_ext[node] = 0.0
                self.forces[k] = 0.0
            else:
                control = dp.drives[0].control
                if control == "dol":
                    self._curve(k, dp, st, False)
                elif control == "fluid_coupling":
                    self._curve(k, dp, st, True)
                else:
                    self._vfd(k, dp, t, dt, st)
            if k == 0:
                master_F = self.forces[0]
        if self.tracker is not None:
            self._move_material(t, dt, st)
        self.update_drag(st)

    def _move_material(self, t: float, dt: float, st: ControlState) -> None:
        """Advance the material with the belt; its weight change goes into the external forces."""
        tr = self.tracker
        v_drive = self._pulley_speed(0, self.m.drives[0], st) if self.m.drives else float(st.v[0])
        feeding = t < self.feeding_until and v_drive >= 0.9 * self.v
        moved = self.prev_material_t is None
        if self.prev_material_t is None:
            self.prev_material_t = t
        elif t - self.prev_material_t >= self._material_interval - 1e-9:
            # every MATERIAL_INTERVAL_S (at most half an element's travel: CFL <= 0.5)
            moved = tr.step(self.prev_material_t, st.v, t - self.prev_material_t, feeding)
            self.prev_material_t = t
        if self._free_idx is None:
            is_drive = np.isin(tr.idx, self._drive_nodes)
            self._free_idx, self._free_sel = tr.idx[~is_drive], ~is_drive
            self._drv_idx, self._drv_sel = tr.idx[is_drive], is_drive
            self._levels = LoadLevels(self.m, tr)
            # a drive node keeps its mass (the slip model splits it into belt and rotor)
            self._mass_base = self.m.mass_kg[self._free_idx] - tr.m0[self._free_sel]
        if moved:
            self._df = tr.gravity_change_N()
            self._dspeed_eff[tr.idx] = self._dspeed[tr.idx] * tr.drag_factor()
            # the belt's inertia and sag law follow the material (module doc of .material)
            st.mass_update = (self._free_idx, self._mass_base + tr.m[self._free_sel])
            st.table_update = self._levels.update(tr)
            # (the free nodes' external force is nobody else's: it holds until the next step)
            st.f_ext[self._free_idx] = self._df[self._free_sel]
            self._df_drv = self._df[self._drv_sel]
        if self._drv_idx.size:  # a drive node's force is set anew at every call
            st.f_ext[self._drv_idx] += self._df_drv

    def update_drag(self, st: ControlState) -> None:
        """Coulomb drag at every node from its speed (main resistance) and the element
        tensions (flexure); the capacity at rest from the breakaway factor.

        One compiled pass over the nodes (:func:`_drag_pass`) when every node has a drag class
        and the rest capacity is kept (the scenarios' case); the numpy form otherwise (the two
        give the same numbers: same operations in the same order)."""
        if self._fast_drag is None:
            self._fast_drag = (st.coulomb_rest is not None and self.m.drag_class is not None
                               and st.tension.shape[0] == st.v.shape[0] - 1
                               and bool(np.all((self.m.drag_class >= 0) & (self.m.drag_class < 3))))
            if self._fast_drag:
                self._dclass = np.ascontiguousarray(self.m.drag_class, dtype=np.int64)
                self._factors2 = np.ascontiguousarray(self.factors, dtype=float)
                self._speeds1 = np.ascontiguousarray(self.speeds, dtype=float)
                self._slopes = np.ascontiguousarray((self._factors2[:, 1:] - self._factors2[:, :-1])
                                                    / (self._speeds1[1:] - self._speeds1[:-1]))
                self._fixed = np.ascontiguousarray(self.m.drag_fixed_N, dtype=float)
                self._flex = np.ascontiguousarray(self.m.flexure_coef_N2, dtype=float)
        if self._fast_drag:
            _drag_pass(self._fixed, self._dspeed_eff, self._dspeed, self.tracker is not None,
                       self.dependent, st.tension, self._floor, self._flex, st.v, self._dclass,
                       self._speeds1, self._factors2, self._slopes, float(self.breakaway), self._phi,
                       st.coulomb, st.coulomb_rest)
            return
        m = self.m
        run = self._run
        run[:] = m.drag_fixed_N
        if self.tracker is not None:  # the main resistance follows the material on the belt
            run += self._dspeed_eff - self._dspeed
        if self.dependent:
            T = np.maximum(st.tension, self._floor)
            fe = m.flexure_coef_N2 / T
            run[:-1] += 0.5 * fe
            run[1:] += 0.5 * fe
        speed = np.abs(st.v)
        phi = self._phi
        for c, idx in enumerate(self._cls):
            if idx.size:
                phi[idx] = np.interp(speed[idx], self.speeds, self.factors[c])
        # drag = run - drag_speed (1 - phi), never below zero
        np.maximum(run - self._dspeed_eff * (1.0 - phi), 0.0, out=st.coulomb)
        if st.coulomb_rest is not None:
            np.multiply(run, self.breakaway, out=st.coulomb_rest)

    def _pulley_speed(self, k: int, dp, st: ControlState) -> float:
        """The drive pulley's surface speed (the motor's, what a drive measures)."""
        if st.rotor_v is not None and k in self._slip_index:
            return float(st.rotor_v[self._slip_index[k]])
        return float(st.v[dp.node])

    def _vfd(self, k: int, dp, t: float, dt: float, st: ControlState) -> None:
        v_ref = self.reference(t)
        a_ref = (self.reference(t + 0.01) - v_ref) / 0.01
        err = v_ref - self._pulley_speed(k, dp, st)
        # drag feed-forward: from the holding force at rest to the static drive force by
        # 10 % of the speed (no force step when the brakes hand over to the motors)
        frac = min(1.0, abs(v_ref) / (0.1 * self.v))
        ff = self.F_hold[k] + frac * (dp.share * self.F_U - self.F_hold[k]) + dp.share * self.total_mass * a_ref
        F = ff + self.kp[k] * err + self.ki[k] * self.integral[k]
        if self.master_slave and k == 0:
            # the master's force is copied to the followers by rating: it carries its own
            # fraction of the loop's feed-forward and correction
            F *= m0_fraction(self.m)
        limit = dp.drives[0].torque_limit * dp.rated_force_N
        if -limit < F < limit:
            self.integral[k] += err * dt  # no wind-up while limited
        F = min(max(F, -limit), limit)
        st.f_ext[dp.node] = F
        self.forces[k] = F

    def _curve(self, k: int, dp, st: ControlState, coupling: bool) -> None:
        """DOL motor curve or fluid coupling, linearised: force F0 + slope (v - v_now)."""
        dr = dp.drives[0]
        n_rated = dr.motor_speed_rpm
        n_sync = synchronous_speed_rpm(n_rated)
        s_rated = 1.0 - n_rated / n_sync
        w_ref = (n_rated if coupling else n_sync) * 2 * math.pi / 60.0
        v = self._pulley_speed(k, dp, st)
        rated_torque = sum(d.count * d.motor_power_W / (n_rated * 2 * math.pi / 60) for d in dp.drives)

        def force(vel):
            s = 1.0 - vel * dp.ratio / dp.radius_m / w_ref
            if coupling:
                ratio = fluid_coupling_torque_ratio(s, dr.coupling_slip, dr.torque_limit)
            else:
                ratio = motor_torque_ratio(s, s_rated, dr.locked_rotor_torque, dr.pull_up_torque, dr.breakdown_torque)
            return ratio * rated_torque * dp.ratio * dr.efficiency / dp.radius_m

        F0 = force(v)
        dv = 1e-3
        slope = -(force(v + dv) - F0) / dv  # >= 0 on the stable side of the curve
        slope = max(slope, 0.0)
        st.f_ext[dp.node] = F0 + slope * v
        st.viscous[dp.node] = slope
        self.forces[k] = F0


# -- running --------------------------------------------------------------------------------
def station_element(mesh: Mesh, node: int, drive_nodes: set[int]) -> int:
    if node in drive_nodes and node > 0:
        return node - 1
    return min(node, mesh.n_elements - 1)


def _record(mesh: Mesh) -> tuple[list[int], list[int], dict[str, tuple[int, int]]]:
    """Every node and element is recorded at the output interval; for each station its
    (node, element)."""
    drive_nodes = {dp.node for dp in mesh.drives}
    where = {name: (node, station_element(mesh, node, drive_nodes)) for name, node in mesh.stations.items()}
    return list(range(mesh.n_nodes)), list(range(mesh.n_elements)), where


def _strain(mesh: Mesh, T: np.ndarray) -> np.ndarray:
    out = np.empty(mesh.n_elements)
    for k, tab in enumerate(mesh.tables):
        sel = mesh.table_index == k
        if np.any(sel):
            out[sel] = tab.strain(T[sel])
    return out


def _tangent(mesh: Mesh, strain: np.ndarray) -> np.ndarray:
    out = np.empty(mesh.n_elements)
    for k, tab in enumerate(mesh.tables):
        sel = mesh.table_index == k
        if np.any(sel):
            out[sel] = tab.tangent(strain[sel])
    return out


def strand_wave_speeds(mesh: Mesh, strain: np.ndarray) -> dict[str, float]:
    """Wave speed of each strand for a state [m/s]: its length over the travel time
    sum h_j / c_j, c_j = sqrt(E_t,j / m'_j) (Harrison, the paper's eq. 9, with the tangent
    stiffness of the sag law at the element's strain, so sag slows the wave, and m' the belt,
    idler and coupled material mass of the load case)."""
    Et = np.maximum(_tangent(mesh, strain), 1e-9)
    mpm = 0.5 * (mesh.mass_per_m_kg_m[:-1] + mesh.mass_per_m_kg_m[1:])
    c = np.sqrt(Et / mpm)
    strand = np.array(mesh.node_strand[1:])
    out = {}
    for name in ("carry", "return"):
        sel = strand == name
        if np.any(sel):
            out[name] = float(mesh.length_m[sel].sum() / np.sum(mesh.length_m[sel] / c[sel]))
    return out


def dominant_frequency_Hz(mesh: Mesh, strain: np.ndarray) -> float:
    """Lowest natural frequency [Hz] of the loop's longitudinal vibration with the drive
    pulleys and the take-up ends held: the eigenvalue problem K phi = w^2 M phi of the lumped
    chain (tangent stiffness E_t / h at the given strains), tridiagonal because the loop is cut
    at the take-up; solved with ``scipy.linalg.eigh_tridiagonal``."""
    from scipy.linalg import eigh_tridiagonal

    k = np.maximum(_tangent(mesh, strain), 1e-3 * mesh.EA_N) / mesh.length_m
    N = mesh.n_nodes
    fixed = np.zeros(N, bool)
    fixed[[0, N - 1] + [dp.node for dp in mesh.drives]] = True
    diag = np.zeros(N)
    diag[:-1] += k
    diag[1:] += k
    keep = np.nonzero(~fixed)[0]
    m = mesh.mass_kg
    d = diag[keep] / m[keep]
    # off-diagonal between consecutive kept nodes (0 where a held node separates them)
    e = np.zeros(max(keep.size - 1, 0))
    for n in range(keep.size - 1):
        i, j = keep[n], keep[n + 1]
        if j == i + 1:
            e[n] = -k[i] / math.sqrt(m[i] * m[j])
    if keep.size == 0:
        return math.nan
    w2 = eigh_tridiagonal(d, e, eigvals_only=True, select="i", select_range=(0, 0))
    return float(math.sqrt(max(w2[0], 0.0)) / (2.0 * math.pi))


def _model(design: Design, mesh: Mesh, strain0: np.ndarray, takeup: TakeUp, brakes: list[Actuator],
           eta: float) -> ChainModel:
    one_way = [dp.node for dp in mesh.drives if any(dr.holdback for dr in dp.drives)]
    # material on the move may empty any carry node but a drive's (DriveController._move_material)
    drive_nodes = [dp.node for dp in mesh.drives]
    emptied = np.asarray(mesh.material_kg, dtype=float).copy() if mesh.material_kg is not None \
        else np.zeros(mesh.n_nodes)
    emptied[drive_nodes] = 0.0
    return ChainModel(mass=mesh.mass_kg, mass_min=mesh.mass_kg - emptied, length=mesh.length_m, tables=mesh.tables, table_index=mesh.table_index,
                      closed=False, strain0=strain0, eta=eta, f_const=mesh.gravity_N, coulomb=mesh.drag_N,
                      actuators=brakes, takeup=takeup, one_way=one_way, breakaway=design.dynamics.breakaway_factor,
                      slip_drives=slip_drives(design, mesh))


def slip_drives(design: Design, mesh: Mesh) -> list[SlipDrive]:
    """Every drive pulley as a friction coupling between belt and rotor (Euler-Eytelwein,
    e^(mu theta) with the least lagging friction of its drives and the pulley's wrap)."""
    out = []
    for dp in mesh.drives:
        if not 0 < dp.node < mesh.n_nodes - 1:
            continue
        mu = min(d.lagging_friction for d in dp.drives)
        wrap = next(p.wrap_rad for p in design.pulleys if p.name == dp.name)
        m_node = float(mesh.mass_kg[dp.node])
        out.append(SlipDrive(node=dp.node, rotor_mass=min(max(dp.reflected_mass_kg, 1e-6 * m_node), 0.999 * m_node),
                             friction_ratio=math.exp(mu * wrap) - 1.0))
    return out


def _warnings(design: Design, scenario: Scenario, method_note: str | None, damping_note: str | None) -> list[str]:
    out = []
    if method_note:
        out.append(method_note)
    if damping_note:
        out.append(damping_note)
    defaults = {f.attr: f.default for f in type(design.drives[0]).SPEC} if design.drives else {}
    for dr in design.drives:
        if dr.control == "dol":
            for attr in ("locked_rotor_torque", "pull_up_torque", "breakdown_torque"):
                if getattr(dr, attr) == defaults.get(attr):
                    out.append(f"drives.{attr} ({dr.name}): {getattr(dr, attr):g} x rated torque, the default "
                               "(assumed) shapes the DOL motor curve")
        if dr.control == "fluid_coupling":
            if dr.coupling_slip == defaults.get("coupling_slip"):
                out.append(f"drives.coupling_slip ({dr.name}): {dr.coupling_slip:g} at rated torque, the default (assumed)")
            if dr.torque_limit == defaults.get("torque_limit"):
                out.append(f"drives.torque_limit ({dr.name}): fluid coupling stall torque {dr.torque_limit:g} x rated, "
                           "the default (assumed)")
    return out


def simulate_scenario(design: Design, static: StaticResult, scenario: Scenario,
                      progress: Callable[[float], None] | None = None, element_length_m: float | None = None,
                      dt: float | None = None, output_interval_s: float | None = None) -> ScenarioResult:
    """Simulate one scenario of the design, starting from its static solution (the governing
    method's). An exception raised by ``progress`` stops the run and propagates (how a front
    end cancels)."""
    if progress:
        progress(0.0)
    method_note = None
    try:
        case = _static_case(static, scenario.load)
    except KeyError:
        method = "analytical" if "analytical" in static.methods else static.methods[0]
        case = static.case(method, scenario.load)
        method_note = (f"design.governing_method: {static.governing_method} was not computed; the dynamics start "
                       f"from the {method} solution")
    mesh = build_mesh(design, static.loop, case, element_length_m)
    v = design.belt.speed_m_s
    kind = scenario.kind
    ramp = scenario.ramp_s if scenario.ramp_s is not None else max(10.0, v * 5.0)
    out_dt = output_interval_s or design.dynamics.output_interval_s
    history_note = None
    fitted = history_output_interval_s(out_dt, scenario.duration_s, mesh.n_nodes, mesh.n_elements,
                                       HISTORY_BUDGET_BYTES)
    if fitted != out_dt:
        history_note = (f"dynamics.output_interval_s: {out_dt:g} s would keep "
                        f"{history_bytes(out_dt, scenario.duration_s, mesh.n_nodes, mesh.n_elements) / 1e9:.1f} GB "
                        f"of time history for this {scenario.duration_s:g} s scenario; the histories are kept every "
                        f"{fitted:g} s instead (peaks, least tensions and their times still see every time step)")
        out_dt = fitted
    running = kind in ("hold", "stop", "brake", "emergency_stop", "restart", "controlled_stop")
    T0 = mesh.static_tension_N if running else at_rest_tensions(mesh)
    strain0 = _strain(mesh, T0)
    f_damp = design.dynamics.damping_frequency_Hz
    damping_note = None
    if f_damp is None:
        f_damp = dominant_frequency_Hz(mesh, _strain(mesh, mesh.static_tension_N))
        damping_note = (f"dynamics.damping_frequency_Hz: not given; the belt loss factor holds at the loop's lowest "
                        f"natural frequency, {f_damp:.3g} Hz")
        if not (f_damp > 0 and math.isfinite(f_damp)):
            f_damp = DAMPING_FREQUENCY_HZ
    eta = eta_from_loss_factor(design.belt.loss_factor, f_damp)
    v0 = v if running else 0.0
    brakes: list[Actuator] = []
    lock_from = None
    events: dict[str, float] = {}
    tracker = MaterialTracker(mesh, design.material.capacity_kg_s, design.material.loading_chainage_m, v)
    feed_until = {"hold": math.inf, "start": math.inf, "restart": math.inf,
                  "aborted_start": scenario.trip_at_s if scenario.trip_at_s is not None else 0.5 * ramp}.get(kind, 0.0)
    mat = dict(tracker=tracker, feeding_until_s=feed_until)
    if kind == "hold":
        ctl = DriveController(design, mesh, "run", **mat)
    elif kind == "stop":
        ctl = DriveController(design, mesh, "off", **mat)
        events["trip"] = 0.0
    elif kind in ("brake", "restart"):
        ctl = DriveController(design, mesh, "off", **dict(mat, feeding_until_s=0.0))
        brakes = _brake_actuators(mesh, 0.0)
        lock_from = 0.0
        events["trip"] = 0.0
        bs = _brakes_set_time(mesh, 0.0)
        if bs is not None:
            events["brakes set"] = bs
    elif kind == "emergency_stop":
        ctl = DriveController(design, mesh, "off", **mat)
        brakes = _brake_actuators(mesh, 0.0, delay_override=0.0)
        lock_from = 0.0
        events["trip"] = 0.0
        if mesh.brakes:
            events["brakes set"] = 0.0
    elif kind == "controlled_stop":
        # the VFD ramps the speed down to zero and holds it there; the brakes set at zero speed
        ctl = DriveController(design, mesh, "start", ramp_s=ramp, s_curve=scenario.s_curve, v_start=v, v_target=0.0,
                              **mat)
        brakes = _brake_actuators(mesh, ramp)
        lock_from = 0.0
        events["stop command"] = 0.0
        bs = _brakes_set_time(mesh, ramp)
        if bs is not None:
            events["brakes set"] = bs
    elif kind == "start":
        ctl = DriveController(design, mesh, "start", ramp_s=ramp, s_curve=scenario.s_curve, **mat)
        events["start"] = 0.0
    elif kind == "aborted_start":
        trip = scenario.trip_at_s if scenario.trip_at_s is not None else 0.5 * ramp
        ctl = DriveController(design, mesh, "start", ramp_s=ramp, s_curve=scenario.s_curve, trip_at_s=trip, **mat)
        brakes = _brake_actuators(mesh, trip)
        lock_from = trip
        events["start"] = 0.0
        events["trip"] = trip
        bs = _brakes_set_time(mesh, trip)
        if bs is not None:
            events["brakes set"] = bs
    else:  # pragma: no cover - validated by the model
        raise ValueError(kind)
    rec_nodes, rec_elems, where = _record(mesh)
    # a drive under control needs the fast loop; otherwise only the drag is refreshed
    driven = kind in ("hold", "start", "aborted_start", "controlled_stop")
    interval = CONTROL_INTERVAL_S if driven else DRAG_UPDATE_INTERVAL_S
    takeup, tu_warn = _takeup(design, mesh, lock_from)
    model = _model(design, mesh, strain0, takeup, brakes, eta)
    duration = scenario.duration_s
    first_span = duration
    if kind == "restart":
        first_span = scenario.restart_at_s if scenario.restart_at_s is not None else duration / 2
    sim = simulate(model, first_span, dt=dt, v0=v0, record_nodes=rec_nodes, record_elements=rec_elems,
                   output_interval=out_dt, controller=ctl, control_interval=interval,
                   progress=(lambda f: progress(f * first_span / duration)) if progress else None)
    sims = [sim]
    if kind == "restart":
        # the brakes release and the drives start again from where the belt stopped
        events["restart"] = first_span
        ctl2 = DriveController(design, mesh, "start", ramp_s=ramp, s_curve=scenario.s_curve, start_at_s=first_span,
                               tracker=tracker, feeding_until_s=math.inf)
        tu2, _ = _takeup(design, mesh, None)
        tu2 = dataclasses.replace(tu2, u0=min(max(float(sim.takeup_state_final[0]), tu2.u_min), tu2.u_max)) \
            if tu2.kind != "fixed" else tu2
        model2 = _model(design, mesh, strain0, tu2, [], eta)
        sim2 = simulate(model2, duration - first_span, dt=sim.dt, x0=sim.x_final, v0=sim.v_final, t0=first_span,
                        takeup_state0=sim.takeup_state_final, record_nodes=rec_nodes, record_elements=rec_elems,
                        output_interval=out_dt, controller=ctl2, control_interval=CONTROL_INTERVAL_S,
                        progress=(lambda f: progress((first_span + f * (duration - first_span)) / duration))
                        if progress else None)
        sims.append(sim2)
    warnings = _warnings(design, scenario, method_note, damping_note) + tu_warn
    if history_note:
        warnings.append(history_note)
    travel = float(np.mean(sims[-1].x_final))
    warnings.append(f"material on the move: its weight and drag travel with the belt (it moved {travel:.0f} m); "
                    "feeding (assumed) runs at the capacity x v / v_design while the belt runs at >= 90 % speed and "
                    "stops at a trip or stop command; the belt's inertia and the carry strand's sag law follow it "
                    f"({mesh.level_fraction.size if mesh.level_fraction is not None else 0} load levels)")
    res = _collect(design, scenario, mesh, sims, where, ctl, strain0, T0, events, warnings, f_damp)
    return res


def _collect(design: Design, scenario: Scenario, mesh: Mesh, sims: list[SimulationResult], where, ctl,
             strain0, T0, events, warnings, f_damp) -> ScenarioResult:
    t = np.concatenate([s.t for s in sims])
    tension = np.concatenate([s.tension for s in sims])
    vel = np.concatenate([s.v for s in sims])
    disp = np.concatenate([s.x for s in sims])
    tu = np.concatenate([s.takeup for s in sims])
    Tmax = np.max([s.T_max for s in sims], axis=0)
    Tmin = np.min([s.T_min for s in sims], axis=0)
    imax = np.argmax([s.T_max for s in sims], axis=0)
    imin = np.argmin([s.T_min for s in sims], axis=0)
    Tmax_t = np.choose(imax, [s.T_max_time for s in sims])
    Tmin_t = np.choose(imin, [s.T_min_time for s in sims])
    st_T = {name: tension[:, e] for name, (n, e) in where.items()}
    st_T["take-up"] = tu[:, 1]
    st_v = {name: vel[:, n] for name, (n, e) in where.items()}
    drive_F, drive_P, slip, torque, slip_travel, share = {}, {}, {}, {}, {}, {}
    total_F = np.zeros(t.size)
    for dp in mesh.drives:
        t_in = tension[:, max(dp.node - 1, 0)]
        t_out = tension[:, min(dp.node, mesh.n_elements - 1)]
        F = t_in - t_out
        drive_F[dp.name] = F
        total_F += F
        drive_P[dp.name] = F * vel[:, dp.node]
        torque[dp.name] = F * dp.radius_m / (dp.ratio * dp.efficiency)
        mu = min(d.lagging_friction for d in dp.drives)
        wrap = next(p.wrap_rad for p in design.pulleys if p.name == dp.name)
        ratio = math.exp(mu * wrap)
        tight, slack = np.maximum(t_in, t_out), np.minimum(t_in, t_out)
        with np.errstate(divide="ignore", invalid="ignore"):
            margin = np.where(tight - slack > 1.0, slack * (ratio - 1.0) / np.maximum(tight - slack, 1e-9), np.inf)
        slip[dp.name] = margin
        slip_travel[dp.name] = np.zeros(t.size)
    inner = [dp for dp in mesh.drives if 0 < dp.node < mesh.n_nodes - 1]
    if inner and all(s.slip is not None and s.slip.shape[1] == len(inner) for s in sims):
        trav = np.concatenate([s.slip for s in sims])
        for n, dp in enumerate(inner):
            slip_travel[dp.name] = trav[:, n]
    big = 0.05 * float(np.max(np.abs(total_F))) if total_F.size else 0.0
    for dp in mesh.drives:
        with np.errstate(divide="ignore", invalid="ignore"):
            share[dp.name] = np.where(np.abs(total_F) > max(big, 1.0), drive_F[dp.name] / total_F, np.nan)
    travel = tu[:, 0] - tu[0, 0]
    v_design = design.belt.speed_m_s
    v_drive = vel[:, mesh.drives[0].node] if mesh.drives else vel[:, 0]
    event, drive_stop = _event_time(scenario, t, v_drive, vel, v_design, events)
    if event is not None and scenario.kind in STOP_KINDS:
        events["at rest"] = event + _event_from(scenario, events)
    if event is not None and scenario.kind in ("start", "restart"):
        events["at speed"] = event + _event_from(scenario, events)
    x_drive = disp[:, mesh.drives[0].node] if mesh.drives else disp[:, 0]
    rollback = float(np.max(np.maximum.accumulate(x_drive) - x_drive)) if x_drive.size else 0.0
    belt_rollback = float(np.max(np.maximum.accumulate(disp, axis=0) - disp)) if disp.size else 0.0
    dt = sims[0].dt
    end_stop_s = float(sum(s.takeup_state_final[3] for s in sims)) * dt if tu.shape[1] > 3 else 0.0
    res = ScenarioResult(
        name=scenario.name, kind=scenario.kind, load_case=scenario.load, method=mesh.method, mesh=mesh, time_s=t,
        station_tension_N=st_T, station_velocity_m_s=st_v, takeup_travel_m=travel, takeup_tension_N=tu[:, 1],
        drive_force_N=drive_F, drive_power_W=drive_P, slip_margin=slip, element_tension_N=tension,
        node_velocity_m_s=vel, node_displacement_m=disp, element_T_max_N=Tmax,
        element_T_min_N=Tmin, element_T_max_time_s=Tmax_t, element_T_min_time_s=Tmin_t, event_time_s=event,
        checks=(), energy_error=_energy_error(sims), sim=sims[-1], warnings=tuple(warnings),
        drive_torque_Nm=torque, drive_slip_travel_m=slip_travel, drive_share=share,
        wave_speed_m_s=strand_wave_speeds(mesh, strain0), damping_frequency_Hz=float(f_damp),
        drive_stop_time_s=drive_stop, rollback_m=rollback, takeup_end_stop_s=end_stop_s, events=events,
        belt_rollback_m=belt_rollback,
        initial_tension_N=np.asarray(T0, dtype=float),
        material_history=ctl.tracker.history_frame() if getattr(ctl, "tracker", None) is not None else None)
    from ..static.design_checks.curves import transient_curve_checks
    from ..static.design_checks.transitions import transient_transition_checks
    # the vertical-curve limits on the transient envelope: the paper's low tension at the
    # concave curve during braking becomes a check of the verdict
    curve_checks = [c if c.scenario else dataclasses.replace(c, scenario=scenario.name)
                    for c in transient_curve_checks(design, res) + transient_transition_checks(design, res)]
    res.checks = tuple(_checks(design, scenario, res)) + tuple(curve_checks)
    return res


def _energy_error(sims: list[SimulationResult]) -> float | None:
    if sims[0].energy is None:
        return None
    return max(float(s.energy.relative_error()) for s in sims)


STOP_KINDS = ("stop", "brake", "emergency_stop", "aborted_start", "controlled_stop")


def _event_from(scenario: Scenario, events: dict[str, float]) -> float:
    if scenario.kind == "aborted_start":
        return events.get("trip", 0.0)
    if scenario.kind == "restart":
        return events.get("restart", 0.0)
    return 0.0


def _event_time(scenario: Scenario, t: np.ndarray, v_drive: np.ndarray, vel: np.ndarray, v: float,
                events: dict[str, float]) -> tuple[float | None, float | None]:
    """(event time, drive stop time) [s] from the event's start. Stop: the time from which the
    whole belt (every node) stays below 1 % of the design speed, and the drive pulley's first
    passage below it. Start: the drive pulley above 99 % of the speed."""
    t_from = _event_from(scenario, events)
    if scenario.kind in STOP_KINDS:
        after = t >= t_from
        idx = np.nonzero(after & (np.abs(v_drive) < STOP_SPEED_FRACTION * v))[0]
        drive_stop = float(t[idx[0]] - t_from) if idx.size else None
        moving = np.nonzero(after & (np.max(np.abs(vel), axis=1) >= STOP_SPEED_FRACTION * v))[0]
        if moving.size == 0:
            return 0.0, drive_stop
        last = moving[-1]
        return (float(t[last + 1] - t_from) if last + 1 < t.size else None), drive_stop
    if scenario.kind in ("start", "restart"):
        idx = np.nonzero((t >= t_from) & (v_drive > (1 - STOP_SPEED_FRACTION) * v))[0]
        return (float(t[idx[0]] - t_from) if idx.size else None), None
    return None, None


def _checks(design: Design, scenario: Scenario, res: ScenarioResult) -> list[Check]:
    mesh = res.mesh
    crit = design.criteria
    Tmax, Tmin = res.element_T_max_N, res.element_T_min_N
    sf_req = crit.start_safety_factor_required or 2.0 / 3.0 * crit.belt_safety_factor_required
    j_max = int(np.argmax(Tmax))
    sf = design.belt.breaking_strength_N / float(Tmax[j_max])
    carry = np.array([s == "carry" for s in mesh.node_strand[1:]])
    q_carry = design.belt.mass_kg_m + (design.material_load_kg_m if scenario.load != "empty" else 0.0)
    need_c = sag_min_tension_N(design.carry_idlers.spacing_m, q_carry, crit.sag_limit)
    need_r = sag_min_tension_N(design.return_idlers.spacing_m, design.belt.mass_kg_m, crit.sag_limit_return_ratio)
    n, lc, meth = scenario.name, scenario.load, mesh.method

    def mk(name, value, limit, unit, passed, rule, where=""):
        return Check(name, float(value), float(limit), unit, bool(passed), rule, load_case=lc, method=meth,
                     scenario=n, location=where)

    out = [mk("transient belt safety factor", sf, sf_req, "", sf >= sf_req, f">= {sf_req:.3g}",
              res.location_of_element(j_max))]
    for label, sel, need in (("carry", carry, need_c), ("return", ~carry, need_r)):
        if sel.any():
            idx = np.nonzero(sel)[0]
            j = int(idx[np.argmin(Tmin[idx])])
            val = float(Tmin[j])
            out.append(mk(f"transient sag, {label} (least tension)", val / 1e3, need / 1e3, "kN", val >= need,
                          f">= {need / 1e3:.1f}", res.location_of_element(j)))
    if res.slip_margin:
        worst_name, worst = min(((k, float(np.min(v))) for k, v in res.slip_margin.items()), key=lambda kv: kv[1])
        out.append(mk("drive slip during the event", worst, 1.0, "", worst >= 1.0, ">= 1", worst_name))
    tu = design.takeup
    if tu.travel_m is not None and tu.type != "fixed":
        rng = res.takeup_travel_range_m
        out.append(mk("take-up travel", rng, tu.travel_m, "m", rng <= tu.travel_m, f"<= {tu.travel_m:g}", tu.pulley))
        out.append(mk("take-up on an end stop", res.takeup_end_stop_s, 0.0, "s", res.takeup_end_stop_s <= 0.0,
                      "<= 0", tu.pulley))
    v = design.belt.speed_m_s
    drive_name = mesh.drives[0].name if mesh.drives else ""
    if scenario.kind in STOP_KINDS:
        v_end = float(np.max(np.abs(res.node_velocity_m_s[-1]))) / v
        # a node held by the exact Coulomb law is at rest to round-off (the mean of two
        # half-step velocities of 1e-17 m/s), which the check would print as 2.5e-18 x v
        v_end = 0.0 if v_end < 1e-9 else v_end
        out.append(mk("belt at rest by the end of the run", v_end, STOP_SPEED_FRACTION, "x v",
                      res.event_time_s is not None, f"<= {STOP_SPEED_FRACTION:g}", ""))
        out.append(mk("roll-back of the drive pulley after the stop", res.rollback_m, 0.01, "m",
                      res.rollback_m <= 0.01, "<= 0.01", drive_name))
    if scenario.kind in ("start", "restart"):
        col = mesh.drives[0].node if mesh.drives else 0
        v_top = float(np.max(res.node_velocity_m_s[:, col])) / v  # the highest drive pulley speed
        out.append(mk("belt reaches its speed", v_top, 1 - STOP_SPEED_FRACTION, "x v", res.event_time_s is not None,
                      f">= {1 - STOP_SPEED_FRACTION:g}", drive_name))
    return out


def run_scenarios(design: Design, static: StaticResult, progress: Callable[[str, float], None] | None = None,
                  ) -> dict[str, ScenarioResult]:
    """Every ``[[scenarios]]`` entry of the design, in order. An exception raised by
    ``progress`` (a front end cancelling) stops the simulation within about 1 % of its steps or 0.2 s
    and propagates."""
    out = {}
    for sc in design.scenarios:
        cb = (lambda f, name=sc.name: progress(name, f)) if progress else None
        out[sc.name] = simulate_scenario(design, static, sc, cb)
    return out


def _material_summary(r: ScenarioResult) -> dict | None:
    h = r.material_history
    if h is None or len(h) == 0:
        return None
    t0 = float(r.mesh.material_kg.sum()) if r.mesh.material_kg is not None else float(h[0, 1])
    return {"on_belt_start_t": round(t0 / 1e3, 3), "on_belt_end_t": round(float(h[-1, 1]) / 1e3, 3),
            "fed_t": round(float(h[-1, 2]) / 1e3, 3), "discharged_t": round(float(h[-1, 3]) / 1e3, 3),
            "spilled_t": round(float(h[-1, 4]) / 1e3, 3)}


def _r(x, nd=3):
    return None if x is None else round(float(x), nd)


def summarise(results: dict[str, ScenarioResult]) -> dict:
    """The ``"dynamic"`` part of the JSON summary (kN, m, s, m/s)."""
    out = {}
    for name, r in results.items():
        stations = {}
        drive_nodes = {dp.node for dp in r.mesh.drives}
        for st, node in r.mesh.stations.items():
            e = station_element(r.mesh, node, drive_nodes)
            hist = r.station_tension_N[st]
            env_max = float(r.element_T_max_N[e]) if st != "take-up" else -math.inf
            env_min = float(r.element_T_min_N[e]) if st != "take-up" else math.inf
            stations[st] = {
                "static_tension_kN": round(float(r.mesh.static_tension_N[e]) / 1e3, 3),
                "peak_tension_kN": round(max(float(np.max(hist)), env_max) / 1e3, 3),
                "min_tension_kN": round(min(float(np.min(hist)), env_min) / 1e3, 3),
                "initial_tension_kN": round(float(hist[0]) / 1e3, 3),
            }
        j_max, j_min = int(np.argmax(r.element_T_max_N)), int(np.argmin(r.element_T_min_N))
        ws = r.wave_speed_m_s
        out[name] = {
            "kind": r.kind, "load": r.load_case, "method": r.method,
            "max_tension_kN": round(r.max_tension_N / 1e3, 3),
            "min_tension_kN": round(r.min_tension_N / 1e3, 3),
            "max_tension_time_s": _r(r.element_T_max_time_s[j_max]),
            "max_tension_at": r.location_of_element(j_max),
            "min_tension_time_s": _r(r.element_T_min_time_s[j_min]),
            "min_tension_at": r.location_of_element(j_min),
            "event_time_s": _r(r.event_time_s),
            "drive_stop_time_s": _r(r.drive_stop_time_s),
            "rollback_m": round(r.rollback_m, 4),
            "belt_rollback_m": round(r.belt_rollback_m, 4),
            "takeup_travel_m": round(r.takeup_travel_range_m, 4),
            "takeup_end_stop_s": round(r.takeup_end_stop_s, 3),
            "wave_speed_m_s": _r(ws.get("carry"), 1),
            "wave_speed_return_m_s": _r(ws.get("return"), 1),
            "damping_frequency_Hz": round(r.damping_frequency_Hz, 4),
            "drive_slip_m": round(r.drive_slip_m, 4),
            "drives": {k: {"peak_force_kN": round(float(np.max(np.abs(f))) / 1e3, 3),
                           "peak_torque_kNm": round(float(np.max(np.abs(r.drive_torque_Nm[k]))) / 1e3, 3),
                           "peak_power_kW": round(float(np.max(np.abs(r.drive_power_W[k]))) / 1e3, 1),
                           "slip_m": round(float(np.max(np.abs(r.drive_slip_travel_m.get(k, [0.0])))), 4),
                           "share_end": (round(float(r.drive_share[k][-1]), 4)
                                         if k in r.drive_share and np.isfinite(r.drive_share[k][-1]) else None),
                           "least_slip_margin": _r(np.min(r.slip_margin[k]) if np.isfinite(np.min(r.slip_margin[k]))
                                                   else None)}
                       for k, f in r.drive_force_N.items()},
            "events": {k: round(v, 3) for k, v in r.events.items()},
            "material": _material_summary(r),
            "elements": r.mesh.n_elements,
            "energy_balance_error": r.energy_error,
            "warnings": list(r.warnings),
            "stations": stations,
            "checks": {c.name: {"value": round(c.value, 4), "rule": c.rule, "unit": c.unit, "passed": bool(c.passed),
                                "location": c.location}
                       for c in r.checks},
        }
    return out
