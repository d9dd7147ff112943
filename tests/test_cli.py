# test_cli.py - the optaccel command line: output, JSON, exit codes, one-line errors
"""The command line, run as a user would (``python -m optaccel``) and in-process."""

import io
import json
import math
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from optaccel import plan
from optaccel.cli import EXIT_STATUS, main, parse_number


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


# -- strict numbers ------------------------------------------------------------------------------

@pytest.mark.parametrize("text", ["1_0", "0x10", " 2", "2 ", "nan", "", "1e", "--2", "1.2.3", "١",
                                  "1e400", "-1e400", "1e-400", "infinit", "1,5"])
def test_tf_outside_the_number_grammar_is_exit_2(text):
    """Check that --tf values float() would take (or mangle) are refused, naming --tf."""
    result = run("plan", "--theta0", "0", "--thetaf", "1", "--tf", text, "--vmax", "2", "--amax", "4")
    assert result.returncode == 2, (text, result)
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr
    assert "--tf" in result.stderr and result.stdout == "", (text, result.stderr)


@pytest.mark.parametrize("text, value", [("2", 2.0), ("+2", 2.0), ("-1e-3", -1e-3), (".5E2", 50.0),
                                         ("5.", 5.0), ("0", 0.0), ("-0.0", -0.0), ("0e-500", 0.0),
                                         ("1.7976931348623157e308", 1.7976931348623157e308),
                                         ("5e-324", 5e-324), ("INF", math.inf), ("-Infinity", -math.inf)])
def test_parse_number_accepts_the_grammar(text, value):
    """Check the grammar's accepted forms against the value float() gives them."""
    assert parse_number(text) == value, text
    assert math.copysign(1.0, parse_number(text)) == math.copysign(1.0, value), text


def test_parse_number_agrees_with_float_on_random_decimals():
    """Check 20 000 seeded random decimal strings: parsed exactly as float() parses them."""
    rng = np.random.default_rng(9)
    n = 20_000
    signs = rng.choice(["", "-", "+"], n)
    whole, fraction, exponent = rng.integers(0, 10**6, n), rng.integers(0, 10**6, n), rng.integers(-300, 300, n)
    for sign, w, f, e in zip(signs, whole, fraction, exponent, strict=True):
        text = f"{sign}{w}.{f:06d}e{e}"
        assert parse_number(text) == float(text), text


# -- output failures and exit codes ----------------------------------------------------------------

def test_non_finite_plan_is_an_error_not_nan_json():
    """Check that a move whose planned fields overflow exits 2 instead of printing NaN (invalid JSON)."""
    result = run("plan", "--theta0", "0", "--thetaf", "0", "--tf", "1", "--vmax", "1e308", "--amax", "1",
                 "--v0", "1e308", "--vf", "1e308", "--json")
    assert result.returncode == 2, result
    assert result.stdout == "" and "NaN" not in result.stdout
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr


@pytest.mark.parametrize("args", [["plan", *MOVE, "--json"], ["plan", *MOVE], ["--help"], ["--version"]])
def test_broken_pipe_is_an_io_error(args):
    """Check that a closed pipe on stdout (as `| head -c 0`) is exit 3 with one line, no traceback."""
    read_end, write_end = os.pipe()
    os.close(read_end)  # the reader is gone before the first write: EPIPE for certain
    try:
        result = subprocess.run([sys.executable, "-m", "optaccel", *args],
                                stdout=write_end, stderr=subprocess.PIPE, text=True, timeout=60)
    finally:
        os.close(write_end)
    assert result.returncode == 3, result
    assert result.stderr == "optaccel: I/O error: cannot write to standard output: Broken pipe\n"


def test_full_disk_is_an_io_error():
    """Check that stdout on /dev/full is exit 3 with one line naming the cause."""
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full on this system")
    with open("/dev/full", "w") as full:
        result = subprocess.run([sys.executable, "-m", "optaccel", "plan", *MOVE], stdout=full,
                                stderr=subprocess.PIPE, text=True, timeout=60)
    assert result.returncode == 3, result
    assert result.stderr == "optaccel: I/O error: cannot write to standard output: No space left on device\n"


def test_closed_stdout_is_an_io_error():
    """Check that a closed stdout (`>&-`, so sys.stdout is None) is exit 3 with one line."""
    command = f"exec {shlex.quote(sys.executable)} -m optaccel plan {' '.join(MOVE)} >&-"
    result = subprocess.run(["sh", "-c", command], capture_output=True, text=True, timeout=60)
    assert result.returncode == 3, result
    assert result.stderr == "optaccel: I/O error: cannot write to standard output: it is closed\n"


def test_help_documents_every_exit_status():
    """Check that --help (exit 0) lists each exit status of EXIT_STATUS with its meaning."""
    for args in (["--help"], ["plan", "--help"], ["reproduce", "--help"]):
        result = run(*args)
        assert result.returncode == 0, (args, result)
        for code, meaning in EXIT_STATUS.items():
            assert re.search(rf"^  {code} +{re.escape(meaning)}$", result.stdout, flags=re.M), (args, code)
    assert set(EXIT_STATUS) == {0, 1, 2, 3, 4, 130}


def test_readme_documents_every_exit_status():
    """Check that the README's command-line section lists the same exit statuses."""
    readme = (Path(__file__).parents[1] / "README.md").read_text(encoding="utf-8")
    for code in EXIT_STATUS:
        assert re.search(rf"^\| {code} \| \S", readme, flags=re.M), code


def test_help_and_version_return_from_main():
    """Check that main() returns 0 for --version instead of raising SystemExit."""
    assert main(["--version"]) == 0


def test_internal_error_is_one_line(monkeypatch):
    """Check that an unexpected exception is exit 4 with one line, not a traceback."""
    import optaccel.cli

    def broken(*args, **kwargs):
        raise RuntimeError("boom\nsecond line")

    monkeypatch.setattr(optaccel.cli, "plan", broken)
    monkeypatch.delenv("OPTACCEL_TRACEBACK", raising=False)
    err = io.StringIO()
    assert main(["plan", *MOVE], out=io.StringIO(), err=err) == 4
    assert err.getvalue() == "optaccel: internal error (please report it): RuntimeError: boom second line\n"
    monkeypatch.setenv("OPTACCEL_TRACEBACK", "1")
    with pytest.raises(RuntimeError, match="boom"):
        main(["plan", *MOVE], out=io.StringIO(), err=io.StringIO())


def test_interrupt_is_exit_130(monkeypatch):
    """Check that Ctrl-C (KeyboardInterrupt) anywhere in a command is exit 130 with one line."""
    import optaccel.cli

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(optaccel.cli, "plan", interrupted)
    err = io.StringIO()
    assert main(["plan", *MOVE], out=io.StringIO(), err=err) == 130
    assert err.getvalue() == "optaccel: interrupted\n"
