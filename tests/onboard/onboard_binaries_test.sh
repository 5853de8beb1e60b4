#!/usr/bin/env bash
# Checks the cross-built glidepath-onboard binaries: statically linked, no
# netCDF, PROJ or other host library inside, their sizes; and that the host,
# aarch64 and armhf builds write byte-identical goto and yo files for the
# same inputs. Run by scripts/test.sh after all builds.
# Usage: onboard_binaries_test.sh BUILD_ROOT FIXTURES_DIR
set -u
root=$1 fixtures=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
inputs=(--tile "$fixtures/tiles/tidal_jet_4km.tile" --plan "$fixtures/onboard/mission_plan.gpm"
        --state "$fixtures/onboard/state_ok.txt")

declare -A emulator=([native]="" [aarch64]="qemu-aarch64" [armhf]="qemu-arm")
declare -A readelf=([aarch64]="aarch64-linux-gnu-readelf" [armhf]="arm-linux-gnueabihf-readelf")
declare -A nm=([aarch64]="aarch64-linux-gnu-nm" [armhf]="arm-linux-gnueabihf-nm")
for arch in native aarch64 armhf; do
  binary="$root/$arch/onboard/glidepath-onboard"
  [ -x "$binary" ] || { fail "$binary is missing"; continue; }
  if [ "$arch" != native ]; then
    "${readelf[$arch]}" -d "$binary" 2>&1 | grep -q "There is no dynamic section" || fail "$arch binary is not static"
    "${readelf[$arch]}" -l "$binary" | grep -q "INTERP" && fail "$arch binary asks for a dynamic loader"
    if "${nm[$arch]}" "$binary" | grep -Eiq ' (nc_|proj_|H5|curl_|toml|nlohmann)'; then fail "$arch binary holds host-library symbols"; fi
    echo "glidepath-onboard $arch: static, $(stat -c %s "$binary") bytes"
  fi
  mkdir -p "$work/$arch"
  # shellcheck disable=SC2086
  ${emulator[$arch]} "$binary" "${inputs[@]}" --out "$work/$arch" 2>/dev/null || fail "$arch replan failed"
done
for arch in aarch64 armhf; do
  for f in goto_l10.ma yo10.ma; do
    cmp -s "$work/native/$f" "$work/$arch/$f" || fail "$arch $f differs from the host's"
  done
done
[ "$failures" -eq 0 ] && echo "onboard binaries: static, no host libraries, byte-identical plans on host, aarch64 and armhf"
exit "$failures"
