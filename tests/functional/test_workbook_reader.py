"""Reading a design from a filled template: round trips, names and labels, units, formulas,
and every kind of bad workbook (exit 2 with Sheet!Cell (label): found X, expected Y)."""

import copy
import re
import zipfile
from pathlib import Path

import openpyxl
import pytest

from conveyor_calc.cli import main
from conveyor_calc.formats.toml_io import load_toml
from conveyor_calc.model import DesignError
from conveyor_calc.model.build import design_from_dict, design_to_dict
from conveyor_calc.workbook.reader import read_workbook
from conveyor_calc.workbook.template import filled_template

from conftest import worked_example_dict

ROOT = Path(__file__).resolve().parents[2]
BC101 = ROOT / "samples" / "bc101.toml"


@pytest.fixture(scope="module")
def bc101():
    return load_toml(BC101)


@pytest.fixture
def filled(tmp_path, bc101):
    path = tmp_path / "bc101.xlsx"
    filled_template(design_to_dict(bc101)).save(path)
    return path


def problems(path) -> list[str]:
    with pytest.raises(DesignError) as e:
        read_workbook(path)
    return [str(p) for p in e.value.problems]


def row_of(ws, label: str) -> int:
    """The row of a scalar field by its label (the layout follows the model, so rows move)."""
    return next(r[0].row for r in ws.iter_rows() if r[0].value == label)


def set_field(wb, sheet: str, label: str, value, unit=None) -> None:
    ws = wb[sheet]
    r = row_of(ws, label)
    ws.cell(row=r, column=2, value=value)
    if unit is not None:
        ws.cell(row=r, column=3, value=unit)


def edit(path, fn):
    wb = openpyxl.load_workbook(path)
    fn(wb)
    wb.save(path)
    return path


# -- round trips -----------------------------------------------------------------------------------
def test_round_trip_toml_template_filled_imported_equals_the_toml_design(filled, bc101):
    assert read_workbook(filled) == bc101


def test_committed_bc101_workbook_is_the_toml_design(bc101):
    """If this fails: python samples/make_samples.py"""
    assert read_workbook(ROOT / "samples" / "bc101.xlsx") == bc101


def test_round_trip_of_every_optional_part(tmp_path):
    data = worked_example_dict()
    data["standard"] = {"method": "iso5048", "f": 0.02, "secondary": {"skirt_length_m": 6, "cleaners": 2}}
    data["special"] = [{"name": "plough", "force_kN": 1.5, "chainage_m": 500, "strand": "return"}]
    data["return_profile"] = [{"chainage_m": 0, "elevation_m": -1}, {"chainage_m": 1000, "elevation_m": -1}]
    data["brakes"] = [{"name": "B1", "pulley": "drive", "count": 2, "torque_kNm": 1.2}]
    data["belt"]["cover_rubber"] = {"storage_modulus_MPa": 8, "loss_factor": 0.2, "equilibrium_modulus_MPa": 3,
                                    "prony": [[0.001, 4.0], [0.1, 2.5]]}
    data["scenarios"] = [{"name": "start", "kind": "start", "ramp_s": 30},
                         {"name": "trip", "kind": "aborted_start", "trip_at_s": 5}]
    data["profile"] = [{"chainage_m": float(x), "elevation_m": 0.01 * x} for x in range(0, 1001, 10)]  # 101 rows
    design = design_from_dict(design_to_dict(design_from_dict(copy.deepcopy(data))))  # display-unit precision
    path = tmp_path / "all.xlsx"
    filled_template(design_to_dict(design)).save(path)
    assert read_workbook(path) == design


def test_coefficient_switch_without_secondary(tmp_path):
    design = design_from_dict(design_to_dict(design_from_dict(worked_example_dict())))
    path = tmp_path / "w.xlsx"
    filled_template(design_to_dict(design)).save(path)
    wb = openpyxl.load_workbook(path)
    switch = next(r for r in wb["Standard"].iter_rows() if r[0].value == "Secondary resistances")
    assert switch[1].value == "coefficient"
    assert read_workbook(path) == design


# -- names, labels, rows ---------------------------------------------------------------------------
def test_inputs_are_found_by_label_when_the_names_are_deleted(filled, bc101):
    def drop(wb):
        for n in list(wb.defined_names):
            if n.startswith(("belt.", "material.", "profile.")):
                del wb.defined_names[n]
    assert read_workbook(edit(filled, drop)) == bc101


def test_the_former_headings_of_unlabelled_columns_still_import(tmp_path):
    """Templates before session 4 headed three table columns with their keys ('Force kn',
    'Chainage m', 'Duration s'); the headings now say 'Force', 'Chainage', 'Duration'. A
    workbook with the old headings and no defined names must still read the same."""
    data = worked_example_dict()
    data["special"] = [{"name": "plough", "force_kN": 1.5, "chainage_m": 500, "strand": "return"}]
    data["scenarios"] = [{"name": "start", "kind": "start", "duration_s": 45}]
    design = design_from_dict(design_to_dict(design_from_dict(copy.deepcopy(data))))
    path = tmp_path / "old.xlsx"
    filled_template(design_to_dict(design)).save(path)
    old = {"Force": "Force kn", "Chainage": "Chainage m", "Duration": "Duration s"}

    def former(wb):
        for n in list(wb.defined_names):
            if n.startswith(("special.", "scenarios.")):
                del wb.defined_names[n]
        seen = set()
        for sheet in ("Standard", "Scenarios"):
            for row in wb[sheet].iter_rows():
                for c in row:
                    if c.value in old and (sheet, c.value) not in seen:
                        seen.add((sheet, c.value))
                        c.value = old[c.value]
        assert {v for _, v in seen} >= {"Force", "Duration"}
    got = read_workbook(edit(path, former))
    assert got.standard.special == design.standard.special != ()
    assert got.scenarios[0].duration_s == pytest.approx(45.0)


def test_a_name_moved_by_inserted_rows_is_followed(filled, bc101):
    """Excel moves a defined name when rows are inserted above it; the importer follows the name."""
    def move(wb):
        ws = wb["Belt"]
        ws["H40"] = 2000
        ws["I40"] = "mm"
        wb.defined_names["belt.width_mm"].attr_text = "'Belt'!$H$40"
        wb.defined_names["belt.width_mm.unit"].attr_text = "'Belt'!$I$40"
    assert read_workbook(edit(filled, move)).belt.width_m == pytest.approx(2.0)


def test_rows_typed_below_a_named_table_still_count(filled, bc101):
    def shrink(wb):
        for key in ("chainage_m", "elevation_m", "name"):
            dn = wb.defined_names[f"profile.{key}"]
            col = dn.attr_text.split("$")[1]
            dn.attr_text = f"'Profile'!${col}$8:${col}$10"  # three rows named, six filled
    assert read_workbook(edit(filled, shrink)).profile == bc101.profile


def test_empty_rows_in_a_table_are_ignored(filled, bc101):
    def gap(wb):
        ws = wb["Profile"]
        cols = range(1, ws.max_column + 1)  # every column of the table (radius_m is the 4th)
        for r in range(13, 8, -1):  # move points 2.. one row down, leaving row 9 empty
            for c in cols:
                ws.cell(row=r + 1, column=c).value = ws.cell(row=r, column=c).value
        for c in cols:
            ws.cell(row=9, column=c).value = None
    design = read_workbook(edit(filled, gap))
    assert design.profile == bc101.profile


# -- units, text values, formulas -------------------------------------------------------------------
def test_imperial_units_in_the_unit_column_are_converted(filled):
    def imperial(wb):
        set_field(wb, "Belt", "Belt width B", 72, "in")
        set_field(wb, "Belt", "Belt speed v", 1130, "fpm")
        set_field(wb, "Belt", "Belt mass per metre", 41.66, "lb/ft")
        set_field(wb, "Belt", "Belt rating (breaking strength)", 14275, "PIW")
        set_field(wb, "Material", "Design capacity", 11795, "stph")
        set_field(wb, "Material", "Bulk density", 112.4, "pcf")
        set_field(wb, "Standard", "Ambient temperature", 77, "°F")
        ws = wb["Drives"]
        col = next(c.column for c in ws[6] if c.value == "Motor power (each)")
        ws.cell(row=8, column=col, value=1810)
        ws.cell(row=7, column=col, value="hp")
    design = read_workbook(edit(filled, imperial))
    assert design.belt.width_m == pytest.approx(1.8288)
    assert design.belt.speed_m_s == pytest.approx(5.7404)
    assert design.belt.mass_kg_m == pytest.approx(62.0, rel=1e-3)
    assert design.belt.rating_N_m == pytest.approx(2.4999e6, rel=1e-3)
    assert design.material.capacity_kg_s * 3.6 == pytest.approx(10700, rel=1e-3)
    assert design.material.bulk_density_kg_m3 == pytest.approx(1800, rel=1e-3)
    assert design.drives[0].motor_power_W == pytest.approx(1349.7e3, rel=1e-3)
    assert design.criteria.ambient_temperature_C == pytest.approx(25.0)


def test_a_value_with_its_unit_in_the_cell(filled):
    def inline(wb):
        wb["Belt"]["B5"] = "72 in"
        wb["Belt"]["B12"] = "5.75"
    design = read_workbook(edit(filled, inline))
    assert design.belt.width_m == pytest.approx(1.8288)
    assert design.belt.speed_m_s == 5.75


def test_formulas_without_stored_values_are_evaluated(filled):
    def formulas(wb):
        wb["Belt"]["H1"] = 900
        set_field(wb, "Belt", "Belt width B", "=H1*2")
        set_field(wb, "Belt", "Belt speed v", "=ROUND(23/4,2)")
        set_field(wb, "Material", "Design capacity", "=Belt!H1*11+800")
        set_field(wb, "Idlers", "Idler spacing", "=idlers.return.spacing_m/2")  # a defined name
    design = read_workbook(edit(filled, formulas))
    assert design.belt.width_m == pytest.approx(1.8)
    assert design.belt.speed_m_s == 5.75
    assert design.material.capacity_kg_s * 3.6 == pytest.approx(10700)
    assert design.carry_idlers.spacing_m == 1.5


def _store_value(path: Path, sheet_xml: str, coord: str, value: str) -> None:
    """Give a formula cell a stored (cached) value, as Excel would on save."""
    with zipfile.ZipFile(path) as z:
        parts = {n: z.read(n) for n in z.namelist()}
    xml = parts[sheet_xml].decode()
    xml, n = re.subn(rf'(<c r="{coord}"[^>]*>)(<f>[^<]*</f>)<v\s*/?>(</v>)?', rf"\1\2<v>{value}</v>", xml)
    assert n == 1, xml[:500]
    parts[sheet_xml] = xml.encode()
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in parts.items():
            z.writestr(name, data)


def test_the_stored_value_of_a_formula_is_used(filled):
    edit(filled, lambda wb: wb["Belt"].__setitem__("B5", "=NOTAFUNCTION(1)"))
    sheet = f"xl/worksheets/sheet{openpyxl.load_workbook(filled).sheetnames.index('Belt') + 1}.xml"
    _store_value(filled, sheet, "B5", "1600")
    assert read_workbook(filled).belt.width_m == pytest.approx(1.6)


# -- bad workbooks -----------------------------------------------------------------------------------
SPEED_ROW = 12


def test_every_problem_at_once_sheet_cell_label_found_expected(filled):
    assert row_of(openpyxl.load_workbook(filled)["Belt"], "Belt speed v") == SPEED_ROW
    def spoil(wb):
        set_field(wb, "Belt", "Belt speed v", "fast")
        wb["Belt"]["C7"] = "furlong/fortnight"
        wb["Belt"]["B8"] = "=1/0"
        wb["Belt"]["B9"] = "=NOSUCHFUNCTION(2)"
        wb["Profile"]["A9"] = "abc"
        wb["Idlers"]["B5"], wb["Idlers"]["C5"] = 80, "ft"
    found = problems(edit(filled, spoil))
    assert found == [
        "Belt!C7 (Belt rating (breaking strength), unit): found 'furlong/fortnight' (a unit of speed), "
        "expected a unit of force per width such as kN/m, N/mm or PIW",
        "Belt!B8 (Belt mass per metre): found the error value #DIV/0! (from the formula =1/0), expected a value",
        "Belt!B9 (Belt elastic modulus E): found the formula =NOSUCHFUNCTION(2), which has no stored value and could "
        "not be evaluated: the function NOSUCHFUNCTION is not supported, expected a value, or a formula that can be "
        "evaluated (open and save the workbook in Excel or LibreOffice to store its values)",
        f"Belt!B{SPEED_ROW} (Belt speed v): found 'fast', expected a number from 0.05 to 15 (m/s)",
        "Idlers!B5 (Idler spacing): found 80 ft (= 24.384 m), expected a number from 0.1 to 20 (m)",
        "Profile!A9 (Chainage): found 'abc', expected a number from -100000 to 100000 (m)",
    ]


def test_a_missing_sheet_is_named(filled):
    found = problems(edit(filled, lambda wb: wb.remove(wb["Take-up"])))
    assert len(found) == 1
    assert found[0].startswith("'Take-up' (sheet): found no sheet named 'Take-up'")


def test_a_cross_reference_problem_points_at_the_cell(filled):
    found = problems(edit(filled, lambda wb: wb["Drives"].__setitem__("B8", "no such pulley")))
    assert found[0].startswith("Drives!B8 (Drive pulley): found 'no such pulley', expected the name of a pulley")


def test_unknown_unit_text(filled):
    found = problems(edit(filled, lambda wb: wb["Belt"].__setitem__("C5", "zorks")))
    assert found == ["Belt!C5 (Belt width B, unit): found 'zorks', expected a unit of the same kind as mm: "
                     "mm, m, in or ft"]


@pytest.mark.parametrize("content, expected", [
    (b"conveyor, belt\n1,2\n", "a file that is not a workbook"),
    (b"PK\x03\x04 truncated zip", "a damaged or non-workbook file"),
    (b"", "an empty file"),
    (b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1" + b"\0" * 600 + "EncryptedPackage".encode("utf-16-le") + b"\0" * 600,
     "a password-protected (encrypted) workbook"),
])
def test_files_that_are_not_usable_workbooks(tmp_path, content, expected):
    path = tmp_path / "bad.xlsx"
    path.write_bytes(content)
    found = problems(path)
    assert len(found) == 1 and expected in found[0], found


def test_a_workbook_that_is_no_template(tmp_path):
    wb = openpyxl.Workbook()
    wb.active["A1"] = "my own calculation"
    wb.save(tmp_path / "x.xlsx")
    found = problems(tmp_path / "x.xlsx")
    assert "without the template's input sheets" in found[0] and "conveyor convert" in found[0]


@pytest.mark.parametrize("spoil, text", [
    (lambda wb: wb.remove(wb["Belt"]), "found no sheet named 'Belt'"),
    (lambda wb: wb["Belt"].__setitem__("B5", "wide"), "Belt!B5 (Belt width B): found 'wide'"),
    (lambda wb: wb["Belt"].__setitem__("C5", "zorks"), "found 'zorks'"),
    (lambda wb: wb["Belt"].__setitem__("B5", "=1/0"), "#DIV/0!"),
])
def test_cli_bad_workbooks_exit_2_with_the_cell(filled, capsys, spoil, text):
    edit(filled, spoil)
    assert main(["run", str(filled), "--methods", "iso5048", "--no-dynamics"]) == 2
    err = capsys.readouterr().err
    assert text in err and "Traceback" not in err


def test_cli_missing_and_encrypted_files_exit_2(tmp_path, capsys):
    assert main(["check", str(tmp_path / "nope.xlsx")]) == 2
    assert "no such file" in capsys.readouterr().err
    enc = tmp_path / "locked.xlsx"
    enc.write_bytes(b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1" + b"\0" * 100 + "EncryptionInfo".encode("utf-16-le"))
    assert main(["check", str(enc)]) == 2
    assert "password" in capsys.readouterr().err


def test_cli_check_and_run_a_workbook(filled, capsys):
    assert main(["check", str(filled)]) == 0
    assert "valid design 'BC101'" in " ".join(capsys.readouterr().out.split())
