#!/usr/bin/python3
"""Figures of the narrow EBC validation (docs/validation/narrow_ebc.md).

usage: plot_narrow_ebc.py OUT_DIR --sweep LABEL=DIR [--sweep LABEL=DIR ...]  (split at the last "=")
                          --fields LABEL=RUN_DIR [--fields LABEL=RUN_DIR ...]
  --sweep:  a `granular sweep` output directory (its summary.csv); one curve each
  --fields: a sweep point's directory (RUN.h5 + RUN.analysis.h5); one row of fields each
Writes narrow_ebc_sweep.png (C*, tau_v, S_m, <A_c> against omega) and
narrow_ebc_fields.png (<n>, <v_z> with <v>, S(k) and F_v for each run).
"""
import argparse, csv, os
import numpy as np, h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--sweep", action="append", default=[])
ap.add_argument("--fields", action="append", default=[])
args = ap.parse_args()
os.makedirs(args.out, exist_ok=True)


def read_summary(d):
    rows = list(csv.DictReader([l for l in open(f"{d}/summary.csv") if not l.startswith("#")]))
    col = lambda k: np.array([float(r[k]) for r in rows])
    return {k: col(k) for k in ["omega", "C_star", "C_star_err", "tau_v", "tau_v_err", "S_m", "S_m_err",
                                "A_c_mean", "A_c_err"]}


fig, ax = plt.subplots(1, 4, figsize=(17, 3.8))
for spec in args.sweep:
    label, d = spec.rsplit("=", 1)
    s = read_summary(d)
    o = np.argsort(s["omega"])
    w = s["omega"][o]
    ax[0].errorbar(w, s["C_star"][o], s["C_star_err"][o], fmt="o-", ms=4, label=label)
    ax[1].errorbar(w, w * s["tau_v"][o], w * s["tau_v_err"][o], fmt="o-", ms=4, label=label)
    ax[2].errorbar(w, s["S_m"][o], s["S_m_err"][o], fmt="o-", ms=4, label=label)
    ax[3].errorbar(w, s["A_c_mean"][o], s["A_c_err"][o], fmt="o-", ms=4, label=label)
ax[0].axhline(1.0, color="gray", lw=3, alpha=0.5, label=r"$\langle C\rangle = A\omega$")
all_w = np.concatenate([read_summary(spec.rsplit("=", 1)[1])["omega"] for spec in args.sweep] or [[30.0, 40.0]])
ticks = [t for t in [25, 30, 35, 40, 50, 60, 80, 100, 120] if all_w.min() * 0.95 <= t <= all_w.max() * 1.05]
for a in ax:
    a.axvline(33.4, ls="--", color="k", lw=0.8)
    a.set_xlabel(r"$\omega$")
    a.set_xscale("log")
    a.set_xticks(ticks)
    a.get_xaxis().set_major_formatter(matplotlib.ticker.ScalarFormatter())
    a.minorticks_off()
ax[0].set_yscale("log"); ax[0].set_ylabel(r"$C^* = \langle C\rangle_t / A\omega$")
ax[1].set_yscale("log"); ax[1].set_ylabel(r"$\omega\,\tau_v$")
ax[2].set_yscale("log"); ax[2].set_ylabel(r"$S_m = S(k_c)$")
ax[3].set_yscale("log"); ax[3].set_ylabel(r"$\langle A_c\rangle_t$")
ax[0].legend(fontsize=7)
fig.suptitle(r"narrow EBC container ($l_x = 50$, $l_y = 5$, $F = 12$; $r_p$ and $A$ as labelled, else 0.9 and 0.1); dashed: the paper's $\omega_c = 33.4$")
fig.tight_layout()
fig.savefig(f"{args.out}/narrow_ebc_sweep.png", dpi=110)

n = len(args.fields)
if n:
    fig, ax = plt.subplots(n, 4, figsize=(18, 3.2 * n), squeeze=False)
    for i, spec in enumerate(args.fields):
        label, d = spec.rsplit("=", 1)
        with h5py.File(f"{d}/RUN.h5", "r") as r, h5py.File(f"{d}/RUN.analysis.h5", "r") as a:
            x, z = r["fields/x"][...], r["fields/z"][...]
            nn, vx, vz = r["fields/n"][...], r["fields/vx"][...], r["fields/vz"][...]
            zt = min(len(z), 30)
            ok = r["fields/count"][...] >= 0.1 * r["fields"].attrs["samples"]  # the C threshold
            vx, vz = np.where(ok, vx, np.nan), np.where(ok, vz, np.nan)
            im = ax[i, 0].pcolormesh(x, z[:zt], nn[:zt], shading="auto")
            fig.colorbar(im, ax=ax[i, 0])
            ax[i, 0].set_title(rf"{label}: $\langle n(x,z)\rangle_t$")
            im = ax[i, 1].pcolormesh(x, z[:zt], vz[:zt], shading="auto", cmap="RdBu_r")
            fig.colorbar(im, ax=ax[i, 1])
            ax[i, 1].quiver(x[::2], z[:zt:2], vx[:zt:2, ::2], vz[:zt:2, ::2])
            ax[i, 1].set_title(rf"$\langle v_z\rangle_t$, $\langle\vec v\rangle_t$; $C^*$ = {a.attrs['C_star']:.3g}")
            for a_ in ax[i, :2]:
                a_.set_xlabel("x"); a_.set_ylabel("z above floor")
            ax[i, 2].semilogy(a["k"][...], a["S"][...])
            ax[i, 2].axvline(1 / 50, ls="--", color="k", lw=0.8)
            ax[i, 2].set_xlabel("k"); ax[i, 2].set_ylabel("S(k)")
            ax[i, 2].set_title(f"k_c = {a.attrs['k_c']:.3g}, S_m = {a.attrs['S_m']:.3g}, t = {r.attrs['t']:.0f}")
            tau, F = a["tau"][...], a["F_v"][...]
            m = tau <= 15
            ax[i, 3].semilogy(tau[m], np.abs(F[m]), ".", ms=3, label=r"$|F_v|$")
            tv = float(a["F_v"].attrs.get("tau_v", np.nan))
            amp = float(a["F_v"].attrs.get("fit_amplitude", np.nan))
            if np.isfinite(tv) and np.isfinite(amp):
                ax[i, 3].semilogy(tau[m], amp * np.exp(-tau[m] / tv), "r-", lw=1, label=rf"$\tau_v$ = {tv:.3g}")
            ax[i, 3].set_ylim(1e-3, 1.2); ax[i, 3].set_xlabel(r"$\tau$"); ax[i, 3].set_ylabel(r"$F_v$")
            ax[i, 3].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{args.out}/narrow_ebc_fields.png", dpi=100)
print("wrote", args.out)
