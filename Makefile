# optaccel — the two commands are `make book` and `make test` (and `make lint`); all bootstrap .venv from the lock.
# `make lab` opens the notebooks in JupyterLab; `make pdf` prints the built book as one PDF.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: book test bench venv lock clean notebooks lint lab kernel kernelspec pdf

# The Jupyter kernel that the notebooks' metadata name; every .venv registers it (in the venv:
# KERNEL_PREFIX=--user registers it for the user's Jupyter instead).
KERNEL_NAME := optaccel
KERNEL_DISPLAY := optaccel (.venv)
KERNEL_PREFIX ?= --sys-prefix
REGISTER_KERNEL = $(BIN)/python -m ipykernel install $(KERNEL_PREFIX) --name $(KERNEL_NAME) --display-name "$(KERNEL_DISPLAY)"
# The venv's kernels read .venv/etc/ipython/ipython_kernel_config.py (figures at 2x resolution).
KERNEL_CONFIG = install -D -m 644 tools/ipython_kernel_config.py $(VENV)/etc/ipython/ipython_kernel_config.py

venv: $(STAMP)

$(STAMP): requirements.lock pyproject.toml tools/ipython_kernel_config.py
	@$(PYTHON) -c 'import sys; assert sys.version_info[:2] == (3, 11), "optaccel is locked for Python 3.11, found " + sys.version.split()[0]'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --require-hashes --no-deps -r requirements.lock
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	$(REGISTER_KERNEL)
	$(KERNEL_CONFIG)
	@touch $(STAMP)

# A clean build each time: every notebook runs, no stale page survives. The notebooks run first,
# as many at a time as there are cores, the long ones first (LONG_NOTEBOOKS), into a jupyter-cache
# made fresh for this build; Sphinx then takes their outputs. 43_speed is left to the build itself,
# which runs it alone, so that its timings see a quiet machine.
# A study shown on several pages (the protocol study, the errata, the stratified LP check) is
# computed once per build and shared through SHARED (optaccel.buildcache), made fresh each time.
CACHE := _build/.jupyter_cache
SHARED := _build/.optaccel_shared
LONG_NOTEBOOKS := 34_sensitivity 36_protocol report errata 33_gate_move concordance
book: $(STAMP)
	rm -rf _build/html _build/.doctrees _build/jupyter_execute $(CACHE) $(SHARED)
	OPTACCEL_BUILD_CACHE=$(abspath $(SHARED)) $(BIN)/python tools/execute_notebooks.py --cache $(CACHE) --timeout 300 \
	  $(LONG_NOTEBOOKS:%=notebooks/%.ipynb) $$(ls notebooks/*.ipynb | grep -v 43_speed)
	$(BIN)/jupyter-book build . -W -n --keep-going

test: $(STAMP)
	$(BIN)/python -m pytest tests notebooks --nbval --nbval-current-env

# Re-execute the notebooks in place, refreshing the outputs that nbval compares, then strip what
# changes on every run (cell timestamps, random cell ids) so that a notebook's diff shows only its
# outputs. --keep-count: a fresh run numbers the cells 1, 2, ...; test_book checks every cell ran.
# A notebook with an NBVAL_IGNORE_OUTPUT cell (timings, 43_speed) keeps its stored placeholder:
# its numbers are measured when the book is built, and a stored one would go stale.
notebooks: $(STAMP)
	cd notebooks && for nb in *.ipynb; do \
	  if grep -q '"# NBVAL_IGNORE_OUTPUT' "$$nb"; then echo "$$nb: placeholder kept"; continue; fi; \
	  ../$(BIN)/jupyter-execute --inplace "$$nb" || exit 1; done
	$(BIN)/nbstripout --keep-output --keep-count notebooks/*.ipynb

# The lint gate: pyflakes, pycodestyle, import order and bugbear over code, tests and notebooks.
lint: $(STAMP)
	$(BIN)/ruff check src tests benchmarks book/_ext notebooks tools

# JupyterLab on the notebooks folder, with the project's kernel; rerun a chapter from there.
lab: $(STAMP)
	$(BIN)/jupyter lab notebooks/

kernel: $(STAMP)
	$(REGISTER_KERNEL)
	$(KERNEL_CONFIG)

# Name the project's kernel in every notebook's metadata (run once, then re-execute nothing).
kernelspec: $(STAMP)
	$(BIN)/python tools/set_kernelspec.py --name $(KERNEL_NAME) --display-name "$(KERNEL_DISPLAY)" notebooks/*.ipynb

# The whole book as one PDF, printed by headless Chromium from the built pages (toc order);
# builds the book only if _build/html does not exist yet.
pdf: $(STAMP) | _build/html/index.html
	$(BIN)/python tools/book_pdf.py _build/html _build/pdf/optaccel.pdf

_build/html/index.html:
	$(MAKE) book

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_planner.py
	$(BIN)/python benchmarks/bench_simulation.py

# Re-resolve the lock from pyproject's dependencies (needs the package registry).
lock:
	rm -rf /tmp/optaccel-lock && $(PYTHON) -m venv /tmp/optaccel-lock
	/tmp/optaccel-lock/bin/pip install --quiet "setuptools>=75" ".[book,test,lint,lab,pdf]"
	/tmp/optaccel-lock/bin/pip freeze --all --exclude-editable | grep -vE '^(pip|optaccel)[= ]' \
	  | /tmp/optaccel-lock/bin/python tools/hash_lock.py requirements.lock.new
	mv requirements.lock.new requirements.lock

clean:
	rm -rf _build $(VENV)
