"""MultiHoverEnv flies like MultiHoverAviary (issue 18): with the same seeded random actions,
quadsim's two drones in one rapier world follow gym-pybullet-drones' recorded observations
and rewards, and truncate at the same step, from MultiHoverAviary's default starts and, in
``pyb_dw``, stacked 1 m apart, where the upper drone's downwash pushes the lower one down. The
recording (``data/multi_hover_aviary.csv``) is the peer's output, made by
``scripts/record_multi_hover_aviary.py`` (see ``data/README.md``)."""

import csv
from pathlib import Path

import numpy as np
import pytest

from quadsim.gym import MultiHoverEnv

DATA = Path(__file__).parent / "data" / "multi_hover_aviary.csv"
KIN = ["x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz", "wx", "wy", "wz"]
STACKED = [[0.0, 0.0, 0.8], [0.0, 0.0, 1.8]]


def _cases():
    cases = {}
    with open(DATA, newline="") as f:
        for row in csv.DictReader(f):
            cases.setdefault((row["physics"], int(row["seed"]), row["start"]), []).append(row)
    return cases


CASES = _cases()


def _fly(physics, start, rows):
    env = MultiHoverEnv(physics=physics, initial_xyzs=STACKED if start == "stacked" else None)
    env.reset(seed=0)
    ours, theirs = [], []
    for row in rows:
        action = np.array([[float(row[f"a{d}_{i}"]) for i in range(4)] for d in range(2)], dtype=np.float32)
        obs, reward, terminated, truncated, _ = env.step(action)
        ours.append(obs[:, :12].astype(np.float64))
        theirs.append([[float(row[f"{k}{d}"]) for k in KIN] for d in range(2)])
        # The reward sums two drones' max(0, 2 - |target - p|^4): within 0.02 of up to 4.
        assert abs(reward - float(row["reward"])) < 0.02, (row["step"], reward, row["reward"])
        assert (terminated, truncated) == (row["terminated"] == "1", row["truncated"] == "1"), row["step"]
    return np.array(ours), np.array(theirs)


@pytest.mark.parametrize("physics,seed,start", sorted(CASES))
def test_multi_hover_env_follows_multi_hover_aviary(physics, seed, start):
    # Each drone's kinematic observations must stay within 5% of their largest excursion from
    # the start over the flight (the bound of HoverEnv against HoverAviary, whose residual is
    # rapier's first-order integrator against Bullet's, both at 1/240 s). Measured: at most
    # 3.9% (pyb, seed 2, from the default starts), 1.4% in pyb_dw.
    ours, theirs = _fly(physics, start, CASES[(physics, seed, start)])
    for d in range(2):
        excursion = np.abs(theirs[:, d] - theirs[0, d] * (np.arange(12) == 2)).max(axis=0)
        rel = np.abs(ours[:, d] - theirs[:, d]).max(axis=0) / np.maximum(excursion, 1e-9)
        assert rel.max() < 0.05, (d, dict(zip(KIN, np.round(rel, 4))))


def test_the_recorded_downwash_is_what_quadsim_computes():
    # Stacked 1 m apart, the lower drone ends the recording lower in pyb_dw than in pyb (the
    # peer's own figures), and quadsim's lower drone sinks by the same amount within 1%.
    # Measured: 0.6416 m in gym-pybullet-drones, 0.6400 m in quadsim (0.25%). The downwash
    # is the peer's formula, so what is left is the integrators' difference on the sink
    # alone: first order at dt = 1/240 s on a sink that builds over about half a second,
    # dt/τ under 1%. A downwash 1% weaker sinks 0.634 m and fails.
    dw, plain = CASES[("pyb_dw", 2, "stacked")], CASES[("pyb", 2, "stacked")]
    n = min(len(dw), len(plain))
    sink = float(plain[n - 1]["z0"]) - float(dw[n - 1]["z0"])
    assert sink > 0.2, sink
    ours_dw, _ = _fly("pyb_dw", "stacked", dw[:n])
    ours_plain, _ = _fly("pyb", "stacked", plain[:n])
    ours = ours_plain[-1, 0, 2] - ours_dw[-1, 0, 2]
    assert ours == pytest.approx(sink, rel=0.01), (ours, sink)
