# Two commands do all the set-up on a fresh Debian 12 machine (as root):
#   make run    install dependencies, build (Release), solve the bundled example
#   make test   install dependencies, build (Release), run every test and each fuzz harness
#               for a few seconds
#   make fuzz   run each libFuzzer harness (tests/fuzz/) for FUZZ_SECONDS
#   make test-sanitize   the test suite again in an AddressSanitizer + UBSan build
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# The libFuzzer harnesses: a clang build of their targets only, in a folder of their own.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_SMOKE_SECONDS ?= 5
# The suite under AddressSanitizer + UBSan (.ci/run runs it after `make test`). Release: the
# sanitizers' reports name functions (symbol table). SAN_CTEST_FLAGS leaves out the tests that
# cannot run against sanitized libraries: the Python module loaded into an uninstrumented
# interpreter, and a consumer project linked against the sanitized static libraries without the
# sanitizer runtime (both run in `make test`; docs/testing.md).
SAN_BUILD ?= build-sanitize
SAN_CTEST_FLAGS ?= -E '^(python_landsite|python_pip_install|install_consumer)$$'


.PHONY: all deps configure build run test bench format check-format check-doc-paths clean fuzz-build fuzz test-sanitize

all: build

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	./scripts/timed "build" cmake --build $(BUILD) -j $(JOBS)

# The command-line tool and the libraries it links, nothing else: a fresh machine's first landing
# does not wait for the tests and benchmarks to compile.
run: configure
	./scripts/timed "build landsite" cmake --build $(BUILD) -j $(JOBS) --target landsite
	$(BUILD)/apps/landsite/landsite solve examples/paper_map.json --svg landing.svg

test: build fuzz-build
	./scripts/timed "check-format" ./scripts/check-format
	./scripts/timed "check-doc-paths" ./scripts/check-doc-paths
	cd $(BUILD) && ../scripts/timed "ctest" ctest --output-on-failure -j $(JOBS)
	FUZZ_SEED=1 ./scripts/timed "fuzz smoke" ./scripts/run-fuzzers $(FUZZ_BUILD) $(FUZZ_SMOKE_SECONDS)

fuzz-build: deps
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	      -DLANDSITE_FUZZ=ON -DLANDSITE_BUILD_TESTS=OFF -DLANDSITE_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	./scripts/timed "fuzz build" cmake --build $(FUZZ_BUILD) -j $(JOBS) --target landsite_fuzzers

fuzz: fuzz-build
	./scripts/run-fuzzers $(FUZZ_BUILD) $(FUZZ_SECONDS)

test-sanitize: deps
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=Release \
	      -DLANDSITE_SANITIZE=address,undefined -DLANDSITE_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	./scripts/timed "sanitizer build" cmake --build $(SAN_BUILD) -j $(JOBS)
	cd $(SAN_BUILD) && ../scripts/timed "sanitizer ctest" \
	  ctest --output-on-failure -j $(JOBS) --timeout 900 $(SAN_CTEST_FLAGS)

bench: build
	$(BUILD)/bench/landsite_bench

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

check-format:
	./scripts/check-format

check-doc-paths:
	./scripts/check-doc-paths

clean:
	rm -rf $(BUILD) $(FUZZ_BUILD) $(SAN_BUILD)
