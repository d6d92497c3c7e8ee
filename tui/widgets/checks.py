"""A check in few columns, for the verdict bars and the checks tables of both screens.

At 80 columns a check's name, where it belongs, its value and its rule do not fit one line.
The bars say the failing check's name, value and rule first and drop the less needed parts
(where on the belt, a second check) until the text fits the bar's lines; the tables put the
value over the rule in a narrow column and the name over where it belongs in the rest of the
line, wrapped, so nothing is cut off (the full text of each check is on its Checks tab).
"""

from __future__ import annotations

import math
from typing import Iterable

from rich.text import Text
from textual.content import Content

#: columns a DataTable's vertical scrollbar takes (kept free so no horizontal scrollbar appears)
SCROLLBAR = 2
#: a DataTable column's cell padding, each side
PAD = 1


def fmt_value(x: float) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if isinstance(x, float) and math.isinf(x):
        return "no slip" if x > 0 else "-inf"
    return f"{x:,.4g}" if abs(x) < 1e4 else f"{x:,.0f}"


def split_rule(rule: str, unit: str) -> tuple[str, str]:
    """(the limit with its unit, the note) of a check's rule: ``'<= 5467 (R q g cos delta,
    ...)'`` in kN gives ``('<= 5467 kN', '(R q g cos delta, ...)')``. The unit goes after the
    number, not after the note, and the note goes with the name, so the rule column stays
    short."""
    head, sep, note = rule.partition(" (")
    head = head.strip()
    if unit and not head.endswith(unit):
        head = f"{head} {unit}"
    return head, (sep.strip() + note) if sep else ""


def value_text(c) -> str:
    return fmt_value(c.value) + (f" {c.unit}" if c.unit else "")


def short(c, where: bool = True, location: bool = True, name_max: int | None = None) -> str:
    """A failing check for a bar: ``name [case] at location: value (rule R)``; ``where`` and
    ``location`` can be left out, and the name cut to ``name_max`` characters (with an ellipsis),
    but the value and the rule always stay."""
    name = c.name
    if name_max is not None and len(name) > name_max:
        name = name[:max(name_max - 1, 1)].rstrip(" ,;:(") + "…"
    case = c.scenario or c.load_case
    tag = f" [{case}]" if where and case else ""
    at = f" at {c.location}" if location and c.location else ""
    return f"{name}{tag}{at}: {value_text(c)} (rule {split_rule(c.rule, c.unit)[0]})"


def lines_needed(text: str, width: int) -> int:
    """How many lines ``text`` takes in ``width`` columns, wrapped as Textual wraps it."""
    return len(Content(text).wrap(max(width, 1)))


def first_fitting(candidates: Iterable[str], width: int, lines: int) -> str:
    """The first text that fits ``lines`` lines of ``width`` columns (the last one if none does)."""
    text = ""
    for text in candidates:
        if lines_needed(text, width) <= lines:
            return text
    return text


def failing_summary(head: str, failing, width: int, lines: int, tails: tuple[str, ...] = ("",),
                    more_hint: str = "", prefix: str = "", cases: bool = True) -> str:
    """``prefix + head + the failing checks + a tail`` in at most ``lines`` lines of ``width``:
    the richest text that fits. ``tails`` are the same note, longest first, "" last if it may
    go at all (a shorter one is tried before anything else goes; "" only once the checks
    cannot be said shorter). First to go: the second check (counted in "+N more"),
    the first check's location, then its case; last of all the first check's name is
    shortened. The value and the rule of the first check always show. ``cases`` False: the
    bar names the case or scenario already, no check repeats it."""
    failing = list(failing)
    if not failing:
        return first_fitting((prefix + head + t for t in tails), width, lines)

    def text(shown: int, level: int, tail: str, name_max: int | None = None) -> str:
        # the second check never with its location: that is the first check's room
        parts = [short(c, where=cases and max(level, i) < 2, location=max(level, i) < 1, name_max=name_max)
                 for i, c in enumerate(failing[:shown])]
        rest = len(failing) - shown
        more = f"; +{rest} more{more_hint}" if rest else ""
        return prefix + head + "; ".join(parts) + more + tail

    def candidates():
        variants = ([(2, 0)] if len(failing) > 1 else []) + [(1, 0), (1, 1), (1, 2)]
        said = [t for t in tails if t]
        for shown, level in variants:  # the note (said shorter if need be) before anything of the checks
            for tail in said:
                yield text(shown, level, tail)
        if "" in tails:  # then without the note, if it may go
            for shown, level in variants:
                yield text(shown, level, "")
        for name_max in range(len(failing[0].name) - 4, 7, -4):
            yield text(1, 2, tails[-1], name_max)

    return first_fitting(candidates(), width, lines)


def value_rule_cell(c) -> Text:
    """The value over the rule, right-aligned: numbers line up down the column."""
    return Text(f"{value_text(c)}\n{split_rule(c.rule, c.unit)[0]}", justify="right")


def value_rule_width(checks) -> int:
    return max([len(value_text(c)) for c in checks] + [len(split_rule(c.rule, c.unit)[0]) for c in checks] + [5])


def name_cell(name: str, detail: str, style: str = "", detail_style: str = "dim") -> Text:
    """The check's name over where it belongs (dim): two lines, as the value over the rule
    beside it (one line when both fit would save no row, and the names would not line up)."""
    if not detail:
        return Text(name, style=style)
    return Text.assemble((name, style), "\n", (detail, detail_style))


def rest_width(table_width: int, fixed: Iterable[int]) -> int:
    """The columns left for the last column of a DataTable whose other columns are ``fixed``
    wide, with every column's padding and the vertical scrollbar kept free."""
    fixed = list(fixed)
    return max(table_width - SCROLLBAR - sum(fixed) - 2 * PAD * (len(fixed) + 1), 12)
