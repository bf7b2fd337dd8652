#!/usr/bin/env bash
# granular analyze on a short run of a small vibrated box: the JSON holds the documented
# keys; C and S_m are recomputed here from RUN.h5 by brute force in numpy (independent of
# the C++ code, with the documented thresholds); RUN.analysis.h5 opens in xarray with its
# dimension scales; a missing run file is an input error (exit 2).
set -eu
bin=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$bin" granular run "$2/configs/granular/narrow_ebc.toml" --out "$d/r" --duration 12 --quiet \
  --set box.lx=20.0 --set particles.layers=4.0 --set drive.omega=40.0 --set observe.transient=2.0 \
  --set observe.block_dt=2.0 --set observe.column_dt=0.05 >/dev/null 2>&1
"$bin" granular analyze "$d/r/RUN.h5" --json --blocks 3 >"$d/a.json"
/usr/bin/python3 - "$d" <<'PY'
import json, sys, math
import numpy as np, h5py, xarray as xr
d = sys.argv[1]
j = json.load(open(f"{d}/a.json"))
for k in ["C", "C_star", "tau_v", "k_c", "lambda_c", "S_m", "A_c_mean", "A_c_std", "lfo_frequency"]:
    assert k in j, k
# tau_v counts as resolved only when the fit window spans at least tau_v
lo, hi = j["tau_v_fit_window"]
tau = j["tau_v"]
assert j["tau_v_resolved"] == (None not in (tau, lo, hi) and hi - lo >= tau), j
with h5py.File(f"{d}/r/RUN.h5", "r") as f:
    vz, cnt = f["fields/vz"][...], f["fields/count"][...]
    samples = f["fields"].attrs["samples"]
    n = f["columns/n"][...]
    omega = 40.0
# C, eq. convection_intensity: rows of bins with >= 0.1 particles per sample on average
C = 0.0
for row_v, row_c in zip(vz, cnt):
    ok = row_c >= max(0.1 * samples, 1)
    if ok.sum() >= 2:
        C = max(C, 0.5 * (row_v[ok].max() - row_v[ok].min()))
assert abs(j["C"] - C) < 1e-12 * max(C, 1), (j["C"], C)
assert abs(j["C_star"] - C / (0.1 * omega)) < 1e-12, j["C_star"]
# S(k): direct sum over x_j = (j + 1/2) dx for the modes k = m / l_x <= 0.1
N = n[0].sum()
nx = n.shape[1]; x = (np.arange(nx) + 0.5) * (20.0 / nx)
best = (-1, 0)
for m in range(1, nx // 2 + 1):
    k = m / 20.0
    if k > 0.1 + 1e-12 and m > 1: break
    nh = (n * np.exp(-2j * np.pi * k * x)).sum(axis=1)
    S = np.mean(np.abs(nh - nh.mean()) ** 2) / N
    if S > best[0]: best = (S, k)
assert abs(j["S_m"] - best[0]) < 1e-9 * best[0], (j["S_m"], best)
assert abs(j["k_c"] - best[1]) < 1e-12 and abs(j["lambda_c"] - 1 / best[1]) < 1e-9
ds = xr.open_dataset(f"{d}/r/RUN.analysis.h5", engine="h5netcdf")
assert ds["S"].dims == ("k",) and ds["hist_density"].dims == ("hist_centres",), ds
assert ds["F_v"].dims == ("tau",) and abs(float(ds["F_v"][0]) - 1) < 1e-12
e = ds["hist_edges"].values; p = ds["hist_density"].values
assert abs((p * np.diff(e)).sum() - 1) < 1e-9
print("granular analyze: C", C, "S_m", best[0], "k_c", best[1])
PY
set +e
"$bin" granular analyze "$d/none.h5" --json >/dev/null 2>&1
rc=$?
set -e
[ $rc -eq 2 ] || { echo "FAIL: a missing run file should exit 2 (got $rc)"; exit 1; }
ls "$d/r" | grep -q partial && { echo "FAIL: a .partial file was left"; exit 1; }
exit 0
