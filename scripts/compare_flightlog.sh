#!/usr/bin/env bash
# Runs the `flightlog` binary of git revision REV and the working tree's on the vendored logs
# and compares every file they write byte for byte: import (NanoBench, CrazyPAD), predict (all
# models, with --protocol idsia and with a command delay), and fit with held-out logs (the
# default parameters and --test-protocol idsia). FLIGHTLOG_OLD=PATH uses a built binary
# instead of REV.
# Usage: scripts/compare_flightlog.sh [REV]   (default HEAD; builds REV in a temporary worktree)
set -euo pipefail
rev=${1:-HEAD}
root=$(git rev-parse --show-toplevel)
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/old" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
if [ -z "${FLIGHTLOG_OLD:-}" ]; then
  git -C "$root" worktree add -q --detach "$work/old" "$rev"
  (cd "$work/old" && CARGO_TARGET_DIR="$work/target-old" cargo build -q --release --bin flightlog)
  FLIGHTLOG_OLD="$work/target-old/release/flightlog"
fi
(cd "$root" && cargo build -q --release --bin flightlog)
new="$root/target/release/flightlog"
nb="$root/data/nanobench"
run() { # BINARY OUT
  local bin=$1 out=$2
  mkdir -p "$out"
  for f in B8_star_slow_rep1 B2_circle_medium_rep1 B8_star_fast_rep1; do
    "$bin" import "$nb/$f.parquet" --format nanobench --out "$out/$f.csv" >/dev/null
  done
  "$bin" import "$root/data/crazypad/motor_data/E8_log00" --format cfusd --out "$out/E8.csv" >/dev/null
  "$bin" predict "$out/B8_star_fast_rep1.csv" --airframe crazyflie --horizons 0.01,0.1,0.5 --every 0.5 --out "$out/predict" >/dev/null
  "$bin" predict "$out/B8_star_fast_rep1.csv" --airframe crazyflie --models full --protocol idsia --dt 0.009999990463256836 --out "$out/idsia" >/dev/null
  "$bin" predict "$out/E8.csv" --airframe crazyflie --command-delay 0.02 --out "$out/delay" >/dev/null
  "$bin" fit "$out/B8_star_slow_rep1.csv" "$out/B2_circle_medium_rep1.csv" --airframe crazyflie \
    --test "$out/B8_star_fast_rep1.csv" --test-horizons 0.01,0.1 --every 0.5 --out "$out/fit" --quiet >/dev/null
  "$bin" fit "$out/B8_star_slow_rep1.csv" --airframe crazyflie --fit thrust,torque \
    --test "$out/B8_star_fast_rep1.csv" --test-models full --test-protocol idsia --dt 0.009999990463256836 --horizons 0.09999990463256836 --test-horizons 0.09999990463256836 --every 0.5 --out "$out/fit_idsia" --quiet >/dev/null
}
# Both run in the same folder (the reports name the logs' paths), then are set aside.
run "$FLIGHTLOG_OLD" "$work/run" && mv "$work/run" "$work/a"
run "$new" "$work/run" && mv "$work/run" "$work/b"
same=0; differ=0
while IFS= read -r f; do
  rel=${f#"$work/a/"}
  if cmp -s "$f" "$work/b/$rel"; then same=$((same + 1)); else differ=$((differ + 1)); echo "differs: $rel"; fi
done < <(find "$work/a" -type f | sort)
extra=$(cd "$work/b" && find . -type f | wc -l)
echo "$same files identical, $differ differ ($extra written by the working tree) (flightlog of $rev against the working tree)"
[ "$differ" -eq 0 ]
