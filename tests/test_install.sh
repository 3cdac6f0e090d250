#!/usr/bin/env bash
# Installs the build into a temporary prefix and builds an outside project against it with
# find_package(meshtext CONFIG). Arguments: the build folder, the consumer's source folder.
set -euo pipefail
build=$1 consumer=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
# The consumer is built by the build's compiler, and with its sanitizers when it has them (the
# sanitize preset): the installed libraries then need their runtimes.
cached() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
options=(-DCMAKE_CXX_COMPILER="$(cached CMAKE_CXX_COMPILER)")
sanitizers=$(cached MESHTEXT_SANITIZERS)
[ -z "$sanitizers" ] || options+=(-DCMAKE_CXX_FLAGS="-fsanitize=$sanitizers" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=$sanitizers")
cmake -S "$consumer" -B "$tmp/build" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" "${options[@]}" > "$tmp/configure.log" ||
  { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" > "$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
"$tmp/build/consumer"
"$tmp/build/scene_consumer"
# Shared libraries (MESHTEXT_SHARED): installed as .so files, and what the consumer loads.
if [ "$(cached MESHTEXT_SHARED)" = ON ]; then
  for lib in engine text scene; do
    ls "$tmp"/prefix/lib*/libmeshtext_$lib.so > /dev/null || { echo "no libmeshtext_$lib.so installed"; exit 1; }
  done
  # ldd's whole output first: grep -q stops reading at the match, and under pipefail the
  # SIGPIPE that ldd may then get fails the pipeline even though the library was found.
  libs=$(ldd "$tmp/build/consumer")
  grep -q "libmeshtext_text.so => $tmp/prefix" <<<"$libs" ||
    { echo "the consumer does not load the installed libmeshtext_text.so:"; ldd "$tmp/build/consumer"; exit 1; }
  echo "shared: the consumer loads $(ldd "$tmp/build/consumer" | grep -c "libmeshtext_.*=> $tmp/prefix") libraries of the prefix"
fi
# The installed sample (README.md's example) builds as a project of its own.
sample="$tmp/prefix/share/meshtext/samples/hello_text"
cmake -S "$sample" -B "$tmp/sample" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" "${options[@]}" > "$tmp/sample.log" &&
  cmake --build "$tmp/sample" >> "$tmp/sample.log" || { cat "$tmp/sample.log"; exit 1; }
"$tmp/sample/meshtext-hello-text" --help | head -1
