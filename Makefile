# The user's verbs. Every target that builds first makes sure the Debian packages are there.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
# CI builds with warnings as errors; a user's build only warns.
WERROR ?= $(if $(CI),ON,OFF)
CMAKE_FLAGS ?=

.PHONY: deps configure build test reproduce references bench study fuzz clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DHLPM_WERROR=$(WERROR) $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

reproduce: build
	@bash scripts/reproduce.sh $(BUILD_DIR)/hlpm

# Rewrites tests/reference/ from experiments/ci/: only on purpose, never from the tests.
references: build
	@bash scripts/references.sh $(BUILD_DIR)/hlpm

bench: build
	@bash scripts/bench.sh $(BUILD_DIR)

# Accuracy against cost over time steps and lattice spacings: the brittle plate and the bare beam.
study: build
	@bash scripts/study.sh $(BUILD_DIR)/hlpm

fuzz: deps
	@bash scripts/fuzz.sh

clean:
	rm -rf $(BUILD_DIR)
