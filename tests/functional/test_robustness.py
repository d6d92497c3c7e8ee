"""Issue 13, inputs: each crash and each piece of silent nonsense the fuzz run found, as
the user meets it through the command line (exit 0 or 2, never a traceback)."""

from __future__ import annotations

import copy
import json
import math

import pytest
import tomlkit

from conveyor_calc.cli import _finite_values, main
from conveyor_calc.model.build import design_from_dict
from conveyor_calc.static.run import run_static

from conftest import sample_dict, worked_example_dict


def run(tmp_path, design: dict, *extra: str, capsys=None):
    path = tmp_path / "design.toml"
    path.write_text(tomlkit.dumps(design), encoding="utf-8")
    js = tmp_path / "summary.json"
    code = main(["run", str(path), "--no-dynamics", "--quiet", "--json", str(js), *extra])
    out = capsys.readouterr() if capsys else None
    summary = json.loads(js.read_text()) if code == 0 else None
    return code, (out.err if out else ""), summary


def short():
    return sample_dict("short_horizontal")


# -- crashes inside the documented ranges -------------------------------------------------
@pytest.mark.parametrize("rolls", [2, 3])
def test_flat_multi_roll_carry_set_is_an_input_error_pointing_to_rolls_1(tmp_path, capsys, rolls):
    d = short()
    d["idlers"]["carry"].update(trough_angle_deg=0, rolls=rolls)
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2
    assert "idlers.carry.trough_angle_deg: found 0 with %d rolls" % rolls in err
    assert "rolls = 1 for a flat set" in err


def test_cover_loss_factor_beyond_the_default_spectrum_says_so_and_the_other_methods_run(tmp_path, capsys):
    d = short()
    d["belt"]["cover_rubber"] = {"storage_modulus_MPa": 10, "loss_factor": 2}
    code, err, summary = run(tmp_path, d, capsys=capsys)
    assert code == 0
    assert "analytical" not in summary["static"]["full"] and "iso5048" in summary["static"]["full"]
    note = [w for w in summary["warnings"] if w.startswith("method analytical not run")]
    assert note and "belt.cover_rubber.loss_factor" in note[0] and "Prony" in note[0]
    # asked for explicitly, it is an input error naming the field
    code, err, _ = run(tmp_path, d, "--methods", "analytical", capsys=capsys)
    assert code == 2 and "belt.cover_rubber.loss_factor" in err


def test_equilibrium_modulus_zero_is_an_input_error(tmp_path, capsys):
    d = short()
    d["belt"]["cover_rubber"] = {"storage_modulus_MPa": 10, "loss_factor": 0.2, "equilibrium_modulus_MPa": 0,
                                 "prony": [[0.001, 5.0], [0.1, 2.0]]}
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2 and "belt.cover_rubber.equilibrium_modulus_MPa: found 0" in err


def test_wlf_constants_past_their_pole_say_so_and_realistic_ones_run(tmp_path, capsys):
    # universal WLF constants (C1 17.44, C2 51.6 K) about T_ref = 100 degC: at the 20 degC
    # ambient C2 + T - T_ref = 51.6 + 20 - 100 = -28.4 K, past the equation's pole
    d = short()
    d["belt"]["cover_rubber"] = {"storage_modulus_MPa": 10, "loss_factor": 0.2, "wlf_C1": 17.44, "wlf_C2": 51.6,
                                 "reference_temperature_C": 100}
    code, err, summary = run(tmp_path, d, capsys=capsys)
    assert code == 0
    note = [w for w in summary["warnings"] if w.startswith("method analytical not run")]
    assert note and "wlf_C2" in note[0] and "-28.4 K" in note[0]
    # about T_ref = -50 degC (a cover's glass transition): valid at 20 degC, the method runs
    d["belt"]["cover_rubber"]["reference_temperature_C"] = -50
    code, err, summary = run(tmp_path, d, capsys=capsys)
    assert code == 0 and "analytical" in summary["static"]["full"]


@pytest.mark.parametrize("kind, key", [("aborted_start", "trip_at_s"), ("restart", "restart_at_s")])
@pytest.mark.parametrize("when", [0, 1e-300, 90, 1000])
def test_a_trip_or_restart_outside_the_run_is_an_input_error(tmp_path, capsys, kind, key, when):
    """trip_at_s = 0 made the aborted start's event time infinite (and the JSON writer fail);
    a restart at 1e-300 s overflowed the integrator's step count. Both must fall at least
    one output interval (0.05 s by default) inside the run."""
    d = sample_dict("bc101")
    d["scenarios"].append({"name": "trip", "kind": kind, "duration_s": 90, key: when})
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2
    i = len(d["scenarios"]) - 1
    assert f"scenarios[{i}].{key}: found {when!r}".replace("found 0,", "found 0") in err
    assert "0.05 to 89.95 s" in err


def test_a_scenario_shorter_than_two_outputs_is_an_input_error(tmp_path, capsys):
    d = sample_dict("bc101")
    d["dynamics"] = {"output_interval_s": 1.0}
    d["scenarios"][0]["duration_s"] = 1.5
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2 and "scenarios[0].duration_s: found 1.5, expected at least two output intervals" in err


def test_an_integer_of_400_digits_is_an_input_error(tmp_path, capsys):
    d = short()
    d["belt"]["speed_m_s"] = 10 ** 400
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2 and "belt.speed_m_s: found an integer of 401 digits" in err


@pytest.mark.parametrize("section, key, value", [
    (("belt",), "mass_kg_m", 1e-300),
    (("belt",), "speed_m_s", 1e-300),
    (("idlers", "carry"), "spacing_m", 1e-300),
    (("material",), "bulk_density_t_m3", 1e-300),
    (("material",), "capacity_t_h", 1e300),
    (("profile", 1), "chainage_m", 1e300),
    (("profile", 1), "elevation_m", -1e300),
    (("takeup",), "mass_kg", 1e300),
    (("drives", 0), "lagging_friction", 1e-300),
    (("standard", "secondary"), "skirt_width_mm", 1e-300),
])
def test_extreme_values_are_input_errors_naming_the_field(tmp_path, capsys, section, key, value):
    d = short()
    cur = d
    for p in section:
        cur = cur[p]
    cur[key] = value
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2
    path = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in section).lstrip(".")
    assert f"{path}.{key}: found {value!r}" in err


def test_a_tiny_surcharge_angle_is_no_surcharge():
    """As theta -> 0 the surcharge area A1 = b^2 tan(theta) / 6 vanishes, so the incline
    factor k = 1 - (A1 / A)(1 - k1) tends to 1: 1e-300 deg is k = 1 (no division by sin^2)."""
    d = short()
    d["material"]["surcharge_angle_deg"] = 1e-300
    r = run_static(design_from_dict(d), ("iso5048",))
    assert r.capacity.incline_factor == 1.0
    assert math.isfinite(r.capacity.filling_ratio)


# -- silent nonsense ---------------------------------------------------------------------------
@pytest.mark.parametrize("wrap", [0, 1e-9, 44.9])
def test_a_drive_pulley_without_wrap_is_an_input_error(tmp_path, capsys, wrap):
    d = short()
    d["pulleys"][0]["wrap_deg"] = wrap
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2 and f"pulleys[0].wrap_deg: found {wrap!r}".replace(".0,", ",") in err.replace(".0,", ",")
    assert "drives[0] drives it" in err


def test_a_bend_pulley_without_wrap_is_fine(tmp_path, capsys):
    d = short()
    d["pulleys"][1]["wrap_deg"] = 0
    code, _, _ = run(tmp_path, d, capsys=capsys)
    assert code == 0


def test_compressive_tension_is_a_slack_belt_with_the_take_up_rise_that_cures_it(tmp_path, capsys):
    """The worked example (tension-independent resistances: C and f) with the take-up at the
    tail and a 1 N take-up force: the return strand runs into compression. Raising the
    take-up force by dF raises every tension by dF / 2 (both strands at the take-up pulley
    share it), so the take-up rise said (2 |T_min|) brings the least tension to exactly 0."""
    d = worked_example_dict()
    d["takeup"].update(pulley="tail", force_kN=0.001)
    code, err, s = run(tmp_path, d, "--methods", "iso5048", capsys=capsys)
    assert code == 0
    e = s["static"]["full"]["iso5048"]
    check = e["checks"]["belt goes slack, running"]
    assert check["passed"] is False and check["value"] < 0
    assert s["all_checks_passed"] is False
    for k in ("T1_kN", "T2_kN", "min_tension_kN", "min_tension_carry_kN", "min_tension_return_kN"):
        assert e[k] >= 0.0, k  # floored: a belt cannot push
    warning = [w for w in s["warnings"] if "the belt goes slack" in w]
    assert warning, s["warnings"]
    design = design_from_dict(d)
    r = run_static(design, ("iso5048",))
    least = min(min(r.case("iso5048", lc).tension_N.min(), r.case("iso5048", lc).tension_start_N.min())
                for lc in r.load_cases)
    rise_kN = -2 * least / 1e3
    assert f"must rise by at least {rise_kN:.2f} kN" in warning[0]
    assert "chainage" in warning[0]  # where
    cured = copy.deepcopy(d)
    cured["takeup"]["force_kN"] = 0.001 + rise_kN
    r = run_static(design_from_dict(cured), ("iso5048",))
    lows = [min(r.case("iso5048", lc).tension_N.min(), r.case("iso5048", lc).tension_start_N.min())
            for lc in r.load_cases]
    assert min(lows) == pytest.approx(0.0, abs=1.0)  # N


def test_a_healthy_design_passes_the_slack_checks():
    r = run_static(design_from_dict(sample_dict("short_horizontal")), ("iso5048",))
    checks = {c.name: c for c in r.case("iso5048", "full").checks}
    assert checks["belt goes slack, running"].passed and checks["belt goes slack, starting"].passed


def test_two_scenarios_with_one_name_are_an_input_error(tmp_path, capsys):
    d = sample_dict("bc101")
    d["scenarios"].append(dict(d["scenarios"][0]))
    code, err, _ = run(tmp_path, d, capsys=capsys)
    i = len(d["scenarios"]) - 1
    assert code == 2 and f"scenarios[{i}].name: found 'braking'" in err


def test_a_bend_pulley_named_tail_is_an_input_error(tmp_path, capsys):
    d = sample_dict("bc101")
    d["pulleys"][-1]["name"] = "tail pulley"
    d["pulleys"].insert(1, {"name": "tail", "role": "bend", "diameter_mm": 500, "wrap_deg": 30})
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2 and "pulleys[1].name: found 'tail'" in err


def test_two_drives_with_one_name_are_an_input_error(tmp_path, capsys):
    d = sample_dict("bc101")
    d["drives"][1]["name"] = d["drives"][0]["name"]
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2 and "drives[1].name" in err


def test_material_faster_than_the_belt_is_an_input_error(tmp_path, capsys):
    d = short()  # belt 2.5 m/s
    d["material"]["loading_speed_m_s"] = 3.0
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2 and "material.loading_speed_m_s: found 3, expected at most the belt speed" in err


def test_material_at_belt_speed_needs_no_acceleration(tmp_path, capsys):
    """ISO 5048: F_bA = I_V rho (v - v0) = 0 and the acceleration length (v^2 - v0^2) / (2 g mu1)
    = 0 when v0 = v, so the secondary resistance is that of the other parts alone: never
    negative."""
    d = short()
    d["material"]["loading_speed_m_s"] = d["belt"]["speed_m_s"]
    code, _, s = run(tmp_path, d, capsys=capsys)
    assert code == 0
    assert all(m["secondary_resistance_kN"] >= 0 for lc in s["static"].values() for m in lc.values())


@pytest.mark.parametrize("section, key", [(("belt",), "carcass_mm"), (("belt",), "type"),
                                          (("conveyor",), "name"), (("drives", 0), "control")])
def test_an_empty_string_in_toml_is_an_input_error_not_the_default(tmp_path, capsys, section, key):
    d = short()
    cur = d
    for p in section:
        cur = cur[p]
    cur[key] = ""
    code, err, _ = run(tmp_path, d, capsys=capsys)
    path = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in section).lstrip(".")
    assert code == 2 and f"{path}.{key}: found '' (an empty text)" in err


def test_an_empty_optional_text_in_toml_is_that_text(tmp_path, capsys):
    d = short()
    d["conveyor"]["description"] = ""
    code, _, _ = run(tmp_path, d, capsys=capsys)
    assert code == 0


def test_a_value_just_over_a_limit_is_shown_as_written(tmp_path, capsys):
    d = short()
    d["belt"]["speed_m_s"] = 15.000001  # the limit is 15 m/s
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2 and "belt.speed_m_s: found 15.000001, expected" in err
    d["belt"]["speed_m_s"] = 2.5
    d["belt"]["width_mm"] = 3200.0000001
    code, err, _ = run(tmp_path, d, capsys=capsys)
    assert code == 2 and "belt.width_mm: found 3200.0000001," in err


def test_non_finite_numbers_never_reach_the_json_and_are_named():
    data = {"static": {"a": 1.0}, "dynamic": {"s": {"event_time_s": math.inf, "x": [1.0, math.nan]}}}
    bad = _finite_values(data)
    assert bad == ["dynamic.s.event_time_s", "dynamic.s.x.1"]
    assert data["dynamic"]["s"]["event_time_s"] is None and data["dynamic"]["s"]["x"] == [1.0, None]
    json.dumps(data, allow_nan=False)


def test_a_stop_that_pushes_the_belt_fails_the_slack_check_with_where():
    """The downhill sample's brake at the tail drive drives the empty return strand's stopping
    tension below zero (static stopping state, issue 10 item 11): a belt cannot push, so the
    stop gets its own failing "belt goes slack, stopping" check and a warning, as running and
    starting do."""
    from conveyor_calc.static.slack import STOPPING
    d = sample_dict("downhill_regenerative")
    d["takeup"]["size_for_stopping"] = False  # (the sized take-up would cover the stop)
    r = run_static(design_from_dict(d), ("iso5048",))
    stop = [c for c in r.checks if c.name == STOPPING]
    assert len(stop) == len(r.load_cases)
    empty = next(c for c in stop if c.load_case == "empty")
    least = float(r.case("iso5048", "empty").tension_stop_N.min()) / 1e3
    assert least < 0 and empty.value == least and not empty.passed and empty.location
    assert any("goes slack" in w and "stopping" in w for w in r.warnings)
