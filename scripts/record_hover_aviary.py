"""Records gym-pybullet-drones' HoverAviary for fixed, seeded action sequences, so that
quadsim's HoverEnv can be compared with it in CI without the peer (issue 21).

    GPD_SRC=/path/to/gym-pybullet-drones python scripts/record_hover_aviary.py

``GPD_SRC`` is the folder of the peer's source (a clone of utiasDSL/gym-pybullet-drones, the
folder that holds ``gym_pybullet_drones/``); the peer needs pybullet, gymnasium, numpy, scipy,
pillow, transforms3d and setuptools < 70 (for pkg_resources). The output,
``python/tests/data/hover_aviary.csv``, holds the peer's figures: per physics mode and
sequence, every step's action, the 12 kinematic observations, the reward and the flags, from
``reset(seed=0)`` until the episode ends (at most its 242 steps). The actions are normal(0, 0.15) draws of
``numpy.random.default_rng(seed)``, clipped to [-1, 1], written as float32 values.
"""

from __future__ import annotations

import csv
import os
import sys
from pathlib import Path

import numpy as np

# Seeds whose flights stay clear of the ground (seeds 1, 6 and 10 land on it, where rapier's
# contact and PyBullet's differ): free flight is what the physics modes decide.
CASES = [("pyb", s) for s in (2, 3, 4, 5, 7)] + [("pyb_drag", 2), ("pyb_drag", 7), ("pyb_gnd", 2), ("pyb_gnd", 7)]
SIGMA = 0.15
MAX_STEPS = 242  # HoverAviary's 8 s episode at 30 Hz
OUT = Path(__file__).resolve().parent.parent / "python" / "tests" / "data" / "hover_aviary.csv"


def main() -> None:
    src = os.environ.get("GPD_SRC")
    if not src:
        sys.exit("GPD_SRC is not set: point it at a gym-pybullet-drones source folder")
    sys.path.insert(0, src)
    from gym_pybullet_drones.envs.HoverAviary import HoverAviary
    from gym_pybullet_drones.utils.enums import Physics

    rows = []
    for mode, seed in CASES:
        env = HoverAviary(physics=Physics(mode))
        obs, _ = env.reset(seed=0)
        rng = np.random.default_rng(seed)
        for step in range(MAX_STEPS):
            action = np.clip(rng.normal(0.0, SIGMA, (1, 4)), -1.0, 1.0).astype(np.float32)
            obs, reward, terminated, truncated, _ = env.step(action)
            # Actions and observations are float32: 9 significant digits give them back exactly.
            rows.append(
                [mode, seed, step + 1]
                + [f"{float(a):.9g}" for a in action[0]]
                + [f"{float(o):.9g}" for o in obs[0][:12]]
                + [repr(float(reward)), int(terminated), int(truncated)]
            )
            if terminated or truncated:
                break
        env.close()
    header = (
        ["physics", "seed", "step"]
        + [f"a{i}" for i in range(4)]
        + ["x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz", "wx", "wy", "wz"]
        + ["reward", "terminated", "truncated"]
    )
    with open(OUT, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    print(f"wrote {len(rows)} rows to {OUT}")


if __name__ == "__main__":
    main()
