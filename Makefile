# Two commands do all the set-up on a fresh Debian 12 machine (as root):
#   make run    install dependencies, build (Release), solve the bundled example
#   make test   install dependencies, build (Release), run every test
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build run test bench format check-format clean

all: build

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/apps/landsite/landsite solve examples/paper_map.json --svg landing.svg

test: build
	./scripts/check-format
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/landsite_bench

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

check-format:
	./scripts/check-format

clean:
	rm -rf $(BUILD)
