#!/usr/bin/env bash
# The install test with shared libraries: configures meshtext again in BUILD/install-shared with
# MESHTEXT_SHARED=ON (libraries only: no tests, no samples), builds the installed libraries and
# runs test_install.sh on that build, which also checks that the consumer loads the .so files.
# Arguments: the source folder, the main build folder, the consumer's source folder.
set -euo pipefail
src=$1 build=$2 consumer=$3
cached() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
shared="$build/install-shared"
options=(-DMESHTEXT_SHARED=ON -DMESHTEXT_BUILD_TESTS=OFF -DMESHTEXT_BUILD_SAMPLES=OFF)
for v in CMAKE_BUILD_TYPE CMAKE_C_COMPILER CMAKE_CXX_COMPILER CMAKE_C_COMPILER_LAUNCHER CMAKE_CXX_COMPILER_LAUNCHER \
  MESHTEXT_SANITIZERS; do
  value=$(cached $v)
  [ -z "$value" ] || options+=("-D$v=$value")
done
cmake -S "$src" -B "$shared" -G Ninja "${options[@]}" > "$build/install-shared.log" ||
  { cat "$build/install-shared.log"; exit 1; }
cmake --build "$shared" --target meshtext_text meshtext_scene >> "$build/install-shared.log" ||
  { tail -50 "$build/install-shared.log"; exit 1; }
exec "$src/tests/test_install.sh" "$shared" "$consumer"
