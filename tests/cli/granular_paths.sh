#!/usr/bin/env bash
# `granular run` paths beside the main ones (granular_run.sh): what --resume refuses (a
# scene file, --seed, a non-run.* --set, a file without /checkpoint), --check, and the
# extended-XYZ snapshots (frames at the sample times, holding the state /final holds).
# usage: bash granular_paths.sh PATH/TO/leidenfrost SOURCE_DIR
set -euo pipefail
LF=$1
SRC=$2
PY=/usr/bin/python3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
SCENE=$SRC/configs/granular/narrow_ebc.toml
SMALL=(--set box.lx=10.0 --set particles.layers=4.0 --quiet)
fail() { echo "FAIL: $*" >&2; exit 1; }

refused() {  # refused "EXPECTED MESSAGE (grep -E)" "WHAT" ARGS...
  local want=$1 what=$2
  shift 2
  set +e
  "$LF" granular run "$@" 2> "$W/err" > /dev/null; local rc=$?
  set -e
  [[ $rc -eq 2 ]] || fail "$what: exit $rc, expected 2"
  grep -qE -- "$want" "$W/err" || fail "$what: message '$(cat "$W/err")'"
}

"$LF" granular run "$SCENE" "${SMALL[@]}" --duration 2 --out "$W/a" --set run.checkpoint_every=1.0
refused "continues a stored run: give no scene file" "--resume with a scene file" \
  "$SCENE" --resume "$W/a/RUN.h5" --duration 3
refused "seed is fixed by the stored run" "--resume with --seed" --resume "$W/a/RUN.h5" --seed 5
refused "only run\.\* keys may change on resume \(not 'box.lx=12.0'\)" "--resume with a box key" \
  --resume "$W/a/RUN.h5" --set box.lx=12.0
cp "$W/a/RUN.h5" "$W/nock.h5"
$PY -c "import h5py; f = h5py.File('$W/nock.h5', 'r+'); del f['checkpoint']"
refused "nock.h5: no checkpoint to resume from" "--resume from a file without /checkpoint" \
  --resume "$W/nock.h5" --duration 3
# a run.* key may change on resume
"$LF" granular run --resume "$W/a/RUN.h5" --duration 3 --set run.checkpoint_every=0.5 --quiet \
  || fail "--resume with a run.* --set"

# --check: the run goes on under the checking mode and completes
"$LF" granular run "$SCENE" "${SMALL[@]}" --duration 1 --check --out "$W/checked" --json > "$W/checked.json" \
  || fail "--check run failed"

# extended XYZ: one frame at t = 0 and one per observe.xyz_every, the last one the final state
"$LF" granular run "$SCENE" "${SMALL[@]}" --duration 3 --set observe.xyz_every=1.0 \
  --set "observe.xyz_file=\"$W/xyz/snap.xyz\"" --out "$W/xyz"
$PY - "$W/xyz/RUN.h5" "$W/xyz" <<'PYEOF' || fail "XYZ snapshots"
import sys, os, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
g = [k for k in f if "xyz" in k.lower()]
assert g, f"no xyz group in {list(f)}"
name = f[g[0]].attrs["file"]
name = name.decode() if isinstance(name, bytes) else str(name)
path = name if os.path.isabs(name) else os.path.join(os.getcwd(), name)
if not os.path.exists(path):
    path = os.path.join(sys.argv[2], os.path.basename(name))
lines = open(path).read().splitlines()
n = len(f["final/x"])
frames, k = [], 0
while k < len(lines):
    m = int(lines[k]); assert m == n, (m, n)
    head = lines[k + 1]
    t = float(head.split("Time=")[1].split()[0])
    rows = np.array([[float(v) for v in l.split()[1:7]] for l in lines[k + 2:k + 2 + m]])
    frames.append((t, rows)); k += 2 + m
ts = [t for t, _ in frames]
assert ts == [0.0, 1.0, 2.0, 3.0], ts
last = frames[-1][1]
for c, key in enumerate(["x", "y", "z", "vx", "vy", "vz"]):
    ref = f["final/" + key][()]
    assert np.allclose(last[:, c], ref, rtol=1e-7, atol=1e-7), key
assert int(f[g[0]].attrs["frames"]) == 4
print(f"xyz: {len(frames)} frames of {n} spheres, the last one the final state")
PYEOF
echo "granular_paths: ok"
