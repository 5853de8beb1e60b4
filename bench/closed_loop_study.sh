#!/usr/bin/env bash
# The closed-loop study (issues 16 and 37): the case list
# bench/closed_loop/study.toml (24 cases: displaced, scaled, late/early,
# eddy and bias perturbations of analytic jets, a tide, a double gyre and
# the Copernicus Labrador field) and the real pairs of
# bench/closed_loop/real_pairs.py (24 cases: truth the Copernicus field,
# forecast a degraded copy, 12 missions), run by `glidepath study` on all
# cores; prints DIR/closed_loop.md, the targets table. About 25 min on 2
# cores (the real pairs alone about 15).
# Run from the top folder after build/native is built.
# Usage: bench/closed_loop_study.sh WORK_DIR [SHARED_DATA_DIR] [JOBS] [all|kept|real]
#   JOBS 0: all cores; kept: the 24 cases only; real: the real pairs only
set -euo pipefail
work=$1
data=${2:-../shared/data}
jobs=${3:-0}
which=${4:-all}
case $which in all|kept|real) ;; *) echo "closed_loop_study: '$which': expected all, kept or real" >&2; exit 2 ;; esac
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
# drop_blocks PATTERN: study.toml without the case blocks that mention PATTERN.
drop_blocks() {
  /usr/bin/python3 - "$work/study.toml" "$1" <<'PY'
import sys
p, pattern = sys.argv[1:]
head, *blocks = open(p).read().split("\n[[")
open(p, "w").write("\n[[".join([head] + [b for b in blocks if pattern not in b]))
PY
}
if [ -f "$cmems" ]; then
  $glidepath tiles "$cmems" --region 52.0,-56.6,55.5,-51.4 --spacing 2000 --depth 0,200 --quiet --out "$work/labrador.tile"
else
  echo "closed_loop_study: $cmems missing: the Labrador cases and the real pairs are left out" >&2
  drop_blocks labrador
fi
if [ "$which" = real ]; then drop_blocks 'closed_loop'; fi
if [ "$which" != kept ]; then
  if [ -f "$cmems" ]; then /usr/bin/python3 bench/closed_loop/real_pairs.py "$work" "$cmems" "$glidepath"; fi
fi
start=$(date +%s)
$glidepath study "$work/study.toml" --out "$work/study" --jobs "$jobs" || true
echo "bench closed_loop wall_s=$(( $(date +%s) - start ))"
cat "$work/study/closed_loop.md"
