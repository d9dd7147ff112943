# test_cli_reproduce.py - `optaccel reproduce`: JSON schema, files, subsets, errors, progress, run time
"""The ``reproduce`` command, run as a user would and in-process."""

import io
import json
import math
import os
import subprocess
import sys
import time

import pytest

from optaccel import experiments
from optaccel.cli import FIGURES, main

KINDS = {"traditional_t", "s_curve", "optimal_t"}


def run(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "optaccel", *args], text=True, timeout=120, **kwargs)


@pytest.fixture(scope="module")
def full_run(tmp_path_factory):
    directory = tmp_path_factory.mktemp("figures")
    start = time.perf_counter()
    result = run("reproduce", "--out", str(directory), "--json", capture_output=True)
    return result, directory, time.perf_counter() - start


def test_json_schema_is_exact(full_run):
    """Check that --json prints exactly one object with the documented keys and types."""
    result, _, _ = full_run
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""  # no progress bar with --json
    assert result.stdout.count("\n") == 1
    data = json.loads(result.stdout)
    assert list(data) == ["fig8", "fig9", "fig10", "fig11", "fig12"]
    axes = {"fig8": "horizontal", "fig10": "waist", "fig11": "horizontal", "fig12": "vertical"}
    for name, axis in axes.items():
        assert set(data[name]) == {"axis", "peak_torque_pct", "min_peak_torque_pct", "rigid_peak_torque_pct"}, name
        assert data[name]["axis"] == axis
        peaks = data[name]["peak_torque_pct"]
        assert set(peaks) == KINDS, name
        assert all(isinstance(v, float) and math.isfinite(v) and v > 0.0 for v in peaks.values()), name
    assert set(data["fig9"]) == {"duration_s", "max_via_point_error_mm"}
    assert data["fig9"]["duration_s"] == 8.0
    assert isinstance(data["fig9"]["max_via_point_error_mm"], float)
    assert 0.0 <= data["fig9"]["max_via_point_error_mm"] < 1.0


def test_json_numbers_are_the_experiments(full_run):
    """Check the printed numbers against the experiments' API (same computation, same floats)."""
    data = json.loads(full_run[0].stdout)
    assert data["fig8"]["peak_torque_pct"] == experiments.single_axis().peak_torque_pct()
    gate = experiments.gate_move()
    for name, axis in (("fig10", "waist"), ("fig11", "horizontal"), ("fig12", "vertical")):
        assert data[name]["peak_torque_pct"] == gate.peak_torque_pct(axis)
    assert data["fig9"]["max_via_point_error_mm"] == gate.max_via_point_error_mm


def test_every_figure_is_written_as_png_and_svg(full_run):
    """Check the ten files: PNG signature and SVG text for each figure."""
    _, directory, _ = full_run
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


def test_table_output_without_json(tmp_path):
    """Check the human-readable summary and that a pipe gets no progress bar."""
    result = run("reproduce", "fig8", "fig9", "--out", str(tmp_path), capture_output=True)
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


def test_unwritable_out_exits_2_one_line(tmp_path):
    """Check that an --out that cannot be a directory is a one-line error, exit 2."""
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    result = run("reproduce", "fig8", "--out", str(blocker / "figures"), capture_output=True)
    assert result.returncode == 2, result
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr
    assert "--out" in result.stderr
