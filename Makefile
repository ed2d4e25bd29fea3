# gengrasp: the README's two commands are `make demo` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build demo test asan fuzz bench clean

all: build

deps:
	@bash cmake/install_deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Runs the whole pipeline on the bundled defaults; outputs go to out/demo.
demo: build
	./$(BUILD)/app/gengrasp demo --out out/demo

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer.
asan:
	@$(MAKE) test BUILD=build-asan CMAKE_FLAGS="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DGENGRASP_SANITIZE=ON"

# libFuzzer targets for every parser (clang, AddressSanitizer + UBSan), FUZZ_SECONDS each.
FUZZ_SECONDS ?= 60
fuzz:
	@bash cmake/install_deps.sh clang
	CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGENGRASP_FUZZ=ON
	cmake --build build-fuzz -j $(JOBS)
	bash tests/fuzz/run_fuzz.sh build-fuzz $(FUZZ_SECONDS)

bench: build
	./$(BUILD)/tests/bench/gengrasp_bench

clean:
	rm -rf $(BUILD) build-asan build-fuzz
