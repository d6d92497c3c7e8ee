"""Troughing transitions at the head and tail: the distance from the terminal pulley to the
first fully troughed idler set.

In the transition each fibre of the belt climbs from the pulley (flat, at the pulley's lift
p above the centre-roll line) to its place in the trough (height z): its path is longer
than the transition length L by (z - p)^2 / (2 L), a strain (z - p)^2 / (2 L^2). The mean
tension is fixed, so the fibre's tension per metre width departs from the mean t by
E [(z - p)^2 - mean((z - p)^2)] / (2 L^2). The edge (z = h) must stay within the edge limit
and the centre (z = 0) must not go slack (it would buckle):

    edge:   L^2 >= E [(h - p)^2 - m2] / (2 (t_adm - t))      at the highest tension
    centre: L^2 >= E [m2 - p^2] / (2 t)                       at the lowest tension
    m2 = mean over the width of (z - p)^2 = z2_mean - 2 p z_mean + p^2

This is the model of ISO 5293 (minimum transition distance on three equal rolls: belt
modulus, rated tension, edge stress and the edge's rise h; edge tension within 130 % of the
rated tension, no buckling of the centre) and of DIN 22101 and CEMA, with the vertical rise
of each fibre only. ISO 5293's own table of factors was not available here; the formula is
derived from that geometry and says so. A lifted pulley (p > 0) lowers the edge's rise and
shortens the transition; CEMA prefers a pulley lifted 1/3 of the trough depth, and the
check reports that distance beside the one needed as built.

Published cross-check (CEMA 7th ed. table 7.29 as shown in a public scan, full trough,
steel cord, 35 deg, tension > 90 % of rated): L = 6.8 B; the same table gives 3.2 B for
fabric. These depend on CEMA's belt moduli and are not used in the check.
"""

from __future__ import annotations

import math

import numpy as np

from ..loop import CARRY
from ..results import Check
from .common import Context, centre_roll_m, fibre_heights, fmt_kN


def mean_square_rise_m2(z_mean_m: float, z2_mean_m2: float, lift_m: float) -> float:
    """m2 = mean over the width of (z - p)^2 = z2_mean - 2 p z_mean + p^2.

    >>> round(mean_square_rise_m2(0.1017, 0.02198, 0.0), 5)
    0.02198
    """
    return z2_mean_m2 - 2.0 * lift_m * z_mean_m + lift_m * lift_m


def transition_edge_m(modulus_N_m: float, edge_m: float, m2_m2: float, lift_m: float, tension_N_m: float,
                      admissible_N_m: float) -> float:
    """Least transition length for the edge tension: L = sqrt(E [(h-p)^2 - m2] / (2 (t_adm - t))).

    Hand example (BC101 head, ST2500 E = 150 MN/m per metre, h = 0.3241 m, m2 = 0.02198 m^2,
    p = 0, t = 645.2 kN / 1.8 m = 358.4 kN/m, t_adm = 1.3 x 2500/6.7 = 485.1 kN/m):
    L = sqrt(150e6 x (0.10504 - 0.02198) / (2 x 126.7e3)) = 7.01 m.

    >>> round(transition_edge_m(150e6, 0.3241, 0.02198, 0.0, 358.4e3, 485.1e3), 2)
    7.01
    """
    excess = (edge_m - lift_m) ** 2 - m2_m2
    if excess <= 0:
        return 0.0
    margin = admissible_N_m - tension_N_m
    return math.sqrt(modulus_N_m * excess / (2.0 * margin)) if margin > 0 else math.inf


def transition_centre_m(modulus_N_m: float, m2_m2: float, lift_m: float, tension_N_m: float) -> float:
    """Least transition length for the centre not to go slack: L = sqrt(E (m2 - p^2) / (2 t)).

    >>> round(transition_centre_m(150e6, 0.02198, 0.0, 80.6e3), 2)
    4.52
    """
    deficit = m2_m2 - lift_m * lift_m
    if deficit <= 0:
        return 0.0
    return math.sqrt(modulus_N_m * deficit / (2.0 * tension_N_m)) if tension_N_m > 0 else math.inf


def transition_needed_m(ctx: Context, node: int, lift_m: float) -> tuple[float, str, str, str]:
    """(length needed, load case, state, why) over every governing case, running and starting."""
    d = ctx.design
    idl = d.carry_idlers
    B = ctx.width_m
    h, z_mean, z2 = fibre_heights(B, idl.rolls, idl.trough_angle_rad, centre_roll_m(d, idl))
    m2 = mean_square_rise_m2(z_mean, z2, lift_m)
    E = d.belt.modulus_N_m
    best = (0.0, "", "", "")
    for lc, state, T in ctx.states():
        t_N = float(T[node])
        adm = d.criteria.edge_tension_limit * ctx.rated_tension_N_m(state == "starting")
        for L, why in ((transition_edge_m(E, h, m2, lift_m, t_N / B, adm), f"edge at T {fmt_kN(t_N)}"),
                       (transition_centre_m(E, m2, lift_m, t_N / B), f"centre slack at T {fmt_kN(t_N)}")):
            if L > best[0]:
                best = (L, lc, state, why)
    return best


def transition_checks(ctx: Context) -> list[Check]:
    d = ctx.design
    idl = d.carry_idlers
    if idl.rolls == 1 or idl.trough_angle_rad <= 0:
        return []
    loop = ctx.loop
    head_node = next(n.index for n in loop.nodes if n.pulley == 0 and n.side == "in")
    tail_index = len(d.pulleys) - 1
    out = []
    for key, index, node in (("head", 0, head_node), ("tail", tail_index, 0)):
        p = d.pulleys[index]
        assert loop.nodes[node].strand == CARRY
        need, lc, state, why = transition_needed_m(ctx, node, p.lift_m)
        h = fibre_heights(ctx.width_m, idl.rolls, idl.trough_angle_rad, centre_roll_m(d, idl))[0]
        lifted = ""
        if p.lift_m == 0.0:
            third = transition_needed_m(ctx, node, h / 3.0)[0]
            lifted = f"; {third:.1f} m with the pulley lifted {h / 3.0 * 1e3:.0f} mm (1/3 trough depth)"
        field = f"pulleys[{index}].transition_m"
        if p.transition_m is None:
            ctx.assume(field, f"not given: the {key} transition ({p.name}) is not checked; it needs "
                              f">= {need:.1f} m{lifted}")
            continue
        rule = f">= {need:.1f} m ({why}, {state}{lifted})"
        out.append(Check(f"troughing transition, {key}", p.transition_m, need, "m", p.transition_m >= need, rule,
                         lc, ctx.method, location=p.name))
    return out


def transient_transition_checks(design, scenario) -> list[Check]:
    """The troughing transitions on a dynamic scenario's tension envelope: over the length of
    each given transition (from its terminal pulley to the first troughed set) the largest
    transient tension against the edge limit with the starting (momentary) safety factor, and
    the least against the centre going slack, by the same formulas as the static check:
    the transition as built must be at least the longer of the two lengths they need.

    A transient peak at the head (a start's drive force) or a trough of tension at the tail (a
    stop's wave) is when a transition is most loaded; the static check sees only the running
    and starting states. ``scenario`` as for :func:`.curves.transient_curve_checks` (its
    ``envelope_frame()`` with ``chainage_m``, ``strand``, ``min_tension_kN``, ``max_tension_kN``).
    Transitions whose length is not given are left to the static check's warning.
    """
    d = design
    idl = d.carry_idlers
    if idl.rolls == 1 or idl.trough_angle_rad <= 0:
        return []
    env = scenario.envelope_frame()
    carry = env[env["strand"].astype(str) == CARRY]
    if carry.empty:
        return []
    ch = carry["chainage_m"].to_numpy(dtype=float)
    t_lo = carry["min_tension_kN"].to_numpy(dtype=float) * 1e3
    t_hi = carry["max_tension_kN"].to_numpy(dtype=float) * 1e3
    B, E = d.belt.width_m, d.belt.modulus_N_m
    h, z_mean, z2 = fibre_heights(B, idl.rolls, idl.trough_angle_rad, centre_roll_m(d, idl))
    s_start = d.criteria.start_safety_factor_required or 2.0 / 3.0 * d.criteria.belt_safety_factor_required
    adm = d.criteria.edge_tension_limit * d.belt.rating_N_m / s_start
    step = float(np.median(np.abs(np.diff(ch)))) if ch.size > 1 else 0.0
    out = []
    # the carry strand runs from the tail pulley (its least chainage) to the head (its largest)
    for key, p, start, direction in (("head", d.pulleys[0], float(ch.max()), -1.0),
                                     ("tail", d.pulleys[-1], float(ch.min()), 1.0)):
        if p.transition_m is None:
            continue
        L = p.transition_m
        into = (ch - start) * direction  # distance from the pulley into the transition
        sel = (into >= -1e-9) & (into <= max(L, step) + 1e-9)
        if not np.any(sel):
            continue
        T_max, T_min = float(t_hi[sel].max()), float(t_lo[sel].min())
        m2 = mean_square_rise_m2(z_mean, z2, p.lift_m)
        edge = transition_edge_m(E, h, m2, p.lift_m, T_max / B, adm)
        centre = transition_centre_m(E, m2, p.lift_m, T_min / B)
        need, why = (edge, f"edge at the transient peak {fmt_kN(T_max)}") if edge >= centre else \
            (centre, f"centre slack at the transient low {fmt_kN(T_min)}")
        out.append(Check(f"troughing transition, {key}: transient", L, need, "m", L >= need,
                         f">= {need:.1f} m ({why})", scenario.load_case, getattr(scenario, "method", ""),
                         scenario=scenario.name, location=p.name))
    return out
