"""quadsim.gym.MultiHoverEnv and the PettingZoo environment (issue 18): gym-pybullet-drones'
MultiHoverAviary task on a world of drones."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import quadsim
from quadsim.gym import MultiHoverEnv


@pytest.mark.parametrize("model", ["rapier", "full"])
def test_it_passes_gymnasiums_checker_with_multi_hover_aviarys_shapes(model):
    # MultiHoverAviary with 2 drones, ctrl_freq 30, act rpm: observation (2, 12 + 15 x 4) =
    # (2, 72), action (2, 4) in [-1, 1].
    env = MultiHoverEnv(model=model)
    assert env.observation_space.shape == (2, 72)
    assert env.action_space.shape == (2, 4)
    assert env.action_space.low.min() == -1.0 and env.action_space.high.max() == 1.0
    check_env(env, skip_render_check=True)
    made = gymnasium.make("quadsim/MultiHover-v0", model=model, num_drones=3)
    obs, _ = made.reset(seed=0)
    assert obs.shape == (3, 72) and obs.dtype == np.float32


def test_the_reward_and_targets_are_multi_hover_aviarys():
    # Target i is 1/(i+1) m above start i; the reward sums max(0, 2 - |target - p|^4) over
    # the drones, each computed here from the states the environment reports.
    env = MultiHoverEnv(model="full", num_drones=3, ground=False)
    env.reset(seed=1)
    starts = env.states[:, :3].copy()
    np.testing.assert_allclose(env.targets - starts, [[0, 0, 1], [0, 0, 0.5], [0, 0, 1 / 3]], atol=1e-12)
    # Default starts 4 arm lengths (4 x 0.0397 m) apart along the diagonal.
    np.testing.assert_allclose(starts[1] - starts[0], [0.1588, 0.1588, 0.0], atol=1e-12)
    rng = np.random.default_rng(3)
    for _ in range(20):
        obs, reward, terminated, truncated, _ = env.step(rng.uniform(-0.2, 0.4, (3, 4)).astype(np.float32))
        p = env.states[:, :3]
        expect = np.maximum(0.0, 2.0 - np.linalg.norm(env.targets - p, axis=1) ** 4).sum()
        assert reward == pytest.approx(expect, rel=1e-12, abs=1e-12)
        # Each row starts with that drone's position (float32).
        np.testing.assert_allclose(obs[:, :3], p, atol=1e-6)
        if terminated or truncated:
            break


def test_the_downwash_mode_pushes_the_lower_drone_down():
    # Two drones 0.5 m apart in height at hover rpm: in "pyb_dw" the lower sinks in the
    # upper's wake within a second; in "pyb" both hold.
    def lower_z(physics):
        env = MultiHoverEnv(model="full", physics=physics, ground=False, initial_xyzs=[[0, 0, 1.0], [0, 0, 1.5]])
        env.reset()
        for _ in range(30):
            if env.step(np.zeros((2, 4), np.float32))[3]:
                break
        return env.states[0, 2]

    assert lower_z("pyb_dw") < 0.9
    assert lower_z("pyb") == pytest.approx(1.0, abs=1e-9)


def test_bad_settings_and_actions_are_errors():
    with pytest.raises(ValueError, match="num_drones"):
        MultiHoverEnv(num_drones=0)
    with pytest.raises(ValueError, match="model"):
        MultiHoverEnv(model="linear")
    with pytest.raises(ValueError, match="initial_xyzs"):
        MultiHoverEnv(num_drones=2, initial_xyzs=[[0, 0, 1]])
    with pytest.raises(ValueError, match="starts inside"):
        MultiHoverEnv(num_drones=2, initial_xyzs=[[0, 0, 1], [0.01, 0, 1]])
    env = MultiHoverEnv()
    env.reset()
    with pytest.raises(quadsim.StepError):
        env.step(np.zeros((3, 4)))
    with pytest.raises(quadsim.StepError):
        env.step(np.full((2, 4), 2.0))


def test_the_pettingzoo_environment_passes_its_api_test():
    # .ci/run installs pettingzoo beside pytest: the test runs, never skips.
    from pettingzoo.test import parallel_api_test

    from quadsim.pettingzoo import parallel_env

    for model in ("rapier", "full"):
        env = parallel_env(model=model, num_drones=3)
        parallel_api_test(env, num_cycles=200)
        obs, _ = env.reset(seed=0)
        assert sorted(obs) == ["drone_0", "drone_1", "drone_2"]
        assert obs["drone_1"].shape == (72,)
        # Each agent's action moves that agent only. drone_1 at +1 (1.05 x the hover RPM:
        # (1.05² - 1) g of climb) for 48 control steps (1.6 s at 30 Hz); the others at 0
        # (the hover RPM, exact in "pyb" physics) stay where they are, to the bit. The climb
        # against PyBullet's damping (dv/dt = a - 0.04 v - 0.04 v|v|, integrated here in
        # 16,000 steps) is 1.2384 m: `full` (RK4) meets it to 4e-7, rapier (symplectic Euler
        # at 240 Hz, an O(dt) error) to 8e-4, so 2e-3 holds both and fails on a 1.04 x climb.
        start = {a: o[:3].copy() for a, o in obs.items()}
        for _ in range(48):
            obs, *_ = env.step({a: np.full(4, 1.0 if a == "drone_1" else 0.0) for a in env.agents})
        climb, z, v, dt = (1.05**2 - 1) * 9.8, 0.0, 0.0, 1.6 / 16000
        for _ in range(16000):
            acc = climb - 0.04 * v - 0.04 * v * abs(v)
            z, v = z + v * dt + 0.5 * acc * dt * dt, v + acc * dt
        moved = {a: obs[a][:3] - start[a] for a in obs}
        assert np.all(moved["drone_0"] == 0) and np.all(moved["drone_2"] == 0), moved
        assert np.all(moved["drone_1"][:2] == 0) and moved["drone_1"][2] == pytest.approx(z, rel=2e-3), moved
