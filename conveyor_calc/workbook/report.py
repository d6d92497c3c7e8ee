"""The Design Summary sheet: the one- or two-page design report an engineer hands in.

Layout (after the structure of the commercial tools' design reports, see
``docs/verdict.md``): title block, the verdict with every failing check by name, then two
panels (left: material, conveyor data, belt, idlers; right: tensions and power by load
case, take-up, drives), a page break, then the pulley table, one line per dynamic
scenario, the methods side by side, the assumed defaults used (the warnings) and the
designer's comments. Every number says where it came from: "input", the method that
computed it (the governing method unless named), or the scenario.

Printed A4 landscape on two pages at a fixed 72 % (a manual break between the pages: Excel and
LibreOffice ignore manual breaks under "fit to pages").
"""

from __future__ import annotations

import datetime as _dt
import math
from typing import Any

from openpyxl.styles import Alignment, Font, PatternFill
from openpyxl.utils import get_column_letter
from openpyxl.worksheet.pagebreak import Break

from ..model.design import G, Design
from ..static.results import StaticResult, key_results
from ..verdict import Verdict, describe
from . import style
from .style import FAIL_FILL, FAIL_FONT, PASS_FILL, PASS_FONT

LEFT, RIGHT, CENTER = Alignment(horizontal="left"), Alignment(horizontal="right"), Alignment(horizontal="center")
WRAP_LEFT = Alignment(horizontal="left", vertical="top", wrap_text=True)
BIG_PASS = Font(name=style.FONT, color="006100", bold=True, size=13)
BIG_FAIL = Font(name=style.FONT, color="9C0006", bold=True, size=13)
BIG_INCOMPLETE = Font(name=style.FONT, color="7F6000", bold=True, size=13)
INCOMPLETE_FILL = PatternFill("solid", start_color="FFF2CC", end_color="FFF2CC")
MIDDLE = Alignment(vertical="center")
WRAP_MIDDLE = Alignment(horizontal="left", vertical="center", wrap_text=True)
LABEL_FONT = Font(name=style.FONT, color="595959")

#: column widths: left panel A-D, a gap E, right panel F-L
WIDTHS = {"A": 30, "B": 11, "C": 10, "D": 11, "E": 2, "F": 28, "G": 10, "H": 10, "I": 10, "J": 10, "K": 10, "L": 8}
LAST_COL = 12
#: the full-width table columns (the gap E left out)
FULL = (1, 2, 3, 4, 6, 7, 8, 9, 10, 11, 12)

LOAD_CASE_TITLES = {"full": "Full load", "empty": "Empty belt", "inclines_loaded": "Inclines loaded",
                    "declines_loaded": "Declines loaded"}
SHORT_TITLES = {"full": "Full load", "empty": "Empty", "inclines_loaded": "Inclines", "declines_loaded": "Declines"}
METHOD_TITLES = {"iso5048": "ISO 5048", "cema": "CEMA", "analytical": "Analytical"}


def method_title(m: str) -> str:
    return METHOD_TITLES.get(m, m)


def clean(v: Any, fmt: str | None = None) -> Any:
    """A cell value: None for NaN and infinities; a value that would print as "-0.0" in
    ``fmt`` (or as -0 to 1e-9) becomes 0."""
    if v is None or isinstance(v, (str, bool)):
        return v
    try:
        f = float(v)
    except (TypeError, ValueError):
        return v
    if not math.isfinite(f):
        return None
    decimals = 9
    if fmt and fmt != "General":
        head = fmt.split(";")[0]
        decimals = len(head.split(".")[1].rstrip("%")) if "." in head else 0
        if head.endswith("%"):
            decimals += 2
    if f < 0 and abs(f) < 0.5 * 10.0 ** (-decimals):
        return 0.0
    return f + 0.0  # -0.0 -> 0.0


def as_date(text: str) -> Any:
    """The date field as a date (so it prints as one): an ISO date ("2026-12-01"), or an
    Excel date serial ("46357", what a date entered as a formula such as =TODAY() or
    =DATE(2026,12,1) reads back as; day 0 is 1899-12-30 in Excel's 1900 system). Other text
    stays text."""
    if not text:
        return ""
    t = str(text).strip()
    if t.isdigit() and 20000 <= int(t) <= 80000:  # 1954 .. 2119
        return _dt.date(1899, 12, 30) + _dt.timedelta(days=int(t))
    try:
        return _dt.date.fromisoformat(t[:10]) if len(t) == 10 else text
    except ValueError:
        return text


def date_text(text: str) -> str:
    """The date field for a line of text: ISO date, whatever way it was entered."""
    d = as_date(text)
    return d.isoformat() if isinstance(d, _dt.date) else str(d or "")


class Panel:
    """Label / value / unit / source rows in four columns from ``col``, from ``row`` down."""

    def __init__(self, ws, row: int, col: int, width: int = 4):
        self.ws, self.row, self.col, self.width = ws, row, col, width

    def section(self, title: str, headings: tuple[str, ...] = ()) -> None:
        style.block_title(self.ws, self.row, title, self.width, headings, col=self.col)
        self.row += 1

    def kv(self, label: str, value: Any, unit: str = "", fmt: str | None = None, source: str = "") -> None:
        ws, c0 = self.ws, self.col
        ws.cell(row=self.row, column=c0, value=label).border = style.BOX
        v = ws.cell(row=self.row, column=c0 + 1, value=clean(value, fmt))
        v.border = style.BOX
        if fmt and not isinstance(value, str):
            v.number_format = fmt
        v.alignment = LEFT if isinstance(value, str) else RIGHT
        ws.cell(row=self.row, column=c0 + 2, value=unit or None).border = style.BOX
        s = ws.cell(row=self.row, column=c0 + 3, value=source or None)
        s.border = style.BOX
        s.font = style.NOTE_FONT
        self.row += 1

    def table_head(self, heads: tuple[str, ...], height: float | None = None) -> None:
        for j, h in enumerate(heads):
            style.header_cell(self.ws, self.row, self.col + j, h)
        if height:
            self.ws.row_dimensions[self.row].height = height
        self.row += 1

    def table_row(self, values: list[Any], fmts: list[str | None]) -> None:
        for j, (v, f) in enumerate(zip(values, fmts)):
            c = self.ws.cell(row=self.row, column=self.col + j, value=clean(v, f))
            c.border = style.BOX
            if f and not isinstance(v, str):
                c.number_format = f
                c.alignment = RIGHT
        self.row += 1


def _full_row(ws, row: int, values: dict[int, Any], fmts: dict[int, str] | None = None, head: bool = False) -> None:
    for col, v in values.items():
        if head:
            style.header_cell(ws, row, col, v)
            continue
        f = (fmts or {}).get(col)
        c = ws.cell(row=row, column=col, value=clean(v, f))
        c.border = style.BOX
        if f and not isinstance(v, str):
            c.number_format = f
            c.alignment = RIGHT
    if head:
        ws.row_dimensions[row].height = 30


def _text_row(ws, row: int, text: str, font: Font | None = None, fill: PatternFill | None = None,
              chars_per_line: int = 150) -> None:
    """One merged, wrapped row across the page."""
    ws.merge_cells(start_row=row, start_column=1, end_row=row, end_column=LAST_COL)
    c = ws.cell(row=row, column=1, value=text)
    c.alignment = WRAP_LEFT
    if font:
        c.font = font
    if fill:
        for j in range(1, LAST_COL + 1):
            ws.cell(row=row, column=j).fill = fill
    lines = max(1, math.ceil(len(text) / chars_per_line))
    if lines > 1:
        ws.row_dimensions[row].height = (11.5 if font is not None and (font.sz or 11) <= 9 else 15) * lines


def pulley_forces(result: StaticResult, wraps_rad: list[float], method: str, load_case: str, start: bool = False
                  ) -> list[tuple[int, float, float, float]]:
    """(pulley index, tension in, tension out, resultant) in N for every pulley.

    The resultant of the two belt tensions wrapping a pulley by the angle phi (vector sum
    of forces along the two belt directions; the pulley's own weight left out):
    R = sqrt(T_in^2 + T_out^2 - 2 T_in T_out cos(phi))  (CEMA 7th ed., pulley loads; DIN 22101
    pulley resultant). phi = 180 deg gives T_in + T_out. ``wraps_rad``: phi of each pulley
    (``design.pulleys`` order).
    """
    c = result.case(method, load_case)
    T = c.tension_start_N if start else c.tension_N
    out = []
    seen = set()
    for seg in result.loop.segments:
        if seg.kind != "pulley" or seg.pulley is None or seg.pulley in seen:
            continue
        seen.add(seg.pulley)
        t_in, t_out = float(T[seg.start]), float(T[seg.end])
        phi = wraps_rad[seg.pulley]
        r = math.sqrt(max(t_in ** 2 + t_out ** 2 - 2 * t_in * t_out * math.cos(phi), 0.0))
        out.append((seg.pulley, t_in, t_out, r))
    return out


def where_text(env, idx, compact: bool = False) -> str:
    """Where an envelope row lies: the station's name, else its chainage and strand
    (``compact``: "1,110 m, carry")."""
    row = env.loc[idx]
    st = str(row.get("station", "") or "")
    if st:
        return st
    if "chainage_m" in env.columns:
        strand = f", {row['strand']} strand" if "strand" in env.columns and row.get("strand") else ""
        if compact:
            return f"{float(row['chainage_m']):,.0f} m" + (f", {row['strand']}" if strand else "")
        return f"chainage {float(row['chainage_m']):,.0f} m{strand}"
    return f"{float(row['distance_m']):,.0f} m along the belt"


def fill_summary(ws, design: Design, result: StaticResult, v: Verdict,
                 dynamic: list[tuple[str, Any, Any, Any]], version: str) -> int:
    """Fill the Design Summary below the title band (rows 1-3). ``dynamic``: (name, result,
    time series, envelope) per scenario. Returns the last row used."""
    d, r = design, result
    c = d.conveyor
    gov = r.governing_method
    G_ = method_title(gov)
    wraps = [p.wrap_rad for p in d.pulleys]

    # -- title block: three rows of label/value pairs across the page
    row = 5
    style.block_title(ws, row, "Title block", LAST_COL)
    row += 1
    pairs = ((("Project", c.project), ("Client", c.client), ("Conveyor", c.name)),
             (("Designed by", c.engineer), ("Checked by", c.checker), ("Approved by", c.approver)),
             (("Date", as_date(c.date)), ("Program", f"conveyor_calc {version}"), ("Revision", c.revision)),
             (("Governing method", G_), ("Description", c.description), None))
    spans = ((1, 2, 4), (6, 7, 9), (10, 11, 12))  # label column, value from, value to
    for line in pairs:
        for k, (pair, (lc, v0, v1)) in enumerate(zip(line, spans)):
            if pair is None:
                continue
            label, value = pair
            if k == 1 and line[2] is None:
                v1 = LAST_COL
            lab = ws.cell(row=row, column=lc, value=label)
            lab.font = LABEL_FONT
            lab.border = style.BOX
            lab.alignment = MIDDLE  # level with a value that wraps to two lines
            ws.merge_cells(start_row=row, start_column=v0, end_row=row, end_column=v1)
            cell = ws.cell(row=row, column=v0, value=value or None)
            cell.font = style.HEAD_FONT
            cell.alignment = Alignment(horizontal="left", vertical="center")
            if isinstance(value, _dt.date):
                cell.number_format = "yyyy-mm-dd"
            if isinstance(value, str) and len(value) > 1.1 * sum(WIDTHS[get_column_letter(j)]
                                                                 for j in range(v0, v1 + 1)):
                cell.alignment = WRAP_MIDDLE
                cell.font = Font(name=style.FONT, bold=True, size=9)
                ws.row_dimensions[row].height = 26
        row += 1
    row += 1

    # -- the verdict
    if v.passed and not v.complete:  # no pass is claimed before every scenario has run
        _text_row(ws, row, f"VERDICT: INCOMPLETE: all {v.count} checks run pass (the static checks by {G_} and the "
                  f"design checks); dynamic scenarios not run: {', '.join(v.not_run)}",
                  font=BIG_INCOMPLETE, fill=INCOMPLETE_FILL)
    else:
        _text_row(ws, row, "VERDICT: " + v.headline().split(":")[0] + (
            f": all {v.count} checks pass" if v.passed else f": {len(v.failing)} of {v.count} checks fail")
            + f" (the static checks by {G_}, the design checks and every dynamic scenario's checks)",
            font=BIG_PASS if v.passed else BIG_FAIL, fill=PASS_FILL if v.passed else FAIL_FILL)
    ws.row_dimensions[row].height = 20
    row += 1
    shown = v.failing[:5]
    for ch in shown:
        _text_row(ws, row, "FAIL  " + describe(ch), font=FAIL_FONT)
        row += 1
    if len(v.failing) > len(shown):
        _text_row(ws, row, f"... and {len(v.failing) - len(shown)} more: every check is listed on the Checks sheet, "
                           "failing ones first", font=FAIL_FONT)
        row += 1
    row += 1
    top = row

    # -- left panel
    left = Panel(ws, top, 1)
    m = d.material
    left.section("Material", ("Value", "Unit", "Source"))
    left.kv("Material", m.name, source="input")
    left.kv("Bulk density", m.bulk_density_kg_m3 / 1000, "t/m³", "0.00", "input")
    if m.surcharge_angle_rad is not None:
        left.kv("Surcharge angle", math.degrees(m.surcharge_angle_rad), "°", "0", "input")
    elif getattr(m, "equivalent_slope_angle_rad", None) is not None:
        left.kv("Equivalent slope angle (DIN 22101)", math.degrees(m.equivalent_slope_angle_rad), "°", "0", "input")
    if getattr(m, "internal_friction_angle_rad", None):
        left.kv("Angle of internal friction", math.degrees(m.internal_friction_angle_rad), "°", "0", "input")
    left.kv("Largest lump size", m.lump_size_m * 1000, "mm", "0", "input")

    cap = r.capacity
    left.section("Conveyor data", ("Value", "Unit", "Source"))
    left.kv("Length, tail to head (horizontal)", d.length_m, "m", "#,##0.0", "input")
    left.kv("Lift, tail to head", d.lift_m, "m", "0.0", "input")
    left.kv("Belt length (loop)", r.loop.belt_length_m, "m", "#,##0.0", "profile")
    left.kv("Design capacity", m.capacity_kg_s * 3.6, "t/h", "#,##0", "input")
    left.kv("Belt speed", d.belt.speed_m_s, "m/s", "0.00", "input")
    left.kv("Filling of the full cross-section", cap.filling_ratio * 100, "%", "0.0", "ISO 5048 §4")
    left.kv("Steepest slope, loaded carry strand", math.degrees(cap.steepest_slope_rad), "°", "0.0", "profile")

    b = d.belt
    sf = [r.governing(lc).belt_safety_factor for lc in r.load_cases]
    sfs = [r.governing(lc).belt_safety_factor_start for lc in r.load_cases]
    left.section("Belt", ("Value", "Unit", "Source"))
    left.kv(f"Class ({b.type.replace('_', ' ')} carcass)",
            f"{'ST' if b.type == 'steel_cord' else 'EP'}{b.rating_N_m / 1000:g}", source="input")
    left.kv("Width", b.width_m * 1000, "mm", "0", "input")
    left.kv("Covers, top / bottom", f"{b.top_cover_m * 1000:g} / {b.bottom_cover_m * 1000:g}", "mm", source="input")
    left.kv("Mass", b.mass_kg_m, "kg/m", "0.0", "input")
    left.kv("Elastic modulus", b.modulus_N_m / 1000, "kN/m", "#,##0", "input")
    left.kv("Safety factor, running (least)", min(sf), "", "0.00", G_)
    left.kv("Safety factor, starting (least)", min(sfs), "", "0.00", G_)
    left.kv("Safety factor required, running", d.criteria.belt_safety_factor_required, "", "0.00", "input")

    # -- right panel: tensions and power by load case (governing method)
    right = Panel(ws, top, 6, width=7)
    lcs = list(r.load_cases)[:5]
    heads = tuple(SHORT_TITLES.get(lc, lc) for lc in lcs)
    right.section(f"Tensions and power by load case: {G_}", ())
    right.table_head(("Quantity",) + heads + ("Unit",) if len(lcs) == 5 else
                     ("Quantity",) + heads + ("",) * (5 - len(lcs)) + ("Unit",))
    for k in _CASE_ROWS:
        vals = [k.value(r.governing(lc)) for lc in lcs] + [None] * (5 - len(lcs))
        right.table_row([k.label] + vals + [k.unit], [None] + [k.number_format] * 5 + [None])
    right.table_row(["Installed power", d.installed_power_W / 1000] + [None] * 4 + ["kW"],
                    [None, "#,##0", None, None, None, None, None])

    # the methods side by side, under the tensions, page 1 (comparison; only the governing one decides)
    full = "full" if "full" in r.load_cases else r.load_cases[0]
    if len(r.methods) > 1:
        right.row += 1
        mc = Panel(ws, right.row, 6, width=7)
        mc.section(f"Methods compared, {LOAD_CASE_TITLES.get(full, full).lower()} (only {G_} decides)", ())
        ms = list(r.methods)[:5]
        heads = ("Quantity",) + tuple(method_title(x) + ("*" if x == gov else "") for x in ms)
        mc.table_head(heads + ("",) * (6 - len(heads)) + ("Unit",))
        for k in _COMPARE_ROWS:
            vals = [k.value(r.case(x, full)) for x in ms]
            mc.table_row([k.label] + vals + [None] * (5 - len(vals)) + [k.unit], [None] + [k.number_format] * 5 + [None])
        right.row = mc.row
    page1_end = max(left.row, right.row)
    ws.row_breaks.append(Break(id=page1_end))
    row = page1_end + 2  # a blank row under the title rows page 2 repeats, as on page 1
    top = row

    # -- page 2, left: take-up and idlers; right: drives and brakes
    t = d.takeup
    design_force = max(r.governing(lc).takeup_force_N for lc in r.load_cases)
    required = max(r.governing(lc).takeup_force_required_N for lc in r.load_cases)
    tk = Panel(ws, top, 1)
    tk.section(f"Take-up ({t.type}, on {t.pulley})", ("Value", "Unit", "Source"))
    sized = t.force_N is None and t.mass_kg is None
    tk.kv("Take-up force" + (" (sized)" if sized else ""), design_force / 1000, "kN", "0.0", G_ if sized else "input")
    tk.kv("Least take-up force required", required / 1000, "kN", "0.0", G_)
    if t.type == "gravity":
        tk.kv("Counterweight mass", max(design_force / (G * t.reeving) - t.carriage_mass_kg, 0.0), "kg", "#,##0", G_)
    if t.travel_m is not None:
        tk.kv("Travel available", t.travel_m, "m", "0.0", "input")
    travels = [(name, float(getattr(res, "takeup_travel_range_m", math.nan))) for name, res, _, _ in dynamic]
    travels = [(n, x) for n, x in travels if math.isfinite(x)]
    if travels:
        n, x = max(travels, key=lambda p: p[1])
        tk.kv("Travel used (largest scenario)", x, "m", "0.00", n)

    # drive table
    dp = Panel(ws, top, 6, width=7)
    dp.section(f"Drives: {G_} (torque at the pulley in kN·m, running; least slip margins)", ())
    dp.table_head(("Drive (pulley)", "Motors kW", "Total kW", "Torque", "Share", "Slip run", "Start"))
    pulleys = {p.name: p for p in d.pulleys}
    for dr in d.drives:
        results = [dres for lc in r.load_cases for dres in r.governing(lc).drives if dres.name == dr.pulley]
        on_pulley = [x for x in d.drives if x.pulley == dr.pulley]
        part = (dr.count * dr.motor_power_W) / max(sum(x.count * x.motor_power_W for x in on_pulley), 1e-9)
        radius = pulleys[dr.pulley].diameter_m / 2 if dr.pulley in pulleys else math.nan
        torque = max((abs(x.force_N) for x in results), default=math.nan) * part * radius / 1000
        share = results[0].share * part if results else math.nan
        slip = min((x.slip_margin for x in results), default=math.nan)
        slip_s = min((x.slip_margin_start for x in results), default=math.nan)
        dp.table_row([f"{dr.name} ({dr.pulley})", f"{dr.count} x {dr.motor_power_W / 1000:g}",
                      dr.count * dr.motor_power_W / 1000, torque, share, slip, slip_s],
                     [None, None, "#,##0", "#,##0.0", "0.00", "0.00", "0.00"])
    for br in d.brakes:
        dp.table_row([f"brake {br.name} ({br.pulley})", f"{br.count} x {br.torque_Nm / 1000:g} kN·m", None, None,
                      None, None, None], [None] * 7)

    tk.row += 1
    left = tk
    left.section("Idlers", ("Carry", "Return", "Unit"))
    ci, ri = d.carry_idlers, d.return_idlers
    q_b, q_g = b.mass_kg_m, d.material_load_kg_m
    set_carry = (q_b + q_g) * G * ci.spacing_m
    set_return = q_b * G * ri.spacing_m
    for label, vals, unit, fmt in (
            ("Spacing", (ci.spacing_m, ri.spacing_m), "m", "0.00"),
            ("Trough angle", (math.degrees(ci.trough_angle_rad), math.degrees(ri.trough_angle_rad)), "°", "0"),
            ("Rolls x diameter", (f"{ci.rolls} x {ci.roll_diameter_m * 1000:g}",
                                  f"{ri.rolls} x {ri.roll_diameter_m * 1000:g}"), "mm", None),
            ("Load per set (q_B + q_G) g a", (set_carry / 1000, set_return / 1000), "kN", "0.00"),
            ("Mean load per roll", (set_carry / ci.rolls / 1000, set_return / ri.rolls / 1000), "kN", "0.00")):
        ws.cell(row=left.row, column=1, value=label).border = style.BOX
        for j, val in enumerate(vals, start=2):
            cell = ws.cell(row=left.row, column=j, value=clean(val, fmt))
            cell.border = style.BOX
            cell.alignment = RIGHT
            if fmt:
                cell.number_format = fmt
        ws.cell(row=left.row, column=4, value=unit).border = style.BOX
        left.row += 1

    row = max(left.row, dp.row) + 1

    # -- page 2: pulleys
    style.block_title(ws, row, f"Pulleys: {G_}, {LOAD_CASE_TITLES.get(full, full).lower()}", LAST_COL)
    row += 1
    cols = FULL
    _full_row(ws, row, dict(zip(cols, ("Pulley", "Role", "D (mm)", "Wrap (°)", "Position",
                                       "T in (kN)", "T out (kN)", "Resultant run (kN)",
                                       "Resultant start (kN)", "T in / T out", ""))), head=True)
    row += 1
    starting = {i: res for i, _, _, res in pulley_forces(r, wraps, gov, full, start=True)}
    for i, t_in, t_out, res in pulley_forces(r, wraps, gov, full):
        p = d.pulleys[i]
        pos = f"chainage {p.chainage_m:,.0f} m" if p.chainage_m is not None else \
            ("tail" if p.role == "tail" else "head")
        _full_row(ws, row, dict(zip(cols, (p.name, p.role, p.diameter_m * 1000, math.degrees(p.wrap_rad), pos,
                                           t_in / 1000, t_out / 1000, res / 1000, starting.get(i, math.nan) / 1000,
                                           t_in / t_out if t_out > 0 else None, None))),
                  dict(zip(cols, (None, None, "0", "0", None, "#,##0.0", "#,##0.0", "#,##0.0", "#,##0.0", "0.00"))))
        row += 1
    row += 1

    # dynamics: one line per scenario
    if dynamic:
        style.block_title(ws, row, "Dynamic scenarios (Method: the static state each scenario started from)",
                          LAST_COL)
        row += 1
        _full_row(ws, row, dict(zip(cols, ("Scenario", "Kind, load", "Method", "Start/stop time (s)",
                                           "Largest tension at (station or chainage)", "Largest (kN)",
                                           "Least (kN)", "Least tension at", "", "Take-up travel (m)", "Verdict"))), head=True)
        ws.merge_cells(start_row=row, start_column=9, end_row=row, end_column=10)
        row += 1
        for name, res, ts, env in dynamic:
            checks = [ch for ch in v.checks if ch.scenario == name]
            bad = sum(1 for ch in checks if not ch.passed)
            verdict_txt = "PASS" if not bad else f"FAIL ({bad})"
            imax = env["max_tension_kN"].astype(float).idxmax() if len(env) else None
            imin = env["min_tension_kN"].astype(float).idxmin() if len(env) else None
            vals = (name, f"{getattr(res, 'kind', '')}, {getattr(res, 'load_case', '')}".strip(", "),
                    method_title(getattr(res, "method", "") or ""), getattr(res, "event_time_s", None),
                    where_text(env, imax, True) if imax is not None else "",
                    float(env.loc[imax, "max_tension_kN"]) if imax is not None else None,
                    float(env.loc[imin, "min_tension_kN"]) if imin is not None else None,
                    where_text(env, imin, True) if imin is not None else "", None,
                    getattr(res, "takeup_travel_range_m", None), verdict_txt)
            _full_row(ws, row, dict(zip(cols, vals)),
                      dict(zip(cols, (None, None, None, "0.0", None, "#,##0.0", "#,##0.0", None, None, "0.00", None))))
            ws.merge_cells(start_row=row, start_column=9, end_row=row, end_column=10)
            cell = ws.cell(row=row, column=12)
            cell.font = PASS_FONT if not bad else FAIL_FONT
            cell.fill = PASS_FILL if not bad else FAIL_FILL
            cell.alignment = CENTER
            row += 1
        row += 1

    # assumed defaults and notes
    style.block_title(ws, row, "Assumed defaults used and notes (the warnings of the run)", LAST_COL)
    row += 1
    warnings = list(r.warnings)
    if not warnings:
        _text_row(ws, row, "None: every value that changes a result was given in the design inputs.")
        row += 1
    small = Font(name=style.FONT, size=8)
    cut = 205  # one line each on the page; the full texts are on the Checks sheet
    for w in warnings:
        text = w if len(w) <= cut else w[:cut - 30].rstrip() + " … (in full on the Checks sheet)"
        _text_row(ws, row, "• " + text, font=small, chars_per_line=10_000)
        ws.row_dimensions[row].height = 11.5  # an 8 pt line
        row += 1
    row += 1
    style.block_title(ws, row, "Designer comments", LAST_COL)
    row += 1
    _text_row(ws, row, c.comments or "(none given: conveyor.comments)", font=None if c.comments else style.NOTE_FONT)
    last = row

    for col, w in WIDTHS.items():
        ws.column_dimensions[col].width = w
    ws.print_area = f"A1:{get_column_letter(LAST_COL)}{last}"
    return last


#: the tensions and power by load case (right panel, page 1) and the methods compared under it
_CASE_ROWS = key_results("effective_tension", "effective_tension_start", "power_at_pulley", "motor_power", "T1", "T2",
                         "max_tension", "max_tension_start", "min_tension", "sag_min_tension_carry",
                         "sag_min_tension_return", "takeup_force", "slip_margin", "slip_margin_start",
                         "belt_safety_factor", "belt_safety_factor_start")
_COMPARE_ROWS = key_results("main_resistance", "effective_tension", "motor_power", "max_tension", "takeup_force",
                            "equivalent_f")
