"""Screen snapshots of the main screens at 80x24 and 120x40 (pytest-textual-snapshot).

Update after an intended change of the screens: ``pytest tests/tui_app/test_snapshots.py --snapshot-update``
and look at the SVGs in ``tests/tui_app/__snapshots__`` before committing them.
"""

from __future__ import annotations

import pytest

from tui.app import ConveyorApp

from .conftest import SAMPLES, main_ready

SIZES = [(80, 24), (120, 40)]


@pytest.fixture(autouse=True)
def _no_timings(monkeypatch):
    """The status line shows how long a run took; a snapshot must not depend on it."""
    import tui.screens.main as main
    monkeypatch.setattr(main, "perf_counter", lambda: 0.0)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_start_screen(snap_compare, size):
    assert snap_compare(ConveyorApp(), terminal_size=size)


@pytest.mark.parametrize("tab", ["design", "results", "checks"])
@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_main_screen(snap_compare, size, tab):
    async def ready(pilot):
        screen = await main_ready(pilot)
        screen.action_tab(tab)
        await pilot.pause()

    assert snap_compare(ConveyorApp(SAMPLES / "bc101.toml"), terminal_size=size, run_before=ready)
