#!/usr/bin/env bash
# The demo mission on the bundled default: a 10-day forecast of the
# Newfoundland shelf (a reversing tidal jet, an island, a bank below 60 m)
# written by glidepath-fixture, converted to a tile file, and the mission in
# fixtures/demo/mission.toml planned through it.
# Usage: scripts/demo.sh [OUTPUT_DIR]   (default: out/demo)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
out=${1:-out/demo}
scripts/setup.sh host
cmake -S . -B build/native -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build/native -j "$(nproc)" --target glidepath glidepath-fixture
mkdir -p "$out"
build/native/fixtures/generator/glidepath-fixture --flow tidal_jet --speed 0.35 --hours 240 --step-hours 3 \
  --out "$out/newfoundland_forecast.nc"
build/native/host/glidepath tiles "$out/newfoundland_forecast.nc" --region 47.6,-52.4,48.9,-49.6 \
  --depth 0,200 --spacing 2000 --out "$out/newfoundland.tile"
echo
build/native/host/glidepath plan "$out/newfoundland.tile" --mission fixtures/demo/mission.toml --out "$out/plan"
echo
echo "demo outputs in $out/: newfoundland_forecast.nc (CF netCDF forecast), newfoundland.tile (tile file),"
echo "  plan/ (plan.json, goto_lNN.ma and yoNN.ma for the glider, route.geojson/.kml/.gpx/.csv, map.svg, plan.html)"
