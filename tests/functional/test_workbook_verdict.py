"""One verdict everywhere: a failing dynamic check fails the JSON, the Checks sheet, the
Design Summary and (with --strict) the exit code; every number on the Summary says where
it came from; the governing method governs what is shown."""

import datetime as dt
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import openpyxl
import pandas as pd
import pytest

from conveyor_calc import cli
from conveyor_calc.formats.summary import build_summary
from conveyor_calc.formats.toml_io import load_toml
from conveyor_calc.static.results import Check
from conveyor_calc.static.run import run_static
from conveyor_calc.workbook.writer import write_results

ROOT = Path(__file__).resolve().parents[2]
BC101 = ROOT / "samples" / "bc101.toml"


def passing_bc101(tmp_path: Path) -> Path:
    """BC101 with a looser sag limit (4.5 %), which passes every static check."""
    text = BC101.read_text()
    assert "sag_limit_percent = 1.5" in text
    out = tmp_path / "bc101_pass.toml"
    out.write_text(text.replace("sag_limit_percent = 1.5", "sag_limit_percent = 4.5", 1))
    return out


class FakeScenario:
    """A scenario result with the attributes the front ends read (no simulation)."""

    def __init__(self, name: str, checks):
        self.name, self.kind, self.load_case, self.method = name, "brake", "full", "iso5048"
        self.event_time_s, self.takeup_travel_range_m = 12.5, 0.25
        self.checks = tuple(checks)
        self.slip_margin = {"drive 1": np.array([1.3, 0.8]), "drive 2": np.array([1.2, 1.1])}

    def time_series_frame(self):
        t = np.linspace(0.0, 20.0, 41)
        return pd.DataFrame({"time_s": t, "tension_kN@tail": 120 + 30 * np.sin(t),
                             "takeup_tension_kN": 300.0 + 1e-3 * np.sin(t), "takeup_travel_m": 0.0 * t})

    def envelope_frame(self):
        # numbered from the take-up (return strand) round to the tail, as the FEM mesh may be
        return pd.DataFrame({
            "station": ["take-up", "", "tail", "", "drive 1", ""],
            "distance_m": [0.0, 900.0, 1790.0, 2700.0, 3610.0, 3620.0],
            "chainage_m": [1790.0, 900.0, 0.0, 900.0, 1820.0, 1805.0],
            "strand": ["return", "return", "carry", "carry", "carry", "return"],
            "static_tension_kN": [150.0, 140.0, 145.0, 400.0, 645.0, 150.0],
            "max_tension_kN": [160.0, 150.0, 150.0, 420.0, 700.0, 155.0],
            "min_tension_kN": [140.0, 130.0, 60.0, 380.0, 600.0, 140.0]})


def failing_dynamics():
    checks = [Check("transient sag, carry (least tension)", 60.0, 71.0, "kN", False, ">= 71.0", "full", "braking"),
              Check("transient belt safety factor", 8.0, 4.47, "", True, ">= 4.47", "full", "braking")]
    res = {"braking": FakeScenario("braking", checks)}
    summary = {"braking": {"kind": "brake", "load": "full", "method": "iso5048", "max_tension_kN": 700.0,
                           "min_tension_kN": 60.0, "event_time_s": 12.5, "takeup_travel_m": 0.25,
                           "checks": {c.name: {"value": c.value, "rule": c.rule, "unit": c.unit, "passed": c.passed}
                                      for c in checks}}}
    return res, summary


@pytest.fixture(scope="module")
def bc101(tmp_path_factory):
    design = load_toml(passing_bc101(tmp_path_factory.mktemp("pass")))
    result = run_static(design, ("iso5048", "cema"))
    assert all(c.passed for c in result.checks if c.method == "iso5048")  # statically the design passes
    return design, result


def test_json_all_checks_passed_covers_the_dynamic_checks(bc101):
    design, result = bc101
    res, summary = failing_dynamics()
    data = build_summary(result, summary, res)
    assert data["all_checks_passed"] is False
    assert data["governing_method"] == "iso5048"
    v = data["verdict"]
    assert v["passed"] is False and v["failing"] == 1 and v["governing_method"] == "iso5048"
    assert v["failing_names"][0].startswith("transient sag, carry (least tension) [braking]")
    # one list of every check that decides, failing first, each saying where it belongs
    checks = data["checks"]
    assert checks[0]["name"] == "transient sag, carry (least tension)" and checks[0]["passed"] is False
    assert set(checks[0]) == {"name", "value", "rule", "unit", "passed", "load_case", "method", "scenario", "location"}
    assert checks[0]["scenario"] == "braking" and checks[0]["method"] == "iso5048"  # not the scenario's name
    assert checks[0]["location"] == "tail (chainage 0 m, carry)"  # least carry tension of the envelope
    n_static = sum(1 for c in result.checks if c.method == "iso5048")
    assert len(checks) == n_static + len(result.design_checks) + 2
    assert all(c["method"] != "cema" for c in checks)  # the other method is for comparison only
    # dynamic[SCENARIO]["checks"] in the static form, the dynamics' own keys kept
    dyn = data["dynamic"]["braking"]
    assert dyn["max_tension_kN"] == 700.0
    entry = dyn["checks"]["transient sag, carry (least tension)"]
    static_entry = next(iter(data["static"]["full"]["iso5048"]["checks"].values()))
    assert set(entry) == set(static_entry)
    assert entry["passed"] is False and entry["scenario"] == "braking"
    json.dumps(data, allow_nan=False)


def test_json_from_the_summarised_dynamics_alone_gives_the_same_verdict(bc101):
    design, result = bc101
    _, summary = failing_dynamics()
    assert build_summary(result, summary)["all_checks_passed"] is False
    assert build_summary(result, None)["all_checks_passed"] is True


def test_checks_sheet_and_summary_state_the_failing_dynamic_check(tmp_path, bc101):
    design, result = bc101
    res, _ = failing_dynamics()
    out = tmp_path / "r.xlsx"
    write_results(None, out, design, result, res)
    wb = openpyxl.load_workbook(out)
    ws = wb["Checks"]
    assert ws["A5"].value.startswith("VERDICT: FAILS: 1 of ")
    first = [c.value for c in ws[9]]
    assert first[0] == "transient sag, carry (least tension)" and first[1] == "braking" and first[7] == "FAIL"
    assert ws["A9"].font.b and ws["A9"].font.color.rgb.endswith("9C0006")  # marked
    results = [r[7] for r in ws.iter_rows(min_row=9, values_only=True) if r[7] in ("PASS", "FAIL")]
    assert results.index("PASS") == 1  # failing first
    # the other method's checks are listed apart, as not deciding
    texts = [r[0] for r in ws.iter_rows(values_only=True) if r[0]]
    assert any(str(t).startswith("Checks of the other methods") for t in texts)
    summary = wb["Design Summary"]
    lines = [c.value for row in summary.iter_rows() for c in row if isinstance(c.value, str)]
    assert any(t.startswith("VERDICT: FAILS: 1 of") for t in lines)
    assert any(t.startswith("FAIL  transient sag, carry (least tension) [braking]") for t in lines)
    assert "Dyn braking" in wb.sheetnames
    dyn = wb["Dyn braking"]
    head = next(r for r in dyn.iter_rows(max_row=30, values_only=True) if r[0] == "Checks of this scenario")
    result = head.index("Result")  # the scenario's checks say where they govern (column "Where")
    assert any(r[0] == "transient sag, carry (least tension)" and r[result] == "FAIL"
               for r in dyn.iter_rows(max_row=30, values_only=True))


def _fake_dynamics(design, result, console, quiet):
    return failing_dynamics()


def test_strict_exits_3_and_still_writes_the_results(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(cli, "_run_dynamics", _fake_dynamics)
    js, wb = tmp_path / "s.json", tmp_path / "r.xlsx"
    design = passing_bc101(tmp_path)
    assert cli.main(["run", str(design), "--json", str(js), "--out", str(wb), "--quiet", "--strict"]) == 3
    out = capsys.readouterr().out
    assert "verdict: FAILS: 1 of" in out and "transient sag, carry (least tension) [braking]" in out
    assert json.loads(js.read_text())["all_checks_passed"] is False
    assert openpyxl.load_workbook(wb)["Checks"]["A5"].value.startswith("VERDICT: FAILS")
    # without --strict the exit code stays 0, and the same verdict line is printed
    assert cli.main(["run", str(design), "--json", str(js), "--quiet"]) == 0
    assert "verdict: FAILS: 1 of" in capsys.readouterr().out


def test_strict_exits_0_when_everything_passes(tmp_path, capsys):
    design = passing_bc101(tmp_path)
    text = design.read_text()
    no_scenarios = tmp_path / "no_scenarios.toml"
    no_scenarios.write_text(text[:text.index("[[scenarios]]")])
    assert cli.main(["run", str(no_scenarios), "--quiet", "--strict"]) == 0
    assert "verdict: PASSES: all" in capsys.readouterr().out


def test_skipped_scenarios_make_a_pass_incomplete(tmp_path, capsys):
    """Every check run passes, but the design's scenarios were skipped (--no-dynamics): the
    verdict says it is not complete and names them, in the console and the JSON; --strict
    still exits 0 (no check fails)."""
    js = tmp_path / "v.json"
    assert cli.main(["run", str(passing_bc101(tmp_path)), "--no-dynamics", "--quiet", "--strict",
                     "--json", str(js)]) == 0
    assert "verdict: INCOMPLETE: all" in capsys.readouterr().out
    v = json.loads(js.read_text())["verdict"]
    assert v["passed"] is True and v["complete"] is False and v["not_run"] == ["braking", "start full"]


def test_a_failing_static_check_alone_fails_strict(tmp_path, capsys):
    design = load_toml(BC101)
    failing = [c for c in run_static(design, ("iso5048",)).checks if not c.passed]
    code = cli.main(["run", str(BC101), "--no-dynamics", "--quiet", "--strict", "--methods", "iso5048"])
    assert code == (3 if failing else 0)
    out = capsys.readouterr().out
    assert ("verdict: FAILS" in out) == bool(failing)


def test_help_documents_the_exit_codes(capsys):
    with pytest.raises(SystemExit):
        cli.main(["run", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "--strict" in text and "3 with --strict when any check fails" in text and "2 bad input" in text


def test_summary_title_block_sources_and_governing_method(tmp_path):
    design = load_toml(passing_bc101(tmp_path))
    design = replace(design, conveyor=replace(design.conveyor, client="Clermont Coal", approver="A. Approver",
                                              date="2026-12-01", comments="Check the concave curve radius."),
                     criteria=replace(design.criteria, governing_method="cema"))
    result = run_static(design, ("iso5048", "cema"))
    assert result.governing_method == "cema"
    out = tmp_path / "g.xlsx"
    write_results(None, out, design, result, None)
    ws = openpyxl.load_workbook(out)["Design Summary"]
    cells = {c.coordinate: c.value for row in ws.iter_rows() for c in row if c.value is not None}

    def right_of(label):
        coord = next(k for k, v in cells.items() if v == label)
        cell = ws[coord]
        return ws.cell(row=cell.row, column=cell.column + 1)

    assert right_of("Client").value == "Clermont Coal" and right_of("Approved by").value == "A. Approver"
    date = right_of("Date")
    assert isinstance(date.value, dt.datetime) and date.value.date() == dt.date(2026, 12, 1)
    assert date.number_format == "yyyy-mm-dd"  # prints as a date, not a serial number
    assert right_of("Governing method").value == "CEMA"
    assert right_of("Program").value.startswith("conveyor_calc ")
    assert "Check the concave curve radius." in cells.values()
    assert "Tensions and power by load case: CEMA" in cells.values()
    row = right_of("Effective tension F_U, running").row
    assert ws.cell(row=row, column=7).value == pytest.approx(result.case("cema", "full").effective_tension_N / 1e3)
    # every number in the left panel says where it came from
    sources, with_source = [], False
    for r in ws.iter_rows(min_row=1, max_col=4):
        if r[3].value in ("Source", "Unit") and r[1].value in ("Value", "Carry"):
            with_source = r[3].value == "Source"  # a section heading: does it have a Source column?
            continue
        if with_source and isinstance(r[1].value, (int, float)):
            assert r[3].value in ("input", "profile", "CEMA", "ISO 5048 §4"), (r[0].value, r[3].value)
            sources.append(r[3].value)
    assert len(sources) >= 20 and "CEMA" in sources
    # printed on two landscape pages with a fixed scale and a manual break between them
    assert ws.page_setup.orientation == "landscape" and len(ws.row_breaks.brk) == 1
    assert ws.print_area and not ws.sheet_properties.pageSetUpPr.fitToPage


def test_every_result_sheet_has_a_print_area_and_dyn_sheets_leave_out_the_time_series(tmp_path, bc101):
    design, result = bc101
    res, _ = failing_dynamics()
    out = tmp_path / "p.xlsx"
    write_results(None, out, design, result, res)
    wb = openpyxl.load_workbook(out)
    for name in ("Design Summary", "Static Tensions", "Checks", "Dyn braking"):
        assert wb[name].print_area, name
    dyn = wb["Dyn braking"]
    head = next(r for r in dyn.iter_rows() if r[0].value == "Time (s)")
    last_printed = int(dyn.print_area.rsplit("$", 1)[1])
    assert last_printed < head[0].row  # the time-series table is below the print area


def test_envelope_starts_at_the_tail_on_the_chainage(tmp_path, bc101):
    design, result = bc101
    res, _ = failing_dynamics()
    out = tmp_path / "e.xlsx"
    write_results(None, out, design, result, res)
    ws = openpyxl.load_workbook(out)["Dyn braking"]
    head = next(r for r in ws.iter_rows() if any(c.value == "Chainage from the tail (m)" for c in r))
    col = next(c.column for c in head if c.value == "Chainage from the tail (m)")
    chain = [ws.cell(row=head[0].row + 1 + i, column=col).value for i in range(6)]
    assert chain == [0.0, 900.0, 1820.0, 1805.0, 1790.0, 900.0]  # tail, carry to the head, return back
    summary = {r[0]: r[1] for r in ws.iter_rows(max_row=15, values_only=True) if r[0]}
    assert summary["Largest tension, at drive 1"] == 700.0
    assert summary["Least tension, at tail"] == 60.0
    # a station-less row is named by its chainage, never "at " blank
    from conveyor_calc.workbook.report import where_text
    env = res["braking"].envelope_frame()
    assert where_text(env, 1) == "chainage 900 m, return strand"
    assert where_text(env, 3, compact=True) == "900 m, carry"


def test_a_date_entered_as_a_formula_prints_as_a_date(tmp_path):
    from conveyor_calc import load_design
    from conveyor_calc.model.build import design_to_dict
    from conveyor_calc.workbook.template import filled_template
    wb = filled_template(design_to_dict(load_toml(passing_bc101(tmp_path))))
    sheet, ref = next(iter(wb.defined_names["conveyor.date"].destinations))
    wb[sheet][ref.replace("$", "")] = "=DATE(2026,12,1)"
    path = tmp_path / "dated.xlsx"
    wb.save(path)
    design = load_design(path)
    write_results(path, path, design, run_static(design, ("iso5048",)), None)
    ws = openpyxl.load_workbook(path)["Design Summary"]
    cell = next(ws.cell(row=c.row, column=c.column + 1) for row in ws.iter_rows() for c in row if c.value == "Date")
    assert cell.value.date() == dt.date(2026, 12, 1) and cell.number_format == "yyyy-mm-dd"
    assert "Date: 2026-12-01" in ws["A2"].value
