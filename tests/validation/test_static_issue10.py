"""Issue 10, "static design you can trust": one test per defect, each against a number the
project did not produce (a hand calculation written out here, a standard's formula, a
literature range or a limit). Each of these fails on the code before the issue."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from conveyor_calc.model import DesignError
from conveyor_calc.model.build import design_from_dict
from conveyor_calc.static.capacity import capacity
from conveyor_calc.static.methods.analytical import AnalyticalMain, rubber_of
from conveyor_calc.static.resistances import idlers, indentation as ind
from conveyor_calc.static.run import run_static
from tests.conftest import sample_dict

G = 9.81


def _warned(result, field):
    return [w for w in result.warnings if w.startswith(field + ":")]


# -- defect 1: no silent optimistic rubber data ------------------------------------------
def test_default_cover_is_a_conservative_general_purpose_compound_and_is_warned():
    """Without [belt.cover_rubber] the analytical method used low-rolling-resistance data
    (BC101: f_eq 0.0065 full); now a general-purpose compound at the high-loss end of the
    literature's conventional range (tan delta 0.2-0.3, E' a few to 15 MPa at 20 degC), and
    a warning naming belt.cover_rubber."""
    d = sample_dict("bc101")
    del d["belt"]["cover_rubber"]
    design = design_from_dict(d)
    r = rubber_of(design)
    w = 2 * math.pi * 100.0
    assert 0.2 <= r.loss_factor(w, 20.0) <= 0.3 + 1e-9
    assert 5e6 <= r.storage_modulus_Pa(w, 20.0) <= 15e6
    res = run_static(design, ("iso5048", "analytical"))
    assert _warned(res, "belt.cover_rubber")
    # the friction factor of a conventional cover on a long, well-aligned conveyor:
    # 0.012-0.025 (BISON's summary of DIN 22101; the physics notes' installations 0.013-0.024)
    assert 0.012 <= res.case("analytical", "full").equivalent_f <= 0.025


def test_no_cover_warning_when_the_rubber_is_given():
    res = run_static(design_from_dict(sample_dict("bc101")), ("iso5048", "analytical"))
    assert not _warned(res, "belt.cover_rubber")


# -- defect 2: the C coefficient out of its depth -----------------------------------------
def test_loading_point_force_is_always_computed_and_max_takes_the_larger():
    """BC101: F_bA = I_m (v - v0) = 10,700 t/h x 5.75 m/s = 17.09 kN > (C - 1) F_H; the run
    warns naming the new key, and secondary_rule = "max" takes the explicit estimate, at
    least F_bA + the ISO 5048 skirt friction over the acceleration length."""
    d = sample_dict("bc101")
    res = run_static(design_from_dict(d), ("iso5048",))
    full = res.case("iso5048", "full")
    m_dot, v = 10700 / 3.6, 5.75
    assert full.loading_inertia_N == pytest.approx(m_dot * v, rel=1e-12)
    assert full.coefficient_secondary_N < m_dot * v
    assert _warned(res, "standard.secondary_rule")
    d["standard"]["secondary_rule"] = "max"
    full_max = run_static(design_from_dict(d), ("iso5048",)).case("iso5048", "full")
    # ISO 5048: l_b = v^2 / (2 g mu1), F_f = mu2 I_V^2 rho g l_b / ((v/2)^2 b1^2), b1 = 2/3 B
    lb = v ** 2 / (2 * G * 0.6)
    iv, rho, b1 = m_dot / 1800.0, 1800.0, 2.0 / 3.0 * 1.8
    F_f = 0.6 * iv ** 2 * rho * G * lb / ((v / 2) ** 2 * b1 ** 2)
    assert full_max.secondary_resistance_N >= m_dot * v + F_f
    assert full_max.secondary_resistance_N == pytest.approx(full_max.explicit_secondary_N, rel=1e-12)
    assert full_max.secondary_resistance_N > full.secondary_resistance_N


# -- defect 3: cold idler drag ------------------------------------------------------------------
@pytest.mark.parametrize("roll", [idlers.TYPICAL_IDLER_ROLL_6205, idlers.TYPICAL_IDLER_ROLL_6305,
                                  idlers.TYPICAL_IDLER_ROLL_6308])
def test_cold_idler_drag_stays_within_what_real_idlers_show(roll):
    """CEMA's Kt and measured idlers: about 1.3 to 2 times the 20 degC drag at -20 degC (the
    labyrinth model alone gave about 13 x)."""
    for load in (300.0, 2000.0):
        warm = idlers.idler_roll_drag_N(roll, load, 5.0, 20.0)
        cold = idlers.idler_roll_drag_N(roll, load, 5.0, -20.0)
        assert 1.3 <= cold / warm <= 2.0 + 1e-12
    # measured drag is the user's: not bounded, not scaled
    assert idlers.idler_roll_drag_N(roll, 2000.0, 5.0, -20.0, measured_drag_N=9.0) == 9.0


# -- defect 4: the start surplus accelerates the masses, with the governing acceleration ----
def test_start_surplus_is_mass_times_the_governing_acceleration(worked_example):
    """The worked example (ISO governs): every method's starting surplus is M a with
    a = (k_A - 1) F_U,ISO / M, i.e. 0.2 x 35.55 kN, whatever its own running F_U."""
    worked_example["standard"]["cema_ky"] = 0.02
    res = run_static(design_from_dict(worked_example))
    F_U = 0.018 * G * 1000 * (14.87 + 7.72 + 2 * 14.28 + 694.44 / 5.2) * 1.09
    for m in ("iso5048", "cema", "analytical"):
        c = res.case(m, "full")
        assert c.effective_tension_start_N - c.effective_tension_N == pytest.approx(0.2 * F_U, rel=1e-9)
        # one take-up as built, sized by the governing method
        assert c.takeup_force_N == res.case("iso5048", "full").takeup_force_N
    assert res.case("analytical", "full").effective_tension_N != pytest.approx(F_U, rel=1e-2)


# -- defect 5: secondary resistances per method ------------------------------------------------
def test_analytical_does_not_depend_on_f_and_cema_uses_its_own_terms(worked_example):
    worked_example["standard"]["cema_ky"] = 0.02
    a = run_static(design_from_dict(worked_example))
    worked_example["standard"]["f"] = 0.03
    worked_example["takeup"]["force_kN"] = a.case("iso5048", "full").takeup_force_N / 1e3
    b = run_static(design_from_dict(worked_example))
    for m in ("analytical", "cema"):
        assert b.case(m, "full").effective_tension_N == pytest.approx(a.case(m, "full").effective_tension_N,
                                                                      rel=1e-9)
    # CEMA: Tam = m_dot (v - v0) (to 0.1 %) + Tp = 200 lbf (drive) + 150 lbf (take-up) + 150 lbf (tail)
    cema = a.case("cema", "full")
    assert cema.secondary_resistance_N == pytest.approx(694.44 * 5.2 + 500 * 4.4482216152605, rel=2e-3)
    assert cema.secondary_basis == "cema" and a.case("analytical", "full").secondary_basis == "explicit"


# -- defect 6: the DIN surcharge convention ---------------------------------------------------
def test_din_equivalent_slope_angle_area(worked_example):
    """DIN 22101: A1 = [l3 + (b - l3) cos(lambda)]^2 tan(beta) / 4; with tan(theta) =
    1.5 tan(beta) ISO's parabola has the same area."""
    worked_example["material"].pop("surcharge_angle_deg")
    worked_example["material"]["equivalent_slope_angle_deg"] = 12.0
    design = design_from_dict(worked_example)
    cap = capacity(design, 0.0)
    b = 0.9 * 1.0 - 0.05
    from conveyor_calc.static.tables import standard_roll_length_m
    l3 = standard_roll_length_m(1.0, 3)
    top = l3 + (b - l3) * math.cos(math.radians(35))
    assert cap.surcharge_area_m2 == pytest.approx(top ** 2 * math.tan(math.radians(12.0)) / 4, rel=1e-12)
    worked_example["material"].pop("equivalent_slope_angle_deg")
    worked_example["material"]["surcharge_angle_deg"] = math.degrees(math.atan(1.5 * math.tan(math.radians(12.0))))
    assert capacity(design_from_dict(worked_example), 0.0).surcharge_area_m2 == pytest.approx(cap.surcharge_area_m2,
                                                                                             rel=1e-12)


def test_exactly_one_material_surface_angle(worked_example):
    worked_example["material"]["equivalent_slope_angle_deg"] = 12.0
    with pytest.raises(DesignError) as e:
        design_from_dict(worked_example)
    assert "equivalent_slope_angle_deg" in str(e.value)
    del worked_example["material"]["equivalent_slope_angle_deg"]
    del worked_example["material"]["surcharge_angle_deg"]
    with pytest.raises(DesignError) as e:
        design_from_dict(worked_example)
    assert "surcharge_angle_deg" in str(e.value)


# -- defect 7: belt flexure from the cover rubber ----------------------------------------------
def test_belt_flexure_uses_the_cover_loss_not_the_carcass_damping():
    """Spaans' belt flexure is proportional to the bending loss factor: the cover rubber's
    tan delta at 2 pi V / a; [belt] loss_factor (carcass damping of the dynamics) must not
    change it."""
    d = sample_dict("bc101")
    base = design_from_dict(d)
    m0 = AnalyticalMain(base)
    other = dataclasses.replace(base, belt=dataclasses.replace(base.belt, loss_factor=0.5))
    m1 = AnalyticalMain(other)
    from conveyor_calc.static.loop import build_loop
    seg = next(s for s in build_loop(base).segments if s.kind == "strand" and s.carries_material)
    f0 = m0.segment_parts_N(seg, base.material_load_kg_m, 2e5, 2e5)["belt_flexure"]
    assert m1.segment_parts_N(seg, base.material_load_kg_m, 2e5, 2e5)["belt_flexure"] == pytest.approx(f0, rel=1e-12)
    # F_bf per set = tan(delta) (q g a)^2 / (2 pi T) (Spaans' mechanism, flexible-belt limit)
    a, q = 1.5, 62.0 + base.material_load_kg_m
    tan_d = m0.rubber.loss_factor(2 * math.pi * 5.75 / a, 25.0)
    n_sets = seg.length_m / a
    assert f0 == pytest.approx(n_sets * tan_d * (q * G * a) ** 2 / (2 * math.pi * 2e5), rel=1e-9)


# -- defect 9: f_min ---------------------------------------------------------------------------
def test_f_min_for_the_regenerative_cases():
    """Downhill sample (f 0.018, f_min 0.012): the regenerative full case has the ISO 5048
    main resistance with f_min, F_H = f_min g [(q_RO + q_RU) L + (2 q_B + q_G) L_h]; the
    motoring empty case keeps f."""
    d = sample_dict("downhill_regenerative")
    res = run_static(design_from_dict(d), ("iso5048",))
    L = math.hypot(650, 55) + math.hypot(150, 5)
    qR = 30 / 1.5 + 26 / 3.0
    qG = 1600 / 3.6 / 4.0
    full, empty = res.case("iso5048", "full"), res.case("iso5048", "empty")
    assert full.main_resistance_N == pytest.approx(0.012 * G * (qR * L + (2 * 28 + qG) * 800), rel=1e-9)
    assert empty.main_resistance_N == pytest.approx(0.018 * G * (qR * L + 2 * 28 * 800), rel=1e-9)
    assert design_from_dict(d).standard.f_min == 0.012
    del d["standard"]["f_min"]
    res = run_static(design_from_dict(d), ("iso5048",))
    assert _warned(res, "standard.f_min")
    assert design_from_dict(d).standard.f_min is None


# -- defect 10: wing-roll loads from the cross-section ---------------------------------------
def test_roll_load_profile_follows_the_cross_section():
    """A flat belt under a parabolic surcharge, H = H0 (1 - y^2 / y_e^2): the load profile
    integrates to the roll load, and a W'^(4/3) law over it gives the Beta-function value
    int_0^1 (1 - u^2)^(4/3) du = (sqrt(pi)/2) Gamma(7/3) / Gamma(17/6) times P^(4/3) 2 y_e,
    about 1.05 times what the mean line load gives."""
    g = ind.TroughGeometry(1.2, 1, 0.0, math.radians(20.0))
    qG, a = 100.0, 1.2
    (loads, lengths), = ind.roll_load_profile(g, 0.0, qG, a, nodes=24)
    assert float(np.dot(loads, lengths)) == pytest.approx(qG * G * a, rel=1e-9)
    ye = 0.5 * g.loaded_width
    cs = ind.trough_cross_section(g)
    P = G * a * qG * float(ind.material_depth_m(0.0, g)) / cs.area_m2
    exact = P ** (4 / 3) * 2 * ye * (math.sqrt(math.pi) / 2) * math.gamma(7 / 3) / math.gamma(17 / 6)
    assert float(np.dot(loads ** (4 / 3), lengths)) == pytest.approx(exact, rel=2e-3)
    mean = (qG * G * a / (2 * ye)) ** (4 / 3) * 2 * ye
    assert exact / mean == pytest.approx((math.sqrt(math.pi) / 2) * math.gamma(7 / 3) / math.gamma(17 / 6)
                                         / (2 / 3) ** (4 / 3), rel=1e-12)
    assert exact / mean > 1.04


def test_wing_rolls_carry_more_indentation_than_their_mean_load():
    design = design_from_dict(sample_dict("bc101"))
    m = AnalyticalMain(design)
    qG = design.material_load_kg_m
    ind_profile = m._per_set("carry", round(qG, 9), 0.0)[0]
    loads = ind.idler_roll_loads(m.carry_geom, 62.0, qG, 1.5)
    ind_mean = sum(m._indentation_N_m(w, 0.006, 0.194) * length
                   for w, length in zip(loads.line_loads_N_m, loads.contact_lengths_m))
    assert ind_profile > ind_mean


# -- defect 11: sag at start and stop --------------------------------------------------------
def test_sag_is_checked_starting_and_stopping(worked_example):
    """Coasting stop (no brakes): a = -F_U / M, M the moving mass (belt, load, 0.9 x idler
    rotating mass, 0.8 x the non-drive pulleys' 1500 D B kg)."""
    res = run_static(design_from_dict(worked_example), ("iso5048",))
    c = res.case("iso5048", "full")
    names = {ch.name for ch in c.checks}
    for when in ("starting", "stopping"):
        assert f"sag, carry strand, {when} (least tension)" in names
        assert f"sag, return strand, {when} (least tension)" in names
    qG = 694.44 / 5.2
    M = (14.28 + qG + 0.9 * 14.87) * 1000 + (14.28 + 0.9 * 7.72) * 1000 + 0.8 * 1500 * 0.5 * 1.0 * 2
    F_U = 0.018 * G * 1000 * (14.87 + 7.72 + 2 * 14.28 + qG) * 1.09
    assert c.stop_acceleration_m_s2 == pytest.approx(-F_U / M, rel=1e-9)
    stop = next(ch for ch in c.checks if ch.name == "sag, carry strand, stopping (least tension)")
    carry = [n.index for n in res.loop.nodes if n.strand == "carry"]
    assert stop.value == pytest.approx(min(c.tension_stop_N[i] for i in carry) / 1e3, rel=1e-12)


def test_hard_braking_can_fail_the_stopping_sag(worked_example):
    """A brake much stronger than the drive decelerates the belt hard: the carry strand
    behind the head drive slackens and the stopping sag check says so."""
    worked_example["brakes"] = [{"name": "B", "pulley": "drive", "count": 1, "torque_kNm": 2.0}]
    worked_example["takeup"]["size_for_stopping"] = False  # (sized for running and starting only)
    res = run_static(design_from_dict(worked_example), ("iso5048",))
    c = res.case("iso5048", "full")
    stop = next(ch for ch in c.checks if ch.name == "sag, carry strand, stopping (least tension)")
    run = next(ch for ch in c.checks if ch.name == "sag, carry strand (least tension)")
    assert run.passed and not stop.passed
    # by default the sized take-up covers the stop too (DIN 22101: every operating state): the
    # stopping sag passes, the take-up force is larger, and the stop's least margin is the
    # rounding of the take-up force at most
    worked_example["takeup"]["size_for_stopping"] = True
    res2 = run_static(design_from_dict(worked_example), ("iso5048",))
    c2 = res2.case("iso5048", "full")
    stop2 = next(ch for ch in c2.checks if ch.name == "sag, carry strand, stopping (least tension)")
    assert stop2.passed and c2.takeup_force_N > c.takeup_force_N
    assert stop2.value - stop2.limit < 1.0  # kN: (the force is rounded up to 1 kN steps above 100 kN)


def test_each_sag_check_holds_every_node_to_the_load_it_carries():
    """The sag rule of a node is a (q_B + q_G) g / (8 s) with the idler pitch of its strand
    and the material its adjoining segments carry in the load case (written out here); every
    carry sag check of BC101, in every load case and state, reports the node of the least
    margin against that rule (partly loaded cases included: an empty incline needs only the
    empty belt's tension)."""
    from conveyor_calc.static.tension import is_loaded

    d = design_from_dict(sample_dict("bc101"))
    d = dataclasses.replace(d, takeup=dataclasses.replace(d.takeup, size_for_stopping=False))
    r = run_static(d, ("iso5048",))
    loop, s = r.loop, d.criteria.sag_limit
    a, qB, qG = d.carry_idlers.spacing_m, d.belt.mass_kg_m, d.material_load_kg_m
    for lc in r.load_cases:
        c = r.case("iso5048", lc)
        need = {}
        for n in loop.nodes:
            if n.strand != "carry":
                continue
            segs = [g for g in (loop.segments[n.index], loop.segments[n.index - 1])
                    if g.kind == "strand" and g.strand == "carry"]
            loaded = any(is_loaded(g, lc) for g in segs)
            need[n.index] = a * (qB + (qG if loaded else 0.0)) * G / (8 * s)
        for when, T in (("", c.tension_N), (", starting", c.tension_start_N), (", stopping", c.tension_stop_N)):
            ch = next(x for x in c.checks if x.name == f"sag, carry strand{when} (least tension)")
            i = min(need, key=lambda k: T[k] - need[k])
            assert ch.limit * 1e3 == pytest.approx(need[i], rel=1e-9)
            assert ch.value * 1e3 == pytest.approx(T[i], rel=1e-9)
            assert ch.passed == (T[i] >= need[i] - 1.0)
            assert ch.location.startswith(loop.nodes[i].name or "chainage")


def test_sizing_for_the_stop_survives_a_stop_without_a_solution_at_low_forces():
    """BC101 by the analytical method on idlers at half the pitch: the stop with the full
    brake torque has no converged tension-dependent drag at the forces running alone needs
    (the benchmark crashed there). Sizing climbs from the running and starting size, so every
    state of the sized design is solved, the stop meets sag, and the force is at least what
    running and starting need."""
    d = design_from_dict(sample_dict("bc101"))
    c, r = d.carry_idlers, d.return_idlers
    d = dataclasses.replace(d, carry_idlers=dataclasses.replace(c, spacing_m=c.spacing_m / 2),
                            return_idlers=dataclasses.replace(r, spacing_m=r.spacing_m / 2))
    res = run_static(d, ("analytical",))
    no_stop = run_static(dataclasses.replace(d, takeup=dataclasses.replace(d.takeup, size_for_stopping=False)),
                         ("analytical",))
    assert res.case("analytical", "full").takeup_force_N >= no_stop.case("analytical", "full").takeup_force_N
    for lc in res.load_cases:
        stop = next(ch for ch in res.case("analytical", lc).checks
                    if ch.name == "sag, carry strand, stopping (least tension)")
        assert stop.passed, (lc, stop)
