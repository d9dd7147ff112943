# execute_notebooks.py - run the book's notebooks into a jupyter-cache, longest first, one per worker
"""Execute notebooks into a jupyter-cache project, as many at a time as there are cores.

``jcache project execute --executor local-parallel`` hands ``multiprocessing``'s
``Pool.map`` the whole list, which cuts it into chunks of three in file-name
order: the three long notebooks of the book then share a worker with others,
and the build waits for the slowest chunk.  Here each notebook is its own
task, and the notebooks named first start first (the Makefile names the long
ones), so that the short ones fill the other core.  The build
(``jupyter-book build``, ``execute_notebooks: cache``) then takes the outputs
from the cache.

Usage::

    python tools/execute_notebooks.py --cache _build/.jupyter_cache [--timeout 300] NB.ipynb ...

Exit status 0 when every notebook ran without error, 1 otherwise (the failing
notebooks are named; ``jcache project -p CACHE execute`` shows their tracebacks).
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import sys
import time

from jupyter_cache import get_cache
from jupyter_cache.executors.basic import ExecutionWorkerLocalMProc, ProcessData


def main(argv=None):
    """Add the notebooks to the cache's project and execute them; print each one's time."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cache", required=True, help="the jupyter-cache folder")
    parser.add_argument("--timeout", type=int, default=300, help="seconds per cell")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="notebooks at a time")
    parser.add_argument("notebooks", nargs="+", help="in the order they should start (a name given twice runs once)")
    args = parser.parse_args(argv)
    cache = get_cache(args.cache)
    ordered = list(dict.fromkeys(os.path.abspath(path) for path in args.notebooks))
    records = [cache.add_nb_to_project(path) for path in ordered]
    tasks = [ProcessData(record.pk, record.uri, cache, args.timeout, False) for record in records]
    start = time.perf_counter()
    with multiprocessing.Pool(min(args.jobs, len(tasks))) as pool:
        results = list(pool.imap_unordered(ExecutionWorkerLocalMProc(), tasks, chunksize=1))
    failed = sorted(uri for status, uri in results if status != 0)
    seconds = {record.uri: (record.data or {}).get("execution_seconds") for record in cache.list_cache_records()}
    for path in ordered:
        value = seconds.get(path)
        shown = f"{value:6.1f} s" if value is not None else "   ---  "
        print(f"{shown}  {os.path.relpath(path)}")
    print(f"{len(tasks)} notebooks in {time.perf_counter() - start:.1f} s on {min(args.jobs, len(tasks))} workers")
    if failed:
        print("failed: " + ", ".join(os.path.relpath(uri) for uri in failed), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
