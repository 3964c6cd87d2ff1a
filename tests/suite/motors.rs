//! Motor dynamics (issue 9): the rotor speeds as model state, `ω̇ = (ω_max √δ - ω)/τ`, in all
//! four models, and the 16-state linear model.

use crate::common::*;
use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::models::{
    build, linearize, linearize_with_motors, ModelKind, ModelOptions, RapierOptions,
};
use quadsim::sim::Simulator;
use quadsim::wind::{Gust, WindField};
use std::path::Path;

/// PX4's gazebo motor model: 0.0125 s spin-up, 0.025 s spin-down.
const TAU_UP_S: f64 = 0.0125;
const TAU_DOWN_S: f64 = 0.025;
const W_MAX: f64 = 1000.0;

/// The reference airframe with rotor speeds and a motor lag on every rotor.
fn with_motors(up_s: f64, down_s: f64) -> Airframe {
    let text = std::fs::read_to_string(model_path("quadrotor.urdf")).expect("reference");
    let text = text.replace(
        "radius_m=\"0.1\"/>",
        &format!(
            "radius_m=\"0.1\" max_speed_radps=\"{W_MAX}\" motor_time_constant_s=\"{up_s}\" motor_time_constant_down_s=\"{down_s}\"/>"
        ),
    );
    Airframe::from_urdf_str(&text, Path::new("motors.urdf")).expect("parses")
}

/// `ω(t) = ω_cmd + (ω_0 - ω_cmd) e^(-t/τ)`.
fn lag(w0: f64, cmd: f64, tau: f64, t: f64) -> f64 {
    cmd + (w0 - cmd) * (-t / tau).exp()
}

#[test]
fn a_motor_step_follows_the_first_order_lag_up_and_down() {
    // From hover trim (ω_0 = ω_max √δ_0 = 606.5 rad/s), rotor 1's throttle steps to 0.6 for
    // 0.1 s, then to 0.2: ω rises with τ_up = 12.5 ms towards ω_max √0.6 and falls with
    // τ_down = 25 ms towards ω_max √0.2, each exactly e^(-t/τ).
    //
    // rapier steps the lag exactly (error: rounding, 1e-9 rad/s allowed). RK4's amplification
    // of ω̇ = -(ω - c)/τ differs from e^(-h/τ) by (h/τ)⁵/120 per step, 2.7e-8 at h/τ = 0.08, and
    // summed over the decay (Σ e^(-kh/τ) = τ/h) it is (h/τ)⁴/120 of the jump: 3.4e-7 of
    // ~470 rad/s = 1.6e-4 rad/s; allowed 2e-4 rad/s. The linear model's command is the
    // tangent at trim, ω_0 + ω_0/(2δ_0) (δ - δ_0), and its lag is τ_up both ways.
    let af = with_motors(TAU_UP_S, TAU_DOWN_S);
    let d0 = af.hover_trim()[0];
    let w0 = W_MAX * d0.sqrt();
    let dt = 0.001;
    let up = |d: f64| [d, d0, d0, d0];
    for kind in ModelKind::ALL {
        let mut sim = Simulator::new(
            build(kind, &af, &paper_start(), &ModelOptions::default()),
            dt,
        )
        .expect("dt");
        let speeds = sim.rotor_speeds_radps(&up(0.6)).expect("rotor speeds");
        // Hover trim solves the allocation matrix, so its four entries agree to rounding.
        assert!(
            speeds.iter().all(|w| (w - w0).abs() < 1e-9),
            "{kind} starts at the hover speeds: {speeds:?}"
        );
        let (cmd, tau_up, tau_down) = match kind {
            ModelKind::Linear => (
                Box::new(move |d: f64| w0 + w0 / (2.0 * d0) * (d - d0)) as Box<dyn Fn(f64) -> f64>,
                TAU_UP_S,
                TAU_UP_S,
            ),
            _ => (
                Box::new(|d: f64| W_MAX * d.sqrt()) as Box<dyn Fn(f64) -> f64>,
                TAU_UP_S,
                TAU_DOWN_S,
            ),
        };
        let tol = if kind == ModelKind::Rapier {
            1e-9
        } else {
            2e-4
        };
        let mut worst: f64 = 0.0;
        for k in 1..=100 {
            sim.step(&up(0.6)).expect("step");
            let want = lag(w0, cmd(0.6), tau_up, k as f64 * dt);
            worst = worst.max((sim.rotor_speeds_radps(&up(0.6)).expect("speeds")[0] - want).abs());
        }
        let w_top = lag(w0, cmd(0.6), tau_up, 0.1);
        for k in 1..=150 {
            sim.step(&up(0.2)).expect("step");
            let want = lag(w_top, cmd(0.2), tau_down, k as f64 * dt);
            worst = worst.max((sim.rotor_speeds_radps(&up(0.6)).expect("speeds")[0] - want).abs());
        }
        println!("{kind}: largest error {worst:.3e} rad/s");
        assert!(worst < tol, "{kind}: {worst} rad/s off the lag");
        // The other rotors held trim: their speed never moved.
        let others = sim.rotor_speeds_radps(&up(0.2)).expect("speeds");
        assert!(
            others[1..].iter().all(|w| (w - w0).abs() < 1e-9),
            "{others:?}"
        );
    }
}

#[test]
fn a_lagging_motor_delays_the_thrust_the_body_feels() {
    // Heave step from hover: all four throttles to 0.5. Without lag the vertical acceleration
    // jumps at once by the thrust step 4 f_tδ (0.5 - δ_0)/m; with τ = 50 ms the thrust is
    // f_tδ (ω/ω_max)², so after one step the climb rate is under 5 % of the lag-free one
    // (dt/τ = 2 %, plus the ramp). After 6τ the thrust has caught up to e^-6 (0.25 %) of the
    // step, so the two accelerations differ only by the inflow term 4 f_w (w_lag - w_0)/m of
    // their different climb rates: required to 1 % of the step.
    let lagged = with_motors(0.05, 0.05);
    let instant = {
        let mut a = lagged.clone();
        for r in &mut a.rotors {
            r.motor_time_constant_s = 0.0;
            r.motor_time_constant_down_s = 0.0;
        }
        a
    };
    let dt = 0.001;
    let climb = |af: &Airframe, steps: u64| {
        let mut sim = Simulator::new(
            build(
                ModelKind::Full,
                af,
                &paper_start(),
                &ModelOptions::default(),
            ),
            dt,
        )
        .expect("dt");
        let mut w = Vec::new();
        for _ in 0..steps {
            sim.step(&[0.5; 4]).expect("step");
            w.push(sim.state().velocity_body_mps.z);
        }
        w
    };
    let (a, b) = (climb(&lagged, 300), climb(&instant, 300));
    assert!(
        a[0] < 0.05 * b[0],
        "first step: lagged {} vs {}",
        a[0],
        b[0]
    );
    let acc = |w: &[f64], k: usize| (w[k] - w[k - 1]) / dt;
    let r = &lagged.rotors[0];
    let step = 4.0 * r.thrust_per_throttle_n * (0.5 - lagged.hover_trim()[0]) / lagged.mass_kg;
    let inflow = 4.0 * r.inflow_coeff_n_per_mps * (a[299] - b[299]) / lagged.mass_kg;
    let gap = acc(&a, 299) - acc(&b, 299) - inflow;
    println!(
        "step {step:.4} m/s², after 6τ: lagged {:.4}, lag-free {:.4}, inflow part {inflow:.4}",
        acc(&a, 299),
        acc(&b, 299)
    );
    assert!(gap.abs() < 0.01 * step, "{gap} m/s² of a {step} m/s² step");
}

#[test]
fn the_sixteen_state_linear_model_has_the_motor_pole_and_the_throttle_gain() {
    // A = [[A_body, ∂f/∂ω], [0, -I/τ]], B = [[0], [ω_0/(2δ_0 τ) I]]. Closed forms: the motor
    // pole -1/τ four times; ∂f/∂ω = B_12 · 2ω_0/ω_max² (thrust f_tδ (ω/ω_max)² has slope
    // 2 f_tδ ω_0/ω_max² in ω, while its slope in δ is f_tδ; the inflow and H-force terms vanish
    // at rest); and in steady state the 16-state model's throttle gain ∂f/∂ω · τ · B_m equals
    // the 12-state B. The Jacobian's error is ~3e-12 of an entry (STENCIL_STEP), so 1e-9
    // relative.
    let af = with_motors(0.03, 0.03);
    let (a16, b16) = linearize_with_motors(&af).expect("every rotor lags");
    let (a12, b12) = linearize(&af);
    let d0 = af.hover_trim()[0];
    let w0 = W_MAX * d0.sqrt();
    assert_eq!(a16.fixed_view::<12, 12>(0, 0).into_owned(), a12);
    let b_speed = a16.fixed_view::<12, 4>(0, 12).into_owned();
    let expected = b12 * (2.0 * w0 / (W_MAX * W_MAX));
    let scale = expected.amax();
    assert!(
        (b_speed - expected).amax() < 1e-9 * scale,
        "∂f/∂ω off its closed form by {:e}",
        (b_speed - expected).amax()
    );
    for i in 0..4 {
        assert_eq!(a16[(12 + i, 12 + i)], -1.0 / 0.03);
        assert!((b16[(12 + i, i)] - w0 / (2.0 * d0 * 0.03)).abs() < 1e-9);
    }
    assert!(a16.fixed_view::<4, 12>(12, 0).iter().all(|v| *v == 0.0));
    assert!(b16.fixed_view::<12, 4>(0, 0).iter().all(|v| *v == 0.0));
    let steady_gain = b_speed * 0.03 * b16.fixed_view::<4, 4>(12, 0).into_owned();
    assert!(
        (steady_gain - b12).amax() < 1e-9 * b12.amax(),
        "steady throttle gain {:e} off B",
        (steady_gain - b12).amax()
    );
    // The eigenvalues: the four motor poles at -1/τ plus the body's (all 0 at hover without
    // aero damping, and the 12-state A's otherwise).
    let eig = a16.complex_eigenvalues();
    let motor = eig
        .iter()
        .filter(|e| (e.re + 1.0 / 0.03).abs() < 1e-6 && e.im.abs() < 1e-6)
        .count();
    assert_eq!(motor, 4, "eigenvalues {eig:?}");
    // Without a lag on every rotor there is no 16-state model.
    assert!(linearize_with_motors(&reference()).is_none());
}

#[test]
fn the_linear_model_with_motors_matches_full_for_a_small_step() {
    // A small heave step (δ_0 + 1e-3 on every rotor) for 0.5 s: full with motor lag and the
    // 16-state linear model agree to second order in the step: the difference is a few
    // thousandths of the climb (here 1e-3 of the response allowed).
    let af = with_motors(0.05, 0.05);
    let d = af.hover_trim()[0] + 1e-3;
    let climb = |kind| {
        let mut sim = Simulator::new(
            build(kind, &af, &paper_start(), &ModelOptions::default()),
            0.001,
        )
        .expect("dt");
        for _ in 0..500 {
            sim.step(&[d; 4]).expect("step");
        }
        sim.state().position_earth_m.z - 10.0
    };
    let (full, linear) = (climb(ModelKind::Full), climb(ModelKind::Linear));
    println!("climb after 0.5 s: full {full:.6e} m, linear {linear:.6e} m");
    assert!(full > 0.0);
    assert!((full - linear).abs() < 1e-3 * full, "{full} vs {linear}");
}

/// The Crazyflie with a motor lag, in wind with a gust, as every effect's test vehicle.
fn every_effect() -> (Airframe, WindField) {
    let mut af = Airframe::from_urdf(model_path("crazyflie.urdf")).expect("crazyflie");
    af.body_drag_coeff_n_per_mps2 = Some(Vector3::new(1e-3, 1e-3, 2e-3));
    let wind = WindField {
        steady_earth_mps: Vector3::new(2.0, 0.0, 0.0),
        gusts: vec![Gust {
            start_s: 0.5,
            duration_s: 1.0,
            peak_earth_mps: Vector3::new(0.0, 3.0, 0.0),
        }],
        turbulence: None,
    };
    (af, wind)
}

#[test]
fn rapier_and_full_agree_with_every_effect_on_to_first_order_in_dt() {
    // The Crazyflie with its motor lag (τ = 72 ms), rotor drag, inflow and body drag, in a
    // steady wind with a lateral gust, open loop at trim for 2 s: rapier (symplectic Euler,
    // forces held over the step) against full (RK4) differs by O(dt), so halving dt halves the
    // difference (0.4..0.6 allows for the second-order remainder), and at 1 ms it is a small
    // part (1 %) of the 2 s drift.
    let (af, wind) = every_effect();
    assert!(af.has_motor_dynamics());
    let start = paper_start();
    let fly = |kind, dt: f64| {
        let model = build(
            kind,
            &af,
            &start,
            &ModelOptions::default().with(|o| {
                o.rapier = RapierOptions::default();
                o.wind = Some(&wind);
            }),
        );
        let mut sim = Simulator::new(model, dt).expect("dt");
        for _ in 0..(2.0 / dt).round() as u64 {
            sim.step(&af.hover_trim()).expect("step");
        }
        sim.state().position_earth_m
    };
    let drift = fly(ModelKind::Full, 0.001) - start.position_earth_m;
    let d1 = (fly(ModelKind::Rapier, 0.001) - fly(ModelKind::Full, 0.001)).norm();
    let d2 = (fly(ModelKind::Rapier, 0.0005) - fly(ModelKind::Full, 0.0005)).norm();
    println!(
        "drift {:.4} m; rapier-full {d1:.3e} m at 1 ms, {d2:.3e} m at 0.5 ms",
        drift.norm()
    );
    assert!(drift.norm() > 0.1, "the wind moves it: {drift}");
    assert!(d1 < 0.01 * drift.norm(), "{d1} m of {}", drift.norm());
    assert!((0.4..0.6).contains(&(d2 / d1)), "ratio {}", d2 / d1);
}

#[test]
fn bad_motor_coefficients_are_refused_by_name() {
    let urdf = std::fs::read_to_string(model_path("quadrotor.urdf")).expect("reference");
    for (attrs, needle) in [
        ("motor_time_constant_s=\"-0.01\"", "motor_time_constant_s"),
        ("motor_time_constant_s=\"NaN\"", "motor_time_constant_s"),
        (
            "max_speed_radps=\"900\" motor_time_constant_s=\"0.02\" motor_time_constant_down_s=\"-1\"",
            "motor_time_constant_down_s",
        ),
        ("motor_time_constant_s=\"0.02\"", "max_speed_radps"),
        (
            "max_speed_radps=\"900\" motor_time_constant_down_s=\"0.02\"",
            "motor_time_constant_down_s",
        ),
    ] {
        let edited = urdf.replacen("radius_m=\"0.1\"/>", &format!("radius_m=\"0.1\" {attrs}/>"), 1);
        let err = Airframe::from_urdf_str(&edited, Path::new("bad.urdf"))
            .expect_err(attrs)
            .to_string();
        assert!(
            err.contains(needle) && err.contains("bad.urdf"),
            "{attrs}: {err}"
        );
    }
    // The scenario's [motors] is checked by key, and so is the command line's value.
    assert_refused(
        "bad_motors",
        &[
            (
                "[motors]\ntime_constant_s = -1.0\n",
                "motors.time_constant_s",
            ),
            (
                "[motors]\nmax_speed_radps = 0.0\n",
                "motors.max_speed_radps",
            ),
            ("[motors]\ntime_constant_s = 0.02\n", "max_speed_radps"),
            ("[motors]\ntau = 0.02\n", "tau"),
        ],
    );

    let out = scratch("bad_motors_cli");
    let o = scenario_cmd(&[
        "motor_lag_step",
        "--motor-time-constant=-0.1",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    let err = text(&o.stderr);
    assert!(
        !o.status.success() && err.contains("motors.time_constant_s"),
        "{err}"
    );
    assert!(files_in(&out).is_empty());
}

#[test]
fn the_motor_lag_step_scenario_shows_a_different_overshoot_with_and_without_lag() {
    // hover_step's PID with τ = 50 ms on every rotor against τ = 0 (--motor-time-constant 0):
    // the lag changes the loop, so the altitude overshoot differs by more than the models
    // differ from each other. Measured: 1.49-1.50 % with the lag, 1.67 % without, the models
    // within 0.01 points of each other; required: the lag moves the overshoot by more than
    // 0.1 point while the models stay within 0.05 points, and the lag-free run's omega columns
    // are the steady ω_max √δ (to rounding) while the lagged run's are not.
    let overshoot = |name: &str, extra: &[&str]| {
        let dir = scratch(name);
        let mut args = vec![
            "motor_lag_step",
            "--quiet",
            "--models",
            "rapier,full",
            "--out",
        ];
        let out_dir = dir.to_str().expect("utf-8").to_string();
        args.push(&out_dir);
        args.extend_from_slice(extra);
        let o = scenario_cmd(&args);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let (header, rows) = read_csv(&dir.join("motor_lag_step.csv"));
        let steady = rows.iter().all(|r| {
            (1..=4).all(|i| {
                let w: f64 = r[column(&header, &format!("omega{i}"))]
                    .parse()
                    .expect("omega");
                let d: f64 = r[column(&header, &format!("delta{i}"))]
                    .parse()
                    .expect("delta");
                (w - W_MAX * d.max(0.0).sqrt()).abs() < 1e-9
            })
        });
        let summary =
            std::fs::read_to_string(dir.join("motor_lag_step.summary.md")).expect("summary");
        (
            overshoot_of(&summary, "full"),
            overshoot_of(&summary, "rapier"),
            steady,
        )
    };
    let (lag_full, lag_rapier, lag_steady) = overshoot("motor_lag", &[]);
    let (none_full, none_rapier, none_steady) =
        overshoot("motor_lag_none", &["--motor-time-constant", "0"]);
    println!("overshoot: lag {lag_full}/{lag_rapier} %, none {none_full}/{none_rapier} %");
    assert!(none_steady && !lag_steady);
    assert!((lag_full - lag_rapier).abs() < 0.05 && (none_full - none_rapier).abs() < 0.05);
    assert!(
        (lag_full - none_full).abs() > 0.1,
        "{lag_full} vs {none_full}"
    );
}

/// The overshoot (%) of `model` in a summary's closed-loop table.
fn overshoot_of(summary: &str, model: &str) -> f64 {
    let section = summary
        .split("## Closed loop")
        .nth(1)
        .expect("closed-loop table");
    let row = section
        .lines()
        .find(|l| l.starts_with(&format!("| {model} |")))
        .expect("model row");
    row.split('|')
        .nth(3)
        .expect("overshoot cell")
        .trim()
        .parse()
        .expect("number")
}
