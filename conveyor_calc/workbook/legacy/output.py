"""What a conversion writes: the filled template (cells still to fill highlighted, with a comment
saying why, and a *Conversion* sheet), the report, and `conveyor check` on the template."""

from __future__ import annotations

import io
import re
from pathlib import Path

from ...model.errors import DesignError
from .. import files, style
from ..layout import quote_sheet
from .conversion import Conversion


def missing_path(entry: str) -> str:
    """``"belt.top_cover_mm (Top cover)"`` -> ``"belt.top_cover_mm"``; ``"pulleys (drive): wrap"`` -> ``"pulleys"``."""
    return entry.split(" ", 1)[0].rstrip(":")


def template_cells(wb) -> dict[str, str]:
    """Field path -> its cell in a template (``Belt!B5``); a table -> its first data cell (``Profile!A6``)."""
    out: dict[str, str] = {}
    for name, dn in wb.defined_names.items():
        if name.endswith(".unit"):
            continue
        ref = str(dn.attr_text).replace("$", "")
        sheet, _, cells = ref.rpartition("!")
        first = cells.split(":")[0]
        where = f"{quote_sheet(sheet.strip(chr(39)).replace(chr(39) * 2, chr(39)))}!{first}"
        out[name] = where
        section = name.rsplit(".", 1)[0]
        if ":" in cells and section not in out:
            out[section] = where
    return out


def report_text(conv: Conversion) -> str:
    """The text report of a conversion: every field with its template cell and source, what is
    missing, the warnings, and what `conveyor check` says of the written template."""
    out = io.StringIO()
    w = out.write
    w(f"Conversion report: {conv.path}" + (f", conveyor {conv.tag}" if conv.tag else "") + "\n")
    w(f"status: {conv.status}" + (f" ({conv.error})" if conv.error else "") + "\n")
    if conv.output:
        w(f"template written: {conv.output}\n")
    w(f"\nFields found ({len(conv.found)}):\n")
    for item in sorted(conv.found.values(), key=lambda x: x.path):
        value = item.value if not isinstance(item.value, list) else item.original
        if isinstance(value, float):
            value = f"{value:.6g}"
        cell = conv.cells.get(item.path, "")
        w(f"  {item.path:38s} {cell:12s} {value!s:>14} {item.unit:8s} from {item.source} ({item.label!r}: "
          f"{item.original}); {item.how}\n")
    w(f"\nMissing, to fill in the template ({len(conv.missing)}; highlighted):\n")
    for x in conv.missing:
        cell = conv.cells.get(missing_path(x))
        w(f"  {cell + ': ' if cell else ''}{x}\n")
    w(f"\nWarnings ({len(conv.warnings)}):\n")
    for x in conv.warnings:
        w(f"  {x}\n")
    if conv.problems:
        w(f"\nStill to fix before the design runs ({len(conv.problems)}):\n")
        for x in conv.problems:
            path = x.split(":", 1)[0]
            cell = conv.cells.get(path)
            w(f"  {cell + ': ' if cell else ''}{x}\n")
    if conv.output:
        if conv.checked:
            w(f"\n`conveyor check` on the converted template ({len(conv.checked)} problem"
              f"{'' if len(conv.checked) == 1 else 's'}; highlighted):\n")
            for x in conv.checked:
                w(f"  {x}\n")
        else:
            w("\n`conveyor check` on the converted template: a valid design\n")
    return out.getvalue()


def _report_sheet(wb, conv: Conversion) -> None:
    ws = wb.create_sheet("Conversion")
    style.title_band(ws, f"Converted from {conv.path.name}" + (f", conveyor {conv.tag}" if conv.tag else ""),
                     f"status: {conv.status}")
    ws["A3"] = ("Which cell of the legacy sheet each input came from; cells still to fill are highlighted in the "
                "input sheets. This sheet is not read by conveyor_calc.")
    ws["A3"].font = style.NOTE_FONT
    heads = ("Field", "Template cell", "Value", "Unit", "As written", "Source cell", "Label in the sheet", "How")
    for j, h in enumerate(heads, start=1):
        style.header_cell(ws, 5, j, h)
    r = 6
    for item in sorted(conv.found.values(), key=lambda x: x.path):
        value = item.value if not isinstance(item.value, list) else item.original
        for j, v in enumerate((item.path, conv.cells.get(item.path, ""), value, item.unit, item.original, item.source,
                               item.label, item.how), start=1):
            ws.cell(row=r, column=j, value=v if not isinstance(v, (list, dict)) else str(v))
        r += 1
    for title, lines in (("Missing (to fill)", [f"{conv.cells.get(missing_path(x), '')}  {x}".strip()
                                                for x in conv.missing]),
                         ("Warnings", conv.warnings), ("Still to fix", conv.problems),
                         ("conveyor check", conv.checked)):
        if not lines:
            continue
        r += 1
        style.block_title(ws, r, f"{title} ({len(lines)})", len(heads))
        r += 1
        for x in lines:
            ws.cell(row=r, column=1, value=x)
            r += 1
    for col, w in zip("ABCDEFGH", (34, 14, 14, 8, 22, 16, 40, 12)):
        ws.column_dimensions[col].width = w
    style.print_setup(ws)


TO_FILL = "FFC000"  # the fill of a template cell still to fill
_CELL_REF = re.compile(r"^'?(.+?)'?!\$?([A-Z]{1,3})\$?(\d+)")


def highlight(wb, items: list[tuple[str, str]]) -> int:
    """Fill and annotate the template cells of ``items`` ((``Belt!B5``, why)); returns how many were marked."""
    from openpyxl.comments import Comment
    from openpyxl.styles import PatternFill
    n = 0
    for ref, why in items:
        m = _CELL_REF.match(ref)
        if not m or m.group(1).replace("''", "'") not in wb.sheetnames:
            continue
        c = wb[m.group(1).replace("''", "'")][f"{m.group(2)}{m.group(3)}"]
        c.fill = PatternFill("solid", fgColor=TO_FILL)
        c.comment = Comment(why, "conveyor convert", width=260, height=80)
        n += 1
    return n


def write_template(conv: Conversion, out: Path) -> None:
    """The filled template of a conversion, its cells still to fill or fix highlighted, and its
    *Conversion* sheet."""
    from ..template import filled_template
    wb = filled_template(conv.mapping)
    conv.cells = template_cells(wb)
    todo = [(conv.cells[missing_path(x)], f"Still to fill: {x}, not found in {conv.path.name}")
            for x in conv.missing if missing_path(x) in conv.cells]
    todo += [(conv.cells[p.split(":", 1)[0]], f"Still to fix: {p}") for p in conv.problems
             if p.split(":", 1)[0] in conv.cells]
    highlight(wb, todo)
    _report_sheet(wb, conv)
    files.save_workbook(wb, out)


def check_template(path: Path, cells: dict[str, str] | None = None) -> list[str]:
    """What ``conveyor check`` says of a written template: every problem, located as ``Sheet!Cell (label)``
    (a problem of the design as a whole that names a field gets that field's cell from ``cells``)."""
    from ...static.run import preflight
    from ..reader import read_workbook
    try:
        design = read_workbook(path)
    except DesignError as exc:
        return [str(p) for p in exc.problems]
    out = []
    for p in preflight(design):
        cell = (cells or {}).get(p.path)
        out.append(f"{cell} ({p.path}): found {p.found}, expected {p.expected}" if cell else str(p))
    return out
