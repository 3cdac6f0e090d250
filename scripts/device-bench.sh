#!/usr/bin/env bash
# The benchmark on the lent NVIDIA machine (through scripts/device-run.sh, from the unpacked
# pack's folder): meshtext-bench over N = 1e3 .. 1e6 through the four paths, then the perf
# test suite (frame captures + the --quick bench check). Pack first, here:
#
#   scripts/device-pack.sh build/tools/meshtext-bench build/tests/test_perf --files \
#     /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf /usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf \
#     /usr/share/fonts/opentype/sourcesans3/SourceSans3-Regular.otf /usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc
#   run(command="bash scripts/device-run.sh 'bash $MESHTEXT_REPO/scripts/device-bench.sh'", carry=[".devpack", ".gl"])
#
# Writes to $MESHTEXT_TEST_OUTPUT: h100.json, h100.png, h100.txt (the table), h100_mask.json /
# h100_mask.txt (path (a) with --aa mask) and
# perf-results.tgz (test_perf's log, captures and perf_capture.json). Copy the first three
# to docs/perf/ and the table into docs/PERFORMANCE.md's "NVIDIA H100" section.
set -u
out=${MESHTEXT_TEST_OUTPUT:-/tmp}
bin/meshtext-bench --json "$out/h100.json" --chart "$out/h100.png" > "$out/h100.txt" 2> "$out/h100.err"
echo "meshtext-bench exit=$?"
cat "$out/h100.txt"
# The mesh path's other AA mode (one invocation per pixel, gl_SampleMask), path (a) only.
bin/meshtext-bench --paths a --aa mask --json "$out/h100_mask.json" > "$out/h100_mask.txt" 2>&1
echo "meshtext-bench --aa mask exit=$?"
cat "$out/h100_mask.txt"
perf=$(mktemp -d)
MESHTEXT_TEST_OUTPUT=$perf MESHTEXT_BENCH=bin/meshtext-bench bin/test_perf > "$perf/test_perf.log" 2>&1
echo "test_perf exit=$?"
grep -E '^\[(capture|indirect)|FAILED|PASSED' "$perf/test_perf.log"
tar -C "$perf" -czf "$out/perf-results.tgz" .
