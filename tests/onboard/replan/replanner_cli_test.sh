#!/usr/bin/env bash
# glidepath-onboard as the glider runs it: exit codes, outputs, and the old
# goto file left untouched on every failure.
# Usage: replanner_cli_test.sh FIXTURES_DIR [EMULATOR] BINARY
set -u
fixtures=$1; shift
run=("$@")
work=$(mktemp -d)
cleanup() { umount "$work/ro" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
tile=$fixtures/tiles/uniform_4km.tile plan=$fixtures/onboard/mission_plan.gpm state=$fixtures/onboard/state_ok.txt

expect_exit() {  # CODE description -- args...
  local code=$1 what=$2; shift 3
  "${run[@]}" "$@" >"$work/stdout" 2>"$work/stderr"; local got=$?
  [ "$got" -eq "$code" ] || fail "$what: exit $got, wanted $code: $(cat "$work/stderr")"
}

mkdir -p "$work/out"
expect_exit 0 "replan" -- --tile "$tile" --plan "$plan" --state "$state" --out "$work/out"
grep -q "num_waypoints(nodim)" "$work/out/goto_l10.ma" || fail "no goto list written"
grep -q "d_target_depth" "$work/out/yo10.ma" || fail "no yo file written"
grep -q "status=planned" "$work/out/replan.log" || fail "no status line"
grep -q "arena_bytes=" "$work/out/replan.log" || fail "no arena size in the log"
cp "$work/out/goto_l10.ma" "$work/goto.before"
cmp -s "$state" "$work/out/replan.last_state" || fail "the accepted state was not kept as replan.last_state"
[ "$(grep -c '^dive ' "$work/out/replan.dac_history")" -eq 1 ] || fail "the dive was not kept in replan.dac_history"
grep -q "dive_track=fix_only" "$work/out/replan.log" || fail "an old state's missing dive start was not reported"
expect_exit 0 "the same surfacing again" -- --tile "$tile" --plan "$plan" --state "$state" --out "$work/out"
cmp -s "$work/goto.before" "$work/out/goto_l10.ma" || fail "the same surfacing gave another goto file"
[ "$(grep -c '^dive ' "$work/out/replan.dac_history")" -eq 1 ] || fail "a retried surfacing added a second dive"
# A state with its dive, and a corrupt history: reported, started afresh, never fatal.
mkdir -p "$work/dive_out"
t=$(sed -n 's/^time_utc_s //p' "$state")
{ cat "$state"; printf 'prev_time_utc_s %s\nprev_lat_deg 47.95\nprev_lon_deg -52.15\nm_dr_time 13500\nclimb_to_m 0\ndive_to_m 150\n' $((t - 14400)); } >"$work/dive.txt"
printf 'format glidepath-dac-history-1\ndive 1 2 garbage\n' >"$work/dive_out/replan.dac_history"
expect_exit 0 "a corrupt DAC history" -- --tile "$tile" --plan "$plan" --state "$work/dive.txt" --out "$work/dive_out"
grep -q 'dac_history="corrupt (line 2' "$work/dive_out/replan.log" || fail "a corrupt DAC history was not reported"
grep -q "dive_track=previous_fix dive_profile=flown" "$work/dive_out/replan.log" || fail "the state's dive was not used"
[ "$(grep -c '^dive .* 3$' "$work/dive_out/replan.dac_history")" -eq 1 ] || fail "the history was not started afresh with the dive"
# Ten minutes later from the same place: the list just written is kept.
cp "$work/dive_out/goto_l10.ma" "$work/dive_goto.before"
sed "s/^time_utc_s .*/time_utc_s $((t + 600))/; s/^prev_time_utc_s .*/prev_time_utc_s $((t - 300))/; s/^m_dr_time .*/m_dr_time 600/" \
  "$work/dive.txt" >"$work/dive2.txt"
expect_exit 0 "a surfacing on the route" -- --tile "$tile" --plan "$plan" --state "$work/dive2.txt" --out "$work/dive_out"
tail -1 "$work/dive_out/replan.log" | grep -q "status=kept .*goto=kept" || fail "the list being flown was not kept: $(tail -1 "$work/dive_out/replan.log")"
cmp -s "$work/dive_goto.before" "$work/dive_out/goto_l10.ma" || fail "a kept list was rewritten"
[ "$(grep -c '^dive ' "$work/dive_out/replan.dac_history")" -eq 2 ] || fail "the second dive was not added"

sed 's/^time_utc_s .*/time_utc_s 1704063600/' "$state" >"$work/earlier.txt"
expect_exit 12 "time going backwards" -- --tile "$tile" --plan "$plan" --state "$work/earlier.txt" --out "$work/out"
grep -q "time going backwards" "$work/out/replan.log" || fail "time going backwards not logged"
# A full disk (no byte may be written): the write fails, nothing half-written.
( trap '' XFSZ; ulimit -f 0; "${run[@]}" --tile "$tile" --plan "$plan" --state "$state" --out "$work/out" ) \
  >"$work/stdout" 2>"$work/stderr"
[ $? -eq 14 ] || fail "full disk: wanted exit 14: $(cat "$work/stderr")"

printf 'time_utc_s 1704070800\nlat_deg forty-eight\n' >"$work/garbled.txt"
expect_exit 12 "garbled state" -- --tile "$tile" --plan "$plan" --state "$work/garbled.txt" --out "$work/out"
cp "$tile" "$work/corrupt.tile"
printf 'X' | dd of="$work/corrupt.tile" bs=1 seek=400 conv=notrunc status=none
expect_exit 10 "corrupt tile" -- --tile "$work/corrupt.tile" --plan "$plan" --state "$state" --out "$work/out"
head -c 1000 "$tile" >"$work/short.tile"
expect_exit 10 "truncated tile" -- --tile "$work/short.tile" --plan "$plan" --state "$state" --out "$work/out"
printf 'time_utc_s 1704200000\nlat_deg 47.95\nlon_deg -52.1\nm_water_vx 0\nm_water_vy 0\n' >"$work/late.txt"
# Past the forecast's end: refused as stale (the default forecast_hold_s 0);
# with a hold long enough, replanned with its last currents held, and said so.
expect_exit 10 "stale tile" -- --tile "$tile" --plan "$plan" --state "$work/late.txt" --out "$work/out"
grep -q "stale tile: its forecast ended at .*, more than forecast_hold_s 0 s before the fix" "$work/out/replan.log" ||
  fail "stale tile not logged"
sed '1a forecast_hold_s 864000' "$plan" >"$work/long_hold.gpm"
mkdir -p "$work/held_out"
expect_exit 0 "a fix past the forecast's end, held" -- --tile "$tile" --plan "$work/long_hold.gpm" --state "$work/late.txt" --out "$work/held_out"
tail -1 "$work/held_out/replan.log" | grep -q "status=planned .*forecast_held_h=" ||
  fail "held currents not logged: $(tail -1 "$work/held_out/replan.log")"
mkdir -p "$work/early_out"
printf 'time_utc_s 0\nlat_deg 47.95\nlon_deg -52.1\nm_water_vx 0\nm_water_vy 0\n' >"$work/early.txt"
expect_exit 12 "fix before the forecast" -- --tile "$tile" --plan "$plan" --state "$work/early.txt" --out "$work/early_out"
grep -q "before the forecast's first time" "$work/early_out/replan.log" || fail "fix before the forecast: not said so"
printf 'time_utc_s 0x6596\nlat_deg 47.95\nlon_deg -52.1\nm_water_vx 0\nm_water_vy 0\n' >"$work/hex.txt"
expect_exit 12 "hexadecimal time" -- --tile "$tile" --plan "$plan" --state "$work/hex.txt" --out "$work/early_out"
printf 'format glidepath-mission-plan-1\nspeed 0.3\n' >"$work/bad.gpm"
expect_exit 11 "bad mission plan" -- --tile "$tile" --plan "$work/bad.gpm" --state "$state" --out "$work/out"
printf 'time_utc_s 1704070800\nlat_deg 48.55\nlon_deg -51.6\nm_water_vx 0\nm_water_vy 0\n' >"$work/on_land.txt"
expect_exit 15 "fix on land" -- --tile "$tile" --plan "$plan" --state "$work/on_land.txt" --out "$work/out"
expect_exit 14 "missing output folder" -- --tile "$tile" --plan "$plan" --state "$state" --out "$work/nowhere"
expect_exit 2 "usage" -- --tile "$tile"
expect_exit 0 "--help" -- --help
grep -q '^usage: glidepath-onboard' "$work/stdout" || fail "--help: the usage is not on stdout"
[ -s "$work/stderr" ] && fail "--help: printed on stderr: $(cat "$work/stderr")"
# An output folder on a read-only file system (needs a tmpfs mount: root).
if mkdir -p "$work/ro" && mount -t tmpfs -o size=1m glidepath-test "$work/ro" 2>/dev/null; then
  expect_exit 0 "replan into the tmpfs" -- --tile "$tile" --plan "$plan" --state "$state" --out "$work/ro"
  cp "$work/ro/goto_l10.ma" "$work/ro_goto.before"
  mount -o remount,ro "$work/ro"
  expect_exit 14 "read-only output folder" -- --tile "$tile" --plan "$plan" --state "$state" --out "$work/ro"
  cmp -s "$work/ro_goto.before" "$work/ro/goto_l10.ma" || fail "a read-only output folder lost its goto file"
else
  echo "SKIP: read-only output folder (no permission to mount a tmpfs)"
fi
cmp -s "$work/goto.before" "$work/out/goto_l10.ma" || fail "a failed replan changed the goto file"
[ "$(grep -c 'status=failed' "$work/out/replan.log")" -ge 5 ] || fail "failures were not logged"
ls -a "$work/out" | grep -q 'tmp-' && fail "a temporary file was left behind"

[ "$failures" -eq 0 ] && echo "replanner cli tests passed"
exit "$failures"
