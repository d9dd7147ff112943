# optaccel — the two commands are `make book` and `make test`; both bootstrap .venv from the lock.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: book test bench venv lock clean notebooks

venv: $(STAMP)

$(STAMP): requirements.lock pyproject.toml
	@$(PYTHON) -c 'import sys; assert sys.version_info[:2] == (3, 11), "optaccel is locked for Python 3.11, found " + sys.version.split()[0]'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps -r requirements.lock
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	@touch $(STAMP)

# A clean build each time: every notebook runs, no stale page survives.
book: $(STAMP)
	rm -rf _build/html _build/.doctrees _build/jupyter_execute
	$(BIN)/jupyter-book build . -W -n --keep-going

test: $(STAMP)
	$(BIN)/python -m pytest tests notebooks --nbval --nbval-current-env

# Re-execute the notebooks in place, refreshing the outputs that nbval compares.
notebooks: $(STAMP)
	cd notebooks && for nb in *.ipynb; do ../$(BIN)/jupyter-execute --inplace "$$nb" || exit 1; done

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_planner.py
	$(BIN)/python benchmarks/bench_simulation.py

# Re-resolve the lock from pyproject's dependencies (needs the package registry).
lock:
	rm -rf /tmp/optaccel-lock && $(PYTHON) -m venv /tmp/optaccel-lock
	/tmp/optaccel-lock/bin/pip install --quiet "setuptools>=75" ".[book,test,lint,lab,pdf]"
	{ echo "# Exact pins of every package that 'make' installs into .venv (Python 3.11)."; \
	  echo "# Regenerate with: make lock   (pip freeze --all of a venv made from pyproject's deps)"; \
	  /tmp/optaccel-lock/bin/pip freeze --all --exclude-editable | grep -vE '^(pip|optaccel)[= ]'; } > requirements.lock

clean:
	rm -rf _build $(VENV)
