#!/usr/bin/env bash
# Mutation check: bugs that the fast suite once let through, put back one at a time; each
# must make its fast test program fail. Exit 0 when every mutation is caught, 1 otherwise.
#
#   bash scripts/mutation-check.sh [BUILD_DIR]     (default: build; configured already)
#
# Each mutation edits one source line in place, rebuilds the one test program that should
# see it, runs that program's fast tests, and puts the line back (also on error or
# Ctrl-C: the original is restored by a trap and the program rebuilt at the end). Run it
# on a clean tree: `git diff` afterwards must show nothing it did.
#
# The mutations (issue 18):
#   tc-partner   the TC model ignores the partner's clock in the pair rule
#   unweighted   an unweighted fit's covariance is not scaled by the scatter (chi2 / dof)
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
cd "$ROOT"

# name | files searched | line as it is (fixed string) | the line mutated | test program
MUTATIONS=(
  "tc-partner|granular|  if (j >= 0 && te - ev[j].last_collision < t_c) return 1.0;|  (void)j;|test_granular"
  "unweighted|fitting|      for (auto& c : row) c *= s2;|      for (auto& c : row) (void)c;|test_fitting"
)

saved=""   # file currently mutated, restored by the trap
backup=$(mktemp)
restore() {
  if [[ -n "$saved" ]]; then cp "$backup" "$saved"; touch "$saved"; saved=""; fi
}
trap 'restore; rm -f "$backup"' EXIT
trap 'restore; exit 130' INT TERM

missed=0
for m in "${MUTATIONS[@]}"; do
  IFS='|' read -r name dir line mutated program <<< "$m"
  file=$(grep -rlF --include='*.cpp' -- "$line" "$dir" | head -1)
  if [[ -z "$file" ]]; then
    echo "$name: the line to mutate is not in $dir/ any more; update this script" >&2
    missed=1
    continue
  fi
  cp "$file" "$backup"
  saved=$file
  python3 - "$file" "$line" "$mutated" <<'PY'
import sys
p, old, new = sys.argv[1:]
s = open(p).read()
assert s.count(old) == 1, f"{p}: the line occurs {s.count(old)} times"
open(p, "w").write(s.replace(old, new))
PY
  echo "== $name: $file" >&2
  if ! cmake --build "$BUILD" --target "$program" -j2 > "$BUILD/mutation-$name.build.log" 2>&1; then
    echo "$name: the mutated tree does not build (see $BUILD/mutation-$name.build.log)" >&2
    missed=1
  elif "$BUILD/bin/$program" --gtest_brief=1 > "$BUILD/mutation-$name.log" 2>&1; then
    echo "$name: NOT CAUGHT: $program passes with the mutation" >&2
    missed=1
  else
    echo "$name: caught by $(grep -c '^\[  FAILED  \] [A-Za-z]' "$BUILD/mutation-$name.log") failing test(s):" >&2
    grep '^\[  FAILED  \] [A-Za-z]' "$BUILD/mutation-$name.log" | sort -u | sed 's/^/    /' >&2
  fi
  restore
done
# the programs rebuilt from the restored sources
for m in "${MUTATIONS[@]}"; do
  IFS='|' read -r _ _ _ _ program <<< "$m"
  cmake --build "$BUILD" --target "$program" -j2 > /dev/null 2>&1 || { echo "rebuild of $program failed" >&2; missed=1; }
done
if ((missed)); then echo "mutation check: some mutation was not caught" >&2; exit 1; fi
echo "mutation check: every mutation caught"
