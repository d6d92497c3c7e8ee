"""Results written into workbooks: the sheets, their charts, reruns that touch nothing else,
refusals where openpyxl would destroy content, atomic writes, the dynamic-scenario sheet."""

import zipfile
from pathlib import Path

import numpy as np
import openpyxl
import pandas as pd
import pytest
from openpyxl.drawing.image import Image
from openpyxl.styles import Font, PatternFill
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.worksheet.datavalidation import DataValidation

from conveyor_calc.cli import main
from conveyor_calc.formats.toml_io import load_toml
from conveyor_calc.model import DesignError
from conveyor_calc.model.build import design_to_dict
from conveyor_calc.static.run import run_static
from conveyor_calc.workbook import files
from conveyor_calc.workbook.template import filled_template
from conveyor_calc.workbook.writer import (
    RESULT_WRITERS, result_sheets_in, write_dynamic_sheet, write_results,
)

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ["Design Summary", "Static Tensions", "Checks"]
METHODS = ("iso5048",)


@pytest.fixture(scope="module")
def bc101():
    design = load_toml(ROOT / "samples" / "bc101.toml")
    return design, run_static(design, METHODS)


@pytest.fixture
def workbook(tmp_path, bc101):
    """A filled template with a user's own sheet, name, validation and formatting."""
    design, _ = bc101
    wb = filled_template(design_to_dict(design))
    notes = wb.create_sheet("My notes")
    notes["A1"] = "Checked against the vendor's data"
    notes["A1"].font = Font(bold=True, color="FF0000")
    notes["B3"] = "=Belt!B5*2"
    notes["C3"].fill = PatternFill("solid", fgColor="FFFF00")
    notes.column_dimensions["A"].width = 55
    notes.merge_cells("A5:C5")
    dv = DataValidation(type="list", formula1='"yes,no"')
    notes.add_data_validation(dv)
    dv.add("D3")
    wb.defined_names["my_width"] = DefinedName("my_width", attr_text="'My notes'!$B$3")
    path = tmp_path / "design.xlsx"
    wb.save(path)
    return path


def cells(ws) -> dict:
    return {c.coordinate: (c.value, c.font.b, c.font.color.rgb if c.font.color else None, c.fill.fgColor.rgb,
                           c.number_format, c.border.left.style)
            for row in ws.iter_rows() for c in row if c.value is not None or c.has_style}


def sheet_state(ws) -> dict:
    return {"cells": cells(ws), "merged": sorted(str(r) for r in ws.merged_cells.ranges),
            "widths": {k: d.width for k, d in ws.column_dimensions.items()},
            "validations": sorted((str(d.sqref), d.type, d.formula1, d.formula2) for d in ws.data_validations.dataValidation),
            "cf": sorted((str(cf.sqref), len(cf.rules)) for cf in ws.conditional_formatting),
            "print": (ws.page_setup.orientation, ws.print_title_rows, ws.oddFooter.right.text)}


def charts_xml(path: Path) -> list[str]:
    with zipfile.ZipFile(path) as z:
        return [z.read(n).decode() for n in sorted(z.namelist()) if n.startswith("xl/charts/chart")]


def find_row(ws, label):
    return next(r for r in ws.iter_rows() if r[0].value == label)


# -- a fresh workbook from TOML -------------------------------------------------------------------
def test_toml_run_writes_inputs_and_result_sheets(tmp_path, bc101):
    design, result = bc101
    out = tmp_path / "out" / "bc101.xlsx"
    write_results(None, out, design, result, None)
    wb = openpyxl.load_workbook(out)
    assert wb.sheetnames[-3:] == RESULTS
    assert wb.active.title == "Design Summary"
    assert result_sheets_in(wb) == set(RESULTS)
    from conveyor_calc.workbook.reader import read_workbook
    assert read_workbook(out) == design  # the input sheets hold the design


def find_label(ws, label):
    """The cells right of ``label``, wherever on the sheet it is (the Summary has two panels)."""
    for row in ws.iter_rows():
        for c in row:
            if c.value == label:
                return [ws.cell(row=c.row, column=c.column + k) for k in range(7)]
    raise AssertionError(f"{label!r} not on {ws.title}")


def test_design_summary_label_value_unit(tmp_path, bc101):
    design, result = bc101
    out = tmp_path / "s.xlsx"
    write_results(None, out, design, result, None)
    ws = openpyxl.load_workbook(out)["Design Summary"]
    assert ws["A1"].value == "BC101: Design Summary"
    assert "Project: Clermont Coal Mine IPCC" in ws["A2"].value
    assert [c.value for c in find_label(ws, "Width")[:4]] == ["Width", 1800, "mm", "input"]
    assert [c.value for c in find_label(ws, "Design capacity")[:3]] == ["Design capacity", pytest.approx(10700), "t/h"]
    row = find_label(ws, "Effective tension F_U, running")
    full = result.case("iso5048", "full")
    assert row[1].value == pytest.approx(full.effective_tension_N / 1e3)
    assert row[6].value == "kN"
    assert find_label(ws, "Tensions and power by load case: ISO 5048")
    assert find_label(ws, "Take-up force (sized)")[3].value == "ISO 5048"


def test_static_tensions_per_station_and_breakdown(tmp_path, bc101):
    design, result = bc101
    out = tmp_path / "s.xlsx"
    write_results(None, out, design, result, None)
    ws = openpyxl.load_workbook(out)["Static Tensions"]
    head = find_row(ws, "Station")
    titles = [c.value for c in head if c.value]
    assert titles[:5] == ["Station", "Strand", "Chainage (m)", "Elevation (m)", "Distance along the belt (m)"]
    assert titles[5:] == ["Full load", "Empty belt", "Inclines loaded", "Declines loaded"]
    frame = result.to_frame()
    first = head[0].row + 1
    for i, station in enumerate(frame["station"]):
        assert ws.cell(row=first + i, column=1).value == station
        assert ws.cell(row=first + i, column=6).value == pytest.approx(frame["iso5048/full"][i])
    row = find_row(ws, "Lift resistance F_St")
    assert row[1].value == pytest.approx(result.case("iso5048", "full").lift_resistance_N / 1e3)
    assert any(r[0].value == "Resistances per segment: Full load (kN)" for r in ws.iter_rows())


def test_checks_pass_fail_with_conditional_formatting(tmp_path, bc101):
    design, result = bc101
    out = tmp_path / "s.xlsx"
    write_results(None, out, design, result, None)
    ws = openpyxl.load_workbook(out)["Checks"]
    # the checks that decide the design: the governing method's (only iso5048 was run here)
    rows = []
    for r in ws.iter_rows(min_row=9, values_only=True):
        if not r[0] or r[7] not in ("PASS", "FAIL"):
            break
        rows.append(r)
    from conveyor_calc.verdict import verdict
    v = verdict(result)
    assert len(rows) == v.count == len(result.checks) + len(result.design_checks)
    first = v.checks[0]  # failing first
    assert rows[0][0] == first.name and rows[0][2] == ("ISO 5048" if first.method else None)
    rules = [(str(cf.sqref), rule.formula) for cf in ws.conditional_formatting for rule in cf.rules]
    assert (f"H9:H{8 + len(rows)}", ['"PASS"']) in rules and (f"H9:H{8 + len(rows)}", ['"FAIL"']) in rules
    # written without the design's scenarios run: a pass is not claimed, the sheet says what is missing
    assert ws["A5"].value.startswith("VERDICT: FAILS" if v.failing else "VERDICT: INCOMPLETE")
    assert v.failing or all(s.name in ws["A5"].value for s in design.scenarios)
    assert [r[7] for r in rows] == sorted((r[7] for r in rows), reverse=False)  # FAIL sorts before PASS


def test_tension_chart_is_native_with_axis_titles_and_legend(tmp_path, bc101):
    design, result = bc101
    out = tmp_path / "s.xlsx"
    write_results(None, out, design, result, None)
    xml = charts_xml(out)
    assert len(xml) == 1  # one method run: no comparison chart
    chart = xml[0]
    assert "BC101: belt tension by load case, ISO 5048 (governing)" in chart
    assert "Belt tension (kN)" in chart and "Chainage from the tail (m, horizontal, as in the profile)" in chart
    assert "<legend>" in chart and "<scatterChart>" in chart and "<legendPos val=\"b\"" in chart
    # four load cases, the starting tensions of full load, three limit lines (sag, allowed running and
    # starting), then one marker series per named station (left out of the legend); the tail and the
    # loading point 10 m on share one label
    named = {"tail / loading point", "concave curve", "drive 1", "drive 2", "take-up"}
    assert chart.count("<ser>") == 8 + len(named)
    assert chart.count("<legendEntry>") == len(named)
    assert "'Static Tensions'!$C$" in chart  # x: the chainage column


def test_toml_run_does_not_overwrite_a_workbook_with_other_sheets(tmp_path, bc101, workbook):
    design, result = bc101
    before = workbook.read_bytes()
    with pytest.raises(DesignError) as e:
        write_results(None, workbook, design, result, None)
    assert "'My notes'" in str(e.value)
    assert workbook.read_bytes() == before


# -- rerunning a workbook --------------------------------------------------------------------------
def test_rerun_replaces_only_the_result_sheets(workbook, bc101):
    design, result = bc101
    original = openpyxl.load_workbook(workbook)
    before = {n: sheet_state(original[n]) for n in original.sheetnames}
    names_before = {n: d.attr_text for n, d in original.defined_names.items()}

    write_results(workbook, workbook, design, result, None)
    first = openpyxl.load_workbook(workbook)
    assert first.sheetnames == original.sheetnames + RESULTS
    for name in original.sheetnames:
        assert sheet_state(first[name]) == before[name], name
    assert {n: d.attr_text for n, d in first.defined_names.items()} == names_before
    results_1 = {n: sheet_state(first[n]) for n in RESULTS}
    charts_1 = charts_xml(workbook)

    # the user moves the results, adds a sheet after them, edits a result sheet; rerun
    first.move_sheet("Checks", offset=-len(first.sheetnames) + 2)
    first.create_sheet("After")["A1"] = "kept"
    first["Design Summary"]["A1"] = "edited by hand"
    first.save(workbook)
    order = first.sheetnames
    write_results(workbook, workbook, design, result, None)
    second = openpyxl.load_workbook(workbook)
    assert {n: sheet_state(second[n]) for n in RESULTS} == results_1
    assert charts_xml(workbook) == charts_1
    assert second["After"]["A1"].value == "kept"
    assert set(second.sheetnames) == set(order)
    for name in original.sheetnames:
        assert sheet_state(second[name]) == before[name], name


def test_cli_run_workbook_writes_back_and_with_out(workbook, tmp_path, capsys):
    assert main(["run", str(workbook), "--methods", "iso5048", "--quiet", "--no-dynamics"]) == 0
    assert openpyxl.load_workbook(workbook).sheetnames[-3:] == RESULTS
    out = tmp_path / "copy.xlsx"
    before = workbook.read_bytes()
    assert main(["run", str(workbook), "--methods", "iso5048", "--quiet", "--no-dynamics", "--out", str(out)]) == 0
    assert workbook.read_bytes() == before
    assert "My notes" in openpyxl.load_workbook(out).sheetnames


def test_a_user_sheet_with_a_result_name_is_not_replaced(workbook, bc101):
    design, result = bc101
    wb = openpyxl.load_workbook(workbook)
    wb.create_sheet("Checks")["A1"] = "my checks"
    wb.save(workbook)
    before = workbook.read_bytes()
    with pytest.raises(DesignError) as e:
        write_results(workbook, workbook, design, result, None)
    assert "sheet 'Checks'" in str(e.value)
    assert workbook.read_bytes() == before


# -- content openpyxl would drop ---------------------------------------------------------------------
def test_refuses_in_place_when_a_picture_would_be_lost(workbook, tmp_path, bc101):
    design, result = bc101
    from PIL import Image as PILImage
    png = tmp_path / "logo.png"
    PILImage.new("RGB", (20, 10), "red").save(png)
    wb = openpyxl.load_workbook(workbook)
    wb["My notes"].add_image(Image(str(png)), "E5")
    wb.save(workbook)
    before = workbook.read_bytes()
    with pytest.raises(DesignError) as e:
        write_results(workbook, workbook, design, result, None)
    msg = e.value.render()
    assert "1 picture on sheet 'My notes'" in msg and "--out" in msg
    assert workbook.read_bytes() == before
    out = tmp_path / "results.xlsx"
    write_results(workbook, out, design, result, None)  # into another file: allowed
    assert openpyxl.load_workbook(out).sheetnames[-3:] == RESULTS


def test_lossy_content_lists_vba_pivots_and_foreign_charts(tmp_path, workbook):
    path = tmp_path / "x.xlsx"
    with zipfile.ZipFile(workbook) as z, zipfile.ZipFile(path, "w") as out:
        for n in z.namelist():
            out.writestr(n, z.read(n))
        out.writestr("xl/vbaProject.bin", b"\0" * 10)
        out.writestr("xl/pivotCache/pivotCacheDefinition1.xml", "<x/>")
    lost = files.lossy_content(path, set(), ".xlsx")
    assert "VBA macros (the output is not .xlsm)" in lost
    assert "pivot caches (pivot tables)" in lost
    assert "VBA macros (the output is not .xlsm)" not in files.lossy_content(path, set(), ".xlsm")


def test_our_own_charts_do_not_block_a_rerun(workbook, bc101):
    design, result = bc101
    write_results(workbook, workbook, design, result, None)
    assert files.lossy_content(workbook, result_sheets_in(workbook), ".xlsx") == []


# -- atomic writes --------------------------------------------------------------------------------------
def test_an_interrupted_write_leaves_the_original_intact(workbook, bc101, monkeypatch):
    design, result = bc101
    before = workbook.read_bytes()

    def broken_save(self, filename):
        Path(filename).write_bytes(b"half a workbook")
        raise KeyboardInterrupt

    monkeypatch.setattr(openpyxl.Workbook, "save", broken_save)
    with pytest.raises(KeyboardInterrupt):
        write_results(workbook, workbook, design, result, None)
    assert workbook.read_bytes() == before
    assert sorted(p.name for p in workbook.parent.iterdir()) == ["design.xlsx"]


# -- dynamic scenarios -----------------------------------------------------------------------------------
def synthetic_frames():
    t = np.arange(0.0, 20.0001, 0.5)
    ts = pd.DataFrame({"time_s": t})
    for station, base in (("tail", 120.0), ("take-up", 125.0), ("drive 1 in", 600.0)):
        ts[f"tension_kN@{station}"] = base + 40 * np.sin(t / 3)
        ts[f"velocity_m_s@{station}"] = np.minimum(t / 10, 1) * 5.75
    ts["takeup_travel_m"] = 0.2 * np.sin(t / 4)
    env = pd.DataFrame({"station": ["tail out", "C1", "drive 1 in", "tail in"],
                        "distance_m": [0.0, 450.0, 1821.4, 3642.9],
                        "max_tension_kN": [150.0, 200.0, 700.0, 150.0],
                        "min_tension_kN": [90.0, 100.0, 500.0, 95.0],
                        "static_tension_kN": [120.8, 144.2, 621.0, 120.8]})
    return ts, env


def test_dynamic_sheet_from_synthetic_frames():
    ts, env = synthetic_frames()
    wb = openpyxl.Workbook()
    ws = wb.active
    write_dynamic_sheet(ws, "braking", ts, env)
    head = find_row(ws, "Time (s)")
    titles = [c.value for c in head if c.value]
    assert titles[:4] == ["Time (s)", "Belt tension at tail (kN)", "Belt velocity at tail (m/s)",
                          "Belt tension at take-up (kN)"]
    assert "Take-up travel (m)" in titles and "Largest tension (kN)" in titles
    first = head[0].row + 1
    assert ws.cell(row=first + 4, column=1).value == 2.0
    assert ws.cell(row=first + 4, column=2).value == pytest.approx(120 + 40 * np.sin(2 / 3))
    summary = {r[0].value: r[1].value for r in ws.iter_rows(max_row=12) if r[0].value}
    assert summary["Largest tension, at drive 1 in"] == 700.0
    assert summary["Least tension, at tail out"] == 90.0
    titles = sorted(c.title.tx.rich.p[0].r[0].t for c in ws._charts)
    assert titles == ["braking: belt tension at the stations", "braking: belt velocity at the stations",
                      "braking: take-up travel", "braking: tension envelope along the belt"]
    axis = {c.title.tx.rich.p[0].r[0].t: c.y_axis.title.tx.rich.p[0].r[0].t for c in ws._charts}
    assert axis["braking: take-up travel"] == "Take-up travel (m)"
    assert axis["braking: belt velocity at the stations"] == "Belt velocity (m/s)"


def test_dynamic_results_get_a_sheet_each_through_the_registry(tmp_path, bc101):
    design, result = bc101
    assert list(RESULT_WRITERS) == ["summary", "static", "checks", "dynamic"]
    ts, env = synthetic_frames()
    out = tmp_path / "d.xlsx"
    write_results(None, out, design, result, {"braking": (ts, env), "start: full?": (ts, env)})
    wb = openpyxl.load_workbook(out)
    assert wb.sheetnames[-2:] == ["Dyn braking", "Dyn start_ full_"]
    assert len(charts_xml(out)) == 1 + 2 * 4
    write_results(out, out, design, result, {"braking": (ts, env)})  # a rerun with one scenario less
    assert openpyxl.load_workbook(out).sheetnames[-1] == "Dyn braking"


def test_dynamic_sheet_needs_its_columns():
    ts, env = synthetic_frames()
    with pytest.raises(ValueError, match="time_s"):
        write_dynamic_sheet(openpyxl.Workbook().active, "x", ts.drop(columns="time_s"), env)
