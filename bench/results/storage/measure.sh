#!/usr/bin/env bash
# measure.sh BIN OUTDIR ARGS... : runs `BIN granular run ARGS --out OUTDIR` under strace
# (write syscalls only) and /usr/bin/time; writes OUTDIR.time and OUTDIR.strace
BIN=$1; OUT=$2; shift 2
rm -rf "$OUT"
/usr/bin/time -v strace -f -qq -tt -e trace=write,pwrite64,pwritev -o "$OUT.strace" "$BIN" granular run "$@" --out "$OUT" --quiet --json > "$OUT.json" 2> "$OUT.time"
