#!/usr/bin/env bash
# leidenfrost fit: recovers a known sigma and omega_c from a synthetic sweep made here by
# an independent computation (numpy roots of u^3 - eps u - sigma/2 = 0, paper eq. a_max5
# in its root form), prefers the true model, writes the JSON the issue specifies; samples
# drawn here from P_s give (eps, D); every bad input exits 2 with a message.
set -euo pipefail
LF="$1"; SRC="$2"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
PY=/usr/bin/python3
fail() { echo "FAIL: $*" >&2; exit 1; }

$PY - "$T" <<'PYEOF'
import sys, numpy as np
T = sys.argv[1]
rng = np.random.default_rng(3)
sigma, wc = 8e-4, 33.4
def quintic_mode(eps, D):
    r = np.roots([1.0, 0.0, -eps, -D / 2])          # u^3 - eps u - D/2 = 0
    u = max(x.real for x in r if abs(x.imag) < 1e-12 and x.real > 0)
    return np.sqrt(u)
with open(f"{T}/sweep.csv", "w") as f:
    f.write("# synthetic quintic sweep\nomega,eps,boundary,A_c_mean,A_c_err,C_mean\n")
    for w in np.linspace(30, 38, 21):
        a = quintic_mode((w - wc) / wc, sigma)
        f.write(f"{w:.10g},{(w-wc)/wc:.12g},ebc,{a*(1+0.02*rng.standard_normal()):.12g},{0.02*a:.12g},1\n")
# The same sweep as an HDF5 summary (datasets by column name), twice over: boundary as
# variable-length strings (h5py's default) and as fixed-length ones, the second copy with
# a 5% larger sigma so that selecting the wrong rows would show.
import h5py
ws = np.linspace(30, 38, 21)
for name, dt in (("summary_vlen.h5", h5py.string_dtype()), ("summary_fixed.h5", "S3")):
    with h5py.File(f"{T}/{name}", "w") as h:
        A = [quintic_mode((w - wc) / wc, s) for s in (sigma, 1.05 * sigma) for w in ws]
        h["omega"] = np.concatenate([ws, ws]); h["eps"] = (h["omega"][()] - wc) / wc
        h["A_c_mean"] = np.array(A); h["A_c_err"] = 0.02 * np.array(A)
        h["boundary"] = np.array(["ebc"] * 21 + ["pbc"] * 21, dtype=dt)
# Samples of |a| from the exact cubic P_s (inverse CDF on a fine grid).
eps, eta = 0.02, 1e-3
r = np.linspace(0, 1.0, 200001)
logp = np.log(np.maximum(r, 1e-300)) + (2 / eta) * (eps * r**2 / 2 - r**4 / 4)
p = np.exp(logp - logp.max()); c = np.cumsum(p); c /= c[-1]
s = np.interp(rng.random(4000), c, r)
np.savetxt(f"{T}/samples.csv", s, header="a_abs", comments="")
import h5py
phi = rng.uniform(-np.pi, np.pi, s.size)
with h5py.File(f"{T}/series.h5", "w") as h:              # a complex series, as the SH solver writes it
    h["a_re"] = s * np.cos(phi); h["a_im"] = s * np.sin(phi)
PYEOF

# 1. quintic truth, omega_c fitted: both models, JSON keys, recovery, preferred model.
"$LF" fit --model both --data "$T/sweep.csv" --free-omega-c --json --bootstrap 100 > "$T/out.json" \
  || fail "fit exited $?"
$PY - "$T/out.json" <<'PYEOF' || fail "fit JSON"
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["eta", "eta_err", "chi2", "dof", "aic", "bic"]: assert k in j["cubic"], k
for k in ["sigma", "sigma_err", "chi2", "dof", "aic", "bic"]: assert k in j["quintic"], k
assert j["preferred"] == "quintic", j["preferred"]
q = j["quintic"]
assert abs(q["sigma"] - 8e-4) < min(3 * q["sigma_err"], 0.05 * 8e-4), q
assert abs(j["omega_c"] - 33.4) < min(3 * j["omega_c_err"], 0.05 * 33.4), j
assert q["dof"] == 19, q
assert 0.5 < q["sigma_err_bootstrap"] / q["sigma_err"] < 2, q
PYEOF

# 2. one model only: one object; eps column with the given omega_c is not needed.
"$LF" fit --model cubic --data "$T/sweep.csv" --json --bootstrap 0 > "$T/one.json" || fail "cubic fit"
$PY -c "import json,sys; j=json.load(open('$T/one.json')); assert 'cubic' in j and 'quintic' not in j and 'omega_c' not in j, j" \
  || fail "one-model JSON"
"$LF" fit --model quintic --data "$T/sweep.csv" --omega-c 33.4 --boundary ebc --out "$T/f.json" > /dev/null \
  || fail "given omega_c"
test -s "$T/f.json" || fail "--out file"
# the given omega_c is used: another one moves sigma (eps = (omega - omega_c) / omega_c)
"$LF" fit --model quintic --data "$T/sweep.csv" --omega-c 32.0 --boundary ebc --out "$T/f2.json" > /dev/null \
  || fail "given omega_c (2)"
$PY - "$T/f.json" "$T/f2.json" <<'PYEOF' || fail "--omega-c has no effect on the fit"
import json, sys
a, b = (json.load(open(p))["quintic"] for p in sys.argv[1:3])
assert abs(a["sigma"] - b["sigma"]) > 3 * max(a["sigma_err"], b["sigma_err"]), (a["sigma"], b["sigma"])
PYEOF

# 2b. HDF5 sweep summaries, one boundary selected (noiseless data: sigma exact).
for f in summary_vlen summary_fixed; do
  "$LF" fit --model quintic --data "$T/$f.h5" --boundary pbc --json --bootstrap 0 > "$T/h5.json" \
    || fail "HDF5 summary $f"
  $PY -c "import json; q=json.load(open('$T/h5.json'))['quintic']; assert abs(q['sigma']-8.4e-4) < 1e-9, q" \
    || fail "HDF5 summary $f: wrong rows"
done

# 3. maximum likelihood on samples.
"$LF" fit --model cubic --samples "$T/samples.csv" --json > "$T/mle.json" || fail "mle exited $?"
$PY - "$T/mle.json" <<'PYEOF' || fail "mle JSON"
import json, sys
c = json.load(open(sys.argv[1]))["cubic"]
assert abs(c["eps"] - 0.02) < 3 * c["eps_err"], c
assert abs(c["eta"] - 1e-3) < 3 * c["eta_err"], c
PYEOF

# 3b. the modulus of a complex series in HDF5, with --skip and --thin.
"$LF" fit --model cubic --samples "$T/series.h5:a_re,a_im" --skip 10 --thin 2 --json > "$T/mle2.json" \
  || fail "mle on a_re,a_im exited $?"
$PY - "$T/mle2.json" <<'PYEOF' || fail "mle a_re,a_im JSON"
import json, sys
c = json.load(open(sys.argv[1]))["cubic"]
assert c["n"] == 1995, c["n"]
assert abs(c["eps"] - 0.02) < 3 * c["eps_err"] and abs(c["eta"] - 1e-3) < 3 * c["eta_err"], c
PYEOF

# 4. bad input: exit 2, a message, never a number.
expect2() {
  local what="$1"; shift
  set +e; "$LF" "$@" > "$T/stdout" 2> "$T/stderr"; local rc=$?; set -e
  [[ $rc -eq 2 ]] || fail "$what: exit $rc, expected 2"
  [[ -s "$T/stderr" ]] || fail "$what: no message"
  [[ ! -s "$T/stdout" ]] || fail "$what: printed something on stdout"
}
printf 'eps,B\n0.1,0.2\n0.2,0.3\n' > "$T/nocol.csv"
printf 'eps,A\n0.1,0.2\n0.2,-0.3\n0.3,0.4\n' > "$T/neg.csv"
printf 'eps,A\n0.1,0.2\n0.2,nan\n0.3,0.4\n' > "$T/nan.csv"
printf 'eps,A\n0.1,0.2\n0.2,0.3\n0.1,0.4\n' > "$T/dup.csv"
printf 'eps,A\n0.1,0.2\n' > "$T/one.csv"
printf 'omega,A\n30,0.2\n31,0.3\n32,0.4\n' > "$T/omega.csv"
expect2 "missing column" fit --data "$T/nocol.csv" --json
expect2 "negative amplitude" fit --data "$T/neg.csv" --json
expect2 "non-finite amplitude" fit --data "$T/nan.csv" --json
expect2 "duplicate eps" fit --data "$T/dup.csv" --json
expect2 "fewer points than parameters" fit --data "$T/one.csv" --model cubic --json
expect2 "omega without omega_c" fit --data "$T/omega.csv" --json
expect2 "no such file" fit --data "$T/absent.csv" --json
expect2 "data and samples" fit --data "$T/sweep.csv" --samples "$T/samples.csv" --json
expect2 "bad model" fit --data "$T/sweep.csv" --model sextic --json
expect2 "both omega_c options" fit --data "$T/sweep.csv" --omega-c 33 --free-omega-c --json
expect2 "missing dataset" fit --samples "$T/series.h5:nope" --json
expect2 "HDF5 samples without a dataset" fit --samples "$T/series.h5" --json
expect2 "HDF5 summary with two boundaries, none chosen" fit --data "$T/summary_vlen.h5" --json
expect2 "missing boundary" fit --data "$T/sweep.csv" --boundary dbc --json
grep -q "duplicate" <("$LF" fit --data "$T/dup.csv" 2>&1 || true) || fail "duplicate message"
echo "fit.sh: ok"
