"""A short PPO training on quadsim/Hover-v0 with stable-baselines3 (as gym-pybullet-drones'
``learn.py`` does for HoverAviary, with only the environment id changed).

NOT run in CI: it needs stable-baselines3 and torch (``pip install stable-baselines3``) and
minutes of training. Run it by hand:

    python python/examples/ppo_hover.py
"""

import gymnasium
import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env

import quadsim  # noqa: F401  (registers quadsim/Hover-v0)

env = make_vec_env(lambda: gymnasium.make("quadsim/Hover-v0", model="full"), n_envs=4)
model = PPO("MlpPolicy", env, verbose=1)
model.learn(total_timesteps=200_000)

test = gymnasium.make("quadsim/Hover-v0", model="rapier")
obs, _ = test.reset(seed=0)
ret = 0.0
for _ in range(240):
    action, _ = model.predict(obs, deterministic=True)
    obs, reward, term, trunc, _ = test.step(action)
    ret += reward
    if term or trunc:
        break
print(f"return on rapier: {ret:.1f}; final position {np.round(obs[0, :3], 3)}")
