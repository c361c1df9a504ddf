# The two commands of the README, for a fresh Debian machine:
#   make demo   installs what is missing, builds, explores cup4 with the active controller, scores it
#   make test   installs what is missing, builds, runs the test suite
# Other targets: build, test-sanitize (fast tests under ASan + UBSan), fuzz (the
# libFuzzer targets of tests/fuzz, in the sanitizer build), bench, clean.

BUILD_DIR    ?= build
SANITIZE_DIR ?= build-sanitize
JOBS         ?= $(shell nproc)
DEMO_DIR     ?= $(BUILD_DIR)/demo
PALPATE      := $(BUILD_DIR)/cli/palpate
# The sanitizer build uses clang, so that the fuzz targets can share it.
SANITIZE_CC  ?= clang
SANITIZE_CXX ?= clang++
SANITIZE_FUZZ = $(if $(findstring clang,$(SANITIZE_CXX)),ON,OFF)
FUZZ_SECONDS ?= 90
FUZZ_TARGETS ?=

.PHONY: bootstrap configure build test configure-sanitize test-sanitize fuzz demo bench clean

bootstrap:
	@scripts/bootstrap

configure: bootstrap
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release > $(BUILD_DIR).configure.log 2>&1 \
	  || (cat $(BUILD_DIR).configure.log; exit 1)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS) -- --no-print-directory

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS)

configure-sanitize: bootstrap
	@command -v $(SANITIZE_CXX) > /dev/null || { echo "$(SANITIZE_CXX) not found: install clang and libclang-rt-dev," \
	  "or build without the fuzz targets: SANITIZE_CC=gcc SANITIZE_CXX=g++"; exit 1; }
	@cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Release \
	  -DCMAKE_C_COMPILER=$(shell command -v $(SANITIZE_CC)) -DCMAKE_CXX_COMPILER=$(shell command -v $(SANITIZE_CXX)) \
	  -DPALPATE_SANITIZE=ON -DPALPATE_FUZZ=$(SANITIZE_FUZZ) -DPALPATE_BUILD_BENCH=OFF \
	  > $(SANITIZE_DIR).configure.log 2>&1 || (cat $(SANITIZE_DIR).configure.log; exit 1)

# The fast tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer.
test-sanitize: configure-sanitize
	cmake --build $(SANITIZE_DIR) -j$(JOBS) -- --no-print-directory
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SANITIZE_DIR) -L fast --output-on-failure -j$(JOBS)

# Each input reader under libFuzzer on FUZZ_RUNS inputs from FUZZ_SEED (at most
# FUZZ_SECONDS), from a scratch copy of its committed corpus
# (tests/fuzz/run_fuzz); fails on any finding.
# FUZZ_TARGETS (e.g. "cloud_ply urdf") runs only those.
fuzz: configure-sanitize
	cmake --build $(SANITIZE_DIR) -j$(JOBS) --target palpate_fuzz_targets -- --no-print-directory
	tests/fuzz/run_fuzz $(SANITIZE_DIR)/tests/fuzz $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# The main job on the default scene (`palpate demo`): the active controller
# explores cup4 (Exp 2), then the run's cloud is scored on the cup's inside.
demo: build
	@mkdir -p $(DEMO_DIR)
	@rm -rf $(DEMO_DIR)/exp2-cup4-active
	$(PALPATE) demo --out $(DEMO_DIR)/exp2-cup4-active

bench: build
	@for b in $(BUILD_DIR)/bench/*_bench; do echo "== $$b"; $$b --benchmark_min_time=0.5; done

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(BUILD_DIR).configure.log $(SANITIZE_DIR).configure.log
