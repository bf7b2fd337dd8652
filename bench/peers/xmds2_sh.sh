#!/usr/bin/env bash
# Side by side with XMDS2 (Debian's xmds2) on the same stochastic Swift-Hohenberg equation,
#   d_t w = eps w - w^3 - (d_xx + k_c^2)^2 w + sqrt(eta') zeta,  eps = 0.1, k_c = 1,
# L = N pi/8, same N, same dt, same initial data: XMDS2's RK4 in the interaction picture
# (RK4IP) against our ETDRK4, and XMDS2's semi-implicit scheme (SI, 3 iterations, IP
# operator) against our ETD1. Time per stochastic step over the stepping loop only (XMDS2:
# its <benchmark/> "Time elapsed", which excludes planning; ours: bench/sh_peer.cpp),
# median of REPS interleaved runs; accuracy: the deterministic (eta' = 0) relative L2
# error at T = 10 against the same CVODE reference, for both codes.
# Besides those wall-clock times, CPU time per step, which a shared machine disturbs far
# less (a process waiting for a core uses none): XMDS2's from the process CPU time of the
# same script at STEPS and at STEPS/4 steps (the difference over 3 STEPS/4 steps cancels
# start-up, planning and output), ours from sh_peer's CPU time of the stepping loop.
# usage: bash bench/peers/xmds2_sh.sh [BUILD_DIR (build-sh)] [RESULTS_DIR (bench/results)]
# needs: xmds2 (scripts/install-deps.sh --with-peers), BUILD_DIR/bin/sh_peer.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$SRC/build-sh}
OUT=${2:-$SRC/bench/results}
PEER=$BUILD/bin/sh_peer
PY=/usr/bin/python3
REPS=${REPS:-3}
DT=${DT:-0.05}
command -v xmds2 >/dev/null || { echo "xmds2 is not installed: apt-get install -y xmds2" >&2; exit 3; }
[[ -x $PEER ]] || { echo "missing $PEER: cmake --build $BUILD --target sh_peer" >&2; exit 3; }
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
mkdir -p "$OUT"
CSV=$OUT/sh_xmds2.csv
echo "N,dt,pair,xmds2_algo,ours,xmds2_us_per_step,ours_us_per_step,speedup,xmds2_det_error,ours_det_error,xmds2_cpu_us_per_step,ours_cpu_us_per_step,cpu_speedup" >"$CSV"

gen() {  # name algo extra N steps T etap
  local L
  L=$($PY -c "import math; print(repr($4*math.pi/8))")
  sed -e "s/@NAME@/$1/g" -e "s/@ALGO@/$2/g" -e "s/@EXTRA@/$3/g" -e "s/@N@/$4/g" -e "s/@L@/$L/g" \
      -e "s/@STEPS@/$5/g" -e "s/@T@/$6/g" -e "s/@ETAP@/$7/g" "$SRC/bench/peers/xmds2_sh.xmds.in" >"$W/$1.xmds"
  (cd "$W" && xmds2 "$1.xmds" >"$1.build.log" 2>&1) || { echo "xmds2 failed on $1:" >&2; tail "$W/$1.build.log" >&2; exit 1; }
}
xmds_time() {  # binary steps -> microseconds per step
  local s
  s=$(cd "$W" && "./$1" 2>&1 | sed -n 's/.*Time elapsed for simulation is: *\([0-9.e+-]*\) seconds.*/\1/p')
  $PY -c "print(1e6*$s/$2)"
}
xmds_cpu() {  # binary -> CPU seconds of the whole process
  (cd "$W" && $PY -c "import resource, subprocess, sys; subprocess.run(['./$1'], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True); r = resource.getrusage(resource.RUSAGE_CHILDREN); print(r.ru_utime + r.ru_stime)")
}
median() { $PY -c "import sys, statistics; print(statistics.median(map(float, sys.argv[1:])))" "$@"; }

echo "machine: $(lscpu | grep 'Model name' | sed 's/ *Model name: *//'), $(nproc) cores (shared)"
echo "xmds2: $(xmds2 --help 2>&1 | head -0; dpkg-query -W -f='${Version}' xmds2)"
for N in 512 2048; do
  STEPS=$(( N == 512 ? 40000 : 10000 ))
  TS=$($PY -c "print($STEPS*$DT)")
  DSTEPS=$($PY -c "print(round(10/$DT))")
  for pair in "RK4:rk4ip:etdrk4:" "SI:si:etd1:iterations=\"3\""; do
    IFS=: read -r ALGO tag OURS EXTRA <<<"$pair"
    gen "sto_${tag}_$N" "$ALGO" "$EXTRA" "$N" "$STEPS" "$TS" 1e-3
    gen "sho_${tag}_$N" "$ALGO" "$EXTRA" "$N" "$((STEPS / 4))" "$($PY -c "print($STEPS/4*$DT)")" 1e-3
    gen "det_${tag}_$N" "$ALGO" "$EXTRA" "$N" "$DSTEPS" 10 0.0
    xs=() os=() xc=() oc=()
    for ((r = 0; r < REPS; r++)); do
      xs+=("$(xmds_time "sto_${tag}_$N" "$STEPS")")
      line=$("$PEER" "$N" "$DT" "$TS" 1e-3 "$OURS")
      os+=("$(sed -n 's/.*us_per_step_wall=\([0-9.e+-]*\).*/\1/p' <<<"$line")")
      oc+=("$(sed -n 's/.*us_per_step_cpu=\([0-9.e+-]*\).*/\1/p' <<<"$line")")
      cl=$(xmds_cpu "sto_${tag}_$N")
      cs=$(xmds_cpu "sho_${tag}_$N")
      xc+=("$($PY -c "print(1e6*($cl - $cs)/($STEPS - $STEPS//4))")")
    done
    xm=$(median "${xs[@]}")
    om=$(median "${os[@]}")
    xcm=$(median "${xc[@]}")
    ocm=$(median "${oc[@]}")
    oe=$("$PEER" "$N" "$DT" 10 0 "$OURS" "$W/ref_$N.txt" | sed -n 's/.*det_rel_error=\([0-9.e+-]*\).*/\1/p')
    (cd "$W" && "./det_${tag}_$N" >/dev/null 2>&1)
    xe=$($PY - "$W/det_${tag}_$N.h5" "$W/ref_$N.txt" <<'PY'
import sys, h5py, numpy as np
w = h5py.File(sys.argv[1], "r")["1/wr"][:]
ref = np.loadtxt(sys.argv[2])
print(np.linalg.norm(w - ref) / np.linalg.norm(ref))
PY
)
    sp=$($PY -c "print(round($xm/$om, 2))")
    csp=$($PY -c "print(round($xcm/$ocm, 2))")
    printf "N=%-5s dt=%s  XMDS2 %-6s %8.2f us/step (det. error %.2e)   ours %-7s %8.2f us/step (det. error %.2e)   speed-up %sx   CPU: %.2f vs %.2f us/step, %sx\n" \
      "$N" "$DT" "$ALGO" "$xm" "$xe" "$OURS" "$om" "$oe" "$sp" "$xcm" "$ocm" "$csp"
    echo "$N,$DT,${OURS}_vs_$tag,$ALGO,$OURS,$xm,$om,$sp,$xe,$oe,$xcm,$ocm,$csp" >>"$CSV"
  done
done
echo "wrote $CSV"
