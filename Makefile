# SwipeBot developer commands. Every target sets up (idempotently) and builds
# first, so each works from a fresh clone. See README.md.
SHELL := /bin/bash
ENV := source tools/env.sh >/dev/null 2>&1;

.PHONY: all setup build test test-fast lint format bench demo clean help

all: build

help:
	@echo "make setup   install Debian packages and the venv (idempotent)"
	@echo "make build   build the catkin workspace (build/, devel/)"
	@echo "make test    lint + every gtest, pytest and rostest; ends with 'N passed, N failed'"
	@echo "make lint    clang-format, ruff and catkin_lint checks"
	@echo "make format  rewrite C++ and Python to the project style"
	@echo "make bench   every package's benchmarks, each next to its peer"
	@echo "make demo    run scenario paper_1 headless end to end"

setup:
	@tools/setup.sh

build: setup
	@tools/build.sh

test: build
	@$(ENV) tools/build.sh tests >/dev/null && python3 tools/run_tests.py --lint

test-fast: build
	@$(ENV) python3 tools/run_tests.py --no-system

lint: setup
	@$(ENV) python3 tools/lint.py all

format: setup
	@$(ENV) python3 tools/lint.py all --fix

bench: build
	@$(ENV) python3 tools/run_benchmarks.py

demo: build
	@$(ENV) tools/demo.sh

clean:
	rm -rf build devel install src/CMakeLists.txt
