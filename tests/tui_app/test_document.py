"""The editor's document without the screen: typed text, undo/redo, tables, TOML round trip."""

from __future__ import annotations

import tomllib

from conveyor_calc.model.build import design_from_dict
from conveyor_calc.model.design import Belt
from conveyor_calc.workbook.layout import BLOCK_BY_PATH
from tui.document import DesignDocument, parse_text


def test_typed_text_reads_as_the_toml_file_would():
    width = BLOCK_BY_PATH["belt"].spec("width_mm")
    assert parse_text(width, " 1800 ") == 1800 and isinstance(parse_text(width, "1800"), int)
    assert parse_text(width, "1.8e3") == 1800.0
    assert parse_text(width, "") is None  # empty: the field's default
    assert parse_text(width, "18x0") == "18x0"  # kept, so the validation names it
    assert parse_text(width, "nan") == "nan"  # not a finite number: reported, not accepted


def test_a_bad_value_gets_the_cli_message_with_field_unit_and_range(bc101_toml):
    doc = DesignDocument.open(bc101_toml)
    assert doc.validate().ok
    doc.set_text("belt", "width_mm", "abc")
    problems = doc.validate().problems
    spec = next(s for s in Belt.SPEC if s.key == "width_mm")
    assert [str(p) for p in problems] == [f"belt.width_mm: found 'abc', expected {spec.expected()}"]
    assert "(mm)" in spec.expected()
    doc.set_text("belt", "width_mm", "1800")
    assert doc.validate().ok


def test_undo_redo_and_keystrokes_into_one_field_are_one_step(bc101_toml):
    doc = DesignDocument.open(bc101_toml)
    before = doc.value("belt", "width_mm")
    for text in ("2", "20", "200", "2000"):
        doc.set_text("belt", "width_mm", text, coalesce=True)
    doc.set_text("material", "capacity_t_h", "9000")
    assert doc.dirty
    assert doc.undo() and doc.value("material", "capacity_t_h") != 9000
    assert doc.value("belt", "width_mm") == 2000
    assert doc.undo() and doc.value("belt", "width_mm") == before
    assert not doc.dirty and not doc.undo()
    assert doc.redo() and doc.value("belt", "width_mm") == 2000


def test_table_rows_add_delete_duplicate_reorder(bc101_toml):
    doc = DesignDocument.open(bc101_toml)
    names = [r.get("name") for r in doc.rows("pulleys")]
    n = len(names)
    at = doc.duplicate_row("pulleys", 0)
    assert at == 1 and len(doc.rows("pulleys")) == n + 1
    assert doc.rows("pulleys")[1] == doc.rows("pulleys")[0]
    # two pulleys of one name: the design's own cross-check names it
    assert not doc.validate().ok
    assert doc.delete_row("pulleys", 1) and [r.get("name") for r in doc.rows("pulleys")] == names
    assert doc.move_row("pulleys", 0, 1) == 1
    assert [r.get("name") for r in doc.rows("pulleys")][:2] == [names[1], names[0]]
    assert doc.move_row("pulleys", 0, -1) is None  # nothing above the first row
    new = doc.add_row("brakes")
    paths = {p.path for p in doc.validate().problems}
    assert f"brakes[{new}].name" in paths and f"brakes[{new}].torque_kNm" in paths


def test_emptied_optional_subtable_is_removed(bc101_toml):
    doc = DesignDocument.open(bc101_toml)
    rubber = doc.mapping["belt"]["cover_rubber"]
    for key in list(rubber):
        doc.set_value("belt.cover_rubber", key, None)
    assert "cover_rubber" not in doc.mapping["belt"]
    assert doc.validate().ok


def test_toml_save_keeps_comments_and_layout(bc101_toml):
    original = bc101_toml.read_text(encoding="utf-8")
    doc = DesignDocument.open(bc101_toml)
    doc.set_text("material", "bulk_density_t_m3", "1.9")
    doc.set_text("profile", "elevation_m", "-6", row=1)
    text = doc.toml_text()
    bc101_toml.write_text(text, encoding="utf-8")
    changed = [(a, b) for a, b in zip(original.splitlines(), text.splitlines()) if a != b]
    # only the two edited lines differ; the ASSUMED comment after the first stays on its line
    assert len(original.splitlines()) == len(text.splitlines())
    assert len(changed) == 2
    assert changed[0][1].startswith("bulk_density_t_m3 = 1.9") and "# ASSUMED" in changed[0][1]
    assert original.count("ASSUMED") == text.count("ASSUMED") > 10
    data = tomllib.loads(text)
    assert data["material"]["bulk_density_t_m3"] == 1.9 and data["profile"][1]["elevation_m"] == -6
    design_from_dict(data)


def test_new_design_lists_what_is_missing_and_saves_as_toml(tmp_path):
    doc = DesignDocument.new()
    v = doc.validate()
    assert not v.ok
    paths = {p.path for p in v.problems}
    assert "belt.width_mm" in paths and "conveyor.name" in paths
    p = tmp_path / "new.toml"
    p.write_text(doc.toml_text(), encoding="utf-8")
    assert tomllib.loads(p.read_text(encoding="utf-8"))["belt"] == doc.mapping["belt"]


def test_a_workbook_made_from_the_template_filled_in_the_tui_and_saved(tmp_path):
    """conveyor template -> open in the TUI (every required field reported missing) -> the
    inputs typed in -> saved: the workbook reads back as the same design."""
    import copy

    from conveyor_calc import load_design
    from conveyor_calc.workbook.template import write_template
    from tui import compute
    from tui.saving import save_workbook

    from .conftest import SAMPLES
    path = tmp_path / "mine.xlsx"
    write_template(path)
    doc = DesignDocument.open(path)
    assert not doc.validate().ok and "belt.width_mm" in {p.path for p in doc.validate().problems}
    wanted = DesignDocument.open(SAMPLES / "bc101.toml").mapping
    doc.mapping = copy.deepcopy(wanted)  # what typing every field in would give
    v = doc.validate()
    assert v.ok
    save_workbook(doc, path, v.design, compute.run(v.design), None)
    back = load_design(path)
    assert back == v.design
