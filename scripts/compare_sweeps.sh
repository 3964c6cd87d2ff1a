#!/usr/bin/env bash
# Runs a set of sweeps with the `sweep` binary of git revision REV and with the working tree's,
# and compares every file they write byte for byte: the example sweeps (with --replay), the
# test suite's small sweep whole (with --trajectories and --replay), in 3 shards and merged,
# and with BIG=1 a million 10-step linear runs whole and in 2 shards merged (tables and
# series past one Parquet row group). SWEEP_OLD=PATH uses a built binary instead of REV.
# Usage: scripts/compare_sweeps.sh [REV]   (default HEAD; builds REV in a temporary worktree)
set -euo pipefail
rev=${1:-HEAD}
root=$(git rev-parse --show-toplevel)
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/old" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
if [ -z "${SWEEP_OLD:-}" ]; then
  git -C "$root" worktree add -q --detach "$work/old" "$rev"
  (cd "$work/old" && CARGO_TARGET_DIR="$work/target-old" cargo build -q --release --bin sweep)
  SWEEP_OLD="$work/target-old/release/sweep"
fi
(cd "$root" && cargo build -q --release --bin sweep)
new="$root/target/release/sweep"
mkdir -p "$work/in"
cat > "$work/in/small.toml" <<'TOML'
scenario = "hover_step"
runs = 24
seed = 7
models = ["rapier", "full"]

[[vary]]
parameter = "airframe.mass_scale"
distribution = { normal = { mean = 1.0, std = 0.05, min = 0.9, max = 1.1 } }

[[vary]]
parameter = "rotor3.thrust_per_throttle_n_scale"
distribution = { uniform = { min = 0.9, max = 1.0 } }

[[vary]]
parameter = "initial.roll_deg"
distribution = { uniform = { min = -10, max = 10 } }
TOML
cat > "$work/in/short.toml" <<'TOML'
description = "10-step linear hover"
duration_s = 0.01
dt_s = 0.001
sample_s = 0.001
initial_position_m = [0.0, 0.0, 10.0]
models = ["linear"]
TOML
cat > "$work/in/million.toml" <<'TOML'
scenario = "short.toml"
runs = 1000000
seed = 1
[[vary]]
parameter = "airframe.mass_scale"
distribution = { uniform = { min = 0.9, max = 1.1 } }
TOML
sweeps() { # BIN OUT
  local bin=$1 out=$2
  "$bin" "$root/sweeps/hold_heavy.toml" --quiet --replay --out "$out/hold_heavy" >/dev/null
  "$bin" "$root/sweeps/hover_step_robustness.toml" --quiet --out "$out/robustness" >/dev/null
  "$bin" "$work/in/small.toml" --quiet --trajectories --replay --out "$out/small" >/dev/null
  for k in 0 1 2; do
    "$bin" "$work/in/small.toml" --quiet --trajectories --shard "$k/3" --out "$out/shards" >/dev/null
  done
  "$bin" merge "$out/shards" --out "$out/merged" >/dev/null
  if [ "${BIG:-0}" = 1 ]; then
    "$bin" "$work/in/million.toml" --quiet --out "$out/million" >/dev/null
    for k in 0 1; do
      "$bin" "$work/in/million.toml" --quiet --shard "$k/2" --out "$out/mshards" >/dev/null
    done
    "$bin" merge "$out/mshards" --out "$out/mmerged" >/dev/null
  fi
}
sweeps "$SWEEP_OLD" "$work/a"
sweeps "$new" "$work/b"
same=0; differ=0
while IFS= read -r f; do
  rel=${f#"$work/a/"}
  if cmp -s "$f" "$work/b/$rel"; then same=$((same + 1)); else differ=$((differ + 1)); echo "differs: $rel"; fi
done < <(find "$work/a" -type f | sort)
extra=$(comm -13 <(cd "$work/a" && find . -type f | sort) <(cd "$work/b" && find . -type f | sort))
[ -z "$extra" ] || { echo "only in the working tree's: $extra"; differ=$((differ + 1)); }
echo "$same files identical, $differ differ (sweep of ${rev} against the working tree)"
[ "$differ" -eq 0 ]
