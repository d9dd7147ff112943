# output.py - the files `optaccel reproduce` writes: atomic, byte-reproducible figures and CSV data
"""Writing the reproduction's files.

* :func:`atomic_write` -- every file is written to a temporary file in its
  own directory and renamed over the target (``os.replace``), so an
  interrupted, failed or concurrent run never leaves a truncated or empty
  file, and a symbolic link at the target is replaced, never followed.
* :func:`save_figure` -- PNG or SVG whose bytes depend only on the figure:
  no date in the SVG metadata and a fixed ``svg.hashsalt`` for its ids.
* :func:`figure_table` and :func:`write_csv` -- the traces behind Figs.
  8-12 as CSV with the unit of each column in the header row.

This module writes only; the experiments are in
:mod:`optaccel.experiments` and the drawings in :mod:`optaccel.figures`.
"""

from __future__ import annotations

import io
import os
import secrets
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["SVG_HASHSALT", "CSV_DIGITS", "FigureTable", "atomic_write", "save_figure", "figure_table", "write_csv"]

#: Salt of the ids matplotlib gives SVG clip paths and glyphs (random per run otherwise).
SVG_HASHSALT = "optaccel"

#: Significant digits of the numbers in the CSV files.
CSV_DIGITS = 9


def atomic_write(path, data):
    """Write bytes to a file so that it is complete or absent, never partial.

    Parameters
    ----------
    path : str or os.PathLike
        Target file; its directory must exist.  A symbolic link at the
        target is replaced by the file, not followed.
    data : bytes
        The file's whole content.

    Raises
    ------
    OSError
        When the temporary file cannot be written or renamed; the
        temporary file is removed and the target left as it was.
    """
    path = Path(path)
    # the name is chosen before the file exists, so that an interrupt at any point after os.open
    # still knows what to remove; O_EXCL never opens an existing file or follows a link, and the
    # mode 0o666 is reduced by the umask as for any new file
    temporary = path.parent / f".{path.name}.{secrets.token_hex(8)}.tmp"
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_BINARY", 0)
    try:
        fd = os.open(temporary, flags, 0o666)
    except FileExistsError:  # someone else's file: leave it alone
        raise
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise
    try:
        with os.fdopen(fd, "wb") as file:
            file.write(data)
            file.flush()
            os.fsync(file.fileno())
        os.replace(temporary, path)
    except BaseException:  # also KeyboardInterrupt: the temporary file must not stay behind
        temporary.unlink(missing_ok=True)
        raise


def save_figure(fig, path, *, dpi=150):
    """Save a figure as PNG or SVG, atomically and byte-reproducibly.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or os.PathLike
        Target file ending in ``.png`` or ``.svg``.
    dpi : float
        Resolution of the PNG [dots per inch].
    """
    import matplotlib

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".png", ".svg"):
        raise ValueError(f"path must end in .png or .svg, got {str(path)!r}")
    # the date would change the SVG on every run; PNG metadata carries no date by default
    metadata = {"Date": None} if suffix == ".svg" else {}
    buffer = io.BytesIO()
    with matplotlib.rc_context({"svg.hashsalt": SVG_HASHSALT}):
        fig.savefig(buffer, format=suffix[1:], dpi=dpi, metadata=metadata)
    atomic_write(path, buffer.getvalue())


@dataclass(frozen=True)
class FigureTable:
    """The traces behind one figure, one column per quantity.

    Attributes
    ----------
    columns : tuple of str
        Column headers, each ``"name [unit]"``.
    values : ndarray, shape (n, m)
        One row per simulation time, one column per entry of ``columns``.
    """

    columns: tuple
    values: np.ndarray


def figure_table(name, experiment):
    """The data of Fig. 8, 9, 10, 11 or 12 as a table.

    Parameters
    ----------
    name : str
        ``"fig8"`` ... ``"fig12"``.
    experiment : SingleAxisExperiment or GateExperiment
        :func:`optaccel.experiments.single_axis` for ``"fig8"``,
        :func:`optaccel.experiments.gate_move` for the others.

    Returns
    -------
    FigureTable
        Time [s], then for each profile kind (order of
        :data:`optaccel.experiments.KINDS`): for Fig. 9 the commanded and
        the simulated tool centre point ``x, y, z`` [m]; for the torque
        figures the commanded joint position, velocity and acceleration
        of the figure's axis [m or rad, per s, per s^2] and the simulated
        torque [% of rated].
    """
    from optaccel.experiments import FIGURE_AXES, KINDS
    from optaccel.parameters import AXES
    from optaccel.simulation import _sample_then_rest

    if name != "fig9" and name not in FIGURE_AXES:
        raise ValueError(f"name must be one of fig8 ... fig12, got {name!r}")
    time = experiment.moves[KINDS[0]].time_s
    columns, values = ["time [s]"], [time]
    if name == "fig9":
        for kind in KINDS:
            for label, path in (("commanded", experiment.commanded_path_m[kind]),
                                ("simulated", experiment.actual_path_m[kind])):
                for k, coordinate in enumerate("xyz"):
                    columns.append(f"{kind} {label} {coordinate} [m]")
                    values.append(path[:, k])
        return FigureTable(tuple(columns), np.column_stack(values))
    axis = FIGURE_AXES[name]
    index = AXES.index(axis)
    unit = "m" if axis in ("vertical", "horizontal") else "rad"
    for kind in KINDS:
        move = experiment.moves[kind]
        # the same sampling the simulation was driven by (held at rest after the move)
        position, velocity, acceleration = _sample_then_rest(move.joint_profiles[index], time)
        columns += [f"{kind} position [{unit}]", f"{kind} velocity [{unit}/s]",
                    f"{kind} acceleration [{unit}/s^2]", f"{kind} torque [% of rated]"]
        values += [position, velocity, acceleration, move.responses[axis].torque_pct]
    return FigureTable(tuple(columns), np.column_stack(values))


def write_csv(path, table):
    """Write a :class:`FigureTable` as CSV, atomically.

    Parameters
    ----------
    path : str or os.PathLike
        Target file.
    table : FigureTable
        Written as a header row of the column names (with units), then
        one row per sample, numbers with :data:`CSV_DIGITS` significant
        digits.
    """
    if not np.all(np.isfinite(table.values)):
        raise ValueError(f"table for {str(path)!r} has non-finite values")
    text = io.StringIO()
    text.write(",".join(table.columns) + "\n")
    np.savetxt(text, table.values, fmt=f"%.{CSV_DIGITS}g", delimiter=",")
    atomic_write(path, text.getvalue().encode("ascii"))
