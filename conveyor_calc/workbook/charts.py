"""Native Excel charts (openpyxl.chart) for the result sheets.

Every chart is an XY scatter with straight lines (the x values are distances or times, not
categories), axis titles with units, a legend below the plot and axis limits rounded to
"nice" numbers, so it reads the same in Excel and LibreOffice.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from openpyxl.chart import Reference, ScatterChart, Series
from openpyxl.chart.axis import ChartLines
from openpyxl.chart.label import DataLabelList
from openpyxl.chart.legend import LegendEntry
from openpyxl.chart.shapes import GraphicalProperties
from openpyxl.chart.text import RichText
from openpyxl.drawing.spreadsheet_drawing import AbsoluteAnchor
from openpyxl.drawing.xdr import XDRPoint2D, XDRPositiveSize2D
from openpyxl.utils.units import cm_to_EMU
from openpyxl.drawing.line import LineProperties
from openpyxl.drawing.text import CharacterProperties, Font, Paragraph, ParagraphProperties

#: the one coordinate along the conveyor on every chart: the chainage of the profile
CHAINAGE_TITLE = "Chainage from the tail (m, horizontal, as in the profile): carry tail to head, return head to tail"

#: line colours, in the order series are added (load cases, stations)
PALETTE = ("1F4E78", "C55A11", "548235", "7030A0", "BF9000", "2E75B6", "C00000", "7F7F7F", "00B0F0", "FF66CC")
DASHES = ("solid", "dash", "sysDot", "lgDash", "dashDot")


def nice_step(span: float, ticks: int = 6) -> float:
    """A 1-2-5 step that divides ``span`` into about ``ticks`` intervals.

    >>> nice_step(1820), nice_step(0.9), nice_step(620)
    (500.0, 0.2, 200.0)
    """
    if not math.isfinite(span) or span <= 0:
        return 1.0
    raw = span / ticks
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        if raw <= m * mag * 1.0000001:
            return float(m * mag)
    return float(10 * mag)


def nice_bounds(lo: float, hi: float, zero: bool = False, ticks: int = 6, min_span: float = 0.0
                ) -> tuple[float, float, float]:
    """(min, max, step) enclosing ``lo``..``hi`` on nice numbers; ``zero`` keeps 0 in view;
    the span is at least ``min_span`` (widened about the middle), so a nearly constant
    quantity is drawn flat, not as an oscillation magnified to fill the chart.

    >>> nice_bounds(109.9, 621.0, zero=True)
    (0.0, 800.0, 200.0)
    >>> nice_bounds(0, 3664.2)
    (0.0, 4000.0, 1000.0)
    """
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return 0.0, 1.0, 0.2
    if zero:
        lo, hi = min(lo, 0.0), max(hi, 0.0)
    if hi - lo < min_span:
        mid = 0.5 * (lo + hi)
        new_lo, new_hi = mid - 0.5 * min_span, mid + 0.5 * min_span
        if lo >= 0.0 > new_lo:  # a positive quantity stays above zero
            new_lo, new_hi = 0.0, min_span
        lo, hi = new_lo, new_hi
    if hi - lo <= 1e-12:
        pad = abs(hi) * 0.1 or 1.0
        lo, hi = lo - pad, hi + pad
    step = nice_step(hi - lo, ticks)
    return math.floor(lo / step + 1e-9) * step, math.ceil(hi / step - 1e-9) * step, step


def step_format(fmt: str, step: float) -> str:
    """``fmt`` with as many decimals as the axis step needs: under "#,##0" a 2.5 step would
    label 2.5 and 7.5 as "3" and "8".

    >>> step_format("#,##0", 2.5), step_format("0.00", 0.5), step_format("#,##0", 200.0), step_format("0", 0.25)
    ('#,##0.0', '0.00', '#,##0', '0.00')
    """
    if fmt == "General" or not (math.isfinite(step) and step > 0):
        return fmt
    need = 0
    while need < 6 and abs(step * 10 ** need - round(step * 10 ** need)) > 1e-6 * max(1.0, step * 10 ** need):
        need += 1
    head = fmt.split(";")[0]
    have = len(head.split(".", 1)[1]) if "." in head else 0
    return fmt if need <= have else head.split(".", 1)[0] + "." + "0" * need


def _text(size: int = 900, bold: bool = False) -> RichText:
    cp = CharacterProperties(sz=size, b=bold, latin=Font(typeface="Calibri"))
    return RichText(p=[Paragraph(pPr=ParagraphProperties(defRPr=cp), endParaRPr=cp)])


@dataclass
class Line:
    """One series: y values in column ``y_col``, x values in ``x_col``, rows ``first``..``last``."""

    title: str
    x_col: int
    y_col: int
    first: int
    last: int
    color: str | None = None
    dash: str = "solid"
    width_pt: float = 1.75
    marker: bool = False  # a marker at each point (no line): a named station
    label: bool = False  # label the point with the series title (the station's name)


def xy_chart(ws, title: str, x_title: str, y_title: str, lines: list[Line], *,
             x_bounds: tuple[float, float, float] | None = None, y_bounds: tuple[float, float, float] | None = None,
             width_cm: float = 24.0, height_cm: float = 11.0, x_format: str = "General",
             y_format: str = "General", legend_entries: int | None = None) -> ScatterChart:
    """An XY chart of ``lines`` (data on ``ws``), with titled axes and a legend below.

    ``legend_entries``: only the first so many series are in the legend (the rest are
    station markers named by their labels)."""
    chart = ScatterChart()
    chart.title = title
    # 12 pt bold, not the default 18 pt: a title on one line leaves the plot its height
    for para in chart.title.tx.rich.p:
        para.pPr = ParagraphProperties(defRPr=CharacterProperties(sz=1200, b=True))
        for run in para.r or ():
            run.rPr = CharacterProperties(sz=1200, b=True)
    chart.style = 2
    chart.scatterStyle = "lineMarker"
    chart.width = width_cm
    chart.height = height_cm
    chart.legend.position = "b"
    chart.x_axis.title = x_title
    chart.y_axis.title = y_title
    for axis in (chart.x_axis, chart.y_axis):
        axis.delete = False  # openpyxl >= 3.1 hides axes unless told
        axis.txPr = _text(900)
        axis.majorTickMark = "out"
        axis.minorTickMark = "none"
        axis.tickLblPos = "low"
    chart.x_axis.number_format = step_format(x_format, x_bounds[2]) if x_bounds else x_format
    chart.y_axis.number_format = step_format(y_format, y_bounds[2]) if y_bounds else y_format
    chart.y_axis.majorGridlines = ChartLines(spPr=GraphicalProperties(ln=LineProperties(solidFill="D9D9D9")))
    chart.x_axis.majorGridlines = ChartLines(spPr=GraphicalProperties(ln=LineProperties(solidFill="EDEDED")))
    if x_bounds:
        chart.x_axis.scaling.min, chart.x_axis.scaling.max, chart.x_axis.majorUnit = x_bounds
    if y_bounds:
        chart.y_axis.scaling.min, chart.y_axis.scaling.max, chart.y_axis.majorUnit = y_bounds
    chart.x_axis.crosses = "min"
    chart.y_axis.crosses = "min"
    for i, line in enumerate(lines):
        xs = Reference(ws, min_col=line.x_col, min_row=line.first, max_row=line.last)
        ys = Reference(ws, min_col=line.y_col, min_row=line.first, max_row=line.last)
        s = Series(ys, xs, title=line.title[:255])
        s.smooth = False
        color = line.color or PALETTE[i % len(PALETTE)]
        if line.marker:
            s.marker.symbol = "diamond"
            s.marker.size = 6
            s.marker.graphicalProperties = GraphicalProperties(solidFill=color)
            s.marker.graphicalProperties.line.solidFill = color
            s.graphicalProperties.line.noFill = True
        else:
            s.marker.symbol = "none"
            s.graphicalProperties.line.solidFill = color
            s.graphicalProperties.line.width = int(line.width_pt * 12700)
            s.graphicalProperties.line.dashStyle = line.dash
        if line.label:
            s.dLbls = DataLabelList()
            s.dLbls.showSerName = True
            for attr in ("showVal", "showCatName", "showLegendKey", "showPercent", "showBubbleSize"):
                setattr(s.dLbls, attr, False)
            s.dLbls.position = "r"
            s.dLbls.txPr = _text(800)
        chart.series.append(s)
    chart.legend.txPr = _text(900)
    if legend_entries is not None and legend_entries < len(lines):
        chart.legend.legendEntry = [LegendEntry(idx=k, delete=True) for k in range(legend_entries, len(lines))]
    return chart


def anchor_at(x_pt: float, y_pt: float, width_cm: float, height_cm: float) -> AbsoluteAnchor:
    """An anchor ``x_pt``, ``y_pt`` from the sheet's top left corner. The rows are as high in
    Excel as in LibreOffice, the columns are not (a column's width is in digits of the
    default font, and the font may be another), so a chart placed by a cell would move with
    the font; placed here, charts in a row sit side by side, in either."""
    return AbsoluteAnchor(pos=XDRPoint2D(x=int(x_pt * 12700), y=int(y_pt * 12700)),
                          ext=XDRPositiveSize2D(cx=cm_to_EMU(width_cm), cy=cm_to_EMU(height_cm)))


def place(ws, chart: ScatterChart, anchor: str) -> None:
    ws.add_chart(chart, anchor)


def column_bounds(values, zero: bool = False, relative_span: float = 0.1, min_span: float = 0.0
                  ) -> tuple[float, float, float]:
    """Nice bounds of ``values``; the span is at least ``relative_span`` of the largest
    magnitude (and ``min_span``), so that a constant with numerical noise reads as constant.

    >>> column_bounds([500.0, 500.2, 499.9])[:2]
    (470.0, 530.0)
    """
    vals = [float(v) for v in values if v is not None and isinstance(v, (int, float)) and math.isfinite(v)]
    if not vals:
        return 0.0, 1.0, 0.2
    big = max(abs(min(vals)), abs(max(vals)))
    return nice_bounds(min(vals), max(vals), zero=zero, min_span=max(min_span, relative_span * big))
