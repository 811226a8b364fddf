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
SWEEP ?= zoo_configs/sweeps/position-arch.yml
WORKERS ?= 1
STORAGE ?=
STUDY ?=
RUNS ?=
RUN ?=
WEB_PORT ?= 9090
GRPC_PORT ?= 9877

.PHONY: install test lint bench train baseline sweep report view view-web clean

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
	$(PY) benchmarks/recorder_cost.py
	$(PY) benchmarks/train_speed.py

train: $(STAMP)
	$(PY) -m tasks.cli train --task $(TASK) --algo $(ALGO) --seed $(SEED) $(if $(STEPS),--steps $(STEPS)) $(if $(RESUME),--resume $(RESUME))

baseline: $(STAMP)
	$(PY) -m tasks.cli baseline --task $(TASK) --episodes $(EPISODES) $(if $(CONTROLLER),--controller $(CONTROLLER)) $(if $(COILS),--coils)

sweep: $(STAMP)
	$(PY) -m tasks.cli sweep --spec $(SWEEP) --workers $(WORKERS) $(if $(filter command line,$(origin TASK)),--task $(TASK)) $(if $(STORAGE),--storage $(STORAGE))

report: $(STAMP)
	$(PY) -m tasks.cli report $(if $(STUDY),--study $(STUDY)) $(if $(RUNS),--runs $(RUNS)) $(if $(STORAGE),--storage $(STORAGE))

view: $(STAMP)
	@test -n "$(RUN)" || (echo "usage: make view RUN=logs/sac/MagMan-Position-v0_1" && false)
	$(VENV)/bin/rerun $(wildcard $(RUN)/recording*.rrd)

view-web: $(STAMP)
	@test -n "$(RUN)" || (echo "usage: make view-web RUN=logs/sac/MagMan-Position-v0_1" && false)
	@echo "web viewer: http://127.0.0.1:$(WEB_PORT)/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A$(GRPC_PORT)%2Fproxy"
	$(VENV)/bin/rerun --serve-web --bind 127.0.0.1 --web-viewer-port $(WEB_PORT) --port $(GRPC_PORT) $(wildcard $(RUN)/recording*.rrd)

clean:
	rm -rf $(VENV) logs .pytest_cache .ruff_cache
