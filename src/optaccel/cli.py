# cli.py - the `optaccel` command line
"""Command line of optaccel: ``optaccel plan ...``, ``optaccel reproduce ...``.

Exit status (:data:`EXIT_STATUS`): 0 success, 1 infeasible move (the
one-line message gives the shortest feasible time), 2 invalid input or
usage, 3 I/O error (broken pipe, full disk, unwritable directory), 4
internal error (a bug), 130 interrupted.  Errors are one line on standard
error, never a traceback (``OPTACCEL_TRACEBACK=1`` shows the traceback of
an internal error).  Numbers are parsed by one strict grammar
(:func:`parse_number`), not by :class:`float`, which also takes ``1_0``
and ``" 2"``.

This module holds argument handling and printing only: the planning is in
:mod:`optaccel.planner`, the experiments in :mod:`optaccel.experiments`,
the file writing in ``optaccel.output``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from functools import partial
from pathlib import Path

from optaccel import __version__
from optaccel.planner import InfeasibleError, plan

__all__ = ["main", "parse_number", "FIGURES", "EXIT_STATUS"]

#: Figures that ``optaccel reproduce`` makes.
FIGURES = ("fig8", "fig9", "fig10", "fig11", "fig12")

EXIT_OK = 0
EXIT_INFEASIBLE = 1
EXIT_INVALID = 2
EXIT_IO = 3
EXIT_INTERNAL = 4
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report it

#: Exit status -> meaning, as printed by ``optaccel --help``.
EXIT_STATUS = {
    EXIT_OK: "success",
    EXIT_INFEASIBLE: "the move is infeasible (the message gives the shortest feasible tf)",
    EXIT_INVALID: "invalid input or usage",
    EXIT_IO: "I/O error: an output cannot be written (broken pipe, full disk, unwritable directory)",
    EXIT_INTERNAL: "internal error, a bug: please report it (OPTACCEL_TRACEBACK=1 shows the traceback)",
    EXIT_INTERRUPTED: "interrupted (Ctrl-C); no partial file is left behind",
}

_EPILOG = "exit status:\n" + "\n".join(f"  {code:<4} {text}" for code, text in EXIT_STATUS.items())

# The grammar of a number on the command line: decimal or scientific notation with an optional
# sign, or inf; ASCII digits only (Python's float() also takes "1_0", " 2", "nan" and "١").
_UNSIGNED = r"(?:(?P<mantissa>[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?|inf|infinity)"
_NUMBER = re.compile(rf"[-+]?{_UNSIGNED}\Z", re.IGNORECASE)
_NEGATIVE_NUMBER = re.compile(rf"-{_UNSIGNED}\Z", re.IGNORECASE)


class _UsageError(Exception):
    pass


class _OutputError(Exception):
    """An output that cannot be written (exit status 3)."""


class _Exit(Exception):
    def __init__(self, status):
        super().__init__(status)
        self.status = status


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and raise instead of exiting.

    It also takes ``-1e-3``, ``-.5E2`` and ``-inf`` as negative numbers, not
    as options (argparse alone knows only ``-1`` and ``-1.5``): the same
    grammar as :func:`parse_number`.
    """

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("epilog", _EPILOG)
        kwargs.setdefault("formatter_class", argparse.RawDescriptionHelpFormatter)
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE_NUMBER

    def error(self, message):
        raise _UsageError(message)

    def _print_message(self, message, file=None):
        # argparse ignores a failed write of --help or --version; here it is an I/O error
        if message:
            _emit(sys.stdout if file is None else file, message)

    def exit(self, status=0, message=None):
        if message:
            sys.stderr.write(message)
        raise _Exit(status)


def parse_number(text):
    """Read a number the way the command line does: strictly.

    Parameters
    ----------
    text : str
        Decimal or scientific notation with an optional sign (``2``,
        ``-1e-3``, ``.5E2``, ``+0.25``) or ``inf``/``infinity``, nothing
        around it: no spaces, underscores, hexadecimal or ``nan``.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If ``text`` is not of that grammar, or is finite but beyond the
        range of a double (``1e400``) or rounds to zero (``1e-400``).
    """
    match = _NUMBER.match(text)
    if match is None:
        raise ValueError(f"not a number: {text!r} (use decimal or scientific notation, e.g. 2, -1e-3, 0.5)")
    value = float(text)
    mantissa = match.group("mantissa")
    if mantissa is not None and math.isinf(value):
        raise ValueError(f"{text!r} is beyond the range of a double (about 1.8e308)")
    if mantissa is not None and value == 0.0 and re.search("[1-9]", mantissa):
        raise ValueError(f"{text!r} rounds to 0 in a double (smallest about 4.9e-324)")
    return value


def _number(text):
    try:
        return parse_number(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def _parser():
    parser = _Parser(prog="optaccel", description="Minimum-acceleration T profiles "
                     "(Zhao, Zhong & Zheng) and their reproduction.")
    parser.add_argument("--version", action="version", version=f"optaccel {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    commands.required = True
    p = commands.add_parser("plan", help="plan one minimum-acceleration T profile",
                            description="Plan one minimum-acceleration T profile and print it. "
                            "Numbers: decimal or scientific notation (2, -1e-3, 0.5E1) or inf.")
    p.add_argument("--theta0", type=_number, required=True, help="start position")
    p.add_argument("--thetaf", type=_number, required=True, help="end position")
    p.add_argument("--tf", type=_number, required=True, help="duration of the move [s]")
    p.add_argument("--vmax", type=_number, required=True, help="velocity limit (> 0)")
    p.add_argument("--amax", type=_number, required=True, help="acceleration limit (> 0)")
    p.add_argument("--v0", type=_number, default=0.0, help="start velocity (default 0)")
    p.add_argument("--vf", type=_number, default=0.0, help="end velocity (default 0)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    r = commands.add_parser(
        "reproduce", help="run the experiments of Sec. 3 and write Figs. 8-12",
        description="Run the simulated experiments of Sec. 3 and write Figs. 8-12 as PNG and SVG. "
        "Every file is written to a temporary file in its directory and renamed over the target: "
        "an interrupted or failed run leaves no partial file, and a symbolic link at a target is "
        "replaced, not followed. Two runs write byte-identical files.")
    r.add_argument("figures", nargs="*", metavar="FIG",
                   help=f"figures to reproduce, of {', '.join(FIGURES)} (default all)")
    r.add_argument("--out", default="figures", metavar="DIR",
                   help="directory for the PNG and SVG files (default ./figures)")
    r.add_argument("--data", metavar="DIR",
                   help="also write the traces behind each figure as DIR/FIG.csv: time, and per "
                   "profile the commanded position, velocity, acceleration and the simulated torque "
                   "%% of the figure's axis (for fig9 the commanded and simulated tool path); "
                   "the header row gives each column's unit")
    r.add_argument("--json", action="store_true", help="print one JSON object of the key numbers")
    return parser


def _emit(out, text):
    """Write to standard output; a failure is an I/O error, not a traceback."""
    if out is None:
        raise _OutputError("cannot write to standard output: it is closed")
    try:
        out.write(text)
        out.flush()
    except OSError as error:
        _silence(out)
        raise _OutputError(f"cannot write to standard output: {error.strerror or error}") from None


def _silence(out):
    """Point a failed standard output at /dev/null, so that the flush at exit cannot fail again."""
    try:
        fd = out.fileno()
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, fd)
        os.close(null)
    except (OSError, ValueError, AttributeError):  # io.UnsupportedOperation is both of the first two
        pass


def _run_plan(args, out):
    profile = plan(args.theta0, args.thetaf, args.tf, vmax=args.vmax, amax=args.amax,
                   v0=args.v0, vf=args.vf)
    fields = {"case": profile.case, "t1": profile.t1, "t2": profile.t2, "tf": profile.tf,
              "a": profile.a, "vc": profile.vc}
    for key, value in fields.items():
        if not (isinstance(value, str) or math.isfinite(value)):
            raise ValueError(f"the planned {key} is {value!r}: the move's magnitudes are beyond what "
                             "a double can plan (express the move in other units)")
    if args.json:
        _emit(out, json.dumps(fields, allow_nan=False) + "\n")
        return
    units = {"t1": "s", "t2": "s", "tf": "s", "a": "unit/s^2", "vc": "unit/s"}
    lines = []
    for key, value in fields.items():
        text = value if isinstance(value, str) else f"{value:.12g}"
        lines.append(f"{key:<5} {text:>20}  {units.get(key, '')}".rstrip() + "\n")
    _emit(out, "".join(lines))


def _directory(text, option):
    """Create (if needed) the directory an option names; an empty name is a usage error."""
    if text == "":
        raise _UsageError(f"{option} must name a directory, got ''")
    directory = Path(text)
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise _OutputError(f"cannot create {option} directory {text!r}: {error.strerror or error}") from None
    return directory


def _write(path, write):
    """Call ``write()``, which writes ``path``; a failure is an I/O error naming the file."""
    try:
        write()
    except OSError as error:
        raise _OutputError(f"cannot write {str(path)!r}: {error.strerror or error}") from None


def _run_reproduce(args, out, err):
    """Run the experiments the figures need, write the figures, report the key numbers."""
    unknown = [name for name in args.figures if name not in FIGURES]
    if unknown:
        raise _UsageError(f"unknown figure {unknown[0]!r} (choose from {', '.join(FIGURES)})")
    directory = _directory(args.out, "--out")
    data_directory = None if args.data is None else _directory(args.data, "--data")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from tqdm import tqdm

    from optaccel import experiments, figures
    from optaccel.output import figure_table, save_figure, write_csv

    names = [name for name in FIGURES if name in (args.figures or FIGURES)]
    gate_needed = any(name != "fig8" for name in names)
    steps = ("fig8" in names) + gate_needed + len(names)
    show = not args.json and out is not None and out.isatty()
    written, data_written, results = [], [], {}
    with tqdm(total=steps, disable=not show, file=err, unit="step", leave=False) as bar:
        # each figure is written as soon as its experiment is done
        for name in names:
            if name == "fig8":
                bar.set_description("Fig. 8 experiment")
                results[name] = experiments.single_axis()
                bar.update()
            elif "gate" not in results:
                bar.set_description("gate-move experiment")
                results["gate"] = experiments.gate_move()
                bar.update()
            experiment = results[name if name == "fig8" else "gate"]
            bar.set_description(f"writing {name}")
            fig = getattr(figures, name)(experiment)
            try:
                for suffix in (".png", ".svg"):
                    path = directory / f"{name}{suffix}"
                    _write(path, partial(save_figure, fig, path))
                    written.append(path)
            finally:
                plt.close(fig)
            if data_directory is not None:
                path = data_directory / f"{name}.csv"
                _write(path, partial(write_csv, path, figure_table(name, experiment)))
                data_written.append(path)
            bar.update()
    # beyond the paper: the optimal S of the same moves, simulated apart so the figures keep the paper's three
    beyond = {}
    if "fig8" in names:
        beyond["fig8"] = experiments.single_axis(kinds=experiments.BEYOND_KINDS)
    if any(name in ("fig10", "fig11", "fig12") for name in names):
        beyond["gate"] = experiments.gate_move(kinds=experiments.BEYOND_KINDS)
    summary = {name: _figure_summary(name, results[name if name == "fig8" else "gate"],
                                     beyond.get(name if name == "fig8" else "gate"))
               for name in names}
    if args.json:
        _emit(out, json.dumps(summary, allow_nan=False) + "\n")
        return
    lines = []
    for name, fields in summary.items():
        if "peak_torque_pct" in fields:
            peaks = "  ".join(f"{kind} {value:7.2f} %" for kind, value in fields["peak_torque_pct"].items())
            lines.append(f"{name:<5} {fields['axis']:<10} peak torque  {peaks}\n")
        else:
            lines.append(f"{name:<5} gate move {fields['duration_s']:g} s, largest via-point error "
                         f"{fields['max_via_point_error_mm']:.3g} mm\n")
    lines.append(f"wrote {len(written)} files to {directory}\n")
    if data_directory is not None:
        lines.append(f"wrote {len(data_written)} data files to {data_directory}\n")
    _emit(out, "".join(lines))


def _figure_summary(name, experiment, beyond=None):
    """The key numbers of one figure, as in the JSON output."""
    from optaccel.experiments import BEYOND_KINDS, FIGURE_AXES, KINDS

    if name == "fig9":
        return {"duration_s": experiment.duration_s,
                "max_via_point_error_mm": experiment.max_via_point_error_mm}
    from optaccel.torque_limit import torque_gap

    axis = FIGURE_AXES[name]
    peaks = experiment.peak_torque_pct() if name == "fig8" else experiment.peak_torque_pct(axis)
    profiles = {kind: experiment.moves[kind].joint_profiles for kind in KINDS}
    profiles.update({kind: beyond.moves[kind].joint_profiles for kind in BEYOND_KINDS})
    gap = torque_gap(experiment, axis, profiles=profiles)
    return {"axis": axis, "peak_torque_pct": {kind: peaks[kind] for kind in KINDS},
            "min_peak_torque_pct": gap.min_peak_torque_pct,
            "rigid_peak_torque_pct": {kind: gap.rigid_peak_torque_pct[kind] for kind in (*KINDS, *BEYOND_KINDS)},
            "beyond_peak_torque_pct": {kind: beyond.moves[kind].peak_torque_pct(axis) for kind in BEYOND_KINDS}}


def main(argv=None, out=None, err=None):
    """Run the command line and return its exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments without the program name; default ``sys.argv[1:]``.
    out, err : text file, optional
        Standard output and standard error; default ``sys.stdout`` and
        ``sys.stderr``.

    Returns
    -------
    int
        One of :data:`EXIT_STATUS`.
    """
    out = sys.stdout if out is None else out
    err = sys.stderr if err is None else err
    try:
        args = _parser().parse_args(argv)
        if args.command == "reproduce":
            _run_reproduce(args, out, err)
        else:
            _run_plan(args, out)
    except _Exit as exit_:
        return exit_.status
    except _UsageError as error:
        return _fail(err, EXIT_INVALID, f"error: {error} (see optaccel --help)")
    except InfeasibleError as error:
        return _fail(err, EXIT_INFEASIBLE, f"infeasible: {error}")
    except ValueError as error:
        return _fail(err, EXIT_INVALID, f"invalid input: {error}")
    except _OutputError as error:
        return _fail(err, EXIT_IO, f"I/O error: {error}")
    except OSError as error:
        return _fail(err, EXIT_IO, f"I/O error: {error}")
    except KeyboardInterrupt:
        return _fail(err, EXIT_INTERRUPTED, "interrupted")
    except Exception as error:
        if os.environ.get("OPTACCEL_TRACEBACK"):
            raise
        return _fail(err, EXIT_INTERNAL, f"internal error (please report it): {type(error).__name__}: {error}")
    return EXIT_OK


def _fail(err, status, message):
    """Print one line on standard error (if it can be written) and return the status."""
    line = " ".join(part.strip() for part in str(message).splitlines())
    try:
        err.write(f"optaccel: {line}\n")
        err.flush()
    except (OSError, AttributeError):
        pass
    return status
