# Every target bootstraps .venv from the lock file on its own, so a fresh clone
# needs only python3 (3.11+) and make.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp

.PHONY: book pdf tex-tools test test-portable execute lab bench mutants lock clean

$(STAMP): requirements.lock pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.lock
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	$(PY) -m ipykernel install --sys-prefix --name python3 >/dev/null
	@touch $(STAMP)

# MathJax, RequireJS and the widget manager, served from the book's own _static (copied
# there from _vendor, which is not under _static so no script is added to every page) so
# math and stored widgets render with no network. Installed from js/package-lock.json.
VENDOR := _vendor/.stamp
MATHJAX := js/node_modules/mathjax/es5
# The widget manager finds its fonts at <data-jupyter-widgets-cdn>@jupyter-widgets/html-manager/dist/.
WIDGETS := _vendor/@jupyter-widgets/html-manager/dist
$(VENDOR): js/package.json js/package-lock.json
	@if ! command -v npm >/dev/null 2>&1; then \
	  echo "npm not found: the book will load MathJax and the widget manager from their CDNs"; exit 0; fi; \
	set -e; \
	npm ci --prefix js --no-audit --no-fund --loglevel=error; \
	rm -rf _vendor; mkdir -p _vendor/mathjax $(WIDGETS); \
	cp -r $(MATHJAX)/tex-chtml.js $(MATHJAX)/input $(MATHJAX)/output $(MATHJAX)/ui $(MATHJAX)/a11y \
	      $(MATHJAX)/sre $(MATHJAX)/adaptors _vendor/mathjax/; \
	cp js/node_modules/@jupyter-widgets/html-manager/dist/embed-amd.js \
	   js/node_modules/@jupyter-widgets/html-manager/dist/*.woff* \
	   js/node_modules/@jupyter-widgets/html-manager/dist/*.ttf \
	   js/node_modules/@jupyter-widgets/html-manager/dist/*.eot \
	   js/node_modules/@jupyter-widgets/html-manager/dist/*.svg $(WIDGETS)/; \
	cp js/node_modules/requirejs/require.js _vendor/require.js; \
	touch $@

## book: build the HTML book into _build/html (any warning or cell error fails it)
book: $(STAMP) $(VENDOR)
	$(VENV)/bin/jupyter-book build . -W --keep-going
	@echo "Open _build/html/index.html"

## pdf: the whole book as one PDF, _build/latex/libertad2-thermal-book.pdf, from the
## same executed notebooks (XeLaTeX through latexmk: see TEX_PACKAGES). When the HTML
## book has been built, it is then refreshed so that its intro page links the PDF
## (make book after make pdf does the same).
PDF := _build/latex/libertad2-thermal-book.pdf
TEX_PACKAGES := texlive-latex-extra texlive-xetex latexmk texlive-fonts-recommended fonts-freefont-otf
tex-tools:
	@missing=""; \
	for tool in xelatex latexmk; do command -v $$tool >/dev/null 2>&1 || missing="$$missing $$tool"; done; \
	if command -v fc-list >/dev/null 2>&1 && ! fc-list | grep -q FreeSerif; then missing="$$missing FreeSerif"; fi; \
	if [ -n "$$missing" ]; then \
	  echo "make pdf needs$$missing. On Debian or Ubuntu install them with"; \
	  echo "  sudo apt-get install $(TEX_PACKAGES)"; exit 1; fi

pdf: tex-tools $(STAMP)
	rm -f $(PDF)
	$(VENV)/bin/jupyter-book build . --builder pdflatex -W --keep-going
	@test -s $(PDF) || { echo "LaTeX wrote no $(PDF): see _build/latex/libertad2-thermal-book.log"; exit 1; }
	@echo "Wrote $(PDF)"
	@if [ -f _build/html/index.html ]; then $(MAKE) --no-print-directory book; fi

## test: library unit tests and doctests (on every core, pytest-xdist), the built pages in
## Chromium and the chapters in a live JupyterLab (skipped, saying so, without a build or
## Chromium), then every notebook re-executed under nbval (one notebook per core)
UNIT_TESTS := tests --doctest-modules lib/cubesat_thermal --ignore=tests/browser --ignore=tests/live --ignore=tests/pdf
NBVAL := --nbval --nbval-sanitize-with tests/nbval_sanitize.cfg --nbval-current-env -n auto --dist loadfile notebooks
test: $(STAMP)
	$(VENV)/bin/ruff check .
	$(PY) -m pytest -n auto $(UNIT_TESTS) --durations=25
	$(PY) -m pytest tests/browser tests/live tests/pdf
	@if ls notebooks/*.ipynb >/dev/null 2>&1; then \
	  $(PY) -m pytest $(NBVAL); \
	else echo "notebooks/ holds no chapter yet: nbval had nothing to execute"; fi

## test-portable: the stored notebooks replayed under nbval with NumPy's SIMD kernels above
## the baseline switched off (NPY_DISABLE_CPU_FEATURES set to every group this NumPy can
## dispatch), so their last bits come out as on another CPU; it fails if NumPy still
## finds one of them, so the replay cannot pass by changing nothing
test-portable: $(STAMP)
	@groups="$$($(PY) -c 'from numpy._core import _multiarray_umath as m; print(" ".join(m.__cpu_dispatch__))')"; \
	echo "NPY_DISABLE_CPU_FEATURES=\"$$groups\""; \
	NPY_DISABLE_CPU_FEATURES="$$groups" $(PY) -c 'import sys; \
	  from numpy._core import _multiarray_umath as m; \
	  on = [f for f in m.__cpu_dispatch__ if m.__cpu_features__.get(f)]; \
	  print("SIMD groups in use above the baseline", m.__cpu_baseline__, ":", on or "none"); \
	  sys.exit(1 if on else 0)' && \
	NPY_DISABLE_CPU_FEATURES="$$groups" $(PY) -m pytest $(NBVAL)

## execute: run every chapter notebook again and store it with its outputs and widget
## state (what nbval then compares); NOTEBOOKS='notebooks/05-*.ipynb' for some of them
NOTEBOOKS ?= notebooks/*.ipynb
execute: $(STAMP)
	MPLCONFIGDIR=$(CURDIR)/_build/matplotlib $(VENV)/bin/jupyter nbconvert --to notebook --execute --inplace \
	  --ExecutePreprocessor.store_widget_state=True --ExecutePreprocessor.timeout=600 \
	  --ExecutePreprocessor.kernel_name=python3 $(NOTEBOOKS)

## lab: JupyterLab on the notebooks, for class (jupyterlab-myst renders the MyST markup)
lab: $(STAMP)
	@$(VENV)/bin/jupyter labextension list 2>&1 | grep -q 'jupyterlab-myst.*enabled.*OK' || \
	  echo "warning: jupyterlab-myst is not loaded: citations, equation references and exercises will show raw"
	$(VENV)/bin/jupyter lab notebooks

## bench: speed measurements (printed, never asserted); the slider-to-pixels latency in
## a live JupyterLab needs Chromium (Debian: apt-get install chromium) and says so without
bench: $(STAMP)
	$(PY) benchmarks/run.py

## mutants: mutation score (mutmut) of the physics modules against the unit tests that
## exercise each one (a measurement, slow, not in CI); MUTANT_MODULES=orbit for one. Each
## module runs in a copy under _build/mutants/<module>, with lib/ as src/: mutmut puts only
## ., src and source on sys.path, so under lib/ the tests would import nothing mutated.
## mutmut runs, for each mutant, only the selected tests that reach the mutated function,
## stopping at the first failure. The widget, fuzz and stored-notebook suites stay out:
## they are slow and test the physics only through the modules' own tests' numbers.
MUTANT_MODULES ?= viewfactors fluxes orbit_load collocation thermal fourier linear orbit sun seasons two_node
MUTANT_TESTS_viewfactors := viewfactors against_quadrature earth_cap fluxes against_paper properties attitude
MUTANT_TESTS_fluxes      := fluxes orbit_load against_paper against_quadrature thermal properties attitude power
MUTANT_TESTS_orbit_load  := orbit_load thermal fourier against_paper collocation properties power attitude environment
MUTANT_TESTS_collocation := collocation thermal two_node against_shooting power
MUTANT_TESTS_thermal     := thermal against_shooting collocation orbit_load fourier against_paper properties power attitude environment
MUTANT_TESTS_fourier     := fourier linear properties
MUTANT_TESTS_linear      := linear fourier
MUTANT_TESTS_orbit       := orbit mission_orbit sun fluxes against_paper seasons orbit_load properties
MUTANT_TESTS_sun         := sun against_astropy seasons mission_orbit environment
MUTANT_TESTS_seasons     := seasons mission_orbit sun against_astropy power environment
MUTANT_TESTS_two_node    := two_node collocation against_shooting properties power attitude
MUTMUT_VENV := _build/mutmut-venv
MUTMUT_CHILDREN ?= 1
# A systematic sample of the mutants, e.g. MUTANT_NAMES='*__mutmut_*5' (one in ten, in
# every function; fnmatch patterns on mutmut's names); empty runs them all.
MUTANT_NAMES ?=
# "module:tests/test_a.py,tests/test_b.py" for each module, for the shell loop below.
comma := ,
empty :=
space := $(empty) $(empty)
MUTANT_TABLE = $(foreach m,$(MUTANT_MODULES),$(m):$(subst $(space),$(comma),$(patsubst %,tests/test_%.py,$(MUTANT_TESTS_$(m)))))
mutants:
	@test -x $(MUTMUT_VENV)/bin/mutmut || { $(PYTHON) -m venv $(MUTMUT_VENV) && \
	  $(MUTMUT_VENV)/bin/pip install --quiet --disable-pip-version-check -r requirements.lock mutmut; }
	@set -e; for e in $(MUTANT_TABLE); do \
	  m=$${e%%:*}; files=$${e#*:}; test -n "$$files" || { echo "$$m: no MUTANT_TESTS_$$m"; exit 1; }; \
	  sel=$$(printf '"%s", ' $$(echo $$files | tr , ' ')); \
	  d=_build/mutants/$$m; rm -rf $$d; mkdir -p $$d; cp -r lib $$d/src; cp -r tests $$d/tests; \
	  printf '[tool.mutmut]\nsource_paths = ["src"]\nonly_mutate = ["src/cubesat_thermal/%s.py"]\n%s\n%s\n' $$m \
	    "pytest_add_cli_args_test_selection = [$${sel%, }]" \
	    'pytest_add_cli_args = ["-p", "no:cacheprovider", "-x", "-q"]' > $$d/pyproject.toml; \
	  start=$$(date +%s); \
	  (cd $$d && env -u PYTHONPATH $(CURDIR)/$(MUTMUT_VENV)/bin/mutmut run --max-children $(MUTMUT_CHILDREN) $(if $(MUTANT_NAMES),'$(MUTANT_NAMES)') >run.log 2>&1 || true; \
	   $(CURDIR)/$(MUTMUT_VENV)/bin/mutmut results --all true >results.txt 2>&1 || true); \
	  killed=$$(grep -c ': killed' $$d/results.txt || true); slow=$$(grep -c ': timeout' $$d/results.txt || true); \
	  total=$$(grep ': ' $$d/results.txt | grep -vc ': not checked' || true); \
	  echo "$$m: $$killed killed and $$slow timed out (caught: the tests never passed) of $$total mutants in $$(( $$(date +%s) - start )) s (survivors: $$d/results.txt)"; \
	  test "$$killed" -gt 0 || { echo "$$m: nothing killed, so the tests did not run the mutants: see $$d/run.log"; exit 1; }; \
	done

## lock: re-pin every package at the versions now installed in .venv
lock:
	@{ echo "# Exact versions for the book, the notebooks and the tests (Python 3.11)."; \
	   echo "# Regenerate: make lock"; \
	   $(PY) -m pip freeze --all | grep -v -E '^(pip|cubesat.thermal|-e |# Editable)'; } > requirements.lock

clean:
	rm -rf _build .pytest_cache _vendor js/node_modules
