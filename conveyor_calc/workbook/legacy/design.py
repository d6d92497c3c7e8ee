"""From the fields found to the design mapping: the tables the sheet lacks derived from what it
has (a straight profile from length and lift, pulleys from their diameters, drives from motor
count and power), every assumption said; then what is still missing and whether the result
is a valid design."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ...model.build import design_from_dict
from ...model.errors import DesignError
from ..layout import BLOCK_BY_PATH
from ..legacy_fields import TARGETS
from .conversion import Conversion, Found


def derive(conv: Conversion, default_name: str | None, stem: str) -> None:
    """The design mapping (``conv.mapping``, display units as the TOML format) from the fields found:
    the profile and pulleys from their tables or from length, lift and pulley diameters, the drives
    from motor count and power, the take-up, and each assumption made said in ``conv.warnings``.
    The conveyor's name, when the sheet has none: ``default_name`` (its table row), else ``stem``."""
    f = conv.found
    m: dict[str, Any] = {}

    def put(path: str, value: Any) -> None:
        section, key = path.rsplit(".", 1)
        cur = m
        for part in section.split("."):
            cur = cur.setdefault(part, {})
        cur[key] = value

    for path, item in f.items():
        if path.startswith("legacy.") or path in ("profile", "pulleys"):
            continue
        put(path, item.value)
    get = lambda p: f[p].value if p in f else None  # noqa: E731

    if "conveyor" not in m or "name" not in m.get("conveyor", {}):
        name = default_name or stem
        put("conveyor.name", name)
        f["conveyor.name"] = Found("conveyor.name", name, "", name, "table row" if default_name else
                                   "file name", "", "default")
        conv.warnings.append(f"no conveyor name found; used {'its row' if default_name else 'the file name'} "
                             f"{name!r}")

    # profile
    if "profile" in f:
        m["profile"] = f["profile"].value
    elif get("legacy.length_m") is not None:
        lift = get("legacy.lift_m")
        if lift is None:
            conv.warnings.append("no lift found: the profile is level (lift 0)")
            lift = 0.0
        m["profile"] = [{"chainage_m": 0.0, "elevation_m": 0.0, "name": "tail"},
                        {"chainage_m": float(get("legacy.length_m")), "elevation_m": float(lift), "name": "head"}]
        conv.warnings.append("profile: a straight line from the length and lift (the sheet has no profile "
                             "table); enter the real profile on the Profile sheet")
        f["profile"] = Found("profile", m["profile"], "m", "from length and lift",
                             f["legacy.length_m"].source, f["legacy.length_m"].label, "derived")
    # pulleys
    pulleys: list[dict[str, Any]]
    if "pulleys" in f:
        pulleys = [dict(p) for p in f["pulleys"].value]
    else:
        pulleys = []
        dd = get("legacy.drive_pulley_diameter_mm")
        if dd is not None:
            pulleys.append({"name": "drive", "role": "drive", "diameter_mm": dd,
                            "wrap_deg": get("legacy.drive_wrap_deg")})
        td = get("legacy.takeup_pulley_diameter_mm")
        if td is not None:
            pulleys.append({"name": "take-up", "role": "takeup", "diameter_mm": td, "wrap_deg": 180.0})
        tl = get("legacy.tail_pulley_diameter_mm")
        if tl is not None:
            pulleys.append({"name": "tail", "role": "tail", "diameter_mm": tl, "wrap_deg": 180.0})
        if pulleys:
            conv.warnings.append("pulleys: derived from the pulley diameters (drive at the head, take-up behind "
                                 "it, tail); take-up and tail wrap assumed 180°")
            f["pulleys"] = Found("pulleys", pulleys, "mm", f"{len(pulleys)} pulleys", "", "", "derived")
    if pulleys:
        order = {"drive": 0, "head": 0, "snub": 1, "bend": 2, "takeup": 3, "tail": 9}
        tails = [p for p in pulleys if p["role"] == "tail"]
        if not tails:
            conv.warnings.append("no tail pulley in the sheet; the last pulley is taken as the tail")
        pulleys = sorted(pulleys, key=lambda p: order.get(p["role"], 5)) if tails else pulleys
        if not any(p["role"] == "drive" for p in pulleys):
            pulleys[0]["role"] = "drive"
            conv.warnings.append(f"no drive pulley named; {pulleys[0]['name']!r} (the first) is taken as the drive")
        for p in pulleys:
            if p.get("wrap_deg") is None:
                if p["role"] == "drive":
                    conv.missing.append(f"pulleys ({p['name']}): wrap angle")
                else:
                    p["wrap_deg"] = 180.0
                    conv.warnings.append(f"pulley {p['name']!r}: wrap angle assumed 180°")
            p.pop("_where", None)
        m["pulleys"] = [{k: v for k, v in p.items() if v is not None} for p in pulleys]
    # drives
    drive_pulleys = [p["name"] for p in pulleys if p["role"] == "drive"]
    count = get("legacy.drive_count")
    power = get("legacy.motor_power_kW")
    installed = get("legacy.installed_power_kW")
    if count is None and power is not None and installed is not None and power > 0:
        ratio = installed / power
        if abs(ratio - round(ratio)) < 1e-6:
            count = int(round(ratio))
    if count is None and (power is not None or installed is not None):
        count = 1
        conv.warnings.append("number of drive motors not found: 1 assumed")
    if power is None and installed is not None and count:
        power = installed / count
    if drive_pulleys and count and power:
        per = [count // len(drive_pulleys)] * len(drive_pulleys)
        if count % len(drive_pulleys):
            per = [count] + [0] * (len(drive_pulleys) - 1)
            conv.warnings.append(f"{count} motors do not share evenly over {len(drive_pulleys)} drive pulleys: "
                                 f"all on {drive_pulleys[0]!r}")
        drives = []
        for name, n in zip(drive_pulleys, per):
            if n == 0:
                continue
            d = {"name": f"drive {name}" if len(drive_pulleys) > 1 else "drive", "pulley": name, "count": n,
                 "motor_power_kW": power}
            if get("legacy.drive_efficiency") is not None:
                d["efficiency"] = get("legacy.drive_efficiency")
            if get("legacy.drive_friction") is not None:
                d["lagging_friction"] = get("legacy.drive_friction")
            if get("legacy.motor_speed_rpm") is not None:
                d["motor_speed_rpm"] = get("legacy.motor_speed_rpm")
            drives.append(d)
        m["drives"] = drives
    # take-up: on the take-up pulley, else the tail
    tk = m.setdefault("takeup", {})
    if "pulley" not in tk and pulleys:
        tup = next((p["name"] for p in pulleys if p["role"] == "takeup"), None)
        if tup is None:
            tup = next((p["name"] for p in pulleys if p["role"] == "tail"), pulleys[-1]["name"])
            conv.warnings.append(f"no take-up pulley in the sheet; the take-up is put on {tup!r}")
        tk["pulley"] = tup
    if "type" not in tk:
        if "mass_kg" in tk:
            tk["type"] = "gravity"
            conv.warnings.append("take-up type not found; gravity assumed (a counterweight is given)")
    if tk.get("type") and tk.get("type") != "gravity" and "mass_kg" in tk:
        conv.warnings.append(f"counterweight given for a {tk['type']} take-up: dropped")
        tk.pop("mass_kg")
    m.setdefault("standard", {})
    # the return idlers' trough angle: flat when not given
    ret = m.get("idlers", {}).get("return")
    if isinstance(ret, dict) and "trough_angle_deg" not in ret and ret:
        ret["trough_angle_deg"] = 0.0
        conv.warnings.append("return idler trough angle not given: flat (0°) assumed")
        f["idlers.return.trough_angle_deg"] = Found("idlers.return.trough_angle_deg", 0.0, "°", "", "", "",
                                                    "assumed")
    if isinstance(ret, dict) and "rolls" not in ret and ret:
        ret["rolls"] = 1 if not ret.get("trough_angle_deg") else 2
        conv.warnings.append(f"return rolls per set not given: {ret['rolls']} assumed from the trough angle")
        f["idlers.return.rolls"] = Found("idlers.return.rolls", ret["rolls"], "", "", "", "", "assumed")
    conv.mapping = m


def assess(conv: Conversion, path: Path) -> Conversion:
    """What is still missing (``conv.missing``), and whether the mapping is a valid design
    (``conv.status`` complete or incomplete, and the problems)."""
    for t in TARGETS:
        spec = t.spec
        if not t.path.startswith("legacy.") and spec.required and not has(conv.mapping, t.path):
            section = t.path.rsplit(".", 1)[0]
            if BLOCK_BY_PATH[section].required or has(conv.mapping, section):
                conv.missing.append(f"{t.path} ({spec.title})")
    for p in ("profile", "pulleys"):
        if p not in conv.found:
            conv.missing.append(f"{p} (a {p} table, or " + ("length and lift)" if p == "profile" else
                                                           "the drive and tail pulley diameters)"))
    if "drives" not in conv.mapping:
        conv.missing.append("drives (number of motors and motor power)")
    try:
        design_from_dict(conv.mapping, source=str(path))
        conv.status = "complete"
    except DesignError as exc:
        conv.status = "incomplete"
        conv.problems = [str(p) for p in exc.problems]
    return conv


def has(mapping: dict[str, Any], path: str) -> bool:
    """Whether the mapping holds a value at the dotted ``path``."""
    cur: Any = mapping
    for part in path.split("."):
        if not isinstance(cur, dict) or part not in cur or cur[part] is None:
            return False
        cur = cur[part]
    return True
