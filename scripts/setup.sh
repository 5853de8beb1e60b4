#!/usr/bin/env bash
# Installs the Debian 12 packages glidepath needs, only those missing.
# Usage: scripts/setup.sh [host|cross|check|browser|all|bench]   (default: host)
#   check: clang for the fuzz targets and clang-tidy; browser: Chromium for the
#   plan.html test; all: host, cross, check and browser
set -euo pipefail
what=${1:-host}
host_packages=(cmake make g++ pkg-config libnetcdf-dev netcdf-bin libproj-dev proj-data
  doctest-dev libeigen3-dev libudunits2-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev zlib1g-dev liblz4-dev libxml2-utils
  slurm-wlm munge python3 lighttpd gmt-gshhg-low gmt-gshhg-high gmt-gshhg-full)
# slurm-wlm, munge: the study tests start a one-node Slurm; python3 reads their JSON; lighttpd serves
# forecasts to the HTTP tests; gmt-gshhg-*: GSHHG coastlines (ingest/gshhg_coastline.hpp), 56 MB
cross_packages=(g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user binutils-aarch64-linux-gnu
  binutils-arm-linux-gnueabihf)
check_packages=(clang-14 libclang-rt-14-dev clang-tidy-14)
browser_packages=(chromium)  # headless, for tests/host/outputs/plan_page_test.sh
bench_packages=(libboost-graph-dev valgrind)
case "$what" in
  host) wanted=("${host_packages[@]}") ;;
  cross) wanted=("${cross_packages[@]}") ;;
  check) wanted=("${check_packages[@]}") ;;
  browser) wanted=("${browser_packages[@]}") ;;
  all) wanted=("${host_packages[@]}" "${cross_packages[@]}" "${check_packages[@]}" "${browser_packages[@]}") ;;
  bench) wanted=("${host_packages[@]}" "${cross_packages[@]}" "${check_packages[@]}" "${browser_packages[@]}" "${bench_packages[@]}") ;;
  *) echo "usage: $0 [host|cross|check|browser|all|bench]" >&2; exit 2 ;;
esac
missing=()
for package in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
