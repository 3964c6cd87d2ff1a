"""Eight cf2x with downwash under a PID, quadsim against gym-pybullet-drones' CtrlAviary, side
by side and interleaved (issue 18).

The same world on both sides: eight cf2x in two layers of four, at (±0.5, ±0.5) m and 1.0 m
and 1.8 m up, each holding its start under its PID at 240 Hz, the physics at 240 Hz, the
downwash on. The peer: ``CtrlAviary(num_drones=8, physics=Physics.PYB_DW, pyb_freq=240,
ctrl_freq=240)`` with one ``DSLPIDControl`` per drone, as its examples fly it. quadsim: the
``scenario`` command on a world scenario of the same vehicles under its cascaded PID
(``period_s`` = 1/240), on ``rapier`` (one world) and on ``full``, its own figure of the
simulation's time ("simulated in X s"; outputs every 0.5 s). The figure is physics steps per
second (a step of the whole world); each round runs the peer, then quadsim's two models, and
the medians over rounds are compared. Both sides are checked to fly: every vehicle ends
within 0.5 m of its start (the lower layer sinks in the upper one's wake, then climbs back).

Not a test: run it by hand, from the repository root, after ``cargo build --release``, in a
venv with gym-pybullet-drones' dependencies:

    GYM_PYBULLET_DRONES=/path/to/gym-pybullet-drones python python/benchmarks/bench_ctrl_aviary.py

``QUADSIM_SCENARIO`` is the scenario binary (default ``target/release/scenario``); ``ROUNDS``
(default 3) and ``PEER_STEPS`` (default 480, 2 s) change the defaults. Without
``GYM_PYBULLET_DRONES`` only quadsim's figures are printed.
"""

from __future__ import annotations

import csv
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

DT_S = 1.0 / 240.0
DURATION_S = 60.0
STARTS = [(x, y, z) for z in (1.0, 1.8) for x in (-0.5, 0.5) for y in (-0.5, 0.5)]


def scenario_text(model: str) -> str:
    lines = [
        'description = "8 cf2x in two layers under the cascaded PID at 240 Hz, downwash on"',
        'airframe = "cf2x"',
        f"dt_s = {DT_S!r}",
        "sample_s = 0.5",
        f"duration_s = {DURATION_S}",
        f'models = ["{model}"]',
        "[controller]",
        'kind = "cascaded_pid"',
        f"period_s = {DT_S!r}",
        "[downwash]",
        'model = "gym-pybullet-drones"',
    ]
    for k, (x, y, z) in enumerate(STARTS):
        lines += ["[[vehicle]]", f'name = "cf{k + 1}"', f"initial_position_m = [{x}, {y}, {z}]"]
    return "\n".join(lines) + "\n"


def quadsim_steps_per_s(binary: str, model: str, work: Path) -> float:
    """Physics steps per second of one run of the world on `model`, by its own clock."""
    file = work / f"ca8_{model}.toml"
    file.write_text(scenario_text(model))
    out = work / f"out_{model}"
    p = subprocess.run([binary, str(file), "--quiet", "--out", str(out)], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"scenario failed: {p.stderr}")
    seconds = float(re.search(r"simulated in ([0-9.]+) s", p.stdout).group(1))
    with open(out / f"ca8_{model}.csv") as f:
        rows = list(csv.DictReader(f))
    for k, start in enumerate(STARTS):
        last = [r for r in rows if r["vehicle"] == f"cf{k + 1}"][-1]
        off = max(abs(float(last[c]) - s) for c, s in zip("xyz", start))
        assert off < 0.5, f"quadsim {model}: cf{k + 1} ended {off} m from its start"
    return round(DURATION_S / DT_S) / seconds


def peer_steps_per_s(steps: int) -> float:
    import numpy as np
    from gym_pybullet_drones.control.DSLPIDControl import DSLPIDControl
    from gym_pybullet_drones.envs.CtrlAviary import CtrlAviary
    from gym_pybullet_drones.utils.enums import DroneModel, Physics

    xyz = np.array(STARTS)
    env = CtrlAviary(drone_model=DroneModel.CF2X, num_drones=8, initial_xyzs=xyz,
                     physics=Physics.PYB_DW, pyb_freq=240, ctrl_freq=240, gui=False)
    ctrl = [DSLPIDControl(drone_model=DroneModel.CF2X) for _ in STARTS]
    obs, _ = env.reset(seed=0)
    action = np.zeros((8, 4))
    t = time.perf_counter()
    for _ in range(steps):
        obs, _, _, _, _ = env.step(action)
        for j in range(8):
            action[j, :], _, _ = ctrl[j].computeControlFromState(
                control_timestep=env.CTRL_TIMESTEP, state=obs[j], target_pos=xyz[j], target_rpy=np.zeros(3))
    seconds = time.perf_counter() - t
    off = np.abs(obs[:, :3] - xyz).max()
    env.close()
    assert off < 0.5, f"CtrlAviary: a drone ended {off} m from its start"
    return steps / seconds


def main() -> None:
    binary = os.environ.get("QUADSIM_SCENARIO", "target/release/scenario")
    rounds = int(os.environ.get("ROUNDS", "3"))
    peer_steps = int(os.environ.get("PEER_STEPS", "480"))
    root = os.environ.get("GYM_PYBULLET_DRONES")
    if root:
        sys.path.insert(0, root)
    else:
        print("GYM_PYBULLET_DRONES is not set: no CtrlAviary to compare with", file=sys.stderr)
    rates: dict = {k: [] for k in ["CtrlAviary", "rapier", "full"]}
    with tempfile.TemporaryDirectory() as d:
        for _ in range(rounds):
            if root:
                rates["CtrlAviary"].append(peer_steps_per_s(peer_steps))
            for model in ("rapier", "full"):
                rates[model].append(quadsim_steps_per_s(binary, model, Path(d)))
    print(f"8 cf2x, downwash, PID at 240 Hz; machine: {os.cpu_count()} cores; {rounds} interleaved rounds")
    med = {k: statistics.median(v) for k, v in rates.items() if v}
    for k, v in med.items():
        print(f"  {k:10s} {v:10.0f} physics steps/s ({8 * v:10.0f} vehicle-steps/s)")
    if "CtrlAviary" in med:
        for k in ("rapier", "full"):
            print(f"  quadsim {k} is {med[k] / med['CtrlAviary']:.0f}x CtrlAviary")


if __name__ == "__main__":
    main()
