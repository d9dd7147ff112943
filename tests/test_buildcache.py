"""optaccel.buildcache: a call without arguments computed once per build folder, and only then."""

from __future__ import annotations

import inspect
import multiprocessing
import time

import pytest

from optaccel import buildcache
from optaccel.buildcache import ENV, shared


def _record(folder, tag):
    """Append ``tag`` to the folder's log of computations (one line per computation)."""
    with open(folder / "computed.log", "a") as log:
        log.write(tag + "\n")


def _slow_study(folder):
    """A 'study' that logs each computation and takes long enough for another caller to wait."""
    @shared("slow")
    def study():
        _record(folder, "slow")
        time.sleep(0.5)
        return {"value": 42.0, "rows": (1, 2, 3)}

    return study


def _child(folder, queue):
    queue.put(_slow_study(folder)())


def test_without_the_variable_every_call_computes(tmp_path, monkeypatch):
    """Check that without OPTACCEL_BUILD_CACHE the function runs at every call and stores nothing."""
    monkeypatch.delenv(ENV, raising=False)
    study = _slow_study(tmp_path)
    assert study() == study() == {"value": 42.0, "rows": (1, 2, 3)}
    assert (tmp_path / "computed.log").read_text().splitlines() == ["slow", "slow"]
    assert not list(tmp_path.glob("*.pickle"))


def test_with_the_variable_the_first_call_computes_and_the_next_loads(tmp_path, monkeypatch):
    """Check one computation for two calls, an equal result, and no partial file left."""
    folder = tmp_path / "shared"
    monkeypatch.setenv(ENV, str(folder))
    log = tmp_path
    study = _slow_study(log)
    first, second = study(), study()
    assert first == second == {"value": 42.0, "rows": (1, 2, 3)}
    assert (log / "computed.log").read_text().splitlines() == ["slow"]
    assert [p.name for p in folder.glob("*.pickle")] == ["slow.pickle"]
    assert not list(folder.glob("*.partial"))


def test_a_call_with_arguments_is_never_shared(tmp_path, monkeypatch):
    """Check that arguments bypass the folder: the result may depend on them."""
    monkeypatch.setenv(ENV, str(tmp_path))
    calls = []

    @shared("with_arguments")
    def study(n=1):
        calls.append(n)
        return n

    assert (study(2), study(n=3), study(2)) == (2, 3, 2)
    assert calls == [2, 3, 2]
    assert not list(tmp_path.glob("*.pickle"))


def test_concurrent_callers_compute_once(tmp_path, monkeypatch):
    """Check that two processes asking at once get one computation: the second waits, then loads."""
    folder = tmp_path / "shared"
    monkeypatch.setenv(ENV, str(folder))
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    children = [context.Process(target=_child, args=(tmp_path, queue)) for _ in range(2)]
    for child in children:
        child.start()
    results = [queue.get(timeout=60) for _ in children]
    for child in children:
        child.join(timeout=60)
        assert child.exitcode == 0, child.exitcode
    assert results[0] == results[1] == {"value": 42.0, "rows": (1, 2, 3)}
    assert (tmp_path / "computed.log").read_text().splitlines() == ["slow"]


@pytest.mark.parametrize("name", ["optaccel.protocol.protocol_study", "optaccel.optimality.lp_check",
                                  "optaccel.derivation.errata.errata"])
def test_the_shared_studies_keep_their_signature(name):
    """Check the decorated studies keep their parameters and docstring (the API page shows them)."""
    import importlib

    module, attribute = name.rsplit(".", 1)
    function = getattr(importlib.import_module(module), attribute)
    assert function.__wrapped__ is not None, name
    assert inspect.signature(function) == inspect.signature(function.__wrapped__), name
    assert function.__doc__ == function.__wrapped__.__doc__, name
    assert buildcache.shared.__module__ == "optaccel.buildcache"
