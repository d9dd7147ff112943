# cli.py - the `optaccel` command line
"""Command line of optaccel: ``optaccel plan ...``, ``optaccel reproduce ...``.

Exit status: 0 on success, 1 when the move is infeasible (the one-line
message gives the shortest feasible time), 2 on invalid input or usage.
Errors are one line on standard error, never a traceback.  This module
holds argument handling and printing only; the planning is in
:mod:`optaccel.planner`.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

from optaccel import __version__
from optaccel.planner import InfeasibleError, plan

__all__ = ["main"]

#: Figures that ``optaccel reproduce`` makes.
FIGURES = ("fig8", "fig9", "fig10", "fig11", "fig12")

EXIT_INFEASIBLE = 1
EXIT_USAGE = 2


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and raise instead of exiting.

    It also takes ``-1e-3``, ``-.5E2`` and ``-inf`` as negative numbers, not
    as options (argparse alone knows only ``-1`` and ``-1.5``).
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE_NUMBER

    def error(self, message):
        raise _UsageError(message)


_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$", re.I)


def _number(text):
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None


def _parser():
    parser = _Parser(prog="optaccel", description="Minimum-acceleration T profiles "
                     "(Zhao, Zhong & Zheng) and their reproduction.")
    parser.add_argument("--version", action="version", version=f"optaccel {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    commands.required = True
    p = commands.add_parser("plan", help="plan one minimum-acceleration T profile")
    p.add_argument("--theta0", type=_number, required=True, help="start position")
    p.add_argument("--thetaf", type=_number, required=True, help="end position")
    p.add_argument("--tf", type=_number, required=True, help="duration of the move [s]")
    p.add_argument("--vmax", type=_number, required=True, help="velocity limit (> 0)")
    p.add_argument("--amax", type=_number, required=True, help="acceleration limit (> 0)")
    p.add_argument("--v0", type=_number, default=0.0, help="start velocity (default 0)")
    p.add_argument("--vf", type=_number, default=0.0, help="end velocity (default 0)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    r = commands.add_parser("reproduce", help="run the experiments of Sec. 3 and write Figs. 8-12")
    r.add_argument("figures", nargs="*", metavar="FIG",
                   help=f"figures to reproduce, of {', '.join(FIGURES)} (default all)")
    r.add_argument("--out", default="figures", metavar="DIR",
                   help="directory for the PNG and SVG files (default ./figures)")
    r.add_argument("--json", action="store_true", help="print one JSON object of the key numbers")
    return parser


def _run_plan(args, out):
    profile = plan(args.theta0, args.thetaf, args.tf, vmax=args.vmax, amax=args.amax,
                   v0=args.v0, vf=args.vf)
    fields = {"case": profile.case, "t1": profile.t1, "t2": profile.t2, "tf": profile.tf,
              "a": profile.a, "vc": profile.vc}
    if args.json:
        out.write(json.dumps(fields) + "\n")
        return
    units = {"t1": "s", "t2": "s", "tf": "s", "a": "unit/s^2", "vc": "unit/s"}
    for key, value in fields.items():
        text = value if isinstance(value, str) else f"{value:.12g}"
        out.write(f"{key:<5} {text:>20}  {units.get(key, '')}".rstrip() + "\n")


def _run_reproduce(args, out, err):
    """Run the experiments the figures need, write the figures, report the key numbers."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from tqdm import tqdm

    from optaccel import experiments, figures

    unknown = [name for name in args.figures if name not in FIGURES]
    if unknown:
        raise _UsageError(f"unknown figure {unknown[0]!r} (choose from {', '.join(FIGURES)})")
    names = [name for name in FIGURES if name in (args.figures or FIGURES)]
    gate_needed = any(name != "fig8" for name in names)
    steps = ("fig8" in names) + gate_needed + len(names)
    directory = Path(args.out)
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"cannot create --out directory {str(directory)!r}: {exc.strerror}") from None
    show = not args.json and out.isatty()
    with tqdm(total=steps, disable=not show, file=err, unit="step", leave=False) as bar:
        results = {}
        if "fig8" in names:
            bar.set_description("Fig. 8 experiment")
            results["fig8"] = experiments.single_axis()
            bar.update()
        if gate_needed:
            bar.set_description("gate-move experiment")
            gate = experiments.gate_move()
            results.update({name: gate for name in names if name != "fig8"})
            bar.update()
        written = []
        for name in names:
            bar.set_description(f"writing {name}")
            fig = getattr(figures, name)(results[name])
            try:
                for suffix in (".png", ".svg"):
                    path = directory / f"{name}{suffix}"
                    fig.savefig(path, dpi=150)
                    written.append(path)
            except OSError as exc:
                raise ValueError(f"cannot write {str(path)!r}: {exc.strerror}") from None
            finally:
                plt.close(fig)
            bar.update()
    summary = {name: _figure_summary(name, results[name]) for name in names}
    if args.json:
        out.write(json.dumps(summary) + "\n")
        return
    for name, fields in summary.items():
        if "peak_torque_pct" in fields:
            peaks = "  ".join(f"{kind} {value:7.2f} %" for kind, value in fields["peak_torque_pct"].items())
            out.write(f"{name:<5} {fields['axis']:<10} peak torque  {peaks}\n")
        else:
            out.write(f"{name:<5} gate move {fields['duration_s']:g} s, largest via-point error "
                      f"{fields['max_via_point_error_mm']:.3g} mm\n")
    out.write(f"wrote {len(written)} files to {directory}\n")


def _figure_summary(name, experiment):
    """The key numbers of one figure, as in the JSON output."""
    from optaccel.experiments import FIGURE_AXES, KINDS

    if name == "fig9":
        return {"duration_s": experiment.duration_s,
                "max_via_point_error_mm": experiment.max_via_point_error_mm}
    from optaccel.experiments import torque_gap

    axis = FIGURE_AXES[name]
    peaks = experiment.peak_torque_pct() if name == "fig8" else experiment.peak_torque_pct(axis)
    gap = torque_gap(experiment, axis)
    return {"axis": axis, "peak_torque_pct": {kind: peaks[kind] for kind in KINDS},
            "min_peak_torque_pct": gap.min_peak_torque_pct,
            "rigid_peak_torque_pct": {kind: gap.rigid_peak_torque_pct[kind] for kind in KINDS}}


def main(argv=None, out=None, err=None):
    """Run the command line; returns the exit status."""
    out = sys.stdout if out is None else out
    err = sys.stderr if err is None else err
    try:
        args = _parser().parse_args(argv)
        if args.command == "reproduce":
            _run_reproduce(args, out, err)
        else:
            _run_plan(args, out)
    except _UsageError as exc:
        err.write(f"optaccel: error: {exc} (see optaccel --help)\n")
        return EXIT_USAGE
    except InfeasibleError as exc:
        err.write(f"optaccel: infeasible: {exc}\n")
        return EXIT_INFEASIBLE
    except ValueError as exc:
        err.write(f"optaccel: invalid input: {exc}\n")
        return EXIT_USAGE
    return 0
