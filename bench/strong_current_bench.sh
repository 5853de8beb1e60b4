#!/usr/bin/env bash
# Strong currents and large regions (issue 14), on the Copernicus file:
# Gulf Stream crossings planned with default settings against a reference
# (a 0.5 km lattice with 32 fixed directions and the fan, in the same grown
# region; the lattice converges with its spacing there, docs/benchmarks.md), each crossing's compute against a gentle 100 km plan timed in the
# same run, and plan time against mission length in gentle and strong flow.
# Prints one "bench ..." line per case (each crossing planned three times;
# last, each one's best route compute against the gentle plan's best). Run from the top folder after
# build/native is built.
# Usage: bench/strong_current_bench.sh WORK_DIR [SHARED_DATA_DIR] [--no-reference]
set -euo pipefail
work=$1
data=${2:-../shared/data}
reference=${3:-}
glidepath=${GLIDEPATH:-build/native/host/glidepath}
cmems=$(ls "$data"/cmems/*.nc)
mkdir -p "$work"

# NAME START GOAL [EXTRA...]: plans; prints the plan.json figures.
plan_case() {
  local name=$1 start=$2 goal=$3
  shift 3
  if ! $glidepath plan "$cmems" --start "$start" --goal "$goal" --depart 2024-01-01T00:00:00Z \
      --out "$work/$name" "$@" >"$work/$name.log" 2>&1; then
    echo "bench strong_current case=$name status=failed message=\"$(tail -1 "$work/$name.log")\""
    return 0
  fi
  /usr/bin/python3 - "$name" "$work/$name/plan.json" <<'PY'
import json, sys
name, path = sys.argv[1], sys.argv[2]
p = json.load(open(path))

grown = any(n.startswith("no route within") for n in p["notes"])
flight = p.get("flight", {})
print(f"bench strong_current case={name} travel_time_s={p['travel_time_s']:.0f} "
      f"travel_days={p['travel_time_s']/86400:.3f} ideal_days={p['flight']['ideal_travel_time_s']/86400:.3f} "
      f"route_at_speed_days={p['route_at_speed_travel_time_s']/86400:.3f} lattice_days={p['unsmoothed_travel_time_s']/86400:.3f} "
      f"spacing_m={p['settings']['graph']['spacing_m']:.0f} directions={p['settings']['graph']['directions']} path_km={p['path_length_m']/1000:.1f} "
      f"route_compute_s={p['route_compute_time_s']:.3f} compute_s={p['compute_time_s']:.3f} "
      f"fan_vertices={p['fan_vertices']} region_grown={int(grown)} flight_arrived={int(bool(flight.get('arrived', False)))}")
PY
}

# The gentle baseline: 100 km in the Sargasso Sea, best of three.
for k in 1 2 3; do plan_case "gentle_100km_$k" 30.0,-60.0 30.9,-60.0; done

# Crossings, default settings, then the reference.
crossings="gs_65w_north:35.5,-65.0:41.0,-65.0 gs_65w_south:41.0,-65.0:35.5,-65.0
gs_60w_north:36.0,-60.0:41.5,-60.0 gs_60w_south:41.5,-60.0:36.0,-60.0
gs_70w_north:34.0,-70.0:39.5,-70.0 gs_70w_south:39.5,-70.0:34.0,-70.0
gs_70w_36n:36.0,-70.0:40.6,-70.0"  # (issue 38's 70W crossing)
for c in $crossings; do
  IFS=: read -r name start goal <<<"$c"
  plan_case "$name" "$start" "$goal"
  # Twice more, for the best of three as the baseline is timed.
  for k in 2 3; do plan_case "${name}_repeat$k" "$start" "$goal" >/dev/null; done
  if [ "$reference" != --no-reference ]; then
    plan_case "${name}_reference" "$start" "$goal" --spacing 500 --stencil 3
  fi
done

# Plan time against mission length: gentle (eastward along 30N from 60W)
# and strong (eastward along 38N from 70W, the Gulf Stream's path).
for km in 100 200 400 800 1600; do
  gentle_lon=$(/usr/bin/python3 -c "import math; print(f'{-60 + $km / (111.32 * math.cos(math.radians(30))):.4f}')")
  strong_lon=$(/usr/bin/python3 -c "import math; print(f'{-70 + $km / (111.32 * math.cos(math.radians(38))):.4f}')")
  plan_case "length_gentle_${km}km" 30.0,-60.0 "30.0,$gentle_lon"
  plan_case "length_strong_${km}km" 38.0,-70.0 "38.0,$strong_lon"
done

# Each crossing's compute against the gentle plan's: the best of three
# route compute times of each, in the same run.
/usr/bin/python3 - "$work" $crossings <<'PY'
import json, os, sys
work = sys.argv[1]
def best_s(names, key):
    paths = [os.path.join(work, n, "plan.json") for n in names]
    times = [json.load(open(p))[key] for p in paths if os.path.exists(p)]
    return min(times) if times else None
gentle_route = best_s([f"gentle_100km_{k}" for k in (1, 2, 3)], "route_compute_time_s")
gentle_whole = best_s([f"gentle_100km_{k}" for k in (1, 2, 3)], "compute_time_s")
for c in sys.argv[2:]:
    name = c.split(":")[0]
    names = [name, f"{name}_repeat2", f"{name}_repeat3"]
    route, whole = best_s(names, "route_compute_time_s"), best_s(names, "compute_time_s")
    if route is None or gentle_route is None:
        print(f"bench strong_current_ratio case={name} status=failed")
        continue
    # Route against the gentle route (issue 14); the whole plan against the
    # gentle whole plan (issue 38: within 25x).
    print(f"bench strong_current_ratio case={name} best_route_compute_s={route:.3f} gentle_best_s={gentle_route:.3f} "
          f"ratio={route / gentle_route:.1f} best_compute_s={whole:.3f} gentle_best_compute_s={gentle_whole:.3f} "
          f"whole_ratio={whole / gentle_whole:.1f} target_met={int(whole / gentle_whole <= 25.0)}")
PY
