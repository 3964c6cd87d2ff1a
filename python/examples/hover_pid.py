"""Hover with quadsim's shipped cascaded PID, called from Python, on the rapier model.

The vehicle starts 1 m low and 20 degrees of yaw off; the PID runs every 4 ms (its period),
the model steps at 1 ms in between. Prints the state every second and the final error.

    python python/examples/hover_pid.py
"""

from pathlib import Path

import numpy as np

import quadsim

ROOT = Path(__file__).resolve().parents[2]
af = quadsim.Airframe.from_urdf(str(ROOT / "models" / "quadrotor.urdf"))
pid = quadsim.CascadedPid(af)
model = quadsim.Model("rapier", af, state=np.array([0, 0, 9.0, 0, 0, np.radians(20), 0, 0, 0, 0, 0, 0.0]))
target = [0.0, 0.0, 10.0]
dt = 0.001
per = round(pid.period_s / dt)
for k in range(round(10.0 / pid.period_s)):
    t = k * pid.period_s
    throttles = pid.update(t, model.state, target, 0.0)
    model.step_n(throttles, dt, per)
    if k % round(1.0 / pid.period_s) == 0:
        x, y, z = model.position_earth_m
        print(f"t = {t:4.1f} s  z = {z:7.4f} m  yaw = {np.degrees(model.attitude_rad[2]):7.3f} deg  throttles {np.round(throttles, 3)}")
err = np.linalg.norm(np.array(model.position_earth_m) - target)
print(f"after 10 s: {err * 1000:.2f} mm from the target, yaw {np.degrees(model.attitude_rad[2]):.3f} deg")
assert err < 0.01, "the PID did not hold hover"
