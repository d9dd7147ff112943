# test_cli_reproduce.py - `optaccel reproduce`: JSON schema, files, subsets, errors, progress, run time
"""The ``reproduce`` command, run as a user would and in-process."""

import io
import json
import math
import os
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from optaccel import experiments
from optaccel.cli import FIGURES, main

KINDS = {"traditional_t", "s_curve", "optimal_t"}


def run(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "optaccel", *args], text=True, timeout=120, **kwargs)


@pytest.fixture(scope="module")
def full_run(tmp_path_factory):
    """One run of every figure, with --data; (result, figure directory, seconds, data directory)."""
    directory = tmp_path_factory.mktemp("figures")
    data = tmp_path_factory.mktemp("data")
    start = time.perf_counter()
    result = run("reproduce", "--out", str(directory), "--data", str(data), "--json", capture_output=True)
    return result, directory, time.perf_counter() - start, data


@pytest.fixture(scope="module")
def partial_run(tmp_path_factory):
    """A second run, of fig8 and fig9 only, with the table output: (result, directory)."""
    directory = tmp_path_factory.mktemp("partial")
    return run("reproduce", "fig8", "fig9", "--out", str(directory), capture_output=True), directory


def test_json_schema_is_exact(full_run):
    """Check that --json prints exactly one object with the documented keys and types."""
    result = full_run[0]
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""  # no progress bar with --json
    assert result.stdout.count("\n") == 1
    data = json.loads(result.stdout)
    assert list(data) == ["fig8", "fig9", "fig10", "fig11", "fig12"]
    axes = {"fig8": "horizontal", "fig10": "waist", "fig11": "horizontal", "fig12": "vertical"}
    for name, axis in axes.items():
        assert set(data[name]) == {"axis", "peak_torque_pct", "min_peak_torque_pct", "rigid_peak_torque_pct",
                                   "beyond_peak_torque_pct"}, name
        assert set(data[name]["rigid_peak_torque_pct"]) == KINDS | {"optimal_s"}, name
        assert set(data[name]["beyond_peak_torque_pct"]) == {"optimal_s"}, name
        # the bound is below every profile's rigid peak, the paper's and the optimal S
        assert all(data[name]["min_peak_torque_pct"] <= v for v in data[name]["rigid_peak_torque_pct"].values())
        assert data[name]["axis"] == axis
        peaks = data[name]["peak_torque_pct"]
        assert set(peaks) == KINDS, name
        assert all(isinstance(v, float) and math.isfinite(v) and v > 0.0 for v in peaks.values()), name
    assert set(data["fig9"]) == {"duration_s", "max_via_point_error_mm"}
    assert data["fig9"]["duration_s"] == 8.0
    assert isinstance(data["fig9"]["max_via_point_error_mm"], float)
    assert 0.0 <= data["fig9"]["max_via_point_error_mm"] < 1.0


@pytest.fixture(scope="module")
def single():
    return experiments.single_axis()


@pytest.fixture(scope="module")
def gate():
    return experiments.gate_move()


def test_json_numbers_are_the_experiments(full_run, single, gate):
    """Check the printed numbers against the experiments' API (same computation, same floats)."""
    data = json.loads(full_run[0].stdout)
    assert data["fig8"]["peak_torque_pct"] == single.peak_torque_pct()
    for name, axis in (("fig10", "waist"), ("fig11", "horizontal"), ("fig12", "vertical")):
        assert data[name]["peak_torque_pct"] == gate.peak_torque_pct(axis)
    assert data["fig9"]["max_via_point_error_mm"] == gate.max_via_point_error_mm


def test_every_figure_is_written_as_png_and_svg(full_run):
    """Check the ten files: PNG signature and SVG text for each figure."""
    directory = full_run[1]
    assert sorted(p.name for p in directory.iterdir()) == sorted(
        f"{name}{suffix}" for name in FIGURES for suffix in (".png", ".svg"))
    for name in FIGURES:
        assert (directory / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert "<svg" in (directory / f"{name}.svg").read_text(encoding="utf-8")[:2000]


def test_whole_run_takes_at_most_60_s(full_run):
    """Check the brief's time budget for all figures (measured around the subprocess)."""
    assert full_run[2] <= 60.0


def test_named_figures_only(tmp_path):
    """Check that naming figures runs and reports only those; no bar when stdout is not a terminal."""
    out, err = io.StringIO(), io.StringIO()
    assert main(["reproduce", "fig10", "fig8", "--out", str(tmp_path), "--json"], out=out, err=err) == 0
    assert list(json.loads(out.getvalue())) == ["fig8", "fig10"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig10.png", "fig10.svg", "fig8.png", "fig8.svg"]
    assert err.getvalue() == ""


def test_table_output_without_json(partial_run):
    """Check the human-readable summary and that a pipe gets no progress bar."""
    result, tmp_path = partial_run
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    lines = result.stdout.strip().splitlines()
    assert lines[0].startswith("fig8") and "optimal_t" in lines[0] and "%" in lines[0]
    assert lines[1].startswith("fig9") and "mm" in lines[1]
    assert lines[-1] == f"wrote 4 files to {tmp_path}"


def test_progress_bar_on_a_terminal(tmp_path):
    """Check that a terminal on stdout gets a progress bar (on stderr)."""
    primary, secondary = os.openpty()
    try:
        result = run("reproduce", "fig8", "--out", str(tmp_path), stdout=secondary,
                     stderr=subprocess.PIPE)
    finally:
        os.close(secondary)
        os.close(primary)
    assert result.returncode == 0, result.stderr
    assert "step" in result.stderr and "%" in result.stderr, result.stderr


@pytest.mark.parametrize("args, needle", [
    (["reproduce", "fig13"], "fig13"),
    (["reproduce", "fig8", "--bogus"], "bogus"),
])
def test_usage_errors_exit_2_one_line(args, needle, tmp_path):
    """Check that an unknown figure or option exits 2 with one line and no traceback."""
    result = run(*args, "--out", str(tmp_path), capture_output=True)
    assert result.returncode == 2, result
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr
    assert needle in result.stderr
    assert result.stdout == ""
    assert list(tmp_path.iterdir()) == []


def test_unwritable_out_exits_3_one_line(tmp_path):
    """Check that an --out that cannot be a directory is a one-line I/O error, exit 3."""
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    result = run("reproduce", "fig8", "--out", str(blocker / "figures"), capture_output=True)
    assert result.returncode == 3, result
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr
    assert "--out" in result.stderr


# -- reproducible, atomic files -------------------------------------------------------------------

def test_two_runs_write_identical_bytes(full_run, partial_run):
    """Check that two runs of reproduce write byte-identical PNG and SVG files (fig8 and fig9)."""
    result, second = partial_run
    assert result.returncode == 0, result.stderr
    first = full_run[1]
    for name in ("fig8.png", "fig8.svg", "fig9.png", "fig9.svg"):
        assert (first / name).read_bytes() == (second / name).read_bytes(), name
    svg = (first / "fig9.svg").read_text(encoding="utf-8")
    assert "<dc:date>" not in svg


def complete(path):
    """True if a figure file is whole: a PNG ends with its IEND chunk, an SVG with </svg>."""
    data = path.read_bytes()
    if path.suffix == ".png":
        return data[:8] == b"\x89PNG\r\n\x1a\n" and data[-12:-4] == b"\x00\x00\x00\x00IEND"
    return data.rstrip().endswith(b"</svg>")


def test_every_file_is_complete_with_the_default_mode(full_run):
    """Check that the files are whole, no temporary file is left, and the mode is what open() gives."""
    umask = os.umask(0o022)
    os.umask(umask)
    for directory in (full_run[1], full_run[3]):
        for path in directory.iterdir():
            assert not path.name.startswith("."), path
            assert path.stat().st_mode & 0o777 == 0o666 & ~umask, (path, oct(path.stat().st_mode))
            if path.suffix != ".csv":
                assert complete(path), path


def test_ctrl_c_exits_130_and_leaves_no_partial_file(tmp_path):
    """Check SIGINT during reproduce: exit 130, one line, only whole files, no temporary file.

    The signal is sent once fig8's files exist, while the gate move is computed.
    """
    # a user's Ctrl-C: SIGINT at its default in the child, even where this test runs with it ignored
    # (a background job of a non-interactive shell ignores SIGINT, and Python keeps it ignored)
    process = subprocess.Popen([sys.executable, "-m", "optaccel", "reproduce", "--out", str(tmp_path)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    while not (tmp_path / "fig8.svg").exists() and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    process.send_signal(signal.SIGINT)
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, (process.returncode, stderr)
    assert stderr == "optaccel: interrupted\n" and stdout == ""
    names = sorted(p.name for p in tmp_path.iterdir())
    assert {"fig8.png", "fig8.svg"} <= set(names) and "fig12.svg" not in names, names
    for path in tmp_path.iterdir():
        assert not path.name.startswith(".") and complete(path), path


def test_symlinks_in_out_are_replaced_not_followed(tmp_path):
    """Check that a symlink at a target in --out is replaced by the file; its target is untouched."""
    outside = tmp_path / "outside.txt"
    outside.write_text("keep me")
    figures = tmp_path / "figures"
    figures.mkdir()
    (figures / "fig8.png").symlink_to(outside)
    (figures / "fig8.svg").symlink_to(tmp_path / "missing.svg")
    assert main(["reproduce", "fig8", "--out", str(figures), "--json"], out=io.StringIO()) == 0
    assert outside.read_text() == "keep me" and not (tmp_path / "missing.svg").exists()
    for name in ("fig8.png", "fig8.svg"):
        assert not (figures / name).is_symlink() and complete(figures / name), name


def test_write_failure_is_an_io_error_exit_3(tmp_path):
    """Check that a target that cannot be replaced (a directory) is exit 3 naming it, nothing left over."""
    (tmp_path / "fig8.png").mkdir()
    err = io.StringIO()
    assert main(["reproduce", "fig8", "--out", str(tmp_path)], out=io.StringIO(), err=err) == 3
    message = err.getvalue()
    assert message.startswith("optaccel: I/O error: cannot write ") and "fig8.png" in message, message
    assert message.count("\n") == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig8.png"]


@pytest.mark.parametrize("option", ["--out", "--data"])
def test_empty_directory_name_is_refused(option, tmp_path):
    """Check that --out "" and --data "" are usage errors (exit 2), before any experiment runs."""
    args = ["reproduce", "fig8", "--out", str(tmp_path), option, ""]
    err = io.StringIO()
    assert main(args, out=io.StringIO(), err=err) == 2
    assert f"{option} must name a directory" in err.getvalue() and err.getvalue().count("\n") == 1
    assert list(tmp_path.iterdir()) == []


# -- the figures' data ----------------------------------------------------------------------------

def read_csv(path):
    """Header and values of a CSV written by --data."""
    with open(path, encoding="ascii") as file:
        header = file.readline().rstrip("\n").split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1)


def test_data_files_and_headers(full_run):
    """Check that --data writes one CSV per figure whose header names every column with a unit."""
    data = full_run[3]
    assert sorted(p.name for p in data.iterdir()) == sorted(f"{name}.csv" for name in FIGURES)
    for name in FIGURES:
        header, values = read_csv(data / f"{name}.csv")
        assert header[0] == "time [s]", name
        assert all(re.fullmatch(r"[a-z_]+( [a-z]+)* \[[^\]]+\]", column) for column in header), (name, header)
        assert values.shape[1] == len(header) == (19 if name == "fig9" else 13), (name, values.shape)
        assert np.all(np.diff(values[:, 0]) > 0), name
    header, _ = read_csv(data / "fig10.csv")
    assert header[1:5] == ["traditional_t position [rad]", "traditional_t velocity [rad/s]",
                           "traditional_t acceleration [rad/s^2]", "traditional_t torque [% of rated]"]


def test_data_torque_peaks_are_the_json_peaks(full_run):
    """Check that each torque column's largest |value| is the printed peak (to the CSV's 9 digits)."""
    summary = json.loads(full_run[0].stdout)
    for name in ("fig8", "fig10", "fig11", "fig12"):
        header, values = read_csv(full_run[3] / f"{name}.csv")
        for kind, peak in summary[name]["peak_torque_pct"].items():
            column = values[:, header.index(f"{kind} torque [% of rated]")]
            np.testing.assert_allclose(np.max(np.abs(column)), peak, rtol=1e-8, err_msg=f"{name} {kind}")


def test_data_commanded_motion_is_consistent(full_run, single):
    """Check the commanded traces: fig8 goes from theta0 to thetaf, velocity is the position's slope."""
    move = single
    header, values = read_csv(full_run[3] / "fig8.csv")
    time_s = values[:, 0]
    for kind in KINDS:
        position = values[:, header.index(f"{kind} position [m]")]
        velocity = values[:, header.index(f"{kind} velocity [m/s]")]
        acceleration = values[:, header.index(f"{kind} acceleration [m/s^2]")]
        np.testing.assert_allclose([position[0], position[-1]], [move.theta0, move.thetaf], atol=1e-9,
                                   err_msg=kind)
        # trapezoidal integration of the sampled velocity and acceleration (independent of sample())
        np.testing.assert_allclose(position[0] + np.concatenate(
            ([0.0], np.cumsum(np.diff(time_s) * (velocity[1:] + velocity[:-1]) / 2))), position,
            atol=2e-6, err_msg=kind)
        np.testing.assert_allclose(velocity[0] + np.concatenate(
            ([0.0], np.cumsum(np.diff(time_s) * (acceleration[1:] + acceleration[:-1]) / 2))), velocity,
            atol=2e-4, err_msg=kind)


def test_data_tool_paths_pass_the_gate_points(full_run, gate):
    """Check fig9's data: the commanded paths start at pick, end at place; the simulated ones follow."""
    header, values = read_csv(full_run[3] / "fig9.csv")
    for kind in KINDS:
        for label in ("commanded", "simulated"):
            columns = [header.index(f"{kind} {label} {c} [m]") for c in "xyz"]
            path = values[:, columns]
            np.testing.assert_allclose(path[0], gate.points[0, :3], atol=1e-6, err_msg=f"{kind} {label}")
            np.testing.assert_allclose(path[-1], gate.points[-1, :3], atol=1e-6, err_msg=f"{kind} {label}")
        commanded = values[:, [header.index(f"{kind} commanded {c} [m]") for c in "xyz"]]
        simulated = values[:, [header.index(f"{kind} simulated {c} [m]") for c in "xyz"]]
        assert np.max(np.linalg.norm(commanded - simulated, axis=1)) < 2e-3, kind
