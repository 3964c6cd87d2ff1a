"""Gymnasium environments: gym-pybullet-drones' ``HoverAviary`` task on quadsim's models.

``gymnasium.make("quadsim/Hover-v0", model="full")`` (or ``HoverEnv(...)``) takes HoverAviary's
keyword arguments where they mean the same (``pyb_freq=240``, ``ctrl_freq=30``, ``obs="kin"``,
``act="rpm"``; ``initial_xyzs``, ``initial_rpys``) plus ``model`` ('rapier' by default, or
'full', 'nonlinear', 'linear'), ``airframe`` (an ``Airframe``, a URDF path or a built-in
airframe's name; default gym-pybullet-drones' cf2x, built into the package) and ``ground`` (default: a ground plane for rapier, none for the others).
Observations, action bounds, reward, termination and truncation are HoverAviary's; the
stepping runs in Rust (``HoverCore``), one call per environment step.
"""

from __future__ import annotations

import os
from typing import Any, Optional

import gymnasium
import numpy as np
from gymnasium import spaces

from ._quadsim import Airframe, HoverBatch, HoverConfig, HoverCore, MultiHoverCore

_ACTS = ("rpm", "one_d_rpm", "throttle")


def _airframe(airframe: Any) -> Optional[Airframe]:
    """An ``Airframe`` as given; else a URDF file that exists; else a built-in name (``cf2x``);
    ``None`` stays ``None``: ``HoverConfig`` then takes HoverAviary's cf2x."""
    if airframe is None or isinstance(airframe, Airframe):
        return airframe
    path = os.fspath(airframe)
    if not os.path.exists(path) and path.removesuffix(".urdf") in Airframe.builtin_names():
        return Airframe.builtin(path)
    return Airframe.from_urdf(path)


def _act_name(act: Any) -> str:
    # HoverAviary's ActionType enum values are these strings; accept the enum too.
    name = getattr(act, "value", act)
    if name not in _ACTS:
        raise ValueError(f"unknown act {act!r}; known: {', '.join(_ACTS)}")
    return name


def _obs_name(obs: Any) -> str:
    name = getattr(obs, "value", obs)
    if name != "kin":
        raise ValueError(f"obs {obs!r} is not supported: quadsim offers the kinematic observation 'kin'")
    return name


def _first3(values: Optional[Any]) -> Optional[list]:
    """The first three numbers of an (N, 3) or (3,) array, as HoverAviary's initial_xyzs."""
    if values is None:
        return None
    return [float(v) for v in np.asarray(values, dtype=float).reshape(-1)[:3]]


def _physics_name(physics: Any) -> Optional[str]:
    # gym-pybullet-drones' Physics enum values are these strings; accept the enum too.
    return None if physics is None else str(getattr(physics, "value", physics))


def _config(model, airframe, ground, pyb_freq, ctrl_freq, obs, act, initial_xyzs, initial_rpys, initial_xyz_noise_m, physics=None):
    """The checked settings both environments share, as one ``HoverConfig`` (checked in Rust)."""
    _obs_name(obs)
    return HoverConfig(
        model, _airframe(airframe), ground, _act_name(act), int(pyb_freq), int(ctrl_freq),
        _first3(initial_xyzs), _first3(initial_rpys), float(initial_xyz_noise_m),
        _physics_name(physics),
    )


_PHYSICS_DOC = """
    ``physics`` picks the forces, by gym-pybullet-drones' ``Physics`` names (default: "pyb" for
    its airframes, as HoverAviary; "quadsim" for any other):

    - "pyb": thrust ``kf rpm²`` and reaction torque ``km rpm²``, with PyBullet's default body
      damping (0.04 linear and angular, which gym-pybullet-drones leaves on), g = 9.8 m/s².
    - "pyb_drag": plus ``BaseAviary._drag`` (``-Σω · drag_coeff · v``), g = 9.8.
    - "pyb_gnd": plus ``BaseAviary._groundEffect`` (``gnd_eff_coeff``, ``prop_radius``), g = 9.8.
    - "pyb_dw": plus downwash from other vehicles: with one vehicle, none (as "pyb"), g = 9.8.
    - "pyb_gnd_drag_dw": ground effect, drag and downwash, g = 9.8.
    - "quadsim": quadsim's reading of the airframe (rotor drag and inflow from the drag
      coefficients, motor lag where it has one, no damping), g = 9.80665 m/s².

    Where the pyb modes still differ from gym-pybullet-drones: rapier's integrator and ground
    contact are not Bullet's (the analytic models integrate with RK4 and have no ground), and
    the drag of the first physics step of a control step uses the current action, not the
    previous one. Flown on rapier from HoverAviary's start, they follow its recorded
    trajectories within about 3% and truncate at the same step (docs/gym-pybullet-drones.md).
"""


def _spaces(core_obs: int, act: str, act_size: int, buffer: int, drones: int = 1):
    """BaseRLAviary's kinematic observation and action spaces, a row per drone."""
    lo = np.full((drones, 12), -np.inf, dtype=np.float32)
    lo[:, 2] = 0.0
    hi = np.full((drones, 12), np.inf, dtype=np.float32)
    a_lo, a_hi = (0.0, 1.0) if act == "throttle" else (-1.0, 1.0)
    lo = np.hstack([lo, np.full((drones, buffer * act_size), a_lo, dtype=np.float32)])
    hi = np.hstack([hi, np.full((drones, buffer * act_size), a_hi, dtype=np.float32)])
    assert lo.shape[1] == core_obs
    obs_space = spaces.Box(low=lo, high=hi, dtype=np.float32)
    act_space = spaces.Box(
        low=np.full((drones, act_size), a_lo, dtype=np.float32),
        high=np.full((drones, act_size), a_hi, dtype=np.float32),
        dtype=np.float32,
    )
    return obs_space, act_space


class HoverEnv(gymnasium.Env):
    """Hover at (0, 0, 1) from a start on the ground: HoverAviary's task, shapes and reward."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        model: str = "rapier",
        airframe: Any = None,
        ground: Optional[bool] = None,
        pyb_freq: int = 240,
        ctrl_freq: int = 30,
        obs: Any = "kin",
        act: Any = "rpm",
        initial_xyzs: Optional[Any] = None,
        initial_rpys: Optional[Any] = None,
        initial_xyz_noise_m: float = 0.0,
        physics: Any = None,
    ):
        super().__init__()
        config = _config(model, airframe, ground, pyb_freq, ctrl_freq, obs, act, initial_xyzs, initial_rpys, initial_xyz_noise_m, physics)
        self.physics = config.physics
        self.act_type, self.airframe = _act_name(act), config.airframe
        self._core = HoverCore(config)
        self.observation_space, self.action_space = _spaces(
            self._core.obs_size, self.act_type, self._core.act_size, int(ctrl_freq) // 2
        )
        self.model_kind = model
        if type(self).step is HoverEnv.step:
            # The Rust method itself, bound on the instance: one Python frame less per step
            # (about 5 % of a `full` step). A subclass that overrides `step` keeps its own.
            self.step = self._core.step_env

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        # The start's noise (initial_xyz_noise_m) comes from a ChaCha8 stream seeded here.
        core_seed = None if seed is None else int(seed)
        if core_seed is None and not getattr(self, "_seeded", False):
            core_seed = int(self.np_random.integers(0, 2**63 - 1))
        self._seeded = True
        obs = self._core.reset(core_seed)
        return obs.reshape(1, -1), {}

    def step(self, action):
        # One call into Rust: the action checked, the physics steps, observation, reward, flags.
        return self._core.step_env(action)

    @property
    def state(self) -> np.ndarray:
        """The model's state (12,): x y z phi theta psi u v w p q r."""
        return self._core.state


HoverEnv.__doc__ += _PHYSICS_DOC


class HoverVectorEnv(gymnasium.vector.VectorEnv):
    """``num_envs`` copies of :class:`HoverEnv` stepped in Rust in one call (in parallel, the
    GIL released), each auto-reset on the step after its episode ends (next-step mode).
    Environment ``i`` is seeded with ``seed + i``."""

    metadata = {"autoreset_mode": gymnasium.vector.AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int,
        model: str = "rapier",
        airframe: Any = None,
        ground: Optional[bool] = None,
        pyb_freq: int = 240,
        ctrl_freq: int = 30,
        obs: Any = "kin",
        act: Any = "rpm",
        initial_xyzs: Optional[Any] = None,
        initial_rpys: Optional[Any] = None,
        initial_xyz_noise_m: float = 0.0,
        threads: Optional[int] = None,
        physics: Any = None,
    ):
        config = _config(model, airframe, ground, pyb_freq, ctrl_freq, obs, act, initial_xyzs, initial_rpys, initial_xyz_noise_m, physics)
        self.physics = config.physics
        self.act_type, self.airframe = _act_name(act), config.airframe
        self._batch = HoverBatch(int(num_envs), config, threads)
        self.num_envs = int(num_envs)
        self.single_observation_space, self.single_action_space = _spaces(
            self._batch.obs_size, self.act_type, self._batch.act_size, int(ctrl_freq) // 2
        )
        self.observation_space = gymnasium.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gymnasium.vector.utils.batch_space(self.single_action_space, self.num_envs)

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        if seed is None:
            seed = int(np.random.SeedSequence().generate_state(1, dtype=np.uint64)[0] >> 1)
        obs = self._batch.reset(int(seed))
        return obs.reshape(self.num_envs, 1, -1), {}

    def step(self, actions):
        a = np.asarray(actions, dtype=np.float64).reshape(self.num_envs, -1)
        obs, rewards, terminated, truncated = self._batch.step(a)
        return obs.reshape(self.num_envs, 1, -1), rewards, terminated, truncated, {}

    @property
    def states(self) -> np.ndarray:
        """Every environment's model state, (num_envs, 12)."""
        return self._batch.states


class MultiHoverEnv(gymnasium.Env):
    """gym-pybullet-drones' ``MultiHoverAviary`` task: ``num_drones`` drones in one world
    (one rapier world, or each drone's ``full`` model), drone i to hover 1/(i+1) m above its
    start. Observation (num_drones, 12 + buffer) and action (num_drones, 4) as
    MultiHoverAviary's with ``obs="kin"``; the reward is the sum of each drone's
    ``max(0, 2 - |target - p|⁴)``; terminated when the distances sum to under 1e-4 m;
    truncated when a drone leaves |x|, |y| <= 2 m, z <= 2 m or tilts past 0.4 rad, or after
    8 s. With ``physics="pyb_dw"`` (or "pyb_gnd_drag_dw") the drones feel each other's
    downwash. ``model`` is "rapier" (default) or "full"; the other keywords are
    :class:`HoverEnv`'s, and ``initial_xyzs`` is (num_drones, 3) (default
    MultiHoverAviary's: drone i at x = y = 4 i L, L the arm)."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        model: str = "rapier",
        num_drones: int = 2,
        airframe: Any = None,
        ground: Optional[bool] = None,
        pyb_freq: int = 240,
        ctrl_freq: int = 30,
        obs: Any = "kin",
        act: Any = "rpm",
        initial_xyzs: Optional[Any] = None,
        initial_rpys: Optional[Any] = None,
        physics: Any = None,
    ):
        super().__init__()
        config = _config(model, airframe, ground, pyb_freq, ctrl_freq, obs, act, None, initial_rpys, 0.0, physics)
        xyzs = None
        if initial_xyzs is not None:
            xyzs = [[float(v) for v in row] for row in np.asarray(initial_xyzs, dtype=float).reshape(-1, 3)]
        self.physics = config.physics
        self.act_type, self.airframe = _act_name(act), config.airframe
        self._core = MultiHoverCore(config, int(num_drones), xyzs)
        self.num_drones = self._core.num_drones
        self.observation_space, self.action_space = _spaces(
            self._core.obs_size, self.act_type, self._core.act_size, int(ctrl_freq) // 2, self.num_drones
        )
        self.model_kind = model
        if type(self).step is MultiHoverEnv.step:
            # The Rust method itself, bound on the instance: one Python frame less per step.
            self.step = self._core.step_env

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        # MultiHoverAviary's starts have no noise: the seed changes nothing.
        return self._core.reset(), {}

    def step(self, action):
        # One call into Rust: the actions checked, the physics steps, observation, reward.
        return self._core.step_env(action)

    @property
    def states(self) -> np.ndarray:
        """The drones' states (num_drones, 12): x y z phi theta psi u v w p q r."""
        return self._core.states

    @property
    def targets(self) -> np.ndarray:
        """The drones' targets (num_drones, 3), m."""
        return self._core.targets


MultiHoverEnv.__doc__ += _PHYSICS_DOC


def register_envs() -> None:
    """Registers ``quadsim/Hover-v0`` (and its vector form) and ``quadsim/MultiHover-v0``
    with Gymnasium."""
    if "quadsim/Hover-v0" not in gymnasium.registry:
        gymnasium.register(
            id="quadsim/Hover-v0",
            entry_point="quadsim.gym:HoverEnv",
            vector_entry_point="quadsim.gym:HoverVectorEnv",
        )
    if "quadsim/MultiHover-v0" not in gymnasium.registry:
        gymnasium.register(id="quadsim/MultiHover-v0", entry_point="quadsim.gym:MultiHoverEnv")


HoverVectorEnv.__doc__ += _PHYSICS_DOC
