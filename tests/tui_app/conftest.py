"""Helpers for the TUI tests: an isolated config dir, copies of the samples, the app started
on a design (or on the start screen) and waited for, and what the screen shows as text."""

from __future__ import annotations

import asyncio
import functools
import inspect
import shutil
from contextlib import asynccontextmanager
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "samples"


@pytest.fixture(autouse=True)
def _config_dir(tmp_path_factory, monkeypatch):
    """Recent files go to a temporary folder, never the user's config dir."""
    monkeypatch.setenv("CONVEYOR_TUI_CONFIG", str(tmp_path_factory.mktemp("tui_config")))


@pytest.fixture
def copy_sample(tmp_path):
    """``copy_sample("short_horizontal.toml")``: a copy of a bundled sample in the test's
    folder, so saving never writes into samples/."""
    def copy(name: str) -> Path:
        p = tmp_path / name
        shutil.copy(SAMPLES / name, p)
        return p
    return copy


@pytest.fixture
def bc101_toml(copy_sample) -> Path:
    return copy_sample("bc101.toml")


@pytest.fixture
def bc101_xlsx(copy_sample) -> Path:
    return copy_sample("bc101.xlsx")


async def wait_until(pilot, cond, timeout_s: float = 20.0, step_s: float = 0.05) -> None:
    """Let the app run until ``cond()`` holds (background workers finish in their own time)."""
    import time
    end = time.monotonic() + timeout_s
    while not cond():
        if time.monotonic() > end:
            raise AssertionError("the TUI did not get there in time")
        await pilot.pause(step_s)


async def main_ready(pilot, runs: int = 1):
    """The main screen once it has finished ``runs`` static runs (and nothing is pending)."""
    from tui.screens.main import MainScreen
    app = pilot.app
    await wait_until(pilot, lambda: isinstance(app.screen, MainScreen) and app.screen.runs >= runs
                     and not app.screen.computing)
    await pilot.pause()
    return app.screen


@asynccontextmanager
async def open_design(path, size: tuple[int, int] = (80, 24)):
    """``async with open_design(path) as (app, pilot, screen)``: the app on ``path`` at
    ``size``, once the main screen has finished its first static run."""
    from tui.app import ConveyorApp
    app = ConveyorApp(path)
    async with app.run_test(size=size) as pilot:
        yield app, pilot, await main_ready(pilot)


@asynccontextmanager
async def start_screen(size: tuple[int, int] = (80, 24)):
    """``async with start_screen() as (app, pilot)``: the app without a file, on its start screen."""
    from tui.app import ConveyorApp
    from tui.screens.start import StartScreen
    app = ConveyorApp()
    async with app.run_test(size=size) as pilot:
        await wait_until(pilot, lambda: isinstance(app.screen, StartScreen))
        yield app, pilot


async def show_group(pilot, screen, name: str, enter: bool = False):
    """Highlight the editor's group ``name`` (``"Belt"``) and wait until its fields are shown;
    ``enter``: select it as Enter does (the focus goes to its first field). Returns the list."""
    from textual.widgets import OptionList
    groups = screen.query_one("#groups", OptionList)
    index = next(i for i in range(groups.option_count) if groups.get_option_at_index(i).id == name)
    groups.focus()
    groups.highlighted = index
    if enter:
        await pilot.press("enter")
    await wait_until(pilot, lambda: screen.query_one("#editor")._shown == index)
    await pilot.pause()
    return groups


async def type_into(pilot, screen, field_id: str, text: str):
    """Focus the field ``#field_id``, clear it and type ``text`` key by key."""
    w = screen.query_one(f"#{field_id}")
    w.focus()
    await pilot.press("ctrl+a", "ctrl+k")
    await pilot.press(*list(text))
    return w


def screen_text(app) -> str:
    """The whole screen as lines of plain text, each span in its column (from the SVG
    screenshot, which leaves out runs of blanks: they are put back from the x positions)."""
    import html
    import re
    char_width = 20 * 0.61  # rich's export_svg: 20 px line, font aspect ratio 0.61
    svg = app.export_screenshot()
    rows: dict[float, list] = {}
    for m in re.finditer(r'<text class="[^"]*" x="([\d.]+)" y="([\d.]+)"[^>]*>(.*?)</text>', svg):
        rows.setdefault(float(m.group(2)), []).append((float(m.group(1)), html.unescape(m.group(3))))
    lines = []
    for _, spans in sorted(rows.items()):
        line = ""
        for x, text in sorted(spans):
            line = line.ljust(round(x / char_width)) + text
        lines.append(line.replace("\xa0", " ").rstrip())
    return "\n".join(lines)


def sync(fn):
    """Run an async test with asyncio (no pytest-asyncio needed); fixtures pass through."""
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        return asyncio.run(fn(*args, **kwargs))
    wrapper.__signature__ = inspect.signature(fn)
    return wrapper


def text_of(widget) -> str:
    """What a Static shows, as plain text (Rich renderables rendered wide, no colour)."""
    import io

    from rich.console import Console
    content = widget.content
    if isinstance(content, str):
        return content
    if hasattr(content, "plain"):
        return content.plain
    c = Console(width=300, file=io.StringIO(), record=True, color_system=None)
    c.print(content)
    return c.export_text()
