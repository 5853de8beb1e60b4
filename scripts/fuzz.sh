#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (ASan + UBSan) and runs each for
# SECONDS (default 60), starting from its seed corpus in tests/fuzz/corpus.
# Fails if any target finds a crash, a leak, a timeout or an invariant
# breach; the input is kept in build/fuzz/artifacts/NAME/. A finding becomes
# a regression test by copying that input into tests/fuzz/regressions/NAME/.
# Usage: scripts/fuzz.sh [SECONDS] [NAME...]
#   scripts/fuzz.sh 40            what scripts/test.sh runs (about 3 min with the build)
#   scripts/fuzz.sh 3600 tile_reader    a longer run of one target
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
seconds=${1:-60}
shift || true
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(tile_reader mission_plan surfacing_state mission_file slocum_data_file)
scripts/setup.sh all
# GLIDEPATH_FUZZ_BUILD: a build folder configured with GLIDEPATH_FUZZ by
# clang already (scripts/test.sh's sanitize build), else build/fuzz.
build=${GLIDEPATH_FUZZ_BUILD:-build/fuzz}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DGLIDEPATH_FUZZ=ON >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${names[@]/#/fuzz_}"

run_one() {  # NAME: one bounded libFuzzer run; prints its summary line
  local name=$1 corpus=$build/corpus/$1 artifacts=$build/artifacts/$1
  mkdir -p "$corpus" "$artifacts"
  # A private working corpus, seeded from the committed one (never written back).
  cp -n tests/fuzz/corpus/"$name"/* "$corpus"/ 2>/dev/null || true
  local status=0
  "$build/tests/fuzz/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" tests/fuzz/regressions/"$name" \
    >"$build/$name.log" 2>&1 || status=$?
  local runs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/$name.log" | tail -1)
  if [ "$status" -ne 0 ]; then
    tail -40 "$build/$name.log"
    echo "fuzz $name: FINDING after ${runs:-?} executions; input in $artifacts/ (exit $status)"
    return 1
  fi
  echo "fuzz $name: ${runs:-?} executions in ${seconds} s, no findings, corpus $(ls "$corpus" | wc -l) inputs"
}

# Two targets at a time on two cores.
failed=0
pids=()
for name in "${names[@]}"; do
  run_one "$name" >"$build/$name.summary" 2>&1 &
  pids+=($!)
  if [ ${#pids[@]} -ge "$(nproc)" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
for name in "${names[@]}"; do cat "$build/$name.summary"; done
exit "$failed"
