# The two commands of the README:
#   make demo   install what is missing, build, run the main job on the built-in default scene
#   make test   install what is missing, build, run the whole fast suite with ctest
BUILD ?= build
JOBS  ?= $(shell nproc)
CTEST_JOBS ?= $(JOBS)
DEMO_OUT ?= out/demo

.PHONY: all deps configure build test test-long demo bench clean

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

demo: build
	@bash scripts/demo.sh $(BUILD)/bin/leidenfrost $(DEMO_OUT)

bench: build
	@bash scripts/bench.sh $(BUILD)

clean:
	rm -rf $(BUILD)
