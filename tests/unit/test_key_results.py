"""The key static results are one table in the core (``static.results.KEY_RESULTS``); the CLI,
the TUI's methods table and the workbook read it, so a quantity has one label, unit and
number of digits wherever it is shown. (The TUI's rows: tests/tui_app/test_compute.py and
the TUI snapshots.)"""

import dataclasses
import math
from pathlib import Path

import openpyxl
import pytest
from rich.console import Console

from conveyor_calc import load_design
from conveyor_calc.cli import render_static
from conveyor_calc.static.results import KEY, KEY_RESULTS, CaseResult, fmt_number, key_results
from conveyor_calc.static.run import run_static
from conveyor_calc.workbook import report
from conveyor_calc.workbook.writer import write_results

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bc101():
    design = load_design(ROOT / "samples" / "bc101.toml")
    return design, run_static(design, ("iso5048", "cema"))


def test_every_row_reads_a_case_attribute_in_si_with_a_unique_key():
    fields = {f.name for f in dataclasses.fields(CaseResult)}
    assert len(KEY) == len(KEY_RESULTS)
    for k in KEY_RESULTS:
        assert k.attr in fields, k.key
        assert k.scale == {"kN": 1e3, "kW": 1e3, "": 1.0}[k.unit], k.key
        assert k.part_of in ("", *KEY), k.key
        assert len(k.short) <= 25, k.key  # a terminal column
    with pytest.raises(KeyError):
        key_results("effective_tension", "no such result")


def test_value_text_and_number_format(bc101):
    _, result = bc101
    full = result.case("iso5048", "full")
    k = KEY["effective_tension"]
    assert k.value(full) == pytest.approx(full.effective_tension_N / 1e3)
    assert k.text(full) == f"{full.effective_tension_N / 1e3:,.1f}" and k.number_format == "#,##0.0"
    assert KEY["motor_power"].number_format == "#,##0" and KEY["equivalent_f"].number_format == "#,##0.0000"
    assert fmt_number(-0.04, 1) == "0.0" and fmt_number(-0.06, 1) == "-0.1" and fmt_number(math.nan, 1) == "-"
    assert KEY["effective_tension"].relative and not KEY["slip_margin"].relative


def test_the_cli_shows_the_short_labels_and_no_negative_zero(bc101):
    _, result = bc101
    console = Console(width=120, record=True)
    render_static(result, console)
    text = console.export_text()
    empty = text[text.index("load case: empty"):text.index("load case: inclines_loaded")]
    lift = next(line for line in empty.splitlines() if "│   lift " in line)
    assert "-0.0" not in lift  # the empty belt's lift is a round-off of zero
    for key in ("effective_tension", "T1", "slip_margin_start", "sag_min_tension_return"):
        k = KEY[key]
        line = next(line for line in text.splitlines() if f"│ {k.short} " in line)
        assert k.text(result.case("iso5048", "full")) in line, key
    # the parts of the main resistance under it, one row a part for every method
    full = text[:text.index("load case: empty")].splitlines()
    at = next(i for i, line in enumerate(full) if "main resistance" in line)
    assert "belt flexure" in full[at + 2] + full[at + 3] and "belt_flexure" not in text


def test_the_workbook_prints_the_report_labels(tmp_path, bc101):
    design, result = bc101
    out = tmp_path / "k.xlsx"
    write_results(None, out, design, result, None)
    wb = openpyxl.load_workbook(out)
    summary = [c.value for c in wb["Design Summary"]["F"] if isinstance(c.value, str)]
    labels = [k.label for k in report._CASE_ROWS]
    at = summary.index(labels[0])
    assert summary[at:at + len(labels)] == labels
    static = {r[0].value: r for r in wb["Static Tensions"].iter_rows() if isinstance(r[0].value, str)}
    for key in ("main_resistance", "lift_resistance", "effective_tension", "motor_power", "equivalent_f"):
        k = KEY[key]
        row = static[k.label]
        assert row[1].value == pytest.approx(k.value(result.case("iso5048", "full")))
        assert row[1].number_format == k.number_format
