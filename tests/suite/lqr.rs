//! LQR designed on the linear model (issue 8): the zero-order hold, the Riccati solution, the
//! closed loop's prediction on the linear model, and the same gain on the other models.

use crate::common::*;
use nalgebra::{SVector, Vector3};
use quadsim::control::{
    dare_residual, eigenvalues, solve_dare, zero_order_hold, LqrController, LqrDesign, LqrOptions,
    LqrWeights, Reference, ReferenceSchedule, Setpoint,
};
use quadsim::frames::{idx, State, StateVector};
use quadsim::input::{Channel, InputSchedule, Pulse};
use quadsim::models::{build, linearize, MatrixA, ModelKind, ModelOptions};
use quadsim::scenario::{Overrides, Scenario};
use quadsim::sim::{run_with, Drive, RunOptions, Trajectory};

const PERIOD_S: f64 = 0.004;

fn design() -> LqrDesign {
    LqrDesign::new(&reference(), &LqrOptions::default(), PERIOD_S).expect("a design")
}

#[test]
fn the_zero_order_hold_matches_integrating_the_continuous_model() {
    // Over one period with the input held, x(T) = A_d x0 + B_d u. RK4 with 400 substeps of
    // 1e-5 s has a global error ~(|A| h)⁴ ≈ 1e-16 of the state: 1e-12 checks the matrix
    // exponential to its own rounding.
    let (a, b) = linearize(&reference());
    let (ad, bd) = zero_order_hold(
        &nalgebra::DMatrix::from_column_slice(12, 12, a.as_slice()),
        &nalgebra::DMatrix::from_column_slice(12, 4, b.as_slice()),
        PERIOD_S,
    );
    let (ad, bd) = (
        MatrixA::from_column_slice(ad.as_slice()),
        nalgebra::SMatrix::<f64, 12, 4>::from_column_slice(bd.as_slice()),
    );
    let x0 = StateVector::from_fn(|i, _| 0.1 * (i as f64 + 1.0).sin());
    let u = SVector::<f64, 4>::new(0.01, -0.02, 0.015, -0.005);
    let f = |x: &StateVector| a * x + b * u;
    let n = 400;
    let h = PERIOD_S / n as f64;
    let mut x = x0;
    for _ in 0..n {
        let k1 = f(&x);
        let k2 = f(&(x + k1 * (h / 2.0)));
        let k3 = f(&(x + k2 * (h / 2.0)));
        let k4 = f(&(x + k3 * h));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    let err = (ad * x0 + bd * u - x).amax();
    assert!(err < 1e-12, "ZOH differs from integration by {err:e}");
}

#[test]
fn the_riccati_solution_is_stabilising_and_the_check_can_fail() {
    let d = design();
    let residual = d.residual();
    println!("DARE residual {residual:e}");
    assert!(residual < 1e-10, "residual {residual:e}");
    assert!(
        (&d.p - d.p.transpose()).amax() <= 1e-12 * d.p.amax(),
        "P symmetric"
    );
    let p_min = d.p.clone().symmetric_eigenvalues().min();
    assert!(
        p_min > 0.0,
        "P positive definite: smallest eigenvalue {p_min:e}"
    );
    let eig = eigenvalues(&d.closed_loop()).expect("eigenvalues");
    let radius = eig.iter().map(|z| z.norm()).fold(0.0, f64::max);
    println!("spectral radius of A_d - B_d K: {radius:.6}");
    assert!(
        radius < 1.0,
        "closed loop unstable: spectral radius {radius}"
    );
    // The check itself can fail: P scaled by 1 + 1e-6 leaves a residual of ~1e-6 ≫ 1e-10.
    let off = &d.p * (1.0 + 1e-6);
    let bad = dare_residual(&d.a_d, &d.b_d, &d.q, &d.r, &off);
    assert!(bad > 1e-8, "a perturbed P passes: {bad:e}");
}

#[test]
fn weights_that_are_not_definite_are_refused() {
    let d = design();
    let mut q = d.q.clone();
    q[(idx::ROLL, idx::ROLL)] = -1.0;
    assert!(
        solve_dare(&d.a_d, &d.b_d, &q, &d.r).is_err(),
        "Q indefinite"
    );
    let r = nalgebra::DMatrix::zeros(4, 4);
    assert!(solve_dare(&d.a_d, &d.b_d, &d.q, &r).is_err(), "R singular");
    let mut asym = d.q.clone();
    asym[(0, 1)] = 1.0;
    assert!(
        solve_dare(&d.a_d, &d.b_d, &asym, &d.r).is_err(),
        "Q not symmetric"
    );
}

/// Runs `kind` under the LQR of `d` from `start`, holding `reference`.
fn lqr_run(
    kind: ModelKind,
    d: &LqrDesign,
    start: &State,
    reference: &ReferenceSchedule,
    pulses: &[Pulse],
    options: &RunOptions,
) -> Trajectory {
    let af = crate::common::reference();
    let schedule = InputSchedule::new(&af, pulses, options.dt_s).expect("schedule");
    let mut lqr = LqrController::new(d.clone());
    let mut model = build(kind, &af, start, &ModelOptions::default());
    let drive = Drive::ClosedLoop {
        controller: &mut lqr,
        reference,
        disturbance: &schedule,
    };
    run_with(model.as_mut(), drive, options, None).expect("runs")
}

fn hold(position: Vector3<f64>) -> ReferenceSchedule {
    ReferenceSchedule::new(Reference::hold(position, 0.0), vec![])
}

#[test]
fn the_linear_model_follows_the_designed_closed_loop() {
    // With the input held between samples, the linear model at the sampling instants is
    // exactly x_k = (A_d - B_d K)^k x_0 (no saturation: the offset is small). RK4 at 1 ms
    // adds ~1e-14 per period; 1e-9 of the offset is a real check over 6 s (1500 periods).
    let d = design();
    let hover = Vector3::new(0.0, 0.0, 10.0);
    let mut start = State::at_rest(hover + Vector3::new(0.05, -0.03, 0.02));
    start.attitude.roll_rad = 0.02;
    start.attitude.yaw_rad = 0.05;
    start.velocity_body_mps = Vector3::new(0.01, 0.0, -0.02);
    let options = RunOptions::default().with(|o| {
        o.dt_s = 0.001;
        o.duration_s = 6.0;
        o.sample_s = PERIOD_S;
    });
    let t = lqr_run(ModelKind::Linear, &d, &start, &hold(hover), &[], &options);
    let closed = MatrixA::from_column_slice(d.closed_loop().as_slice());
    let mut x = start.to_vector() - State::at_rest(hover).to_vector();
    let scale = x.amax();
    let mut worst = 0.0f64;
    for s in &t.samples {
        let dx = s.state.to_vector() - State::at_rest(hover).to_vector();
        worst = worst.max((dx - x).amax());
        assert!(
            s.throttles.iter().all(|u| *u > 0.0 && *u < 1.0),
            "saturated at {}",
            s.t_s
        );
        x = closed * x;
    }
    println!("largest deviation from (A_d - B_d K)^k x0: {worst:e} (offset {scale})");
    assert!(
        worst < 1e-9 * scale,
        "linear model departs from the design by {worst:e}"
    );
    // And the offset decays: the slowest closed-loop mode has |λ| = 0.9959 per period
    // (1.0 rad/s), e^-6 = 0.25% after 6 s; below 5% allows for the modes' mixing.
    let end =
        t.samples.last().expect("samples").state.to_vector() - State::at_rest(hover).to_vector();
    assert!(end.amax() < 0.05 * scale, "not settled: {}", end.amax());
}

fn overshoot(t: &Trajectory, from: f64, to: f64) -> f64 {
    let peak = t
        .samples
        .iter()
        .map(|s| s.state.position_earth_m.z)
        .fold(f64::NEG_INFINITY, f64::max);
    (peak - to) / (to - from)
}

#[test]
fn rapier_and_full_hold_a_1_m_step_as_the_linear_model_predicts() {
    // The same gain on the exact and rapier models: a 1 m climb at 1 s (and a 10° turn).
    // Heave is linear in every model (thrust linear in throttle and inflow), so what differs is
    // saturation, which the linear prediction shares, and the yaw coupling; rapier adds its
    // first-order error (measured 0.008 points). Overshoot within 0.2 percentage points of
    // the linear model's, and the final altitude within 1 mm.
    let d = design();
    let reference = ReferenceSchedule::new(
        Reference::hold(Vector3::new(0.0, 0.0, 10.0), 0.0),
        vec![Setpoint {
            at_s: 1.0,
            reference: Reference::hold(Vector3::new(0.0, 0.0, 11.0), 10f64.to_radians()),
        }],
    );
    let options = RunOptions::default().with(|o| {
        o.dt_s = 0.001;
        o.duration_s = 8.0;
        o.sample_s = 0.01;
    });
    let start = paper_start();
    let runs: Vec<(ModelKind, Trajectory)> =
        [ModelKind::Linear, ModelKind::Full, ModelKind::Rapier]
            .into_iter()
            .map(|k| (k, lqr_run(k, &d, &start, &reference, &[], &options)))
            .collect();
    let predicted = overshoot(&runs[0].1, 10.0, 11.0);
    for (kind, t) in &runs {
        let o = overshoot(t, 10.0, 11.0);
        let last = t.samples.last().expect("samples").state;
        println!(
            "{kind}: overshoot {:.3}% (linear {:.3}%), final z {:.5} m, yaw {:.4}°",
            o * 100.0,
            predicted * 100.0,
            last.position_earth_m.z,
            last.attitude.yaw_rad.to_degrees()
        );
        assert!(
            (o - predicted).abs() < 0.002,
            "{kind}: overshoot {o} against {predicted}"
        );
        assert!(
            (last.position_earth_m.z - 11.0).abs() < 1e-3,
            "{kind}: z {}",
            last.position_earth_m.z
        );
        assert!(
            (last.attitude.yaw_rad.to_degrees() - 10.0).abs() < 0.1,
            "{kind}: yaw"
        );
    }
}

#[test]
fn pid_and_lqr_on_rapier_reject_the_paper_impulse_holding_position() {
    // The paper's combined roll + pitch + yaw impulse (0.02 each, 0.1 s at 5 s) as a
    // disturbance: with position hold, the vehicle returns to where it was; the drift at 20 s
    // is what the slowest closed-loop mode leaves (below).
    let af = reference();
    let impulse: Vec<Pulse> = [Channel::Roll, Channel::Pitch, Channel::Yaw]
        .into_iter()
        .map(|channel| Pulse {
            channel,
            start_s: 5.0,
            duration_s: 0.1,
            amplitude: 0.02,
        })
        .collect();
    let options = paper_options(0.001);
    let start = paper_start();
    let here = start.position_earth_m;
    let lqr = lqr_run(
        ModelKind::Rapier,
        &design(),
        &start,
        &hold(here),
        &impulse,
        &options,
    );
    let schedule = InputSchedule::new(&af, &impulse, options.dt_s).expect("schedule");
    let mut pid = quadsim::control::CascadedPid::new(&af, quadsim::control::PidGains::default());
    let mut model = build(ModelKind::Rapier, &af, &start, &ModelOptions::default());
    let pid_run = run_with(
        model.as_mut(),
        Drive::ClosedLoop {
            controller: &mut pid,
            reference: &hold(here),
            disturbance: &schedule,
        },
        &options,
        None,
    )
    .expect("runs");
    // The drift 15 s after the impulse is what the slowest closed-loop mode leaves of the
    // peak. LQR: its discrete closed loop's spectral radius ρ (per 4 ms period) gives at most
    // peak · ρ^(15 s / period), 5e-10 m here, times 10 for the modes' coupling (measured
    // 3e-13 m, the rounding floor; a steady sideways push of 1e-4 g leaves 1.3e-4 m, as the
    // default design has no x and y integral). PID: measured 4.4e-6 m, what its slowest mode
    // (τ ≈ 2 s: 6.4e-4 m at 10 s, 5.4e-5 at 15 s) leaves; it has no position integral, so a
    // steady push a holds it a / (kp kv) off (kp = 1, kv = 2 /s), and 2e-5 m is the offset
    // of a push of 4e-5 m/s², 4 µg (1e-4 g, put in rapier's force path, gives 4.9e-4 m).
    let rho = design()
        .closed_loop()
        .complex_eigenvalues()
        .iter()
        .map(|c| c.norm())
        .fold(0.0, f64::max);
    let mut failures = Vec::new();
    for (name, t) in [("lqr", &lqr), ("pid", &pid_run)] {
        let last = t.samples.last().expect("samples").state;
        let drift = (last.position_earth_m - here).norm();
        let peak = t
            .samples
            .iter()
            .map(|s| (s.state.position_earth_m - here).norm())
            .fold(0.0, f64::max);
        println!("{name}: peak excursion {peak:.4} m, drift at 20 s {drift:.2e} m");
        let bound = match name {
            "lqr" => 10.0 * peak * rho.powf(15.0 / PERIOD_S),
            _ => 2e-5,
        };
        if drift >= bound {
            failures.push(format!("{name}: drift {drift:.3e} m, bound {bound:.3e} m"));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn the_default_weights_are_brysons_rule() {
    let w = LqrWeights::default();
    // 1 / 0.1² to rounding.
    assert!((w.q_diag[idx::X] - 100.0).abs() < 1e-12);
    assert!(w.r_diag.iter().all(|r| (r - 100.0).abs() < 1e-12));
    let q = MatrixA::from_diagonal(&SVector::from(w.q_diag));
    assert!(q.symmetric_eigenvalues().min() > 0.0);
}

#[test]
fn the_design_command_writes_what_reproduces_the_design() {
    // `scenario design lqr` prints K and writes A, B, A_d, B_d, K as CSV and all of it, with Q,
    // R, the orders and the period, as JSON. Its K equals the library's design: exactly in the
    // CSV (shortest round-trip decimals, read back by Rust's exact parser), and to 1 ulp in
    // the JSON (serde_json's default float parser may round the last bit).
    let dir = scratch("design_lqr");
    let o = scenario_cmd(&[
        "design",
        "lqr",
        "--q",
        "x=50,yaw=10",
        "--r",
        "80",
        "--out",
        dir.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(
        out.contains("DARE residual") && out.contains("|z| = "),
        "{out}"
    );
    assert_eq!(
        files_in(&dir),
        vec![
            "lqr_A.csv",
            "lqr_A_d.csv",
            "lqr_B.csv",
            "lqr_B_d.csv",
            "lqr_K.csv",
            "lqr_design.json"
        ]
    );
    let mut weights = LqrWeights::default();
    weights.q_diag[idx::X] = 50.0;
    weights.q_diag[idx::YAW] = 10.0;
    weights.r_diag = [80.0; 4];
    let options = LqrOptions::default().with(|o| o.weights = weights);
    let d = LqrDesign::new(&reference(), &options, PERIOD_S).expect("design");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("lqr_design.json")).expect("json"))
            .expect("valid JSON");
    assert_eq!(json["period_s"], 0.004);
    assert_eq!(json["state_order"][3], "roll");
    assert_eq!(json["Q"][0][0], 50.0);
    assert_eq!(json["R"][2][2], 80.0);
    for i in 0..4 {
        for j in 0..12 {
            let k = json["K"][i][j].as_f64().expect("a number");
            assert!(
                (k - d.k[(i, j)]).abs() <= 2.3e-16 * k.abs(),
                "K[{i}][{j}]: {k}"
            );
        }
    }
    let k_csv = std::fs::read_to_string(dir.join("lqr_K.csv")).expect("csv");
    let lines: Vec<&str> = k_csv.lines().collect();
    assert_eq!(lines[0], "x,y,z,roll,pitch,yaw,u,v,w,p,q,r");
    assert_eq!(lines.len(), 5, "header and 4 rows");
    let first: Vec<f64> = lines[1]
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    assert_eq!(first.len(), 12);
    assert_eq!(first[idx::ROLL], d.k[(0, idx::ROLL)]);
    // Bad weights: a clear error, nothing written.
    let bad = scratch("design_bad");
    for (args, needle) in [
        (vec!["--q", "altitude=1"], "unknown state 'altitude'"),
        (vec!["--q", "roll=-1"], "positive semidefinite"),
        (vec!["--r", "0"], "positive definite"),
        (vec!["--q", "x"], "NAME=VALUE"),
    ] {
        let mut all = vec!["design", "lqr", "--out", bad.to_str().expect("utf-8")];
        all.extend(args);
        let o = scenario_cmd(&all);
        assert_eq!(o.status.code(), Some(1), "{all:?}");
        assert!(
            text(&o.stderr).contains(needle),
            "{all:?}: {}",
            text(&o.stderr)
        );
        assert!(files_in(&bad).is_empty());
    }
}

/// RMS of the 3-D position error from `t0` to `t1` against the scenario's reference.
fn rms_error(o: &quadsim::scenario::Outcome, kind: ModelKind, t0: f64, t1: f64) -> f64 {
    let plan = o.scenario.controller.as_ref().expect("closed loop");
    let t = o
        .trajectories
        .iter()
        .find(|t| t.model == kind)
        .expect("ran");
    let (mut sum, mut n) = (0.0, 0);
    for s in t.samples.iter().filter(|s| s.t_s >= t0 && s.t_s <= t1) {
        let e = s.state.position_earth_m - plan.reference.at(s.t_s).position_earth_m;
        sum += e.norm_squared();
        n += 1;
    }
    (sum / n as f64).sqrt()
}

#[test]
fn every_model_tracks_the_figure_8_within_the_derived_bound() {
    // The PID with velocity and acceleration fed forward leaves the attitude loop's lag:
    // with the angle loop as a first-order lag τ = 1/attitude_kp = 1/6 s, the position error
    // obeys E/A_ref = τs / (τs³ + s² + k_v s + k_v k_p) (k_p = 1, k_v = 2 1/s). The figure-8
    // (R = 1.5 m, 8 s per lap) asks for a_x = Rω² sin ωt and a_y = 2Rω² sin 2ωt, ω = π/4:
    // |E_x| = 0.060 m, |E_y| = 0.191 m, an RMS of 0.141 m once the start has died out (laps 2
    // and 3). The rate loop makes the attitude lag a little more than first order, and the
    // models differ by the second-order terms of ≤ 11° of tilt (a few per cent): each model's
    // RMS must lie within ±15% of the prediction (measured +5% to +10%), which it would miss if
    // any term were wrong (without acceleration feed-forward it would be 0.52 m).
    let (tau, kp, kv) = (1.0 / 6.0, 1.0, 2.0);
    let (r, w) = (1.5, std::f64::consts::TAU / 8.0);
    let gain = |f: f64| {
        let s = nalgebra::Complex::new(0.0, f);
        (s * tau / (s * s * s * tau + s * s + s * kv + kv * kp)).norm()
    };
    let (ex, ey) = (r * w * w * gain(w), 2.0 * r * w * w * gain(2.0 * w));
    let predicted = ((ex * ex + ey * ey) / 2.0).sqrt();
    println!("PID prediction: |E_x| {ex:.4} m, |E_y| {ey:.4} m, RMS {predicted:.4} m");
    assert!((predicted - 0.141).abs() < 1e-3);
    let pid = Scenario::builtin("pid_figure8", &Overrides::default())
        .expect("parses")
        .simulate()
        .expect("runs");
    let lqr = Scenario::builtin("lqr_figure8", &Overrides::default())
        .expect("parses")
        .simulate()
        .expect("runs");
    // The LQR has no feed-forward model of the attitude loop: its error comes from K alone,
    // and the linear (design) model gives it, 0.027 m. On the other models the LQR lets the
    // heading drift (5° by the end: the linear model has no yaw coupling to correct), which
    // turns its tilt commands: they may lose up to a factor 2 on the design, and must still
    // track better than half the PID's predicted error.
    let lqr_linear = rms_error(&lqr, ModelKind::Linear, 9.0, 25.0);
    for kind in ModelKind::ALL {
        let p = rms_error(&pid, kind, 9.0, 25.0);
        let l = rms_error(&lqr, kind, 9.0, 25.0);
        println!("{kind}: PID RMS {p:.4} m, LQR RMS {l:.4} m (laps 2-3)");
        assert!(
            (p / predicted - 1.0).abs() < 0.15,
            "{kind}: PID RMS {p} m against the predicted {predicted} m"
        );
        assert!(
            l < 2.0 * lqr_linear && l < 0.5 * predicted,
            "{kind}: LQR RMS {l} m (linear {lqr_linear} m)"
        );
    }
}
