#!/usr/bin/env bash
# `leidenfrost granular run`: bad input exits 2 with no file; a run writes RUN.h5 and a JSON
# summary; --resume after a stop, and after SIGINT, continues bit-identically.
# usage: bash granular_run.sh PATH/TO/leidenfrost SOURCE_DIR
set -euo pipefail
LF=$1
SRC=$2
PY=/usr/bin/python3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
SCENE=$SRC/configs/granular/narrow_ebc.toml
SMALL=(--set box.lx=10.0 --set particles.layers=6.0 --quiet)

fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. bad input: exit 2, nothing written
set +e
"$LF" granular run "$SCENE" --set drive.omegaa=35 --out "$W/bad" 2> "$W/err"; rc=$?
set -e
[[ $rc -eq 2 ]] || fail "unknown key: exit $rc, expected 2"
grep -q "drive.omega" "$W/err" || fail "the message should name the nearest key"
[[ ! -e "$W/bad/RUN.h5" && ! -e "$W/bad/RUN.h5.partial" ]] || fail "bad input left a file"
set +e
"$LF" granular run "$SCENE" --set drive.omega=-1 --out "$W/bad" 2> /dev/null; rc=$?
set -e
[[ $rc -eq 2 ]] || fail "out-of-range value: exit $rc, expected 2"

# 2. a run with its JSON summary
"$LF" granular run "$SCENE" "${SMALL[@]}" --duration 4 --out "$W/whole" --json > "$W/whole.json"
[[ -f "$W/whole/RUN.h5" ]] || fail "no RUN.h5"
$PY - "$W/whole.json" "$W/whole/RUN.h5" <<'PYEOF'
import json, sys, h5py
j = json.load(open(sys.argv[1]))
for k in ["n_particles", "duration", "events", "collisions_per_particle_per_time",
          "kinetic_temperature", "events_per_second", "wall_seconds"]:
    assert k in j, k
assert j["n_particles"] == 300, j["n_particles"]
assert abs(j["duration"] - 4.0) < 1e-12
ev = j["events"]
assert ev["total"] == sum(ev[k] for k in ["pair", "wall_x", "wall_y", "wall_z", "floor", "cell", "recheck"])
assert ev["pair"] > 0 and ev["floor"] > 0
g = 2 * ev["pair"] / (j["n_particles"] * j["duration"])
assert abs(j["collisions_per_particle_per_time"] - g) < 1e-9 * g
f = h5py.File(sys.argv[2], "r")
assert f.attrs["complete"] == 1
assert "scene" in f and "checkpoint" in f and "final" in f and "energy" in f
assert f["final/x"].shape == (300,)
assert int(f["events/pair"][()]) == ev["pair"]
PYEOF

# 3. stop at t = 1.5, resume to 4: identical to the whole run
"$LF" granular run "$SCENE" "${SMALL[@]}" --duration 1.5 --out "$W/part"
"$LF" granular run --resume "$W/part/RUN.h5" --duration 4 --quiet
compare() {
  $PY - "$1" "$2" <<'PYEOF'
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
assert a.attrs["complete"] == 1 and b.attrs["complete"] == 1
for k in ["x", "y", "z", "vx", "vy", "vz"]:
    assert np.array_equal(a["final/" + k][()], b["final/" + k][()]), "final/" + k
for k in ["x", "vz", "t", "counter", "event_time"]:
    assert np.array_equal(a["checkpoint/" + k][()], b["checkpoint/" + k][()]), "checkpoint/" + k
for k in ["pair", "floor", "cell"]:
    assert a["events/" + k][()] == b["events/" + k][()], k
assert np.array_equal(a["energy/kinetic"][()], b["energy/kinetic"][()]), "energy series"
# the observers' series too (restored from the checkpoint, whose long series only name the
# output datasets: attribute same_as)
for k in ["fields/n", "fields/vz", "fields/window_vz", "columns/n", "columns/vz", "com/z_cm"]:
    assert np.array_equal(a[k][()], b[k][()], equal_nan=True), k
PYEOF
}
compare "$W/whole/RUN.h5" "$W/part/RUN.h5" || fail "resumed run differs from the uninterrupted one"

# 3b. a damaged checkpoint (an index out of range) is refused: exit 2, file and key named.
# damaged "PYTHON EDIT OF ARRAY v IN DATASET" "EXPECTED MESSAGE (regex)" "WHAT"
damaged() {
  cp "$W/part/RUN.h5" "$W/broken.h5"
  $PY - "$W/broken.h5" "$1" <<'PYEOF'
import sys, h5py
with h5py.File(sys.argv[1], "r+") as f:
    kind = f["checkpoint/event_kind"][()]
    name, edit = sys.argv[2].split(":", 1)
    v = f["checkpoint/" + name][()]
    exec(edit)
    f["checkpoint/" + name][...] = v
PYEOF
  set +e
  "$LF" granular run --resume "$W/broken.h5" --duration 5 --quiet 2> "$W/err"; local rc=$?
  set -e
  [[ $rc -eq 2 ]] || fail "$3: exit $rc, expected 2"
  grep -q "broken.h5: $2" "$W/err" || fail "$3: message $(cat "$W/err")"
}
damaged "cell_x:v[3] = v.max() + 1000" "/checkpoint/cell_x of sphere 3 is .*, outside \[0, " \
  "cell outside the grid"
damaged "event_partner:v[kind == 0] = len(v) + 7" \
  "/checkpoint/event_partner of sphere .* is 307, outside \[0, 300)" "partner outside [0, N)"

# 4. SIGINT: exit 1 with a checkpoint, resume, identical to an uninterrupted run
BIG=(--quiet --set run.checkpoint_every=5.0)  # the full narrow scene: 3000 spheres
# The signal goes as soon as the first checkpoint (t = 5) is on disk, long before t = 40:
# a run that ends first is a failure, not a pass.
"$LF" granular run "$SCENE" "${BIG[@]}" --duration 40 --out "$W/sig" &
pid=$!
for _ in $(seq 600); do [[ -e "$W/sig/RUN.h5" ]] && break; sleep 0.05; done
kill -INT $pid 2>/dev/null || true
set +e
wait $pid; rc=$?
set -e
[[ $rc -ne 0 ]] || fail "the run reached t = 40 before SIGINT: the interrupt was not exercised"
[[ $rc -eq 1 ]] || fail "SIGINT: exit $rc, expected 1"
$PY -c "import h5py,sys; f=h5py.File('$W/sig/RUN.h5','r'); assert f.attrs['complete']==0; assert 0 < f.attrs['t'] < 40" \
  || fail "no checkpoint after SIGINT"
"$LF" granular run --resume "$W/sig/RUN.h5" --quiet
"$LF" granular run "$SCENE" "${BIG[@]}" --duration 40 --out "$W/sigwhole"
compare "$W/sigwhole/RUN.h5" "$W/sig/RUN.h5" || fail "run resumed after SIGINT differs"
# the checkpoint holds no copy of the long output series (they are appended to the run
# file), only their lengths at the checkpoint
$PY - "$W/sigwhole/RUN.h5" <<'PYEOF' || fail "checkpoint stores the column series twice"
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
c = f["checkpoint/observers/columns/n"]
assert c.size == 0, c.shape
rows = dict(zip(f["checkpoint/series_rows"].attrs["names"].split(","), f["checkpoint/series_rows"][()]))
assert rows["/columns/n"] == f["columns/n"].shape[0] > 0, rows
PYEOF
# and a resume from a mid-run checkpoint: stop at 20, resume to 40, identical
"$LF" granular run "$SCENE" "${BIG[@]}" --duration 20 --out "$W/half"
"$LF" granular run --resume "$W/half/RUN.h5" --duration 40 --quiet
compare "$W/sigwhole/RUN.h5" "$W/half/RUN.h5" || fail "run resumed from a same_as checkpoint differs"
echo "granular_run: ok"
