#!/usr/bin/env bash
# granular sweep under MPI with 2 ranks: each rank runs one of the two points of the tiny
# sweep, rank 0 writes the summary, and the result is the one of a single-process sweep
# (per-point seeds: nothing depends on the number of ranks). Skipped (exit 77, ctest SKIP)
# without mpirun.
set -eu
bin=$1
src=$2
command -v mpirun >/dev/null || { echo "mpirun not found: skipped"; exit 77; }
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
flags="--oversubscribe"
[ "$(id -u)" = 0 ] && flags="$flags --allow-run-as-root"
# Under AddressSanitizer (make test-asan) leak checking is off for the MPI ranks only: OpenMPI's
# plugins are unloaded before LeakSanitizer reports, so their allocations cannot be symbolised
# or suppressed by library (tests/fuzz/lsan.supp). The one-process sweep below keeps it on.
rc=0
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  timeout 240 mpirun $flags -n 2 "$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/mpi" --json \
  >"$d/mpi.json" 2>"$d/mpi.log" || rc=$?
[ $rc -eq 0 ] || { echo "FAIL: mpirun -n 2 exited $rc"; tail -n 40 "$d/mpi.log"; exit 1; }
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/one" --json >/dev/null 2>&1
grep -q "rank 1/2 runs 1 of 2 points" "$d/mpi.log" || { echo "FAIL: rank 1 did not run a point"; cat "$d/mpi.log"; exit 1; }
grep -q "rank 0/2 runs 1 of 2 points" "$d/mpi.log" || { echo "FAIL: rank 0 did not run a point"; cat "$d/mpi.log"; exit 1; }
/usr/bin/python3 - "$d" <<'PY'
import json, sys, csv
d = sys.argv[1]
j = json.load(open(f"{d}/mpi.json"))
assert j["ranks"] == 2 and j["finished"] == 2, j
rd = lambda p: list(csv.DictReader([l for l in open(p) if not l.startswith("#")]))
a, b = rd(f"{d}/mpi/summary.csv"), rd(f"{d}/one/summary.csv")
assert len(a) == 2
for r, s in zip(a, b):
    for k in r:
        if k != "wall_seconds": assert r[k] == s[k], (k, r[k], s[k])
print("granular sweep under mpirun -n 2: same summary as one process")
PY
exit 0
