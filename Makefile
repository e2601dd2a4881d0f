# swarmmap: `make run` and `make test` each work alone on a fresh Debian 12 machine.
JOBS ?= $(shell nproc)
BUILD ?= build
CMAKE_FLAGS ?=
MAKEFLAGS += --no-print-directory

.PHONY: all deps build run test bench asan fuzz clean format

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
	rm -rf $(BUILD) build-asan build-fuzz
