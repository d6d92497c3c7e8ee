"""The conveyor design: frozen dataclasses, SI inside, validated on construction.

Every input field is described once in the class's ``SPEC`` (see :mod:`.schema`): the key a
user writes in TOML or a workbook (with its display unit, ``width_mm``), the SI attribute
(``width_m``), range, default and help. ``__post_init__`` validates against SPEC, so a
design built in Python is checked exactly like one read from a file. Angles are stored in
radians, lengths in m, forces in N, power in W, mass flow in kg/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

from .errors import DesignError, Problem, show
from .schema import BOOL, CHOICE, INTEGER, TEXT, FieldSpec, validate_instance

G = 9.81  # m/s^2, as ISO 5048 and the project's reference notes use
DEG = math.pi / 180.0
T_H = 1000.0 / 3600.0  # t/h -> kg/s
KN = 1000.0
MM = 1e-3

BELT_TYPES = ("steel_cord", "fabric")
PULLEY_ROLES = ("drive", "tail", "takeup", "bend", "snub", "head")
TAKEUP_TYPES = ("gravity", "fixed", "winch")
LOAD_CASES = ("full", "empty", "inclines_loaded", "declines_loaded")
METHOD_NAMES = ("iso5048", "cema", "analytical")
SCENARIO_KINDS = ("start", "stop", "brake", "emergency_stop", "aborted_start", "restart", "hold", "controlled_stop")


def _spec(key, attr, unit="", to_si=1.0, **kw) -> FieldSpec:
    return FieldSpec(key=key, attr=attr, unit=unit, to_si=to_si, **kw)


@dataclass(frozen=True)
class ConveyorInfo:
    """Identification and title-block data (no physics)."""

    name: str
    description: str = ""
    project: str = ""
    revision: str = ""
    engineer: str = ""
    checker: str = ""
    date: str = ""
    client: str = ""
    approver: str = ""
    comments: str = ""

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("name", "name", kind=TEXT, required=True, label="Conveyor name", help="Tag of the conveyor, e.g. BC101"),
        _spec("description", "description", kind=TEXT, default="", help="Free text"),
        _spec("project", "project", kind=TEXT, default="", help="Project name for the title block"),
        _spec("revision", "revision", kind=TEXT, default="", help="Document revision"),
        _spec("engineer", "engineer", kind=TEXT, default="", help="Designed by"),
        _spec("checker", "checker", kind=TEXT, default="", help="Checked by"),
        _spec("date", "date", kind=TEXT, default="", help="Date of the revision"),
        _spec("client", "client", kind=TEXT, default="", help="Client for the title block"),
        _spec("approver", "approver", kind=TEXT, default="", help="Approved by"),
        _spec("comments", "comments", kind=TEXT, default="", label="Designer comments",
              help="Free text printed at the end of the Design Summary"),
    )

    def __post_init__(self):
        validate_instance(self)


@dataclass(frozen=True)
class Material:
    """Bulk material and how it is loaded."""

    name: str
    capacity_kg_s: float
    bulk_density_kg_m3: float
    surcharge_angle_rad: float | None = None
    lump_size_m: float = 0.0
    internal_friction_angle_rad: float = 35.0 * DEG
    loading_chainage_m: float | None = None
    loading_speed_m_s: float = 0.0
    belt_friction: float = 0.6
    skirt_friction: float = 0.6
    equivalent_slope_angle_rad: float | None = None

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("name", "name", kind=TEXT, required=True, label="Material"),
        _spec("capacity_t_h", "capacity_kg_s", "t/h", T_H, required=True, minimum=0, maximum=100000, label="Design capacity"),
        _spec("bulk_density_t_m3", "bulk_density_kg_m3", "t/m**3", 1000.0, required=True, minimum=0.05,
              maximum=10, label="Bulk density"),
        _spec("surcharge_angle_deg", "surcharge_angle_rad", "deg", DEG, default=None, minimum=0, maximum=45,
              label="Surcharge angle", help="ISO 5048: dynamic surcharge angle theta of the material on the moving "
              "belt (area b^2 tan theta / 6); give it or equivalent_slope_angle_deg, not both"),
        _spec("lump_size_mm", "lump_size_m", "mm", MM, default=0.0, minimum=0, maximum=2000, label="Maximum lump size"),
        _spec("internal_friction_angle_deg", "internal_friction_angle_rad", "deg", DEG, default=35.0, minimum=0,
              exclusive_min=True, maximum=60, label="Internal friction angle",
              help="Angle of internal friction of the bulk solid (material flexure, Spaans 1991)"),
        _spec("loading_chainage_m", "loading_chainage_m", "m", default=None,
              label="Loading point chainage", help="Where material lands on the carry strand; default: the tail"),
        _spec("loading_speed_m_s", "loading_speed_m_s", "m/s", default=0.0, minimum=0, maximum=15,
              label="Material speed at loading", help="Component of the material speed in belt direction, v0 (ISO 5048)"),
        _spec("belt_friction", "belt_friction", default=0.6, minimum=0.1, maximum=1.5,
              label="Material-belt friction mu1", help="ISO 5048: 0.5 to 0.7"),
        _spec("skirt_friction", "skirt_friction", default=0.6, minimum=0, maximum=1.5,
              label="Material-skirt friction mu2", help="ISO 5048: 0.5 to 0.7"),
        _spec("equivalent_slope_angle_deg", "equivalent_slope_angle_rad", "deg", DEG, default=None, minimum=0,
              exclusive_min=True, maximum=30, label="Equivalent slope angle beta",
              help="DIN 22101: equivalent slope angle beta of the material surface (area b^2 tan beta / 4, "
              "a triangle); the alternative to surcharge_angle_deg (give exactly one)"),
    )

    def __post_init__(self):
        validate_instance(self, _check_material)

    @property
    def surface_is_din(self) -> bool:
        """The material surface is given by DIN 22101's equivalent slope angle beta."""
        return self.equivalent_slope_angle_rad is not None

    @property
    def parabola_surcharge_angle_rad(self) -> float:
        """The ISO 5048 surcharge angle theta of the parabolic surface with the same area above
        the edge line: ISO b^2 tan(theta) / 6 = DIN b^2 tan(beta) / 4, so tan(theta) = 1.5
        tan(beta). Used where the models need a surface shape (load split, material flexure)."""
        if self.surcharge_angle_rad is not None:
            return self.surcharge_angle_rad
        return math.atan(1.5 * math.tan(self.equivalent_slope_angle_rad or 0.0))

    @property
    def surface_angle_rad(self) -> float:
        """The angle of the standard in use: theta (ISO 5048) or beta (DIN 22101)."""
        if self.surcharge_angle_rad is not None:
            return self.surcharge_angle_rad
        return self.equivalent_slope_angle_rad or 0.0


def _check_material(m: Material) -> list[Problem]:
    """Exactly one material-surface angle: ISO 5048's surcharge angle or DIN 22101's
    equivalent slope angle (they describe the same surface by different conventions)."""
    if m.surcharge_angle_rad is None and m.equivalent_slope_angle_rad is None:
        return [Problem("surcharge_angle_deg", "nothing",
                        "the dynamic surcharge angle theta (deg, ISO 5048), or instead "
                        "equivalent_slope_angle_deg (beta, DIN 22101)")]
    if m.surcharge_angle_rad is not None and m.equivalent_slope_angle_rad is not None:
        return [Problem("equivalent_slope_angle_deg", show(round(m.equivalent_slope_angle_rad / DEG, 6)),
                        "nothing when surcharge_angle_deg is given: the two describe the same material surface "
                        "(ISO 5048 theta or DIN 22101 beta); give exactly one")]
    return []


@dataclass(frozen=True)
class CoverRubber:
    """Viscoelastic data of the bottom-cover rubber (indentation rolling resistance).

    ``storage_modulus_Pa`` and ``loss_factor`` (tan delta) at ``reference_temperature_C``
    and the excitation frequency of rolling; an optional Prony series (generalised Maxwell)
    ``prony`` of (relaxation time s, modulus Pa) pairs with ``equilibrium_modulus_Pa``; an
    optional WLF shift (``wlf_C1``, ``wlf_C2`` about ``reference_temperature_C``).
    """

    storage_modulus_Pa: float
    loss_factor: float
    reference_temperature_C: float = 20.0
    prony: tuple[tuple[float, float], ...] = ()
    equilibrium_modulus_Pa: float | None = None
    wlf_C1: float | None = None
    wlf_C2: float | None = None

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("storage_modulus_MPa", "storage_modulus_Pa", "MPa", 1e6, required=True, minimum=0.1,
              maximum=1000, label="Cover storage modulus E'"),
        _spec("loss_factor", "loss_factor", required=True, minimum=0.001, maximum=2, label="Cover loss factor tan delta",
              help="A cover rubber loses energy: tan delta > 0 (0.05 to 0.3 typical)"),
        _spec("reference_temperature_C", "reference_temperature_C", "degC", default=20.0, minimum=-60, maximum=120,
              label="Rubber data temperature"),
        _spec("equilibrium_modulus_MPa", "equilibrium_modulus_Pa", "MPa", 1e6, default=None, minimum=0, exclusive_min=True, maximum=1000,
              label="Prony equilibrium modulus"),
        _spec("wlf_C1", "wlf_C1", default=None, minimum=0, exclusive_min=True, maximum=100, label="WLF C1"),
        _spec("wlf_C2", "wlf_C2", "K", default=None, minimum=0, exclusive_min=True, maximum=2000, label="WLF C2"),
    )

    def __post_init__(self):
        validate_instance(self, _check_prony)


def _check_prony(r: CoverRubber) -> list[Problem]:
    out = []
    for i, term in enumerate(r.prony):
        if len(term) != 2 or not all(isinstance(v, (int, float)) and v > 0 for v in term):
            out.append(Problem(f"prony[{i}]", show(term), "[relaxation_time_s > 0, modulus_MPa > 0]"))
    if r.prony and r.equilibrium_modulus_Pa is None:
        out.append(Problem("equilibrium_modulus_MPa", "nothing", "a number (MPa) when a Prony series is given"))
    if (r.wlf_C1 is None) != (r.wlf_C2 is None):
        out.append(Problem("wlf_C1", show(r.wlf_C1), "wlf_C1 and wlf_C2 given together"))
    return out


@dataclass(frozen=True)
class Belt:
    """The belt: geometry, strength, stiffness, covers, speed."""

    width_m: float
    type: str
    rating_N_m: float
    mass_kg_m: float
    modulus_N_m: float
    top_cover_m: float
    bottom_cover_m: float
    speed_m_s: float
    carcass_thickness_m: float | None = None
    pulley_factor: float | None = None
    permanent_elongation: float | None = None
    loss_factor: float = 0.1
    cover_rubber: CoverRubber | None = None
    bending_stiffness_Nm2: float = 0.0

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("width_mm", "width_m", "mm", MM, required=True, minimum=300, maximum=3200, label="Belt width B"),
        _spec("type", "type", kind=CHOICE, choices=BELT_TYPES, required=True, label="Belt type"),
        _spec("rating_kN_m", "rating_N_m", "kN/m", KN, required=True, minimum=0, exclusive_min=True, maximum=10000,
              label="Belt rating (breaking strength)", help="Nominal breaking strength per metre width, e.g. ST2500 = 2500 kN/m"),
        _spec("mass_kg_m", "mass_kg_m", "kg/m", required=True, minimum=0.5, maximum=500,
              label="Belt mass per metre", help="Mass per metre of belt length, q_B"),
        _spec("modulus_kN_m", "modulus_N_m", "kN/m", KN, required=True, minimum=100, maximum=1e6,
              label="Belt elastic modulus E", help="Tension per metre width per unit strain (E in the paper); EA = E x B"),
        _spec("top_cover_mm", "top_cover_m", "mm", MM, required=True, minimum=0, maximum=40, label="Top cover"),
        _spec("bottom_cover_mm", "bottom_cover_m", "mm", MM, required=True, minimum=0.5, maximum=40,
              label="Bottom cover"),
        _spec("speed_m_s", "speed_m_s", "m/s", required=True, minimum=0.05, maximum=15,
              label="Belt speed v"),
        _spec("carcass_mm", "carcass_thickness_m", "mm", MM, default=None, minimum=0, exclusive_min=True, maximum=40,
              label="Carcass thickness", help="Default: 6 mm steel cord, 5 mm fabric (assumed)"),
        _spec("pulley_factor", "pulley_factor", default=None, minimum=20, maximum=300,
              label="Pulley diameter factor c_Tr", help="D_min = c_Tr x carcass thickness (DIN 22101); default "
              "145 steel cord, 108 fabric (EP) (assumed)"),
        _spec("permanent_elongation_percent", "permanent_elongation", "percent", 0.01, default=None, minimum=0,
              maximum=5, label="Permanent belt elongation", help="For the take-up stroke; default 0.1 % steel cord, "
              "1.0 % fabric (assumed)"),
        _spec("loss_factor", "loss_factor", default=0.1, minimum=0, maximum=1,
              label="Belt loss factor", help="Carcass loss factor for Kelvin-Voigt damping in dynamics"),
        _spec("bending_stiffness_Nm2", "bending_stiffness_Nm2", "N*m**2", default=0.0, minimum=0, maximum=1e6,
              label="Belt bending stiffness EI", help="Longitudinal EI of the whole belt in the sag law (paper eq. 2); "
              "0 = a string (catenary sag)"),
    )

    def __post_init__(self):
        validate_instance(self, _check_belt)

    @property
    def EA_N(self) -> float:
        """Axial stiffness of the whole belt, N (E per width x width)."""
        return self.modulus_N_m * self.width_m

    @property
    def thickness_m(self) -> float:
        """Total belt thickness d: covers + carcass (default carcass by type, assumed)."""
        carcass = self.carcass_thickness_m
        if carcass is None:
            carcass = 6.0e-3 if self.type == "steel_cord" else 5.0e-3
        return self.top_cover_m + self.bottom_cover_m + carcass

    @property
    def breaking_strength_N(self) -> float:
        return self.rating_N_m * self.width_m


#: thinnest cover the indentation model takes (a cover is 0, none, or at least this)
MIN_COVER_M = 0.5e-3


def _check_belt(b: Belt) -> list[Problem]:
    if 0 < b.top_cover_m < MIN_COVER_M:
        return [Problem("top_cover_mm", show(b.top_cover_m / MM), f"0 (no top cover) or at least {MIN_COVER_M / MM:g} mm")]
    return []


@dataclass(frozen=True)
class IdlerSet:
    """An idler set (carry or return strand)."""

    spacing_m: float
    trough_angle_rad: float
    rolls: int
    roll_diameter_m: float
    rotating_mass_kg: float
    roll_length_m: float | None = None
    drag_per_roll_N: float | None = None
    bearing_bore_m: float | None = None
    seal: str = "labyrinth_lip"
    forward_tilt_rad: float = 0.0
    roll_rating_N: float | None = None
    bearing_rating_N: float | None = None
    misalignment_m: float = 0.0
    impact_factor: float = 1.0

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("spacing_m", "spacing_m", "m", required=True, minimum=0.1, maximum=20, label="Idler spacing"),
        _spec("trough_angle_deg", "trough_angle_rad", "deg", DEG, required=True, minimum=0, maximum=60, label="Trough angle"),
        _spec("rolls", "rolls", kind=INTEGER, required=True, minimum=1, maximum=3, label="Rolls per set",
              help="1 (flat), 2 (V) or 3 (troughed); 5-roll garlands are not implemented"),
        _spec("roll_diameter_mm", "roll_diameter_m", "mm", MM, required=True, minimum=50, maximum=400, label="Roll diameter"),
        _spec("rotating_mass_kg", "rotating_mass_kg", "kg", required=True, minimum=0, maximum=1000,
              label="Rotating mass per set", help="Mass of the rotating parts of all rolls of one set"),
        _spec("roll_length_mm", "roll_length_m", "mm", MM, default=None, minimum=0, exclusive_min=True, maximum=3500,
              label="Roll length", help="Default: the standard roll length for the belt width (DIN 15207)"),
        _spec("drag_per_roll_N", "drag_per_roll_N", "N", default=None, minimum=0, maximum=100,
              label="Measured drag per roll", help="Supplier's measured rotating resistance at the belt speed"),
        _spec("bearing_bore_mm", "bearing_bore_m", "mm", MM, default=None, minimum=0, exclusive_min=True, maximum=100,
              label="Bearing bore", help="Default from roll diameter (6204/6205/6305/6308)"),
        _spec("seal", "seal", kind=CHOICE, choices=("labyrinth", "lip", "labyrinth_lip"), default="labyrinth_lip",
              label="Seal type"),
        _spec("forward_tilt_deg", "forward_tilt_rad", "deg", DEG, default=0.0, minimum=0, maximum=5,
              label="Wing roll forward tilt", help="Special resistance of tilted idlers (ISO 5048)"),
        _spec("roll_rating_kN", "roll_rating_N", "kN", KN, default=None, minimum=0, exclusive_min=True, maximum=200,
              label="Roll load rating", help="Allowed load per roll (supplier; or a CEMA set rating x 0.7 for the "
              "centre roll); default: the load for L10 = 30,000 h at 500 r/min of the roll's bearings (CEMA basis)"),
        _spec("bearing_rating_kN", "bearing_rating_N", "kN", KN, default=None, minimum=0, exclusive_min=True,
              maximum=500, label="Bearing dynamic rating C", help="Basic dynamic load rating of one roll bearing "
              "(ISO 281); default by bore: 6205 14.8, 6305 23.4, 6308 42.3 kN"),
        _spec("misalignment_mm", "misalignment_m", "mm", MM, default=0.0, minimum=0, maximum=50,
              label="Idler misalignment", help="Height of a set above its neighbours (CEMA IML = 2 T D / a)"),
        _spec("impact_factor", "impact_factor", default=1.0, minimum=1, maximum=3,
              label="Lump/impact factor", help="Factor on the material load per roll for lumps and impact"),
    )

    def __post_init__(self):
        validate_instance(self, _check_idlers)

    @property
    def rotating_mass_per_m_kg_m(self) -> float:
        """q_RO / q_RU of ISO 5048: rotating mass per metre of strand."""
        return self.rotating_mass_kg / self.spacing_m


#: least trough angle of a 2- or 3-roll set; a flat set is ``rolls = 1``
MIN_TROUGH_ANGLE_DEG = 5.0


def _check_idlers(i: IdlerSet) -> list[Problem]:
    if i.rolls > 1 and i.trough_angle_rad < MIN_TROUGH_ANGLE_DEG * DEG - 1e-12:
        return [Problem("trough_angle_deg", f"{show(i.trough_angle_rad / DEG)} with {i.rolls} rolls",
                        f"a trough angle of at least {MIN_TROUGH_ANGLE_DEG:g} deg for a {i.rolls}-roll set, or "
                        "rolls = 1 for a flat set (the cross-section and indentation of a flat belt)")]
    return []


@dataclass(frozen=True)
class ProfilePoint:
    """A point of the strand's route: horizontal chainage from the tail and elevation."""

    chainage_m: float
    elevation_m: float
    name: str = ""
    radius_m: float | None = None

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("chainage_m", "chainage_m", "m", required=True, minimum=-100000, maximum=100000, label="Chainage",
              help="Horizontal distance from the tail"),
        _spec("elevation_m", "elevation_m", "m", required=True, minimum=-10000, maximum=10000, label="Elevation"),
        _spec("name", "name", kind=TEXT, default="", label="Point name"),
        _spec("radius_m", "radius_m", "m", default=None, minimum=0, exclusive_min=True, label="Vertical curve radius",
              help="Radius of the vertical curve at this change of grade; none: a kink (checked as a curve over one idler pitch; the check gives the radius needed)"),
    )

    def __post_init__(self):
        validate_instance(self)


@dataclass(frozen=True)
class Pulley:
    """A pulley. Pulleys are listed in belt-travel order from the head (end of the carry
    strand) round the return to the tail; ``chainage_m`` places it on the return strand."""

    name: str
    role: str
    diameter_m: float
    wrap_rad: float
    chainage_m: float | None = None
    shaft_diameter_m: float | None = None
    mass_kg: float | None = None
    inertia_kg_m2: float | None = None
    group: str | None = None
    transition_m: float | None = None
    lift_m: float = 0.0

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("name", "name", kind=TEXT, required=True, label="Pulley name"),
        _spec("role", "role", kind=CHOICE, choices=PULLEY_ROLES, required=True, label="Role"),
        _spec("diameter_mm", "diameter_m", "mm", MM, required=True, minimum=100, maximum=3000, label="Diameter"),
        _spec("wrap_deg", "wrap_rad", "deg", DEG, required=True, minimum=0, maximum=270, label="Wrap angle"),
        _spec("chainage_m", "chainage_m", "m", default=None, label="Chainage",
              help="Default: head for every pulley but the last (the tail)"),
        _spec("shaft_diameter_mm", "shaft_diameter_m", "mm", MM, default=None, minimum=0, exclusive_min=True, maximum=1000,
              label="Shaft diameter at bearings d0", help="Default: D / 4 (assumed)"),
        _spec("mass_kg", "mass_kg", "kg", default=None, minimum=0, maximum=200000, label="Pulley mass",
              help="Default: estimated from diameter and belt width (assumed)"),
        _spec("inertia_kg_m2", "inertia_kg_m2", "kg*m**2", default=None, minimum=0, maximum=1e6, label="Pulley inertia",
              help="Default: thin shell, m D^2 / 4 x 0.8 (assumed)"),
        _spec("group", "group", kind=CHOICE, choices=("A", "B", "C"), default=None, label="Pulley group",
              help="DIN 22101: A high tension (drives), B low tension, C deflection (wrap <= 30 deg); default by role"),
        _spec("transition_m", "transition_m", "m", default=None, minimum=0, exclusive_min=True, maximum=100,
              label="Troughing transition", help="Head/tail: distance from the pulley to the first fully troughed idler"),
        _spec("lift_mm", "lift_m", "mm", MM, default=0.0, minimum=0, maximum=500, label="Pulley lift",
              help="Head/tail: pulley top above the centre-roll top in the transition"),
    )

    def __post_init__(self):
        validate_instance(self)

    @property
    def bearing_diameter_m(self) -> float:
        return self.shaft_diameter_m if self.shaft_diameter_m is not None else self.diameter_m / 4.0


@dataclass(frozen=True)
class Drive:
    """Motor(s) on one drive pulley."""

    name: str
    pulley: str
    count: int
    motor_power_W: float
    efficiency: float
    lagging_friction: float
    motor_speed_rpm: float = 1490.0
    motor_inertia_kg_m2: float | None = None
    flywheel_inertia_kg_m2: float = 0.0
    control: str = "vfd"
    torque_limit: float = 1.5
    breakdown_torque: float = 2.5
    holdback_torque_Nm: float | None = None
    delay_s: float = 0.0
    holdback: bool = False
    locked_rotor_torque: float = 1.8
    pull_up_torque: float = 1.5
    coupling_slip: float = 0.03

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("name", "name", kind=TEXT, required=True, label="Drive name"),
        _spec("pulley", "pulley", kind=TEXT, required=True, label="Drive pulley", help="Name of a pulley in [[pulleys]]"),
        _spec("holdback_torque_kNm", "holdback_torque_Nm", "kN*m", KN, default=None, minimum=0, exclusive_min=True,
              label="Holdback torque", help="Rated torque of this drive's holdback(s) together, at the pulley shaft"),
        _spec("count", "count", kind=INTEGER, required=True, minimum=1, maximum=8, label="Number of motors"),
        _spec("motor_power_kW", "motor_power_W", "kW", KN, required=True, minimum=0.1, maximum=20000,
              label="Motor power (each)"),
        _spec("efficiency", "efficiency", required=True, minimum=0.3, maximum=1,
              label="Drive efficiency", help="Gearbox and coupling, motor shaft to pulley"),
        _spec("lagging_friction", "lagging_friction", required=True, minimum=0.05, maximum=1,
              label="Pulley-belt friction mu", help="DIN 22101: 0.35 lagged dry ... 0.25 wet"),
        _spec("motor_speed_rpm", "motor_speed_rpm", "rpm", default=1490.0, minimum=100, maximum=4000,
              label="Motor rated speed"),
        _spec("motor_inertia_kg_m2", "motor_inertia_kg_m2", "kg*m**2", default=None, minimum=0, maximum=1e5,
              label="Motor + coupling inertia", help="At the motor shaft; default estimated from power (assumed)"),
        _spec("flywheel_inertia_kg_m2", "flywheel_inertia_kg_m2", "kg*m**2", default=0.0, minimum=0, maximum=1e5,
              label="Flywheel inertia", help="At the motor (high-speed) shaft"),
        _spec("control", "control", kind=CHOICE, choices=("vfd", "dol", "fluid_coupling"), default="vfd",
              label="Starting control", help="vfd: speed ramp with torque limit; dol: direct-on-line induction "
              "motor curve; fluid_coupling: motor at speed, torque through a hydrodynamic coupling"),
        _spec("torque_limit", "torque_limit", default=1.5, minimum=0, exclusive_min=True, maximum=4,
              label="Torque limit", help="Multiple of rated motor torque (VFD); the stall torque of a fluid coupling"),
        _spec("breakdown_torque", "breakdown_torque", default=2.5, minimum=1, maximum=4,
              label="Breakdown torque", help="Multiple of rated torque (DOL motor curve)"),
        _spec("delay_s", "delay_s", "s", default=0.0, minimum=0, maximum=3600, label="Start delay", help="Delay of this drive after the start command"),
        _spec("holdback", "holdback", kind=BOOL, default=False, label="Holdback", help="Prevents reverse running"),
        _spec("locked_rotor_torque", "locked_rotor_torque", default=1.8, minimum=0.3, maximum=4,
              label="Locked-rotor torque", help="Multiple of rated torque at standstill (DOL motor curve); "
              "default 1.8 ASSUMED, typical of a 4-pole cage motor (IEC 60034-12 design N)"),
        _spec("pull_up_torque", "pull_up_torque", default=1.5, minimum=0.3, maximum=4,
              label="Pull-up torque", help="Least torque between standstill and breakdown, multiple of rated "
              "(DOL motor curve); default 1.5 ASSUMED; at most the locked-rotor and breakdown torque"),
        _spec("coupling_slip", "coupling_slip", default=0.03, minimum=0.005, maximum=0.2,
              label="Fluid coupling slip at rated torque", help="Default 3 % ASSUMED (fill-controlled couplings 2-4 %)"),
    )

    def __post_init__(self):
        validate_instance(self, _check_drive)

    @property
    def installed_power_W(self) -> float:
        return self.count * self.motor_power_W


def _check_drive(d: Drive) -> list[Problem]:
    if d.pull_up_torque > min(d.locked_rotor_torque, d.breakdown_torque):
        return [Problem("pull_up_torque", show(d.pull_up_torque),
                        f"at most the locked-rotor ({d.locked_rotor_torque:g}) and breakdown ({d.breakdown_torque:g}) torque")]
    return []


@dataclass(frozen=True)
class Brake:
    """Brake(s) on a pulley, normally on the high-speed (motor) shaft."""

    name: str
    pulley: str
    torque_Nm: float
    count: int = 1
    delay_s: float = 0.0
    ramp_s: float = 0.5
    on_high_speed_shaft: bool = True

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("name", "name", kind=TEXT, required=True, label="Brake name"),
        _spec("pulley", "pulley", kind=TEXT, required=True, label="Pulley braked"),
        _spec("count", "count", kind=INTEGER, default=1, minimum=1, maximum=8, label="Number of brakes"),
        _spec("torque_kNm", "torque_Nm", "kN*m", KN, required=True, minimum=0, exclusive_min=True, maximum=10000, label="Brake torque (each)"),
        _spec("delay_s", "delay_s", "s", default=0.0, minimum=0, maximum=3600, label="Brake delay"),
        _spec("ramp_s", "ramp_s", "s", default=0.5, minimum=0, maximum=3600, label="Brake torque ramp"),
        _spec("high_speed_shaft", "on_high_speed_shaft", kind=BOOL, default=True, label="On high-speed shaft",
              help="Torque acts through the gear ratio"),
    )

    def __post_init__(self):
        validate_instance(self)


@dataclass(frozen=True)
class TakeUp:
    """Take-up. ``force_N`` is the total force on the take-up pulley (both strands)."""

    type: str
    pulley: str
    force_N: float | None = None
    mass_kg: float | None = None
    reeving: float = 1.0
    carriage_mass_kg: float = 0.0
    travel_m: float | None = None
    winch_speed_m_s: float = 0.1
    hold_when_braking: bool = True
    carriage_friction_N: float = 0.0
    start_position_m: float | None = None
    size_for_stopping: bool = True

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("type", "type", kind=CHOICE, choices=TAKEUP_TYPES, required=True, label="Take-up type"),
        _spec("pulley", "pulley", kind=TEXT, required=True, label="Take-up pulley"),
        _spec("force_kN", "force_N", "kN", KN, default=None, minimum=0, exclusive_min=True, maximum=20000, label="Take-up force",
              help="Total force on the take-up pulley; leave empty to size it"),
        _spec("mass_kg", "mass_kg", "kg", default=None, minimum=0, exclusive_min=True, maximum=2e6, label="Counterweight mass",
              help="Gravity take-up: force = mass x g x reeving"),
        _spec("reeving", "reeving", default=1.0, minimum=0.1, maximum=10, label="Reeving ratio"),
        _spec("carriage_mass_kg", "carriage_mass_kg", "kg", default=0.0, minimum=0, maximum=1e6, label="Carriage mass"),
        _spec("travel_m", "travel_m", "m", default=None, minimum=0, exclusive_min=True, maximum=1000, label="Available travel"),
        _spec("winch_speed_m_s", "winch_speed_m_s", "m/s", default=0.1, minimum=0, exclusive_min=True, maximum=10,
              label="Winch speed limit"),
        _spec("hold_when_braking", "hold_when_braking", kind=BOOL, default=True, label="Winch holds during braking"),
        _spec("carriage_friction_kN", "carriage_friction_N", "kN", KN, default=0.0, minimum=0,
              label="Carriage friction", help="Coulomb friction of the take-up carriage on its rails (dynamics)"),
        _spec("start_position_m", "start_position_m", "m", default=None, minimum=0,
              label="Carriage start position", help="Carriage position at the start of a scenario, from the end "
              "of travel with the shortest belt path; default: mid-travel (ASSUMED). Needs travel_m"),
        _spec("size_for_stopping", "size_for_stopping", kind=BOOL, default=True, label="Size for stopping",
              help="A sized take-up (no force given) also meets the sag limit in the stopping state with the "
              "brakes' full torque, as DIN 22101 asks for every operating state; false: running and starting "
              "only (the stop is then checked, not sized for)"),
    )

    def __post_init__(self):
        validate_instance(self, _check_takeup)

    @property
    def given_force_N(self) -> float | None:
        if self.force_N is not None:
            return self.force_N
        if self.mass_kg is not None:
            return self.mass_kg * G * self.reeving
        return None


def _check_takeup(t: TakeUp) -> list[Problem]:
    if t.force_N is not None and t.mass_kg is not None:
        return [Problem("mass_kg", show(t.mass_kg), "either force_kN or mass_kg, not both")]
    if t.start_position_m is not None and (t.travel_m is None or t.start_position_m > t.travel_m):
        return [Problem("start_position_m", show(t.start_position_m), "a position within travel_m (m)")]
    if t.mass_kg is not None and t.type != "gravity":
        return [Problem("mass_kg", show(t.mass_kg), "a counterweight mass only for a gravity take-up")]
    return []


@dataclass(frozen=True)
class SecondaryInputs:
    """Inputs for the explicit secondary resistances (ISO 5048 / DIN 22101), TOML table
    ``[standard.secondary]``. Its presence selects the explicit method instead of C.

    Skirt boards beyond the acceleration zone and belt cleaners are reported as *special*
    resistances, as ISO 5048 classes them; with the coefficient method give such forces as
    ``[[special]]`` entries.
    """

    loading_point: bool = True
    pulleys: bool = True
    skirt_length_m: float = 0.0
    skirt_width_m: float | None = None
    cleaners: int = 0
    cleaner_pressure_Pa: float = 6.0e4
    cleaner_contact_m: float = 0.01
    cleaner_friction: float = 0.6

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("loading_point", "loading_point", kind=BOOL, default=True, label="Loading point resistances",
              help="Inertia and acceleration-zone friction at the loading point (explicit method)"),
        _spec("pulleys", "pulleys", kind=BOOL, default=True, label="Pulley resistances",
              help="Wrap and bearing resistance of every pulley but the drives (explicit method)"),
        _spec("skirt_length_m", "skirt_length_m", "m", default=0.0, minimum=0, maximum=1000, label="Skirt board length"),
        _spec("skirt_width_mm", "skirt_width_m", "mm", MM, default=None, minimum=50, maximum=3200,
              label="Width between skirt boards b1", help="Default: 2/3 of the belt width (assumed)"),
        _spec("cleaners", "cleaners", kind=INTEGER, default=0, minimum=0, maximum=10, label="Belt cleaners"),
        _spec("cleaner_pressure_kPa", "cleaner_pressure_Pa", "kPa", KN, default=60.0, minimum=0, maximum=200,
              label="Cleaner pressure p", help="ISO 5048: 30 to 100 kPa"),
        _spec("cleaner_contact_mm", "cleaner_contact_m", "mm", MM, default=10.0, minimum=0, maximum=100,
              label="Cleaner contact depth", help="Contact area A = contact depth x belt width"),
        _spec("cleaner_friction", "cleaner_friction", default=0.6, minimum=0, maximum=1.5, label="Cleaner friction mu3"),
    )

    def __post_init__(self):
        validate_instance(self)


@dataclass(frozen=True)
class SpecialResistance:
    """A concentrated special resistance (plough, tripper, ...) at a chainage on a strand."""

    name: str
    force_N: float
    chainage_m: float
    strand: str = "carry"

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("name", "name", kind=TEXT, required=True),
        _spec("force_kN", "force_N", "kN", KN, required=True, minimum=0, maximum=10000, label="Force"),
        _spec("chainage_m", "chainage_m", "m", required=True, label="Chainage"),
        _spec("strand", "strand", kind=CHOICE, choices=("carry", "return"), default="carry"),
    )

    def __post_init__(self):
        validate_instance(self)


@dataclass(frozen=True)
class StandardMethod:
    """The standard (f-factor) method: ISO 5048 / DIN 22101.

    Secondary resistances: either by coefficient ``C`` (given, or from the length table
    when ``C`` is None), or, when ``secondary`` holds the inputs (TOML table
    ``[standard.secondary]``), each calculated explicitly.
    """

    f: float
    method: str = "iso5048"
    C: float | None = None
    secondary: SecondaryInputs | None = None
    special: tuple[SpecialResistance, ...] = ()
    cema_ky: float | None = None
    cema_kt: float | None = None
    cema_ai_lbf: float | None = None
    f_min: float | None = None
    secondary_rule: str = "C"

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("method", "method", kind=CHOICE, choices=("iso5048",), default="iso5048", label="Standard"),
        _spec("f", "f", required=True, minimum=0.005, maximum=0.1, label="Artificial friction factor f",
              help="ISO 5048: 0.02 normal; 0.016-0.025 typical"),
        _spec("C", "C", default=None, minimum=1, maximum=10, label="Secondary resistance coefficient C",
              help="Leave empty for the length table (ISO 5048)"),
        _spec("cema_ky", "cema_ky", default=None, minimum=0, exclusive_min=True, maximum=0.1, label="CEMA Ky",
              help="Belt and load flexure factor read from CEMA Table 6-2; required for the CEMA method (the "
              "table is not bundled: no citable public table was found)"),
        _spec("cema_kt", "cema_kt", default=None, minimum=0.5, maximum=3, label="CEMA Kt",
              help="Temperature factor; default 1.0 from 15.6 to 50 degC, give it below (CEMA Fig. 6-1)"),
        _spec("cema_ai_lbf", "cema_ai_lbf", "lbf", default=None, minimum=0, maximum=1000, label="CEMA Ai",
              help="Idler roll resistance per carrying set; default by roll diameter"),
        _spec("f_min", "f_min", default=None, minimum=0.005, maximum=0.1, label="Low friction factor f_min",
              help="ISO 5048 method: f for the load cases where low drag governs (declines loaded, "
              "regenerative and braking cases, holdback), as DIN 22101 and practice (about 0.012); "
              "default: f for every case, with a warning on regenerative designs"),
        _spec("secondary_rule", "secondary_rule", kind=CHOICE, choices=("C", "max"), default="C",
              label="Secondary resistances by C",
              help="Without [standard.secondary]: 'C' takes (C - 1) F_H and warns when the explicit ISO 5048 "
              "loading-point and pulley terms are larger; 'max' takes the larger of the two"),
    )

    def __post_init__(self):
        validate_instance(self, _check_standard)

    @property
    def explicit(self) -> bool:
        return self.secondary is not None


def _check_standard(s: StandardMethod) -> list[Problem]:
    if s.C is not None and s.secondary is not None:
        return [Problem("C", show(s.C), "either C or a [standard.secondary] table, not both")]
    if s.f_min is not None and s.f_min > s.f:
        return [Problem("f_min", show(s.f_min), f"a value <= f = {s.f:g}: f_min is the low friction factor of "
                        "the cases where low drag governs")]
    return []


@dataclass(frozen=True)
class DesignCriteria:
    """What the design must meet: sag, starting factor, belt safety factors; the ambient."""

    sag_limit: float
    start_up_factor: float
    belt_safety_factor_required: float
    sag_limit_return: float | None = None
    ambient_temperature_C: float = 20.0
    start_safety_factor_required: float | None = None
    governing_method: str = "iso5048"
    edge_tension_limit: float = 1.3
    idler_life_required_h: float = 30000.0
    stopping_distance_m: float | None = None

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("sag_limit_percent", "sag_limit", "percent", 0.01, required=True, minimum=0.1, maximum=5,
              label="Sag limit carry (h/a)adm", help="DIN 22101: 0.5 to 2 %"),
        _spec("start_up_factor", "start_up_factor", required=True, minimum=1, maximum=3, label="Start-up factor",
              help="Starting effective tension / running effective tension"),
        _spec("belt_safety_factor_required", "belt_safety_factor_required", required=True, minimum=1, maximum=20,
              label="Required belt safety factor", help="Running: steel cord 6.7, fabric 10 typical"),
        _spec("sag_limit_return_percent", "sag_limit_return", "percent", 0.01, default=None, minimum=0.1, maximum=10,
              label="Sag limit return", help="Default: as carry"),
        _spec("ambient_temperature_C", "ambient_temperature_C", "degC", default=20.0, minimum=-60, maximum=60,
              label="Ambient temperature"),
        _spec("start_safety_factor_required", "start_safety_factor_required", default=None, minimum=1, maximum=20,
              label="Required safety factor at start", help="Default: 2/3 of the running one"),
        _spec("governing_method", "governing_method", kind=CHOICE, choices=METHOD_NAMES, default="iso5048",
              label="Governing method", help="The method whose results size the take-up and drives, give the "
              "verdict and start the dynamics"),
        _spec("edge_tension_limit", "edge_tension_limit", default=1.3, minimum=1, maximum=2,
              label="Belt edge tension limit", help="Edge tension in curves and transitions / rated working tension "
              "(ISO 5293: 1.3)"),
        _spec("idler_life_required_h", "idler_life_required_h", "h", default=30000.0, minimum=1000, maximum=500000,
              label="Required idler bearing life L10", help="ISO 281 L10 at the belt speed (CEMA basis 30,000 h)"),
        _spec("stopping_distance_m", "stopping_distance_m", "m", default=None, minimum=0, exclusive_min=True,
              label="Stopping distance", help="Falling conveyors: brakes must stop the belt within it; default v x 5 s"),
    )

    def __post_init__(self):
        validate_instance(self)

    @property
    def sag_limit_return_ratio(self) -> float:
        return self.sag_limit_return if self.sag_limit_return is not None else self.sag_limit


@dataclass(frozen=True)
class DynamicsSettings:
    """Discretisation and output of the dynamic FEM."""

    element_length_m: float = 5.0
    output_interval_s: float = 0.05
    damping_frequency_Hz: float | None = None
    breakaway_factor: float = 1.0
    load_sharing: str = "speed"

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("element_length_m", "element_length_m", "m", default=5.0, minimum=0.5, maximum=100, label="Element length"),
        _spec("output_interval_s", "output_interval_s", "s", default=0.05, minimum=0.001, maximum=5,
              label="Output interval"),
        _spec("damping_frequency_Hz", "damping_frequency_Hz", "Hz", default=None, minimum=0.001, maximum=100,
              label="Damping reference frequency", help="Frequency at which the belt loss factor holds (Kelvin-Voigt); "
              "default: the loop's lowest natural frequency with drives and take-up held"),
        _spec("breakaway_factor", "breakaway_factor", default=1.0, minimum=0.5, maximum=3,
              label="Breakaway factor", help="Drag that holds a belt at rest / drag at the design speed; "
              "1 = the running drag holds it"),
        _spec("load_sharing", "load_sharing", kind=CHOICE, choices=("speed", "master_slave"), default="speed",
              label="Load sharing of VFD drives", help="speed: every drive pulley runs its own speed loop; "
              "master_slave: the first drive's speed loop sets the torque, the others follow it by rating"),
    )

    def __post_init__(self):
        validate_instance(self)


@dataclass(frozen=True)
class Scenario:
    """A transient event to simulate."""

    name: str
    kind: str
    load: str = "full"
    duration_s: float = 60.0
    ramp_s: float | None = None
    s_curve: bool = True
    trip_at_s: float | None = None
    restart_at_s: float | None = None

    SPEC: ClassVar[tuple[FieldSpec, ...]] = (
        _spec("name", "name", kind=TEXT, required=True),
        _spec("kind", "kind", kind=CHOICE, choices=SCENARIO_KINDS, required=True),
        _spec("load", "load", kind=CHOICE, choices=LOAD_CASES, default="full"),
        _spec("duration_s", "duration_s", "s", default=60.0, minimum=1, maximum=3600, label="Duration"),
        _spec("ramp_s", "ramp_s", "s", default=None, minimum=0, exclusive_min=True, maximum=3600, label="Speed ramp time"),
        _spec("s_curve", "s_curve", kind=BOOL, default=True, label="S-curve ramp"),
        _spec("trip_at_s", "trip_at_s", "s", default=None, minimum=0, maximum=3600, label="Trip time (aborted start)"),
        _spec("restart_at_s", "restart_at_s", "s", default=None, minimum=0, maximum=3600, label="Restart time"),
    )

    def __post_init__(self):
        validate_instance(self)


@dataclass(frozen=True)
class Design:
    """A complete conveyor design. Cross-references are checked on construction."""

    conveyor: ConveyorInfo
    material: Material
    belt: Belt
    carry_idlers: IdlerSet
    return_idlers: IdlerSet
    profile: tuple[ProfilePoint, ...]
    pulleys: tuple[Pulley, ...]
    drives: tuple[Drive, ...]
    takeup: TakeUp
    standard: StandardMethod
    criteria: DesignCriteria
    return_profile: tuple[ProfilePoint, ...] = ()
    brakes: tuple[Brake, ...] = ()
    scenarios: tuple[Scenario, ...] = ()
    dynamics: DynamicsSettings = field(default_factory=DynamicsSettings)

    def __post_init__(self):
        problems = _check_design(self)
        if problems:
            raise DesignError(problems)

    # -- convenience ---------------------------------------------------------------------
    @property
    def tail_chainage_m(self) -> float:
        return self.profile[0].chainage_m

    @property
    def head_chainage_m(self) -> float:
        return self.profile[-1].chainage_m

    @property
    def length_m(self) -> float:
        """Conveyor length: horizontal distance tail to head."""
        return self.head_chainage_m - self.tail_chainage_m

    @property
    def lift_m(self) -> float:
        return self.profile[-1].elevation_m - self.profile[0].elevation_m

    @property
    def material_load_kg_m(self) -> float:
        """q_G = I_m / v (ISO 5048)."""
        return self.material.capacity_kg_s / self.belt.speed_m_s

    def pulley(self, name: str) -> Pulley:
        for p in self.pulleys:
            if p.name == name:
                return p
        raise KeyError(name)

    def pulley_chainage_m(self, index: int) -> float:
        p = self.pulleys[index]
        if p.chainage_m is not None:
            return p.chainage_m
        return self.tail_chainage_m if index == len(self.pulleys) - 1 else self.head_chainage_m

    @property
    def installed_power_W(self) -> float:
        return sum(d.installed_power_W for d in self.drives)


def _check_profile(points: tuple[ProfilePoint, ...], key: str, required: bool) -> list[Problem]:
    out: list[Problem] = []
    if not points:
        if required:
            out.append(Problem(key, "no points", "at least two [[profile]] points, tail to head"))
        return out
    if len(points) < 2:
        out.append(Problem(key, "1 point", "at least two points, tail to head"))
    for i in range(1, len(points)):
        if not points[i].chainage_m > points[i - 1].chainage_m:
            out.append(Problem(f"{key}[{i}].chainage_m", f"{points[i].chainage_m:g}",
                               f"a chainage greater than the previous point's {points[i - 1].chainage_m:g} m "
                               "(points run from tail to head)"))
    return out


def _check_design(d: Design) -> list[Problem]:
    out = _check_profile(d.profile, "profile", True)
    out += _check_profile(d.return_profile, "return_profile", False)
    if out:
        return out
    if d.return_profile and (abs(d.return_profile[0].chainage_m - d.tail_chainage_m) > 1e-6
                             or abs(d.return_profile[-1].chainage_m - d.head_chainage_m) > 1e-6):
        out.append(Problem("return_profile", "a different extent",
                           f"the same first and last chainage as [[profile]] ({d.tail_chainage_m:g} m, {d.head_chainage_m:g} m)"))
    names = [p.name for p in d.pulleys]
    if len(d.pulleys) < 2:
        out.append(Problem("pulleys", f"{len(d.pulleys)} pulley(s)", "at least a head and a tail pulley"))
    for i, n in enumerate(names):
        if names.index(n) != i:
            out.append(Problem(f"pulleys[{i}].name", repr(n), "a name not used by another pulley"))
    prev = math.inf
    for i in range(len(d.pulleys)):
        c = d.pulley_chainage_m(i)
        if not (d.tail_chainage_m - 1e-9 <= c <= d.head_chainage_m + 1e-9):
            out.append(Problem(f"pulleys[{i}].chainage_m", f"{c:g}",
                               f"a chainage between tail {d.tail_chainage_m:g} m and head {d.head_chainage_m:g} m"))
        elif c > prev + 1e-9:
            out.append(Problem(f"pulleys[{i}].chainage_m", f"{c:g}",
                               f"<= {prev:g} m: pulleys are listed in belt travel order from head back to tail"))
        prev = min(prev, c)
    if not d.drives:
        out.append(Problem("drives", "no drives", "at least one [[drives]] entry"))
    for i, dr in enumerate(d.drives):
        if dr.pulley not in names:
            out.append(Problem(f"drives[{i}].pulley", repr(dr.pulley), "the name of a pulley in [[pulleys]]: " + ", ".join(map(repr, names))))
    for i, b in enumerate(d.brakes):
        if b.pulley not in names:
            out.append(Problem(f"brakes[{i}].pulley", repr(b.pulley), "the name of a pulley in [[pulleys]]: " + ", ".join(map(repr, names))))
    if d.takeup.pulley not in names:
        out.append(Problem("takeup.pulley", repr(d.takeup.pulley), "the name of a pulley in [[pulleys]]: " + ", ".join(map(repr, names))))
    drive_pulleys = {dr.pulley for dr in d.drives}
    if d.takeup.pulley in drive_pulleys:
        out.append(Problem("takeup.pulley", repr(d.takeup.pulley), "a pulley that is not a drive pulley"))
    lc = d.material.loading_chainage_m
    if lc is not None and not (d.tail_chainage_m <= lc < d.head_chainage_m):
        out.append(Problem("material.loading_chainage_m", f"{lc:g}",
                           f"a chainage from the tail {d.tail_chainage_m:g} m to before the head {d.head_chainage_m:g} m"))
    for i, s in enumerate(d.standard.special):
        if not (d.tail_chainage_m <= s.chainage_m <= d.head_chainage_m):
            out.append(Problem(f"special[{i}].chainage_m", f"{s.chainage_m:g}", "a chainage on the conveyor"))
    for i, s in enumerate(d.scenarios):
        if s.kind == "aborted_start" and s.trip_at_s is None:
            out.append(Problem(f"scenarios[{i}].trip_at_s", "nothing", "the time of the trip (s) for an aborted start"))
    out += _check_names_and_limits(d)
    return out


#: least wrap of a drive pulley: below it no design could transmit its effective tension
MIN_DRIVE_WRAP_DEG = 45.0
#: station names the dynamics reports besides the pulleys' own (``dynamics.mesh.station_nodes``)
STATION_NAMES = ("tail", "take-up")
STATION_PREFIXES = ("low point carry ", "concave carry ")


def _duplicates(items, key: str) -> list[Problem]:
    out, seen = [], {}
    for i, it in enumerate(items):
        if it.name in seen:
            out.append(Problem(f"{key}[{i}].name", repr(it.name),
                               f"a name not used by another entry of [[{key}]] ({key}[{seen[it.name]}] has it)"))
        else:
            seen[it.name] = i
    return out


def _check_names_and_limits(d: Design) -> list[Problem]:
    """Cross-field checks that keep results meaningful: names that would collide in the
    results (one entry would vanish or overwrite another), a drive pulley without wrap,
    material faster than the belt, the timing of aborted starts and restarts, a flat belt
    without surcharge."""
    out = _duplicates(d.drives, "drives") + _duplicates(d.brakes, "brakes") + _duplicates(d.scenarios, "scenarios")
    last = len(d.pulleys) - 1
    for i, p in enumerate(d.pulleys):
        if p.name == "tail" and i != last:
            out.append(Problem(f"pulleys[{i}].name", repr(p.name), "a name other than 'tail' (the dynamic results "
                               "name the last pulley's station 'tail'; only the last pulley may be called so)"))
        elif p.name == "take-up" and p.name != d.takeup.pulley:
            out.append(Problem(f"pulleys[{i}].name", repr(p.name), "a name other than 'take-up' (the dynamic results "
                               "name the take-up's station so; only the take-up pulley may be called so)"))
        elif p.name.startswith(STATION_PREFIXES):
            out.append(Problem(f"pulleys[{i}].name", repr(p.name), "a name that does not start with "
                               + " or ".join(repr(x.strip()) for x in STATION_PREFIXES) + " (station names of the profile)"))
    driven = {}
    for j, dr in enumerate(d.drives):
        driven.setdefault(dr.pulley, j)
    for i, p in enumerate(d.pulleys):
        if p.name in driven and p.wrap_rad < MIN_DRIVE_WRAP_DEG * DEG - 1e-12:
            out.append(Problem(f"pulleys[{i}].wrap_deg", show(float(f"{p.wrap_rad / DEG:.12g}")),
                               f"a wrap angle of at least {MIN_DRIVE_WRAP_DEG:g} deg on a drive pulley "
                               f"(drives[{driven[p.name]}] drives it): a pulley without wrap passes no force to the "
                               "belt (Euler-Eytelwein: T1 / T2 <= e^(mu wrap)), and drive pulleys have 160 to 240 deg"))
    v, v0 = d.belt.speed_m_s, d.material.loading_speed_m_s
    if v0 > v:
        out.append(Problem("material.loading_speed_m_s", show(v0),
                           f"at most the belt speed belt.speed_m_s = {show(v)} m/s: the speed of the material in "
                           "the belt direction as it lands, which the belt accelerates to belt speed (ISO 5048 "
                           "loading-point resistances); faster material would push the belt"))
    if d.carry_idlers.rolls == 1 and not d.material.surcharge_angle_rad > 0 and d.material.capacity_kg_s > 0:
        out.append(Problem("material.surcharge_angle_deg", "0 on a flat carry belt (idlers.carry.rolls = 1)",
                           "a surcharge angle > 0: a flat belt carries material only in its surcharge heap"))
    step = d.dynamics.output_interval_s
    for i, s in enumerate(d.scenarios):
        if s.duration_s < 2 * step:
            out.append(Problem(f"scenarios[{i}].duration_s", show(s.duration_s),
                               f"at least two output intervals (dynamics.output_interval_s = {show(step)} s)"))
            continue
        for key, when, kinds in (("trip_at_s", s.trip_at_s, ("aborted_start",)),
                                 ("restart_at_s", s.restart_at_s, ("restart",))):
            if s.kind in kinds and when is not None and not (step <= when <= s.duration_s - step):
                out.append(Problem(f"scenarios[{i}].{key}", show(when),
                                   f"a time inside the run, from one output interval after the start to one before "
                                   f"its end: {show(step)} to {show(float(f'{s.duration_s - step:.12g}'))} s "
                                   f"(duration_s {show(s.duration_s)} s, dynamics.output_interval_s {show(step)} s)"))
    return out
