# magman: every target installs what it needs into .venv on a fresh clone.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(VENV)/bin/pip
STAMP := $(VENV)/.installed
TASK ?= position
# ALGO: sac, ddpg, tqc or crossq (tasks/catalogue/configs.py ALGOS; zoo_configs/<algo>.yml)
ALGO ?= sac
# RECIPE: how the task is learned (tasks/catalogue/recipes.py; default: the task's own, e.g. shaping -> residual)
RECIPE ?=
SEED ?= 0
STEPS ?=
RESUME ?=
CHECKPOINT ?=
THREADS ?=
CONTROLLER ?=
EPISODES ?= 20
COILS ?=
SWEEP ?= zoo_configs/sweeps/position-arch.yml
WORKERS ?= 1
# expanded once here: sweep, report and learn export it back as MAGMAN_STORAGE (a recursive ?= would refer to itself)
ifeq ($(origin STORAGE),undefined)
STORAGE := $(MAGMAN_STORAGE)
endif
STUDY ?=
RUNS ?=
RUN ?=
# METRIC: make compare's table value, one of score, success, return, error (default: the task's own)
METRIC ?=
AGENT ?=
TRAINED_AGENT ?=
FIRST_SEED ?= 1000
N_OBJECTS ?=
PARAMS ?=
TASKS ?=
# ALGOS: the learning benchmark's algorithms, any of sac ddpg tqc crossq
ALGOS ?= sac ddpg
SEEDS ?= 3
WEB_PORT ?= 9090
GRPC_PORT ?= 9877

.PHONY: install test lint bench train baseline evaluate learn sweep report compare view view-web clean tasks recipes readme

$(STAMP): pyproject.toml constraints.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	# torch first, pinned to the CPU build on this machine's disk; then everything under the lock file.
	$(PIP) install -q -c constraints.txt torch==2.13.0
	$(PIP) install -q -c constraints.txt -e ".[train,dev]"
	touch $(STAMP)

install: $(STAMP)

# The suite on up to 4 worker processes (pytest-xdist), each test file on one worker (its module fixtures once):
# 7.5 minutes here on 2 cores against 12.7 in one process.
test: $(STAMP)
	$(PY) -m pytest -n auto --maxprocesses 4 --dist loadfile tests

lint: $(STAMP)
	$(VENV)/bin/ruff check .

bench: $(STAMP)
	$(PY) benchmarks/sim_speed.py
	$(PY) benchmarks/fidelity.py
	$(PY) benchmarks/reward_speed.py
	$(PY) benchmarks/baselines.py
	$(PY) benchmarks/recorder_cost.py
	$(PY) benchmarks/train_speed.py

# STEPS is the run's total of env steps (a resume trains until the run has STEPS); a resume takes TASK, ALGO and
# SEED from the run, so they are passed only when given on the command line.
given = $(filter command line environment,$(origin $(1)))
train: $(STAMP)
	$(PY) -m tasks.cli train $(if $(or $(call given,TASK),$(if $(RESUME),,new)),--task $(TASK)) \
		$(if $(or $(call given,ALGO),$(if $(RESUME),,new)),--algo $(ALGO)) \
		$(if $(or $(call given,SEED),$(if $(RESUME),,new)),--seed $(SEED)) \
		$(if $(STEPS),--steps $(STEPS)) $(if $(RESUME),--resume $(RESUME)) \
		$(if $(CHECKPOINT),--checkpoint $(CHECKPOINT)) $(if $(THREADS),--threads $(THREADS)) \
		$(if $(TRAINED_AGENT),--trained-agent $(TRAINED_AGENT)) $(if $(RECIPE),--recipe $(RECIPE))

# The catalogues as tables: tasks (what is solved) and recipes (how it is learned); readme regenerates the
# README's generated tables from them.
tasks: $(STAMP)
	$(PY) -m tasks.cli tasks

recipes: $(STAMP)
	$(PY) -m tasks.cli recipes

readme: $(STAMP)
	$(PY) -m tasks.cli readme --write

baseline: $(STAMP)
	$(PY) -m tasks.cli baseline --task $(TASK) --episodes $(EPISODES) --first-seed $(FIRST_SEED) $(if $(CONTROLLER),--controller $(CONTROLLER)) $(if $(COILS),--coils)

# AGENT: an agent folder (benchmarks/agents/<task>/<recipe>/<algo>) or a run folder; TASK only when given.
evaluate: $(STAMP)
	@test -n "$(AGENT)" || (echo "usage: make evaluate AGENT=benchmarks/agents/position/scratch/sac [TASK=] [EPISODES=20] [FIRST_SEED=1000] [PARAMS=\"key=value ...\"] [N_OBJECTS=5,10]" >&2 && exit 2)
	$(PY) -m tasks.cli evaluate --agent $(AGENT) $(if $(call given,TASK),--task $(TASK)) --episodes $(EPISODES) \
		--first-seed $(FIRST_SEED) $(if $(PARAMS),--param $(PARAMS)) $(if $(N_OBJECTS),--n-objects $(N_OBJECTS))

# The learning benchmark (benchmarks/learning.py, docs/learning-benchmark.md): the matrix of
# benchmarks/learning_matrix.yml. TASKS: rows or tasks (default all); RECIPES: only these recipes; ALGOS / SEEDS:
# only these algorithms / seeds 0..SEEDS-1 (default each row's own); WORKERS (default 2 here) share one job queue
# (SQLite under logs/learning/, or STORAGE / MAGMAN_STORAGE for many machines); REPORT=1: the report only. STEPS
# (>= 1) trains to STEPS instead of each row's budget: such runs are scored but neither recorded nor shipped.
learn: $(STAMP)
	$(PY) benchmarks/learning.py $(if $(TASKS),--settings $(TASKS)) $(if $(RECIPES),--recipes $(RECIPES)) \
		$(if $(call given,ALGOS),--algos $(ALGOS)) $(if $(call given,SEEDS),--seeds $(SEEDS)) \
		--workers $(if $(call given,WORKERS),$(WORKERS),2) $(if $(STEPS),--steps $(STEPS)) $(if $(REPORT),--report-only)

# STORAGE (a database URL, password included; default the environment's MAGMAN_STORAGE) reaches sweep and report
# through the environment as MAGMAN_STORAGE, never on the command line make prints.
sweep report learn: export MAGMAN_STORAGE = $(STORAGE)
sweep: $(STAMP)
	$(PY) -m tasks.cli sweep --spec $(SWEEP) --workers $(WORKERS) $(if $(filter command line,$(origin TASK)),--task $(TASK)) \
		$(if $(THREADS),--threads $(THREADS))

report: $(STAMP)
	$(PY) -m tasks.cli report $(if $(STUDY),--study $(STUDY)) $(if $(RUNS),--runs $(RUNS))

# One task's recipes and algorithms (or RUNS="folders, globs") on one figure and table, written to
# benchmarks/results/compare/compare_<TASK>.png and .md; without TASK (and RUNS), rliable's aggregate across every
# task's committed records (compare_across_tasks.md). docs/compare.md.
compare: $(STAMP)
	$(PY) -m tasks.cli compare $(if $(call given,TASK),--task $(TASK),$(if $(RUNS),,--across-tasks)) \
		$(if $(RUNS),--runs $(RUNS)) $(if $(METRIC),--metric $(METRIC))

view: $(STAMP)
	@test -n "$(RUN)$(AGENT)" || (echo "usage: make view RUN=logs/sac/MagManTask-position-v0_1 | AGENT=benchmarks/agents/position/scratch/sac" >&2 && exit 2)
	$(PY) -m tasks.cli view $(if $(AGENT),--agent $(AGENT) $(if $(call given,TASK),--task $(TASK)) $(if $(PARAMS),--param $(PARAMS)),--run $(RUN))

view-web: $(STAMP)
	@test -n "$(RUN)" || (echo "usage: make view-web RUN=logs/sac/MagManTask-position-v0_1" >&2 && exit 2)
	$(PY) -m tasks.cli view --web --run $(RUN) --web-port $(WEB_PORT) --grpc-port $(GRPC_PORT)

clean:
	rm -rf $(VENV) logs .pytest_cache .ruff_cache
