#!/usr/bin/env bash
# Runs the benchmarks by hand (never in CI) and prints their figures, one
# "bench <name> key=value ..." line each. Needs ../shared/data.
# Usage: scripts/bench.sh
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
scripts/setup.sh host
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
