"""quadsim.design_lqr (issue 20): the motor-aware LQR, checked against scipy's Riccati solver,
and the analysis of the loop that will fly."""

import numpy as np
import pytest
import scipy.linalg

import quadsim


def test_the_16_state_gain_is_scipys_dare_solution():
    # scipy.linalg.solve_discrete_are (a Schur-vector method, nothing shared with quadsim's
    # doubling algorithm) on the returned A_d, B_d, Q, R; its K = (R + BᵀPB)⁻¹BᵀPA must equal
    # quadsim's to 1e-9 of K's largest entry (the figure; both solvers are backward
    # stable, and the problem's condition leaves ~1e-12 here).
    d = quadsim.design_lqr("crazyflie", integral=["x", "y", "z", "yaw"])
    assert d["state_order"][12:16] == ["omega1", "omega2", "omega3", "omega4"]
    assert d["K"].shape == (4, 20)
    a, b, q, r = d["A_d"], d["B_d"], d["Q"], d["R"]
    p = scipy.linalg.solve_discrete_are(a, b, q, r)
    k = np.linalg.solve(r + b.T @ p @ b, b.T @ p @ a)
    err = np.abs(k - d["K"]).max() / np.abs(k).max()
    assert err < 1e-9, err
    assert d["dare_residual"] < 1e-12
    assert d["loop"]["stable"] and d["loop"]["spectral_radius"] < 1.0
    assert not d["warnings"]
    assert [m["rotor"] for m in d["loop"]["margins"]] == [1, 2, 3, 4]
    for m in d["loop"]["margins"]:
        assert m["gain_margin_up_db"] > 6.0 and m["gain_margin_down_db"] < -6.0
        assert m["phase_margin_deg"] > 30.0
        # The delay margin is the phase margin spent at the crossover frequency.
        assert m["delay_margin_s"] == pytest.approx(
            np.radians(m["phase_margin_deg"]) / m["crossover_radps"], rel=1e-9
        )


def test_the_12_state_design_on_the_crazyflie_is_flagged_unstable():
    # The design model leaves out the 72 ms motor lag: the loop on the real plant has a pair
    # outside the unit circle, no margins, and a warning that names the lag.
    d = quadsim.design_lqr(quadsim.Airframe.builtin("crazyflie"), model=12)
    assert d["K"].shape == (4, 12)
    assert not d["loop"]["stable"] and d["loop"]["spectral_radius"] > 1.0
    assert np.abs(d["loop"]["eigenvalues_discrete"]).max() == pytest.approx(d["loop"]["spectral_radius"])
    assert d["loop"]["margins"] is None
    assert any("motor lag" in w for w in d["warnings"])


def test_bad_options_are_refused():
    with pytest.raises(quadsim.QuadsimError, match="model: must be 12"):
        quadsim.design_lqr("crazyflie", model=14)
    with pytest.raises(quadsim.QuadsimError, match="unknown axis"):
        quadsim.design_lqr("crazyflie", integral=["w"])
    with pytest.raises(quadsim.QuadsimError, match="16-state model needs every rotor to lag"):
        quadsim.design_lqr("quadrotor", model=16)
    with pytest.raises(quadsim.QuadsimError, match="period"):
        quadsim.design_lqr("crazyflie", period_s=float("nan"))
    with pytest.raises(quadsim.QuadsimError, match="rotor_speeds: must be"):
        quadsim.design_lqr("crazyflie", rotor_speeds="esc")
    with pytest.raises(TypeError, match="unknown option"):
        quadsim.design_lqr("crazyflie", weights=1)
    # Issue 30: the file's parser for every entry point, so Python refuses what the file
    # refuses (a zero integral weight passed before), naming the key.
    with pytest.raises(quadsim.QuadsimError, match=r"integral_weights.x: must be a finite number > 0"):
        quadsim.design_lqr("crazyflie", integral=["x"], integral_weights={"x": 0.0})
    with pytest.raises(quadsim.QuadsimError, match="listed twice"):
        quadsim.design_lqr("crazyflie", integral=["x", "x"])
    with pytest.raises(quadsim.QuadsimError, match="unknown state 'phi'"):
        quadsim.design_lqr("crazyflie", q={"phi": 1.0})
    with pytest.raises(quadsim.QuadsimError, match=r"q.x: must be a finite number >= 0"):
        quadsim.design_lqr("crazyflie", q={"x": -1.0})


def test_the_design_has_the_commands_json_shape(tmp_path):
    # Issue 30: one type (DesignReport) serialises the command's lqr_design.json and
    # Python's dict: the same keys at every level, and the same numbers (K to the last
    # digit, the margins' delay in seconds in both, an infinite margin None/null in both).
    import json
    import subprocess

    from pathlib import Path

    scenario = Path(__file__).resolve().parents[2] / "target" / "release" / "scenario"
    out = tmp_path / "design"
    subprocess.run(
        [str(scenario), "design", "lqr", "--airframe", "crazyflie", "--integral", "x,y,z,yaw", "--out", str(out)],
        check=True,
        capture_output=True,
    )
    cli = json.loads((out / "lqr_design.json").read_text())
    py = quadsim.design_lqr("crazyflie", integral=["x", "y", "z", "yaw"])
    assert set(cli) - {"verify"} == set(py)
    assert set(cli["loop"]) == set(py["loop"])
    assert set(cli["loop"]["margins"][0]) == set(py["loop"]["margins"][0])
    np.testing.assert_array_equal(np.array(cli["K"]), py["K"])
    for c, p in zip(cli["loop"]["margins"], py["loop"]["margins"]):
        assert c == json.loads(json.dumps(p))  # fixed-size arrays come as tuples
        assert 0.0 < c["delay_margin_s"] < 1.0



def test_telemetry_closes_the_loop_without_the_observer():
    # With the rotor speeds measured, the loop that flies is the design model's closed loop:
    # the same eigenvalues, and the observer's four poles at e^{-T/tau} gone.
    obs = quadsim.design_lqr("crazyflie")
    tel = quadsim.design_lqr("crazyflie", rotor_speeds="telemetry")
    np.testing.assert_array_equal(obs["K"], tel["K"])
    design = np.sort_complex(tel["eigenvalues_discrete"])
    loop = np.sort_complex(tel["loop"]["eigenvalues_discrete"])
    assert loop.shape == design.shape
    assert np.abs(loop - design).max() < 1e-9
    observer_pole = np.exp(-0.004 / 0.072)
    assert np.sum(np.abs(obs["loop"]["eigenvalues_discrete"] - observer_pole) < 1e-9) == 4
    assert np.sum(np.abs(tel["loop"]["eigenvalues_discrete"] - observer_pole) < 1e-9) == 0
