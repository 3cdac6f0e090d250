# The two commands of the README. Each sets everything up (scripts/setup.sh installs what a
# fresh Debian 12 machine lacks; a second run changes nothing), configures, builds, runs.
# `make sanitize` and `make fuzz` are the robustness runs (README "Sanitizers and fuzzing").
.PHONY: demo test setup configure build clean sanitize fuzz

setup:
	bash scripts/setup.sh

configure: setup
	cmake --preset default

build: configure
	cmake --build --preset default

demo: build
	./build/samples/meshtext-scene-labels --frames 30 --capture out/demo.png

test: build
	ctest --preset default

# The whole suite built with ASan + UBSan (clang, build-asan/). SANITIZE_TESTS: a ctest -L
# label expression to run a subset (e.g. SANITIZE_TESTS=sanitize-ci, what CI runs; that one
# builds only its own test programs, the target meshtext-sanitize-ci).
SANITIZE_TESTS ?=
sanitize: setup
	cmake --preset sanitize
	cmake --build --preset sanitize $(if $(filter sanitize-ci,$(SANITIZE_TESTS)),--target meshtext-sanitize-ci)
	ctest --preset sanitize $(if $(SANITIZE_TESTS),-L '$(SANITIZE_TESTS)')

# Each libFuzzer target for FUZZ_SECONDS on one core (build-fuzz/; tests/fuzz/run.sh).
FUZZ_SECONDS ?= 60
fuzz: setup
	cmake --preset fuzz
	cmake --build --preset fuzz
	bash tests/fuzz/run.sh $(FUZZ_SECONDS)

clean:
	rm -rf build build-asan build-fuzz build-nobuilder out
