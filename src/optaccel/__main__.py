# __main__.py - `python -m optaccel`, the same as the `optaccel` command
"""Entry point for ``python -m optaccel``."""

import sys

try:
    from optaccel.cli import main
except KeyboardInterrupt:  # Ctrl-C while the libraries load: no traceback either
    sys.stderr.write("optaccel: interrupted\n")
    sys.exit(130)

sys.exit(main())
