# buildcache.py - results computed once per book build and shared by its notebooks
"""Share a study's result between the notebooks of one book build.

Some studies appear on two or three pages of the book: the protocol study
(chapter 36 and the reproduction report), the equations' errata (the
errata, the concordance and the report) and the stratified linear-program
check (chapter 24 and the report).  Each page calls the same public
function with its default arguments.  When the environment variable
:data:`ENV` names a folder -- ``make book`` sets it to a folder it makes
fresh for each build -- the first page to call such a function computes
the result and stores it there, and the other pages load it (a page that
asks while the first is still computing waits for it).  Without the
variable, and whenever a call passes any argument, the function simply
runs: the test suite, nbval and every reader's session compute everything
themselves.

Nothing is kept between builds, so no result can be stale: the folder is
removed before each build, and a result is shared only between pages that
run the same code on the same files.

* :func:`shared` -- the decorator.
* :data:`ENV` -- the variable's name.
"""

from __future__ import annotations

import fcntl
import functools
import os
import pickle
from pathlib import Path

__all__ = ["ENV", "shared"]

#: The environment variable naming the build's folder of shared results.
ENV = "OPTACCEL_BUILD_CACHE"


def shared(name):
    """Share the result of a call without arguments within a book build.

    Parameters
    ----------
    name : str
        The result's file name in the folder (unique per function).

    Returns
    -------
    callable
        A decorator; the decorated function keeps its signature and
        docstring, and computes as before when :data:`ENV` is unset or a
        call passes arguments.
    """
    def decorate(function):
        @functools.wraps(function)
        def wrapper(*args, **kwargs):
            folder = os.environ.get(ENV)
            if not folder or args or kwargs:
                return function(*args, **kwargs)
            return _load_or_compute(Path(folder), name, function)

        return wrapper

    return decorate


def _load_or_compute(folder, name, function):
    """The stored result ``name`` in ``folder``, computed and stored by the first caller."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.pickle"
    with open(folder / f"{name}.lock", "a") as lock:
        # one caller computes at a time; the others wait, then load what it stored
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            if path.exists():
                with open(path, "rb") as stored:
                    return pickle.load(stored)
            result = function()
            partial = path.with_suffix(f".{os.getpid()}.partial")
            with open(partial, "wb") as out:
                pickle.dump(result, out, protocol=pickle.HIGHEST_PROTOCOL)
            os.replace(partial, path)
            return result
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
