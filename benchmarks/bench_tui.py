"""Terminal UI benchmark on BC101 (printed, never asserted):

    python benchmarks/bench_tui.py

- start-up: from a fresh ``python`` process to the first full main screen (the design read,
  the static design computed, the verdict and results drawn), headless, best of 3;
- edit -> updated results: from the keystroke that changes ``material.capacity_t_h`` to the
  results on screen, best of 5 (this includes the 150 ms debounce that lets a user finish
  typing), with the worker's own compute time;
- baselines measured in the same run: an empty Textual app's start-up (the floor set by
  Python and Textual), the quick static run alone (governing method and
  ISO 5048, what each edit computes) and every method (what ctrl+t and a save compute).
"""

from __future__ import annotations

import asyncio
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SAMPLE = ROOT / "samples" / "bc101.toml"

CHILD = r"""
import asyncio, sys, time
t0 = float(sys.argv[1])
from tui.app import ConveyorApp
from tui.screens.main import MainScreen
async def go():
    app = ConveyorApp(sys.argv[2])
    async with app.run_test(size=(120, 40)) as pilot:
        while not (isinstance(app.screen, MainScreen) and app.screen.runs >= 1):
            await pilot.pause(0.005)
        await pilot.pause()
        print(time.time() - t0)
asyncio.run(go())
"""


# the floor set by Python and Textual themselves: an app with one static line, to its first screen
EMPTY = r"""
import asyncio, sys, time
t0 = float(sys.argv[1])
from textual.app import App
from textual.widgets import Static
class Empty(App):
    def compose(self):
        yield Static("conveyor_calc")
async def go():
    app = Empty()
    async with app.run_test(size=(120, 40)) as pilot:
        await pilot.pause()
        print(time.time() - t0)
asyncio.run(go())
"""


def startup_s(child: str = CHILD) -> tuple[float, float]:
    """(wall, CPU) seconds of a fresh process to its first full screen; the CPU time (user +
    system of the child) is the figure to read on a shared host, where the wall time varies."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = subprocess.run([sys.executable, "-c", child, repr(time.time()), str(SAMPLE)], capture_output=True,
                         text=True, cwd=ROOT, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return float(out.stdout.strip().splitlines()[-1]), cpu


async def edit_times(n: int) -> tuple[list[float], list[float]]:
    from tui.app import ConveyorApp
    from tui.screens.main import MainScreen
    from tui.widgets.editor import FieldInput

    totals, computes = [], []
    app = ConveyorApp(SAMPLE)
    async with app.run_test(size=(120, 40)) as pilot:
        while not (isinstance(app.screen, MainScreen) and app.screen.runs >= 1):
            await pilot.pause(0.01)
        screen = app.screen
        groups = screen.query_one("#groups")
        groups.highlighted = 1  # Bulk material
        while screen.query_one("#editor")._shown != 1:
            await pilot.pause(0.01)
        w = screen.query_one("#f-material--capacity_t_h", FieldInput)
        w.focus()
        for i in range(n):
            await pilot.press("ctrl+a", "ctrl+k", *list(str(10000 + 100 * i)[:-1]))
            while screen.computing:
                await pilot.pause(0.005)
            runs = screen.runs
            t = time.perf_counter()
            await pilot.press(str(10000 + 100 * i)[-1])
            while screen.runs == runs or screen.computing:
                await pilot.pause(0.002)
            totals.append(time.perf_counter() - t)
            computes.append(screen.elapsed_ms / 1e3)
    return totals, computes


def best_of(fn, n: int) -> float:
    fn()
    times = []
    for _ in range(n):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> list[tuple[str, float, str]]:
    from conveyor_calc import load_design
    from tui import compute
    design = load_design(SAMPLE)
    quick = best_of(lambda: compute.run(design), 10)
    full = best_of(lambda: compute.run(design, True), 3)
    starts = [startup_s() for _ in range(3)]
    empties = [startup_s(EMPTY) for _ in range(3)]
    start, start_cpu = min(w for w, _ in starts), min(c for _, c in starts)
    empty, empty_cpu = min(w for w, _ in empties), min(c for _, c in empties)
    totals, computes = asyncio.run(edit_times(5))
    rows = [
        ("start-up to the first full screen (fresh process)", start, "target < 2 s"),
        ("  its CPU time (user + system)", start_cpu, f"{start_cpu / empty_cpu:.1f} x the empty app's"),
        ("baseline: an empty Textual app to its first screen", empty, f"CPU {empty_cpu * 1e3:.0f} ms"),
        ("edit -> updated results on screen (incl. 150 ms debounce)", min(totals), "target < 0.3 s"),
        ("  of which the worker's validation + static run", min(computes), f"{min(computes) / quick:.1f} x quick run"),
        ("baseline: quick static run (governing + iso5048)", quick, "1.0"),
        ("baseline: every method", full, f"{full / quick:.0f} x quick run"),
    ]
    print(f"{'benchmark (BC101)':60s} {'time':>10s}  note")
    for name, t, note in rows:
        print(f"{name:60s} {t * 1e3:8.1f} ms  {note}")
    return rows


if __name__ == "__main__":
    main()
