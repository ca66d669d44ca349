# gaitlab's two commands (README): `make demo` and `make test`. Both install
# any missing Debian package first, so they work on a fresh machine.
BUILD     ?= build
ASAN      ?= build-asan
FUZZ_SECONDS ?= 30
JOBS      ?= $(shell nproc)
GAITLAB   := $(BUILD)/gaitlab
RESULTS   ?= results

.PHONY: demo test deps build sanitize fuzz bench format clean results-doc reproduction

# The demo builds only the command it runs; the tests and benchmarks build
# under `make test` and `make bench`.
demo: deps $(BUILD)/build.ninja
	@echo "make demo: building the gaitlab command ($(BUILD)/gaitlab)"
	cmake --build $(BUILD) -j $(JOBS) --target gaitlab
	GAITLAB=$(GAITLAB) RESULTS=$(RESULTS) scripts/demo

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

deps:
	@scripts/install-deps

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# One sanitizer build serves make sanitize and make fuzz: clang with
# AddressSanitizer + UndefinedBehaviorSanitizer at -O1 with line tables (a
# clean build costs what the release build costs, where GCC's -O0 -g took
# three times as long, and the tests run several times faster), the
# libFuzzer harnesses beside the tests. Not the Python module: an
# instrumented extension needs libasan preloaded into the interpreter.
ASAN_CONFIGURE = cmake -S . -B $(ASAN) -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_C_FLAGS_DEBUG=-O1 -gline-tables-only" \
  "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -gline-tables-only" \
  -DGAITLAB_SANITIZE=ON -DGAITLAB_FUZZ=ON -DGAITLAB_BENCHMARKS=OFF -DGAITLAB_PYTHON=OFF

# The tests under the sanitizers.
sanitize: deps
	$(ASAN_CONFIGURE)
	cmake --build $(ASAN) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(ASAN) --output-on-failure -j $(JOBS)

# The libFuzzer harnesses of tests/fuzz, each for FUZZ_SECONDS on its
# committed corpus; CI runs them after the sanitizer tests, in their build.
fuzz: deps
	$(ASAN_CONFIGURE)
	cmake --build $(ASAN) -j $(JOBS) --target gaitlab_fuzzers
	FUZZ_SECONDS=$(FUZZ_SECONDS) scripts/fuzz $(ASAN)

# The reproduction study (docs/reproduction.md), about 9 minutes on 2 cores,
# then its table and figure.
reproduction: build
	$(GAITLAB) --config experiments/reproduction.ini reproduce --out $(RESULTS)/reproduction
	for f in md csv tex; do $(GAITLAB) tables $(RESULTS)/reproduction --format $$f --out $(RESULTS)/tables; done
	$(GAITLAB) plot $(RESULTS)/reproduction --out $(RESULTS)/figures

# docs/results.md and docs/figures/ from the last `make demo`.
results-doc: build
	RESULTS=$(RESULTS) scripts/results-doc

# Every benchmark, then the open issues' goals beside the medians; the
# repetitions interleaved at random, so that a ratio of two benchmarks is
# not a drift of the machine's load between them.
bench: build
	scripts/bench-goals $(BUILD)/bench/gaitlab_bench --benchmark_repetitions=5 \
	  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(ASAN) build-fuzz
