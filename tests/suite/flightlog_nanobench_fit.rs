//! Issue 31 on real flights: the fit, with its default parameters, on two of the vendored
//! NanoBench flights (a slow circle and a medium figure-8), tested on a fast star it never
//! saw. The nominal Crazyflie's logged commands imply several times the rotation the vehicle
//! made; the fitted airframe says by how much (a named, not physical effectiveness), and its
//! held-out predictions beat holding the state, the rotation included.

use crate::common::rmse;
use quadsim::airframe::Airframe;
use quadsim::flightlog::{fit, import_nanobench, predict, FitOptions, FlightLog, PredictOptions};
use quadsim::models::ModelKind;
use std::path::PathBuf;

fn flight(name: &str) -> FlightLog {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("data/nanobench")
        .join(format!("{name}.parquet"));
    import_nanobench(&path).expect("imports")
}

#[test]
fn the_fitted_crazyflie_predicts_a_held_out_fast_flight_better_than_hold() {
    let nominal = Airframe::builtin("crazyflie").expect("built in");
    let train = [
        flight("B2_circle_slow_rep1"),
        flight("B3_figure8_medium_rep1"),
    ];
    let f = fit(&train, &nominal, &FitOptions::default(), &|_| {}).expect("fits");
    // Nothing at a bound and every pair told apart.
    assert!(f.trustworthy(), "{:?}", f.distrust);
    // fitted.urdf is what every command reads: it reads back as the fitted airframe, its
    // flapping moment negative (nose up when moving forward) and its arms scaled.
    let flap = f.airframe.rotors[0].flapping_coeff_kg_m_per_rad;
    assert!(flap < 0.0, "{flap}");
    let back = Airframe::from_urdf_str(
        &f.airframe.to_urdf("fitted"),
        std::path::Path::new("fitted.urdf"),
    )
    .expect("fitted.urdf reads back");
    assert_eq!(back.rotors[0].flapping_coeff_kg_m_per_rad, flap);
    // What the nominal airframe's torques explain: the measured change in roll and pitch
    // rate over 0.1 s is under a quarter of the predicted one (measured 0.031 and 0.033). A
    // model whose torques were the vehicle's would give about 1.
    for e in f
        .explained
        .iter()
        .filter(|e| e.airframe == "nominal" && e.axis.name() != "r")
    {
        assert!(e.effective_gain < 0.25, "{e:?}");
    }
    // The fitted airframe's predicted changes are the measured ones' size and follow them:
    // a gain of 0.4 to 2 (measured 0.60 and 0.93) and a correlation above 0.35 (measured
    // 0.43 and 0.53; the nominal's 0.27 and 0.24).
    for e in f
        .explained
        .iter()
        .filter(|e| e.airframe == "fitted" && e.axis.name() != "r")
    {
        assert!(
            (0.4..2.0).contains(&e.effective_gain) && e.correlation > 0.35,
            "{e:?}"
        );
    }
    let held_out = flight("B8_star_fast_rep1");
    let po = |delay: f64| {
        PredictOptions::default().with(|o| {
            o.models = vec![ModelKind::Full];
            o.horizons_s = vec![0.01, 0.1];
            o.every_s = 0.1;
            o.command_delay_s = delay;
        })
    };
    let by_fit = predict(&held_out, &f.airframe, &po(f.command_delay_s)).expect("predicts");
    let by_nominal = predict(&held_out, &nominal, &po(0.0)).expect("predicts");
    // At 0.1 s the start velocity carries the position and the fitted thrust and torques
    // the velocity: under half of hold's error in every position and velocity component
    // (measured 2% in x to 46% in vz). The nominal airframe's vertical velocity is worse than hold (its
    // command map gives 1.6 times the thrust), which the fit must mend.
    for state in ["x", "y", "z", "vx", "vy", "vz"] {
        let (fitted, hold) = (
            rmse(&by_fit, "full", 0.1, state),
            rmse(&by_fit, "hold", 0.1, state),
        );
        assert!(
            fitted < 0.5 * hold,
            "{state} at 0.1 s: fitted {fitted}, hold {hold}"
        );
    }
    // And the rotation, which no model of the benchmark papers predicts better than holding
    // it: every angle and rate at 0.1 s below hold's. Measured on this flight: roll, pitch
    // and the attitude 37-45% below, p and q 12-13%, yaw 18%, and r only 1.3% (the yaw rate
    // is small and the commands explain little of it: the r gain above is measured 0.004).
    for state in ["roll", "pitch", "yaw", "attitude", "p", "q", "r"] {
        let (fitted, hold) = (
            rmse(&by_fit, "full", 0.1, state),
            rmse(&by_fit, "hold", 0.1, state),
        );
        assert!(
            fitted < hold,
            "{state} at 0.1 s: fitted {fitted}, hold {hold}"
        );
    }
    let nominal_vz = rmse(&by_nominal, "full", 0.1, "vz");
    assert!(
        nominal_vz > 5.0 * rmse(&by_nominal, "hold", 0.1, "vz"),
        "{nominal_vz}"
    );
    // At 10 ms the vertical velocity error comes down to hold's or below (the issue's
    // must-show; measured 0.0023 against hold's 0.0042 m/s).
    let (fitted, hold) = (
        rmse(&by_fit, "full", 0.01, "vz"),
        rmse(&by_fit, "hold", 0.01, "vz"),
    );
    assert!(fitted <= hold, "vz at 10 ms: fitted {fitted}, hold {hold}");
}

#[test]
fn the_prediction_figure_draws_the_measured_and_predicted_body_rates() {
    // The issue's report: the figures show measured against predicted rates. A NanoBench
    // flight compares twelve states (the geodesic angle is not drawn): every one gets its
    // panel, p, q and r included, each with the measured series and the model's.
    let dir = crate::common::scratch("nanobench_figure");
    std::fs::create_dir_all(&dir).expect("dir");
    let csv = dir.join("star.csv");
    let src =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/nanobench/B8_star_fast_rep1.parquet");
    let path = |p: &PathBuf| p.to_str().expect("utf-8").to_string();
    let o = crate::common::flightlog_cmd(&[
        "import",
        &path(&src),
        "--format",
        "nanobench",
        "--out",
        &path(&csv),
    ]);
    assert!(o.status.success(), "{}", crate::common::text(&o.stderr));
    let out = dir.join("p");
    let o = crate::common::flightlog_cmd(&[
        "predict",
        &path(&csv),
        "--airframe",
        "crazyflie",
        "--models",
        "full",
        "--horizons",
        "0.1",
        "--every",
        "1",
        "--out",
        &path(&out),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", crate::common::text(&o.stderr));
    let svg = std::fs::read_to_string(out.join("star.predict.svg")).expect("svg");
    for caption in [
        "x (m)",
        "vz (m/s)",
        "roll (deg)",
        "yaw (deg)",
        "p (deg/s)",
        "q (deg/s)",
        "r (deg/s)",
    ] {
        assert!(svg.contains(caption), "no panel {caption}");
    }
    assert!(svg.contains("measured") && svg.contains("full at +0.1 s"));
}
