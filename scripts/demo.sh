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

step "continuum sh: stochastic Swift-Hohenberg, one unstable mode (configs/continuum/sh_single_mode.toml)"
"$bin" continuum sh configs/continuum/sh_single_mode.toml --out "$out/sh.h5" --quiet

step "continuum sh: the particles' geometry, L = l_x = 50, k_c = 2 pi / 50 (configs/continuum/sh_particle_box.toml)"
"$bin" continuum sh configs/continuum/sh_particle_box.toml --out "$out/sh_box.h5" --quiet

step "compare: the report (configs/reports/demo.toml)"
"$bin" compare configs/reports/demo.toml --out "$out/report"
echo
echo "report: $(cd "$out/report" && pwd)/report.html"
