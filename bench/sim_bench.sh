#!/usr/bin/env bash
# Simulation (issue 7): a 10-day mission with a replan every 4 h, through a
# perturbed truth (tide 3 h later, 30% stronger, an extra eddy): wall time
# and its split between glider integration and replanning.
# Run from the top folder by scripts/bench.sh, after it built build/native
# (and the ARM builds); prints "bench ..." lines.
# Usage: bench/sim_bench.sh WORK_DIR
set -euo pipefail
work=$1
build/native/fixtures/generator/glidepath-fixture --flow tidal_jet --speed 0.35 --hours 336 --step-hours 3 --out "$work/sim_forecast.nc"
build/native/fixtures/generator/glidepath-fixture --flow tidal_jet --speed 0.35 --hours 336 --step-hours 3 --shift-hours 3 \
  --scale 1.3 --eddy 0.5,0.45,0.25 --eddy-radius-km 20 --out "$work/sim_truth.nc"
cp bench/missions/sim_tidal_10day.toml "$work/sim.toml"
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
echo "bench sim wall_s=$(echo "$end - $start" | bc) $(sed -n 's/^host planning.* \([0-9.]*\) s wall; flying the four scenarios \([0-9.]*\) s wall.*/host_planning_s=\1 scenarios_s=\2/p' "$work/sim_stdout.txt") $(sed -n 's/^glider integration \([0-9.]*\) s, onboard replanning \([0-9.]*\) s.*/integration_s=\1 replanning_s=\2/p' "$work/sim_stdout.txt")"
