"""A PettingZoo ``ParallelEnv`` of gym-pybullet-drones' ``MultiHoverAviary`` task:
``quadsim.pettingzoo.parallel_env(num_drones=2, model="rapier", ...)`` takes
:class:`quadsim.gym.MultiHoverEnv`'s keywords. The agents are ``drone_0`` .. ``drone_{N-1}``;
each observes its own row of MultiHoverAviary's observation and sends its own row of the
action. MultiHoverAviary has one reward for the team: every agent receives it. The episode
ends for all agents together (terminated or truncated), and ``agents`` is then empty.

Needs the ``pettingzoo`` package (``pip install pettingzoo``).
"""

from __future__ import annotations

import functools
from typing import Any, Optional

import numpy as np
from gymnasium import spaces

try:
    from pettingzoo import ParallelEnv
except ImportError as e:  # pragma: no cover - the message is the point
    raise ImportError("quadsim.pettingzoo needs the pettingzoo package: pip install pettingzoo") from e

from .gym import MultiHoverEnv


class MultiHoverParallelEnv(ParallelEnv):
    """MultiHoverAviary's task as a PettingZoo parallel environment (see the module text)."""

    metadata = {"render_modes": [], "name": "quadsim_multi_hover_v0"}

    def __init__(self, **kwargs: Any):
        self._env = MultiHoverEnv(**kwargs)
        n = self._env.num_drones
        self.possible_agents = [f"drone_{i}" for i in range(n)]
        self.agents: list[str] = []
        obs, act = self._env.observation_space, self._env.action_space
        self._obs_space = spaces.Box(low=obs.low[0], high=obs.high[0], dtype=np.float32)
        self._act_space = spaces.Box(low=act.low[0], high=act.high[0], dtype=np.float32)

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_space

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent: str) -> spaces.Box:
        return self._act_space

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        obs, _ = self._env.reset(seed=seed, options=options)
        self.agents = list(self.possible_agents)
        return (
            {a: obs[i] for i, a in enumerate(self.agents)},
            {a: {} for a in self.agents},
        )

    def step(self, actions: dict):
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise ValueError(f"no action for {', '.join(missing)}")
        a = np.stack([np.asarray(actions[agent], dtype=np.float64) for agent in self.possible_agents])
        obs, reward, terminated, truncated, _ = self._env.step(a)
        agents = self.agents
        out = (
            {x: obs[i] for i, x in enumerate(agents)},
            {x: float(reward) for x in agents},
            {x: bool(terminated) for x in agents},
            {x: bool(truncated) for x in agents},
            {x: {} for x in agents},
        )
        if terminated or truncated:
            self.agents = []
        return out

    def state(self) -> np.ndarray:
        """Every drone's model state (num_drones, 12)."""
        return self._env.states

    def close(self) -> None:
        pass


def parallel_env(**kwargs: Any) -> MultiHoverParallelEnv:
    """The task as a PettingZoo ``ParallelEnv``; ``kwargs`` as :class:`quadsim.gym.MultiHoverEnv`."""
    return MultiHoverParallelEnv(**kwargs)
