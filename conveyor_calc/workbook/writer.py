"""Write the results into a workbook: result sheets with native charts.

The result sheets are made by a registry of sheet writers, one per kind of result
(:data:`RESULT_WRITERS`): the design summary (its content: :mod:`.report`), the static
tensions, the checks and, when dynamic results are given, one sheet per scenario (its
content: :mod:`.dynamic_sheets`). Each writer adds its sheets to the workbook and returns
their names.

Re-running replaces only the result sheets (those listed in the workbook's
``conveyor_calc.result_sheets`` property or marked in cell A3): input sheets, the user's
own sheets, formatting, defined names and validations stay as they were. Content openpyxl
cannot keep (pictures, foreign charts, pivot tables, VBA in a .xlsx ...) is never written
over in place: :func:`write_results` refuses and says what would be lost. Every write is
atomic.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Callable

import pandas as pd
from openpyxl import Workbook
from openpyxl.formatting.rule import CellIsRule
from openpyxl.packaging.custom import StringProperty
from openpyxl.styles import Alignment
from openpyxl.utils import get_column_letter

from ..model.build import design_to_dict
from ..model.design import Design
from ..model.errors import Problem
from ..static.results import StaticResult, key_results
from . import charts, files, quickload, style
from .charts import CHAINAGE_TITLE
from .dynamic_sheets import dynamic_frames, dynamic_sheet_name, scenario_names, write_dynamic_sheet
from .style import FAIL_FILL, FAIL_FONT, PASS_FILL, PASS_FONT
from .layout import INFO_SHEET, INPUT_SHEETS
from .quickload import MARKER, PROPERTY
from .template import extend_print_areas, filled_template



SUMMARY_SHEET = "Design Summary"
STATIC_SHEET = "Static Tensions"
CHECKS_SHEET = "Checks"

CENTER = Alignment(horizontal="center")

LOAD_CASE_TITLES = {"full": "Full load", "empty": "Empty belt", "inclines_loaded": "Inclines loaded",
                    "declines_loaded": "Declines loaded"}
METHOD_TITLES = {"iso5048": "ISO 5048", "cema": "CEMA", "analytical": "Analytical"}


@dataclass
class ResultContext:
    design: Design
    static: StaticResult
    dynamic: Any = None  # see dynamic_frames()
    _frames: list | None = None

    @property
    def frames(self) -> list[tuple[str, pd.DataFrame, pd.DataFrame]]:
        """(scenario, time series, envelope) of every scenario, made once per run."""
        if self._frames is None:
            self._frames = dynamic_frames(self.dynamic)
        return self._frames


SheetWriter = Callable[[Workbook, ResultContext], list[str]]
#: kind -> writer, in the order the sheets appear
RESULT_WRITERS: dict[str, SheetWriter] = {}


def register_sheet_writer(kind: str, names: Callable[[ResultContext], list[str]] | None = None
                          ) -> Callable[[SheetWriter], SheetWriter]:
    """Register a writer of result sheets; ``names(ctx)`` says which sheets it will write."""
    def deco(fn: SheetWriter) -> SheetWriter:
        RESULT_WRITERS[kind] = fn
        if names is not None:
            SHEET_NAMES[kind] = names
        return fn
    return deco


# -- the entry point -------------------------------------------------------------------------
def write_results(source: Path | None, out: Path, design: Design, static_result: StaticResult,
                  dynamic_results: Any = None) -> None:
    """Write the result sheets.

    ``source`` is the input workbook (results go into a copy of it at ``out``, or back into
    it when ``out`` is the same file), or None when the design came from TOML (then ``out``
    is a fresh workbook: the filled template's input sheets and the result sheets).
    """
    out = Path(out)
    ctx = ResultContext(design, static_result, dynamic_results)
    if source is None:
        _check_fresh_target(out)
        wb = filled_template(design_to_dict(design))
        active = None
    else:
        source = Path(source)
        in_place = out.exists() and out.resolve() == source.resolve()
        # read once, and without parsing the old result sheets that are about to be replaced
        wb = quickload.load(source, names=planned_sheet_names(ctx), keep_vba=out.suffix.lower() == ".xlsm")
        ours = result_sheets_in(wb, planned_sheet_names(ctx))
        lost = _not_our_charts(files.lossy_content(source, ours, out.suffix), _copies_of_ours(wb, ours))
        if lost and in_place:
            raise files.WorkbookError([Problem(
                str(source), "content openpyxl cannot keep, which writing the results into this file would "
                "destroy: " + "; ".join(lost),
                f"the results in another file: conveyor run {source.name} --out {source.stem}_results{out.suffix}")],
                str(source))
        active = wb.active.title if wb.active is not None else None
    replace_result_sheets(wb, ctx)
    if active is None or active not in wb.sheetnames:
        wb.active = wb.sheetnames.index(SUMMARY_SHEET)
    else:
        wb.active = wb.sheetnames.index(active)
    for ws in wb.worksheets:
        ws.sheet_view.tabSelected = ws.title == wb.active.title
    files.save_workbook(wb, out)


def _copies_of_ours(wb, ours: set[str]) -> set[str]:
    """Result sheets the user renamed or copied (our marker in A3, not our name): theirs now."""
    out = set()
    for ws in wb.worksheets:
        v = ws["A3"].value
        if ws.title not in ours and isinstance(v, str) and v.startswith(MARKER):
            out.add(ws.title)
    return out


_CHART_LOSS = re.compile(r"^\d+ charts? on sheet '(?P<sheet>.*)' \(openpyxl keeps only charts it made\)$")


def _not_our_charts(lost: list[str], copies: set[str]) -> list[str]:
    """Drop the charts on the copies of our result sheets from what a rewrite would lose:
    openpyxl made them, and it reads and writes them back (pictures or shapes the user
    added there still count)."""
    return [x for x in lost if not ((m := _CHART_LOSS.match(x)) and m.group("sheet") in copies)]


def _check_fresh_target(out: Path) -> None:
    """A TOML run writes a fresh workbook: never over a workbook holding someone's own sheets."""
    if not out.exists():
        return
    kind = files.sniff(out)
    if kind != "zip":
        raise files.WorkbookError([Problem(str(out), "an existing file that is not a workbook written by "
                                                     "conveyor_calc", "a new file name for --out, or that file removed")])
    try:
        wb = files.load(out)
    except files.WorkbookError:
        raise files.WorkbookError([Problem(str(out), "an existing file that cannot be read as a workbook",
                                           "a new file name for --out, or that file removed")]) from None
    ours = result_sheets_in(wb)
    other = [n for n in wb.sheetnames if n not in ours and n not in INPUT_SHEETS and n != INFO_SHEET]
    if other:
        raise files.WorkbookError([Problem(
            str(out), "an existing workbook with sheets conveyor_calc did not write: " + ", ".join(map(repr, other)),
            "a new file name for --out (a run from TOML writes a fresh workbook), or run the workbook itself: "
            f"conveyor run {out.name}")])


def result_sheets_in(path_or_wb: Any, current: list[str] | set[str] | None = None) -> set[str]:
    """Names of the result sheets conveyor_calc wrote into a workbook (file or Workbook),
    which a rerun replaces.

    A sheet is ours when it carries the marker in A3 *and* its name is exactly one the last
    run recorded (the ``conveyor_calc.result_sheets`` property) or one this run writes
    (``current``; by default the fixed result sheets). A renamed or copied result sheet
    ("Static Tensions rev A", "Checks (2)") keeps the marker but not the name: it is the
    user's and is never deleted.
    """
    wb = path_or_wb
    if isinstance(path_or_wb, (str, Path)):
        if files.sniff(Path(path_or_wb)) != "zip":
            return set()
        try:
            wb = files.load(Path(path_or_wb))
        except files.WorkbookError:
            return set()
    recorded: set[str] = set()
    for prop in getattr(wb, "custom_doc_props", []) or []:
        if prop.name == PROPERTY:
            try:
                recorded.update(json.loads(prop.value))
            except (TypeError, ValueError):
                pass
    names = recorded | set(current if current is not None else (SUMMARY_SHEET, STATIC_SHEET, CHECKS_SHEET))
    out: set[str] = set(getattr(wb, "blanked_result_sheets", ()) or ()) & set(wb.sheetnames)
    for ws in wb.worksheets:
        if ws.title not in names:
            continue
        v = ws["A3"].value
        if isinstance(v, str) and v.startswith(MARKER):
            out.add(ws.title)
    return out


def _decimals(fmt: str) -> int | None:
    """Decimals a number format shows (None for General/text: leave the value alone)."""
    head = fmt.split(";")[0]
    if "0" not in head:
        return None
    dec = len(head.split(".", 1)[1].rstrip("%").rstrip()) if "." in head else 0
    return dec + (2 if head.endswith("%") else 0)


def no_negative_zero(ws) -> int:
    """Set to 0 every negative number that its cell's format would print as "-0", "-0.0", ...
    (a tiny negative from round-off). Returns how many cells changed."""
    cache: dict[str, int | None] = {}
    n = 0
    for cell in ws._cells.values():
        v = cell._value
        if type(v) is not float or not -0.5 < v <= 0.0 or math.copysign(1.0, v) > 0:
            continue  # only negatives (and -0.0) that might print as "-0"
        fmt = cell.number_format
        if fmt not in cache:
            cache[fmt] = _decimals(fmt)
        dec = cache[fmt]
        if v == 0.0 or round(v, 9 if dec is None else dec) == 0.0:
            cell._value = 0.0
            n += 1
    return n


#: kind -> the names its writer will give its sheets (so a clash is found before any change)
SHEET_NAMES: dict[str, Callable[[ResultContext], list[str]]] = {}


def planned_sheet_names(ctx: ResultContext) -> list[str]:
    """The result sheets this run writes, in order."""
    out: list[str] = []
    for kind, writer in RESULT_WRITERS.items():
        if kind in SHEET_NAMES:
            out += SHEET_NAMES[kind](ctx)
        else:  # a writer that cannot say: run it on a scratch workbook
            scratch = Workbook()
            del scratch[scratch.sheetnames[0]]
            out += writer(scratch, ctx)
    return out


def replace_result_sheets(wb: Workbook, ctx: ResultContext) -> list[str]:
    """Remove the old result sheets, write the new ones where the old ones were.

    The sheets are written straight into ``wb`` (no copy cell by cell: that was most of the
    time of a rerun); a clash with a user's sheet is found from the planned names first, so
    nothing changes when the run is refused.
    """
    planned = planned_sheet_names(ctx)
    ours = result_sheets_in(wb, planned)
    clash = [n for n in planned if n in wb.sheetnames and n not in ours]
    if clash:
        raise files.WorkbookError([Problem(
            f"sheet {clash[0]!r}", "a sheet of that name that conveyor_calc did not write",
            "that sheet renamed: the results are written to sheets named " + ", ".join(map(repr, planned)))])
    position = min((wb.sheetnames.index(n) for n in ours), default=len(wb.sheetnames))
    position -= sum(1 for n in wb.sheetnames[:position] if n in ours)
    for name in ours:
        wb.remove(wb[name])
    before = list(wb._sheets)
    written: list[str] = []
    for kind, writer in RESULT_WRITERS.items():
        written += writer(wb, ctx)
    new = [ws for ws in wb._sheets if ws not in before]
    for ws in new:
        no_negative_zero(ws)
    wb._sheets = before[:position] + new + before[position:]
    # the input sheets print every row they hold (rows typed below a table's printed part)
    extend_print_areas(wb)
    props = [p for p in wb.custom_doc_props if p.name != PROPERTY]
    wb.custom_doc_props.props = props
    wb.custom_doc_props.append(StringProperty(name=PROPERTY, value=json.dumps(written)))
    wb.calculation.fullCalcOnLoad = True
    return written


# -- shared pieces ---------------------------------------------------------------------------
def _band(ws, title: str, design: Design) -> None:
    c = design.conveyor
    from .report import date_text
    parts = [f"Project: {c.project}", f"Conveyor: {c.name}", f"Rev.: {c.revision}", f"Date: {date_text(c.date)}",
             f"Engineer: {c.engineer}", f"Checked: {c.checker}"]
    style.title_band(ws, f"{c.name}: {title}", "    |    ".join(parts))
    from .. import __version__
    ws["A3"] = f"{MARKER} {__version__} from the design inputs; replaced on every run (edits here are lost)."
    ws["A3"].font = style.NOTE_FONT
    ws.sheet_properties.tabColor = "548235"
    ws.sheet_view.showGridLines = False


def _num(v: Any) -> Any:
    """A cell value for a number: None for NaN and infinities."""
    if v is None:
        return None
    try:
        f = float(v)
    except (TypeError, ValueError):
        return v
    if not math.isfinite(f):
        return None
    return f


def _cases(result: StaticResult) -> list[tuple[str, str]]:
    """(method, load case) in the order of the side-by-side tables: load case, then method."""
    return [(m, lc) for lc in result.load_cases for m in result.methods if (m, lc) in result.cases]


def _case_title(result: StaticResult, m: str, lc: str, sep: str = " ") -> str:
    t = LOAD_CASE_TITLES.get(lc, lc)
    return f"{t}{sep}({METHOD_TITLES.get(m, m)})" if len(result.methods) > 1 else t


# -- Design Summary --------------------------------------------------------------------------
@register_sheet_writer("summary", lambda ctx: [SUMMARY_SHEET])
def write_summary_sheet(wb: Workbook, ctx: ResultContext) -> list[str]:
    """The Design Summary: the report handed in (see :mod:`conveyor_calc.workbook.report`)."""
    from .. import __version__
    from .report import fill_summary

    ws = wb.create_sheet(SUMMARY_SHEET)
    _band(ws, "Design Summary", ctx.design)
    frames = {name: (ts, env) for name, ts, env in ctx.frames}
    results = dict(ctx.dynamic.items()) if hasattr(ctx.dynamic, "items") else {}
    dyn = [(name, results.get(name), ts, env) for name, (ts, env) in frames.items()]
    fill_summary(ws, ctx.design, ctx.static, verdict_of(ctx), dyn, __version__)
    ws.freeze_panes = "A4"
    style.print_setup(ws, landscape=True)
    # a fixed scale, so the manual break between page 1 and page 2 holds (fit-to ignores it)
    ws.sheet_properties.pageSetUpPr.fitToPage = False
    ws.page_setup.scale = 72
    ws.page_margins.top = ws.page_margins.bottom = 0.6
    ws.print_title_rows = "1:3"
    return [SUMMARY_SHEET]


def verdict_of(ctx: ResultContext):
    """The verdict of the run (static governing method, design checks, every scenario)."""
    from ..verdict import verdict
    dyn = ctx.dynamic if hasattr(ctx.dynamic, "items") else None
    return verdict(ctx.static, dyn, [s.name for s in ctx.design.scenarios])


# -- Static Tensions -------------------------------------------------------------------------


def _chart_helpers(ws, col: int, row: int, d: Design, r: StaticResult, gov: str, lc: str):
    """Small tables the static chart reads: the limit lines (least tension for sag, allowed
    tension = breaking strength / required safety factor) and the named stations.
    Returns (limit lines, station labels) as chart-series specs."""
    nodes = r.loop.nodes
    c_lo, c_hi = min(n.chainage_m for n in nodes), max(n.chainage_m for n in nodes)
    case = r.case(gov, lc)
    allowed = d.belt.breaking_strength_N / d.criteria.belt_safety_factor_required / 1e3
    rows = [("Least tension for sag, carry (" + LOAD_CASE_TITLES.get(lc, lc).lower() + ")",
             case.sag_min_tension_carry_N / 1e3, "00B0F0"),
            (f"Allowed tension, running: breaking strength / {d.criteria.belt_safety_factor_required:g}", allowed,
             "7030A0")]
    start_sf = next((c.limit for c in case.checks if c.name == "belt safety factor, starting"), None)
    if start_sf and math.isfinite(start_sf) and start_sf > 0:
        rows.append((f"Allowed tension, starting: breaking strength / {start_sf:.3g}",
                     d.belt.breaking_strength_N / start_sf / 1e3, "C00000"))
    style.block_title(ws, row, "Chart lines", 3, col=col)
    for j, h in enumerate(("Line", "Chainage (m)", "Tension (kN)")):
        style.header_cell(ws, row + 1, col + j, h)
    style.wrap_row(ws, row + 1, range(col, col + 3), vertical="center")
    rr = row + 2
    limits = []
    for title, y, color in rows:
        for x in (c_lo, c_hi):
            ws.cell(row=rr, column=col, value=title)
            ws.cell(row=rr, column=col + 1, value=x).number_format = "#,##0"
            ws.cell(row=rr, column=col + 2, value=_num(y)).number_format = "#,##0.0"
            style.wrap_row(ws, rr, (col,), also=(col + 1, col + 2))
            rr += 1
        limits.append((title, col + 1, col + 2, rr - 2, rr - 1, color))
    rr += 1
    style.block_title(ws, rr, "Stations named on the chart", 3, col=col)
    rr += 1
    labels = []
    seen: set[str] = set()
    span = max(c_hi - c_lo, 1e-9)
    t_max = max(float(case.tension_N.max()), 1e-9)
    for n in nodes:
        name = n.name.removesuffix(" in").removesuffix(" out") if n.pulley is not None else n.name
        generic = len(name) >= 2 and name[0] in "CR" and name[1:].isdigit()
        if generic or name in seen:
            continue
        seen.add(name)
        t = float(case.tension_N[n.index])
        near = next((k for k, (_, x, y, _) in enumerate(labels)
                     if abs(x - n.chainage_m) < 0.03 * span and abs(y - t) < 0.05 * t_max), None)
        if near is not None:
            # two stations within a label's width of each other (the tail and the loading point
            # 10 m on): one label naming both, not two printed over each other
            title, x, y, at = labels[near]
            labels[near] = (f"{title} / {name}", x, y, at)
            ws.cell(row=at, column=col, value=labels[near][0])
            continue
        ws.cell(row=rr, column=col, value=name)
        ws.cell(row=rr, column=col + 1, value=n.chainage_m).number_format = "#,##0"
        ws.cell(row=rr, column=col + 2, value=_num(t / 1e3)).number_format = "#,##0.0"
        labels.append((name, n.chainage_m, t, rr))
        rr += 1
    return limits, [(title, col + 1, col + 2, at) for title, _, _, at in labels]


def _distances(result: StaticResult) -> list[float]:
    out = [0.0] * len(result.loop.nodes)
    for s in result.loop.segments:
        if s.end != 0:
            out[s.end] = out[s.start] + s.length_m
    return out


@register_sheet_writer("static", lambda ctx: [STATIC_SHEET])
def write_static_sheet(wb: Workbook, ctx: ResultContext) -> list[str]:
    d, r = ctx.design, ctx.static
    ws = wb.create_sheet(STATIC_SHEET)
    _band(ws, "Static belt tensions", d)
    cases = _cases(r)
    nodes = r.loop.nodes
    dist = _distances(r)
    chart_rows = 24
    row = 5 + chart_rows
    # the widths first: the heights of the wrapped heads follow from them. Column A holds the
    # stations and the quantities of the resistances ("Effective tension F_U, running")
    widths = {1: 28, 2: 14, 3: 13, 4: 13, 5: 15}
    for j in range(1, 6 + max(len(cases), 8) + 1):
        ws.column_dimensions[get_column_letter(j)].width = widths.get(j, 14)
    keep: list[tuple[int, int]] = [(4, 4 + chart_rows)]  # the charts whole on the first page

    # station tensions, running then starting, methods side by side within each load case
    first_cols = ("Station", "Strand", "Chainage (m)", "Elevation (m)", "Distance along the belt (m)")
    tables = {}
    for start in (False, True):
        title = "Belt tension at the stations, " + ("starting (kN)" if start else "running (kN)")
        ncol = len(first_cols) + len(cases)
        style.block_title(ws, row, title, ncol)
        head = row + 1
        for j, h in enumerate(first_cols, start=1):
            style.header_cell(ws, head, j, h)
        for j, (mm, lc) in enumerate(cases, start=len(first_cols) + 1):
            style.header_cell(ws, head, j, _case_title(r, mm, lc))
        style.wrap_row(ws, head, range(1, ncol + 1), vertical="center")
        keep += [(row, head + 3), (row, head + len(nodes))]  # whole, else its title not alone
        first = head + 1
        for i, n in enumerate(nodes):
            rr = first + i
            vals = [n.name, n.strand, n.chainage_m, n.elevation_m, dist[i]]
            for j, v in enumerate(vals, start=1):
                c = ws.cell(row=rr, column=j, value=v)
                c.border = style.BOX
                if j >= 3:
                    c.number_format = "#,##0.0"
            for j, (mm, lc) in enumerate(cases, start=len(first_cols) + 1):
                case = r.case(mm, lc)
                T = case.tension_start_N if start else case.tension_N
                c = ws.cell(row=rr, column=j, value=_num(float(T[i]) / 1e3))
                c.number_format = "#,##0.0"
                c.border = style.BOX
        tables[start] = (first, first + len(nodes) - 1)
        row = first + len(nodes) + 1

    # resistances by load case
    style.block_title(ws, row, "Resistances and power by load case", len(cases) + 2)
    head = row + 1
    style.header_cell(ws, head, 1, "Quantity")
    for j, (mm, lc) in enumerate(cases, start=2):
        style.header_cell(ws, head, j, _case_title(r, mm, lc))
    style.header_cell(ws, head, len(cases) + 2, "Unit")
    style.wrap_row(ws, head, range(1, len(cases) + 3), vertical="center")
    rr = head + 1
    # the parts of the main resistance of the methods that model it in parts (ISO 5048's one
    # part, "main", is the main resistance itself)
    parts = sorted({k for mm, lc in cases if len(r.case(mm, lc).main_breakdown_N) > 1
                    for k in r.case(mm, lc).main_breakdown_N})
    main, *rest = key_results("main_resistance", "secondary_resistance", "special_resistance", "lift_resistance",
                              "effective_tension", "power_at_pulley", "motor_power", "equivalent_f")
    lines = [(main.label, main.value, main.unit, main.number_format)]
    lines += [(f"  of which {k.replace('_', ' ')}",
               (lambda k: lambda c: c.main_breakdown_N.get(k, math.nan) / 1e3 if len(c.main_breakdown_N) > 1
                else math.nan)(k), "kN", main.number_format) for k in parts]
    lines += [(k.label, k.value, k.unit, k.number_format) for k in rest]
    for label, get, unit, fmt in lines:
        ws.cell(row=rr, column=1, value=label).border = style.BOX
        style.wrap_row(ws, rr, (1,), also=range(2, len(cases) + 3))
        for j, (mm, lc) in enumerate(cases, start=2):
            c = ws.cell(row=rr, column=j, value=_num(get(r.case(mm, lc))))
            c.number_format = fmt
            c.border = style.BOX
        ws.cell(row=rr, column=len(cases) + 2, value=unit or None).border = style.BOX
        rr += 1
    keep.append((row, rr - 1))  # a short table: whole on a page
    row = rr + 1

    # per-segment resistances, one table per load case, methods side by side
    for lc in r.load_cases:
        methods = [mm for mm in r.methods if (mm, lc) in r.cases]
        frames = {mm: r.segments_frame(mm, lc) for mm in methods}
        base = frames[methods[0]]
        quantities = [c for c in base.columns if c.endswith("_kN")]
        ncol = 5 + len(quantities) * len(methods)
        style.block_title(ws, row, f"Resistances per segment: {LOAD_CASE_TITLES.get(lc, lc)} (kN)", ncol)
        head = row + 1
        for j, h in enumerate(("From", "To", "Strand", "Length (m)", "Rise (m)"), start=1):
            style.header_cell(ws, head, j, h)
        j = 6
        for mm in methods:
            for q in quantities:
                label = q.removesuffix("_kN").replace("_", " ").capitalize()
                style.header_cell(ws, head, j, f"{label}, {METHOD_TITLES.get(mm, mm)}" if len(methods) > 1 else label)
                j += 1
        style.wrap_row(ws, head, range(1, ncol + 1), vertical="center")
        keep += [(row, head + 3), (row, head + len(base))]  # whole, else its title not alone
        for i in range(len(base)):
            rr = head + 1 + i
            for jj, key in enumerate(("from", "to", "strand", "length_m", "rise_m"), start=1):
                v = base.iloc[i][key]
                c = ws.cell(row=rr, column=jj, value=_num(v) if jj >= 4 else str(v))
                c.border = style.BOX
                if jj >= 4:
                    c.number_format = "#,##0.0"
            j = 6
            for mm in methods:
                f = frames[mm]
                for q in quantities:
                    c = ws.cell(row=rr, column=j, value=_num(f.iloc[i][q]) if q in f.columns else None)
                    c.number_format = "#,##0.00"
                    c.border = style.BOX
                    j += 1
        row = head + len(base) + 2

    # the charts: x is the chainage (as in the profile), the loop drawn carry strand tail to head, return
    # strand head to tail; chart 1 every load case by the governing method, chart 2 the methods compared
    first, last = tables[False]
    gov = r.governing_method
    case_col = {mc: len(first_cols) + 1 + k for k, mc in enumerate(cases)}
    lc_full = "full" if "full" in r.load_cases else r.load_cases[0]
    printed_end = row - 2  # the last table printed: the charts' own small tables below stay on the sheet
    aux = _chart_helpers(ws, 1, row + 1, d, r, gov, lc_full)
    lines_ = []
    tmax = 0.0
    for li, lc in enumerate(r.load_cases):
        if (gov, lc) not in case_col:
            continue
        lines_.append(charts.Line(LOAD_CASE_TITLES.get(lc, lc), 3, case_col[(gov, lc)], first, last,
                                  color=charts.PALETTE[li % 10]))
        tmax = max(tmax, r.case(gov, lc).max_tension_N / 1e3)
    sfirst, slast = tables[True]
    lines_.append(charts.Line(f"{LOAD_CASE_TITLES.get(lc_full, lc_full)}, starting", 3, case_col[(gov, lc_full)],
                              sfirst, slast, color="C00000", dash="sysDash", width_pt=1.25))
    tmax = max(tmax, r.case(gov, lc_full).max_tension_start_N / 1e3)
    limits, labels = aux
    off_scale = []
    shown = []
    for lim in limits:
        y = float(ws.cell(row=lim[3], column=lim[2]).value or 0)
        # a limit far above the tensions would squash them flat: named above the chart instead
        (shown if y <= 1.6 * tmax else off_scale).append((lim, y))
    for (title, x_col, y_col, r0, r1, color), _ in shown:
        lines_.append(charts.Line(title, x_col, y_col, r0, r1, color=color, dash="dash", width_pt=1.0))
    n_main = len(lines_)
    for title, x_col, y_col, r0 in labels:
        lines_.append(charts.Line(title, x_col, y_col, r0, r0, color="404040", marker=True, label=True))
    ymax = max([tmax] + [y for _, y in shown]) * 1.05
    c_lo, c_hi = min(n.chainage_m for n in nodes), max(n.chainage_m for n in nodes)
    x_bounds = charts.nice_bounds(c_lo, c_hi)
    gmax, gmin = r.case(gov, lc_full), r.case(gov, lc_full)
    at_max = nodes[int(gmax.tension_N.argmax())].name
    at_min = nodes[int(gmin.tension_N.argmin())].name
    ws["A4"] = (f"{LOAD_CASE_TITLES.get(lc_full, lc_full)} by {METHOD_TITLES.get(gov, gov)}: largest tension "
                f"{gmax.max_tension_N / 1e3:,.1f} kN at {at_max}, least {gmin.min_tension_N / 1e3:,.1f} kN at {at_min}; "
                f"limit lines: least tension for sag, allowed tension (breaking strength / required safety factor)"
                + "".join(f"; {lim[0]} = {y:,.0f} kN, far above the tensions: off the chart" for lim, y in off_scale))
    ws["A4"].font = style.HEAD_FONT
    # printed: the tables and the charts (the methods compared right of the first chart)
    charts_right = (26.0 + (17.0 if len(r.methods) > 1 else 0.0)) / 2.54 * 96 + 16
    last_col = max(14, 5 + len(cases))
    while sum(style.column_px(ws, c) for c in range(1, last_col + 1)) < charts_right:
        last_col += 1
    # the line over the charts runs on over the empty cells right of it; longer than the page (a
    # limit off the chart named in it), it wraps across the page (merged only then: the user may
    # keep a note in row 4 of a copy of this sheet)
    page_chars = sum(style.column_px(ws, c) for c in range(1, last_col + 1)) / style.DIGIT_PX
    if style.text_lines(ws["A4"].value, page_chars, bold=True) > 1:
        ws.merge_cells(start_row=4, start_column=1, end_row=4, end_column=last_col)
        style.wrap_row(ws, 4, (1,), {1: page_chars})
    chart = charts.xy_chart(
        ws, f"{d.conveyor.name}: belt tension by load case, {METHOD_TITLES.get(gov, gov)} (governing)",
        CHAINAGE_TITLE, "Belt tension (kN)", lines_, x_bounds=x_bounds,
        y_bounds=charts.nice_bounds(0.0, ymax, zero=True), width_cm=26.0, height_cm=12.5, x_format="#,##0",
        y_format="#,##0", legend_entries=n_main)
    ws.add_chart(chart, "A5")
    if len(r.methods) > 1:
        mlines = []
        mmax = 0.0
        for mi, mm in enumerate(r.methods):
            if (mm, lc_full) in case_col:
                mlines.append(charts.Line(METHOD_TITLES.get(mm, mm) + (" (governing)" if mm == gov else ""), 3,
                                          case_col[(mm, lc_full)], first, last, color=charts.PALETTE[mi % 10],
                                          dash=charts.DASHES[mi % len(charts.DASHES)]))
                mmax = max(mmax, r.case(mm, lc_full).max_tension_N / 1e3)
        chart2 = charts.xy_chart(ws, f"Methods compared: {LOAD_CASE_TITLES.get(lc_full, lc_full).lower()}, running",
                                 CHAINAGE_TITLE, "Belt tension (kN)", mlines, x_bounds=x_bounds,
                                 y_bounds=charts.nice_bounds(0.0, mmax, zero=True), width_cm=17.0, height_cm=12.5,
                                 x_format="#,##0", y_format="#,##0")
        # beside the first chart whatever width the columns take in the printer's font
        # (anchored to a cell, the first chart hid a third of it in Excel)
        chart2.anchor = charts.anchor_at(26.0 / 2.54 * 72 + 12, style.rows_pt(ws, 1, 4), 17.0, 12.5)
        ws.add_chart(chart2)
    ws.freeze_panes = "A4"
    style.print_setup(ws, landscape=True)
    ws.print_area = f"A1:{get_column_letter(last_col)}{printed_end}"
    style.paginate(ws, printed_end, last_col, keep)
    return [STATIC_SHEET]


# -- Checks ------------------------------------------------------------------------------------
@register_sheet_writer("checks", lambda ctx: [CHECKS_SHEET])
def write_checks_sheet(wb: Workbook, ctx: ResultContext) -> list[str]:
    """Every check of the verdict, failing ones first and marked, then the other methods'
    checks (shown for comparison, not counted)."""
    from .report import clean
    d, r = ctx.design, ctx.static
    ws = wb.create_sheet(CHECKS_SHEET)
    _band(ws, "Design checks", d)
    v = verdict_of(ctx)
    ws["A5"] = "VERDICT: " + v.headline()
    ws["A5"].font = FAIL_FONT if not v.passed else PASS_FONT
    ws["A5"].fill = FAIL_FILL if not v.passed else PASS_FILL
    heads = ("Check", "Load case or scenario", "Method", "Where", "Value", "Unit", "Rule", "Result")
    ncol = len(heads)
    # the widths first: the wrapped rows' heights follow from them. The check's name, its place
    # and its rule wrap (the curve checks' are long); the rest fits its column
    widths = dict(zip(range(1, ncol + 1), (46, 16, 11, 36, 14, 6, 40, 8)))
    for col, w in widths.items():
        ws.column_dimensions[get_column_letter(col)].width = w
    page_width = sum(widths.values())
    ws.merge_cells(start_row=5, start_column=1, end_row=5, end_column=ncol)
    style.wrap_row(ws, 5, (1,), {1: page_width})
    keep: list[tuple[int, int]] = []

    def table(row: int, title: str, checks) -> int:
        style.block_title(ws, row, title, ncol)
        for j, h in enumerate(heads, start=1):
            style.header_cell(ws, row + 1, j, h)
        style.wrap_row(ws, row + 1, range(1, ncol + 1), vertical="center")
        keep.append((row, row + 1 + min(3, len(checks))))  # the title and the head not alone at a page's foot
        first = row + 2
        for i, ch in enumerate(checks):
            rr = first + i
            where = ch.scenario or LOAD_CASE_TITLES.get(ch.load_case, ch.load_case)
            vals = (ch.name, where, METHOD_TITLES.get(ch.method, ch.method) or None, ch.location or None,
                    clean(ch.value, "#,##0.00"), ch.unit or None, ch.rule, "PASS" if ch.passed else "FAIL")
            for j, val in enumerate(vals, start=1):
                c = ws.cell(row=rr, column=j, value=val)
                c.border = style.BOX
                if j == 5:
                    c.number_format = "#,##0.00"
                if j == 8:
                    c.alignment = CENTER
                if not ch.passed and j == 1:
                    c.font = FAIL_FONT
            style.wrap_row(ws, rr, (1, 4, 7), also=(2, 3, 5, 6, 8))
        last = first + max(len(checks), 1) - 1
        rng = f"H{first}:H{last}"
        ws.conditional_formatting.add(rng, CellIsRule(operator="equal", formula=['"PASS"'], fill=PASS_FILL,
                                                      font=PASS_FONT))
        ws.conditional_formatting.add(rng, CellIsRule(operator="equal", formula=['"FAIL"'], fill=FAIL_FILL,
                                                      font=FAIL_FONT))
        return last + 2

    gov = METHOD_TITLES.get(r.governing_method, r.governing_method)
    row = table(7, f"Checks that decide the design ({len(v.failing)} of {v.count} fail; failing first): static "
                   f"checks by {gov}, design checks, every dynamic scenario", v.checks)
    from ..verdict import locate
    others = [replace(c, location=locate(c, r)) for c in r.checks if c.method not in (r.governing_method, "")]
    others = [c for c in others if not c.passed] + [c for c in others if c.passed]
    if others:
        row = table(row, "Checks of the other methods, for comparison (they do not decide the verdict)", others)
    last = row - 2
    if r.warnings:
        style.block_title(ws, row, "Assumed defaults used and notes (the warnings of the run), in full", ncol)
        keep.append((row, row + 1))
        row += 1
        for w in r.warnings:
            ws.merge_cells(start_row=row, start_column=1, end_row=row, end_column=ncol)
            ws.cell(row=row, column=1, value=w)
            style.wrap_row(ws, row, (1,), {1: page_width})
            row += 1
        last = row - 1
    ws.freeze_panes = "A9"
    style.print_setup(ws, landscape=True)
    # the column heads on every printed page (the two tables share them): a page of checks
    # without "Value / Rule / Result" over them cannot be read
    ws.print_title_rows = "8:8"
    ws.print_area = f"A1:H{last}"
    style.paginate(ws, last, ncol, keep)
    return [CHECKS_SHEET]


# -- dynamic scenarios (the sheet itself: dynamic_sheets.py) -----------------------------------
def dynamic_sheet_names(dynamic_results: Any) -> list[str]:
    """The sheet of each scenario, unique among the result sheets (never chosen to dodge a
    user's sheet: a clash with one is reported)."""
    taken = {SUMMARY_SHEET, STATIC_SHEET, CHECKS_SHEET}
    out = []
    for name in scenario_names(dynamic_results):
        sheet = dynamic_sheet_name(name, taken)
        taken.add(sheet)
        out.append(sheet)
    return out


def _scenario_facts(dynamic: Any) -> dict[str, list]:
    """The Dyn sheets' extra summary rows, from the same summary as the JSON's ``dynamic``
    part; frames given without their scenario results (tests, other callers) have none."""
    if not hasattr(dynamic, "items"):
        return {}
    from ..dynamics.scenarios import ScenarioResult, summarise
    from .dynamic_sheets import scenario_facts
    results = {k: v for k, v in dynamic.items() if isinstance(v, ScenarioResult)}
    return {k: scenario_facts(s) for k, s in summarise(results).items()} if results else {}


@register_sheet_writer("dynamic", lambda ctx: dynamic_sheet_names(ctx.dynamic))
def write_dynamic_sheets(wb: Workbook, ctx: ResultContext) -> list[str]:
    names: list[str] = []
    sheets = dynamic_sheet_names(ctx.dynamic)
    checks = verdict_of(ctx).checks if ctx.frames else ()
    facts = _scenario_facts(ctx.dynamic)
    for (name, ts, env), sheet in zip(ctx.frames, sheets):
        ws = wb.create_sheet(sheet)
        _band(ws, f"Dynamic scenario {name}", ctx.design)
        write_dynamic_sheet(ws, name, ts, env, [c for c in checks if c.scenario == name], facts.get(name, ()))
        names.append(sheet)
    return names
