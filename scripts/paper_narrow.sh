#!/usr/bin/env bash
# The paper's narrow-box quantities from leidenfrost's own particle runs (issue 16), for one
# x boundary (ebc or pbc):
#   1. the sweep configs/sweeps/paper_narrow_B.toml (resumes; finished points are skipped),
#   2. its summary and transition table copied to docs/validation/paper/narrow_B/,
#   3. the report's per-point data (A_c(t), S(k)) of the P_s points kept small in points/,
#   4. the fits of <A_c>(eps): the paper's convention (a = A_c) and a free scale (a = s A_c),
#   5. the continuum runs beside the particles: a Langevin ensemble at each point's own
#      maximum-likelihood parameters, and Swift-Hohenberg with one mode and in the particles' box.
# The comparison page is then
#   leidenfrost compare configs/reports/paper_narrow.toml --out out/paper/narrow/report
#
#   scripts/paper_narrow.sh [--no-sweep] ebc [RUNS_DIR] [BIN]
# --no-sweep: summarise RUNS_DIR/narrow_B as it stands (`granular sweep --summary-only`: the
# plan's points finished so far, e.g. with a sweep still running there).
# RUNS_DIR holds the run files (about 10 GB a boundary; default out/paper); the sweep costs
# about 2.6 core-hours a boundary on the project's 2-core VM (docs/validation/paper/).
set -euo pipefail
sweep_too=1
if [[ ${1:-} == --no-sweep ]]; then
  sweep_too=0
  shift
fi
b=${1:?usage: scripts/paper_narrow.sh [--no-sweep] ebc|pbc [RUNS_DIR] [BIN]}
runs=${2:-out/paper}
bin=${3:-build/bin/leidenfrost}
case $b in ebc | pbc) ;; *) echo "boundary must be ebc or pbc (is '$b')" >&2; exit 2 ;; esac
plan=configs/sweeps/paper_narrow_$b.toml
doc=docs/validation/paper/narrow_$b
sweep=$runs/narrow_$b
cont=$runs/narrow_continuum
mkdir -p "$doc/points" "$cont"

if [[ $sweep_too == 1 ]]; then
  echo "== sweep $plan -> $sweep"
  "$bin" granular sweep "$plan" --out "$sweep"
else
  # the summary of the plan's points finished so far (the rest are listed as missing)
  "$bin" granular sweep "$plan" --out "$sweep" --summary-only --quiet
fi
cp "$sweep/summary.csv" "$sweep/transition.csv" "$doc/"

echo "== the P_s points: A_c(t) and S(k), below, near and above threshold"
# The points the report shows (one seed each): the Leidenfrost branch (eps ~ -0.1), the
# threshold, and three above it; PBC's onset lies about 1.3 above EBC's.
case $b in
  ebc) points="30.5000 33.8500 35.0000 36.5000 38.0000 40.5000" ;;
  pbc) points="30.5000 35.0000 35.5000 36.5000 38.0000 40.5000" ;;
esac
for w in $points; do
  p=$sweep/${b}_w${w}_s0/RUN.analysis.h5
  if [[ -f $p ]]; then /usr/bin/python3 scripts/point_samples.py "$p" "$doc/points/${b}_w${w}.h5"; fi
done

echo "== fits of <A_c>(eps): the paper's convention and a free amplitude scale"
"$bin" fit --model both --data "$doc/summary.csv" --boundary "$b" --bootstrap 200 --seed 1 \
  --out "$doc/fit_paper.json" --quiet || echo "fit (paper's convention): no fit, see above"
"$bin" fit --model both --data "$doc/summary.csv" --boundary "$b" --free-scale --bootstrap 200 --seed 1 \
  --out "$doc/fit_free_scale.json" --quiet || echo "fit (free scale): no fit, see above"
# and with omega_c fitted too: does the preferred model depend on where omega_c is put?
"$bin" fit --model both --data "$doc/summary.csv" --boundary "$b" --free-omega-c --bootstrap 200 --seed 1 \
  --out "$doc/fit_free_omega_c.json" --quiet || echo "fit (free omega_c): no fit, see above"
"$bin" fit --model both --data "$doc/summary.csv" --boundary "$b" --free-scale --free-omega-c --bootstrap 200 \
  --seed 1 --out "$doc/fit_free_omega_c_free-scale.json" --quiet || echo "fit (free omega_c and scale): no fit"
for f in "$doc"/points/*.h5; do
  "$bin" fit --samples "$f:A_c" --model both --out "${f%.h5}.mle.json" --quiet || true
done

echo "== continuum beside the particles: a Langevin ensemble at each point's own MLE"
# The MLE's (eps', D') belong to the raw A_c; the ensemble runs them in units of the fit's own
# scale s (quintic eps'/s^4, sigma'/s^6; cubic eps'/s^2, eta'/s^4: the families are closed
# under r = s r'), with the model the likelihood prefers. Points without an MLE get none.
for mle in "$doc"/points/*.mle.json; do
  [[ -f $mle ]] || continue
  args=$(/usr/bin/python3 -c "
import json; j = json.load(open('$mle')); m = j.get('preferred')
if m in ('cubic', 'quintic') and m in j:
    q = j[m]; s = q['scale']
    if m == 'quintic': print(f\"--model quintic --eps {q['eps'] / s**4:.6g} --sigma {q['sigma'] / s**6:.6g}\")
    else: print(f\"--model cubic --eps {q['eps'] / s**2:.6g} --eta {q['eta'] / s**4:.6g}\")")
  [[ -n $args ]] || continue
  name=$(basename "${mle%.mle.json}")
  # shellcheck disable=SC2086
  "$bin" continuum amplitude $args --scheme split --dt 0.05 --time 4000 --realisations 2000 --seed 1 \
    --out "$cont/amplitude_$name.h5" --quiet
done
echo "== Swift-Hohenberg: one unstable mode, and the particles' box (L = l_x = 50, k_c = 2 pi / 50)"
# (the same for both boundaries: run again only when the scene is newer than the run)
for pair in sh_single_mode:sh sh_particle_box:sh_box; do
  cfg=configs/continuum/${pair%%:*}.toml out=$cont/${pair##*:}.h5
  if [[ ! -f $out || $cfg -nt $out ]]; then "$bin" continuum sh "$cfg" --out "$out" --quiet; fi
done
echo "done: $doc"
