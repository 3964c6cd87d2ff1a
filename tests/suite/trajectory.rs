//! Minimum-snap trajectories and differential flatness: the closed form against the
//! coefficient-space problem RotorPy solves, the one-segment case against its polynomial, the
//! errors by field, and the flatness map against finite differences and against the `full`
//! model flown open loop on its thrust and moments.

use nalgebra::{DMatrix, DVector, Matrix3, UnitQuaternion, Vector3, Vector4};
use quadsim::airframe::Airframe;
use quadsim::control::{Controller, FeedForward, Measurement, Reference, Se3Controller, Se3Gains};
use quadsim::frames::{EulerZyx, State};
use quadsim::models::{build, ModelKind, ModelOptions};
use quadsim::sim::Simulator;
use quadsim::trajectory::{Drag, FlatOutput, MinSnap, Timing, TrajectoryError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A course of `n` waypoints, each 1 to 3 m from the last, seeded.
fn course(n: usize, seed: u64) -> (Vec<Vector3<f64>>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut p = vec![Vector3::new(0.0, 0.0, 1.0)];
    let mut yaw = vec![0.0];
    for _ in 1..n {
        let step = Vector3::new(
            rng.random_range(-2.0..2.0),
            rng.random_range(-2.0..2.0),
            rng.random_range(-0.5..0.5),
        );
        p.push(p[p.len() - 1] + step.normalize() * rng.random_range(1.0..3.0));
        yaw.push(rng.random_range(-1.5..1.5));
    }
    (p, yaw)
}

/// RotorPy's problem for one axis, built and solved independently of quadsim's closed form:
/// coefficients in real time per segment (c_0 + c_1 t + ... + c_7 t^7), its snap cost
/// (`H_fun`), its equality constraints (`get_1d_constraints`: positions at both ends of each
/// segment, continuity of velocity to snap inside, velocity, acceleration and jerk zero at
/// both ends), no velocity bound; the KKT system solved by LU. Returns per segment the
/// coefficients, highest power last.
fn rotorpy_axis(points: &[f64], dt: &[f64]) -> Vec<Vec<f64>> {
    let (k, m) = (7usize, dt.len());
    let nv = (k + 1) * m;
    let fact = |j: usize, d: usize| -> f64 { ((j - d + 1)..=j).map(|x| x as f64).product() };
    // Row of the d-th derivative of segment i at local time t.
    let row = |i: usize, d: usize, t: f64| -> Vec<f64> {
        let mut r = vec![0.0; nv];
        for j in d..=k {
            r[(k + 1) * i + j] = fact(j, d) * t.powi((j - d) as i32);
        }
        r
    };
    let mut a: Vec<Vec<f64>> = Vec::new();
    let mut b = Vec::new();
    for i in 0..m {
        a.push(row(i, 0, 0.0));
        b.push(points[i]);
        a.push(row(i, 0, dt[i]));
        b.push(points[i + 1]);
        if i + 1 < m {
            for d in 1..=4 {
                let (l, r) = (row(i, d, dt[i]), row(i + 1, d, 0.0));
                a.push(l.iter().zip(&r).map(|(x, y)| y - x).collect());
                b.push(0.0);
            }
        }
    }
    for d in 1..=3 {
        a.push(row(0, d, 0.0));
        b.push(0.0);
        a.push(row(m - 1, d, dt[m - 1]));
        b.push(0.0);
    }
    let nc = a.len();
    let mut kkt = DMatrix::<f64>::zeros(nv + nc, nv + nc);
    for i in 0..m {
        for p in 4..=k {
            for q in 4..=k {
                let power = (p + q - 7) as i32;
                kkt[((k + 1) * i + p, (k + 1) * i + q)] =
                    fact(p, 4) * fact(q, 4) * dt[i].powi(power) / power as f64;
            }
        }
    }
    for (r, coeffs) in a.iter().enumerate() {
        for (c, v) in coeffs.iter().enumerate() {
            kkt[(nv + r, c)] = *v;
            kkt[(c, nv + r)] = *v;
        }
    }
    let mut rhs = DVector::<f64>::zeros(nv + nc);
    for (r, v) in b.iter().enumerate() {
        rhs[nv + r] = *v;
    }
    let x = kkt.lu().solve(&rhs).expect("the KKT system is regular");
    (0..m)
        .map(|i| x.rows((k + 1) * i, k + 1).iter().copied().collect())
        .collect()
}

#[test]
fn the_closed_form_is_the_minimum_snap_rotorpy_solves() {
    // Seven waypoints with headings, timed at 1.5 m/s, in quadsim's closed form (Richter et
    // al.: the shared end derivatives as unknowns) and in RotorPy's coefficient-space problem
    // solved as one KKT system: the same polynomials. Sampled every 10 ms, each derivative
    // agrees to 1e-7 of its own largest value (the two are different factorisations of
    // systems with condition numbers near 1e8, so agreement to ~1e-8 of scale is what double
    // precision leaves; a wrong cost weight or a missing constraint moves them by percent).
    let (points, yaw) = course(7, 5);
    let traj = MinSnap::new(&points, Some(&yaw), &Timing::Speed(1.5), 7).expect("trajectory");
    let knots = traj.knots_s().to_vec();
    let dt: Vec<f64> = knots.windows(2).map(|w| w[1] - w[0]).collect();
    let axes: Vec<Vec<Vec<f64>>> = (0..4)
        .map(|a| {
            let p: Vec<f64> = if a < 3 {
                points.iter().map(|w| w[a]).collect()
            } else {
                yaw.clone()
            };
            rotorpy_axis(&p, &dt)
        })
        .collect();
    let reference = |t: f64, axis: usize, d: usize| -> f64 {
        let i = knots[1..].partition_point(|k| *k < t).min(dt.len() - 1);
        let tl = t - knots[i];
        let c = &axes[axis][i];
        (d..c.len())
            .map(|j| {
                ((j - d + 1)..=j).map(|x| x as f64).product::<f64>()
                    * c[j]
                    * tl.powi((j - d) as i32)
            })
            .sum()
    };
    let n = (traj.end_s() / 0.01) as usize;
    let mut worst = [0.0f64; 5];
    let mut scale = [0.0f64; 5];
    for s in 0..=n {
        let t = s as f64 * 0.01;
        let f = traj.sample(t);
        let ours = [
            f.position_m,
            f.velocity_mps,
            f.acceleration_mps2,
            f.jerk_mps3,
            f.snap_mps4,
        ];
        for (d, value) in ours.iter().enumerate() {
            for (a, v) in value.iter().enumerate() {
                let r = reference(t, a, d);
                worst[d] = worst[d].max((v - r).abs());
                scale[d] = scale[d].max(r.abs());
            }
        }
        let yaw_ours = [f.yaw_rad, f.yaw_rate_radps, f.yaw_accel_radps2];
        for (d, y) in yaw_ours.iter().enumerate() {
            assert!(
                (y - reference(t, 3, d)).abs() < 1e-7 * (1.0 + reference(t, 3, d).abs()),
                "yaw derivative {d} at {t}"
            );
        }
    }
    for d in 0..5 {
        assert!(
            worst[d] < 1e-7 * scale[d],
            "derivative {d}: largest difference {:e} of scale {:e}",
            worst[d],
            scale[d]
        );
    }
}

#[test]
fn one_segment_at_rest_is_the_septic_smoothstep() {
    // Two waypoints, at rest at both ends: the eight end conditions fix the septic, p = p0 +
    // Δ (35 τ⁴ - 84 τ⁵ + 70 τ⁶ - 20 τ⁷), whatever the order's freedom (orders 9 and 11 also
    // hold snap at zero at the ends, a different polynomial, checked only at the ends).
    let (a, b) = (Vector3::new(1.0, -2.0, 3.0), Vector3::new(4.0, 2.0, 1.0));
    let traj = MinSnap::new(&[a, b], None, &Timing::Times(vec![0.5, 3.0]), 7).expect("ok");
    let big_t = 2.5;
    for s in 0..=100 {
        let tau = s as f64 / 100.0;
        let f = traj.sample(0.5 + tau * big_t);
        let p = a
            + (b - a)
                * (35.0 * tau.powi(4) - 84.0 * tau.powi(5) + 70.0 * tau.powi(6)
                    - 20.0 * tau.powi(7));
        let v = (b - a) / big_t
            * (140.0 * tau.powi(3) - 420.0 * tau.powi(4) + 420.0 * tau.powi(5)
                - 140.0 * tau.powi(6));
        assert!(
            (f.position_m - p).norm() < 1e-12 * 10.0,
            "{tau}: {} vs {p}",
            f.position_m
        );
        assert!((f.velocity_mps - v).norm() < 1e-12 * 10.0, "{tau}");
    }
    for order in [7, 9, 11] {
        let traj = MinSnap::new(&[a, b], None, &Timing::Times(vec![0.5, 3.0]), order).expect("ok");
        for t in [0.5, 3.0] {
            let f = traj.sample(t);
            let rest = f.velocity_mps.norm() + f.acceleration_mps2.norm() + f.jerk_mps3.norm();
            assert!(rest < 1e-9, "order {order} at {t}: {rest}");
        }
        assert!(
            (traj.sample(3.0).position_m - b).norm() < 1e-9,
            "order {order}"
        );
    }
}

#[test]
fn every_order_passes_its_waypoints_at_their_times_continuous_to_snap() {
    // Each order, on a seeded course of nine waypoints given times: at each waypoint its
    // position (to 1e-9 m: the solve's rounding), and across each interior waypoint each
    // derivative to snap continuous: the step over ±1e-7 s is below what the next derivative
    // moves it in that time (a jump, which a trajectory continuous only to jerk would have
    // in snap, is of the order of the snap itself). Before the start and after the end it
    // holds the first and last waypoint at rest.
    let (points, yaw) = course(9, 11);
    let times: Vec<f64> = (0..9)
        .map(|i| i as f64 * 1.3 + 0.2 * (i as f64).sin())
        .collect();
    for order in [7, 9, 11] {
        let traj =
            MinSnap::new(&points, Some(&yaw), &Timing::Times(times.clone()), order).expect("ok");
        for (p, t) in points.iter().zip(&times) {
            assert!(
                (traj.sample(*t).position_m - p).norm() < 1e-9,
                "order {order} at {t}"
            );
        }
        let snap_scale = (0..1000)
            .map(|s| traj.sample(s as f64 * times[8] / 1000.0).snap_mps4.norm())
            .fold(0.0, f64::max);
        for t in &times[1..8] {
            let (l, r) = (traj.sample(t - 1e-7), traj.sample(t + 1e-7));
            let jumps = [
                (l.velocity_mps - r.velocity_mps).norm(),
                (l.acceleration_mps2 - r.acceleration_mps2).norm(),
                (l.jerk_mps3 - r.jerk_mps3).norm(),
                (l.snap_mps4 - r.snap_mps4).norm(),
            ];
            for (d, j) in jumps.iter().enumerate() {
                assert!(
                    *j < 1e-4 * snap_scale.max(1.0),
                    "order {order} at {t}: derivative {} jumps {j:e}",
                    d + 1
                );
            }
        }
        let before = traj.sample(-5.0);
        let after = traj.sample(100.0);
        assert_eq!(before.position_m, points[0]);
        assert!((after.position_m - points[8]).norm() < 1e-9);
        assert_eq!(after.velocity_mps, Vector3::zeros());
        assert_eq!(before.yaw_rate_radps, 0.0);
    }
}

#[test]
fn bad_trajectories_are_refused_by_field() {
    let p = |x: f64| Vector3::new(x, 0.0, 1.0);
    let cases: Vec<(Result<MinSnap, TrajectoryError>, &str)> = vec![
        (
            MinSnap::new(&[p(0.0)], None, &Timing::Speed(1.0), 7),
            "waypoints_m: needs 2 to",
        ),
        (
            MinSnap::new(&[p(0.0), p(1.0)], None, &Timing::Times(vec![0.0, 0.0]), 7),
            "times_s[1]: must be after",
        ),
        (
            MinSnap::new(
                &[p(0.0), p(1.0), p(2.0)],
                None,
                &Timing::Times(vec![0.0, 2.0, 1.0]),
                7,
            ),
            "times_s[2]",
        ),
        (
            MinSnap::new(&[p(0.0), p(1.0)], None, &Timing::Times(vec![0.0]), 7),
            "times_s: needs one time per waypoint",
        ),
        (
            MinSnap::new(&[p(0.0), p(1.0), p(1.0)], None, &Timing::Speed(2.0), 7),
            "waypoints_m[2]: repeats waypoints_m[1]",
        ),
        (
            MinSnap::new(&[p(0.0), p(1.0)], None, &Timing::Speed(0.0), 7),
            "speed_mps",
        ),
        (
            MinSnap::new(&[p(0.0), p(f64::NAN)], None, &Timing::Speed(1.0), 7),
            "waypoints_m[1]",
        ),
        (
            MinSnap::new(&[p(0.0), p(1.0)], Some(&[0.0]), &Timing::Speed(1.0), 7),
            "yaw_rad: needs one heading",
        ),
        (
            MinSnap::new(&[p(0.0), p(1.0)], None, &Timing::Speed(1.0), 8),
            "order: must be one of",
        ),
        (
            MinSnap::new(&vec![p(0.0); 201], None, &Timing::Speed(1.0), 7),
            "waypoints_m: needs 2 to 200",
        ),
    ];
    for (result, needle) in cases {
        let e = result.expect_err(needle).to_string();
        assert!(e.contains(needle), "{e} (wanted {needle})");
    }
    // A repeated waypoint with time between is a pause, not an error.
    let pause = MinSnap::new(
        &[p(0.0), p(1.0), p(1.0), p(2.0)],
        None,
        &Timing::Times(vec![0.0, 1.0, 2.0, 3.0]),
        7,
    );
    assert!(pause.is_ok());
}

/// The rotation's axis-angle rate: vee(Rᵀ Ṙ) by central differences.
fn rates_by_difference(f: impl Fn(f64) -> Matrix3<f64>, t: f64, h: f64) -> Vector3<f64> {
    let r_dot = (f(t + h) - f(t - h)) / (2.0 * h);
    let s = f(t).transpose() * r_dot;
    Vector3::new(
        s[(2, 1)] - s[(1, 2)],
        s[(0, 2)] - s[(2, 0)],
        s[(1, 0)] - s[(0, 1)],
    ) / 2.0
}

#[test]
fn flatness_gives_the_rates_and_angular_accelerations_of_its_own_attitude() {
    // Along an aggressive seeded course (3 m/s average, headings turning), the body rates are
    // vee(Rᵀ Ṙ) of the attitude flatness gives, and the angular accelerations the rates'
    // derivative, both by central differences of h = 1e-4 s (error h² times the third
    // derivative, about 1e-7 here; 1e-5 of scale leaves room and catches a sign or a missing
    // term, which are of order 1); the thrust along body z less gravity is the acceleration.
    let (points, yaw) = course(8, 23);
    let traj = MinSnap::new(&points, Some(&yaw), &Timing::Speed(3.0), 7).expect("ok");
    let (m, g) = (1.2, 9.81);
    let j = Matrix3::from_diagonal(&Vector3::new(0.0105, 0.0105, 0.026));
    let state = |t: f64| traj.sample(t).state(m, &j, g).expect("a thrust");
    let rot = |t: f64| *state(t).rotation_body_to_earth.matrix();
    let h = 1e-4;
    let (mut w_scale, mut a_scale, mut w_err, mut a_err) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for s in 1..400 {
        let t = traj.end_s() * s as f64 / 400.0;
        let st = state(t);
        let f = traj.sample(t);
        let accel = st.rotation_body_to_earth * Vector3::new(0.0, 0.0, st.thrust_n / m)
            - Vector3::new(0.0, 0.0, g);
        assert!((accel - f.acceleration_mps2).norm() < 1e-9, "{t}");
        w_err = w_err.max((rates_by_difference(rot, t, h) - st.rates_body_radps).norm());
        w_scale = w_scale.max(st.rates_body_radps.norm());
        let alpha = (state(t + h).rates_body_radps - state(t - h).rates_body_radps) / (2.0 * h);
        a_err = a_err.max((alpha - st.angular_accel_body_radps2).norm());
        a_scale = a_scale.max(st.angular_accel_body_radps2.norm());
    }
    assert!(
        w_scale > 1.0 && a_scale > 5.0,
        "an aggressive course: {w_scale}, {a_scale}"
    );
    assert!(w_err < 1e-5 * w_scale, "rates: {w_err:e} of {w_scale}");
    assert!(
        a_err < 1e-5 * a_scale,
        "angular accelerations: {a_err:e} of {a_scale}"
    );
    // Free fall has no thrust direction: no answer, not a NaN.
    let fall = FlatOutput {
        acceleration_mps2: Vector3::new(0.0, 0.0, -g),
        ..FlatOutput::default()
    };
    assert!(fall.state(m, &j, g).is_none());
}

/// Flies `af` on `full` at 1 ms open loop on the throttles of the flat thrust and moments of
/// `drag` (the allocation matrix inverted, sampled at mid-step and held), from the flat state
/// at the start, along a 1 m/s course with turning headings (up to 0.4 rad a waypoint: the
/// reference airframe's yaw torque is small, and the throttles must stay in [0, 1] open
/// loop). The largest position (m) and attitude (deg) errors.
fn fly_open_loop(af: &Airframe, drag: &Drag) -> (f64, f64) {
    let (points, yaw) = course(5, 3);
    let yaw: Vec<f64> = yaw.iter().map(|y| y / 4.0).collect();
    let traj = MinSnap::new(&points, Some(&yaw), &Timing::Speed(1.0), 7).expect("ok");
    assert!(traj.end_s() > 7.0, "{}", traj.end_s());
    let flat = |t: f64| {
        traj.sample(t)
            .state_with_drag(af.mass_kg, &af.inertia_body_kgm2, af.gravity_mps2, drag)
            .expect("a thrust")
    };
    let s0 = flat(0.0);
    let q0 = UnitQuaternion::from_rotation_matrix(&s0.rotation_body_to_earth);
    let start = State {
        position_earth_m: points[0],
        attitude: EulerZyx::from_q_earth_body(&q0),
        velocity_body_mps: Vector3::zeros(),
        rates_body_radps: s0.rates_body_radps,
    };
    let alloc_inv = af.allocation_matrix().try_inverse().expect("invertible");
    let dt = 0.001;
    let mut sim = Simulator::new(
        build(ModelKind::Full, af, &start, &ModelOptions::default()),
        dt,
    )
    .expect("dt");
    let steps = (traj.end_s() / dt).round() as u64;
    let mut worst_m = 0.0f64;
    let mut worst_deg = 0.0f64;
    for k in 0..steps {
        let st = flat((k as f64 + 0.5) * dt);
        let m = st.moment_body_nm;
        let d = alloc_inv * Vector4::new(m.x, m.y, m.z, st.thrust_n);
        sim.step(&[d[0], d[1], d[2], d[3]])
            .expect("throttles in [0, 1]");
        let t = (k + 1) as f64 * dt;
        let s = sim.state();
        worst_m = worst_m.max((s.position_earth_m - traj.sample(t).position_m).norm());
        let q = s.attitude.q_earth_body();
        let want = UnitQuaternion::from_rotation_matrix(&flat(t).rotation_body_to_earth);
        worst_deg = worst_deg.max(q.angle_to(&want).to_degrees());
    }
    (worst_m, worst_deg)
}

/// `name` without its rotors' induced inflow, whose rate terms (`f_w (p y_i - q x_i)`)
/// damp roll and pitch, which no flat output carries.
fn without_inflow(name: &str) -> Airframe {
    let mut af = Airframe::builtin(name).expect("built in");
    for r in af.rotors.iter_mut() {
        r.inflow_coeff_n_per_mps = 0.0;
        r.inflow_yaw_torque_coeff_nm_per_mps = 0.0;
    }
    af
}

#[test]
fn the_full_model_flown_open_loop_on_the_flat_thrust_and_moments_follows_the_trajectory() {
    // The reference airframe without its inflow (flatness is the rigid body's): no feedback,
    // yet over 8 s within 5 mm and 0.01° of the reference (measured: 1.2 mm and 0.0006°).
    // What remains is the hold's error (the inputs change within a step), grown by an open
    // loop that nothing stabilises, hence the margin; a wrong moment term, frame or sign
    // leaves the course by metres in a second.
    let (worst_m, worst_deg) = fly_open_loop(&without_inflow("quadrotor"), &Drag::default());
    assert!(worst_m < 5e-3, "position {worst_m} m");
    assert!(worst_deg < 0.01, "attitude {worst_deg} deg");
}

#[test]
fn flatness_with_drag_flies_the_dragged_airframe_open_loop() {
    // The airframe with body drag (-|v| diag(0.05, 0.05, 0.1) v, N, in body axes), without
    // its inflow: Faessler et al.'s flatness with the body's quadratic drag (equal along x
    // and y, as here) is exact, so open loop it stays within 5 mm and 0.01° over 8 s, as the
    // drag-free airframe does (measured 1.0 mm and 0.0006°). The same flight on the
    // flatness without drag leaves the course by ten times as much at least (measured 0.85
    // m): 0.05 N at 1 m/s on 1.2 kg, integrated open loop.
    let af = without_inflow("quadrotor_drag");
    let c = af.body_drag_coeff_n_per_mps2.expect("body drag");
    let drag = Drag {
        body_in_plane_n_per_mps2: c.x,
        body_axial_n_per_mps2: c.z,
        ..Drag::default()
    };
    assert_eq!(c.x, c.y, "equal along body x and y");
    let (with_m, with_deg) = fly_open_loop(&af, &drag);
    let (without_m, _) = fly_open_loop(&af, &Drag::default());
    assert!(with_m < 5e-3, "position {with_m} m");
    assert!(with_deg < 0.01, "attitude {with_deg} deg");
    assert!(without_m > 10.0 * with_m, "{without_m} against {with_m}");
}

/// Flies `traj` on `kind` under the SE(3) controller of `gains`, the reference sampled at
/// each controller update: the RMS and largest position error, m.
fn fly_se3(af: &Airframe, kind: ModelKind, traj: &MinSnap, gains: Se3Gains) -> (f64, f64) {
    let dt = 0.001;
    let mut controller = Se3Controller::new(af, gains);
    let start = State::at_rest(traj.sample(0.0).position_m);
    let mut sim =
        Simulator::new(build(kind, af, &start, &ModelOptions::default()), dt).expect("dt");
    let every = (controller.period_s() / dt).round() as u64;
    let steps = ((traj.end_s() + 1.0) / dt).round() as u64;
    let (mut sum, mut worst, mut held) = (0.0, 0.0f64, [0.0; 4]);
    for k in 0..steps {
        let t = k as f64 * dt;
        if k % every == 0 {
            let f = traj.sample(t);
            let reference = Reference::from_flat(&f);
            let measured = Measurement {
                state: sim.state(),
                specific_force_body_mps2: None,
                rotor_speeds_radps: None,
                contact: None,
            };
            held = controller.update(t, &measured, &reference);
        }
        sim.step(&held).expect("a finite flight");
        let e = (sim.state().position_earth_m - traj.sample(t + dt).position_m).norm();
        sum += e * e;
        worst = worst.max(e);
    }
    ((sum / steps as f64).sqrt(), worst)
}

#[test]
fn the_se3_controller_tracks_a_minimum_snap_course_and_its_feed_forward_pays() {
    // A seeded course at 1.5 m/s average (2.9 m/s at its fastest), headings turning by up to
    // 0.4 rad a waypoint, on the reference airframe, on `full` and `rapier`, under the SE(3)
    // controller at 500 Hz with RotorPy's gains. With the flatness and drag feed-forwards:
    // within 1 cm RMS and 2 cm at worst (measured 0.32 and 0.80 cm on full, 0.35 and 0.86 on
    // rapier; the rest is the hold between updates and the inflow's rate terms, which damp
    // roll and pitch and which no flat output carries). With RotorPy's heading-rate
    // feed-forward alone, twenty times that at least (measured 46: the rate loop lags the
    // thrust axis it is asked to turn).
    let af = Airframe::builtin("quadrotor").expect("built in");
    let (points, yaw) = course(6, 41);
    let yaw: Vec<f64> = yaw.iter().map(|y| y / 4.0).collect();
    let traj = MinSnap::new(&points, Some(&yaw), &Timing::Speed(1.5), 7).expect("ok");
    for kind in [ModelKind::Full, ModelKind::Rapier] {
        let (rms, worst) = fly_se3(&af, kind, &traj, Se3Gains::default());
        let (rms_yaw, _) = fly_se3(
            &af,
            kind,
            &traj,
            Se3Gains::default().with(|g| g.feed_forward = FeedForward::YawRate),
        );
        assert!(
            rms < 0.01 && worst < 0.02,
            "{kind}: {rms} m RMS, {worst} m at worst"
        );
        assert!(rms_yaw > 20.0 * rms, "{kind}: {rms} against {rms_yaw}");
    }
}

#[test]
fn the_drag_feed_forward_cuts_the_crazyflies_error_tenfold_on_a_figure_8() {
    // The Crazyflie (RotorPy's, with its rotor drag k_d = 1.0e-6 kg/rad, inflow and 72 ms
    // motor lag) on a figure-8 of waypoints 2 m wide at 1.5 m/s average, on `full`: its
    // rotors' drag at the reference velocity, Σ k_d ω_hover = 0.0066 N/(m/s) (a quarter of
    // the weight per 10 m/s), asked for on top and carried into the flatness of the
    // reference (the attitude and rates that fly the dragged vehicle) takes the error down
    // tenfold at least (measured 5.4 -> 0.36 cm RMS); a drag term of the wrong sign doubles
    // it instead, and the force alone without the flatness halves it (2.3 cm).
    let af = Airframe::builtin("crazyflie").expect("built in");
    let p = |x: f64, y: f64| Vector3::new(x, y, 1.0);
    let points = [
        p(0.0, 0.0),
        p(1.0, 0.5),
        p(2.0, 0.0),
        p(1.0, -0.5),
        p(0.0, 0.0),
        p(-1.0, 0.5),
        p(-2.0, 0.0),
        p(-1.0, -0.5),
        p(0.0, 0.0),
    ];
    let traj = MinSnap::new(&points, None, &Timing::Speed(1.5), 7).expect("ok");
    let (with, _) = fly_se3(&af, ModelKind::Full, &traj, Se3Gains::default());
    let (without, _) = fly_se3(
        &af,
        ModelKind::Full,
        &traj,
        Se3Gains::default().with(|g| g.rotor_drag_feed_forward = false),
    );
    assert!(with < 0.1 * without, "{with} against {without} without");
    assert!(with < 0.01, "{with}");
}

#[test]
fn the_course_drawn_is_bounded_and_runs_from_the_first_waypoint_to_the_last() {
    // The replay draws a reference every 20 ms of its span: from its first point to its last
    // (the minimum-snap polynomial passes through its waypoints to rounding, 1e-9 m), with no
    // more than MAX_COURSE_POINTS however long the user made it (here 1e6 s: 5e7 steps of
    // 20 ms, held to 20,000 points); setpoints alone draw nothing.
    use quadsim::control::{ReferenceSchedule, MAX_COURSE_POINTS};
    let a = Vector3::new(0.0, 0.0, 1.0);
    let b = Vector3::new(3.0, 1.0, 2.0);
    let hold = ReferenceSchedule::new(Reference::hold(a, 0.0), Vec::new());
    assert!(hold.course_m(0.02).is_none());
    for end_s in [2.0, 1e6] {
        let traj = MinSnap::new(&[a, b], None, &Timing::Times(vec![0.0, end_s]), 7).expect("ok");
        let course = hold
            .clone()
            .with_trajectory(traj)
            .course_m(0.02)
            .expect("a course");
        assert!(course.len() <= MAX_COURSE_POINTS, "{}", course.len());
        if end_s == 2.0 {
            assert_eq!(course.len(), 101, "every 20 ms of 2 s and its end");
        }
        assert!((course[0] - a).norm() < 1e-9, "{}", course[0]);
        assert!((course[course.len() - 1] - b).norm() < 1e-9);
    }
}
