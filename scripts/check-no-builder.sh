#!/usr/bin/env bash
# The build without the glyph builder (MESHTEXT_GLYPH_BUILDER=OFF), checked against the full one:
#  1. the full build bakes the glyphs of test_baked's scene (meshtext-bake) and draws them
#     (BakedDrawTest.BakedFileFromTheEnvironment), keeping the image;
#  2. a second configure in its own build folder with the option OFF builds test_baked (the
#     library and the validated context only);
#  3. neither its link line nor the executable nor the library names CGAL, GMP or MPFR;
#  4. it draws the same baked file into the same image, byte for byte, builds nothing, and
#     reports a glyph that is not baked once, drawing nothing (test_baked, every case: those
#     that need the builder skip).
#   scripts/check-no-builder.sh [FULL_BUILD] [OFF_BUILD]     (default build, build-nobuilder)
# Prints what it checked; exits 1 on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
full=${1:-build}
off=${2:-build-nobuilder}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "check-no-builder: $*" >&2
  exit 1
}

# kSceneText of tests/system/test_baked.cpp, in the font test_baked draws it with.
text="Baked glyphs: fiery Wq 0123!"
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
for exe in "$full/tools/meshtext-bake" "$full/tests/test_baked"; do
  [ -x "$exe" ] || fail "$exe: not built (ninja -C $full meshtext-bake test_baked)"
done
"$full/tools/meshtext-bake" "$font" --text "$text" -o "$work/scene.mtglyphs"
MESHTEXT_BAKED_FILE=$work/scene.mtglyphs MESHTEXT_BAKED_IMAGE_OUT=$work/full.rgba \
  "$full/tests/test_baked" --gtest_filter=BakedDrawTest.BakedFileFromTheEnvironment > "$work/full.log" ||
  { cat "$work/full.log"; fail "the full build did not draw the baked file"; }
[ -s "$work/full.rgba" ] || fail "the full build wrote no image"

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
# Samples stay configured (the tests' CMake names them), but only test_baked is built.
cmake -S . -B "$off" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMESHTEXT_GLYPH_BUILDER=OFF "${launcher[@]}" \
  > "$work/configure.log" ||
  { cat "$work/configure.log"; fail "configure with MESHTEXT_GLYPH_BUILDER=OFF failed"; }
grep -q "^MESHTEXT_GLYPH_BUILDER:BOOL=OFF" "$off/CMakeCache.txt" || fail "$off: the option is not OFF"
nice ninja -C "$off" -j"${JOBS:-2}" test_baked > "$work/build.log" || { tail -40 "$work/build.log"; fail "build failed"; }

link=$(ninja -C "$off" -t commands test_baked | tail -1)
if grep -Eiq 'cgal|gmp|mpfr' <<< "$link"; then fail "the link line names CGAL, GMP or MPFR: $link"; fi
if ldd "$off/tests/test_baked" | grep -Eiq 'libgmp|libmpfr'; then fail "test_baked loads GMP or MPFR"; fi
if nm -C "$off/modules/text/libmeshtext_text.a" 2> /dev/null | grep -q 'CGAL::'; then
  fail "libmeshtext_text.a holds CGAL code"
fi
echo "check-no-builder: $off links without CGAL, GMP and MPFR"

MESHTEXT_BAKED_FILE=$work/scene.mtglyphs MESHTEXT_BAKED_IMAGE=$work/full.rgba "$off/tests/test_baked" > "$work/off.log" ||
  { cat "$work/off.log"; fail "the build without the builder did not draw the full build's image"; }
grep -q "\[       OK \] BakedDrawTest.BakedFileFromTheEnvironment" "$work/off.log" || { cat "$work/off.log"; fail "not run"; }
echo "check-no-builder: the baked text drew the full build's image ($(stat -c %s "$work/full.rgba") bytes), byte for byte"
