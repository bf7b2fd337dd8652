#!/usr/bin/env bash
# CLI test of `leidenfrost continuum sh`: JSON fields, HDF5 layout, determinism under a
# seed (and from --from), exit 2 + no file for bad input, exit 1 + message for a blow-up.
# usage: bash continuum_sh.sh PATH/TO/leidenfrost SOURCE_DIR
set -euo pipefail
LF=$1
SRC=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
PY=/usr/bin/python3

common=(--set fft.planner=\"estimate\" --set run.time=200.0 --set run.burn_in=50.0 --quiet)
"$LF" continuum sh "$SRC/configs/continuum/sh.toml" "${common[@]}" --out "$T/a.h5" --json >"$T/a.json"
[[ -f "$T/a.h5" && ! -e "$T/a.h5.partial" ]] || fail "output file missing or left partial"
$PY - "$T/a.json" "$T/a.h5" <<'PY' || fail "JSON or HDF5 content"
import json, sys, math
import h5py
j = json.load(open(sys.argv[1]))
for k in ["a_abs_mean", "a_abs_mode", "steps", "wall_seconds", "steps_per_second", "scheme", "dt"]:
    assert k in j, k
assert j["scheme"] == "etdrk4" and j["dt"] == 0.1 and j["steps"] == 2000, j
# eps = 0.1 roll: |a| = sqrt(3)|w^(k_c)| -> sqrt(eps) (1 + O(eps)) (amplitude equation)
assert abs(j["a_abs_mean"] / math.sqrt(0.1) - 1) < 0.05, j["a_abs_mean"]
f = h5py.File(sys.argv[2], "r")
assert f["w"].shape == (21, 64), f["w"].shape
assert f["w"].dims[0][0].name == "/t" and f["w"].dims[1][0].name == "/x"
assert f["a_re"].shape == f["t_a"].shape == (2001,)
assert f["a_abs_pdf"].dims[0][0].name == "/r"
assert f.attrs["seed"] == 1 and "scene" in f
import numpy as np
r = f["r"][:]; p = f["a_abs_pdf"][:]
assert abs(np.sum(p) * (r[1] - r[0]) - 1) < 1e-9
assert np.all(np.isfinite(f["w"][:]))
PY

# same seed, same output; --from re-runs the stored scene
"$LF" continuum sh --from "$T/a.h5" --quiet --out "$T/b.h5" --json >"$T/b.json"
$PY - "$T/a.h5" "$T/b.h5" <<'PY' || fail "--from / seed determinism"
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
assert np.array_equal(a["w"][:], b["w"][:]) and np.array_equal(a["a_re"][:], b["a_re"][:])
PY
"$LF" continuum sh "$SRC/configs/continuum/sh.toml" "${common[@]}" --seed 2 --out "$T/c.h5" >/dev/null
$PY - "$T/a.h5" "$T/c.h5" <<'PY' || fail "a different seed must change the run"
import sys, h5py, numpy as np
assert not np.array_equal(h5py.File(sys.argv[1])["a_re"][:], h5py.File(sys.argv[2])["a_re"][:])
PY

# bad input: exit 2, message names the key, no file
set +e
"$LF" continuum sh "$SRC/configs/continuum/sh.toml" --set grid.N=63 --quiet --out "$T/bad.h5" 2>"$T/err"
rc=$?
set -e
[[ $rc -eq 2 ]] || fail "odd grid.N: exit $rc, want 2"
grep -q "grid.N" "$T/err" || fail "message does not name grid.N: $(cat "$T/err")"
[[ ! -e "$T/bad.h5" && ! -e "$T/bad.h5.partial" ]] || fail "bad input left a file"
set +e
"$LF" continuum sh "$SRC/configs/continuum/sh.toml" --set run.scheme=\"euler\" --quiet --out "$T/bad.h5" 2>"$T/err"
rc=$?
set -e
[[ $rc -eq 2 ]] || fail "unknown scheme: exit $rc, want 2"
grep -q "etdrk4" "$T/err" || fail "message does not list the schemes"

# blow-up: explicit RK4 beyond 2.785/max|lambda|: exit 1 naming scheme, dt and the limit
set +e
"$LF" continuum sh "$SRC/configs/continuum/sh.toml" "${common[@]}" --set run.scheme=\"rk4\" \
  --set run.dt=0.001 --out "$T/blow.h5" 2>"$T/err"
rc=$?
set -e
[[ $rc -eq 1 ]] || fail "blow-up: exit $rc, want 1"
grep -q "rk4" "$T/err" && grep -q "dt = 0.001" "$T/err" && grep -q "2.785" "$T/err" \
  || fail "blow-up message: $(cat "$T/err")"
[[ ! -e "$T/blow.h5" ]] || fail "a blown-up run must not look complete"
echo "continuum_sh: all checks passed"
