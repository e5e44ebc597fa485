# Two entry points, each creating (or reusing) the virtual environment from pyproject.toml:
#   make study   run the default study through Snakemake
#   make test    run the test suite (make test-quick: the fast tier)
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp
JOBS ?= 2

.PHONY: study convergence convergence-rotating convergence-rotating-variational validation-rotating-variational validation validation-peaks validation-fine validation-friction validation-rotating report test test-quick bench lint clean clean-cache

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test,slurm]"
	touch $(STAMP)

study: $(STAMP)
	$(BIN)/snakemake --profile workflow/profiles/default

# the solver issue's 1.2 m resolution ladder (S1616, S1322 at 25 to 10 mm), about 1 h 45 min on 2
# cores; convergence-rotating the same with the rotating crack frame
convergence: $(STAMP)
	$(BIN)/snakemake --profile workflow/profiles/default --configfile config/config.yaml config/convergence.yaml --config threads=1

convergence-rotating: $(STAMP)
	$(BIN)/snakemake --profile workflow/profiles/default --configfile config/config.yaml config/convergence.yaml config/convergence_rotating.yaml --config threads=1

# both rotating studies with the variational hourglass control (the decision rule of 2026-12-25)
convergence-rotating-variational: $(STAMP)
	$(BIN)/snakemake --profile workflow/profiles/default --configfile config/config.yaml config/convergence.yaml config/convergence_rotating.yaml config/convergence_rotating_variational.yaml --config threads=1

validation-rotating-variational: $(STAMP)
	$(BIN)/snakemake --profile workflow/profiles/default --configfile config/config.yaml config/validation.yaml config/validation_rotating.yaml config/validation_rotating_variational.yaml --config threads=1

validation: $(STAMP)
	$(BIN)/snakemake --profile workflow/profiles/default --configfile config/config.yaml config/validation.yaml

# overlays on the validation study, one thread per run (config/validation_OVERLAY.yaml):
#   validation-peaks     the 7.14 mm rung to 24 ms (the peaks' convergence), about 1.3 hours on 2 cores
#   validation-fine      the two finest rungs (10 and 7.14 mm), about 1.5 hours on 2 cores
#   validation-friction  the two finest rungs with crack friction 0.7 (the 2026-12-18 decision rule), about 1.5 hours
#   validation-rotating  the two finest rungs with the rotating crack frame (the 2026-12-22 decision rule)
VALIDATION_OVERLAYS := validation-peaks validation-fine validation-friction validation-rotating
$(VALIDATION_OVERLAYS): validation-%: $(STAMP)
	$(BIN)/snakemake --profile workflow/profiles/default --configfile config/config.yaml config/validation.yaml config/validation_$*.yaml --config threads=1

report: $(STAMP)
	$(BIN)/snakemake --profile workflow/profiles/default --report results/report/report.html

test: $(STAMP)
	$(BIN)/python -m pytest -n $(JOBS) --dist loadgroup --durations=25 tests

# the fast tier for development (about 3 minutes): everything not marked slow
test-quick: $(STAMP)
	$(BIN)/python -m pytest -n $(JOBS) --dist loadgroup -m "not slow" --durations=10 tests

bench: $(STAMP)
	$(BIN)/sphrc bench --material elastic
	$(BIN)/sphrc bench --material concrete
	$(BIN)/sphrc bench --reduced --figure docs/figures/design_chart_S1616.png

lint: $(STAMP)
	$(BIN)/snakemake --lint

# the numba cache lives in src/sphrc/__pycache__/numba-<hash of the sources> (a new one after any
# edit, see sphrc/__init__.py); this removes all of them
clean-cache:
	rm -rf src/sphrc/__pycache__/numba-*
	find src -name "*.nbi" -delete -o -name "*.nbc" -delete

clean:
	find results -mindepth 1 -maxdepth 1 ! -name .gitkeep -exec rm -rf {} +
	rm -rf .snakemake
