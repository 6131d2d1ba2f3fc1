# One entry point for setting up, testing and regenerating everything.
#   make test     set up .venv, lint, run unit tests + doctests, execute every notebook (quick mode) under nbval,
#                 then portable (below) and test-browser: the explorer (notebook 08) in JupyterLab in headless
#                 Chromium (installed if absent)
#   make figures  set up .venv, execute every notebook at full resolution; figures land in figures/
#   make lab      open the notebooks in JupyterLab
#   make bench    run the benchmark scripts (they print their own figures)
#   make portable the round-off-sensitive tests and notebooks again under numba's generic CPU target (make test
#                 runs it)
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
USER_ID ?= $(shell id -u)

.PHONY: venv test unit notebooks portable lint figures lab bench clean-cache test-browser

# git stores notebooks/*.ipynb through nbtool's strip (.gitattributes names the filter; git config says what it runs):
# outputs saved by any editor never reach a commit. Set on every run, so that an existing .venv gets it too.
venv: $(STAMP)
	@if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then \
		git config filter.nbstrip.clean '$(BIN)/python tools/nbtool.py strip'; fi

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
	MPLBACKEND=Agg QUICK=1 ROTORLIB_FIGURES=$(CURDIR)/build/figures-quick $(BIN)/pytest -q -o addopts="" --nbval-lax \
		--nbval-current-env notebooks/

test: lint unit notebooks portable test-browser

# The checks whose numbers round-off can move (eigenvalue filters, the least-change fit, chaotic run-ups), again
# with numba compiling for another CPU (generic x86-64: no AVX, no FMA) into an empty numba cache, and with an
# empty result cache so that every number is recomputed; see CONTRIBUTING.md, "Portable numbers".
PORTABLE_TESTS := tests/test_modal.py tests/test_calibrate.py tests/test_stability.py tests/test_any_rotor_time.py \
	tests/test_periodic.py tests/test_continuation.py tests/test_hopf.py \
	tests/test_any_rotor_sweeps.py
PORTABLE_NOTEBOOKS := notebooks/01_model-derivation.ipynb notebooks/10_run-up.ipynb
PORTABLE_CPU ?= generic
portable: venv
	tmp=$$(mktemp -d) && trap 'rm -rf "$$tmp"' EXIT && \
	export NUMBA_CPU_NAME=$(PORTABLE_CPU) NUMBA_CACHE_DIR="$$tmp/numba" ROTORLIB_CACHE="$$tmp/cache" MPLBACKEND=Agg && \
	$(BIN)/pytest -q $(PORTABLE_TESTS) && \
	QUICK=1 ROTORLIB_FIGURES="$$tmp/figures" $(BIN)/pytest -q -o addopts="" --nbval-lax --nbval-current-env \
		$(PORTABLE_NOTEBOOKS)

# the system's Chromium (apt-get, when /usr/bin/chromium is absent: the step fails saying why if it cannot) driven by
# Playwright: runs notebook 08 in JupyterLab, moves the explorer's sliders, prints run time and latencies
test-browser: venv
	tools/ensure_chromium.sh
	$(BIN)/pytest -q -s tests_browser

figures: venv
	MPLBACKEND=Agg QUICK=0 $(BIN)/python tools/run_notebooks.py

# rooted at the repository (notebook 08 shows ../figures/), opening notebooks/; tools/jupyter/ adds the save hook
# that strips the notebook sources. Jupyter refuses to run as root (containers) unless told to.
lab: venv
	JUPYTER_CONFIG_PATH="$(CURDIR)/tools/jupyter$${JUPYTER_CONFIG_PATH:+:$$JUPYTER_CONFIG_PATH}" $(BIN)/jupyter lab \
		--ServerApp.root_dir="$(CURDIR)" --ContentsManager.preferred_dir=notebooks$(if $(filter 0,$(USER_ID)), --allow-root)

bench: venv
	for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

clean-cache:
	rm -rf .cache
