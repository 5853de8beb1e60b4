#!/usr/bin/env bash
# The command line as a user meets it: exit codes, messages, files left alone.
# Usage: cli_test.sh GLIDEPATH GLIDEPATH_FIXTURE SHARED_DATA_DIR
set -u
glidepath=$1 fixture=$2 data=$3
work=$(mktemp -d)
mounts=()
cleanup() { for m in "${mounts[@]}"; do umount "$m" 2>/dev/null; done; rm -rf "$work"; }
trap cleanup EXIT
failures=0
skipped=0  # checks that need ../shared/data, skipped where it is missing outside CI
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect() {  # expect CODE PATTERN -- command...
  local code=$1 pattern=$2; shift 3
  local out
  out=$("$@" 2>&1); local got=$?
  [ "$got" -eq "$code" ] || fail "exit $got (wanted $code): $*"$'\n'"$out"
  grep -q -- "$pattern" <<<"$out" || fail "output lacks '$pattern': $*"$'\n'"$out"
}

"$fixture" --flow tidal_jet --hours 12 --out "$work/tj.nc" || fail "fixture generator"
expect 0 "all CRCs verified" -- "$glidepath" tiles "$work/tj.nc" --spacing 5000 --depth 0,100 --out "$work/a.tile"
expect 0 "times (13)" -- "$glidepath" info "$work/a.tile"
# A pinned clock (SOURCE_DATE_EPOCH) makes two runs write the same bytes.
SOURCE_DATE_EPOCH=1700000000 "$glidepath" tiles "$work/tj.nc" --spacing 5000 --depth 0,100 --quiet --out "$work/pinned1.tile" >/dev/null
SOURCE_DATE_EPOCH=1700000000 "$glidepath" tiles "$work/tj.nc" --spacing 5000 --depth 0,100 --quiet --out "$work/pinned2.tile" >/dev/null
cmp -s "$work/pinned1.tile" "$work/pinned2.tile" || fail "tiles: two runs with SOURCE_DATE_EPOCH pinned wrote different bytes"
"$glidepath" info "$work/pinned1.tile" | grep -q "2023-11-14T22:13:20Z" || fail "info: the pinned creation time 2023-11-14T22:13:20Z is not shown"
expect 0 "--region" -- "$glidepath" tiles --help
# info's coverage from the whole boundary (a box's top edge is highest at the
# central meridian) and in [-180, 180) across the seam.
"$fixture" --flow uniform --box 86,-30,88,30 --resolution 0.5 --hours 6 --step-hours 3 --no-island --no-bank --out "$work/polar.nc" >/dev/null
"$glidepath" tiles "$work/polar.nc" --region 86,-30,88,30 --spacing 5000 --quiet --out "$work/polar.tile"
top=$("$glidepath" info "$work/polar.tile" | sed -n 's/^coverage: *lat [-0-9.]* to \([-0-9.]*\),.*/\1/p')
awk -v t="$top" 'BEGIN { exit !(t >= 88.0) }' || fail "info: a tile reaching 88N printed a top of $top"
"$fixture" --flow uniform --box -5,175,5,185 --lon360 --resolution 0.25 --hours 6 --step-hours 3 --no-island --no-bank --out "$work/seam.nc" >/dev/null
"$glidepath" tiles "$work/seam.nc" --spacing 5000 --quiet --out "$work/seam.tile"
expect 0 "lon 174.9791 to -174.9791 (outer cell edges; across 180)" -- "$glidepath" info "$work/seam.tile"
# Plans and tiles across a file's longitude seam, in both conventions: the
# same mission either side of 180 and at 0 plans the same route from a
# -180..180 file and from a 0..360 one.
"$fixture" --flow uniform --speed 0.1 --box -3,-180,3,180 --resolution 0.25 --hours 168 --step-hours 12 --no-island --no-bank --out "$work/g180.nc" >/dev/null
"$fixture" --flow uniform --speed 0.1 --box -3,0,3,360 --lon360 --resolution 0.25 --hours 168 --step-hours 12 --no-island --no-bank --out "$work/g360.nc" >/dev/null
for side in "179.2 -179.3" "-0.8 0.7"; do
  set -- $side
  printf '[mission]\nstart = [0.5, %s]\ngoal = [0.3, %s]\ndepart = "2024-01-01T00:00:00Z"\n[dive]\nmax_depth_m = 200.0\n' "$1" "$2" >"$work/seam_$1.toml"
  for convention in g180 g360; do
    expect 0 "reached" -- "$glidepath" plan "$work/$convention.nc" --mission "$work/seam_$1.toml" --out "$work/seam_${convention}_$1"
  done
  a=$(grep -m1 '"path_length_m"' "$work/seam_g180_$1/plan.json") b=$(grep -m1 '"path_length_m"' "$work/seam_g360_$1/plan.json")
  [ -n "$a" ] && [ "${a%.*}" = "${b%.*}" ] || fail "seam at $1: the two conventions planned differently ($a / $b)"
done
expect 0 "across 180" -- "$glidepath" tiles "$work/g360.nc" --region -2,179,2,-179 --spacing 4000 --out "$work/seam360.tile"
expect 0 "lon -1.0" -- "$glidepath" tiles "$work/g360.nc" --region -2,-1,2,1 --spacing 4000 --out "$work/seam0.tile"
# The same tidal jet as a z-level grid and as an FVCOM mesh: planned the same
# within 2% (the mesh's velocity is constant over each 3 km element).
printf '[mission]\nstart = [48.25, -52.0]\ngoal = [48.25, -51.0]\ndepart = "2024-01-01T00:00:00Z"\n[dive]\nmax_depth_m = 200.0\n' >"$work/fvcom.toml"
for layout in grid fvcom; do
  flag=""; [ "$layout" = fvcom ] && flag="--fvcom"
  "$fixture" --flow tidal_jet --speed 0.35 --hours 72 --step-hours 3 --no-island $flag --out "$work/tj_$layout.nc" >/dev/null ||
    fail "fixture generator ($layout)"
  expect 0 "reached" -- "$glidepath" plan "$work/tj_$layout.nc" --mission "$work/fvcom.toml" --out "$work/plan_$layout"
done
grep -q "FVCOM mesh: .* elements" <("$glidepath" tiles "$work/tj_fvcom.nc" --depth 0,100 --spacing 4000 --out "$work/fvcom.tile" 2>&1) ||
  fail "the FVCOM conversion was not described"
/usr/bin/python3 - "$work/plan_grid/plan.json" "$work/plan_fvcom/plan.json" <<'PY' || fail "FVCOM and grid plans of the same flow differ by more than 2%"
import json, sys
grid, mesh = (json.load(open(p))["travel_time_s"] for p in sys.argv[1:3])
print(f"tidal jet planned: grid {grid / 3600:.2f} h, FVCOM mesh {mesh / 3600:.2f} h")
sys.exit(0 if abs(mesh / grid - 1) <= 0.02 else 1)
PY
# A forecast delivered as daily files, given in any order: the same tile as one file.
"$fixture" --flow jet --hours 45 --step-hours 3 --out "$work/days.nc" >/dev/null
"$fixture" --flow jet --hours 21 --step-hours 3 --out "$work/day1.nc" >/dev/null
"$fixture" --flow jet --hours 21 --step-hours 3 --start 2024-01-02T00:00:00Z --out "$work/day2.nc" >/dev/null
"$glidepath" tiles "$work/days.nc" --spacing 5000 --depth 0,100 --quiet --out "$work/days.tile"
expect 0 "aggregated 2 files along time: 16 steps" -- "$glidepath" tiles "$work/day2.nc" "$work/day1.nc" --spacing 5000 --depth 0,100 --out "$work/daily.tile"
[ "$("$glidepath" info "$work/days.tile" | grep -E '^(times|currents)')" = "$("$glidepath" info "$work/daily.tile" | grep -E '^(times|currents)')" ] ||
  fail "daily files gave another tile than the one file"
# A global file without --region: the file's coverage is named, not an option not given.
"$fixture" --flow uniform --box -80,-180,80,180 --resolution 2 --hours 6 --step-hours 3 --no-island --no-bank --out "$work/global.nc" >/dev/null
expect 2 "coverage is global (all longitudes)" -- "$glidepath" tiles "$work/global.nc" --out "$work/global.tile"
expect 0 "Validate a tile file" -- "$glidepath" --help

# Bad input: clear message, non-zero exit, earlier output untouched.
cp "$work/a.tile" "$work/keep.tile"
before=$(md5sum <"$work/keep.tile")
expect 2 "--region: south" -- "$glidepath" tiles "$work/tj.nc" --region 49,-52,47,-50 --out "$work/keep.tile"
expect 2 "does not overlap" -- "$glidepath" tiles "$work/tj.nc" --region 10,10,11,11 --out "$work/keep.tile"
if [ -f "$data/doppio/ROMS3D_00_DOPPIO.nc" ] || [ "${CI:-}" = true ]; then
  expect 2 "Cs_r hc" -- "$glidepath" tiles "$data/doppio/ROMS3D_00_DOPPIO.nc" --out "$work/keep.tile"
else
  echo "skipped (outside CI): $data/doppio/ROMS3D_00_DOPPIO.nc is missing"; skipped=$((skipped + 1))
fi
expect 2 "--time" -- "$glidepath" tiles "$work/tj.nc" --time 2030-01-01T00:00:00Z,2030-01-02T00:00:00Z --out "$work/keep.tile"
expect 2 "cannot create" -- "$glidepath" tiles "$work/tj.nc" --spacing 5000 --out "$work/missing/dir/x.tile"
[ "$(md5sum <"$work/keep.tile")" = "$before" ] || fail "a failed run changed an existing tile"
ls "$work" | grep -q 'tmp-' && fail "a temporary file was left behind"

# Corrupt tiles are refused with the section at fault.
printf 'X' | dd of="$work/keep.tile" bs=1 seek=300 conv=notrunc status=none
expect 2 "tile_crc_mismatch" -- "$glidepath" info "$work/keep.tile"
head -c 100 "$work/a.tile" >"$work/short.tile"
expect 2 "tile_truncated in header" -- "$glidepath" info "$work/short.tile"
expect 2 "cannot open" -- "$glidepath" info "$work/nothing.tile"

# Planning: a short crossing, every output well-formed, bad input refused
# with the earlier outputs left exactly as they were.
"$fixture" --flow tidal_jet --hours 96 --step-hours 3 --out "$work/plan.nc" || fail "fixture generator"
"$glidepath" tiles "$work/plan.nc" --spacing 3000 --depth 0,200 --quiet --out "$work/plan.tile" || fail "tiles for plan"
plan=("$glidepath" plan "$work/plan.tile" --start 48.0,-51.5 --goal 48.3,-50.9 --depart 2024-01-01T00:00:00Z --speed 0.3)
expect 0 "smoothed path" -- "${plan[@]}" --out "$work/out"
for f in plan.json goto_l10.ma yo10.ma surfac06.ma route.geojson route.kml route.gpx route.csv map.svg; do
  [ -s "$work/out/$f" ] || fail "plan wrote no $f"
done
for f in route.kml route.gpx map.svg; do xmllint --noout "$work/out/$f" || fail "$f is not well-formed XML"; done
# What a person reads: no NaN, and the long computing-time line whole, before the notes.
summary=$("${plan[@]}" --out "$work/out_summary" 2>/dev/null)
echo "$summary" | grep -q "NaN" && fail "the plan's summary shows NaN to a person"
echo "$summary" | grep -q "^computing time .* model .*)$" || fail "the computing-time line is cut short or runs on"
echo "$summary" | grep -q "^pilot: load on the glider: goto_l10.ma and yo10.ma.*surfac06.ma (behavior surface, args_from_file(enum) 06)" ||
  fail "the summary does not tell the pilot which files to load"
grep -q "b_arg: when_secs(s) *14400 " "$work/out/surfac06.ma" || fail "surfac06.ma does not surface every 4 h, as the plan was flown"
grep -q "surfacing every 4.0 h (surfac06.ma" "$work/out/goto_l10.ma" || fail "the goto file does not name surfac06.ma"
expect 0 "--depart-sweep" -- "$glidepath" plan --help
expect 0 "best departure" -- "${plan[@]}" --depart-sweep 2024-01-01T00:00:00Z,2024-01-01T12:00:00Z,6 --out "$work/sweep"
expect 0 "0.35 m/s" -- "${plan[@]}" --speed-sweep 0.25,0.35 --out "$work/sweep"
# A glider file (as glidepath glider writes it) sets the speed, and the goto
# and yo files say where it came from; a state.txt gives the start and departure.
printf '[glider]\nspeed_m_s = 0.25\nsurface_time_min = 27.0\n' >"$work/glider.toml"
plain=("$glidepath" plan "$work/plan.tile" --start 48.0,-51.5 --goal 48.3,-50.9 --depart 2024-01-01T00:00:00Z)
expect 0 "smoothed path" -- "${plain[@]}" --glider "$work/glider.toml" --out "$work/gl"
grep -q "assumes: 0.250 m/s through the water (from the glider file $work/glider.toml)" "$work/gl/goto_l10.ma" ||
  fail "the goto file does not say the speed came from the glider file"
grep -q "0.250 m/s through the water (from the glider file" "$work/gl/yo10.ma" || fail "the yo file does not say the speed assumed"
grep -q '"speed_from": "the glider file' "$work/gl/plan.json" || fail "plan.json does not say where the speed came from"
expect 0 "smoothed path" -- "${plain[@]}" --glider "$work/glider.toml" --speed 0.3 --out "$work/gl"
grep -q "assumes: 0.300 m/s through the water (from --speed)" "$work/gl/goto_l10.ma" || fail "--speed does not override the glider file"
printf '[glider]\nspeed = 0.25\n' >"$work/bad_glider.toml"
expect 2 "bad_glider.toml: unknown key 'glider.speed'" -- "${plain[@]}" --glider "$work/bad_glider.toml" --out "$work/gl"
printf '[glider]\ncompass_bias_deg = 45\n' >"$work/bad_errors.toml"
expect 2 "glider.compass_bias_deg' must be between 0 and 30 degrees" -- "${plain[@]}" --glider "$work/bad_errors.toml" --out "$work/gl"
printf '[glider]\ndr_speed_error_fraction = 0.02\ncompass_bias_deg = 1.0\nsurface_drift_in_dac_fraction = 0.05\n' >"$work/errors.toml"
expect 0 "smoothed path" -- "${plain[@]}" --glider "$work/errors.toml" --out "$work/gl"
grep -q '"errors_from": ".*errors.toml"' "$work/gl/plan.json" || fail "plan.json does not say where the estimate errors came from"
grep -q 'speed +2.0% and compass +1.0 degrees' "$work/gl/plan.json" || fail "plan.json does not give the glider file's estimate errors"
printf '[mission]\nstart = [48.0, -51.5]\n' >"$work/not_glider.toml"
expect 2 "unknown key 'mission'" -- "${plain[@]}" --glider "$work/not_glider.toml" --out "$work/gl"
mkdir -p "$work/from_glider"
printf 'time_utc_s 1704110400\nlat_deg 48.02\nlon_deg -51.48\nm_water_vx 0.01\nm_water_vy 0.0\n' >"$work/from_glider/state.txt"
expect 0 "departure 2024-01-01T12:00:00Z" -- "$glidepath" plan "$work/plan.tile" --goal 48.3,-50.9 --speed 0.3 \
  --start-from-glider "$work/from_glider" --out "$work/gl"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); s=d['waypoints'][0]; assert abs(s['lat']-48.02)<1e-6 and abs(s['lon']+51.48)<1e-6, s" \
  "$work/gl/plan.json" || fail "--start-from-glider did not start at the glider's fix"
expect 2 "state.txt: cannot open the glider's surfacing state" -- "$glidepath" plan "$work/plan.tile" --goal 48.3,-50.9 \
  --start-from-glider "$work/no_data" --out "$work/gl"
touch "$work/out/marker"
snapshot() { (cd "$work/out" && ls -l --time-style=+%s%N && md5sum ./*) ; }
before=$(snapshot)
printf '[glider]\nspeed = 0.3\n' >"$work/bad.toml"
expect 2 "unknown key 'glider.speed'" -- "${plan[@]}" --mission "$work/bad.toml" --out "$work/out"
expect 2 "is on land" -- "$glidepath" plan "$work/plan.tile" --start 48.55,-51.6 --goal 48.3,-50.9 --depart 2024-01-01T00:00:00Z --out "$work/out"
expect 2 "outside the forecast" -- "$glidepath" plan "$work/plan.tile" --start 48.0,-51.5 --goal 48.3,-50.9 --depart 2025-06-01T00:00:00Z --out "$work/out"
expect 2 "outside the mission region" -- "$glidepath" plan "$work/plan.tile" --start 48.0,-51.5 --goal 55.0,-40.0 --depart 2024-01-01T00:00:00Z --out "$work/out"
touch "$work/a_file"
expect 2 "cannot create the output folder" -- "${plan[@]}" --out "$work/a_file/out"
printf '[[restricted_areas]]\nname = "bow tie"\npolygon = [[48.1, -51.3], [48.2, -51.1], [48.2, -51.3], [48.1, -51.1]]\n' >"$work/tie.toml"
expect 2 "('bow tie') crosses itself" -- "${plan[@]}" --mission "$work/tie.toml" --out "$work/out"
# A numeric flag outside its range is refused with the value, never ignored.
plan_at=("$glidepath" plan "$work/plan.tile" --start 48.0,-51.5 --goal 48.3,-50.9 --depart 2024-01-01T00:00:00Z)
expect 2 "--speed 0: must be between 0.05 and 5 m/s" -- "${plan_at[@]}" --speed 0 --out "$work/out"
expect 2 "--speed -0.3: must be between 0.05 and 5 m/s" -- "${plan_at[@]}" --speed -0.3 --out "$work/out"
expect 2 "--stencil 0: must be between 1 and 5" -- "${plan[@]}" --stencil 0 --out "$work/out"
expect 2 "--search-weight 0.9: must be between 1 and 4" -- "${plan[@]}" --search-weight 0.9 --out "$work/out"
expect 2 "--max-waypoints 0: must be between 1 and 64" -- "${plan[@]}" --max-waypoints 0 --out "$work/out"
printf '[mission]\nstart = [48.0, -51.5]\ngoal = [48.3, -50.9]\ndepart = "2024-01-01T00:00:00Z"\n' >"$work/sim_flags.toml"
for flag in "--max-days 0:0.01 and 365 days" "--dt 0:0.1 and 600 s" "--surface-hours 0:0.05 and 48 h" "--drift-minutes -1:0 and 240 min" "--speed 0:0.05 and 5 m/s"; do
  set -- ${flag%%:*}
  expect 2 "$1 $2: must be between ${flag#*:}" -- "$glidepath" sim --forecast "$work/plan.tile" --mission "$work/sim_flags.toml" "$1" "$2" --out "$work/sim_out"
done
[ -e "$work/sim_out" ] && fail "a refused sim left an output folder"
printf '[glider]\nsurface_interval_h = 0\n' >"$work/surf.toml"
# Coastlines: a source that is nothing, a file that is not a shoreline, a clearance out of range.
expect 2 'coastline source "nowhere.nc"' -- "${plan[@]}" --coastline nowhere.nc --out "$work/out"
if [ -e /usr/share/gmt-gshhg/binned_border_l.nc ]; then
  expect 2 "binned_border_l.nc: variable 'Embedded_node_levels_in_a_bin' missing: not a GSHHG binned shoreline file" -- \
    "${plan[@]}" --coastline /usr/share/gmt-gshhg/binned_border_l.nc --out "$work/out"
fi
printf '[coastline]\nclearance_m = -5\n' >"$work/coast.toml"
expect 2 "'coastline.clearance_m' must be between 0 and 50000 m" -- "${plan[@]}" --mission "$work/coast.toml" --out "$work/out"
printf '[coastline]\nradius = 5\n' >"$work/coast.toml"
expect 2 "unknown key 'coastline.radius'" -- "${plan[@]}" --mission "$work/coast.toml" --out "$work/out"
expect 2 "'glider.surface_interval_h' must be above 0" -- "${plan[@]}" --mission "$work/surf.toml" --out "$work/out"
[ "$(snapshot)" = "$before" ] || fail "a failed plan changed the earlier outputs"
ls "$work" | grep -qE '\.(tmp|old)-' && fail "a temporary output folder was left behind"

# Goal unreachable: a 0.5 m/s current everywhere against a 0.3 m/s glider.
"$fixture" --flow uniform --speed 0.5 --direction 90 --hours 48 --out "$work/river.nc" || fail "fixture generator"
expect 2 "no route from" -- "$glidepath" plan "$work/river.nc" --start 48.3,-50.9 --goal 48.0,-51.5 --depart 2024-01-01T00:00:00Z --out "$work/river"
[ -e "$work/river" ] && fail "an impassable plan left an output folder"

# Output folder on a read-only file system, and on a full one. Needs a tmpfs
# mount (root) or, for read-only, a non-root user; otherwise the full disk is
# imitated by a file-size limit and the read-only case is reported skipped.
small_fs() {  # DIR OPTIONS: mounts a tmpfs there; false if not allowed
  mkdir -p "$1" && mount -t tmpfs -o "$2" glidepath-test "$1" 2>/dev/null && mounts+=("$1")
}
if small_fs "$work/ro" size=4m; then
  expect 0 "smoothed path" -- "${plan[@]}" --out "$work/ro/out"
  ro_before=$(cd "$work/ro/out" && md5sum ./*)
  mount -o remount,ro "$work/ro" || fail "remount read-only"
  expect 2 "Read-only file system" -- "${plan[@]}" --out "$work/ro/out"
  [ "$(cd "$work/ro/out" && md5sum ./*)" = "$ro_before" ] || fail "a read-only output folder lost its outputs"
elif [ "$(id -u)" -ne 0 ]; then
  mkdir -p "$work/ro" && chmod a-w "$work/ro"
  expect 2 "cannot create the output folder" -- "${plan[@]}" --out "$work/ro/out"
else
  echo "SKIP: read-only output folder (root without mount permission)"
fi
if small_fs "$work/full" size=64k; then
  expect 2 "No space left on device" -- "${plan[@]}" --out "$work/full/out"
else
  mkdir -p "$work/full"
  out=$( (trap '' XFSZ; ulimit -f 4; "${plan[@]}" --out "$work/full/out") 2>&1 ); got=$?
  [ "$got" -eq 2 ] || fail "full disk: exit $got (wanted 2): $out"
  grep -q "File too large" <<<"$out" || fail "full disk: no message naming the failed write: $out"
fi
[ -e "$work/full/out" ] && fail "a plan on a full disk left a partial output folder"
ls -a "$work/full" | grep -qE '\.(tmp|old)-' && fail "a plan on a full disk left a temporary folder"

# Simulation: the four scenarios through a perturbed truth, every output written.
"$fixture" --flow tidal_jet --hours 96 --step-hours 3 --shift-hours 2 --scale 1.2 --out "$work/truth.nc" || fail "perturbed fixture"
printf '[mission]\nstart = [48.0, -51.5]\ngoal = [48.3, -50.9]\ndepart = "2024-01-01T00:00:00Z"\n[tiles]\nspacing_m = 3000.0\ndepth_max_m = 200.0\n' >"$work/sim.toml"
expect 0 "(c) host plan, onboard replanning" -- "$glidepath" sim --truth "$work/truth.nc" --forecast "$work/plan.nc" --mission "$work/sim.toml" --out "$work/sim"
for f in track.csv surfacings.csv sim.svg summary.txt; do [ -s "$work/sim/$f" ] || fail "sim wrote no $f"; done
xmllint --noout "$work/sim/sim.svg" || fail "sim.svg is not well-formed XML"
expect 2 "must be a table\|unknown key" -- "$glidepath" sim --truth "$work/truth.nc" --forecast "$work/plan.nc" --mission "$work/bad.toml" --out "$work/sim"

# glidepath glider: a real deployment's dives; bad input leaves the earlier output alone.
mkdir -p "$work/no_data"
expect 2 "no Slocum data file" -- "$glidepath" glider "$work/no_data" --out "$work/glider"
expect 2 "not a Slocum data file name" -- "$glidepath" glider "$work/a.tile" --out "$work/glider"
if [ -d "$data/gliders/usf-sam-2019" ] || [ "${CI:-}" = true ]; then
  expect 0 "usf-sam: .* 18 dives" -- "$glidepath" glider "$data/gliders/usf-sam-2019" --out "$work/glider"
  for f in dives.csv dives.json state.txt replan.dac_history glider.toml; do [ -s "$work/glider/$f" ] || fail "glider wrote no $f"; done
  grep -q "^# glidepath glider: usf-sam.*m_dr_time" "$work/glider/dives.csv" || fail "dives.csv does not name the missing sensors"
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert len(d['dives']) == 18" "$work/glider/dives.json" ||
    fail "dives.json does not hold 18 dives"
  "$glidepath" glider check "$data/gliders/modena-2015-gulf-of-mexico" --json >"$work/check.json" 2>/dev/null ||
    fail "glider check on modena failed"
  python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
assert d['dives'] == 40, d['dives']
for k in ('forward', 'hindsight', 'estimated', 'glider_dead_reckoning'):
    assert d[k]['median_m'] > 0 and d[k]['p90_m'] >= d[k]['median_m'], k
assert d['dac_formula_rms_m_s'] < 0.004
assert set(d['dac_rms_m_s']) >= {'estimator', 'persistence', 'mean'}
" "$work/check.json" || fail "glider check --json lacks a key or a figure is off"
  expect 2 "name the glider's data files" -- "$glidepath" glider check
  before=$(md5sum <"$work/glider/dives.csv")
  expect 2 "no Slocum data file" -- "$glidepath" glider "$work/no_data" --out "$work/glider"
  [ "$(md5sum <"$work/glider/dives.csv")" = "$before" ] || fail "a failed glider run changed the earlier output"
else
  echo "skipped (outside CI): $data/gliders/usf-sam-2019 is missing"; skipped=$((skipped + 1))
fi

[ "$failures" -eq 0 ] && echo "cli tests passed ($skipped skipped: ../shared/data missing outside CI)"
exit "$failures"
