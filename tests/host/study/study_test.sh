#!/usr/bin/env bash
# glidepath study on this machine and on a real one-node Slurm (munged,
# slurmctld, slurmd started here, stopped by their pid files): the local
# engine runs every case, a rerun skips what is done, a failed case is
# listed with its log; the Slurm engine's results equal the local engine's
# in everything but timing; a detached run is collected; a resubmission
# runs only the unfinished tasks.
# Usage: study_test.sh GLIDEPATH GLIDEPATH_FIXTURE MISSION_TOML
set -u
glidepath=$1 fixture=$2 mission=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
cluster=$work/cluster
cleanup() { "$here/slurm_cluster.sh" stop "$cluster" >/dev/null 2>&1; rm -rf "$work"; }
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Three members: the demo tide, later and stronger.
for m in 0 1 2; do
  "$fixture" --flow tidal_jet --speed 0.35 --hours 120 --step-hours 3 --shift-hours "$m" --scale "1.$m" \
    --out "$work/m$m.nc" >/dev/null || fail "fixture generator"
  "$glidepath" tiles "$work/m$m.nc" --region 47.6,-52.4,48.9,-49.6 --depth 0,200 --spacing 2000 --quiet \
    --out "$work/m$m.tile" || fail "tiles"
done
# The demo mission cut to its first 80 km (2-3 days): the study's
# machinery is what is tested here, and every case is planned and flown
# dozens of times over (under the sanitizers too).
sed 's/^goal = .*/goal = [48.25, -51.25]/' "$mission" >"$work/mission.toml"
cat >"$work/study.toml" <<'TOML'
[study]
kind = "ensemble"
mission = "mission.toml"
[forecasts]
members = ["m0.tile", "m1.tile", "m2.tile"]
[departures]
from = "2024-01-01T00:00:00Z"
to = "2024-01-01T06:00:00Z"
step_hours = 3
[cross_evaluation]
enabled = true
percentile = 90
[slurm]
cases_per_task = 4
memory_mb = 100
time_limit = "00:10:00"
TOML

# Local: every case, the table, the robust choice with its goto files.
out=$("$glidepath" study "$work/study.toml" --out "$work/local" 2>&1) || fail "local study: $out"
grep -q "9 done, 0 failed, 0 not run" <<<"$out" || fail "local study summary: $out"
[ "$(wc -l <"$work/local/results.csv")" -eq 10 ] || fail "results.csv: not 9 rows"
[ -f "$work/local/choice/goto_l10.ma" ] || fail "no goto file for the robust choice"
grep -q "<svg" "$work/local/results.svg" || fail "no results.svg"
# A plan flown through its own member arrives when the plan says.
python3 - "$work/local/results.json" <<'PY' || fail "cross-evaluation of a plan through its own member"
import json, sys
rows = json.load(open(sys.argv[1]))["rows"]
for r in rows:
    own = r["flown_through_members_s"][int(r["case"].split("-")[3])]
    assert own == r["travel_time_s"], (r["case"], own, r["travel_time_s"])
    assert r["flown_percentile_s"] >= own
PY
# Rerun: nothing to do; one case removed: only it runs again.
out=$("$glidepath" study "$work/study.toml" --out "$work/local" 2>&1) || fail "rerun: $out"
grep -q "0 cases run (0 failed), 9 already done" <<<"$out" || fail "rerun did not skip the done cases: $out"
rm -rf "$work/local/cases/p-0-1-2-0"
out=$("$glidepath" study "$work/study.toml" --out "$work/local" 2>&1) || fail "resume: $out"
grep -q "1 cases run (0 failed), 8 already done" <<<"$out" || fail "resume ran more than the missing case: $out"
# Two missions: every case for each, a robust choice for each.
sed 's/^goal = .*/goal = [48.45, -51.40]/' "$work/mission.toml" >"$work/mission2.toml"
sed 's/^mission = "mission.toml"/missions = ["mission.toml", "mission2.toml"]/; s/^to = .*/to = "2024-01-01T00:00:00Z"/' \
  "$work/study.toml" >"$work/two.toml"
out=$("$glidepath" study "$work/two.toml" --out "$work/two" 2>&1) || fail "two missions: $out"
grep -q "6 done, 0 failed" <<<"$out" && [ -f "$work/two/choice/mission/goto_l10.ma" ] &&
  [ -f "$work/two/choice/mission2/goto_l10.ma" ] && grep -q "robust choice for mission2.toml: case p-1-0-" <<<"$out" ||
  fail "two missions: $out"
# Members along an ensemble file's realization dimension (made with ncgen
# from two members' CDL) plan as the member files do.
ncdump "$work/m0.nc" >"$work/m0.cdl" && ncdump "$work/m1.nc" >"$work/m1.cdl" &&
  python3 "$here/ensemble_cdl.py" "$work/m0.cdl" "$work/m1.cdl" >"$work/ens.cdl" && ncgen -o "$work/ens.nc" "$work/ens.cdl" ||
  fail "making the ensemble file"
for form in files realizations; do
  {
    printf '[study]\nkind = "ensemble"\nmission = "mission.toml"\n[forecasts]\n'
    if [ $form = files ]; then printf 'members = ["m0.nc", "m1.nc"]\n'; else printf 'file = "ens.nc"\nrealizations = [0, 1]\n'; fi
  } >"$work/$form.toml"
  out=$("$glidepath" study "$work/$form.toml" --out "$work/$form" 2>&1) || fail "ensemble as $form: $out"
done
diff <(cut -d, -f7-10 "$work/files/results.csv") <(cut -d, -f7-10 "$work/realizations/results.csv") >/dev/null &&
  grep -q "ens.nc#1" "$work/realizations/results.csv" || fail "realizations differ from the member files:
$(cat "$work/files/results.csv" "$work/realizations/results.csv")"
out=$("$glidepath" plan "$work/ens.nc" --mission "$work/mission.toml" --out "$work/p" 2>&1)
[ $? -eq 2 ] && grep -q "choose one with --realization K (0 to 1)" <<<"$out" || fail "ensemble without --realization: $out"
# Bad input: a study file with an unknown key; a member that is no tile.
printf '[study]\nkind = "ensemble"\nmisson = "x"\n' >"$work/bad.toml"
out=$("$glidepath" study "$work/bad.toml" --out "$work/bad" 2>&1)
[ $? -eq 2 ] && grep -q "unknown key 'study.misson'" <<<"$out" || fail "unknown key: $out"
echo "not a tile" >"$work/broken.tile"
sed 's/"m2.tile"/"broken.tile"/' "$work/study.toml" >"$work/broken.toml"
out=$("$glidepath" study "$work/broken.toml" --out "$work/broken" 2>&1)
[ $? -eq 2 ] && grep -q "3 failed" <<<"$out" && grep -q "p-0-0-2-0: failed (exit 2), log .*p-0-0-2-0.log" <<<"$out" ||
  fail "failed cases not listed with their logs: $out"

# Slurm: a real one-node cluster.
if ! eval "$("$here/slurm_cluster.sh" start "$cluster")"; then
  fail "could not start the Slurm cluster"
else
  out=$("$glidepath" study "$work/study.toml" --out "$work/slurm" --engine slurm 2>&1) || fail "slurm study: $out"
  grep -q "9 done, 0 failed" <<<"$out" || fail "slurm study summary: $out"
  [ "$(ls "$work/slurm/slurm"/task-*.log | wc -l)" -eq 3 ] || fail "not 3 array tasks"
  # Identical to the local engine in everything but the timing column.
  diff <(cut -d, -f1-18 "$work/local/results.csv") <(cut -d, -f1-18 "$work/slurm/results.csv") >/dev/null ||
    fail "slurm results differ from local: $(diff <(cut -d, -f1-18 "$work/local/results.csv") <(cut -d, -f1-18 "$work/slurm/results.csv"))"
  # The same goto files but for their provenance line (when written).
  diff <(grep -v "^# glidepath goto list" "$work/local/choice/goto_l10.ma") \
    <(grep -v "^# glidepath goto list" "$work/slurm/choice/goto_l10.ma") >/dev/null || fail "slurm's robust choice differs"
  # Detached, then collected; then one case lost and its task resubmitted.
  out=$("$glidepath" study "$work/study.toml" --out "$work/detached" --engine slurm --detach 2>&1) || fail "detached: $out"
  job=$(cat "$work/detached/slurm/job_id")
  for _ in $(seq 300); do [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break; sleep 0.2; done
  out=$("$glidepath" study collect "$work/detached" 2>&1) || fail "collect: $out"
  grep -q "9 done, 0 failed" <<<"$out" || fail "collect after detach: $out"
  rm -rf "$work/detached/cases/p-0-2-1-0"
  out=$("$glidepath" study resubmit "$work/detached" 2>&1) || fail "resubmit: $out"
  grep -q "1 tasks resubmitted" <<<"$out" && grep -q "9 done, 0 failed" <<<"$out" || fail "resubmit: $out"
  "$here/slurm_cluster.sh" stop "$cluster"
  pgrep -f "$cluster" >/dev/null && fail "a Slurm or munge daemon outlived the test"
fi

[ "$failures" -eq 0 ] && echo "study tests: all passed"
exit $((failures > 0))
