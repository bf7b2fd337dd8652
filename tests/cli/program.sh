#!/usr/bin/env bash
# The program's contract: --help and --version work, bad usage exits 2, docs/scenes.md is
# what `scenes` prints.
set -u
bin=$1
fail=0
expect() {  # expect STATUS CMD...
  local want=$1; shift
  "$@" >/tmp/lf_cli_out 2>/tmp/lf_cli_err; local got=$?
  if [[ $got -ne $want ]]; then echo "FAIL: '$*' exited $got, expected $want"; cat /tmp/lf_cli_err; fail=1; fi
}
expect 0 "$bin" --help
expect 0 "$bin" --version
grep -q "leidenfrost" /tmp/lf_cli_out || { echo "FAIL: --version prints no name"; fail=1; }
grep -q "git" /tmp/lf_cli_out || { echo "FAIL: --version prints no git revision"; fail=1; }
expect 2 "$bin"
expect 2 "$bin" no-such-command
expect 2 "$bin" continuum ps --eps 0.1          # no noise intensity
expect 2 "$bin" continuum ps --eps 0.1 --eta -1  # out of range
expect 2 "$bin" continuum ps --eps 3 --eta 1e-4  # out of range
expect 2 "$bin" continuum ps --model cubic --eps 0.1 --sigma 1e-3
expect 2 "$bin" continuum ps --model quartic --eps 0.1 --eta 1e-3
expect 0 "$bin" scenes
# docs/scenes.md is the output of `leidenfrost scenes`: regenerate it when a key changes
src=${2:-$(cd "$(dirname "$0")/../.." && pwd)}
if ! diff -u "$src/docs/scenes.md" /tmp/lf_cli_out > /tmp/lf_cli_diff; then
  echo "FAIL: docs/scenes.md differs from 'leidenfrost scenes' (regenerate it: leidenfrost scenes > docs/scenes.md)"
  head -40 /tmp/lf_cli_diff
  fail=1
fi
expect 0 "$bin" scenes granular --toml
expect 2 "$bin" scenes no-such-kind
for sub in "granular run" "granular sweep" "granular analyze" "continuum sh" "continuum amplitude" "fit" "compare"; do
  expect 0 "$bin" $sub --help
done
exit $fail
