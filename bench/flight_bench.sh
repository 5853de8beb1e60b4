#!/usr/bin/env bash
# Plans the glider can fly (issue 13): with the truth equal to the forecast,
# each mission is planned and flown by the harness ((a) straight line, (b)
# the plan, (d) the truth's plan, here the same plan); prints the flown
# arrival against the plan's predicted one, and the plan flown against the
# straight line flown, on every analytic flow the fixture generator makes,
# the demo mission and the Copernicus Labrador crossing.
# Run from the top folder after build/native is built; prints "bench ..." lines.
# Usage: bench/flight_bench.sh WORK_DIR [SHARED_DATA_DIR]
#   GLIDEPATH_BENCH_GLIDER=glider.toml bench/flight_bench.sh ...: every sim
#   also takes --glider FILE (for example the estimate errors measured by
#   glidepath glider check), so a run with it stands against one without.
set -euo pipefail
work=$1
data=${2:-../shared/data}
fixture=build/native/fixtures/generator/glidepath-fixture
glidepath=build/native/host/glidepath
glider=()
[ -n "${GLIDEPATH_BENCH_GLIDER:-}" ] && glider=(--glider "$GLIDEPATH_BENCH_GLIDER")
mkdir -p "$work"

# NAME FIXTURE_ARGS START GOAL [EXTRA_TOML]: one case.
run_case() {
  local name=$1 args=$2 start=$3 goal=$4 extra=${5:-}
  # shellcheck disable=SC2086
  $fixture $args --hours 240 --step-hours 3 --no-island --out "$work/$name.nc" >/dev/null
  $glidepath tiles "$work/$name.nc" --depth 0,200 --spacing 2000 --quiet --out "$work/$name.tile"
  cat >"$work/$name.toml" <<TOML
[mission]
start = [$start]
goal = [$goal]
depart = "2024-01-01T00:00:00Z"
[glider]
speed_m_s = 0.3
[dive]
max_depth_m = 200.0
$extra
TOML
  $glidepath sim "${glider[@]}" --truth "$work/$name.tile" --forecast "$work/$name.tile" --mission "$work/$name.toml" \
    --out "$work/$name.sim" >/dev/null
  report "$name" "$work/$name.sim/sim.json"
}

# NAME SIM_JSON: the bench line of one case.
report() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
name, path = sys.argv[1], sys.argv[2]
s = {x["scenario"]: x for x in json.load(open(path))["scenarios"]}
def t(k): return s[k]["travel_time_s"]
def p(k): return s[k]["planned_travel_time_s"]
line = f"bench flight case={name}"
for k in "abd":
    line += f" {k}_flown_d={t(k)/86400:.3f}" if t(k) else f" {k}_flown_d=none"
line += f" planned_d={p('b')/86400:.3f}" if p("b") else " planned_d=none"
if t("b") and p("b"): line += f" b_over_planned={t('b')/p('b'):.4f}"
if t("d") and p("d"): line += f" d_over_planned={t('d')/p('d'):.4f}"
if t("d") and t("a"): line += f" d_over_a={t('d')/t('a'):.4f}"
print(line)
PY
}

run_case uniform "--flow uniform --speed 0.15 --direction 45" "47.80,-52.20" "48.70,-50.00"
run_case shear "--flow shear --speed 0.25" "48.00,-52.20" "48.60,-50.00"
run_case depth_shear "--flow depth_shear --speed 0.25" "48.25,-50.00" "48.25,-52.20"
run_case jet_along "--flow jet --speed 0.5" "48.25,-52.20" "48.25,-50.00"
run_case jet_across "--flow jet --speed 0.5" "47.70,-51.00" "48.80,-51.00"
run_case double_gyre "--flow double_gyre --speed 0.25" "47.80,-52.20" "48.70,-50.00"
run_case tidal_jet "--flow tidal_jet --speed 0.35" "48.25,-52.20" "48.25,-50.00"

# The demo mission on its own forecast.
$fixture --flow tidal_jet --speed 0.35 --hours 240 --step-hours 3 --out "$work/demo.nc" >/dev/null
$glidepath tiles "$work/demo.nc" --region 47.6,-52.4,48.9,-49.6 --depth 0,200 --spacing 2000 --quiet --out "$work/demo.tile"
$glidepath sim "${glider[@]}" --truth "$work/demo.tile" --forecast "$work/demo.tile" --mission fixtures/demo/mission.toml \
  --out "$work/demo.sim" >/dev/null
report demo "$work/demo.sim/sim.json"

# The Copernicus Labrador crossing (one daily step: held for the crossing).
cmems="$data/cmems/cmems_mod_glo_phy-cur_anfc_0.083deg_P1D-m_2024-01_100W-020E_10N-65N.nc"
if [ -f "$cmems" ]; then
  $glidepath tiles "$cmems" --region 52.4,-56.2,55.1,-51.8 --spacing 2000 --depth 0,200 --quiet --out "$work/cmems.tile"
  cat >"$work/cmems.toml" <<TOML
[mission]
start = [53.0, -55.0]
goal = [54.5, -53.0]
depart = "2024-01-01T00:00:00Z"
TOML
  $glidepath sim "${glider[@]}" --truth "$work/cmems.tile" --forecast "$work/cmems.tile" --mission "$work/cmems.toml" \
    --out "$work/cmems.sim" >/dev/null
  report cmems_labrador "$work/cmems.sim/sim.json"
fi
