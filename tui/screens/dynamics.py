"""The dynamics screen: choose scenarios, run them in a worker, watch, cancel, read the results.

Left: the design's ``[[scenarios]]`` (space selects for the run; the highlighted one is the one
shown), the progress of the run (elapsed and remaining time) and the stations to plot (the
list is the legend: each station keeps its colour and marker). Right: the verdict of the shown
scenario, then tabs: tension and velocity against time at the chosen stations, take-up travel,
drive force and slip, the envelope along the belt, the space-time map of tension, the checks.

The runs go on a thread worker (``conveyor_calc.dynamics.scenarios.simulate_scenario``); the
progress callback only stores the fraction, a UI timer shows it. Cancelling raises
:class:`RunCancelled` from inside that callback, so the core stops at its next progress call
(about every 1 % of the scenario). When a set of runs ends, finished or cancelled (also by
leaving the screen), the app gets :class:`tui.messages.DynamicRunsFinished` with every
scenario result the screen holds.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.message import Message
from textual.screen import Screen
from textual.widgets import Footer, SelectionList, Static, TabbedContent, TabPane
from textual.widgets.selection_list import Selection
from textual.worker import Worker, WorkerState, get_current_worker

from tui.messages import DynamicRunsFinished
from tui.widgets.dyn_checks import DynChecksTable, DynVerdictBar, fmt_value
from tui.widgets.dyn_map import DynTensionMap
from tui.widgets.dyn_plot import DynPlot, Series, series_style
from tui.widgets.dyn_progress import DynProgress, clock
from tui.widgets.marked_list import MarkedSelectionList

TABS = (("tab-tension", "Tension"), ("tab-speed", "Speed"), ("tab-takeup", "Take-up"), ("tab-drive", "Drive"),
        ("tab-envelope", "Envelope"), ("tab-map", "Map"), ("tab-checks", "Checks"))
PREPARING = "static design by every method"
SLIP_PLOT_CLIP = 4.0
COMPACT_HEIGHT = 34  # below this many rows the Drive tab shows force or slip, not both  # slip margins above this are drawn at it (an unloaded drive has an infinite one)


class RunCancelled(Exception):
    """Raised inside the core's progress callback to stop a cancelled run."""


def default_stations(names: list[str], drives: list[str]) -> list[str]:
    """The stations shown at first: take-up, tail, the drives, the first two low points or
    concave curves (as the PNG plots of ``formats/dynamic_plots.py``)."""
    keep = [n for n in names if n in ("take-up", "tail") or n in drives]
    keep += [n for n in names if n.startswith(("concave", "low point")) and n not in keep][:2]
    return keep or names[:4]


def static_for_dynamics(design, static):
    """The static solution the scenarios start from: the one ``conveyor run`` gives them.

    The dynamic model starts from the governing method's solution
    (``dynamics.scenarios._static_case``: one method sizes, judges and starts the dynamics).
    The TUI's editor always runs the governing method, so its result is used as it is; a
    result without the governing method (another caller's) is completed by
    ``run_static(design)``, as the CLI runs it, so TUI and CLI show the same dynamic checks.
    """
    if static.governing_method == design.criteria.governing_method and static.governing_method in static.methods:
        return static
    from conveyor_calc.static.run import run_static
    return run_static(design)


class DynamicsScreen(Screen):
    """Dynamic runs of one design: choose, run, cancel, read."""

    CSS_PATH = "../styles/dynamics.tcss"
    AUTO_FOCUS = "#dyn-scenarios"

    BINDINGS = [
        Binding("escape", "back", "Back"),
        Binding("r", "run", "Run", priority=True),  # before the plots' own "r" (reset zoom)
        Binding("c", "cancel", "Cancel"),
        Binding("a", "select_all", "All"),
        Binding("s", "focus_stations", "Stations"),
        Binding("f", "drive_view", "Force/slip", show=False),
        Binding("w", "whole_run", "Whole run", show=False),
        *[Binding(str(k + 1), f"tab('{tab}')", label, show=False) for k, (tab, label) in enumerate(TABS)],
    ]

    class ScenarioDone(Message):
        def __init__(self, name: str, result: Any) -> None:
            super().__init__()
            self.name, self.result = name, result

    class RunEnded(Message):
        def __init__(self, done: dict, cancelled: tuple[str, ...], error: str | None) -> None:
            super().__init__()
            self.done, self.cancelled, self.error = done, cancelled, error

    def __init__(self, design, static_result, results: dict | None = None, *, name: str | None = None,
                 id: str | None = None, classes: str | None = None) -> None:
        super().__init__(name=name, id=id, classes=classes)
        self.design = design
        self.static_result = static_result
        self.results: dict[str, Any] = dict(results or {})
        self.cancelled: set[str] = set()
        self.running: set[str] = set()
        self.shown: str | None = design.scenarios[0].name if design.scenarios else None
        self._station_names: list[str] = []
        self._worker: Worker | None = None
        self._plan: list[tuple[str, float]] = []  # (name, simulated seconds) of the running set
        self._progress_state: tuple[int, str, float] = (0, "", 0.0)  # written by the worker thread
        self._t0 = 0.0
        self._timer = None
        self._plan_scenarios: list = []
        # the static solution the scenarios start from (see static_for_dynamics), made once
        self._dyn_static = None
        # the time plots and the map fit the event (ScenarioResult.plot_end_s); w: the whole run
        self.whole_run = False

    # -- layout -----------------------------------------------------------------------------
    def compose(self) -> ComposeResult:
        title = getattr(self.design.conveyor, "name", "") or "design"
        yield Static(f"Dynamic runs: {title}", id="dyn-title")
        with Horizontal(id="dyn-body"):
            with Vertical(id="dyn-side"):
                sl = MarkedSelectionList(*[Selection(self._scenario_prompt(sc.name), sc.name, False, id=sc.name)
                                          for sc in self.design.scenarios], id="dyn-scenarios")
                sl.border_title = "Scenarios"
                sl.border_subtitle = "space select, r run"
                yield sl
                yield DynProgress(id="dyn-progress")
                st = MarkedSelectionList(id="dyn-stations")
                st.border_title = "Stations"
                yield st
            with Vertical(id="dyn-main"):
                yield DynVerdictBar(id="dyn-verdict")
                with TabbedContent(id="dyn-tabs"):
                    with TabPane("Tension", id="tab-tension"):
                        yield Static(id="dyn-note-tension", classes="dyn-note")
                        yield DynPlot(id="dyn-plot-tension")
                    with TabPane("Speed", id="tab-speed"):
                        yield Static(id="dyn-note-speed", classes="dyn-note")
                        yield DynPlot(id="dyn-plot-speed")
                    with TabPane("Take-up", id="tab-takeup"):
                        yield Static(id="dyn-note-takeup", classes="dyn-note")
                        yield DynPlot(id="dyn-plot-takeup")
                    with TabPane("Drive", id="tab-drive", classes="-show-slip"):
                        yield Static(id="dyn-note-drive", classes="dyn-note")
                        yield DynPlot(id="dyn-plot-force", classes="dyn-half", xlabel=False)
                        yield DynPlot(id="dyn-plot-slip", classes="dyn-half")
                    with TabPane("Envelope", id="tab-envelope"):
                        yield Static(id="dyn-note-envelope", classes="dyn-note")
                        yield DynPlot(id="dyn-plot-envelope")
                    with TabPane("Map", id="tab-map"):
                        yield Static(id="dyn-note-map", classes="dyn-note")
                        yield DynTensionMap(id="dyn-map")
                    with TabPane("Checks", id="tab-checks"):
                        yield DynChecksTable(id="dyn-checks")
        yield Footer()

    def on_mount(self) -> None:
        if not self.design.scenarios:
            self.query_one(DynVerdictBar).update("This design has no [[scenarios]]: add one in the editor to run it.")
            return
        if self.results:
            first = next((sc.name for sc in self.design.scenarios if sc.name in self.results), self.shown)
            self.shown = first
            lst = self.query_one("#dyn-scenarios", SelectionList)
            lst.highlighted = [sc.name for sc in self.design.scenarios].index(first)
        self._refresh_scenario_list()
        self.show_scenario(self.shown)

    # -- the scenario list --------------------------------------------------------------------
    def _scenario(self, name: str):
        return next(sc for sc in self.design.scenarios if sc.name == name)

    def _status(self, name: str) -> str:
        if name in self.running:
            return "…"
        if name in self.results:
            return "✓" if all(c.passed for c in self.results[name].checks) else "✗"
        if name in self.cancelled:
            return "⊘"
        return "·"

    def _scenario_prompt(self, name: str) -> Text:
        sc = self._scenario(name)
        status = self._status(name)
        style = {"✓": "green", "✗": "bold red", "…": "yellow", "⊘": "yellow"}.get(status, "")
        return Text.assemble((status + " ", style), name, (f" {sc.duration_s:g}s", "dim"))

    def _refresh_scenario_list(self) -> None:
        lst = self.query_one("#dyn-scenarios", SelectionList)
        for i, sc in enumerate(self.design.scenarios):
            lst.replace_option_prompt_at_index(i, self._scenario_prompt(sc.name))

    @on(SelectionList.SelectionHighlighted, "#dyn-scenarios")
    def _scenario_highlighted(self, event: SelectionList.SelectionHighlighted) -> None:
        self.show_scenario(event.selection.value)

    # -- the stations ---------------------------------------------------------------------------
    def _ensure_stations(self, result) -> None:
        names = list(result.station_tension_N)
        if names == self._station_names:
            return
        previous = set(self.selected_stations()) if self._station_names else None
        self._station_names = names
        chosen = previous if previous else set(default_stations(names, list(result.drive_force_N)))
        lst = self.query_one("#dyn-stations", SelectionList)
        with lst.prevent(SelectionList.SelectedChanged):
            lst.clear_options()
            lst.add_options([Selection(self._station_prompt(i, n), n, n in chosen) for i, n in enumerate(names)])
            lst.highlighted = 0 if names else None

    def _station_prompt(self, index: int, name: str) -> Text:
        colour, marker = series_style(index)
        return Text.assemble((f"━{marker} ", f"bold {colour}"), name)

    def selected_stations(self) -> list[str]:
        sel = set(self.query_one("#dyn-stations", SelectionList).selected)
        return [n for n in self._station_names if n in sel]

    @on(SelectionList.SelectedChanged, "#dyn-stations")
    def _stations_changed(self) -> None:
        res = self.results.get(self.shown) if self.shown else None
        if res is not None:
            self._draw_station_plots(res)

    # -- showing one scenario ---------------------------------------------------------------------
    def show_scenario(self, name: str | None) -> None:
        """Show the results of scenario ``name`` (or what state it is in)."""
        if name is None:
            return
        self.shown = name
        res = self.results.get(name)
        self.query_one(DynVerdictBar).show(name, res, cancelled=name in self.cancelled)
        self.query_one(DynChecksTable).show(res)
        if res is None:
            msg = ("running..." if name in self.running else
                   "cancelled; no results" if name in self.cancelled else "not run yet: press r")
            for note in self.query(".dyn-note"):
                note.update(f"{name}: {msg}")
            for plot in self.query(DynPlot):
                plot.clear()
            self.query_one("#dyn-tabs").add_class("-empty")
            self.query_one(DynTensionMap).clear()
            self._set_title(None)
            return
        self.query_one("#dyn-tabs").remove_class("-empty")
        self._set_title(res)
        self._ensure_stations(res)
        self._draw_station_plots(res)
        self._draw_takeup(res)
        self._draw_drives(res)
        self._draw_envelope(res)
        self._draw_map(res)

    def _set_title(self, res) -> None:
        title = getattr(self.design.conveyor, "name", "") or "design"
        text = f"Dynamic runs: {title}"
        if res is not None:
            text += f" · {res.name}: {res.kind}, {res.load_case} belt, drag {res.method}, {res.mesh.n_elements} elements"
        self.query_one("#dyn-title", Static).update(text)

    def _shown_steps(self, res) -> int:
        """How many output times the time plots and the map show: up to the end of the event
        plus its margin (as the command line's plots), or all of them after ``w``."""
        if self.whole_run:
            return len(res.time_s)
        return max(2, int(np.searchsorted(res.time_s, res.plot_end_s, side="right")))

    def _window_text(self, res) -> str:
        t_hi = float(res.time_s[self._shown_steps(res) - 1])
        t_end = float(res.time_s[-1])
        if t_hi >= t_end - 1e-9:
            return f"plots: whole run, {t_end:.0f} s" + (" (w: the event)" if self.whole_run else "")
        return f"plots to {t_hi:.1f} s of {t_end:.0f} s (w: whole run)"

    def _draw_station_plots(self, res) -> None:
        k = self._shown_steps(res)
        t = res.time_s[:k]
        chosen = self.selected_stations()
        idx = {n: i for i, n in enumerate(self._station_names)}
        tension = [Series(n, t, res.station_tension_N[n][:k] / 1e3, idx[n]) for n in chosen if n in res.station_tension_N]
        speed = [Series(n, t, res.station_velocity_m_s[n][:k], idx[n]) for n in chosen if n in res.station_velocity_m_s]
        self.query_one("#dyn-plot-tension", DynPlot).show(tension, "time (s)", "tension kN")
        self.query_one("#dyn-plot-speed", DynPlot).show(speed, "time (s)", "velocity m/s")
        # the notes are of the whole run, whatever the plots show
        peak_st = max(res.station_tension_N, key=lambda n: float(np.max(res.station_tension_N[n])))
        peak = res.station_tension_N[peak_st]
        i = int(np.argmax(peak))
        self.query_one("#dyn-note-tension", Static).update(
            f"{res.name}: peak {res.max_tension_N / 1e3:,.0f} kN on the belt; at stations "
            f"{peak[i] / 1e3:,.0f} kN at {peak_st} (t {res.time_s[i]:.1f} s); least {res.min_tension_N / 1e3:,.1f} kN"
            + ("" if chosen else "  (no stations chosen: press s)"))
        ev = res.event_time_s
        what = {"start": "start", "restart": "restart"}.get(res.kind, "stop")
        ev_text = f"{what} time {ev:.1f} s" if ev is not None else f"no {what} within {res.time_s[-1]:.0f} s"
        self.query_one("#dyn-note-speed", Static).update(
            f"{res.name}: {ev_text}; design speed {self.design.belt.speed_m_s:g} m/s; {self._window_text(res)}")

    def _draw_takeup(self, res) -> None:
        k = self._shown_steps(res)
        t = res.time_s[:k]
        self.query_one("#dyn-plot-takeup", DynPlot).show([Series("travel", t, res.takeup_travel_m[:k], 0)],
                                                          "time (s)", "travel m")
        allowed = getattr(self.design.takeup, "travel_m", None)
        allow = f" (allowed {allowed:g} m)" if allowed is not None else ""
        tt = res.takeup_tension_N / 1e3
        travel = (f"travel range {res.takeup_travel_range_m:.3f} m" if res.takeup_travel_range_m > 0
                  else "the take-up did not move")  # "0.000 m" read as a rounded small travel
        self.query_one("#dyn-note-takeup", Static).update(
            f"{travel}{allow}; take-up tension "
            f"{tt.min():,.0f} to {tt.max():,.0f} kN ({self.design.takeup.type})")

    def _draw_drives(self, res) -> None:
        shown = self._shown_steps(res)
        t = res.time_s
        names = list(res.drive_force_N)
        idx = {n: (self._station_names.index(n) if n in self._station_names else k) for k, n in enumerate(names)}
        force = [Series(n, t[:shown], res.drive_force_N[n][:shown] / 1e3, idx[n]) for n in names]
        slip = [Series(n, t[:shown], np.minimum(res.slip_margin[n][:shown], SLIP_PLOT_CLIP), idx[n]) for n in names]
        self.query_one("#dyn-plot-force", DynPlot).show(force, "", "force kN")
        self.query_one("#dyn-plot-slip", DynPlot).show(slip, "time (s)", f"slip (≤{SLIP_PLOT_CLIP:g})", hlines=[(1.0, "slip")],
                                                        ylimits=(0.0, None))
        parts = []
        for n in names:
            m = res.slip_margin[n]
            k = int(np.argmin(m))
            colour, marker = series_style(idx[n])
            parts.append(Text.assemble((f"━{marker} ", f"bold {colour}"), f"{n}: least slip margin {fmt_value(float(m[k]))}"
                                       f" at {t[k]:.1f} s", (" FAILS" if m[k] < 1.0 else "", "bold red")))
        if parts and (0 < self.size.height < COMPACT_HEIGHT or self.query_one("#tab-drive").has_class("-compact")):
            # first, not after the note: at 80 columns "(f:" ended one line and "force/slip)" began the next
            parts[0] = Text("(f: force/slip) ", style="dim") + parts[0]
        note = Text("\n").join(parts) if parts else Text("no drives")
        self.query_one("#dyn-note-drive", Static).update(note)

    def _draw_envelope(self, res) -> None:
        env = res.envelope_frame()
        x = env["distance_m"].to_numpy()
        series = [Series("max", x, env["max_tension_kN"].to_numpy(), 3),
                  Series("static", x, env["static_tension_kN"].to_numpy(), 2),
                  Series("min", x, env["min_tension_kN"].to_numpy(), 0)]
        drawn = [series[1], series[2], series[0]]  # the peak on top
        self.query_one("#dyn-plot-envelope", DynPlot).show(drawn, "distance along the belt from the take-up (m)",
                                                            "tension kN")
        k = int(np.argmax(env["max_tension_kN"].to_numpy()))
        j = int(np.argmin(env["min_tension_kN"].to_numpy()))
        legend = Text()
        for s in series:
            colour, marker = series_style(s.index)
            legend.append(f"━{marker} ", style=f"bold {colour}")
            legend.append(f"{s.label}  ")
        legend.append(f"\npeak {env['max_tension_kN'].iloc[k]:,.0f} kN at {x[k]:,.0f} m (t {env['max_time_s'].iloc[k]:.1f} s);"
                      f" least {env['min_tension_kN'].iloc[j]:,.1f} kN at {x[j]:,.0f} m")
        self.query_one("#dyn-note-envelope", Static).update(legend)

    def _draw_map(self, res) -> None:
        env = res.envelope_frame()
        m = res.mesh
        stations = {n: float(m.chain_s_m[node]) for n, node in m.stations.items()}
        k = self._shown_steps(res)
        self.query_one(DynTensionMap).set_data(res.time_s[:k], env["distance_m"].to_numpy(),
                                               res.element_tension_N[:k] / 1e3, stations)
        self.query_one("#dyn-note-map", Static).update(
            f"{res.name}: tension (kN), time down, position along the belt across; {self._window_text(res)}")

    # -- running ----------------------------------------------------------------------------------
    @property
    def run_active(self) -> bool:
        return self._worker is not None and self._worker.state in (WorkerState.PENDING, WorkerState.RUNNING)

    def action_run(self) -> None:
        if self.run_active:
            self.notify("A run is going on: cancel it (c) first.", severity="warning")
            return
        lst = self.query_one("#dyn-scenarios", SelectionList)
        names = [sc.name for sc in self.design.scenarios if sc.name in lst.selected]
        if not names and lst.highlighted is not None:
            names = [self.design.scenarios[lst.highlighted].name]
        if not names:
            self.notify("No scenario to run: the design has no [[scenarios]].", severity="warning")
            return
        self.run_scenarios(names)

    def run_scenarios(self, names: list[str]) -> Worker:
        """Start a worker that simulates these scenarios in order."""
        scenarios = [self._scenario(n) for n in names]
        self._plan = [(sc.name, float(sc.duration_s)) for sc in scenarios]
        self._plan_scenarios = scenarios
        self._progress_state = (0, names[0], 0.0)
        self.running = set(names)
        self.cancelled -= set(names)
        for n in names:
            self.results.pop(n, None)
        self._t0 = time.monotonic()
        self._refresh_scenario_list()
        self.show_scenario(self.shown)
        self._tick()
        if self._timer is None:
            self._timer = self.set_interval(0.2, self._tick)
        else:
            self._timer.resume()
        app = self.app
        base = dict(self.results)
        self._worker = self.run_worker(lambda: self._simulate(scenarios, app, base), thread=True,
                                       group="dynamics", exclusive=True, exit_on_error=False,
                                       name=f"dynamics: {', '.join(names)}")
        return self._worker

    def _simulate(self, scenarios, app, base: dict) -> None:
        """Worker thread: simulate each scenario, report, stop promptly when cancelled."""
        from conveyor_calc.dynamics import scenarios as dyn

        worker = get_current_worker()
        done: dict[str, Any] = {}
        not_done: tuple[str, ...] = ()
        error = None
        try:
            if self._dyn_static is None:
                self._progress_state = (0, PREPARING, 0.0)
                self._dyn_static = static_for_dynamics(self.design, self.static_result)
        except Exception as exc:
            error = f"the static design for the dynamics failed: {type(exc).__name__}: {exc}"
            scenarios = []
            not_done = tuple(sc.name for sc in self._plan_scenarios)
        for i, sc in enumerate(scenarios):
            if worker.is_cancelled:
                not_done = tuple(s.name for s in scenarios[i:])
                break

            def progress(fraction: float, i=i, name=sc.name) -> None:
                if worker.is_cancelled:
                    raise RunCancelled(name)
                self._progress_state = (i, name, fraction)

            self._progress_state = (i, sc.name, 0.0)
            try:
                res = dyn.simulate_scenario(self.design, self._dyn_static, sc, progress=progress)
            except RunCancelled:
                not_done = tuple(s.name for s in scenarios[i:])
                break
            except Exception as exc:  # the core failed: say so, keep what finished
                error = f"scenario {sc.name!r} failed: {type(exc).__name__}: {exc}"
                not_done = tuple(s.name for s in scenarios[i:])
                break
            done[sc.name] = res
            self.post_message(self.ScenarioDone(sc.name, res))
        self.post_message(self.RunEnded(done, not_done, error))
        app.post_message(DynamicRunsFinished({**base, **done}, not_done))

    def overall_fraction(self) -> float:
        """How much of the running set is done, counted in simulated seconds."""
        if not self._plan:
            return 0.0
        i, _, f = self._progress_state
        i = min(i, len(self._plan) - 1)
        total = sum(d for _, d in self._plan) or 1.0
        return (sum(d for _, d in self._plan[:i]) + f * self._plan[i][1]) / total

    def _tick(self) -> None:
        if not self._plan:
            return
        i, name, f = self._progress_state
        what = f"preparing: {name}" if name == PREPARING else f"{name} {f:.0%} ({i + 1} of {len(self._plan)})"
        self.query_one(DynProgress).show(what, self.overall_fraction(), time.monotonic() - self._t0)

    def on_dynamics_screen_scenario_done(self, event: ScenarioDone) -> None:
        self.results[event.name] = event.result
        self.running.discard(event.name)
        self._refresh_scenario_list()
        if event.name == self.shown:
            self.show_scenario(event.name)

    def on_dynamics_screen_run_ended(self, event: RunEnded) -> None:
        if self._timer is not None:
            self._timer.pause()
        elapsed = time.monotonic() - self._t0
        self.running.clear()
        self.cancelled |= set(event.cancelled)
        reached = 1.0 if not event.cancelled and not event.error else self.overall_fraction()
        if event.error:
            what = f"error: {event.error}"
            self.notify(event.error, title="Dynamic run failed", severity="error", timeout=15)
        elif event.cancelled:
            what = f"cancelled: {', '.join(event.cancelled)}"
            self.notify(f"Cancelled {', '.join(event.cancelled)} after {clock(elapsed)}.", severity="warning")
        else:
            bad = [n for n in event.done if not all(c.passed for c in event.done[n].checks)]
            what = f"done {len(event.done)}: " + (f"{len(bad)} FAIL" if bad else "all pass")
        self.query_one(DynProgress).show(what, reached, elapsed, running=False)
        self._plan = []
        self._refresh_scenario_list()
        self.show_scenario(self.shown)

    def action_cancel(self) -> None:
        if not self.run_active:
            self.notify("Nothing is running.", severity="information")
            return
        self._worker.cancel()
        self.query_one("#dyn-progress-what").update("cancelling...")

    # -- other actions --------------------------------------------------------------------------------
    def action_back(self) -> None:
        if self.run_active:
            self._worker.cancel()  # the worker still reports DynamicRunsFinished to the app
        self.app.pop_screen()

    def action_select_all(self) -> None:
        lst = self.query_one("#dyn-scenarios", SelectionList)
        if len(lst.selected) == len(self.design.scenarios):
            lst.deselect_all()
        else:
            lst.select_all()

    def action_focus_stations(self) -> None:
        self.query_one("#dyn-stations").focus()

    def action_tab(self, tab: str) -> None:
        self.query_one(TabbedContent).active = tab

    def action_whole_run(self) -> None:
        """The time plots and the map: the event (default) or the whole run (w)."""
        self.whole_run = not self.whole_run
        res = self.results.get(self.shown) if self.shown else None
        if res is not None:
            self._draw_station_plots(res)
            self._draw_takeup(res)
            self._draw_drives(res)
            self._draw_map(res)

    def action_drive_view(self) -> None:
        """On a short screen the Drive tab shows one plot at a time: force or slip (f)."""
        pane = self.query_one("#tab-drive")
        slip = pane.has_class("-show-slip")
        pane.set_class(not slip, "-show-slip")
        pane.set_class(slip, "-show-force")
        self.query_one(TabbedContent).active = "tab-drive"

    def on_resize(self, event) -> None:
        self.query_one("#tab-drive").set_class(event.size.height < COMPACT_HEIGHT, "-compact")
