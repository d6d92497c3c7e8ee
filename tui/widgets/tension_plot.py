"""Belt tension along the belt, in the terminal (textual-plot: a native Textual widget)."""

from __future__ import annotations

from typing import Any

from textual.app import ComposeResult
from textual.containers import Grid
from textual_plot import HiResMode, PlotWidget
from textual_plot.plot_widget import Legend

from .dyn_plot import AxisTicks, StyledCanvas

from .results import LOAD_CASE_SHORT

#: line styles per load case; the legend names them, so monochrome still reads
STYLES = ("bold green", "bold cyan", "bold magenta", "bold yellow", "bold white")


def distances_m(result: Any) -> list[float]:
    """Distance along the belt from the tail pulley's exit, round the loop, at every station."""
    out = [0.0] * len(result.loop.nodes)
    for s in result.loop.segments:
        if s.end != 0:
            out[s.end] = out[s.start] + s.length_m
    return out


class TensionPlot(PlotWidget):
    """Tension of the governing method for every load case against distance along the belt."""

    def compose(self) -> ComposeResult:
        # as PlotWidget.compose, with canvases whose empty lines carry a style: the plain
        # canvas crashed the app under NO_COLOR on the Plot tab (F7)
        with Grid():
            yield StyledCanvas(1, 1, id="margin-top")
            yield StyledCanvas(1, 1, id="margin-left")
            yield StyledCanvas(1, 1, id="plot")
            yield StyledCanvas(1, 1, id="margin-bottom")
        yield Legend(id="legend")

    def __init__(self, *args: Any, **kw: Any) -> None:
        super().__init__(*args, **kw)
        self.set_x_formatter(AxisTicks())  # no "-0" on an axis
        self.set_y_formatter(AxisTicks())

    def show(self, result: Any) -> None:
        self.clear()
        x = distances_m(result)
        order = sorted(range(len(x)), key=x.__getitem__)
        xs = [x[i] for i in order]
        for k, lc in enumerate(result.load_cases):
            t = result.governing(lc).tension_N / 1e3
            self.plot(xs, [float(t[i]) for i in order], line_style=STYLES[k % len(STYLES)],
                      hires_mode=HiResMode.BRAILLE, label=LOAD_CASE_SHORT.get(lc, lc))
        self.set_xlabel(f"distance along the belt from the tail (m) — {result.governing_method}")
        self.set_ylabel("tension (kN)")
        self.show_legend()
