"""Tension round the closed belt loop, segment by segment, for one load case.

The tension rises along the direction of travel by every resistance and lift met, and
drops across each drive pulley by that pulley's share of the effective tension
(DIN 22101 section 6, ISO 5048 clause 7):

    T(end of segment) = T(start) + F_main + F_secondary + F_special + F_lift (+ m a)
    F_U = sum of all resistances and lifts (so the loop closes),
    drive pulley i:  T_out = T_in - share_i F_drive.

The take-up fixes the level: T_in + T_out = F_takeup at the take-up pulley. Where a
resistance depends on the tension (pulley wrap and bearings; every part of the analytical
model), the solver iterates tension -> resistance -> tension until both the effective
tension and every station's tension change by less than :data:`TENSION_TOLERANCE_N`
between two iterations.

Three states of each load case (``mode``):

- ``"run"``: steady running at belt speed.
- ``"start"``: the belt accelerates with one acceleration ``a`` for every moving mass of
  the loop (belt, material, reduced idler and pulley masses), so each segment carries an
  extra inertia force m a and the drives pull F_U + M a. The acceleration comes from the
  governing method: a = (k_A - 1) |F_U,gov| / M (the start-up factor k_A applied to the
  governing method's running effective tension, DIN 22101 section 7); the other methods
  use the same ``a`` (:attr:`CaseSolver.start_acceleration_m_s2`), because the surplus is
  what accelerates the masses, not a fraction of each method's own drag.
- ``"stop"``: the drives are switched off; the brakes (``[[brakes]]``) hold back with their
  torque through the gear ratio, F_brake = n M_brake omega_motor / v on the high-speed
  shaft (gear losses neglected), or n M_brake / R on the pulley shaft. The belt decelerates
  with a = -(F_U + F_brake) / M (coasting: F_brake = 0). When that would not decelerate the
  belt (a regenerative conveyor without enough brake), the drives are taken to control the
  stop at the starting acceleration's magnitude (a controlled stop). Used for the sag
  checks at stopping.

Idler rolls count with 0.9 of their rotating mass (physics notes section 2, Lodewijks
1996), pulleys with 0.8 of their mass (a heavy shell, assumed).

Secondary resistances, by method (``secondary_basis``):

- ISO 5048 with the coefficient C: (C - 1) F_H distributed on the ISO main resistance. The
  loading-point acceleration force F_bA = I_m (v - v0) and the other explicit ISO terms are
  always computed as well (:attr:`LoopState.explicit_secondary_N`): ISO 5048 means the C
  method for conveyors of 80 m and more whose secondary resistances are small against the
  main resistances, so a large loading point (or many pulleys) is outside it; with
  ``[standard] secondary_rule = "max"`` the larger of the two estimates is used.
- ISO 5048 with ``[standard.secondary]`` and the analytical method: the explicit ISO terms
  (:mod:`secondary`); the analytical model computes its main resistance physically, so its
  secondary resistances must not scale with f.
- CEMA: its own accessory terms, Tam (material acceleration) at the loading point and Tp
  (pulleys) at every pulley (:mod:`methods.cema`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..model import Design, G, SecondaryInputs
from . import secondary as sec
from .checks import min_slack_tension_N, sag_min_tension_N, slip_margin
from .loop import CARRY, Loop, Segment
from .methods.base import MainResistanceMethod
from .methods.iso5048 import Iso5048Main

TENSION_TOLERANCE_N = 0.5
#: iterations after which a stop keeps its choice of coasting or a controlled stop
STOP_CHOICE_ITERATIONS = 20
#: iterations after which the tension-drag iteration is relaxed (see CaseSolver.state)
RELAX_AFTER_ITERATIONS = 50
IDLER_REDUCED_MASS_FACTOR = 0.9
PULLEY_REDUCED_MASS_FACTOR = 0.8
MODES = ("run", "start", "stop")


def pulley_mass_kg(design: Design, index: int) -> float:
    """Pulley mass; default 1500 kg/m^2 x D x B (assumed: a welded drum of about 30 mm
    shell with end discs and shaft)."""
    p = design.pulleys[index]
    return p.mass_kg if p.mass_kg is not None else 1500.0 * p.diameter_m * design.belt.width_m


def is_loaded(seg: Segment, load_case: str) -> bool:
    """Does material lie on ``seg`` in this load case?

    ``full``: every carry segment after the loading point; ``empty``: none;
    ``inclines_loaded``: carry segments rising or level in the travel direction (level ones
    add drag, so loading them is the worse case for power); ``declines_loaded``: carry
    segments falling in the travel direction only.
    """
    if not seg.carries_material or load_case == "empty":
        return False
    if load_case == "full":
        return True
    if load_case == "inclines_loaded":
        return seg.rise_m >= 0.0
    if load_case == "declines_loaded":
        return seg.rise_m < 0.0
    raise ValueError(f"unknown load case {load_case!r}")


def brake_force_N(design: Design, brake) -> float:
    """Holding force of one ``[[brakes]]`` entry at the belt on its pulley.

    High-speed shaft: F = n M omega_m / v (the torque through the gear ratio
    i = omega_m / omega_pulley, omega_pulley = v / R, so R cancels; omega_m from the rated
    speed of the drive on that pulley); pulley shaft: F = n M / R. Gear losses neglected.

    >>> import math
    >>> round(2 * 2700.0 * (1490 * 2 * math.pi / 60) / 5.75)   # BC101: 2 x 2.7 kNm, 1490 rpm, 5.75 m/s
    146535
    """
    names = [p.name for p in design.pulleys]
    p = design.pulleys[names.index(brake.pulley)]
    torque = brake.count * brake.torque_Nm
    drives = [dr for dr in design.drives if dr.pulley == brake.pulley]
    if brake.on_high_speed_shaft and drives:
        omega_m = drives[0].motor_speed_rpm * 2.0 * math.pi / 60.0
        return torque * omega_m / design.belt.speed_m_s
    return torque / (0.5 * p.diameter_m)


@dataclass
class LoopState:
    """One converged tension distribution (running, starting or stopping) of one load case."""

    tension_N: np.ndarray  # per node
    main_N: np.ndarray  # per segment
    main_parts_N: dict[str, np.ndarray]
    secondary_N: np.ndarray
    special_N: np.ndarray
    lift_N: np.ndarray
    inertia_N: np.ndarray
    drive_N: np.ndarray  # force taken out by each drive pulley segment (>0 motoring, <0 braking)
    effective_tension_N: float
    iterations: int
    takeup_force_N: float
    mode: str = "run"
    acceleration_m_s2: float = 0.0
    #: the explicit ISO 5048 estimate of the secondary resistances (loading point, pulleys), N
    explicit_secondary_N: float = math.nan
    #: the coefficient estimate (C - 1) F_H, N (nan where no C applies)
    coefficient_secondary_N: float = math.nan


@dataclass
class DrivePulley:
    segment: int
    pulley: int
    name: str
    share: float
    friction: float
    wrap_rad: float


@dataclass
class CaseSolver:
    """Everything about one (design, method, load case) that does not change with tension.

    ``start_acceleration_m_s2``: the acceleration of the start (from the governing method);
    None: this method's own, (k_A - 1) |F_U| / M.
    """

    design: Design
    loop: Loop
    method: MainResistanceMethod
    load_case: str
    start_acceleration_m_s2: float | None = None
    material_kg_m: np.ndarray = field(init=False)
    drives: list[DrivePulley] = field(init=False)

    def __post_init__(self):
        d, loop = self.design, self.loop
        segs = loop.segments
        n = len(segs)
        qG = d.material_load_kg_m
        qB = d.belt.mass_kg_m
        self.material_kg_m = np.array([qG if is_loaded(s, self.load_case) else 0.0 for s in segs])
        self.lift_N = np.array([(qB + m) * G * s.rise_m for s, m in zip(segs, self.material_kg_m)])
        self.length_m = np.array([s.length_m for s in segs])
        self.start_node = np.array([s.start for s in segs])
        self.end_node = np.array([s.end for s in segs])
        # drive pulleys and their shares of F_U by installed power
        total = d.installed_power_W
        by_pulley: dict[str, float] = {}
        fric: dict[str, float] = {}
        for dr in d.drives:
            by_pulley[dr.pulley] = by_pulley.get(dr.pulley, 0.0) + dr.installed_power_W
            fric[dr.pulley] = min(fric.get(dr.pulley, 1.0), dr.lagging_friction)
        self.drives = []
        for s in segs:
            if s.kind == "pulley":
                p = d.pulleys[s.pulley]
                if p.name in by_pulley:
                    self.drives.append(DrivePulley(s.index, s.pulley, p.name, by_pulley[p.name] / total,
                                                   fric[p.name], p.wrap_rad))
        self.drive_segments = {dp.segment for dp in self.drives}
        self.drive_share = np.zeros(n)
        for dp in self.drives:
            self.drive_share[dp.segment] = dp.share
        tu_index = [p.name for p in d.pulleys].index(d.takeup.pulley)
        self.takeup_segment = loop.pulley_segment(tu_index).index
        # the march: segments in travel order from the take-up pulley, and the node each starts at
        self.order = np.array([(self.takeup_segment + k) % n for k in range(n)])
        self.order_nodes = self.start_node[self.order]
        # the standard method's main resistance per segment; C distributes on it
        iso = Iso5048Main(d)
        self.iso_main_N = np.array([
            iso.segment_parts_N(s, m, 0.0, 0.0)["main"] if s.kind == "strand" else 0.0
            for s, m in zip(segs, self.material_kg_m)])
        self._constant_special_and_secondary()
        self._masses()
        self.brake_N = np.zeros(n)
        for b in d.brakes:
            idx = [p.name for p in d.pulleys].index(b.pulley)
            self.brake_N[loop.pulley_segment(idx).index] += brake_force_N(d, b)
        # main resistance: a vectorised evaluator where the method has one
        self._main_eval = None
        prepare = getattr(self.method, "prepare", None)
        if prepare is not None:
            self._main_eval = prepare(loop, self.material_kg_m)
        self._main_cache = None

    # -- pieces that do not depend on tension ------------------------------------------
    @property
    def secondary_basis(self) -> str:
        """"C", "max", "explicit" or "cema" (see the module docstring)."""
        return self._basis

    def explicit_inputs(self) -> tuple[SecondaryInputs, bool]:
        """The explicit secondary inputs: ``[standard.secondary]``, or (assumed, second value
        True) the loading point with skirt plates over the acceleration length l_b at the
        default width b1 = 2/3 B, every pulley, no cleaners."""
        d = self.design
        if d.standard.secondary is not None:
            return d.standard.secondary, False
        lb = sec.acceleration_length_m(d.belt.speed_m_s, d.material.loading_speed_m_s, d.material.belt_friction)
        return SecondaryInputs(skirt_length_m=max(lb, 0.0)), True

    def _constant_special_and_secondary(self) -> None:
        d, segs = self.design, self.loop.segments
        n = len(segs)
        std = d.standard
        name = getattr(self.method, "name", "")
        if name == "cema":
            self._basis = "cema"
        elif name == "analytical" or std.explicit:
            self._basis = "explicit"
        else:
            self._basis = "max" if std.secondary_rule == "max" else "C"
        loaded_any = bool(np.any(self.material_kg_m > 0)) and d.material.capacity_kg_s > 0
        v, v0 = d.belt.speed_m_s, d.material.loading_speed_m_s
        load_seg = self._segment_from_node(self.loop.loading_node)
        self.loading_segment = load_seg
        # the loading-point acceleration force, always (ISO 5048 F_bA)
        self.loading_inertia_N = sec.loading_inertia_N(d.material.capacity_kg_s, v, v0) if loaded_any else 0.0
        # C estimate
        self.C = None
        self.coefficient_secondary_N = np.zeros(n)
        if not std.explicit:
            from .tables import c_factor
            self.C = std.C if std.C is not None else c_factor(d.length_m)
            if self.iso_main_N.sum() > 0:
                self.coefficient_secondary_N = (self.C - 1.0) * self.iso_main_N
        # explicit ISO terms (tension-independent part) and the special resistances
        inp, _ = self.explicit_inputs()
        self.explicit_const_N = np.zeros(n)
        explicit_special = np.zeros(n)
        if loaded_any and inp.loading_point:
            self.explicit_const_N[load_seg] += self.loading_inertia_N
        if loaded_any and inp.skirt_length_m > 0:
            iv = d.material.capacity_kg_s / d.material.bulk_density_kg_m3
            b1 = inp.skirt_width_m if inp.skirt_width_m is not None else 2.0 / 3.0 * d.belt.width_m
            lb = min(sec.acceleration_length_m(v, v0, d.material.belt_friction), inp.skirt_length_m)
            self.explicit_const_N[load_seg] += sec.acceleration_skirt_friction_N(
                iv, d.material.bulk_density_kg_m3, v, v0, d.material.skirt_friction, b1, lb)
            rest = inp.skirt_length_m - lb
            if rest > 0:
                explicit_special[load_seg] += sec.skirt_board_friction_N(
                    iv, d.material.bulk_density_kg_m3, v, d.material.skirt_friction, b1, rest)
        head_out = self._segment_from_node(self.loop.pulley_segment(0).end)
        if inp.cleaners and self._basis != "cema":
            explicit_special[head_out] += inp.cleaners * sec.belt_cleaner_N(
                inp.cleaner_contact_m * d.belt.width_m, inp.cleaner_pressure_Pa, inp.cleaner_friction)
        self.pulleys_explicit = bool(inp.pulleys)
        self.const_secondary_N = np.zeros(n)
        self.const_special_N = np.zeros(n)
        if self._basis == "explicit":
            self.const_secondary_N += self.explicit_const_N
            self.const_special_N += explicit_special
        elif self._basis == "cema":
            self._cema_secondary(load_seg, loaded_any, head_out)
            if std.secondary is not None:
                # CEMA's skirtboard term needs its Cs table (not bundled): the ISO skirt friction
                self.const_special_N += explicit_special
        else:  # "C" or "max": skirts beyond the acceleration zone, cleaners only from a table
            if std.secondary is not None:  # pragma: no cover - explicit table means basis "explicit"
                self.const_special_N += explicit_special
        # tilted idlers (special, ISO 5048 F_eps), every method
        for s, m in zip(segs, self.material_kg_m):
            if s.kind == "strand" and s.idlers is not None and s.idlers.forward_tilt_rad > 0:
                load = d.belt.mass_kg_m + m
                if s.strand == CARRY:
                    self.const_special_N[s.index] += sec.tilted_idler_N(
                        s.length_m, load, s.slope_rad, s.idlers.forward_tilt_rad, s.idlers.trough_angle_rad)
                else:
                    self.const_special_N[s.index] += (0.35 * s.length_m * load * G * math.cos(s.slope_rad)
                                                      * math.cos(s.idlers.trough_angle_rad)
                                                      * math.sin(s.idlers.forward_tilt_rad))
        # concentrated special resistances
        for sp in std.special:
            self.const_special_N[self._segment_at(sp.chainage_m, sp.strand)] += sp.force_N

    def _cema_secondary(self, load_seg: int, loaded_any: bool, head_out: int) -> None:
        """CEMA's accessory terms: Tam at the loading point; Tp at each pulley, classified as
        CEMA Table 6-5 does (wrap under 150 deg: 'other', 100 lbf; drive pulleys: tight side,
        200 lbf; the other pulleys of 150 deg and more: slack side, 150 lbf); belt cleaners
        as 5 lbf per inch of contact width (:func:`methods.cema.cema_blade_drag_N`)."""
        from .methods import cema
        d = self.design
        if loaded_any:
            self.const_secondary_N[load_seg] += cema.cema_material_acceleration_N(
                d.material.capacity_kg_s * 3.6, d.belt.speed_m_s, min(d.material.loading_speed_m_s, d.belt.speed_m_s))
        for s in self.loop.segments:
            if s.kind != "pulley":
                continue
            p = d.pulleys[s.pulley]
            if math.degrees(p.wrap_rad) < 150.0:
                tp = cema.cema_pulley_resistance_N(n_other=1)
            elif s.index in self.drive_segments:
                tp = cema.cema_pulley_resistance_N(n_tight_side=1)
            else:
                tp = cema.cema_pulley_resistance_N(n_slack_side=1)
            self.const_secondary_N[s.index] += tp
        inp = d.standard.secondary
        if inp is not None and inp.cleaners:
            self.const_special_N[head_out] += cema.cema_blade_drag_N(d.belt.width_m, int(inp.cleaners))

    def _segment_from_node(self, node: int) -> int:
        for s in self.loop.segments:
            if s.start == node:
                return s.index
        raise KeyError(node)

    def _segment_at(self, chainage_m: float, strand: str) -> int:
        nodes = self.loop.nodes
        best = None
        for s in self.loop.segments:
            if s.kind != "strand" or s.strand != strand:
                continue
            a, b = nodes[s.start].chainage_m, nodes[s.end].chainage_m
            lo, hi = min(a, b), max(a, b)
            if lo - 1e-9 <= chainage_m <= hi + 1e-9:
                starts_here = abs(a - chainage_m) < 1e-9
                if best is None or starts_here:
                    best = s.index
                    if starts_here:
                        break
        if best is None:
            raise KeyError((chainage_m, strand))
        return best

    def _masses(self) -> None:
        d, segs = self.design, self.loop.segments
        self.mass_kg = np.zeros(len(segs))
        for s, m in zip(segs, self.material_kg_m):
            if s.kind == "strand":
                idler = s.idlers.rotating_mass_per_m_kg_m * IDLER_REDUCED_MASS_FACTOR
                self.mass_kg[s.index] = (d.belt.mass_kg_m + m + idler) * s.length_m
            elif s.index not in self.drive_segments:
                self.mass_kg[s.index] = PULLEY_REDUCED_MASS_FACTOR * pulley_mass_kg(d, s.pulley)
        self.total_mass_kg = float(self.mass_kg.sum())

    # -- tension-dependent pieces --------------------------------------------------------
    def _pulley_resistances(self, T: np.ndarray) -> np.ndarray:
        """ISO 5048 wrap and bearing resistance of every pulley but the drives
        (:func:`secondary.pulley_wrap_N`, :func:`secondary.pulley_resultant_N`,
        :func:`secondary.pulley_bearing_N`, evaluated for all pulleys at once)."""
        if not hasattr(self, "_pulley_data"):
            d = self.design
            idx = [s.index for s in self.loop.segments if s.kind == "pulley" and s.index not in self.drive_segments]
            ps = [d.pulleys[self.loop.segments[i].pulley] for i in idx]
            k, c = (12.0, 200.0) if d.belt.type == "steel_cord" else (9.0, 140.0)
            self._pulley_data = (
                np.array(idx, dtype=int), np.array([p.diameter_m for p in ps]), np.array([p.wrap_rad for p in ps]),
                np.array([pulley_mass_kg(d, self.loop.segments[i].pulley) * G for i in idx]),
                np.array([p.bearing_diameter_m for p in ps]), k, c)
        idx, D, wrap, weight, d0, k, c = self._pulley_data
        out = np.zeros(len(self.loop.segments))
        if idx.size == 0:
            return out
        d = self.design
        t_in = np.maximum(T[self.start_node[idx]], 0.0)
        t_out = np.maximum(T[self.end_node[idx]], 0.0)
        B = d.belt.width_m
        wrap_N = k * B * (c + 0.01 * 0.5 * (t_in + t_out) / B) * d.belt.thickness_m / D
        tensions = np.sqrt(np.maximum(t_in ** 2 + t_out ** 2 - 2 * t_in * t_out * np.cos(wrap), 0.0))
        resultant = np.hypot(tensions, weight)
        out[idx] = wrap_N + 0.005 * d0 / D * resultant
        return out

    def _main(self, T: np.ndarray) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        if not self.method.tension_dependent and self._main_cache is not None:
            return self._main_cache
        if self._main_eval is not None:
            parts = self._main_eval(T[self.start_node], T[self.end_node])
        else:
            segs = self.loop.segments
            parts = {name: np.zeros(len(segs)) for name in self.method.parts}
            for s, m in zip(segs, self.material_kg_m):
                if s.kind != "strand" or s.length_m <= 0:
                    continue
                for k, v in self.method.segment_parts_N(s, m, T[s.start], T[s.end]).items():
                    parts[k][s.index] = v
        out = (sum(parts.values()), parts)
        if not self.method.tension_dependent:
            self._main_cache = out
        return out

    def _secondary(self, T: np.ndarray) -> tuple[np.ndarray, float, float]:
        """(secondary resistance per segment in use, explicit estimate N, C estimate N)."""
        basis = self._basis
        c_total = float(self.coefficient_secondary_N.sum()) if self.C is not None else math.nan
        if basis == "cema":
            return self.const_secondary_N, math.nan, c_total
        pulleys = self._pulley_resistances(T) if self.pulleys_explicit else 0.0
        explicit = self.explicit_const_N + pulleys
        if basis == "explicit":
            return self.const_secondary_N + pulleys, float(explicit.sum()), c_total
        if basis == "max" and float(explicit.sum()) > c_total:
            return explicit, float(explicit.sum()), c_total
        return self.coefficient_secondary_N, float(explicit.sum()), c_total

    def _tension_dependent(self) -> bool:
        return bool(self.method.tension_dependent or (self._basis == "explicit" and self.pulleys_explicit)
                    or self._basis == "max")

    def _start_acceleration(self, F_U: float) -> float:
        if self.start_acceleration_m_s2 is not None:
            return self.start_acceleration_m_s2
        return (self.design.criteria.start_up_factor - 1.0) * abs(F_U) / self.total_mass_kg

    def _drive_and_acceleration(self, F_U: float, mode: str,
                                controlled: bool | None = None) -> tuple[np.ndarray, float, bool]:
        """Forces taken out at the drive (and brake) pulleys, the common acceleration, and
        (stopping) whether the drives control the stop. ``controlled`` given fixes that choice."""
        M = self.total_mass_kg
        if mode == "run":
            return self.drive_share * F_U, 0.0, False
        if mode == "start":
            a = self._start_acceleration(F_U)
            return self.drive_share * (F_U + M * a), a, False
        brake = float(self.brake_N.sum())
        a = -(F_U + brake) / M
        if controlled is None:
            controlled = not a < 0.0
        if not controlled:
            return -self.brake_N, a, False
        a = -self._start_acceleration(F_U)  # controlled stop by the drives
        return self.drive_share * (F_U + M * a), a, True

    # -- the march -----------------------------------------------------------------------
    def state(self, takeup_force_N: float, start: bool | str = False, guess: np.ndarray | None = None,
              tol_N: float = TENSION_TOLERANCE_N, max_iter: int = 200, mean_N: float | None = None) -> LoopState:
        """Tensions for a given take-up force; ``start`` False / True, or a mode of :data:`MODES`.

        ``mean_N`` given: the take-up force is not given but follows from the loop's mean
        tension (a held take-up, :meth:`state_for_mean_tension`); ``takeup_force_N`` is then
        only the level of the first guess."""
        mode = start if isinstance(start, str) else ("start" if start else "run")
        if mode not in MODES:
            raise ValueError(f"unknown state {mode!r}; expected one of {MODES}")
        T = guess.copy() if guess is not None else np.full(len(self.loop.nodes), 0.5 * takeup_force_N)
        dependent = self._tension_dependent()
        tu = self.takeup_segment
        iterations = 0
        last_F_U = math.inf
        controlled = None
        while True:
            iterations += 1
            main, parts = self._main(T)
            secondary, explicit_total, c_total = self._secondary(T)
            special = self.const_special_N
            resist = main + secondary + special + self.lift_N
            F_U = float(resist.sum())
            # a stop whose F_U is near the sign change could switch between coasting and a
            # controlled stop from one iteration to the next and never converge: the choice is
            # free for the first iterations, then kept
            drive, a, chosen = self._drive_and_acceleration(F_U, mode, controlled)
            if iterations >= STOP_CHOICE_ITERATIONS:
                controlled = chosen
            inertia = self.mass_kg * a if a != 0.0 else np.zeros_like(resist)
            dT = resist + inertia - drive
            newT = np.empty_like(T)
            steps = dT[self.order]
            newT[self.order_nodes] = np.concatenate(([0.0], np.cumsum(steps[:-1])))
            if mean_N is None:
                t0 = 0.5 * (takeup_force_N - dT[tu])
            else:
                # the march gives the tensions up to the level t0 at the take-up; the mean is
                # t0 plus the mean of the march (the node weights sum to 1), so the level that
                # gives the held mean is exact in every iteration, and T_in + T_out gives the force
                t0 = mean_N - float(self._mean_weights @ newT)
                takeup_force_N = 2.0 * t0 + float(dT[tu])
            newT += t0
            if iterations > RELAX_AFTER_ITERATIONS:
                # a tension-dependent drag at a low tension can make the plain iteration
                # settle into a two-cycle (found by the property tests): averaging the last
                # two iterates has the same fixed point and damps the cycle out
                newT = 0.5 * (newT + T)
            change = max(float(np.max(np.abs(newT - T))), abs(F_U - last_F_U))
            last_F_U = F_U
            T = newT
            if not dependent or change < tol_N or iterations >= max_iter:
                break
        if dependent and change >= tol_N:
            raise RuntimeError(f"tension loop did not converge in {max_iter} iterations (last change {change:.3g} N)")
        if self._basis == "C" and not self._tension_dependent():
            # the explicit estimate at the converged tensions (it does not feed back)
            _, explicit_total, c_total = self._secondary(T)
        return LoopState(T, main, parts, np.asarray(secondary, dtype=float).copy(), special.copy(),
                         self.lift_N.copy(), inertia, drive, F_U, iterations, takeup_force_N, mode, a,
                         explicit_total, c_total)

    # -- requirements --------------------------------------------------------------------
    def shortfall_N(self, run: LoopState, st: LoopState, stop: LoopState | None = None) -> float:
        """Largest amount by which a node tension falls short of what slip (running and
        starting) and sag (running, starting, stopping) require; negative when every
        requirement is met with room."""
        worst = -math.inf
        for state in (run, st):
            T = state.tension_N
            for dp in self.drives:
                s = self.loop.segments[dp.segment]
                slack = min(T[s.start], T[s.end])
                need = min_slack_tension_N(state.drive_N[dp.segment], dp.friction, dp.wrap_rad)
                worst = max(worst, need - slack)
        need = self.sag_requirements_N()
        for state in (run, st, stop):
            if state is not None:
                worst = max(worst, float(np.max(need - state.tension_N)))
        return worst

    def sag_requirements_N(self) -> np.ndarray:
        """Least tension at every node for the sag limit (:meth:`sag_requirement_N`)."""
        if not hasattr(self, "_sag_need"):
            self._sag_need = np.array([self.sag_requirement_N(i) for i in range(len(self.loop.nodes))])
        return self._sag_need

    def sag_requirement_N(self, node: int) -> float:
        """Least tension at a node for the sag limit, on the strand that leaves or enters it."""
        d = self.design
        segs = self.loop.segments
        best = 0.0
        for s in (segs[node], segs[node - 1]):
            if s.kind != "strand":
                continue
            if s.strand == CARRY:
                best = max(best, sag_min_tension_N(d.carry_idlers.spacing_m,
                                                   d.belt.mass_kg_m + self.material_kg_m[s.index], d.criteria.sag_limit))
            else:
                best = max(best, sag_min_tension_N(d.return_idlers.spacing_m, d.belt.mass_kg_m,
                                                   d.criteria.sag_limit_return_ratio))
        return best

    def required_takeup_N(self, stopping: bool = False, held: bool = False) -> tuple[float, LoopState, LoopState]:
        """The least take-up force meeting slip (running and starting) and sag (running,
        starting and, with ``stopping``, stopping) to within 1 N; its running and starting
        states.

        DIN 22101 asks the least tensions for grip and sag to hold "in any operating and
        loading state", so a take-up the program sizes covers the stop by default
        (``[takeup] size_for_stopping``): the stopping state with the brakes' full torque,
        the upper bound of the deceleration (:meth:`_drive_and_acceleration`). ``held``: the
        take-up keeps the belt length through the stop (a fixed take-up, or a winch that
        holds during braking), so the stop has the running state's mean tension."""
        # every step starts from the previous step's states, moved by half the change of
        # force (T_in + T_out = F: every tension rises by that much but for the change of the
        # tension-dependent drag), so each solve needs only the few iterations of that change
        force = self._initial_force()
        run = st = None
        moved = 0.0
        for _ in range(100):
            run = self.state(force, "run", None if run is None else run.tension_N + moved)
            st = self.state(force, "start", None if st is None else st.tension_N + moved)
            short = self.shortfall_N(run, st)
            if abs(short) < 1.0:
                break
            # T_in + T_out = F at the take-up: raising both by `short` needs 2 x short
            new = max(force + 2.0 * short, 1.0)
            moved, force = 0.5 * (new - force), new
        if not stopping:
            return force, run, st
        # then up from the running and starting size until the stop meets sag too: the force
        # only rises, so the stop is never solved at a force below what running needs (where
        # a hard brake can leave a tension-dependent drag without a solution). A held stop
        # starts from the running state (the same mean tension), then from the last stop
        sp = None
        moved = 0.0
        for _ in range(100):
            try:
                if held:
                    sp = self.state_for_mean_tension(self.mean_tension_N(run), "stop",
                                                     run.tension_N if sp is None else sp.tension_N)
                else:
                    sp = self.state(force, "stop", None if sp is None else sp.tension_N + moved)
            except RuntimeError:  # no converged stop at this force: try a larger one
                sp = None
                short = 0.25 * force
            else:
                short = self.shortfall_N(run, st, sp)
                if short < 1.0:
                    break
            force += 2.0 * short
            moved = short
            run = self.state(force, "run", run.tension_N + moved)
            st = self.state(force, "start", st.tension_N + moved)
        else:
            raise RuntimeError("take-up sizing for the stop did not converge in 100 steps "
                               "(set [takeup] force_kN, or size_for_stopping = false)")
        return force, run, st

    def _initial_force(self) -> float:
        return 2.0 * float(self.sag_requirements_N().max()) + 1.0

    def mean_tension_N(self, state: LoopState) -> float:
        """Length-weighted mean tension of the loop (conserved by a fixed take-up)."""
        T = state.tension_N
        L = self.length_m
        Tm = 0.5 * (T[self.start_node] + T[self.end_node])
        return float((L * Tm).sum() / L.sum())

    @property
    def _mean_weights(self) -> np.ndarray:
        """Node weights w with w @ T = :meth:`mean_tension_N` (half of each segment's share
        of the loop length at either end; they sum to 1)."""
        if not hasattr(self, "_mean_w"):
            w = np.zeros(len(self.loop.nodes))
            half = 0.5 * self.length_m / self.length_m.sum()
            np.add.at(w, self.start_node, half)
            np.add.at(w, self.end_node, half)
            self._mean_w = w
        return self._mean_w

    def state_for_mean_tension(self, mean_N: float, start: bool | str = False,
                               guess: np.ndarray | None = None) -> LoopState:
        """Fixed take-up: the state whose mean tension equals ``mean_N`` (the belt length
        between fixed pulleys cannot change, so with a linear elastic belt the mean strain
        and so the mean tension are the same in every load case).

        One tension iteration with the level set by the mean (``state(mean_N=...)``), not a
        search over the take-up force round whole tension iterations. ``guess``: tensions to
        start from (a neighbouring state), moved to the mean ``mean_N``."""
        if guess is not None:
            guess = guess + (mean_N - float(self._mean_weights @ guess))
        return self.state(2.0 * mean_N, start, guess, mean_N=mean_N)

    def slip_margins(self, state: LoopState) -> list[tuple[DrivePulley, float, float, float]]:
        """(drive pulley, tight N, slack N, margin) for every drive pulley."""
        out = []
        for dp in self.drives:
            s = self.loop.segments[dp.segment]
            t_in, t_out = state.tension_N[s.start], state.tension_N[s.end]
            tight, slack = max(t_in, t_out), min(t_in, t_out)
            out.append((dp, tight, slack, slip_margin(tight, slack, dp.friction, dp.wrap_rad)))
        return out
