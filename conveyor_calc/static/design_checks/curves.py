"""Vertical curves: concave (belt lift-off, edge buckling) and convex (edge and centre stress).

At a change of grade the belt follows a curve of radius R (``[[profile]] radius_m``); a
change of grade without a radius is a kink, and the checks report the radius it needs.
A kink is checked as a curve over one idler pitch a, R = a / |change of grade| (this
program's model, said in the check's rule): the belt spans straight between idler sets and
turns over the set at the kink, so it lifts off there when T |change| > q g a, the weight of
one span holding it down, which is the lift-off rule below at that radius; and the edge
fibre's extra length (h - z_mean) |change| is taken up over that pitch. A survey profile's
small changes of grade pass (0.0005 rad at a 1.2 m pitch: R = 2400 m); a real kink does not
(5 degrees: R = 14 m).

Concave curve (the curve's centre above the belt): the belt lifts off the idlers when its
tension's pull towards the centre of the curve, T / R per metre, exceeds the weight that
holds it down, q g cos(delta) (CEMA, belt tension chapter: concave curve radius from the
belt tension and the belt's weight; DIN 22101 section on vertical curves):

    R_lift = T / (q g cos delta),   q = q_B (+ q_G where the belt is loaded).

The highest tension governs, and an empty belt at starting tension is often the worst.

Belt stress across the width (DIN 22101, curves): in the trough a fibre at height z above
the centre-roll line runs on radius R + z (convex) or R - z (concave), so its strain
changes by z / R. The mean tension is fixed by the loop, so with E the modulus per metre
width and t = T / B the mean tension per metre width:

    convex:  t_edge = t + E (h - z_mean) / R,   t_centre = t - E z_mean / R
    concave: t_edge = t - E (h - z_mean) / R,   t_centre = t + E z_mean / R

The edge must stay within ``edge_tension_limit`` x k_N / S and no part may go slack
(buckling): convex R >= E (h - z_mean) / (t_adm - t) at the highest tension and
R >= E z_mean / t at the lowest; concave R >= E (h - z_mean) / t at the lowest tension (the
edges buckle; the paper's low tension at BC101's concave curve is this risk) and
R >= E z_mean / (t_adm - t) at the highest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...model import G
from ..loop import CARRY, RETURN
from ..results import Check
from ..tension import is_loaded
from .common import Context, centre_roll_m, fibre_heights, fmt_kN, location, node_at


def concave_liftoff_radius_m(tension_N: float, load_kg_m: float, slope_rad: float = 0.0) -> float:
    """Least concave radius at which the belt stays on the idlers: R = T / (q g cos delta).

    CEMA (belt tension chapter, concave vertical curves); DIN 22101 (vertical curves).
    Hand example: T = 179 kN, empty ST2500 belt 62 kg/m, level: R = 179000 / (62 x 9.81)
    = 294.3 m.

    >>> round(concave_liftoff_radius_m(179e3, 62.0), 1)
    294.3
    """
    return tension_N / (load_kg_m * G * math.cos(slope_rad))


def edge_overstress_radius_m(modulus_N_m: float, height_m: float, tension_N_m: float, admissible_N_m: float) -> float:
    """Least radius keeping the outer fibre's tension within ``admissible_N_m``:
    t + E dz / R <= t_adm, so R = E dz / (t_adm - t) (DIN 22101, curves; dz the fibre's height
    above (convex edge) or below (concave centre) the mean). Infinite when t >= t_adm.

    >>> round(edge_overstress_radius_m(150e6, 0.2224, 347e3, 485e3), 1)
    241.7
    """
    margin = admissible_N_m - tension_N_m
    return modulus_N_m * height_m / margin if margin > 0 else math.inf


def buckling_radius_m(modulus_N_m: float, height_m: float, tension_N_m: float) -> float:
    """Least radius at which the inner fibre stays in tension: t - E dz / R >= 0, R = E dz / t
    (DIN 22101, curves: no buckling). Infinite for a slack belt.

    >>> round(buckling_radius_m(150e6, 0.2224, 85e3), 1)
    392.5
    """
    return modulus_N_m * height_m / tension_N_m if tension_N_m > 0 else math.inf


@dataclass(frozen=True)
class Vertex:
    """A change of grade of one strand's profile."""

    strand: str
    chainage_m: float
    name: str
    change_rad: float  # > 0 concave (grade increases), < 0 convex
    radius_m: float | None
    node: int | None

    @property
    def concave(self) -> bool:
        return self.change_rad > 0

    @property
    def where(self) -> str:
        return location(self.name, self.chainage_m, self.strand)


def vertices(ctx: Context) -> list[Vertex]:
    """Every change of grade of the carry and return profiles (the return strand follows the
    carry profile and its radii when no ``[[return_profile]]`` is given)."""
    d = ctx.design
    out = []
    for strand, pts in ((CARRY, d.profile), (RETURN, d.return_profile or d.profile)):
        for i in range(1, len(pts) - 1):
            a, b, c = pts[i - 1], pts[i], pts[i + 1]
            g1 = math.atan2(b.elevation_m - a.elevation_m, b.chainage_m - a.chainage_m)
            g2 = math.atan2(c.elevation_m - b.elevation_m, c.chainage_m - b.chainage_m)
            if abs(g2 - g1) < 1e-6:
                continue
            nd = node_at(ctx.loop, strand, b.chainage_m)
            out.append(Vertex(strand, b.chainage_m, b.name, g2 - g1, b.radius_m, None if nd is None else nd.index))
    return out


def _hold_down_kg_m(ctx: Context, node: int, load_case: str) -> tuple[float, float]:
    """(least mass per metre on the belt, steepest slope) of the two segments at ``node``."""
    segs = ctx.loop.segments
    d = ctx.design
    q, slope = math.inf, 0.0
    for s in (segs[node], segs[node - 1]):
        if s.kind != "strand":
            continue
        m = d.material_load_kg_m if is_loaded(s, load_case) else 0.0
        q = min(q, d.belt.mass_kg_m + m)
        slope = max(slope, abs(s.slope_rad))
    return (d.belt.mass_kg_m if math.isinf(q) else q), slope


def edge_slack_tension_N(modulus_N_m: float, height_m: float, width_m: float, radius_m: float) -> float:
    """Belt tension below which a concave curve of radius R lets the edges go slack:
    T = E (h - z_mean) B / R (the buckling condition above, solved for T).

    BC101 with R = 1000 m: 150e6 x 0.2224 x 1.8 / 1000 = 60.0 kN.

    >>> round(edge_slack_tension_N(150e6, 0.2224, 1.8, 1000.0) / 1e3, 1)
    60.0
    """
    return modulus_N_m * height_m * width_m / radius_m


def convex_edge_limit_N(modulus_N_m: float, height_m: float, width_m: float, radius_m: float,
                        admissible_N_m: float) -> float:
    """Largest belt tension at which a convex curve's edge stays within ``admissible_N_m``:
    T = (t_adm - E (h - z_mean) / R) B (the edge condition above, solved for T).

    BC101 at R = 1000 m, starting limit 1.3 x 2500 / 4.467 = 727.6 kN/m:
    (727.6 - 150e6 x 0.2224 / 1000 / 1e3) x 1.8 = (727.6 - 33.4) x 1.8 = 1249.6 kN.

    >>> round(convex_edge_limit_N(150e6, 0.2224, 1.8, 1000.0, 727.6e3) / 1e3, 1)
    1249.6
    """
    return (admissible_N_m - modulus_N_m * height_m / radius_m) * width_m


def kink_radius_m(pitch_m: float, change_rad: float) -> float:
    """The radius a kink (a change of grade without a curve) amounts to: the change taken over
    one idler pitch, R = a / |change| (see the module's notes).

    A survey point 0.0005 rad off the grade at a 1.2 m pitch, and a 5 degree kink:

    >>> round(kink_radius_m(1.2, 0.0005)), round(kink_radius_m(1.2, math.radians(5.0)), 1)
    (2400, 13.8)
    """
    return pitch_m / abs(change_rad) if change_rad else math.inf


def _check(ctx: Context, v: Vertex, what: str, need_m: float, lc: str, state: str, why: str,
           note: str = "") -> Check:
    kind = "concave" if v.concave else "convex"
    given = v.radius_m
    if given is None:
        idl = ctx.design.carry_idlers if v.strand == CARRY else ctx.design.return_idlers
        value = kink_radius_m(idl.spacing_m, v.change_rad)
        # the kink as a curve over one idler pitch: R = pitch / change (module notes)
        kink = f"; no radius_m: a kink, {idl.spacing_m:g} m idler pitch / {abs(v.change_rad):.4f} rad = {value:.0f} m"
    else:
        value, kink = given, note
    passed = value >= need_m
    rule = f">= {need_m:.0f} m ({why}, {state}{kink})"
    return Check(f"{kind} curve, {v.strand}: {what}", value, need_m, "m", passed, rule, lc, ctx.method,
                 location=v.where)


def curve_checks(ctx: Context) -> list[Check]:
    d = ctx.design
    E = d.belt.modulus_N_m
    B = ctx.width_m
    out: list[Check] = []
    for v in vertices(ctx):
        if v.node is None:
            continue
        idl = d.carry_idlers if v.strand == CARRY else d.return_idlers
        h, z_mean, _ = fibre_heights(B, idl.rolls, idl.trough_angle_rad, centre_roll_m(d, idl))
        stress = []  # (radius needed, load case, state, why)
        lift = []
        for lc, state, T in ctx.states():
            t_N = float(T[v.node])
            t = t_N / B
            adm = d.criteria.edge_tension_limit * ctx.rated_tension_N_m(state == "starting")
            if v.concave:
                q, slope = _hold_down_kg_m(ctx, v.node, lc)
                lift.append((concave_liftoff_radius_m(t_N, q, slope), lc, state,
                             f"T {fmt_kN(t_N)} on {q:.0f} kg/m"))
                if h > 0:
                    stress.append((buckling_radius_m(E, h - z_mean, t), lc, state, f"edge slack at T {fmt_kN(t_N)}"))
                    stress.append((edge_overstress_radius_m(E, z_mean, t, adm), lc, state,
                                   f"centre over {adm / 1e3:.0f} kN/m at T {fmt_kN(t_N)}"))
            elif h > 0:
                stress.append((edge_overstress_radius_m(E, h - z_mean, t, adm), lc, state,
                               f"edge over {adm / 1e3:.0f} kN/m at T {fmt_kN(t_N)}"))
                stress.append((buckling_radius_m(E, z_mean, t), lc, state, f"centre slack at T {fmt_kN(t_N)}"))
        if lift:
            r, lc, state, why = max(lift, key=lambda x: x[0])
            out.append(_check(ctx, v, "belt lift-off", r, lc, state, why))
        if stress:
            r, lc, state, why = max(stress, key=lambda x: x[0])
            note = ""
            if v.concave and v.radius_m:
                slack = edge_slack_tension_N(E, h - z_mean, B, v.radius_m)
                note = f"; at {v.radius_m:.0f} m the edges go slack below T {fmt_kN(slack)}"
            out.append(_check(ctx, v, "belt edge and centre stress", r, lc, state, why, note))
    return out


def transient_curve_checks(design, scenario) -> list[Check]:
    """The curve checks on a dynamic scenario's tension envelope: along each concave curve the
    least transient tension against the tension below which its edges go slack,
    T = E (h - z_mean) B / R, and the largest against lift-off, T <= R q g cos(delta); along
    each convex curve the largest against the edge limit, T <= (t_adm - E (h - z_mean)/R) B
    with the starting (momentary) safety factor.

    The seed paper's finding for BC101 is a period of low tension at the concave curve during
    braking: this is the check that turns it into a limit. ``scenario`` is anything with
    ``name``, ``load_case``, ``method`` and ``envelope_frame()`` (columns ``chainage_m``,
    ``strand``, ``min_tension_kN``, ``max_tension_kN``), as
    :class:`conveyor_calc.dynamics.scenarios.ScenarioResult`. A curve's extent is its tangent
    length R |change of grade| / 2 either side of the change of grade (at least one element).
    A kink is a curve over one idler pitch, as in the static checks (``at R ... m, a kink``).
    """
    from ..loop import build_loop
    env = scenario.envelope_frame()
    loop = build_loop(design)
    ctx = Context(design, loop, {}, getattr(scenario, "method", ""))
    d = design
    E, B = d.belt.modulus_N_m, d.belt.width_m
    ch = env["chainage_m"].to_numpy(dtype=float)
    strand = env["strand"].astype(str).to_numpy()
    step = float(np.median(np.abs(np.diff(ch)))) if len(ch) > 1 else 0.0
    out: list[Check] = []
    for v in vertices(ctx):
        if v.node is None:
            continue
        idl = d.carry_idlers if v.strand == CARRY else d.return_idlers
        R = v.radius_m if v.radius_m else kink_radius_m(idl.spacing_m, v.change_rad)
        at = f"R {R:.0f} m" + ("" if v.radius_m else ", a kink")
        reach = max(0.5 * R * abs(v.change_rad), step)
        sel = (strand == v.strand) & (np.abs(ch - v.chainage_m) <= reach + 1e-9)
        if not np.any(sel):
            continue
        h, z_mean, _ = fibre_heights(B, idl.rolls, idl.trough_angle_rad, centre_roll_m(d, idl))
        lc = scenario.load_case
        q, slope = _hold_down_kg_m(ctx, v.node, lc)
        t_min = float(env["min_tension_kN"].to_numpy(dtype=float)[sel].min()) * 1e3
        t_max = float(env["max_tension_kN"].to_numpy(dtype=float)[sel].max()) * 1e3
        kw = dict(method=ctx.method, scenario=scenario.name, location=v.where)
        if not v.concave:
            if h > 0:  # transient peaks count against the starting (momentary) safety factor
                adm = d.criteria.edge_tension_limit * ctx.rated_tension_N_m(True)
                top = convex_edge_limit_N(E, h - z_mean, B, R, adm)
                out.append(Check(f"convex curve, {v.strand}: largest transient tension (edge stress)", t_max / 1e3,
                                 top / 1e3, "kN", t_max <= top, f"<= {top / 1e3:.0f} (edge at {adm / 1e3:.0f} kN/m "
                                 f"at {at})", lc, **kw))
            continue
        if h > 0:
            slack = edge_slack_tension_N(E, h - z_mean, B, R)
            out.append(Check(f"concave curve, {v.strand}: least transient tension (edge buckling)", t_min / 1e3,
                             slack / 1e3, "kN", t_min >= slack,
                             f">= {slack / 1e3:.0f} (edges slack below it at {at})", lc, **kw))
        lift = R * q * G * math.cos(slope)
        out.append(Check(f"concave curve, {v.strand}: largest transient tension (lift-off)", t_max / 1e3, lift / 1e3,
                         "kN", t_max <= lift, f"<= {lift / 1e3:.0f} (R q g cos delta, {q:.0f} kg/m"
                         + ("" if v.radius_m else f", {at}") + ")", lc, **kw))
    return out
