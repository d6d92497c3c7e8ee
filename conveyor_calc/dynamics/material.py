"""Material on the move: the load travels with the belt along the carry strand.

The lumped model's nodes are fixed stations the belt flows through, so the material is a
density carried through them: a finite-volume scheme in flux form for
``d(rho)/dt + d(rho v)/ds = 0``, the material mass ``m_k`` lumped at each carry node over its
tributary length ``L_k``, the interface speed the mean of the two nodes' belt speeds. The
interface density is the upwind side's plus a limited Lax-Wendroff correction (a
second-order TVD flux-limiter scheme, LeVeque, *Finite Volume Methods for Hyperbolic
Problems*, 2002, §6.11-6.12, with the monotonized-central (MC) limiter of eq. 6.39): the edge
of the load (10-90 %) spans 20 m after the 345 m of a BC101 start on 5 m elements, where the
first-order upwind scheme (LeVeque ch. 4) smears it over 90 m (its numerical diffusion grows
as ``sqrt(h x travel)``). The scheme conserves mass
exactly: what leaves one node enters the next; what passes the head pulley is discharged,
what runs back past the tail is spilled, what the loading point feeds is added there; being
TVD at a Courant number below 1 it makes no negative masses.

Feeding (ASSUMED, stated in the scenario's warnings): the loading point feeds
``capacity x min(1, v / v_design)`` while the conveyor runs at 90 % of its speed or more and
no stop has been commanded; a trip or a stop command stops it.

What the moving load changes in the model, at every material step:

* its weight along the slope at each node (``-dm g sin(slope)``, through the drive
  controller's external forces);
* the main resistance in proportion to the mass per metre it rests on (``q_RO + q_B + q_G``,
  as in ISO 5048's main resistance);
* the belt's inertia: each carry node's mass is its belt and idler mass plus the material on
  it now (``ControlState.mass_update``; the node keeps its velocity, the material moves with
  the belt; the stable time step is computed with the nodes emptied,
  ``ChainModel.mass_min``);
* the sag law: each carry element takes the tension table of the weight it carries now, at
  the nearest of ``MATERIAL_LEVELS`` load levels (:class:`LoadLevels`,
  ``ControlState.table_update``); the paper's eqs. 3-7 make the sag, and with it an
  element's tension at a given chord strain, depend on that weight.

The energy either change brings goes to the ledger's ``work_material``, so the energy balance
still closes.
"""

from __future__ import annotations

import math

import numpy as np

from ..model import G


#: a material step in which no node moves more than this fraction of the shortest cell is
#: skipped (the belt is at rest: the mass moved would be round-off)
MOVE_TOLERANCE = 1e-9


class MaterialTracker:
    """Material on the carry strand of a :class:`~.mesh.Mesh` (kg per node)."""

    def __init__(self, mesh, feed_kg_s: float, loading_chainage_m: float | None, design_speed_m_s: float,
                 include: np.ndarray | None = None):
        strand = np.array(mesh.node_strand)
        idx = np.nonzero(strand == "carry")[0] if include is None else np.asarray(include)
        self.idx = idx
        h = mesh.length_m
        L = np.zeros(mesh.n_nodes)
        L[:-1] += 0.5 * h
        L[1:] += 0.5 * h
        self.L = np.maximum(L[idx], 1e-9)
        self.m0 = np.asarray(mesh.material_kg, dtype=float)[idx].copy()
        self.m = self.m0.copy()
        self.sin = np.asarray(mesh.node_sin_slope, dtype=float)[idx]
        self.mpm = np.asarray(mesh.mass_per_m_kg_m, dtype=float)[idx]
        c = np.asarray(mesh.node_chainage_m)[idx]
        if loading_chainage_m is None or idx.size == 0:
            self.load = 0
        else:
            ahead = np.nonzero(c >= loading_chainage_m - 1e-9)[0]
            self.load = int(ahead[0]) if ahead.size else 0
        self.feed_kg_s = float(feed_kg_s)
        self.v_design = float(design_speed_m_s)
        self.fed_kg = 0.0
        self.discharged_kg = 0.0
        self.spilled_kg = 0.0
        self.history: list[tuple[float, float, float, float, float]] = []

    @property
    def on_belt_kg(self) -> float:
        return float(self.m.sum())

    def step(self, t: float, v_nodes: np.ndarray, dt: float, feeding: bool) -> bool:
        """Advance by ``dt`` [s] with the belt speeds ``v_nodes`` [m/s] of every node; False
        when nothing moved (belt at rest, no feed)."""
        if self.idx.size == 0:
            return False
        v = np.asarray(v_nodes)[self.idx]
        if not feeding and float(np.max(np.abs(v))) * dt <= MOVE_TOLERANCE * float(self.L.min()):
            # a belt at rest (held by the brakes, its nodes at round-off speeds) moves nothing
            return False
        rho = self.m / self.L
        if self.idx.size > 1:
            u = 0.5 * (v[:-1] + v[1:])
            flux = interface_density(rho, self.L, u, dt) * u * dt   # kg from node k to k + 1
            self.m[:-1] -= flux
            self.m[1:] += flux
        out = rho[-1] * max(v[-1], 0.0) * dt            # over the head pulley
        back = rho[0] * max(-v[0], 0.0) * dt            # back past the tail
        self.m[-1] -= out
        self.m[0] -= back
        self.discharged_kg += out
        self.spilled_kg += back
        if feeding and self.feed_kg_s > 0.0:
            fed = self.feed_kg_s * min(max(v[self.load] / self.v_design, 0.0), 1.0) * dt
            self.m[self.load] += fed
            self.fed_kg += fed
        np.maximum(self.m, 0.0, out=self.m)  # round-off only: a CFL number below 1 keeps m >= 0
        self.history.append((t + dt, self.on_belt_kg, self.fed_kg, self.discharged_kg, self.spilled_kg))
        return True

    def gravity_change_N(self) -> np.ndarray:
        """Change of the material's weight along the slope at the carry nodes [N]."""
        return -(self.m - self.m0) * G * self.sin

    def drag_factor(self) -> np.ndarray:
        """Main resistance of each carry node over its value with the load case's material:
        (q_RO + q_B + q_G now) / (q_RO + q_B + q_G of the load case)."""
        return np.maximum(self.mpm + (self.m - self.m0) / self.L, 1e-9) / np.maximum(self.mpm, 1e-9)

    def history_frame(self):
        """(n, 5) array: time [s], on the belt, fed, discharged, spilled [kg]."""
        return np.array(self.history) if self.history else np.zeros((0, 5))


def interface_density(rho: np.ndarray, L: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    r"""Density [kg/m] at the interfaces ``k + 1/2`` of cells of densities ``rho`` and widths
    ``L`` [m] for interface speeds ``u`` [m/s] over ``dt`` [s]: upwind plus the limited
    Lax-Wendroff correction ``1/2 phi(theta) (1 - |nu|) (rho_{k+1} - rho_k)`` (sign by the
    direction), ``nu = u dt / L_upwind``, ``theta`` the ratio of the upwind jump to this one,
    ``phi(theta) = max(0, min((1 + theta)/2, 2, 2 theta))`` (the MC limiter, LeVeque 2002
    §6.12, eq. 6.39).

    A smooth profile gets the second-order correction, a jump none (the scheme falls back to
    upwind there, so it makes no overshoot):

    >>> rho = np.array([0.0, 0.0, 10.0, 10.0, 10.0])
    >>> interface_density(rho, np.full(5, 5.0), np.full(4, 5.0), 0.5).tolist()
    [0.0, 0.0, 10.0, 10.0]
    >>> ramp = np.array([0.0, 1.0, 2.0, 3.0])
    >>> interface_density(ramp, np.full(4, 5.0), np.full(3, 5.0), 0.5).tolist()
    [0.0, 1.25, 2.25]
    """
    n = rho.size
    jump = rho[1:] - rho[:-1]                     # (n - 1,) at the interfaces
    up_pos = np.concatenate(([0.0], jump[:-1]))   # jump upwind of the interface for u > 0
    up_neg = np.concatenate((jump[1:], [0.0]))    # ... for u < 0
    pos = u > 0.0
    upwind_jump = np.where(pos, up_pos, up_neg)
    with np.errstate(divide="ignore", invalid="ignore"):
        theta = np.where(jump != 0.0, upwind_jump / jump, 0.0)
    phi = np.maximum(0.0, np.minimum(np.minimum(0.5 * (1.0 + theta), 2.0), 2.0 * theta))
    width = np.where(pos, L[:-1], L[1:]) if n > 1 else L[:0]
    nu = np.minimum(np.abs(u) * dt / width, 1.0)
    corr = 0.5 * phi * (1.0 - nu) * jump
    return np.where(pos, rho[:-1] + corr, rho[1:] - corr)


def feed_rate_kg_s(capacity_kg_s: float) -> float:
    """The loading point's feed at the design speed [kg/s] (the design capacity).

    >>> feed_rate_kg_s(10_700 / 3.6)
    2972.222222222222
    """
    if not math.isfinite(capacity_kg_s) or capacity_kg_s < 0:
        raise ValueError("capacity must be finite and >= 0")
    return float(capacity_kg_s)


#: an element changes its load level when its material is this many level steps away from
#: the level it has (above one half, so that material sitting at a level boundary does not
#: switch the table at every material step)
LEVEL_HYSTERESIS = 0.6


class LoadLevels:
    """Which sag-law table each carry element takes for the material it carries now.

    The mesh holds, per carry element, the tables of ``n`` load levels
    (``Mesh.level_tables``, fractions ``Mesh.level_fraction`` of the design's load per
    metre). An element's load follows the mean density of its two end nodes' material (an end
    off the carry strand, at a pulley, counts as the other end), scaled so that the load
    case's material gives the load case's table (at the edge of a loaded section the lumped
    density is half the element's); it takes the nearest level, with
    :data:`LEVEL_HYSTERESIS`. Loads outside empty to the design's are held at the first or
    last level.
    """

    def __init__(self, mesh, tracker: MaterialTracker):
        N = mesh.n_nodes
        self.qG = float(mesh.material_load_kg_m)
        sets = mesh.level_set if mesh.level_set is not None else np.full(mesh.n_elements, -1)
        self.el = np.nonzero(sets >= 0)[0] if self.qG > 0 else np.zeros(0, dtype=np.int64)
        self.rows = np.asarray(mesh.level_tables)[sets[self.el]] if self.el.size else np.zeros((0, 1), np.int64)
        self.n = self.rows.shape[1]
        pos = np.full(N, -1, dtype=np.int64)
        pos[tracker.idx] = np.arange(tracker.idx.size)
        self.a = pos[self.el]
        self.b = pos[(self.el + 1) % N]
        # the level each element starts at: where its load case's table is in its row
        # (the first column if the table is not in it)
        tid = np.asarray(mesh.table_index)[self.el]
        hit = self.rows == tid[:, None]
        self.level = np.where(hit.any(axis=1), np.argmax(hit, axis=1), 0).astype(np.int64)
        self.level0 = self.level.copy()
        # loads are measured against the load case's: an element whose table is the loaded one
        # keeps it while its material is what the load case put there, even where the
        # node-lumped material (half an element's at the edge of a loaded section) says less;
        # it empties when its material leaves
        self._L = tracker.L
        self._p0 = self._position(tracker.m0) if self.el.size else np.zeros(0)
        self._scaled = self._p0 > 0.5
        self._scale = np.where(self._scaled, self.level / np.where(self._scaled, self._p0, 1.0), 1.0)

    def _position(self, m: np.ndarray) -> np.ndarray:
        """Each element's load in level steps from the node masses ``m`` of the tracker."""
        rho = m / self._L
        ra = np.where(self.a >= 0, rho[np.maximum(self.a, 0)], np.nan)
        rb = np.where(self.b >= 0, rho[np.maximum(self.b, 0)], np.nan)
        both = np.where(np.isnan(ra), rb, np.where(np.isnan(rb), ra, 0.5 * (ra + rb)))
        return np.nan_to_num(both) / self.qG * (self.n - 1)

    def update(self, tracker: MaterialTracker):
        """``(elements, table indices)`` of the elements whose level changed, or None."""
        if self.el.size == 0:
            return None
        p = self._position(tracker.m)
        x = np.clip(np.where(self._scaled, p * self._scale, p - self._p0 + self.level0), 0.0, self.n - 1)
        new = np.where(np.abs(x - self.level) > LEVEL_HYSTERESIS, np.rint(x), self.level).astype(np.int64)
        changed = np.nonzero(new != self.level)[0]
        if changed.size == 0:
            return None
        self.level[changed] = new[changed]
        return self.el[changed], self.rows[changed, new[changed]]
