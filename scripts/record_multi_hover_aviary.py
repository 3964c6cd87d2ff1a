"""Records gym-pybullet-drones' MultiHoverAviary for fixed, seeded action sequences, so that
quadsim's MultiHoverEnv can be compared with it in CI without the peer (issue 18).

    GPD_SRC=/path/to/gym-pybullet-drones python scripts/record_multi_hover_aviary.py

``GPD_SRC`` as for ``record_hover_aviary.py``. The output,
``python/tests/data/multi_hover_aviary.csv``, holds the peer's figures: per case, every
step's actions, every drone's 12 kinematic observations, the reward and the flags, from
``reset(seed=0)`` until the episode ends (at most its 242 steps) or a drone comes near the
ground (below 0.05 m from the default starts, whose centres are 0.1125 m up, or below
0.15 m when stacked) or the two within 0.15 m of each other (their 12 cm discs about to
touch), where rapier's contact and PyBullet's differ. The actions are
normal(0, 0.1) draws of ``numpy.random.default_rng(seed)``, clipped to [-1, 1], float32.

The cases: two drones from MultiHoverAviary's default starts in ``pyb``; and in ``pyb_dw``
and ``pyb`` two drones stacked 1 m apart (z = 0.8 and 1.8 m), where the downwash pushes
the lower one down (the ``pyb`` case shows that it is the downwash).
"""

from __future__ import annotations

import csv
import os
import sys
from pathlib import Path

import numpy as np

STACKED = [[0.0, 0.0, 0.8], [0.0, 0.0, 1.8]]
CASES = [("pyb", 2, None), ("pyb", 3, None), ("pyb_dw", 2, STACKED), ("pyb", 2, STACKED)]
SIGMA = 0.1
MAX_STEPS = 242
OUT = Path(__file__).resolve().parent.parent / "python" / "tests" / "data" / "multi_hover_aviary.csv"
KIN = ["x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz", "wx", "wy", "wz"]


def main() -> None:
    src = os.environ.get("GPD_SRC")
    if not src:
        sys.exit("GPD_SRC is not set: point it at a gym-pybullet-drones source folder")
    sys.path.insert(0, src)
    from gym_pybullet_drones.envs.MultiHoverAviary import MultiHoverAviary
    from gym_pybullet_drones.utils.enums import Physics

    rows = []
    for mode, seed, xyzs in CASES:
        start = "stacked" if xyzs else "default"
        kwargs = {} if xyzs is None else {"initial_xyzs": np.array(xyzs)}
        env = MultiHoverAviary(num_drones=2, physics=Physics(mode), **kwargs)
        env.reset(seed=0)
        rng = np.random.default_rng(seed)
        for step in range(MAX_STEPS):
            action = np.clip(rng.normal(0.0, SIGMA, (2, 4)), -1.0, 1.0).astype(np.float32)
            obs, reward, terminated, truncated, _ = env.step(action)
            rows.append(
                [mode, seed, start, step + 1]
                + [f"{float(a):.9g}" for a in action.reshape(-1)]
                + [f"{float(o):.9g}" for d in range(2) for o in obs[d][:12]]
                + [repr(float(reward)), int(terminated), int(truncated)]
            )
            floor = 0.15 if xyzs else 0.05
            apart = np.linalg.norm(obs[0][:3] - obs[1][:3])
            if terminated or truncated or min(obs[0][2], obs[1][2]) < floor or apart < 0.15:
                break
        env.close()
    header = (
        ["physics", "seed", "start", "step"]
        + [f"a{d}_{i}" for d in range(2) for i in range(4)]
        + [f"{k}{d}" for d in range(2) for k in KIN]
        + ["reward", "terminated", "truncated"]
    )
    with open(OUT, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    print(f"wrote {len(rows)} rows to {OUT}")


if __name__ == "__main__":
    main()
