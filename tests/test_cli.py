# test_cli.py - the optaccel command line: output, JSON, exit codes, one-line errors
"""The command line, run as a user would (``python -m optaccel``) and in-process."""

import io
import json
import subprocess
import sys

import pytest

from optaccel import plan
from optaccel.cli import main


def run(*args):
    return subprocess.run([sys.executable, "-m", "optaccel", *args], capture_output=True, text=True,
                          timeout=60)


MOVE = ["--theta0", "0", "--thetaf", "1", "--tf", "1", "--vmax", "1.5", "--amax", "10"]


def test_plan_table():
    """Check the table output of a trapezoid."""
    result = run("plan", *MOVE)
    assert result.returncode == 0, result.stderr
    lines = dict(line.split(None, 1) for line in result.stdout.strip().splitlines())
    assert lines["case"].strip() == "trapezoid"
    assert float(lines["a"].split()[0]) == pytest.approx(4.5, rel=1e-12)
    assert float(lines["t1"].split()[0]) == pytest.approx(1 / 3, rel=1e-11)


def test_plan_json_matches_the_api():
    """Check that --json prints one object with case, t1, t2, tf, a, vc equal to plan()."""
    out = io.StringIO()
    assert main(["plan", *MOVE, "--v0", "0.2", "--vf", "-0.3", "--json"], out=out) == 0
    data = json.loads(out.getvalue())
    assert set(data) == {"case", "t1", "t2", "tf", "a", "vc"}
    p = plan(0, 1, 1, vmax=1.5, amax=10, v0=0.2, vf=-0.3)
    assert data == {"case": p.case, "t1": p.t1, "t2": p.t2, "tf": p.tf, "a": p.a, "vc": p.vc}
    assert out.getvalue().count("\n") == 1


def test_infeasible_exit_1_with_the_minimum_time():
    """Check that an infeasible move exits 1 with one line naming the shortest feasible time."""
    result = run("plan", "--theta0", "0", "--thetaf", "1", "--tf", "0.5", "--vmax", "10", "--amax", "4")
    assert result.returncode == 1
    assert result.stdout == ""
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert "shortest feasible tf is 1 s" in result.stderr and "acceleration limit" in result.stderr


@pytest.mark.parametrize("args, needle", [
    (["plan", "--theta0", "0", "--thetaf", "1", "--tf", "-1", "--vmax", "1", "--amax", "1"], "tf"),
    (["plan", "--theta0", "nan", "--thetaf", "1", "--tf", "1", "--vmax", "1", "--amax", "1"], "theta0"),
    (["plan", "--theta0", "0", "--thetaf", "1", "--tf", "1", "--vmax", "1", "--amax", "1", "--v0", "3"], "v0"),
    (["plan", "--theta0", "x", "--thetaf", "1", "--tf", "1", "--vmax", "1", "--amax", "1"], "theta0"),
    (["plan", "--theta0", "0", "--tf", "1", "--vmax", "1", "--amax", "1"], "thetaf"),
    (["plan", *MOVE, "--bogus", "1"], "bogus"),
    (["frobnicate"], "frobnicate"),
    ([], "COMMAND"),
])
def test_invalid_input_exit_2_one_line(args, needle):
    """Check that bad input exits 2 with a one-line message naming the problem, no traceback."""
    result = run(*args)
    assert result.returncode == 2, result
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr
    assert needle in result.stderr
    assert result.stdout == ""


def test_console_script_is_installed():
    """Check that the optaccel console script runs (the venv's bin directory)."""
    from pathlib import Path
    script = Path(sys.executable).with_name("optaccel")
    assert script.exists()
    result = subprocess.run([str(script), "--version"], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0 and result.stdout.startswith("optaccel ")


@pytest.mark.parametrize("flag, value", [("--v0", "-1e-3"), ("--thetaf", "-1e-1"), ("--vf", "-.5E-1"),
                                         ("--theta0", "-2e-1")])
def test_negative_numbers_in_scientific_notation(flag, value):
    """Check that -1e-3 is read as a number, not as an option (argparse alone refuses it)."""
    args = {"--theta0": "0", "--thetaf": "1", "--tf": "2", "--vmax": "0.8", "--amax": "2"}
    args[flag] = value
    out = io.StringIO()
    assert main(["plan", *[x for kv in args.items() for x in kv], "--json"], out=out) == 0
    data = json.loads(out.getvalue())
    move = {k.strip("-"): float(v) for k, v in args.items()}
    assert data["a"] == plan(**move).a


def test_readme_names_are_reachable_after_import_optaccel():
    """Check that the README's calls work after a plain `import optaccel`."""
    code = ("import optaccel; optaccel.paper.plan_as_printed(0.0, 1.0, 2.0, vmax=0.8, amax=2.0);"
            "optaccel.min_time(0.0, 1.0, vmax=0.8, amax=2.0)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
