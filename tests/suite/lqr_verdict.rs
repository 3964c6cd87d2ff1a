//! The motor-aware LQR flown: the robustness verdict separates the designs and names the lag,
//! and the integrators freeze while a throttle saturates.

use crate::common::*;
use crate::lqr_motors::{design, PERIOD_S};
use nalgebra::Vector3;
use quadsim::control::{Controller, DesignModel, LqrController, Measurement, Reference};
use quadsim::frames::State;

#[test]
fn the_robustness_verdict_separates_the_designs_and_names_the_lag() {
    // `scenario design lqr --verify 300` on the Crazyflie: the design flown as it is on
    // perturbed airframes, winds and impulses. The 16-state design must hold every run (with 0
    // of 300 failed the Wilson upper bound is 1.3%: a design that failed 5% of the time would
    // show none in 300 runs with probability 2e-7). The 12-state design's nominal loop is
    // unstable and its divergence is slower with a shorter lag, so it must fail often (the
    // 1,000-run figure is 48%; more than 25% of 300 leaves a 7-sigma band) and the motor time
    // constant must be the parameter most correlated with failure, positively.
    let dir = scratch("lqr_verify");
    let run = |model: &str, threads: &str| {
        let out = dir.join(format!("{model}_{threads}"));
        let o = scenario_cmd(&[
            "design",
            "lqr",
            "--airframe",
            "crazyflie",
            "--model",
            model,
            "--verify",
            "300",
            "--seed",
            "7",
            "--threads",
            threads,
            "--out",
            out.to_str().expect("utf-8"),
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let json: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join("lqr_design.json")).expect("json"),
        )
        .expect("valid JSON");
        let summary = std::fs::read_to_string(out.join("lqr_verify.summary.md")).expect("summary");
        (json["verify"].clone(), summary, text(&o.stdout))
    };
    let (v16, s16, out16) = run("16", "2");
    println!("16-state: {v16}");
    assert_eq!(v16["runs"], 300);
    assert_eq!(v16["failed"], 0, "{s16}");
    assert!(v16["wilson_95"][1].as_f64().expect("a bound") < 0.013);
    assert!(
        out16.contains("robustness verdict (300 runs on full, seed 7): 0 failed"),
        "{out16}"
    );
    let (v12, s12, _) = run("12", "2");
    println!("12-state: {v12}");
    let rate = v12["failure_rate"].as_f64().expect("a rate");
    assert!(rate > 0.25, "12-state design failed only {rate}: {s12}");
    assert_eq!(
        v12["most_correlated"]["parameter"], "motors.time_constant_s",
        "{s12}"
    );
    assert!(
        v12["most_correlated"]["spearman"]
            .as_f64()
            .expect("a correlation")
            > 0.5
    );
    // Reproducible: the same seed on one thread gives the same summary, byte for byte.
    let (_, s12_one, _) = run("12", "1");
    assert_eq!(s12, s12_one);
    // A run count of 0 is refused.
    let o = scenario_cmd(&[
        "design",
        "lqr",
        "--verify",
        "0",
        "--out",
        "/nonexistent/never",
    ]);
    assert!(!o.status.success() && text(&o.stderr).contains("run count must be 1 to"));
}

#[test]
fn the_integrators_freeze_while_a_throttle_saturates() {
    // Anti-windup by conditional integration: an update whose command saturates a rotor
    // leaves every integral as it was; one inside [0, 1] adds T·e on each axis. A 1 cm
    // altitude error moves the throttles by ~0.005 (no saturation); a 10 m error asks for
    // far more than the rotors have. The integral after one unsaturated period is exactly
    // T·e = 0.004 · (1.99 - 2) m·s (the same floating-point product).
    let d = design(DesignModel::Auto, true, false);
    let hover_at = Vector3::new(0.0, 0.0, 2.0);
    let reference = Reference::hold(hover_at, 0.0);
    let measure = |z: f64| Measurement {
        state: State::at_rest(Vector3::new(0.0, 0.0, z)),
        specific_force_body_mps2: None,
        rotor_speeds_radps: None,
        contact: None,
    };
    let mut c = LqrController::new(d.clone());
    let u = c.update(0.0, &measure(1.99), &reference);
    assert!(u.iter().all(|d| *d > 0.0 && *d < 1.0), "{u:?}");
    assert_eq!(c.integrals(), [0.0, 0.0, PERIOD_S * (1.99 - 2.0), 0.0]);
    let before = c.integrals();
    let u = c.update(PERIOD_S, &measure(-8.0), &reference);
    assert!(u.contains(&1.0), "10 m below must saturate: {u:?}");
    assert_eq!(
        c.integrals(),
        before,
        "an integrator wound up while saturated"
    );
    // And reset() forgets them.
    c.reset();
    assert_eq!(c.integrals(), [0.0; 4]);
}
