"""Converting files: one file a task (its templates and reports written, one row per conveyor
for the summary), the batch's summary workbook and CSV, and a line on the terminal per conveyor.
``conveyor convert`` runs the tasks on the executor (:mod:`conveyor_calc.batch.convert`);
:func:`convert_files` runs them one after the other in this process."""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path
from typing import Any

from .. import files, style
from .conversion import Conversion
from .converter import conversions, load_map
from .grid import SUFFIXES, ConversionError
from .output import check_template, highlight, report_text, write_template


SUMMARY_COLUMNS = ("file", "conveyor", "status", "output", "report", "fields_found", "missing", "warnings",
                   "check_problems", "message")


def _row(conv: Conversion) -> dict[str, Any]:
    msg = conv.error or "; ".join((conv.checked or conv.missing)[:5]) + (
        " ..." if len(conv.checked or conv.missing) > 5 else "")
    return {"file": str(conv.path), "conveyor": conv.tag or "", "status": conv.status,
            "output": str(conv.output or ""), "report": str(conv.report or ""), "fields_found": len(conv.found),
            "missing": len(conv.missing), "warnings": len(conv.warnings), "check_problems": len(conv.checked),
            "message": msg}


def _failed(path: Path, error: str, status: str = "failed") -> dict[str, Any]:
    conv = Conversion(Path(path))
    conv.status, conv.error = status, error
    return _row(conv)


def _safe_name(text: str) -> str:
    return re.sub(r"[^\w.-]+", "_", text).strip("_") or "conveyor"


def convert_job(job: dict[str, Any]) -> dict[str, Any]:
    """Convert one legacy file (a task of the executor): see :func:`_convert_job`; rows name the file as given."""
    out = _convert_job(job)
    shown = job.get("shown")
    if shown:
        for row in out["rows"]:
            row["file"] = shown
    return out


def _convert_job(job: dict[str, Any]) -> dict[str, Any]:
    """Convert one legacy file (a task of the executor): every conveyor in it into a filled template and a
    report in ``job["out_dir"]`` named ``job["stem"]`` (``stem_TAG`` for each conveyor of a table).

    Returns ``{"rows": [...]}``, one summary row per conveyor (or one for a file that failed). An output in
    the way without ``force`` is "skipped" and says so; nothing else is ever called skipped.
    """
    f, out_dir, stem, force = Path(job["path"]), Path(job["out_dir"]), job["stem"], job.get("force", False)
    try:
        if f.suffix.lower() not in SUFFIXES and files.sniff(f) not in ("zip", "ole"):
            raise ConversionError(f"found a {f.suffix or 'suffix-less'} file, expected .xls, .xlsx or .xlsm")
        convs = conversions(f, job.get("pins") or {})
    except ConversionError as exc:
        return {"rows": [_failed(f, str(exc))]}
    except Exception as exc:  # one bad file never stops the batch
        return {"rows": [_failed(f, f"internal error: {type(exc).__name__}: {exc}")]}
    if len(convs) == 1 and convs[0].tag is None:
        names = [stem]
    else:
        names, seen = [], set()
        for c in convs:
            n = f"{stem}_{_safe_name(c.tag or 'conveyor')}"
            k, i = n, 1
            while k.lower() in seen:
                i += 1
                k = f"{n}_{i}"
            seen.add(k.lower())
            names.append(k)
    rows = []
    for conv, name in zip(convs, names):
        out, rep = out_dir / f"{name}.xlsx", out_dir / f"{name}.report.txt"
        try:
            in_way = [p for p in (out, rep) if p.exists()]
            if in_way and not force:
                conv.status = "skipped"
                conv.error = f"skipped: {', '.join(str(p) for p in in_way)} exists (use --force to overwrite)"
                rows.append(_row(conv))
                continue
            if out.resolve() == f.resolve():
                raise ConversionError("the output would overwrite the input; choose another --out")
            conv.output, conv.report = out, rep
            write_template(conv, out)
            conv.checked = check_template(out, conv.cells)
            if conv.checked:
                from openpyxl import load_workbook
                wb = load_workbook(out)
                marked = highlight(wb, [(p, f"conveyor check: {p}") for p in conv.checked])
                if marked:
                    files.save_workbook(wb, out)
                conv.status = "incomplete"
            files.save_text(rep, report_text(conv))
        except ConversionError as exc:
            conv.status, conv.error = "failed", str(exc)
        except Exception as exc:  # one bad file never stops the batch
            conv.status, conv.error = "failed", f"internal error: {type(exc).__name__}: {exc}"
        rows.append(_row(conv))
    return {"rows": rows}


def _write_summary(out_dir: Path, rows: list[dict[str, Any]], force: bool, console) -> bool:
    csv_path, xlsx_path = out_dir / "conversion_summary.csv", out_dir / "conversion_summary.xlsx"
    for p in (csv_path, xlsx_path):
        if p.exists() and not force:
            _say(console, f"[red]not written[/]: {_e(p)} exists (use --force to overwrite)")
            return False
    buf = io.StringIO()
    wr = csv.DictWriter(buf, fieldnames=SUMMARY_COLUMNS, lineterminator="\n")
    wr.writeheader()
    wr.writerows(rows)
    files.save_text(csv_path, buf.getvalue())
    from openpyxl import Workbook
    from openpyxl.formatting.rule import CellIsRule
    from openpyxl.styles import PatternFill
    wb = Workbook()
    ws = wb.active
    ws.title = "Summary"
    style.title_band(ws, "Legacy conversion: batch summary", f"{len(rows)} conveyor(s)")
    for j, h in enumerate(SUMMARY_COLUMNS, start=1):
        style.header_cell(ws, 4, j, h.replace("_", " ").capitalize())
    for i, row in enumerate(rows, start=5):
        for j, k in enumerate(SUMMARY_COLUMNS, start=1):
            ws.cell(row=i, column=j, value=row[k])
    last = 4 + max(len(rows), 1)
    for word, color in (("complete", "C6EFCE"), ("incomplete", "FFEB9C"), ("failed", "FFC7CE"), ("skipped", "FFC7CE")):
        ws.conditional_formatting.add(f"C5:C{last}", CellIsRule(operator="equal", formula=[f'"{word}"'],
                                                                fill=PatternFill("solid", fgColor=color)))
    for col, w in zip("ABCDEFGHIJ", (40, 12, 12, 40, 40, 12, 10, 10, 10, 80)):
        ws.column_dimensions[col].width = w
    style.print_setup(ws)
    files.save_workbook(wb, xlsx_path)
    _say(console, f"summary: {_e(xlsx_path)} and {_e(csv_path.name)}")
    return True


def _e(text: Any) -> str:
    """Text shown as it is (file names and messages may hold [brackets] rich would read as markup)."""
    from rich.markup import escape
    return escape(str(text))


def _say(console, text: str) -> None:
    if console is None:
        return
    try:
        console.print(text, highlight=False)
    except TypeError:
        console.print(text)


def tell(console, row: dict[str, Any]) -> None:
    """One line on the terminal for one converted conveyor (or a file that failed)."""
    f, status = row["file"], row["status"]
    if status in ("failed", "skipped"):
        _say(console, f"[red]{status}[/] {_e(f)}: {_e(row['message'].removeprefix('skipped: '))}")
        return
    colour = "green" if status == "complete" else "yellow"
    tag = f" [{row['conveyor']}]" if row["conveyor"] else ""
    _say(console, f"[{colour}]{status}[/] {_e(f)}{_e(tag)} -> {_e(row['output'])} ({row['fields_found']} fields, "
                  f"{row['missing']} missing, {row['warnings']} warnings, check: {row['check_problems'] or 'no'} "
                  f"problem{'' if row['check_problems'] == 1 else 's'})")


def prepare(files_: list[Path], out_dir: Path, map_path: Path | None, force: bool, console
            ) -> list[dict[str, Any]] | None:
    """The jobs of a conversion batch (one per file, unique output names), or None after saying why not."""
    from ..naming import unique_stems
    out_dir = Path(out_dir)
    try:
        pins = load_map(map_path)
    except ValueError as exc:
        _say(console, f"[red]error[/]: {_e(exc)}")
        return None
    if out_dir.exists() and not out_dir.is_dir():
        _say(console, f"[red]error[/]: --out {_e(out_dir)} is a file, expected a directory")
        return None
    out_dir.mkdir(parents=True, exist_ok=True)
    files_ = [Path(f) for f in files_]
    # absolute paths: a worker process (or a Dask worker) need not share this process's directory
    return [{"path": str(f.resolve()), "shown": str(f), "stem": stem, "out_dir": str(out_dir.resolve()), "pins": pins,
             "force": force}
            for f, stem in zip(files_, unique_stems(files_))]


def failed_rows(path: Path, error: str) -> list[dict[str, Any]]:
    """The summary row of a file whose task did not come back (the process died, a timeout)."""
    return [_failed(Path(path), error)]


def finish(out_dir: Path, by_file: list[list[dict[str, Any]]], force: bool, console) -> int:
    """Write the batch summary; 0 when every file was converted, 2 when any failed or was in the way."""
    rows = [row for rows in by_file for row in rows]
    failed = any(r["status"] in ("failed", "skipped") for r in rows)
    if not _write_summary(Path(out_dir), rows, force, console):
        failed = True
    n = {s: sum(1 for r in rows if r["status"] == s) for s in ("complete", "incomplete", "failed", "skipped")}
    _say(console, f"{len(by_file)} file(s), {len(rows) - n['failed'] - n['skipped']} conveyor(s) converted: "
                  f"{n['complete']} complete, {n['incomplete']} incomplete (see the reports), "
                  f"{n['failed']} failed, {n['skipped']} skipped")
    return 2 if failed else 0


def convert_files(files_: list[Path], out_dir: Path, map_path: Path | None, force: bool, console) -> int:
    """Convert each legacy sheet in ``files_`` into filled templates in ``out_dir`` (one per conveyor),
    one file after the other in this process (``conveyor convert`` runs the same jobs on the executor:
    :mod:`conveyor_calc.batch.convert`).

    Output names are unique: two inputs of the same name from different folders get their folder in
    the name. Returns 0 when every file was converted (complete or incomplete: the report lists what
    is missing), 2 when any file failed or an output was in the way; the batch always runs to the end.
    """
    jobs = prepare(files_, out_dir, map_path, force, console)
    if jobs is None:
        return 2
    by_file = []
    for job in jobs:
        by_file.append(convert_job(job)["rows"])
        for row in by_file[-1]:
            tell(console, row)
    return finish(out_dir, by_file, force, console)
