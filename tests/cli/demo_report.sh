#!/usr/bin/env bash
# make demo's report, as a newcomer first sees it: the whole demo (scripts/demo.sh) in a
# scratch directory, then the page is read. It fails on any "failed" or "No input" on the
# page, on a figure the page names but that was not drawn, and on a figure without data:
# <C>(omega) in both readings, C*, k_c, S_m and <A_c> from the sweep, an amplitude fit with
# chi2/dof, S(k) curves, the particles' P_s histograms beside an exact P_s, and omega tau_v.
set -euo pipefail
bin=$1
src=$2
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cd "$T"
ln -s "$src/configs" configs
ln -s "$src/scripts" scripts
bash scripts/demo.sh "$bin" out/demo >"$T/demo.log" 2>&1 || { tail -30 "$T/demo.log"; echo "FAIL: make demo's script"; exit 1; }
page=out/demo/report/report.html
if grep -qi "failed" "$page"; then echo "FAIL: the demo report says 'failed':"; grep -io ".\{80\}failed.\{80\}" "$page"; exit 1; fi
if grep -q "No input" "$page"; then echo "FAIL: the demo report lacks an input:"; grep -o "No input[^<]*" "$page"; exit 1; fi
/usr/bin/python3 - out/demo/report <<'PY'
import json, os, re, sys
import numpy as np
rep = sys.argv[1]
html = open(os.path.join(rep, "report.html")).read()
for src in re.findall(r'<img[^>]+src="([^"]+)"', html):
    if not src.startswith("data:"):
        assert os.path.exists(os.path.join(rep, src)), f"figure {src} named but not drawn"
d = json.load(open(os.path.join(rep, "report_data.json")))
def finite(v): return np.isfinite(np.array([np.nan if x is None else x for x in v], float)).sum()
sw = d["sweeps"]
assert sw, "no sweep"
for c in ("omega", "eps", "C_mean", "C_t_mean", "C_star", "k_c", "S_m", "A_c_mean"):
    assert finite(sw[0]["columns"].get(c, [])) >= 6, f"sweep column {c} has too few values"
fits = [f for f in d["amplitude_fits"] if "result" in f]
assert fits and all(m in fits[0]["result"] and np.isfinite(fits[0]["result"][m]["chi2_dof"]) for m in ("cubic", "quintic")), d["amplitude_fits"]
assert d["structure"] and all(finite(c["S"]) > 10 for c in d["structure"]), "no S(k) curve"
parts = [h for h in d["ps"]["histograms"] if h["source"] == "particles"]
assert len(parts) >= 3, "fewer than 3 particle P_s histograms"
assert any("MLE of particles" in c["label"] for c in d["ps"]["curves"]), "no exact P_s fitted to the particles"
assert {"sh", "langevin"} <= {h["source"] for h in d["ps"]["histograms"]}, "a continuum histogram is missing"
assert d["tau_fits"] and finite(d["tau_fits"][0]["y"]) >= 1, "no omega tau_v point"
print("demo report: every figure has data;", len(parts), "particle P_s histograms")
PY
