# The user's verbs. Every target that builds first makes sure the Debian packages are there.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
# CI builds with warnings as errors; a user's build only warns.
WERROR ?= $(if $(CI),ON,OFF)
CMAKE_FLAGS ?=

.PHONY: deps configure build test sanitize reproduce references bench study map validate fuzz clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DHLPM_WERROR=$(WERROR) $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in its own build
# directory: -O1 with line tables (fast to build, readable stacks), no benchmarks. A sanitizer
# finding in hlpm or in a command the tests run exits 86, so no test mistakes it for an exit
# code of hlpm's; every leak is reported. Waiting OpenMP threads
# sleep instead of spinning: the instrumented two-thread runs share the cores with other tests.
SANITIZE_DIR ?= build-sanitize
sanitize: deps
	@cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
	  -DHLPM_SANITIZE=ON -DHLPM_BENCH=OFF -DHLPM_WERROR=$(WERROR) $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && \
	  OMP_WAIT_POLICY=passive ASAN_OPTIONS=detect_leaks=1:exitcode=86:strict_string_checks=1:detect_stack_use_after_return=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=86 \
	  ctest --output-on-failure -j $(JOBS)

# Builds only what it runs: hlpm and the two modules it loads, not the tests or benchmarks.
reproduce: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target hlpm
	@bash scripts/reproduce.sh $(BUILD_DIR)/hlpm

# Rewrites tests/reference/ from experiments/ci/: only on purpose, never from the tests.
# VARIANTS="ci_a ci_b" rewrites only those.
VARIANTS ?=
references: build
	@bash scripts/references.sh $(BUILD_DIR)/hlpm $(VARIANTS)

bench: build
	@bash scripts/bench.sh $(BUILD_DIR)

# Accuracy against cost over time steps and lattice spacings: the brittle plate and the bare beam.
# The dynamic fracture benchmarks at full size (docs/validation.md): out/validation/.
validate: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target hlpm
	@bash scripts/validate.sh $(BUILD_DIR)/hlpm

study: build
	@bash scripts/study.sh $(BUILD_DIR)/hlpm

# The ductility map: the (p, 2p) plates at three rates, with and without scatter, two sweeps.
map: build
	@bash scripts/map.sh $(BUILD_DIR)/hlpm

fuzz: deps
	@bash scripts/fuzz.sh

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR)
