#!/usr/bin/env bash
# leidenfrost continuum amplitude: exit codes, JSON fields, and an HDF5 histogram that
# integrates to 1 and sits close to the exact P_s.  Usage: bash X.sh <leidenfrost> <source-dir>
set -euo pipefail
LF="$1"
SRC="$2"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. A small quintic run with the split scheme.
"$LF" continuum amplitude --model quintic --eps 0.02 --sigma 1e-3 --scheme split --dt 0.5 --time 300 \
  --realisations 4000 --seed 7 --out "$T/a.h5" --json --quiet > "$T/a.json" || fail "run exited $?"
[ -f "$T/a.h5" ] || fail "no output file"
/usr/bin/python3 - "$T/a.json" "$T/a.h5" <<'PY' || fail "output check"
import json, sys, h5py, numpy as np
j = json.load(open(sys.argv[1]))
for k in ["a_abs_mean", "a_abs_mode", "l1_to_exact", "steps_per_second", "diverged"]:
    assert k in j, k
assert j["diverged"] is False
assert j["l1_to_exact"] < 0.05, j["l1_to_exact"]
assert abs(j["a_abs_mean"] / j["a_abs_mean_exact"] - 1) < 0.02, j
with h5py.File(sys.argv[2]) as f:
    e, d = f["hist_edges"][:], f["hist_density"][:]
    assert len(e) == len(d) + 1
    assert abs(np.sum(d * np.diff(e)) - 1) < 1e-12
    assert "scene" in f and f.attrs["seed"] == 7
PY

# 2. Same seed, other thread count: the same histogram.
"$LF" continuum amplitude --model quintic --eps 0.02 --sigma 1e-3 --scheme split --dt 0.5 --time 300 \
  --realisations 4000 --seed 7 --threads 2 --out "$T/b.h5" --quiet 2>/dev/null || fail "threads=2 run"
/usr/bin/python3 -c "
import h5py, numpy as np, sys
a, b = h5py.File('$T/a.h5'), h5py.File('$T/b.h5')
sys.exit(0 if np.array_equal(a['hist_counts'][:], b['hist_counts'][:]) else 1)" || fail "thread-count dependence"

# 3. The scene file, with a flag overriding it.
"$LF" continuum amplitude "$SRC/configs/continuum/amplitude.toml" --realisations 500 --time 100 \
  --out "$T/c.h5" --json --quiet > "$T/c.json" || fail "scene run"
grep -q '"model": "quintic"' "$T/c.json" || fail "scene model not used"
grep -q '"realisations": 500' "$T/c.json" || fail "flag did not override the scene"

# 4. Bad input: exit 2, no file left behind.
set +e
# the message names what is wrong (grep -E pattern), not only the exit status
"$LF" continuum amplitude --model cubic --eps 0.1 --eta -1 --dt 0.1 --time 10 --out "$T/bad.h5" --quiet 2>"$T/err"
[ $? -eq 2 ] || fail "negative eta should exit 2"
grep -qiE "eta" "$T/err" || fail "negative eta: message '$(cat "$T/err")' does not name eta"
"$LF" continuum amplitude --model cubic --eps 0.1 --eta 1e-3 --scheme rk9 --out "$T/bad.h5" --quiet 2>"$T/err"
[ $? -eq 2 ] || fail "unknown scheme should exit 2"
grep -qE "scheme" "$T/err" && grep -qE "rk9" "$T/err" || fail "unknown scheme: message '$(cat "$T/err")'"
"$LF" continuum amplitude --model cubic --eps 0.1 --sigma 1e-3 --out "$T/bad.h5" --quiet 2>"$T/err"
[ $? -eq 2 ] || fail "--sigma with cubic should exit 2"
grep -qE "sigma" "$T/err" || fail "--sigma with cubic: message '$(cat "$T/err")' does not name sigma"
ls "$T"/bad.h5* >/dev/null 2>&1 && fail "bad input left a file"

# 5. Divergence: quintic Euler-Maruyama at a huge dt exits 1 and says so in the JSON.
"$LF" continuum amplitude --model quintic --eps 0.1 --sigma 1e-3 --scheme em --dt 40 --time 4000 \
  --realisations 2000 --init stationary --out "$T/d.h5" --json --quiet > "$T/d.json" 2>/dev/null
[ $? -eq 1 ] || fail "a diverging run should exit 1"
set -e
grep -q '"diverged": true' "$T/d.json" || fail "divergence not reported in the JSON"
echo "continuum amplitude CLI: all checks passed"
