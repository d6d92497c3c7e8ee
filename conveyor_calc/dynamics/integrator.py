r"""Time integration of the lumped belt model (paper eq. 1, ``M x'' + C x' + K(x) x = F(t)``).

Model
-----
A chain (open, ``N`` nodes, ``N - 1`` elements) or a closed loop (``N`` elements) of lumped
masses ``m_i`` [kg] connected by belt elements.  Element ``j`` joins node ``j`` to node
``j + 1`` (the last element of a loop joins node ``N - 1`` to node 0); its reference chord
length is ``h_j`` [m].  Node displacement ``x_i`` [m] and velocity ``v_i`` [m/s] are measured
along the belt path in the direction of belt travel (nodes are fixed stations of the conveyor;
the belt flows through them, the usual Lagrangian-on-stations approximation that neglects
convective terms because belt speed << wave speed).

* Element strain ``eps_j = eps0_j + (x_{j+1} - x_j) / h_j`` [-]; ``eps0`` is the strain at
  ``x = 0`` (from the static tensions: ``eps0 = table.strain(T_static)``).
* Elastic tension ``T_el = T(eps)`` from a :class:`~conveyor_calc.dynamics.sag.TensionTable`
  (sag law of paper eqs. 3-7, or linear), never negative.
* Kelvin-Voigt damping ``T_d = eta EA d(eps)/dt = (eta EA / h) (v_{j+1} - v_j)`` [N]; ``eta``
  [s] is a retardation time.  For harmonic strain at angular frequency ``omega`` it gives a
  loss factor ``tan(delta) = eta omega``: :func:`eta_from_loss_factor`.  No compression: damping
  acts only while the element is taut (``T_el > 0``) and is switched off for the step in an
  element where it would make the total tension negative (active-set iteration).
* Nodal forces: constant ``f_const`` (gravity along the slope, ``-m g sin(theta)`` per node),
  an external array ``f_ext`` that a controller callback may change at its control interval,
  drag = Coulomb part ``coulomb`` [N] + viscous part ``viscous * v`` [N s/m]
  (with ``v_reg = None`` the Coulomb part is the exact set-valued law, so a belt at rest is
  held up to the friction capacity; with ``v_reg > 0`` it is regularised as
  ``coulomb * clip(v / v_reg, -1, 1)`` -- a smooth right-hand side for ODE solvers), and
  :class:`Actuator` time histories at nodes: drive forces (signed) and brakes (a Coulomb
  torque that holds at rest).
* Boundaries: fixed nodes, nodes with prescribed velocity history (their reaction force is
  recorded), free nodes (default), and a :class:`TakeUp` joining the two ends of an open chain
  (the loop cut at the take-up pulley).

Scheme (why)
------------
IMEX leapfrog: the elastic (non-linear) forces are integrated explicitly with the
Stormer-Verlet / leapfrog scheme in kick-drift form (velocities at half steps), the
Kelvin-Voigt damping implicitly (backward Euler), every other dissipative or constraint force
as a velocity projection within the kick.  One step ``n -> n+1``:

1. element strains from ``x^n``; ``T_el`` by an O(1) table lookup (each element caches its
   table segment); the tension envelope of the previous step is updated on the way;
2. explicit kick with ``T_el``, constant, external, actuator and viscous forces (and, at the
   two take-up ends, the take-up tension of the previous step as a predictor);
3. Coulomb drag and brakes as an implicit, node-local projection (stick if the capacity
   suffices, else slide with the full friction impulse): exact holding at rest without
   regularisation, unconditionally stable;
4. prescribed velocities overwrite their nodes (Dirichlet rows of the damping system);
5. damping: solve ``(M + dt C) v^{n+1/2} = M v*``; ``C`` is tridiagonal (cyclic for a loop:
   Sherman-Morrison), constant as long as no element changes between slack and taut, so it is
   factorised only then (twisted factorisation: the solve runs from both ends at once, two
   independent FMA chains, no divisions).  An element whose damping would make its total
   tension negative is switched off for the step and the system re-solved;
6. a second Coulomb pass with the capacity the first pass left (damping moved the node);
7. take-up: an impulse correction that enforces the carriage equation and the kinematic
   constraint exactly;
8. drift ``x^{n+1} = x^n + dt v^{n+1/2}``; energy credits; output.

Why this and not RK45 / a fully implicit scheme: the problem is wave propagation; resolving a
tension front needs ``dt ~ h / c`` anyway, and at that step size the explicit elastic update is
second-order accurate, symplectic (no energy drift, so the energy balance closes) and costs one
table lookup per element.  The stability limit is ``dt < 2 / omega_max`` (``= h / c`` for a
uniform chain; computed here from a Gershgorin bound with the steepest slope of each table, so
the non-linear law, whose tangent never exceeds ``EA``, is covered).  Kelvin-Voigt damping is
stiff at the mesh scale (damping ratio of the highest mode ``eta c / h``, about 7 for a steel
cord belt with ``eta = 0.016 s``, ``c = 2300 m/s``, ``h = 5 m``): explicit damping would cut
``dt`` by more than an order of magnitude and an ODE solver (RK45) is limited by the same
eigenvalue, hence the implicit tridiagonal damping.  A fully implicit (Newmark/Newton) scheme
would allow ``dt >> h / c`` only at the price of smeared fronts and several banded solves per
step.

Why numba: the step is a handful of sweeps over nodes and elements with table gathers,
branches (slack, stick/slip) and two tridiagonal recurrences.  Vectorised numpy would need
~30 temporary arrays per step (several microseconds of interpreter and allocation overhead per
step for a 730-element loop, i.e. far above 10 ns per element-step) and cannot express the
recurrences at all.  The kernel is one function compiled once (``cache=True``, a single
signature); its loops are kept short and branch-free so LLVM can vectorise them, table indices
are unsigned (numba then omits negative-index wrap-around code, which otherwise doubles the
cost of a gather), and nothing with many array arguments is called per element (a numba call
passing a dozen arrays costs ~0.2 us in reference counting).  ``benchmarks/bench_dynamics.py``
measures the result.

Accuracy: second order in ``dt`` for the elastic part, first order for damping and friction
(their time scales are far longer than ``dt`` for the physical modes).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable, Mapping, Sequence

import numpy as np
import numba as nb

from .energy import EnergyLedger
from .sag import MAX_SEGMENTS, TensionTable

__all__ = [
    "Actuator",
    "SlipDrive",
    "TakeUp",
    "ChainModel",
    "ControlState",
    "SimulationResult",
    "simulate",
    "critical_time_step",
    "equilibrium_tensions",
    "eta_from_loss_factor",
    "torque_to_force",
    "reflected_mass",
    "linear_matrices",
    "natural_frequencies",
]

PROGRESS_WALL_S = 0.2  # [s] longest wall time between two progress calls (about)
_TAKEUP_KINDS = {"gravity": 1, "winch": 1, "fixed": 2}


# ---------------------------------------------------------------------------------------------
# small helpers with formulas
# ---------------------------------------------------------------------------------------------

def eta_from_loss_factor(loss_factor: float, frequency: float) -> float:
    r"""Kelvin-Voigt retardation time ``eta = tan(delta) / (2 pi f)`` [s].

    A Kelvin-Voigt element ``T = EA (eps + eta d eps/dt)`` under harmonic strain at frequency
    ``f`` [Hz] dissipates per cycle the fraction ``2 pi tan(delta)`` of its peak energy with
    ``tan(delta) = eta omega`` (Nordell & Ciozda 1984 use this rheology for belts).  Pick ``f``
    in the band of interest (the loop's first natural frequencies, 0.1-2 Hz); higher
    frequencies are damped more (KV overdamps the mesh scale, which is harmless).

    >>> round(eta_from_loss_factor(0.1, 1.0), 5)
    0.01592
    """
    return float(loss_factor) / (2.0 * math.pi * float(frequency))


def torque_to_force(torque, radius, ratio=1.0, efficiency=1.0):
    r"""Belt force of a drive or brake torque: ``F = M i eta / R`` [N].

    ``torque`` [N m] on the shaft with gear ratio ``ratio`` (shaft speed / pulley speed; 1 for
    the pulley shaft), ``radius`` pulley radius [m], ``efficiency`` of the gearbox.

    >>> round(torque_to_force(2700.0, 0.8, ratio=21.8), 1)   # one 2.7 kNm high-speed brake
    73575.0
    """
    return np.asarray(torque, dtype=float) * ratio * efficiency / radius if np.ndim(torque) \
        else float(torque) * ratio * efficiency / radius


def reflected_mass(inertia, radius, ratio=1.0):
    r"""Mass equivalent of a rotating inertia at the belt: ``m = J i^2 / R^2`` [kg].

    ``inertia`` [kg m^2] on a shaft with ratio ``ratio`` to the pulley of radius ``radius``
    [m].  Add it to the drive node's mass.

    >>> round(reflected_mass(20.0, 0.8, ratio=21.8))
    14851
    """
    return float(inertia) * ratio**2 / radius**2


def _signal(value, name="signal"):
    """(times, values) arrays of a piecewise-linear time history; a scalar is constant."""
    if np.isscalar(value):
        return np.array([0.0]), np.array([float(value)])
    t, y = value
    t = np.atleast_1d(np.asarray(t, dtype=float))
    y = np.atleast_1d(np.asarray(y, dtype=float))
    if t.shape != y.shape or t.size == 0:
        raise ValueError(f"{name}: times and values must be non-empty and of equal length")
    if np.any(np.diff(t) < 0):
        raise ValueError(f"{name}: times must be non-decreasing")
    return t, y


# ---------------------------------------------------------------------------------------------
# model description
# ---------------------------------------------------------------------------------------------

@dataclass
class Actuator:
    """A force history at one node.

    ``kind="force"``: signed force along belt travel [N] (a drive: ``torque_to_force``).
    ``kind="brake"``: friction capacity [N] (>= 0) acting against the motion of the node and
    holding it at rest (implicit Coulomb, see the module doc).
    ``values`` is a piecewise-linear history at ``times`` [s] (held constant outside), or a
    scalar.
    """

    node: int
    kind: str
    values: object
    times: object = None

    def signal(self):
        if self.times is None:
            return _signal(self.values, "actuator")
        return _signal((self.times, self.values), "actuator")


@dataclass
class TakeUp:
    r"""Take-up joining the two ends of an open chain (node 0 leaves it, node ``N-1`` enters).

    The loop is cut at the take-up pulley.  Carriage travel ``u`` [m] (positive lengthens the
    belt path) satisfies ``u = u0 + (x_{N-1} - x_0) / 2`` (paper: the take-up moves by the
    difference of the end displacements), and both belt ends carry the take-up tension
    ``T_tu``; the carriage obeys ``m_c u'' = F - 2 T_tu``.

    ``kind``:

    * ``"gravity"``: ``force`` = weight of the counterweight (``m g``, or any constant /
      history) [N], ``mass`` = counterweight + carriage mass [kg] (``T_tu = F/2`` at rest);
    * ``"fixed"``: rigid (``u`` constant); ``force`` and ``mass`` are ignored;
    * ``"winch"``: force-controlled (``force`` = set force history [N]), carriage speed limited
      to ``speed_limit`` [m/s]; locked (rigid) during the ``lock`` intervals ``[(t_on, t_off),
      ...]`` [s] or while a controller sets ``ControlState.takeup_lock``.  ``mass`` =
      carriage + reflected winch inertia [kg].

    ``friction`` [N]: Coulomb friction of the carriage against its motion (gravity and winch;
    exact set-valued law: the carriage sticks while ``|F - 2 T_tu| <= friction``; since the
    implicit carriage update is monotone in the force, the stick/slide decision is made by
    trying ``F -/+ friction``).  ``u_min``, ``u_max`` [m]: end stops of the travel; the
    carriage is held rigidly (a hard, fully inelastic stop) while a step would take it past
    one (``SimulationResult.takeup`` column 3 counts the steps spent on a stop).

    Implemented as a constraint impulse per step (exact for the massless and the rigid case).
    """

    kind: str = "gravity"
    force: object = 0.0
    mass: float = 0.0
    speed_limit: float = math.inf
    lock: Sequence[tuple[float, float]] = ()
    u0: float = 0.0
    friction: float = 0.0
    u_min: float = -math.inf
    u_max: float = math.inf

    def __post_init__(self):
        if self.kind not in _TAKEUP_KINDS:
            raise ValueError(f"take-up kind must be one of {sorted(_TAKEUP_KINDS)}")
        if self.mass < 0 or self.speed_limit <= 0 or self.friction < 0:
            raise ValueError("take-up mass and friction must be >= 0 and speed_limit > 0")
        if not self.u_min <= self.u0 <= self.u_max:
            raise ValueError("take-up u0 must lie between u_min and u_max")


@dataclass
class SlipDrive:
    r"""A drive pulley on which the belt may slip (Euler-Eytelwein friction coupling).

    The drive node's mass splits into the belt on the pulley (``belt_mass`` [kg]) and the
    rotor (``rotor_mass`` [kg]: pulley, gearbox, couplings, motors and flywheels reflected to
    the belt, :func:`reflected_mass`).  While the belt grips they move as one node (the
    friction force ``F_c`` that the rotor passes to the belt follows from the rotor's own
    balance, ``F_c = F_motor - F_brake - m_r a``).  When ``|F_c|`` exceeds the capstan limit
    ``T_2 (e^{mu theta} - 1)`` (Euler-Eytelwein, ``T_2`` the smaller of the two belt tensions at
    the pulley, ``friction_ratio = e^{mu theta} - 1``) the belt slips: the pulley becomes its
    own degree of freedom, driven by the motor force and braked by the brakes and the node's
    drag, coupled to the belt by the sliding friction ``F_c = +/- T_2 (e^{mu theta} - 1)``;
    it grips again when the relative velocity changes sign (momentum conserved).

    Explicit stability: the belt-side node must not be lighter than the explicit step allows
    (``critical_time_step`` is computed with the gripping mass); if the physical belt mass on
    the pulley is lighter, :func:`simulate` lumps the missing mass from the rotor to the belt
    (mass scaling; the total inertia is unchanged).  A controller sees the rotor speed in
    ``ControlState.rotor_v`` and its force on the node (``f_ext``, ``viscous``) acts on the rotor.
    """

    node: int
    rotor_mass: float
    friction_ratio: float


def _per(value, n, name, dtype=float):
    a = np.asarray(value, dtype=dtype)
    if a.ndim == 0:
        a = np.full(n, a, dtype=dtype)
    if a.shape != (n,):
        raise ValueError(f"{name} must be a scalar or have length {n}, got shape {a.shape}")
    return np.ascontiguousarray(a)


@dataclass
class ChainModel:
    r"""Array description of the lumped belt (all SI).

    Parameters
    ----------
    mass : (N,) nodal masses [kg] (belt + coupled material + reduced idler masses over the
        node's tributary length; add drive inertia via :func:`reflected_mass`)
    length : (M,) element reference chord lengths ``h`` [m]
    tables : a :class:`TensionTable` or a list of them
    table_index : (M,) index into ``tables`` per element (scalar: all the same)
    closed : ``True`` for a closed loop (``M = N``), else an open chain (``M = N - 1``)
    strain0 : (M,) element strain at ``x = 0`` [-] (default 0)
    eta : (M,) Kelvin-Voigt retardation time [s] (scalar ok; 0 = undamped)
    damping_EA : (M,) modulus in the damping term [N] (default: each table's ``EA``)
    f_const : (N,) constant nodal force [N] (gravity along slope etc.)
    coulomb : (N,) Coulomb drag capacity [N] (>= 0)
    viscous : (N,) viscous drag coefficient [N s/m] (>= 0)
    v_reg : ``None`` (exact set-valued Coulomb) or regularisation speed [m/s]
    actuators : list of :class:`Actuator`
    prescribed : ``{node: (times, velocities)}`` or ``{node: velocity}`` [s, m/s]
    fixed : nodes held at rest (same as prescribed velocity 0)
    takeup : :class:`TakeUp` (open chains only)
    one_way : nodes that cannot move backwards (holdbacks): a one-way stop ``v >= 0`` applied
        in the same implicit projection as the Coulomb friction (exact: zero creep)
    breakaway : stick capacity of the Coulomb drag at rest / its sliding value [-] (a node at
        rest breaks away only when the force exceeds ``breakaway x coulomb``, then slides
        against ``coulomb``); a controller may set it per node (``ControlState.coulomb_rest``)
    mass_min : (N,) least mass each node may be given during the run by a controller
        (``ControlState.mass_update``: material that leaves the belt) [kg]; the stable time
        step is computed with it (default: ``mass``, the masses do not change)
    """

    mass: np.ndarray
    length: np.ndarray
    tables: object
    table_index: object = 0
    closed: bool = False
    strain0: object = 0.0
    eta: object = 0.0
    damping_EA: object = None
    f_const: object = 0.0
    coulomb: object = 0.0
    viscous: object = 0.0
    v_reg: float | None = None
    actuators: Sequence[Actuator] = ()
    prescribed: Mapping[int, object] = field(default_factory=dict)
    fixed: Sequence[int] = ()
    takeup: TakeUp | None = None
    one_way: Sequence[int] = ()
    breakaway: float = 1.0
    slip_drives: Sequence[SlipDrive] = ()
    mass_min: object = None

    def __post_init__(self):
        self.mass = np.ascontiguousarray(np.asarray(self.mass, dtype=float))
        N = self.mass.size
        M = N if self.closed else N - 1
        if N < 2:
            raise ValueError("need at least two nodes")
        if np.any(self.mass <= 0):
            raise ValueError("nodal masses must be positive")
        self.length = _per(self.length, M, "length")
        if np.any(self.length <= 0):
            raise ValueError("element lengths must be positive")
        if isinstance(self.tables, TensionTable):
            self.tables = [self.tables]
        self.tables = list(self.tables)
        self.table_index = _per(self.table_index, M, "table_index", np.int64)
        if self.table_index.min() < 0 or self.table_index.max() >= len(self.tables):
            raise ValueError("table_index out of range")
        for t in self.tables:
            if len(t.de) > MAX_SEGMENTS:
                raise ValueError("table has too many segments")
        self.strain0 = _per(self.strain0, M, "strain0")
        self.eta = _per(self.eta, M, "eta")
        if self.damping_EA is None:
            self.damping_EA = np.array([self.tables[k].EA for k in self.table_index])
        self.damping_EA = _per(self.damping_EA, M, "damping_EA")
        self.f_const = _per(self.f_const, N, "f_const")
        self.coulomb = _per(self.coulomb, N, "coulomb")
        self.viscous = _per(self.viscous, N, "viscous")
        if np.any(self.coulomb < 0) or np.any(self.viscous < 0) or np.any(self.eta < 0):
            raise ValueError("coulomb, viscous and eta must be >= 0")
        if self.v_reg is not None and not self.v_reg > 0:
            raise ValueError("v_reg must be None or > 0")
        if self.takeup is not None and self.closed:
            raise ValueError("a take-up joins the ends of an open chain (closed=False)")
        for a in self.actuators:
            if not 0 <= a.node < N or a.kind not in ("force", "brake"):
                raise ValueError(f"bad actuator {a}")
        pres = set(self.prescribed) | set(self.fixed)
        if any(not 0 <= i < N for i in pres):
            raise ValueError("prescribed/fixed node out of range")
        if self.takeup is not None and ({0, N - 1} & pres):
            raise ValueError("take-up end nodes cannot have prescribed velocity")
        if any(not 0 <= i < N for i in self.one_way):
            raise ValueError("one-way (holdback) node out of range")
        if not self.breakaway > 0:
            raise ValueError("breakaway must be > 0")
        for sd in self.slip_drives:
            if not 0 < sd.node < N - 1 or not 0 < sd.rotor_mass < self.mass[sd.node] or sd.friction_ratio < 0:
                raise ValueError(f"bad slip drive {sd}: an inner node, 0 < rotor_mass < node mass, ratio >= 0")
        self.mass_min = self.mass.copy() if self.mass_min is None else _per(self.mass_min, N, "mass_min")
        if np.any(self.mass_min <= 0) or np.any(self.mass_min > self.mass * (1 + 1e-12)):
            raise ValueError("mass_min must be positive and not above mass")

    @property
    def n_nodes(self) -> int:
        return self.mass.size

    @property
    def n_elements(self) -> int:
        return self.length.size


@dataclass
class ControlState:
    """What a controller callback sees and may change (zero-order hold between calls).

    Writable arrays (modified in place): ``f_ext`` [N], ``coulomb`` [N], ``viscous`` [N s/m].
    Read-only views: ``x`` [m], ``v`` [m/s] (half-step velocity), ``tension`` [N] (elastic
    part at the last step).  ``takeup_lock``: ``None`` (use the schedule) / ``True`` /
    ``False``; ``takeup_force``: ``None`` (use the history) or a force [N].
    ``coulomb_rest`` [N] (writable): the drag that holds a node at rest (breakaway); values
    below ``coulomb`` count as ``coulomb``.

    Material on the move (taken over after the call, then reset to ``None``):
    ``mass_update = (nodes, masses [kg])`` gives nodes new masses (not below
    ``ChainModel.mass_min``, not a slip drive's node; the velocity is kept: material that
    arrives moves with the belt); ``table_update = (elements, table indices)`` gives elements
    another tension table (the sag law of the weight they now carry; the strain is kept).
    The kinetic and strain energy either brings goes to ``EnergyLedger.work_material``.
    ``mass`` and ``table_index`` are read-only views of the current values.
    """

    t: float
    x: np.ndarray
    v: np.ndarray
    tension: np.ndarray
    f_ext: np.ndarray
    coulomb: np.ndarray
    viscous: np.ndarray
    takeup_lock: bool | None = None
    takeup_force: float | None = None
    coulomb_rest: np.ndarray | None = None
    rotor_v: np.ndarray | None = None  # per slip drive: the pulley's surface speed [m/s]
    mass: np.ndarray | None = None
    table_index: np.ndarray | None = None
    mass_update: tuple | None = None
    table_update: tuple | None = None


@dataclass
class SimulationResult:
    """Output of :func:`simulate` (SI units).

    ``t`` (n_out,) [s]; ``x``, ``v`` (n_out, len(record_nodes)) [m, m/s] (``v`` = mean of the
    half-step velocities around ``t``); ``tension`` (n_out, len(record_elements)) [N] (elastic +
    damping); ``takeup`` (n_out, 4): carriage travel ``u`` [m], take-up belt tension [N],
    carriage speed [m/s], steps spent on an end stop so far; ``reaction`` (n_out, n_prescribed) [N] force applied by prescribed /
    fixed nodes (order ``prescribed_nodes``).
    Envelopes over every step: per element ``T_max``, ``T_min`` [N] and ``T_max_time``,
    ``T_min_time`` [s] (element ``j`` joins nodes ``j`` and ``j+1``); per node ``v_max``,
    ``v_min`` [m/s], sampled at the output steps.
    ``energy``: :class:`~conveyor_calc.dynamics.energy.EnergyLedger` at the output times.
    ``x_final``, ``v_final``: state for a restart (``v`` at ``t_end - dt/2``);
    ``wall_time``, ``cpu_time`` [s] of the call;
    ``takeup_state_final`` (u, u', T_tu) (pass as ``takeup_state0`` to continue).
    ``slip`` (n_out, n_slip_drives): relative travel of the pulley surface against the belt
    [m] (positive: the pulley ran ahead); ``rotor_v`` (n_out, n_slip_drives) pulley surface speed.
    ``mass_final``, ``table_index_final``: node masses and element tables at the end (a
    controller may change them: material on the move).
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    tension: np.ndarray
    takeup: np.ndarray
    reaction: np.ndarray
    record_nodes: np.ndarray
    record_elements: np.ndarray
    prescribed_nodes: np.ndarray
    T_max: np.ndarray
    T_max_time: np.ndarray
    T_min: np.ndarray
    T_min_time: np.ndarray
    v_max: np.ndarray
    v_min: np.ndarray
    energy: EnergyLedger | None
    x_final: np.ndarray
    v_final: np.ndarray
    takeup_state_final: np.ndarray
    dt: float
    n_steps: int
    wall_time: float
    cpu_time: float = math.nan
    slip: np.ndarray | None = None
    rotor_v: np.ndarray | None = None
    mass_final: np.ndarray | None = None         # (N,) node masses at the end [kg]
    table_index_final: np.ndarray | None = None  # (M,) element tables at the end

    @property
    def ns_per_element_step(self) -> float:
        """Wall time per element and step [ns] (includes set-up, Python overhead, callbacks)."""
        return 1e9 * self.wall_time / max(1, self.n_steps * self.T_max.size)

    @property
    def cpu_ns_per_element_step(self) -> float:
        """Thread CPU time per element and step [ns] (insensitive to other load on the host)."""
        return 1e9 * self.cpu_time / max(1, self.n_steps * self.T_max.size)


# ---------------------------------------------------------------------------------------------
# analysis helpers
# ---------------------------------------------------------------------------------------------

@lru_cache(maxsize=2048)
def _table_kmax(tab: TensionTable) -> float:
    """Steepest slope dT/deps of a table [N] (tables are immutable and hashed by identity, so
    the value is kept: a scenario asks for it of every table several times)."""
    slopes = [tab.slope_end]
    for k in range(len(tab.de)):
        seg = tab.T[tab.offset[k]:tab.offset[k] + tab.count[k]]
        slopes.append(float(np.max(np.diff(seg))) / tab.de[k])
    if tab.bp[0] > tab.eps_slack:
        slopes.append(tab.T[0] / (tab.bp[0] - tab.eps_slack))
    return max(slopes)


def critical_time_step(model: ChainModel) -> float:
    r"""Stability limit ``dt_crit = 2 / omega_max`` [s] of the explicit elastic update.

    ``omega_max^2 <= max_i [ (k_{i-1} + k_i)/m_i + k_{i-1}/sqrt(m_i m_{i-1}) +
    k_i/sqrt(m_i m_{i+1}) ]`` (Gershgorin on ``M^-1/2 K M^-1/2``) with element stiffness
    ``k_j = max dT/deps / h_j`` (steepest slope of the element's table, ``~EA``).  For a
    uniform chain this is exact: ``dt_crit = h / c``, ``c = sqrt(EA / m')`` (physics.md §5).
    Prescribed nodes do not move and drop out of the bound; ``m_i`` is the least mass the node
    may reach in the run (``ChainModel.mass_min``).
    """
    row = _gershgorin_rows(model, model.mass_min)
    lam = row.max()
    return 2.0 / math.sqrt(lam) if lam > 0 else math.inf


def _gershgorin_rows(model: ChainModel, mass: np.ndarray, k: np.ndarray | None = None) -> np.ndarray:
    """Gershgorin bounds of ``omega^2`` per node (see :func:`critical_time_step`); ``k`` the
    element stiffnesses (computed when not given)."""
    N, M = model.n_nodes, model.n_elements
    if k is None:
        kmax = np.array([_table_kmax(t) for t in model.tables])
        k = kmax[model.table_index] / model.length
    p = np.arange(M)
    q = (p + 1) % N
    row = np.zeros(N)
    fixed = np.zeros(N, bool)
    fixed[list(model.prescribed) + list(model.fixed)] = True
    for a, b in ((p, q), (q, p)):
        off = np.where(fixed[b], 0.0, k / np.sqrt(mass[a] * mass[b]))
        np.add.at(row, a, k / mass[a] + off)
    row[fixed] = 0.0
    return row


def _stable_belt_mass(model: ChainModel, node: int, belt_mass: float) -> float:
    """Least belt-side mass of a slipping drive node that keeps the explicit step of the
    gripping model stable (Gershgorin bound of the node and its neighbours not above the
    largest bound of the whole chain), by bisection; ``belt_mass`` if that is already enough.
    The difference is lumped from the rotor to the belt (mass scaling)."""
    kmax = np.array([_table_kmax(t) for t in model.tables])
    k = kmax[model.table_index] / model.length
    lam = float(_gershgorin_rows(model, model.mass, k).max())
    idx = [j for j in (node - 1, node, node + 1) if 0 <= j < model.n_nodes]

    def ok(mb):
        mm = model.mass.copy()
        mm[node] = mb
        return float(_gershgorin_rows(model, mm, k)[idx].max()) <= lam * (1 + 1e-9)

    total = float(model.mass[node])
    if belt_mass > 0 and ok(belt_mass):
        return belt_mass
    lo, hi = max(belt_mass, 1e-6), total
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return min(hi, total * 0.999)


def _mesh_damping_ratio(model: ChainModel) -> float:
    """Smallest Kelvin-Voigt damping ratio of the highest mesh mode, ``eta c / h`` [-]."""
    kmax = np.array([_table_kmax(t) for t in model.tables])[model.table_index]
    N = model.n_nodes
    p = np.arange(model.n_elements)
    mm = 0.5 * (model.mass[p] + model.mass[(p + 1) % N])
    c = np.sqrt(kmax * model.length / mm)  # wave speed with m' ~ m_node / h
    return float(np.min(model.eta * c / model.length))


def equilibrium_tensions(f_net, T_start: float, closed: bool = False):
    r"""Element tensions [N] of the chain in equilibrium under nodal forces ``f_net`` [N].

    Node balance ``T_i - T_{i-1} + f_i = 0`` (``T_i`` = element ``i`` from node ``i`` to
    ``i+1``), started from the tension ``T_start`` entering node 0 (the take-up tension of an
    open chain, any reference tension of a loop): ``T_i = T_start - sum_{k<=i} f_k``.  For
    steady running put the drive force, drag at the running speed and gravity into ``f_net``;
    the sum of ``f_net`` must vanish (closure).  Returns (M,) with ``M = N - 1`` (open) or ``N``.

    >>> [float(t) for t in equilibrium_tensions([-1.0, 2.0, -1.0], 10.0)]
    [11.0, 9.0]
    """
    f = np.asarray(f_net, dtype=float)
    T = T_start - np.cumsum(f)
    return T if closed else T[:-1]


def linear_matrices(model: ChainModel, tension=None):
    r"""Lumped mass vector ``m`` [kg] and tangent stiffness matrix ``K`` [N/m] (dense).

    ``K`` assembled from ``k_j = E_t(T_j) / h_j`` with the table tangent at element tensions
    ``tension`` [N] (default: the tensions at ``strain0``).  Prescribed/fixed nodes are
    removed (returns the index of the kept nodes as third value).
    """
    N, M = model.n_nodes, model.n_elements
    eps = model.strain0 if tension is None else np.array(
        [model.tables[k].strain(T) for k, T in zip(model.table_index, np.broadcast_to(tension, (M,)))])
    kt = np.array([model.tables[k].tangent(e) for k, e in zip(model.table_index, eps)]) / model.length
    K = np.zeros((N, N))
    for j in range(M):
        p, q = j, (j + 1) % N
        K[p, p] += kt[j]
        K[q, q] += kt[j]
        K[p, q] -= kt[j]
        K[q, p] -= kt[j]
    keep = np.setdiff1d(np.arange(N), list(model.prescribed) + list(model.fixed))
    return model.mass[keep], K[np.ix_(keep, keep)], keep


def natural_frequencies(model: ChainModel, n: int = 5, tension=None):
    r"""Lowest ``n`` natural frequencies [Hz] of the linearised undamped chain.

    Generalised eigenproblem ``K phi = omega^2 M phi`` (mass-normalised, ``scipy.linalg.eigh``);
    rigid-body modes (``omega ~ 0``) are included.  Take-ups are not represented (use fixed
    nodes / a closed loop for modal checks).
    """
    from scipy.linalg import eigh

    m, K, _ = linear_matrices(model, tension)
    s = 1.0 / np.sqrt(m)
    A = K * s[:, None] * s[None, :]
    w2 = eigh(A, eigvals_only=True, subset_by_index=[0, min(n, len(m)) - 1])
    return np.sqrt(np.clip(w2, 0.0, None)) / (2.0 * math.pi)


# ---------------------------------------------------------------------------------------------
# numba kernel
# ---------------------------------------------------------------------------------------------
#
# Performance notes: a numba call that passes a dozen arrays costs ~200 ns (reference counting
# at the call boundary) -- more than all the arithmetic of one element -- so the table lookup
# is written out inside the loops.  Tables are flattened into "segments" (slack, ramp, the
# uniform segments, linear extrapolation), each element remembers its current segment, and a
# lookup is two compares plus one interpolation.  Passes per step: elements (strain, tension),
# nodes (kick, friction, forward Thomas sweep), backward sweep (+ cyclic correction, damping
# tension), nodes (second friction pass, drift, envelopes, energy).

# integer parameters
_I_N, _I_M, _I_CLOSED, _I_CREG, _I_DAMP, _I_ENERGY, _I_REC, _I_TU, _I_NACT, _I_NPRES, \
    _I_NLOCK, _I_TUSIG, _I_LOCKOVR = range(13)
_NIP = 13
# float parameters
_F_DT, _F_T0, _F_VREG, _F_TUMASS, _F_TUVMAX, _F_TUFOVR, _F_TUFOVR_ON, _F_TUFRIC, _F_UMIN, _F_UMAX = range(10)
_NFP = 10
# energy accumulators / record columns
_E_KIN, _E_STRAIN, _E_EXT, _E_DRAG, _E_DAMP, _E_TU, _E_PRES, _E_MAT = range(8)
_NE = 8
# slip drive columns: rotor mass, belt-side mass, e^(mu theta) - 1, motor force, viscous
# coefficient, rotor speed, slip direction, slip travel, rotor speed before the step,
# friction force, rotor drag impulse
_DR_MR, _DR_MB, _DR_RATIO, _DR_FM, _DR_VISC, _DR_W, _DR_DIR, _DR_TRAVEL, _DR_WOLD, _DR_FC, _DR_JFR = range(11)
_NDR = 11
# segment parameter columns
_S_LO, _S_HI, _S_INV, _S_DE = range(4)
_SF_MAX = 1.0 - 1e-15  # position in a segment stays below its end


@nb.njit(cache=True)
def _sig_eval(s, t, sig_t, sig_v, sig_n, sig_cur):
    """Piecewise-linear signal ``s`` at time ``t`` (held constant outside its times)."""
    n = sig_n[s]
    c = sig_cur[s]
    if t <= sig_t[s, 0]:
        return sig_v[s, 0]
    if t >= sig_t[s, n - 1]:
        return sig_v[s, n - 1]
    while c > 0 and sig_t[s, c] > t:
        c -= 1
    while c < n - 2 and sig_t[s, c + 1] <= t:
        c += 1
    sig_cur[s] = c
    t0 = sig_t[s, c]
    t1 = sig_t[s, c + 1]
    if t1 <= t0:
        return sig_v[s, c + 1]
    return sig_v[s, c] + (sig_v[s, c + 1] - sig_v[s, c]) * (t - t0) / (t1 - t0)


@nb.njit(cache=True, fastmath={"contract"})
def _twist_solve(r, x, k, fac, fk):
    """Solve the factorised tridiagonal system for right-hand side ``r`` into ``x``.

    Twisted factorisation (elimination from both ends, meeting at row ``k``): the two
    recurrences are independent, so their FMA chains overlap and the latency-bound solve runs
    about twice as fast as a plain Thomas sweep.  ``fac`` rows: top 1/p, a/p, c/p (rows < k),
    bottom 1/q, c/q, a/q (rows > k); ``fk`` = (a_k, c_k, 1/pivot_k)."""
    N = r.shape[0]
    nb_ = N - 1 - k
    nmin = min(k, nb_)
    yt = 0.0
    yb = 0.0
    for t in range(nmin):
        yt = -(fac[1, t] * yt - r[t] * fac[0, t])
        x[t] = yt
        j = N - 1 - t
        yb = -(fac[4, j] * yb - r[j] * fac[3, j])
        x[j] = yb
    for t in range(nmin, k):
        yt = -(fac[1, t] * yt - r[t] * fac[0, t])
        x[t] = yt
    for t in range(nmin, nb_):
        j = N - 1 - t
        yb = -(fac[4, j] * yb - r[j] * fac[3, j])
        x[j] = yb
    ym = x[k - 1] if k > 0 else 0.0
    wp = x[k + 1] if k + 1 < N else 0.0
    xk = (r[k] - fk[0] * ym - fk[1] * wp) * fk[2]
    x[k] = xk
    xt = xk
    xb = xk
    for t in range(1, nmin + 1):
        i = k - t
        xt = -(fac[2, i] * xt - x[i])
        x[i] = xt
        j = k + t
        xb = -(fac[5, j] * xb - x[j])
        x[j] = xb
    for t in range(nmin + 1, k + 1):
        i = k - t
        xt = -(fac[2, i] * xt - x[i])
        x[i] = xt
    for t in range(nmin + 1, nb_ + 1):
        j = k + t
        xb = -(fac[5, j] * xb - x[j])
        x[j] = xb


@nb.njit(cache=True)
def _factor(N, dt, m, cact, dmask, closed, fac, fk, z, meta):
    """Factorise ``(M + dt C)`` (rows scaled by 1/m, so right-hand sides are velocities) with
    Dirichlet rows at prescribed nodes, twisted at ``k = N // 2``; the corner terms of a
    closed loop by Sherman-Morrison (``z = B^-1 u`` and the scalars in ``meta``)."""
    beta = 0.0   # A[0, N-1]   (closed loop: element N-1 couples node N-1 and node 0)
    alpha = 0.0  # A[N-1, 0]
    if closed == 1:
        if dmask[0] == 0:
            beta = -dt * cact[0] / m[0]
        if dmask[N - 1] == 0:
            alpha = -dt * cact[N] / m[N - 1]
    cyc = 1 if (alpha != 0.0 or beta != 0.0) else 0
    lo = np.zeros(N)
    dg = np.ones(N)
    up = np.zeros(N)
    for i in range(N):
        if dmask[i] == 0:
            rm = 1.0 / m[i]
            lo[i] = -dt * cact[i] * rm
            up[i] = -dt * cact[i + 1] * rm
            dg[i] = 1.0 + dt * (cact[i] + cact[i + 1]) * rm
    lo[0] = 0.0
    up[N - 1] = 0.0
    gamma = -dg[0]
    if cyc == 1:
        dg[0] -= gamma
        dg[N - 1] -= alpha * beta / gamma
    k = N // 2
    cpp = 0.0
    for i in range(k):
        p = dg[i] - lo[i] * cpp
        fac[0, i] = 1.0 / p
        fac[1, i] = lo[i] / p
        cpp = up[i] / p
        fac[2, i] = cpp
    app = 0.0
    for i in range(N - 1, k, -1):
        q = dg[i] - up[i] * app
        fac[3, i] = 1.0 / q
        fac[4, i] = up[i] / q
        app = lo[i] / q
        fac[5, i] = app
    den = dg[k]
    if k > 0:
        den -= lo[k] * fac[2, k - 1]
    if k + 1 < N:
        den -= up[k] * fac[5, k + 1]
    fk[0] = lo[k]
    fk[1] = up[k]
    fk[2] = 1.0 / den
    meta[0] = cyc
    if cyc == 1:
        u = np.zeros(N)
        u[0] = gamma
        u[N - 1] = alpha
        _twist_solve(u, z, k, fac, fk)
        bg = beta / gamma
        meta[1] = bg
        meta[2] = 1.0 / (1.0 + z[0] + bg * z[N - 1])
    meta[3] = k


@nb.njit(cache=True, fastmath={"contract", "reassoc", "nsz"})
def _energy_credits(vold, v, dmf, fs, m, fr, viscous, Td, dt):
    """Per-step work credits (old and new velocity halves) and ``sum m v_old v_new``; a
    separate function so that the reductions may be reassociated (vectorised)."""
    w_ext_o = 0.0
    w_ext_n = 0.0
    w_drg_o = 0.0
    w_drg_n = 0.0
    w_dmp_o = 0.0
    w_dmp_n = 0.0
    KE2 = 0.0
    for i in range(v.shape[0]):
        vo = vold[i]
        vn = v[i]
        free = 1.0 - dmf[i]
        jx = dt * fs[i] * free
        jd = (m[i] * fr[i] - dt * viscous[i] * vo) * free
        jm = dt * (Td[i + 1] - Td[i])
        w_ext_o += jx * vo
        w_ext_n += jx * vn
        w_drg_o += jd * vo
        w_drg_n += jd * vn
        w_dmp_o += jm * vo
        w_dmp_n += jm * vn
        KE2 += m[i] * vo * vn
    return w_ext_o, w_ext_n, w_drg_o, w_drg_n, w_dmp_o, w_dmp_n, 0.5 * KE2


@nb.njit(cache=True)
def _apply_control(f_const, f_ext, coulomb, coulomb_rest, viscous, dtm,
                   fbase, fs, fclbase, fcl, fbrk, dr_node, dr_f):
    """Take over what a controller call set (one pass, instead of a dozen numpy calls of a
    few microseconds each per control interval): the drive force and viscous coefficient of a
    slip drive go to its pulley (``dr_f``, zeroed at the node, the kernel applies them);
    ``fbase = f_const + f_ext``, ``fclbase = dt/m coulomb``, ``fbrk = dt/m max(rest - coulomb,
    0)``, and the working copies ``fs``, ``fcl``.  Returns 1 if a drag is negative."""
    for k in range(dr_node.shape[0]):
        i = dr_node[k]
        dr_f[k, _DR_FM] = f_ext[i]
        dr_f[k, _DR_VISC] = viscous[i]
    for k in range(dr_node.shape[0]):
        i = dr_node[k]
        f_ext[i] = 0.0
        viscous[i] = 0.0
    bad = 0
    for i in range(f_const.shape[0]):
        fb = f_const[i] + f_ext[i]
        fbase[i] = fb
        fs[i] = fb
        c = coulomb[i]
        fc = dtm[i] * c
        fclbase[i] = fc
        fcl[i] = fc
        fbrk[i] = dtm[i] * max(coulomb_rest[i] - c, 0.0)
        bad |= (c < 0.0) | (viscous[i] < 0.0)
    return bad


@nb.njit(cache=True, fastmath={"contract"})
def _kernel(n_start, n_stop, final, ip, fp,
            x, v, m, dtm, inv_h, h, e0, tid, cd,
            sp, so, tfirst, tlast, Tf, dTf, Uf, sg, sA, sB, smx, sbase, Sf,
            fbase, fs, fclbase, fcl, viscous, dmf, vlow, fbrk,
            act_node, act_kind, act_sig,
            sig_t, sig_v, sig_n, sig_cur,
            pres_node, pres_sig, lock_iv,
            fac, fac_k, fac_z, fac_meta, cact, refactor,
            Te, Td, vold, fr, rhs, ybuf, pv,
            Tmax, Tmax_n, Tmin, Tmin_n, vmax, vmin,
            eacc, wo, wn, tu_state,
            rec_nodes, rec_elems, out_t, out_x, out_v, out_T, out_tu, out_R, out_E,
            dr_node, dr_f, dr_s, out_dr):
    N = ip[_I_N]
    M = ip[_I_M]
    closed = ip[_I_CLOSED]
    creg = ip[_I_CREG]
    has_damp = ip[_I_DAMP]
    do_energy = ip[_I_ENERGY]
    rec_every = ip[_I_REC]
    tu_kind = ip[_I_TU]
    n_act = ip[_I_NACT]
    n_pres = ip[_I_NPRES]
    n_lock = ip[_I_NLOCK]
    tu_sig = ip[_I_TUSIG]
    lock_ovr = ip[_I_LOCKOVR]
    n_dr = dr_node.shape[0]
    dt = fp[_F_DT]
    t0 = fp[_F_T0]
    v_reg = fp[_F_VREG]
    tu_mass = fp[_F_TUMASS]
    tu_vmax = fp[_F_TUVMAX]
    inv_vreg = 1.0 / v_reg if v_reg > 0.0 else 0.0
    Nl = N - 1
    ddt = 0.0 if final == 1 else dt  # the final call records t_end without advancing

    tu_keep1 = tu_state[1]
    tu_keep2 = tu_state[2]
    for n in range(n_start, n_stop):
        t = t0 + n * dt
        out_step = (n % rec_every == 0) or final == 1
        want_E = do_energy == 1
        want_U = want_E and out_step
        # -- actuators (few nodes) and prescribed velocities -----------------------------------
        for k in range(n_act):
            i = act_node[k]
            fs[i] = fbase[i]
            fcl[i] = fclbase[i]
        for k in range(n_act):
            val = _sig_eval(act_sig[k], t, sig_t, sig_v, sig_n, sig_cur)
            i = act_node[k]
            if act_kind[k] == 0:
                fs[i] += val
            elif val > 0.0:
                fcl[i] += dtm[i] * val
        th = t + 0.5 * dt
        for k in range(n_pres):
            pv[pres_node[k]] = _sig_eval(pres_sig[k], th, sig_t, sig_v, sig_n, sig_cur)

        # -- elements ----------------------------------------------------------------------
        # The loops are short and branch-free so that LLVM vectorises them; table indices
        # are unsigned (no negative-index wrap-around code).  s = A + dx B is the position in
        # the element's cached table segment; elements that left it are re-located first.
        nbad = 0
        for j in range(N - 1):
            sf = sA[j] + (x[j + 1] - x[j]) * sB[j]
            Sf[j] = sf
            nbad += (sf < 0.0) | (sf >= smx[j])
        if closed == 1:
            sf = sA[Nl] + (x[0] - x[Nl]) * sB[Nl]
            Sf[Nl] = sf
            nbad += (sf < 0.0) | (sf >= smx[Nl])
        if nbad > 0:
            for j in range(M):
                if Sf[j] < 0.0 or Sf[j] >= smx[j]:
                    q = j + 1 if j + 1 < N else 0
                    dx = x[q] - x[j]
                    e = e0[j] + dx * inv_h[j]
                    g = tfirst[tid[j]]
                    gl = tlast[tid[j]]
                    while g < gl and e >= sp[g, _S_HI]:
                        g += 1
                    sg[j] = g
                    iv = sp[g, _S_INV]
                    sA[j] = (e0[j] - sp[g, _S_LO]) * iv
                    sB[j] = inv_h[j] * iv
                    smx[j] = (sp[g, _S_HI] - sp[g, _S_LO]) * iv
                    sbase[j] = so[g]
                    sf = sA[j] + dx * sB[j]
                    Sf[j] = min(sf, smx[j] * (1.0 - 1e-15))  # beyond the last segment: clamp
        nprev = n - 1  # envelope of the previous step's total tension (none before step 0)
        for j in range(M):
            Tp = Te[j + 1] + Td[j + 1] if n > 0 else np.nan
            if Tp > Tmax[j]:
                Tmax[j] = Tp
                Tmax_n[j] = nprev
            if Tp < Tmin[j]:
                Tmin[j] = Tp
                Tmin_n[j] = nprev
            sf = Sf[j]
            il = nb.uint64(sf)
            jl = sbase[j] + il
            Te[j + 1] = Tf[jl] + (sf - il) * dTf[jl]
        if closed == 1:
            Te[0] = Te[N]
        U = 0.0
        if want_U:
            for j in range(M):
                sf = Sf[j]
                il = nb.uint64(sf)
                jl = sbase[j] + il
                fl = sf - il
                U += h[j] * (Uf[jl] + sp[sg[j], _S_DE] * fl * (Tf[jl] + 0.5 * fl * dTf[jl]))
        changed = refactor[0] == 1
        if has_damp == 1:  # damping acts only in taut elements
            nchg = 0
            for j in range(M):
                c_new = cd[j] if Te[j + 1] > 0.0 else 0.0
                nchg += c_new != cact[j + 1]
                cact[j + 1] = c_new
            if closed == 1:
                cact[0] = cact[N]
            changed = changed or nchg > 0

        # -- nodes: explicit kick and implicit Coulomb friction / brakes -------------------
        # -- drive pulleys with slip: motor force on the gripping node, or the slipping
        # pulley as its own degree of freedom (columns of dr_f: see _DR_* below)
        for k in range(n_dr):
            i = dr_node[k]
            fm = dr_f[k, _DR_FM]
            vis = dr_f[k, _DR_VISC]
            if dr_s[k] == 0:
                fs[i] += fm - vis * v[i]
            else:
                mr = dr_f[k, _DR_MR]
                t2 = max(min(Te[i] + Td[i], Te[i + 1] + Td[i + 1]), 0.0)
                fc = dr_f[k, _DR_DIR] * dr_f[k, _DR_RATIO] * t2
                fs[i] += fc
                cap_r = fcl[i] / dtm[i]  # brakes and drag of the node act on the pulley
                fcl[i] = 0.0
                wo_ = dr_f[k, _DR_W]
                wt = wo_ + dt / mr * (fm - vis * wo_ - fc)
                dwf = min(abs(wt), dt / mr * cap_r)
                wn_ = wt - np.copysign(dwf, wt)
                dr_f[k, _DR_WOLD] = wo_
                dr_f[k, _DR_W] = wn_
                dr_f[k, _DR_FC] = fc
                dr_f[k, _DR_JFR] = -mr * np.copysign(dwf, wt) - dt * vis * wo_  # rotor drag impulse

        tu_pred = tu_state[2] if tu_kind > 0 else 0.0
        if tu_kind > 0:  # take-up predictor (last step's tension), corrected below
            fs[0] -= tu_pred
            fs[Nl] += tu_pred
        if creg == 0:
            for i in range(N):
                vo = v[i]
                vold[i] = vo
                vt = vo + dtm[i] * (Te[i + 1] - Te[i] + fs[i] - viscous[i] * vo)
                # set-valued Coulomb: stick if the capacity suffices (at rest: the breakaway
                # capacity), else slide; then the one-way stop of a holdback (vlow = 0)
                cap = fcl[i] + fbrk[i] if vo == 0.0 else fcl[i]
                vs = np.copysign(max(abs(vt) - fcl[i], 0.0), vt) if abs(vt) > cap else 0.0
                vs = max(vs, vlow[i])
                fr[i] = vs - vt
                v[i] = vs
        else:
            for i in range(N):
                vo = v[i]
                vold[i] = vo
                r = min(max(vo * inv_vreg, -1.0), 1.0)
                vt = vo + dtm[i] * (Te[i + 1] - Te[i] + fs[i] - viscous[i] * vo) - fcl[i] * r
                vs = max(vt, vlow[i])
                v[i] = vs
                fr[i] = vs - vt
        if tu_kind > 0:
            fs[0] += tu_pred
            fs[Nl] -= tu_pred
        for k in range(n_pres):
            i = pres_node[k]
            v[i] = pv[i]
            fr[i] = 0.0

        # -- implicit Kelvin-Voigt damping: (M + dt C) v = M v* ----------------------------
        if has_damp == 1:
            for i in range(N):
                rhs[i] = v[i]
            for _it in range(12):
                if changed:
                    _factor(N, dt, m, cact, dmf, closed, fac, fac_k, fac_z, fac_meta)
                    refactor[0] = 0
                    changed = False
                _twist_solve(rhs, ybuf, int(fac_meta[3]), fac, fac_k)
                corr = (ybuf[0] + fac_meta[1] * ybuf[Nl]) * fac_meta[2] if fac_meta[0] == 1.0 else 0.0
                # corrected solve velocity, damping tension with the no-compression check, and
                # the second friction pass with the capacity left after the first
                # (three separate branch-free loops, so that each vectorises; one loop with the
                # running previous y and the branches inside did not)
                for i in range(N):
                    ybuf[i] = ybuf[i] - corr * fac_z[i]
                nviol = 0
                for i in range(1, N):
                    ca = cact[i]
                    td = ca * (ybuf[i] - ybuf[i - 1])
                    Td[i] = td
                    nviol += (Te[i] + td < 0.0) & (ca > 0.0)
                if creg == 0:
                    for i in range(N):
                        y = ybuf[i]
                        f1 = fr[i]
                        cap = fcl[i] + fbrk[i] if vold[i] == 0.0 else fcl[i]
                        lim = max(cap - abs(f1), 0.0)
                        vf = np.copysign(max(abs(y) - lim, 0.0), y)
                        vf = max(vf, vlow[i])
                        fr[i] = f1 + (vf - y)
                        v[i] = vf
                else:
                    for i in range(N):
                        y = ybuf[i]
                        vf = max(y, vlow[i])
                        fr[i] += vf - y
                        v[i] = vf
                if closed == 1:
                    td = cact[N] * (ybuf[0] - ybuf[Nl])
                    Td[N] = td
                    Td[0] = td
                    nviol += (Te[N] + td < 0.0) & (cact[N] > 0.0)
                if nviol == 0:
                    break
                # an element would go into compression: switch its damping off, re-solve
                for i in range(N):  # undo the second friction pass
                    fr[i] -= v[i] - ybuf[i]
                for j in range(M):
                    if cact[j + 1] > 0.0 and Te[j + 1] + Td[j + 1] < 0.0:
                        cact[j + 1] = 0.0
                if closed == 1:
                    cact[0] = cact[N]
                changed = True
            for k in range(n_pres):
                i = pres_node[k]
                v[i] = pv[i]
                fr[i] = 0.0

        # -- take-up ------------------------------------------------------------------------
        # The kick applied the last step's take-up tension P_e / dt to both ends; the impulse
        # correction dP makes the carriage equation m_c u'' = W - 2 T_tu and the constraint
        # u' = (v_{N-1} - v_0) / 2 hold at the end of the step.
        P = 0.0
        if tu_kind > 0:
            Pe = tu_pred * dt
            halfmu = 0.5 * (1.0 / m[0] + 1.0 / m[Nl])
            rel = 0.5 * (v[Nl] - v[0])
            locked = tu_kind == 2
            if not locked:
                if lock_ovr >= 0:
                    locked = lock_ovr == 1
                else:
                    for k in range(n_lock):
                        if lock_iv[k, 0] <= t < lock_iv[k, 1]:
                            locked = True
            ud = tu_state[1]
            dP = 0.0
            ud_new = 0.0
            if not locked:
                if fp[_F_TUFOVR_ON] == 1.0:
                    W = fp[_F_TUFOVR]
                else:
                    W = _sig_eval(tu_sig, t, sig_t, sig_v, sig_n, sig_cur)
                fric = fp[_F_TUFRIC]
                # carriage friction: try the motion towards +u (force W - F_f), then towards
                # -u (W + F_f); if neither moves that way the carriage sticks (held rigidly)
                for side in range(2):
                    Wf = W - fric if side == 0 else W + fric
                    if tu_mass > 0.0:
                        dP = (ud + (Wf * dt - 2.0 * Pe) / tu_mass - rel) / (2.0 / tu_mass + halfmu)
                        ud_new = ud + (Wf * dt - 2.0 * (Pe + dP)) / tu_mass
                    else:
                        dP = 0.5 * Wf * dt - Pe
                        ud_new = rel + dP * halfmu
                    if fric == 0.0 or (side == 0 and ud_new > 0.0) or (side == 1 and ud_new < 0.0):
                        break
                    if side == 1:
                        locked = True
                if not locked and abs(ud_new) > tu_vmax:
                    target = tu_vmax if ud_new > 0 else -tu_vmax
                    dP = (target - rel) / halfmu
                    ud_new = target
                # end stops: a step that would carry the carriage past one is held rigidly
                u_next = tu_state[0] + dt * ud_new
                if not locked and ((ud_new > 0.0 and u_next > fp[_F_UMAX]) or
                                   (ud_new < 0.0 and u_next < fp[_F_UMIN])):
                    locked = True
                    tu_state[3] += 1.0
            if locked:
                dP = -rel / halfmu
                ud_new = 0.0
            P = Pe + dP
            v[0] -= dP / m[0]
            v[Nl] += dP / m[Nl]
            tu_state[1] = ud_new
            tu_state[2] = P / dt
            tu_state[0] += ddt * ud_new

        # -- drift ----------------------------------------------------------------------------
        for i in range(N):
            x[i] += ddt * v[i]

        # -- energy ledger ------------------------------------------------------------------
        # Work of impulse J_i at kick n is credited J_i (v^{n-1/2} + v^{n+1/2}) / 2; the half
        # with v^{n+1/2} belongs to the interval after t_n and is left out of the record at
        # t_n (the half with v^{-1/2} of the very first kick is dropped), which makes the
        # balance with K_n = 1/2 m v^{n-1/2} v^{n+1/2} exact for linear springs.
        KE = 0.0
        if want_E:
            w_ext_o, w_ext_n, w_drg_o, w_drg_n, w_dmp_o, w_dmp_n, KE = _energy_credits(
                vold, v, dmf, fs, m, fr, viscous, Td, dt)
            if creg == 1:
                for i in range(N):
                    vo = vold[i]
                    jd = -m[i] * fcl[i] * min(max(vo * inv_vreg, -1.0), 1.0) * (1.0 - dmf[i])
                    w_drg_o += jd * vo
                    w_drg_n += jd * v[i]
            wo[_E_EXT] = w_ext_o
            wn[_E_EXT] = w_ext_n
            wo[_E_DRAG] = w_drg_o
            wn[_E_DRAG] = w_drg_n
            wo[_E_DAMP] = w_dmp_o
            wn[_E_DAMP] = w_dmp_n
            wo[_E_TU] = P * (vold[Nl] - vold[0]) if tu_kind > 0 else 0.0
            wn[_E_TU] = P * (v[Nl] - v[0]) if tu_kind > 0 else 0.0
            wo[_E_PRES] = 0.0
            wn[_E_PRES] = 0.0
            for k in range(n_dr):
                if dr_s[k] == 1:  # slipping: friction on belt and pulley is dissipation; the
                    i = dr_node[k]  # motor works on the pulley, whose kinetic energy counts
                    jc = dt * dr_f[k, _DR_FC]
                    wro = dr_f[k, _DR_WOLD]
                    wrn = dr_f[k, _DR_W]
                    jm = dt * dr_f[k, _DR_FM]
                    wo[_E_EXT] += -jc * vold[i] + jm * wro
                    wn[_E_EXT] += -jc * v[i] + jm * wrn
                    jd = dr_f[k, _DR_JFR] - jc
                    wo[_E_DRAG] += jc * vold[i] + jd * wro
                    wn[_E_DRAG] += jc * v[i] + jd * wrn
                    KE += 0.5 * dr_f[k, _DR_MR] * wro * wrn
        # reactions of prescribed nodes
        for k in range(n_pres):
            i = pres_node[k]
            jtot = m[i] * (v[i] - vold[i])
            jother = dt * (Te[i + 1] - Te[i] + Td[i + 1] - Td[i])
            R = (jtot - jother) / dt
            wo[_E_PRES] += R * dt * vold[i]
            wn[_E_PRES] += R * dt * v[i]
            if out_step:
                out_R[n // rec_every if final == 0 else out_R.shape[0] - 1, k] = R
        if want_E:
            for c in range(_E_EXT, _NE):
                eacc[c] += 0.5 * wn[c] + (0.5 * wo[c] if n > 0 else 0.0)
        if final == 1:  # tension envelope of the last step (normally done by the next step)
            for j in range(M):
                Tp = Te[j + 1] + Td[j + 1]
                if Tp > Tmax[j]:
                    Tmax[j] = Tp
                    Tmax_n[j] = n
                if Tp < Tmin[j]:
                    Tmin[j] = Tp
                    Tmin_n[j] = n
        if out_step:  # velocity envelope, sampled at the output steps
            for i in range(N):
                vb = 0.5 * (v[i] + vold[i])
                vmax[i] = max(vmax[i], vb)
                vmin[i] = min(vmin[i], vb)
        # -- record ---------------------------------------------------------------------------
        if out_step:
            row = n // rec_every if final == 0 else out_t.shape[0] - 1
            out_t[row] = t
            for k in range(rec_nodes.shape[0]):
                i = rec_nodes[k]
                out_x[row, k] = x[i] - ddt * v[i]
                out_v[row, k] = 0.5 * (v[i] + vold[i])
            for k in range(rec_elems.shape[0]):
                j = rec_elems[k]
                out_T[row, k] = Te[j + 1] + Td[j + 1]
            out_tu[row, 0] = tu_state[0] - ddt * tu_state[1]
            out_tu[row, 1] = tu_state[2]
            out_tu[row, 2] = tu_state[1]
            out_tu[row, 3] = tu_state[3]
            if want_E:
                out_E[row, _E_KIN] = KE
                out_E[row, _E_STRAIN] = U
                for c in range(_E_EXT, _NE):
                    out_E[row, c] = eacc[c] - 0.5 * wn[c]
        # -- grip / slip transitions of the drive pulleys (take effect from the next step)
        if final == 0:
            for k in range(n_dr):
                i = dr_node[k]
                mr = dr_f[k, _DR_MR]
                mb = dr_f[k, _DR_MB]
                t2 = max(min(Te[i] + Td[i], Te[i + 1] + Td[i + 1]), 0.0)
                cap = dr_f[k, _DR_RATIO] * t2
                if dr_s[k] == 0:
                    fc = (dr_f[k, _DR_FM] - dr_f[k, _DR_VISC] * vold[i] + m[i] * fr[i] / dt
                          - mr * (v[i] - vold[i]) / dt)
                    dr_f[k, _DR_W] = v[i]
                    if abs(fc) > cap * (1.0 + 1e-9) + 1e-9:
                        dr_s[k] = 1
                        dr_f[k, _DR_DIR] = 1.0 if fc > 0.0 else -1.0
                        sc = m[i] / mb
                        m[i] = mb
                        dtm[i] = dt / mb
                        fclbase[i] *= sc
                        fbrk[i] *= sc
                        refactor[0] = 1
                else:
                    dr_f[k, _DR_TRAVEL] += dt * (dr_f[k, _DR_W] - v[i])
                    if (dr_f[k, _DR_W] - v[i]) * dr_f[k, _DR_DIR] <= 0.0:
                        dr_s[k] = 0
                        mt = mb + mr
                        vc = (mb * v[i] + mr * dr_f[k, _DR_W]) / mt
                        v[i] = vc
                        dr_f[k, _DR_W] = vc
                        sc = mb / mt
                        m[i] = mt
                        dtm[i] = dt / mt
                        fclbase[i] *= sc
                        fbrk[i] *= sc
                        refactor[0] = 1
        if out_step:
            row = n // rec_every if final == 0 else out_t.shape[0] - 1
            for k in range(n_dr):
                out_dr[row, k] = dr_f[k, _DR_TRAVEL]
                out_dr[row, n_dr + k] = dr_f[k, _DR_W] if dr_s[k] == 1 else 0.5 * (v[dr_node[k]] + vold[dr_node[k]])
        if final == 1:  # leave the state as it was at t_end (a restart continues from here)
            for i in range(N):
                v[i] = vold[i]
            tu_state[1] = tu_keep1
            tu_state[2] = tu_keep2


# ---------------------------------------------------------------------------------------------
# driver
# ---------------------------------------------------------------------------------------------

def _pack_tables(tables):
    """:func:`_pack_tables_of` for a list of tables, kept for the last few lists of the same
    tables (the scenarios of one design share their tables; packing 35 takes ~10 ms)."""
    return _pack_tables_of(tuple(tables))


@lru_cache(maxsize=8)
def _pack_tables_of(tables):
    """Flatten tables into segments: (sp (G,4) [lo, hi, 1/de, de], so node offsets, tfirst and
    tlast segment per table, Tf, dTf, Uf node arrays).  Every table starts with a slack segment
    (T = 0) and ends with a linear extrapolation segment (one unit of strain long)."""
    sp, so, tfirst, tlast = [], [], [], []
    Tf, dTf, Uf = [], [], []
    base = 0

    def add(lo, hi, de, T, U):
        nonlocal base
        T = np.asarray(T, dtype=float)
        U = np.asarray(U, dtype=float)
        sp.append((lo, hi, 1.0 / de if de > 0 else 0.0, de))
        so.append(base)
        d = np.zeros_like(T)
        d[:-1] = np.diff(T)
        Tf.append(T)
        dTf.append(d)
        Uf.append(U)
        base += len(T)

    for tab in tables:
        tfirst.append(len(sp))
        es = tab.eps_slack
        add(es - 1e6, es, 1e6, [0.0, 0.0], [0.0, 0.0])                      # slack
        if tab.bp[0] > es:                                                    # ramp
            add(es, tab.bp[0], tab.bp[0] - es, [0.0, tab.T[0]], [0.0, tab.U[0]])
        for k in range(len(tab.de)):
            a, b = tab.offset[k], tab.offset[k] + tab.count[k]
            hi = tab.bp[k + 1]
            add(tab.bp[k], hi, tab.de[k], tab.T[a:b], tab.U[a:b])
        Te_, Ue_, s_ = tab.T[-1], tab.U[-1], tab.slope_end                    # extrapolation
        add(tab.bp[-1], tab.bp[-1] + 1.0, 1.0, [Te_, Te_ + s_], [Ue_, Ue_ + Te_ + 0.5 * s_])
        tlast.append(len(sp) - 1)
    out = (np.array(sp, dtype=float), np.array(so, dtype=np.uint64),
           np.array(tfirst, dtype=np.int64), np.array(tlast, dtype=np.int64),
           np.concatenate(Tf), np.concatenate(dTf), np.concatenate(Uf))
    for a in out:  # shared between runs (cached): read-only
        a.flags.writeable = False
    return out


def _initial_segments(packed, table_index, strain):
    """Segment of each element's strain (vectorised search within each table)."""
    sp, so, tfirst, tlast = packed[:4]
    table_index = np.asarray(table_index)
    sg = np.empty(len(strain), dtype=np.int64)
    for k in np.unique(table_index):
        sel = table_index == k
        his = sp[tfirst[k]:tlast[k] + 1, _S_HI]
        sg[sel] = tfirst[k] + np.searchsorted(his, np.asarray(strain)[sel], side="right")
    return np.minimum(sg, tlast[table_index])


@nb.njit(cache=True)
def _packed_energy(sp, so, tfirst, tlast, Uf, Tf, dTf, tid, eps, h):
    """``sum_j h_j U_j(eps_j)`` [J] of elements with tables ``tid`` at strains ``eps`` from the
    packed tables (the kernel's own formula, so the ledger sees what the kernel computes)."""
    U = 0.0
    for k in range(eps.shape[0]):
        g = tfirst[tid[k]]
        gl = tlast[tid[k]]
        e = eps[k]
        while g < gl and e >= sp[g, _S_HI]:
            g += 1
        s = min(max((e - sp[g, _S_LO]) * sp[g, _S_INV], 0.0), (sp[g, _S_HI] - sp[g, _S_LO]) * sp[g, _S_INV] * _SF_MAX)
        il = int(s)
        jl = int(so[g]) + il
        fl = s - il
        U += h[k] * (Uf[jl] + sp[g, _S_DE] * fl * (Tf[jl] + 0.5 * fl * dTf[jl]))
    return U


def simulate(model: ChainModel, t_end: float, *, dt: float | None = None, cfl: float | None = None,
             x0=None, v0=None, t0: float = 0.0, takeup_state0=None,
             record_nodes=None, record_elements=None,
             output_every: int | None = None, output_interval: float | None = None,
             controller: Callable[[float, ControlState], None] | None = None,
             control_interval: float | None = None,
             progress: Callable[[float], None] | None = None,
             energy: bool = True) -> SimulationResult:
    r"""Integrate ``model`` from ``t0`` to ``t0 + t_end`` [s].

    Parameters
    ----------
    dt : time step [s]; default ``cfl * dt_stable`` with ``dt_stable`` the smaller of
        :func:`critical_time_step` and the explicit drag limit ``2 m / (viscous + coulomb /
        v_reg)``.  A ``dt`` above ``dt_stable`` raises ``ValueError``.
    cfl : fraction of ``dt_stable``; default 0.9 when every element has a mesh-scale damping
        ratio ``eta c / h >= 0.02``, else 0.6 (an undamped chain that goes slack is only
        stable up to about 0.7: the switching stiffness pumps the highest mesh modes).
    x0, v0 : initial displacement [m] and velocity [m/s] per node (scalar ok; default 0).  The
        leapfrog velocity lives at half steps; ``v0`` is taken as ``v(t0 - dt/2)``.
    takeup_state0 : (u [m], u' [m/s][, T_tu [N]]) of the carriage at the start (default
        ``(takeup.u0, 0)``, and ``T_tu`` = half the carriage force, or for a rigid take-up the
        mean tension of the two end elements).
    record_nodes, record_elements : indices recorded every output step (default: none).
    output_every : output every k steps; or ``output_interval`` [s] (default: ~1000 samples).
    controller : ``controller(t, state: ControlState)`` called every ``control_interval`` [s]
        (default: every output step); it may change ``f_ext``, ``coulomb``, ``viscous``,
        ``takeup_lock``, ``takeup_force`` (held until the next call).
    progress : ``progress(fraction)`` called about every 1 % of the run, at least about every
        ``PROGRESS_WALL_S`` (0.2 s) of wall time, and at the end.
    energy : keep the energy ledger (costs roughly 10-20 % of the run time).
    """
    t_wall = time.perf_counter()
    t_cpu = time.thread_time()
    N, M = model.n_nodes, model.n_elements
    dt_crit = critical_time_step(model)
    m = model.mass.copy()  # a slipping drive pulley, or material on the move, changes node masses
    m_least = model.mass_min
    limits = [dt_crit]
    expl = model.viscous + (model.coulomb / model.v_reg if model.v_reg else 0.0)
    if model.v_reg:
        for a in model.actuators:
            if a.kind == "brake":
                expl = expl.copy()
                expl[a.node] += float(np.max(a.signal()[1])) / model.v_reg
    with np.errstate(divide="ignore"):
        limits.append(float(np.min(np.where(expl > 0, 2.0 * m_least / np.where(expl > 0, expl, 1), np.inf))))
    dt_stable = min(limits)
    if dt is None:
        if cfl is None:
            # leapfrog with slack (piecewise stiffness switching between steps) can pump the
            # undamped mesh modes above cfl ~ 0.7; a mesh-scale Kelvin-Voigt damping ratio
            # eta c / h >= 0.02 removes that (tested), so the default depends on it
            zeta = _mesh_damping_ratio(model)
            cfl = 0.9 if zeta >= 0.02 else 0.6
        dt = cfl * dt_stable
    elif dt > dt_stable * (1 + 1e-12):
        raise ValueError(f"dt = {dt:.3e} s exceeds the stability limit {dt_stable:.3e} s")
    n_total = max(1, int(math.ceil(t_end / dt - 1e-9)))
    dt = t_end / n_total if t_end > 0 else dt
    if output_every is None:
        output_every = max(1, int(round(output_interval / dt))) if output_interval else max(1, n_total // 1000)
    output_every = int(output_every)
    n_out = n_total // output_every + 1 + 1  # + final sample

    # --- arrays -----------------------------------------------------------------------------
    x = np.ascontiguousarray(_per(0.0 if x0 is None else x0, N, "x0"), dtype=float).copy()
    v = np.ascontiguousarray(_per(0.0 if v0 is None else v0, N, "v0"), dtype=float).copy()
    dtm = dt / m
    h = model.length
    inv_h = 1.0 / h
    cd = model.eta * model.damping_EA / h
    tabs = _pack_tables(model.tables)
    sg = _initial_segments(tabs, model.table_index,
                           model.strain0 + (np.roll(x, -1)[:M] - x[:M]) * inv_h)
    sp_ = tabs[0]
    s_inv = sp_[sg, _S_INV]
    sA = (model.strain0 - sp_[sg, _S_LO]) * s_inv   # per-element cached segment: s = A + dx B
    sB = inv_h * s_inv
    smx = (sp_[sg, _S_HI] - sp_[sg, _S_LO]) * s_inv
    sbase = tabs[1][sg].astype(np.uint64)

    pres = dict(model.prescribed)
    for i in model.fixed:
        pres[int(i)] = 0.0
    pres_node = np.array(sorted(pres), dtype=np.int64)
    dmf = np.zeros(N)   # 1.0 at prescribed / fixed nodes
    dmf[pres_node] = 1.0

    signals = []

    def add_signal(sig):
        signals.append(sig)
        return len(signals) - 1

    # slip drives: their nodes are reset every step like actuator nodes (a zero force actuator)
    sds = list(model.slip_drives)
    acts = list(model.actuators) + [Actuator(sd.node, "force", 0.0) for sd in sds
                                    if sd.node not in {a.node for a in model.actuators}]
    act_node = np.array([a.node for a in acts], dtype=np.int64)
    act_kind = np.array([0 if a.kind == "force" else 1 for a in acts], dtype=np.int64)
    act_sig = np.array([add_signal(a.signal()) for a in acts], dtype=np.int64)
    dr_node = np.array([sd.node for sd in sds], dtype=np.int64)
    dr_f = np.zeros((len(sds), _NDR))
    dr_s = np.zeros(len(sds), dtype=np.int64)
    for k, sd in enumerate(sds):
        mb = _stable_belt_mass(model, sd.node, float(m[sd.node] - sd.rotor_mass))
        dr_f[k, _DR_MB] = mb
        dr_f[k, _DR_MR] = float(m[sd.node]) - mb
        dr_f[k, _DR_RATIO] = sd.friction_ratio
        dr_f[k, _DR_W] = float(v[sd.node])
        dr_f[k, _DR_DIR] = 1.0
    pres_sig = np.array([add_signal(_signal(pres[i], "prescribed")) for i in pres_node], dtype=np.int64)
    tu = model.takeup
    tu_kind = 0 if tu is None else _TAKEUP_KINDS[tu.kind]
    tu_sig = add_signal(_signal(tu.force if tu is not None else 0.0, "take-up force"))
    lock_iv = np.array(list(tu.lock) if tu is not None and len(tu.lock) else [(0.0, 0.0)], dtype=float).reshape(-1, 2)
    n_lock = len(tu.lock) if tu is not None else 0
    L = max(len(s[0]) for s in signals)
    sig_t = np.zeros((len(signals), L))
    sig_v = np.zeros((len(signals), L))
    sig_n = np.zeros(len(signals), dtype=np.int64)
    for k, (ts, ys) in enumerate(signals):
        sig_t[k, :len(ts)], sig_v[k, :len(ys)], sig_n[k] = ts, ys, len(ts)
    sig_cur = np.zeros(len(signals), dtype=np.int64)

    has_damp = int(np.any(cd > 0))
    ip = np.zeros(_NIP, dtype=np.int64)
    ip[_I_N], ip[_I_M], ip[_I_CLOSED] = N, M, int(model.closed)
    ip[_I_CREG] = 1 if model.v_reg else 0
    ip[_I_DAMP], ip[_I_ENERGY], ip[_I_REC] = has_damp, int(energy), output_every
    ip[_I_TU], ip[_I_NACT], ip[_I_NPRES] = tu_kind, len(act_node), len(pres_node)
    ip[_I_NLOCK], ip[_I_TUSIG], ip[_I_LOCKOVR] = n_lock, tu_sig, -1
    fp = np.zeros(_NFP)
    fp[_F_DT], fp[_F_T0] = dt, t0
    fp[_F_VREG] = model.v_reg or 0.0
    if tu is not None:
        fp[_F_TUMASS], fp[_F_TUVMAX] = tu.mass, tu.speed_limit
        fp[_F_TUFRIC], fp[_F_UMIN], fp[_F_UMAX] = tu.friction, tu.u_min, tu.u_max
    else:
        fp[_F_TUVMAX] = math.inf
        fp[_F_UMIN], fp[_F_UMAX] = -math.inf, math.inf

    fac = np.zeros((6, N))
    fac_k = np.zeros(3)
    fac_z = np.zeros(N)
    fac_meta = np.zeros(4)
    cact = np.zeros(N + 1)
    refactor = np.ones(1, dtype=np.int64)   # factorise on the first step
    Te, Td = np.zeros(N + 1), np.zeros(N + 1)
    vold, fr, rhs, ybuf, pv = (np.zeros(N) for _ in range(5))
    Tmax, Tmin = np.full(M, -np.inf), np.full(M, np.inf)
    Tmax_n, Tmin_n = np.zeros(M, dtype=np.int32), np.zeros(M, dtype=np.int32)
    vmax, vmin = np.full(N, -np.inf), np.full(N, np.inf)
    eacc = np.zeros(_NE)
    wo, wn = np.zeros(_NE), np.zeros(_NE)
    tu_state = np.zeros(4)  # u [m], u' [m/s], take-up belt tension [N], steps on an end stop
    if tu is not None:
        tu_state[0] = tu.u0
        if takeup_state0 is not None:
            tu_state[:len(takeup_state0)] = takeup_state0
        locked0 = tu.kind == "fixed" or any(a <= t0 < b for a, b in tu.lock)
        if (takeup_state0 is None or len(takeup_state0) < 3) and not locked0:
            # take-up tension predictor: half the carriage force
            ts, ys = _signal(tu.force, "take-up force")
            tu_state[2] = 0.5 * float(np.interp(t0, ts, ys))
        elif takeup_state0 is None or len(takeup_state0) < 3:
            # rigid: start the predictor at the end elements' static tension
            xe = np.asarray(x)
            e_first = model.strain0[0] + (xe[1] - xe[0]) / h[0]
            e_last = model.strain0[M - 1] + (xe[N - 1] - xe[N - 2]) / h[M - 1]
            tu_state[2] = 0.5 * (float(model.tables[model.table_index[0]](e_first))
                                 + float(model.tables[model.table_index[M - 1]](e_last)))
    rec_nodes = np.asarray([] if record_nodes is None else record_nodes, dtype=np.int64).ravel()
    rec_elems = np.asarray([] if record_elements is None else record_elements, dtype=np.int64).ravel()
    out_t = np.full(n_out, np.nan)
    out_x = np.zeros((n_out, rec_nodes.size))
    out_v = np.zeros((n_out, rec_nodes.size))
    out_T = np.zeros((n_out, rec_elems.size))
    out_tu = np.zeros((n_out, 4))
    out_R = np.zeros((n_out, pres_node.size))
    out_E = np.zeros((n_out, _NE))
    out_dr = np.zeros((n_out, 2 * len(sds)))
    f_ext = np.zeros(N)
    coulomb = model.coulomb.copy()     # the controller may change it
    viscous = model.viscous.copy()
    fbase = model.f_const + f_ext      # constant + external forces
    fs = fbase.copy()                  # + actuator forces (rewritten at actuator nodes)
    fclbase = dtm * coulomb            # friction capacity as a velocity change per step
    fcl = fclbase.copy()               # + brakes (rewritten at actuator nodes)
    vlow = np.full(N, -np.inf)         # one-way stops (holdbacks): v >= 0
    vlow[np.asarray(list(model.one_way), dtype=np.int64)] = 0.0
    coulomb_rest = coulomb * model.breakaway
    fbrk = dtm * np.maximum(coulomb_rest - coulomb, 0.0)  # extra capacity at rest
    tid = model.table_index.copy()  # a controller may change an element's table (table_update)
    args_static = (m, dtm, inv_h, h, model.strain0, tid, cd) + tabs + \
        (sg, sA, sB, smx, sbase, np.zeros(M))  # (last: scratch for segment positions)
    ctl = ControlState(t0, x, v, Te[1:M + 1], f_ext, coulomb, viscous, coulomb_rest=coulomb_rest,
                       rotor_v=dr_f[:, _DR_W] if sds else None, mass=m[:], table_index=tid[:])
    ctl.mass.flags.writeable = False
    ctl.table_index.flags.writeable = False
    slip_nodes = set(int(i) for i in dr_node)

    def take_material(n):
        """Apply a controller's mass and table updates (see :class:`ControlState`)."""
        credit = energy and n > 0  # before the first step the ledger starts from the new state
        if ctl.mass_update is not None:
            nodes, new = ctl.mass_update
            ctl.mass_update = None
            nodes = np.asarray(nodes, dtype=np.int64)
            new = np.asarray(new, dtype=float)
            if nodes.shape != new.shape or np.any(new < model.mass_min[nodes] * (1 - 1e-12)):
                raise ValueError("mass_update: one mass per node, none below ChainModel.mass_min")
            if slip_nodes & set(nodes.tolist()):
                raise ValueError("mass_update: a slip drive's node keeps its mass")
            if credit:
                eacc[_E_MAT] += 0.5 * float(np.sum((new - m[nodes]) * v[nodes] ** 2))
            m[nodes] = new
            dtm[nodes] = dt / new
            refactor[0] = 1  # (M + dt C) changed
        if ctl.table_update is not None:
            els, new = ctl.table_update
            ctl.table_update = None
            els = np.asarray(els, dtype=np.int64)
            new = np.asarray(new, dtype=np.int64)
            if els.shape != new.shape or (new.size and (new.min() < 0 or new.max() >= len(model.tables))):
                raise ValueError("table_update: one table index per element, within the model's tables")
            # the stable step was taken with each element's own table: a new table may not be
            # stiffer (the sag laws of one belt all tend to its EA; a 1 % margin for rounding)
            k_new = np.array([_table_kmax(model.tables[i]) for i in new])
            k_old = np.array([_table_kmax(model.tables[i]) for i in model.table_index[els]])
            if np.any(k_new > k_old * 1.01):
                raise ValueError("table_update: a table stiffer than the one the stable time step was computed with")
            if credit and els.size:
                q = (els + 1) % N
                eps = np.ascontiguousarray(model.strain0[els] + (x[q] - x[els]) * inv_h[els])
                he = np.ascontiguousarray(h[els])
                sp_, so_, tf_, tl_, Tf_, dTf_, Uf_ = tabs
                eacc[_E_MAT] += (_packed_energy(sp_, so_, tf_, tl_, Uf_, Tf_, dTf_, new, eps, he)
                                 - _packed_energy(sp_, so_, tf_, tl_, Uf_, Tf_, dTf_, tid[els], eps, he))
            tid[els] = new
            sA[els] = -np.inf  # the kernel re-locates the element in its new table

    def run(n_a, n_b, final):
        _kernel(n_a, n_b, final, ip, fp, x, v, *args_static,
                fbase, fs, fclbase, fcl, viscous, dmf, vlow, fbrk,
                act_node, act_kind, act_sig, sig_t, sig_v, sig_n, sig_cur,
                pres_node, pres_sig, lock_iv,
                fac, fac_k, fac_z, fac_meta, cact, refactor,
                Te, Td, vold, fr, rhs, ybuf, pv,
                Tmax, Tmax_n, Tmin, Tmin_n, vmax, vmin, eacc, wo, wn, tu_state,
                rec_nodes, rec_elems, out_t, out_x, out_v, out_T, out_tu, out_R, out_E,
                dr_node, dr_f, dr_s, out_dr)

    f_const = np.ascontiguousarray(model.f_const, dtype=float)
    ctrl_every = None
    if controller is not None:
        ctrl_every = max(1, int(round(control_interval / dt))) if control_interval else output_every
    prog_every = max(1, -(-n_total // 100)) if progress is not None else None  # <= 100 calls
    # progress also by wall time (a front end cancels from its callback): chunks are capped
    # at about PROGRESS_WALL_S of kernel time, from the measured time per step (the first
    # chunk is short to measure it); chunk boundaries do not change the results
    prog_chunk = 64
    prog_last = time.perf_counter()
    n = 0
    while n < n_total:
        if controller is not None and n % ctrl_every == 0:
            ctl.t = t0 + n * dt
            controller(ctl.t, ctl)
            if ctl.mass_update is not None or ctl.table_update is not None:
                take_material(n)
            # the drive force of a slip drive acts on its pulley (the kernel applies it)
            if _apply_control(f_const, f_ext, coulomb, ctl.coulomb_rest, viscous, dtm,
                              fbase, fs, fclbase, fcl, fbrk, dr_node, dr_f):
                raise ValueError("controller set a negative coulomb or viscous drag")
            ip[_I_LOCKOVR] = -1 if ctl.takeup_lock is None else int(bool(ctl.takeup_lock))
            if ctl.takeup_force is None:
                fp[_F_TUFOVR_ON] = 0.0
            else:
                fp[_F_TUFOVR_ON], fp[_F_TUFOVR] = 1.0, float(ctl.takeup_force)
        stops = [n_total]
        if ctrl_every:
            stops.append((n // ctrl_every + 1) * ctrl_every)
        if prog_every:
            stops.append((n // prog_every + 1) * prog_every)
            stops.append(n + prog_chunk)
        n_b = min(stops)
        if progress is None:
            run(n, n_b, 0)
            n = n_b
            continue
        t_run = time.perf_counter()
        run(n, n_b, 0)
        now = time.perf_counter()
        prog_chunk = max(1, int(PROGRESS_WALL_S * (n_b - n) / max(now - t_run, 1e-9)))
        n = n_b
        if n % prog_every == 0 or n == n_total or now - prog_last >= PROGRESS_WALL_S:
            prog_last = now
            progress(n / n_total)
    run(n_total, n_total + 1, 1)  # record t_end without advancing

    valid = ~np.isnan(out_t)
    ledger = None
    if energy:
        E = out_E[valid]
        ledger = EnergyLedger(t=out_t[valid], kinetic=E[:, _E_KIN], strain=E[:, _E_STRAIN],
                              work_external=E[:, _E_EXT], work_drag=E[:, _E_DRAG],
                              work_damping=E[:, _E_DAMP], work_takeup=E[:, _E_TU],
                              work_prescribed=E[:, _E_PRES], work_material=E[:, _E_MAT])
    return SimulationResult(
        t=out_t[valid], x=out_x[valid], v=out_v[valid], tension=out_T[valid],
        takeup=out_tu[valid], reaction=out_R[valid], record_nodes=rec_nodes,
        record_elements=rec_elems, prescribed_nodes=pres_node,
        T_max=Tmax, T_max_time=t0 + Tmax_n * dt, T_min=Tmin, T_min_time=t0 + Tmin_n * dt,
        v_max=vmax, v_min=vmin, energy=ledger, x_final=x, v_final=v,
        takeup_state_final=tu_state.copy(), dt=dt, n_steps=n_total,
        wall_time=time.perf_counter() - t_wall, cpu_time=time.thread_time() - t_cpu,
        slip=out_dr[valid][:, :len(sds)], rotor_v=out_dr[valid][:, len(sds):],
        mass_final=m.copy(), table_index_final=tid.copy())
