#!/usr/bin/env bash
# fuzz.sh FUZZ_BUILD_DIR PATH/TO/leidenfrost RUNS: each libFuzzer target for RUNS inputs on
# its seed corpus (grown in FUZZ_BUILD_DIR/corpus); crash inputs go to
# FUZZ_BUILD_DIR/fuzz-logs/crash-*; one summary line per target (executions, coverage).
set -uo pipefail
B=$1 LF=$2 RUNS=$3
SRC=$(cd "$(dirname "$0")/../.." && pwd)
L=$B/fuzz-logs
mkdir -p "$L"
[[ -d $B/corpus ]] || bash "$SRC/tests/fuzz/corpus.sh" "$B/corpus" "$SRC" "$LF"
# scratch files in memory where there is a tmpfs (each input is written, then opened)
[[ -z ${TMPDIR:-} && -d /dev/shm && -w /dev/shm ]] && export TMPDIR=/dev/shm
status=0
for t in scene fit_csv plans h5; do
  max_len=4096
  [[ $t == h5 ]] && max_len=600000
  start=$(date +%s)
  # -rss_limit_mb=0: no RSS thread, so the process has one thread and the HDF5 probe
  # (common/h5_probe.hpp) forks instead of starting a fresh copy of the target for every file
  # (an exec and a sanitizer start per file); -malloc_limit_mb still refuses one huge allocation.
  # allocator_may_return_null: a malloc of an impossible size (libhdf5, a size read from a damaged
  # file) fails as glibc's does, and libhdf5 refuses the file; operator new still reports
  # (tests/fuzz/regressions/h5/h5-object-header-1tib-asan-malloc.h5)
  (cd "$L" && ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=4096 LSAN_OPTIONS=suppressions=$SRC/tests/fuzz/lsan.supp "$B/bin/fuzz_$t" -runs="$RUNS" -max_len=$max_len \
     -rss_limit_mb=0 -malloc_limit_mb=4096 -timeout=60 -print_final_stats=1 \
     -artifact_prefix="$L/crash-$t-" "$B/corpus/$t" "$SRC/tests/fuzz/regressions/$t") > "$L/$t.log" 2>&1
  rc=$?
  end=$(date +%s)
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$L/$t.log" | grep -o '[0-9]*$')
  cov=$(grep -o 'cov: [0-9]*' "$L/$t.log" | tail -1)
  ft=$(grep -o 'ft: [0-9]*' "$L/$t.log" | tail -1)
  echo "$t: rc=$rc executions=${execs:-?} ${cov:-cov: ?} ${ft:-ft: ?} seconds=$((end - start))" | tee -a "$L/summary.txt"
  [[ $rc -eq 0 ]] || status=1
done
exit $status
