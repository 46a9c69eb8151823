#!/usr/bin/env bash
# Runs one campaign with two builds of msh and checks that the results are byte-identical:
# trials.csv (every outcome and trace digest), events.csv and transitions.csv. Wall time lives in
# timing.csv and is not compared. DESIGN.md: one digest whatever the compiler, -O level or LTO.
#
# Usage: scripts/compare-builds.sh BUILD_A BUILD_B [CAMPAIGN] [--shard i/N]
#   BUILD_A, BUILD_B  build folders (e.g. build/release build/clang) holding bin/msh
#   CAMPAIGN          default scenarios/data/campaigns/paper-events.yaml
#   --shard i/N       run only that shard of the campaign with both builds (slow builds)
# Exit: 0 identical, 1 different, 2 usage.
set -euo pipefail
cd "$(dirname "$0")/.."
if (($# < 2)); then
  sed -n '2,11p' "$0" >&2
  exit 2
fi
a=$1
b=$2
shift 2
campaign=scenarios/data/campaigns/paper-events.yaml
shard=()
while (($# > 0)); do
  case "$1" in
    --shard) shard=(--shard "$2"); shift 2 ;;
    *) campaign=$1; shift ;;
  esac
done
for d in "$a" "$b"; do
  [[ -x $d/bin/msh ]] || { echo "compare-builds.sh: $d/bin/msh not built" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for d in "$a" "$b"; do
  tag=$(basename "$d")
  "$d/bin/msh" -q campaign "$campaign" -j "$(nproc)" --no-progress "${shard[@]}" \
    --out "$work/$tag" >/dev/null || {
    rc=$?
    # 1 = some trial ended in error or the campaign was interrupted: still comparable, as long
    # as the files exist.
    [[ $rc -eq 1 && -f $work/$tag/trials.csv ]] || { echo "compare-builds.sh: $d failed ($rc)" >&2; exit 1; }
  }
done
ta=$(basename "$a")
tb=$(basename "$b")
for f in trials.csv events.csv transitions.csv; do
  if cmp -s "$work/$ta/$f" "$work/$tb/$f"; then
    echo "compare-builds.sh: $f identical ($(($(wc -l <"$work/$ta/$f") - 1)) rows) for $ta and $tb"
  else
    echo "compare-builds.sh: $f differs between $ta and $tb:" >&2
    diff "$work/$ta/$f" "$work/$tb/$f" | head -20 >&2 || true
    status=1
  fi
done
exit $status
