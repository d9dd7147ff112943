# __main__.py - `python -m optaccel`, the same as the `optaccel` command
"""Entry point for ``python -m optaccel``."""

import sys

from optaccel.cli import main

sys.exit(main())
