#!/usr/bin/env bash
# Forecasts that fit through Iridium (issue 19): budgeted tiles of a 3-day,
# 150 x 150 km, 0-200 m box at 32 KB (fixtures and the real files of
# ../shared/data cut to what each covers): size, error against the full
# tile, encoding time; the onboard replan's ETA on the budgeted tile against
# the full tile from 20 states along the demo mission; daily updates between
# successive fixture runs; the replan's peak memory decoding its window
# against the whole tile. Prints "bench ..." lines.
# Usage: bench/iridium_tile_bench.sh WORK_DIR   (after build/native is built)
set -euo pipefail
work=$1
g=build/native/host/glidepath fixture=build/native/fixtures/generator/glidepath-fixture onboard=build/native/onboard/glidepath-onboard
data=../shared/data
budget=32768
box="--region 47.6,-52.4,48.95,-50.4 --depth 0,200 --spacing 2000"  # 152 x 152 km
window="--time 2024-01-02T00:00:00Z,2024-01-05T00:00:00Z"

budgeted() {  # NAME FULL_TILE: one "bench iridium_budget" line
  local name=$1 full=$2 start end
  start=$(date +%s.%N)
  $g tiles "$full" --max-bytes $budget --out "$work/$name.b.tile" >"$work/$name.b.txt"
  end=$(date +%s.%N)
  local rms max chosen
  rms=$(sed -n 's/^error: .* max \([0-9.]*\) cm\/s, rms \([0-9.]*\) cm\/s.*/\2/p' <($g info "$work/$name.b.tile"))
  max=$(sed -n 's/^error: .* max \([0-9.]*\) cm\/s, rms.*/\1/p' <($g info "$work/$name.b.tile"))
  chosen=$(sed -n 's/^budget: chosen \(.*\): [0-9]* bytes.*/\1/p' "$work/$name.b.txt" | tr ' ,' '_;')
  echo "bench iridium_budget name=$name full_bytes=$(stat -c %s "$full") bytes=$(stat -c %s "$work/$name.b.tile") rms_cm_s=$rms max_cm_s=$max encode_s=$(echo "$end - $start" | bc) chosen=$chosen"
}

# Fixtures: the demo's tidal jet, depth shear with a tide on top (two runs
# of the generator summed is not possible, so each alone), a double gyre.
$fixture --flow tidal_jet --speed 0.35 --hours 240 --step-hours 3 --out "$work/demo.nc" >/dev/null
$g tiles "$work/demo.nc" $box $window --quiet --out "$work/demo.tile"
budgeted demo_tidal_jet "$work/demo.tile"
$fixture --flow tidal_jet --speed 0.35 --hours 96 --step-hours 1 --out "$work/tj_hourly.nc" >/dev/null
$g tiles "$work/tj_hourly.nc" $box $window --quiet --out "$work/tj_hourly.tile"
budgeted tidal_jet_hourly "$work/tj_hourly.tile"
$fixture --flow depth_shear --speed 0.3 --hours 96 --step-hours 1 --out "$work/shear.nc" >/dev/null
$g tiles "$work/shear.nc" $box $window --quiet --out "$work/shear.tile"
budgeted depth_shear "$work/shear.tile"
$fixture --flow double_gyre --speed 0.3 --hours 96 --step-hours 1 --out "$work/gyre.nc" >/dev/null
$g tiles "$work/gyre.nc" $box $window --quiet --out "$work/gyre.tile"
budgeted double_gyre "$work/gyre.tile"

# Real files, a box of about 150 km where they cover it, 0-200 m, all times.
$g tiles "$data"/cmems/*.nc --region 53,-57,54.35,-54.7 --depth 0,200 --spacing 4000 --quiet --out "$work/cmems.tile"
budgeted cmems_labrador "$work/cmems.tile"
$g tiles "$data"/rtofs/wa_RTOFS_global.nc --region 47.45,-126.4,48.8,-124.4 --time 2024-10-28T03:00:00Z,2024-10-31T03:00:00Z \
  --depth 0,200 --spacing 3000 --quiet --out "$work/rtofs.tile"
budgeted rtofs_washington "$work/rtofs.tile"
$g tiles "$data"/wcofs/WCOFS_subset.nc --region 44.12,-125.4,45.47,-123.5 --depth 0,200 --spacing 2000 --quiet --out "$work/wcofs.tile"
budgeted wcofs_oregon "$work/wcofs.tile"
$g tiles "$data"/pctides/pctides-Ches_basin.nc --region 36.83,-76.35,38.18,-74.65 --depth 0,200 --quiet --out "$work/pctides.tile"
budgeted pctides_chesapeake "$work/pctides.tile"
$g tiles "$data"/access-om2/access-om2-01_u.nc "$data"/access-om2/access-om2-01_v.nc --depth 0,200 --spacing 10000 --quiet \
  --out "$work/access.tile"
budgeted access_om2 "$work/access.tile"
$g tiles "$data"/roms-nordic/Nordic_subset_day1.nc "$data"/roms-nordic/Nordic_subset_day2.nc "$data"/roms-nordic/Nordic_subset_day3.nc \
  --depth 0,200 --spacing 4000 --quiet --out "$work/nordic.tile" 2>/dev/null && budgeted roms_nordic "$work/nordic.tile" ||
  echo "bench iridium_budget name=roms_nordic skipped=not_convertible"

# The replan's ETA, budgeted against full, from 20 states along the demo
# mission (its first three days), over the mission's own region.
$g tiles "$work/demo.nc" --region 47.6,-52.4,48.9,-49.6 --depth 0,200 --spacing 2000 --time 2024-01-01T00:00:00Z,2024-01-04T00:00:00Z \
  --quiet --out "$work/demo3.tile"
$g tiles "$work/demo3.tile" --max-bytes $budget --quiet --out "$work/demo3.b.tile"
$g tiles "$work/demo.nc" --region 47.6,-52.4,48.9,-49.6 --depth 0,200 --spacing 2000 --quiet --out "$work/demo10.tile"
$g plan "$work/demo10.tile" --mission fixtures/demo/mission.toml --out "$work/plan" >/dev/null
/usr/bin/python3 - "$work/plan/route.csv" "$work" <<'PY'
import csv, sys, datetime
rows = list(csv.DictReader(open(sys.argv[1])))
def t(r): return datetime.datetime.strptime(r["time"], "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=datetime.timezone.utc).timestamp()
start = t(rows[0])
for k in range(20):
    when = start + 3 * 3600 * (k + 1)
    for a, b in zip(rows, rows[1:]):
        if t(a) <= when <= t(b):
            f = (when - t(a)) / max(1.0, t(b) - t(a))
            lat = float(a["lat"]) + f * (float(b["lat"]) - float(a["lat"]))
            lon = float(a["lon"]) + f * (float(b["lon"]) - float(a["lon"]))
            open(f"{sys.argv[2]}/state{k:02d}.txt", "w").write(
                f"time_utc_s {int(when)}\nlat_deg {lat:.6f}\nlon_deg {lon:.6f}\nm_water_vx 0.05\nm_water_vy 0.02\n")
            break
PY
worst=0 count=0
for s in "$work"/state*.txt; do
  now=$(sed -n 's/^time_utc_s //p' "$s")
  for kind in full b; do
    tile=$work/demo3.tile; [ $kind = b ] && tile=$work/demo3.b.tile
    rm -rf "$work/eta_$kind"; mkdir -p "$work/eta_$kind"
    $onboard --tile "$tile" --plan "$work/plan/mission_plan.gpm" --state "$s" --out "$work/eta_$kind" 2>/dev/null || true
  done
  ef=$(grep -o ' eta=[^ ]*' "$work/eta_full/replan.log" | cut -d= -f2); eb=$(grep -o ' eta=[^ ]*' "$work/eta_b/replan.log" | cut -d= -f2)
  [ -n "$ef" ] && [ -n "$eb" ] || continue
  rel=$(/usr/bin/python3 -c "
import datetime as d; p=lambda s: d.datetime.strptime(s,'%Y-%m-%dT%H:%M:%SZ').replace(tzinfo=d.timezone.utc).timestamp()
print(abs(p('$eb')-p('$ef'))/max(1.0,p('$ef')-$now))")
  count=$((count + 1))
  worst=$(/usr/bin/python3 -c "print(max($worst, $rel))")
  echo "bench iridium_eta state=$(basename "$s" .txt) full=$ef budgeted=$eb relative=$rel"
done
echo "bench iridium_eta states=$count worst_relative=$worst budgeted_bytes=$(stat -c %s "$work/demo3.b.tile")"

# Daily updates: the next run (the previous one 0.5 h later in phase, 5%
# stronger, its jet 3 km north), for the same three days and shifted a day.
$fixture --flow tidal_jet --speed 0.35 --hours 240 --step-hours 3 --shift-hours 0.5 --scale 1.05 --jet-offset-km 3 --out "$work/run2.nc" >/dev/null
$g tiles "$work/demo.tile" --max-bytes $budget --quiet --out "$work/base.b.tile"
for case in "same_days $window" "next_day --time 2024-01-03T00:00:00Z,2024-01-06T00:00:00Z"; do
  read -r label times <<<"$case"
  for limit in 8192 32768; do
    if $g tiles "$work/run2.nc" $box $times --update-from "$work/base.b.tile" --max-bytes $limit --out "$work/u.bin" >"$work/u.txt" 2>&1; then
      echo "bench iridium_update case=$label budget=$limit bytes=$(stat -c %s "$work/u.bin") $(sed -n 's/.*: \([0-9]*\) of \([0-9]*\) chunks sent.*/chunks_sent=\1 chunks=\2/p' "$work/u.txt") $(sed -n 's/.*newer forecast rms \([0-9.]*\) cm\/s, max \([0-9.]*\) cm\/s (the base alone: rms \([0-9.]*\), max \([0-9.]*\).*/rms_cm_s=\1 max_cm_s=\2 base_rms_cm_s=\3 base_max_cm_s=\4/p' "$work/u.txt")"
    else
      echo "bench iridium_update case=$label budget=$limit refused=\"$(tail -1 "$work/u.txt" | tr '"' "'")\""
    fi
  done
done

# Peak memory: the demo replan (10-day tile, fixture state), whole and window.
for mode in whole window; do
  rm -rf "$work/m_$mode"; mkdir -p "$work/m_$mode"
  $onboard --tile "$work/demo10.tile" --plan "$work/plan/mission_plan.gpm" --state fixtures/onboard/state_ok.txt --out "$work/m_$mode" \
    --decode $mode 2>/dev/null
  echo "bench iridium_memory case=demo decode=$mode $(grep -o 'window="[^"]*"' "$work/m_$mode/replan.log" | tr ' ' '_') $(grep -o 'arena_bytes=[0-9]* peak_rss_kib=[0-9]*' "$work/m_$mode/replan.log")"
done
# The 50 km replan of bench/replan_bench.sh, and on a tile of twice the
# days and twice the area (the same replan).
cp bench/missions/replan_50km.gpm "$work/r.gpm"  # the 50 km replan's mission plan (shared with bench/replan_bench.sh)
cp bench/missions/replan_50km_state.txt "$work/r_state.txt"
$fixture --flow double_gyre --speed 0.25 --hours 72 --step-hours 1 --box 47.8,-51.67,48.7,-50.33 --resolution 0.02 --out "$work/r.nc" >/dev/null
$g tiles "$work/r.nc" --spacing 2000 --depth 0,200 --quiet --out "$work/r.tile"
# Twice the days and twice the area around the same centre: a tidal jet
# (its field depends on the distance from the centre, not on the box), no
# island or bank (they sit at fractions of the box), so the replan is the same.
$fixture --flow tidal_jet --speed 0.25 --hours 72 --step-hours 1 --box 47.8,-51.67,48.7,-50.33 --resolution 0.02 --no-island --no-bank \
  --out "$work/r1.nc" >/dev/null
$g tiles "$work/r1.nc" --spacing 2000 --depth 0,200 --quiet --out "$work/r1.tile"
$fixture --flow tidal_jet --speed 0.25 --hours 144 --step-hours 1 --box 47.614,-51.948,48.886,-50.052 --resolution 0.02 --no-island \
  --no-bank --out "$work/r2.nc" >/dev/null
$g tiles "$work/r2.nc" --spacing 2000 --depth 0,200 --quiet --out "$work/r2.tile"
for t in r r1 r2; do
  for mode in whole window; do
    rm -rf "$work/m_$t$mode"; mkdir -p "$work/m_$t$mode"
    $onboard --tile "$work/$t.tile" --plan "$work/r.gpm" --state "$work/r_state.txt" --out "$work/m_$t$mode" --decode $mode 2>/dev/null
    echo "bench iridium_memory case=replan50_$t tile_bytes=$(stat -c %s "$work/$t.tile") decode=$mode $(grep -o 'window="[^"]*"' "$work/m_$t$mode/replan.log" | tr ' ' '_') $(grep -o ' eta=[^ ]*' "$work/m_$t$mode/replan.log" | tr -d ' ') $(grep -o 'arena_bytes=[0-9]* peak_rss_kib=[0-9]*' "$work/m_$t$mode/replan.log")"
  done
done
