#!/usr/bin/env bash
# Runs every benchmark by hand (never in CI) and prints their figures, one
# "bench <name> key=value ..." line each; keeps the whole log in
# build/bench/bench.log and writes the Markdown table of every figure to
# docs/benchmarks-latest.md (scripts/bench_table.sh). Needs ../shared/data.
# Usage: scripts/bench.sh
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
scripts/setup.sh bench
mkdir -p build/bench
if [ "${GLIDEPATH_BENCH_LOGGING:-}" != 1 ]; then
  # Re-run this script with its output kept, then write the table.
  GLIDEPATH_BENCH_LOGGING=1 "$0" "$@" 2>&1 | tee build/bench/bench.log
  [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "bench: a benchmark failed; table not written" >&2; exit 1; }
  scripts/bench_table.sh build/bench/bench.log >docs/benchmarks-latest.md.tmp
  mv docs/benchmarks-latest.md.tmp docs/benchmarks-latest.md
  echo "bench: table written to docs/benchmarks-latest.md"
  exit 0
fi
cmake -S . -B build/native -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build/native -j "$(nproc)" --target tile_size_bench glidepath-fixture
data=../shared/data
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bench=build/native/bench/tile_size_bench
build/native/fixtures/generator/glidepath-fixture --flow tidal_jet --speed 0.35 --hours 72 --out "$work/demo.nc"
$bench "$data"/cmems/*.nc --region 52,-58,54.7,-53.5 --name cmems_labrador_300km --work "$work"
$bench "$data"/rtofs/wa_RTOFS_global.nc --spacing 3000 --name rtofs_washington --work "$work"
$bench "$data"/wcofs/WCOFS_subset.nc --name wcofs_oregon --work "$work"
$bench "$data"/pctides/pctides-Ches_basin.nc --region 36.5,-76.5,38.5,-74.5 --name pctides_chesapeake --work "$work"
$bench "$work/demo.nc" --region 47.6,-52.4,48.9,-49.6 --depth 0,200 --name demo_tidal_jet_72h --work "$work"

# Current samples and leg costs (issue 3): host timings, the double-precision
# netCDF baseline in the same run, and exact aarch64 instruction counts
# (qemu -singlestep logs one line per executed instruction; the set-up-only
# run is subtracted).
cmake --build build/native -j "$(nproc)" --target onboard_cost_bench current_sample_bench
build/native/bench/onboard_cost_bench
build/native/bench/current_sample_bench "$work/demo.nc"
scripts/setup.sh cross
cmake -S . -B build/aarch64 -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_TOOLCHAIN_FILE="$top/toolchains/aarch64-linux-gnu.cmake" >/dev/null
cmake --build build/aarch64 -j "$(nproc)" --target onboard_cost_bench
count() { qemu-aarch64 -singlestep -d exec,nochain -D /dev/stdout build/aarch64/bench/onboard_cost_bench "$@" | grep -c '^Trace'; }
base=$(count --samples 0 --legs 0)
samples=$(count --samples 2000 --legs 0)
legs=$(count --samples 0 --legs 20)
echo "bench onboard_cost_aarch64 instructions_per_sample=$(( (samples - base) / 2000 )) instructions_per_leg_10_profiles=$(( (legs - base) / 20 )) setup_instructions=$base"

# Search (issue 4): the paper-sized problem, ours against the Boost Graph Library.
cmake -S . -B build/native >/dev/null
cmake --build build/native -j "$(nproc)" --target search_bench
build/native/bench/search_bench

# Onboard replanner (issue 6): a 50 km replan on a 1 km lattice, 16
# directions, 10 dive profiles, over a 3-day 100 x 100 km tile (2 km, 7
# levels, hourly): wall time, instructions (callgrind), peak memory, sizes.
cmake --build build/native -j "$(nproc)" --target glidepath-onboard glidepath glidepath-fixture
build/native/fixtures/generator/glidepath-fixture --flow double_gyre --speed 0.25 --hours 72 --step-hours 1 \
  --box 47.8,-51.67,48.7,-50.33 --resolution 0.02 --out "$work/replan.nc"
build/native/host/glidepath tiles "$work/replan.nc" --spacing 2000 --depth 0,200 --quiet --out "$work/replan.tile"
cat >"$work/replan.gpm" <<PLAN
format glidepath-mission-plan-1
speed_m_s 0.3
climb_to_levels 4
dive_to_levels 4
max_climb_to_m 150
lattice_spacing_m 1000
stencil_radius 2
region_margin_m 30000
max_vertices 20000
max_compute_s 0
target 48.25 -50.663 1704240000
PLAN
printf 'time_utc_s 1704067200\nlat_deg 48.25\nlon_deg -51.337\nm_water_vx 0.05\nm_water_vy 0.0\n' >"$work/replan_state.txt"
mkdir -p "$work/replan_out"
start=$(date +%s.%N)
build/native/onboard/glidepath-onboard --tile "$work/replan.tile" --plan "$work/replan.gpm" --state "$work/replan_state.txt" --out "$work/replan_out"
end=$(date +%s.%N)
echo "bench replan wall_s=$(echo "$end - $start" | bc) tile_bytes=$(stat -c %s "$work/replan.tile")"
tail -1 "$work/replan_out/replan.log" | grep -o 'compute_s=[0-9.]* arena_bytes=[0-9]* peak_rss_kib=[0-9]*' | sed 's/^/bench replan /'
rm -f "$work/replan_out/replan.last_state"
valgrind --tool=callgrind --callgrind-out-file="$work/replan.cg" build/native/onboard/glidepath-onboard --tile "$work/replan.tile" \
  --plan "$work/replan.gpm" --state "$work/replan_state.txt" --out "$work/replan_out" 2>&1 | grep -E "refs" | sed 's/.*refs: */bench replan callgrind_instructions=/'
# The replan's aarch64 instruction count is not taken: qemu -singlestep
# logs about a million instructions a second, over an hour for this replan
# (the per-sample and per-leg aarch64 counts above are, and run 0.82-0.84 of
# the x86-64 counts).
for arch in aarch64 armhf; do
  [ -x "build/$arch/onboard/glidepath-onboard" ] && echo "bench replan binary_${arch}_bytes=$(stat -c %s "build/$arch/onboard/glidepath-onboard")"
done

# Simulation (issue 7): a 10-day mission with a replan every 4 h, through a
# perturbed truth (tide 3 h later, 30% stronger, an extra eddy): wall time
# and its split between glider integration and replanning.
cmake --build build/native -j "$(nproc)" --target glidepath glidepath-fixture
build/native/fixtures/generator/glidepath-fixture --flow tidal_jet --speed 0.35 --hours 336 --step-hours 3 --out "$work/sim_forecast.nc"
build/native/fixtures/generator/glidepath-fixture --flow tidal_jet --speed 0.35 --hours 336 --step-hours 3 --shift-hours 3 \
  --scale 1.3 --eddy 0.5,0.45,0.25 --eddy-radius-km 20 --out "$work/sim_truth.nc"
cat >"$work/sim.toml" <<TOML
[mission]
start = [48.60, -49.90]
goal = [47.90, -52.20]
depart = "2024-01-01T00:00:00Z"
[glider]
speed_m_s = 0.25
[tiles]
depth_max_m = 200.0
TOML
# The forecasts become tiles first (what a glider carries; timed apart),
# then the simulation runs on the tiles.
start=$(date +%s.%N)
build/native/host/glidepath tiles "$work/sim_forecast.nc" --depth 0,200 --quiet --out "$work/sim_forecast.tile"
build/native/host/glidepath tiles "$work/sim_truth.nc" --depth 0,200 --quiet --out "$work/sim_truth.tile"
end=$(date +%s.%N)
echo "bench sim tile_conversion_two_forecasts_s=$(echo "$end - $start" | bc)"
start=$(date +%s.%N)
build/native/host/glidepath sim --truth "$work/sim_truth.tile" --forecast "$work/sim_forecast.tile" --mission "$work/sim.toml" \
  --out "$work/sim_out" | tee "$work/sim_stdout.txt"
end=$(date +%s.%N)
echo "bench sim wall_s=$(echo "$end - $start" | bc) $(sed -n 's/^host planning.* \([0-9.]*\) s wall; flying the four scenarios \([0-9.]*\) s wall/host_planning_s=\1 scenarios_s=\2/p' "$work/sim_stdout.txt") $(sed -n 's/^glider integration \([0-9.]*\) s, onboard replanning \([0-9.]*\) s.*/integration_s=\1 replanning_s=\2/p' "$work/sim_stdout.txt")"
