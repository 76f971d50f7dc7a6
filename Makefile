# Every target bootstraps .venv from the lock file on its own, so a fresh clone
# needs only python3 (3.11+) and make.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp

.PHONY: book test lab bench lock clean

$(STAMP): requirements.lock pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.lock
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	$(PY) -m ipykernel install --sys-prefix --name python3 >/dev/null
	@touch $(STAMP)

## book: build the HTML book into _build/html (any warning or cell error fails it)
book: $(STAMP)
	$(VENV)/bin/jupyter-book build . -W --keep-going
	@echo "Open _build/html/index.html"

## test: library unit tests, then every notebook re-executed under nbval
test: $(STAMP)
	$(PY) -m pytest tests --doctest-modules lib/cubesat_thermal
	@if ls notebooks/*.ipynb >/dev/null 2>&1; then \
	  $(PY) -m pytest --nbval --nbval-sanitize-with tests/nbval_sanitize.cfg --nbval-current-env notebooks; \
	else echo "notebooks/ holds no chapter yet: nbval had nothing to execute"; fi

## lab: JupyterLab on the notebooks, for class
lab: $(STAMP)
	$(VENV)/bin/jupyter lab notebooks

## bench: speed measurements (printed, never asserted)
bench: $(STAMP)
	$(PY) benchmarks/run.py

## lock: re-pin every package at the versions now installed in .venv
lock:
	@{ echo "# Exact versions for the book, the notebooks and the tests (Python 3.11)."; \
	   echo "# Regenerate: make lock"; \
	   $(PY) -m pip freeze --all | grep -v -E '^(pip|cubesat.thermal|-e )'; } > requirements.lock

clean:
	rm -rf _build .pytest_cache
