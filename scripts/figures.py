"""Regenerate the README's result pictures from the BC101 sample.

    python scripts/figures.py

Writes docs/images/bc101_static_tensions.png, bc101_methods.png, the braking scenario's
station, envelope, take-up, drive and space-time plots and the comparison of every
scenario's envelope (the same plots `conveyor run --plots` writes).
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from conveyor_calc import load_design  # noqa: E402
from conveyor_calc.dynamics.scenarios import run_scenarios  # noqa: E402
from conveyor_calc.formats.plots import write_plots  # noqa: E402
from conveyor_calc.static.run import run_static  # noqa: E402


def main() -> None:
    out = ROOT / "docs" / "images"
    design = load_design(ROOT / "samples" / "bc101.toml")
    result = run_static(design)
    dynamic = run_scenarios(design, result)
    tmp = out / "tmp_plots"
    files = write_plots(tmp, design, result, dynamic)
    for f in files:
        name = f.name.lower()
        if "_start_full_" in name:  # the README shows the braking case and the comparison
            f.unlink()
            continue
        target = out / name
        f.replace(target)
        print(target.relative_to(ROOT))
    tmp.rmdir()
    # the numbers the README's text quotes beside the braking pictures
    b = dynamic["braking"]
    print(f"braking: drive pulleys stop at {b.drive_stop_time_s:.1f} s, whole belt at rest at "
          f"{b.event_time_s:.1f} s, fastest backward run {-float(b.node_velocity_m_s.min()):.2f} m/s, "
          f"largest backward travel {b.belt_rollback_m:.2f} m")


if __name__ == "__main__":
    main()
