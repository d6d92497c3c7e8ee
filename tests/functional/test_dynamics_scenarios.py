"""Scenario-level behaviour of the dynamics (issue 12): every sample runs its scenarios (a
tail drive included), the speed loop of a light drive is stable, DOL and fluid-coupling
starts reach speed, the take-up mass, the checks carry scenario and location and feed the
verdict, a start that cannot reach speed fails a check, a progress callback can cancel.

References written out here: the take-up mass by hand; the fixed-fixed string frequency
c / (2 L); the empty strand's wave speed sqrt(EA / m')."""

from __future__ import annotations

import dataclasses
import math
import types

import numpy as np
import pytest

from conveyor_calc.dynamics import TensionTable
from conveyor_calc.dynamics.scenarios import (dominant_frequency_Hz, run_scenarios, simulate_scenario,
                                              summarise, takeup_mass_kg)
from conveyor_calc.model import Scenario
from conveyor_calc.model.build import design_from_dict
from conveyor_calc.static.run import run_static
from conveyor_calc.verdict import verdict
from tests.conftest import SAMPLES, sample_dict


@pytest.fixture(scope="module")
def short():
    d = design_from_dict(sample_dict("short_horizontal"))
    return d, run_static(d, ("iso5048",))


@pytest.mark.parametrize("name", sorted(p.stem for p in SAMPLES.glob("*.toml")))
def test_every_sample_has_a_scenario_that_runs(name):
    d = design_from_dict(sample_dict(name))
    assert d.scenarios, f"{name} has no [[scenarios]]"
    r = run_static(d, (d.criteria.governing_method,))
    sc = dataclasses.replace(d.scenarios[0], duration_s=min(d.scenarios[0].duration_s, 4.0))
    res = simulate_scenario(d, r, sc)
    assert np.all(np.isfinite(res.element_T_max_N))
    assert res.method == d.criteria.governing_method  # the governing method starts the dynamics
    for dp in res.mesh.drives:  # every drive pulley is a station (tail drives too)
        assert dp.name in res.station_tension_N


def test_takeup_counterweight_mass_from_the_force():
    data = sample_dict("short_horizontal")
    data["takeup"] = {"type": "gravity", "pulley": "tail", "force_kN": 100.0, "reeving": 2.0,
                      "carriage_mass_kg": 500.0}
    data["pulleys"][2]["mass_kg"] = 1000.0
    d = design_from_dict(data)
    # M = 100e3 / (9.81 x 2) = 5096.8 kg, moving twice as far: 4 x 5096.8 = 20387.4 kg
    assert takeup_mass_kg(d, 100e3) == pytest.approx(20387.36 + 500.0 + 1000.0, rel=1e-5)


def test_a_drive_at_one_percent_of_the_loop_mass_keeps_a_stable_speed_loop(short):
    d, _ = short
    probe = simulate_scenario(d, run_static(d, ("iso5048",)), Scenario(name="h", kind="hold", duration_s=1.0))
    dp = probe.mesh.drives[0]
    rest = float(probe.mesh.mass_kg.sum()) - dp.reflected_mass_kg   # the loop without the drive
    r = dp.radius_m
    J = 0.01 / 0.99 * rest * r ** 2 / dp.ratio ** 2   # reflected J i^2 / r^2 = 1 % of the whole loop
    pul = [dataclasses.replace(p, inertia_kg_m2=0.0) if p.name == dp.name else p for p in d.pulleys]
    d1 = dataclasses.replace(d, pulleys=tuple(pul),
                             drives=tuple(dataclasses.replace(x, motor_inertia_kg_m2=J) for x in d.drives))
    s1 = run_static(d1, ("iso5048",))
    res = simulate_scenario(d1, s1, Scenario(name="start", kind="start", duration_s=20.0, ramp_s=10.0))
    assert res.mesh.drives[0].reflected_mass_kg == pytest.approx(0.01 * res.mesh.mass_kg.sum(), rel=0.02)
    F = res.drive_force_N[dp.name]
    steady = res.time_s > 14.0
    rated = res.mesh.drives[0].rated_force_N
    # no flipping between the limits: the running force is steady to 5 % of the rated force
    assert np.ptp(F[steady]) < 0.05 * rated
    assert np.max(np.abs(F)) < 0.99 * d1.drives[0].torque_limit * rated
    assert res.event_time_s is not None


@pytest.mark.parametrize("control", ["dol", "fluid_coupling"])
def test_dol_and_fluid_coupling_starts_reach_speed(short, control):
    d, r = short
    d1 = dataclasses.replace(d, drives=tuple(dataclasses.replace(x, control=control) for x in d.drives))
    res = simulate_scenario(d1, r, Scenario(name="s", kind="start", duration_s=15.0))
    assert res.event_time_s is not None
    passed = {c.name: c.passed for c in res.checks}
    assert passed["belt reaches its speed"]
    dp = res.mesh.drives[0]
    torque_rated = sum(x.count * x.motor_power_W / (x.motor_speed_rpm * 2 * math.pi / 60) for x in d1.drives)
    peak = float(np.max(np.abs(res.drive_torque_Nm[dp.name])))
    if control == "fluid_coupling":  # the coupling limits the torque to its stall torque (+ dynamics)
        assert peak < 1.3 * d1.drives[0].torque_limit * torque_rated
    assert any("assumed" in w for w in res.warnings)


def test_a_start_that_cannot_reach_speed_fails_a_check_and_the_verdict(short):
    d, r = short
    d1 = dataclasses.replace(d, drives=tuple(dataclasses.replace(x, torque_limit=0.05) for x in d.drives))
    res = simulate_scenario(d1, r, Scenario(name="weak start", kind="start", duration_s=8.0, ramp_s=4.0))
    c = {c.name: c for c in res.checks}["belt reaches its speed"]
    assert not c.passed and c.scenario == "weak start" and c.location == "head"
    v = verdict(r, {"weak start": res})
    assert not v.passed and any(x.scenario == "weak start" for x in v.failing)


def test_checks_name_their_scenario_and_where_they_govern(short):
    d, r = short
    res = simulate_scenario(d, r, Scenario(name="stop it", kind="brake", duration_s=10.0))
    for c in res.checks:
        assert c.scenario == "stop it"
    sag = {c.name: c for c in res.checks}["transient sag, carry (least tension)"]
    assert sag.location  # a station or "chainage X m (carry)"
    js = summarise({"stop it": res})["stop it"]
    for key in ("max_tension_time_s", "max_tension_at", "min_tension_time_s", "min_tension_at", "drive_slip_m",
                "checks", "wave_speed_m_s", "events"):
        assert key in js
    assert js["min_tension_at"] == res.location_of_element(int(np.argmin(res.element_T_min_N)))


def test_an_exception_in_the_progress_callback_cancels_promptly(short):
    d, r = short
    d = dataclasses.replace(d, scenarios=(Scenario(name="long", kind="hold", duration_s=600.0),))
    calls = []

    class Cancel(Exception):
        pass

    def progress(name, f):
        calls.append(f)
        if f > 0.02:
            raise Cancel

    with pytest.raises(Cancel):
        run_scenarios(d, r, progress)
    assert calls[-1] < 0.05  # stopped at the first report past 2 %, not at the end


def test_dominant_frequency_of_a_uniform_string_is_c_over_2L():
    """A uniform chain held at both ends (the take-up ends) and with no drive: f1 = c / (2 L)."""
    n, h, mp, EA = 400, 2.5, 50.0, 1e8
    tab = TensionTable.linear(EA)
    mesh = types.SimpleNamespace(n_nodes=n + 1, n_elements=n, length_m=np.full(n, h), mass_kg=np.full(n + 1, mp * h),
                                 EA_N=EA, drives=[], tables=[tab], table_index=np.zeros(n, int))
    f1 = dominant_frequency_Hz(mesh, np.full(n, 1e-3))
    assert f1 == pytest.approx(math.sqrt(EA / mp) / (2 * n * h), rel=1e-3)


def test_empty_carry_wave_speed_has_no_material_in_it():
    d = design_from_dict(sample_dict("bc101"))
    r = run_static(d, (d.criteria.governing_method,))
    res = simulate_scenario(d, r, Scenario(name="e", kind="hold", load="empty", duration_s=1.0))
    m_carry = d.belt.mass_kg_m + d.carry_idlers.rotating_mass_per_m_kg_m * 0.9
    c_empty = math.sqrt(d.belt.EA_N / m_carry)
    # the sag law softens the belt a little at the running tensions: within 3 % below
    assert 0.97 * c_empty < res.wave_speed_m_s["carry"] <= c_empty * 1.001
    assert res.wave_speed_m_s["carry"] > 1000.0  # not the 661 m/s of the loaded strand


def test_bending_stiffness_reaches_the_sag_law():
    from conveyor_calc.dynamics.sag import SagLaw
    d = design_from_dict(sample_dict("short_horizontal"))
    d1 = dataclasses.replace(d, belt=dataclasses.replace(d.belt, bending_stiffness_Nm2=500.0))
    r1 = run_static(d1, ("iso5048",))
    res = simulate_scenario(d1, r1, Scenario(name="h", kind="hold", duration_s=1.0))
    # with EI > 0 the strain at zero tension is finite (the clamped-beam sag of the paper's
    # eq. 2), where the catenary's is -1; the tables carry the law's own value
    sag_tables = [t for t in res.mesh.tables if t.eps_slack != 0.0]
    assert sag_tables and all(-0.01 < t.eps_slack < 0.0 for t in sag_tables)
    law = SagLaw(pitch=d.return_idlers.spacing_m, weight_per_length=d.belt.mass_kg_m * 9.81, EA=d.belt.EA_N, EI=500.0)
    assert any(t.eps_slack == pytest.approx(law.slack_strain, rel=0.01) for t in sag_tables)  # weights to 3 digits


def test_master_slave_load_sharing_splits_the_force_by_rating():
    """Two drive pulleys of 2 and 1 motors; the follower takes the master's force per unit
    rating, so at steady running the shares are 2/3 and 1/3."""
    d = design_from_dict(sample_dict("bc101"))
    d = dataclasses.replace(d, drives=(d.drives[0], dataclasses.replace(d.drives[1], count=1)),
                            dynamics=dataclasses.replace(d.dynamics, load_sharing="master_slave"))
    r = run_static(d, (d.criteria.governing_method,))
    res = simulate_scenario(d, r, Scenario(name="hold", kind="hold", duration_s=6.0))
    assert res.drive_share["drive 1"][-1] == pytest.approx(2 / 3, abs=0.01)
    assert res.drive_share["drive 2"][-1] == pytest.approx(1 / 3, abs=0.01)


def test_material_on_the_move_conserves_mass_and_travels_at_the_belt_speed():
    """Flux-form upwind transport: what is on the belt + discharged + spilled equals what was
    on it + what was fed, to round-off; on a uniform grid a pulse's centre of mass moves at
    exactly the belt speed (the first moment of the upwind scheme, LeVeque 2002 ch. 4)."""
    from conveyor_calc.dynamics.material import MaterialTracker
    n, h = 200, 2.0
    mat = np.zeros(n + 1)
    mat[40:60] = 100.0
    mesh = types.SimpleNamespace(node_strand=["carry"] * (n + 1), length_m=np.full(n, h), n_nodes=n + 1,
                                 material_kg=mat, node_sin_slope=np.full(n + 1, 0.05),
                                 mass_per_m_kg_m=np.full(n + 1, 80.0), node_chainage_m=np.arange(n + 1) * h)
    tr = MaterialTracker(mesh, feed_kg_s=0.0, loading_chainage_m=None, design_speed_m_s=4.0)
    s = np.arange(n + 1) * h
    c0 = float((tr.m * s).sum() / tr.m.sum())
    v, dt, steps = 4.0, 0.05, 200
    for k in range(steps):
        tr.step(k * dt, np.full(n + 1, v), dt, feeding=False)
    c1 = float((tr.m * s).sum() / tr.m.sum())
    assert c1 - c0 == pytest.approx(v * dt * steps, rel=1e-9)
    assert tr.on_belt_kg == pytest.approx(2000.0, rel=1e-12)
    # on a real scenario: the balance closes
    d = design_from_dict(sample_dict("bc101"))
    r = run_static(d, (d.criteria.governing_method,))
    res = simulate_scenario(d, r, Scenario(name="b", kind="brake", duration_s=10.0))
    t, on, fed, out, spill = res.material_history[-1]
    assert on + out + spill == pytest.approx(res.mesh.material_kg.sum() + fed, rel=1e-12)
    assert fed == 0.0 and out > 0.0  # feeding stops at the trip; the belt runs on and discharges


def test_dol_force_at_standstill_is_the_locked_rotor_torque_through_the_gearbox(short):
    """Hand formula: F = T_LR x T_rated x i x eta / R at zero speed, T_rated = P / omega_rated."""
    from conveyor_calc.dynamics.integrator import ControlState
    from conveyor_calc.dynamics.mesh import build_mesh
    from conveyor_calc.dynamics.scenarios import DriveController
    d, r = short
    d1 = dataclasses.replace(d, drives=tuple(dataclasses.replace(x, control="dol") for x in d.drives))
    mesh = build_mesh(d1, r.loop, r.governing("full"))
    ctl = DriveController(d1, mesh, "start", ramp_s=5.0)
    N = mesh.n_nodes
    st = ControlState(0.0, np.zeros(N), np.zeros(N), np.full(N - 1, 1e4), np.zeros(N), np.zeros(N), np.zeros(N))
    ctl(0.0, st)
    dr, dp = d1.drives[0], mesh.drives[0]
    T_rated = dr.count * dr.motor_power_W / (dr.motor_speed_rpm * 2 * math.pi / 60)
    assert ctl.forces[0] == pytest.approx(dr.locked_rotor_torque * T_rated * dp.ratio * dr.efficiency / dp.radius_m,
                                          rel=1e-9)


def test_bc101_starts_direct_on_line_and_reports_the_slip():
    """The issue's case: BC101 set to DOL never started (0.16 x rated torque at standstill).
    With the motor curve it reaches speed; its 1.8 x locked-rotor torque on four motors makes
    the belt slip on the pulleys, which the model now carries (and the energy still closes)."""
    d = design_from_dict(sample_dict("bc101"))
    d = dataclasses.replace(d, drives=tuple(dataclasses.replace(x, control="dol") for x in d.drives))
    r = run_static(d, (d.criteria.governing_method,))
    res = simulate_scenario(d, r, Scenario(name="dol", kind="start", duration_s=30.0))
    assert res.event_time_s is not None and res.event_time_s < 30.0
    assert res.drive_slip_m > 1.0
    assert not {c.name: c for c in res.checks}["drive slip during the event"].passed
    assert res.energy_error < 0.02


def test_a_long_scenario_keeps_its_history_within_the_budget_and_says_so(short, monkeypatch):
    """The histories are thinned (with a warning naming dynamics.output_interval_s) when they
    would pass the memory budget; the envelope still sees every step, so the peaks agree with
    the full-history run."""
    import conveyor_calc.dynamics.scenarios as sc
    d, r = short
    scen = Scenario(name="b", kind="brake", duration_s=20.0)
    full = simulate_scenario(d, r, scen)
    monkeypatch.setattr(sc, "HISTORY_BUDGET_BYTES", 0.25 * full.time_s.size * 8.0 * (
        2 * full.mesh.n_nodes + full.mesh.n_elements + 4))
    thin = simulate_scenario(d, r, scen)
    assert thin.time_s.size < 0.3 * full.time_s.size
    assert any(w.startswith("dynamics.output_interval_s:") and "GB" in w for w in thin.warnings)
    assert np.allclose(thin.element_T_max_N, full.element_T_max_N, rtol=1e-12)
    assert np.allclose(thin.element_T_min_N, full.element_T_min_N, rtol=1e-12)
