# test_parameters.py - the palletizer's parameter file: contents, SI conversion, validation
"""The packaged parameter file loads, says where each value comes from, and bad files are rejected."""

import math
import re
from importlib import resources

import numpy as np
import pytest

from optaccel import dynamics
from optaccel.parameters import AXES, assumed_parameters, load_parameters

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
