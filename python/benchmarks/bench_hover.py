"""quadsim's HoverEnv against gym-pybullet-drones' HoverAviary, side by side and interleaved.

Each round runs HoverAviary, then HoverEnv on 'full' and on 'rapier', for whole episodes at
HoverAviary's defaults (240 Hz physics, 30 Hz control: 8 physics steps per environment step),
zero action (hover RPM). Each episode ends by truncation at 8 s, 242 steps in both, and is
followed by a reset, as in training. The figures are the median over rounds of each one's time
per step, with the resets and without them, and the ratios of the medians. Then the vector
environment (N = 1024, every core; at hover and with random actions), and the per-call
overhead of ``Model.step``.

Not a test: run it by hand, on a quiet machine, from the repository root:

    python -m venv /tmp/bench && /tmp/bench/bin/pip install ./python pybullet scipy pillow \\
        matplotlib transforms3d 'setuptools<81'
    GYM_PYBULLET_DRONES=/path/to/gym-pybullet-drones /tmp/bench/bin/python python/benchmarks/bench_hover.py

``PHYSICS`` picks the physics modes, comma-separated (default ``pyb``; for example
``PHYSICS=pyb,pyb_drag,pyb_gnd``): each runs HoverAviary and HoverEnv with that ``physics``.

``GYM_PYBULLET_DRONES`` is the folder of the peer's source (a clone of utiasDSL/gym-pybullet-drones,
the folder that holds ``gym_pybullet_drones/``). Without it, only quadsim's figures are printed.
"""

from __future__ import annotations

import os
import statistics
import sys
import time

import numpy as np

import quadsim
from quadsim.gym import HoverEnv, HoverVectorEnv


def per_step(env, episodes: int) -> tuple:
    """Seconds per environment step over `episodes` whole episodes, zero action: (with the
    resets, as a training loop runs them; the steps alone). Both environments end an episode
    at the same 8 s (242 steps at 30 Hz), so each pays one reset per 242 steps."""
    env.reset(seed=0)
    action = np.zeros((1, 4), np.float32)
    steps, done, in_resets = 0, 0, 0.0
    t = time.perf_counter()
    while done < episodes:
        _, _, term, trunc, _ = env.step(action)
        steps += 1
        if term or trunc:
            r = time.perf_counter()
            env.reset()
            in_resets += time.perf_counter() - r
            done += 1
    total = time.perf_counter() - t
    return total / steps, (total - in_resets) / steps


def bench_mode(mode: str, HoverAviary, rounds: int, episodes: int) -> None:
    """HoverAviary and HoverEnv on 'full' and 'rapier', both with physics `mode`."""
    envs = {
        "full": HoverEnv(model="full", physics=mode),
        "rapier": HoverEnv(model="rapier", physics=mode),
    }
    # Check the state the benchmark claims: at hover RPM the vehicle stays within 1 cm of its
    # start (on the ground on rapier; 'full' has no ground and hovers where it starts), except
    # that ground effect lifts it: then it climbs.
    for name, env in envs.items():
        env.reset(seed=0)
        for _ in range(30):
            env.step(np.zeros((1, 4), np.float32))
        z = env.state[2]
        if "gnd" in mode:
            assert z > 0.1125, f"{mode}, {name}: z = {z}, ground effect did not lift it"
        else:
            assert abs(z - 0.1125) < 0.01, f"{mode}, {name}: z = {z}, not hovering at its start"
    peer = None
    if HoverAviary is not None:
        from gym_pybullet_drones.utils.enums import Physics

        peer = HoverAviary(physics=Physics(mode))
    times: dict = {k: [] for k in ["HoverAviary", "full", "rapier"]}
    for _ in range(rounds):
        if peer is not None:
            # A tenth of the episodes (at least 2): HoverAviary is about 100x slower.
            times["HoverAviary"].append(per_step(peer, max(episodes // 10, 2)))
        for name, env in envs.items():
            times[name].append(per_step(env, episodes))
    print(f"physics={mode!r}, machine: {os.cpu_count()} cores; {rounds} interleaved rounds")
    med = {}
    for i, what in enumerate(["with resets (as in training)", "steps alone"]):
        med[what] = {k: statistics.median(t[i] for t in v) for k, v in times.items() if v}
        print(f" {what}:")
        for k, v in med[what].items():
            print(f"  {k:12s} {v * 1e6:9.2f} µs per environment step  ({1 / v:10.0f} steps/s)")
        if "HoverAviary" in med[what]:
            for k in ["full", "rapier"]:
                ratio = med[what]["HoverAviary"] / med[what][k]
                print(f"  HoverEnv(model={k!r}) is {ratio:.1f}x HoverAviary")


def main() -> None:
    rounds = int(os.environ.get("ROUNDS", "7"))
    episodes = int(os.environ.get("EPISODES", "20"))
    peer = os.environ.get("GYM_PYBULLET_DRONES")
    HoverAviary = None
    if not peer:  # the peer is optional: without it, quadsim's figures only
        print(
            "GYM_PYBULLET_DRONES is not set: no HoverAviary to compare with. Set it to the folder "
            "of gym-pybullet-drones' source (the one holding gym_pybullet_drones/).",
            file=sys.stderr,
        )
    else:
        sys.path.insert(0, peer)
        try:
            from gym_pybullet_drones.envs.HoverAviary import HoverAviary
        except ImportError as e:
            sys.exit(f"GYM_PYBULLET_DRONES={peer}: gym_pybullet_drones not importable from there ({e})")

    modes = os.environ.get("PHYSICS", "pyb").split(",")
    for mode in modes:
        bench_mode(mode, HoverAviary, rounds, episodes)

    n = 1024
    for model in ["full", "rapier"]:
        venv = HoverVectorEnv(n, model=model)
        venv.reset(seed=0)
        actions = np.zeros((n, 1, 4), np.float32)
        reps = 20 if model == "full" else 5
        venv.step(actions)
        start = venv._batch.states[:, :3].copy()
        t = time.perf_counter()
        for _ in range(reps):
            venv.step(actions)
        dt = (time.perf_counter() - t) / reps
        # Hover RPM holds every vehicle where it started (on rapier: in shared worlds).
        drift = np.abs(venv._batch.states[:, :3] - start).max()
        assert drift < 0.01, f"vector env {model}: the vehicles moved {drift} m at hover RPM"
        print(
            f"  vector env, N = {n}, {model}: {n / dt:12.0f} environment steps/s, "
            f"{8 * n / dt:12.0f} vehicle physics steps/s"
        )
        # Random actions (±0.3 of the action range, seeded, eight batches in turn): every
        # vehicle tilts and wanders, as early in training.
        venv.reset(seed=0)
        rng = np.random.default_rng(0)
        batches = [rng.uniform(-0.3, 0.3, (n, 1, 4)).astype(np.float32) for _ in range(8)]
        start = venv._batch.states[:, :3].copy()
        t = time.perf_counter()
        for a in batches:
            venv.step(a)
        dt = (time.perf_counter() - t) / len(batches)
        moved = np.abs(venv._batch.states[:, :3] - start).max(axis=1).min()
        assert moved > 1e-4, f"vector env {model}: a vehicle stayed within {moved} m under random actions"
        print(
            f"  vector env, N = {n}, {model}, random actions: {n / dt:12.0f} environment steps/s, "
            f"{8 * n / dt:12.0f} vehicle physics steps/s"
        )

    af = quadsim.Airframe.from_urdf(os.path.join(os.path.dirname(__file__), "..", "..", "models", "quadrotor.urdf"))
    m = quadsim.Model("full", af)
    trim = af.hover_trim()
    calls = 200_000
    t = time.perf_counter()
    for _ in range(calls):
        m.step(trim, 0.001)
    one = (time.perf_counter() - t) / calls
    t = time.perf_counter()
    m.step_n(trim, 0.001, calls)
    inner = (time.perf_counter() - t) / calls
    print(f"  Model.step from Python: {one * 1e6:.3f} µs per call, of which the step itself "
          f"{inner * 1e6:.3f} µs: overhead {(one - inner) * 1e6:.3f} µs")


if __name__ == "__main__":
    main()
