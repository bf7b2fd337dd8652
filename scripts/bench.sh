#!/usr/bin/env bash
# make bench: every Google Benchmark program of bench/ (built with the project), then the
# peers that are installed (LAMMPS for the granular engine, XMDS2 for Swift-Hohenberg:
# scripts/install-deps.sh --with-peers), each side by side with ours in the same session,
# into one new directory OUT (default bench/results/runs/DATE): a JSON per program, the
# peers' outputs, machine.txt (machine, commit, load, command) and summary.md (every
# benchmark's time, and the peers' ratios with their spread). Speed compares only within one
# session (this machine wanders 30-40% over minutes): quote the ratios, not the rates.
#   scripts/bench.sh [BUILD_DIR] [OUT]     extra flags via BENCH_ARGS, e.g.
#   BENCH_ARGS=--benchmark_min_time=0.05 scripts/bench.sh build;  PEER_RUNS=3 (LAMMPS runs)
set -euo pipefail
build=${1:-build}
out=${2:-bench/results/runs/$(date -u +%Y%m%dT%H%M%SZ)}
peer_runs=${PEER_RUNS:-3}
mkdir -p "$out"
progs=()
for src in bench/*.cpp; do
  p=$build/bin/$(basename "${src%.cpp}")
  # Google Benchmark programs only, told by their source: bench/ also holds peers' drivers and
  # precision studies that take their own arguments (running one to ask would run its study)
  [[ -x $p ]] && grep -q '#include <benchmark/benchmark.h>' "$src" && progs+=("$p")
done
if [[ ${#progs[@]} -eq 0 ]]; then
  echo "bench: no benchmark programs in $build/bin (is libbenchmark-dev installed? scripts/install-deps.sh)" >&2
  exit 2
fi
{
  echo "date: $(date -u +%FT%TZ)"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet 2>/dev/null || echo ' (dirty)')"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //') x $(nproc)"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "command: scripts/bench.sh $build $out ${BENCH_ARGS:-}"
} >"$out/machine.txt"
for p in "${progs[@]}"; do
  n=$(basename "$p")
  echo "== $n"
  # shellcheck disable=SC2086
  "$p" --benchmark_out="$out/$n.json" --benchmark_out_format=json ${BENCH_ARGS:-}
done
# the peers, each run by its own script beside ours (bench/peers/)
if command -v lmp >/dev/null; then
  for r in $(seq "$peer_runs"); do
    echo "== LAMMPS, narrow scene, run $r of $peer_runs"
    bash bench/peers/lammps_narrow.sh "$build/bin/leidenfrost" | tee "$out/lammps_narrow.$r.txt"
  done
else
  echo "peer lammps: not installed (scripts/install-deps.sh --with-peers)" | tee -a "$out/machine.txt"
fi
if command -v xmds2 >/dev/null && [[ -x $build/bin/sh_peer ]]; then
  echo "== XMDS2, stochastic Swift-Hohenberg"
  bash bench/peers/xmds2_sh.sh "$build" "$out" | tee "$out/xmds2_sh.txt"
else
  echo "peer xmds2: not installed, or no $build/bin/sh_peer (scripts/install-deps.sh --with-peers)" |
    tee -a "$out/machine.txt"
fi
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$out/machine.txt"
/usr/bin/python3 bench/bench_summary.py "$out" >"$out/summary.md"
echo "figures: $out (summary.md; machine and command in machine.txt)"
