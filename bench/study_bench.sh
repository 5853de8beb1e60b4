#!/usr/bin/env bash
# The study runner (issue 15): a 10-member x 24-departure ensemble study of
# the demo mission (members: the demo forecast shifted 0-9 h and scaled
# 0.9-1.35, from the fixture generator), run by the local engine on all
# cores, against (cases x the single-threaded single-plan time) / cores
# measured in the same run; then, with --slurm (as root), the same study's
# first 24 cases through a one-node Slurm started here, one case per task,
# for Slurm's overhead per task. Prints "bench study ..." lines.
# Usage: bench/study_bench.sh WORK_DIR [--slurm]
set -euo pipefail
work=$1
slurm=${2:-}
glidepath=${GLIDEPATH:-build/native/host/glidepath}
fixture=build/native/fixtures/generator/glidepath-fixture
mkdir -p "$work"
work=$(cd "$work" && pwd)
members=""
for m in 0 1 2 3 4 5 6 7 8 9; do
  scale=$(awk "BEGIN { print 0.9 + 0.05 * $m }")
  $fixture --flow tidal_jet --speed 0.35 --hours 240 --step-hours 3 --shift-hours "$m" --scale "$scale" \
    --out "$work/m$m.nc" >/dev/null
  $glidepath tiles "$work/m$m.nc" --region 47.6,-52.4,48.9,-49.6 --depth 0,200 --spacing 2000 --quiet --out "$work/m$m.tile"
  members="$members\"m$m.tile\", "
done
cp fixtures/demo/mission.toml "$work/mission.toml"
cat >"$work/study.toml" <<TOML
[study]
kind = "ensemble"
mission = "mission.toml"
[forecasts]
members = [${members%, }]
[departures]
from = "2024-01-01T00:00:00Z"
to = "2024-01-01T23:00:00Z"
step_hours = 1
[cross_evaluation]
enabled = true
[slurm]
cases_per_task = 1
memory_mb = 200
time_limit = "00:10:00"
TOML
# The single-plan time: one case as the engine runs it (a process), best of 3.
single=1e9
for k in 1 2 3; do
  start=$(date +%s.%N)
  $glidepath plan "$work/m0.tile" --mission "$work/mission.toml" --out "$work/single" >/dev/null
  t=$(awk "BEGIN { print $(date +%s.%N) - $start }")
  single=$(awk "BEGIN { print ($t < $single) ? $t : $single }")
done
cores=$(nproc)
rm -rf "$work/local"
start=$(date +%s.%N)
$glidepath study "$work/study.toml" --out "$work/local" >"$work/local.log" 2>&1
wall=$(awk "BEGIN { print $(date +%s.%N) - $start }")
cases=$(($(wc -l <"$work/local/results.csv") - 1))
awk -v c="$cases" -v s="$single" -v w="$wall" -v n="$cores" 'BEGIN {
  ideal = c * s / n
  printf "bench study engine=local cases=%d cores=%d single_plan_s=%.3f wall_s=%.1f ideal_s=%.1f ratio=%.3f\n", c, n, s, w, ideal, w / ideal }'
grep "robust choice" "$work/local.log" | sed 's/^/bench study /; s/ /_/g; s/^bench_study_/bench study note=/'

if [ "$slurm" = --slurm ]; then
  eval "$(tests/host/study/slurm_cluster.sh start "$work/cluster")"
  trap 'tests/host/study/slurm_cluster.sh stop "$work/cluster"' EXIT
  sed 's/to = "2024-01-01T23:00:00Z"/to = "2024-01-01T01:00:00Z"/' "$work/study.toml" >"$work/slurm_study.toml"
  for engine in local slurm; do
    rm -rf "$work/small_$engine"
    start=$(date +%s.%N)
    $glidepath study "$work/slurm_study.toml" --out "$work/small_$engine" --engine $engine >/dev/null 2>&1
    eval "wall_$engine=$(awk "BEGIN { print $(date +%s.%N) - $start }")"
  done
  tasks=$(($(wc -l <"$work/small_slurm/results.csv") - 1))
  awk -v t="$tasks" -v l="$wall_local" -v s="$wall_slurm" -v n="$cores" 'BEGIN {
    printf "bench study engine=slurm tasks=%d local_wall_s=%.1f slurm_wall_s=%.1f overhead_per_task_s=%.2f\n", t, l, s, (s - l) * n / t }'
fi
