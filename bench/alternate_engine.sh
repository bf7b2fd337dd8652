#!/usr/bin/env bash
# Two builds of bench/granular_engine in alternation (old, new, old, new ...), N rounds, one
# JSON per run into $OUT; summarise with bench/alternate_summary.py $OUT.
#   OLD=path/granular_engine [NEW=build/bin/granular_engine] N=4 bash bench/alternate_engine.sh
OLD=${OLD:?the baseline granular_engine}
NEW=${NEW:-build/bin/granular_engine}
OUT=${OUT:-/tmp/bench_alternate}
N=${N:-4}
mkdir -p $OUT
cd "$(dirname "$0")/.."
for r in $(seq $N); do
  for which in old new; do
    b=$OLD; [[ $which == new ]] && b=$NEW
    $b --benchmark_filter='BM_(ElasticGas4000Phi03|NarrowEbcOmega33|WideEbcOmega33)' \
      --benchmark_min_time=${MINTIME:-3} --benchmark_format=json --benchmark_out=$OUT/$which.$r.json > /dev/null 2>&1
    echo "$(date +%T) round $r $which done (load $(cut -d' ' -f1 /proc/loadavg))"
  done
done
