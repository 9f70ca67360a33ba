# Two commands on a fresh Debian 12 machine: `make reproduce` and `make test`.
# Both install what is missing (YADE via apt, .venv from /usr/bin/python3.11, pinned packages).
SHELL := /bin/bash
VENV := .venv
export PATH := $(CURDIR)/$(VENV)/bin:$(PATH)
export NUMBA_CACHE_DIR := $(CURDIR)/.numba_cache
export OMP_WAIT_POLICY := PASSIVE
CORES ?= 2
# what the report covers: everything of `all` and the stability-at-the-extremes tables
REPORT_TARGETS ?= all stability

.PHONY: setup setup-test reproduce report test lint smoke

setup:
	@scripts/setup.sh

# the tests also open the report in Debian's chromium (headless)
setup-test:
	@WITH_BROWSER=1 scripts/setup.sh

reproduce: setup
	snakemake --cores $(CORES)

# results/report.html: Snakemake's HTML report of REPORT_TARGETS (built first if missing);
# pass --config preset=... through SNAKEMAKE_ARGS, e.g. make report SNAKEMAKE_ARGS="--config preset=smoke"
report: setup
	snakemake --cores $(CORES) $(REPORT_TARGETS) $(SNAKEMAKE_ARGS)
	snakemake --report results/report.html $(REPORT_TARGETS) $(SNAKEMAKE_ARGS)

smoke: setup
	snakemake --cores $(CORES) --config preset=smoke

lint: setup
	ruff check .

test: setup-test
	pytest -q tests
