#!/usr/bin/env bash
# make bench: every Google Benchmark program of bench/ (built with the project), each writing
# its figures as JSON beside a note of the machine and the command, under OUT (default
# out/bench/DATE). Copy the figures worth keeping into bench/results/ with that note; speed
# compares only within one session, programs in alternation (this machine wanders 30-40%).
#   scripts/bench.sh [BUILD_DIR] [OUT]     extra flags via BENCH_ARGS, e.g.
#   BENCH_ARGS=--benchmark_min_time=0.05 scripts/bench.sh build
set -euo pipefail
build=${1:-build}
out=${2:-out/bench/$(date -u +%Y%m%dT%H%M%SZ)}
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
echo "figures: $out (machine and command in $out/machine.txt)"
