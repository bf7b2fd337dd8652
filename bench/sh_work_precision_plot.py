#!/usr/bin/python3
"""Work-precision diagram of the Swift-Hohenberg schemes from bench/results/sh_work_precision.csv
(written by build-sh/bin/sh_work_precision) and the largest stable dt (sh_stable_dt.csv).
Writes bench/results/sh_work_precision.png and prints the time each scheme needs for a relative
error of 1e-6 (log-log interpolation along its curve; for a scheme whose cheapest stable run is
already more accurate, that cheapest run) and the ETDRK4 / RK4 ratio.
usage: /usr/bin/python3 bench/sh_work_precision_plot.py [RESULTS_DIR]"""
import csv
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

d = sys.argv[1] if len(sys.argv) > 1 else "bench/results"
rows = list(csv.DictReader(open(f"{d}/sh_work_precision.csv")))
stab = list(csv.DictReader(open(f"{d}/sh_stable_dt.csv")))
Ns = sorted({int(r["N"]) for r in rows})
colors = {"etdrk4": "C0", "rk4": "C3", "etd1": "C2", "imex_euler": "C1"}
fig, axes = plt.subplots(1, len(Ns), figsize=(5 * len(Ns), 4.2), sharey=True)
target = 1e-6


def time_to(points, tol):
    """CPU time to reach error tol along (time, error) points sorted by dt descending."""
    pts = sorted(points, key=lambda p: p[0])  # by time
    if not pts:
        return None
    if pts[0][1] <= tol:
        return pts[0][0]  # the cheapest stable run already beats tol
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e0 > tol >= e1:
            f = (math.log(tol) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0)))
    return None


summary = []
for ax, N in zip(axes, Ns):
    series = defaultdict(list)
    for r in rows:
        if int(r["N"]) == N and r["stable"] == "1" and float(r["rel_error"]) > 0:
            series[r["scheme"]].append((float(r["cpu_s"]), float(r["rel_error"]), float(r["dt"])))
    for sch, pts in series.items():
        pts.sort(key=lambda p: p[0])
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", color=colors.get(sch), label=sch)
        t = time_to([(p[0], p[1]) for p in pts], target)
        summary.append((N, sch, t))
    ax.axhline(target, color="gray", lw=0.8, ls="--")
    lines = [f"{s['scheme']}: {float(s['largest_stable_dt']):.3g}" for s in stab if int(s["N"]) == N]
    ax.text(0.03, 0.03, "largest stable dt\n" + "\n".join(lines), transform=ax.transAxes,
            fontsize=8, va="bottom", bbox=dict(fc="white", ec="0.8"))
    ax.set_title(f"N = {N}, L = N pi/8")
    ax.set_xlabel("CPU time of the run to T = 10 [s]")
    ax.grid(True, which="both", lw=0.3)
axes[0].set_ylabel("relative L2 error vs CVODE (rtol 1e-12)")
axes[0].legend(loc="upper right")
fig.suptitle("Swift-Hohenberg eps = 0.1, k_c = 1, deterministic: work-precision (shared 2-core AMD EPYC)")
fig.tight_layout()
fig.savefig(f"{d}/sh_work_precision.png", dpi=120)
print(f"time to relative error {target:g} (CPU s):")
by = defaultdict(dict)
for N, sch, t in summary:
    by[N][sch] = t
    print(f"  N={N:5d} {sch:11s} {t if t is None else f'{t:.4g}'}")
for N in Ns:
    a, b = by[N].get("etdrk4"), by[N].get("rk4")
    if a and b:
        print(f"  N={N:5d} RK4 / ETDRK4 time ratio at 1e-6: {b / a:.1f}x (target >= 10x)")
