# magman: every target installs what it needs into .venv on a fresh clone.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(VENV)/bin/pip
STAMP := $(VENV)/.installed
TASK ?= position
ALGO ?= sac
SEED ?= 0
STEPS ?=
RESUME ?=
CONTROLLER ?=
EPISODES ?= 20
COILS ?=

.PHONY: install test lint bench train baseline clean

$(STAMP): pyproject.toml constraints.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	# torch first, pinned to the CPU build on this machine's disk; then everything under the lock file.
	$(PIP) install -q -c constraints.txt torch==2.13.0
	$(PIP) install -q -c constraints.txt -e ".[train,dev]"
	touch $(STAMP)

install: $(STAMP)

test: $(STAMP)
	$(PY) -m pytest tests

lint: $(STAMP)
	$(VENV)/bin/ruff check .

bench: $(STAMP)
	$(PY) benchmarks/sim_speed.py
	$(PY) benchmarks/reward_speed.py
	$(PY) benchmarks/baselines.py

train: $(STAMP)
	$(PY) -m tasks.cli train --task $(TASK) --algo $(ALGO) --seed $(SEED) $(if $(STEPS),--steps $(STEPS)) $(if $(RESUME),--resume $(RESUME))

baseline: $(STAMP)
	$(PY) -m tasks.cli baseline --task $(TASK) --episodes $(EPISODES) $(if $(CONTROLLER),--controller $(CONTROLLER)) $(if $(COILS),--coils)

clean:
	rm -rf $(VENV) logs .pytest_cache .ruff_cache
