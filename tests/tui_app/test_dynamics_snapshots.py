"""Screen snapshots of the dynamics screen at 80x24 and 120x40 (pytest-textual-snapshot).

The screen is opened with a made-up scenario result (a damped tension wave travelling round a
2000 m belt loop, with checks that pass and fail), so the snapshots show the screen and
nothing else: they do not change when the dynamic model's numbers do (the pilot tests in
test_dynamics_screen.py run the real model), and nothing on them depends on the clock. After
a deliberate change to the screen, update with
``pytest tests/tui_app/test_dynamics_snapshots.py --snapshot-update`` and look at the new SVGs.
"""

from __future__ import annotations

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from conveyor_calc.static.results import Check
from .test_dynamics_screen import DynApp, short_design


def made_up_result(name: str = "braking"):
    """A ScenarioResult built by hand: T(t, s) = T0(s) + 80 kN e^(-t/8) sin(2 pi (s - 500 t) / 2000)
    on 100 elements, four stations, two drive pulleys; the belt slows linearly to rest in 12 s."""
    from conveyor_calc.dynamics.scenarios import ScenarioResult

    n_e = 100
    s_node = np.linspace(0.0, 2000.0, n_e + 1)
    s_mid = 0.5 * (s_node[:-1] + s_node[1:])
    t = np.linspace(0.0, 20.0, 201)
    T0 = 100e3 + 300e3 * s_mid / 2000.0
    wave = 80e3 * np.exp(-t[:, None] / 8.0) * np.sin(2 * np.pi * (s_mid[None, :] - 500.0 * t[:, None]) / 2000.0)
    T = T0[None, :] + wave
    v = np.clip(5.0 * (1 - t / 12.0), 0.0, None)
    stations = {"take-up": 0, "tail": 50, "drive 1": 99, "drive 2": 100}
    elem = {"take-up": 0, "tail": 50, "drive 1": 98, "drive 2": 99}
    mesh = SimpleNamespace(chain_s_m=s_node, node_chainage_m=s_node, node_strand=["carry"] * 51 + ["return"] * 50,
                           static_tension_N=T0, stations=stations, n_elements=n_e, drives=[], method="analytical")
    drive_F = {"drive 1": 60e3 * np.exp(-t / 4.0), "drive 2": 40e3 * np.exp(-t / 4.0)}
    slip = {"drive 1": 0.9 + 0.05 * t, "drive 2": 1.5 + 0.05 * t}
    checks = (Check("transient belt safety factor", 7.5, 4.47, "", True, ">= 4.47", "full", "", name),
              Check("transient sag, carry (least tension)", 20.0, 31.0, "kN", False, ">= 31.0", "full", "", name),
              Check("drive slip during the event", 0.9, 1.0, "", False, ">= 1", "full", "", name),
              Check("take-up travel", 0.8, 10.0, "m", True, "<= 10", "full", "", name))
    values = dict(
        name=name, kind="brake", load_case="full", method="analytical", mesh=mesh, time_s=t,
        station_tension_N={k: T[:, e] for k, e in elem.items()}, station_velocity_m_s={k: v for k in elem},
        takeup_travel_m=0.8 * (1 - np.exp(-t / 3.0)), takeup_tension_N=T[:, 0], drive_force_N=drive_F,
        drive_power_W={k: f * v for k, f in drive_F.items()}, slip_margin=slip, element_tension_N=T,
        node_velocity_m_s=np.repeat(v[:, None], n_e + 1, axis=1), node_displacement_m=np.zeros((len(t), n_e + 1)),
        element_T_max_N=T.max(axis=0), element_T_min_N=T.min(axis=0),
        element_T_max_time_s=t[T.argmax(axis=0)], element_T_min_time_s=t[T.argmin(axis=0)],
        event_time_s=12.0, checks=checks, energy_error=None, sim=None)
    # fields added to ScenarioResult later get None, so this keeps building
    for f in dataclasses.fields(ScenarioResult):
        values.setdefault(f.name, None)
    return ScenarioResult(**{f.name: values[f.name] for f in dataclasses.fields(ScenarioResult)})


@pytest.fixture(scope="module")
def loaded():
    from conveyor_calc.static.run import run_static
    d = short_design()
    return d, run_static(d, ("iso5048",)), {"braking": made_up_result()}


def test_tension_tab_80x24(snap_compare, loaded):
    d, s, results = loaded
    assert snap_compare(DynApp(d, s, results), terminal_size=(80, 24))


def test_checks_tab_80x24(snap_compare, loaded):
    d, s, results = loaded
    assert snap_compare(DynApp(d, s, results), terminal_size=(80, 24), press=["7"])


def test_map_tab_120x40(snap_compare, loaded):
    d, s, results = loaded
    assert snap_compare(DynApp(d, s, results), terminal_size=(120, 40), press=["6"])


def test_envelope_tab_120x40(snap_compare, loaded):
    d, s, results = loaded
    assert snap_compare(DynApp(d, s, results), terminal_size=(120, 40), press=["5"])


def test_drive_tab_120x40(snap_compare, loaded):
    d, s, results = loaded
    assert snap_compare(DynApp(d, s, results), terminal_size=(120, 40), press=["4"])
