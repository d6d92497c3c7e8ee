"""The ``conveyor`` command line.

Exit codes: 0 success, 1 internal failure, 2 bad input (the message says what and where),
3 with ``run --strict`` when any check of the verdict fails (the results are still written).
"""

from __future__ import annotations

import argparse
import math
import sys
import traceback
from pathlib import Path

from rich.console import Console
from rich.table import Table

from . import fileguard
from .model import DesignError

EXIT_OK, EXIT_INTERNAL, EXIT_INPUT, EXIT_CHECKS_FAIL = 0, 1, 2, 3

EXIT_CODES_HELP = ("exit codes: 0 success (also when checks fail, unless --strict); 1 internal failure; "
                   "2 bad input (the message names the field or cell, what was found and what was expected); "
                   "3 with --strict when any check fails (static checks of the governing method, design checks "
                   "or a dynamic scenario's checks); the results are still written")


class UsageError(Exception):
    """A user mistake outside a design file (bad option, file in the way)."""


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="conveyor", description="Belt-conveyor design calculator: static design "
                                "(ISO 5048 / DIN 22101, CEMA, analytical drag) and dynamic FEM.",
                                epilog=EXIT_CODES_HELP)
    p.add_argument("--version", action="version", version=f"conveyor_calc {_version()}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    r = sub.add_parser("run", help="run the design job on a TOML design or a workbook",
                       description="Static design of every load case by every method; then the design's "
                                   "dynamic scenarios. Prints a summary; optionally writes the JSON summary, "
                                   "plots and (for workbooks) result sheets. The verdict covers the governing "
                                   "method's static checks, the design checks and every scenario's checks.",
                       epilog=EXIT_CODES_HELP)
    r.add_argument("design", help="design file: .toml, .xlsx or .xlsm")
    r.add_argument("--json", metavar="SUMMARY.json", help="write the JSON summary here")
    r.add_argument("--methods", metavar="M1,M2", help="comma-separated methods: iso5048, cema, analytical "
                   "(default: all available; cema needs [standard] cema_ky, CEMA's Ky read from its Table 6-2, "
                   "which is not bundled because no citable public table was found)")
    r.add_argument("--plots", metavar="DIR", help="write PNG plots into DIR")
    r.add_argument("--out", metavar="OUT.xlsx", help="write the results workbook here (default for a workbook "
                   "input: back into the input)")
    r.add_argument("--no-dynamics", action="store_true", help="skip the dynamic scenarios")
    r.add_argument("--quiet", action="store_true", help="print only problems (and the verdict line)")
    r.add_argument("--strict", action="store_true", help="exit 3 when any check fails (results are still written)")

    c = sub.add_parser("check", help="validate a design file and report every problem",
                       description="Read and validate a design; exit 0 when it is valid, 2 with every problem listed.")
    c.add_argument("design")

    t = sub.add_parser("template", help="write the Excel design template",
                       description="Write the design template workbook (input sheets, defined names, validations).")
    t.add_argument("path", help="where to write the .xlsx")
    t.add_argument("--force", action="store_true", help="overwrite an existing file")

    v = sub.add_parser("convert", help="convert legacy conveyor spreadsheets into filled templates",
                       description="Find the design inputs in other people's conveyor sheets (.xls, .xlsx, .xlsm) "
                                   "by their labels and write filled templates, a report per file and a batch summary.")
    v.add_argument("files", nargs="+")
    v.add_argument("--out", required=True, metavar="DIR")
    v.add_argument("--map", metavar="MAP.toml", help="pin labels or cells for a layout")
    v.add_argument("--force", action="store_true", help="overwrite existing outputs")
    _executor_options(v)

    b = sub.add_parser("batch", help="run many designs (files, folders, globs), each in its own process",
                       description="Run every design as `conveyor run` would (static, then its scenarios), each in "
                                   "its own process on a local pool or a Dask cluster; write a summary workbook and "
                                   "CSV with one row per design. A failing design never stops the others.")
    b.add_argument("paths", nargs="+", metavar="PATH_OR_GLOB", help="design files, folders or globs ('**' recurses)")
    b.add_argument("--out", metavar="DIR", help="write each design's results workbook and JSON here (default: "
                   "workbook results back into each workbook, as `conveyor run` does)")
    b.add_argument("--summary", metavar="SUMMARY.xlsx", help="the summary workbook (default: batch_summary.xlsx in "
                   "--out or here); the CSV goes beside it")
    b.add_argument("--no-dynamics", action="store_true", help="skip the dynamic scenarios")
    b.add_argument("--timeout", type=float, metavar="S", help="stop a design that runs longer than S seconds")
    _executor_options(b)

    w = sub.add_parser("sweep", help="a grid study over any design field",
                       description="Run one design over every combination of the --vary values; write a results "
                                   "table (CSV, workbook) and charts of each field against peak tension, least "
                                   "tension, power and the verdict.")
    w.add_argument("design", help="design file: .toml, .xlsx or .xlsm")
    w.add_argument("--vary", action="append", default=[], metavar="FIELD=VALUES",
                   help="a field as in the TOML format and its values: a list (standard.f=0.016,0.018,0.02) or a "
                        "range START:STOP:STEP (scenarios[0].ramp_s=20:60:10); repeat for a grid")
    w.add_argument("--out", metavar="DIR", help="folder for the table and charts (default: sweep_<design>)")
    w.add_argument("--no-dynamics", action="store_true", help="skip the dynamic scenarios")
    w.add_argument("--timeout", type=float, metavar="S", help="stop a point that runs longer than S seconds")
    _executor_options(w)
    _plugin_commands(sub)
    return p


def _executor_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--workers", type=int, metavar="N", help="processes at a time (default: the number of cores)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run on Dask: tcp://HOST:PORT of an existing scheduler, "
                   "or 'local' for a LocalCluster (needs pip install 'conveyor_calc[distributed]')")


#: the entry-point group other packages register subcommands in (``conveyor tui`` comes from
#: the ``tui`` package this way, so the calculator never imports it)
PLUGIN_GROUP = "conveyor_calc.commands"


def _plugin_commands(sub) -> None:
    """Subcommands from installed plugins: each entry point is ``register(subparsers)``, which
    adds a parser and sets ``handler=fn(args, console) -> exit code`` on it. A plugin that
    fails to load is skipped with a note on stderr; the built-in commands still work."""
    from importlib.metadata import entry_points
    for ep in entry_points(group=PLUGIN_GROUP):
        if ep.name in sub.choices:
            continue
        try:
            ep.load()(sub)
        except Exception as exc:  # a broken plugin must not break the calculator's own commands
            print(f"note: plugin command {ep.name!r} ({ep.value}) not available: {exc}", file=sys.stderr)


def _version() -> str:
    from . import __version__
    return __version__


def main(argv: list[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_INPUT
    console = Console(stderr=False)
    err = Console(stderr=True)
    try:
        handler = {"run": cmd_run, "check": cmd_check, "template": cmd_template, "convert": cmd_convert,
                   "batch": cmd_batch, "sweep": cmd_sweep}.get(args.command) or args.handler
        return handler(args, console)
    except DesignError as exc:
        # plain text, unwrapped: one problem per line whatever the terminal width
        print(exc.render(), file=sys.stderr)
        return EXIT_INPUT
    except UsageError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except OSError as exc:  # a file of the user's that cannot be read or written
        if not getattr(exc, "filename", None):
            raise
        from .fileguard import reason
        print(f"error: {exc.filename}: {reason(exc)}", file=sys.stderr)
        return EXIT_INPUT
    except NotImplementedError as exc:
        err.print(f"not implemented: {exc}", markup=False, highlight=False)
        return EXIT_INTERNAL
    except KeyboardInterrupt:
        err.print("interrupted")
        return EXIT_INTERNAL
    except Exception:  # an internal failure: show everything a developer needs
        err.print("internal error (please report it with the design file):", markup=False)
        err.print(traceback.format_exc(), markup=False, highlight=False)
        return EXIT_INTERNAL


def cmd_check(args, console: Console) -> int:
    from . import load_design
    from .static.run import preflight
    d = load_design(args.design)
    problems = preflight(d)
    if problems:
        raise DesignError(problems, args.design)
    console.print(f"{args.design}: valid design {d.conveyor.name!r}", markup=False, highlight=False)
    return EXIT_OK


def cmd_template(args, console: Console) -> int:
    from .fileguard import check_writable
    from .workbook.template import write_template
    path = Path(args.path)
    if path.exists() and not args.force:
        raise UsageError(f"{path} exists; use --force to overwrite it")
    check_writable(path, "template")
    write_template(path)
    console.print(f"wrote {path}", markup=False, highlight=False)
    return EXIT_OK


def cmd_convert(args, console: Console) -> int:
    from .batch.convert import run_convert
    from .batch.executor import make_executor
    executor = make_executor(args.workers, args.scheduler)
    try:
        return run_convert([Path(f) for f in args.files], Path(args.out), Path(args.map) if args.map else None,
                           force=args.force, console=console, executor=executor)
    finally:
        executor.close()


def cmd_batch(args, console: Console) -> int:
    from .batch.batch import run_batch
    return run_batch(args.paths, out=args.out, workers=args.workers, scheduler=args.scheduler, summary=args.summary,
                     no_dynamics=args.no_dynamics, timeout=args.timeout, console=console)


def cmd_sweep(args, console: Console) -> int:
    from .batch.sweep import run_sweep
    return run_sweep(args.design, args.vary, out=args.out, workers=args.workers, scheduler=args.scheduler,
                     no_dynamics=args.no_dynamics, timeout=args.timeout, console=console)


def cmd_run(args, console: Console, keep: dict | None = None) -> int:
    """``conveyor run``; ``keep`` (batch, sweep) receives the design and its results."""
    from . import load_design
    from .formats.summary import build_summary, write_json_atomic
    from .static.run import METHODS, run_static

    design_path = Path(args.design)
    is_workbook = design_path.suffix.lower() in (".xlsx", ".xlsm")
    out = Path(args.out) if args.out else (design_path if is_workbook else None)
    _check_targets(args, design_path, out)
    read = fileguard.fingerprint(design_path) if is_workbook else None  # what this run read, for the write
    design = load_design(design_path)
    methods = None
    if args.methods:
        methods = tuple(m.strip() for m in args.methods.split(",") if m.strip())
        bad = [m for m in methods if m not in METHODS]
        if bad:
            raise UsageError(f"--methods: unknown {', '.join(bad)}; available: {', '.join(METHODS)}")
    try:
        result = run_static(design, methods)
    except DesignError as exc:
        raise DesignError(exc.problems, str(design_path)) from None
    dynamic = None
    dyn_results = None
    if design.scenarios and not args.no_dynamics:
        dyn_results, dynamic = _run_dynamics(design, result, console, args.quiet)
    names = [s.name for s in design.scenarios]
    summary = build_summary(result, dynamic, dyn_results, scenarios=names)
    not_finite = _finite_values(summary)
    warnings = list(result.warnings) + [f"{k}: not a finite number, written as null" for k in not_finite]
    from .verdict import verdict
    v = verdict(result, dyn_results, names)
    if not args.quiet:
        render_static(result, console)
        if dynamic:
            render_dynamic(dynamic, console)
        render_failing(v, console)
    if args.json:
        write_json_atomic(args.json, summary)
        if not args.quiet:
            console.print(f"wrote {args.json}", markup=False, highlight=False)
    if args.plots:
        from .formats.plots import write_plots
        with fileguard.writing(args.plots, "--plots"):
            written = write_plots(Path(args.plots), design, result, dyn_results)
        for f in written:
            if not args.quiet:
                console.print(f"wrote {f}", markup=False, highlight=False)
    if out is not None:
        from .workbook.writer import write_results
        with fileguard.unchanged_since_read(design_path, read), fileguard.writing(out, "--out" if args.out else ""):
            write_results(design_path if is_workbook else None, out, design, result, dyn_results)
        if not args.quiet:
            console.print(f"wrote {out}", markup=False, highlight=False)
    for w in warnings:
        console.print(f"warning: {w}", markup=False, highlight=False, style="yellow")
    if keep is not None:
        keep.update(design=design, result=result, dynamic=dyn_results, summary=summary, out=out)
    console.print(f"verdict: {v.headline()}", markup=False, highlight=False, soft_wrap=True,
                  style=("green" if v.complete else "yellow") if v.passed else "bold red")
    if getattr(args, "strict", False) and not v.passed:
        return EXIT_CHECKS_FAIL
    return EXIT_OK


def render_failing(v, console: Console) -> None:
    """The checks that fail the design (the verdict's list), in one table."""
    if v.passed:
        console.print(f"[green]all {v.count} checks pass[/] (governing method {v.governing_method})", highlight=False)
        return
    t = Table(title=f"checks that fail ({len(v.failing)} of {v.count})", title_justify="left")
    for col in ("check", "load case / scenario", "method", "where", "value", "rule"):
        t.add_column(col)
    for c in v.failing:
        t.add_row(c.name, c.scenario or c.load_case, c.method, c.location or "-", _fmt(c.value, 3),
                  f"{c.rule} {c.unit}".strip())
    console.print(t)


def _check_targets(args, design_path: Path, out: Path | None) -> None:
    """Refuse before a long run what cannot be written afterwards: a workbook open in Excel
    or LibreOffice, a read-only file or folder for the workbook, --json or --plots."""
    if out is not None:
        in_place = out == design_path or (out.exists() and design_path.exists() and out.resolve() == design_path.resolve())
        fileguard.check_not_open(out, f"conveyor run {design_path.name} --out {out.stem}_results{out.suffix}"
                                 if in_place else "--out with another file name")
        fileguard.check_writable(out, "--out" if args.out else "")
    if args.json:
        fileguard.check_writable(args.json, "--json")
    if args.plots:
        fileguard.check_writable(args.plots, "--plots", directory=True)


def _finite_values(data, path: str = "") -> list[str]:
    """Replace every NaN or infinity in ``data`` (nested dicts and lists) by None, in place;
    return the keys replaced. JSON has no such numbers, and a result that is one is not a
    result: the warnings name each key."""
    bad: list[str] = []
    items = data.items() if isinstance(data, dict) else enumerate(data) if isinstance(data, list) else ()
    for k, v in items:
        where = f"{path}.{k}" if path else str(k)
        if isinstance(v, float) and not math.isfinite(v):
            data[k] = None
            bad.append(where)
        elif isinstance(v, (dict, list)):
            bad += _finite_values(v, where)
    return bad


def _run_dynamics(design, result, console: Console, quiet: bool):
    try:
        from .dynamics.scenarios import run_scenarios, summarise
    except ImportError:
        console.print("[yellow]dynamics:[/] the dynamic FEM is not available in this build; scenarios skipped")
        return None, None
    from rich.progress import Progress
    with Progress(transient=True, disable=quiet, console=console) as progress:
        tasks = {}

        def report(name: str, fraction: float) -> None:
            if name not in tasks:
                tasks[name] = progress.add_task(f"scenario {name}", total=1.0)
            progress.update(tasks[name], completed=fraction)

        results = run_scenarios(design, result, progress=report)
    return results, summarise(results)


def _fmt(x, digits=1) -> str:
    if x is None:
        return "-"
    if isinstance(x, float) and (x != x or x in (float("inf"), float("-inf"))):
        return "-"
    return f"{x:,.{digits}f}"


def render_static(result, console: Console) -> None:
    cap = result.capacity
    console.print(f"[bold]{result.conveyor}[/]: static design, methods {', '.join(result.methods)}", highlight=False)
    console.print(f"fill cross-section {cap.fill_cross_section_m2:.4f} m2, filling ratio {cap.filling_ratio:.2f}"
                  + (f", C = {result.secondary_coefficient:.3f}" if result.secondary_coefficient else ""),
                  highlight=False)
    from .static.results import fmt_number, key_results
    rows = key_results("effective_tension", "main_resistance", "secondary_resistance", "special_resistance",
                       "lift_resistance", "equivalent_f", "power_at_pulley", "motor_power", "T1", "T2",
                       "max_tension", "min_tension", "takeup_force", "slip_margin", "slip_margin_start",
                       "belt_safety_factor", "sag_min_tension_carry", "sag_min_tension_return")
    for lc in result.load_cases:
        table = Table(title=f"load case: {lc}", title_justify="left")
        table.add_column("quantity")
        table.add_column("unit")
        for m in result.methods:
            table.add_column(m, justify="right")
        cases = [result.case(m, lc) for m in result.methods]
        # the parts of the main resistance of the methods that model it in parts, one row a part
        parts = list(dict.fromkeys(p for c in cases if len(c.main_breakdown_N) > 1 for p in c.main_breakdown_N))
        for k in rows:  # a part of a total (the resistances) indented under it
            table.add_row(("  " if k.part_of else "") + k.short, k.unit, *[k.text(c) for c in cases])
            if k.key == "main_resistance":
                for p in parts:
                    table.add_row(f"    {p.replace('_', ' ')}", "kN", *[
                        fmt_number(c.main_breakdown_N[p] / 1e3, 1)
                        if len(c.main_breakdown_N) > 1 and p in c.main_breakdown_N else "" for c in cases])
        console.print(table)
    other = [c for c in result.checks if not c.passed and c.method != result.governing_method]
    if other:
        console.print(f"{len(other)} checks of the other methods fail (shown for comparison; "
                      f"{result.governing_method} governs): "
                      + "; ".join(f"{c.name} [{c.load_case}, {c.method}]" for c in other[:6])
                      + ("; ..." if len(other) > 6 else ""), markup=False, highlight=False)


def render_dynamic(dynamic: dict, console: Console) -> None:
    t = Table(title="dynamic scenarios", title_justify="left")
    for col in ("scenario", "max tension kN", "min tension kN", "event time s", "take-up travel m", "wave speed m/s"):
        t.add_column(col, justify="right" if col != "scenario" else "left")
    for name, s in dynamic.items():
        t.add_row(name, _fmt(s.get("max_tension_kN")), _fmt(s.get("min_tension_kN")), _fmt(s.get("event_time_s")),
                  _fmt(s.get("takeup_travel_m"), 2), _fmt(s.get("wave_speed_m_s"), 0))
    console.print(t)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
