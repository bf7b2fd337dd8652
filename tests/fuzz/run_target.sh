#!/usr/bin/env bash
# run_target.sh REPLAY_BINARY TARGET SOURCE_DIR PATH/TO/leidenfrost SECONDS
# Builds the seed corpus (corpus.sh), then runs the replay driver on the crash inputs of
# regressions/TARGET and the corpus, mutating for SECONDS more (0: replay only).
# LF_FUZZ_KEEP=FILE: each mutated input is written there first (a crash leaves it behind).
set -euo pipefail
BIN=$1 T=$2 SRC=$3 LF=$4 S=$5
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
bash "$SRC/tests/fuzz/corpus.sh" "$W/corpus" "$SRC" "$LF"
# scratch files in memory where there is a tmpfs (each input is written, then opened)
[[ -z ${TMPDIR:-} && -d /dev/shm && -w /dev/shm ]] && export TMPDIR=/dev/shm
cd "$W"  # the targets' scratch files go to TMPDIR; sweep plans may name relative outputs
"$BIN" --seconds "$S" ${LF_FUZZ_KEEP:+--keep "$LF_FUZZ_KEEP"} "$SRC/tests/fuzz/regressions/$T" "$W/corpus/$T"
