# hash_lock.py - write requirements.lock: exact pins, each with its sha256 hash
"""Turn exact pins into the hashed lock file that ``make`` installs.

Reads ``name==version`` lines (``pip freeze`` output, or an existing lock
whose hashes are ignored) from standard input, asks pip which file it would
install for each pin on this platform and Python (``pip install --dry-run
--report``, metadata only, no package is installed), and writes the lock:
one pin per entry followed by the sha256 of that file, so that ``pip install
--require-hashes`` installs byte for byte what was tested.  It does not
resolve versions: ``make lock`` does that, then pipes its freeze here.
"""

import argparse
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

__all__ = ["read_pins", "hashed_lock", "main"]

HEADER = [
    "# Exact pins of every package that 'make' installs into .venv (Python 3.11, x86_64 Linux),",
    "# each with the sha256 of its file, installed with pip's --require-hashes.",
    "# Regenerate with: make lock   (pip freeze --all of a venv made from pyproject's deps,",
    "# hashed by tools/hash_lock.py)",
]
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;\\]+)")


def _normalize(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def read_pins(lines):
    """Exact pins from freeze or lock lines.

    Parameters
    ----------
    lines : iterable of str
        Lines of ``pip freeze`` output or of a lock file; comments, hash
        continuation lines and blank lines are skipped.

    Returns
    -------
    list of tuple of str
        ``(name, version)`` in the order read.
    """
    pins = []
    for line in lines:
        match = _PIN.match(line.strip())
        if match:
            pins.append((match.group(1), match.group(2)))
    return pins


def hashed_lock(pins, python=sys.executable):
    """The lock file's text: each pin with the sha256 pip would install.

    Parameters
    ----------
    pins : list of tuple of str
        ``(name, version)`` pairs, as returned by :func:`read_pins`.
    python : str
        The interpreter whose pip selects the files (its version and
        platform decide which wheel is hashed).

    Returns
    -------
    str
        The lock file, header included, ending with a newline.
    """
    if not pins:
        raise ValueError("pins: no name==version line was given")
    with tempfile.TemporaryDirectory() as tmp:
        requirements = Path(tmp) / "pins.txt"
        requirements.write_text("".join(f"{name}=={version}\n" for name, version in pins))
        report = Path(tmp) / "report.json"
        subprocess.run([python, "-m", "pip", "install", "--dry-run", "--ignore-installed", "--no-deps",
                        "--quiet", "--disable-pip-version-check", "--report", str(report),
                        "-r", str(requirements)], check=True, stderr=subprocess.DEVNULL)
        chosen = json.loads(report.read_text())["install"]
    hashes = {(_normalize(item["metadata"]["name"]), item["metadata"]["version"]):
              item["download_info"]["archive_info"]["hashes"]["sha256"] for item in chosen}
    lines = list(HEADER)
    for name, version in pins:
        digest = hashes.get((_normalize(name), version))
        if digest is None:
            raise RuntimeError(f"pip chose no file for {name}=={version}")
        lines += [f"{name}=={version} \\", f"    --hash=sha256:{digest}"]
    return "\n".join(lines) + "\n"


def main(argv=None):
    """Read pins on standard input and write the hashed lock file.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments (default ``sys.argv[1:]``): the output path.
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", type=Path, help="the lock file to write, e.g. requirements.lock")
    args = parser.parse_args(argv)
    text = hashed_lock(read_pins(sys.stdin))
    args.output.write_text(text)


if __name__ == "__main__":
    main()
