#!/usr/bin/env bash
# The closed-loop study (issue 16): the case list bench/closed_loop/study.toml
# (26 cases: displaced, scaled, late/early, eddy and bias perturbations of
# analytic jets, a tide, a double gyre and the Copernicus Labrador field),
# run by `glidepath study` on all cores; prints DIR/closed_loop.md, the
# targets table. About 10-20 min on 2 cores.
# Run from the top folder after build/native is built.
# Usage: bench/closed_loop_study.sh WORK_DIR [SHARED_DATA_DIR] [--jobs N]
set -euo pipefail
work=$1
data=${2:-../shared/data}
jobs=${3:-0}
fixture=build/native/fixtures/generator/glidepath-fixture
glidepath=build/native/host/glidepath
mkdir -p "$work"
cp bench/closed_loop/*.toml "$work/"
# NAME FIXTURE_ARGS: one analytic forecast, as a tile.
forecast() {
  # shellcheck disable=SC2086
  $fixture $2 --hours 240 --step-hours 3 --out "$work/$1.nc" >/dev/null
  $glidepath tiles "$work/$1.nc" --depth 0,200 --spacing 2000 --quiet --out "$work/$1.tile"
}
forecast jet "--flow jet --speed 0.5 --no-island"
forecast gyre "--flow double_gyre --speed 0.25 --no-island"
forecast tidal "--flow tidal_jet --speed 0.35"
cmems="$data/cmems/cmems_mod_glo_phy-cur_anfc_0.083deg_P1D-m_2024-01_100W-020E_10N-65N.nc"
if [ -f "$cmems" ]; then
  $glidepath tiles "$cmems" --region 52.0,-56.6,55.5,-51.4 --spacing 2000 --depth 0,200 --quiet --out "$work/labrador.tile"
else
  echo "closed_loop_study: $cmems missing: the Labrador cases are left out" >&2
  /usr/bin/python3 - "$work/study.toml" <<'PY'
import sys
p = sys.argv[1]
blocks = open(p).read().split("\n[[")
open(p, "w").write("\n[[".join(b for b in blocks if "labrador" not in b))
PY
fi
start=$(date +%s)
$glidepath study "$work/study.toml" --out "$work/study" --jobs "$jobs" || true
echo "bench closed_loop wall_s=$(( $(date +%s) - start ))"
cat "$work/study/closed_loop.md"
