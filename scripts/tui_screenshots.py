#!/usr/bin/env python3
"""Screenshots of the terminal UI for the README: SVG from Textual, converted to PNG.

    python scripts/tui_screenshots.py [--out docs/images] [--no-dynamics]

Drives the app headless on samples/bc101.toml through the same keys a user presses, saves
each screen with ``App.save_screenshot`` (SVG) and converts it to ``tui_<name>.png`` with
cairosvg (``pip install cairosvg``) or, failing that, ``rsvg-convert`` (Debian/Ubuntu:
``apt-get install librsvg2-bin``). The dynamic run (about a minute of simulation) is taken
when the dynamics screen is part of the build.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SIZE = (100, 30)


def to_png(svg: Path, png: Path) -> None:
    try:
        import cairosvg
    except ImportError:
        exe = shutil.which("rsvg-convert")
        if exe is None:
            raise SystemExit("no SVG converter: pip install cairosvg, or apt-get install librsvg2-bin") from None
        subprocess.run([exe, "-o", str(png), str(svg)], check=True)
        return
    cairosvg.svg2png(url=str(svg), write_to=str(png), output_width=1400)


async def wait_until(pilot, cond, timeout_s: float = 300.0) -> None:
    end = time.monotonic() + timeout_s
    while not cond():
        if time.monotonic() > end:
            raise SystemExit("the TUI did not get there in time")
        await pilot.pause(0.05)


async def shoot(out: Path, dynamics: bool) -> list[Path]:
    from tui.app import ConveyorApp
    from tui.screens.main import MainScreen, dynamics_screen_class
    from tui.widgets.editor import FieldInput

    tmp = Path(tempfile.mkdtemp())
    design = tmp / "bc101.toml"
    shutil.copy(ROOT / "samples" / "bc101.toml", design)
    os.environ["CONVEYOR_TUI_CONFIG"] = str(tmp / "config")
    shots: list[tuple[str, Path]] = []
    app = ConveyorApp()

    def snap(name: str) -> None:
        svg = tmp / f"tui_{name}.svg"
        app.save_screenshot(str(svg))
        shots.append((name, svg))

    async with app.run_test(size=SIZE) as pilot:
        await pilot.pause(0.5)
        snap("start")
        app.open_path(design)
        await wait_until(pilot, lambda: isinstance(app.screen, MainScreen) and app.screen.runs >= 1)
        screen = app.screen
        # the editor: the Belt group, a value typed wrong, its message
        groups = screen.query_one("#groups")
        groups.focus()
        groups.highlighted = 2
        await wait_until(pilot, lambda: screen.query_one("#editor")._shown == 2)
        w = screen.query_one("#f-belt--width_mm", FieldInput)
        w.focus()
        await pilot.press("ctrl+a", "ctrl+k", *list("18o0"))
        await wait_until(pilot, lambda: screen.validation is not None and bool(screen.validation.problems)
                         and not screen.computing)
        snap("editor_error")
        # fixed, and one input changed: what changed
        await pilot.press("ctrl+a", "ctrl+k", *list("1800"))
        await wait_until(pilot, lambda: not screen.computing and not screen.validation.problems)
        groups.highlighted = 1
        await wait_until(pilot, lambda: screen.query_one("#editor")._shown == 1)
        cap = screen.query_one("#f-material--capacity_t_h", FieldInput)
        cap.focus()
        runs = screen.runs
        await pilot.press("ctrl+a", "ctrl+k", *list("11500"))
        await wait_until(pilot, lambda: screen.runs > runs and not screen.computing)
        await pilot.pause(0.5)  # the verdict bar's new height is laid out after the result lands
        snap("editor")
        groups.highlighted = 4
        await wait_until(pilot, lambda: screen.query_one("#editor")._shown == 4)
        screen.query_one("#t-profile").focus()
        await pilot.pause(0.3)
        snap("profile_table")
        for name in ("results", "checks", "plot"):
            screen.action_tab(name)
            await pilot.pause(0.5)
            snap(name)
        if dynamics and dynamics_screen_class() is not None:
            await pilot.press("ctrl+r")
            await pilot.pause(0.5)
            await pilot.press("r")
            await wait_until(pilot, lambda: screen.dynamic_results is not None, timeout_s=600)
            await pilot.pause(1.0)
            snap("dynamic_run")
            await pilot.press("6")  # the space-time map of the same run
            await pilot.pause(0.5)
            snap("dynamics_map")
            await pilot.press("escape")
            await pilot.pause(0.5)
            snap("verdict_with_dynamics")
    written = []
    out.mkdir(parents=True, exist_ok=True)
    for name, svg in shots:
        png = out / f"tui_{name}.png"
        to_png(svg, png)
        written.append(png)
    return written


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=str(ROOT / "docs" / "images"))
    p.add_argument("--no-dynamics", action="store_true", help="skip the dynamic run (about a minute)")
    args = p.parse_args()
    for f in asyncio.run(shoot(Path(args.out), not args.no_dynamics)):
        print(f"wrote {f}")


if __name__ == "__main__":
    main()
