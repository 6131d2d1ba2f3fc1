# One entry point for setting up, testing and regenerating everything.
#   make test     set up .venv, lint, run unit tests + doctests, execute every notebook (quick mode) under nbval
#   make test-browser  the explorer (notebook 08) in JupyterLab in headless Chromium (installed if absent)
#   make figures  set up .venv, execute every notebook at full resolution; figures land in figures/
#   make lab      open the notebooks in JupyterLab
#   make bench    run the benchmark scripts (they print their own figures)
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: venv test unit notebooks lint figures lab bench clean-cache test-browser

venv: $(STAMP)

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -r requirements.txt
	$(BIN)/pip install --quiet --no-deps -e .
	touch $(STAMP)

lint: venv
	$(BIN)/ruff check .

unit: venv
	MPLBACKEND=Agg $(BIN)/pytest -q

# quick-mode figures go to build/ so that a test run never overwrites the full-resolution figures/
notebooks: venv
	MPLBACKEND=Agg QUICK=1 ROTORLIB_FIGURES=build/figures-quick $(BIN)/pytest -q -o addopts="" --nbval-lax \
		--nbval-current-env notebooks/

test: lint unit notebooks

# the system's Chromium (apt-get, when /usr/bin/chromium is absent: the step fails saying why if it cannot) driven by
# Playwright: runs notebook 08 in JupyterLab, moves the explorer's sliders, prints run time and latencies
test-browser: venv
	tools/ensure_chromium.sh
	$(BIN)/pytest -q -s tests_browser

figures: venv
	MPLBACKEND=Agg QUICK=0 $(BIN)/python tools/run_notebooks.py

lab: venv
	$(BIN)/jupyter lab notebooks/

bench: venv
	for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

clean-cache:
	rm -rf .cache
