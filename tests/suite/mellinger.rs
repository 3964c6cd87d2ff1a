//! The Crazyflie firmware's Mellinger controller (`kind = "mellinger"`): `figure8_fast` on
//! the Crazyflie within what its gains and the rotors' drag predict, against the SE(3)
//! controller; the warning when its rate D-term outweighs the airframe's inertia with no
//! motor lag to filter it; and the refusals.

use crate::common::assert_refused;
use quadsim::scenario::Scenario;

/// `figure8_fast` under the Mellinger controller, with `extra` lines after `[controller]`'s
/// and `motors` before it.
fn figure8(extra: &str, motors: &str) -> String {
    include_str!("../../scenarios/figure8_fast.toml")
        .replace("kind = \"se3\"", "kind = \"mellinger\"")
        .replace("[controller]", &format!("{motors}[controller]"))
        .replace("period_s = 0.002\n", &format!("period_s = 0.002\n{extra}"))
}

/// Each model's RMS position error along the trajectory on full and rapier, m, and the
/// warnings.
fn fly(text: &str) -> (Vec<f64>, Vec<String>) {
    let text = format!("models = [\"full\", \"rapier\"]\n{text}");
    let sc = Scenario::parse(&text, "figure8_fast.toml").expect("parses");
    let warnings = sc.prepare().expect("prepares").warnings;
    let out = sc.simulate().expect("runs");
    let rms = out
        .runs
        .iter()
        .map(|r| {
            r.metrics
                .expect("closed loop")
                .path_rms_error_m
                .expect("a trajectory")
        })
        .collect();
    (rms, warnings)
}

#[test]
fn the_firmwares_mellinger_flies_figure8_fast_within_what_its_gains_predict() {
    // The firmware's gains on the Crazyflie (72 ms motor lag, rotor drag): it feeds neither
    // the drag nor the lag forward, so the rotors' drag at 2 m/s, Σ k_d ω_hover v = 0.013 N,
    // stands against its kp_xy = 0.4 N/m as an offset of 3.3 cm: its RMS error is that
    // within 40% on full and rapier (measured 3.4 cm on both). The SE(3) controller with its
    // feed-forwards is ten times better at least on the same course (0.21 cm).
    let predicted_m = crate::common::hover_rotor_drag_n("crazyflie", 2.0) / 0.4;
    let (rms, warnings) = fly(&figure8("", ""));
    assert!(warnings.is_empty(), "{warnings:?}");
    let (se3, _) = fly(include_str!("../../scenarios/figure8_fast.toml"));
    for (m, s) in rms.iter().zip(&se3) {
        assert!(
            (m - predicted_m).abs() < 0.4 * predicted_m,
            "{m} m against {predicted_m}"
        );
        assert!(*m > 10.0 * s, "{m} against SE(3)'s {s}");
    }
}

#[test]
fn its_rate_d_term_without_a_motor_lag_is_warned_about_and_oscillates() {
    // kd_omega_rp = 200 PWM per rad/s² is, on the Crazyflie's rotors, 2.67e-5 kg·m² of
    // apparent inertia: 1.9 times its I_xx. With the motor lag removed nothing filters it
    // and the sampled loop rings: warned, and more than three times the error (measured
    // 17.6 against 3.5 cm, with 12.8 s of saturated throttles); with kd_omega_rp = 0, no
    // warning and the error of the lagged flight (within 5 cm).
    let no_lag = "[motors]\ntime_constant_s = 0.0\n\n";
    let (ringing, warned) = fly(&figure8("", no_lag));
    assert!(
        warned
            .iter()
            .any(|w| w.contains("kd_omega_rp_pwm_per_radps2 = 200 adds")),
        "{warned:?}"
    );
    let (calm, quiet) = fly(&figure8(
        "[controller.mellinger]\nkd_omega_rp_pwm_per_radps2 = 0.0\n",
        no_lag,
    ));
    assert!(quiet.is_empty(), "{quiet:?}");
    for (r, c) in ringing.iter().zip(&calm) {
        assert!(*c < 0.05, "{c}");
        assert!(*r > 3.0 * c, "{r} against {c}");
    }
}

#[test]
fn the_mellinger_kind_is_refused_where_it_cannot_fly() {
    let mel = "[controller]\nkind = \"mellinger\"\nperiod_s = 0.002\n";
    let cases: Vec<(String, &str)> = vec![
        // The reference airframe has no Crazyflie PWM map.
        (mel.to_string(), "controller.kind: \"mellinger\" is the Crazyflie firmware's controller"),
        (format!("airframe = \"crazyflie\"\n{mel}[controller.mellinger]\nkp_xy_n_per_m = -1.0\n"), "controller.mellinger.kp_xy_n_per_m"),
        (format!("airframe = \"crazyflie\"\n{mel}[controller.mellinger]\nkp_xy = 1.0\n"), "unknown field"),
        ("[controller]\nkind = \"se3\"\n[controller.mellinger]\n".to_string(), "controller.mellinger: belongs to kind = \"mellinger\""),
        (format!("airframe = \"crazyflie\"\n{mel}[[controller.setpoint]]\nat_s = 0.05\nland = true\n"), "landing is the cascaded PID's"),
    ];
    let cases: Vec<(&str, &str)> = cases.iter().map(|(t, n)| (t.as_str(), *n)).collect();
    assert_refused("mellinger_refused", &cases);
}
