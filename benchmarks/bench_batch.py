"""Batch throughput: 20 designs (--no-dynamics) on the local pool with 1 and 2 workers and on a
Dask LocalCluster with 2 worker processes; designs per minute and the scaling ratio.

    python benchmarks/bench_batch.py [--designs 20]

Each design is a task as ``conveyor batch`` runs it (``batch.tasks.run_design``: read, static
design by every method, results workbook and JSON written). The baseline is the same tasks one
after the other in this process (no executor). Every run writes into a folder of its own
(over existing results a run re-runs into them, which costs more). Pools are warmed up first (fork server started,
LocalCluster started; those start-up times are printed, not counted). The load average of the
machine is printed with the numbers: on a shared machine the scaling ratio says little.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from conveyor_calc.batch.executor import DONE, LocalExecutor  # noqa: E402
from conveyor_calc.batch.tasks import run_design  # noqa: E402

SAMPLES = ("short_horizontal.toml", "downhill_regenerative.toml")


def make_jobs(n: int, work: Path) -> list[dict]:
    jobs = []
    for i in range(n):
        src = ROOT / "samples" / SAMPLES[i % len(SAMPLES)]
        p = work / f"d{i:02d}_{src.name}"
        shutil.copy(src, p)
        jobs.append({"path": str(p), "no_dynamics": True})
    return jobs


def writing_to(jobs: list[dict], folder: Path) -> list[dict]:
    """The jobs with their results workbook and JSON in ``folder``, a new one per run: over
    an existing results workbook a run re-runs into it (reads it, replaces the result sheets),
    which costs more than writing a fresh one, so runs that shared a folder were not alike
    (the baseline wrote fresh files and the pools, after it, re-ran into them)."""
    folder.mkdir()
    return [dict(j, out=str(folder / f"{Path(j['path']).stem}.xlsx"),
                 json=str(folder / f"{Path(j['path']).stem}.json")) for j in jobs]


def timed(run, jobs) -> tuple[float, int]:
    t = time.perf_counter()
    outs = run(jobs)
    dt = time.perf_counter() - t
    ok = sum(1 for o in outs if (o.state == DONE and o.value["status"] == "done") if hasattr(o, "state")) \
        if outs and hasattr(outs[0], "state") else sum(1 for o in outs if o["status"] == "done")
    return dt, ok


def main(argv: list[str] | None = None) -> list[tuple[str, float, str]]:
    ap = argparse.ArgumentParser()
    ap.add_argument("--designs", type=int, default=20)
    args = ap.parse_args(argv)
    n = args.designs
    rows: list[tuple[str, float, str]] = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        jobs = make_jobs(n, work)
        run_design(writing_to(jobs[:1], work / "warm")[0])  # imports and first-use costs out of the baseline
        t_serial, ok_s = timed(lambda js: [run_design(j) for j in js], writing_to(jobs, work / "serial"))
        results = {}
        for w in (1, 2):
            ex = LocalExecutor(w)
            t0 = time.perf_counter()
            ex.run(run_design, writing_to(jobs[:1], work / f"warm{w}"))  # fork server up and warm
            warm = time.perf_counter() - t0
            dt, ok = timed(lambda js: ex.run(run_design, js), writing_to(jobs, work / f"pool{w}"))
            results[w] = dt
            rows.append((f"local pool, {w} worker(s)", dt, f"{60 * n / dt:.1f} designs/min, {ok}/{n} done "
                         f"(start-up {warm:.1f} s not counted)"))
        try:
            from conveyor_calc.batch.executor import DaskExecutor
            t0 = time.perf_counter()
            ex = DaskExecutor("local", 2)
            ex.run(run_design, writing_to(jobs[:2], work / "warm_dask"))
            start = time.perf_counter() - t0
            try:
                dt, ok = timed(lambda js: ex.run(run_design, js), writing_to(jobs, work / "dask"))
            finally:
                ex.close()
            rows.append(("Dask LocalCluster, 2 worker processes", dt,
                         f"{60 * n / dt:.1f} designs/min, {ok}/{n} done (cluster start {start:.1f} s not counted)"))
        except Exception as exc:  # the optional extra missing: say so
            rows.append(("Dask LocalCluster, 2 worker processes", float("nan"), f"not run: {exc}"))
    rows.insert(0, ("serial, in this process (baseline)", t_serial, f"{60 * n / t_serial:.1f} designs/min, "
                                                                     f"{ok_s}/{n} done"))
    load = os.getloadavg()
    print(f"{n} designs ({', '.join(SAMPLES)}, --no-dynamics), {os.cpu_count()} cores, "
          f"load average {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f} (1 / 5 / 15 min)\n")
    print(f"| {'run':40s} | {'wall s':>8s} | throughput |")
    print(f"|{'-' * 42}|{'-' * 10}|------------|")
    for name, t, note in rows:
        print(f"| {name:40s} | {t:8.2f} | {note} |")
    ratio = results[1] / results[2]
    print(f"\nscaling ratio, 2 workers against 1: {ratio:.2f}x (target >= 1.8x; a shared or busy machine "
          "measures less)")
    return rows


if __name__ == "__main__":
    main()
