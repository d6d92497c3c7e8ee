"""The charts of the result sheets: one coordinate (chainage), limit lines, named stations,
the other methods on their own chart, sensible axis spans."""

import re
import zipfile
from pathlib import Path

import openpyxl

from conveyor_calc.formats.toml_io import load_toml
from conveyor_calc.static.run import run_static
from conveyor_calc.workbook.writer import write_results
from tests.functional.test_workbook_verdict import FakeScenario

ROOT = Path(__file__).resolve().parents[2]


def chart_xml(path: Path) -> list[str]:
    with zipfile.ZipFile(path) as z:
        return [z.read(n).decode() for n in sorted(z.namelist()) if n.startswith("xl/charts/chart")]


def test_static_chart_limit_lines_stations_and_methods_apart(tmp_path):
    design = load_toml(ROOT / "samples" / "bc101.toml")
    result = run_static(design, ("iso5048", "cema"))
    out = tmp_path / "c.xlsx"
    write_results(None, out, design, result, None)
    xml = chart_xml(out)
    main = next(x for x in xml if "belt tension by load case, ISO 5048 (governing)" in x)
    methods = next(x for x in xml if "Methods compared" in x)
    assert "Least tension for sag, carry (full load)" in main
    allowed = design.belt.breaking_strength_N / design.criteria.belt_safety_factor_required / 1e3
    assert f"breaking strength / {design.criteria.belt_safety_factor_required:g}" in main
    assert re.search(r'<(c:)?showSerName val="1"\s*/>', main)  # the stations labelled by their names
    assert "CEMA" not in main and "CEMA" in methods  # the other method on its own chart
    ws = openpyxl.load_workbook(out)["Static Tensions"]
    lines = {r[0]: r[2] for r in ws.iter_rows(values_only=True) if r[0] and isinstance(r[2], float)}
    key = f"Allowed tension, running: breaking strength / {design.criteria.belt_safety_factor_required:g}"
    assert abs(lines[key] - allowed) < 1e-6  # 2500 kN/m x 1.8 m / 6.7
    assert "largest tension" in ws["A4"].value and " at drive 1" in ws["A4"].value


def test_a_limit_far_above_the_tensions_is_named_not_drawn(tmp_path):
    design = load_toml(ROOT / "samples" / "downhill_regenerative.toml")
    result = run_static(design, ("iso5048",))
    out = tmp_path / "d.xlsx"
    write_results(None, out, design, result, None)
    (main,) = chart_xml(out)
    tmax = max(c.max_tension_N for c in result.cases.values()) / 1e3
    allowed = design.belt.breaking_strength_N / design.criteria.belt_safety_factor_required / 1e3
    assert allowed > 1.6 * tmax  # the premise: a lightly loaded belt
    assert "Allowed tension, running" not in main
    a4 = openpyxl.load_workbook(out)["Static Tensions"]["A4"].value
    assert "Allowed tension, running" in a4 and "off the chart" in a4


def test_a_constant_force_is_drawn_from_zero(tmp_path):
    """The fake scenario's take-up tension is 300 kN +- 1 N: the axis must start at 0, not
    magnify 2 N into the full height of the chart."""
    design = load_toml(ROOT / "samples" / "bc101.toml")
    result = run_static(design, ("iso5048",))
    out = tmp_path / "k.xlsx"
    write_results(None, out, design, result, {"braking": FakeScenario("braking", ())})
    ws = openpyxl.load_workbook(out)["Dyn braking"]
    chart = next(c for c in ws._charts if "take-up tension" in c.title.tx.rich.p[0].r[0].t.lower())
    assert chart.y_axis.scaling.min == 0.0 and chart.y_axis.scaling.max >= 300.0
    env = next(c for c in ws._charts if "envelope" in c.title.tx.rich.p[0].r[0].t)
    assert env.x_axis.title.tx.rich.p[0].r[0].t.startswith("Chainage from the tail")
