# The README's two commands: `make reproduce` (the paper's study) and `make test`.
# Every target first runs scripts/setup.sh, which installs only what is missing.
CONFIG ?= config/paper.yaml
CORES ?= all
VENV := .venv

.PHONY: setup reproduce test lint dry-run clean bench size-study

setup:
	@bash scripts/setup.sh

reproduce: setup
	$(VENV)/bin/snakemake --cores $(CORES) --configfile $(CONFIG)

# the size study alone (config/size_study.yaml: each calibration test at 0.5, 1 and 2 x its particles)
size-study: setup
	$(VENV)/bin/snakemake size_study figure_size_study --cores $(CORES) --configfile config/size_study.yaml

dry-run: setup
	$(VENV)/bin/snakemake --dry-run --configfile $(CONFIG)

test:
	@bash scripts/setup.sh --browser
	$(VENV)/bin/python -m pytest $(PYTEST_ARGS)

lint: setup
	$(VENV)/bin/snakemake --lint --configfile $(CONFIG)

clean:
	rm -rf results .snakemake

bench: setup
	$(VENV)/bin/python -m bench
