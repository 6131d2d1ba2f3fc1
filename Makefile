# One entry point for setting up, testing and regenerating everything.
#   make test     set up .venv, lint, run unit tests + doctests, execute every notebook (quick mode) under nbval
#   make figures  set up .venv, execute every notebook at full resolution; figures land in figures/
#   make lab      open the notebooks in JupyterLab
#   make bench    run the benchmark scripts (they print their own figures)
#   make portable the round-off-sensitive tests and notebooks again under numba's generic CPU target (make test
#                 runs it last)
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: venv test unit notebooks portable lint figures lab bench clean-cache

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

# The checks whose numbers round-off can move (eigenvalue filters, the least-change fit, chaotic run-ups), again
# with numba compiling for another CPU (generic x86-64: no AVX, no FMA) into an empty numba cache, and with an
# empty result cache so that every number is recomputed; see CONTRIBUTING.md, "Portable numbers".
PORTABLE_TESTS := tests/test_modal.py tests/test_calibrate.py tests/test_stability.py
PORTABLE_NOTEBOOKS := notebooks/01_model-derivation.ipynb notebooks/10_run-up.ipynb
PORTABLE_CPU ?= generic
portable: venv
	tmp=$$(mktemp -d) && trap 'rm -rf "$$tmp"' EXIT && \
	export NUMBA_CPU_NAME=$(PORTABLE_CPU) NUMBA_CACHE_DIR="$$tmp/numba" ROTORLIB_CACHE="$$tmp/cache" MPLBACKEND=Agg && \
	$(BIN)/pytest -q $(PORTABLE_TESTS) && \
	QUICK=1 ROTORLIB_FIGURES="$$tmp/figures" $(BIN)/pytest -q -o addopts="" --nbval-lax --nbval-current-env \
		$(PORTABLE_NOTEBOOKS)

test: lint unit notebooks
	$(MAKE) --no-print-directory portable

figures: venv
	MPLBACKEND=Agg QUICK=0 $(BIN)/python tools/run_notebooks.py

lab: venv
	$(BIN)/jupyter lab notebooks/

bench: venv
	for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

clean-cache:
	rm -rf .cache
