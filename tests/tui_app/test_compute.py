"""What changed between two runs, said as an engineer reads it."""

from __future__ import annotations

from conveyor_calc import load_design
from conveyor_calc.model.build import design_from_dict, design_to_dict
from conveyor_calc.static.results import KEY, KEY_RESULTS, Check
from tui.compute import SUMMARY_RESULTS, Change, check_flips, quick_methods, run, what_changed

from .conftest import SAMPLES


def test_change_text_percent_and_ratio_by_hand():
    # 1000.0 -> 1032.0 kN is +3.2 % (32 / 1000)
    assert Change(KEY["effective_tension"], "full", 1000.0, 1032.0).text() == \
        "Effective tension [full] +3.2 % (1,000.0 -> 1,032.0 kN)"
    # ratios are said old -> new
    assert Change(KEY["slip_margin"], "full", 1.22, 1.08).text() == "Slip margin [full] 1.22 -> 1.08"
    # a change below 0.1 % still shows its size: 0.5 in 1000 is 0.05 %
    assert "+0.05 %" in Change(KEY["T1"], "full", 1000.0, 1000.5).text()
    # where the line is short: the percent alone; a ratio has nothing to leave out
    assert Change(KEY["effective_tension"], "full", 1000.0, 1032.0).short_text() == "Effective tension [full] +3.2 %"
    assert Change(KEY["slip_margin"], "full", 1.22, 1.08).short_text() == "Slip margin [full] 1.22 -> 1.08"


def test_the_summary_rows_are_the_cores_key_results():
    """The TUI describes no result of its own: its rows are the core's, so a label, unit or
    number of digits changed there changes here too."""
    assert all(any(k is row for row in KEY_RESULTS) for k in SUMMARY_RESULTS)
    assert len({k.key for k in SUMMARY_RESULTS}) == len(SUMMARY_RESULTS)


def test_more_capacity_raises_the_effective_tension_and_says_by_how_much():
    base = load_design(SAMPLES / "bc101.toml")
    data = design_to_dict(base)
    data["material"]["capacity_t_h"] *= 1.1
    more = design_from_dict(data)
    a, b = run(base), run(more)
    changes = {(c.label, c.load_case): c for c in what_changed(a, b)}
    c = changes[("Effective tension", "full")]
    old, new = a.governing("full").effective_tension_N / 1e3, b.governing("full").effective_tension_N / 1e3
    assert new > old  # more material on the belt: more resistance to move it
    assert abs(c.percent - (new - old) / old * 100) < 1e-9
    # the empty belt carries nothing: its effective tension does not move
    assert ("Effective tension", "empty") not in changes
    assert what_changed(a, a) == []


def test_quick_runs_are_the_governing_method_and_iso5048():
    d = load_design(SAMPLES / "bc101.toml")
    r = run(d)
    assert set(r.methods) == set(quick_methods(d)) == {d.criteria.governing_method, "iso5048"}
    assert r.governing_method == d.criteria.governing_method


def test_check_flips_name_the_check_and_direction():
    ok = Check("belt safety factor, running", 7.0, 6.7, "", True, ">= 6.7", "full", "iso5048")
    bad = Check("belt safety factor, running", 6.0, 6.7, "", False, ">= 6.7", "full", "iso5048")
    assert check_flips([ok], [bad]) == ["belt safety factor, running [full]: pass -> FAIL"]
    assert check_flips([bad], [ok]) == ["belt safety factor, running [full]: FAIL -> pass"]
    assert check_flips([ok], [ok]) == []
