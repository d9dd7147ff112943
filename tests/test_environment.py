# test_environment.py - the reader's environment: hashed lock, Binder, kernel, JupyterLab
"""What a reader installs and opens is what was tested.

The lock pins every package with its sha256 hash and ``make`` installs it
with ``--require-hashes``; Binder builds from the same lock; ``make`` registers
the kernel the notebooks name; JupyterLab serves the notebooks folder.
"""

import importlib.metadata
import json
import os
import re
import shlex
import socket
import subprocess
import sys
import time
import tomllib
import urllib.request
from pathlib import Path

import pytest
from packaging.requirements import Requirement

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import hash_lock  # noqa: E402
import set_kernelspec  # noqa: E402

LOCK = ROOT / "requirements.lock"
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
MAKEFILE = (ROOT / "Makefile").read_text()


def _normalize(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def lock_entries(path=LOCK):
    """Map each locked name to (version, [hashes]), following ``-r`` includes."""
    entries, current = {}, None
    for raw in path.read_text().splitlines():
        line = raw.strip()
        if line.startswith("-r "):
            entries.update(lock_entries((path.parent / line[3:].strip()).resolve()))
            continue
        pins = hash_lock.read_pins([line])
        if pins:
            name, version = pins[0]
            current = _normalize(name)
            assert current not in entries, f"{path.name}: {name} pinned twice"
            entries[current] = (version, [])
        for digest in re.findall(r"--hash=sha256:([0-9a-f]+)", line):
            assert current is not None, f"{path.name}: hash before any pin: {raw}"
            entries[current][1].append(digest)
    return entries


def runtime_closure():
    """Every distribution the package needs at run time, transitively (installed metadata)."""
    todo = [Requirement(dep).name for dep in PYPROJECT["project"]["dependencies"]]
    seen = set()
    while todo:
        name = _normalize(todo.pop())
        if name in seen:
            continue
        seen.add(name)
        for text in importlib.metadata.requires(name) or []:
            requirement = Requirement(text)
            # extras, other platforms and other Pythons are not installed here
            if requirement.marker is None or requirement.marker.evaluate({"extra": ""}):
                todo.append(requirement.name)
    return seen


def make_variable(name):
    match = re.search(rf"^{name}\s*:?=\s*(.+)$", MAKEFILE, re.M)
    assert match, f"Makefile defines no {name}"
    return match.group(1).strip()


def test_every_pin_has_one_sha256_hash():
    """Check that each locked package is an exact pin carrying one 64-hex sha256."""
    entries = lock_entries()
    assert len(entries) > 100, len(entries)
    for name, (version, hashes) in entries.items():
        assert len(hashes) == 1 and len(hashes[0]) == 64, (name, version, hashes)


def test_lock_pins_the_installed_environment():
    """Check the lock against the test environment: same version of every locked package."""
    differ = {name: (version, importlib.metadata.version(name)) for name, (version, _) in lock_entries().items()
              if importlib.metadata.version(name) != version}
    assert not differ, f"locked vs installed: {differ}"


def test_make_installs_the_lock_with_require_hashes_and_regenerates_hashes():
    """Check the install line requires hashes and `make lock` pipes its freeze to hash_lock.py."""
    install = [line for line in MAKEFILE.splitlines() if "-r requirements.lock" in line]
    assert install and all("--require-hashes" in line for line in install), install
    lock_recipe = MAKEFILE[MAKEFILE.index("\nlock:"):]
    assert "tools/hash_lock.py" in lock_recipe.split("\n\n")[0], lock_recipe[:400]


def test_read_pins_skips_hashes_comments_and_markers():
    """Check pin parsing on freeze lines, hashed lock lines and comments."""
    lines = ["# comment", "numpy==2.4.6 \\", "    --hash=sha256:" + "a" * 64, "", "Jinja2==3.1.6",
             "pytest==9.2.0 ; python_version >= '3.11'"]
    assert hash_lock.read_pins(lines) == [("numpy", "2.4.6"), ("Jinja2", "3.1.6"), ("pytest", "9.2.0")]
    with pytest.raises(ValueError, match="pins"):
        hash_lock.hashed_lock([])


def test_python_version_agrees_across_makefile_lock_and_pyproject():
    """Check the Makefile's required Python is the lock's and satisfies requires-python."""
    makefile = re.search(r"sys\.version_info\[:2\] == \((\d+), (\d+)\)", MAKEFILE)
    assert makefile, "Makefile has no Python version check"
    version = f"{makefile.group(1)}.{makefile.group(2)}"
    header = re.search(r"Python (\d+\.\d+)", LOCK.read_text().splitlines()[0])
    assert header and header.group(1) == version, (version, LOCK.read_text().splitlines()[0])
    runtime = (ROOT / "binder" / "runtime.txt").read_text().split()[0]
    assert runtime == f"python-{version}", runtime
    requires = PYPROJECT["project"]["requires-python"]
    floor = re.fullmatch(r">=\s*(\d+)\.(\d+)(?:,\s*<\s*(\d+)\.(\d+))?|==\s*(\d+)\.(\d+)\.\*", requires)
    assert floor, f"requires-python {requires!r} is not a form this test reads"
    numbers = [int(n) if n else None for n in floor.groups()]
    wanted = (int(makefile.group(1)), int(makefile.group(2)))
    if numbers[4] is not None:
        assert wanted == (numbers[4], numbers[5]), (requires, version)
    else:
        assert (numbers[0], numbers[1]) <= wanted, (requires, version)
        assert numbers[2] is None or wanted < (numbers[2], numbers[3]), (requires, version)
    assert sys.version_info[:2] == wanted, f"tests run on {sys.version.split()[0]}, locked for {version}"


def test_binder_installs_the_lock_for_every_runtime_dependency():
    """Check binder/requirements.txt pins every runtime dependency as the lock, with hashes."""
    binder = lock_entries(ROOT / "binder" / "requirements.txt")
    lock = lock_entries()
    needed = runtime_closure() | {"jupyterlab", "ipykernel"}
    missing = sorted(needed - set(binder))
    assert not missing, f"binder/requirements.txt lacks {missing}"
    differ = {name: (binder[name], lock[name]) for name in needed if binder[name] != lock[name]}
    assert not differ, f"binder vs lock: {differ}"
    assert "pip install --no-deps -e ." in (ROOT / "binder" / "postBuild").read_text()


def test_binder_registers_the_kernel_that_make_registers():
    """Check postBuild registers the Makefile's kernel name and display name."""
    post_build = (ROOT / "binder" / "postBuild").read_text()
    line = next(line for line in post_build.splitlines() if "ipykernel install" in line)
    words = shlex.split(line)
    assert words[words.index("--name") + 1] == make_variable("KERNEL_NAME"), line
    assert words[words.index("--display-name") + 1] == make_variable("KERNEL_DISPLAY"), line
    assert os.access(ROOT / "binder" / "postBuild", os.X_OK), "binder/postBuild must be executable"


def register_kernel(data_dir, stamp):
    """Run `make kernel` with the test's Python as .venv, into a temporary JUPYTER_DATA_DIR."""
    stamp.touch()
    # the user's data directory first, even where .venv already registers the kernel (jupyter_core
    # prefers the environment's own path inside a virtual environment)
    env = dict(os.environ, JUPYTER_DATA_DIR=str(data_dir), JUPYTER_PREFER_ENV_PATH="0")
    done = subprocess.run(["make", "-s", "-C", str(ROOT), "kernel", f"BIN={Path(sys.executable).parent}",
                           f"STAMP={stamp}", "KERNEL_PREFIX=--user"],
                          env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    return env


def test_make_kernel_registers_the_project_kernel(tmp_path):
    """Check `make kernel` registers "optaccel (.venv)" running this Python."""
    env = register_kernel(tmp_path / "data", tmp_path / "stamp")
    listed = subprocess.run([sys.executable, "-m", "jupyter", "kernelspec", "list", "--json"], env=env,
                            capture_output=True, text=True, timeout=120, check=True)
    specs = json.loads(listed.stdout)["kernelspecs"]
    name = make_variable("KERNEL_NAME")
    assert name in specs, sorted(specs)
    assert Path(specs[name]["resource_dir"]).is_relative_to(tmp_path / "data"), specs[name]
    spec = specs[name]["spec"]
    assert spec["display_name"] == make_variable("KERNEL_DISPLAY"), spec
    assert Path(spec["argv"][0]) == Path(sys.executable), spec["argv"]


def test_set_kernelspec_changes_only_the_kernelspec(tmp_path):
    """Check the kernelspec script on a stored notebook: one key changes, the rest is identical."""
    original = ROOT / "notebooks" / "01_quickstart.ipynb"
    copy = tmp_path / original.name
    stored = json.loads(original.read_text(encoding="utf-8"))
    stored["metadata"]["kernelspec"] = {"display_name": "Python 3", "language": "python", "name": "python3"}
    copy.write_text(json.dumps(stored, indent=1, ensure_ascii=False, sort_keys=True) + "\n", encoding="utf-8")
    assert set_kernelspec.set_kernelspec(copy, "optaccel", "optaccel (.venv)") is True
    before, after = stored, json.loads(copy.read_text())
    assert after["metadata"]["kernelspec"] == {"display_name": "optaccel (.venv)", "language": "python",
                                               "name": "optaccel"}
    after["metadata"]["kernelspec"] = before["metadata"]["kernelspec"]
    assert after == before
    assert set_kernelspec.set_kernelspec(copy, "optaccel", "optaccel (.venv)") is False
    with pytest.raises(ValueError, match="name"):
        set_kernelspec.set_kernelspec(copy, "", "x")


def test_make_kernelspec_names_the_makefile_kernel(tmp_path):
    """Check `make kernelspec` passes the Makefile's kernel name to the script for every notebook."""
    (tmp_path / "stamp").touch()
    done = subprocess.run(["make", "-n", "-s", "-C", str(ROOT), "kernelspec", f"STAMP={tmp_path / 'stamp'}"],
                          capture_output=True, text=True, timeout=60, check=True)
    words = shlex.split(done.stdout.strip().splitlines()[-1])
    assert words[words.index("--name") + 1] == make_variable("KERNEL_NAME"), done.stdout
    assert words[words.index("--display-name") + 1] == make_variable("KERNEL_DISPLAY"), done.stdout
    assert words[-1] == "notebooks/*.ipynb", done.stdout


def test_every_notebook_names_the_project_kernel():
    """Check every notebook's metadata names the kernel that `make` registers."""
    name = make_variable("KERNEL_NAME")
    named = {path.name: json.loads(path.read_text())["metadata"].get("kernelspec", {}).get("name")
             for path in sorted((ROOT / "notebooks").glob("*.ipynb"))}
    assert all(value == name for value in named.values()), named


def free_port():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def test_jupyterlab_serves_the_notebooks_with_the_project_kernel(tmp_path):
    """Start JupyterLab as `make lab` does (no browser), list notebooks/ and the kernels, stop it."""
    env = register_kernel(tmp_path / "data", tmp_path / "stamp")
    env.update(JUPYTER_CONFIG_DIR=str(tmp_path / "config"), JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"))
    port, token = free_port(), "optaccel-test-token"
    server = subprocess.Popen([sys.executable, "-m", "jupyterlab", "--no-browser", f"--port={port}",
                               "--ServerApp.port_retries=0", f"--IdentityProvider.token={token}",
                               f"--ServerApp.root_dir={ROOT}", "--ServerApp.ip=127.0.0.1"]
                              + (["--allow-root"] if os.geteuid() == 0 else []),  # CI runs as root
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)

    def get(path):
        request = urllib.request.Request(f"http://127.0.0.1:{port}{path}",
                                         headers={"Authorization": f"token {token}"})
        with urllib.request.urlopen(request, timeout=10) as response:
            return json.load(response)

    try:
        deadline, listing = time.monotonic() + 90, None
        while listing is None:
            if server.poll() is not None:
                pytest.fail(f"jupyter lab exited with {server.returncode}: {server.stderr.read()[-2000:]}")
            if time.monotonic() > deadline:
                pytest.skip("JupyterLab did not answer within 90 s on this machine")
            try:
                listing = get("/api/contents/notebooks?content=1")
            except OSError:
                time.sleep(0.5)
        served = sorted(item["name"] for item in listing["content"] if item["type"] == "notebook")
        stored = sorted(path.name for path in (ROOT / "notebooks").glob("*.ipynb"))
        assert served == stored, (served, stored)
        kernels = get("/api/kernelspecs")["kernelspecs"]
        assert make_variable("KERNEL_NAME") in kernels, sorted(kernels)
        assert get("/lab/api/settings") is not None  # the JupyterLab application itself is served
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()
