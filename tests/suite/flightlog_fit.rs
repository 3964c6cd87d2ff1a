//! Fitting an airframe to flight logs (issue 19): on logs that quadsim flew with a known,
//! altered Crazyflie (thrust 10% low, inertia 20% high, a faster motor, more rotor drag) and
//! measured with motion-capture noise, the fit recovers every parameter within three
//! standard errors, the thrust to better than 1%, and its predictions of a held-out flight
//! are as good as the true airframe's.

use crate::common::rmse;
use nalgebra::Vector3;
use quadsim::airframe::{Airframe, Throttles};
use quadsim::control::{CascadedPid, Controller, Measurement, PidGains, Reference};
use quadsim::flightlog::{fit, predict, FitOptions, FitParameter, FlightLog, PredictOptions};
use quadsim::frames::State;
use quadsim::models::{build, ModelKind, ModelOptions};
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal};

/// The motion-capture noise of the synthetic logs, one standard deviation: position 1 mm,
/// velocity 1 cm/s, attitude 0.2°, rates 1°/s (a Vicon-class system and a MEMS gyro).
const NOISE: [(&str, f64); 12] = [
    ("x", 0.001),
    ("y", 0.001),
    ("z", 0.001),
    ("vx", 0.01),
    ("vy", 0.01),
    ("vz", 0.01),
    ("roll", 0.0035),
    ("pitch", 0.0035),
    ("yaw", 0.0035),
    ("p", 0.0175),
    ("q", 0.0175),
    ("r", 0.0175),
];

/// The true airframe: the built-in Crazyflie with thrust ×0.9, inertia ×1.2, motor time
/// constant 0.05 s (nominal 0.072) and rotor drag 2e-6 kg/rad (nominal 1.025e-6).
fn truth() -> Airframe {
    let mut a = Airframe::builtin("crazyflie").expect("built in");
    a.inertia_body_kgm2 *= 1.2;
    for r in &mut a.rotors {
        r.thrust_per_throttle_n *= 0.9;
        r.motor_time_constant_s = 0.05;
        r.motor_time_constant_down_s = 0.05;
        r.rotor_drag_coeff_kg_per_rad = 2e-6;
    }
    a
}

/// `seconds` of `airframe` on `full` (dt 1 ms) under its cascaded PID at 100 Hz, flying to a
/// new random waypoint (±1 m, 1-2 m up, any heading) every 1.5 s, each throttle shaken by
/// ±10% on top (so that inertia and motor lag show): logged every 10 ms as a 100 Hz
/// motion-capture log would be, the throttles applied from each row to the next and the
/// state with [`NOISE`].
fn flight(airframe: &Airframe, seconds: f64, seed: u64) -> FlightLog {
    let (t_s, names, cols) = flight_columns(airframe, seconds, seed);
    crate::common::log_of(t_s, &names, cols)
}

/// [`flight`]'s times, column names (`throttle1..4`, then [`NOISE`]'s) and columns.
pub(crate) fn flight_columns(
    airframe: &Airframe,
    seconds: f64,
    seed: u64,
) -> (Vec<f64>, Vec<&'static str>, Vec<Vec<f64>>) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let start = State::at_rest(Vector3::new(0.0, 0.0, 1.5));
    let mut model = build(ModelKind::Full, airframe, &start, &ModelOptions::default());
    let mut pid = CascadedPid::new(
        airframe,
        PidGains {
            period_s: 0.01,
            ..PidGains::default()
        },
    );
    let mut reference = Reference::hold(start.position_earth_m, 0.0);
    let mut names: Vec<&'static str> = vec!["throttle1", "throttle2", "throttle3", "throttle4"];
    names.extend(NOISE.iter().map(|n| n.0));
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut t_s = Vec::new();
    let rows = (seconds / 0.01).round() as u64;
    for row in 0..rows {
        let t = row as f64 * 0.01;
        if row % 150 == 0 && row > 0 {
            reference = Reference::hold(
                Vector3::new(
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                    rng.random_range(1.0..2.0),
                ),
                rng.random_range(-1.0..1.0),
            );
        }
        let s = model.state();
        let measured = Measurement {
            state: s,
            specific_force_body_mps2: None,
            rotor_speeds_radps: None,
            contact: None,
        };
        let base = pid.update(t, &measured, &reference);
        let u: Throttles = std::array::from_fn(|i| {
            (base[i] * (1.0 + 0.1 * rng.random_range(-1.0..1.0))).clamp(0.0, 1.0)
        });
        let v = s.attitude.r_earth_body() * s.velocity_body_mps;
        let truth = [
            s.position_earth_m.x,
            s.position_earth_m.y,
            s.position_earth_m.z,
            v.x,
            v.y,
            v.z,
            s.attitude.roll_rad,
            s.attitude.pitch_rad,
            s.attitude.yaw_rad,
            s.rates_body_radps.x,
            s.rates_body_radps.y,
            s.rates_body_radps.z,
        ];
        for (i, x) in u.iter().enumerate() {
            cols[i].push(*x);
        }
        for (k, (x, (_, sigma))) in truth.iter().zip(NOISE).enumerate() {
            let noise = Normal::new(0.0, sigma).expect("a normal");
            cols[4 + k].push(x + noise.sample(&mut rng));
        }
        t_s.push(t);
        for k in 0..10u64 {
            model.step(t + k as f64 * 0.001, &u, 0.001);
        }
    }
    (t_s, names, cols)
}

#[test]
fn the_fit_recovers_a_known_airframe_from_noisy_logs() {
    let truth = truth();
    let nominal = Airframe::builtin("crazyflie").expect("built in");
    let train = [flight(&truth, 20.0, 1), flight(&truth, 20.0, 2)];
    let options = FitOptions::default().with(|o| {
        o.parameters = vec![
            FitParameter::Thrust,
            FitParameter::Inertia,
            FitParameter::MotorLag,
            FitParameter::RotorDrag,
        ];
        o.min_height_m = -10.0;
    });
    let f = fit(&train, &nominal, &options, &|_| {}).expect("fits");
    let expected = [
        ("thrust_scale", 0.9),
        ("inertia_xx_scale", 1.2),
        ("inertia_yy_scale", 1.2),
        ("inertia_zz_scale", 1.2),
        ("motor_time_constant_s", 0.05),
        ("rotor_drag_coeff_kg_per_rad", 2e-6),
    ];
    // Three standard errors: the estimates are normal about the truth to first order, and
    // the clustered standard errors account for the errors one start point's horizons
    // share. The thrust must be known to 1% to matter for control (the hover throttle).
    for (name, value) in expected {
        let e = f.estimates.iter().find(|e| e.name == name).expect(name);
        assert!(
            (e.value - value).abs() < 3.0 * e.std_error,
            "{name}: {} ± {}, truth {value}",
            e.value,
            e.std_error
        );
    }
    let thrust = &f.estimates[0];
    assert!(thrust.std_error / thrust.value < 0.01, "{thrust:?}");
    // Nothing at a bound and every pair told apart (inertia and motor lag, the closest pair,
    // measured at -0.94): the fitted airframe is offered as trustworthy.
    assert!(f.trustworthy(), "{:?}", f.distrust);
    let held_out = flight(&truth, 20.0, 3);
    let po = PredictOptions::default().with(|o| {
        o.models = vec![ModelKind::Full];
        o.horizons_s = vec![0.1, 0.25];
        o.every_s = 0.2;
        o.min_height_m = -10.0;
    });
    let by_truth = predict(&held_out, &truth, &po).expect("predicts");
    let by_fit = predict(&held_out, &f.airframe, &po).expect("predicts");
    let by_nominal = predict(&held_out, &nominal, &po).expect("predicts");
    // The noise floor: the true airframe's own error on the held-out flight, which is the
    // noise of its start states and end states grown over the horizon. The fit's
    // estimates are off by about their standard errors (~1%), which adds a few percent at
    // most at 0.25 s (measured 0.3-1.8% above or below); 5% is that with room. The
    // nominal airframe must be clearly worse somewhere, or the test shows nothing:
    // its thrust, 11% too high, lifts the vehicle 3 cm in 0.25 s, ten times the noise.
    for state in [
        "x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw", "p", "q", "r",
    ] {
        for h in [0.1, 0.25] {
            let (t, f, n) = (
                rmse(&by_truth, "full", h, state),
                rmse(&by_fit, "full", h, state),
                rmse(&by_nominal, "full", h, state),
            );
            assert!(
                f < 1.05 * t,
                "{state} at {h} s: fit {f}, truth {t}, nominal {n}"
            );
        }
    }
    let (t, n) = (
        rmse(&by_truth, "full", 0.25, "z"),
        rmse(&by_nominal, "full", 0.25, "z"),
    );
    assert!(n > 5.0 * t, "z at 0.25 s: nominal {n}, truth {t}");
}

#[test]
fn each_rotors_thrust_is_recovered_apart() {
    // A vehicle whose rotors differ (rotor 2 at 0.95, rotor 4 at 0.85 of nominal thrust) must
    // be commanded differently on each to hover, and one thrust factor would read that as
    // torques; `rotor_thrust` estimates each, within three standard errors. One rotor's
    // thrust shows only through its share of the torques, so each is known less well than
    // the total (measured 2-3% against 0.1%); under 5% resolves rotor 4's 15% deficit.
    let nominal = Airframe::builtin("crazyflie").expect("built in");
    let mut truth = nominal.clone();
    truth.rotors[1].thrust_per_throttle_n *= 0.95;
    truth.rotors[3].thrust_per_throttle_n *= 0.85;
    let train = [flight(&truth, 20.0, 4)];
    let options = FitOptions::default().with(|o| {
        o.parameters = vec![FitParameter::RotorThrust];
        o.min_height_m = -10.0;
    });
    let f = fit(&train, &nominal, &options, &|_| {}).expect("fits");
    for (e, value) in f.estimates.iter().zip([1.0, 0.95, 1.0, 0.85]) {
        assert!(
            (e.value - value).abs() < 3.0 * e.std_error && e.std_error < 0.05,
            "{}: {} ± {}, truth {value}",
            e.name,
            e.value,
            e.std_error
        );
    }
}

#[test]
fn an_estimate_at_its_bound_is_a_finding_not_a_result() {
    // Issue 31: a vehicle 8 times as heavy in inertia as the nominal Crazyflie, where the fit
    // allows 4 times: the inertia must end at its upper bound, and the fit must say that the
    // model is missing something rather than present the number: no standard error in the
    // report, "held at ..., not an estimate", and the fitted airframe not offered as
    // trustworthy (in the report, in Fit::distrust and so on stderr and in Python).
    let nominal = Airframe::builtin("crazyflie").expect("built in");
    let mut truth = nominal.clone();
    truth.inertia_body_kgm2 *= 8.0;
    let train = [flight(&truth, 10.0, 9)];
    let options = FitOptions::default().with(|o| {
        o.parameters = vec![FitParameter::Inertia];
        o.min_height_m = -10.0;
    });
    let f = fit(&train, &nominal, &options, &|_| {}).expect("fits");
    assert!(f.estimates.iter().all(|e| e.at_bound), "{:?}", f.estimates);
    assert!(!f.trustworthy());
    assert!(
        f.distrust.iter().any(|d| d.contains("inertia_xx")
            && d.contains("upper bound")
            && d.contains("lacks something")),
        "{:?}",
        f.distrust
    );
    let logs = ["train".to_string()];
    let info = quadsim::report::FitInfo {
        logs: &logs,
        test_logs: &[],
        airframe: "crazyflie",
        model: "full",
        horizons_s: &[0.02, 0.04, 0.06, 0.08, 0.1],
        every_s: 0.2,
        dt_s: 0.001,
    };
    let md = f.markdown(&info, &[]);
    assert!(md.contains("not offered as a trustworthy airframe"), "{md}");
    assert!(md.contains("not an estimate"), "{md}");
}

/// The command's estimates: (parameter, fitted, standard error).
fn estimates(path: &std::path::Path) -> Vec<(String, f64, f64)> {
    let (header, rows) = crate::common::read_csv(path);
    assert_eq!(
        header,
        [
            "parameter",
            "unit",
            "nominal",
            "fitted",
            "std_error",
            "lower",
            "upper",
            "at_bound"
        ]
    );
    rows.iter()
        .map(|r| {
            (
                r[0].to_string(),
                r[3].parse().expect("fitted"),
                r[4].parse().expect("std_error"),
            )
        })
        .collect()
}

#[test]
fn the_command_writes_an_airframe_that_designs_and_flies_an_lqr() {
    // The loop closed on synthetic truth: `flightlog fit` on two logs, a third held out,
    // writes fitted.urdf, which `scenario design lqr` and a closed-loop scenario on rapier
    // read. The file carries the estimates (thrust and motor lag within three standard
    // errors of the truth, as the library's fit finds them, and written exactly), and the
    // motor-aware LQR designed on it flies the fitted vehicle on rapier, with its fitted
    // motor lag, in a 2 m/s wind, without the summary's instability warning.
    use crate::common::{scenario_cmd, scratch, text};
    let dir = scratch("flightlog_fit_cli");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let truth = truth();
    let mut paths = Vec::new();
    for seed in [1, 2, 3] {
        let p = dir.join(format!("synthetic{seed}.csv"));
        flight(&truth, 20.0, seed).write(&p).expect("writes");
        paths.push(p.to_str().expect("utf-8").to_string());
    }
    // The fit into `out`, on one thread or on every core.
    let fit_into = |out: &std::path::Path, one_thread: bool| {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_flightlog"));
        c.args([
            "fit",
            &paths[0],
            &paths[1],
            "--airframe",
            "crazyflie",
            "--fit",
            "thrust,inertia,motor_lag,rotor_drag",
            "--min-height",
            "-10",
            "--test",
            &paths[2],
            "--out",
            out.to_str().expect("utf-8"),
            "--quiet",
        ]);
        if one_thread {
            c.env("RAYON_NUM_THREADS", "1");
        }
        c.output().expect("the flightlog binary runs")
    };
    let out = dir.join("fit");
    let o = fit_into(&out, false);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mut files = crate::common::files_in(&out);
    files.sort();
    assert_eq!(files, ["fit.csv", "fit.md", "fitted.urdf", "test.csv"]);
    // The start points fly on every core, collected in order: one thread gives the same
    // bytes (the folder's name is in nothing the command writes).
    let one = dir.join("fit_one_thread");
    let o = fit_into(&one, true);
    assert!(o.status.success(), "{}", text(&o.stderr));
    for f in ["fit.csv", "fit.md", "fitted.urdf", "test.csv"] {
        let (a, b) = (
            std::fs::read(out.join(f)).expect("read"),
            std::fs::read(one.join(f)).expect("read"),
        );
        assert!(a == b, "{f} differs with one thread");
    }
    let est = estimates(&out.join("fit.csv"));
    let get = |name: &str| est.iter().find(|e| e.0 == name).cloned().expect(name);
    let (_, thrust, thrust_se) = get("thrust_scale");
    assert!(
        (thrust - 0.9).abs() < 3.0 * thrust_se,
        "{thrust} ± {thrust_se}"
    );
    let (_, tau, tau_se) = get("motor_time_constant_s");
    assert!((tau - 0.05).abs() < 3.0 * tau_se, "{tau} ± {tau_se}");
    let fitted = Airframe::from_urdf(out.join("fitted.urdf")).expect("reads");
    let nominal = Airframe::builtin("crazyflie").expect("built in");
    for (r, r0) in fitted.rotors.iter().zip(&nominal.rotors) {
        // The CSV's shortest decimals and the URDF's are the same numbers.
        assert_eq!(r.thrust_per_throttle_n, r0.thrust_per_throttle_n * thrust);
        assert_eq!(r.motor_time_constant_s, tau);
    }
    let md = std::fs::read_to_string(out.join("fit.md")).expect("md");
    for needle in [
        "## Estimates",
        "## Correlations",
        "## Held-out logs",
        "clustered by start point",
    ] {
        assert!(md.contains(needle), "{needle}\n{md}");
    }
    let urdf = out.join("fitted.urdf");
    let urdf = urdf.to_str().expect("utf-8");
    let design = dir.join("design");
    let o = scenario_cmd(&[
        "design",
        "lqr",
        "--airframe",
        urdf,
        "--out",
        design.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let fly = dir.join("fly");
    let o = scenario_cmd(&[
        "crazyflie_lqr_wind",
        "--airframe",
        urdf,
        "--models",
        "rapier",
        "--out",
        fly.to_str().expect("utf-8"),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let summary =
        std::fs::read_to_string(fly.join("crazyflie_lqr_wind.summary.md")).expect("summary");
    assert!(!summary.contains("unstable"), "{summary}");
}

#[test]
fn bad_fits_are_refused_by_name_and_write_nothing() {
    // Each refusal names what is wrong, exits non-zero, and leaves the output folder
    // without a file.
    use crate::common::{files_in, flightlog_cmd, scratch, text};
    let dir = scratch("flightlog_fit_bad");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let log = dir.join("log.csv");
    flight(&truth(), 2.0, 9).write(&log).expect("writes");
    let log = log.to_str().expect("utf-8");
    let out = dir.join("out");
    let out_s = out.to_str().expect("utf-8");
    let cases: [(&[&str], &str); 8] = [
        (
            &[
                "--every",
                "100",
                "--horizons",
                "0.02",
                "--fit",
                "rotor_thrust,torque,inertia,motor_lag,rotor_drag,body_drag",
            ],
            "twice as many",
        ),
        (&["--fit", "thrust,rotor_thrust"], "give one"),
        (&["--fit", "thrust,mass"], "unknown fit parameter 'mass'"),
        (
            &["--airframe", "quadrotor", "--fit", "motor_lag"],
            "max_speed_radps",
        ),
        (&["--horizons", "0.0005"], "horizons"),
        (&["--max-evaluations", "0"], "max_evaluations"),
        (&["--min-height", "5"], "no start point"),
        (&["--model", "euler"], "unknown model 'euler'"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["fit", log, "--out", out_s, "--quiet"];
        if !extra.contains(&"--airframe") {
            args.extend(["--airframe", "crazyflie"]);
        }
        if !extra.contains(&"--min-height") {
            args.extend(["--min-height", "-10"]);
        }
        args.extend(extra);
        let o = flightlog_cmd(&args);
        let err = text(&o.stderr);
        assert!(!o.status.success(), "{extra:?} succeeded");
        assert!(err.contains(needle), "{extra:?}: {err}");
        assert!(!err.contains("panicked"), "{extra:?}: {err}");
        assert!(
            !out.exists() || files_in(&out).is_empty(),
            "{extra:?} wrote files"
        );
    }
    let o = flightlog_cmd(&[
        "fit",
        "missing.csv",
        "--airframe",
        "crazyflie",
        "--out",
        out_s,
    ]);
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("missing.csv"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn thrust_and_inertia_are_recovered_on_every_built_in_airframe() {
    // The fit on the matrix, not only the Crazyflie: each built-in airframe's truth has its
    // thrust 10% low and its inertia 20% high, flown under its own cascaded PID with the
    // same shaking and noise; from the nominal airframe the fit finds both, the thrust to
    // 1%. Nine airframes give 36 estimates: with normal errors the largest |z| of 36 passes
    // 3 one time in ten, and 3.5 one time in 60, the family's bound used here (measured:
    // largest 3.03, cf2p's inertia_yy; the rest within 2.5).
    for b in quadsim::airframe::BUILTIN_AIRFRAMES {
        let nominal = Airframe::builtin(b.name).expect("built in");
        let mut truth = nominal.clone();
        truth.inertia_body_kgm2 *= 1.2;
        for r in &mut truth.rotors {
            r.thrust_per_throttle_n *= 0.9;
        }
        let train = [flight(&truth, 20.0, 21)];
        let options = FitOptions::default().with(|o| {
            o.parameters = vec![FitParameter::Thrust, FitParameter::Inertia];
            o.min_height_m = -10.0;
        });
        let f = fit(&train, &nominal, &options, &|_| {}).expect("fits");
        for (e, value) in f.estimates.iter().zip([0.9, 1.2, 1.2, 1.2]) {
            assert!(
                (e.value - value).abs() < 3.5 * e.std_error,
                "{} {}: {} ± {}, truth {value}",
                b.name,
                e.name,
                e.value,
                e.std_error
            );
        }
        assert!(
            f.estimates[0].std_error < 0.01 * 0.9,
            "{}: {:?}",
            b.name,
            f.estimates[0]
        );
        // The default parameters work on every built-in airframe (flapping left out where
        // it has no rotor speeds) and, on a flight of the airframe itself, find it: every
        // estimate within 4.5 standard errors of the nominal value. Measured: the largest
        // |z| is 4.36 on this flight (tumbling_body's effectiveness_x) and 3.06 on the
        // flight of seed 23, both the effectiveness, whose standard error is optimistic by
        // about a third; the nine airframes fly one path, so their estimates are not
        // independent draws. An invented 5% effectiveness would be 5 to 8 standard errors
        // (they are 0.6-1%).
        let parameters = FitParameter::defaults_for(&nominal);
        let f = fit(
            &[flight(&nominal, 20.0, 22)],
            &nominal,
            &FitOptions::default().with(|o| {
                o.parameters = parameters;
                o.min_height_m = -10.0;
            }),
            &|_| {},
        )
        .unwrap_or_else(|e| panic!("{}: {e}", b.name));
        for e in &f.estimates {
            assert!(
                (e.value - e.nominal).abs() < 4.5 * e.std_error,
                "{} {}: {} ± {}, nominal {}",
                b.name,
                e.name,
                e.value,
                e.std_error,
                e.nominal
            );
        }
    }
}
