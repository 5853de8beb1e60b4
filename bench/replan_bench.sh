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
cp bench/missions/replan_50km.gpm "$work/replan.gpm"  # the 50 km replan's mission plan (shared with bench/iridium_tile_bench.sh)
cp bench/missions/replan_50km_state.txt "$work/replan_state.txt"
mkdir -p "$work/replan_out"
start=$(date +%s.%N)
build/native/onboard/glidepath-onboard --tile "$work/replan.tile" --plan "$work/replan.gpm" --state "$work/replan_state.txt" --out "$work/replan_out"
end=$(date +%s.%N)
echo "bench replan wall_s=$(echo "$end - $start" | bc) tile_bytes=$(stat -c %s "$work/replan.tile")"
tail -1 "$work/replan_out/replan.log" | grep -o 'compute_s=[0-9.]* arena_bytes=[0-9]* peak_rss_kib=[0-9]*' | sed 's/^/bench replan /'
# The same replan again, under callgrind, into a fresh folder: nothing
# left from the timed run (its state, the DAC history it started, and the
# goto list it wrote, which a replan would compare itself with).
rm -rf "$work/replan_out_callgrind"
mkdir -p "$work/replan_out_callgrind"
valgrind --tool=callgrind --callgrind-out-file="$work/replan.cg" build/native/onboard/glidepath-onboard --tile "$work/replan.tile" \
  --plan "$work/replan.gpm" --state "$work/replan_state.txt" --out "$work/replan_out_callgrind" 2>&1 | grep -E "refs" | sed 's/.*refs: */bench replan callgrind_instructions=/'
# The same replan on aarch64 and armhf under qemu, its guest instructions
# counted by bench/qemu_instruction_count.cpp (a plugin: qemu 7.2 runs
# them, Debian ships none that counts), where those builds are there.
plugin=build/native/bench/libqemu_instruction_count.so
for arch in aarch64 armhf; do
  if [ -x "build/$arch/onboard/glidepath-onboard" ]; then
    echo "bench replan binary_${arch}_bytes=$(stat -c %s "build/$arch/onboard/glidepath-onboard")"
    if [ -f "$plugin" ]; then
      qemu=qemu-aarch64
      [ "$arch" = armhf ] && qemu=qemu-arm
      rm -rf "$work/replan_out_$arch" && mkdir -p "$work/replan_out_$arch"
      $qemu -plugin "$plugin" "build/$arch/onboard/glidepath-onboard" --tile "$work/replan.tile" --plan "$work/replan.gpm" \
        --state "$work/replan_state.txt" --out "$work/replan_out_$arch" 2>&1 | grep '^qemu_instructions=' |
        sed "s/^qemu_instructions=/bench replan ${arch}_instructions=/"
    fi
  fi
done
# The forecast-error estimate's cost (issue 16): the dives of a glider
# flown by the harness through this forecast to the replan's start (its
# DACs carry the harness's DAC errors) become the history; the same 50 km
# replan from there, with no correction and with the estimate over that
# history; callgrind instruction counts and their ratio.
cp bench/missions/replan_50km_history.toml "$work/replan_mission.toml"
build/native/host/glidepath sim --forecast "$work/replan.tile" --mission "$work/replan_mission.toml" --out "$work/replan_sim" >/dev/null
/usr/bin/python3 - "$work/replan_sim/surfacings.csv" "$work/replan_history" "$work/replan_state_day.txt" <<'PY'
import csv, sys, datetime
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["scenario"] == "b"][:24]
def t(r): return int(datetime.datetime.strptime(r["time"], "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=datetime.timezone.utc).timestamp())
lines = ["format glidepath-dac-history-1"]
prev_t, prev_lat, prev_lon = 1704067200, 48.05, -51.55
for r in rows[:-1]:
    lines.append(f"dive {prev_t} {t(r)} {prev_lat} {prev_lon} {r['lat']} {r['lon']} {r['dac_u_m_s']} {r['dac_v_m_s']} 0 150 3")
    prev_t, prev_lat, prev_lon = t(r), r["lat"], r["lon"]
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
last = rows[-1]
open(sys.argv[3], "w").write(
    f"time_utc_s {t(last)}\nlat_deg {last['lat']}\nlon_deg {last['lon']}\nm_water_vx {last['dac_u_m_s']}\nm_water_vy {last['dac_v_m_s']}\n"
    f"prev_time_utc_s {prev_t}\nprev_lat_deg {prev_lat}\nprev_lon_deg {prev_lon}\nclimb_to_m 0\ndive_to_m 150\n")
print(f"bench replan_estimate history_dives={len(rows) - 1}")
PY
for variant in none estimate; do
  rm -rf "$work/replan_$variant" && mkdir -p "$work/replan_$variant"
  if [ "$variant" = none ]; then
    { grep -v '^target' "$work/replan.gpm"; echo "dac_correction 0"; grep '^target' "$work/replan.gpm"; } >"$work/replan_$variant.gpm"
  else
    cp "$work/replan.gpm" "$work/replan_$variant.gpm"
    cp "$work/replan_history" "$work/replan_$variant/replan.dac_history"
  fi
  valgrind --tool=callgrind --callgrind-out-file="$work/replan_$variant.cg" build/native/onboard/glidepath-onboard \
    --tile "$work/replan.tile" --plan "$work/replan_$variant.gpm" --state "$work/replan_state_day.txt" \
    --out "$work/replan_$variant" 2>&1 | grep -E "refs" | sed "s/.*refs: */bench replan_estimate variant=$variant callgrind_instructions=/" |
    tee "$work/replan_$variant.count"
done
none=$(sed 's/.*=//; s/,//g' "$work/replan_none.count")
estimate=$(sed 's/.*=//; s/,//g' "$work/replan_estimate.count")
echo "bench replan_estimate ratio=$(echo "scale=4; $estimate / $none" | bc) $(tail -1 "$work/replan_estimate/replan.log" | grep -o 'estimate=[^ ]* dives=[0-9]* rejected=[0-9]*')"
