"""quadsim's Python package against the Rust command and itself: round trips, batches,
environments, and bad input. Run from the repository root after ``pip install ./python``
(``.ci/run`` does, in a fresh venv): ``python -m pytest python/tests``."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import quadsim
from quadsim.gym import HoverEnv, HoverVectorEnv

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "target" / "release" / "scenario"
REFERENCE = ROOT / "models" / "quadrotor.urdf"
STATE = ["x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"]


def cli_csv(tmp_path: Path, *args: str) -> dict:
    """The scenario command's CSV, per model, columns as float arrays (numbers read back exact)."""
    subprocess.run([str(SCENARIO), *args, "--quiet", "--out", str(tmp_path)], check=True, capture_output=True)
    name = args[0]
    out: dict = {}
    with open(tmp_path / f"{name}.csv", newline="") as f:
        for row in csv.DictReader(f):
            cols = out.setdefault(row["model"], {})
            for k, v in row.items():
                if k != "model":
                    cols.setdefault(k, []).append(float(v) if v != "" else float("nan"))
    return {m: {k: np.array(v) for k, v in cols.items()} for m, cols in out.items()}


@pytest.fixture(scope="module")
def reference():
    return quadsim.Airframe.from_urdf(str(REFERENCE))


# --- round trips -----------------------------------------------------------------------------

def test_run_scenario_equals_the_command_line_csv_to_the_last_digit(tmp_path):
    # The CSV prints each number as the shortest decimal that reads back to the same double,
    # so equality here is bit for bit, every column of every model.
    py = quadsim.run_scenario("pitch_impulse")
    cli = cli_csv(tmp_path, "pitch_impulse")
    assert set(py) == set(cli) == {"rapier", "full", "nonlinear", "linear"}
    for model in cli:
        assert list(py[model]) == list(cli[model]), model
        for col, values in cli[model].items():
            assert np.array_equal(py[model][col], values), (model, col)


def world_csv(out, name_or_path: str, stem: str) -> dict:
    """The command line's CSV of a world scenario as {model: {vehicle: {column: list}}}."""
    subprocess.run([str(SCENARIO), name_or_path, "--quiet", "--out", str(out)], check=True, capture_output=True)
    cli: dict = {}
    with open(out / f"{stem}.csv", newline="") as f:
        for row in csv.DictReader(f):
            cols = cli.setdefault(row["model"], {}).setdefault(row["vehicle"], {})
            for k, v in row.items():
                if k not in ("model", "vehicle"):
                    cols.setdefault(k, []).append(float(v) if v != "" else float("nan"))
    return cli


def assert_same_world(py, cli, vehicles) -> None:
    for model in cli:
        assert set(py[model]) == set(vehicles)
        for vehicle, cols in cli[model].items():
            assert list(py[model][vehicle]) == list(cols)
            for col, values in cols.items():
                assert np.array_equal(py[model][vehicle][col], np.array(values)), (model, vehicle, col)


def test_a_world_scenario_runs_from_python_as_its_csv_per_vehicle(tmp_path):
    # head_on, two vehicles: {model: {vehicle: {column: array}}}, every number the CSV's to
    # the last digit (the CSV's shortest round-trip decimals read back exact).
    py = quadsim.run_scenario("head_on")
    cli = world_csv(tmp_path, "head_on", "head_on")
    assert set(py) == set(cli) == {"rapier", "full"}
    assert_same_world(py, cli, ("west", "east"))
    # The physics: on rapier the two stop each other; full, without contact, lets them pass.
    assert py["rapier"]["west"]["x"].max() < 0.0 < py["full"]["west"]["x"].max()
    # The tidy tables (to_pandas, to_polars) are built from one track per model and vehicle.
    assert [(m, v) for m, v, _ in py._tracks()] == [(m, v) for m in py for v in ("west", "east")]


def test_a_world_in_wind_has_the_winds_columns_from_python_as_in_its_csv(tmp_path):
    # Two Crazyflies 20 m apart in a steady 2 m/s wind with a gust: the wind's columns are
    # there for every model (0 on the small-angle one, which flies in still air), equal to
    # the CSV's, and the steady part reads 2 m/s on rapier and full at t = 0.
    path = tmp_path / "windy.toml"
    path.write_text(
        'airframe = "crazyflie"\nduration_s = 0.5\nmodels = ["rapier", "full", "nonlinear"]\n'
        '[wind]\nvelocity_earth_mps = [2.0, 0.0, 0.0]\n'
        '[[wind.gust]]\nstart_s = 0.1\nduration_s = 0.2\npeak_earth_mps = [0.0, 1.0, 0.0]\n'
        '[[vehicle]]\nname = "a"\ninitial_position_m = [0.0, 0.0, 2.0]\n'
        '[[vehicle]]\nname = "b"\ninitial_position_m = [20.0, 0.0, 2.0]\n'
    )
    py = quadsim.run_scenario(str(path))
    cli = world_csv(tmp_path / "out", str(path), "windy")
    assert set(py) == set(cli) == {"rapier", "full", "nonlinear"}
    assert_same_world(py, cli, ("a", "b"))
    for model in ("rapier", "full"):
        for vehicle in ("a", "b"):
            cols = py[model][vehicle]
            assert cols["wind_x"][0] == 2.0 and cols["wind_y"].max() > 0.99, (model, vehicle)
            # Rotor drag blows it downwind.
            assert cols["x"][-1] > 0.0 if vehicle == "a" else cols["x"][-1] > 20.0


def test_linearize_equals_the_rust_a_and_b(tmp_path, reference):
    # `scenario design lqr` writes the Rust A and B as CSV (shortest round-trip decimals).
    subprocess.run([str(SCENARIO), "design", "lqr", "--out", str(tmp_path)], check=True, capture_output=True)
    a, b = quadsim.linearize(reference)
    a_cli = np.loadtxt(tmp_path / "lqr_A.csv", delimiter=",", skiprows=1)
    b_cli = np.loadtxt(tmp_path / "lqr_B.csv", delimiter=",", skiprows=1)
    assert a.shape == (12, 12) and b.shape == (12, 4)
    assert np.array_equal(a, a_cli) and np.array_equal(b, b_cli)
    # And the physics: the hand-derived (ẇ, w) = 4 f_w / m = 4 (-0.25) / 1.2 of the model notes.
    assert a[8, 8] == pytest.approx(4 * -0.25 / 1.2, rel=1e-9)


def test_model_step_in_a_python_loop_equals_run_scenario(reference):
    # pitch_impulse's throttles change only on sample boundaries (10 ms), so holding each
    # row's throttles for 10 steps of 1 ms reproduces the run; every sample is bit-identical.
    run = quadsim.run_scenario("pitch_impulse", models=["full", "rapier"], duration_s=6.0)
    for kind in ["full", "rapier"]:
        cols = run[kind]
        m = quadsim.Model(kind, reference, state=np.array([cols[c][0] for c in STATE]))
        for k in range(len(cols["t"]) - 1):
            d = np.array([cols[f"delta{i}"][k] for i in range(1, 5)])
            m.step_n(d, 0.001, 10)
            want = np.array([cols[c][k + 1] for c in STATE])
            assert np.array_equal(m.state, want), (kind, cols["t"][k + 1])


def test_batch_model_equals_single_models_bit_for_bit_whatever_the_threads(reference):
    n = 7
    rng = np.random.default_rng(3)
    starts = np.zeros((n, 12))
    starts[:, 2] = 10.0
    starts[:, 3:6] = rng.uniform(-0.2, 0.2, (n, 3))
    throttles = rng.uniform(0.3, 0.45, (50, n, 4))
    for kind in ["full", "rapier"]:
        singles = [quadsim.Model(kind, reference, state=starts[i]) for i in range(n)]
        for k in range(50):
            for i, m in enumerate(singles):
                m.step(throttles[k, i], 0.001)
        want = np.array([m.state for m in singles])
        for threads in [1, 2]:
            batch = quadsim.BatchModel(n, kind, reference, states=starts, threads=threads)
            for k in range(50):
                batch.step(throttles[k], 0.001)
            assert np.array_equal(batch.states, want), (kind, threads)


def test_the_pid_from_python_holds_hover(reference):
    # The shipped cascaded PID, called every 4 ms from Python, brings a vehicle started 0.5 m
    # low to 10 m: after 10 s within 1 cm, level within 0.1 degree.
    pid = quadsim.CascadedPid(reference)
    m = quadsim.Model("full", reference, state=np.array([0, 0, 9.5, 0, 0, 0, 0, 0, 0, 0, 0, 0.0]))
    steps = round(pid.period_s / 0.001)
    for k in range(2500):
        d = pid.update(k * pid.period_s, m.state, [0.0, 0.0, 10.0], 0.0)
        m.step_n(d, 0.001, steps)
    s = m.state
    assert abs(s[2] - 10.0) < 0.01 and np.degrees(np.abs(s[3:5])).max() < 0.1, s


# --- Gymnasium --------------------------------------------------------------------------------

@pytest.mark.parametrize("model", ["rapier", "full", "nonlinear", "linear"])
@pytest.mark.parametrize("act", ["rpm", "one_d_rpm", "throttle"])
def test_check_env_passes(model, act):
    env = HoverEnv(model=model, act=act)
    check_env(env, skip_render_check=True)
    # HoverAviary's shapes: 12 kinematic numbers and 15 past actions.
    k = 1 if act == "one_d_rpm" else 4
    assert env.observation_space.shape == (1, 12 + 15 * k)
    assert env.action_space.shape == (1, k)


def test_make_registers_the_environment():
    env = gymnasium.make("quadsim/Hover-v0", model="full")
    obs, info = env.reset(seed=0)
    assert obs.shape == (1, 72) and obs.dtype == np.float32
    # HoverAviary's start: the collision cylinder's bottom 0.1 m above the ground (cf2x: its
    # 25 mm height halved, 0.1125 m), level and at rest.
    assert obs[0, 2] == pytest.approx(0.1125, abs=1e-6) and np.all(obs[0, 3:12] == 0)
    # At zero action (hover RPM), the reward is HoverAviary's max(0, 2 - |target - p|⁴).
    obs, reward, term, trunc, _ = env.step(np.zeros((1, 4), np.float32))
    d = np.linalg.norm(np.array([0, 0, 1.0]) - obs[0, :3].astype(float))
    assert reward == pytest.approx(max(0.0, 2 - d**4), rel=1e-6)


def test_seeded_resets_reproduce_and_other_seeds_differ():
    env = HoverEnv(model="full", initial_xyz_noise_m=0.05)
    a, _ = env.reset(seed=42)
    b, _ = env.reset(seed=42)
    c, _ = env.reset(seed=43)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    # The noise stays within its bound around HoverAviary's start.
    assert np.all(np.abs(a[0, :3] - [0, 0, 0.1125]) <= 0.05 + 1e-6)


@pytest.mark.parametrize("model", ["full", "rapier"])
def test_a_vector_env_equals_single_envs_with_autoreset(model):
    # N copies in Rust against N HoverEnvs seeded seed + i, reset by hand the step after an
    # episode ends (next-step auto-reset): identical observations, rewards and flags. On
    # rapier the copies' vehicles share one world (touching the ground, not each other), and
    # each copy still flies bit for bit as a lone HoverEnv in its own world.
    n, steps = 5, 120
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (steps, n, 1, 4)).astype(np.float32)
    venv = HoverVectorEnv(n, model=model, initial_xyz_noise_m=0.02)
    one_thread = HoverVectorEnv(n, model=model, initial_xyz_noise_m=0.02, threads=1)
    singles = [HoverEnv(model=model, initial_xyz_noise_m=0.02) for _ in range(n)]
    vobs, _ = venv.reset(seed=10)
    one_thread.reset(seed=10)
    sobs = [e.reset(seed=10 + i)[0] for i, e in enumerate(singles)]
    assert np.array_equal(vobs, np.stack(sobs))
    done = [False] * n
    ends = 0
    for k in range(steps):
        vobs, vr, vte, vtr, _ = venv.step(actions[k])
        assert np.array_equal(one_thread.step(actions[k])[0], vobs), k
        for i, e in enumerate(singles):
            if done[i]:
                o, r, te, tr = e.reset()[0], 0.0, False, False
            else:
                o, r, te, tr, _ = e.step(actions[k, i])
            done[i] = te or tr
            ends += int(te or tr)
            assert np.array_equal(vobs[i], o), (k, i)
            assert vr[i] == r and vte[i] == te and vtr[i] == tr, (k, i)
    assert ends > 0, "no episode ended: auto-reset was not exercised"


# --- bad input ----------------------------------------------------------------------------------

def not_a_panic(excinfo):
    assert "PanicException" not in type(excinfo.value).__name__, excinfo.value


def test_missing_and_malformed_urdfs_raise_clear_errors(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.urdf") as e:
        quadsim.Airframe.from_urdf(str(tmp_path / "nope.urdf"))
    not_a_panic(e)
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='base_link'>")
    with pytest.raises(quadsim.AirframeInvalid, match="bad.urdf") as e:
        quadsim.Airframe.from_urdf(str(bad))
    assert isinstance(e.value, ValueError) and isinstance(e.value, quadsim.QuadsimError)


def test_an_action_may_be_any_array_like_of_the_right_size():
    # The float32 array HoverAviary's scripts pass, the same numbers as float64, a nested
    # list, a strided float32 view and its copy all act alike: the same observation and reward,
    # bit for bit (0.3 in float32 is not 0.3 in float64: every form carries float32's 0.3).
    outcomes = []
    base = np.full((1, 4), 0.3, np.float32)
    strided = np.full((1, 8), 0.3)[:, ::2]
    strided32 = np.full((1, 8), 0.3, np.float32)[:, ::2]
    for action in [base, base.astype(np.float64), base.tolist(), strided32, strided.astype(np.float32)]:
        env = HoverEnv(model="full")
        env.reset(seed=0)
        obs, reward, *_ = env.step(action)
        outcomes.append((obs, reward))
    for obs, reward in outcomes[1:]:
        assert np.array_equal(obs, outcomes[0][0]) and reward == outcomes[0][1]
    env = HoverEnv(model="full")
    env.reset(seed=0)
    for bad, pattern in [([0, 0, 0], "4 numbers, got 3"), (np.zeros(10**6), "4 numbers, got 1000000"), (["a"] * 4, "array of 4 numbers"), ([0, 0, 0, 2.0], r"\[-1, 1\]")]:
        with pytest.raises(quadsim.StepError, match=pattern) as e:
            env.step(bad)
        not_a_panic(e)


def test_a_subclass_that_overrides_step_keeps_its_own():
    # HoverEnv binds the Rust step on the instance for speed; a subclass's step must win.
    class Doubled(HoverEnv):
        def step(self, action):
            obs, reward, term, trunc, info = super().step(action)
            return obs, 2 * reward, term, trunc, info

    plain, doubled = HoverEnv(model="full"), Doubled(model="full")
    plain.reset(seed=0)
    doubled.reset(seed=0)
    a = np.zeros((1, 4), np.float32)
    assert doubled.step(a)[1] == 2 * plain.step(a)[1] > 0


def test_a_scenario_word_means_what_it_means_to_the_commands(tmp_path, monkeypatch):
    # Issue 30: one rule (Scenario::resolve) for Python and the commands. In a folder whose
    # files "hover" and "mine" are not scenarios, "hover" is the built-in (so it runs), and
    # "./hover" and "mine" are the files (so they are refused by name).
    for name in ("hover", "mine"):
        (tmp_path / name).write_text("this is not a scenario [\n")
    monkeypatch.chdir(tmp_path)
    out = quadsim.run_scenario("hover", duration_s=0.1, models=["linear"])
    assert len(out["linear"]["t"]) == 11
    for word in ("./hover", "mine"):
        with pytest.raises(quadsim.ScenarioInvalid, match=word.lstrip("./")) as e:
            quadsim.run_scenario(word)
        not_a_panic(e)


def test_bad_arrays_and_values_raise_clear_errors(reference):
    m = quadsim.Model("full", reference)
    cases = [
        (lambda: m.step(np.zeros(3), 0.001), quadsim.StepError, "4 entries"),
        (lambda: m.step(np.array([0.4, 0.4, np.nan, 0.4]), 0.001), quadsim.StepError, "finite"),
        (lambda: m.step(np.array([0.4, 0.4, 1.5, 0.4]), 0.001), quadsim.StepError, r"\[0, 1\]"),
        (lambda: m.step(np.full(4, 0.4), float("nan")), quadsim.StepError, "dt"),
        (lambda: m.step(np.full(4, 0.4), -1.0), quadsim.StepError, "dt"),
        (lambda: (m.reset(np.r_[0, 0, 10, np.zeros(9)]), m.step(np.full(4, 0.4), 0.001), m.step(np.full(4, 0.4), 0.002)), quadsim.StepError, "dt changed"),
        (lambda: m.step(np.full(4, 1, dtype=np.int64), 0.001), TypeError, None),
        (lambda: m.reset(np.zeros(11)), ValueError, "12 entries"),
        (lambda: m.reset(np.full(12, np.inf)), ValueError, "finite"),
        (lambda: quadsim.Model("flying_carpet", reference), ValueError, "unknown model"),
        (lambda: quadsim.Model("full", reference, ground=True), ValueError, "no ground"),
        (lambda: quadsim.BatchModel(0, "full", reference), ValueError, "n must be"),
        (lambda: quadsim.BatchModel(10**9, "full", reference), ValueError, "n must be"),
        (lambda: quadsim.BatchModel(2, "full", reference).step(np.zeros((3, 4)), 0.001), quadsim.StepError, r"\(2, 4\)"),
        (lambda: quadsim.BatchModel(2, "full", reference, states=np.zeros((2, 5))), ValueError, r"\(2, 12\)"),
        (lambda: quadsim.run_scenario("no_such_scenario"), FileNotFoundError, "built-in"),
        (lambda: quadsim.run_scenario("hover", models=["warp"]), ValueError, "unknown model"),
        (lambda: quadsim.run_scenario("hover", dt_s=0.003), quadsim.ScenarioInvalid, "sample_s"),
        (lambda: quadsim.run_scenario("hover", speed=3), TypeError, "unknown override"),
        (lambda: quadsim.run_scenario("hover", duration_s=2000.0, sample_s=0.001), quadsim.ScenarioInvalid, "samples in memory"),
        (lambda: HoverEnv(model="full", act="warp"), ValueError, "unknown act"),
        (lambda: HoverEnv(model="full", pyb_freq=100, ctrl_freq=30), ValueError, "multiple"),
    ]
    for call, kind, pattern in cases:
        with pytest.raises(kind, match=pattern) as e:
            call()
        not_a_panic(e)


def test_stepping_after_the_end_without_reset_raises():
    env = HoverEnv(model="full")
    env.reset(seed=0)
    # Full throttle climbs past z = 2 m: truncated.
    for _ in range(200):
        *_, term, trunc, _ = env.step(np.ones((1, 4), np.float32))
        if term or trunc:
            break
    assert trunc
    with pytest.raises(quadsim.StepError, match="reset") as e:
        env.step(np.zeros((1, 4), np.float32))
    not_a_panic(e)
    env.reset()
    env.step(np.zeros((1, 4), np.float32))
    # An out-of-bounds action is refused, not clipped.
    with pytest.raises(quadsim.StepError, match=r"\[-1, 1\]"):
        env.step(np.full((1, 4), 2.0, np.float32))


def test_a_diverged_model_must_be_reset(reference):
    m = quadsim.Model("full", reference, state=np.array([0, 0, 10, 0, 0, 0, 0, 0, 0, 1e200, 1e200, 1e200]))
    with pytest.raises(quadsim.StepError, match="no longer finite"):
        for _ in range(10):
            m.step(np.full(4, 0.4), 0.001)
    with pytest.raises(quadsim.StepError, match="reset"):
        m.step(np.full(4, 0.4), 0.001)
    m.reset(np.array([0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 0.0]))
    m.step(np.full(4, 0.4), 0.001)


def test_a_batch_keeps_the_single_models_clock_and_names_the_diverged_vehicle(reference):
    # BatchModel steps each vehicle through the library's Simulator, as Model does: the same
    # clock (a dt that changes within an episode is refused) and the same finiteness check,
    # which names the first vehicle by index whatever the thread count.
    starts = np.tile(np.r_[0, 0, 10, np.zeros(9)], (3, 1))
    starts[2, 9:] = 1e200
    for threads in [1, 2]:
        batch = quadsim.BatchModel(3, "full", reference, states=starts, threads=threads)
        with pytest.raises(quadsim.StepError, match="vehicle 2's state is no longer finite") as e:
            for _ in range(10):
                batch.step(np.full((3, 4), 0.4), 0.001)
        not_a_panic(e)
        with pytest.raises(quadsim.StepError, match="reset"):
            batch.step(np.full((3, 4), 0.4), 0.001)
    batch = quadsim.BatchModel(2, "full", reference)
    batch.step(np.full((2, 4), 0.4), 0.001)
    with pytest.raises(quadsim.StepError, match="dt changed") as e:
        batch.step(np.full((2, 4), 0.4), 0.002)
    not_a_panic(e)
    batch.reset(np.tile(np.r_[0, 0, 10, np.zeros(9)], (2, 1)))
    batch.step(np.full((2, 4), 0.4), 0.002)


@pytest.mark.parametrize("example", ["hover_pid.py", "lqr_from_linearize.py"])
def test_the_examples_run_and_reach_their_targets(example):
    # Each example asserts its own outcome (hover within 1 cm; a stable LQR holding the
    # reference within 1 cm on the full model); a failing assert exits non-zero.
    import sys

    done = subprocess.run([sys.executable, str(ROOT / "python" / "examples" / example)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_the_package_carries_its_airframes_and_works_from_any_folder(tmp_path):
    # A fresh interpreter in an empty folder, far from the repository: the default HoverEnv,
    # gymnasium.make and a built-in airframe need no file on disk (the wheel carries them).
    code = (
        "import gymnasium, numpy as np, quadsim\n"
        "from quadsim.gym import HoverEnv\n"
        "e = HoverEnv(); o, _ = e.reset(seed=0); e.step(np.zeros((1, 4), np.float32))\n"
        "g = gymnasium.make('quadsim/Hover-v0'); g.reset(seed=0)\n"
        "print(e.airframe.name, quadsim.Airframe.builtin('cf2x').mass_kg, o.shape)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, check=True, capture_output=True, text=True
    ).stdout.split()
    # cf2x.urdf's robot name ("cf2") and its <inertial> mass; HoverAviary's (1, 72) observation.
    assert out == ["cf2", "0.027", "(1,", "72)"]


def test_builtin_airframes_equal_their_files_and_unknown_names_are_refused():
    names = quadsim.Airframe.builtin_names()
    assert {"quadrotor", "crazyflie", "cf2x", "cf2p", "racer"} <= set(names)
    for name, rel in [("quadrotor", "models/quadrotor.urdf"), ("cf2x", "models/gym-pybullet-drones/cf2x.urdf")]:
        a, b = quadsim.Airframe.builtin(name), quadsim.Airframe.from_urdf(str(ROOT / rel))
        # The same text parsed the same way: every number equal, not close.
        assert a.name == b.name and a.mass_kg == b.mass_kg
        assert np.array_equal(a.inertia, b.inertia) and np.array_equal(a.hover_trim(), b.hover_trim())
    with pytest.raises(quadsim.AirframeInvalid, match="cf2x"):
        quadsim.Airframe.builtin("cf3x")
    # The environment takes a built-in name, a path, or an Airframe alike.
    obs = [HoverEnv(model="full", airframe=a).reset(seed=0)[0] for a in
           ["cf2p", str(ROOT / "models/gym-pybullet-drones/cf2p.urdf"), quadsim.Airframe.builtin("cf2p")]]
    assert np.array_equal(obs[0], obs[1]) and np.array_equal(obs[0], obs[2])


def _python_snippets():
    """Every ```python block of the README and of docs/*.md, with where it starts."""
    out = []
    for page in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        lines = page.read_text().splitlines()
        i = 0
        while i < len(lines):
            if lines[i].strip() == "```python":
                start = i + 1
                i += 1
                while lines[i].strip() != "```":
                    i += 1
                out.append((f"{page.name}:{start}", "\n".join(lines[start:i])))
            i += 1
    return out


@pytest.mark.parametrize("where,code", [pytest.param(w, c, id=w) for w, c in _python_snippets()])
def test_the_docs_python_snippets_run(where, code, tmp_path):
    # Each snippet runs as a user would paste it, in a fresh interpreter in an empty folder;
    # a snippet that raises fails here, with its page and line.
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, f"{where}:\n{r.stderr}"


def test_the_readme_example_does_what_it_says(tmp_path):
    # The README's example, run as pasted and then checked: one hover-trim step of `full`
    # leaves the vehicle at rest (the trim balances gravity: measured 8e-21 m/s, so 1e-12
    # allows the trim's rounding and fails on a 1e-9 thrust error), and the Gymnasium
    # environment is HoverAviary's task: its reward is 2 - |target - p|^4 with the target
    # 1 m up, from its start at z = 0.1125 m (1.3796, float32 observations: 1e-6).
    readme = [c for w, c in _python_snippets() if w.startswith("README.md:")]
    assert len(readme) == 1, "the README has one Python example"
    check = """
v = np.linalg.norm(m.velocity_body_mps)
assert v < 1e-12, v
assert abs(obs[0][2] - 0.1125) < 1e-6, obs[0][:3]
assert abs(reward - (2 - (1 - obs[0][2]) ** 4)) < 1e-6, reward
assert not terminated and not truncated
"""
    r = subprocess.run([sys.executable, "-c", readme[0] + check], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_dir_shows_quadsims_own_names_only():
    names = dir(quadsim)
    assert names == sorted(quadsim.__all__)
    assert not {"Any", "Dict", "Optional", "Sequence", "annotations"} & set(names)
    # Everything listed is there.
    assert all(hasattr(quadsim, n) for n in quadsim.__all__)
    assert {"Airframe", "Model", "BatchModel", "run_scenario", "gym"} <= set(names)
