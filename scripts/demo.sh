#!/usr/bin/env bash
# make demo: the main job on built-in default scenes, small enough for a laptop.
set -euo pipefail
bin=${1:-build/bin/leidenfrost}
out=${2:-out/demo}
mkdir -p "$out"
echo "== exact stationary amplitude distributions (paper's sigma = 8e-4, eta = 1e-4)"
"$bin" continuum ps --model quintic --eps 0.02 --sigma 8e-4 --table "$out/ps_quintic.csv"
"$bin" continuum ps --model cubic --eps 0.02 --eta 1e-4 --table "$out/ps_cubic.csv"
echo "demo outputs are in $out"
