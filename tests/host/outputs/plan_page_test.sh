#!/usr/bin/env bash
# plan.html in a real browser: headless Chromium (Debian's, installed by
# scripts/setup.sh) loads the page of a plan past Sable Island from disk, at
# departure and 60 h later (the URL fragment #t=HOURS). Fails on a console
# message or a page error, a page that never finished drawing, a blank
# screenshot, no coastline or track drawn, or a glider that did not move.
# usage: plan_page_test.sh GLIDEPATH FIXTURE_GENERATOR PNG_PIXELS_SCRIPT
set -u
glidepath=$1 fixture=$2 pixels=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
chromium=${CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
[ -n "$chromium" ] || fail "no chromium: run scripts/setup.sh (Debian package chromium)"
[ -e /usr/share/gmt-gshhg/binned_GSHHS_f.nc ] || fail "no GSHHG full coastline: run scripts/setup.sh (gmt-gshhg-full)"
python=/usr/bin/python3

# A gentle eastward flow off Sable Island, the island left to GSHHG.
"$fixture" --flow uniform --direction 90 --speed 0.1 --box 43.5,-61.0,44.4,-58.8 --no-island --hours 120 --step-hours 6 \
  --out "$work/sable.nc" >/dev/null || fail "fixture generator"
"$glidepath" tiles "$work/sable.nc" --depth 0,200 --spacing 2000 --out "$work/sable.tile" >/dev/null || fail "tiles"
"$glidepath" plan "$work/sable.tile" --start 43.93,-60.55 --goal 43.93,-59.35 --depart 2024-01-01T00:00:00Z --coastline f \
  --out "$work/plan" >"$work/plan.log" 2>&1 || { cat "$work/plan.log"; fail "plan"; }
[ -s "$work/plan/plan.html" ] || fail "no plan.html written"
"$python" -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))["coastline"]["used"] else 1)' "$work/plan/plan.json" ||
  fail "plan.json: no coastline used"
grep -qi 'https\?://' "$work/plan/plan.html" && fail "plan.html refers to the network"

browse() {  # browse HOURS WHAT OUT: a screenshot (WHAT=png) or the DOM (WHAT=dom) of plan.html#t=HOURS
  local flags=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --hide-scrollbars --no-first-run
    --user-data-dir="$work/profile" --window-size=1000,900 --enable-logging=stderr --v=0)
  local url="file://$work/plan/plan.html#t=$1"
  if [ "$2" = png ]; then
    timeout 120 "$chromium" "${flags[@]}" --screenshot="$3" "$url" >/dev/null 2>"$3.log" || fail "chromium screenshot at t=$1"
  else
    timeout 120 "$chromium" "${flags[@]}" --dump-dom "$url" >"$3" 2>"$3.log" || fail "chromium dump-dom at t=$1"
  fi
  # Any message the page wrote to the console, or an uncaught error, is a failure.
  if grep -E 'CONSOLE|Uncaught' "$3.log"; then fail "console message in plan.html at t=$1"; fi
}

for t in 0 60; do
  browse "$t" dom "$work/dom_$t.html"
  grep -q 'data-ready="1"' "$work/dom_$t.html" || fail "the page never finished drawing at t=$t"
  grep -q 'data-error=' "$work/dom_$t.html" && fail "page error at t=$t: $(grep -o 'data-error="[^"]*"' "$work/dom_$t.html")"
  browse "$t" png "$work/shot_$t.png"
done
at0=$(grep -o 'data-glider-px="[^"]*"' "$work/dom_0.html")
at60=$(grep -o 'data-glider-px="[^"]*"' "$work/dom_60.html")
[ -n "$at0" ] && [ "$at0" != "$at60" ] || fail "the glider's drawn place did not change with the slider ($at0, $at60)"

# The screenshots: colours of the page's own drawing (land d9cbb0, route d7301f, glider ffd92f).
for t in 0 60; do
  "$python" "$pixels" "$work/shot_$t.png" d9cbb0 d7301f ffd92f >"$work/pixels_$t.txt" || fail "reading the screenshot at t=$t"
  distinct=$(awk '/^distinct/ {print $2}' "$work/pixels_$t.txt")
  [ "$distinct" -ge 50 ] || fail "screenshot at t=$t nearly blank ($distinct colours)"
  land=$(awk '/^d9cbb0/ {print $3}' "$work/pixels_$t.txt")
  route=$(awk '/^d7301f/ {print $3}' "$work/pixels_$t.txt")
  glider=$(awk '/^ffd92f/ {print $3}' "$work/pixels_$t.txt")
  [ "$land" -ge 100 ] || fail "no coastline land drawn at t=$t ($land pixels)"
  [ "$route" -ge 200 ] || fail "no route drawn at t=$t ($route pixels)"
  [ "$glider" -ge 50 ] || fail "no glider drawn at t=$t ($glider pixels)"
done
x0=$(awk '/^ffd92f/ {print $5}' "$work/pixels_0.txt"); x60=$(awk '/^ffd92f/ {print $5}' "$work/pixels_60.txt")
moved=$(awk -v a="$x0" -v b="$x60" 'BEGIN { d = b - a; print (d > 20) ? "yes" : "no" }')
[ "$moved" = yes ] || fail "the glider did not move east in the screenshots (x $x0 -> $x60)"
echo "plan.html: drawn at t=0 and t=60 h, glider at x $x0 then $x60 px; $(cat "$work/pixels_60.txt" | tr '\n' ' ')"
