"""Line plots of the dynamic results on textual-plot's PlotWidget.

Every series keeps its colour and marker by its index (a station keeps its colour whichever
stations are shown); the station list shows the same colour and marker, so it is the legend.
In monochrome (``NO_COLOR``) the series are drawn as markers (``* + o x ...``) instead of
coloured lines, so they stay apart. Long histories are reduced to at most two points (the
least and the largest) per screen column, so no peak is lost.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from rich.segment import Segment
from rich.style import Style
from textual.app import ComposeResult
from textual.containers import Grid
from textual.strip import Strip
from textual_hires_canvas import Canvas
from textual_plot import HiResMode, PlotWidget
from textual_plot.axis_formatter import NumericAxisFormatter
from textual_plot.plot_widget import Legend

PALETTE = ("dodger_blue1", "dark_orange", "green3", "red1", "magenta", "cyan3", "gold3", "purple", "grey62",
           "spring_green2")
MARKERS = "*+ox#@%&=~"


def series_style(index: int) -> tuple[str, str]:
    """(colour, marker) of the series with this index."""
    return PALETTE[index % len(PALETTE)], MARKERS[index % len(MARKERS)]


@dataclass
class Series:
    label: str
    x: np.ndarray
    y: np.ndarray
    index: int = 0  # colour and marker


def min_max_decimate(x: np.ndarray, y: np.ndarray, bins: int) -> tuple[np.ndarray, np.ndarray]:
    """At most ``2 * bins`` points: per bin of equal count, its least and largest finite value
    in their time order (the extremes survive, unlike plain striding). Vectorised: it runs on
    the UI thread for every plot."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = len(x)
    if n <= 2 * bins or bins < 1:
        return x, y
    k = -(-n // bins)  # points per bin, the last bin padded
    finite = np.isfinite(y)
    lo = np.full(bins * k, np.inf)
    hi = np.full(bins * k, -np.inf)
    lo[:n] = np.where(finite, y, np.inf)
    hi[:n] = np.where(finite, y, -np.inf)
    base = np.arange(bins) * k
    idx = np.concatenate([base + lo.reshape(bins, k).argmin(axis=1), base + hi.reshape(bins, k).argmax(axis=1)])
    idx = np.unique(idx[idx < n])
    idx = idx[finite[idx]]
    return x[idx], y[idx]


def no_negative_zero(label: str) -> str:
    """``-0.0000`` -> ``0.0000``: a tick or value that rounds to zero has no sign."""
    if label.startswith("-"):
        try:
            if float(label.replace(",", "")) == 0:
                return label[1:]
        except ValueError:
            pass
    return label


class AxisTicks(NumericAxisFormatter):
    """textual-plot's nice ticks, without a negative zero: a tick a rounding error below zero
    was labelled ``-0.0000`` (the take-up travel of a held winch)."""

    def get_labels_for_ticks(self, ticks) -> list[str]:
        return [no_negative_zero(label) for label in super().get_labels_for_ticks(ticks)]


#: below this spread (relative to the values' size, at least 1) a signal is flat
FLAT = 1e-9


def flat_limits(ys: list[np.ndarray], ylimits: tuple[float | None, float | None] = (None, None)
                ) -> tuple[float | None, float | None]:
    """The y limits for the values ``ys``: unchanged when they vary, else a range round the
    one value (+-10 % of it, +-1 round zero) in place of textual-plot's +-1e-6, whose ticks
    read ``0.0000``/``-0.0000`` for a take-up that never moved. Given limits are kept."""
    lo, hi = ylimits
    finite = [y[np.isfinite(y)] for y in (np.asarray(v, float) for v in ys)]
    finite = [y for y in finite if y.size]
    if not finite or (lo is not None and hi is not None):
        return ylimits
    y_min = lo if lo is not None else min(float(y.min()) for y in finite)
    y_max = hi if hi is not None else max(float(y.max()) for y in finite)
    size = max(abs(y_min), abs(y_max))
    if y_max - y_min > FLAT * max(size, 1.0):
        return ylimits
    half = 0.1 * size if size > 0 else 1.0
    return (lo if lo is not None else y_min - half, hi if hi is not None else y_max + half)


class _StyledCanvas(Canvas):
    """textual-hires-canvas returns a segment without a style for an empty line, which
    Textual's monochrome filter (``NO_COLOR``) cannot take (AttributeError): give it the null
    style."""

    def render_line(self, y: int) -> Strip:
        strip = super().render_line(y)
        segs = list(strip)
        if any(seg.style is None for seg in segs):
            return Strip([Segment(seg.text, seg.style or Style.null(), seg.control) for seg in segs],
                         strip.cell_length)
        return strip


#: for the other plots of the TUI (the static tension plot) that need the same repair
StyledCanvas = _StyledCanvas


class DynPlot(PlotWidget):
    """A PlotWidget that draws a list of :class:`Series` with reference lines."""

    DEFAULT_CSS = """
    DynPlot { height: 1fr; }
    """

    def __init__(self, *, shade: bool | None = None, xlabel: bool = True, id: str | None = None,
                 classes: str | None = None) -> None:
        super().__init__(id=id, classes=classes, allow_pan_and_zoom=True)
        self._shade = shade
        self._xlabel_room = xlabel  # a row under the ticks for the x-axis label
        self.set_x_formatter(AxisTicks())
        self.set_y_formatter(AxisTicks())

    def compose(self) -> ComposeResult:
        # as PlotWidget.compose, with canvases that survive NO_COLOR
        with Grid():
            yield _StyledCanvas(1, 1, id="margin-top")
            yield _StyledCanvas(1, 1, id="margin-left")
            yield _StyledCanvas(1, 1, id="plot")
            yield _StyledCanvas(1, 1, id="margin-bottom")
        yield Legend(id="legend")

    def on_mount(self) -> None:
        self.margin_top = 1
        self.margin_bottom = 3 if self._xlabel_room else 2
        self.margin_left = 8

    @property
    def monochrome(self) -> bool:
        if self._shade is not None:
            return self._shade
        return bool(getattr(self.app, "no_color", False))

    def show(self, series: list[Series], xlabel: str, ylabel: str, *, vlines: list[tuple[float, str]] = (),
             hlines: list[tuple[float, str]] = (), ylimits: tuple[float | None, float | None] = (None, None)) -> None:
        self.clear()
        bins = max(20, self.size.width or 80)
        mono = self.monochrome
        # reference lines first, so the data is drawn over them
        xs = [s.x for s in series if len(s.x)]
        for y_ref, label in hlines:
            if xs:
                lo, hi = min(float(np.min(x)) for x in xs), max(float(np.max(x)) for x in xs)
                self.plot([lo, hi], [y_ref, y_ref], line_style="red" if not mono else "white",
                          hires_mode=None if mono else HiResMode.BRAILLE, label=label)
        for s in series:
            colour, marker = series_style(s.index)
            x, y = min_max_decimate(s.x, s.y, bins)
            if len(x) == 0:
                continue
            if mono:
                self.scatter(x, y, marker=marker, marker_style="white", label=s.label)
            else:
                self.plot(x, y, line_style=colour, hires_mode=HiResMode.BRAILLE, label=s.label)
        for x_ref, label in vlines:
            self.add_v_line(x_ref, line_style="grey50", label=label)
        self.set_xlabel(xlabel)
        self.set_ylabel(ylabel)
        drawn = [s.y for s in series if len(s.x)] + ([np.array([y for y, _ in hlines])] if xs and hlines else [])
        self.set_ylimits(*flat_limits(drawn, ylimits))
        self.set_xlimits(None, None)
