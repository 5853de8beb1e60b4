#!/usr/bin/env bash
# Onboard replanner (issue 6): a 50 km replan on a 1 km lattice, 16
# directions, 10 dive profiles, over a 3-day 100 x 100 km tile (2 km, 7
# levels, hourly): wall time, instructions (callgrind), peak memory, sizes.
# Run from the top folder by scripts/bench.sh, after it built build/native
# (and the ARM builds); prints "bench ..." lines.
# Usage: bench/replan_bench.sh WORK_DIR
set -euo pipefail
work=$1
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
# (the per-sample and per-leg aarch64 counts, onboard_cost_aarch64 in
# scripts/bench.sh, are: 0.83-0.85 of the x86-64 counts).
for arch in aarch64 armhf; do
  if [ -x "build/$arch/onboard/glidepath-onboard" ]; then
    echo "bench replan binary_${arch}_bytes=$(stat -c %s "build/$arch/onboard/glidepath-onboard")"
  fi
done
