"""The Dyn sheet's summary carries what an engineer reads off a dynamic run, the same numbers
as the JSON summary: the stop (or start) time of the whole belt and of the drive pulleys,
roll-back, slip, end stops, wave speeds, damping frequency, material and each drive's peaks;
a time the run never reached says so instead of a blank or a zero."""
import dataclasses

import openpyxl
import pytest

from conveyor_calc import load_design
from conveyor_calc.dynamics.scenarios import simulate_scenario, summarise
from conveyor_calc.static.run import run_static
from conveyor_calc.workbook.writer import write_results


@pytest.fixture(scope="module")
def short_bc101():
    d = load_design("samples/bc101.toml")
    d = dataclasses.replace(d, dynamics=dataclasses.replace(d.dynamics, element_length_m=50.0, output_interval_s=0.2))
    return d, run_static(d)


def _summary(ws) -> dict:
    rows = {}
    for label, value, unit, *_ in ws.iter_rows(min_row=6, max_row=60, max_col=4, values_only=True):
        if label is None:
            break
        rows[label] = (value, unit)
    return rows


def test_dyn_sheet_summary_is_the_json_summary(tmp_path, short_bc101):
    d, st = short_bc101
    brake = dataclasses.replace(d.scenarios[0], duration_s=40.0)
    res = simulate_scenario(d, st, brake)
    assert res.event_time_s is not None  # the belt comes to rest within the run
    out = tmp_path / "d.xlsx"
    write_results(None, out, dataclasses.replace(d, scenarios=(brake,)), st, {"braking": res})
    rows = _summary(openpyxl.load_workbook(out)["Dyn braking"])
    js = summarise({"braking": res})["braking"]
    assert rows["Kind, load, drag law"][0] == f"brake, full belt, {res.method}"
    assert rows["Stop time, whole belt at rest (below 1 % of the speed)"] == (pytest.approx(js["event_time_s"]), "s")
    assert rows["Stop time of the drive pulleys"][0] == pytest.approx(js["drive_stop_time_s"])
    assert js["drive_stop_time_s"] <= js["event_time_s"]
    assert rows["Backward travel of the belt, largest (elastic recoil too)"][0] == pytest.approx(js["belt_rollback_m"])
    assert rows["Wave speed, carry strand (load and state of the scenario)"] == (pytest.approx(js["wave_speed_m_s"]), "m/s")
    assert rows["Damping: the loss factor holds at"][0] == pytest.approx(js["damping_frequency_Hz"])
    assert rows["Largest tension, when"][0] == pytest.approx(js["max_tension_time_s"], abs=1e-6)
    for name, dr in js["drives"].items():
        assert rows[f"{name}: peak power"] == (pytest.approx(dr["peak_power_kW"]), "kW")
        assert rows[f"{name}: least slip margin"][0] == pytest.approx(dr["least_slip_margin"])
    m = js["material"]
    assert rows["Material on the belt, start / end"][0] == f"{m['on_belt_start_t']:,.1f} / {m['on_belt_end_t']:,.1f}"


def test_a_stop_not_reached_says_so(tmp_path, short_bc101):
    d, st = short_bc101
    brake = dataclasses.replace(d.scenarios[0], duration_s=3.0)  # the belt is still moving at 3 s
    res = simulate_scenario(d, st, brake)
    assert res.event_time_s is None
    out = tmp_path / "n.xlsx"
    write_results(None, out, dataclasses.replace(d, scenarios=(brake,)), st, {"braking": res})
    rows = _summary(openpyxl.load_workbook(out)["Dyn braking"])
    assert rows["Stop time, whole belt at rest (below 1 % of the speed)"][0] == "not reached"
