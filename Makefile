# swarmmap: `make run` and `make test` each work alone on a fresh Debian 12 machine.
JOBS ?= $(shell nproc)
BUILD ?= build
CMAKE_FLAGS ?=
MAKEFLAGS += --no-print-directory

.PHONY: all deps build run test bench asan tsan fuzz clean format

all: build

deps:
	@bash scripts/deps.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

run: build
	@bash scripts/demo.sh $(BUILD)/swarmmap

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	@bash scripts/bench.sh $(BUILD)

# Unit tests under AddressSanitizer and UndefinedBehaviorSanitizer (used by .ci/run).
asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DSWARMMAP_SANITIZE=ON \
	  -DSWARMMAP_BENCH=OFF >/dev/null
	@cmake --build build-asan -j $(JOBS)
	@cd build-asan && LSAN_OPTIONS=suppressions=$(CURDIR)/.ci/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j $(JOBS) -L unit

# The parallel parts under ThreadSanitizer (used by .ci/run): the job pool's tests, then two
# studies run on two threads (a thesis study and an exploration study, each a few short runs).
TSAN_ENV = TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(CURDIR)/.ci/tsan.supp
tsan: deps
	@cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSWARMMAP_TSAN=ON \
	  -DSWARMMAP_BENCH=OFF >/dev/null
	@cmake --build build-tsan -j $(JOBS) --target eval_tests swarmmap
	@$(TSAN_ENV) build-tsan/eval_tests --gtest_filter='RunParallel.*'
	@d=$$(mktemp -d) && $(TSAN_ENV) build-tsan/swarmmap study thesis --jobs 2 --quiet \
	  --only p1-laser-s1-5min p1-sonar-s1-5min --readings friction --out $$d/thesis && \
	  $(TSAN_ENV) build-tsan/swarmmap study controllers --jobs 2 --quiet --out $$d/controllers && \
	  rm -rf $$d && echo "tsan: no data race reported"

# The loaders under libFuzzer with ASan + UBSan (clang), FUZZ_SECONDS per target (default 60);
# see docs/fuzzing.md. `make test` replays the kept corpus (fuzz/corpus) with the normal build.
fuzz:
	@bash scripts/deps.sh fuzz
	@cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DSWARMMAP_FUZZ=ON -DSWARMMAP_TESTS=OFF -DSWARMMAP_BENCH=OFF >/dev/null
	@cmake --build build-fuzz -j $(JOBS) --target $$(cd fuzz/targets && ls *.cpp | sed 's/^/fuzz_/; s/\.cpp$$//')
	@bash scripts/fuzz.sh build-fuzz

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) build-asan build-tsan build-fuzz
