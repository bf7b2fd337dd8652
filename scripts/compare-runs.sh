#!/usr/bin/env bash
# Two builds of leidenfrost, the same trajectories? Runs each scene with both programs and
# compares the event counts and the final state (/final: x y z vx vy vz) of the run files
# exactly. Event kinds one program does not have must count 0 in the other.
#
#   bash scripts/compare-runs.sh OLD/leidenfrost NEW/leidenfrost [WORKDIR]
set -euo pipefail
OLD=$1
NEW=$2
W=${3:-$(mktemp -d)}
SRC=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$W"
status=0
run() {  # name duration scene [--set ...]
  local name=$1 dur=$2 scene=$3
  shift 3
  "$OLD" granular run "$SRC/$scene" "$@" --duration "$dur" --quiet --out "$W/$name.old" > /dev/null
  "$NEW" granular run "$SRC/$scene" "$@" --duration "$dur" --quiet --out "$W/$name.new" > /dev/null
  /usr/bin/python3 - "$W/$name.old/RUN.h5" "$W/$name.new/RUN.h5" "$name" <<'PY' || status=1
import sys, h5py, numpy as np
a, b, name = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r"), sys.argv[3]
for k in ["x", "y", "z", "vx", "vy", "vz"]:
    u, v = a["final"][k][()], b["final"][k][()]
    assert np.array_equal(u, v), f"{name}: final {k} differs (max {np.max(np.abs(u - v))})"
ea = {k: int(a["events"][k][()].ravel()[0]) for k in a["events"]}
eb = {k: int(b["events"][k][()].ravel()[0]) for k in b["events"]}
for k in set(ea) | set(eb):
    assert ea.get(k, 0) == eb.get(k, 0), f"{name}: {k} events {ea.get(k)} vs {eb.get(k)}"
total = sum(v for k, v in ea.items() if k != "invalid")
print(f"{name}: identical: {len(a['final']['x'])} spheres, {total} events, t = {a.attrs['t']}")
PY
}
run gas 5 configs/validation/elastic_gas_phi03.toml --set particles.n=1000
run narrow_ebc 10 configs/granular/narrow_ebc.toml
run narrow_pbc 10 configs/granular/narrow_pbc.toml
run narrow_dbc 10 configs/granular/narrow_dbc.toml
run narrow_ebc_sine 10 configs/granular/narrow_ebc.toml --set 'drive.kind="sine"'
run narrow_pbc_sine 10 configs/granular/narrow_pbc.toml --set 'drive.kind="sine"'
run narrow_dbc_sine 10 configs/granular/narrow_dbc.toml --set 'drive.kind="sine"'
run wide_ebc 10 configs/granular/wide_ebc.toml
exit $status
