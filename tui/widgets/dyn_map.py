"""Space-time map of belt tension: a coloured grid, time down, position along the belt across.

Each cell is the largest element tension inside its block of output times and elements (so
a short peak is never averaged away). The colour runs from a cold blue (least tension of the
run) to red (the peak); with ``NO_COLOR`` (or ``shade=True``) the cells are shade characters
`` ·░▒▓█`` instead, so the map stays readable in monochrome. A scale line below the grid gives
the tension of each colour or shade in kN.
"""

from __future__ import annotations

import numpy as np
from rich.segment import Segment
from rich.style import Style
from textual.geometry import Size
from textual.strip import Strip
from textual.widget import Widget

from .dyn_plot import no_negative_zero

SHADES = " ·░▒▓█"
# cold to hot; chosen so that the luminance rises monotonically (still ordered in greyscale)
_RAMP = [(22, 32, 96), (33, 84, 160), (32, 140, 170), (70, 180, 120), (180, 200, 60), (240, 160, 40),
         (220, 60, 30)]
LEFT_AXIS = 7  # width of the time labels on the left


def ramp_rgb(level: float) -> tuple[int, int, int]:
    """Colour of a level in [0, 1] by linear interpolation along :data:`_RAMP`."""
    level = min(max(float(level), 0.0), 1.0)
    pos = level * (len(_RAMP) - 1)
    i = min(int(pos), len(_RAMP) - 2)
    f = pos - i
    a, b = _RAMP[i], _RAMP[i + 1]
    return tuple(int(round(a[k] + f * (b[k] - a[k]))) for k in range(3))


def block_max(values: np.ndarray, rows: int, cols: int) -> np.ndarray:
    """The (rows, cols) grid of block maxima of a 2-D array (time, element).

    Blocks are as equal as the sizes allow (``np.array_split`` boundaries); a grid larger
    than the data is clipped to the data's shape.
    """
    n_t, n_e = values.shape
    rows, cols = max(1, min(rows, n_t)), max(1, min(cols, n_e))
    r_edges = np.linspace(0, n_t, rows + 1).astype(int)
    c_edges = np.linspace(0, n_e, cols + 1).astype(int)
    by_row = np.maximum.reduceat(values, r_edges[:-1], axis=0)
    return np.maximum.reduceat(by_row, c_edges[:-1], axis=1)


def levels(grid: np.ndarray, lo: float, hi: float, n: int) -> np.ndarray:
    """Integer level 0..n-1 of each cell between ``lo`` and ``hi``."""
    if hi <= lo:
        return np.zeros(grid.shape, dtype=int)
    return np.clip(((grid - lo) / (hi - lo) * n).astype(int), 0, n - 1)


class DynTensionMap(Widget):
    """Tension over time (rows) and position along the belt (columns) as coloured cells."""

    DEFAULT_CSS = """
    DynTensionMap { height: 1fr; width: 1fr; }
    """

    N_COLOURS = 24

    def __init__(self, *, shade: bool | None = None, id: str | None = None, classes: str | None = None) -> None:
        super().__init__(id=id, classes=classes)
        self._shade = shade
        self._tension_kN: np.ndarray | None = None
        self._time_s: np.ndarray | None = None
        self._distance_m: np.ndarray | None = None
        self._stations: dict[str, float] = {}
        self._cache: tuple | None = None

    @property
    def shade(self) -> bool:
        """Shade characters instead of colours: forced, or because of ``NO_COLOR``."""
        if self._shade is not None:
            return self._shade
        return bool(getattr(self.app, "no_color", False))

    def set_data(self, time_s: np.ndarray, distance_m: np.ndarray, tension_kN: np.ndarray,
                 stations: dict[str, float] | None = None) -> None:
        """``tension_kN`` is (times, elements); ``distance_m`` the element positions along the belt."""
        self._time_s = np.asarray(time_s, dtype=float)
        self._distance_m = np.asarray(distance_m, dtype=float)
        self._tension_kN = np.asarray(tension_kN, dtype=float)
        self._stations = dict(stations or {})
        self._cache = None
        self.refresh()

    def clear(self) -> None:
        self._tension_kN = self._time_s = self._distance_m = None
        self._cache = None
        self.refresh()

    def get_content_height(self, container: Size, viewport: Size, width: int) -> int:
        return max(6, container.height)

    # -- layout of the picture ------------------------------------------------------------
    def _grid(self, rows: int, cols: int):
        key = (rows, cols, self.shade)
        if self._cache is not None and self._cache[0] == key:
            return self._cache[1]
        grid = block_max(self._tension_kN, rows, cols)
        lo, hi = float(np.nanmin(self._tension_kN)), float(np.nanmax(self._tension_kN))
        n = len(SHADES) if self.shade else self.N_COLOURS
        lv = levels(grid, lo, hi, n)
        out = (grid, lv, lo, hi, n)
        self._cache = (key, out)
        return out

    def _cell(self, level: int, n: int) -> Segment:
        if self.shade:
            return Segment(SHADES[level], Style.null())
        r, g, b = ramp_rgb(level / max(n - 1, 1))
        return Segment(" ", Style(bgcolor=f"rgb({r},{g},{b})"))

    def render_line(self, y: int) -> Strip:
        width, height = self.size
        if self._tension_kN is None or self._tension_kN.size == 0:
            return Strip([Segment("no space-time data yet".ljust(width)[:width] if y == 0 else " " * width,
                                  Style.null())])
        rows = max(1, height - 3)  # grid, then the station axis, the distance axis and the scale
        cols = max(1, width - LEFT_AXIS)
        grid, lv, lo, hi, n = self._grid(rows, cols)
        g_rows, g_cols = lv.shape
        t = self._time_s
        dim = Style(dim=True)
        if y < g_rows:
            r_edges = np.linspace(0, len(t), g_rows + 1).astype(int)
            label = ""
            if y % 4 == 0 or (y == g_rows - 1 and y % 4 >= 2):  # every 4th row and the last, not crowded
                label = f"{t[min(r_edges[y], len(t) - 1)]:5.1f}s"
            segs = [Segment(label.rjust(LEFT_AXIS - 1) + "│", dim)]
            segs += [self._cell(int(v), n) for v in lv[y]]
            return Strip(segs).adjust_cell_length(width, Style.null())
        d = self._distance_m
        c_edges = np.linspace(0, len(d), g_cols + 1).astype(int)
        if y == g_rows:  # station ticks, each named where the name fits before the next
            line = [" "] * g_cols
            ends = d[c_edges[1:] - 1]
            cols_of = sorted((int(np.searchsorted(ends, pos)), name) for name, pos in self._stations.items())
            for k, (col, name) in enumerate(cols_of):
                if not 0 <= col < g_cols or line[col] != " ":
                    continue
                nxt = cols_of[k + 1][0] if k + 1 < len(cols_of) else g_cols
                text = ("^" + name)[:max(1, nxt - col - 1)]
                for i, ch in enumerate(text):
                    if col + i < g_cols:
                        line[col + i] = ch
            return Strip([Segment(" " * (LEFT_AXIS - 1) + "└", dim), Segment("".join(line), Style.null())]).adjust_cell_length(width, Style.null())
        if y == g_rows + 1:  # distance axis
            left = f"{d[0]:.0f}"
            right = f"{d[-1]:.0f} m along the belt from the take-up"
            if len(left) + len(right) + 1 > g_cols:
                right = f"{d[-1]:.0f} m"
            text = " " * LEFT_AXIS + left + " " * max(1, g_cols - len(left) - len(right)) + right
            return Strip([Segment(text, dim)]).adjust_cell_length(width, Style.null())
        if y == g_rows + 2:  # scale
            return Strip(self._scale(lo, hi, n, width)).adjust_cell_length(width, Style.null())
        return Strip.blank(width, Style.null())

    def _scale(self, lo: float, hi: float, n: int, width: int) -> list[Segment]:
        head = f"{no_negative_zero(f'{lo:,.0f}')} kN ".rjust(LEFT_AXIS + 4)  # a slack belt's -0.3 kN: "0"
        tail = f" {hi:,.0f} kN (block maxima)"
        segs = [Segment(head, Style.null())]
        if self.shade:
            for k, ch in enumerate(SHADES):
                segs.append(Segment(f"[{ch}]", Style.null()))
        else:
            # the colour bar takes what the two labels leave (it took one more at 80 columns,
            # and the top label lost its end: "617 kN (block maxim")
            steps = min(n, max(4, width - len(head) - len(tail)))
            for k in range(steps):
                segs.append(self._cell(int(round(k * (n - 1) / max(steps - 1, 1))), n))
        segs.append(Segment(tail, Style.null()))
        return segs
