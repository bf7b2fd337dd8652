# Medians and spreads of bench/alternate_engine.sh output: per binary, and new/old per round.
import json, glob, statistics as st, sys, re
d = sys.argv[1] if len(sys.argv) > 1 else "/tmp/bench18"
res = {}
for f in sorted(glob.glob(f"{d}/*.json")):
    which, r, _ = f.split("/")[-1].split(".")
    j = json.load(open(f))
    for b in j["benchmarks"]:
        name = b["name"].split("/")[0].replace("BM_", "")
        res.setdefault(name, {}).setdefault(which, {})[int(r)] = b["collisions_per_s"]
ctx = j["context"]
print(f"host {ctx.get('host_name')}, {ctx.get('num_cpus')} cpus, {ctx.get('mhz_per_cpu')} MHz")
print("| benchmark | old median (min-max) M coll/s | new median (min-max) | new/old per round: median (min-max) |")
print("|---|---|---|---|")
for name, w in res.items():
    o, n = w.get("old", {}), w.get("new", {})
    rounds = sorted(set(o) & set(n))
    ratios = [n[r] / o[r] for r in rounds]
    f = lambda v: f"{st.median(v)/1e6:.3f} ({min(v)/1e6:.3f}-{max(v)/1e6:.3f})"
    print(f"| {name} | {f(list(o.values()))} | {f(list(n.values()))} | {st.median(ratios):.3f} ({min(ratios):.3f}-{max(ratios):.3f}), {len(rounds)} rounds |")
