# test_output.py - atomic, reproducible files: what `optaccel reproduce` relies on
"""Atomic writes leave a whole file or the old one; figures are byte-reproducible."""

import errno
import os

import matplotlib
import numpy as np
import pytest

from optaccel import output
from optaccel.output import FigureTable, atomic_write, save_figure, write_csv

matplotlib.use("Agg")


def leftovers(directory):
    return sorted(p.name for p in directory.iterdir() if p.name.startswith("."))


def test_atomic_write_replaces_the_file(tmp_path):
    """Check that the target gets the new bytes and no temporary file stays."""
    target = tmp_path / "a.bin"
    target.write_bytes(b"old")
    atomic_write(target, b"new content")
    assert target.read_bytes() == b"new content" and leftovers(tmp_path) == []


@pytest.mark.parametrize("failure", [KeyboardInterrupt(), OSError(errno.ENOSPC, "No space left on device")])
def test_failure_mid_write_keeps_the_old_file(tmp_path, monkeypatch, failure):
    """Check that Ctrl-C or a full disk while writing leaves the old file whole and no temporary file."""
    target = tmp_path / "a.bin"
    target.write_bytes(b"old")

    def fail(fd):
        raise failure

    monkeypatch.setattr(output.os, "fsync", fail)
    with pytest.raises(type(failure)):
        atomic_write(target, b"x" * 100_000)
    assert target.read_bytes() == b"old" and leftovers(tmp_path) == [], leftovers(tmp_path)


def test_failure_before_any_file_leaves_nothing(tmp_path, monkeypatch):
    """Check that an interrupt at the rename leaves no target and no temporary file."""
    def fail(source, destination):
        raise KeyboardInterrupt

    monkeypatch.setattr(output.os, "replace", fail)
    with pytest.raises(KeyboardInterrupt):
        atomic_write(tmp_path / "b.bin", b"data")
    assert list(tmp_path.iterdir()) == []


def test_symlink_is_replaced_not_followed(tmp_path):
    """Check that a symlink at the target is replaced; the file it points to is unchanged."""
    outside = tmp_path / "outside"
    outside.write_bytes(b"keep")
    inside = tmp_path / "out"
    inside.mkdir()
    (inside / "f.svg").symlink_to(outside)
    atomic_write(inside / "f.svg", b"<svg/>")
    assert outside.read_bytes() == b"keep"
    assert not (inside / "f.svg").is_symlink() and (inside / "f.svg").read_bytes() == b"<svg/>"


def small_figure():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1, 2], [0, 1, 0], label="line")
    ax.fill_between([0, 1], [0, 1], alpha=0.2)  # a clip path: its id is random without the salt
    ax.legend()
    return fig


def test_save_figure_is_byte_reproducible(tmp_path):
    """Check that two figures drawn alike give identical PNG and SVG bytes, with no date in the SVG."""
    import matplotlib.pyplot as plt

    for run in ("one", "two"):
        fig = small_figure()
        try:
            for suffix in ("png", "svg"):
                save_figure(fig, tmp_path / f"{run}.{suffix}")
        finally:
            plt.close(fig)
    for suffix in ("png", "svg"):
        assert (tmp_path / f"one.{suffix}").read_bytes() == (tmp_path / f"two.{suffix}").read_bytes(), suffix
    svg = (tmp_path / "one.svg").read_text(encoding="utf-8")
    assert "<dc:date>" not in svg and "clip-path" in svg


def test_save_figure_refuses_other_formats(tmp_path):
    """Check that a suffix other than .png or .svg is a ValueError naming the path."""
    with pytest.raises(ValueError, match=r"path must end in \.png or \.svg"):
        save_figure(None, tmp_path / "f.pdf")


def test_write_csv_header_and_digits(tmp_path):
    """Check the CSV: the header row, then 9 significant digits per number."""
    table = FigureTable(("time [s]", "x [m]"), np.array([[0.0, 1 / 3], [0.25, -2e-7]]))
    write_csv(tmp_path / "t.csv", table)
    assert (tmp_path / "t.csv").read_text(encoding="ascii") == "time [s],x [m]\n0,0.333333333\n0.25,-2e-07\n"


def test_write_csv_refuses_non_finite_values(tmp_path):
    """Check that a NaN in the table is a ValueError and no file is written."""
    table = FigureTable(("time [s]",), np.array([[np.nan]]))
    with pytest.raises(ValueError, match="non-finite"):
        write_csv(tmp_path / "t.csv", table)
    assert list(tmp_path.iterdir()) == []


def test_figure_table_refuses_other_figures():
    """Check that figure_table names its argument for a figure without data."""
    with pytest.raises(ValueError, match="name must be one of fig8"):
        output.figure_table("fig7", None)


def test_mode_follows_the_umask(tmp_path):
    """Check that the file's mode is what open() would give (mkstemp alone gives 0600)."""
    atomic_write(tmp_path / "m", b"")
    mask = os.umask(0o022)
    os.umask(mask)
    assert (tmp_path / "m").stat().st_mode & 0o777 == 0o666 & ~mask


def test_concurrent_writers_leave_one_whole_file(tmp_path):
    """Check that 8 threads writing one target 25 times each leave one writer's whole content, no leftovers."""
    from concurrent.futures import ThreadPoolExecutor

    target = tmp_path / "shared.bin"
    payloads = [bytes([k]) * (50_000 + k) for k in range(8)]

    def writer(payload):
        for _ in range(25):
            atomic_write(target, payload)
            assert target.read_bytes() in payloads

    with ThreadPoolExecutor(8) as pool:
        list(pool.map(writer, payloads))
    assert target.read_bytes() in payloads and leftovers(tmp_path) == []
