#!/usr/bin/python3
"""Figures of the comparison report (leidenfrost compare).

Usage: /usr/bin/python3 scripts/report_figures.py REPORT_DATA.json OUTDIR

Reads the data `leidenfrost compare` gathered (every curve, fit and histogram is computed
there, in C++; this script only draws) and writes one PNG per figure that has data into
OUTDIR: C_omega, C_star, tau_v, S_k, k_c, S_m, A_c, P_s, and from the particles' own files
(report_figures_particles.py, beside this script) fields, F_v, spacetime, lambda_Sigma and
convergence. Prints the names it wrote, one a
line. Needs Debian's python3-matplotlib (and numpy); exits 3 with a message if missing.
"""
import json
import os
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # pragma: no cover - environment check
    sys.stderr.write(
        f"report_figures.py: {e}: install Debian's python3-matplotlib and python3-numpy "
        "(scripts/install-deps.sh) and run with /usr/bin/python3\n")
    sys.exit(3)

plt.rcParams.update({"figure.figsize": (6.4, 4.2), "figure.dpi": 110, "font.size": 10,
                     "axes.grid": True, "grid.alpha": 0.3, "legend.fontsize": 8})


def arr(v):
    return np.array([np.nan if x is None else x for x in v], dtype=float) if v is not None else None


def col(s, name):
    c = s.get("columns", {})
    return arr(c[name]) if name in c else None


def errorbar(ax, x, y, yerr, label, **kw):
    if yerr is not None and np.any(np.isfinite(yerr)):
        ax.errorbar(x, y, yerr=np.where(np.isfinite(yerr), yerr, 0), fmt="o", ms=4, capsize=2,
                    label=label, **kw)
    else:
        ax.plot(x, y, "o", ms=4, label=label, **kw)


def save(fig, outdir, name, written):
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, name + ".png"))
    plt.close(fig)
    written.append(name)


def fig_convection(d, outdir, written):
    sw = [s for s in d.get("sweeps", []) if "C_mean" in s.get("columns", {}) and "omega" in s["columns"]]
    if sw:
        fig, ax = plt.subplots()
        wmin = min(np.nanmin(col(s, "omega")) for s in sw)
        wmax = max(np.nanmax(col(s, "omega")) for s in sw)
        w = np.linspace(wmin, wmax, 100)
        # one A omega line per drive amplitude among the sweeps (a sweep with an amplitude axis
        # has a branch per A; its rows carry their A), the report's drive.A where they carry none
        amps = []
        for s in sw:
            a = col(s, "amplitude")
            a = a[np.isfinite(a)] if a is not None else []
            amps.append(float(a[0]) if len(a) else d["drive"]["A"])
        for k, a in enumerate(sorted(set(amps))):
            ax.plot(w, a * w, color="0.6", lw=4, alpha=0.6 - 0.2 * (k % 2),
                    label=r"$A\omega$" + (f" (A = {a:g})" if len(set(amps)) > 1 else ""))
        for i, s in enumerate(sw):
            c = f"C{i}"
            errorbar(ax, col(s, "omega"), col(s, "C_mean"), col(s, "C_err"),
                     s["label"] + r": $C$ of $\langle v_z\rangle_t$", color=c)
            if col(s, "C_t_mean") is not None:
                ax.errorbar(col(s, "omega"), col(s, "C_t_mean"),
                            yerr=np.nan_to_num(col(s, "C_t_err")) if col(s, "C_t_err") is not None else None,
                            fmt="s", mfc="none", ms=5, capsize=2, color=c,
                            label=s["label"] + r": $\langle C(t)\rangle_t$, short-time fields")
            if s.get("omega_c") is not None:
                ax.axvline(s["omega_c"], color=c, ls="--", lw=1)
        ax.set_xlabel(r"$\omega$")
        ax.set_ylabel(r"$\langle C\rangle_t$")
        ax.legend()
        save(fig, outdir, "C_omega", written)
    sw = [s for s in d.get("sweeps", []) if "C_star" in s.get("columns", {}) and "eps" in s["columns"]]
    if sw:
        fig, ax = plt.subplots()
        for i, s in enumerate(sw):
            errorbar(ax, col(s, "eps"), col(s, "C_star"), col(s, "C_star_err"), s["label"] + ": field",
                     color=f"C{i}")
            if col(s, "C_t_star") is not None:
                ax.plot(col(s, "eps"), col(s, "C_t_star"), "s", mfc="none", ms=5, color=f"C{i}",
                        label=s["label"] + r": $\langle C(t)\rangle_t/A\omega$")
        ax.axvline(0, color="k", lw=0.8)
        ax.axhline(1, color="0.6", lw=2, alpha=0.6)
        ax.set_xlabel(r"$\varepsilon$")
        ax.set_ylabel(r"$C^* = \langle C\rangle_t / A\omega$")
        ax.legend()
        save(fig, outdir, "C_star", written)


def fig_tau(d, outdir, written):
    taus = [t for t in d.get("tau_fits", []) if t.get("eps")]
    if not taus:
        return
    fig, ax = plt.subplots()
    for i, t in enumerate(taus):
        e = np.abs(arr(t["eps"]))
        errorbar(ax, e, arr(t["y"]), arr(t["y_err"]), t["label"], color=f"C{i}")
        if "curve_abs_eps" in t:
            ax.plot(t["curve_abs_eps"], t["curve_y"], "--", color=f"C{i}",
                    label=rf"fit: $\xi = {t['xi']:.3f} \pm {t['xi_err']:.3f}$")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$|\varepsilon|$ ($\varepsilon < 0$)")
    ax.set_ylabel(r"$\omega\tau_v$" if taus[0]["y_name"] == "omega tau_v" else r"$\tau_v$")
    ax.set_title(rf"paper: $\xi = {d['paper']['xi']}$", fontsize=9)
    ax.legend()
    save(fig, outdir, "tau_v", written)


def fig_structure(d, outdir, written):
    curves = d.get("structure", [])
    if curves:
        fig, ax = plt.subplots()
        for c in curves:
            ax.plot(arr(c["k"]), arr(c["S"]), label=c["label"])
        ax.set_xlabel(r"$k = 1/\lambda$")
        ax.set_ylabel(r"$S(k)$")
        ax.legend()
        save(fig, outdir, "S_k", written)
    for name, ylabel in (("k_c", r"$k_c$"), ("S_m", r"$S_m = \max_k S(k)$")):
        sw = [s for s in d.get("sweeps", []) if name in s.get("columns", {}) and "eps" in s["columns"]]
        if not sw:
            continue
        fig, ax = plt.subplots()
        for i, s in enumerate(sw):
            errorbar(ax, col(s, "eps"), col(s, name), col(s, name + "_err"), s["label"], color=f"C{i}")
        ax.axvline(0, color="k", lw=0.8)
        ax.set_xlabel(r"$\varepsilon$")
        ax.set_ylabel(ylabel)
        ax.legend()
        save(fig, outdir, name, written)


def fig_amplitude(d, outdir, written):
    fits = [f for f in d.get("amplitude_fits", []) if "x" in f]
    fig, ax = plt.subplots()
    in_eps = all(f["x_name"] == "eps" for f in fits)
    if not fits:
        ax.set_title("the paper's models only (no input data)", fontsize=9)
    for i, f in enumerate(fits):
        c = f"C{i}"
        errorbar(ax, arr(f["x"]), arr(f["A"]), arr(f["A_err"]) if f["A_err"] else None, f["label"], color=c)
        res = f["result"]
        for model, ls, p, sym in (("cubic", ":", "eta", r"\eta"), ("quintic", "--", "sigma", r"\sigma")):
            if model in f["curves"]:
                ax.plot(f["curves"]["x"], f["curves"][model], ls, color=c,
                        label=f"{model} fit: ${sym} = {res[model][p]:.2e}$")
    if in_eps:
        pc = d["paper_curves"]
        ax.plot(pc["eps"], pc["cubic"], color="0.5", ls=":", lw=1,
                label=rf"paper cubic $\eta = {d['paper']['eta']:.0e}$")
        ax.fill_between(pc["eps"], pc["quintic_lo"], pc["quintic_hi"], color="0.5", alpha=0.2,
                        label=rf"paper quintic $\sigma = {d['paper']['sigma_lo']:.0e}$..{d['paper']['sigma_hi']:.0e}")
        ax.axvline(0, color="k", lw=0.8)
        ax.set_xlabel(r"$\varepsilon$")
    else:
        ax.set_xlabel(r"$\omega$")
    ax.set_ylabel(r"$\langle A_c\rangle_t$")
    ax.legend()
    save(fig, outdir, "A_c", written)


def hist_mean(e, p):
    w = np.diff(e)
    mass = np.nansum(p * w)
    return np.nansum(0.5 * (e[1:] + e[:-1]) * p * w) / mass if mass > 0 else np.nan


def fig_ps(d, outdir, written):
    ps = d.get("ps", {})
    hists, curves = ps.get("histograms", []), ps.get("curves", [])
    if not hists and not curves:
        return
    parts = [h for h in hists if h["source"] == "particles"]
    shs = [h for h in hists if h["source"] == "sh"]
    others = [h for h in hists if h["source"] != "particles" and not h.get("paired_with")]
    paired = {h.get("file") for h in hists if h.get("paired_with")}
    loose = [c for c in curves if "input" not in c and c.get("file") not in paired]
    mles = {m.get("input"): m for m in ps.get("mle", [])}
    dist = {r.get("input"): r for r in ps.get("distances", [])}
    # One panel per particle point, in units of the particles' own mean A_c: the histogram, the
    # exact P_s at its cubic and quintic MLE (the preferred one thick), the Langevin ensemble run
    # at the preferred MLE (read as a = s r), and each Swift-Hohenberg run in units of its own
    # mean (shape only). A last panel holds the continuum runs as they are, with their own P_s.
    n = len(parts) + (1 if (others or loose) else 0)
    ncol = min(3, max(n, 1))
    nrow = (n + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.3 * nrow), squeeze=False)
    flat = axes.ravel()
    for ax in flat[n:]:
        ax.set_visible(False)
    for i, h in enumerate(parts):
        ax = flat[i]
        e, p = arr(h["edges"]), arr(h["density"])
        m = hist_mean(e, p)
        if not (np.isfinite(m) and m > 0):
            continue
        ax.stairs(p * m, e / m, color="C0", lw=1.6, label="particles A_c(t)")
        spec = h.get("input", "")
        mle = mles.get(spec, {})
        res = mle.get("result", {})
        fitted = [m for m in ("cubic", "quintic") if m in res]
        pref = res.get("preferred") or (fitted[0] if len(fitted) == 1 else "")
        for c in curves:
            if c.get("input") != spec:
                continue
            r, q = arr(c["r"]), arr(c["p"])
            mod = c.get("model", "")
            ax.plot(r / m, q * m, "--", color="C1" if mod == "cubic" else "C3", lw=2.0 if mod == pref else 1.0,
                    label=f"exact P_s, {mod} MLE" + (" (preferred)" if mod == pref else ""))
        for L in hists:
            if L.get("paired_with") == spec:
                sc = L["scale"]
                le, lp = arr(L["edges"]) * sc, arr(L["density"]) / sc
                ax.stairs(lp * m, le / m, color="C2", lw=1.2, label=f"Langevin at the {L.get('model', '')} MLE")
        for j, S in enumerate(shs):
            se, sp = arr(S["edges"]), arr(S["density"])
            ms = hist_mean(se, sp)
            if np.isfinite(ms) and ms > 0:
                ax.stairs(sp * ms, se / ms, color=["0.45", "0.7"][j % 2], lw=1.0, ls=":",
                          label=f"SH {S.get('file', S['label']).split('/')[-1]} (own mean)")
        eps = mle.get("eps_point")
        # the point's own name: a run directory's files share their base name (RUN.analysis.h5)
        parts_ = spec.split(":")[0].split("/")
        name = "/".join(parts_[-2:]) if parts_[-1].startswith("RUN.") and len(parts_) > 1 else parts_[-1]
        title = name + (f", eps = {eps:+.3f}" if isinstance(eps, (int, float)) else "")
        r = dist.get(spec, {})
        if isinstance(r.get("noise_floor"), (int, float)):
            lo = r.get("noise_floor_all")
            title += f"\nL1 floor {lo:.2f}-{r['noise_floor']:.2f}" if isinstance(lo, (int, float)) else \
                f"\nL1 floor {r['noise_floor']:.2f}"
            for k, lab in (("exact_cubic", "cubic"), ("exact_quintic", "quintic"), ("langevin_L1", "Langevin")):
                if isinstance(r.get(k), (int, float)):
                    title += f", {lab} {r[k]:.2f}"
        if not fitted:
            title += "\n(no interior maximum: no MLE)"
        ax.set_title(title, fontsize=8)
        ax.set_xlim(0, 3.0)
        ax.set_xlabel(r"$|a| / \langle A_c \rangle$")
        ax.set_ylabel(r"$\langle A_c \rangle\, P_s$")
        if i == 0:
            ax.legend(fontsize=6)
    if others or loose:
        ax = flat[len(parts)]
        for j, h in enumerate(others):
            ax.stairs(arr(h["density"]), arr(h["edges"]), color=f"C{(j + 4) % 10}", lw=1.4, label=h["label"])
        for j, c in enumerate(loose):
            ax.plot(arr(c["r"]), arr(c["p"]), "--", lw=1, color=f"C{(j + 4) % 10}", label=c["label"])
        xmax = 0.0
        for h in others:
            e, p = arr(h["edges"]), arr(h["density"])
            if np.any(p > 0):
                xmax = max(xmax, e[1:][p > 1e-3 * np.nanmax(p)].max())
        for c in loose:
            r, q = arr(c["r"]), arr(c["p"])
            if np.any(q > 0):
                xmax = max(xmax, r[q > 1e-3 * np.nanmax(q)].max())
        if xmax > 0:
            ax.set_xlim(0, 1.05 * xmax)
        ax.set_xlabel(r"$|a|$")
        ax.set_ylabel(r"$P_s(|a|)$")
        ax.set_title("exact P_s at the paper's parameters (no input data)" if ps.get("theory_only")
                     else "continuum runs as they are, with their own P_s", fontsize=8)
        ax.legend(fontsize=6)
    save(fig, outdir, "P_s", written)


def main():
    if len(sys.argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    with open(sys.argv[1]) as f:
        d = json.load(f)
    outdir = sys.argv[2]
    os.makedirs(outdir, exist_ok=True)
    written = []
    for fn in (fig_convection, fig_tau, fig_structure, fig_amplitude, fig_ps):
        fn(d, outdir, written)
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import report_figures_particles

    for fn in report_figures_particles.ALL:
        fn(d, lambda fig, name: save(fig, outdir, name, written))
    print("\n".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
