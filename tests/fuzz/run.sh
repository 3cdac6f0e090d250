#!/usr/bin/env bash
# Runs each fuzz target of the fuzz preset for SECONDS (default 60) on one core, one after the
# other, starting from the seed corpus (make_corpus.py) plus the committed regression inputs.
# Prints one summary line per target; exits non-zero when a target found a crash, a leak, a
# sanitizer report or a hang (the input is kept in build-fuzz/artifacts/).
#   tests/fuzz/run.sh [SECONDS] [TARGET...]     (targets: font shaping svg baked)
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(font shaping svg baked)
build=build-fuzz
corpus=$build/corpus
[ -d "$corpus/svg" ] || python3 tests/fuzz/make_corpus.py "$corpus"
mkdir -p "$corpus/baked"  # seeded by the regression inputs (a valid file)
mkdir -p "$build/artifacts" "$build/logs"

# Per-input limits: a font or a string that takes longer than 10 s, or 2 GiB, is a bug.
declare -A max_len=([font]=65536 [shaping]=4096 [svg]=16384 [baked]=16384)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${targets[@]}"; do
  log=$build/logs/fuzz_$t.log
  extra=()
  [ -d "tests/fuzz/regressions/$t" ] && extra+=("tests/fuzz/regressions/$t")
  [ -f "tests/fuzz/$t.dict" ] && extra+=(-dict="tests/fuzz/$t.dict")
  rc=0
  "$build/tests/fuzz/fuzz_$t" "$corpus/$t" "${extra[@]}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len="${max_len[$t]}" -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" > "$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  if [ $rc -eq 0 ]; then
    echo "fuzz_$t: ok, ${execs:-?} executions in ${seconds} s, corpus $(ls "$corpus/$t" | wc -l) inputs"
  else
    echo "fuzz_$t: FAILED (exit $rc) after ${execs:-?} executions; log $log, inputs in $build/artifacts/:"
    grep -E "ERROR|SUMMARY|fuzz_$t:|Test unit written" "$log" | head -20 || true
    status=1
  fi
done
exit $status
