#!/usr/bin/env bash
# Runs every test: the native host build and tests, the onboard tests
# cross-built for aarch64 and armhf and run under qemu, the whole suite again
# (host and onboard) under AddressSanitizer and UBSan (clang, the build the
# fuzz targets come from); checks the cross-built
# replanner binaries (static, no host libraries, identical plans); clang-tidy
# on onboard/ and shared/; and a short bounded run of each fuzz target.
# Usage: scripts/test.sh          (installs what is missing first)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
scripts/setup.sh all
jobs=$(nproc)
stage_start=$SECONDS
stage_done() {  # NAME: how long the stage took (CI's budget is 25 min on 2 cores)
  echo "=== $1: $((SECONDS - stage_start)) s (total $SECONDS s)"
  stage_start=$SECONDS
}
echo "=== setup: $SECONDS s"

run_build() {  # name, cmake arguments...
  local name=$1; shift
  echo "=== $name: configure and build"
  cmake -S . -B "build/$name" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  cmake --build "build/$name" -j "$jobs"
  echo "=== $name: test"
  (cd "build/$name" && ctest --output-on-failure -j "$jobs")
  stage_done "$name"
}

run_build native
run_build aarch64 -DCMAKE_TOOLCHAIN_FILE="$top/toolchains/aarch64-linux-gnu.cmake"
run_build armhf -DCMAKE_TOOLCHAIN_FILE="$top/toolchains/arm-linux-gnueabihf.cmake"
# One instrumented build (clang: half gcc's compile time with these
# sanitizers) runs the whole suite under ASan and UBSan and holds the fuzz
# targets the fuzzing stage runs.
run_build sanitize -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DGLIDEPATH_SANITIZE=ON -DGLIDEPATH_FUZZ=ON
echo "=== onboard binaries: static, host-free, identical plans across architectures"
tests/onboard/onboard_binaries_test.sh "$top/build" "$top/fixtures"
stage_done "onboard binaries"
echo "=== clang-tidy: onboard/ and shared/"
scripts/tidy.sh
stage_done clang-tidy
echo "=== fuzzing: each target 40 s (a longer run: scripts/fuzz.sh SECONDS)"
GLIDEPATH_FUZZ_BUILD=build/sanitize scripts/fuzz.sh 40
stage_done fuzzing
echo "=== all tests passed"
