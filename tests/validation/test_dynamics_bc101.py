"""The paper's case (BC101 braking) and the model's own physics on the real loop.

References: the paper (Beavers, Morrison & Rea, "Case Study"): during braking the peak
transient tail tension is more than twice the static one, a period of low tension appears
at the concave curve of the carry strand, and flywheels on the drives reduce it; Harrison's
wave speed c = sqrt(EA / m') (the paper's eq. 9) predicts when the front reaches the tail.
The "hold" run must stay at the static tensions (the static solution is an equilibrium of
the lumped model), and the energy balance must close.
"""

import dataclasses

import numpy as np
import pytest

from conveyor_calc.model import Scenario
from conveyor_calc.model.build import design_from_dict
from conveyor_calc.dynamics.scenarios import simulate_scenario
from conveyor_calc.static.run import run_static
from tests.conftest import sample_dict

METHODS = ("iso5048", "analytical")


@pytest.fixture(scope="module")
def bc101():
    d = design_from_dict(sample_dict("bc101"))
    return d, run_static(d, METHODS)


@pytest.fixture(scope="module")
def braking(bc101):
    d, r = bc101
    return simulate_scenario(d, r, Scenario(name="braking", kind="brake", load="full", duration_s=20.0))


def test_hold_stays_at_the_static_tensions(bc101):
    d, r = bc101
    res = simulate_scenario(d, r, Scenario(name="hold", kind="hold", load="full", duration_s=8.0))
    static = res.mesh.static_tension_N
    assert np.max(np.abs(res.element_T_max_N - static) / static) < 0.01
    assert np.max(np.abs(res.element_T_min_N - static) / static) < 0.01
    v = res.station_velocity_m_s["tail"]
    assert np.max(np.abs(v - d.belt.speed_m_s)) < 0.01 * d.belt.speed_m_s


def test_peak_tail_tension_more_than_twice_static(braking):
    T = braking.station_tension_N["tail"]
    assert T.max() > 2.0 * T[0]


def test_low_tension_at_the_concave_curve(braking):
    for st in ("concave carry 550 m", "concave carry 650 m"):
        T = braking.station_tension_N[st]
        assert T.min() < 0.6 * T[0], st


def test_belt_stops_and_energy_balances(braking):
    assert braking.event_time_s is not None and 2.0 < braking.event_time_s < 20.0
    assert braking.energy_error < 0.01


def test_wave_front_reaches_the_tail_when_the_wave_speed_says(bc101):
    """A lightly damped belt (Kelvin-Voigt lets high frequencies run ahead of c, so the
    default damping blurs the onset): the drive trip's front leaves the drive pulleys at
    t = 0, runs down the return strand (the winch is locked) and reaches the tail at
    distance / sqrt(EA / m')."""
    d, r = bc101
    # loss factor 0.01 at 1 Hz: eta = 1.6 ms, little enough that the front stays sharp
    d = dataclasses.replace(d, belt=dataclasses.replace(d.belt, loss_factor=0.01),
                            dynamics=dataclasses.replace(d.dynamics, damping_frequency_Hz=1.0))
    # (empty: on the loaded belt the load's back edge leaves the loading point beside the tail
    # at the trip, and the span unloading there changes the tail's tension before the front
    # arrives -- material on the move, tested in test_material_on_the_move.py)
    res = simulate_scenario(d, r, Scenario(name="b", kind="brake", load="empty", duration_s=2.0),
                            output_interval_s=0.005)
    m = res.mesh
    tail, drive2 = m.stations["tail"], m.stations["drive 2"]
    distance = (m.chain_s_m[-1] - m.chain_s_m[drive2]) + (m.chain_s_m[tail] - m.chain_s_m[0])
    predicted = distance / res.wave_speed_m_s["return"]
    T = res.station_tension_N["tail"]
    arrival = res.time_s[np.nonzero(np.abs(T - T[0]) > 0.02 * T[0])[0][0]]
    assert arrival == pytest.approx(predicted, rel=0.05)


def test_flywheels_raise_the_least_carry_tension(bc101, braking):
    d, _ = bc101
    d_fw = dataclasses.replace(d, drives=tuple(dataclasses.replace(x, flywheel_inertia_kg_m2=300.0) for x in d.drives))
    r_fw = run_static(d_fw, METHODS)
    fw = simulate_scenario(d_fw, r_fw, Scenario(name="braking", kind="brake", load="full", duration_s=20.0))

    def least_carry(res):
        env = res.envelope_frame()
        return env[env.strand == "carry"].min_tension_kN.min()

    assert least_carry(fw) > 1.2 * least_carry(braking)
    assert fw.drive_stop_time_s > braking.drive_stop_time_s  # more inertia, longer stop


def test_mesh_and_time_step_convergence(bc101):
    """Halving the element length (and so the time step) changes the peak tensions at the
    stations by less than 2 %."""
    d, r = bc101
    sc = Scenario(name="b", kind="brake", load="full", duration_s=6.0)
    coarse = simulate_scenario(d, r, sc, element_length_m=10.0)
    fine = simulate_scenario(d, r, sc, element_length_m=5.0)
    for st in ("tail", "drive 1", "take-up"):
        a, b = coarse.station_tension_N[st].max(), fine.station_tension_N[st].max()
        assert abs(a / b - 1) < 0.02, (st, a, b)
