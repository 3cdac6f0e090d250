#!/usr/bin/env bash
# The GPU checks run on the lent NVIDIA machine (through scripts/device-run.sh, from the
# unpacked pack's folder): the device test, the GPU test suites (validation on), the demo,
# and the anti-aliasing mode timings of meshtext-render. Logs go to $MESHTEXT_TEST_OUTPUT.
set -u
# Everything is written to a scratch folder and packed into one results.tgz (the device
# tool brings back at most 8 files).
final=${MESHTEXT_TEST_OUTPUT:-/tmp}
out=$(mktemp -d)
export MESHTEXT_TEST_OUTPUT=$out
# First what the device offers and the foundation's golden, then the benchmark (the
# numbers that need this machine most), then the suites and the AA timings.
for t in test_device test_golden_paren; do
  echo "== $t"; bin/$t > "$out/$t.log" 2>&1; echo "exit=$?"
  grep -E '^(device|driver|vulkan|task|mesh|barycentrics|sample counts|pipeline|timestamps|maxStorage)|^\[(emulated|extension)|emulated vs|FAILED|PASSED|validation' "$out/$t.log"
done
# The four-path benchmark (tools/bench, docs/PERFORMANCE.md); (b) stops at 1e5 characters
# (3 draws per character: 3 million draws a frame at 1e6 would outlast the device call).
if [ -x bin/meshtext-bench ]; then
  bin/meshtext-bench --b-max-n 100000 --json "$out/h100.json" --chart "$out/h100.png" > "$out/h100.txt" 2> "$out/h100.err"
  echo "meshtext-bench exit=$?"; cat "$out/h100.txt"
  # The mesh path's other modes (the default is gl_SampleMask with barycentrics where offered):
  # sample-rate shading, and the per-primitive (u,v) matrix.
  for v in "shading auto" "mask off" "shading off"; do
    set -- $v
    bin/meshtext-bench --paths a --aa $1 --barycentrics $2 --json "$out/h100_a_$1_$2.json" > "$out/h100_a_$1_$2.txt" 2>&1
    echo "meshtext-bench --aa $1 --barycentrics $2 exit=$?"; grep -E '^\(a\)|^meshtext' "$out/h100_a_$1_$2.txt"
  done
  # Back even if later steps time out; the device tool returns at most 8 files, so the rest
  # travel in results.tgz.
  cp "$out/h100.json" "$out/h100.png" "$out/h100.txt" "$final/" 2>/dev/null
fi
for t in test_frames test_text_renderer test_text_quality test_scene_render test_text_system; do
  [ -x bin/$t ] || continue
  echo "== $t"
  filter=""
  [ $t = test_text_system ] && filter="--gtest_filter=TextSystemTest.*"  # the rest is CPU-only (hb-shape)
  bin/$t $filter > "$out/$t.log" 2>&1; echo "exit=$?"
  grep -E '^\[(samples|resolve|baseline|emulated|extension|text_)|^(device|driver|vulkan|task|mesh|barycentrics|sample counts|pipeline|timestamps|maxStorage|emulated vs|mesh vs|n=|task=)|FAILED|PASSED|validation' "$out/$t.log" | grep -v '^\[ RUN'
done
bin/meshtext-demo --validation -o "$out/paren.png"
[ -x bin/meshtext-scene-labels ] && bin/meshtext-scene-labels --frames 30 --capture "$out/scene.png" --validation
# AA modes: one invocation per sample vs per pixel with gl_SampleMask, both barycentric paths.
text=$(head -c 4000 /usr/share/common-licenses/GPL-3 | tr '\n' ' ' | fold -w 150)
text="$text
$text"
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
for msaa in 4 8; do
  for aa in shading mask; do
    for bary in off on; do
      printf 'msaa=%s aa=%s barycentrics=%s ' $msaa $aa $bary
      bin/meshtext-render --font $font --size 14 --width 1920 --height 1080 --msaa $msaa --aa $aa \
        --barycentrics $bary --frames 15 --stats --text "$text" -o "$out/aa_${msaa}_${aa}_${bary}.png"
    done
  done
  printf 'msaa=%s vertex-baseline ' $msaa
  bin/meshtext-render --font $font --size 14 --width 1920 --height 1080 --msaa $msaa --path vertex \
    --frames 15 --stats --text "$text" -o "$out/aa_${msaa}_vertex.png"
done
tar -C "$out" -czf "$final/results.tgz" .
echo "results: $final/results.tgz"
