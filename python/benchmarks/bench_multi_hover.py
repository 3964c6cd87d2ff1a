"""quadsim's MultiHoverEnv against gym-pybullet-drones' MultiHoverAviary, side by side and
interleaved (issue 18).

Each round runs MultiHoverAviary, then MultiHoverEnv on 'full' and on 'rapier' (one world for
the drones), for whole episodes at MultiHoverAviary's defaults (2 drones, 240 Hz physics,
30 Hz control, ``physics`` as ``PHYSICS`` says, default ``pyb``), zero action (hover RPM).
Each episode ends by truncation at 8 s (242 steps) and is followed by a reset, as in
training. The figures are the median over rounds of each one's time per step, resets
included, and the ratios of the medians. Before timing, each quadsim environment is checked
to hover its drones in place.

Not a test: run it by hand, from the repository root, in a venv with quadsim and
gym-pybullet-drones' dependencies (see bench_hover.py):

    GYM_PYBULLET_DRONES=/path/to/gym-pybullet-drones python python/benchmarks/bench_multi_hover.py

Without ``GYM_PYBULLET_DRONES`` only quadsim's figures are printed. ``NUM_DRONES``, ``ROUNDS``
and ``EPISODES`` change the defaults (2, 5, 10).
"""

from __future__ import annotations

import os
import statistics
import sys
import time

import numpy as np

from quadsim.gym import MultiHoverEnv


def per_step(env, drones: int, episodes: int) -> float:
    """Seconds per environment step over `episodes` whole episodes, resets included."""
    env.reset(seed=0)
    action = np.zeros((drones, 4), np.float32)
    steps, done = 0, 0
    t = time.perf_counter()
    while done < episodes:
        _, _, term, trunc, _ = env.step(action)
        steps += 1
        if term or trunc:
            env.reset()
            done += 1
    return (time.perf_counter() - t) / steps


def main() -> None:
    drones = int(os.environ.get("NUM_DRONES", "2"))
    rounds = int(os.environ.get("ROUNDS", "5"))
    episodes = int(os.environ.get("EPISODES", "10"))
    mode = os.environ.get("PHYSICS", "pyb")
    envs = {m: MultiHoverEnv(model=m, num_drones=drones, physics=mode) for m in ("full", "rapier")}
    for name, env in envs.items():
        env.reset(seed=0)
        start = env.states[:, 2].copy()
        for _ in range(30):
            env.step(np.zeros((drones, 4), np.float32))
        drift = np.abs(env.states[:, 2] - start).max()
        assert drift < 0.01, f"{name}: the drones moved {drift} m at hover RPM"
    peer = None
    root = os.environ.get("GYM_PYBULLET_DRONES")
    if root:
        sys.path.insert(0, root)
        from gym_pybullet_drones.envs.MultiHoverAviary import MultiHoverAviary
        from gym_pybullet_drones.utils.enums import Physics

        peer = MultiHoverAviary(num_drones=drones, physics=Physics(mode))
    else:
        print("GYM_PYBULLET_DRONES is not set: no MultiHoverAviary to compare with", file=sys.stderr)
    times: dict = {k: [] for k in ["MultiHoverAviary", "full", "rapier"]}
    for _ in range(rounds):
        if peer is not None:
            times["MultiHoverAviary"].append(per_step(peer, drones, max(episodes // 10, 1)))
        for name, env in envs.items():
            times[name].append(per_step(env, drones, episodes))
    print(f"{drones} drones, physics={mode!r}, machine: {os.cpu_count()} cores; {rounds} interleaved rounds, resets included")
    med = {k: statistics.median(v) for k, v in times.items() if v}
    for k, v in med.items():
        print(f"  {k:17s} {v * 1e6:9.2f} µs per environment step  ({1 / v:9.0f} steps/s)")
    if "MultiHoverAviary" in med:
        for k in ("full", "rapier"):
            print(f"  MultiHoverEnv(model={k!r}) is {med['MultiHoverAviary'] / med[k]:.1f}x MultiHoverAviary")


if __name__ == "__main__":
    main()
