#!/usr/bin/python3
"""Work-precision diagram of the Langevin schemes (issue 6) from the Google Benchmark JSON
written by bench/langevin_work_precision.cpp:
  langevin_work_precision.json -> langevin_work_precision.csv, langevin_survival.csv,
                                  langevin_work_precision.png
Run: /usr/bin/python3 bench/results/langevin_plot.py   (from the repository root)"""
import csv
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
data = json.load(open(os.path.join(here, "langevin_work_precision.json")))
benchmarks = [b for b in data["benchmarks"] if b["name"].startswith("BM_WorkPrecision")]
surv_file = os.path.join(here, "langevin_survival.json")  # the BM_Survival rerun, if any
if os.path.exists(surv_file):
    benchmarks += json.load(open(surv_file))["benchmarks"]
else:
    benchmarks += [b for b in data["benchmarks"] if b["name"].startswith("BM_Survival")]
# Schemes added later, run alone with --benchmark_filter (both kinds of benchmark).
extra = os.path.join(here, "langevin_work_precision_sra1.json")
if os.path.exists(extra):
    benchmarks += json.load(open(extra))["benchmarks"]
wp, surv = [], []
for b in benchmarks:
    if b["name"].startswith("BM_WorkPrecision"):
        wp.append(dict(scheme=b["label"], dt=b["dt"], l1=b["l1"], l1_floor=b["l1_floor"],
                       wall_s=b["wall_s"], cpu_s=b["cpu_time"], diverged=int(b["diverged"]),
                       abs2_rel_err=b["abs2_rel_err"], steps_per_s=b["steps_per_s"]))
    elif b["name"].startswith("BM_Survival"):
        surv.append(dict(scheme=b["label"], eps=round(b["eps"], 4),
                         largest_dt_survived=b["largest_dt_survived"],
                         first_dt_diverged=b["first_dt_diverged"]))

with open(os.path.join(here, "langevin_work_precision.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(wp[0].keys()))
    w.writeheader()
    w.writerows(wp)
if surv:
    with open(os.path.join(here, "langevin_survival.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(surv[0].keys()))
        w.writeheader()
        w.writerows(surv)

# dt at which L1 crosses 0.01, interpolated log-log between the grid points around it.
cross = {}
for s in ["em", "tamed", "heun", "split", "sra1"]:
    pts = sorted((p["dt"], p["l1"]) for p in wp if p["scheme"] == s and not math.isnan(p["l1"]))
    for (d0, l0), (d1, l1) in zip(pts, pts[1:]):
        if l0 < 0.01 <= l1:
            t = (math.log(0.01) - math.log(l0)) / (math.log(l1) - math.log(l0))
            cross[s] = math.exp(math.log(d0) + t * (math.log(d1) - math.log(d0)))
            break
with open(os.path.join(here, "langevin_l1_crossing.csv"), "w") as f:
    f.write("scheme,dt_at_l1_0.01,ratio_to_em\n")
    for s, d in cross.items():
        f.write("%s,%.4g,%.3g\n" % (s, d, d / cross["em"] if "em" in cross else float("nan")))
print("dt where L1 = 0.01:", {k: round(v, 3) for k, v in cross.items()})

ctx = data.get("context", {})
fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
style = {"em": "o-", "heun": "s-", "tamed": "^-", "split": "D-", "sra1": "v-"}
for s in ["em", "tamed", "heun", "split", "sra1"]:
    pts = [p for p in wp if p["scheme"] == s and not p["diverged"] and not math.isnan(p["l1"])]
    if not pts:
        continue
    ax[0].loglog([p["cpu_s"] for p in pts], [p["l1"] for p in pts], style[s], label=s)
    ax[1].loglog([p["dt"] for p in pts], [p["l1"] for p in pts], style[s], label=s)
floor = max(p["l1_floor"] for p in wp)
for a in ax:
    a.axhline(0.01, color="k", ls="--", lw=0.8)
    a.axhline(floor, color="gray", ls=":", lw=0.8)
    a.set_ylabel("L1 distance of the |a| histogram from exact $P_s$")
    a.legend()
ax[0].set_xlabel("CPU time per run [s] (2e6 samples, one core)")
ax[1].set_xlabel("dt")
ax[0].set_title("work-precision, quintic, eps = 0.02, sigma = 1e-3")
ax[1].set_title("accuracy vs dt (dashed: 0.01; dotted: noise floor)")
fig.text(0.01, 0.01, "machine: %s, %s CPUs (shared with other builds)" % (
    ctx.get("host_name", "?"), ctx.get("num_cpus", "?")), fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(here, "langevin_work_precision.png"), dpi=130)
print("wrote langevin_work_precision.{csv,png}, langevin_survival.csv, langevin_l1_crossing.csv")
