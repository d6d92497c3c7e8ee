"""The sheet of one dynamic scenario: its summary and checks, the charts against time and the
envelope along the belt, and the time series and envelope tables the charts read.

Printed one page wide: the summary and the checks first, then the charts two a row, each
row of charts kept whole on a page (manual page breaks, :func:`style.paginate`); the tables
stay on the sheet, not on paper. :mod:`conveyor_calc.workbook.writer` gives each scenario
its sheet.
"""

from __future__ import annotations

from typing import Any

import pandas as pd
from openpyxl.styles import Alignment
from openpyxl.utils import get_column_letter

from . import charts, style
from .report import clean, where_text

DYNAMIC_PREFIX = "Dyn "
RIGHT, CENTER = Alignment(horizontal="right"), Alignment(horizontal="center")

#: quantity -> (title, unit, number format), in the order of the charts
_QUANTITIES = {
    "tension_kN": ("Belt tension", "kN", "#,##0"),
    "velocity_m_s": ("Belt velocity", "m/s", "0.00"),
    "takeup_travel_m": ("Take-up travel", "m", "0.00"),
    "takeup_tension_kN": ("Take-up tension", "kN", "#,##0"),
    "takeup_force_kN": ("Take-up force", "kN", "#,##0"),
    "drive_force_kN": ("Drive force", "kN", "#,##0"),
    "drive_torque_kNm": ("Drive torque", "kN·m", "#,##0"),
    "drive_power_kW": ("Drive power", "kW", "#,##0"),
    "power_kW": ("Power", "kW", "#,##0"),
    "drive_slip_m": ("Drive slip travel", "m", "0.00"),
    "acceleration_m_s2": ("Acceleration", "m/s²", "0.00"),
    "displacement_m": ("Displacement", "m", "0.00"),
}

#: the charts: 16 x 8.5 cm, two a row, 17 rows of 15 pt (9 cm) a row of charts: two rows of
#: charts fit on a page at the scale (83 %) the two charts print at one page wide
CHART_W_CM, CHART_H_CM, CHART_ROWS, PER_ROW = 16.0, 8.5, 17, 2
CHART_GAP_PT, CHART_TOP_PT = 12.0, 6.0


def dynamic_frames(dynamic_results: Any) -> list[tuple[str, pd.DataFrame, pd.DataFrame]]:
    """(scenario name, time series, envelope) for each scenario in ``dynamic_results``.

    Accepted shapes (the dynamic FEM's result type is not fixed yet): a mapping
    ``name -> (time_series, envelope)``; a mapping or list of objects with
    ``time_series_frame()`` and ``envelope_frame()`` (and ``name`` for a list).
    """
    if dynamic_results is None:
        return []
    items = dynamic_results.items() if hasattr(dynamic_results, "items") else \
        [(getattr(x, "name", f"scenario {i + 1}"), x) for i, x in enumerate(dynamic_results)]
    out = []
    for name, res in items:
        if isinstance(res, (tuple, list)) and len(res) == 2:
            ts, env = res
        elif hasattr(res, "time_series_frame") and hasattr(res, "envelope_frame"):
            ts, env = res.time_series_frame(), res.envelope_frame()
        else:
            # a result the writer cannot show must not vanish from the workbook unnoticed
            raise TypeError(f"dynamic result {name!r} ({type(res).__name__}) has neither "
                            "(time_series, envelope) frames nor time_series_frame()/envelope_frame()")
        out.append((str(name), ts, env))
    return out


def dynamic_sheet_name(name: str, taken: set[str]) -> str:
    bad = '[]:*?/\\'
    cleaned = "".join("_" if ch in bad else ch for ch in name).strip("'")
    base = (DYNAMIC_PREFIX + cleaned)[:31]
    out, k = base, 2
    while out in taken:
        suffix = f" ({k})"
        out = base[:31 - len(suffix)] + suffix
        k += 1
    return out


def scenario_names(dynamic_results: Any) -> list[str]:
    if dynamic_results is None:
        return []
    if hasattr(dynamic_results, "items"):
        return [str(k) for k in dynamic_results]
    return [str(getattr(x, "name", f"scenario {i + 1}")) for i, x in enumerate(dynamic_results)]


def _quantity(column: str) -> tuple[str, str | None]:
    """``"tension_kN@tail"`` -> ("tension_kN", "tail")."""
    q, _, station = column.partition("@")
    return q, station or None


def _qtitle(q: str) -> tuple[str, str, str]:
    if q in _QUANTITIES:
        return _QUANTITIES[q]
    name, _, unit = q.rpartition("_")
    if not name:
        return q.replace("_", " ").capitalize(), "", "General"
    return name.replace("_", " ").capitalize(), unit.replace("_", "/"), "General"


def from_the_tail(env: pd.DataFrame) -> pd.DataFrame:
    """The envelope rows in the order of the static chart: from the tail along the carry
    strand to the head, then the return strand back to the tail (the model may number its
    elements from elsewhere, e.g. the take-up)."""
    if "strand" not in env.columns or not len(env):
        return env
    carry = (env["strand"].astype(str) == "carry").to_numpy()
    if carry.all() or not carry.any():
        return env
    starts = [i for i in range(len(env)) if carry[i] and not carry[i - 1]]
    if not starts:
        return env
    k = starts[0]
    order = list(range(k, len(env))) + list(range(k))
    return env.iloc[order].reset_index(drop=True)


#: the fact that says what ran; it goes first in the summary, before what the run gave
KIND_LABEL = "Kind, load, drag law"


def scenario_facts(s: dict[str, Any], duration_s: float | None = None) -> list[tuple[str, Any, str, str]]:
    """The Dyn sheet's summary rows beyond the envelope's, from one scenario's entry of the
    JSON summary (``dynamics.scenarios.summarise``; the same numbers as the JSON): the event's
    time, slip, roll-back, take-up end stop, wave speeds, damping frequency, the material and
    each drive's peak force, power and least slip margin. A time the event never reached
    reads "not reached"."""
    def when(v):
        return v if v is not None else "not reached"

    rows: list[tuple[str, Any, str, str]] = [
        (KIND_LABEL, f"{s.get('kind', '')}, {s.get('load', '')} belt, {s.get('method', '')}", "", "@")]
    starting = s.get("kind") in ("start", "restart")
    if starting:
        rows.append(("Start time (whole belt above 99 % of the speed)", when(s.get("event_time_s")), "s", "0.00"))
    elif s.get("kind") != "hold":
        rows += [("Stop time, whole belt at rest (below 1 % of the speed)", when(s.get("event_time_s")), "s", "0.00"),
                 ("Stop time of the drive pulleys", when(s.get("drive_stop_time_s")), "s", "0.00"),
                 ("Roll-back of the drive pulley after the stop", s.get("rollback_m"), "m", "0.000"),
                 ("Backward travel of the belt, largest (elastic recoil too)", s.get("belt_rollback_m"), "m", "0.000")]
    rows += [("Belt slip on the drive pulleys, largest", s.get("drive_slip_m"), "m", "0.000"),
             ("Take-up on an end stop", s.get("takeup_end_stop_s"), "s", "0.00"),
             ("Wave speed, carry strand (load and state of the scenario)", s.get("wave_speed_m_s"), "m/s", "#,##0"),
             ("Wave speed, return strand", s.get("wave_speed_return_m_s"), "m/s", "#,##0"),
             ("Damping: the loss factor holds at", s.get("damping_frequency_Hz"), "Hz", "0.000")]
    mat = s.get("material") or {}
    if mat:
        rows += [("Material on the belt, start / end", f"{mat.get('on_belt_start_t', 0):,.1f} / "
                  f"{mat.get('on_belt_end_t', 0):,.1f}", "t", "@"),
                 ("Material fed / discharged / spilled", f"{mat.get('fed_t', 0):,.1f} / {mat.get('discharged_t', 0):,.1f}"
                  f" / {mat.get('spilled_t', 0):,.1f}", "t", "@")]
    for name, d in (s.get("drives") or {}).items():
        rows += [(f"{name}: peak force / torque (motor shaft)", f"{d['peak_force_kN']:,.1f} kN / "
                  f"{d['peak_torque_kNm']:,.2f} kN m", "", "@"),
                 (f"{name}: peak power", d["peak_power_kW"], "kW", "#,##0"),
                 (f"{name}: least slip margin", d.get("least_slip_margin"), "", "0.00")]
    return rows


def _widths(labels: list[str], checks) -> dict[str, float]:
    """Column widths of the summary and checks: the check's name and rule on one line where
    they reasonably can be, the place wrapped."""
    def longest(texts, lo: float, hi: float) -> float:
        return max(lo, min(hi, max((len(str(t)) for t in texts), default=0) * 0.95 + 2))

    return {"A": longest(labels + [c.name for c in checks], 36, 62),
            "B": longest([c.location for c in checks], 14, 38),
            "C": 11,
            "D": longest([f"{c.rule} {c.unit}".strip() for c in checks], 12, 40),
            "E": 9}


def write_dynamic_sheet(ws, name: str, frame_time_series: pd.DataFrame, frame_envelope: pd.DataFrame,
                        checks=(), facts: list[tuple[str, Any, str, str]] = ()) -> None:
    """Fill ``ws`` with one dynamic scenario: summary, checks, charts, time series, envelope.

    ``frame_time_series``: column ``time_s`` then columns ``<quantity>@<station>``
    (``tension_kN@tail``, ``velocity_m_s@drive 1``) and station-less ones
    (``takeup_travel_m``). ``frame_envelope``: ``station``, ``distance_m``,
    ``max_tension_kN``, ``min_tension_kN``, ``static_tension_kN``. Charts: tension and
    velocity against time at each station, the take-up and the drives against time, the
    envelope along the belt (and one chart for any other quantity). ``checks``: the
    scenario's checks (with the place each governs at). ``facts``: more summary rows (label,
    value, unit, number format), e.g. :func:`scenario_facts`.
    """
    ts = frame_time_series.reset_index(drop=True)
    env = from_the_tail(frame_envelope.reset_index(drop=True))
    if "time_s" not in ts.columns:
        raise ValueError("the time-series frame needs a 'time_s' column")
    for col in ("station", "distance_m", "max_tension_kN", "min_tension_kN"):
        if col not in env.columns:
            raise ValueError(f"the envelope frame needs a {col!r} column")
    if ws["A1"].value is None:
        style.title_band(ws, f"Dynamic scenario {name}", "")
    ws["A4"] = f"Scenario: {name}"
    ws["A4"].font = style.HEAD_FONT

    # the summary: label, value, unit
    t = ts["time_s"].astype(float)
    facts = list(facts)
    summary: list[tuple[str, Any, str, str]] = [
        ("Simulated time", float(t.max() - t.min()) if len(t) else 0.0, "s", "0.0")]
    summary += [f for f in facts if f[0] == KIND_LABEL]
    if len(env):
        tmax_i = env["max_tension_kN"].astype(float).idxmax()
        tmin_i = env["min_tension_kN"].astype(float).idxmin()
        for label, i, col, t_col in (("Largest", tmax_i, "max_tension_kN", "max_time_s"),
                                     ("Least", tmin_i, "min_tension_kN", "min_time_s")):
            summary.append((f"{label} tension, at {where_text(env, i, True)}", float(env.loc[i, col]), "kN", "#,##0.0"))
            if t_col in env.columns:
                summary.append((f"{label} tension, when", float(env.loc[i, t_col]), "s", "0.00"))
    for c in ts.columns:
        if _quantity(c)[0] == "takeup_travel_m":
            summary += [("Take-up travel, largest", float(ts[c].max()), "m", "0.000"),
                        ("Take-up travel, least", float(ts[c].min()), "m", "0.000")]
    summary += [f for f in facts if f[0] != KIND_LABEL]
    # the widths first: the heights of the wrapped rows and the places of the charts follow from them
    env_col = len(ts.columns) + 2
    env_cols = [c for c in ("station", "strand", "chainage_m", "distance_m", "max_tension_kN", "min_tension_kN",
                            "static_tension_kN") if c in env.columns]
    for col, width in _widths([s[0] for s in summary], checks).items():
        ws.column_dimensions[col].width = width
    chart_pt = CHART_W_CM / 2.54 * 72
    # the columns right of the checks end where the charts do: the printed page is as wide as they are
    last_col = max(5, style.widths_to(ws, 6, (PER_ROW * chart_pt + (PER_ROW - 1) * CHART_GAP_PT) / 0.75))
    for j in range(last_col + 1, env_col + len(env_cols)):
        ws.column_dimensions[get_column_letter(j)].width = 14
    row = 5
    style.block_title(ws, row, "Summary", 3, ("Value", "Unit"))
    for label, value, unit, fmt in summary:
        row += 1
        ws.cell(row=row, column=1, value=label).border = style.BOX
        v = ws.cell(row=row, column=2, value=clean(value, fmt))
        v.number_format, v.alignment, v.border = fmt, RIGHT, style.BOX
        ws.cell(row=row, column=3, value=unit or None).border = style.BOX
        style.wrap_row(ws, row, (1,), also=(2, 3))
    keep = [(5, row)]
    row += 2
    if checks:
        style.block_title(ws, row, "Checks of this scenario", 5, ("Where", "Value", "Rule", "Result"))
        # the whole table on one page with its head where it fits on one (else its title, head
        # and first rows): split after the long summary, its second part had no head
        keep += [(row, row + len(checks)), (row, row + min(3, len(checks)))]
        for ch in checks:
            row += 1
            vals = (ch.name, ch.location or None, clean(ch.value, "#,##0.00"), f"{ch.rule} {ch.unit}".strip(),
                    "PASS" if ch.passed else "FAIL")
            for j, val in enumerate(vals, start=1):
                ws.cell(row=row, column=j, value=val).border = style.BOX
            ws.cell(row=row, column=3).number_format = "#,##0.00"
            ws.cell(row=row, column=3).alignment = RIGHT
            res = ws.cell(row=row, column=5)
            res.fill, res.font = (style.PASS_FILL, style.PASS_FONT) if ch.passed else (style.FAIL_FILL, style.FAIL_FONT)
            res.alignment = CENTER
            if not ch.passed:
                ws.cell(row=row, column=1).font = style.FAIL_FONT
            style.wrap_row(ws, row, (1, 2, 4), also=(3, 5))
        row += 2
    chart_top = row

    # the charts, two a row, a little below the top of their row of charts (so that neither
    # printer draws a chart's top edge at the foot of the page before)
    groups: dict[str, list[str]] = {}
    for c in ts.columns[1:]:
        groups.setdefault(_quantity(c)[0], []).append(c)
    n_charts = len(groups) + 1
    grid_rows = -(-n_charts // PER_ROW)
    charts_end = chart_top + grid_rows * CHART_ROWS - 1
    keep += [(chart_top + k * CHART_ROWS, chart_top + (k + 1) * CHART_ROWS - 1) for k in range(grid_rows)]
    table_row = charts_end + 2

    # time-series table
    style.block_title(ws, table_row, "Time series", len(ts.columns))
    head = table_row + 1
    for j, c in enumerate(ts.columns, start=1):
        q, station = _quantity(c)
        title, unit, _ = _qtitle(q) if c != "time_s" else ("Time", "s", "0.00")
        style.header_cell(ws, head, j, f"{title}{' at ' + station if station else ''} ({unit})" if unit else title)
    first = head + 1
    values = ts.to_numpy()
    for i in range(len(ts)):
        for j in range(len(ts.columns)):
            c = ws.cell(row=first + i, column=j + 1, value=clean(values[i, j]))
            c.number_format = "0.000" if j == 0 else "#,##0.000"
    last = first + max(len(ts), 1) - 1

    # envelope table, to the right
    env_titles = {"station": "Station", "strand": "Strand", "chainage_m": "Chainage from the tail (m)",
                  "distance_m": "Distance along the belt, as the model measures it (m)",
                  "max_tension_kN": "Largest tension (kN)", "min_tension_kN": "Least tension (kN)",
                  "static_tension_kN": "Static tension (kN)"}
    style.block_title(ws, table_row, "Envelope along the belt", len(env_cols), col=env_col)
    for j, c in enumerate(env_cols):
        style.header_cell(ws, head, env_col + j, env_titles[c])
    for i in range(len(env)):
        for j, c in enumerate(env_cols):
            v = env.iloc[i][c]
            text = c in ("station", "strand")
            cell = ws.cell(row=first + i, column=env_col + j, value=str(v) if text else clean(v))
            if not text:
                cell.number_format = "#,##0.0"
    env_last = first + max(len(env), 1) - 1
    style.wrap_row(ws, head, range(1, env_col + len(env_cols)), vertical="center")

    # the charts
    x_bounds = charts.column_bounds(t, relative_span=0)
    # the envelope along the belt next to the tensions at the stations, then the rest
    anchors = [charts.anchor_at(k % PER_ROW * (chart_pt + CHART_GAP_PT),
                                style.rows_pt(ws, 1, chart_top + (k // PER_ROW) * CHART_ROWS - 1) + CHART_TOP_PT,
                                CHART_W_CM, CHART_H_CM) for k in range(n_charts)]
    envelope_at = 1 if n_charts > 1 else 0
    anchors_left = anchors[:envelope_at] + anchors[envelope_at + 1:]
    order = sorted(groups, key=lambda q: (list(_QUANTITIES).index(q) if q in _QUANTITIES else 99, q))
    for k, q in enumerate(order):
        cols = groups[q]
        title, unit, fmt = _qtitle(q)
        lines = []
        vals = []
        for c in cols:
            j = list(ts.columns).index(c) + 1
            lines.append(charts.Line(_quantity(c)[1] or title, 1, j, first, last))
            vals += list(ts[c].astype(float))
        y_title = f"{title} ({unit})" if unit else title
        where = ("at the drives" if q.startswith("drive_") else "at the stations") \
            if any(_quantity(c)[1] for c in cols) else ""
        force_like = unit in ("kN", "kW", "kN·m") or q.startswith(("tension", "takeup_tension", "drive_force"))
        chart = charts.xy_chart(ws, f"{name}: {title.lower()} {where}".strip(), "Time (s)", y_title, lines,
                                x_bounds=x_bounds,
                                y_bounds=charts.column_bounds(vals, zero=force_like,
                                                              min_span=0.1 if unit in ("m", "m/s") else 0.0),
                                width_cm=CHART_W_CM, height_cm=CHART_H_CM, x_format="0", y_format=fmt)
        ws.add_chart(chart, anchors_left[k])
    env_lines = []
    evals = []
    colors = {"max_tension_kN": "C00000", "min_tension_kN": "2E75B6", "static_tension_kN": "7F7F7F"}
    dashes = {"max_tension_kN": "solid", "min_tension_kN": "solid", "static_tension_kN": "dash"}
    xkey = "chainage_m" if "chainage_m" in env_cols else "distance_m"
    dcol = env_col + env_cols.index(xkey)
    for c in ("max_tension_kN", "min_tension_kN", "static_tension_kN"):
        if c in env_cols:
            env_lines.append(charts.Line(env_titles[c].removesuffix(" (kN)"), dcol, env_col + env_cols.index(c), first,
                                         env_last, color=colors[c], dash=dashes[c]))
            evals += list(env[c].astype(float))
    x_title = charts.CHAINAGE_TITLE if xkey == "chainage_m" else "Distance along the belt (m), as the model measures it"
    chart = charts.xy_chart(ws, f"{name}: tension envelope along the belt", x_title,
                            "Belt tension (kN)", env_lines, x_bounds=charts.column_bounds(env[xkey], relative_span=0),
                            y_bounds=charts.column_bounds(evals, zero=True), width_cm=CHART_W_CM,
                            height_cm=CHART_H_CM, x_format="#,##0", y_format="#,##0")
    ws.add_chart(chart, anchors[envelope_at])

    style.print_setup(ws, landscape=True)
    # print the summary, the checks and the charts; the time series stay on the sheet, not on paper
    ws.print_area = f"A1:{get_column_letter(last_col)}{charts_end}"
    style.paginate(ws, charts_end, last_col, keep)
