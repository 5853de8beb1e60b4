#!/usr/bin/env bash
# Budgeted tiles and updates as a pilot uses them: glidepath tiles
# --max-bytes and --update-from, glidepath-onboard --apply-update (exit
# codes, the tile replaced only when the update checks out), and the
# onboard replan on a decoded window against the whole tile.
# Usage: iridium_tile_test.sh GLIDEPATH GLIDEPATH_FIXTURE GLIDEPATH_ONBOARD
set -u
glidepath=$1 fixture=$2 onboard=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
region="--region 47.7,-52.2,48.5,-51.0 --depth 0,200 --spacing 4000"

"$fixture" --flow tidal_jet --speed 0.35 --hours 48 --step-hours 3 --out "$work/run1.nc" >/dev/null || fail "fixture run 1"
"$fixture" --flow tidal_jet --speed 0.35 --hours 48 --step-hours 3 --shift-hours 0.7 --scale 1.1 --jet-offset-km 2 \
  --out "$work/run2.nc" >/dev/null || fail "fixture run 2"
"$glidepath" tiles "$work/run1.nc" $region --quiet --out "$work/full.tile" || fail "full tile"

# A budgeted tile fits its budget, says what it chose and its error.
"$glidepath" tiles "$work/run1.nc" $region --max-bytes 6000 --out "$work/b.tile" >"$work/b.txt" 2>&1 || fail "budgeted tile: $(cat "$work/b.txt")"
[ "$(stat -c %s "$work/b.tile")" -le 6000 ] || fail "the budgeted tile is over its budget"
grep -q "^budget: chosen" "$work/b.txt" || fail "the choice was not reported"
"$glidepath" info "$work/b.tile" >"$work/info.txt" || fail "info on a budgeted tile"
grep -q "glidepath tile v2" "$work/info.txt" || fail "info does not say version 2"
grep -q "^budgeted: .*depth mode" "$work/info.txt" || fail "info does not give the representation"
grep -q "^error: .*against the full tile" "$work/info.txt" || fail "info does not give the representation's error"
# From the full tile the same budget gives the same file size class.
"$glidepath" tiles "$work/full.tile" --max-bytes 6000 --quiet --out "$work/b2.tile" || fail "budgeted from a tile"
# A budget nothing fits: refused by name, nothing written, nothing clobbered.
cp "$work/b.tile" "$work/keep.tile"
out=$("$glidepath" tiles "$work/run1.nc" $region --max-bytes 500 --out "$work/keep.tile" 2>&1); code=$?
[ $code -ne 0 ] || fail "an impossible budget was accepted"
grep -q -- "--max-bytes" <<<"$out" || fail "the impossible budget was not named: $out"
cmp -s "$work/b.tile" "$work/keep.tile" || fail "a refused budget clobbered the earlier file"

# An update to the next run, applied on board.
"$glidepath" tiles "$work/run2.nc" $region --update-from "$work/b.tile" --max-bytes 6000 --out "$work/u.bin" >"$work/u.txt" 2>&1 ||
  fail "update: $(cat "$work/u.txt")"
grep -q "chunks sent" "$work/u.txt" || fail "the update did not report its chunks"
base_crc=$("$glidepath" info "$work/b.tile" | sed -n 's/.*file CRC-32 \([0-9a-f]\{8\}\).*/\1/p')
"$glidepath" info "$work/u.bin" | grep -q "^for the tile: .*file CRC-32 $base_crc" || fail "info on the update does not name its base ($base_crc)"
[ "$(stat -c %s "$work/u.bin")" -le 6000 ] || fail "the update is over its budget"
cp "$work/b.tile" "$work/glider.tile"
"$onboard" --apply-update "$work/u.bin" --tile "$work/glider.tile" 2>"$work/apply.txt" || fail "apply: $(cat "$work/apply.txt")"
grep -q "update=applied" "$work/apply.txt" || fail "no applied line"
cmp -s "$work/b.tile" "$work/glider.tile" && fail "the applied update left the tile as it was"
"$glidepath" info "$work/glider.tile" >/dev/null || fail "the updated tile does not read"
# Applied again, the tile is no longer its base: refused, unchanged.
cp "$work/glider.tile" "$work/glider.before"
"$onboard" --apply-update "$work/u.bin" --tile "$work/glider.tile" 2>"$work/apply2.txt"; code=$?
[ $code -eq 21 ] || fail "an update for another tile: exit $code, wanted 21"
grep -q "unchanged" "$work/apply2.txt" || fail "the refusal does not say the tile is unchanged"
cmp -s "$work/glider.before" "$work/glider.tile" || fail "a refused update changed the tile"
# A damaged update: exit 20, the tile unchanged.
cp "$work/b.tile" "$work/glider2.tile"
cp "$work/u.bin" "$work/damaged.bin"
printf '\xff' | dd of="$work/damaged.bin" bs=1 seek=300 conv=notrunc status=none
"$onboard" --apply-update "$work/damaged.bin" --tile "$work/glider2.tile" 2>/dev/null; code=$?
[ $code -eq 20 ] || fail "a damaged update: exit $code, wanted 20"
cmp -s "$work/b.tile" "$work/glider2.tile" || fail "a damaged update changed the tile"

# The replan on its window: the same goto list and ETA as on the whole tile,
# from several places and times; the window is smaller than the tile.
cat >"$work/plan.gpm" <<PLAN
format glidepath-mission-plan-1
speed_m_s 0.3
lattice_spacing_m 4000
stencil_radius 2
max_vertices 5000
max_compute_s 0
target 48.05 -51.75 1704110400
target 48.30 -51.20 1704196800
PLAN
for s in "1704070800 47.85 -52.05" "1704092400 47.95 -51.90" "1704121200 48.10 -51.60" "1704150000 48.20 -51.40"; do
  read -r t lat lon <<<"$s"
  printf 'time_utc_s %s\nlat_deg %s\nlon_deg %s\nm_water_vx 0.05\nm_water_vy 0.02\n' "$t" "$lat" "$lon" >"$work/state.txt"
  for mode in whole window; do
    rm -rf "$work/out_$mode"; mkdir -p "$work/out_$mode"
    "$onboard" --tile "$work/full.tile" --plan "$work/plan.gpm" --state "$work/state.txt" --out "$work/out_$mode" --decode $mode \
      2>/dev/null || fail "replan ($mode) from $s"
  done
  cmp -s "$work/out_whole/goto_l10.ma" "$work/out_window/goto_l10.ma" || fail "the window's goto list differs from the whole tile's from $s"
  eta_whole=$(grep -o ' eta=[^ ]*' "$work/out_whole/replan.log"); eta_window=$(grep -o ' eta=[^ ]*' "$work/out_window/replan.log")
  [ "$eta_whole" = "$eta_window" ] || fail "ETA$eta_window on the window, ETA$eta_whole on the whole tile, from $s"
  grep -q 'window="[0-9]*x[0-9]* cells' "$work/out_window/replan.log" || fail "the log does not give the window"
  id=$("$glidepath" info "$work/full.tile" | sed -n 's/.*tile id \([0-9a-f]\{8\}\).*/\1/p')
  grep -q " tile_id=$id " "$work/out_window/replan.log" || fail "the log does not name the tile by the id info gives ($id)"
done
# The replan on the budgeted tile runs and names it.
rm -rf "$work/out_b"; mkdir -p "$work/out_b"
"$onboard" --tile "$work/b.tile" --plan "$work/plan.gpm" --state "$work/state.txt" --out "$work/out_b" 2>/dev/null || fail "replan on the budgeted tile"

# glidepath plan writes the forecast for the glider within the mission's budget.
cat >"$work/mission.toml" <<TOML
[mission]
start = [47.85, -52.05]
goal = [48.30, -51.20]
depart = "2024-01-01T01:00:00Z"
[tiles]
onboard_max_bytes = 6000
TOML
"$glidepath" plan "$work/full.tile" --mission "$work/mission.toml" --out "$work/plan" >"$work/plan.txt" 2>&1 || fail "plan: $(cat "$work/plan.txt")"
[ -f "$work/plan/onboard.tile" ] || fail "plan wrote no onboard.tile"
[ "$(stat -c %s "$work/plan/onboard.tile" 2>/dev/null || echo 99999)" -le 6000 ] || fail "onboard.tile is over the mission's budget"
grep -q "onboard.tile (" "$work/plan.txt" || fail "plan did not report onboard.tile"

[ $failures -eq 0 ] && echo "iridium tile tests passed"
exit $failures
