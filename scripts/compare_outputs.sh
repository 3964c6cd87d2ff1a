#!/usr/bin/env bash
# Runs every built-in scenario of git revision REV (default dadd8a9, the last commit before the
# effects of issue 9) and of the working tree, and compares the outputs of the scenarios both
# have: CSV, SVG and PNG byte for byte, summaries with their wall-clock line left out.
# SCENARIO_OLD=PATH uses a built binary instead of REV.
# Usage: scripts/compare_outputs.sh [REV]   (builds REV in a temporary worktree, ~3 min)
set -euo pipefail
rev=${1:-dadd8a9}
root=$(git rev-parse --show-toplevel)
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/old" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
if [ -z "${SCENARIO_OLD:-}" ]; then
  git -C "$root" worktree add -q --detach "$work/old" "$rev"
  (cd "$work/old" && CARGO_TARGET_DIR="$work/target-old" cargo build -q --release --bin scenario)
  SCENARIO_OLD="$work/target-old/release/scenario"
fi
(cd "$root" && cargo build -q --release --bin scenario)
"$SCENARIO_OLD" all --quiet --out "$work/a" >/dev/null
"$root/target/release/scenario" all --quiet --out "$work/b" >/dev/null
same=0; differ=0
for f in "$work"/a/*; do
  name=$(basename "$f")
  case "$name" in
    *.summary.md) cmp -s <(grep -v 'simulated in' "$f") <(grep -v 'simulated in' "$work/b/$name") ;;
    *) cmp -s "$f" "$work/b/$name" ;;
  esac && same=$((same + 1)) || { differ=$((differ + 1)); echo "differs: $name"; }
done
echo "$same files identical, $differ differ (revision $rev against the working tree)"
[ "$differ" -eq 0 ]
