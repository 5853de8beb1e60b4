#!/usr/bin/env bash
# The command line as a user meets it: exit codes, messages, files left alone.
# Usage: cli_test.sh GLIDEPATH GLIDEPATH_FIXTURE SHARED_DATA_DIR
set -u
glidepath=$1 fixture=$2 data=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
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
expect 0 "--region" -- "$glidepath" tiles --help
expect 0 "Validate a tile file" -- "$glidepath" --help

# Bad input: clear message, non-zero exit, earlier output untouched.
cp "$work/a.tile" "$work/keep.tile"
before=$(md5sum <"$work/keep.tile")
expect 2 "--region: south" -- "$glidepath" tiles "$work/tj.nc" --region 49,-52,47,-50 --out "$work/keep.tile"
expect 2 "does not overlap" -- "$glidepath" tiles "$work/tj.nc" --region 10,10,11,11 --out "$work/keep.tile"
expect 2 "Cs_r hc" -- "$glidepath" tiles "$data/doppio/ROMS3D_00_DOPPIO.nc" --out "$work/keep.tile"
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

[ "$failures" -eq 0 ] && echo "cli tests passed"
exit "$failures"
