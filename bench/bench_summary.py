#!/usr/bin/env python3
"""summary.md of one `make bench` directory (scripts/bench.sh): the machine, every Google
Benchmark figure, and the peers' same-session ratios (median and range over the runs).
usage: bench_summary.py DIR"""
import csv
import glob
import json
import os
import re
import statistics
import sys


def spread(xs):
    return f"{statistics.median(xs):.3g} ({min(xs):.3g}-{max(xs):.3g}, {len(xs)} runs)"


def main(d):
    print(f"# make bench: {os.path.basename(os.path.normpath(d))}\n")
    with open(os.path.join(d, "machine.txt")) as f:
        print("".join(f"    {line}" for line in f))
    ratios = {}
    for path in sorted(glob.glob(os.path.join(d, "lammps_narrow.*.txt"))):
        for line in open(path):
            m = re.match(r"ratio \(lammps / event-driven\), (.*): ([0-9.]+)x", line)
            if m:
                ratios.setdefault(m.group(1), []).append(float(m.group(2)))
    print("## Peers (same session, ours and theirs in turn)\n")
    if ratios:
        print("LAMMPS (granular Hookean DEM of the narrow scene, bench/peers/lammps_narrow.sh): wall time per "
              "simulated time unit, LAMMPS / ours:\n")
        print("| ours | LAMMPS / ours |\n|---|---|")
        for k, v in ratios.items():
            print(f"| {k} | {spread(v)} |")
        print()
    else:
        print("LAMMPS: not run (not installed).\n")
    xm = os.path.join(d, "sh_xmds2.csv")
    if os.path.exists(xm):
        rows = list(csv.DictReader(open(xm)))
        print("XMDS2 (stochastic Swift-Hohenberg, bench/peers/xmds2_sh.sh): time per step, XMDS2 / ours "
              "(wall, and CPU, which a shared machine disturbs less):\n")
        print("| N | pair | wall XMDS2 / ours | CPU XMDS2 / ours | deterministic error XMDS2, ours |")
        print("|---|---|---|---|---|")
        for r in rows:
            print(f"| {r['N']} | {r['pair']} | {float(r['speedup']):.3g} | {float(r['cpu_speedup']):.3g} "
                  f"| {float(r['xmds2_det_error']):.2g}, {float(r['ours_det_error']):.2g} |")
        print()
    else:
        print("XMDS2: not run (not installed).\n")
    print("## Google Benchmark programs\n")
    for path in sorted(glob.glob(os.path.join(d, "*.json"))):
        try:
            j = json.load(open(path))
        except (OSError, ValueError):
            continue
        if "benchmarks" not in j:
            continue
        print(f"### {os.path.basename(path)[:-5]}\n")
        print("| benchmark | real time | CPU time | counters |\n|---|---|---|---|")
        std = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
               "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit"}
        for b in j["benchmarks"]:
            counters = ", ".join(f"{k} = {v:.4g}" for k, v in b.items() if k not in std and isinstance(v, (int, float)))
            print(f"| {b['name']} | {b['real_time']:.4g} {b['time_unit']} | {b['cpu_time']:.4g} {b['time_unit']} "
                  f"| {counters} |")
        print()


if __name__ == "__main__":
    main(sys.argv[1])
