"""Defects found by using the TUI in a terminal (tmux, 80x24), each pinned by a pilot test."""

from __future__ import annotations

from textual.widgets import Static

from tui.document import same_value
from tui.widgets.editor import FieldSelect

from .conftest import main_ready, open_design, screen_text, show_group, start_screen, sync, type_into, wait_until

SIZE = (80, 24)


def test_an_int_and_a_float_of_equal_value_are_the_same_input():
    assert same_value(3, 3.0) and same_value(3.0, 3.0) and same_value("a", "a")
    assert not same_value(3, 3.5) and not same_value(True, 1) and not same_value(0, False)
    assert not same_value("3", 3)


@sync
async def test_looking_at_a_group_is_no_edit_and_saving_keeps_the_files_3_0(bc101_toml):
    """bc101 has ``spacing_m = 3.0  # ASSUMED`` under [idlers.return]: the editor shows it as
    ``3``; showing it made an undo step and a save rewrote the line as ``spacing_m = 3``."""
    line = "spacing_m = 3.0                  # ASSUMED"
    assert line in bc101_toml.read_text(encoding="utf-8")
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await show_group(pilot, screen, "Idlers")
        assert not screen.doc.can_undo
        await show_group(pilot, screen, "Material")
        await type_into(pilot, screen, "f-material--bulk_density_t_m3", "1.9")
        await pilot.press("ctrl+s")
        await wait_until(pilot, lambda: not screen.doc.dirty)
    assert line in bc101_toml.read_text(encoding="utf-8")


@sync
async def test_tab_from_the_group_list_lands_on_the_first_field(bc101_toml):
    """The form's scroll container took the focus first: one Tab showed nothing focused."""
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await show_group(pilot, screen, "Belt")
        await pilot.press("tab")
        await pilot.pause()
        assert app.focused is screen.query_one("#f-belt--width_mm")


@sync
async def test_down_on_a_choice_moves_to_the_next_field_and_enter_opens_it(bc101_toml):
    """Down on a Select opened its list: Up/Down through the fields got stuck there."""
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await show_group(pilot, screen, "Belt")
        sel = screen.query_one("#f-belt--type", FieldSelect)
        sel.focus()
        await pilot.press("down")
        await pilot.pause()
        assert not sel.expanded
        assert app.focused is screen.query_one("#f-belt--rating_kN_m")
        await pilot.press("up")
        await pilot.pause()
        assert app.focused is sel
        await pilot.press("enter")
        await pilot.pause()
        assert sel.expanded


@sync
async def test_passing_over_a_group_with_a_table_leaves_no_help_of_that_table(bc101_toml):
    """Arrowing down the group list past "Drives and brakes" left the brakes table's help
    (``brakes[0].name``) under the Take-up fields."""
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        groups = await show_group(pilot, screen, "Pulleys")
        for _ in range(2):
            await pilot.press("down")
            await pilot.pause(0.2)
        assert groups.get_option_at_index(groups.highlighted).id == "Take-up"
        await wait_until(pilot, lambda: screen.query_one("#editor")._shown == groups.highlighted)
        await pilot.pause()
        help_text = str(screen.query_one("#field-help", Static).render())
        assert "brakes[" not in help_text and "drives[" not in help_text


def test_a_rules_note_goes_with_the_name_and_the_unit_after_the_number():
    """The dynamics Checks tab showed ``>= 60 (edges slack below it at R 1000 m) kN``: the unit
    after the note, and a rule so wide that at 80 columns no check's name was in sight."""
    from tui.widgets.dyn_checks import split_rule
    assert split_rule(">= 60 (edges slack below it at R 1000 m)", "kN") == (
        ">= 60 kN", "(edges slack below it at R 1000 m)")
    assert split_rule("<= 5467 (R q g cos delta, 55 kg/m)", "kN") == ("<= 5467 kN", "(R q g cos delta, 55 kg/m)")
    assert split_rule(">= 4.47", "") == (">= 4.47", "")
    assert split_rule("<= 10 m", "m") == ("<= 10 m", "")


@sync
async def test_dynamic_checks_table_shows_the_names_at_80_columns():
    from types import SimpleNamespace

    from textual.app import App

    from conveyor_calc.static.results import Check
    from tui.widgets.dyn_checks import DynChecksTable

    checks = (Check("convex curve, carry: belt lift", 229.5, 5467.0, "kN", True,
                    "<= 5467 (R q g cos delta, 55 kg/m)", "full", "", "braking", "chainage 650 m"),
              Check("transient sag, carry (least tension)", 24.68, 68.3, "kN", False, ">= 68.3", "full", "",
                    "braking"))

    class One(App):
        def compose(self):
            yield DynChecksTable()

    app = One()
    async with app.run_test(size=(56, 8)) as pilot:  # the tab's width on an 80-column screen
        table = app.query_one(DynChecksTable)
        table.show(SimpleNamespace(checks=checks))
        await pilot.pause()
        widths = [c.get_render_width(table) for c in table.columns.values()]
        assert sum(widths) <= 56 - 2 and widths[-1] >= 25  # no sideways scrolling, room for the name
        row = [str(x) for x in table.get_row_at(1)]
        assert row[1].splitlines() == ["229.5 kN", "<= 5467 kN"]  # the value over the rule, unit after the number
        assert row[2].splitlines() == ["convex curve, carry: belt lift",
                                       "at chainage 650 m · (R q g cos delta, 55 kg/m)"]


@sync
async def test_selected_and_unselected_scenarios_differ_without_colour():
    """Textual's SelectionList draws ``X`` in every box; under NO_COLOR the dynamics screen
    showed two selected-looking scenarios when none was selected."""
    from textual.app import App
    from textual.widgets.selection_list import Selection

    from tui.widgets.marked_list import MarkedSelectionList

    class One(App):
        def compose(self):
            yield MarkedSelectionList(Selection("braking", "braking", True), Selection("start", "start", False))

    app = One()
    async with app.run_test(size=(30, 4)) as pilot:
        lst = app.query_one(MarkedSelectionList)
        await pilot.pause()
        lines = ["".join(seg.text for seg in lst.render_line(y)) for y in range(2)]
        assert "X" in lines[0].split("braking")[0]
        assert "X" not in lines[1].split("start")[0]
        lst.toggle("start")
        await pilot.pause()
        assert "X" in "".join(seg.text for seg in lst.render_line(1)).split("start")[0]


@sync
async def test_arrows_choose_in_the_export_and_quit_dialogs(bc101_toml):
    """Down in the Export dialog did nothing: Enter then exported the TOML, not the JSON."""
    from tui.screens.dialogs import ConfirmScreen, ExportScreen

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await pilot.press("f8")
        await wait_until(pilot, lambda: isinstance(app.screen, ExportScreen))
        await pilot.press("down")
        assert app.focused.id == "json"
        await pilot.press("down", "up")
        assert app.focused.id == "json"
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.screen is screen)
        await show_group(pilot, screen, "Belt")
        await type_into(pilot, screen, "f-belt--speed_m_s", "5")
        await pilot.press("ctrl+q")
        await wait_until(pilot, lambda: isinstance(app.screen, ConfirmScreen))
        first = app.focused
        await pilot.press("right")
        assert app.focused is not first and app.focused.parent is first.parent
        await pilot.press("left")
        assert app.focused is first
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.screen is screen)


@sync
async def test_the_file_picker_is_usable_at_80x24():
    """At 80x24 the picker's filter menu was nine columns wide, its label wrapped one letter a
    line, and the file list above it got no rows at all."""
    from textual.widgets import Select
    from textual_fspicker.parts import DirectoryNavigation

    from tui.screens.start import StartScreen

    async with start_screen(SIZE) as (app, pilot):
        await pilot.press("o")
        await wait_until(pilot, lambda: bool(app.screen.query(DirectoryNavigation)))
        await pilot.pause(0.2)
        files = app.screen.query_one(DirectoryNavigation)
        menu = app.screen.query_one("InputBar Select", Select)
        assert files.size.height >= 10
        assert menu.size.width >= 20 and menu.size.height <= 3
        await pilot.press("escape")
        await wait_until(pilot, lambda: isinstance(app.screen, StartScreen))


@sync
async def test_checks_tab_lists_the_input_problems_of_a_design_that_never_ran():
    """A fresh template workbook: the Design tab said "+27 more: F5 Checks lists them all",
    and the Checks tab was empty (it was only filled once a valid design had run)."""
    from tui.document import DesignDocument
    from tui.widgets.results import ChecksTable

    doc = DesignDocument.new()
    n = len(doc.validate().problems)
    assert n > 1
    async with start_screen(SIZE) as (app, pilot):
        await pilot.press("n")
        screen = await main_ready(pilot)
        assert screen.result is None
        await pilot.press("f5")
        await pilot.pause()
        table = screen.query_one(ChecksTable)
        assert table.row_count == len(screen.validation.problems) >= n
        assert str(table.get_row_at(0)[0]) == "INPUT"


@sync
async def test_at_80x24_the_verdict_bar_says_the_results_are_of_the_last_valid_design(bc101_toml):
    """The note came last in the bar and was cut off at 80 columns ("results of the last
    valid"), so a screen of stale results looked current."""
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await show_group(pilot, screen, "Belt")
        await type_into(pilot, screen, "f-belt--speed_m_s", "6.x")
        await wait_until(pilot, lambda: bool(screen.validation and screen.validation.problems)
                         and not screen.computing)
        await pilot.pause(0.3)
        top = "\n".join(screen_text(app).splitlines()[:5])
        assert "results of the last valid design" in top.replace("\n", " ")


@sync
async def test_at_80x24_every_unit_fits_and_no_label_runs_into_its_value(bc101_toml):
    """'percent' showed as 'percen'; 'Winch holds during braking' (26 characters in a
    26-column label) ran straight into its value ('brakingtrue')."""
    from tui.widgets.editor import FieldRow

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        for group in ("Belt", "Take-up", "Material"):
            await show_group(pilot, screen, group)
            for row in screen.query(FieldRow):
                label = row.query_one(".field-label")
                if row.spec.unit:
                    unit = row.query_one(".field-unit")
                    assert unit.content_region.width >= len(row.spec.unit), row.path
                # a gap between the label's text and the value's box
                assert label.content_region.right < row.query_one(".field-value").region.x, row.path


def test_changed_line_keeps_the_count_of_the_rest_inside_the_width():
    from tui.screens.main import changed_line
    a, b, c = "a" * 30, "b" * 30, "c" * 30
    line = changed_line([a, b, c], 90)  # 9 + 30 + 2 + 30 + 14 = 85 columns
    assert line == f"changed: {a}; {b}; +1 more (F4)" and len(line) <= 90
    assert changed_line([a, b, c], 84) == f"changed: {a}; +2 more (F4)"
    assert changed_line([a, b, c], 200) == f"changed: {a}; {b}; {c}"
    assert changed_line([a * 3, b], 78).startswith(f"changed: {a * 3}; +1 more")  # one item always shows
    assert changed_line([], 78) == ""
    assert changed_line([a, b, c], 60, keep=2) == f"changed: {a}; {b}; +1 more (F4)"


@sync
async def test_at_80x24_the_status_line_fits(bc101_toml):
    """'methods: iso5048 (governing iso5048); press ctrl+t to add cema, analytical · 5 ms' and
    'changed: ...; +4 more (Results tab)' were cut at 80 columns (the time, the count)."""
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        status = screen.query_one("#status", Static)
        width = status.content_region.width
        assert " ms · methods: " in str(status.render()) and len(str(status.render())) <= width
        await show_group(pilot, screen, "Belt")
        await type_into(pilot, screen, "f-belt--speed_m_s", "6")
        await main_ready(pilot, runs=2)
        text = str(status.render())
        assert text.startswith("changed: ") and "more (F4)" in text and len(text) <= width


@sync
async def test_plot_tab_under_no_color_does_not_crash(copy_sample, monkeypatch):
    """NO_COLOR=1, F7: AttributeError in Textual's monochrome filter (an empty canvas line
    without a style) and the app died; the dynamics plots had the repair, this one did not."""
    monkeypatch.setenv("NO_COLOR", "1")
    async with open_design(copy_sample("short_horizontal.toml"), SIZE) as (app, pilot, screen):
        await pilot.press("f7")
        await pilot.pause(0.5)
        assert "distance along the belt" in screen_text(app)
    assert app.return_code in (None, 0)


def test_the_maps_colour_scale_leaves_room_for_its_top_label():
    """At 80 columns the Map tab's scale ended "617 kN (block maxim": the bar took one column
    too many."""
    from tui.widgets.dyn_map import DynTensionMap

    m = DynTensionMap(shade=False)
    for width in (54, 80, 120):
        for hi in (617.0, 1234.0, 98765.0):
            segs = m._scale(24.7, hi, 64, width)
            text = "".join(s.text for s in segs)
            assert text.endswith(f"{hi:,.0f} kN (block maxima)") and len(text) <= width


def _help_lists_key(key: str, text: str) -> bool:
    """Whether the help ``text`` shows ``key`` (a Textual key name) as a key: at the start of
    a cell, followed by the cell's padding or by ", " and another key."""
    import re
    if key.isdigit():  # the dynamics tabs 1..7 are one row
        return 1 <= int(key) <= 7 and re.search(r"(?:^|\s)1 … 7\s", text) is not None
    shown = {"question_mark": "?", "escape": "Escape", "enter": "Enter", "delete": "Delete"}.get(key, key)
    if re.fullmatch(r"f\d+", shown):
        shown = shown.upper()
    return re.search(rf"(?:^|(?<=[\s,])){re.escape(shown)}(?=\s{{2,}}|, )", text, re.MULTILINE) is not None


@sync
async def test_at_80x24_the_tabs_show_their_keys_and_each_key_opens_its_tab(bc101_toml):
    """The first screen a new user sees names the keys of the tabs (the footer has no room for
    F3-F7): each tab's title starts with its key, and the key opens that tab."""
    from tui.screens.main import MainScreen

    tab_keys = {b.key: b.action.split("'")[1] for b in MainScreen.BINDINGS if b.action.startswith("tab(")}
    assert len(tab_keys) == 5
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        tab_line = next(line for line in screen_text(app).splitlines() if "Results" in line and "Plot" in line)
        for key, tab in tab_keys.items():
            title = str(screen.query_one("#tabs").get_tab(tab).label)
            assert title.startswith(key.upper() + " "), title
            assert title in tab_line  # in sight at 80 columns
            await pilot.press(key)
            await pilot.pause()
            assert screen.query_one("#tabs").active == tab


@sync
async def test_at_80x24_the_help_shows_every_key_on_its_first_page(bc101_toml):
    """The help was a Markdown table with a rule between rows: at 80x24 it showed six keys a
    page (and wrapped 'ctrl+z,' from 'ctrl+y'). Every key of the app, the main screen, the
    tables and the dynamics screen must be in sight when it opens; the notes scroll."""
    from tui.app import ConveyorApp
    from tui.screens.dialogs import HelpScreen
    from tui.screens.dynamics import DynamicsScreen
    from tui.screens.main import MainScreen
    from tui.widgets.editor import DesignTable

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await pilot.press("f1")
        await wait_until(pilot, lambda: isinstance(app.screen, HelpScreen))
        await pilot.pause(0.3)
        box = app.screen.query_one(".help").region
        lines = screen_text(app).splitlines()[box.y:box.bottom]
        text = "\n".join(line[box.x:box.right] for line in lines)
        missing = [b.key for cls in (ConveyorApp, MainScreen, DesignTable, DynamicsScreen) for b in cls.BINDINGS
                   if not any(_help_lists_key(k, text) for k in b.key.split(","))]
        assert not missing, f"not in sight at 80x24: {missing}\n{text}"
        assert "Close (Escape)" not in text
        await pilot.press("end")  # the notes under the keys, and the button, scroll into sight
        await pilot.pause(0.2)
        assert "Close (Escape)" in screen_text(app)


def _y_labels(app) -> list[str]:
    """The y-axis tick labels of a plot at the screen's left edge (its 8-column margin)."""
    labels = [line[:8].strip() for line in screen_text(app).splitlines()]
    out = []
    for label in labels:
        try:
            float(label.replace(",", ""))
        except ValueError:
            continue
        out.append(label)
    return out


@sync
async def test_a_flat_signal_gets_a_range_and_no_axis_reads_negative_zero():
    """BC101 braking, Take-up tab: the winch holds, the travel is 0 all along, and the axis read
    0.00000, 0.00000, 0.00000, -0.0000, -0.0000 (textual-plot's +-1e-6 round a flat line)."""
    import re

    import numpy as np
    from textual.app import App

    from tui.widgets.dyn_plot import DynPlot, Series

    class One(App):
        def compose(self):
            yield DynPlot()

    t = np.linspace(0.0, 60.0, 301)
    for flat, near in ((0.0, 1.0), (483.0, 48.3)):
        app = One()
        async with app.run_test(size=(56, 20)) as pilot:
            plot = app.query_one(DynPlot)
            plot.show([Series("travel", t, np.full_like(t, flat))], "time (s)", "travel m")
            await pilot.pause()
            labels = _y_labels(app)
            assert len(labels) >= 3 and len(set(labels)) == len(labels), labels
            assert not [x for x in labels if re.fullmatch(r"-0(\.0*)?", x)], labels
            values = [float(x.replace(",", "")) for x in labels]
            assert min(values) <= flat - near / 2 and max(values) >= flat + near / 2, labels


def test_axis_ticks_a_rounding_error_below_zero_is_zero():
    from tui.widgets.dyn_plot import AxisTicks, flat_limits, no_negative_zero
    assert AxisTicks().get_labels_for_ticks([-1e-17, 0.5, 1.0]) == ["0.0", "0.5", "1.0"]
    assert no_negative_zero("-0") == "0" and no_negative_zero("-0.5") == "-0.5" and no_negative_zero("-") == "-"
    assert flat_limits([[1.0, 2.0]]) == (None, None)  # a signal that varies keeps textual-plot's scaling
    assert flat_limits([[4.0, 4.0]], (0.0, None)) == (0.0, None)  # 0..4 is a range
    assert flat_limits([[0.0, 0.0]], (0.0, None)) == (0.0, 1.0)


@sync
async def test_the_cell_dialog_says_required_or_the_default_from_the_spec_row(bc101_toml):
    """The cell dialog said "empty: the field's default" for every field, also for a required
    one (a profile point's chainage has no default)."""
    from tui.screens.dialogs import EditCellScreen
    from tui.widgets.editor import DesignTable

    async def hint(group, table_id, key):
        await show_group(pilot, screen, group, enter=True)
        table = screen.query_one(table_id, DesignTable)
        table.focus()
        table.move_cursor(row=0, column=[s.key for s in table.specs].index(key))
        await pilot.press("enter")
        await wait_until(pilot, lambda: isinstance(app.screen, EditCellScreen))
        await pilot.pause()
        text = " ".join(str(w.render()) for w in app.screen.query(Static))
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.screen is screen)
        return text

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        required = await hint("Profile", "#t-profile", "chainage_m")
        assert "required: it cannot be empty" in required and "default" not in required
        with_default = await hint("Drives", "#t-drives", "motor_speed_rpm")
        assert "empty: the default, 1490 rpm" in with_default
        optional = await hint("Pulleys", "#t-pulleys", "mass_kg")
        assert "empty: not given (optional)" in optional and "the default," not in optional


def test_an_empty_name_is_no_default_to_show():
    """A profile point's name defaults to '': the help line said "empty = default ."."""
    from conveyor_calc.workbook.layout import BLOCKS
    from tui.document import editable_specs
    from tui.widgets.editor import field_help

    block = next(b for b in BLOCKS if b.path == "profile")
    spec = next(s for s in editable_specs(block) if s.key == "name")
    assert spec.default == "" and "default" not in field_help(block, spec, 0)


@sync
async def test_at_80x24_the_description_wraps_and_all_of_it_can_be_edited(bc101_toml):
    """The Description was a 25-column input: at 80 columns "Face conveyor, Clermont I" and
    the rest out of sight."""
    desc = "Face conveyor, Clermont IPCC, stage 3B (Beavers, Morrison & Rea case study)"
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        w = screen.query_one("#f-conveyor--description")
        r = w.region
        lines = screen_text(app).splitlines()[r.y:r.bottom]
        assert " ".join(" ".join(line[r.x:r.right] for line in lines).split()) == desc
        # Up and Down go from field to field through it, as through an input
        checker = screen.query_one("#f-conveyor--checker")
        checker.focus()
        await pilot.press("down")
        assert app.focused is w
        await pilot.press("up")
        assert app.focused is checker
        # edit its end, Enter goes on to the next field, the design's undo takes the edit back
        w.focus()
        w.move_cursor(w.document.end)
        await pilot.press(*list(" rev B"))
        assert screen.doc.value("conveyor", "description") == desc + " rev B"
        await pilot.press("enter")
        assert app.focused is screen.query_one("#f-conveyor--client")
        assert screen.doc.value("conveyor", "description") == desc + " rev B"  # no line break
        await pilot.press("ctrl+z")
        await pilot.pause()
        assert screen.doc.value("conveyor", "description") == desc
        assert w.text == desc and screen.doc.can_redo  # the design's undo, not the text area's own
        # a pasted line break is a space: the value stays one line
        from textual import events
        w.focus()
        w.move_cursor(w.document.end)
        app.post_message(events.Paste("\nrev C\n"))  # as from the terminal: to the focused field
        await pilot.pause()
        assert screen.doc.value("conveyor", "description") == desc + " rev C"  # the line break at the end: gone
        await pilot.press("f6")  # a tab key, not the text area's "select line"
        assert screen.query_one("#tabs").active == "tensions"


@sync
async def test_at_80x24_a_long_field_help_is_shown_whole_and_its_field_stays_in_sight(bc101_toml):
    """The line under the form was two rows: a third of the fields' help was cut at 80 columns
    (the surcharge angle's ended "(area b^2 tan theta / 6")."""
    from tui.widgets.editor import field_help

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await show_group(pilot, screen, "Material")
        row = next(r for r in screen.query("FieldRow") if r.path == "material.surcharge_angle_deg")
        w = row.query_one(".field-value")
        w.focus()
        await pilot.pause(0.2)
        whole = field_help(row.block, row.spec)
        assert len(whole) > 2 * 78
        box = screen.query_one("#field-help").region
        lines = screen_text(app).splitlines()[box.y:box.bottom]
        assert " ".join(" ".join(line[box.x:box.right] for line in lines).split()) == " ".join(whole.split())
        form = screen.query_one("#form").region
        assert form.contains_region(w.region)


@sync
async def test_f3_goes_back_to_the_field_last_edited(bc101_toml):
    """Edit a field, F4 to see what changed, F3 back: the focus was on the group list, seven
    Downs away from the field."""
    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await show_group(pilot, screen, "Belt")
        w = await type_into(pilot, screen, "f-belt--speed_m_s", "6")
        await main_ready(pilot, runs=2)
        await pilot.press("f4")
        assert app.focused is screen.query_one("#results-scroll")
        await pilot.press("f3")
        assert app.focused is w


# -- 80 columns: the verdict, the checks, the methods' title; Up/Down inside the form ------------
#: a failing dynamic check as the scenarios report it, and two more failing checks
DYNAMIC_FAILS = (
    ("transient sag, carry (least tension)", 28.48, 71.0, "kN", ">= 71.0", "chainage 1120 m (carry)"),
    ("convex curve, carry: belt lift", 5600.0, 5467.0, "kN", "<= 5467 (R q g cos delta, 55 kg/m)", "chainage 650 m"),
    ("drive slip during the event", 0.9, 1.0, "", ">= 1", ""),
)


def _dynamic_result():
    from types import SimpleNamespace

    from conveyor_calc.static.results import Check
    checks = tuple(Check(n, v, lim, u, False, rule, "full", "", "braking", at)
                   for n, v, lim, u, rule, at in DYNAMIC_FAILS)
    return {"braking": SimpleNamespace(checks=checks, method="iso5048")}


def _shown_in(app, widget, column: int | None = None) -> str:
    """The words the screen shows inside ``widget``'s region, in reading order; for a
    DataTable's ``column`` (the last), only from where that column starts."""
    r = widget.region
    x = r.x
    if column is not None:
        x += sum(c.get_render_width(widget) for c in list(widget.columns.values())[:column])
    lines = screen_text(app).splitlines()[r.y:r.bottom]
    return " ".join(" ".join(line[x:r.right] for line in lines).split())


def test_a_short_verdict_keeps_the_first_checks_name_value_and_rule_at_any_width():
    from conveyor_calc.static.results import Check
    from tui.widgets.checks import failing_summary, lines_needed

    fails = [Check(n, v, lim, u, False, rule, "full", "", "braking", at) for n, v, lim, u, rule, at in DYNAMIC_FAILS]
    head = "✗ FAILS: 3 of 113 checks fail: "
    tails = (" · dynamic: 1 scenario (before the last edit: run again, ctrl+r)", " · dynamic: out of date (ctrl+r)")
    for width in (30, 40, 52, 78, 118, 200):
        text = failing_summary(head, fails, width, 3, tails, more_hint=" (F5 Checks)")
        assert lines_needed(text, width) <= 3 or width < 40, (width, text)
        assert "28.48 kN (rule >= 71.0 kN)" in text  # the value and the rule with its unit, never cut
        assert ("out of date" in text or "before the last edit" in text)  # the note is never dropped
    wide = failing_summary(head, fails, 200, 3, tails, more_hint=" (F5 Checks)")
    assert wide == (head + "transient sag, carry (least tension) [braking] at chainage 1120 m (carry): 28.48 kN "
                    "(rule >= 71.0 kN); convex curve, carry: belt lift [braking]: 5,600 kN (rule <= 5467 kN); "
                    "+1 more (F5 Checks)" + tails[0])
    # 78 columns (80 less the padding): the first check with where it is, the rest counted
    assert failing_summary(head, fails, 78, 3, tails, more_hint=" (F5 Checks)") == (
        head + "transient sag, carry (least tension) [braking] at chainage 1120 m (carry): 28.48 kN "
        "(rule >= 71.0 kN); +2 more (F5 Checks)" + tails[0])
    # 52 columns: the note said shorter, the check's place and case gone, its whole name still there
    assert failing_summary(head, fails, 52, 3, tails, more_hint=" (F5 Checks)") == (
        head + "transient sag, carry (least tension): 28.48 kN (rule >= 71.0 kN); +2 more (F5 Checks)" + tails[1])
    # 40 columns, narrower than any bar: at last the name is shortened, the value and the rule stay whole
    assert failing_summary(head, fails, 40, 3, tails, more_hint=" (F5 Checks)").startswith(head + "transie…: 28.48 kN")


@sync
async def test_at_80x24_the_verdict_bar_shows_a_failing_dynamic_checks_value_and_rule(bc101_toml):
    """With a dynamic check failing, the bar's third line was cut off at 80 columns before
    the check's value (and the input-problems note and the out-of-date note made it worse)."""
    from tui.widgets.results import VerdictBar

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        screen.dynamic_finished(_dynamic_result(), ())
        await show_group(pilot, screen, "Belt")
        await type_into(pilot, screen, "f-belt--speed_m_s", "6.x")  # an input problem, dynamics out of date
        await wait_until(pilot, lambda: bool(screen.validation and screen.validation.problems)
                         and not screen.computing)
        await pilot.pause(0.3)
        bar = screen.query_one(VerdictBar)
        shown = _shown_in(app, bar)
        assert bar.region.height == 3
        assert shown == " ".join(str(bar.render()).split())  # all of the bar's text is on the screen
        assert shown.startswith("1 input problem: results of the last valid design · ✗ FAILS: 3 of ")
        assert "transient sag, carry (least tension)" in shown and "28.48 kN (rule >= 71.0 kN)" in shown
        assert "before the last edit" in shown and "+2 more (F5 Checks)" in shown
        assert "chainage 1120 m" in bar.tooltip and "belt lift" in bar.tooltip  # every failing check in full


@sync
async def test_at_80x24_the_checks_tab_shows_every_check_name_whole(bc101_toml):
    """The names came after value and rule and ran off the right edge ("sag, carry strand,
    starting (least tensio"); case, method and where were out of sight."""
    from tui.widgets.results import ChecksTable

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        screen.dynamic_finished(_dynamic_result(), ())
        await pilot.press("f5")
        await pilot.pause(0.3)
        table = screen.query_one(ChecksTable)
        widths = [c.get_render_width(table) for c in table.columns.values()]
        assert sum(widths) <= table.size.width - 2  # nothing to scroll sideways to
        shown = _shown_in(app, table)
        v = screen.query_one("#verdict")
        assert v.has_class("-fail")
        first = DYNAMIC_FAILS[0]
        assert f"FAIL 28.48 kN {first[0]} >= 71.0 kN braking · iso5048 · at {first[5]}" in shown
        names = [str(table.get_row_at(i)[2]).splitlines()[0] for i in range(table.row_count)]
        visible = [n for n in names[:5]]
        assert all(n in shown for n in visible)
        assert "sag, carry strand, starting (least tension)" in names


@sync
async def test_at_80x24_the_dynamics_checks_tab_shows_the_names_whole():
    """The tab is 54 columns wide at 80: about 17 characters of each name showed."""
    from conveyor_calc.static.run import run_static

    from .test_dynamics_screen import DynApp, short_design
    from .test_dynamics_snapshots import made_up_result

    d = short_design()
    app = DynApp(d, run_static(d, ("iso5048",)), {"braking": made_up_result()})
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("7")
        await pilot.pause(0.3)
        table = app.screen.query_one("#dyn-checks")
        widths = [c.get_render_width(table) for c in table.columns.values()]
        assert sum(widths) <= table.size.width - 2
        shown = _shown_in(app, table, column=2)
        for c in made_up_result().checks:
            assert c.name in shown, c.name
        bar = _shown_in(app, app.screen.query_one("#dyn-verdict"))
        assert bar.startswith("✗ braking FAILS 2 of 4 checks: transient sag, carry (least tension): 20 kN "
                              "(rule >= 31.0 kN)")


def test_the_methods_title_is_one_line_however_few_methods():
    """With one method the table was narrower than its title: "... (l:" and "next load case)"
    on two lines, at 120 columns too."""
    import io

    from rich.console import Console

    from conveyor_calc import load_design
    from tui.compute import run
    from tui.widgets.results import methods_renderable

    from .conftest import SAMPLES
    result = run(load_design(SAMPLES / "bc101.toml"))
    assert len(result.methods) == 1
    out = io.StringIO()
    Console(width=118, file=out, color_system=None).print(methods_renderable(result))
    assert out.getvalue().splitlines()[0] == "Methods side by side, load case full (l: next load case)"


@sync
async def test_up_and_down_stay_in_the_form_and_the_help_line_follows_the_focus(bc101_toml):
    """Down from a group's last field went to the tab bar, and the line under the form kept
    that field's help."""
    from tui.widgets.editor import Editor, FieldInput

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        help_line = screen.query_one("#field-help", Static)
        assert str(help_line.render()) == Editor.GROUPS_HELP  # the group list has the focus
        await show_group(pilot, screen, "Material", enter=True)
        fields = [w for w in screen.focus_chain if screen.query_one("#form") in w.ancestors]
        assert app.focused is fields[0]
        await pilot.press("up")  # the first field: stays (the group list's Up changed the group)
        assert app.focused is fields[0]
        for _ in range(len(fields) + 3):
            await pilot.press("down")
        last = fields[-1]
        assert app.focused is last and isinstance(last, FieldInput)
        assert str(help_line.render()).startswith(f"{last.block.path}.{last.spec.key} — ")
        await pilot.press("up")
        prev = fields[-2]
        assert app.focused is prev
        assert str(help_line.render()).startswith(f"{prev.block.path}.{prev.spec.key} — ")
        # Tab still leaves the form; the help line does not go on about the field left behind
        await pilot.press("tab")
        await pilot.press("tab")
        assert screen.query_one("#editor") not in app.focused.ancestors
        assert str(help_line.render()) == ""


@sync
async def test_up_on_a_tables_first_row_goes_to_the_field_above(bc101_toml):
    """A table took Up and Down for its rows and never let the focus on: from a table the
    arrows went nowhere, where from a text field they go to the next field."""
    from tui.widgets.editor import DesignTable

    async with open_design(bc101_toml, SIZE) as (app, pilot, screen):
        await show_group(pilot, screen, "Belt", enter=True)
        table = screen.query_one("#t-belt--cover_rubber--prony", DesignTable)  # the group's last, empty
        fields = [w for w in screen.focus_chain if screen.query_one("#form") in w.ancestors]
        assert fields[-1] is table and table.row_count == 0
        table.focus()
        await pilot.pause()
        assert "prony" in str(screen.query_one("#field-help", Static).render())
        await pilot.press("down")  # the form's last: the focus stays
        assert app.focused is table
        await pilot.press("up")
        assert app.focused is fields[-2]
        await pilot.press("down")
        assert app.focused is table
        # a table with rows: the arrows go through its rows first
        await show_group(pilot, screen, "Profile")
        profile = screen.query_one("#t-profile", DesignTable)
        assert profile.row_count > 2
        profile.focus()
        await pilot.press("down", "down")
        assert app.focused is profile and profile.cursor_row == 2
        await pilot.press("up", "up")
        assert app.focused is profile and profile.cursor_row == 0


@sync
async def test_the_status_line_with_a_flipped_check_fits_at_100_columns(bc101_toml):
    """The flip and the first change were kept in full whatever the width: at 100 columns
    'changed: belt safety factor, running [full]: pass -> FAIL; Effective tension [full] +6.5 %
    (496.7' ran off the line, the count of the rest with it. Now the change by its percent,
    and the count only where it fits (the Results tab lists every change)."""
    async with open_design(bc101_toml, (100, 30)) as (app, pilot, screen):
        await show_group(pilot, screen, "Material")
        await type_into(pilot, screen, "f-material--capacity_t_h", "11500")
        await main_ready(pilot, runs=2)
        await wait_until(pilot, lambda: bool(screen._flips) and not screen.computing)
        status = screen.query_one("#status", Static)
        text = str(status.render())
        assert text.startswith("changed: belt safety factor, running [full]: pass -> FAIL; Effective tension [full] +")
        assert text.endswith(" %") and len(text) <= status.content_region.width
