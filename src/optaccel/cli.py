# cli.py - the `optaccel` command line
"""Command line of optaccel: ``optaccel plan ...``.

Exit status: 0 on success, 1 when the move is infeasible (the one-line
message gives the shortest feasible time), 2 on invalid input or usage.
Errors are one line on standard error, never a traceback.  This module
holds argument handling and printing only; the planning is in
:mod:`optaccel.planner`.
"""

from __future__ import annotations

import argparse
import json
import sys

from optaccel import __version__
from optaccel.planner import InfeasibleError, plan

__all__ = ["main"]

EXIT_INFEASIBLE = 1
EXIT_USAGE = 2


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and raise instead of exiting."""

    def error(self, message):
        raise _UsageError(message)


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


def main(argv=None, out=None, err=None):
    """Run the command line; returns the exit status."""
    out = sys.stdout if out is None else out
    err = sys.stderr if err is None else err
    try:
        args = _parser().parse_args(argv)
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
