#!/usr/bin/env bash
# leidenfrost paper on the tiny plan (configs/paper/tiny.toml: two points of a 400-sphere box,
# 8 time units each, one short Swift-Hohenberg run, small Langevin ensembles), end to end:
#  - a bad plan key: exit 2, the key named; an unfinished sweep without --run: exit 2, the
#    sweep named, nothing written;
#  - --dry-run --json: the points and the estimate (events, CPU-hours, wall hours);
#  - --run: the report and its figures; started again: nothing rerun, the same report data;
#  - killed (SIGINT) in its sweep and started again: the same report data as uninterrupted;
#  - under mpirun -n 2 (when mpirun exists): the same report data as one process.
# "The same report data": report_data.json with what measures the run rather than its
# results left out (wall times, rates, provenance, the paths of the output directory).
set -eu
bin=$1
src=$2
plan=$src/configs/paper/tiny.toml
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# a bad key
printf '[plan]\nsweeps = ["%s"]\n[quick]\nduraton = 4.0\n' "$src/configs/sweeps/tiny.toml" >"$d/bad.toml"
rc=0; "$bin" paper "$d/bad.toml" --out "$d/bad" 2>"$d/bad.err" || rc=$?
[ $rc -eq 2 ] || fail "bad key: exit $rc, expected 2"
grep -q "quick.duraton" "$d/bad.err" || fail "bad key not named: $(cat "$d/bad.err")"
# an unfinished sweep without --run
rc=0; "$bin" paper "$plan" --out "$d/norun" 2>"$d/norun.err" || rc=$?
[ $rc -eq 2 ] || fail "unfinished sweep without --run: exit $rc, expected 2"
grep -q "sweep 'tiny'" "$d/norun.err" || fail "the sweep is not named: $(cat "$d/norun.err")"
[ ! -e "$d/norun" ] || fail "refused, yet it wrote $d/norun"

# the estimate
"$bin" paper "$plan" --out "$d/one" --dry-run --json >"$d/dry.json"
/usr/bin/python3 - "$d/dry.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert len(j["points"]) == 2 and all(p["duration"] == 8.0 for p in j["points"]), j["points"]
# 2 points x 400 spheres x 8 time units x the plan's default 16 events per sphere and unit
assert abs(j["events"] - 2 * 400 * 8 * 16.0) < 1e-6, j["events"]
assert j["cpu_hours"] > 0 and j["wall_hours"] > 0 and j["workers"] >= 1, j
PY

"$bin" paper "$plan" --run --out "$d/one" --json >"$d/one.json" 2>"$d/one.log" || { tail -30 "$d/one.log"; fail "paper --run"; }
for f in report/report.html report/report_data.json report/fidelity.csv cost.json paper.json report.toml; do
  [ -s "$d/one/$f" ] || fail "no $f"
done
for fig in C_omega S_k A_c P_s fields spacetime; do
  [ -s "$d/one/report/figures/$fig.png" ] || fail "no figure $fig"
done
# started again: nothing is rerun
cp "$d/one/report/report_data.json" "$d/first.json"
"$bin" paper "$plan" --out "$d/one" 2>"$d/again.log" || fail "paper, started again without --run"
grep -q "starts" "$d/again.log" && fail "a finished point was run again: $(cat "$d/again.log")"
grep -q "continuum" "$d/again.log" && fail "a finished continuum run was run again"
# another thread count gives the same results: nothing runs again
"$bin" paper "$plan" --out "$d/one" --workers 1 2>"$d/threads.log" || fail "paper, started again with --workers 1"
grep -q "continuum" "$d/threads.log" && fail "another thread count made a continuum run stale: $(cat "$d/threads.log")"

cmp_data() {
  /usr/bin/python3 - "$1" "$2" "$3" "$4" <<'PY'
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
da, db = sys.argv[3], sys.argv[4]
SKIP = ("wall", "seconds", "per_second", "provenance", "pipeline_cost", "report_file", "rate")
def norm(x):
    if isinstance(x, dict):
        return {k: norm(v) for k, v in x.items() if not any(s in k for s in SKIP)}
    if isinstance(x, list):
        return [norm(v) for v in x]
    if isinstance(x, str):
        return x.replace(da, "OUT").replace(db, "OUT")
    return x
na, nb = norm(a), norm(b)
if na != nb:
    for k in na:
        if na.get(k) != nb.get(k):
            print("differs:", k, str(na.get(k))[:300], "|", str(nb.get(k))[:300])
    sys.exit(1)
PY
}
cmp_data "$d/first.json" "$d/one/report/report_data.json" "$d/one" "$d/one" || fail "started again: other report data"
# a changed continuum parameter (the Langevin seed) makes the ensembles stale: they run again
"$bin" paper "$plan" --out "$d/one" --set langevin.seed=2 2>"$d/stale.log" || fail "paper with another Langevin seed"
grep -q "holds another scene" "$d/stale.log" || fail "a changed Langevin scene was reported from the old output: $(cat "$d/stale.log")"
grep -q "starts" "$d/stale.log" && fail "a changed Langevin seed reran a sweep point"

# killed during its sweep, then started again
"$bin" paper "$plan" --run --out "$d/killed" --set quick.duration=200.0 >/dev/null 2>"$d/k1.log" &
pid=$!
for _ in $(seq 1 100); do
  ls "$d"/killed/sweeps/tiny/*/RUN.h5* >/dev/null 2>&1 && break
  sleep 0.1
done
sleep 0.5
kill -INT $pid 2>/dev/null || true
rc=0; wait $pid || rc=$?
[ $rc -eq 1 ] || fail "the kill did not interrupt the run (exit $rc): the restart checks nothing"
grep -q "interrupted" "$d/k1.log" || fail "no interruption reported: $(tail -5 "$d/k1.log")"
"$bin" paper "$plan" --run --out "$d/killed" --set quick.duration=200.0 >/dev/null 2>"$d/k2.log" || { tail -20 "$d/k2.log"; fail "restart after the kill"; }
"$bin" paper "$plan" --run --out "$d/whole" --set quick.duration=200.0 >/dev/null 2>"$d/w.log" || fail "the uninterrupted run"
cmp_data "$d/whole/report/report_data.json" "$d/killed/report/report_data.json" "$d/whole" "$d/killed" ||
  fail "killed (exit $rc) and restarted: other report data than uninterrupted"
echo "killed (exit $rc) and restarted: the same report data"

if command -v mpirun >/dev/null; then
  flags="--oversubscribe"
  [ "$(id -u)" = 0 ] && flags="$flags --allow-run-as-root"
  rc=0
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    timeout 240 mpirun $flags -n 2 "$bin" paper "$plan" --run --out "$d/mpi" --workers 1 >/dev/null 2>"$d/mpi.log" || rc=$?
  [ $rc -eq 0 ] || { tail -30 "$d/mpi.log"; fail "mpirun -n 2: exit $rc"; }
  grep -q "rank 1/2 runs 1 of 2 points" "$d/mpi.log" || fail "rank 1 ran no point: $(cat "$d/mpi.log")"
  cmp_data "$d/first.json" "$d/mpi/report/report_data.json" "$d/one" "$d/mpi" || fail "mpirun -n 2: other report data"
  echo "mpirun -n 2: the same report data as one process"
else
  echo "mpirun not found: the MPI check is skipped"
fi
echo "paper: tiny plan end to end"
