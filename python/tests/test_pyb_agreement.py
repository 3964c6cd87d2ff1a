"""HoverEnv flies like HoverAviary (issue 21): with the same seeded random actions, quadsim's
``physics="pyb"`` modes follow gym-pybullet-drones' recorded observations and rewards and
truncate at the same step. The recording (``data/hover_aviary.csv``) is the peer's output,
made by ``scripts/record_hover_aviary.py`` (see ``data/README.md``)."""

import csv
from pathlib import Path

import numpy as np
import pytest

from quadsim.gym import HoverEnv

DATA = Path(__file__).parent / "data" / "hover_aviary.csv"
KIN = ["x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz", "wx", "wy", "wz"]


def _cases():
    cases = {}
    with open(DATA, newline="") as f:
        for row in csv.DictReader(f):
            cases.setdefault((row["physics"], int(row["seed"])), []).append(row)
    return cases


CASES = _cases()


@pytest.mark.parametrize("physics,seed", sorted(CASES))
def test_hover_env_follows_hover_aviary(physics, seed):
    # Each kinematic observation must stay within 5% of its largest excursion from the start
    # over the flight, and the reward within 0.01 (of up to 2), until both truncate at the same
    # step. Measured: at most 2.9% (pyb_gnd's vz) and 0.0045. Without PyBullet's damping in the
    # pyb modes the residual was 4.7-9.3% and two flights truncated a step early: the damping
    # was the residual. What is left is rapier's first-order integrator against Bullet's, both
    # at dt = 1/240 s: O(dt/τ) of the response, ~2% for the 0.2 s attitude time constant, so
    # 5% leaves a margin for flights that tilt further.
    rows = CASES[(physics, seed)]
    env = HoverEnv(physics=physics)
    assert env.physics == physics
    obs, _ = env.reset(seed=0)
    ours, theirs = [], []
    for row in rows:
        action = np.array([[float(row[f"a{i}"]) for i in range(4)]], dtype=np.float32)
        obs, reward, terminated, truncated, _ = env.step(action)
        ours.append(obs[0, :12].astype(np.float64))
        theirs.append([float(row[k]) for k in KIN])
        assert abs(reward - float(row["reward"])) < 0.01, (row["step"], reward, row["reward"])
        assert (terminated, truncated) == (row["terminated"] == "1", row["truncated"] == "1"), row["step"]
    assert terminated or truncated, "the recording ends with the episode"
    ours, theirs = np.array(ours), np.array(theirs)
    excursion = np.abs(theirs - theirs[0] * (np.arange(12) == 2)).max(axis=0)
    rel = np.abs(ours - theirs).max(axis=0) / excursion
    assert rel.max() < 0.05, dict(zip(KIN, np.round(rel, 4)))


def test_the_modes_and_their_gravity():
    assert HoverEnv().physics == "pyb"
    assert HoverEnv(airframe="quadrotor", model="full").physics == "quadsim"
    with pytest.raises(ValueError, match="use physics 'quadsim'"):
        HoverEnv(airframe="quadrotor", model="full", physics="pyb")
    with pytest.raises(ValueError, match="unknown physics 'pyb_dyn'"):
        HoverEnv(physics="pyb_dyn")


def _deviation(ours, rows):
    """The largest deviation from the recording, as a fraction of each observation's largest
    excursion from the start (the measure of test_hover_env_follows_hover_aviary)."""
    theirs = np.array([[float(r[k]) for k in KIN] for r in rows])
    excursion = np.abs(theirs - theirs[0] * (np.arange(12) == 2)).max(axis=0)
    return float((np.abs(np.array(ours) - theirs).max(axis=0) / excursion).max())


def test_the_vector_env_and_gymnasium_make_take_the_mode():
    # The mode must reach the physics through gymnasium.make and HoverVectorEnv, not only
    # HoverEnv: each path follows gym-pybullet-drones' recorded pyb_drag flight within 3% of
    # the largest excursion (measured 1.4%), while the same actions without the drag ("pyb",
    # what a mode lost on the way would fly) leave it by 5.6%. The paths also agree bit for
    # bit, as one Rust task must.
    import gymnasium

    from quadsim.gym import HoverVectorEnv

    rows = CASES[("pyb_drag", 2)]
    actions = [np.array([[float(r[f"a{i}"]) for i in range(4)]], dtype=np.float32) for r in rows]
    single = HoverEnv(physics="pyb_drag")
    made = gymnasium.make("quadsim/Hover-v0", physics="pyb_drag")
    vector = HoverVectorEnv(2, physics="pyb_drag")
    without_drag = HoverEnv(physics="pyb")
    assert vector.physics == "pyb_drag" and made.unwrapped.physics == "pyb_drag"
    for env in (single, made, vector, without_drag):
        env.reset(seed=0)
    flown = {"single": [], "made": [], "vector": [], "without_drag": []}
    for a in actions:
        o1, r1, *_ = single.step(a)
        o2, r2, *_ = made.step(a)
        ov, rv, *_ = vector.step(np.stack([a, a]))
        flown["without_drag"].append(without_drag.step(a)[0][0, :12])
        np.testing.assert_array_equal(o1, o2)
        np.testing.assert_array_equal(o1, ov[0])
        np.testing.assert_array_equal(ov[0], ov[1])
        assert r1 == r2 == rv[0] == rv[1]
        flown["single"].append(o1[0, :12])
        flown["made"].append(o2[0, :12])
        flown["vector"].append(ov[0][0, :12])
    for path in ("single", "made", "vector"):
        assert _deviation(flown[path], rows) < 0.03, path
    assert _deviation(flown["without_drag"], rows) > 0.03
