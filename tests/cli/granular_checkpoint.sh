#!/usr/bin/env bash
# Checkpoints that survive long runs (issue 17): a byte flipped on disk inside
# /checkpoint/x fails its Fletcher32 checksum and the resume is refused (exit 2, file and
# dataset named, the earlier checkpoint offered), and so is a series chunk torn after the
# checkpoint was written; resuming from that earlier one gives the
# uninterrupted run bit for bit; a state that breaks an invariant is refused; a giant
# scene is refused before any work; a full disk (file-size limit) fails with exit 1 and
# the last checkpoint intact.
# usage: bash granular_checkpoint.sh PATH/TO/leidenfrost SOURCE_DIR
set -euo pipefail
LF=$1
SRC=$2
PY=/usr/bin/python3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
SCENE=$SRC/configs/granular/narrow_ebc.toml
SMALL=(--set box.lx=10.0 --set particles.layers=6.0 --set observe.transient=0 --set run.checkpoint_every=0.5 --quiet)

fail() { echo "FAIL: $*" >&2; exit 1; }
expect_exit() {  # expect_exit CODE WHAT -- command...
  local want=$1 what=$2
  shift 3
  set +e
  "$@" 2> "$W/err"
  local rc=$?
  set -e
  [[ $rc -eq $want ]] || fail "$what: exit $rc, expected $want ($(cat "$W/err"))"
}

# the reference: one uninterrupted run to t = 4
"$LF" granular run "$SCENE" "${SMALL[@]}" --duration 4 --out "$W/whole"
# a run stopped at t = 2 (checkpoints at 1.5 and 2)
"$LF" granular run "$SCENE" "${SMALL[@]}" --duration 2 --out "$W/part"

# the layout: format_version, both checkpoints, every array chunked with Fletcher32
$PY - "$W/part/RUN.h5" <<'PYEOF' || fail "run file layout"
import sys, h5py
f = h5py.File(sys.argv[1], "r")
assert f["checkpoint"].attrs["format_version"] == 2
assert f["checkpoint"].attrs["t"] == 2.0 and f["checkpoint_previous"].attrs["t"] == 1.5
for name in ["checkpoint/x", "checkpoint/event_time", "columns/n", "columns/vz", "fields/window_vz", "energy/kinetic"]:
    assert f[name].fletcher32 and f[name].shuffle and f[name].compression == "gzip", name
assert f["columns/n"].dtype.kind == "i" and f["fields/window_count"].dtype.kind == "i"
assert f["columns/n"].maxshape[0] is None  # appended, not rewritten
PYEOF

# 1. flip one byte inside the stored data of /checkpoint/x (found from its chunk offset)
cp "$W/part/RUN.h5" "$W/flip.h5"
$PY - "$W/flip.h5" <<'PYEOF'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    info = f["checkpoint/x"].id.get_chunk_info(0)
    at = info.byte_offset + info.size // 2
with open(sys.argv[1], "r+b") as g:
    g.seek(at)
    b = g.read(1)
    g.seek(at)
    g.write(bytes([b[0] ^ 0x10]))
PYEOF
expect_exit 2 "flipped byte in /checkpoint/x" -- "$LF" granular run --resume "$W/flip.h5" --duration 4 --quiet
grep -q "flip.h5.*/checkpoint/x.*damaged" "$W/err" || fail "the message must name file and dataset: $(cat "$W/err")"
grep -q "earlier good checkpoint /checkpoint_previous (t = 1.5)" "$W/err" || fail "the message must offer the previous checkpoint: $(cat "$W/err")"
grep -q -- "--checkpoint previous" "$W/err" || fail "the message must say how to use it"

# 2. resume from the previous checkpoint: the same run as the uninterrupted one
"$LF" granular run --resume "$W/flip.h5" --checkpoint previous --duration 4 --quiet
$PY - "$W/whole/RUN.h5" "$W/flip.h5" <<'PYEOF' || fail "resumed from the previous checkpoint, the run differs"
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
assert a.attrs["complete"] == 1 and b.attrs["complete"] == 1
for k in ["final/x", "final/vz", "checkpoint/x", "checkpoint/event_time", "energy/kinetic", "energy/t",
          "columns/t", "columns/n", "columns/vz", "fields/window_vz", "fields/n", "com/z_cm"]:
    assert np.array_equal(a[k][()], b[k][()]), k
PYEOF

# 3. both checkpoints damaged: refused, and the message says so
cp "$W/part/RUN.h5" "$W/both.h5"
$PY - "$W/both.h5" <<'PYEOF'
import sys, h5py
spots = []
with h5py.File(sys.argv[1], "r") as f:
    for g in ["checkpoint", "checkpoint_previous"]:
        info = f[g + "/vz"].id.get_chunk_info(0)
        spots.append(info.byte_offset + info.size // 3)
with open(sys.argv[1], "r+b") as g:
    for at in spots:
        g.seek(at); b = g.read(1); g.seek(at); g.write(bytes([b[0] ^ 0x01]))
PYEOF
expect_exit 2 "both checkpoints damaged" -- "$LF" granular run --resume "$W/both.h5" --duration 4 --quiet
grep -q "/checkpoint/vz.*damaged" "$W/err" && grep -q "earlier checkpoint /checkpoint_previous is damaged too" "$W/err" \
  || fail "both damaged: $(cat "$W/err")"

# 3b. a series' chunk torn after the checkpoint was written: a write killed between
# checkpoints can damage the chunk that holds the checkpoint's last rows. Here /energy/t is
# sampled every 1e-4, so the checkpoints at t = 1.5 and 2 (rows 15001 and 20001) end in
# different chunks (8192 rows). A byte flipped in the chunk of row 20000: the latest
# checkpoint is refused naming the series; the previous one still resumes.
"$LF" granular run "$SCENE" "${SMALL[@]}" --set run.energy_dt=1e-4 --duration 2 --out "$W/etail"
$PY - "$W/etail/RUN.h5" <<'PYEOF'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    d = f["energy/t"]
    assert f["checkpoint"].attrs["t"] == 2.0 and d.shape[0] == 20001 and d.chunks[0] == 8192, (d.shape, d.chunks)
    info = d.id.get_chunk_info_by_coord((16384,))
    at = info.byte_offset + info.size // 2
with open(sys.argv[1], "r+b") as g:
    g.seek(at); b = g.read(1); g.seek(at); g.write(bytes([b[0] ^ 0x04]))
PYEOF
expect_exit 2 "a torn series chunk" -- "$LF" granular run --resume "$W/etail/RUN.h5" --duration 2.5 --quiet
grep -q "the series /energy/t is damaged: its rows up to 20001" "$W/err" || fail "torn chunk: $(cat "$W/err")"
grep -q -- "--checkpoint previous" "$W/err" || fail "torn chunk: the previous checkpoint is not offered: $(cat "$W/err")"
"$LF" granular run --resume "$W/etail/RUN.h5" --checkpoint previous --duration 2.5 --quiet \
  || fail "resuming from the checkpoint before the torn chunk"

# 4. a state that reads well but breaks an invariant (h5py rewrites the checksum)
invariant() {  # invariant "PYTHON EDIT (f: the file)" "EXPECTED MESSAGE (regex)" "WHAT"
  cp "$W/part/RUN.h5" "$W/inv.h5"
  $PY - "$W/inv.h5" "$1" <<'PYEOF'
import sys, h5py
with h5py.File(sys.argv[1], "r+") as f:
    exec(sys.argv[2])
PYEOF
  expect_exit 2 "$3" -- "$LF" granular run --resume "$W/inv.h5" --duration 4 --quiet
  grep -q "$2" "$W/err" || fail "$3: message $(cat "$W/err")"
}
invariant 'c = {k: f["checkpoint/" + k][()] for k in ["x", "y", "z", "vx", "vy", "vz", "t", "cell_x", "cell_y", "cell_z"]}
for k, v in c.items(): v[1] = v[0]
c["x"][1] += 0.3 if c["x"][0] < 5 else -0.3
for k, v in c.items(): f["checkpoint/" + k][...] = v' \
  "inv.h5: /checkpoint breaks an invariant.*overlap" "two spheres overlapping"
invariant 'v = f["checkpoint/x"][()]; v[5] = 1e3; f["checkpoint/x"][...] = v' \
  "inv.h5: /checkpoint breaks an invariant.*sphere 5" "a sphere outside the box"
invariant 'v = f["checkpoint/event_time"][()]; v[7] = 1.0; f["checkpoint/event_time"][...] = v' \
  "event_time of sphere 7 is 1, before the checkpoint's time 2" "an event before the checkpoint"
invariant 'v = f["checkpoint/vy"][()]; v[2] = float("nan"); f["checkpoint/vy"][...] = v' \
  "/checkpoint/vy of sphere 2 is nan" "a NaN velocity"
invariant 'f["checkpoint"].attrs["format_version"] = 7' \
  "format_version 7; this build reads format_version 2" "a newer format"

# 5. a giant scene is refused before any work, in well under a second. The time is taken over
# the program's own start, measured by a refusal at parse time (an out-of-range key): under
# a sanitizer build, or on a loaded machine, the start alone can take most of a second.
min_ms() {  # min_ms WHAT -- command: the fastest of two refusals, in ms
  local what=$1 best=999999 t0 t1
  shift 2
  for _ in 1 2; do
    t0=$(date +%s%N)
    expect_exit 2 "$what" -- "$@"
    t1=$(date +%s%N)
    (( (t1 - t0) / 1000000 < best )) && best=$(( (t1 - t0) / 1000000 ))
  done
  echo $best
}
start_ms=$(min_ms "out-of-range key" -- "$LF" granular run "$SCENE" --set particles.n=-1 --out "$W/giant" --quiet)
ms=$(min_ms "giant scene" -- "$LF" granular run "$SCENE" --set particles.n=100000000 --out "$W/giant" --quiet)
(( ms - start_ms < 1000 )) || fail "the giant scene took $ms ms to refuse ($start_ms ms for a refusal at parse time)"
grep -q "too large, refused before any work" "$W/err" && grep -q "cells (.*): estimate 4e+08, limit 2e+08" "$W/err" \
  || fail "giant scene: the message must state estimates and limits: $(cat "$W/err")"
[[ ! -e "$W/giant/RUN.h5" ]] || fail "the refused scene left a file"

# 6. a full disk: a file-size limit stops the writes. For limits from the size of the
# whole run upwards: the run either finishes or fails with exit 1 naming the file, and the
# file is never left unreadable; once the failure comes after a checkpoint, resuming from
# it (without the limit) gives the uninterrupted run bit for bit.
whole_kb=$(( $(stat -c %s "$W/whole/RUN.h5") / 1024 ))
resumed=0
for extra_kb in $(seq 0 128 8192); do
  rm -rf "$W/full"
  set +e
  ( ulimit -f $((whole_kb + extra_kb)); "$LF" granular run "$SCENE" "${SMALL[@]}" --duration 4 --out "$W/full" ) 2> "$W/err"
  rc=$?
  set -e
  [[ $rc -eq 0 ]] && break  # room enough: the run finished
  [[ $rc -eq 1 ]] || fail "disk full at $((whole_kb + extra_kb)) kB: exit $rc, expected 1 ($(cat "$W/err"))"
  grep -q "full/RUN.h5: cannot write the run file" "$W/err" || fail "disk full: message $(cat "$W/err")"
  grep -q "GB are free, so a file-size limit" "$W/err" || fail "a file-size limit on a disk with room is not told from a full disk: $(cat "$W/err")"
  # before the first whole checkpoint the file is RUN.h5.partial, and there is no RUN.h5
  if [[ ! -e "$W/full/RUN.h5" ]]; then
    [[ -e "$W/full/RUN.h5.partial" ]] || fail "disk full before a checkpoint: neither RUN.h5 nor RUN.h5.partial"
    grep -q "No checkpoint was written yet" "$W/err" || fail "disk full before a checkpoint: message $(cat "$W/err")"
    continue
  fi
  $PY -c "import h5py; h5py.File('$W/full/RUN.h5', 'r')" 2> /dev/null || fail "disk full at $((whole_kb + extra_kb)) kB left an unreadable file"
  if $PY -c "import h5py,sys; sys.exit(0 if 'checkpoint' in h5py.File('$W/full/RUN.h5', 'r') else 1)"; then
    "$LF" granular run --resume "$W/full/RUN.h5" --duration 4 --quiet || fail "disk full: the last checkpoint is not intact"
    $PY - "$W/whole/RUN.h5" "$W/full/RUN.h5" <<'PYEOF' || fail "resumed after the full disk, the run differs"
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
for k in ["final/x", "final/vz", "energy/kinetic", "columns/n", "columns/vz", "fields/window_vz", "com/z_cm"]:
    assert np.array_equal(a[k][()], b[k][()]), k
PYEOF
    resumed=$((resumed + 1))
    [[ $resumed -ge 3 ]] && break
  fi
done
[[ $resumed -ge 1 ]] || fail "no file-size limit stopped the run after a checkpoint"
echo "granular_checkpoint: ok"
