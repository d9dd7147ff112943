# parameters.py - the palletizer's documented parameters, loaded and validated from TOML
"""Parameters of the robot model: geometry, bodies, motors, transmissions, drives.

One data file, ``optaccel/data/palletizer.toml``, holds every number the
robot model and the servo simulation use.  Each entry is a table
``{ value = ..., unit = "...", source = "..." }``; the source is either
the paper (Table 1 for the motors, Sec. 3.3 for the gate points) or
``"assumed: <reason>"`` -- the paper gives no mechanical value at all.
:func:`load_parameters` converts every value to SI and returns frozen
dataclasses; it rejects a file with a missing or unknown field, a unit of
the wrong kind, a non-positive value, link lengths that break the
pantograph condition, strokes over which the arm's triangle ABC
degenerates, or a required point (the gate move of Fig. 9) outside the
strokes, with a one-line :class:`ValueError` that names the field.

Axis order, everywhere in optaccel (:data:`AXES`): waist, vertical
slider, horizontal slider, gripper.  Joint units: rad, m, m, rad.

This module holds data only; the kinematics and dynamics that use it are
in :mod:`optaccel.kinematics` and :mod:`optaccel.dynamics`.
"""

from __future__ import annotations

import functools
import math
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from optaccel.kinematics import elbow_angle, inverse_kinematics

__all__ = [
    "AXES",
    "Geometry",
    "Link",
    "Bodies",
    "Motor",
    "Transmission",
    "Friction",
    "ServoGains",
    "Axis",
    "RobotParameters",
    "load_parameters",
    "assumed_parameters",
    "parameter_entries",
    "plausible_range",
    "MIN_ELBOW_ANGLE_RAD",
    "RATED_POWER_RTOL",
    "MAX_POSITION_GAIN_PERIODS",
    "MIN_CURRENT_TO_VELOCITY_RATIO",
]

#: Axis order of every joint, motor and torque array (waist, vertical, horizontal, gripper).
AXES = ("waist", "vertical", "horizontal", "gripper")

#: The elbow angle ABC of the arm's triangle must stay this far from 0 and pi
#: over the whole stroke rectangle: near 0 or pi the map from the sliders to
#: the arm angles (eqs. 2-3) is singular.
MIN_ELBOW_ANGLE_RAD = math.radians(10.0)

#: Relative tolerance of the pantograph condition ``la * ld == lb * lc``.
PANTOGRAPH_RTOL = 1e-9

_DEFAULT_FILE = "palletizer.toml"

# unit spellings accepted in the file: unit -> (dimension, factor to SI)
_UNITS = {
    "m": ("length", 1.0), "mm": ("length", 1e-3),
    "kg": ("mass", 1.0),
    "kg*m^2": ("inertia", 1.0), "kg*cm^2": ("inertia", 1e-4),
    "N*m": ("torque", 1.0),
    "W": ("power", 1.0), "kW": ("power", 1e3),
    "rad/s": ("angular speed", 1.0), "r/min": ("angular speed", 2.0 * math.pi / 60.0),
    "A": ("current", 1.0),
    "s": ("time", 1.0), "ms": ("time", 1e-3),
    "Hz": ("frequency", 1.0),
    "1/s": ("rate", 1.0),
    "N*m*s/rad": ("damping", 1.0),
    "1": ("ratio", 1.0),
    "rad": ("angle", 1.0), "deg": ("angle", math.pi / 180.0),
    "m/s^2": ("acceleration", 1.0),
}

# Each numeric entry: (dimension, kind, plausible low, plausible high), the bounds in SI and
# inclusive.  The kind is the sign rule ("positive" > 0, "signed", "nonnegative" >= 0, "fraction"
# in [0, 1], "efficiency" in (0, 1]); the plausible range is what a robot arm of any size from a
# desktop arm to a 2 t palletizer, its servo motors and drives can have -- wide enough that every
# +-50 % variant of the packaged file's assumptions that is physically meaningful still loads (the
# sensitivity study), narrow enough to catch a wrong unit or a slip of a few orders of magnitude.
# The ranges live here, not in the data file, because they guard the model, not one robot: a
# file cannot widen the checks that are meant to catch its own mistakes.
_RPM = 2.0 * math.pi / 60.0
_LENGTH = ("length", "positive", 0.02, 5.0)
_GEOMETRY = {"la": _LENGTH, "lb": _LENGTH, "lc": _LENGTH, "ld": _LENGTH,
             "frame_height": ("length", "signed", -5.0, 5.0),
             "tool_length": ("length", "nonnegative", 0.0, 3.0)}
_LINK = {"mass": ("mass", "positive", 0.1, 1000.0),
         "com_distance": ("length", "nonnegative", 0.0, 5.0),
         "inertia": ("inertia", "positive", 1e-6, 1000.0),
         "axial_inertia": ("inertia", "nonnegative", 0.0, 100.0)}
_LINKS = ("big_arm", "link_bc", "link_ce", "forearm")
_BODIES = {"vertical_carriage_mass": ("mass", "positive", 0.5, 1000.0),
           "horizontal_carriage_mass": ("mass", "positive", 0.5, 1000.0),
           "turntable_inertia": ("inertia", "positive", 0.01, 5000.0),
           "wrist_mass": ("mass", "positive", 0.1, 500.0),
           "gripper_mass": ("mass", "positive", 0.1, 1000.0),
           "gripper_inertia": ("inertia", "positive", 1e-5, 500.0),
           "payload_mass": ("mass", "positive", 1e-3, 3000.0),
           "payload_inertia": ("inertia", "positive", 1e-6, 5000.0)}
_AXIS = {"rated_power": ("power", "positive", 10.0, 2e5),
         "rated_speed": ("angular speed", "positive", 100.0 * _RPM, 10000.0 * _RPM),
         "rated_torque": ("torque", "positive", 0.01, 5000.0),
         "rated_current": ("current", "positive", 0.05, 1000.0),
         "rotor_inertia": ("inertia", "positive", 1e-7, 10.0),
         "transmission_inertia": ("inertia", "nonnegative", 0.0, 10.0),
         "reducer_ratio": ("ratio", "positive", 0.1, 1000.0),
         "efficiency": ("ratio", "efficiency", 0.2, 1.0),
         "viscous_friction": ("damping", "nonnegative", 0.0, 10.0),
         "coulomb_friction": ("torque", "nonnegative", 0.0, 1000.0),
         "position_gain": ("rate", "positive", 1.0, 1000.0),
         "velocity_gain": ("damping", "positive", 1e-5, 1e4),
         "velocity_integral_time": ("time", "positive", 1e-4, 1.0),
         "current_bandwidth": ("frequency", "positive", 50.0, 2e4),
         "velocity_feedforward": ("ratio", "fraction", 0.0, 1.0),
         "torque_feedforward": ("ratio", "fraction", 0.0, 1.0)}
_ROTARY_AXIS = _AXIS | {"stroke_min": ("angle", "signed", -4.0 * math.pi, 4.0 * math.pi),
                        "stroke_max": ("angle", "signed", -4.0 * math.pi, 4.0 * math.pi)}
_LINEAR_AXIS = _AXIS | {"screw_lead": ("length", "positive", 1e-3, 0.1),
                        "stroke_min": ("length", "signed", -5.0, 5.0),
                        "stroke_max": ("length", "signed", -5.0, 5.0)}
_AXIS_SCHEMA = {"waist": _ROTARY_AXIS, "vertical": _LINEAR_AXIS, "horizontal": _LINEAR_AXIS,
                "gripper": _ROTARY_AXIS}
# gravity: 9.78 m/s^2 at the equator to 9.83 at the poles at sea level, a little less on mountains
_CONTROLLER = {"period": ("time", "positive", 5e-5, 0.05),
               "gravity": ("acceleration", "positive", 9.7, 9.9)}

#: Relative tolerance of ``rated_power = rated_torque * rated_speed``: catalogues round each
#: rating to two or three significant figures (Table 1's motors are within 4.6 %).
RATED_POWER_RTOL = 0.10

#: Largest ``position_gain * controller period``: the position loop's time constant
#: ``1 / position_gain`` must span at least 10 periods of the command it follows.
MAX_POSITION_GAIN_PERIODS = 0.1

#: Smallest ``2 pi current_bandwidth * velocity_integral_time``: in a cascade the torque loop
#: must be at least 10 times faster than the velocity loop's integral action it serves.
MIN_CURRENT_TO_VELOCITY_RATIO = 10.0
_POINT_UNITS = ("mm", "mm", "mm", "deg")


@dataclass(frozen=True)
class Geometry:
    """Link lengths of Fig. 1 and the frames' placement [m].

    Attributes
    ----------
    la, lb, lc, ld : float
        The paper's link lengths [m]: ``AB = la``, ``BD = CE = lb``,
        ``BC = DE = lc``, ``EF = ld`` (so ``AD = la + lb``, ``DF = lc + ld``).
    frame_height_m : float
        Height of the arm frame's origin O (where the two slider axes meet,
        on the waist axis) above the base frame's origin [m], signed.
    tool_length_m : float
        Vertical distance from the arm's end point F down to the tool
        centre point (the gripper hangs level below F) [m].
    """

    la: float
    lb: float
    lc: float
    ld: float
    frame_height_m: float
    tool_length_m: float

    @property
    def pantograph_ratio(self):
        """``lb / la`` (``= ld / lc``): the end point's gain on the slider."""
        return self.lb / self.la


@dataclass(frozen=True)
class Link:
    """One link of the arm, a slender body in the arm's plane.

    Attributes
    ----------
    mass_kg : float
        Mass [kg].
    com_distance_m : float
        Distance of the centre of mass from the link's first point along
        the link [m] (from A for the big arm ABD, B for BC, C for CE, D for
        the forearm DEF).
    inertia_kgm2 : float
        Moment of inertia about the centre of mass, about any axis normal
        to the link (in particular the normal of the arm's plane) [kg m^2].
    axial_inertia_kgm2 : float
        Moment of inertia about the link's own axis [kg m^2].
    """

    mass_kg: float
    com_distance_m: float
    inertia_kgm2: float
    axial_inertia_kgm2: float


@dataclass(frozen=True)
class Bodies:
    """Masses and inertias of the moving bodies.

    Attributes
    ----------
    big_arm, link_bc, link_ce, forearm : Link
        The four links of Fig. 1: ABD, BC, CE and DEF.
    vertical_carriage_mass_kg, horizontal_carriage_mass_kg : float
        Slider carriages carrying the pins A and C [kg].
    turntable_inertia_kgm2 : float
        Everything that turns with the waist at a fixed radius (turntable,
        slider drives, frame) about the waist axis [kg m^2].
    wrist_mass_kg : float
        Wrist flange, levelling linkage and gripper motor, a point mass at F [kg].
    gripper_mass_kg, gripper_inertia_kgm2 : float
        Gripper, a point mass at F, and its inertia about its vertical axis.
    payload_mass_kg, payload_inertia_kgm2 : float
        Payload (the box), a point mass at F, and its inertia about the
        gripper's vertical axis.
    """

    big_arm: Link
    link_bc: Link
    link_ce: Link
    forearm: Link
    vertical_carriage_mass_kg: float
    horizontal_carriage_mass_kg: float
    turntable_inertia_kgm2: float
    wrist_mass_kg: float
    gripper_mass_kg: float
    gripper_inertia_kgm2: float
    payload_mass_kg: float
    payload_inertia_kgm2: float

    @property
    def end_mass_kg(self):
        """Everything carried at F (wrist, gripper and payload) [kg]."""
        return self.wrist_mass_kg + self.gripper_mass_kg + self.payload_mass_kg

    @property
    def end_inertia_kgm2(self):
        """Inertia turned by the gripper axis (gripper plus payload) [kg m^2]."""
        return self.gripper_inertia_kgm2 + self.payload_inertia_kgm2


@dataclass(frozen=True)
class Motor:
    """A servo motor: Table 1 ratings and its rotor.

    Attributes
    ----------
    model : str
        Model name (Table 1).
    rated_power_w, rated_speed_rad_s, rated_torque_nm, rated_current_a : float
        Ratings of Table 1 in SI [W, rad/s, N m, A].
    rotor_inertia_kgm2 : float
        Rotor inertia [kg m^2].
    """

    model: str
    rated_power_w: float
    rated_speed_rad_s: float
    rated_torque_nm: float
    rated_current_a: float
    rotor_inertia_kgm2: float

    @property
    def torque_constant_nm_per_a(self):
        """Rated torque over rated current [N m / A]."""
        return self.rated_torque_nm / self.rated_current_a


@dataclass(frozen=True)
class Transmission:
    """Reducer (and ball screw) between a motor and its joint.

    Attributes
    ----------
    reducer_ratio : float
        Motor turns per output turn of the reducer (or belt) [-].
    screw_lead_m : float or None
        Ball-screw lead [m per screw turn]; None for a rotary joint.
    efficiency : float
        Efficiency in ``(0, 1]`` of reducer and screw together [-].
    inertia_kgm2 : float
        Inertia of the transmission referred to the motor shaft (coupling,
        pulleys, screw, reducer input) [kg m^2].
    """

    reducer_ratio: float
    screw_lead_m: float | None
    efficiency: float
    inertia_kgm2: float

    @property
    def ratio(self):
        """Motor angle per joint unit [rad/rad or rad/m]."""
        if self.screw_lead_m is None:
            return self.reducer_ratio
        return self.reducer_ratio * 2.0 * math.pi / self.screw_lead_m


@dataclass(frozen=True)
class Friction:
    """Friction of an axis referred to its motor shaft.

    Attributes
    ----------
    viscous_nm_s_per_rad : float
        Viscous coefficient [N m s / rad of motor angle].
    coulomb_nm : float
        Coulomb (dry) friction torque [N m].
    """

    viscous_nm_s_per_rad: float
    coulomb_nm: float


@dataclass(frozen=True)
class ServoGains:
    """Settings of one servo drive (at the motor shaft).

    Attributes
    ----------
    position_gain_per_s : float
        Position-loop proportional gain [1/s].
    velocity_gain_nm_s : float
        Velocity-loop proportional gain [N m s/rad].
    velocity_integral_time_s : float
        Velocity-loop integral time [s].
    current_bandwidth_hz : float
        Bandwidth of the closed current (torque) loop [Hz].
    velocity_feedforward, torque_feedforward : float
        Feed-forward fractions in ``[0, 1]``.
    """

    position_gain_per_s: float
    velocity_gain_nm_s: float
    velocity_integral_time_s: float
    current_bandwidth_hz: float
    velocity_feedforward: float
    torque_feedforward: float


@dataclass(frozen=True)
class Axis:
    """One driven axis: motor, transmission, friction, drive and stroke.

    Attributes
    ----------
    name : str
        One of :data:`AXES`.
    motor : Motor
    transmission : Transmission
    friction : Friction
    servo : ServoGains
    stroke_min, stroke_max : float
        Joint travel [rad for waist and gripper, m for the sliders].
    """

    name: str
    motor: Motor
    transmission: Transmission
    friction: Friction
    servo: ServoGains
    stroke_min: float
    stroke_max: float

    @property
    def is_linear(self):
        """True for the ball-screw sliders (m), False for rotary joints (rad)."""
        return self.transmission.screw_lead_m is not None


@dataclass(frozen=True)
class RobotParameters:
    """Every parameter of the robot model, in SI.

    Attributes
    ----------
    geometry : Geometry
    bodies : Bodies
    axes : tuple of Axis
        In the order of :data:`AXES`.
    gravity_m_s2 : float
        Gravitational acceleration [m/s^2].
    controller_period_s : float
        Motion controller's period [s].
    required_points : tuple of tuple of float
        Poses that must be reachable (the gate move of Fig. 9): ``(x [m],
        y [m], z [m], gripper angle [rad])`` in the base frame.
    sources : tuple of (str, str)
        ``(field path, source)`` for every entry of the file, e.g.
        ``("axes.waist.rated_torque", "Table 1 of the paper")``.
    """

    geometry: Geometry
    bodies: Bodies
    axes: tuple
    gravity_m_s2: float
    controller_period_s: float
    required_points: tuple
    sources: tuple

    def axis(self, name):
        """The :class:`Axis` called ``name``.

        Parameters
        ----------
        name : str
            One of :data:`AXES`.

        Returns
        -------
        Axis
        """
        try:
            return self.axes[AXES.index(name)]
        except ValueError:
            raise ValueError(f"axis must be one of {AXES}, got {name!r}") from None

    def source(self, path):
        """Source of the entry at a dotted path.

        Parameters
        ----------
        path : str
            The entry's dotted path, e.g. ``"geometry.la"``.

        Returns
        -------
        str
        """
        for key, text in self.sources:
            if key == path:
                return text
        raise KeyError(path)


def _read_text(path):
    """The file's name (for messages) and its text: UTF-8, with or without a byte-order mark."""
    if path is None:
        name, data = (f"optaccel/data/{_DEFAULT_FILE}",
                      resources.files("optaccel").joinpath("data", _DEFAULT_FILE).read_bytes())
    else:
        name, data = str(path), Path(path).read_bytes()
    try:
        return name, data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise ValueError(f"{name}: not UTF-8 text (byte {error.start}: {error.reason})") from None


@functools.lru_cache(maxsize=16)
def _parse(text):
    # parsing is 80 % of a load and the sensitivity study loads one text 170 times; the
    # document is shared between calls, so nothing may modify it (the reader only reads)
    return tomllib.loads(text)


def parameter_entries(path=None):
    """Every entry of a parameter file as written: for the assumptions page.

    Parameters
    ----------
    path : str or os.PathLike, optional
        As for :func:`load_parameters` (which validates the same file).

    Returns
    -------
    list of (str, object, str, str)
        ``(dotted path, value, unit, source)`` in file order, the value and
        unit as written in the file (not converted to SI).
    """
    load_parameters(path)  # the entries of a file that does not load are not shown
    _name, text = _read_text(path)
    rows = []

    def walk(table, prefix):
        for key, item in table.items():
            dotted = f"{prefix}{key}"
            if isinstance(item, dict) and "source" in item:
                rows.append((dotted, item.get("value"), item.get("unit", ""), item["source"]))
            elif isinstance(item, dict):
                walk(item, dotted + ".")

    walk(_parse(text), "")
    return rows


def load_parameters(path=None, *, scale=None, plausible=True):
    """Load, convert to SI and validate a parameter file.

    Parameters
    ----------
    path : str or os.PathLike, optional
        TOML file; default the packaged ``optaccel/data/palletizer.toml``.
    scale : mapping of str to float, optional
        Multiply the numeric entries at these dotted paths (e.g.
        ``{"bodies.payload_mass": 1.5}``) before validation -- for
        sensitivity studies.  Keep the pantograph condition when scaling
        link lengths (scale ``la`` with ``lb`` or ``lc`` with ``ld``).
    plausible : bool
        Check each value against its plausible range and the physics ties
        (default).  False keeps only the structural, sign and geometric
        checks: for idealised models such as negligible link masses.

    Returns
    -------
    RobotParameters

    Raises
    ------
    ValueError
        One line, ``"<file>: <field path>: <problem>"``, for the first
        problem found: a structural fault, a value outside its plausible
        range (:func:`plausible_range`) or values that physics ties
        together disagreeing (:data:`RATED_POWER_RTOL`,
        :data:`MAX_POSITION_GAIN_PERIODS`,
        :data:`MIN_CURRENT_TO_VELOCITY_RATIO`, friction at the rated speed
        above the rated torque); also a file that is not UTF-8 (a
        byte-order mark is allowed) and a ``scale`` key that is not a
        numeric entry.
    """
    if not isinstance(plausible, bool):
        raise ValueError(f"plausible must be True or False, got {plausible!r}")
    scale = _check_scale(scale)
    name, text = _read_text(path)
    try:
        document = _parse(text)
    except tomllib.TOMLDecodeError as error:
        raise ValueError(f"{name}: not valid TOML: {error}") from None
    try:
        return _Reader(document, scale, plausible).parameters()
    except _FieldError as error:
        raise ValueError(f"{name}: {error.path}: {error.problem}") from None


def assumed_parameters(path=None):
    """Dotted paths of the numeric entries whose source is an assumption.

    Parameters
    ----------
    path : str or os.PathLike, optional
        As for :func:`load_parameters`.

    Returns
    -------
    tuple of str
        For example ``("geometry.la", ..., "axes.gripper.torque_feedforward")``,
        in file order; these are the candidates for a sensitivity study
        with ``load_parameters(scale={path: factor})``.
    """
    params = load_parameters(path)
    return tuple(key for key, text in params.sources
                 if text.startswith("assumed") and key not in _NON_NUMERIC)


_NON_NUMERIC = {f"axes.{axis}.motor" for axis in AXES} | {"workspace.required_points"}


def plausible_range(path):
    """The plausible range the loader enforces for a numeric entry.

    Parameters
    ----------
    path : str
        Dotted path of a numeric entry, e.g. ``"controller.period"``.

    Returns
    -------
    (float, float, str)
        Inclusive bounds in SI and the SI unit, e.g. ``(5e-05, 0.05, "s")``.
    """
    parts = path.split(".") if isinstance(path, str) else []
    schema = {("geometry",): _GEOMETRY, ("bodies",): _BODIES, ("controller",): _CONTROLLER}
    schema |= {("bodies", link): _LINK for link in _LINKS}
    schema |= {("axes", axis): _AXIS_SCHEMA[axis] for axis in AXES}
    table = schema.get(tuple(parts[:-1]), {})
    if not parts or parts[-1] not in table:
        raise ValueError(f"path must be the dotted path of a numeric entry, got {path!r}")
    dimension, _, low, high = table[parts[-1]]
    return low, high, _SI_UNITS[dimension]


_SI_UNITS = {dimension: unit for unit, (dimension, factor) in _UNITS.items() if factor == 1.0}


def _check_scale(scale):
    """``scale`` as a dict of dotted path to a finite real factor."""
    if scale is None:
        return {}
    if not hasattr(scale, "items"):
        raise ValueError(f"scale must be a mapping of dotted path to factor, got {type(scale).__name__}")
    for key, factor in scale.items():
        if (isinstance(factor, (bool, str, bytes)) or not hasattr(factor, "__float__")
                or isinstance(factor, complex) or not math.isfinite(float(factor))):
            raise ValueError(f"scale[{key!r}] must be a finite real number, got {factor!r}")
    return {key: float(factor) for key, factor in scale.items()}


class _FieldError(Exception):
    def __init__(self, path, problem):
        super().__init__(f"{path}: {problem}")
        self.path, self.problem = path, problem


class _Reader:
    """Walks the TOML document, converting and checking each entry."""

    def __init__(self, document, scale, plausible=True):
        self.document = document
        self.plausible = plausible
        self.scale = dict(scale)
        self.sources = []
        self.numeric = set()

    def parameters(self):
        sections = ("geometry", "bodies", "axes", "controller", "workspace")
        self._no_extra(self.document, "", sections)
        values = self._section("geometry", _GEOMETRY)
        geometry = Geometry(la=values["la"], lb=values["lb"], lc=values["lc"], ld=values["ld"],
                            frame_height_m=values["frame_height"],
                            tool_length_m=values["tool_length"])
        bodies = self._bodies()
        axes = self._axes()
        controller = self._section("controller", _CONTROLLER)
        points = self._points()
        unused = sorted(set(self.scale) - self.numeric, key=str)
        if unused:
            raise _FieldError(unused[0], "cannot scale: no such numeric entry")
        params = RobotParameters(
            geometry=geometry, bodies=bodies, axes=axes, gravity_m_s2=controller["gravity"],
            controller_period_s=controller["period"], required_points=points,
            sources=tuple(self.sources))
        _check_geometry(params)
        if self.plausible:
            _check_physics(params)
        return params

    # -- structure -------------------------------------------------------------------------
    def _table(self, parent, key, path):
        value = parent.get(key)
        if value is None:
            raise _FieldError(path, "missing")
        if not isinstance(value, dict):
            raise _FieldError(path, "must be a table")
        return value

    @staticmethod
    def _no_extra(table, prefix, allowed):
        extra = sorted(set(table) - set(allowed))
        if extra:
            raise _FieldError(prefix + extra[0], f"unknown field (expected one of {sorted(allowed)})")

    def _entry(self, table, key, path):
        entry = self._table(table, key, path)
        self._no_extra(entry, path + ".", ("value", "unit", "source"))
        for part in ("value", "source"):
            if part not in entry:
                raise _FieldError(path, f"missing '{part}'")
        source = entry["source"]
        if not (isinstance(source, str) and source.strip()):
            raise _FieldError(path, "source must be a non-empty string")
        self.sources.append((path, source))
        return entry

    def _number(self, table, key, path, dimension, kind, low, high):
        entry = self._entry(table, key, path)
        self.numeric.add(path)
        unit = entry.get("unit")
        if unit is None:
            raise _FieldError(path, f"missing 'unit' (a unit of {dimension})")
        if unit not in _UNITS or _UNITS[unit][0] != dimension:
            choices = sorted(u for u, (d, _) in _UNITS.items() if d == dimension)
            raise _FieldError(path, f"unit {unit!r} is not a unit of {dimension} (use one of {choices})")
        value = entry["value"]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise _FieldError(path, f"value must be a number, got {value!r}")
        value = float(value) * self.scale.get(path, 1.0)
        if not math.isfinite(value):
            raise _FieldError(path, f"value must be finite, got {value!r}")
        valid = {"positive": value > 0.0, "signed": True, "nonnegative": value >= 0.0,
                 "fraction": 0.0 <= value <= 1.0, "efficiency": 0.0 < value <= 1.0}[kind]
        if not valid:
            rule = {"positive": "> 0", "nonnegative": ">= 0", "fraction": "in [0, 1]",
                    "efficiency": "in (0, 1]"}[kind]
            shown = f"{value:.6g}" + ("" if unit == "1" else f" {unit}")
            raise _FieldError(path, f"must be {rule}, got {shown}")
        factor = _UNITS[unit][1]
        if self.plausible and not low <= value * factor <= high:
            suffix = "" if unit == "1" else f" {unit}"
            raise _FieldError(path, f"{value:.6g}{suffix} is outside the plausible range "
                              f"[{low / factor:.6g}, {high / factor:.6g}]{suffix}")
        return value * factor

    def _section(self, name, schema, parent=None, prefix=""):
        path = prefix + name
        table = self._table(self.document if parent is None else parent, name, path)
        self._no_extra(table, path + ".", schema)
        return {key: self._number(table, key, f"{path}.{key}", *schema[key]) for key in schema}

    def _bodies(self):
        table = self._table(self.document, "bodies", "bodies")
        self._no_extra(table, "bodies.", tuple(_BODIES) + _LINKS)
        links = {}
        for name in _LINKS:
            values = self._section(name, _LINK, table, "bodies.")
            links[name] = Link(mass_kg=values["mass"], com_distance_m=values["com_distance"],
                               inertia_kgm2=values["inertia"],
                               axial_inertia_kgm2=values["axial_inertia"])
        values = {key: self._number(table, key, f"bodies.{key}", *_BODIES[key]) for key in _BODIES}
        return Bodies(**links, **{_si_name(key, "bodies"): value for key, value in values.items()})

    def _axes(self):
        table = self._table(self.document, "axes", "axes")
        self._no_extra(table, "axes.", AXES)
        axes = []
        for name in AXES:
            path = f"axes.{name}"
            section = self._table(table, name, path)
            schema = _AXIS_SCHEMA[name]
            self._no_extra(section, path + ".", tuple(schema) + ("motor",))
            model = self._entry(section, "motor", path + ".motor")["value"]
            if not (isinstance(model, str) and model.strip()):
                raise _FieldError(path + ".motor", "value must be the motor's model name")
            v = {key: self._number(section, key, f"{path}.{key}", *schema[key]) for key in schema}
            if not v["stroke_min"] < v["stroke_max"]:
                raise _FieldError(path + ".stroke_max", "must exceed stroke_min")
            axes.append(Axis(
                name=name,
                motor=Motor(model=model, rated_power_w=v["rated_power"],
                            rated_speed_rad_s=v["rated_speed"], rated_torque_nm=v["rated_torque"],
                            rated_current_a=v["rated_current"],
                            rotor_inertia_kgm2=v["rotor_inertia"]),
                transmission=Transmission(reducer_ratio=v["reducer_ratio"],
                                          screw_lead_m=v.get("screw_lead"),
                                          efficiency=v["efficiency"],
                                          inertia_kgm2=v["transmission_inertia"]),
                friction=Friction(viscous_nm_s_per_rad=v["viscous_friction"],
                                  coulomb_nm=v["coulomb_friction"]),
                servo=ServoGains(position_gain_per_s=v["position_gain"],
                                 velocity_gain_nm_s=v["velocity_gain"],
                                 velocity_integral_time_s=v["velocity_integral_time"],
                                 current_bandwidth_hz=v["current_bandwidth"],
                                 velocity_feedforward=v["velocity_feedforward"],
                                 torque_feedforward=v["torque_feedforward"]),
                stroke_min=v["stroke_min"], stroke_max=v["stroke_max"]))
        return tuple(axes)

    def _points(self):
        path = "workspace.required_points"
        table = self._table(self.document, "workspace", "workspace")
        self._no_extra(table, "workspace.", ("required_points",))
        entry = self._entry(table, "required_points", path)
        units = tuple(u.strip() for u in str(entry.get("unit", "")).split(","))
        if units != _POINT_UNITS:
            raise _FieldError(path, f"unit must be {', '.join(_POINT_UNITS)!r}, got {entry.get('unit')!r}")
        points = entry["value"]
        if not (isinstance(points, list) and points):
            raise _FieldError(path, "value must be a non-empty list of [x, y, z, gripper angle]")
        converted = []
        for i, point in enumerate(points):
            if not (isinstance(point, list) and len(point) == 4
                    and all(isinstance(c, (int, float)) and not isinstance(c, bool)
                            and math.isfinite(c) for c in point)):
                raise _FieldError(f"{path}[{i}]", f"must be 4 finite numbers, got {point!r}")
            converted.append(tuple(float(c) * _UNITS[u][1] for c, u in zip(point, _POINT_UNITS, strict=True)))
        return tuple(converted)


def _si_name(key, section):
    """Dataclass field name of a file entry: the entry's name with its SI unit."""
    suffix = {"mass": "_kg", "inertia": "_kgm2"}
    for ending, unit in suffix.items():
        if key.endswith(ending):
            return key + unit
    raise AssertionError(f"{section}.{key} has no SI name")  # pragma: no cover


def _check_geometry(params):
    """Pantograph condition, link centres on their links, a sound triangle, reachable points."""
    g = params.geometry
    if abs(g.la * g.ld - g.lb * g.lc) > PANTOGRAPH_RTOL * g.la * g.ld:
        raise _FieldError("geometry.ld", f"must equal lb * lc / la = {g.lb * g.lc / g.la!r} m "
                          f"(pantograph condition la*ld = lb*lc), got {g.ld!r} m")
    lengths = {"big_arm": g.la + g.lb, "link_bc": g.lc, "link_ce": g.lb, "forearm": g.lc + g.ld}
    for name, length in lengths.items():
        link = getattr(params.bodies, name)
        if link.com_distance_m > length:
            raise _FieldError(f"bodies.{name}.com_distance",
                              f"{link.com_distance_m!r} m lies beyond the link's length {length!r} m")
    vertical, horizontal = params.axis("vertical"), params.axis("horizontal")
    if horizontal.stroke_min <= 0.0:
        raise _FieldError("axes.horizontal.stroke_min",
                          "must be > 0 (pin C in front of the vertical slider's axis)")
    # the elbow angle is monotonic in the distance AC, extreme at the stroke rectangle's corners
    # or, if the vertical stroke spans 0, where za = 0
    za_values = [vertical.stroke_min, vertical.stroke_max]
    if vertical.stroke_min < 0.0 < vertical.stroke_max:
        za_values.append(0.0)
    for za in za_values:
        for xc, field in ((horizontal.stroke_min, "stroke_min"), (horizontal.stroke_max, "stroke_max")):
            angle = float(elbow_angle(params, za, xc))
            if math.isnan(angle):
                raise _FieldError(
                    f"axes.horizontal.{field}",
                    f"at za = {za!r} m, xc = {xc!r} m the triangle ABC cannot close "
                    f"(|AC| = {math.hypot(za, xc):.6g} m, la = {g.la!r} m, lc = {g.lc!r} m)")
            if not MIN_ELBOW_ANGLE_RAD <= angle <= math.pi - MIN_ELBOW_ANGLE_RAD:
                raise _FieldError(
                    f"axes.horizontal.{field}",
                    f"at za = {za!r} m, xc = {xc!r} m the elbow angle ABC is "
                    f"{math.degrees(angle):.1f} deg, outside [{math.degrees(MIN_ELBOW_ANGLE_RAD):.0f}, "
                    f"{180 - math.degrees(MIN_ELBOW_ANGLE_RAD):.0f}] deg (triangle ABC degenerates)")
    for i, point in enumerate(params.required_points):
        joints = inverse_kinematics(params, point, check=False)
        for axis, value in zip(params.axes, joints, strict=True):
            if not axis.stroke_min <= value <= axis.stroke_max:
                unit = "m" if axis.is_linear else "rad"
                raise _FieldError(
                    f"workspace.required_points[{i}]",
                    f"needs {axis.name} = {value:.6g} {unit}, outside axes.{axis.name} stroke "
                    f"[{axis.stroke_min:.6g}, {axis.stroke_max:.6g}] {unit}")


def _check_physics(params):
    """Values that physics ties together: ratings, friction, and the loops of each drive."""
    period = params.controller_period_s
    for axis in params.axes:
        motor, path = axis.motor, f"axes.{axis.name}"
        mechanical = motor.rated_torque_nm * motor.rated_speed_rad_s
        if abs(motor.rated_power_w - mechanical) > RATED_POWER_RTOL * mechanical:
            raise _FieldError(f"{path}.rated_power",
                              f"{motor.rated_power_w:.6g} W differs from rated_torque x rated_speed = "
                              f"{mechanical:.6g} W by more than {RATED_POWER_RTOL:.0%}")
        friction = axis.friction.coulomb_nm + axis.friction.viscous_nm_s_per_rad * motor.rated_speed_rad_s
        if friction >= motor.rated_torque_nm:
            raise _FieldError(f"{path}.viscous_friction",
                              f"friction at the rated speed, coulomb_friction + viscous_friction x "
                              f"rated_speed = {friction:.6g} N*m, is not below the rated torque "
                              f"{motor.rated_torque_nm:.6g} N*m")
        servo = axis.servo
        if servo.position_gain_per_s * period > MAX_POSITION_GAIN_PERIODS:
            raise _FieldError(f"{path}.position_gain",
                              f"position_gain x controller.period = {servo.position_gain_per_s:.6g} 1/s x "
                              f"{period * 1e3:.6g} ms = {servo.position_gain_per_s * period:.3g} exceeds "
                              f"{MAX_POSITION_GAIN_PERIODS:g} (the position loop must span at least "
                              f"{1 / MAX_POSITION_GAIN_PERIODS:g} controller periods)")
        ratio = 2.0 * math.pi * servo.current_bandwidth_hz * servo.velocity_integral_time_s
        if ratio < MIN_CURRENT_TO_VELOCITY_RATIO:
            raise _FieldError(f"{path}.current_bandwidth",
                              f"2 pi x current_bandwidth x velocity_integral_time = {ratio:.3g} is below "
                              f"{MIN_CURRENT_TO_VELOCITY_RATIO:g} (the torque loop must be at least "
                              f"{MIN_CURRENT_TO_VELOCITY_RATIO:g} times faster than the velocity loop's "
                              "integral action)")
