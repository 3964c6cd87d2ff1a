"""quadsim's minimum-snap trajectory and SE(3) controller against RotorPy's (issue 34), run
side by side: RotorPy 3.0 comes from PyPI into CI's Python environment (``.ci/run``)."""

import numpy as np
import pytest
from rotorpy.controllers.quadrotor_control import SE3Control
from rotorpy.trajectories.minsnap import MinSnap as RotorPyMinSnap
from rotorpy.vehicles.crazyflie_params import quad_params

import quadsim

WAYPOINTS = np.array(
    [[0.0, 0.0, 1.0], [1.5, 0.5, 1.2], [2.5, 2.0, 1.0], [1.0, 3.0, 1.5], [-0.5, 2.0, 1.0], [0.0, 0.5, 1.3]]
)
YAW = np.array([0.0, 0.4, 1.2, 2.0, 1.0, -0.3])


def test_minsnap_gives_rotorpys_trajectory_to_its_solvers_tolerance():
    # The same waypoints, headings and average speed (RotorPy times a segment by its length
    # over v_avg), its velocity bound lifted so that only the equality-constrained minimum
    # remains: every 1 ms, each derivative to snap and the heading's to its second agree with
    # RotorPy's within 1e-9 of that derivative's largest value (measured: 4e-13 to 3e-12).
    # Without inequalities cvxopt's interior point solves the KKT system of the equality-
    # constrained problem in its first Newton step, so what is left is the rounding of two
    # factorisations of systems whose condition numbers reach 1e8; a different cost (min
    # jerk) or a missing continuity moves them by percent.
    theirs = RotorPyMinSnap(WAYPOINTS, yaw_angles=YAW, v_max=1e6, v_avg=1.5, yaw_rate_max=1e6, verbose=False)
    ours = quadsim.MinSnap(WAYPOINTS, speed=1.5, yaw=YAW)
    np.testing.assert_allclose(ours.knots, theirs.t_keyframes, rtol=1e-14)
    keys = ["x", "x_dot", "x_ddot", "x_dddot", "x_ddddot", "yaw", "yaw_dot", "yaw_ddot"]
    t = np.arange(0.0, ours.knots[-1], 0.001)
    a = {k: np.array([np.atleast_1d(ours.sample(s)[k]) for s in t]) for k in keys}
    b = {k: np.array([np.atleast_1d(theirs.update(s)[k]) for s in t]) for k in keys}
    worst = {}
    for k in keys:
        scale = np.abs(b[k]).max()
        worst[k] = np.abs(a[k] - b[k]).max() / scale
    print("largest difference relative to scale:", {k: f"{v:.1e}" for k, v in worst.items()})
    for k in keys:
        assert worst[k] < 1e-9, (k, worst[k])


def test_se3_gives_rotorpys_thrust_and_moments_on_seeded_states():
    # RotorPy's SE3Control and quadsim's Se3Controller with RotorPy's gains, its heading-rate
    # feed-forward, no rotor-drag feed-forward (RotorPy's has none) and its Crazyflie (quadsim's I_zz = 2.86e-5 kg m² in both: RotorPy's 2.89e-5
    # exceeds I_xx + I_yy, which quadsim refuses), on 1,000 seeded states and flat outputs:
    # the same thrust and moments to 1e-12 relative (measured 3e-14: both are a few dozen
    # floating-point operations in double precision from the same inputs, in another order).
    params = dict(quad_params)
    params["Izz"] = 2.86e-5
    theirs = SE3Control(params)
    ours = quadsim.Se3Controller(
        quadsim.Airframe.builtin("crazyflie"), feed_forward="yaw_rate", rotor_drag=False
    )
    rng = np.random.default_rng(34)
    worst_thrust = worst_moment = 0.0
    for _ in range(1000):
        q_xyzw = rng.normal(size=4)
        q_xyzw /= np.linalg.norm(q_xyzw)
        state = {
            "x": rng.uniform(-1, 1, 3),
            "v": rng.uniform(-2, 2, 3),
            "q": q_xyzw,
            "w": rng.uniform(-5, 5, 3),
        }
        flat = {
            "x": rng.uniform(-1, 1, 3),
            "x_dot": rng.uniform(-2, 2, 3),
            "x_ddot": rng.uniform(-5, 5, 3),
            "x_dddot": rng.uniform(-10, 10, 3),
            "x_ddddot": rng.uniform(-50, 50, 3),
            "yaw": rng.uniform(-np.pi, np.pi),
            "yaw_dot": rng.uniform(-2, 2),
            "yaw_ddot": rng.uniform(-5, 5),
        }
        want = theirs.update(0.0, state, flat)
        q_wxyz = np.array([q_xyzw[3], q_xyzw[0], q_xyzw[1], q_xyzw[2]])
        thrust, moment = ours.wrench(state["x"], state["v"], q_wxyz, state["w"], flat)
        worst_thrust = max(worst_thrust, abs(thrust - want["cmd_thrust"]) / abs(want["cmd_thrust"]))
        scale = np.abs(want["cmd_moment"]).max()
        worst_moment = max(worst_moment, np.abs(moment - want["cmd_moment"]).max() / scale)
    print(f"thrust {worst_thrust:.1e}, moment {worst_moment:.1e} relative")
    assert worst_thrust < 1e-12 and worst_moment < 1e-12, (worst_thrust, worst_moment)


def test_bad_trajectories_and_gains_raise_named_errors():
    cases = [
        (lambda: quadsim.MinSnap(WAYPOINTS[:1], speed=1.0), "waypoints_m: needs 2"),
        (lambda: quadsim.MinSnap(WAYPOINTS[:2], times=[0.0, 0.0]), r"times_s\[1\]"),
        (lambda: quadsim.MinSnap(WAYPOINTS[:2]), "exactly one of times"),
        (lambda: quadsim.MinSnap(WAYPOINTS[:2], speed=1.0, times=[0.0, 1.0]), "exactly one of times"),
        (lambda: quadsim.MinSnap(np.zeros((2, 2)), speed=1.0), r"shape \(n, 3\)"),
        (lambda: quadsim.MinSnap(WAYPOINTS[[0, 1, 1]], speed=1.0), "repeats"),
        (lambda: quadsim.Se3Controller(quadsim.Airframe.builtin("crazyflie"), kp_att=-1.0), "kp_att"),
        (lambda: quadsim.Se3Controller(quadsim.Airframe.builtin("crazyflie"), feed_forward="magic"), "feed_forward"),
    ]
    for call, pattern in cases:
        with pytest.raises(ValueError, match=pattern) as e:
            call()
        assert "panicked" not in str(e.value)
