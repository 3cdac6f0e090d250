#!/usr/bin/env bash
# The NVIDIA H100 figures of docs/PERFORMANCE.md, through scripts/device-run.sh from the unpacked
# pack's folder. First one figure for each open measurement: meshtext-bench's path (a) at 4x MSAA
# and analytic 1x and the atlas (d) at 1x on the 1080p page, the wrap and labels scenes, the
# renderers (a against e through the indirect renderer), the gradient, effects, per-character
# colour and colour-glyph scenes, and the mesh-against-indirect renderer tests. Then the rest of
# the anti-aliasing comparison ("Anti-aliasing modes": the 2160p page, 8x MSAA, analytic at 4x
# and with the cell grid, the indirect renderer at 4x per scene) and the analytic tests (but the
# FreeType comparisons), the HUD tests, the external-Vulkan and depth-convention tests. Logs go
# to $MESHTEXT_TEST_OUTPUT; results.tgz holds them all.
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
  echo "$name exit=$? :: $(grep -E '^(\([ade]\)|solid|gradient|plain|colr|none|outline|ring|shadow|both|soft[0-9]+(-walk)?|\[colors\]) ' "$out/$name.txt" | tr -s ' ')"
}
# First one figure for each open measurement (a run cut short by its time limit keeps these):
# analytic 1x against 4x MSAA and the atlas on the 1080p page, the wrap and labels scenes at 4x
# and analytic 1x, the renderers, gradients, effects, per-character colour and colour glyphs.
bench page_1920x1080_msaa4 --paths a --scene page --width 1920 --height 1080 --sizes 16 --msaa 4
bench page_1920x1080_analytic1 --paths a --scene page --width 1920 --height 1080 --sizes 16 --aa analytic --msaa 1
bench page_1920x1080_atlas1 --paths d --scene page --width 1920 --height 1080 --sizes 16 --msaa 1
bench wrap_1920x1080_msaa4 --paths a --scene wrap --n 10000,100000 --msaa 4
bench wrap_1920x1080_analytic1 --paths a --scene wrap --n 10000,100000 --aa analytic --msaa 1
bench labels_1920x1080_msaa4 --paths a --scene labels --msaa 4
bench labels_1920x1080_analytic1 --paths a --scene labels --aa analytic --msaa 1
# The automatic renderer (mesh here) against the indirect renderer, docs/PERFORMANCE.md "Renderers".
bench renderers_wrap --paths a,e --renderer indirect --n 1000,10000,100000
# Gradient paints (docs/PERFORMANCE.md "Gradients"): 1,000 gradient icons beside 10,000
# characters in the one draw, against the same scene with solid colours.
bench gradients_msaa4 --gradients 1000 --n 10000 --msaa 4
bench gradients_analytic1 --gradients 1000 --n 10000 --aa analytic --msaa 1
# Text effects and a colour per character (docs/PERFORMANCE.md "Text effects", "Colour per
# character") against plain text, 10^4 and 10^5 characters.
bench effects_msaa4 --effects none,outline,ring,shadow,both,soft2,soft8 --n 10000,100000 --msaa 4
bench effects_analytic1 --effects none,outline,ring,shadow,both,soft2,soft8 --n 10000,100000 --aa analytic --msaa 1
bench colors_msaa4 --paths a --colors both --n 10000,100000 --msaa 4
# Soft shadows from the area grids against the walk of the curves (docs/PERFORMANCE.md "Soft shadows").
bench blurgrid_analytic1 --effects none,soft2,soft8 --blur-grid both --n 10000 --aa analytic --msaa 1 --frames 10
bench blurgrid_mask4 --effects none,soft2,soft8 --blur-grid both --n 10000 --aa mask --msaa 4 --frames 10
# COLRv0 colour glyphs (docs/PERFORMANCE.md "Colour glyphs"): 10^3 to 10^5 characters, every one
# but the space a colour glyph of 3 layers, against the same components in the plain font.
bench colr_msaa4 --colr --n 1000,10000,100000 --msaa 4
bench colr_analytic1 --colr --n 1000,10000,100000 --aa analytic --msaa 1
# The mesh and indirect renderers' images against each other (tests/system/test_renderers.cpp).
[ -x bin/test_renderers ] && { timeout 120 bin/test_renderers > "$out/test_renderers.log" 2>&1; echo "test_renderers exit=$?"; }
# Then the rest of the anti-aliasing comparison.
for scene in "page --width 1920 --height 1080 --sizes 16" "page --width 3840 --height 2160 --sizes 16" \
             "labels --width 1920 --height 1080" "wrap --width 1920 --height 1080 --n 10000,100000"; do
  set -- $scene
  tag=$1_$3x$5
  if [ "$tag" = page_3840x2160 ]; then
    bench "${tag}_msaa4" --paths a --scene $scene --msaa 4
    bench "${tag}_analytic1" --paths a --scene $scene --aa analytic --msaa 1
    bench "${tag}_atlas1" --paths d --scene $scene --msaa 1
  fi
  bench "${tag}_msaa8" --paths a --scene $scene --msaa 8
  bench "${tag}_analytic4" --paths a --scene $scene --aa analytic --msaa 4
  bench "${tag}_analytic1_cells" --paths a --scene $scene --aa analytic --msaa 1 --cells on
  bench "${tag}_indirect4" --paths e --renderer indirect --scene $scene --msaa 4
done
for t in test_analytic test_text_quality test_text_renderer test_golden_paren test_text_system test_shader_layout \
         test_hud test_external_vulkan test_depth_views test_allocators test_effects \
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
