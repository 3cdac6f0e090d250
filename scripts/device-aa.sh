#!/usr/bin/env bash
# The anti-aliasing comparison of docs/PERFORMANCE.md ("Anti-aliasing modes") on the lent NVIDIA
# machine, through scripts/device-run.sh from the unpacked pack's folder: meshtext-bench's path
# (a) in every mode (4x and 8x MSAA with the device's default mode, analytic at 1x and at 4x),
# the text pipeline through the indirect renderer (e) at 4x and the atlas (d) at 1x, on the page
# scene at 1920x1080 and 3840x2160, the labels scene and the wrap scene, and the gradient scene
# (--gradients) and the colour-glyph scene (--colr) at 4x and at 1x analytic, analytic 1x with the cell grid
# (--cells on); then the analytic tests
# (but the FreeType comparisons), the renderer suites, the HUD tests, the external-Vulkan and
# depth-convention tests and the mesh-against-indirect renderer tests. Logs go to
# $MESHTEXT_TEST_OUTPUT; results.tgz holds them all.
set -u
final=${MESHTEXT_TEST_OUTPUT:-/tmp}
# Logs go straight under the output folder, so that what a run cut short by its time limit
# had written still comes back.
out=$final/aa
mkdir -p "$out"
export MESHTEXT_TEST_OUTPUT=$out
bench() {  # name, then meshtext-bench arguments
  local name=$1
  shift
  bin/meshtext-bench --frames 30 --min-ms 300 "$@" --json "$out/$name.json" > "$out/$name.txt" 2> "$out/$name.err"
  echo "$name exit=$? :: $(grep -E '^(\([ade]\)|solid|gradient|plain|colr) ' "$out/$name.txt" | tr -s ' ')"
}
for scene in "page --width 1920 --height 1080 --sizes 16" "page --width 3840 --height 2160 --sizes 16" \
             "labels --width 1920 --height 1080" "wrap --width 1920 --height 1080 --n 10000,100000"; do
  set -- $scene
  tag=$1_$3x$5
  bench "${tag}_msaa4" --paths a --scene $scene --msaa 4
  bench "${tag}_msaa8" --paths a --scene $scene --msaa 8
  bench "${tag}_analytic1" --paths a --scene $scene --aa analytic --msaa 1
  bench "${tag}_analytic4" --paths a --scene $scene --aa analytic --msaa 4
  bench "${tag}_analytic1_cells" --paths a --scene $scene --aa analytic --msaa 1 --cells on
  bench "${tag}_atlas1" --paths d --scene $scene --msaa 1
  bench "${tag}_indirect4" --paths e --renderer indirect --scene $scene --msaa 4
done
# The automatic renderer (mesh here) against the indirect renderer, docs/PERFORMANCE.md "Renderers".
bench renderers_wrap --paths a,e --renderer indirect --n 1000,10000,100000
# Gradient paints (docs/PERFORMANCE.md "Gradients"): 1,000 gradient icons beside 10,000
# characters in the one draw, against the same scene with solid colours.
bench gradients_msaa4 --gradients 1000 --n 10000 --msaa 4
bench gradients_analytic1 --gradients 1000 --n 10000 --aa analytic --msaa 1
# COLRv0 colour glyphs (docs/PERFORMANCE.md "Colour glyphs"): 10^3 to 10^5 characters, every one
# but the space a colour glyph of 3 layers, against the same components in the plain font.
bench colr_msaa4 --colr --n 1000,10000,100000 --msaa 4
bench colr_analytic1 --colr --n 1000,10000,100000 --aa analytic --msaa 1
for t in test_analytic test_text_quality test_text_renderer test_golden_paren test_text_system test_shader_layout \
         test_hud test_external_vulkan test_depth_views test_renderers test_allocators test_effects \
         test_color_glyphs_gpu; do
  [ -x bin/$t ] || continue
  echo "== $t"
  filter=""
  [ $t = test_text_system ] && filter="--gtest_filter=TextSystemTest.*"
  # The FreeType comparisons check the same GPU images as the rest, against a CPU reference
  # that takes minutes: lavapipe runs them.
  [ $t = test_analytic ] && filter="--gtest_filter=-*FreeType*"
  timeout 120 bin/$t $filter > "$out/$t.log" 2>&1; echo "exit=$?"
  grep -E '^\[analytic|FAILED|PASSED' "$out/$t.log" | head -80
done
tar -C "$out" -czf "$final/results.tgz" . && rm -rf "$out"
echo "results: $final/results.tgz"
