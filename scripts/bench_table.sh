#!/usr/bin/env bash
# Turns the "bench NAME key=value ..." lines of a scripts/bench.sh log into
# a Markdown table (one row per figure), on stdout.
# Usage: scripts/bench_table.sh LOG [TITLE_LINE]
set -euo pipefail
log=$1
top=$(cd "$(dirname "$0")/.." && pwd)
echo "# Latest benchmark figures"
echo
echo "Written by \`scripts/bench.sh\` on $(date -u +%Y-%m-%dT%H:%MZ) ($(nproc) cores, $(uname -m)); every row is one"
echo "\`bench NAME key=value\` figure it printed, in order. Timings on a shared machine are"
echo "noisy: compare the ratios taken in the same run. What each benchmark measures and"
echo "how: \`docs/benchmarks.md\`."
echo
echo "| benchmark | case | figure | value |"
echo "|---|---|---|---|"
# A "name=", "case=" or "algorithm=" key names the case the rest of the line
# is about. Paths inside the repository are given relative to it.
awk -v top="$top/" '$1 == "bench" {
  bench = $2; case_ = "";
  for (i = 3; i <= NF; ++i) {
    split($i, kv, "=");
    if (kv[1] == "name" || kv[1] == "algorithm" || kv[1] == "case") { case_ = kv[2]; continue; }
    value = substr($i, length(kv[1]) + 2);
    if (index(value, top) == 1) value = substr(value, length(top) + 1);
    printf "| %s | %s | %s | %s |\n", bench, case_, kv[1], value;
  }
}' "$log"
