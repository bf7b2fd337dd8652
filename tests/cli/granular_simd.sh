#!/usr/bin/env bash
# The pair scan's vector paths (AVX-512 gather where the CPU has it, AVX2 test) and its
# plain loops (LF_PAIR_SCAN=scalar; LF_PAIR_SCAN=avx2: AVX2 test, plain gather) give the
# same trajectory bit for bit: same event counts and the same final state, on the vibrated
# bed with walls, with a periodic x boundary, and on the periodic gas (minimum image in x,
# y, z). Skipped (exit 77, ctest SKIP) where the CPU has no AVX2 (then every run takes the
# plain loop). The same
# for the early loads of large data (candidates gathered at an event's start, the next
# events' records requested ahead: LF_PREGATHER=on/off).
# usage: bash granular_simd.sh PATH/TO/leidenfrost SOURCE_DIR
set -euo pipefail
LF=$1
SRC=$2
PY=/usr/bin/python3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
grep -qw avx2 /proc/cpuinfo || { echo "no AVX2 on this CPU: nothing to compare: skipped"; exit 77; }

run_pair() {  # name scene duration [--set ...]
  local name=$1 scene=$2 dur=$3
  shift 3
  "$LF" granular run "$scene" "$@" --duration "$dur" --quiet --out "$W/$name.simd" > /dev/null
  for level in scalar avx2; do
    LF_PAIR_SCAN=$level "$LF" granular run "$scene" "$@" --duration "$dur" --quiet \
      --out "$W/$name.$level" > /dev/null
    compare "$W/$name.simd/RUN.h5" "$W/$name.$level/RUN.h5" "$name (default vs $level)"
  done
  # an event's candidates gathered and loads started early (chosen by the data's size) or not
  for pg in on off; do
    LF_PREGATHER=$pg "$LF" granular run "$scene" "$@" --duration "$dur" --quiet \
      --out "$W/$name.pg$pg" > /dev/null
  done
  compare "$W/$name.pgon/RUN.h5" "$W/$name.pgoff/RUN.h5" "$name (early gather on vs off)"
}

compare() {  # a.h5 b.h5 label
  $PY - "$1" "$2" "$3" <<'PYEOF'
import sys, h5py, numpy as np
a, b, name = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r"), sys.argv[3]
for k in ["x", "y", "z", "vx", "vy", "vz"]:
    u, v = a["final"][k][()], b["final"][k][()]
    assert np.array_equal(u, v), f"{name}: final {k} differs (max {np.max(np.abs(u - v))})"
ea = {k: int(a["events"][k][()]) for k in a["events"]} if "events" in a else None
eb = {k: int(b["events"][k][()]) for k in b["events"]} if "events" in b else None
assert ea == eb, f"{name}: event counts differ: {ea} vs {eb}"
print(f"{name}: identical ({len(a['final']['x'])} spheres)")
PYEOF
}

SMALL=(--set box.lx=10.0 --set particles.layers=6.0)
run_pair ebc "$SRC/configs/granular/narrow_ebc.toml" 10 "${SMALL[@]}"
run_pair pbc "$SRC/configs/granular/narrow_pbc.toml" 10 "${SMALL[@]}"
run_pair gas "$SRC/configs/validation/elastic_gas_phi03.toml" 3 --set particles.n=1000
echo "granular_simd: ok"
