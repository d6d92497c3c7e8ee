"""The design checks (issue 11) against numbers the project did not produce: hand
calculations written out here, a direct fibre-by-fibre model of the belt in curves and
transitions, published conversions, limits and conservation."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conveyor_calc.model.build import design_from_dict
from conveyor_calc.static.design_checks import evaluate_design_checks, run_design_checks
from conveyor_calc.static.design_checks import curves, idler_rolls, motor_start, pulleys, runback, takeup_stroke
from conveyor_calc.static.design_checks import transitions
from conveyor_calc.static.design_checks.common import fibre_heights
from conveyor_calc.static.run import run_static
from conveyor_calc.verdict import verdict
from tests.conftest import sample_dict, worked_example_dict

G = 9.81
ISO = ("iso5048",)
# BC101: 1800 mm ST2500 belt, E = 150,000 kN/m, 3 x 35 deg rolls, centre roll 670 mm
B, E, LAM, LC = 1.8, 150e6, math.radians(35), 0.67
S_W = (B - LC) / 2  # wing length 0.565 m
H_EDGE = S_W * math.sin(LAM)  # 0.3241 m
RATED = 2500e3 / 6.7  # k_N / S, N per metre width


@pytest.fixture(scope="module")
def bc101():
    d = design_from_dict(sample_dict("bc101"))
    return d, run_static(d, ISO)


def _by(result, name, location=None):
    out = [c for c in result.design_checks if c.name == name and (location is None or c.location.startswith(location))]
    assert out, f"no check {name!r} at {location!r}"
    return out[0]


def _fibres(n=20001):
    """Fibres across the 3-roll trough, built point by point: lateral position along the belt u
    in [-B/2, B/2] and their height z above the centre roll line."""
    u = np.linspace(-B / 2, B / 2, n)
    s = np.clip(np.abs(u) - LC / 2, 0.0, None)
    return u, s * math.sin(LAM)


# -- every family is there -------------------------------------------------------------------
def test_bc101_shows_every_check_family_with_case_method_and_location(bc101):
    _, r = bc101
    names = {c.name for c in r.design_checks}
    for family in ("concave curve, carry: belt lift-off", "concave curve, carry: belt edge and centre stress",
                   "convex curve, carry: belt edge and centre stress", "troughing transition, head",
                   "troughing transition, tail", "pulley diameter", "idler roll load, carry",
                   "idler bearing life L10, carry", "idler roll load, carry at the convex curve",
                   "run-back: holding force", "motor starting force", "take-up stroke"):
        assert family in names
    for c in r.design_checks:
        assert c.method == "iso5048" and c.load_case in r.load_cases and c.location and c.unit
    v = verdict(r)
    assert set(r.design_checks) <= set(v.checks)
    assert run_design_checks(d := bc101[0], r.loop, r.cases, "iso5048") == r.design_checks
    assert d.profile[2].radius_m == 1000


# -- concave curves ---------------------------------------------------------------------------
def test_concave_liftoff_hand_calculation():
    # T = 100 kN on an empty 50 kg/m belt on a 3 deg incline: R = 100000 / (50 x 9.81 x cos 3 deg)
    assert curves.concave_liftoff_radius_m(100e3, 50.0, math.radians(3)) == pytest.approx(
        100000 / (50 * 9.81 * 0.998630), rel=1e-6)


def test_concave_curve_at_bc101_is_a_low_tension_problem_as_the_paper_finds(bc101):
    """The seed paper finds low tension at BC101's concave curve. The static check must say the
    same: at the curve the radius is decided by low tension (the belt edges going slack, empty
    belt, running), not by lift-off under high tension, and it names the tension below which
    the assumed radius lets the edges buckle."""
    d, r = bc101
    node = next(n.index for n in r.loop.nodes if n.name == "concave curve" and n.strand == "carry")
    stress = _by(r, "concave curve, carry: belt edge and centre stress", "concave curve")
    lift = _by(r, "concave curve, carry: belt lift-off", "concave curve")
    assert stress.limit > lift.limit  # low tension governs the curve
    assert stress.load_case == "empty" and "running" in stress.rule
    # hand: edge height above the mean fibre height, h - z_mean = s_w sin(l) (1 - s_w / B)
    dz = H_EDGE * (1 - S_W / B)
    assert dz == pytest.approx(0.2224, abs=1e-4)
    least = min(float(c.tension_N[node]) for c in r.cases.values())
    assert stress.limit == pytest.approx(E * dz / (least / B), rel=1e-9)
    # lift-off: highest tension over the least hold-down: the belt on both sides of the curve
    # rises, so it carries no material in the empty and declines_loaded cases (62 kg/m); starting
    highest = max(max(float(r.case("iso5048", lc).tension_N[node]), float(r.case("iso5048", lc).tension_start_N[node]))
                  for lc in ("empty", "declines_loaded"))
    assert lift.limit == pytest.approx(highest / (62 * G * math.cos(math.atan(0.8 / 100))), rel=2e-3)
    assert "starting" in lift.rule
    # at the assumed 1000 m the edges buckle below E dz B / R = 60 kN
    assert "below T 60 kN" in stress.rule
    assert stress.passed and lift.passed


def test_a_change_of_grade_without_radius_is_a_kink_and_reports_the_radius_needed():
    d = sample_dict("bc101")
    del d["profile"][2]["radius_m"]
    r = run_static(design_from_dict(d), ISO)
    c = _by(r, "concave curve, carry: belt lift-off", "concave curve")
    p = d["profile"]
    change = (math.atan2(p[3]["elevation_m"] - p[2]["elevation_m"], p[3]["chainage_m"] - p[2]["chainage_m"])
              - math.atan2(p[2]["elevation_m"] - p[1]["elevation_m"], p[2]["chainage_m"] - p[1]["chainage_m"]))
    # the kink is a curve over one idler pitch: 0.019 rad at 1.2 m, about 63 m against > 300 m needed
    assert c.value == pytest.approx(d["idlers"]["carry"]["spacing_m"] / change)
    assert not c.passed and c.limit > 300 and "a kink" in c.rule and "idler pitch" in c.rule


def test_a_kink_is_a_curve_over_one_idler_pitch_small_survey_changes_pass_real_kinks_fail():
    """Lift-off at a kink: the belt spans straight between idler sets and leaves the set at the
    kink when T |change| exceeds the weight of one span, q g a: the lift-off radius rule at
    R = a / |change|. Survey points a few centimetres off a straight grade are no curves to
    design; a 5 degree change of grade without a curve is."""
    for bump_m, passes in ((0.02, True), (50 * math.tan(math.radians(5.0)), False)):
        d = worked_example_dict()
        d["profile"] = [{"chainage_m": 0, "elevation_m": 0}, {"chainage_m": 500, "elevation_m": -bump_m},
                        {"chainage_m": 1000, "elevation_m": 0}]  # concave, carry and return
        r = run_static(design_from_dict(d), ISO)
        lift = [c for c in r.design_checks if "lift-off" in c.name]
        assert lift and all("idler pitch" in c.rule for c in lift)
        assert all(c.passed == passes for c in lift), [(c.name, c.value, c.limit) for c in lift]
        a = d["idlers"]["carry"]["spacing_m"]
        change = 2 * math.atan2(bump_m, 500)
        carry = next(c for c in lift if "carry" in c.name)
        assert carry.value == pytest.approx(a / change)


def test_convex_curve_against_a_fibre_by_fibre_model():
    """Each fibre at height z runs on radius R + z: strain shift z / R. Mean tension fixed. At the
    radius the check asks for, the edge sits exactly at the edge limit."""
    t = 625.5e3 / B
    adm = 1.3 * RATED
    h, z_mean, _ = fibre_heights(B, 3, LAM, LC)
    R = curves.edge_overstress_radius_m(E, h - z_mean, t, adm)
    u, z = _fibres()
    strain = z / R
    tension = t + E * (strain - strain.mean())  # the fibres share the same total
    assert tension.mean() == pytest.approx(t, rel=1e-12)
    assert tension.max() == pytest.approx(adm, rel=1e-4)
    # hand: R = 150e6 x 0.2224 / (485.07 - 347.5) kN/m = 242.5 m
    assert R == pytest.approx(150e6 * 0.22236 / (1.3 * 2500e3 / 6.7 - 625.5e3 / 1.8), rel=1e-3)
    # centre buckling of the convex curve: at R = E z_mean / t the centre fibre is at zero
    Rc = curves.buckling_radius_m(E, z_mean, t)
    assert (t + E * (z / Rc - (z / Rc).mean()))[len(u) // 2] == pytest.approx(0.0, abs=t * 1e-3)


def test_convex_curve_check_at_bc101(bc101):
    _, r = bc101
    c = _by(r, "convex curve, carry: belt edge and centre stress")
    full = r.case("iso5048", "full")
    node = next(n.index for n in r.loop.nodes if n.strand == "carry" and n.chainage_m == 1650)
    t = float(full.tension_N[node]) / B
    h, z_mean, _ = fibre_heights(B, 3, LAM, LC)
    assert c.limit == pytest.approx(E * (h - z_mean) / (1.3 * RATED - t), rel=1e-9)
    assert c.load_case == "full" and c.passed


# -- transitions ------------------------------------------------------------------------------
@pytest.mark.parametrize("lift_fraction", [0.0, 1 / 3])
def test_transition_against_exact_fibre_paths(lift_fraction):
    """Each fibre runs straight from the pulley (height p) to its place in the trough (z) over L:
    exact path sqrt(L^2 + (z - p)^2). At the length the check asks for, the edge is at the edge
    limit (to the small-slope approximation of the formula)."""
    t, adm = 358.4e3, 1.3 * RATED
    u, z = _fibres()
    p = lift_fraction * H_EDGE
    h, z_mean, z2 = fibre_heights(B, 3, LAM, LC)
    assert z.mean() == pytest.approx(z_mean, rel=1e-3) and (z ** 2).mean() == pytest.approx(z2, rel=1e-3)
    m2 = transitions.mean_square_rise_m2(z_mean, z2, p)
    L = transitions.transition_edge_m(E, h, m2, p, t, adm)
    strain = np.sqrt(L ** 2 + (z - p) ** 2) / L - 1.0
    tension = t + E * (strain - strain.mean())
    assert tension.max() == pytest.approx(adm, rel=2e-3)
    if p == 0.0:  # with the pulley lifted 1/3 the centre hardly shortens: no buckling length to test
        Lc = transitions.transition_centre_m(E, m2, p, 80e3)
        strain = np.sqrt(Lc ** 2 + (z - p) ** 2) / Lc - 1.0
        assert (80e3 + E * (strain - strain.mean()))[len(u) // 2] == pytest.approx(0.0, abs=80e3 * 5e-3)


def test_a_lifted_pulley_shortens_the_transition_and_bc101_head_by_hand(bc101):
    _, r = bc101
    head = _by(r, "troughing transition, head")
    T = r.case("iso5048", "full").tension_N[next(n.index for n in r.loop.nodes if n.name == "drive 1 in")]
    # hand: m2 = 2 s_w^3 sin^2 / (3 B) = 0.02198 m^2; L = sqrt(E (h^2 - m2) / (2 (t_adm - t)))
    m2 = 2 * S_W ** 3 * math.sin(LAM) ** 2 / (3 * B)
    L = math.sqrt(E * (H_EDGE ** 2 - m2) / (2 * (1.3 * RATED - T / B)))
    assert head.limit == pytest.approx(L, rel=1e-9)
    assert L == pytest.approx(7.2, abs=0.1)  # (the take-up sized for running, starting and stopping)
    lifted = float(head.rule.split("; ")[1].split(" m")[0])
    assert lifted < head.limit
    assert head.value == 9 and head.passed


def test_transition_not_given_is_said_not_passed():
    d = sample_dict("bc101")
    del d["pulleys"][0]["transition_m"]
    checks, notes = (lambda r: (r.design_checks, r.warnings))(run_static(design_from_dict(d), ISO))
    assert not any(c.name == "troughing transition, head" for c in checks)
    assert any(n.startswith("pulleys[0].transition_m") and "needs >=" in n for n in notes)


# -- pulleys ----------------------------------------------------------------------------------
def test_pulley_diameters_by_group_and_utilisation(bc101):
    # DIN 22101 step rule by hand: c_Tr 145 x 6 mm = 870 mm -> 1000 mm (series); group B one
    # step down (800), utilisation <= 30 % two more (630, 500)
    assert pulleys.min_pulley_diameter_m(0.006, 145, "A", 0.96) == 1.0
    assert pulleys.min_pulley_diameter_m(0.006, 145, "B", 0.22) == 0.5
    assert pulleys.min_pulley_diameter_m(0.006, 145, "C", 0.7) == 0.63
    _, r = bc101
    c = _by(r, "pulley diameter", "drive 1")
    T1 = r.case("iso5048", "full").T1_N
    assert f"{T1 / (2500e3 * 1.8 / 6.7) * 100:.0f} %" in c.rule
    assert c.limit == 1000 and c.value == 1600 and c.passed
    small = sample_dict("bc101")
    small["pulleys"][0]["diameter_mm"] = 800
    r2 = run_static(design_from_dict(small), ISO)
    assert not _by(r2, "pulley diameter", "drive 1").passed


# -- idler rolls ------------------------------------------------------------------------------
def test_idler_roll_load_conserves_the_set_load_and_life_by_hand(bc101):
    d, r = bc101
    c = _by(r, "idler roll load, carry")
    # the rolls' vertical shares add up to the set's load (q_B + q_G) g a
    from conveyor_calc.static.resistances.indentation import TroughGeometry, idler_roll_loads
    qG = 10700 / 3.6 / 5.75
    loads = idler_roll_loads(TroughGeometry(B, 3, LAM, math.radians(20), LC), 62.0, qG, 1.5).normal_loads_N
    assert loads[0] + (loads[1] + loads[2]) * math.cos(LAM) == pytest.approx((62 + qG) * G * 1.5, rel=1e-9)
    assert c.value * 1e3 == pytest.approx(max(loads), rel=1e-9)
    # ISO 281: L10h = 1e6 (C / P)^3 / (60 n), C = 42.3 kN, P = half the roll load, n = 60 v / (pi D)
    life = _by(r, "idler bearing life L10, carry")
    n = 60 * 5.75 / (math.pi * 0.194)
    assert life.value == pytest.approx(1e6 * (42.3e3 / (0.5 * max(loads))) ** 3 / (60 * n), rel=1e-9)
    # the CEMA rating basis: 30,000 h at 500 r/min is 900 Mrev, so the default rating is 2 C / 900^(1/3)
    assert c.limit == pytest.approx(2 * 42.3 / 900 ** (1 / 3), rel=1e-9)


def test_convex_curve_and_misalignment_add_to_the_idler_load(bc101):
    # CEMA IML in its own units, D = 1/4 in, T = 10,000 lbf, S_i = 4 ft: D T / (6 S_i) = 104.17 lbf
    assert idler_rolls.misalignment_load_N(10000 * 4.44822, 0.25 * 0.0254, 4 * 0.3048) == pytest.approx(
        0.25 * 10000 / 24 * 4.44822, rel=1e-9)
    _, r = bc101
    plain, curve = _by(r, "idler roll load, carry"), _by(r, "idler roll load, carry at the convex curve")
    T = max(float(c.tension_N[next(n.index for n in r.loop.nodes if n.strand == "carry" and n.chainage_m == 1650)])
            for c in r.cases.values())
    extra = T * 1.5 / 1000  # T a / R on the set
    # the centre roll takes the belt-width share of it
    assert curve.value - plain.value == pytest.approx(extra / 1e3 * LC / B * 1.0, rel=0.02)


# -- run-back and brakes ----------------------------------------------------------------------
def test_runback_holding_force_by_hand(bc101):
    """inclines_loaded: material on the carry from 450 m (-5 m) to the head (51 m)."""
    d, r = bc101
    c = _by(r, "run-back: holding force")
    qG = 10700 / 3.6 / 5.75
    lift = qG * G * 56.0
    L_c = L_r = 1820.0
    drag = 0.012 * G * (66 / 1.5 * L_c + 58 / 3.0 * L_r + 62 * (L_c + L_r) + qG * (1820 - 450))
    assert c.limit * 1e3 == pytest.approx(lift - drag, rel=3e-3)
    # four 2.7 kNm brakes through i = 1490 r/min / (5.75 / 0.8 rad/s) on a 1.6 m pulley
    i = 1490 * 2 * math.pi / 60 / (5.75 / 0.8)
    assert c.value * 1e3 == pytest.approx(4 * 2700 * i / 0.8, rel=1e-9)
    assert c.load_case == "inclines_loaded" and c.passed


def test_holdback_torque_replaces_the_brakes():
    d = sample_dict("bc101")
    d["drives"][0]["holdback_torque_kNm"] = 100.0  # 125 kN at a 1.6 m pulley: too little
    r = run_static(design_from_dict(d), ISO)
    c = _by(r, "run-back: holding force")
    assert c.value == pytest.approx(100 / 0.8) and not c.passed and "holdbacks" in c.rule


def test_falling_conveyor_brakes_by_hand():
    assert runback.braking_force_N(-50e3, 200e3, 4.0, 20.0) == pytest.approx(50e3 + 200e3 * 16 / 40)
    r = run_static(design_from_dict(sample_dict("downhill_regenerative")), ISO)
    c = _by(r, "falling conveyor: brake force")
    assert c.limit > 0 and c.load_case == "full"
    # a longer stopping distance needs less brake, down to the overhauling force itself
    d = sample_dict("downhill_regenerative")
    d["design"]["stopping_distance_m"] = 1e6
    far = _by(run_static(design_from_dict(d), ISO), "falling conveyor: brake force")
    assert far.limit < c.limit


# -- motor starting ---------------------------------------------------------------------------
def test_motor_starting_by_hand(bc101):
    _, r = bc101
    c = _by(r, "motor starting force")
    # 4 motors x 1.5 x rated torque at the belt, P eta / v
    assert c.value * 1e3 == pytest.approx(4 * 1.5 * 1350e3 * 0.95 / 5.75, rel=1e-12)
    assert c.limit * 1e3 == pytest.approx(max(x.effective_tension_start_N for x in r.cases.values()), rel=1e-12)
    d = sample_dict("bc101")
    for dr in d["drives"]:
        dr["torque_limit"] = 0.8  # 714 kN < 770 kN
    assert not _by(run_static(design_from_dict(d), ISO), "motor starting force").passed
    # Kloss at standstill: s_N = 1/150, s_b = s_N (2.5 + sqrt(5.25)), T(1) = 5 / (1/s_b + s_b)
    s_b = (1 / 150) * (2.5 + math.sqrt(5.25))
    assert motor_start.kloss_standstill_ratio(1490, 2.5) == pytest.approx(5 / (1 / s_b + s_b), rel=1e-12)


# -- take-up stroke ---------------------------------------------------------------------------
def test_takeup_stroke_limits_and_hand_value(bc101):
    # a belt at the stopped tension everywhere stretches nothing: only the permanent part, halved
    T = np.full(3, 50e3)
    assert takeup_stroke.elastic_stretch_m(T, np.array([10.0, 20.0]), np.array([0, 1]), np.array([1, 2]), 50e3,
                                           1e8) == 0.0
    d, r = bc101
    c = _by(r, "take-up stroke")
    # hand: the start state's stretch against the take-up level, trapezoid over the loop
    st = r.case("iso5048", "full")
    segs = r.loop.segments
    dl = sum((0.5 * (st.tension_start_N[s.start] + st.tension_start_N[s.end]) - 0.5 * st.takeup_force_N) * s.length_m
             for s in segs) / (150e6 * 1.8)
    assert c.limit == pytest.approx(0.5 * (dl + 0.001 * r.loop.belt_length_m), rel=1e-9)
    short = sample_dict("bc101")
    short["takeup"]["travel_m"] = 2.0
    assert not _by(run_static(design_from_dict(short), ISO), "take-up stroke").passed


def test_assumed_defaults_are_said(bc101):
    _, r = bc101
    _, notes = evaluate_design_checks(bc101[0], r.loop, r.cases, "iso5048")
    for field in ("standard.f_min", "belt.carcass_mm", "idlers.carry.roll_rating_kN",
                  "belt.permanent_elongation_percent", "drives.holdback_torque_kNm"):
        assert any(n.startswith(field) for n in notes)
        assert any(w.startswith(field) for w in r.warnings)


def test_dol_start_uses_the_motor_curve_the_design_has():
    d = sample_dict("bc101")
    for dr in d["drives"]:
        dr["control"] = "dol"
    design = design_from_dict(d)
    r = run_static(design, ISO)
    c = _by(r, "motor starting force")
    drive = design.drives[0]
    if hasattr(drive, "pull_up_torque"):  # the dynamics' DOL curve: least of locked-rotor and pull-up torque
        ratio = min(drive.locked_rotor_torque, drive.pull_up_torque)
    else:  # Kloss at standstill, by hand: s_N = 1/150, s_b = s_N (2.5 + sqrt(5.25)), T(1) = 5 / (1/s_b + s_b)
        s_b = (1 / 150) * (2.5 + math.sqrt(5.25))
        ratio = 5 / (1 / s_b + s_b)
        assert any(w.startswith("drives[0].control") for w in r.warnings)
    assert c.value * 1e3 == pytest.approx(4 * ratio * 1350e3 * 0.95 / 5.75, rel=1e-9)
    assert c.passed == (c.value >= c.limit)


# -- any design: the checks run and are well formed -----------------------


@settings(max_examples=25, deadline=None)
@given(rolls=st.sampled_from([1, 2, 3]), trough=st.floats(10, 45), ret_rolls=st.sampled_from([1, 2]),
       dip=st.floats(-30, 30), rise=st.floats(-40, 60), radius=st.one_of(st.none(), st.floats(50, 5000)),
       capacity=st.floats(0, 3000), dol=st.booleans(), fixed=st.booleans())
def test_design_checks_run_on_any_conveyor(rolls, trough, ret_rolls, dip, rise, radius, capacity, dol, fixed):
    d = worked_example_dict()
    d["idlers"]["carry"].update(rolls=rolls, trough_angle_deg=0 if rolls == 1 else trough)
    d["idlers"]["return"].update(rolls=ret_rolls, trough_angle_deg=0 if ret_rolls == 1 else 10)
    d["profile"] = [{"chainage_m": 0, "elevation_m": 0}, {"chainage_m": 400, "elevation_m": dip},
                    {"chainage_m": 1000, "elevation_m": rise}]
    if radius is not None:
        d["profile"][1]["radius_m"] = radius
    d["material"]["capacity_t_h"] = capacity
    d["drives"][0]["motor_power_kW"] = 5000
    if dol:
        d["drives"][0]["control"] = "dol"
    if fixed:
        d["takeup"]["type"] = "fixed"
    d["takeup"]["travel_m"] = 3.0
    d["pulleys"][0]["transition_m"] = 3.0
    d["pulleys"][-1]["transition_m"] = 3.0
    r = run_static(design_from_dict(d), ISO)
    assert r.design_checks
    for c in r.design_checks:
        assert isinstance(c.passed, bool) and c.location and c.load_case in r.load_cases
        assert not math.isnan(c.value) and not math.isnan(c.limit)
        if "curve" in c.name and "idler" not in c.name and radius is None:
            assert "kink" in c.rule and c.value > 0  # a curve over one idler pitch
    grade_change = abs(math.atan2(rise - dip, 600) - math.atan2(dip, 400)) > 1e-6
    assert any("lift-off" in c.name for c in r.design_checks) == (grade_change and
                                                                 math.atan2(rise - dip, 600) > math.atan2(dip, 400))
    names = {c.name for c in r.design_checks}
    assert ("troughing transition, head" in names) == (rolls != 1)
    assert "motor starting force" in names and "take-up stroke" in names and "pulley diameter" in names


# -- the concave curve in a transient: the seed paper's braking finding -----------------------------
class _Envelope:
    """A stand-in scenario: a tension envelope along the carry strand of BC101."""

    def __init__(self, chainage, t_min_kN, t_max_kN, load_case="full"):
        import pandas as pd
        self.name, self.load_case, self.method = "synthetic", load_case, "iso5048"
        self._frame = pd.DataFrame({"chainage_m": chainage, "strand": ["carry"] * len(chainage),
                                    "min_tension_kN": t_min_kN, "max_tension_kN": t_max_kN})

    def envelope_frame(self):
        return self._frame


def test_transient_concave_check_against_a_synthetic_envelope(bc101):
    d, _ = bc101
    x = np.arange(0.0, 1820.0, 5.0)
    low = np.where(np.abs(x - 650) < 10, 50.0, 150.0)  # 50 kN within 10 m of the curve at 650 m
    checks = curves.transient_curve_checks(d, _Envelope(x, low, np.full_like(x, 400.0)))
    edge = {c.location: c for c in checks if "edge buckling" in c.name}
    slack = 150e6 * 0.2224 * 1.8 / 1000 / 1e3  # E (h - z_mean) B / R, kN
    at650 = edge["chainage 650 m, carry"]
    assert at650.limit == pytest.approx(slack, rel=2e-3) and at650.value == 50.0 and not at650.passed
    assert edge["concave curve (chainage 550 m, carry)"].passed  # 150 kN there
    assert all(c.scenario == "synthetic" for c in checks)
    lift = next(c for c in checks if "lift-off" in c.name and c.location.startswith("chainage 650"))
    # loaded carry strand (full): R q g cos(delta) = 1000 x (62 + 516.9) x 9.81 x cos(atan 0.0525)
    assert lift.limit * 1e3 == pytest.approx(1000 * (62 + 10700 / 3.6 / 5.75) * G * math.cos(math.atan(0.0525)),
                                             rel=1e-6)


def test_a_kink_is_checked_in_a_transient_as_a_curve_over_one_idler_pitch():
    """BC101 with the curve at 550 m built as a kink: its transient checks take R = a / change
    (a 1.2 m pitch over 0.019 rad: about 63 m), the edges go slack below E (h - z_mean) B / R."""
    dd = sample_dict("bc101")
    del dd["profile"][2]["radius_m"]
    d = design_from_dict(dd)
    x = np.arange(0.0, 1820.0, 5.0)
    checks = curves.transient_curve_checks(d, _Envelope(x, np.full_like(x, 150.0), np.full_like(x, 400.0)))
    at = [c for c in checks if c.location.startswith("concave curve (chainage 550")]
    assert {c.name for c in at} == {"concave curve, carry: least transient tension (edge buckling)",
                                    "concave curve, carry: largest transient tension (lift-off)"}
    p = dd["profile"]
    change = math.atan2(p[3]["elevation_m"] - p[2]["elevation_m"], 100) - math.atan2(p[2]["elevation_m"] -
                                                                                    p[1]["elevation_m"], 100)
    R = dd["idlers"]["carry"]["spacing_m"] / change
    edge = next(c for c in at if "edge buckling" in c.name)
    assert edge.limit == pytest.approx(150e6 * H_EDGE * (1 - S_W / B) * B / R / 1e3, rel=1e-9)
    assert "a kink" in edge.rule and edge.passed == (150.0 >= edge.limit)


def test_braking_bc101_lets_the_concave_curve_edges_go_slack_as_the_paper_finds(bc101):
    """Beavers, Morrison & Rea: during braking a period of low tension at BC101's concave curve.
    The braking scenario's least tension along the curve's end at 650 m falls to less than half
    the static tension there; the check holds it against the 60 kN below which the assumed
    1000 m radius lets the edges go slack, while the static checks pass."""
    from conveyor_calc.dynamics.scenarios import simulate_scenario
    d, r = bc101
    res = simulate_scenario(d, r, next(s for s in d.scenarios if s.name == "braking"))
    checks = {c.location: c for c in curves.transient_curve_checks(d, res) if "edge buckling" in c.name
              and c.location.endswith("carry")}
    env = res.envelope_frame()
    # the curve at 650 m reaches R x change of grade / 2 either side: by hand 12.7 m
    reach = 0.5 * 1000 * (math.atan(52.5 / 1000) - math.atan(2.7 / 100))
    assert reach == pytest.approx(12.73, abs=0.01)
    near = env[(env.strand == "carry") & ((env.chainage_m - 650).abs() <= reach)]
    at650 = checks["chainage 650 m, carry"]
    assert at650.value == pytest.approx(near.min_tension_kN.min())
    assert at650.value < 0.5 * near.static_tension_kN.min()  # low tension: far below the static tension there
    assert at650.limit == pytest.approx(150e6 * H_EDGE * (1 - S_W / B) * B / 1000 / 1e3, rel=1e-9)  # 60 kN
    assert at650.passed == (at650.value >= at650.limit)
    assert all(c.passed for c in r.design_checks if c.name.startswith("concave"))


def test_default_roll_rating_reproduces_the_published_cema_c_rating():
    """CEMA C troughing idlers (6204 ball bearings) are rated 900 lbf per set for belts up to
    30 in, on L10 = 30,000 h at 500 r/min with 70 % of the set load on the centre roll (CEMA 502
    table as published in "Calculating Idler L10 Life"): 630 lbf on the centre roll. The
    default rating of a roll with 6204 bearings (C = 13.5 kN, SKF) must be that load."""
    lbf = 4.44822
    assert idler_rolls.cema_basis_rating_N(13.5e3) / lbf == pytest.approx(0.70 * 900, rel=0.01)


def test_iso281_life_against_a_published_example():
    # a published L10 example (vastcalc bearing-load page): ball bearing, C = 5,000 lb, P = 1,000 lb:
    # L10 = 125 million revolutions, "about 1,190 hours" at 1,750 r/min
    assert idler_rolls.bearing_life_h(5000.0, 1000.0, 1750.0) == pytest.approx(1190, abs=1)


def test_transient_convex_edge_against_the_starting_limit(bc101):
    d, _ = bc101
    x = np.arange(0.0, 1820.0, 5.0)
    high = np.where(np.abs(x - 1650) < 10, 1300.0, 400.0)
    c = next(c for c in curves.transient_curve_checks(d, _Envelope(x, np.full_like(x, 150.0), high))
             if c.name.startswith("convex curve, carry"))
    # hand: (1.3 x 2500 kN/m / (2/3 x 6.7) - E (h - z_mean) / R) x B
    dz = H_EDGE * (1 - S_W / B)
    assert c.limit * 1e3 == pytest.approx((1.3 * 2500e3 / (2 / 3 * 6.7) - E * dz / 1000) * B, rel=1e-9)
    assert c.value == 1300.0 and not c.passed


def test_a_convex_kink_loads_one_idler_set_with_the_whole_deflection():
    d = sample_dict("bc101")
    del d["profile"][4]["radius_m"]  # the convex change of grade at 1650 m
    r = run_static(design_from_dict(d), ISO)
    plain, kink = _by(r, "idler roll load, carry"), _by(r, "idler roll load, carry at the convex curve")
    node = next(n.index for n in r.loop.nodes if n.strand == "carry" and n.chainage_m == 1650)
    T = max(float(c.tension_N[node]) for c in r.cases.values())
    change = math.atan(52.5 / 1000)  # from +5.25 % to level
    # T x change on the set, the centre roll's share by belt width (l_c / B)
    assert kink.value - plain.value == pytest.approx(T * change * LC / B / 1e3, rel=0.02)
    assert not kink.passed  # 626 kN x 0.052 rad = 33 kN on one set


def test_transient_transition_checks_hold_the_envelope_to_the_static_formulas(bc101):
    """Over each given transition the largest transient tension against the edge limit with
    the starting safety factor and the least against the centre going slack, by the formulas
    of ISO 5293's geometry written out here; a peak that needs more than the head's length
    fails, a trough at the tail that slackens the centre fails."""
    d, _ = bc101
    head, tail = d.pulleys[0], d.pulleys[-1]
    assert head.transition_m and tail.transition_m
    x = np.arange(0.0, 1820.0 + 1e-9, 5.0)
    high = np.where(x > 1820.0 - head.transition_m, 1100.0, 400.0)   # a peak at the head
    low = np.where(x < tail.transition_m, 5.0, 150.0)                # a trough at the tail
    checks = {c.location: c for c in transitions.transient_transition_checks(d, _Envelope(x, low, high))}
    m2 = 2 * S_W ** 3 * math.sin(LAM) ** 2 / (3 * B)
    adm = 1.3 * 2500e3 / (2 / 3 * 6.7)  # edge limit x rating / starting safety factor, N/m
    L_edge = math.sqrt(E * (H_EDGE ** 2 - m2) / (2 * (adm - 1100e3 / B)))
    c = checks[head.name]
    assert c.limit == pytest.approx(L_edge, rel=1e-9) and c.passed == (head.transition_m >= L_edge)
    L_centre = math.sqrt(E * m2 / (2 * 5e3 / B))
    c = checks[tail.name]
    assert c.limit == pytest.approx(L_centre, rel=1e-9) and not c.passed
    assert all(c.scenario == "synthetic" and c.name.endswith("transient") for c in checks.values())
