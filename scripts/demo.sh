#!/usr/bin/env bash
# make demo: every stage of the pipeline on small built-in scenes, ending with the report.
#   particles: one run on the built-in default scene (narrow box, EBC, omega = 33), its analysis,
#              an eight-point sweep across the transition at the drive that reproduces it (A = 0.2);
#   continuum: exact P_s, a Langevin ensemble of the quintic equation, stochastic
#              Swift-Hohenberg runs with one unstable mode and in the particles' box (L = 50);
#   report:    the comparison page, whose path is printed last.
set -euo pipefail
bin=${1:-build/bin/leidenfrost}
out=${2:-out/demo}
mkdir -p "$out"
step() { echo; echo "== $*"; }

step "granular run: the built-in default scene (narrow box, elastic walls, omega = 33), 40 time units"
"$bin" granular run --duration 40 --out "$out/run" --json >"$out/run.json"
"$bin" granular analyze "$out/run/RUN.h5" --json >"$out/analysis.json"
/usr/bin/python3 -c "import json,sys; j=json.load(open('$out/analysis.json')); print('C* = %.3g, k_c = %.3g, <A_c> = %.3g' % (j['C_star'], j['k_c'], j['A_c_mean']))"

step "granular sweep: narrow EBC across the transition, A = 0.2, omega = 28 ... 49 (configs/sweeps/demo.toml)"
"$bin" granular sweep configs/sweeps/demo.toml --out "$out/sweep" --quiet >/dev/null

step "continuum ps: exact stationary P_s at the paper's noise levels"
"$bin" continuum ps --model quintic --eps 0.02 --sigma 8e-4 --table "$out/ps_quintic.csv"
"$bin" continuum ps --model cubic --eps 0.02 --eta 1e-4 --table "$out/ps_cubic.csv"

step "continuum amplitude: 2000 realisations of the quintic equation (split scheme)"
"$bin" continuum amplitude --model quintic --eps 0.02 --sigma 8e-4 --scheme split --dt 0.05 \
  --time 2000 --realisations 2000 --seed 1 --out "$out/amplitude.h5" --quiet

step "fit --samples: the particles' A_c(t) at omega = 46, and a Langevin ensemble at the same parameters"
# The MLE's (eps', sigma') belong to the raw A_c; the Langevin ensemble runs them in units of
# the fit's own scale s (eps' / s^4, sigma' / s^6, the family being closed under r = s r'),
# and the report compares the shapes in units of each one's mean.
"$bin" fit --samples "$out/sweep/ebc_w46.0000_s0/RUN.analysis.h5:A_c" --model quintic --json >"$out/particles_mle.json"
read -r peps psigma < <(/usr/bin/python3 -c "
import json; q = json.load(open('$out/particles_mle.json'))['quintic']; s = q['scale']
print(f\"{q['eps'] / s**4:.6g} {q['sigma'] / s**6:.6g}\")")
echo "particles at omega = 46 (quintic MLE, in units of its scale): eps = $peps, sigma = $psigma"
"$bin" continuum amplitude --model quintic --eps "$peps" --sigma "$psigma" --scheme split --dt 0.05 \
  --time 4000 --realisations 2000 --seed 1 --out "$out/amplitude_particles.h5" --quiet

step "continuum sh: stochastic Swift-Hohenberg, one unstable mode (configs/continuum/sh_single_mode.toml)"
"$bin" continuum sh configs/continuum/sh_single_mode.toml --out "$out/sh.h5" --quiet

step "continuum sh: the particles' geometry, L = l_x = 50, k_c = 2 pi / 50 (configs/continuum/sh_particle_box.toml)"
"$bin" continuum sh configs/continuum/sh_particle_box.toml --out "$out/sh_box.h5" --quiet

step "compare: the report (configs/reports/demo.toml)"
"$bin" compare configs/reports/demo.toml --out "$out/report"
echo
echo "report: $(cd "$out/report" && pwd)/report.html"
