"""The report's figures drawn from the particles' own files (imported by report_figures.py):
fields (Fig. fig:2dfields), F_v (Fig. fig:CorrelationTime a), spacetime (Fig.
fig:SpatioTemporal), lambda_Sigma (Fig. fig:komega, inset) and convergence (speed against
accuracy of the particle sweeps, beside the continuum models' costs)."""
import numpy as np
import matplotlib.pyplot as plt
from matplotlib.colors import LogNorm


def _arr(v):
    return np.array([np.nan if x is None else x for x in v], dtype=float)


def fig_fields(d, save):
    fields = d.get("fields", [])
    if not fields:
        return
    ncol = len(fields)
    fig, axes = plt.subplots(3, ncol, figsize=(4.6 * ncol, 7.8), squeeze=False)
    for j, f in enumerate(fields):
        x, z = _arr(f["x"]), _arr(f["z"])
        shape = (len(z), len(x))
        n, T = _arr(f["n"]).reshape(shape), _arr(f["T"]).reshape(shape)
        vx, vz = _arr(f["vx"]).reshape(shape), _arr(f["vz"]).reshape(shape)
        occupied = n > 0.05 * np.nanmax(n)
        top = z[np.any(occupied, axis=1)].max() + 2 if occupied.any() else z.max()
        ext = [x[0] - 0.5 * (x[1] - x[0]), x[-1] + 0.5 * (x[1] - x[0]), z[0], z[-1]]
        title = rf"$\omega = {f['omega']:g}$, {f['boundary']}, $l_x = {f['lx']:g}$"
        Tm = np.where(occupied & (T > 0), T, np.nan)
        for i, (v, lab, cmap, norm) in enumerate(
                ((n, r"$\langle n\rangle_t$", "viridis", None),
                 (Tm, r"$\langle T\rangle_t$ (log)", "inferno",
                  LogNorm(np.nanmin(Tm), np.nanmax(Tm)) if np.isfinite(Tm).any() else None))):
            ax = axes[i][j]
            im = ax.imshow(v, origin="lower", extent=ext, aspect="auto", cmap=cmap, norm=norm)
            fig.colorbar(im, ax=ax, label=lab)
            ax.set_ylim(0, top)
            ax.set_title(title if i == 0 else "", fontsize=9)
            ax.grid(False)
        ax = axes[2][j]
        s = max(1, len(x) // 25)
        X, Z = np.meshgrid(x[::s], z[::2])
        U, W = vx[::2, ::s], vz[::2, ::s]
        mask = occupied[::2, ::s]
        speed = np.hypot(U, W)
        q = ax.quiver(X[mask], Z[mask], U[mask], W[mask], speed[mask], cmap="coolwarm")
        fig.colorbar(q, ax=ax, label=r"$|\langle \vec v\rangle_t|$")
        ax.set_ylim(0, top)
        ax.set_xlabel("x")
        for i in range(3):
            axes[i][j].set_ylabel("z")
    save(fig, "fields")


def fig_correlation(d, save):
    acf = d.get("autocorrelation", [])
    if not acf:
        return
    fig, ax = plt.subplots()
    for i, a in enumerate(sorted(acf, key=lambda a: a["omega"])):
        tau, F = _arr(a["tau"]), _arr(a["F_v"])
        keep = (tau > 0) & (F > 0)
        lab = rf"$\omega = {a['omega']:g}$ ({a['boundary']})"
        if a.get("tau_v"):
            lab += rf", $\tau_v = {a['tau_v']:.3g}$"
        ax.plot(tau[keep], F[keep], color=f"C{i}", label=lab)
    ax.set_yscale("log")
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel(r"$F_v(\tau)$")
    ax.legend()
    save(fig, "F_v")


def fig_spacetime(d, save):
    st = d.get("spacetime", [])
    if not st:
        return
    fig, axes = plt.subplots(len(st), 1, figsize=(7.5, 2.6 * len(st)), squeeze=False)
    for ax, s in zip(axes[:, 0], st):
        x, t = _arr(s["x"]), _arr(s["t"])
        n = _arr(s["n"]).reshape(len(t), len(x))
        im = ax.imshow(n.T, origin="lower", aspect="auto", cmap="RdBu_r",
                       extent=[t[0], t[-1], x[0] - 0.5, x[-1] + 0.5])
        fig.colorbar(im, ax=ax, label=r"$n(x,t)$")
        ax.set_ylabel("x")
        ax.set_title(rf"$l_x = {s['lx']:g}$, $\omega = {s['omega']:g}$, {s['boundary']}", fontsize=9)
        ax.grid(False)
    axes[-1, 0].set_xlabel("t")
    save(fig, "spacetime")


def fig_lambda_sigma(d, save):
    ls = d.get("lambda_sigma", [])
    if not ls:
        return
    fig, ax = plt.subplots()
    for i, e in enumerate(ls):
        S, L, Le = _arr(e["Sigma"]), _arr(e["lambda"]), _arr(e["lambda_err"])
        lab = f"{e['sweep']} [{e['branch']}]"
        if S.size:
            ax.errorbar(S, L, yerr=np.where(np.isfinite(Le), Le, 0), fmt="o", ms=4, capsize=2,
                        color=f"C{i}", label=lab)
        Se = _arr(e.get("Sigma_edge", []))
        if Se.size:  # no peak in S(k): no wavelength to draw; marked along the top
            ax.plot(Se, np.full(Se.size, 1.0), "o", mfc="none", color=f"C{i}",
                    transform=ax.get_xaxis_transform(), clip_on=False,
                    label=f"{lab}: S(k) without a peak (left out)")
        f = e.get("fit", {})
        if "b" in f and S.size:
            s = np.linspace(S.min(), S.max(), 20)
            ax.plot(s, f["a"] + f["b"] * s, "--", color=f"C{i}",
                    label=rf"$\lambda_c = {f['a']:.3g} + ({f['b']:.3g} \pm {f['b_err']:.2g})\,\Sigma$")
    ax.set_xlabel(r"$\Sigma = A^2\omega^2$")
    ax.set_ylabel(r"$\lambda_c = 1/k_c$ ($\varepsilon > 0$)")
    ax.legend()
    save(fig, "lambda_sigma")


def fig_convergence(d, save):
    conv = [c for c in d.get("convergence", []) if c.get("rungs")]
    if not conv:
        return
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for i, c in enumerate(conv):
        r = c["rungs"]
        wall = _arr([x["wall_seconds"] for x in r]) / 3600.0
        lab = f"{c['sweep']} [{c['branch']}]"
        A = _arr([x.get("A_ref_err") for x in r]) / _arr([x.get("A_ref") for x in r])
        axes[0].loglog(wall, A, "o-", color=f"C{i}", label=lab)
        # a fit whose error exceeds its value says nothing: left out (the table keeps it)
        se = _arr([x.get("sigma_err") for x in r]) / _arr([x.get("sigma") for x in r])
        axes[1].loglog(wall, np.where(se < 1, se, np.nan), "o-", color=f"C{i}", label=lab)
        we = _arr([x.get("omega_c_err") for x in r])
        axes[2].loglog(wall, np.where(we < 0.1 * _arr([x.get("omega_c") for x in r]), we, np.nan), "o-",
                       color=f"C{i}", label=lab)
        for ax in axes:
            for x, L in zip(wall, [x["L"] for x in r]):
                if np.isfinite(x) and i == 0:
                    ax.annotate(f"{L:.0f}", (x, ax.get_ylim()[0]), fontsize=6, color="0.4")
    # the continuum models' cost for the same question: one ensemble's or run's wall time
    for c in d.get("costs", []):
        if c.get("kind") in ("langevin", "sh") and c.get("wall_seconds"):
            for ax in axes:
                ax.axvline(c["wall_seconds"] / 3600.0, color="0.6", lw=0.6, ls=":")
    axes[0].set_ylabel(r"relative error of $\langle A_c\rangle$ near $\omega_c$")
    axes[1].set_ylabel(r"relative error of $\sigma$ (quintic, $\omega_c$ free)")
    axes[2].set_ylabel(r"error of $\omega_c$ (quintic fit)")
    for ax in axes:
        ax.set_xlabel("wall time of the whole sweep (core-hours)")
    axes[0].legend(fontsize=7)
    save(fig, "convergence")


ALL = (fig_fields, fig_correlation, fig_spacetime, fig_lambda_sigma, fig_convergence)
