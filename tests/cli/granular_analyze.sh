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
for k in ["C_mean", "C_t_mean", "A_w_mean", "A_lx_mean", "A_flux_mean", "C_star", "tau_v", "k_c", "lambda_c", "S_m", "A_c_mean", "A_c_std", "lfo_frequency"]:
    assert k in j, k
# tau_v counts as resolved only when the fit window spans at least tau_v
lo, hi = j["tau_v_fit_window"]
tau = j["tau_v"]
assert j["tau_v_resolved"] == (None not in (tau, lo, hi) and hi - lo >= tau), j
with h5py.File(f"{d}/r/RUN.h5", "r") as f:
    vz, cnt = f["fields/vz"][...].astype(float), f["fields/count"][...].astype(float)
    samples = f["fields"].attrs["samples"]
    n = f["columns/n"][...]
    omega = 40.0
# C, eq. convection_intensity: rows of bins with >= 0.1 particles per sample on average
C = 0.0
for row_v, row_c in zip(vz, cnt):
    ok = row_c >= max(0.1 * samples, 1)
    if ok.sum() >= 2:
        C = max(C, 0.5 * (row_v[ok].max() - row_v[ok].min()))
assert abs(j["C_mean"] - C) < 1e-12 * max(C, 1), (j["C_mean"], C)
assert abs(j["C_star"] - C / (0.1 * omega)) < 1e-12, j["C_star"]
# S(k): direct sum over x_j = (j + 1/2) dx. k_c and S_m are the maximum of S on a continuous
# k in [1/(4 l_x), k_max = 0.1] (the program refines a grid of 8 points per harmonic): here a
# dense grid of 64 per harmonic; the harmonics m / l_x are the S dataset.
N = n[0].sum()
nx = n.shape[1]; x = (np.arange(nx) + 0.5) * (20.0 / nx)
def S_of(k):
    nh = (n * np.exp(-2j * np.pi * k * x)).sum(axis=1)
    return np.mean(np.abs(nh - nh.mean()) ** 2) / N
ks = np.arange(0.25 / 20.0, 0.1 + 1e-12, 1.0 / (64 * 20.0))
Ss = np.array([S_of(k) for k in ks])
best = (Ss.max(), ks[Ss.argmax()])
assert abs(j["S_m"] - best[0]) < 0.01 * best[0], (j["S_m"], best)
assert S_of(j["k_c"]) > 0.99 * best[0], (j["k_c"], S_of(j["k_c"]), best)
assert abs(j["lambda_c"] * j["k_c"] - 1) < 1e-12
with h5py.File(f"{d}/r/RUN.analysis.h5", "r") as a:
    Sh, kh = a["S"][...], a["k"][...]
for m in range(1, nx // 2 + 1):
    assert abs(kh[m - 1] - m / 20.0) < 1e-15 and abs(Sh[m - 1] - S_of(m / 20.0)) < 1e-9 * best[0], m
ds = xr.open_dataset(f"{d}/r/RUN.analysis.h5", engine="h5netcdf")
assert ds["S"].dims == ("k",) and ds["hist_density"].dims == ("hist_centres",), ds
assert ds["F_v"].dims == ("tau",) and abs(float(ds["F_v"][0]) - 1) < 1e-12
e = ds["hist_edges"].values; p = ds["hist_density"].values
assert abs((p * np.diff(e)).sum() - 1) < 1e-9
# <C(t)>_t: the same rule on every short-time window, then the mean over windows
with h5py.File(f"{d}/r/RUN.h5", "r") as f:
    # float64 arithmetic, as the analysis does (the file may store float32 means)
    wv, wc = f["fields/window_vz"][...].astype(float), f["fields/window_count"][...].astype(float)
    ws, cvz = f["fields/window_samples"][...].astype(float), f["columns/vz"][...].astype(float)
Ct = []
for v, c, s_ in zip(wv, wc, ws):
    best_c = None
    for row_v, row_c in zip(v, c):
        ok = row_c >= max(0.1 * s_, 1)
        if ok.sum() >= 2:
            cc = 0.5 * (row_v[ok].max() - row_v[ok].min())
            best_c = cc if best_c is None else max(best_c, cc)
    if best_c is not None: Ct.append(best_c)
assert abs(j["C_t_mean"] - np.mean(Ct)) < 1e-9 * np.mean(Ct), (j["C_t_mean"], np.mean(Ct))
# A_c: the mode k_c of v_z(x, t)/omega with the time mean kept, sqrt3 |mean_j v e^-2pi i k x| / omega
kc = j["k_c"]
Ac = np.sqrt(3) * np.abs((cvz * np.exp(-2j * np.pi * kc * x)).mean(axis=1)) / omega
Aw = np.sqrt(3) * np.abs(((cvz - cvz.mean(axis=0)) * np.exp(-2j * np.pi * kc * x)).mean(axis=1)) / omega
assert np.allclose(ds["A_c"].values, Ac, rtol=1e-9, atol=1e-15)
assert abs(j["A_c_mean"] - Ac.mean()) < 1e-9 * Ac.mean() and abs(j["A_w_mean"] - Aw.mean()) < 1e-9 * Aw.mean()
assert ds["A_c"].attrs["velocity_field"] == "column_mean"
print("granular analyze: C", C, "<C(t)>", np.mean(Ct), "S_m", best[0], "k_c", best[1], "<A_c>", Ac.mean())
PY
# the flux reading is selectable and named; an unknown reading is refused with exit 2
"$bin" granular analyze "$d/r/RUN.h5" --json --velocity-field flux --out "$d/flux.h5" >"$d/f.json"
/usr/bin/python3 -c "import json,sys; j=json.load(open('$d/f.json')); assert j['velocity_field']=='flux' and j['A_c_mean']==j['A_flux_mean'], j"
set +e
"$bin" granular analyze "$d/r/RUN.h5" --velocity-field surface >/dev/null 2>"$d/err"
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "column_mean, flux, height" "$d/err" || { echo "FAIL: a bad --velocity-field should exit 2 naming the readings (rc $rc)"; cat "$d/err"; exit 1; }
set +e
"$bin" granular analyze "$d/none.h5" --json >/dev/null 2>&1
rc=$?
set -e
[ $rc -eq 2 ] || { echo "FAIL: a missing run file should exit 2 (got $rc)"; exit 1; }
ls "$d/r" | grep -q partial && { echo "FAIL: a .partial file was left"; exit 1; }
exit 0
