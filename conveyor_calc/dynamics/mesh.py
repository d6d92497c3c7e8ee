"""The lumped model of the belt loop, built from the static loop and a static solution.

The closed loop of :mod:`conveyor_calc.static.loop` is cut at the take-up pulley (the paper:
"the ends of the model are connected by the take-up"): mesh node 0 is where the belt leaves
the take-up pulley, the last node where it arrives. Every strand segment is divided into
equal elements no longer than ``[dynamics] element_length_m``; every pulley is one node.

Per node: the mass of its half-elements (belt, material on the carry strand, idler rolls
at 0.9 of their rotating mass), plus the pulley (0.8 of its mass) and, at a drive pulley,
the motors', couplings' and flywheels' inertia reflected through the gear ratio,
m = J i^2 / r^2. The static resistances and lifts of each segment are spread over its
length and lumped at the nodes, so a belt moving at the design speed with the static
drive forces is in equilibrium at exactly the static tensions (each element starts at the
static tension at its mid-point).

Per element: the non-linear sag law of :mod:`.sag` for its idler pitch and weight per metre
(belt, plus material on the loaded carry strand, times cos of the slope) and the belt's EA.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..model import Design, G
from ..static.loop import CARRY, Loop
from ..static.results import CaseResult
from ..static.tension import IDLER_REDUCED_MASS_FACTOR, PULLEY_REDUCED_MASS_FACTOR, is_loaded, pulley_mass_kg
from .drives import default_motor_inertia_kg_m2, gear_ratio
from .integrator import reflected_mass
from .sag import SagLaw, TensionTable


PULLEY_GAP_M = 1.0


@dataclass
class DrivePoint:
    name: str  # pulley name
    node: int
    share: float
    static_force_N: float
    radius_m: float
    ratio: float
    rated_force_N: float  # sum of rated motor torques reflected to the belt
    drives: tuple  # model Drive objects on this pulley
    reflected_mass_kg: float
    efficiency: float = 1.0  # gearbox, motor shaft to pulley
    hold_force_N: float = 0.0  # share of the lift it holds at rest (brakes, holdback)
    motor_mass_kg: float = 0.0  # the motors' inertia reflected to the belt (part of reflected_mass_kg)


@dataclass
class BrakePoint:
    name: str
    node: int
    force_N: float  # full braking force at the belt
    delay_s: float
    ramp_s: float


@dataclass
class Mesh:
    """Arrays of the lumped chain (SI) and where the stations are."""

    mass_kg: np.ndarray  # (N,)
    length_m: np.ndarray  # (M,) element reference lengths
    chain_s_m: np.ndarray  # (N,) position of each node along the chain from the take-up
    node_chainage_m: np.ndarray  # (N,)
    node_elevation_m: np.ndarray  # (N,)
    node_strand: list[str]
    tables: list[TensionTable]
    table_index: np.ndarray  # (M,)
    static_tension_N: np.ndarray  # (M,) at element mid-points
    gravity_N: np.ndarray  # (N,) f_const: gravity along the belt
    drag_N: np.ndarray  # (N,) Coulomb drag capacity at the design speed
    drag_fixed_N: np.ndarray  # (N,) the tension-independent part of drag_N
    flexure_coef_N2: np.ndarray  # (M,) tension-dependent drag of an element: coef / T
    drives: list[DrivePoint]
    brakes: list[BrakePoint]
    stations: dict[str, int]  # station name -> node
    loop_node_to_mesh: dict[int, int]
    element_tension_floor_N: np.ndarray  # (M,) tension below which the flexure drag is held
    EA_N: float
    wave_speed_carry_m_s: float
    wave_speed_return_m_s: float
    takeup_force_N: float
    speed_m_s: float
    load_case: str
    method: str
    #: per node: the part of drag_fixed_N that is main resistance and follows the belt speed
    drag_speed_N: np.ndarray | None = None
    #: per node: the drag class (0 carry loaded, 1 carry empty, 2 return, 3 other) of drag_speed_N
    drag_class: np.ndarray | None = None
    #: per node: mass per metre of its belt (belt + idlers + coupled material) [kg/m]
    mass_per_m_kg_m: np.ndarray | None = None
    #: per node: material lumped at it [kg] and the sine of the belt's slope there [-]
    material_kg: np.ndarray | None = None
    node_sin_slope: np.ndarray | None = None
    #: material on the move: per element its set of sag-law tables (-1: the element's table
    #: does not depend on the material: return strand, pulleys), per set the table index of
    #: each load level, and the levels as fractions of the design's material load per metre
    level_set: np.ndarray | None = None  # (M,)
    level_tables: np.ndarray | None = None  # (n_sets, n_levels)
    level_fraction: np.ndarray | None = None  # (n_levels,)
    material_load_kg_m: float = 0.0

    @property
    def n_nodes(self) -> int:
        return self.mass_kg.size

    @property
    def n_elements(self) -> int:
        return self.length_m.size


#: load levels of the carry strand's sag law for material on the move (fractions 0 to 1 of
#: the design's load per metre): 21 keep the step of an element's tension at fixed strain,
#: when its material crosses a level, below 5 % of the loaded-to-empty difference
MATERIAL_LEVELS = 21


@lru_cache(maxsize=512)
def tension_table(pitch_m: float, weight_N_m: float, EA_N: float, T_max_N: float, EI_Nm2: float = 0.0) -> TensionTable:
    """The tabulated sag law of an element (built once per distinct pitch, weight, EA and EI:
    each table inverts the law at hundreds of tensions). ``EI_Nm2`` is the belt's bending
    stiffness in the beam-string sag shape of the paper's eq. 2 (:mod:`.sag`)."""
    return TensionTable.from_law(SagLaw(pitch=pitch_m, weight_per_length=weight_N_m, EA=EA_N, EI=EI_Nm2),
                                 T_max=T_max_N)


def _table_cache(EI_Nm2: float = 0.0):
    index: dict[tuple, int] = {}
    tables: list[TensionTable] = []

    def get(pitch_m: float, weight_N_m: float, EA_N: float, T_max: float) -> int:
        # weights within 0.25 % share a table: the sag strain goes as w^2, so the error is
        # below 0.5 % of a strain that is itself small against the elastic one at these tensions
        w = float(f"{weight_N_m:.3g}") if weight_N_m > 0 else 0.0
        key = (round(pitch_m, 6), w, EA_N, float(f"{T_max:.2g}"), float(EI_Nm2))
        if key not in index:
            index[key] = len(tables)
            tables.append(tension_table(*key))
        return index[key]

    return get, tables


def build_mesh(design: Design, loop: Loop, case: CaseResult, element_length_m: float | None = None,
               secant: bool = False) -> Mesh:
    """The lumped chain for one load case of one static method's solution."""
    h_target = element_length_m or design.dynamics.element_length_m
    segs, nodes = loop.segments, loop.nodes
    nseg = len(segs)
    belt = design.belt
    EA = belt.EA_N
    qB, qG = belt.mass_kg_m, design.material_load_kg_m
    T_static = case.tension_N
    tu_index = [p.name for p in design.pulleys].index(design.takeup.pulley)
    tu_seg = loop.pulley_segment(tu_index)
    order = [(tu_seg.index + 1 + k) % nseg for k in range(nseg - 1)]  # every segment but the take-up

    drive_power: dict[str, float] = {}
    for dr in design.drives:
        drive_power[dr.pulley] = drive_power.get(dr.pulley, 0.0) + dr.installed_power_W
    resist = case.segment_main_N + case.segment_secondary_N + case.segment_special_N
    parts = case.segment_main_parts_N
    flex = np.zeros(nseg)
    for k in ("belt_flexure", "material_flexure"):
        if k in parts:
            flex += parts[k]
    T_max_table = max(float(T_static.max()) * 4.0, belt.breaking_strength_N)
    get_table, tables = _table_cache(belt.bending_stiffness_Nm2)
    linear_index = None

    mass, chain_s, chain_c, chain_z, strand = [0.0], [0.0], [], [], []
    lengths, t_index, t_static, flex_coef, floors = [], [], [], [], []
    gravity, drag_fixed = [0.0], [0.0]
    drag_speed, drag_cls, mpm, mat, slope = [0.0], [3], [qB], [0.0], [0.0]
    level_key: list[tuple | None] = []  # per element: (pitch, cos) of a carry idler span
    main_part = case.segment_main_N
    loop_to_mesh: dict[int, int] = {tu_seg.end: 0}
    first = nodes[tu_seg.end]
    chain_c.append(first.chainage_m)
    chain_z.append(first.elevation_m)
    strand.append(first.strand)
    drives: list[DrivePoint] = []
    brakes: list[BrakePoint] = []
    pulley_nodes: dict[int, int] = {tu_index: 0}

    for idx in order:
        s = segs[idx]
        here = len(mass) - 1
        if s.kind == "pulley":
            p = design.pulleys[s.pulley]
            loop_to_mesh[s.start] = here
            loop_to_mesh[s.end] = here
            pulley_nodes[s.pulley] = here
            if p.name in drive_power:
                continue  # drive pulley mass is added with the drive below
            mass[here] += PULLEY_REDUCED_MASS_FACTOR * pulley_mass_kg(design, s.pulley)
            drag_fixed[here] += resist[idx]  # pulley wrap and bearing resistance
            continue
        if s.length_m <= 1e-9:
            if nodes[s.start].pulley is not None and nodes[s.end].pulley is not None:
                # two pulleys at one chainage: 1 m of belt between them (no idlers), so that
                # each pulley keeps its own node, its own tensions and its own slip check
                if linear_index is None:
                    linear_index = len(tables)
                    tables.append(TensionTable.linear(EA, T_max=T_max_table))
                lengths.append(PULLEY_GAP_M)
                t_index.append(linear_index)
                level_key.append(None)
                t_static.append(T_static[s.start])
                flex_coef.append(0.0)
                floors.append(0.0)
                mass[-1] += 0.5 * qB * PULLEY_GAP_M
                mass.append(0.5 * qB * PULLEY_GAP_M)
                gravity.append(-case.segment_lift_N[idx])
                drag_fixed.append(resist[idx])  # e.g. belt cleaners behind the head pulley
                drag_speed.append(0.0)
                drag_cls.append(3)
                mpm.append(qB)
                mat.append(0.0)
                slope.append(0.0)
                chain_s.append(chain_s[-1] + PULLEY_GAP_M)
                chain_c.append(nodes[s.end].chainage_m)
                chain_z.append(nodes[s.end].elevation_m)
                strand.append(s.strand)
                loop_to_mesh[s.end] = len(mass) - 1
            else:
                loop_to_mesh[s.end] = here
            continue
        n = max(1, math.ceil(s.length_m / h_target - 1e-9))
        h = s.length_m / n
        m_G = qG if is_loaded(s, case.load_case) else 0.0
        idler = s.idlers.rotating_mass_per_m_kg_m * IDLER_REDUCED_MASS_FACTOR
        m_per_m = qB + m_G + idler
        cosd = s.horizontal_m / s.length_m
        weight = (qB + m_G) * G * cosd
        k_tab = get_table(s.idlers.spacing_m, weight, EA, T_max_table)
        R_per_m = (resist[idx] - flex[idx]) / s.length_m
        S_per_m = max(main_part[idx] - flex[idx], 0.0) / s.length_m  # indentation, idler rolling / f-part
        cls = (0 if m_G > 0 else 1) if s.strand == CARRY else 2
        sin_seg = s.rise_m / s.length_m
        lift_per_m = case.segment_lift_N[idx] / s.length_m
        t0, t1 = T_static[s.start], T_static[s.end]
        # flexure drag is ~ 1/T: coef = drag x T, per element, from the static solution
        flex_per_m = flex[idx] / s.length_m
        floor = (qB + m_G) * G * s.idlers.spacing_m / (8 * 0.05)
        a0 = nodes[s.start]
        a1 = nodes[s.end]
        for j in range(n):
            frac = (j + 0.5) / n
            T_mid = t0 + (t1 - t0) * frac
            lengths.append(h)
            t_index.append(k_tab)
            level_key.append((s.idlers.spacing_m, cosd) if s.strand == CARRY and qG > 0 else None)
            t_static.append(T_mid)
            flex_coef.append(flex_per_m * h * max(T_mid, floor))
            floors.append(floor)
            # lump half an element on each end node
            mass[-1] += 0.5 * m_per_m * h
            gravity[-1] -= 0.5 * lift_per_m * h
            drag_fixed[-1] += 0.5 * R_per_m * h
            drag_speed[-1] += 0.5 * S_per_m * h
            if drag_cls[-1] == 3:
                drag_cls[-1] = cls
            mat[-1] += 0.5 * m_G * h
            slope[-1] = sin_seg if j > 0 or slope[-1] == 0.0 else 0.5 * (slope[-1] + sin_seg)
            mass.append(0.5 * m_per_m * h)
            mat.append(0.5 * m_G * h)
            slope.append(sin_seg)
            gravity.append(-0.5 * lift_per_m * h)
            drag_fixed.append(0.5 * R_per_m * h)
            drag_speed.append(0.5 * S_per_m * h)
            drag_cls.append(cls)
            mpm.append(m_per_m)
            chain_s.append(chain_s[-1] + h)
            f = (j + 1) / n
            chain_c.append(a0.chainage_m + (a1.chainage_m - a0.chainage_m) * f)
            chain_z.append(a0.elevation_m + (a1.elevation_m - a0.elevation_m) * f)
            strand.append(s.strand)
        loop_to_mesh[s.end] = len(mass) - 1
    # the last node is the take-up pulley's entry
    loop_to_mesh[tu_seg.start] = len(mass) - 1
    mass_a = np.array(mass)
    # the take-up pulley turns with the belt at both ends of the cut loop (its reduced mass,
    # half at each end); its translation is in the take-up carriage (scenarios.takeup_mass_kg)
    m_tu = PULLEY_REDUCED_MASS_FACTOR * pulley_mass_kg(design, tu_index)
    mass_a[0] += 0.5 * m_tu
    mass_a[-1] += 0.5 * m_tu
    lengths_a = np.array(lengths)
    t_static_a = np.array(t_static)
    flex_coef_a = np.array(flex_coef)
    floors_a = np.array(floors)

    # drives and brakes
    for k, p in enumerate(design.pulleys):
        if p.name not in drive_power:
            continue
        node = pulley_nodes[k]
        r = 0.5 * p.diameter_m
        drs = tuple(d for d in design.drives if d.pulley == p.name)
        ratio = gear_ratio(drs[0].motor_speed_rpm, p.diameter_m, belt.speed_m_s)
        J = 0.0
        J_motor = 0.0
        rated = 0.0
        for d in drs:
            Jm = d.motor_inertia_kg_m2 if d.motor_inertia_kg_m2 is not None else default_motor_inertia_kg_m2(
                d.motor_power_W)
            if d.control == "fluid_coupling":
                # the motor turns at its own speed behind the coupling: only the coupling's
                # output side (flywheel, gearbox, pulley) moves with the belt
                Jm = 0.0
            J += d.count * (Jm + d.flywheel_inertia_kg_m2)
            J_motor += d.count * Jm
            rated += d.count * d.motor_power_W * d.efficiency / belt.speed_m_s
        Jp = p.inertia_kg_m2 if p.inertia_kg_m2 is not None else PULLEY_REDUCED_MASS_FACTOR * pulley_mass_kg(
            design, k) * r * r
        m_ref = reflected_mass(J, r, ratio) + reflected_mass(Jp, r)
        mass_a[node] += m_ref
        seg = loop.pulley_segment(k)
        static_force = T_static[seg.start] - T_static[seg.end]
        eff = drs[0].efficiency
        drives.append(DrivePoint(p.name, node, drive_power[p.name] / design.installed_power_W, static_force, r, ratio,
                                 rated, drs, m_ref, eff, 0.0, reflected_mass(J_motor, r, ratio)))
        for b in design.brakes:
            if b.pulley == p.name:
                # a high-speed brake takes the belt's power through the gearbox, whose losses
                # add to the braking: F = M i / (eta R) (power balance F v eta = M omega_motor)
                f = b.count * b.torque_Nm * (ratio / eff if b.on_high_speed_shaft else 1.0) / r
                brakes.append(BrakePoint(b.name, node, f, b.delay_s, b.ramp_s))
    for b in design.brakes:
        if b.pulley not in drive_power:
            k = [p.name for p in design.pulleys].index(b.pulley)
            p = design.pulleys[k]
            f = b.count * b.torque_Nm / (0.5 * p.diameter_m)
            brakes.append(BrakePoint(b.name, pulley_nodes[k], f, b.delay_s, b.ramp_s))

    # node drag at the static tensions: fixed part + half the flexure of each adjacent element
    flex_node = np.zeros(mass_a.size)
    fe = flex_coef_a / np.maximum(t_static_a, floors_a)
    flex_node[:-1] += 0.5 * fe
    flex_node[1:] += 0.5 * fe
    drag_fixed_a = np.maximum(np.array(drag_fixed), 0.0)

    stations = station_nodes(design, loop, loop_to_mesh, chain_c, chain_z, strand)
    # the carry strand's sag law at every load level, for the material on the move: the
    # levels' weights on each distinct (pitch, slope) of the carry idlers (level 0 and the
    # last are the empty and loaded tables of the load case)
    fractions = np.linspace(0.0, 1.0, MATERIAL_LEVELS)
    sets: dict[tuple, int] = {}
    set_of = np.full(len(lengths), -1, dtype=np.int64)
    rows: list[list[int]] = []
    for j, key in enumerate(level_key):
        if key is None:
            continue
        if key not in sets:
            sets[key] = len(rows)
            pitch, cosd = key
            rows.append([get_table(pitch, (qB + f * qG) * G * cosd, EA, T_max_table) for f in fractions])
        set_of[j] = sets[key]
    m_carry = qB + qG + design.carry_idlers.rotating_mass_per_m_kg_m * IDLER_REDUCED_MASS_FACTOR
    m_return = qB + design.return_idlers.rotating_mass_per_m_kg_m * IDLER_REDUCED_MASS_FACTOR
    return Mesh(
        mass_kg=mass_a, length_m=lengths_a, chain_s_m=np.array(chain_s), node_chainage_m=np.array(chain_c),
        node_elevation_m=np.array(chain_z), node_strand=strand, tables=tables, table_index=np.array(t_index),
        static_tension_N=t_static_a, gravity_N=np.array(gravity),
        drag_N=drag_fixed_a + flex_node, drag_fixed_N=drag_fixed_a, flexure_coef_N2=flex_coef_a, drives=drives,
        brakes=brakes, stations=stations, loop_node_to_mesh=loop_to_mesh, element_tension_floor_N=floors_a, EA_N=EA,
        wave_speed_carry_m_s=math.sqrt(EA / m_carry), wave_speed_return_m_s=math.sqrt(EA / m_return),
        takeup_force_N=case.takeup_force_N, speed_m_s=belt.speed_m_s, load_case=case.load_case, method=case.method,
        drag_speed_N=np.minimum(np.array(drag_speed), drag_fixed_a), drag_class=np.array(drag_cls),
        mass_per_m_kg_m=np.array(mpm), material_kg=np.array(mat), node_sin_slope=np.array(slope),
        level_set=set_of, level_tables=np.array(rows, dtype=np.int64).reshape(len(rows), fractions.size),
        level_fraction=fractions, material_load_kg_m=float(qG),
    )


def station_nodes(design: Design, loop: Loop, loop_to_mesh: dict[int, int], chainage, elevation,
                  strand) -> dict[str, int]:
    """Named stations: take-up, tail, each drive pulley, every pulley, the carry strand's low
    points and concave curves (where the slope increases in the travel direction)."""
    out: dict[str, int] = {}
    names = [p.name for p in design.pulleys]
    tu = names.index(design.takeup.pulley)
    out["take-up"] = 0
    tail_seg = loop.pulley_segment(len(design.pulleys) - 1)
    out["tail"] = loop_to_mesh[tail_seg.end]
    for k, p in enumerate(design.pulleys):
        if k == tu or (k == len(design.pulleys) - 1 and p.name == "tail"):
            continue
        seg = loop.pulley_segment(k)
        out[p.name] = loop_to_mesh[seg.start]
    pts = design.profile
    for i in range(1, len(pts) - 1):
        s_in = (pts[i].elevation_m - pts[i - 1].elevation_m) / (pts[i].chainage_m - pts[i - 1].chainage_m)
        s_out = (pts[i + 1].elevation_m - pts[i].elevation_m) / (pts[i + 1].chainage_m - pts[i].chainage_m)
        label = None
        if s_in < 0 <= s_out:
            label = f"low point carry {pts[i].chainage_m:g} m"
        elif s_out > s_in + 1e-6:
            label = f"concave carry {pts[i].chainage_m:g} m"
        if label:
            for n in loop.nodes:
                if n.strand == CARRY and n.pulley is None and abs(n.chainage_m - pts[i].chainage_m) < 1e-9:
                    out[label] = loop_to_mesh[n.index]
    return out
