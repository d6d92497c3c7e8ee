"""ISO 5048 static design against numbers the project did not produce.

Reference: physics notes section 2, the worked example after Lodewijks (1996) chapter 8:
F_U = 35.55 kN; take-up force 2 x 1.2 x F_U / (3 - 1) = 42.66 kN.
"""

import math

import pytest

from conveyor_calc.model.build import design_from_dict
from conveyor_calc.static.run import run_static


def test_effective_tension_matches_worked_example(worked_example):
    r = run_static(design_from_dict(worked_example))
    c = r.case("iso5048", "full")
    assert c.effective_tension_N / 1e3 == pytest.approx(35.55, rel=2e-3)


def test_takeup_force_matches_worked_example(worked_example):
    r = run_static(design_from_dict(worked_example))
    c = r.case("iso5048", "full")
    # the least force is the worked example's 42.66 kN (starting governs) ...
    assert c.takeup_force_required_N / 1e3 == pytest.approx(42.66, rel=2e-3)
    # ... and the sized take-up is that rounded up to the next 0.5 kN (static.run, practical step)
    assert c.takeup_force_N == 43000.0
    # T2 = F / 2 behind the drive, so the starting margin is (F / 2)(3 - 1) / (1.2 F_U) = F / (1.2 F_U)
    # (less the take-up pulley's own inertia, 0.8 x 750 kg x a, about 0.05 %)
    F_U = 0.018 * 9.81 * 1000 * (14.87 + 7.72 + 2 * 14.28 + 694.44 / 5.2) * 1.09
    assert c.slip_margin_start == pytest.approx(43000.0 / (1.2 * F_U), rel=1e-3)
    assert c.slip_margin_start > 1.0
    assert c.slip_margin == pytest.approx(43000.0 / F_U, rel=1e-9)


def test_sized_takeup_passes_its_own_checks(worked_example):
    """Defect 8 of issue 10: the sized take-up used to stop within 1 N of the limit, so
    "drive slip, starting" read 1.000 and could fail; now every slip and take-up check
    passes strictly (no tolerance) on the sized design."""
    for f in (0.012, 0.018, 0.025):
        worked_example["standard"]["f"] = f
        r = run_static(design_from_dict(worked_example), ("iso5048",))
        for c in r.cases.values():
            by = {ch.name: ch for ch in c.checks}
            assert by["drive slip, starting"].value >= 1.0 and by["drive slip, starting"].passed
            assert by["drive slip, running"].passed
            assert c.takeup_force_N >= c.takeup_force_required_N + 2.0


def test_hand_calculation_of_the_tensions(worked_example):
    """T2 = takeup / 2 behind the drive; T1 = T2 + F_U; power = F_U v / eta."""
    r = run_static(design_from_dict(worked_example))
    c = r.case("iso5048", "full")
    F_U = 0.018 * 9.81 * 1000 * (14.87 + 7.72 + 2 * 14.28 + 694.44 / 5.2) * 1.09
    assert c.effective_tension_N == pytest.approx(F_U, rel=1e-9)
    assert c.T2_N == pytest.approx(c.takeup_force_N / 2, rel=1e-9)
    assert c.T1_N == pytest.approx(c.T2_N + F_U, rel=1e-9)
    assert c.motor_power_W == pytest.approx(F_U * 5.2 / 0.95, rel=1e-9)
    assert c.belt_safety_factor == pytest.approx(1000e3 * 1.0 / c.T1_N, rel=1e-9)


def test_sag_limit_governs_when_tight(worked_example):
    """A 0.5 % sag limit needs T_min = a (q_B + q_G) g / (8 x 0.005) on the carry strand."""
    worked_example["design"]["sag_limit_percent"] = 0.5
    r = run_static(design_from_dict(worked_example))
    c = r.case("iso5048", "full")
    q = 14.28 + 694.44 / 5.2
    need = 1.5 * q * 9.81 / (8 * 0.005)
    assert c.sag_min_tension_carry_N == pytest.approx(need, rel=1e-9)
    # the sized take-up is rounded up to the next 1 kN above 100 kN: the least carry tension
    # of the governing state (running, starting or, by default, stopping) is at most half a
    # step above the limit
    carry = [n.index for n in r.loop.nodes if n.strand == "carry"]
    least = min(float(T[carry].min()) for T in (c.tension_N, c.tension_start_N, c.tension_stop_N))
    assert need - 1.0 <= least <= need + 500.0
    assert c.sag_min_tension_return_N == pytest.approx(2.5 * 14.28 * 9.81 / (8 * 0.005), rel=1e-9)


def test_lift_of_an_inclined_conveyor(worked_example):
    """F_St = q_G H g; the belt's own lift cancels round the loop."""
    worked_example["profile"][1]["elevation_m"] = 50.0
    r = run_static(design_from_dict(worked_example))
    c = r.case("iso5048", "full")
    assert c.lift_resistance_N == pytest.approx(694.44 / 5.2 * 50 * 9.81, rel=1e-9)
    assert r.case("iso5048", "empty").lift_resistance_N == pytest.approx(0.0, abs=1e-6)


def test_euler_eytelwein_running_slip(worked_example):
    """With the take-up force given, the running slip margin is T2 (e^(mu theta) - 1) / F_U."""
    worked_example["takeup"]["force_kN"] = 60.0
    r = run_static(design_from_dict(worked_example))
    c = r.case("iso5048", "full")
    assert c.T2_N == pytest.approx(30e3, rel=1e-9)
    assert c.slip_margin == pytest.approx(30e3 * (3.0 - 1.0) / c.effective_tension_N, rel=1e-6)
    tight_over_slack = c.T1_N / c.T2_N
    assert (tight_over_slack <= math.exp(worked_example["drives"][0]["lagging_friction"] * math.pi)) == (
        c.slip_margin >= 1)
