#!/usr/bin/env bash
# SIGINT in the continuum runs: `continuum sh` stops with exit 1, says where, and leaves the
# data so far in OUT.partial (never a complete-looking OUT); `continuum amplitude` stops
# with exit 1 and writes no output. Both runs are far too long to end before the signal.
# usage: bash continuum_sigint.sh PATH/TO/leidenfrost SOURCE_DIR
set -uo pipefail
LF=$1
SRC=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

interrupt() {  # interrupt ERRFILE CMD...: start, wait 1.5 s, SIGINT, return the exit status
  local err=$1
  shift
  "$@" > /dev/null 2> "$err" &
  local pid=$!
  sleep 1.5
  kill -INT $pid 2> /dev/null || fail "the run ended before SIGINT: $*"
  wait $pid
}

interrupt "$T/sh.err" "$LF" continuum sh "$SRC/configs/continuum/sh.toml" --set 'fft.planner="estimate"' \
  --set run.time=1e7 --set output.stride=10000000 --quiet --out "$T/sh.h5"
rc=$?
[[ $rc -eq 1 ]] || fail "continuum sh after SIGINT: exit $rc, expected 1 ($(cat "$T/sh.err"))"
grep -q "interrupted at t = " "$T/sh.err" || fail "continuum sh: message '$(cat "$T/sh.err")'"
[[ ! -e "$T/sh.h5" ]] || fail "continuum sh: an interrupted run left a complete-looking file"
[[ -s "$T/sh.h5.partial" ]] || fail "continuum sh: no data so far in sh.h5.partial"

interrupt "$T/am.err" "$LF" continuum amplitude --model cubic --eps 0.1 --eta 1e-3 --dt 1e-3 \
  --time 1e5 --realisations 100 --quiet --out "$T/am.h5"
rc=$?
[[ $rc -eq 1 ]] || fail "continuum amplitude after SIGINT: exit $rc, expected 1 ($(cat "$T/am.err"))"
grep -q "interrupted" "$T/am.err" || fail "continuum amplitude: message '$(cat "$T/am.err")'"
ls "$T"/am.h5* > /dev/null 2>&1 && fail "continuum amplitude: an interrupted run left a file"
echo "continuum_sigint: ok"
