"""Every workflow of the TUI driven by keys through Textual's pilot (no terminal needed)."""

from __future__ import annotations

from pathlib import Path

import openpyxl
import pytest
from textual.widgets import Input, OptionList

from conveyor_calc.model.design import Belt
from tui.screens.dialogs import ConfirmScreen, EditCellScreen, HelpScreen, PathScreen
from tui.screens.main import MainScreen
from tui.widgets.editor import DesignTable, FieldRow

from .conftest import ROOT, main_ready, open_design, show_group, start_screen, sync, text_of, type_into, wait_until

SIZE = (100, 32)


def test_the_tui_under_test_is_this_checkouts():
    """The tests import the ``tui`` next to them, not a package of the same name (this folder
    was once one) nor the checkout an editable install points at (in a git worktree)."""
    import conveyor_calc
    import tui
    import tui.app
    assert __package__ != "tui"
    for module in (tui, tui.app, conveyor_calc):
        assert Path(module.__file__).resolve().is_relative_to(ROOT), module.__file__
    assert Path(tui.__file__).resolve().parent == ROOT / "tui"


def _spec(key):
    return next(s for s in Belt.SPEC if s.key == key)


@sync
async def test_open_sample_from_the_start_screen_and_see_the_verdict():
    async with start_screen(SIZE) as (app, pilot):
        options = app.screen.query_one(OptionList)
        ids = [options.get_option_at_index(i).id for i in range(options.option_count)]
        target = next(i for i, x in enumerate(ids) if x and x.endswith("bc101.toml"))
        options.highlighted = target
        await pilot.press("enter")
        screen = await main_ready(pilot)
        bar = text_of(screen.query_one("#verdict"))
        # BC101 has scenarios that have not run: no pass is claimed before they have
        assert "NOT YET A VERDICT" in bar and "ctrl+r" in bar and "PASSES" not in bar
        assert screen.result is not None and screen.result.conveyor == "BC101"
        await pilot.press("f4")
        assert "Effective tension" in text_of(screen.query_one("#summary"))


@sync
async def test_a_failing_static_check_does_not_hide_the_scenarios_still_to_run(bc101_toml):
    """BC101 at 11,500 t/h fails its belt safety factor before any scenario has run: the bar
    said "the design has no dynamic scenarios", though BC101 has two waiting for ctrl+r."""
    async with open_design(bc101_toml, (120, 40)) as (app, pilot, screen):
        await show_group(pilot, screen, "Material", enter=True)
        runs = screen.runs
        await type_into(pilot, screen, "f-material--capacity_t_h", "11500")
        await wait_until(pilot, lambda: screen.runs > runs and not screen.computing)
        bar = text_of(screen.query_one("#verdict"))
        assert "FAILS" in bar
        assert "no dynamic scenarios" not in bar
        assert "2 dynamic scenarios not run (ctrl+r)" in bar


@sync
async def test_bad_value_message_then_fix_updates_results_and_what_changed(bc101_toml):
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        first = screen.result
        await show_group(pilot, screen, "Belt", enter=True)
        await type_into(pilot, screen, "f-belt--width_mm", "18x0")
        await wait_until(pilot, lambda: screen.validation is not None and screen.validation.problems
                         and not screen.computing)
        row = next(r for r in screen.query(FieldRow) if r.path == "belt.width_mm")
        msg = text_of(row.query_one(".field-error"))
        assert msg == f"found '18x0', expected {_spec('width_mm').expected()}"
        assert "INVALID" not in text_of(screen.query_one("#verdict"))  # last valid results stay
        assert "1 input problem" in text_of(screen.query_one("#verdict"))
        assert screen.result is first
        # fix it: a wider belt, the results are recomputed and the change is shown
        runs = screen.runs
        await type_into(pilot, screen, "f-belt--width_mm", "2000")
        await wait_until(pilot, lambda: screen.runs > runs and not screen.computing and not screen.validation.problems)
        assert screen.design.belt.width_m == pytest.approx(2.0)
        assert screen.result is not first
        assert not row.has_class("-invalid")
        assert "•" in app.sub_title  # unsaved marker


@sync
async def test_what_changed_after_more_capacity(bc101_toml):
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        old = screen.result.governing("full").effective_tension_N
        await show_group(pilot, screen, "Material", enter=True)
        runs = screen.runs
        await type_into(pilot, screen, "f-material--capacity_t_h", "12000")
        await wait_until(pilot, lambda: screen.runs > runs and not screen.computing)
        new = screen.result.governing("full").effective_tension_N
        assert new > old
        pct = (new - old) / old * 100
        status = text_of(screen.query_one("#status"))
        assert f"Effective tension [full] {pct:+.1f} %" in status
        summary = text_of(screen.query_one("#summary"))
        assert "What changed" in summary and f"{pct:+.1f} %" in summary


@sync
async def test_table_edit_add_duplicate_move_delete_and_undo(bc101_toml):
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        doc = screen.doc
        await show_group(pilot, screen, "Profile", enter=True)
        table = screen.query_one("#t-profile", DesignTable)
        assert app.focused is table
        n = len(doc.rows("profile"))
        table.move_cursor(row=1, column=1)  # elevation_m of point 1
        await pilot.press("enter")
        await wait_until(pilot, lambda: isinstance(app.screen, EditCellScreen))
        await pilot.press("ctrl+a", "ctrl+k", *list("-7"))
        assert "ok" in text_of(app.screen.query_one("#cell-msg"))
        await pilot.press("enter")
        await wait_until(pilot, lambda: isinstance(app.screen, MainScreen))
        assert doc.rows("profile")[1]["elevation_m"] == -7
        await pilot.press("c")  # duplicate: two points at one chainage is a problem the design names
        assert len(doc.rows("profile")) == n + 1
        await wait_until(pilot, lambda: not screen.computing and screen.validation.problems)
        assert any(p.path == "profile[2].chainage_m" for p in screen.validation.problems)
        await pilot.press("x")
        assert len(doc.rows("profile")) == n
        await pilot.press("ctrl+z")  # undo the delete
        assert len(doc.rows("profile")) == n + 1
        await pilot.press("ctrl+z", "ctrl+z")  # and the duplicate, and the edit
        assert len(doc.rows("profile")) == n and doc.rows("profile")[1]["elevation_m"] != -7
        await pilot.press("ctrl+y")
        assert doc.rows("profile")[1]["elevation_m"] == -7


@sync
async def test_save_toml_keeps_assumed_comments(bc101_toml):
    before = bc101_toml.read_text(encoding="utf-8")
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await show_group(pilot, screen, "Material", enter=True)
        await type_into(pilot, screen, "f-material--bulk_density_t_m3", "1.9")
        await pilot.press("ctrl+s")
        await wait_until(pilot, lambda: not screen.doc.dirty)
    after = bc101_toml.read_text(encoding="utf-8")
    assert after.count("ASSUMED") == before.count("ASSUMED")
    assert "bulk_density_t_m3 = 1.9          # ASSUMED: broken over-burden" in after


@sync
async def test_save_to_the_workbook_and_reopen_it(bc101_xlsx):
    async with open_design(bc101_xlsx, SIZE) as (app, pilot, screen):
        await show_group(pilot, screen, "Belt", enter=True)
        runs = screen.runs
        await type_into(pilot, screen, "f-belt--width_mm", "2000")
        await wait_until(pilot, lambda: screen.runs > runs and not screen.computing)
        await pilot.press("ctrl+s")
        await wait_until(pilot, lambda: not screen.doc.dirty, timeout_s=40)
    wb = openpyxl.load_workbook(bc101_xlsx)
    sheet, ref = next(iter(wb.defined_names["belt.width_mm"].destinations))
    assert wb[sheet][ref.replace("$", "")].value == 2000
    assert {"Design Summary", "Static Tensions", "Checks"} <= set(wb.sheetnames)
    from conveyor_calc import load_design
    assert load_design(bc101_xlsx).belt.width_m == pytest.approx(2.0)


@sync
async def test_refused_workbook_save_offers_save_as(bc101_xlsx, monkeypatch):
    from conveyor_calc.workbook import files
    monkeypatch.setattr(files, "lossy_content", lambda *a, **k: ["a picture on sheet 'Conveyor'"])
    async with open_design(bc101_xlsx, SIZE) as (app, pilot, screen):
        await pilot.press("ctrl+s")
        await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen), timeout_s=40)
        assert "a picture on sheet 'Conveyor'" in text_of(app.screen.query_one(".dialog-text"))
        await pilot.press("enter")  # "Save as…" has the focus
        await wait_until(pilot, lambda: isinstance(app.screen, PathScreen))
        target = bc101_xlsx.with_name("bc101_copy.toml")
        app.screen.query_one(Input).value = str(target)
        await pilot.press("enter")
        await wait_until(pilot, lambda: target.exists())
        assert screen.doc.path == target


async def _edit_then_quit(app, pilot, screen) -> None:
    """An unsaved edit (the belt speed), then ctrl+q: the confirm dialog is up."""
    await show_group(pilot, screen, "Belt", enter=True)
    await type_into(pilot, screen, "f-belt--speed_m_s", "5")
    await pilot.press("ctrl+q")
    await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen))


@sync
async def test_quit_with_unsaved_changes_asks_first(bc101_toml):
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await _edit_then_quit(app, pilot, screen)
        await pilot.press("escape")  # Escape closes the dialog: nothing happens
        await wait_until(pilot, lambda: isinstance(app.screen, MainScreen))
        assert app.is_running
        await pilot.press("ctrl+q")
        await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
        app.screen.query_one("#discard").press()
        await wait_until(pilot, lambda: not app.is_running)
    assert "speed_m_s = 5.75" in bc101_toml.read_text(encoding="utf-8")  # nothing was written


@sync
async def test_help_and_dynamic_results_message_reach_the_verdict(bc101_toml):
    from conveyor_calc.static.results import Check
    from tui.messages import DynamicRunsFinished

    class Result:  # what the dynamics screen hands over: something with checks
        checks = (Check("belt safety factor, dynamic", 3.0, 4.5, "", False, ">= 4.5"),)

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await pilot.press("f1")
        assert isinstance(app.screen, HelpScreen)
        await pilot.press("escape")
        await wait_until(pilot, lambda: isinstance(app.screen, MainScreen))
        app.post_message(DynamicRunsFinished({"braking": Result()}, ("start full",)))
        await wait_until(pilot, lambda: screen.dynamic_results is not None)
        bar = text_of(screen.query_one("#verdict"))
        assert "FAILS" in bar and "belt safety factor, dynamic [braking]" in bar
        assert "cancelled" in text_of(screen.query_one("#warnings"))


@sync
async def test_dynamics_key_without_the_dynamics_screen_says_so(bc101_toml, monkeypatch):
    import tui.screens.main as main
    monkeypatch.setattr(main, "dynamics_screen_class", lambda: None)
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await pilot.press("ctrl+r")
        await pilot.pause()
        assert isinstance(app.screen, MainScreen) and screen is app.screen
        assert any("not available yet" in n.message for n in app._notifications)


@sync
async def test_new_design_from_the_template_then_save_as_toml(tmp_path):
    async with start_screen(SIZE) as (app, pilot):
        await pilot.press("n")
        screen = await main_ready(pilot)
        assert screen.result is None and "INVALID" in text_of(screen.query_one("#verdict"))
        await pilot.press("f2")
        await wait_until(pilot, lambda: isinstance(app.screen, PathScreen))
        target = tmp_path / "mine.toml"
        app.screen.query_one(Input).value = str(target)
        await pilot.press("enter")
        await wait_until(pilot, lambda: target.exists())
    import tomllib
    assert "belt" in tomllib.loads(target.read_text(encoding="utf-8"))


@sync
async def test_quit_save_first_saves_then_quits(bc101_toml):
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await _edit_then_quit(app, pilot, screen)
        app.screen.query_one("#save").press()
        await wait_until(pilot, lambda: not app.is_running)
    assert "speed_m_s = 5\n" in bc101_toml.read_text(encoding="utf-8")
