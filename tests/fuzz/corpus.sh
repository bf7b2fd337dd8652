#!/usr/bin/env bash
# The seed corpus of every fuzz target, from the project's configs/ and files the
# program writes: corpus.sh OUT_DIR SOURCE_DIR PATH/TO/leidenfrost
# OUT_DIR/scene     granular scenes (configs/granular, configs/validation), one with --set lines
# OUT_DIR/fit_csv   the CSV tables of bench/results, a sweep-like table with a sample column
# OUT_DIR/plans     sweep and report plans (their relative paths made absolute)
# OUT_DIR/h5        a small RUN.h5 with two checkpoints, its analysis, a sweep-like summary
set -euo pipefail
OUT=$1
SRC=$(cd "$2" && pwd)
LF=$3
mkdir -p "$OUT"/{scene,fit_csv,plans,h5}
cp "$SRC"/configs/granular/*.toml "$SRC"/configs/validation/*.toml "$OUT/scene/"
{ cat "$SRC/configs/granular/narrow_ebc.toml"; printf '\0box.lx=10.0\nparticles.layers=2.5\nrun.seed=3'; } > "$OUT/scene/with_sets"
for f in "$SRC"/bench/results/*.csv; do head -c 20000 "$f" > "$OUT/fit_csv/$(basename "$f")"; done
printf 'boundary,omega,epsilon,A_c,A_c_err\nebc,30,0.1,0.02,0.001\nebc,35,0.2,0.05,0.002\npbc,40,,0.08,0.003\n\0A_c' > "$OUT/fit_csv/sweep_like"
for f in "$SRC"/configs/sweeps/*.toml; do
  sed "s|^scene = \"\\.\\./|scene = \"$SRC/configs/|" "$f" > "$OUT/plans/sweep_$(basename "$f")"
done
cp "$SRC"/configs/reports/*.toml "$OUT/plans/"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
"$LF" granular run "$SRC/configs/granular/narrow_ebc.toml" --set box.lx=6.0 --set particles.layers=2.0 \
  --set observe.transient=0 --set observe.block_dt=0.5 --set run.checkpoint_every=0.5 --duration 1.5 \
  --out "$W/run" --quiet 2> /dev/null
cp "$W/run/RUN.h5" "$OUT/h5/RUN.h5"
# a smaller one (no observers but the energy series): cheaper to mutate, the checkpoint's paths
"$LF" granular run "$SRC/configs/granular/narrow_ebc.toml" --set box.lx=4.0 --set particles.layers=1.0 \
  --set observe.fields=false --set observe.columns=false --set observe.com=false \
  --set run.checkpoint_every=0.5 --duration 1 --out "$W/bare" --quiet 2> /dev/null
cp "$W/bare/RUN.h5" "$OUT/h5/RUN_bare.h5"
"$LF" granular analyze "$W/run/RUN.h5" --quiet > /dev/null 2>&1 && cp "$W"/run/*analysis*.h5 "$OUT/h5/" 2> /dev/null || true
/usr/bin/python3 - "$OUT/h5/summary_like.h5" <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "w") as f:
    f["omega"] = np.array([30.0, 35.0, 40.0]); f["epsilon"] = np.array([0.1, 0.2, 0.3])
    f["A_c"] = np.array([0.02, 0.05, 0.08]); f["boundary"] = np.array([b"ebc", b"ebc", b"pbc"])
    f["columns/vz"] = np.arange(12.0).reshape(3, 4)
PY
