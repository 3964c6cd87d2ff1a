//! NanoBench (issue 31): the vendored flights hold the source CSVs' values bit for bit, the
//! importer (`--format nanobench`) maps them into quadsim's table by the documented rule (CSV
//! and Parquet alike), and the flights' own physics checks the frames: the velocity is the
//! position's rate, the gyro turns the way the Vicon's quaternion does, and the accelerometer
//! reads g upward.

use crate::common::{central_rates, fit_line, flightlog_cmd, scratch, text};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use quadsim::flightlog::{import_nanobench, Column, FlightLog, NANOBENCH_COLUMNS};
use sha2::{Digest, Sha256};
use std::path::PathBuf;

fn data() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/nanobench")
}

/// SHA-256 of values as little-endian f64, as scripts/nanobench_subset.py hashes them.
fn sha(values: &[f64]) -> String {
    let mut h = Sha256::new();
    for v in values {
        h.update(v.to_le_bytes());
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

fn reference() -> serde_json::Value {
    serde_json::from_str(
        &std::fs::read_to_string(data().join("reference.json")).expect("reference.json"),
    )
    .expect("valid JSON")
}

fn col<'a>(log: &'a FlightLog, name: &str) -> &'a [f64] {
    log.column(name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

#[test]
fn the_vendored_flights_hold_the_source_csvs_values_bit_for_bit() {
    let reference = reference();
    let flights = reference.as_object().expect("flights");
    assert_eq!(flights.len(), 10);
    for (name, f) in flights {
        let raw = FlightLog::read(&data().join(format!("{name}.parquet"))).expect("reads");
        assert_eq!(
            raw.len() as u64,
            f["rows"].as_u64().expect("rows"),
            "{name}"
        );
        for (column, r) in f["columns"].as_object().expect("columns") {
            let values = if column == "t" {
                raw.t_s()
            } else {
                col(&raw, column)
            };
            let first: f64 = r["first"]
                .as_str()
                .expect("text")
                .parse()
                .expect("a number");
            let last: f64 = r["last"].as_str().expect("text").parse().expect("a number");
            assert_eq!(values[0].to_bits(), first.to_bits(), "{name} {column}");
            assert_eq!(
                values[values.len() - 1].to_bits(),
                last.to_bits(),
                "{name} {column}"
            );
            assert_eq!(sha(values), r["sha256"], "{name} {column}");
        }
    }
}

#[test]
fn the_importer_maps_nanobench_by_its_rule_from_csv_and_parquet() {
    // Each standard column is its NanoBench source times its scale, exactly (g to m/s², the
    // Euler angles as they are, in radians, the Crazyflie's motors M1..M4 to quadsim's rotors 2, 1, 4, 3);
    // the time starts at 0; NanoBench's own columns stay under their names. A CSV written
    // with NanoBench's header imports to the same table as the Parquet.
    let path = data().join("B8_star_fast_rep1.parquet");
    let raw = FlightLog::read(&path).expect("reads");
    let log = import_nanobench(&path).expect("imports");
    let t0 = raw.t_s()[0];
    assert_eq!(log.t_s()[0], 0.0);
    for (a, b) in log.t_s().iter().zip(raw.t_s()) {
        assert_eq!(a.to_bits(), (b - t0).to_bits());
    }
    for (standard, source, scale) in NANOBENCH_COLUMNS {
        for (a, b) in col(&log, standard).iter().zip(col(&raw, source)) {
            assert_eq!(
                a.to_bits(),
                (b * scale).to_bits(),
                "{standard} from {source}"
            );
        }
    }
    assert_eq!(col(&log, "pwm2"), col(&raw, "motor_motor_m1"));
    assert_eq!(col(&log, "pwm1"), col(&raw, "motor_motor_m2"));
    assert_eq!(col(&log, "imu_gyro_x"), col(&raw, "imu_gyro_x"));
    // The same flight's first 300 rows as a NanoBench CSV (its header begins with t).
    let dir = scratch("flightlog_nanobench");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let head = |x: &[f64]| x[..300].to_vec();
    let columns: Vec<Column> = raw
        .columns()
        .iter()
        .map(|c| Column {
            name: c.name.clone(),
            values: head(&c.values),
        })
        .collect();
    let csv = dir.join("star_head.csv");
    FlightLog::new(head(raw.t_s()), columns)
        .expect("a table")
        .write(&csv)
        .expect("writes");
    let from_csv = import_nanobench(&csv).expect("imports the CSV");
    for (standard, _, _) in NANOBENCH_COLUMNS {
        assert_eq!(
            col(&from_csv, standard),
            &col(&log, standard)[..300],
            "{standard}"
        );
    }
    // The command line: the same table, and a table that is not NanoBench's refused by the
    // columns it lacks, writing nothing.
    let out = dir.join("star.csv");
    let o = flightlog_cmd(&[
        "import",
        path.to_str().expect("utf-8"),
        "--format",
        "nanobench",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(FlightLog::read(&out).expect("reads"), log);
    let not_nb = dir.join("not_nanobench.csv");
    std::fs::write(&not_nb, "t,a\n0,1\n0.01,2\n").expect("write");
    let bad = dir.join("bad.csv");
    let o = flightlog_cmd(&[
        "import",
        not_nb.to_str().expect("utf-8"),
        "--format",
        "nanobench",
        "--out",
        bad.to_str().expect("utf-8"),
    ]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("not_nanobench.csv")
            && err.contains("not a NanoBench log")
            && err.contains("motor_motor_m1"),
        "{err}"
    );
    assert!(!bad.exists());
}

#[test]
fn the_flights_own_physics_checks_the_frames() {
    // On every vendored flight, in the air: the Vicon velocity against the rate of its
    // position (slope 1 to 3%: the velocity is a Savitzky-Golay derivative of the same
    // position); the IMU's body rates against the rates of the Vicon's quaternion, in the
    // body frame: slopes above 0.2 and correlations above 0.4 on each axis (measured: roll
    // and pitch 0.63-0.84 and 0.76-0.90, yaw 0.27-0.35 and 0.51-0.57, the yaw rates being
    // small against the noise of the Vicon's attitude differences at 100 Hz, which also
    // attenuates the slopes); a gyro axis of the wrong sign or frame gives a negative slope;
    // the Euler columns the quaternion's angles; the accelerometer's mean along body z
    // within 5% of g upward (measured 9.81-9.89 m/s²:
    // hovering and cruising, the thrust carries the weight).
    for name in [
        "B2_circle_fast_rep1",
        "B3_figure8_medium_rep1",
        "B8_star_fast_rep1",
        "B8_star_slow_rep1",
    ] {
        let log = import_nanobench(&data().join(format!("{name}.parquet"))).expect("imports");
        let t = log.t_s();
        let z = col(&log, "z");
        let ground = z[0];
        let air: Vec<usize> = (1..t.len() - 1).filter(|&k| z[k] > ground + 0.3).collect();
        assert!(air.len() > 500, "{name}: {} rows in the air", air.len());
        for (p, v) in [("x", "vx"), ("y", "vy"), ("z", "vz")] {
            let (d, at) = central_rates(t, col(&log, p), col(&log, v));
            let (slope, r) = fit_line(&d, &at);
            assert!(
                (slope - 1.0).abs() < 0.03 && r > 0.99,
                "{name} {v}: slope {slope}, r {r}"
            );
        }
        let q: Vec<UnitQuaternion<f64>> = (0..t.len())
            .map(|k| {
                UnitQuaternion::from_quaternion(Quaternion::new(
                    col(&log, "qw")[k],
                    col(&log, "qx")[k],
                    col(&log, "qy")[k],
                    col(&log, "qz")[k],
                ))
            })
            .collect();
        let mut from_q: [Vec<f64>; 3] = Default::default();
        let mut gyro: [Vec<f64>; 3] = Default::default();
        for &k in &air {
            let w = (q[k - 1].inverse() * q[k + 1]).scaled_axis() / (t[k + 1] - t[k - 1]);
            let g = Vector3::new(col(&log, "p")[k], col(&log, "q")[k], col(&log, "r")[k]);
            for i in 0..3 {
                from_q[i].push(w[i]);
                gyro[i].push(g[i]);
            }
        }
        for i in 0..3 {
            let (slope, r) = fit_line(&from_q[i], &gyro[i]);
            assert!(
                slope > 0.2 && r > 0.4,
                "{name} rate {i}: slope {slope}, r {r}"
            );
        }
        // The Euler columns are the quaternion's Z-Y-X angles, in radians, to the file's
        // 9 decimals (a degree read as a radian, or the reverse, is off by a factor 57).
        for (k, q) in q.iter().enumerate() {
            let (roll, pitch, yaw) = q.euler_angles();
            for (name_e, want) in [("roll", roll), ("pitch", pitch), ("yaw", yaw)] {
                let got = col(&log, name_e)[k];
                assert!(
                    (got - want).abs() < 1e-6,
                    "{name} {name_e} row {k}: {got} against {want}"
                );
            }
        }
        let az: f64 = air.iter().map(|&k| col(&log, "az")[k]).sum::<f64>() / air.len() as f64;
        assert!((az / 9.81 - 1.0).abs() < 0.05, "{name}: mean az {az}");
    }
}

#[test]
fn predict_says_when_the_command_map_does_not_describe_the_vehicle() {
    // Issue 31: on NanoBench the built-in crazyflie's command map (Bitcraze's, for a 27-30 g
    // Crazyflie 2.1 with legacy propellers) gives 1.58 × the thrust the accelerometer
    // measured (mass × az) on the fast star: in the air the motors run at 88% PWM from a
    // 3.4 V battery, where the vehicle the map was fitted on hovers at about 70%. That is
    // the vertical error the issue measured after 10 ms (vz 0.057 m/s: 5.7 m/s² of excess
    // thrust), and predict must say so instead of leaving it to be found. Measured ratios
    // on the four flights: 1.55-1.60; a warning past ±15%. On the CrazyPAD flights, the
    // vehicle the map describes, the ratio at the start points is 1.00 and 0.93 (against the
    // weight: those logs have no accelerometer), within 10%, and there is no warning.
    use crate::common::crazypad;
    use quadsim::airframe::Airframe;
    use quadsim::flightlog::{import_cfusd, predict, CfusdOptions, PredictOptions};
    use quadsim::models::ModelKind;
    let af = Airframe::builtin("crazyflie").expect("built in");
    let options = PredictOptions::default().with(|o| {
        o.models = vec![ModelKind::Full];
        o.horizons_s = vec![0.01];
        o.every_s = 0.5;
    });
    for name in [
        "B2_circle_fast_rep1",
        "B3_figure8_medium_rep1",
        "B8_star_fast_rep1",
        "B8_star_slow_rep1",
    ] {
        let log = import_nanobench(&data().join(format!("{name}.parquet"))).expect("imports");
        let p = predict(&log, &af, &options).expect("predicts");
        let c = p.thrust_check.expect("a thrust check");
        assert_eq!(c.against, "mass × az");
        assert!((1.45..1.75).contains(&c.ratio), "{name}: {}", c.ratio);
        assert!(
            c.warning().is_some_and(|w| w.contains("command map")),
            "{name}"
        );
    }
    for name in ["E8_log00", "E9_log01"] {
        let log = import_cfusd(
            &crazypad().join("motor_data").join(name),
            &CfusdOptions::default(),
            None,
        )
        .expect("imports");
        let p = predict(&log, &af, &options).expect("predicts");
        let c = p.thrust_check.expect("a thrust check");
        assert!(
            (c.ratio - 1.0).abs() < 0.1 && c.warning().is_none(),
            "{name}: {}",
            c.ratio
        );
    }
}
