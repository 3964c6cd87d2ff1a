//! The IDSIA nano-drone benchmark (issue 31): its raw flights are not vendored (the
//! repository has no licence), so the importer is tested on a flight in its raw schema that
//! `full` flies here with `crazyflie_brushless`: the columns map by the documented rule (the
//! motors M1..M4 to quadsim's rotors 2, 1, 4, 3, eRPM to rad/s, 65535 to missing, flags to 0
//! or 1), and the logged rotor speeds drive the models as they are, without the motor lag.

use crate::common::scratch;
use arrow_array::{ArrayRef, BooleanArray, Float64Array, RecordBatch};
use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::flightlog::{
    fit, import_idsia, predict, FitOptions, FitParameter, PredictOptions, ERPM_MISSING,
    IDSIA_COLUMNS, RADPS_PER_ERPM,
};
use quadsim::frames::State;
use quadsim::models::{build, ModelKind, ModelOptions};
use rand::{Rng, SeedableRng};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// quadsim's rotor of each IDSIA motor M1..M4.
const ROTOR_OF_MOTOR: [usize; 4] = [1, 0, 3, 2];

/// 3 s of `crazyflie_brushless` flown by `full` from 1 m, its rotor speeds stirred around
/// hover and held for each 10 ms row, written at `path` as an IDSIA raw Parquet (with the
/// benchmark's column names, a Boolean flag column and its own `ax ay az`), and the speeds
/// flown, rad/s, [row][rotor].
fn idsia_flight(path: &Path, seed: u64) -> Vec<[f64; 4]> {
    let af = Airframe::builtin("crazyflie_brushless").expect("built in");
    let max = af.rotors[0].max_speed_radps.expect("a top speed");
    let hover = max * af.hover_trim()[0].sqrt();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let start = State::at_rest(Vector3::new(0.0, 0.0, 1.0));
    let mut model = build(ModelKind::Full, &af, &start, &ModelOptions::default());
    let names = [
        "t", "x", "y", "z", "qx", "qy", "qz", "qw", "yaw", "pitch", "roll", "vx", "vy", "vz", "wx",
        "wy", "wz", "m1_erpm", "m2_erpm", "m3_erpm", "m4_erpm", "ax", "ay", "az", "Vbat",
    ];
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut speeds = Vec::new();
    for row in 0..300u64 {
        let s = model.state();
        let w: [f64; 4] = std::array::from_fn(|_| {
            hover * (1.0 + 0.003 * rng.random_range(-1.0..1.0) * f64::from(row > 0))
        });
        let q = s.attitude.q_earth_body();
        let v = s.attitude.r_earth_body() * s.velocity_body_mps;
        let erpm = |m: usize| w[ROTOR_OF_MOTOR[m]] / RADPS_PER_ERPM;
        let values = [
            row as f64 * 0.01,
            s.position_earth_m.x,
            s.position_earth_m.y,
            s.position_earth_m.z,
            q.i,
            q.j,
            q.k,
            q.w,
            s.attitude.yaw_rad,
            s.attitude.pitch_rad,
            s.attitude.roll_rad,
            v.x,
            v.y,
            v.z,
            s.rates_body_radps.x,
            s.rates_body_radps.y,
            s.rates_body_radps.z,
            erpm(0),
            erpm(1),
            erpm(2),
            erpm(3),
            0.1,
            0.2,
            9.8,
            3.7,
        ];
        for (c, x) in cols.iter_mut().zip(values) {
            c.push(x);
        }
        speeds.push(w);
        let u: [f64; 4] = std::array::from_fn(|i| (w[i] / max).powi(2));
        for k in 0..10u64 {
            model.step((row * 10 + k) as f64 * 0.001, &u, 0.001);
        }
    }
    let mut fields: Vec<(String, ArrayRef)> = names
        .iter()
        .zip(cols)
        .map(|(n, c)| (n.to_string(), Arc::new(Float64Array::from(c)) as ArrayRef))
        .collect();
    fields.push((
        "is_flying".into(),
        Arc::new(BooleanArray::from(vec![true; 300])) as ArrayRef,
    ));
    let batch = RecordBatch::try_from_iter(fields).expect("a batch");
    let file = std::fs::File::create(path).expect("create");
    let mut w = parquet::arrow::ArrowWriter::try_new(file, batch.schema(), None).expect("writer");
    w.write(&batch).expect("write");
    w.close().expect("close");
    speeds
}

/// A fresh folder of this test's own (the tests run in parallel).
fn dir(test: &str) -> PathBuf {
    let d = scratch(&format!("flightlog_idsia_{test}"));
    std::fs::create_dir_all(&d).expect("mkdir");
    d
}

#[test]
fn a_raw_flight_imports_by_the_benchmarks_rule() {
    let dir = dir("import");
    let path = dir.join("flight.parquet");
    let speeds = idsia_flight(&path, 3);
    let log = import_idsia(&path).expect("imports");
    // Each rotor's speed is its motor's eRPM × 2π/360: back to the speeds flown, to
    // rounding (a division and a multiplication).
    for (k, w) in speeds.iter().enumerate() {
        for (i, flown) in w.iter().enumerate() {
            let got = log.column(&format!("omega{}", i + 1)).expect("omega")[k];
            assert!(
                (got - flown).abs() <= 1e-12 * flown,
                "row {k} rotor {}: {got} against {flown}",
                i + 1
            );
        }
    }
    for (standard, source, _) in IDSIA_COLUMNS {
        assert!(log.column(standard).is_some(), "{standard} from {source}");
    }
    assert_eq!(log.column("p"), log.column("wx"));
    assert_eq!(log.column("is_flying").expect("the flag")[0], 1.0);
    assert_eq!(log.column("idsia_az").expect("renamed")[0], 9.8);
    assert!(
        log.column("az").is_none(),
        "the benchmark's az is not the standard one"
    );
    // A speed the telemetry did not receive (65535 eRPM) is missing, not 1143 rad/s.
    let raw = quadsim::flightlog::FlightLog::read(&path).expect("reads");
    let mut columns = raw.columns().to_vec();
    let m1 = columns
        .iter_mut()
        .find(|c| c.name == "m1_erpm")
        .expect("m1");
    m1.values[10] = ERPM_MISSING;
    let damaged = quadsim::flightlog::idsia_from_table(
        &quadsim::flightlog::FlightLog::new(raw.t_s().to_vec(), columns).expect("a table"),
    )
    .expect("maps");
    assert!(damaged.column("omega2").expect("M1 is rotor 2")[10].is_nan());
    assert!(damaged.column("omega1").expect("rotor 1")[10].is_finite());
    // Not the benchmark's: refused by what it lacks.
    let other = dir.join("other.csv");
    std::fs::write(&other, "t,a\n0,1\n0.01,2\n").expect("write");
    let e = import_idsia(&other).expect_err("refused").to_string();
    assert!(
        e.contains("other.csv") && e.contains("not an IDSIA raw flight") && e.contains("m1_erpm"),
        "{e}"
    );
}

#[test]
fn measured_rotor_speeds_drive_the_model_as_they_are() {
    // `full` flew this flight with the logged speeds held per row: replayed from the log, it
    // must fly it again to rounding (its start state's round trip through the log's columns,
    // ~1e-16, grown over 0.25 s: far under 1e-9). The same holds on an airframe given a
    // 50 ms motor lag, since measured speeds have been through the lag already; applying it
    // again, as the replay did before issue 31, leaves the rotors behind the log's speeds
    // (checked: x is then 2.8e-5 m off after 0.1 s, against under 1e-9).
    let dir = dir("speeds");
    let path = dir.join("flight.parquet");
    idsia_flight(&path, 5);
    let log = import_idsia(&path).expect("imports");
    let af = Airframe::builtin("crazyflie_brushless").expect("built in");
    let mut lagged = af.clone();
    for r in &mut lagged.rotors {
        r.motor_time_constant_s = 0.05;
    }
    let options = PredictOptions::default().with(|o| {
        o.models = vec![ModelKind::Full];
        o.horizons_s = vec![0.1, 0.25];
        o.every_s = 0.25;
        // It starts in the air and sinks and drifts as its stirred rotors turn it.
        o.min_height_m = -1e3;
    });
    for airframe in [&af, &lagged] {
        let p = predict(&log, airframe, &options).expect("predicts");
        assert!(p.measured_speeds && p.commands.contains("without the motor lag"));
        assert!(p.starts >= 10, "{} starts", p.starts);
        for row in p.rows.iter().filter(|r| r.model.to_string() == "full") {
            assert!(
                row.rmse < 1e-9,
                "{} {} {}: {}",
                airframe.name,
                row.horizon_s,
                row.state,
                row.rmse
            );
        }
        let c = p.thrust_check.expect("a thrust check");
        assert!((c.ratio - 1.0).abs() < 0.02, "thrust ratio {}", c.ratio);
    }
    // The motor lag cannot be fitted to measured speeds: refused by name.
    let e = fit(
        &[log],
        &lagged,
        &FitOptions::default().with(|o| {
            o.parameters = vec![FitParameter::MotorLag];
            o.min_height_m = -1e3;
        }),
        &|_| {},
    )
    .map(|_| ())
    .expect_err("refused")
    .to_string();
    assert!(
        e.contains("measured rotor speeds") && e.contains("motor_lag"),
        "{e}"
    );
}

#[test]
fn the_benchmarks_metric_equals_a_hand_computation() {
    // The reference airframe (no drag) at hover trim, flying at a constant 0.5 m/s (0.3 along
    // x, 0.4 along y) for 3 s, logged every 10 ms. Holding the start state, the position
    // error after h log steps is exactly 0.5 m/s × h × 0.01 s at every start point, and the
    // velocity, attitude and rate errors are 0: the MAE of the norm at h = 1, 10 and 50 is
    // 0.005, 0.05 and 0.25 m, and SimErr, the sum over h = 1..50, is 0.005 × 1275 = 6.375 m.
    // `full`, which wrote the log, predicts it to rounding. Every sample is a start point:
    // the 300 rows less the 50 of the longest horizon.
    use quadsim::flightlog::idsia_scores;
    let af = crate::common::reference();
    let mut start = State::at_rest(Vector3::new(0.0, 0.0, 2.0));
    start.velocity_body_mps = Vector3::new(0.3, 0.4, 0.0);
    let mut model = build(ModelKind::Full, &af, &start, &ModelOptions::default());
    let trim = af.hover_trim();
    let names = [
        "throttle1",
        "throttle2",
        "throttle3",
        "throttle4",
        "x",
        "y",
        "z",
        "qw",
        "qx",
        "qy",
        "qz",
        "vx",
        "vy",
        "vz",
        "p",
        "q",
        "r",
    ];
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut t_s = Vec::new();
    for row in 0..300u64 {
        let s = model.state();
        let q = s.attitude.q_earth_body();
        let v = s.attitude.r_earth_body() * s.velocity_body_mps;
        let values = [
            trim[0],
            trim[1],
            trim[2],
            trim[3],
            s.position_earth_m.x,
            s.position_earth_m.y,
            s.position_earth_m.z,
            q.w,
            q.i,
            q.j,
            q.k,
            v.x,
            v.y,
            v.z,
            s.rates_body_radps.x,
            s.rates_body_radps.y,
            s.rates_body_radps.z,
        ];
        for (c, x) in cols.iter_mut().zip(values) {
            c.push(x);
        }
        t_s.push(row as f64 * 0.01);
        for k in 0..10u64 {
            model.step((row * 10 + k) as f64 * 0.001, &trim, 0.001);
        }
    }
    let log = crate::common::log_of(t_s, &names, cols);
    let s = idsia_scores(&[log], &af, &[ModelKind::Full], 0.001, -10.0, 0.0).expect("scores");
    assert_eq!(s.starts, 250);
    let row = |model: &str, h: usize| {
        s.rows
            .iter()
            .find(|r| r.model.to_string() == model && r.h_steps == h)
            .expect("a row")
    };
    for (h, position) in [(1, 0.005), (10, 0.05), (50, 0.25), (0, 6.375)] {
        let r = row("hold", h);
        assert!((r.position_m - position).abs() < 1e-9, "hold h={h}: {r:?}");
        assert!(
            r.velocity_mps < 1e-12 && r.attitude_rad < 1e-12 && r.rates_radps < 1e-12,
            "{r:?}"
        );
        let f = row("full", h);
        for v in [f.position_m, f.velocity_mps, f.attitude_rad, f.rates_radps] {
            assert!(v < 1e-9, "full h={h}: {f:?}");
        }
    }
    assert!(s
        .csv()
        .starts_with("model,h_steps,position_m,velocity_mps,attitude_rad,rates_radps\nfull,1,"));
}

#[test]
fn the_command_writes_the_benchmarks_table_per_log_and_pooled() {
    use crate::common::{flightlog_cmd, read_csv, text};
    let dir = dir("cli");
    let mut logs = Vec::new();
    for seed in [7, 8] {
        let raw = dir.join(format!("run{seed}.parquet"));
        idsia_flight(&raw, seed);
        let out = dir.join(format!("run{seed}.csv"));
        let o = flightlog_cmd(&[
            "import",
            raw.to_str().expect("utf-8"),
            "--format",
            "idsia",
            "--out",
            out.to_str().expect("utf-8"),
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        logs.push(out);
    }
    let out = dir.join("scores");
    let mut args = vec!["predict"];
    args.extend(logs.iter().map(|p| p.to_str().expect("utf-8")));
    args.extend([
        "--protocol",
        "idsia",
        "--airframe",
        "crazyflie_brushless",
        "--models",
        "full",
        "--min-height",
        "-1000",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    let o = flightlog_cmd(&args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    for name in ["run7", "run8", "pooled"] {
        let (header, rows) = read_csv(&out.join(format!("{name}.idsia.csv")));
        assert_eq!(
            header,
            [
                "model",
                "h_steps",
                "position_m",
                "velocity_mps",
                "attitude_rad",
                "rates_radps"
            ]
        );
        // full and hold, at 1, 10, 50 steps and SimErr (0); full flies its own flights to
        // rounding, so its every figure is under 1e-9 and hold's position error is not.
        assert_eq!(rows.len(), 8, "{name}");
        for r in &rows {
            let v: Vec<f64> = r
                .iter()
                .skip(2)
                .map(|x| x.parse().expect("a number"))
                .collect();
            match &r[0] {
                "full" => assert!(v.iter().all(|x| *x < 1e-9), "{name}: {r:?}"),
                _ => assert!(v[0] > 1e-4, "{name}: {r:?}"),
            }
        }
    }
    // The side-by-side report: hold's and full's position rows as the pooled CSV has them
    // (to the report's 4 decimals), beside the paper's published rows as the issue quotes
    // them (physics + residual's position at 1, 10 and 50 steps; the best SimErr in rates).
    let md = std::fs::read_to_string(out.join("pooled.idsia.md")).expect("pooled.idsia.md");
    let (_, rows) = read_csv(&out.join("pooled.idsia.csv"));
    let hold: Vec<f64> = rows
        .iter()
        .filter(|r| &r[0] == "hold")
        .map(|r| r[2].parse().expect("a number"))
        .collect();
    let position = md.split("## Velocity").next().expect("a position section");
    let hold_row = format!(
        "| {:.4} | {:.4} | {:.4} | {:.4} |",
        hold[0], hold[1], hold[2], hold[3]
    );
    assert!(position.contains(&hold_row), "{hold_row}\n{md}");
    assert!(position.contains("| full, crazyflie_brushless ("), "{md}");
    assert!(position.contains("| published: physics + residual | 0.0016 | 0.0166 | 0.1119 | - |"));
    assert!(md.contains("| published: the best | - | - | - | 28.9873 |"));
    assert!(md.contains(", raw."), "{md}");
    // The fit's held-out logs by the same protocol: nominal and fitted side by side.
    let fitted = dir.join("fit");
    let o = flightlog_cmd(&[
        "fit",
        logs[0].to_str().expect("utf-8"),
        "--airframe",
        "crazyflie_brushless",
        "--fit",
        "thrust",
        "--min-height",
        "-1000",
        "--test",
        logs[1].to_str().expect("utf-8"),
        "--test-models",
        "full",
        "--test-protocol",
        "idsia",
        "--out",
        fitted.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (header, rows) = read_csv(&fitted.join("test.idsia.csv"));
    assert_eq!(header[..2], ["airframe", "model"]);
    // nominal and fitted, each full and hold at 1, 10, 50 steps and SimErr.
    assert_eq!(rows.len(), 16);
    let one = std::fs::read_to_string(fitted.join("test.idsia.md")).expect("test.idsia.md");
    assert!(
        one.contains("| full, nominal (") && one.contains("| full, fitted ("),
        "{one}"
    );
}
