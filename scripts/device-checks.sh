#!/usr/bin/env bash
# The GPU checks run on the lent NVIDIA machine (through scripts/device-run.sh, from the
# unpacked pack's folder): the benchmark first (the numbers that need this machine most),
# the mesh path's variants, then the device test and the GPU test suites (validation on)
# and the demo. Logs go to $MESHTEXT_TEST_OUTPUT.
set -u
# Everything is written to a scratch folder and packed into one results.tgz (the device
# tool brings back at most 8 files); the main table also comes back on its own.
final=${MESHTEXT_TEST_OUTPUT:-/tmp}
out=$(mktemp -d)
export MESHTEXT_TEST_OUTPUT=$out
tag=${MESHTEXT_DEVICE_TAG:-h100}
# The four-path benchmark (tools/bench, docs/PERFORMANCE.md) with the defaults; (b) stops at
# 1e5 characters (3 draws per character: 3 million draws a frame at 1e6 would outlast the call).
if [ -x bin/meshtext-bench ]; then
  bin/meshtext-bench --b-max-n 100000 --json "$out/$tag.json" --chart "$out/$tag.png" > "$out/$tag.txt" 2> "$out/$tag.err"
  echo "meshtext-bench exit=$?"; cat "$out/$tag.txt"; grep '^\[a' "$out/$tag.err" | grep glyphlets
  cp "$out/$tag.json" "$out/$tag.png" "$out/$tag.txt" "$final/" 2>/dev/null
  # The mesh path's variants: glyphlets one per workgroup, the per-primitive (u,v) matrix;
  # then (a)-(c) in the other anti-aliasing mode (sample-rate shading); then one size only,
  # small and large, to see what scales with pixels and what with triangles.
  for v in "a --pack off" "a --barycentrics off" "abc --aa shading --n 10000,100000" \
           "acd --sizes 8 --n 100000" "acd --sizes 64 --n 100000"; do
    set -- $v
    name=${tag}_$(echo "$v" | tr -d ' -' | tr ',' '_')
    bin/meshtext-bench --b-max-n 100000 --paths "$@" --json "$out/$name.json" > "$out/$name.txt" 2>&1
    echo "meshtext-bench --paths $v exit=$?"; grep -E '^\([abcd]\)|^meshtext' "$out/$name.txt"
  done
fi
for t in test_device test_golden_paren test_text_renderer test_text_quality test_perf test_text_system test_vector \
         test_limits test_frames test_scene_render; do
  [ -x bin/$t ] || continue
  echo "== $t"
  filter=""
  [ $t = test_text_system ] && filter="--gtest_filter=TextSystemTest.*"  # the rest is CPU-only (hb-shape)
  MESHTEXT_BENCH=bin/meshtext-bench bin/$t $filter > "$out/$t.log" 2>&1; echo "exit=$?"
  grep -E '^\[(samples|resolve|baseline|emulated|extension|text_|packed|paths|capture|indirect|limit)|^(device|driver|vulkan|task|mesh|barycentrics|sample counts|pipeline|timestamps|maxStorage|emulated vs|mesh vs|n=|components=)|FAILED|PASSED|validation' "$out/$t.log" | grep -v '^\[ RUN' | head -60
done
bin/meshtext-demo --validation -o "$out/paren.png"
[ -x bin/meshtext-scene-labels ] && bin/meshtext-scene-labels --frames 30 --capture "$out/scene.png" --validation
tar -C "$out" -czf "$final/results.tgz" .
echo "results: $final/results.tgz"
