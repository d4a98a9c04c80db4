# Single entry point: `make demo` runs the whole graph, `make test` runs the test suite.
# Both create the virtualenv, install the pinned wheels and colcon-build the workspace first.
SHELL := /bin/bash
VENV ?= .venv
PYTHON ?= python3
# Every process started from here keeps DDS traffic on this machine, on a domain of its own.
export ROS_AUTOMATIC_DISCOVERY_RANGE := LOCALHOST
TEST_DOMAIN ?= 42
DEMO_DOMAIN ?= 43
BENCH_DOMAIN ?= 44
# `make test`: the suite in TEST_WORKERS pytest-xdist workers (0: one process), worker N on ROS domain
# TEST_DOMAIN + 10 N (tests/conftest.py) so the workers' nodes never see each other, a file's tests on one
# worker; then the `realtime` tests (wall-clock rates, latencies, schedules) alone, on a machine nothing else
# loads. PYTEST_ARGS runs just what it names, in one process.
TEST_WORKERS ?= 2
PYTEST = ROS_DOMAIN_ID=$(TEST_DOMAIN) $(WS) python -m pytest
WS := scripts/in_workspace.sh

.PHONY: all venv build lint test demo demo-aibo bench figures mutation clean

all: build

$(VENV)/.installed: requirements.txt
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet -r requirements.txt
	touch $@

venv: $(VENV)/.installed

# colcon's own stamps make a rebuild cheap; the install tree is what `ros2 run` would use.
build: venv
	$(WS) flock .build.lock colcon build --base-paths src --event-handlers console_cohesion- summary-

# ruff and mypy over src/, configured in pyproject.toml: both must be clean.
lint: venv
	$(VENV)/bin/ruff check src
	$(VENV)/bin/mypy --config-file pyproject.toml

# The tuner's database test runs a real PostgreSQL 15 server: its binaries are installed when missing.
test: build lint
	scripts/ensure_postgresql.sh
ifeq ($(PYTEST_ARGS),)
	$(PYTEST) -n $(TEST_WORKERS) --dist loadfile -m "not realtime" tests; rest=$$?; \
	$(PYTEST) -m realtime tests; realtime=$$?; \
	exit $$(( rest != 0 ? rest : realtime ))
else
	$(PYTEST) $(PYTEST_ARGS)
endif

demo: build
	ROS_DOMAIN_ID=$(DEMO_DOMAIN) $(WS) python scripts/demo.py --render $(DEMO_ARGS)

demo-aibo: build
	ROS_DOMAIN_ID=$(DEMO_DOMAIN) $(WS) python scripts/demo.py --bridge aibo $(DEMO_ARGS)

bench: build
	ROS_DOMAIN_ID=$(BENCH_DOMAIN) $(WS) python scripts/bench.py $(BENCH_ARGS)

# Mutation testing (cosmic-ray) of the core and the URBI boundary: reports/mutation/<target>.md lists survivors.
$(VENV)/.mutation-installed: requirements-mutation.txt $(VENV)/.installed
	$(VENV)/bin/pip install --quiet -r requirements-mutation.txt
	touch $@

mutation: build $(VENV)/.mutation-installed
	$(WS) python scripts/mutation.py $(MUTATION_ARGS)

figures: build
	$(WS) install/cpg_tools/lib/cpg_tools/cpg_figures --out reports/figures

clean:
	rm -rf build install log reports bench_results
