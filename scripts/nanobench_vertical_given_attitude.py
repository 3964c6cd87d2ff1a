#!/usr/bin/env python3
"""What limits the vertical prediction at 0.5 s on the vendored NanoBench flights: the thrust
map, or the attitude it is tilted by?

`flightlog fit`'s default fit of the built-in `crazyflie` predicts vz at 0.5 s worse than holding
it (docs/flightlog.md). This script takes the attitude out of the question: it integrates the
vertical acceleration that the logged PWM and battery voltage give through Bitcraze's command
map (the same cubic as src/airframe's `crazyflie`), tilted by the *measured* (Vicon) attitude,
over 0.5 s from every in-flight sample, and sets its RMSE beside hold's on the held-out flights.
One factor, the felt acceleration per newton of map thrust, is fitted by least squares on the
training flights (the default fit's `thrust_scale`, over the mass).

If this beats hold, the thrust map is good enough and the 0.5 s vz error is the attitude's
drift, open loop.

    python3 scripts/nanobench_vertical_given_attitude.py

Needs numpy and pyarrow. Reads data/nanobench/ only.
"""
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

DATA = Path(__file__).resolve().parent.parent / "data" / "nanobench"
# Bitcraze's thrust (N) per rotor of the voltage the PWM puts across the motor (V).
CUBIC = [-0.014830744918356092, 0.04724465241828281, -0.01847364358025878, 0.005960923942142]
G_MPS2 = 9.81
HORIZON_STEPS = 50  # 0.5 s at NanoBench's 100 Hz
TRAIN = ["B2_circle_slow_rep1", "B2_circle_medium_rep1", "B3_figure8_slow_rep1",
         "B3_figure8_medium_rep1", "B8_star_slow_rep1", "B8_star_medium_rep1"]
TEST = ["B2_circle_fast_rep1", "B3_figure8_fast_rep1", "B7_oval_fast_rep1", "B8_star_fast_rep1"]


def load(name):
    t = pq.read_table(DATA / f"{name}.parquet").to_pandas()
    pwm = t[[f"motor_motor_m{i}" for i in range(1, 5)]].to_numpy()
    volts = t["pwr_pm_vbat"].to_numpy()[:, None] * pwm / 65535.0
    thrust_n = np.clip(sum(c * volts**k for k, c in enumerate(CUBIC)), 0.0, None).sum(axis=1)
    qx, qy, qz, qw = (t[c].to_numpy() for c in ("qx", "qy", "qz", "qw"))
    body_z_up = 1.0 - 2.0 * (qx**2 + qy**2)  # world z of the body's z axis
    flying = np.flatnonzero(t["pz"].to_numpy() > 0.15)
    window = slice(flying[0] + 100, flying[-1] - 100)  # a second inside take-off and landing
    return t["t"].to_numpy(), t["vz"].to_numpy(), thrust_n * body_z_up, window


def main() -> None:
    num = den = 0.0
    for name in TRAIN:
        t, vz, thrust_up, w = load(name)
        az_felt = np.gradient(vz, t)[w] + G_MPS2
        num += thrust_up[w] @ az_felt
        den += thrust_up[w] @ thrust_up[w]
    accel_per_newton = num / den
    print(f"fitted on {len(TRAIN)} training flights: {accel_per_newton:.2f} m/s^2 per N of map thrust")
    err, hold = [], []
    for name in TEST:
        t, vz, thrust_up, w = load(name)
        dt = np.diff(t).mean()
        az = accel_per_newton * thrust_up - G_MPS2
        integral = np.concatenate([[0.0], np.cumsum(az) * dt])
        starts = np.arange(w.start, w.stop - HORIZON_STEPS)
        ends = starts + HORIZON_STEPS
        err.append(vz[starts] + integral[ends] - integral[starts] - vz[ends])
        hold.append(vz[starts] - vz[ends])
    rmse = lambda e: float(np.sqrt(np.mean(np.square(np.concatenate(e)))))
    print(f"held out ({', '.join(TEST)}), vz at 0.5 s, RMSE over "
          f"{sum(map(len, err))} start points:")
    print(f"  map thrust tilted by the measured attitude: {rmse(err):.3f} m/s")
    print(f"  hold:                                       {rmse(hold):.3f} m/s")


if __name__ == "__main__":
    main()
