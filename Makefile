# Two commands on a fresh Debian 12 machine: `make reproduce` and `make test`.
# Both install what is missing (YADE via apt, .venv from /usr/bin/python3.11, pinned packages).
SHELL := /bin/bash
VENV := .venv
export PATH := $(CURDIR)/$(VENV)/bin:$(PATH)
export NUMBA_CACHE_DIR := $(CURDIR)/.numba_cache
export OMP_WAIT_POLICY := PASSIVE
CORES ?= 2

.PHONY: setup reproduce test lint smoke

setup:
	@scripts/setup.sh

reproduce: setup
	snakemake --cores $(CORES)

smoke: setup
	snakemake --cores $(CORES) --config preset=smoke

lint: setup
	ruff check .

test: setup
	pytest -q tests
