"""Flight logs from Python (issue 19): quadsim.FlightLog reads what `flightlog import` writes,
imports a Crazyflie uSD log to the same values, and quadsim.predict equals the command's CSV."""

import csv
import subprocess
from pathlib import Path

import numpy as np
import pytest

import quadsim

ROOT = Path(__file__).resolve().parents[2]
FLIGHTLOG = ROOT / "target" / "release" / "flightlog"
LOG = ROOT / "data" / "crazypad" / "motor_data" / "E8_log00"


def test_a_usd_log_imports_as_the_command_writes_it(tmp_path):
    # The command's CSV prints the shortest decimals that read back exact: the Python import
    # and the CSV it reads must be equal bit for bit, every column.
    out = tmp_path / "E8_log00.csv"
    subprocess.run([str(FLIGHTLOG), "import", str(LOG), "--format", "cfusd", "--out", str(out)], check=True, capture_output=True)
    from_csv = quadsim.FlightLog.read(out)
    direct = quadsim.FlightLog.from_cfusd(LOG)
    assert from_csv.names == direct.names and from_csv.names[0] == "t"
    assert len(direct) == 2604 and "pwm1" in direct and "pitch" not in direct
    for name in direct.names:
        assert np.array_equal(from_csv[name], direct[name], equal_nan=True), name
    assert direct.standard_columns[:5] == ["pwm1", "pwm2", "pwm3", "pwm4", "vbat_v"]
    # Degrees to radians, as documented.
    assert np.array_equal(direct["roll"], direct["stateEstimate.roll"] * (np.pi / 180.0))
    # Parquet round trip, and the table as a dict of arrays.
    direct.write(tmp_path / "log.parquet")
    back = quadsim.FlightLog.read(tmp_path / "log.parquet").to_dict()
    assert list(back) == direct.names
    assert np.array_equal(back["z"], direct["z"])


def test_bad_logs_raise_clear_errors_never_a_panic(tmp_path):
    with pytest.raises(FileNotFoundError):
        quadsim.FlightLog.read(tmp_path / "missing.csv")
    with pytest.raises(FileNotFoundError):
        quadsim.FlightLog.from_cfusd(tmp_path / "missing")
    cut = tmp_path / "cut"
    cut.write_bytes(LOG.read_bytes()[:-50])
    with pytest.raises(quadsim.QuadsimError, match="CRC-32"):
        quadsim.FlightLog.from_cfusd(cut)
    with pytest.raises(quadsim.QuadsimError, match="ends inside a 'fixedFrequency' record"):
        quadsim.FlightLog.from_cfusd(cut, check_crc=False)
    bad = tmp_path / "bad.csv"
    bad.write_text("t,x\n0,1\n0.1,one\n")
    with pytest.raises(quadsim.QuadsimError, match="line 3, column 'x'"):
        quadsim.FlightLog.read(bad)
    with pytest.raises(KeyError):
        quadsim.FlightLog.from_cfusd(LOG)["pitch"]
    with pytest.raises(quadsim.QuadsimError, match="has no command map"):
        quadsim.predict(quadsim.FlightLog.from_cfusd(LOG), "quadrotor")


def test_predict_equals_the_commands_csv(tmp_path):
    # The same log, airframe and options through quadsim.predict and `flightlog predict`:
    # every RMSE equal to the CSV's last digit (shortest round-trip decimals).
    out = tmp_path / "E8_log00.csv"
    subprocess.run([str(FLIGHTLOG), "import", str(LOG), "--format", "cfusd", "--out", str(out)], check=True, capture_output=True)
    subprocess.run([str(FLIGHTLOG), "predict", str(out), "--airframe", "crazyflie", "--models", "full,linear", "--horizons", "0.1,0.2", "--out", str(tmp_path / "p"), "--quiet"], check=True, capture_output=True)
    py = quadsim.predict(out, "crazyflie", models=["full", "linear"], horizons_s=[0.1, 0.2])
    with open(tmp_path / "p" / "E8_log00.predict.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(py["rows"]) == 3 * 2 * 8  # (full, linear, hold) x 2 horizons x 8 states
    for r in rows:
        got = py.rmse(r["model"], float(r["horizon_s"]), r["state"])
        assert got == float(r["rmse"]), r
        assert int(r["starts"]) == py["starts"]
    assert py["compared"] == ["x", "y", "z", "vx", "vy", "vz", "roll", "yaw"]
    assert any("pitch: not logged" in f for f in py["filled"])
    # The physics the command's test asserts: the start velocity carries the position.
    assert py.rmse("full", 0.1, "x") < 0.75 * py.rmse("hold", 0.1, "x")
    # The command map carries this vehicle's weight (1.004 at the start points, no warning).
    assert abs(py["thrust_ratio"] - 1.0) < 0.1 and py["thrust_warning"] is None


def test_nanobench_imports_as_the_command_writes_it(tmp_path):
    # FlightLog.from_nanobench and `flightlog import --format nanobench` are one importer:
    # every column equal, bit for bit (the CSV's shortest decimals read back exact).
    src = ROOT / "data" / "nanobench" / "B3_figure8_fast_rep1.parquet"
    out = tmp_path / "f8.csv"
    subprocess.run([str(FLIGHTLOG), "import", str(src), "--format", "nanobench", "--out", str(out)], check=True, capture_output=True)
    direct, from_csv = quadsim.FlightLog.from_nanobench(src), quadsim.FlightLog.read(out)
    assert direct.names == from_csv.names and direct["t"][0] == 0.0
    for name in direct.names:
        assert np.array_equal(direct[name], from_csv[name], equal_nan=True), name
    assert np.array_equal(direct["pwm2"], direct["motor_motor_m1"])  # M1 is rotor 2
    with pytest.raises(FileNotFoundError):
        quadsim.FlightLog.from_idsia(tmp_path / "nowhere.parquet")
    with pytest.raises(quadsim.QuadsimError, match="not an IDSIA raw flight"):
        quadsim.FlightLog.from_idsia(src)


def test_predict_warns_when_the_command_map_does_not_describe_the_vehicle(tmp_path):
    # A NanoBench flight with the built-in crazyflie: 1.58 x the thrust the accelerometer
    # measured (the command's test gives the reading), and the warning says so.
    log = quadsim.FlightLog.read(ROOT / "data" / "nanobench" / "B8_star_fast_rep1.parquet")
    assert "motor_motor_m1" in log and "pwm1" not in log  # NanoBench's own columns, raw
    imported = tmp_path / "star.csv"
    subprocess.run([str(FLIGHTLOG), "import", str(ROOT / "data" / "nanobench" / "B8_star_fast_rep1.parquet"), "--format", "nanobench", "--out", str(imported)], check=True, capture_output=True)
    py = quadsim.predict(imported, "crazyflie", models=["full"], horizons_s=[0.01], every_s=0.5)
    assert 1.45 < py["thrust_ratio"] < 1.75
    assert "command map" in py["thrust_warning"]


def test_fit_equals_the_commands_estimates(tmp_path):
    # quadsim.fit and `flightlog fit` are one fit: the same estimates and standard errors to
    # the last digit (the CSV's shortest decimals read back exact), and the fitted airframe's
    # URDF reads back with the fitted thrust.
    log = tmp_path / "E8_log00.csv"
    subprocess.run([str(FLIGHTLOG), "import", str(LOG), "--format", "cfusd", "--out", str(log)], check=True, capture_output=True)
    out = tmp_path / "fit"
    subprocess.run(
        [str(FLIGHTLOG), "fit", str(log), "--airframe", "crazyflie", "--fit", "thrust,motor_lag", "--out", str(out), "--quiet"],
        check=True,
        capture_output=True,
    )
    with open(out / "fit.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    result = quadsim.fit(log, "crazyflie", parameters=["thrust", "motor_lag"])
    # The trust verdict is the command's: a list of reasons, empty exactly when trustworthy.
    assert result["trustworthy"] == (len(result["distrust"]) == 0)
    assert [e["name"] for e in result["estimates"]] == [r["parameter"] for r in rows]
    for e, r in zip(result["estimates"], rows):
        assert e["value"] == float(r["fitted"]), e
        assert e["std_error"] == float(r["std_error"]), e
    urdf = tmp_path / "fitted.urdf"
    result.write_urdf(urdf)
    back = quadsim.Airframe.from_urdf(urdf)
    assert back.to_urdf() == result.airframe.to_urdf()
    thrust = result.estimate("thrust_scale")["value"]
    nominal = quadsim.Airframe.builtin("crazyflie")
    # The fitted airframe carries the fitted factor on every rotor (the URDF's shortest
    # decimals: equal to 1e-12), and nothing else of the body changes.
    assert back.mass_kg == nominal.mass_kg
    for r, r0 in zip(back.rotors, nominal.rotors):
        assert r["thrust_per_throttle_n"] == pytest.approx(thrust * r0["thrust_per_throttle_n"], rel=1e-12)
    # An independent reading of the same factor: the static ratio of commanded to felt
    # thrust at predict's start points (the accelerometer's mean, not a fit over horizons):
    # measured 0.9912 against the fit's 0.9837 +- 0.0025. The two average different
    # things (the fit weighs the dynamic states over its horizons), so 1.5% is allowed;
    # a fit that ignored the vertical motion (thrust at its 0.5 or 2 bound) fails it.
    ratio = quadsim.predict(log, "crazyflie", models=["full"], horizons_s=[0.01], every_s=0.5)["thrust_ratio"]
    assert thrust == pytest.approx(1.0 / ratio, abs=0.015)
    with pytest.raises(quadsim.QuadsimError, match="unknown fit parameter 'mass'"):
        quadsim.fit(log, "crazyflie", parameters=["mass"])
    with pytest.raises(quadsim.QuadsimError, match="max_speed_radps"):
        quadsim.fit(log, "quadrotor", parameters=["motor_lag"])


def test_a_ulog_imports_as_the_command_writes_it(tmp_path):
    ulg = ROOT / "data" / "px4" / "esc_status_log.ulg"
    out = tmp_path / "px4.csv"
    subprocess.run([str(FLIGHTLOG), "import", str(ulg), "--format", "ulog", "--out", str(out)], check=True, capture_output=True)
    from_csv = quadsim.FlightLog.read(out)
    direct = quadsim.FlightLog.from_ulog(ulg)
    assert from_csv.names == direct.names
    for name in direct.names:
        assert np.array_equal(from_csv[name], direct[name], equal_nan=True), name
    # Up is +z: the flight climbs to 16 m.
    assert np.nanmax(direct["z"]) > 15.0
    with pytest.raises(FileNotFoundError):
        quadsim.FlightLog.from_ulog(tmp_path / "missing.ulg")
    cut = tmp_path / "cut.ulg"
    cut.write_bytes(ulg.read_bytes()[: len(ulg.read_bytes()) // 2])
    with pytest.raises(quadsim.QuadsimError, match="keep-partial"):
        quadsim.FlightLog.from_ulog(cut)
    assert len(quadsim.FlightLog.from_ulog(cut, keep_partial=True)) > 0


def test_fit_lets_other_python_threads_run(tmp_path):
    # The fit runs without the GIL: while it works in a thread, the main thread keeps
    # running. Its longest pause between two loop turns is then the interpreter's switch
    # interval (5 ms) and scheduling, far under the fit's own duration; a fit that held the
    # GIL would pause the main thread for all of it.
    import threading
    import time

    log = quadsim.FlightLog.from_cfusd(LOG)
    done = threading.Event()
    result = {}

    def work():
        start = time.perf_counter()
        result["fit"] = quadsim.fit(log, "crazyflie", parameters=["thrust", "inertia", "motor_lag"])
        result["seconds"] = time.perf_counter() - start
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    last = time.perf_counter()
    longest = 0.0
    while not done.is_set():
        now = time.perf_counter()
        longest = max(longest, now - last)
        last = now
    worker.join()
    assert result["seconds"] > 0.2, result["seconds"]
    assert longest < 0.5 * result["seconds"], (longest, result["seconds"])


def test_the_benchmarks_filter_is_scipys(tmp_path):
    # `flightlog import --filter` (the IDSIA benchmark's preprocessing, through sci-rs) against
    # scipy itself, the peer the benchmark ran: butter(4, cutoff, fs, output="sos") and
    # sosfiltfilt on the same columns, equal to 1e-9 of each column's range (both are the
    # same algorithm in float64; they differ by rounding only). The commands are delayed 3 rows.
    from scipy.signal import butter, sosfiltfilt

    src = ROOT / "data" / "nanobench" / "B8_star_slow_rep1.parquet"
    raw, filt = tmp_path / "raw.csv", tmp_path / "filtered.csv"
    for out, extra in [(raw, []), (filt, ["--filter"])]:
        subprocess.run([str(FLIGHTLOG), "import", str(src), "--format", "nanobench", "--out", str(out), *extra], check=True, capture_output=True)
    a, b = quadsim.FlightLog.read(raw), quadsim.FlightLog.read(filt)
    fs = 1.0 / np.median(np.diff(a["t"]))
    for name, cutoff in [("x", 10.0), ("z", 10.0), ("vx", 18.0), ("p", 18.0), ("r", 18.0)]:
        want = sosfiltfilt(butter(4, cutoff, fs=fs, output="sos"), a[name])
        scale = np.ptp(a[name])
        assert np.abs(b[name] - want).max() < 1e-9 * scale, name
    want = sosfiltfilt(butter(4, 20.0, fs=fs, output="sos"), a["pwm1"])
    assert np.all(np.isnan(b["pwm1"][:3]))
    assert np.abs(b["pwm1"][3:] - want[:-3]).max() < 1e-9 * np.ptp(a["pwm1"])
    # The quaternion stays unit.
    norm = np.sqrt(b["qw"] ** 2 + b["qx"] ** 2 + b["qy"] ** 2 + b["qz"] ** 2)
    assert np.abs(norm - 1.0).max() < 1e-12


def test_fit_says_what_the_logged_commands_explain_and_predict_takes_the_delay(tmp_path):
    # A NanoBench flight with the default parameters: the nominal Crazyflie's torques explain
    # a few percent of the measured change in roll and pitch rate (the Rust test gives the
    # figures), the fitted ones about all of it; with the delay fitted, predict takes it.
    imported = tmp_path / "circle.csv"
    subprocess.run([str(FLIGHTLOG), "import", str(ROOT / "data" / "nanobench" / "B2_circle_slow_rep1.parquet"), "--format", "nanobench", "--out", str(imported)], check=True, capture_output=True)
    result = quadsim.fit(imported, "crazyflie")
    gains = {(e["airframe"], e["axis"]): e["effective_gain"] for e in result["explained"]}
    assert len(gains) == 6 and result["command_delay_s"] == 0.0
    assert gains[("nominal", "p")] < 0.25 and gains[("nominal", "q")] < 0.25
    # One 27 s flight, and a pair correlated at only 0.2-0.3: the gain of the fitted model
    # scatters about 1 (measured 1.0 to 2.4 on the NanoBench flights); below 0.5 or above 3
    # the fitted torques would be off by the factor the nominal ones are.
    assert 0.5 < gains[("fitted", "p")] < 3.0 and 0.5 < gains[("fitted", "q")] < 3.0
    assert any("not physical" in n for n in result["notes"])
    held = quadsim.predict(imported, result.airframe, models=["full"], horizons_s=[0.1], every_s=0.5)
    later = quadsim.predict(imported, result.airframe, models=["full"], horizons_s=[0.1], every_s=0.5, command_delay_s=0.05)
    assert later.rmse("full", 0.1, "p") != held.rmse("full", 0.1, "p")
    with pytest.raises(quadsim.QuadsimError, match="command delay"):
        quadsim.predict(imported, result.airframe, command_delay_s=2.0)
