#!/usr/bin/env bash
# leidenfrost compare: from inputs made here (a synthetic sweep summary with a pitchfork-like
# <C>(omega), tau_v ~ |eps|^-0.6 / omega and <A_c> from the exact quintic mode with known
# sigma and omega_c; samples of |a| from the exact quintic P_s) and from the producers'
# own runs (a `continuum amplitude` ensemble, a `continuum sh` run, and a tiny particle
# sweep's analysis files at omega = 35 for S(k) and A_c(t)), the report is one
# self-contained page with every figure, the fits recover the truth, each continuum file's
# exact P_s is at the eps and D its run recorded, each particle point's eps refers to its own
# boundary's omega_c, absent inputs are named on the page, and a Python without matplotlib
# is a clear error.
set -euo pipefail
LF="$1"; SRC="$2"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
PY=/usr/bin/python3
fail() { echo "FAIL: $*" >&2; exit 1; }

$PY - "$T" <<'PYEOF'
import sys, numpy as np, h5py
T = sys.argv[1]
rng = np.random.default_rng(5)
sigma, wc, A = 8e-4, 33.4, 0.1
def qmode(eps, D):                       # root form of paper eq. a_max5: u^3 - eps u - D/2 = 0
    u = max(x.real for x in np.roots([1, 0, -eps, -D / 2]) if abs(x.imag) < 1e-12 and x.real > 0)
    return np.sqrt(u)
rows = []
for b, shift, wcb in (("ebc", 0.0, wc), ("pbc", 0.05, wc + 0.5)):
    for w in np.linspace(30, 38, 17):
        e = (w - wcb) / wcb
        C = A * w * (0.5 + 1.5 / (1 + np.exp(-(w - wcb) / 0.15)))        # pitchfork-like step through A w
        tau = 0.8 * abs(e) ** -0.6 / w if e < 0 else float("nan")
        a = qmode(e, sigma)
        rows.append((w, e, b, 1, C * (1 + 0.01 * rng.standard_normal()), 0.01 * C,
                     tau * (1 + 0.02 * rng.standard_normal()), 0.02 * tau,
                     0.02 + shift * 0.0, 0.001, 5 + 20 * max(e, 0), 0.5,
                     a * (1 + 0.02 * rng.standard_normal()), 0.02 * a, 12.5, 1e6))
with open(f"{T}/summary.csv", "w") as f:
    f.write("omega,eps,boundary,seed,C_mean,C_err,tau_v,tau_v_err,k_c,k_c_err,S_m,S_m_err,"
            "A_c_mean,A_c_err,wall_seconds,events\n")
    for r in rows:
        f.write(",".join(str(x) for x in r) + "\n")
# exact P_s on a grid, for histograms and samples (independent of the C++ library)
def ps(eps, D, m, r):
    lp = np.log(np.maximum(r, 1e-300)) + (2 / D) * (eps * r**2 / 2 - r**(2*m+2) / (2*m+2))
    p = np.exp(lp - lp.max()); return p / np.trapz(p, r)
r = np.linspace(0, 1.0, 100001)
p = ps(0.02, 1e-3, 2, r); c = np.cumsum(p); c /= c[-1]
edges = np.linspace(0, 0.6, 61)
dens = np.diff(np.interp(edges, r, c)) / np.diff(edges)
np.savetxt(f"{T}/samples.csv", np.interp(rng.random(3000), c, r), header="A_c", comments="")
PYEOF
# the producers' own outputs
"$LF" continuum amplitude "$SRC/configs/continuum/amplitude.toml" --set run.realisations=2000 --set run.time=100 \
  --out "$T/amplitude.h5" >/dev/null 2>&1 || fail "continuum amplitude exited $?"
"$LF" continuum sh "$SRC/configs/continuum/sh.toml" --set run.time=300 --set run.burn_in=50 \
  --set fft.planner=estimate --out "$T/sh.h5" >/dev/null 2>&1 || fail "continuum sh exited $?"
# one point of each boundary at omega = 35: each eps must refer to its own sweep's omega_c
"$LF" granular sweep "$SRC/configs/sweeps/tiny.toml" --out "$T/points" --set 'sweep.omega=[35.0]' \
  --set 'sweep.boundaries=["ebc", "pbc"]' >/dev/null 2>&1 || fail "granular sweep exited $?"
P="$T/points"
# their A_c(t) (a few hundred correlated samples of a 15-unit run) replaced by exact quintic
# samples, so that every fit converges: what is checked is where each point's eps comes from
$PY - "$T" <<'PYEOF'
import sys, numpy as np, h5py
T = sys.argv[1]
rng = np.random.default_rng(7)
r = np.linspace(0, 1.0, 100001)
lp = np.log(np.maximum(r, 1e-300)) + (2 / 1e-3) * (0.02 * r**2 / 2 - r**6 / 6)
c = np.cumsum(np.exp(lp - lp.max())); c /= c[-1]
for b in ("ebc", "pbc"):
    with h5py.File(f"{T}/points/{b}_w35.0000_s0/RUN.analysis.h5", "r+") as h:
        del h["A_c"]
        h["A_c"] = np.interp(rng.random(3000), c, r)
PYEOF

cat > "$T/report.toml" <<EOF2
[report]
title = "test report"
[inputs]
sweeps = ["$T/summary.csv"]
structure = ["$P/ebc_w35.0000_s0/RUN.analysis.h5"]
particle_samples = ["$T/samples.csv", "$P/ebc_w35.0000_s0/RUN.analysis.h5:A_c", "$P/pbc_w35.0000_s0/RUN.analysis.h5:A_c"]
amplitude = ["$T/amplitude.h5"]
sh = ["$T/sh.h5", "$T/absent_sh.h5"]
[fit]
model = "both"
bootstrap = 50
EOF2

"$LF" compare "$T/report.toml" --out "$T/out" --json > "$T/summary.json" || fail "compare exited $?"
H="$T/out/report.html"
test -s "$H" || fail "no report.html"
for f in C_omega C_star tau_v S_k k_c S_m A_c P_s; do
  grep -q "alt=\"$f\" src=\"data:image/png;base64," "$H" || fail "figure $f not embedded"
done
# self-contained: nothing fetched from elsewhere
! grep -Eiq '(src|href)="(https?:|//|file:)|<link|<script' "$H" || fail "external reference in the page"
grep -q "absent_sh.h5" "$H" || fail "the missing SH file is not named on the page"
$PY - "$T/out/report_data.json" "$T" <<'PYEOF' || fail "report data"
import csv, json, sys, h5py
d = json.load(open(sys.argv[1]))
T = sys.argv[2]
fits = {f["label"]: f for f in d["amplitude_fits"]}
assert len(fits) == 4, fits.keys()        # per boundary: the paper's convention and a free scale
for lab, f in fits.items():
    q = f["result"]["quintic"]
    assert f["result"]["preferred"] == "quintic", (lab, f["result"])
    assert abs(q["sigma"] - 8e-4) < min(3 * q["sigma_err"], 0.05 * 8e-4), (lab, q)
    # the data were made with a = A_c: a free scale must come out 1
    assert f["free_scale"] == ("scale" in q), (lab, q)
    if f["free_scale"]:
        assert abs(q["scale"] - 1) < max(3 * q["scale_err"], 0.02), (lab, q)
for t in d["tau_fits"]:
    assert abs(t["xi"] - 0.6) < max(3 * t["xi_err"], 0.03), t
wcs = {s["label"][-4:-1]: s["omega_c"] for s in d["sweeps"]}
assert abs(wcs["ebc"] - 33.4) < 1e-9 and abs(wcs["pbc"] - 33.9) < 1e-9, wcs
pts = {m["input"]: m for m in d["ps"]["mle"] if "RUN.analysis.h5" in m["input"]}
for b, w in (("ebc", 33.4), ("pbc", 33.9)):
    m = [v for k, v in pts.items() if f"/{b}_w35.0000_s0/" in k][0]
    assert abs(m["eps_point"] - (35.0 - w) / w) < 1e-9, (b, m.get("eps_point"))
# the SH run's a(t) is fitted, and each continuum histogram carries the eps and D its run
# recorded: the Langevin scene's (quintic, 0.02, 1e-3); SH's model.eps and its
# eta_amplitude = 3 eta' / (2 L) of the stored scene (eta' = 1e-3, L = 8 pi)
assert [m for m in d["ps"]["mle"] if m["input"] == f"{T}/sh.h5:a_re,a_im (last 90%)"], d["ps"]["mle"]
hist = {h["source"]: h for h in d["ps"]["histograms"] if h["source"] != "particles"}
assert (hist["langevin"]["model"], hist["langevin"]["eps"], hist["langevin"]["D"]) == ("quintic", 0.02, 1e-3), hist["langevin"]
import math
assert hist["sh"]["model"] == "cubic" and hist["sh"]["eps"] == 0.1, hist["sh"]
assert abs(hist["sh"]["D"] - 3e-3 / (2 * 8 * math.pi)) < 1e-12, hist["sh"]
with h5py.File(f"{T}/sh.h5", "r") as f:
    assert list(hist["sh"]["edges"]) == list(f["hist_edges"][...]) and list(hist["sh"]["density"]) == list(f["a_abs_pdf"][...])
mle = d["ps"]["mle"][0]["result"]["quintic"]
assert abs(mle["eps"] - 0.02) < 3 * mle["eps_err"] and abs(mle["sigma"] - 1e-3) < 3 * mle["sigma_err"], mle
srcs = sorted(h["source"] for h in d["ps"]["histograms"])
assert srcs == ["langevin", "particles", "particles", "particles", "sh"], srcs
kinds = [c["kind"] for c in d["costs"]]
assert len(kinds) == 3, kinds                                    # the absent SH file has no cost row
assert d["costs"][0]["wall_seconds"] == 12.5 * 34 and d["costs"][0]["work"] == 34e6, d["costs"][0]
# the fidelity table (its rule: tests/fitting/test_fidelity.cpp): the synthetic sweeps have
# no lx column, so they are compared with the narrow box (paper.box); EBC's omega_c is 33.4
# exactly, with half the 0.5 spacing as its error; the page states the rule
fid = list(csv.DictReader(open(f"{T}/out/fidelity.csv")))
row = [r for r in fid if r["quantity"] == "omega_c" and r["boundary"] == "ebc"][0]
assert (row["box"], float(row["paper"]), float(row["ours"]), float(row["ours_err"]), row["agrees"]) == \
    ("narrow", 33.4, 33.4, 0.25, "yes"), row
assert "paper.box" in row["note"], row
assert any(r["quantity"] == "omega_c(PBC) - omega_c(EBC)" for r in fid), fid
assert "within two combined errors" in open(f"{T}/out/report.html").read()
with h5py.File(f"{T}/sh.h5", "r") as f:
    sh_cost = [c for c in d["costs"] if c["input"] == f"{T}/sh.h5"][0]
    assert sh_cost["wall_seconds"] == f.attrs["wall_seconds"] and sh_cost["work"] == f.attrs["steps"], sh_cost
PYEOF

# No inputs: every section says so; the demo path works.
"$LF" compare --demo --out "$T/demo" > /dev/null || fail "demo exited $?"
grep -q "No input: no sweep summary with a C_mean column" "$T/demo/report.html" || fail "demo: no missing note"
grep -q 'alt="P_s"' "$T/demo/report.html" || fail "demo: no theory P_s figure"

# A Python without matplotlib: exit 1, a message naming matplotlib, no page.
set +e
"$LF" compare "$T/report.toml" --set report.python=/nonexistent/python3 --out "$T/nompl" 2> "$T/err"
rc=$?
set -e
[[ $rc -eq 1 ]] || fail "missing matplotlib: exit $rc"
grep -q matplotlib "$T/err" || fail "missing matplotlib: message"
[[ ! -e "$T/nompl/report.html" ]] || fail "missing matplotlib: a page was written"

# Bad report file: exit 2.
printf '[inputs]\nsweep = ["x"]\n' > "$T/bad.toml"
set +e; "$LF" compare "$T/bad.toml" --out "$T/bad" 2> /dev/null; rc=$?; set -e
[[ $rc -eq 2 ]] || fail "unknown key: exit $rc"
echo "compare.sh: ok"
