"""What a conversion found: each field with where it came from, and the conversion of one
conveyor as a whole (what is missing, the warnings, the design mapping, the output)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


@dataclass
class Found:
    """One field as found in the legacy sheet."""

    path: str
    value: Any  # in the template's unit
    unit: str  # the template's unit (display)
    original: str  # as written, with its unit
    source: str  # Sheet!Cell
    label: str  # the label in the sheet
    how: str  # "label 0.93", "map label", "map cell", "map value", "derived", "default"


@dataclass
class Conversion:
    """One conveyor of a legacy file, converted."""

    path: Path
    found: dict[str, Found] = field(default_factory=dict)
    missing: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)
    mapping: dict[str, Any] = field(default_factory=dict)
    status: str = ""
    output: Path | None = None
    report: Path | None = None
    error: str = ""
    tag: str | None = None  # the conveyor's tag when the file holds a table of several
    checked: list[str] = field(default_factory=list)  # problems `conveyor check` finds in the written template
    cells: dict[str, str] = field(default_factory=dict)  # field path -> template cell (Belt!B5)
