"""Results of the static design as plain data; pandas frames for every front end."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pandas is imported where a frame is built: the terminal UI's first screen
    import pandas as pd  # reads the plain columns and starts ~0.15 s sooner without it

from .capacity import Capacity
from .loop import Loop


@dataclass(frozen=True)
class Check:
    """One pass/fail design check."""

    name: str
    value: float
    limit: float
    unit: str
    passed: bool
    rule: str  # e.g. ">= 6.7", "<= 1"
    load_case: str = ""
    method: str = ""
    scenario: str = ""  # the dynamic scenario it belongs to; "" for a static check
    location: str = ""  # where on the conveyor it governs: a station name or "chainage 812 m"


@dataclass(frozen=True)
class DrivePulleyResult:
    name: str
    share: float
    force_N: float
    tight_N: float
    slack_N: float
    friction: float
    wrap_rad: float
    slip_margin: float
    force_start_N: float
    tight_start_N: float
    slack_start_N: float
    slip_margin_start: float


@dataclass(frozen=True)
class CaseResult:
    """One load case by one method: totals, per-station tensions, checks."""

    method: str
    load_case: str
    tension_N: np.ndarray  # per node, running
    tension_start_N: np.ndarray  # per node, starting
    segment_main_N: np.ndarray
    segment_main_parts_N: dict[str, np.ndarray]
    segment_secondary_N: np.ndarray
    segment_special_N: np.ndarray
    segment_lift_N: np.ndarray
    effective_tension_N: float
    effective_tension_start_N: float
    main_resistance_N: float
    main_breakdown_N: dict[str, float]
    secondary_resistance_N: float
    special_resistance_N: float
    lift_resistance_N: float
    power_at_pulley_W: float
    motor_power_W: float
    T1_N: float
    T2_N: float
    max_tension_N: float
    max_tension_start_N: float
    min_tension_N: float
    takeup_force_N: float
    takeup_force_required_N: float
    slip_margin: float
    slip_margin_start: float
    belt_safety_factor: float
    belt_safety_factor_start: float
    sag_min_tension_carry_N: float
    sag_min_tension_return_N: float
    min_tension_carry_N: float
    min_tension_return_N: float
    max_sag_ratio_carry: float
    max_sag_ratio_return: float
    equivalent_f: float
    iterations: int
    drives: tuple[DrivePulleyResult, ...]
    checks: tuple[Check, ...]
    #: per node, stopping (drives off, brakes on or coasting; see static.tension)
    tension_stop_N: np.ndarray | None = None
    #: the common acceleration of the start (from the governing method) and of the stop, m/s^2
    start_acceleration_m_s2: float = math.nan
    stop_acceleration_m_s2: float = math.nan
    #: how the secondary resistances were taken: "C", "max", "explicit" or "cema"
    secondary_basis: str = ""
    #: the explicit ISO 5048 estimate (loading point, pulleys) and the (C - 1) F_H estimate, N
    explicit_secondary_N: float = math.nan
    coefficient_secondary_N: float = math.nan
    #: the loading-point acceleration force F_bA = I_m (v - v0), always computed, N
    loading_inertia_N: float = math.nan
    #: f used by the ISO 5048 method in this case (f or f_min); nan for the other methods
    friction_factor: float = math.nan


@dataclass(frozen=True)
class StaticResult:
    """Every load case by every method, the capacity, and the loop they refer to."""

    conveyor: str
    loop: Loop
    capacity: Capacity
    cases: dict[tuple[str, str], CaseResult]
    methods: tuple[str, ...]
    load_cases: tuple[str, ...]
    secondary_coefficient: float | None
    installed_power_W: float
    speed_m_s: float
    warnings: tuple[str, ...] = field(default=())
    #: the method whose results size the design and give the verdict (``[design] governing_method``)
    governing_method: str = "iso5048"
    #: checks of the design beyond the load cases (curves, transitions, pulleys, idlers, ...)
    design_checks: tuple[Check, ...] = field(default=())

    def case(self, method: str, load_case: str) -> CaseResult:
        return self.cases[(method, load_case)]

    def governing(self, load_case: str) -> CaseResult:
        """The governing method's result for ``load_case``."""
        return self.cases[(self.governing_method, load_case)]

    @property
    def checks(self) -> list[Check]:
        return [c for case in self.cases.values() for c in case.checks]

    def to_frame(self, start: bool = False) -> pd.DataFrame:
        """One row per station: chainage, elevation, strand, and the tension (kN) per
        load case and method (columns ``"<method>/<load case>"``)."""
        import pandas as pd

        return pd.DataFrame(self.station_columns(start))

    def station_columns(self, start: bool = False) -> dict[str, list | np.ndarray]:
        """The columns of :meth:`to_frame` as plain lists and arrays, in its order."""
        nodes = self.loop.nodes
        data: dict[str, list | np.ndarray] = {
            "station": [n.name for n in nodes],
            "strand": [n.strand for n in nodes],
            "chainage_m": [n.chainage_m for n in nodes],
            "elevation_m": [n.elevation_m for n in nodes],
        }
        for (m, lc), c in self.cases.items():
            data[f"{m}/{lc}"] = (c.tension_start_N if start else c.tension_N) / 1e3
        return data

    def segments_frame(self, method: str, load_case: str) -> pd.DataFrame:
        """One row per segment: the resistances (kN) that make up the tension rise."""
        import pandas as pd

        c = self.case(method, load_case)
        segs = self.loop.segments
        nodes = self.loop.nodes
        data = {
            "from": [nodes[s.start].name for s in segs],
            "to": [nodes[s.end].name for s in segs],
            "strand": [s.strand for s in segs],
            "length_m": [s.length_m for s in segs],
            "rise_m": [s.rise_m for s in segs],
        }
        for k, v in c.segment_main_parts_N.items():
            if len(c.segment_main_parts_N) > 1:
                data[f"main_{k}_kN"] = v / 1e3
        data["main_kN"] = c.segment_main_N / 1e3
        data["secondary_kN"] = c.segment_secondary_N / 1e3
        data["special_kN"] = c.segment_special_N / 1e3
        data["lift_kN"] = c.segment_lift_N / 1e3
        return pd.DataFrame(data)

    def summary_frame(self) -> pd.DataFrame:
        """One row per (load case, method): every key result (:data:`KEY_RESULTS`) in its
        display unit, columns ``<key>_<unit>`` (``effective_tension_kN``, ``slip_margin``)."""
        import pandas as pd

        rows = []
        for (m, lc), c in self.cases.items():
            row: dict[str, object] = {"load_case": lc, "method": m}
            row.update({k.column: k.value(c) for k in KEY_RESULTS})
            rows.append(row)
        return pd.DataFrame(rows)

    def checks_frame(self) -> pd.DataFrame:
        import pandas as pd

        return pd.DataFrame([{
            "check": c.name, "load_case": c.load_case, "method": c.method, "value": c.value,
            "rule": c.rule, "unit": c.unit, "passed": c.passed} for c in self.checks])


@dataclass(frozen=True)
class KeyResult:
    """A headline number of one load case by one method, as every front end shows it.

    The value is read in SI from the :class:`CaseResult` attribute ``attr`` and shown as
    ``SI / scale`` in ``unit`` with ``digits`` decimals. ``label`` is the printed report's
    wording (the workbook), ``short`` the terminal's (the CLI and the TUI, where a column is
    narrow); ``part_of`` names the total this quantity is a part of (the terminals indent it
    under that total). ``key`` is stable: front ends choose their rows by it.
    """

    key: str
    label: str
    short: str
    attr: str
    unit: str = ""
    scale: float = 1.0
    digits: int = 2
    part_of: str = ""

    def si(self, case: CaseResult) -> float:
        return float(getattr(case, self.attr))

    def value(self, case: CaseResult) -> float:
        """The value in the display unit (NaN stays NaN)."""
        return self.si(case) / self.scale

    def text(self, case: CaseResult) -> str:
        """The value as the terminals show it: thousands separated, ``digits`` decimals,
        "-" for no value (NaN, infinity) and never "-0.0" (a round-off below the last digit).

        >>> from types import SimpleNamespace as Case
        >>> KEY["lift_resistance"].text(Case(lift_resistance_N=-1e-9))
        '0.0'
        >>> KEY["motor_power"].text(Case(motor_power_W=3_006_280.0)), KEY["slip_margin"].text(Case(slip_margin=math.inf))
        ('3,006', '-')
        """
        return fmt_number(self.value(case), self.digits)

    @property
    def number_format(self) -> str:
        """The Excel number format of the same digits: ``#,##0.0`` for 1."""
        return "#,##0" + ("." + "0" * self.digits if self.digits else "")

    @property
    def column(self) -> str:
        """The column name with the unit: ``effective_tension_kN``, ``slip_margin``."""
        return f"{self.key}_{self.unit}" if self.unit else self.key

    @property
    def relative(self) -> bool:
        """A change of a force or a power is said in percent; of a ratio as old -> new."""
        return bool(self.unit)


def fmt_number(x: float | None, digits: int) -> str:
    """``x`` with thousands separators and ``digits`` decimals; "-" for None, NaN and
    infinities; a value that rounds to zero prints without a sign.

    >>> fmt_number(-0.04, 1), fmt_number(float("nan"), 2), fmt_number(1234.56, 0)
    ('0.0', '-', '1,235')
    """
    if x is None or not math.isfinite(x):
        return "-"
    text = f"{x:,.{digits}f}"
    return text[1:] if text.startswith("-") and not text.strip("-0.,") else text


def _kN(key: str, label: str, short: str, attr: str, part_of: str = "") -> KeyResult:
    return KeyResult(key, label, short, attr, "kN", 1e3, 1, part_of)


#: the key results of a load case, in the order of the reports; every front end (the CLI,
#: the TUI, the workbook's Design Summary and Static Tensions) picks its rows from here
KEY_RESULTS: tuple[KeyResult, ...] = (
    _kN("effective_tension", "Effective tension F_U, running", "Effective tension", "effective_tension_N"),
    _kN("effective_tension_start", "Effective tension F_U, starting", "Effective tension, start",
        "effective_tension_start_N"),
    _kN("main_resistance", "Main resistance F_H", "main resistance", "main_resistance_N", "effective_tension"),
    _kN("secondary_resistance", "Secondary resistances F_N", "secondary", "secondary_resistance_N",
        "effective_tension"),
    _kN("special_resistance", "Special resistances F_S", "special", "special_resistance_N", "effective_tension"),
    _kN("lift_resistance", "Lift resistance F_St", "lift", "lift_resistance_N", "effective_tension"),
    KeyResult("power_at_pulley", "Power at the drive pulleys", "Power at pulleys", "power_at_pulley_W", "kW",
              1e3, 0),
    KeyResult("motor_power", "Motor power required", "Motor power", "motor_power_W", "kW", 1e3, 0),
    _kN("T1", "Tight side T1", "T1 tight side", "T1_N"),
    _kN("T2", "Slack side T2", "T2 slack side", "T2_N"),
    _kN("max_tension", "Largest tension, running", "Max tension", "max_tension_N"),
    _kN("max_tension_start", "Largest tension, starting", "Max tension, start", "max_tension_start_N"),
    _kN("min_tension", "Least tension", "Min tension", "min_tension_N"),
    _kN("sag_min_tension_carry", "Least tension for sag, carry", "Sag min tension, carry", "sag_min_tension_carry_N"),
    _kN("sag_min_tension_return", "Least tension for sag, return", "Sag min tension, return", "sag_min_tension_return_N"),
    _kN("takeup_force", "Take-up force", "Take-up force", "takeup_force_N"),
    KeyResult("slip_margin", "Slip margin, running", "Slip margin", "slip_margin"),
    KeyResult("slip_margin_start", "Slip margin, starting", "Slip margin, start", "slip_margin_start"),
    KeyResult("belt_safety_factor", "Belt safety factor, running", "Belt safety factor", "belt_safety_factor"),
    KeyResult("belt_safety_factor_start", "Belt safety factor, starting", "Belt safety factor, start",
              "belt_safety_factor_start"),
    KeyResult("equivalent_f", "Equivalent friction factor f", "Equivalent f", "equivalent_f", digits=4),
)
KEY: dict[str, KeyResult] = {k.key: k for k in KEY_RESULTS}


def key_results(*keys: str) -> tuple[KeyResult, ...]:
    """The key results named by ``keys``, in that order (a misspelt key is a KeyError)."""
    return tuple(KEY[k] for k in keys)


def finite(x: float) -> float | None:
    """JSON-friendly: None for infinities and NaN."""
    return float(x) if x is not None and math.isfinite(x) else None
