#!/usr/bin/python3
"""Figures of the narrow EBC validation (docs/validation/narrow_ebc.md).

usage: plot_narrow_ebc.py SWEEP_DIR LONG_DIR OUT_DIR
  SWEEP_DIR: output of `granular sweep configs/sweeps/narrow_ebc_short.toml`
  LONG_DIR:  output of `granular sweep configs/sweeps/narrow_ebc_30_40.toml`
"""
import csv, sys, os
import numpy as np, h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sweep, long_dir, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
rows = list(csv.DictReader([l for l in open(f"{sweep}/summary.csv") if not l.startswith("#")]))
w = np.array([float(r["omega"]) for r in rows])
f = lambda k: np.array([float(r[k]) for r in rows])

fig, ax = plt.subplots(1, 3, figsize=(13, 3.6))
ax[0].errorbar(w, f("C_mean"), f("C_err"), fmt="o-", label=r"$\langle C\rangle$ (this work)")
ax[0].plot(w, 0.1 * w, color="gray", lw=3, alpha=0.5, label=r"$A\omega$")
ax[0].axvline(33.4, ls="--", color="k", lw=0.8, label=r"paper $\omega_c = 33.4$")
ax[0].set_xlabel(r"$\omega$"); ax[0].set_ylabel(r"$C$"); ax[0].set_yscale("log"); ax[0].legend(fontsize=8)
ax[1].errorbar(w, f("S_m"), f("S_m_err"), fmt="s-")
ax[1].set_xlabel(r"$\omega$"); ax[1].set_ylabel(r"$S_m = S(k_c)$")
ax[2].errorbar(w, f("A_c_mean"), f("A_c_err"), fmt="d-")
ax[2].set_xlabel(r"$\omega$"); ax[2].set_ylabel(r"$\langle A_c\rangle$")
fig.suptitle("narrow EBC sweep, 400 time units per point (first 100 discarded)")
fig.tight_layout(); fig.savefig(f"{out}/narrow_ebc_sweep.png", dpi=110)

fig, ax = plt.subplots(2, 3, figsize=(14, 6.5))
for i, om in enumerate(["30.0000", "40.0000"]):
    d = f"{long_dir}/ebc_w{om}_s0"
    with h5py.File(f"{d}/RUN.h5", "r") as r, h5py.File(f"{d}/RUN.analysis.h5", "r") as a:
        x, z = r["fields/x"][...], r["fields/z"][...]
        n, vx, vz = r["fields/n"][...], r["fields/vx"][...], r["fields/vz"][...]
        zt = 25
        ok = r["fields/count"][...] >= 0.1 * r["fields"].attrs["samples"]  # the C threshold
        vx, vz = np.where(ok, vx, np.nan), np.where(ok, vz, np.nan)
        im = ax[i, 0].pcolormesh(x, z[:zt], n[:zt], shading="auto"); fig.colorbar(im, ax=ax[i, 0])
        ax[i, 0].set_title(rf"$\langle n(x,z)\rangle_t$, $\omega$ = {float(om):g}")
        im = ax[i, 1].pcolormesh(x, z[:zt], vz[:zt], shading="auto", cmap="RdBu_r"); fig.colorbar(im, ax=ax[i, 1])
        ax[i, 1].quiver(x[::2], z[:zt:2], vx[:zt:2, ::2], vz[:zt:2, ::2])
        ax[i, 1].set_title(rf"$\langle v_z\rangle_t$ and $\langle \vec v\rangle_t$, C* = {a.attrs['C_star']:.3g}")
        ax[i, 2].semilogy(a["k"][...], a["S"][...]); ax[i, 2].axvline(1 / 50, ls="--", color="k", lw=0.8)
        ax[i, 2].set_xlim(0, 0.5); ax[i, 2].set_xlabel("k"); ax[i, 2].set_ylabel("S(k)")
        ax[i, 2].set_title(f"k_c = {a.attrs['k_c']:.3g}, S_m = {a.attrs['S_m']:.3g}, t = {r.attrs['t']:.0f}")
for a_ in ax[:, :2].flat: a_.set_xlabel("x"); a_.set_ylabel("z above floor")
fig.tight_layout(); fig.savefig(f"{out}/narrow_ebc_fields_30_40.png", dpi=110)
print("wrote", out)
