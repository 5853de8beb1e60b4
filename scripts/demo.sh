#!/usr/bin/env bash
# The demo mission on the bundled default: a forecast of the Newfoundland
# shelf (a reversing tidal jet, with an island and a bank below 60 m),
# written by glidepath-fixture, converted to a tile file, described.
# Usage: scripts/demo.sh [OUTPUT_DIR]   (default: out/demo)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
out=${1:-out/demo}
scripts/setup.sh host
cmake -S . -B build/native -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build/native -j "$(nproc)" --target glidepath glidepath-fixture
mkdir -p "$out"
build/native/fixtures/generator/glidepath-fixture --flow tidal_jet --speed 0.35 --hours 72 --step-hours 1 \
  --out "$out/newfoundland_forecast.nc"
build/native/host/glidepath tiles "$out/newfoundland_forecast.nc" --region 47.6,-52.4,48.9,-49.6 \
  --depth 0,200 --spacing 2000 --out "$out/newfoundland.tile"
echo
echo "demo outputs in $out/: newfoundland_forecast.nc (CF netCDF forecast), newfoundland.tile (tile file)"
