"""The dynamics screen (tui/screens/dynamics.py) driven by the pilot on a shortened bc101.

The design's scenarios are cut to a few simulated seconds on 50 m elements, so a run takes a
fraction of a second; one 3600 s start (several seconds) is there only to be cancelled.
"""

from __future__ import annotations

import asyncio
import dataclasses

import numpy as np
import pytest
from textual.app import App
from textual.widgets import DataTable, SelectionList

from conveyor_calc import load_design
from conveyor_calc.static.run import run_static
from tui.messages import DynamicRunsFinished
from tui.screens.dynamics import DynamicsScreen, default_stations
from tui.widgets.dyn_checks import DynVerdictBar
from tui.widgets.dyn_map import SHADES, DynTensionMap, block_max, levels
from tui.widgets.dyn_plot import DynPlot, min_max_decimate
from tui.widgets.dyn_progress import clock, remaining_s

from .conftest import SAMPLES, sync, wait_until

#: a dynamic run is waited for as long as this file's own helper used to (600 x 0.05 s); the
#: shared helper's 20 s default is sized for a static run
RUN_TIMEOUT_S = 30.0


def short_design():
    d = load_design(SAMPLES / "bc101.toml")
    brake, start = d.scenarios[0], d.scenarios[1]
    scenarios = (dataclasses.replace(brake, duration_s=4.0), dataclasses.replace(start, duration_s=4.0, ramp_s=3.0),
                 dataclasses.replace(start, name="long start", duration_s=3600.0, ramp_s=60.0))
    return dataclasses.replace(d, scenarios=scenarios,
                               dynamics=dataclasses.replace(d.dynamics, element_length_m=50.0, output_interval_s=0.2))


@pytest.fixture(scope="module")
def case():
    d = short_design()
    return d, run_static(d)


@pytest.fixture(scope="module")
def braking_result(case):
    from conveyor_calc.dynamics.scenarios import simulate_scenario
    d, s = case
    return simulate_scenario(d, s, d.scenarios[0])


class DynApp(App):
    """The smallest app around the screen: it records what the screen reports."""

    def __init__(self, design, static, results=None):
        super().__init__()
        self.design, self.static, self.results = design, static, results
        self.finished: list[DynamicRunsFinished] = []

    def on_mount(self) -> None:
        self.push_screen(DynamicsScreen(self.design, self.static, self.results))

    def on_dynamic_runs_finished(self, message: DynamicRunsFinished) -> None:
        self.finished.append(message)


# -- whole workflows --------------------------------------------------------------------------
@sync
async def test_run_a_scenario_to_the_end_and_see_its_results(case):
    d, s = case
    app = DynApp(d, s)
    async with app.run_test(size=(100, 32)) as pilot:
        screen = app.screen
        assert isinstance(screen, DynamicsScreen)
        assert screen.focused.id == "dyn-scenarios"
        await pilot.press("r")  # nothing selected: runs the highlighted (first) scenario
        await wait_until(pilot, lambda: app.finished, timeout_s=RUN_TIMEOUT_S)
        await pilot.pause()
        msg = app.finished[0]
        assert list(msg.results) == ["braking"] and msg.cancelled == ()
        res = msg.results["braking"]
        assert screen.results["braking"] is res
        # the verdict bar counts the failing checks of this result, in words
        n_bad = sum(not c.passed for c in res.checks)
        text = str(screen.query_one(DynVerdictBar).render())
        if n_bad:
            assert f"FAILS {n_bad} of {len(res.checks)}" in text
        else:
            assert f"passes all {len(res.checks)}" in text
        # every check is a row, failing ones first
        table = screen.query_one("#dyn-checks", DataTable)
        assert table.row_count == len(res.checks)
        statuses = [str(table.get_row_at(i)[0]) for i in range(table.row_count)]
        assert statuses == sorted(statuses, key=lambda x: "pass" in x)
        assert sum("FAIL" in x for x in statuses) == n_bad
        # the tension plot shows the chosen stations, the map holds every element and time
        plot = screen.query_one("#dyn-plot-tension", DynPlot)
        assert plot._labels == screen.selected_stations()
        assert screen.query_one(DynTensionMap)._tension_kN.shape == res.element_tension_N.shape
        assert "done 1" in str(screen.query_one("#dyn-progress-what").render())
        for k, tab in enumerate(("tab-speed", "tab-takeup", "tab-drive", "tab-envelope", "tab-map", "tab-checks")):
            await pilot.press(str(k + 2))
            assert screen.query_one("#dyn-tabs").active == tab
        await pilot.pause()


@sync
async def test_start_another_and_cancel_it(case):
    d, s = case
    app = DynApp(d, s)
    async with app.run_test(size=(100, 32)) as pilot:
        screen = app.screen
        await pilot.press("down", "down", "space")  # select the 3600 s scenario only
        assert screen.query_one("#dyn-scenarios", SelectionList).selected == ["long start"]
        await pilot.press("r")
        await wait_until(pilot, lambda: screen._progress_state[2] > 0.0, timeout_s=RUN_TIMEOUT_S)
        await pilot.press("c")
        await wait_until(pilot, lambda: app.finished, timeout_s=RUN_TIMEOUT_S)
        await pilot.pause()
        msg = app.finished[0]
        assert msg.cancelled == ("long start",)
        assert "long start" not in msg.results and "long start" not in screen.results
        assert screen._progress_state[2] < 1.0  # stopped inside the run, not at its end
        assert not screen.run_active
        assert "cancelled" in str(screen.query_one(DynVerdictBar).render())
        assert str(screen.query_one("#dyn-scenarios", SelectionList).get_option_at_index(2).prompt).startswith("⊘")
        # a new run after the cancel works (deselect the long one: the highlighted one runs)
        await pilot.press("space", "up", "up", "r")
        await wait_until(pilot, lambda: len(app.finished) == 2, timeout_s=RUN_TIMEOUT_S)
        assert list(app.finished[1].results) == ["braking"] and app.finished[1].cancelled == ()


@sync
async def test_leaving_the_screen_cancels_and_still_reports(case):
    d, s = case
    app = DynApp(d, s)
    async with app.run_test(size=(100, 32)) as pilot:
        screen = app.screen
        await pilot.press("down", "down", "space", "r")
        await wait_until(pilot, lambda: screen._progress_state[2] > 0.0, timeout_s=RUN_TIMEOUT_S)
        await pilot.press("escape")
        await wait_until(pilot, lambda: app.finished, timeout_s=RUN_TIMEOUT_S)
        assert not isinstance(app.screen, DynamicsScreen)
        assert app.finished[0].cancelled == ("long start",) and app.finished[0].results == {}


@sync
async def test_a_failing_core_is_reported_not_crashed(case, monkeypatch):
    import conveyor_calc.dynamics.scenarios as scenarios

    def broken(*args, **kwargs):
        raise FloatingPointError("element 12 went unstable")

    monkeypatch.setattr(scenarios, "simulate_scenario", broken)
    d, s = case
    app = DynApp(d, s)
    async with app.run_test(size=(100, 32)) as pilot:
        screen = app.screen
        await pilot.press("r")
        await wait_until(pilot, lambda: app.finished, timeout_s=RUN_TIMEOUT_S)
        await pilot.pause()
        assert app.finished[0].results == {} and app.finished[0].cancelled == ("braking",)
        assert "element 12 went unstable" in str(screen.query_one("#dyn-progress-what").render())
        assert not screen.run_active


@sync
async def test_the_scenarios_start_from_the_static_solution_the_cli_uses(case, braking_result):
    """The editor's quick static result (the governing method and ISO 5048) and a result with
    only another method both give the scenario the CLI gets from ``run_static(design)``."""
    d, _ = case
    other = next(m for m in ("cema", "analytical") if m != d.criteria.governing_method)
    for static in (run_static(d, tuple(dict.fromkeys((d.criteria.governing_method, "iso5048")))),
                   run_static(d, (other,))):
        app = DynApp(d, static)
        async with app.run_test(size=(100, 32)) as pilot:
            await pilot.press("r")
            await wait_until(pilot, lambda: app.finished, timeout_s=RUN_TIMEOUT_S)
            res = app.finished[0].results["braking"]
            assert res.method == braking_result.method  # the fixture ran from run_static(d), as the CLI
            assert res.max_tension_N == braking_result.max_tension_N
            assert [c.passed for c in res.checks] == [c.passed for c in braking_result.checks]


@sync
async def test_switch_stations(case, braking_result):
    d, s = case
    app = DynApp(d, s, {"braking": braking_result})
    async with app.run_test(size=(100, 32)) as pilot:
        screen = app.screen
        names = list(braking_result.station_tension_N)
        assert screen.selected_stations() == default_stations(names, list(braking_result.drive_force_N))
        plot = screen.query_one("#dyn-plot-tension", DynPlot)
        before = list(plot._labels)
        await pilot.press("s")
        assert screen.focused.id == "dyn-stations"
        await pilot.press("space")  # toggle the first station
        await pilot.pause()
        first = names[0]
        after = list(plot._labels)
        assert (first in before) != (first in after)
        assert after == screen.selected_stations()
        # the velocity plot follows, for the stations that have a velocity
        speed = screen.query_one("#dyn-plot-speed", DynPlot)
        assert speed._labels == [n for n in after if n in braking_result.station_velocity_m_s]
        # the station's plotted tension is its history in kN
        label = after[0]
        i = plot._labels.index(label)
        assert np.isclose(plot._datasets[i].y.max(), braking_result.station_tension_N[label].max() / 1e3)


@sync
async def test_the_plots_fit_the_event_and_w_shows_the_whole_run(case):
    """A 40 s braking run whose belt is at rest after about 15 s: the time plots and the map
    end where the command line's plots end (ScenarioResult.plot_end_s: at rest + 30 % or 5 s),
    w shows the whole run and w again the event; the notes say which."""
    from conveyor_calc.dynamics.scenarios import simulate_scenario
    d, s = case
    res = simulate_scenario(d, s, dataclasses.replace(d.scenarios[0], duration_s=40.0))
    at_rest = res.events["at rest"]
    assert at_rest < 25.0  # else this case tests nothing
    end = res.plot_end_s
    assert end == pytest.approx(max(1.3 * at_rest, at_rest + 5.0))
    app = DynApp(d, s, {"braking": res})
    async with app.run_test(size=(120, 40)) as pilot:
        screen = app.screen
        await pilot.pause()
        plot = screen.query_one("#dyn-plot-tension", DynPlot)
        # the map holds the output times up to the window's end; the plots, decimated to the
        # screen's columns, end within a column of it
        map_to = float(screen.query_one(DynTensionMap)._time_s[-1])
        assert end - 0.5 <= map_to <= end
        shown_to = max(float(ds.x.max()) for ds in plot._datasets)
        assert end - 1.0 <= shown_to <= end
        assert "(w: whole run)" in str(screen.query_one("#dyn-note-speed").render())
        await pilot.press("w")
        await pilot.pause()
        assert max(float(ds.x.max()) for ds in plot._datasets) > 39.0
        assert screen.query_one(DynTensionMap)._tension_kN.shape == res.element_tension_N.shape
        assert "whole run" in str(screen.query_one("#dyn-note-speed").render())
        await pilot.press("w")
        await pilot.pause()
        assert max(float(ds.x.max()) for ds in plot._datasets) == pytest.approx(shown_to)


@sync
async def test_earlier_results_are_shown_at_once_and_escape_leaves(case, braking_result):
    d, s = case
    app = DynApp(d, s, {"braking": braking_result})
    async with app.run_test(size=(80, 24)) as pilot:
        screen = app.screen
        assert screen.shown == "braking"
        assert screen.query_one("#dyn-checks", DataTable).row_count == len(braking_result.checks)
        # 24 rows are too few for two plots: the Drive tab shows the slip, f flips to the force
        await pilot.press("4")
        await pilot.pause()
        force, slip = screen.query_one("#dyn-plot-force"), screen.query_one("#dyn-plot-slip")
        assert slip.styles.display == "block" and force.styles.display == "none"
        await pilot.press("f")
        await pilot.pause()
        assert slip.styles.display == "none" and force.styles.display == "block"
        await pilot.press("escape")
        await pilot.pause()
        assert not isinstance(app.screen, DynamicsScreen)
        assert app.finished == []  # nothing ran


@sync
async def test_monochrome_renders_with_markers_and_shades(case, braking_result, monkeypatch):
    """NO_COLOR: the screen renders (textual-hires-canvas's unstyled segments once crashed
    Textual's monochrome filter), plot lines become markers and the map shade characters."""
    monkeypatch.setenv("NO_COLOR", "1")
    d, s = case
    app = DynApp(d, s, {"braking": braking_result})
    async with app.run_test(size=(80, 24)) as pilot:
        screen = app.screen
        assert app.no_color
        await pilot.pause()
        plot = screen.query_one("#dyn-plot-tension", DynPlot)
        assert plot.monochrome and all(type(ds).__name__ == "ScatterPlot" for ds in plot._datasets)
        await pilot.press("6")
        await pilot.pause()
        m = screen.query_one(DynTensionMap)
        assert m.shade
        from tui.widgets.dyn_map import LEFT_AXIS
        cells = "".join(m.render_line(y).text[LEFT_AXIS:] for y in range(m.size.height - 3))
        assert cells and set(cells) <= set(SHADES)  # every cell a shade character
        assert SHADES[-1] in cells and len(set(cells)) >= 3  # the peak, and tension varying


# -- the widgets' arithmetic, against values worked out by hand -----------------------------------
def test_block_max_takes_the_largest_of_each_block():
    a = np.arange(24, dtype=float).reshape(4, 6)  # rows 0..3, each row 6 consecutive numbers
    g = block_max(a, 2, 3)
    # blocks: rows {0,1} x cols {0,1},{2,3},{4,5}: maxima 7, 9, 11; rows {2,3}: 19, 21, 23
    assert g.tolist() == [[7, 9, 11], [19, 21, 23]]
    assert block_max(a, 10, 10).shape == (4, 6)  # never larger than the data


def test_shade_map_rises_with_tension_in_monochrome():
    """A tension that grows along the belt, the same at all times, reads as shades from blank
    to full block left to right on every row."""
    t = np.linspace(0, 10, 40)
    x = np.linspace(0, 1000, 60)
    T = np.tile(np.linspace(10, 500, 60), (40, 1))
    assert levels(np.array([10.0, 500.0]), 10, 500, len(SHADES)).tolist() == [0, len(SHADES) - 1]

    class MapApp(App):
        def compose(self):
            yield DynTensionMap(shade=True)

    async def go():
        app = MapApp()
        async with app.run_test(size=(50, 16)) as pilot:
            m = app.query_one(DynTensionMap)
            m.set_data(t, x, T, {"tail": 500.0})
            await pilot.pause()
            rows = [m.render_line(y).text for y in range(m.size.height)]
            grid = [r[7:] for r in rows[:m.size.height - 3]]
            for r in grid:
                ranks = [SHADES.index(ch) for ch in r.rstrip("\n")[:43]]
                assert ranks == sorted(ranks) and ranks[0] == 0 and ranks[-1] == len(SHADES) - 1
            assert "^tail" in rows[m.size.height - 3]
            assert "10 kN" in rows[-1] and "500 kN" in rows[-1]

    asyncio.run(go())


def test_min_max_decimation_keeps_the_extremes():
    x = np.linspace(0, 1, 10001)
    y = np.sin(40 * x) + (x == x[7777]) * 5.0  # a one-sample spike
    xs, ys = min_max_decimate(x, y, 50)
    assert len(xs) <= 100
    assert ys.max() == y.max() and ys.min() == y.min()
    assert np.all(np.diff(xs) > 0)


def test_clock_and_remaining_time():
    assert clock(0) == "0:00" and clock(75.4) == "1:15" and clock(3725) == "1:02:05"
    assert remaining_s(10.0, 0.25) == pytest.approx(30.0)  # a quarter took 10 s: 30 s to go
    assert remaining_s(1.0, 0.01) is None


@sync
async def test_a_take_up_that_did_not_move_is_said_in_words(case, braking_result):
    """bc101's winch holds during braking: the note said "travel range 0.000 m", which reads
    as a small travel rounded away; the axis under it read -0.0000."""
    d, s = case
    assert braking_result.takeup_travel_range_m == 0.0
    app = DynApp(d, s, results={"braking": braking_result})
    async with app.run_test(size=(80, 24)) as pilot:
        await pilot.press("3")
        await pilot.pause()
        note = str(app.screen.query_one("#dyn-note-takeup").render())
        assert note.startswith("the take-up did not move (allowed") and "0.000" not in note
