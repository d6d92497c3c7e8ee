"""The whole dynamic pipeline on the paper's case: BC101 braking, 60 s simulated.

    python benchmarks/bench_scenarios.py

Mesh from the static solution of the governing method, brakes, locked winch, output every
0.05 s, with everything the scenarios model switched on: drag following speed (and tension
with the analytical method), breakaway, belt slip on both drive pulleys (their own degrees
of freedom), holdback stops, take-up end stops, damping at the loop's own frequency: what
`conveyor run` does for a scenario. ns per element-step is printed from the wall time and
from the thread's CPU time (the CPU figure is the one to read on a shared host).
Prints wall time and ns per element-step for several element lengths; the ratios are
against the coarsest mesh measured in the same run (cost should grow as elements x steps,
i.e. as 1 / h^2, at a fixed ns per element-step). Target of the project: 5 m elements in
under 0.5 s, under 10 ns per element-step.

A second table runs the same case with the code of the commit at which issue #12 set the
10 ns target (FILED_AT; "today 6 ns" there), in fresh processes, alternating with this
checkout's code, so the cost of the physics added since is a ratio measured in the same run
and does not depend on the host's speed. It needs the git history (a clone, not an export);
without it the table says so and is skipped.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from conveyor_calc import load_design  # noqa: E402
from conveyor_calc.dynamics.scenarios import simulate_scenario  # noqa: E402
from conveyor_calc.model import Scenario  # noqa: E402
from conveyor_calc.static.run import run_static  # noqa: E402


FILED_AT = "3c1a234"  # main on 2026-12-13, when issue #12 set "under 10 ns (today 6 ns)"

# run in a fresh interpreter with the checkout to time first on sys.path: only calls that
# both versions have (simulate_scenario, mesh.n_elements, sim.n_steps, sim.wall_time)
_PROBE = """
import json, sys, time
sys.path.insert(0, sys.argv[1])
from conveyor_calc import load_design
from conveyor_calc.dynamics.scenarios import simulate_scenario
from conveyor_calc.model import Scenario
from conveyor_calc.static.run import run_static
d = load_design(sys.argv[1] + "/samples/bc101.toml")
st = run_static(d)
sc = Scenario(name="braking", kind="brake", load="full", duration_s=60.0)
simulate_scenario(d, st, sc, element_length_m=5.0)
best = None
for _ in range(3):
    t = time.perf_counter()
    r = simulate_scenario(d, st, sc, element_length_m=5.0)
    wall = time.perf_counter() - t
    if best is None or wall < best[0]:
        best = (wall, r.sim.wall_time, r.mesh.n_elements, r.sim.n_steps)
print(json.dumps(best))
"""


def _probe(root: Path) -> tuple[float, float, int, int]:
    out = subprocess.run([sys.executable, "-c", _PROBE, str(root)], check=True, capture_output=True,
                         text=True).stdout
    return tuple(json.loads(out.strip().splitlines()[-1]))


def against_filed(rounds: int = 3) -> None:
    print(f"\nBC101 braking, 5 m elements, against the code of {FILED_AT} (when the target was set), "
          "fresh processes, alternating, best of each:\n")
    with tempfile.TemporaryDirectory() as tmp:
        archive = Path(tmp) / "filed.tar"
        try:
            with archive.open("wb") as fh:
                subprocess.run(["git", "-C", str(ROOT), "archive", FILED_AT], check=True, stdout=fh,
                               stderr=subprocess.DEVNULL)
        except (OSError, subprocess.CalledProcessError):
            print(f"(skipped: commit {FILED_AT} is not in this checkout's git history)")
            return
        old = Path(tmp) / "filed"
        with tarfile.open(archive) as tar:
            tar.extractall(old, filter="data")
        best: dict[str, tuple] = {}
        for _ in range(rounds):
            for name, root in (("filed", old), ("this", ROOT)):
                r = _probe(root)
                if name not in best or r[0] < best[name][0]:
                    best[name] = r
    print("| code | elements | steps | pipeline wall (s) | ns / element-step, pipeline | "
          "ns / element-step, simulation | ratio per element-step, pipeline | ratio, simulation |")
    print("|---|---|---|---|---|---|---|---|")
    ns = {k: (1e9 * w / (n * steps), 1e9 * sim / (n * steps)) for k, (w, sim, n, steps) in best.items()}
    for name, label in (("filed", f"{FILED_AT} (baseline)"), ("this", "this checkout")):
        wall, sim, n, steps = best[name]
        print(f"| {label} | {n} | {steps} | {wall:.3f} | {ns[name][0]:.1f} | {ns[name][1]:.1f} | "
              f"{ns[name][0] / ns['filed'][0]:.2f} | {ns[name][1] / ns['filed'][1]:.2f} |")
    # the 6 ns was the simulation's figure (sim.ns_per_element_step) of FILED_AT; the
    # ratios are per element-step (this checkout takes a shorter stable step with the material)
    ratio = ns["this"][1] / ns["filed"][1]
    print(f"\nThe target (10 ns where {FILED_AT} took 6 ns per element-step in the simulation) allows a "
          f"ratio of 1.67 on any host; measured {ratio:.2f}.")


def main() -> None:
    design = load_design(ROOT / "samples" / "bc101.toml")
    static = run_static(design)
    sc = Scenario(name="braking", kind="brake", load="full", duration_s=60.0)
    rows = []
    for h in (20.0, 10.0, 5.0, 2.5):
        simulate_scenario(design, static, sc, element_length_m=h)  # warm-up: tables, numba
        best = None
        for _ in range(3):
            t = time.perf_counter()
            res = simulate_scenario(design, static, sc, element_length_m=h)
            wall = time.perf_counter() - t
            if best is None or wall < best[0]:
                best = (wall, res)
        wall, res = best
        rows.append((h, res.mesh.n_elements, res.sim.n_steps, wall, res.sim.ns_per_element_step,
                     res.station_tension_N["tail"].max() / 1e3, res.sim.cpu_ns_per_element_step))
    base = rows[0]
    print("| element length (m) | elements | steps | wall (s) | ns / element-step (wall) | (CPU) | cost ratio | "
          "element-steps ratio | tail peak (kN) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for h, n, steps, wall, ns, peak, cpu in rows:
        print(f"| {h:g} | {n} | {steps} | {wall:.3f} | {ns:.1f} | {cpu:.1f} | {wall / base[3]:.1f} | "
              f"{n * steps / (base[1] * base[2]):.1f} | {peak:.1f} |")
    against_filed()


if __name__ == "__main__":
    main()
