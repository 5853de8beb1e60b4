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

# The replanner (issue 6) and the 10-day simulation (issue 7): the command
# line programs themselves, timed and counted by bench/*.sh.
cmake --build build/native -j "$(nproc)" --target glidepath-onboard glidepath glidepath-fixture qemu_instruction_count
# (The replan bench counts the replan's aarch64 and armhf instructions with
# the qemu plugin where those builds are there.)
cmake -S . -B build/armhf -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_TOOLCHAIN_FILE="$top/toolchains/arm-linux-gnueabihf.cmake" >/dev/null
cmake --build build/aarch64 -j "$(nproc)" --target glidepath-onboard
cmake --build build/armhf -j "$(nproc)" --target glidepath-onboard
bench/replan_bench.sh "$work"
bench/sim_bench.sh "$work"
bench/flight_bench.sh "$work/flight"

# Real gliders' files (issue 36): the Slocum reader's decoding speed with a
# warm cache and its peak heap against each file's size.
cmake --build build/native -j "$(nproc)" --target slocum_read_bench
for folder in modena-2015-gulf-of-mexico/binary osu684-2025-philippine-sea/dbd_files usf-bass-2016/rt/binary; do
  build/native/bench/slocum_read_bench "$data/gliders/$folder" 5
done
