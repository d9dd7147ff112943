# test_parameters.py - the palletizer's parameter file: contents, SI conversion, validation
"""The packaged parameter file loads, says where each value comes from, and bad files are rejected."""

import math
import re
from importlib import resources

import numpy as np
import pytest

from optaccel import dynamics
from optaccel.parameters import (
    AXES,
    RATED_POWER_RTOL,
    assumed_parameters,
    load_parameters,
    parameter_entries,
    plausible_range,
)

RPM = 2.0 * math.pi / 60.0

# Table 1 of the paper: rated power kW, speed r/min, torque N m, current A
TABLE_1 = {
    "waist": ("ACSM150-G18020LZ", 3.7, 2000, 18.0, 16.5),
    "horizontal": ("ACSM130-G06025LZ", 1.5, 2500, 6.0, 6.0),
    "vertical": ("ACSM130-G07725LZ", 2.0, 2500, 7.7, 7.5),
    "gripper": ("ACSM080-G03330LZ", 1.0, 3000, 3.3, 4.5),
}

# Sec. 3.3, the gate move's PointsArray (mm, mm, mm, deg)
GATE_POINTS = [(2100, 0, -240, 0), (1900, 0, 240, 0), (0, 1900, 240, 0), (0, 2100, -240, 0)]


@pytest.fixture(scope="module")
def text():
    return resources.files("optaccel").joinpath("data", "palletizer.toml").read_text(encoding="utf-8")


def write_variant(tmp_path, text, old, new):
    """The parameter file with one exact substring replaced (it must occur once)."""
    assert text.count(old) == 1, old
    path = tmp_path / "variant.toml"
    path.write_text(text.replace(old, new), encoding="utf-8")
    return path


def test_table_1_ratings_in_si(params):
    """Check that the motors carry the ratings of Table 1, converted to SI."""
    assert tuple(axis.name for axis in params.axes) == AXES
    for name, (model, power_kw, speed_rpm, torque, current) in TABLE_1.items():
        motor = params.axis(name).motor
        assert motor.model == model, name
        np.testing.assert_allclose(
            [motor.rated_power_w, motor.rated_speed_rad_s, motor.rated_torque_nm, motor.rated_current_a],
            [power_kw * 1e3, speed_rpm * RPM, torque, current], rtol=1e-15, err_msg=name)
        assert params.source(f"axes.{name}.rated_torque") == "Table 1 of the paper"
        np.testing.assert_allclose(motor.torque_constant_nm_per_a, torque / current, rtol=1e-15)


def test_gate_points_and_controller(params):
    """Check the gate points (mm, deg -> m, rad), the 1 ms period and the payload."""
    expected = [(x / 1e3, y / 1e3, z / 1e3, math.radians(c)) for x, y, z, c in GATE_POINTS]
    np.testing.assert_allclose(params.required_points, expected, rtol=0, atol=1e-15)
    assert params.controller_period_s == pytest.approx(1e-3, rel=1e-15)
    assert 45.0 <= params.bodies.payload_mass_kg <= 55.0
    assert params.geometry.la * params.geometry.ld == pytest.approx(
        params.geometry.lb * params.geometry.lc, rel=1e-12)


def test_every_entry_has_a_source(params, text):
    """Check that each entry names its source: the paper, a standard, or an assumption with a reason."""
    entries = re.findall(r"^(\w+) = \{", text, flags=re.MULTILINE)
    assert len(params.sources) == len(entries) > 100
    for path, source in params.sources:
        assert (source.startswith(("Table 1 of the paper", "Sec. 3.3 of the paper", "standard gravity"))
                or re.match(r"assumed: \S.{10,}", source)), (path, source)
        if path.endswith(".rated_power") or path.endswith(".motor"):
            assert source == "Table 1 of the paper", path


def test_assumed_parameters_are_the_numeric_assumptions(params):
    """Check that the sensitivity candidates are numeric assumed entries and exclude Table 1."""
    assumed = assumed_parameters()
    assert "geometry.la" in assumed and "bodies.payload_mass" in assumed
    assert "axes.waist.reducer_ratio" in assumed and "bodies.forearm.inertia" in assumed
    assert not any(path.endswith(("rated_torque", "rated_speed", "rated_power", "rated_current", ".motor"))
                   for path in assumed)
    assert "workspace.required_points" not in assumed
    for path in assumed:
        assert params.source(path).startswith("assumed:"), path


def test_scale_for_sensitivity(params):
    """Check that scale multiplies one entry and leaves the others alone."""
    heavier = load_parameters(scale={"bodies.payload_mass": 1.5, "axes.waist.efficiency": 0.5})
    assert heavier.bodies.payload_mass_kg == pytest.approx(1.5 * params.bodies.payload_mass_kg, rel=1e-15)
    assert heavier.axis("waist").transmission.efficiency == pytest.approx(
        0.5 * params.axis("waist").transmission.efficiency, rel=1e-15)
    assert heavier.bodies.gripper_mass_kg == params.bodies.gripper_mass_kg
    assert heavier.geometry == params.geometry
    both = load_parameters(scale={"geometry.la": 1.1, "geometry.lb": 1.1})
    assert both.geometry.pantograph_ratio == pytest.approx(params.geometry.pantograph_ratio, rel=1e-12)
    with pytest.raises(ValueError, match=r"geometry\.ld: must equal"):
        load_parameters(scale={"geometry.la": 1.1})
    with pytest.raises(ValueError, match=r"bodies\.payload: cannot scale"):
        load_parameters(scale={"bodies.payload": 2.0})


def test_velocity_gains_match_their_stated_rule(params):
    """Check the gains' source: 2 pi * 60 Hz times the inertia at the motor mid-gate, within 2 %."""
    middle = np.array([0.0, 0.233, 0.40, 0.0])
    inertia = dynamics.reflected_inertia(params, middle)
    gains = [axis.servo.velocity_gain_nm_s for axis in params.axes]
    np.testing.assert_allclose(gains, 2 * math.pi * 60.0 * inertia, rtol=0.02)


def test_the_frozen_result(params):
    """Check that the parameters cannot be modified in place."""
    with pytest.raises(AttributeError):
        params.geometry.la = 1.0
    with pytest.raises(ValueError, match="axis must be one of"):
        params.axis("elbow")


BAD_FILES = [
    # (old substring, new substring, field named in the message)
    ('payload_mass = { value = 50.0,', 'payload_mass = { value = -50.0,',
     r"bodies\.payload_mass: must be > 0"),
    ('mass = { value = 45.0, unit = "kg"', 'mass = { value = 0.0, unit = "kg"',
     r"bodies\.big_arm\.mass: must be > 0"),
    ('la = { value = 0.30, unit = "m"', 'la = { value = 300, unit = "kg"',
     r"geometry\.la: unit 'kg' is not a unit of length"),
    ('rated_speed = { value = 2000, unit = "r/min"', 'rated_speed = { value = 2000, unit = "r/s"',
     r"axes\.waist\.rated_speed: unit 'r/s'"),
    ('efficiency = { value = 0.80, unit = "1", source = "assumed: catalogue',
     'efficiency = { value = 1.2, unit = "1", source = "assumed: catalogue',
     r"axes\.waist\.efficiency: must be in \(0, 1\]"),
    ('ld = { value = 1.32,', 'ld = { value = 1.40,', r"geometry\.ld: must equal lb \* lc / la"),
    ('[2100, 0, -240, 0]', '[2600, 0, -240, 0]',
     r"workspace\.required_points\[0\]: needs horizontal = 0\.52 m"),
    ('[0, 2100, -240, 0]', '[0, 2100, -900, 0]', r"workspace\.required_points\[3\]: needs vertical"),
    ('stroke_max = { value = 480, unit = "mm"', 'stroke_max = { value = 700, unit = "mm"',
     r"axes\.horizontal\.stroke_max: .*triangle ABC cannot close"),
    ('stroke_max = { value = 480, unit = "mm"', 'stroke_max = { value = 516, unit = "mm"',
     r"axes\.horizontal\.stroke_max: .*elbow angle ABC is 17[0-9]\.[0-9] deg"),
    ('stroke_min = { value = 60, unit = "mm"', 'stroke_min = { value = 400, unit = "mm"',
     r"axes\.vertical\.stroke_max: must exceed stroke_min"),
    ('com_distance = { value = 0.75,', 'com_distance = { value = 1.75,',
     r"bodies\.forearm\.com_distance: .*beyond"),
    ('tool_length = { value = 0.45, unit = "m",', 'tool_length = { value = "long", unit = "m",',
     r"geometry\.tool_length: value must be a number"),
    ('unit = "mm, mm, mm, deg"', 'unit = "m, m, m, rad"', r"workspace\.required_points: unit must be"),
    ('gravity = { value = 9.80665, unit = "m/s^2", source = "standard gravity" }',
     'gravity = { value = 9.80665, unit = "m/s^2", source = "" }', r"controller\.gravity: source must be"),
    ('[controller]', '[controller]\nspeed = { value = 1, unit = "1", source = "assumed: typo" }',
     r"controller\.speed: unknown field"),
]


@pytest.mark.parametrize("old, new, message", BAD_FILES)
def test_bad_files_are_rejected_naming_the_field(tmp_path, text, old, new, message):
    """Check that each defect raises one line of ValueError naming the field."""
    path = write_variant(tmp_path, text, old, new)
    with pytest.raises(ValueError, match=message) as info:
        load_parameters(path)
    assert "\n" not in str(info.value) and str(path) in str(info.value), str(info.value)


@pytest.mark.parametrize("line_start, field", [
    ("payload_inertia = ", r"bodies\.payload_inertia: missing"),
    ("rotor_inertia = { value = 15.3", r"axes\.vertical\.rotor_inertia: missing"),
    ("screw_lead = { value = 10, unit = \"mm\", source = \"assumed: ball-screw lead, as",
     r"axes\.horizontal\.screw_lead: missing"),
    ("period = ", r"controller\.period: missing"),
])
def test_missing_field_is_named(tmp_path, text, line_start, field):
    """Check that deleting one entry raises ValueError naming it."""
    lines = text.splitlines(keepends=True)
    matching = [line for line in lines if line.startswith(line_start)]
    assert len(matching) == 1, line_start
    path = tmp_path / "missing.toml"
    path.write_text("".join(line for line in lines if line is not matching[0]), encoding="utf-8")
    with pytest.raises(ValueError, match=field):
        load_parameters(path)


def test_not_toml(tmp_path):
    """Check that a file that is not TOML gives a one-line ValueError."""
    path = tmp_path / "broken.toml"
    path.write_text("[geometry\nla = ", encoding="utf-8")
    with pytest.raises(ValueError, match="not valid TOML"):
        load_parameters(path)


# -- encodings and the scale argument -------------------------------------------------------------

def test_utf8_with_byte_order_mark_loads(tmp_path, text, params):
    """Check that a UTF-8 file with a BOM (as some Windows editors save) loads to the same values."""
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + text.encode("utf-8"))
    loaded = load_parameters(path)
    assert loaded.axes == params.axes and loaded.bodies == params.bodies and loaded.geometry == params.geometry


def test_not_utf8_names_the_file(tmp_path, text):
    """Check that a Latin-1 file (a non-ASCII byte that is not UTF-8) is a one-line ValueError naming it."""
    path = tmp_path / "latin1.toml"
    path.write_bytes(text.replace("standard gravity", "standard gravity, 9.80665 m/s²").encode("latin-1"))
    with pytest.raises(ValueError, match=r"not UTF-8 text") as info:
        load_parameters(path)
    assert str(path) in str(info.value) and "\n" not in str(info.value)


@pytest.mark.parametrize("scale, message", [
    ({"axes.waist.motor": 2.0}, r"axes\.waist\.motor: cannot scale"),
    ({"workspace.required_points": 2.0}, r"workspace\.required_points: cannot scale"),
    ({"axes.waist": 2.0}, r"axes\.waist: cannot scale"),
    ({"geometry.la.value": 2.0}, r"geometry\.la\.value: cannot scale"),
    ({"bodies.payload_mass": "2"}, r"scale\['bodies\.payload_mass'\] must be a finite real number"),
    ({"bodies.payload_mass": True}, r"must be a finite real number"),
    ({"bodies.payload_mass": math.nan}, r"must be a finite real number"),
    ({"bodies.payload_mass": 1j}, r"must be a finite real number"),
    ([("bodies.payload_mass", 2.0)], r"scale must be a mapping"),
])
def test_scale_keys_must_be_numeric_entries(scale, message):
    """Check that a scale key that is not a numeric entry, or a factor that is not a real number, raises."""
    with pytest.raises(ValueError, match=message):
        load_parameters(scale=scale)


def test_scale_accepts_numpy_factors(params):
    """Check that a numpy real scalar is a factor like a float."""
    scaled = load_parameters(scale={"bodies.payload_mass": np.float32(1.5)})
    assert scaled.bodies.payload_mass_kg == pytest.approx(1.5 * params.bodies.payload_mass_kg, rel=1e-7)


# -- plausible ranges -----------------------------------------------------------------------------

def numeric_paths(params):
    return [path for path, _ in params.sources if path not in ("workspace.required_points",)
            and not path.endswith(".motor")]


def test_every_numeric_entry_has_a_plausible_range_around_its_value(params):
    """Check that plausible_range covers every numeric entry and holds the packaged value inside."""
    paths = numeric_paths(params)
    assert len(paths) == 106  # 6 geometry, 8 + 4 x 4 bodies, 18 or 19 per axis, 2 controller
    entries = {path: (value, unit) for path, value, unit, _ in parameter_entries()}
    for path in paths:
        low, high, unit = plausible_range(path)
        value, file_unit = entries[path]
        assert low < high and unit, path
        assert low <= value * FACTORS[file_unit] <= high, (path, value, file_unit, low, high)
    with pytest.raises(ValueError, match="path must be the dotted path of a numeric entry"):
        plausible_range("axes.waist.motor")


@pytest.mark.parametrize("side", ["above", "below"])
def test_every_entry_outside_its_range_is_rejected_naming_it(params, side):
    """Check, for each numeric entry, that a value 10x beyond its plausible range raises naming it and the range."""
    entries = {path: value for path, value, unit, _ in parameter_entries() if path in numeric_paths(params)}
    units = {path: unit for path, _, unit, _ in parameter_entries()}
    tested = 0
    for path, value in entries.items():
        low, high, _ = plausible_range(path)
        si = value * FACTORS[units[path]]
        # a positive factor keeps the sign: push a positive value past high or (low > 0) below low,
        # a negative one past its negative low
        if side == "above" and si > 0.0:
            factor = 10.0 * high / si
        elif side == "below" and si > 0.0 and low > 0.0:
            factor = low / si / 10.0
        elif side == "below" and si < 0.0:
            factor = 10.0 * low / si
        else:
            continue
        with pytest.raises(ValueError, match=re.escape(path) + ": ") as info:
            load_parameters(scale={path: factor})
        message = str(info.value)
        if "must be in" not in message:  # the fractions' own rule [0, 1] fires first
            assert "outside the plausible range [" in message, message
        tested += 1
    assert tested == (103 if side == "above" else 71), tested  # the entries with a bound on that side


FACTORS = {"m": 1.0, "mm": 1e-3, "kg": 1.0, "kg*m^2": 1.0, "kg*cm^2": 1e-4, "N*m": 1.0, "W": 1.0,
           "kW": 1e3, "r/min": RPM, "A": 1.0, "s": 1.0, "ms": 1e-3, "Hz": 1.0, "1/s": 1.0,
           "N*m*s/rad": 1.0, "1": 1.0, "deg": math.pi / 180, "m/s^2": 1.0}


@pytest.mark.parametrize("old, new, message", [
    # the absurd files
    ('period = { value = 1, unit = "ms"', 'period = { value = 1e6, unit = "ms"',
     r"controller\.period: 1e\+06 ms is outside the plausible range \[0\.05, 50\] ms"),
    ('current_bandwidth = { value = 1000, unit = "Hz", source = "assumed: typical current-loop bandwidth of a '
     'drive of this class" }\nvelocity_feedforward = { value = 1.0, unit = "1", source = "assumed: 100 %, as '
     'drives are set for contouring" }\ntorque_feedforward = { value = 1.0, unit = "1", source = "assumed: 100 %, '
     'as drives are set for contouring" }\n\n[axes.vertical]',
     'current_bandwidth = { value = 1e-9, unit = "Hz", source = "assumed: x" }\nvelocity_feedforward = '
     '{ value = 1.0, unit = "1", source = "assumed: 100 %, as drives are set for contouring" }\n'
     'torque_feedforward = { value = 1.0, unit = "1", source = "assumed: 100 %, as drives are set for '
     'contouring" }\n\n[axes.vertical]',
     r"axes\.waist\.current_bandwidth: 1e-09 Hz is outside the plausible range \[50, 20000\] Hz"),
    ('gravity = { value = 9.80665,', 'gravity = { value = 1e6,',
     r"controller\.gravity: 1e\+06 m/s\^2 is outside the plausible range \[9\.7, 9\.9\] m/s\^2"),
    ('rated_power = { value = 3.7, unit = "kW"', 'rated_power = { value = 0.001, unit = "kW"',
     r"axes\.waist\.rated_power: 0\.001 kW is outside the plausible range \[0\.01, 200\] kW"),
    ('rated_power = { value = 3.7, unit = "kW"', 'rated_power = { value = 0.5, unit = "kW"',
     r"axes\.waist\.rated_power: 500 W differs from rated_torque x rated_speed = 3769\.91 W by more than 10%"),
    # physics ties at the edge: 11 % off is refused (9 % is accepted, below)
    ('rated_power = { value = 2.0, unit = "kW"', 'rated_power = { value = 1.79, unit = "kW"',
     r"axes\.vertical\.rated_power: 1790 W differs from .* 2015\.86 W by more than 10%"),
    ('period = { value = 1, unit = "ms"', 'period = { value = 5, unit = "ms"',
     r"axes\.waist\.position_gain: position_gain x controller\.period = 40 1/s x 5 ms = 0\.2 exceeds 0\.1"),
    ('current_bandwidth = { value = 1000, unit = "Hz", source = "assumed: typical current-loop bandwidth of a '
     'drive of this class" }\nvelocity_feedforward = { value = 1.0, unit = "1", source = "assumed: 100 %, as '
     'drives are set for contouring" }\ntorque_feedforward = { value = 1.0, unit = "1", source = "assumed: 100 %, '
     'as drives are set for contouring" }\n\n[axes.vertical]',
     'current_bandwidth = { value = 100, unit = "Hz", source = "assumed: x" }\nvelocity_feedforward = '
     '{ value = 1.0, unit = "1", source = "assumed: 100 %, as drives are set for contouring" }\n'
     'torque_feedforward = { value = 1.0, unit = "1", source = "assumed: 100 %, as drives are set for '
     'contouring" }\n\n[axes.vertical]',
     r"axes\.waist\.current_bandwidth: 2 pi x current_bandwidth x velocity_integral_time = 6\.28 is below 10"),
    ('viscous_friction = { value = 2.0e-3,', 'viscous_friction = { value = 0.09,',
     r"axes\.waist\.viscous_friction: friction at the rated speed, .* = 19\.3496 N\*m, is not below the rated "
     r"torque 18 N\*m"),
])
def test_implausible_files_are_rejected(tmp_path, text, old, new, message):
    """Check the issue's absurd files and the physics ties: one line naming the field, value and bound."""
    path = write_variant(tmp_path, text, old, new)
    with pytest.raises(ValueError, match=message) as info:
        load_parameters(path)
    assert "\n" not in str(info.value) and str(path) in str(info.value), str(info.value)


def test_physics_ties_just_inside_their_tolerance_load(tmp_path, text):
    """Check that a rated power 9 % below torque x speed and position_gain x period = 0.1 load."""
    variant = text.replace('rated_power = { value = 2.0, unit = "kW"', 'rated_power = { value = 1.84, unit = "kW"')
    variant = variant.replace('period = { value = 1, unit = "ms"', 'period = { value = 2.5, unit = "ms"')
    path = tmp_path / "edge.toml"
    path.write_text(variant, encoding="utf-8")
    params = load_parameters(path)
    assert params.controller_period_s == pytest.approx(2.5e-3, rel=1e-15)


def test_table_1_ratings_agree_with_power_within_tolerance(params):
    """Check the tolerance's stated reason: Table 1's power is within 4.6 % of torque x speed."""
    for axis in params.axes:
        m = axis.motor
        deviation = abs(m.rated_power_w / (m.rated_torque_nm * m.rated_speed_rad_s) - 1.0)
        assert deviation < 0.046 < RATED_POWER_RTOL, (axis.name, deviation)


# the +-50 % variants of the sensitivity study the loader rejected before the plausible ranges:
# geometry that cannot close the triangle or reach a gate point, and fractions above 1
REJECTED_VARIANTS = {
    "geometry.la x 0.5", "geometry.lc x 0.5",
    "axes.vertical.stroke_max x 0.5", "axes.vertical.stroke_max x 1.5",
    "axes.horizontal.stroke_max x 0.5", "axes.horizontal.stroke_max x 1.5",
} | {f"axes.{axis}.{name} x 1.5" for axis in AXES
     for name in ("efficiency", "velocity_feedforward", "torque_feedforward")}


def test_sensitivity_variants_the_ranges_reject(params):
    """Check that the ranges reject no +-50 % variant of the study beyond the 18 rejected before them."""
    linked = {"geometry.la": ("geometry.la", "geometry.lb"), "geometry.lc": ("geometry.lc", "geometry.ld")}
    rejected = set()
    paths = [p for p in assumed_parameters() if p not in ("geometry.lb", "geometry.ld")]
    for path in paths:
        for factor in (0.5, 1.5):
            try:
                load_parameters(scale={p: factor for p in linked.get(path, (path,))})
            except ValueError:
                rejected.add(f"{path} x {factor:g}")
    assert len(paths) * 2 == 174
    assert rejected == REJECTED_VARIANTS, sorted(rejected ^ REJECTED_VARIANTS)


def test_plausible_false_allows_idealised_models_only():
    """Check that plausible=False takes negligible masses but keeps the sign and structure rules."""
    with pytest.raises(ValueError, match=r"bodies\.big_arm\.mass: 4\.5e-11 kg is outside the plausible range"):
        load_parameters(scale={"bodies.big_arm.mass": 1e-12})
    light = load_parameters(scale={"bodies.big_arm.mass": 1e-12}, plausible=False)
    assert light.bodies.big_arm.mass_kg == pytest.approx(45e-12, rel=1e-12)
    with pytest.raises(ValueError, match=r"bodies\.big_arm\.mass: must be > 0"):
        load_parameters(scale={"bodies.big_arm.mass": -1.0}, plausible=False)
    with pytest.raises(ValueError, match="plausible must be True or False"):
        load_parameters(plausible="no")
