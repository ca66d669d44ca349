# gaitlab's two commands (README): `make demo` and `make test`. Both install
# any missing Debian package first, so they work on a fresh machine.
BUILD     ?= build
ASAN      ?= build-asan
JOBS      ?= $(shell nproc)
GAITLAB   := $(BUILD)/gaitlab
RESULTS   ?= results

.PHONY: demo test deps build sanitize bench format clean

demo: build
	$(GAITLAB) --config experiments/first_step.ini optimize
	$(GAITLAB) --config experiments/replay_first_step.ini replay
	$(GAITLAB) --config experiments/sample_inverse.ini sample
	$(GAITLAB) --config experiments/sample_inverse.ini inverse
	@echo "demo: the paper's first step and its open-loop replay in $(RESULTS)/first_step/, the sample motion in $(RESULTS)/sample/"

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

deps:
	@scripts/install-deps

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# AddressSanitizer + UndefinedBehaviorSanitizer build of everything, then the tests.
sanitize: deps
	cmake -S . -B $(ASAN) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DGAITLAB_SANITIZE=ON -DGAITLAB_BENCHMARKS=OFF
	cmake --build $(ASAN) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(ASAN) --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/gaitlab_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(ASAN)
