# The two commands of the README. Each sets everything up (scripts/setup.sh installs what a
# fresh Debian 12 machine lacks; a second run changes nothing), configures, builds, runs.
.PHONY: demo test setup configure build clean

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

clean:
	rm -rf build out
