# The two commands of the README:
#   make demo   install what is missing, build, run the main job on the built-in default scene
#   make test   install what is missing, build, run the whole fast suite with ctest
BUILD ?= build
JOBS  ?= $(shell nproc)
CTEST_JOBS ?= $(JOBS)
DEMO_OUT ?= out/demo

.PHONY: all deps configure build test test-long test-asan fuzz demo bench clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) -L fast --output-on-failure -j $(CTEST_JOBS) --timeout 600

test-long: build
	ctest --test-dir $(BUILD) -L long --output-on-failure -j $(CTEST_JOBS)

# The fast suite under AddressSanitizer + UndefinedBehaviorSanitizer (its own build dir).
ASAN_BUILD ?= build-asan
test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLF_WITH_BENCH=OFF \
	  "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  "-DCMAKE_C_FLAGS=-fsanitize=address,undefined -fno-omit-frame-pointer" \
	  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1:max_allocation_size_mb=4096 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan.supp \
	  ctest --test-dir $(ASAN_BUILD) -L fast --output-on-failure -j $(CTEST_JOBS) --timeout 1800

# libFuzzer targets (tests/fuzz/), clang 14 with ASan + UBSan; each runs FUZZ_RUNS inputs
# from the seed corpus (tests/fuzz/corpus.sh); logs and the summary in $(FUZZ_BUILD)/fuzz-logs.
FUZZ_BUILD ?= build-fuzz
FUZZ_RUNS ?= 1000000
fuzz: build
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLF_WITH_FUZZ=ON -DLF_WITH_MPI=OFF \
	  -DLF_WITH_BENCH=OFF -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
	  "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_scene fuzz_fit_csv fuzz_plans fuzz_h5
	bash tests/fuzz/fuzz.sh $(FUZZ_BUILD) $(BUILD)/bin/leidenfrost $(FUZZ_RUNS)

demo: build
	@bash scripts/demo.sh $(BUILD)/bin/leidenfrost $(DEMO_OUT)

bench: build
	@bash scripts/bench.sh $(BUILD)

clean:
	rm -rf $(BUILD)
