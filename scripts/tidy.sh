#!/usr/bin/env bash
# clang-tidy (checks in .clang-tidy) over the onboard library and shared/,
# with the onboard compile flags; fails on any finding.
# Usage: scripts/tidy.sh     (needs clang-tidy-14: scripts/setup.sh check)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
cmake -S . -B build/tidy -DGLIDEPATH_ONBOARD_ONLY=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
files=(onboard/*/*.cpp shared/glidepath/*.cpp)
# Two at a time; clang-tidy prints nothing for a clean file with --quiet.
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 1 clang-tidy-14 -p build/tidy --quiet 2>&1 |
  grep -v -E "^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$|^Suppressed [0-9]+ warnings|^Use -header-filter" >build/tidy/findings.txt || true
if grep -q -E "(warning|error):" build/tidy/findings.txt; then
  cat build/tidy/findings.txt
  echo "tidy: findings above (checks in .clang-tidy)" >&2
  exit 1
fi
echo "tidy: ${#files[@]} files clean"
