//! Multi-step prediction of flight logs (issue 19): on a log that quadsim's own `full` model
//! wrote, `full` predicts it to rounding and `rapier` to first order in dt; states the log
//! lacks are filled and said; bad logs and options are refused by name; on real Crazyflie
//! flights the models beat holding the start state where physics says they must.

use crate::common::{crazypad, files_in, flightlog_cmd, rmse, scratch, text};
use nalgebra::Vector3;
use quadsim::airframe::{Airframe, Throttles};
use quadsim::flightlog::{predict, Column, FlightLog, PredictError, PredictOptions};
use quadsim::frames::State;
use quadsim::models::{build, ModelKind, ModelOptions};
use rand::{Rng, SeedableRng};
use std::process::Command;

/// 6 s of `airframe` on `full` (dt 1 ms), from hover at 2 m, its throttles drawn afresh
/// every 10 ms around trim (±`spread`; the first row at trim), logged every 10 ms: the throttles applied from each
/// row to the next, and the whole state (earth velocity, Euler angles, body rates).
fn synthetic_log(airframe: &Airframe, spread: f64, seed: u64) -> FlightLog {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let start = State::at_rest(Vector3::new(0.0, 0.0, 2.0));
    let mut model = build(ModelKind::Full, airframe, &start, &ModelOptions::default());
    let trim = airframe.hover_trim();
    let names = [
        "throttle1",
        "throttle2",
        "throttle3",
        "throttle4",
        "x",
        "y",
        "z",
        "roll",
        "pitch",
        "yaw",
        "vx",
        "vy",
        "vz",
        "p",
        "q",
        "r",
    ];
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut t_s = Vec::new();
    for row in 0..600u64 {
        let s = model.state();
        // A pair of opposite rotors' common change stirs roll and pitch as well as yaw.
        // The first row at trim, where the model's rotors start (at hover).
        let u: Throttles = std::array::from_fn(|i| {
            trim[i] * (1.0 + spread * rng.random_range(-1.0..1.0) * f64::from(row > 0))
        });
        let v = s.attitude.r_earth_body() * s.velocity_body_mps;
        let values = [
            u[0],
            u[1],
            u[2],
            u[3],
            s.position_earth_m.x,
            s.position_earth_m.y,
            s.position_earth_m.z,
            s.attitude.roll_rad,
            s.attitude.pitch_rad,
            s.attitude.yaw_rad,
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
            model.step((row * 10 + k) as f64 * 0.001, &u, 0.001);
        }
    }
    crate::common::log_of(t_s, &names, cols)
}

fn reference() -> Airframe {
    Airframe::builtin("quadrotor").expect("built in")
}

#[test]
fn full_predicts_its_own_log_to_rounding_and_rapier_to_first_order() {
    // The log is `full`'s own flight, its commands held from row to row as the replay holds
    // them, its whole state logged: `full` restarted from any row flies the same path, so its
    // error is the start state's round trip through the log's columns (Euler angles and
    // earth velocity: ~1e-16) grown over the horizon, far under 1e-9 m. `rapier` integrates
    // the same forces with its own first-order scheme: its error halves with dt (checked at
    // 1 and 0.5 ms), and stays under 1 mm at 0.25 s. Holding the start state is far worse.
    let af = reference();
    let log = synthetic_log(&af, 0.02, 7);
    let options = |dt: f64| {
        PredictOptions::default().with(|o| {
            o.models = vec![ModelKind::Full, ModelKind::Rapier];
            o.horizons_s = vec![0.1, 0.25];
            o.every_s = 0.25;
            o.dt_s = dt;
            o.min_height_m = -10.0;
        })
    };
    let p = predict(&log, &af, &options(0.001)).expect("predicts");
    assert_eq!(
        p.compared.iter().map(|c| c.name()).collect::<Vec<_>>(),
        ["x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw", "attitude", "p", "q", "r"]
    );
    // 6 s less the 0.25 s horizon, a start every 0.25 s (one row later when the sum of the
    // times rounds below the next row).
    assert!(p.starts >= 20, "{} start points", p.starts);
    for state in ["x", "y", "z", "roll", "pitch", "yaw", "attitude"] {
        for h in [0.1, 0.25] {
            let e = rmse(&p, "full", h, state);
            assert!(e < 1e-9, "full {h} {state}: {e}");
        }
    }
    let fine = predict(&log, &af, &options(0.0005)).expect("predicts");
    for state in ["x", "z", "roll", "yaw"] {
        let (coarse, half) = (
            rmse(&p, "rapier", 0.25, state),
            rmse(&fine, "rapier", 0.25, state),
        );
        assert!(coarse < 1e-3, "rapier {state}: {coarse}");
        let ratio = half / coarse;
        assert!(
            (0.4..0.6).contains(&ratio),
            "rapier {state}: {coarse} then {half}, ratio {ratio}"
        );
        let hold = rmse(&p, "hold", 0.25, state);
        assert!(
            hold > 10.0 * coarse,
            "hold {state}: {hold} against rapier's {coarse}"
        );
    }
    // The commands: throttles as logged, none clamped, the rotor speeds at hover as ever.
    assert!(p.commands.starts_with("throttle1..4"), "{}", p.commands);
    assert_eq!(p.clamped_share, 0.0);
}

#[test]
fn states_the_log_lacks_are_filled_from_what_it_has_and_said() {
    // The same flight without pitch, velocities and rates, as the CrazyPAD motor logs lack
    // some: the start state takes pitch 0, the velocity from the position's differences and
    // the rates from the angles', and the summary says each. The comparison leaves them out.
    let af = reference();
    let full = synthetic_log(&af, 0.02, 7);
    let keep = [
        "throttle1",
        "throttle2",
        "throttle3",
        "throttle4",
        "x",
        "y",
        "z",
        "roll",
        "yaw",
    ];
    let columns = full
        .columns()
        .iter()
        .filter(|c| keep.contains(&c.name.as_str()))
        .cloned()
        .collect();
    let log = FlightLog::new(full.t_s().to_vec(), columns).expect("a log");
    let options = PredictOptions::default().with(|o| {
        o.models = vec![ModelKind::Full];
        o.horizons_s = vec![0.1];
        o.every_s = 0.5;
        o.min_height_m = -10.0;
    });
    let p = predict(&log, &af, &options).expect("predicts");
    assert_eq!(
        p.compared.iter().map(|c| c.name()).collect::<Vec<_>>(),
        ["x", "y", "z", "roll", "yaw"]
    );
    let filled = p.filled.join("\n");
    for needle in [
        "pitch: not logged, taken as 0",
        "velocity: not logged, from the position's central differences",
        "rates p q r: not logged",
    ] {
        assert!(filled.contains(needle), "{filled}");
    }
    // The pitch the vehicle really had is missing from each start, so the prediction is no
    // longer exact; still, over 0.1 s the differences' velocity (10 ms apart, a 2% stirred
    // hover) keeps the height within a centimetre.
    let e = rmse(&p, "full", 0.1, "z");
    assert!(e > 1e-9 && e < 0.01, "{e}");
}

#[test]
fn bad_logs_and_options_are_refused_by_name() {
    let af = reference();
    let log = synthetic_log(&af, 0.02, 7);
    let keep = |names: &[&str]| {
        let columns = log
            .columns()
            .iter()
            .filter(|c| names.contains(&c.name.as_str()))
            .cloned()
            .collect();
        FlightLog::new(log.t_s().to_vec(), columns).expect("a log")
    };
    let err = |l: &FlightLog, a: &Airframe, o: &PredictOptions| {
        predict(l, a, o).expect_err("refused").to_string()
    };
    let o = PredictOptions::default();
    assert!(err(&keep(&["x", "y", "z"]), &af, &o)
        .contains("the log has no commands: throttle1..4, omega1..4 or pwm1..4"));
    assert!(err(
        &keep(&["throttle1", "throttle2", "throttle3", "throttle4", "x", "y"]),
        &af,
        &o
    )
    .contains("the log has no 'z'"));
    // Raw commands need the airframe's command map and the battery voltage.
    let raw = {
        let mut columns: Vec<Column> = log
            .columns()
            .iter()
            .filter(|c| ["x", "y", "z"].contains(&c.name.as_str()))
            .cloned()
            .collect();
        for i in 1..=4 {
            columns.push(Column {
                name: format!("pwm{i}"),
                values: vec![30000.0; log.len()],
            });
        }
        FlightLog::new(log.t_s().to_vec(), columns).expect("a log")
    };
    assert!(err(&raw, &af, &o).contains("the command map needs the battery voltage, vbat_v"));
    let mut with_vbat = raw.columns().to_vec();
    with_vbat.push(Column {
        name: "vbat_v".into(),
        values: vec![3.7; log.len()],
    });
    let with_vbat = FlightLog::new(log.t_s().to_vec(), with_vbat).expect("a log");
    let e = err(&with_vbat, &af, &o);
    assert!(e.contains("has no command map"), "{e}");
    // Never above its start: the log starts at 2 m and stays near it.
    let high = PredictOptions::default().with(|o| o.min_height_m = 5.0);
    let e = err(&log, &af, &high);
    assert!(
        e.contains("no start point: the log is never 5 m above its first height"),
        "{e}"
    );
    // Issue 30: the message says what to change, with the flag. This log starts at 2 m and
    // comes down 0.44 m below that: it starts in the air, so the fix is a negative threshold.
    assert!(
        e.contains("starts in the air") && e.contains("--min-height -0.5"),
        "{e}"
    );
    // Lowered by a further 1 m over its length, it has no point 0.1 m above its start for the
    // default horizons either, and the threshold the message gives is below its lowest point.
    let descending: Vec<Column> = log
        .columns()
        .iter()
        .map(|c| {
            let mut c = c.clone();
            if c.name == "z" {
                let n = c.values.len() as f64;
                for (k, v) in c.values.iter_mut().enumerate() {
                    *v -= 1.0 * k as f64 / n;
                }
            }
            c
        })
        .collect();
    let descending = FlightLog::new(log.t_s().to_vec(), descending).expect("a log");
    let e = err(&descending, &af, &o);
    assert!(
        e.contains("starts in the air") && e.contains("--min-height -1.5"),
        "{e}"
    );
    for (options, needle) in [
        (
            PredictOptions::default().with(|o| o.horizons_s = vec![0.1005]),
            "a whole number of steps of 0.001 s, got 0.1005",
        ),
        (
            PredictOptions::default().with(|o| o.horizons_s = vec![]),
            "horizons: give 1 to 100",
        ),
        (
            PredictOptions::default().with(|o| o.dt_s = f64::NAN),
            "dt: must be > 0 s",
        ),
        (
            PredictOptions::default().with(|o| o.every_s = 1e-9),
            "every: must be > 0 s and give at most 100000 start points",
        ),
        (
            PredictOptions::default().with(|o| o.models = vec![]),
            "models: give at least one",
        ),
    ] {
        let e = predict(&log, &af, &options).expect_err(needle);
        assert!(
            matches!(e, PredictError::Options(_)) && e.to_string().contains(needle),
            "{e}"
        );
    }
}

#[test]
fn real_flights_are_predicted_and_the_models_beat_holding_the_start_where_they_must() {
    // Two CrazyPAD flights imported and predicted by the command, with the built-in
    // Crazyflie (its Bitcraze command map). The report says what was compared and how the
    // start was filled. A physical fact the models must show: over 0.1 s the position moves
    // by the measured start velocity times 0.1 s (up to 6 cm at the 0.6 m/s of these
    // flights), which holding the start position ignores; `full` and `rapier` carry it, so
    // their x error must be well under hold's: measured 7-9% of hold's; 75% leaves room, and a
    // model that lost the start velocity or flew the commands wrongly would be at or above
    // hold's. In z the vehicle mostly holds its height and the nominal thrust decides:
    // the command map's thrust is 0.99 of the weight in the air on E8_log00 but 0.93 on
    // E9_log01, whose z error is then 95% of hold's (21% on E8_log00); so in z the models
    // must only beat hold. Nothing is tuned to the data.
    let dir = scratch("flightlog_predict");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let mut logs = Vec::new();
    for name in ["E8_log00", "E9_log01"] {
        let out = dir.join(format!("{name}.csv"));
        let o = flightlog_cmd(&[
            "import",
            crazypad()
                .join("motor_data")
                .join(name)
                .to_str()
                .expect("utf-8"),
            "--format",
            "cfusd",
            "--out",
            out.to_str().expect("utf-8"),
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        logs.push(out);
    }
    let out = dir.join("predict");
    let mut args = vec!["predict".to_string()];
    args.extend(logs.iter().map(|p| p.to_str().expect("utf-8").to_string()));
    args.extend(
        [
            "--airframe",
            "crazyflie",
            "--out",
            out.to_str().expect("utf-8"),
            "--quiet",
        ]
        .map(String::from),
    );
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = flightlog_cmd(&args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mut files = files_in(&out);
    files.sort();
    assert_eq!(
        files,
        [
            "E8_log00.predict.csv",
            "E8_log00.predict.md",
            "E8_log00.predict.png",
            "E8_log00.predict.svg",
            "E9_log01.predict.csv",
            "E9_log01.predict.md",
            "E9_log01.predict.png",
            "E9_log01.predict.svg"
        ]
    );
    for name in ["E8_log00", "E9_log01"] {
        let md = std::fs::read_to_string(out.join(format!("{name}.predict.md"))).expect("md");
        for needle in ["**Compared:** x, y, z, vx, vy, vz, roll, yaw (the states the log has); not logged, so not compared: pitch, attitude, p, q, r.", "pitch: not logged, taken as 0", "pwm1..4 and vbat_v, through the airframe's command map", "## RMSE after 0.5 s"] {
            assert!(md.contains(needle), "{name}: {needle}\n{md}");
        }
        let (header, rows) = crate::common::read_csv(&out.join(format!("{name}.predict.csv")));
        assert_eq!(
            header,
            ["model", "horizon_s", "state", "unit", "rmse", "starts"]
        );
        let get = |model: &str, h: &str, state: &str| -> f64 {
            rows.iter()
                .find(|r| &r[0] == model && &r[1] == h && &r[2] == state)
                .map(|r| r[4].parse().expect("rmse"))
                .expect("row")
        };
        for model in ["full", "rapier"] {
            for (state, share) in [("x", 0.75), ("z", 1.0)] {
                let (m, hold) = (get(model, "0.1", state), get("hold", "0.1", state));
                assert!(
                    m < share * hold,
                    "{name} {model} {state}: {m} against hold's {hold}"
                );
            }
        }
    }
    // The start points fly in parallel: one thread gives the same bytes.
    let one = dir.join("predict_one_thread");
    let mut args1: Vec<&str> = args.clone();
    let one_str = one.to_str().expect("utf-8").to_string();
    let at = args1.iter().position(|a| *a == "--out").expect("--out") + 1;
    args1[at] = &one_str;
    let o = Command::new(env!("CARGO_BIN_EXE_flightlog"))
        .args(&args1)
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", text(&o.stderr));
    for f in [
        "E8_log00.predict.csv",
        "E8_log00.predict.md",
        "E9_log01.predict.csv",
    ] {
        let read = |d: &std::path::Path| std::fs::read(d.join(f)).expect("written");
        assert_eq!(read(&out), read(&one), "{f}");
    }
    // A log the command cannot read, and an airframe without a command map, are refused
    // by name, with nothing written.
    let bad = dir.join("bad_out");
    let o = flightlog_cmd(&[
        "predict",
        logs[0].to_str().expect("utf-8"),
        "--airframe",
        "quadrotor",
        "--out",
        bad.to_str().expect("utf-8"),
    ]);
    assert!(
        !o.status.success() && text(&o.stderr).contains("has no command map"),
        "{}",
        text(&o.stderr)
    );
    assert!(files_in(&bad).is_empty());
    let o = flightlog_cmd(&[
        "predict",
        logs[0].to_str().expect("utf-8"),
        "--airframe",
        "crazyflie",
        "--models",
        "full,euler",
        "--out",
        bad.to_str().expect("utf-8"),
    ]);
    assert!(
        !o.status.success() && text(&o.stderr).contains("--models"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn with_motor_lag_the_rotors_start_where_the_commands_drove_them() {
    // On a log that `full` wrote with the Crazyflie (motor lag 72 ms) from its hover speeds,
    // the replay's start speeds, run from the first logged command through the same lag,
    // are the model's own (the log's first row is at trim, where the model's rotors started):
    // `full` predicts its own log to 1e-9 m, as without lag. The test fails when the
    // replay starts the rotors at hover at every start point. A first row without
    // commands (a CSV log's blank) is held through, not spread as NaN into every speed.
    let af = Airframe::builtin("crazyflie").expect("built in");
    let log = synthetic_log(&af, 0.02, 11);
    let options = PredictOptions::default().with(|o| {
        o.models = vec![ModelKind::Full];
        o.horizons_s = vec![0.1, 0.25];
        o.every_s = 0.25;
        o.min_height_m = -10.0;
    });
    let p = predict(&log, &af, &options).expect("predicts");
    assert!(
        p.filled.iter().any(|f| f.contains("motor lag")),
        "{:?}",
        p.filled
    );
    for state in ["x", "z", "roll", "yaw"] {
        let e = rmse(&p, "full", 0.25, state);
        assert!(e < 1e-9, "full {state}: {e}");
    }
    let columns: Vec<Column> = log
        .columns()
        .iter()
        .map(|c| {
            let mut c = c.clone();
            if c.name == "throttle1" {
                c.values[0] = f64::NAN;
            }
            c
        })
        .collect();
    let blank = FlightLog::new(log.t_s().to_vec(), columns).expect("a log");
    let p = predict(&blank, &af, &options).expect("predicts");
    for state in ["x", "z", "roll", "yaw"] {
        let e = rmse(&p, "full", 0.25, state);
        // The speeds then start from row 1's command, 1% off the model's: a few mm or mrad
        // over 0.25 s at the first start point alone.
        assert!(
            e.is_finite() && e < 0.01,
            "full {state} with a blank first row: {e}"
        );
    }
}
