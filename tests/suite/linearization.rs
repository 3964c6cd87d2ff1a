//! The linear model: its `A` and `B` are the Jacobian of the exact model at hover, they hold the
//! corrected entries of eq 61, and its pulse response equals the closed-form solution.

use crate::common::*;
use nalgebra::{Matrix3, SMatrix, Vector3, Vector4};
use quadsim::airframe::{Airframe, N_ROTORS};
use quadsim::frames::idx;
use quadsim::input::{Channel, Pulse};
use quadsim::models::ModelKind;
use quadsim::models::{linearize, MatrixA, MatrixB};
use quadsim::sim::RunOptions;
use std::ops::AddAssign;

/// `A` and `B` derived by hand from the rotor model (the library's own until the stepper
/// issue, which replaced them with the numerical Jacobian of `full`): each rotor's thrust
/// `f_tδ δ_i + f_w (w + p y_i - q x_i)` acts at `r_i` (so its torque is `(y_i F_i, -x_i F_i, 0)`),
/// gravity tilts with the attitude (`u̇ = gθ`, `v̇ = -gφ`), and `ω × v`, `ω × Iω` vanish to
/// first order.
fn hand_derived(airframe: &Airframe) -> (MatrixA, MatrixB) {
    let m = airframe.mass_kg;
    let g = airframe.gravity_mps2;
    let inertia_inv = airframe
        .inertia_body_kgm2
        .try_inverse()
        .unwrap_or_else(Matrix3::zeros);
    let mut a = MatrixA::zeros();
    // Kinematics at hover: R = I and T = I.
    for (pos, vel) in [(idx::X, idx::U), (idx::Y, idx::V), (idx::Z, idx::W)] {
        a[(pos, vel)] = 1.0;
    }
    for (angle, rate) in [
        (idx::ROLL, idx::P),
        (idx::PITCH, idx::Q),
        (idx::YAW, idx::R),
    ] {
        a[(angle, rate)] = 1.0;
    }
    // Gravity in body axes, first order in the angles.
    a[(idx::U, idx::PITCH)] = g;
    a[(idx::V, idx::ROLL)] = -g;
    // Inflow: ∂F_i/∂(w, p, q) = f_w (1, y_i, -x_i); force along z, torque (y_i, -x_i, 0) F_i;
    // reaction torque ∂τ_z,i/∂(w, p, q) = s_i τ_zw (1, y_i, -x_i).
    let mut d_force = Vector3::zeros(); // ∂F_z/∂(w, p, q)
    let mut d_torque = Matrix3::zeros(); // rows τ_x τ_y τ_z, columns w p q
    let mut b_force = Vector4::zeros();
    let mut b_torque = SMatrix::<f64, 3, N_ROTORS>::zeros();
    for (j, r) in airframe.rotors.iter().enumerate() {
        let (x, y) = (r.position_body_m.x, r.position_body_m.y);
        let dfi = Vector3::new(1.0, y, -x) * r.inflow_coeff_n_per_mps;
        let arm = Vector3::new(y, -x, 0.0);
        d_force += dfi;
        d_torque += arm * dfi.transpose();
        let dyaw = Vector3::new(1.0, y, -x) * (r.yaw_sign * r.inflow_yaw_torque_coeff_nm_per_mps);
        d_torque.row_mut(2).add_assign(&dyaw.transpose());
        b_force[j] = r.thrust_per_throttle_n;
        let col = arm * r.thrust_per_throttle_n
            + Vector3::new(0.0, 0.0, r.yaw_sign * r.yaw_torque_per_throttle_nm);
        b_torque.set_column(j, &col);
    }
    let cols = [idx::W, idx::P, idx::Q];
    let d_rates = inertia_inv * d_torque;
    for (c, &col) in cols.iter().enumerate() {
        a[(idx::W, col)] += d_force[c] / m;
        for (k, row) in [idx::P, idx::Q, idx::R].into_iter().enumerate() {
            a[(row, col)] += d_rates[(k, c)];
        }
    }
    let mut b = MatrixB::zeros();
    let b_rates = inertia_inv * b_torque;
    for j in 0..N_ROTORS {
        b[(idx::W, j)] = b_force[j] / m;
        for (k, row) in [idx::P, idx::Q, idx::R].into_iter().enumerate() {
            b[(row, j)] = b_rates[(k, j)];
        }
    }
    // Rotor drag (the H-force -k_d ω (v_x, v_y) at each hub, at the steady hover speed
    // ω_h = ω_max √δ_0), for rotors in the plane of the centre of mass: the translational
    // drag pole (u̇,u) = (v̇,v) = -Σ k_d ω_h / m, and the yaw damping from the hubs' tangential
    // speed, τ_z = -Σ k_d ω_h (x_i² + y_i²) r; the cross terms cancel over a symmetric layout.
    let trim = airframe.hover_trim();
    let mut yaw_damping = Vector3::zeros();
    for (r, d0) in airframe.rotors.iter().zip(trim) {
        let (Some(w_max), k_d) = (r.max_speed_radps, r.rotor_drag_coeff_kg_per_rad) else {
            continue;
        };
        assert_eq!(
            r.position_body_m.z, 0.0,
            "closed form for rotors in the COM plane"
        );
        let w_h = w_max * d0.sqrt();
        a[(idx::U, idx::U)] -= k_d * w_h / m;
        a[(idx::V, idx::V)] -= k_d * w_h / m;
        let (x, y) = (r.position_body_m.x, r.position_body_m.y);
        yaw_damping.z -= k_d * w_h * (x * x + y * y);
    }
    let yaw_rates = inertia_inv * yaw_damping;
    for (k, row) in [idx::P, idx::Q, idx::R].into_iter().enumerate() {
        a[(row, idx::R)] += yaw_rates[k];
    }
    (a, b)
}

fn relative_error<const R: usize, const C: usize>(
    m: &SMatrix<f64, R, C>,
    reference: &SMatrix<f64, R, C>,
) -> f64 {
    (m - reference).amax() / reference.amax()
}

#[test]
fn a_and_b_equal_the_hand_derived_matrices() {
    // The library's A and B are a fourth-order central difference of `full` (step 1e-3);
    // its truncation and rounding errors are ~3e-12 of an entry, so 1e-9 relative is a real
    // check that the Jacobian is the one derived by hand.
    for file in ["quadrotor.urdf", "offset_body.urdf", "gym_x.urdf"] {
        let af = Airframe::from_urdf(model_path(file)).expect("loads");
        let (a, b) = linearize(&af);
        let (ha, hb) = hand_derived(&af);
        let (ea, eb) = (relative_error(&a, &ha), relative_error(&b, &hb));
        println!("{file}: |A - A_hand| / |A_hand| = {ea:.2e}, |B - B_hand| / |B_hand| = {eb:.2e}");
        assert!(
            ea < 1e-9,
            "{file}: A differs from the hand-derived matrix by {ea:e}\nA = {a}\nA_hand = {ha}"
        );
        assert!(
            eb < 1e-9,
            "{file}: B differs from the hand-derived matrix by {eb:e}\nB = {b}\nB_hand = {hb}"
        );
        // Every entry, not just the largest; the structural zeros are exact zeros.
        for (m, h, name) in [
            (a.as_slice(), ha.as_slice(), "A"),
            (b.as_slice(), hb.as_slice(), "B"),
        ] {
            let scale = h.iter().fold(0.0f64, |x, v| x.max(v.abs()));
            for (k, (x, y)) in m.iter().zip(h).enumerate() {
                assert!(
                    (x - y).abs() <= 1e-9 * scale,
                    "{file}: {name} entry {k}: {x} vs {y}"
                );
                if *y == 0.0 {
                    assert_eq!(*x, 0.0, "{file}: {name} entry {k} must be an exact zero");
                }
            }
        }
    }
}

#[test]
fn a_and_b_hold_the_corrected_eq_61_entries() {
    // Model notes, reference airframe: (ṗ,p) = 4 f_w l_y²/I_x, (q̇,q) = 4 f_w l_x²/I_y,
    // (ẇ,w) = 4 f_w/m, (u̇,θ) = g, (v̇,φ) = -g; B rows: ṗ ∓ f l_y/I_x, q̇ ± f l_x/I_y,
    // ṙ s_i τ/I_z, ẇ f/m. The hand-derived matrices hold them to rounding of the parsed
    // decimals (1e-14 relative); the library's numerical Jacobian to its stencil error
    // (~3e-12 relative, so 1e-9).
    let af = reference();
    for (label, (a, b), tol) in [
        ("hand-derived", hand_derived(&af), 1e-14),
        ("linearize", linearize(&af), 1e-9),
    ] {
        let (m, g, f, tau, fw, lx, ly, ix, iy, iz) = (
            1.2, 9.81, 8.0, 0.128, -0.25, 0.16, 0.12, 0.0105, 0.0175, 0.026,
        );
        let check = |what: &str, got: f64, want: f64| {
            assert!(
                (got - want).abs() <= tol * want.abs(),
                "{label} {what}: {got} vs {want}"
            );
        };
        check("A(ṗ,p)", a[(idx::P, idx::P)], 4.0 * fw * ly * ly / ix);
        check("A(q̇,q)", a[(idx::Q, idx::Q)], 4.0 * fw * lx * lx / iy);
        check("A(ẇ,w)", a[(idx::W, idx::W)], 4.0 * fw / m);
        check("A(u̇,θ)", a[(idx::U, idx::PITCH)], g);
        check("A(v̇,φ)", a[(idx::V, idx::ROLL)], -g);
        assert_eq!(a[(idx::R, idx::R)], 0.0, "no yaw damping (τ_wz = 0)");
        let signs_p = [-1.0, -1.0, 1.0, 1.0];
        let signs_q = [1.0, -1.0, -1.0, 1.0];
        let signs_r = [-1.0, 1.0, -1.0, 1.0];
        for j in 0..4 {
            check("B(ṗ)", b[(idx::P, j)], signs_p[j] * f * ly / ix);
            check("B(q̇)", b[(idx::Q, j)], signs_q[j] * f * lx / iy);
            check("B(ṙ)", b[(idx::R, j)], signs_r[j] * tau / iz);
            check("B(ẇ)", b[(idx::W, j)], f / m);
        }
        // Nothing else is non-zero: 9 kinematic ones, g, -g and three damping terms in A; 16 in B.
        let nonzero_a = a.iter().filter(|v| **v != 0.0).count();
        let nonzero_b = b.iter().filter(|v| **v != 0.0).count();
        assert_eq!(
            (nonzero_a, nonzero_b),
            (6 + 2 + 3, 16),
            "A has {nonzero_a}, B {nonzero_b} non-zero entries"
        );
    }
}

/// Closed form of the linear model for a roll pulse of height a (rad/s² of ṗ) from t0 to t1,
/// with damping c = -A(ṗ,p) > 0: p = (a/c)(1 - e^{-c(t-t0)}) during the pulse, then decays;
/// φ = ∫p; v = -g ∫φ; y = ∫v. Each is integrated exactly below.
fn roll_closed_form(t: f64, a: f64, c: f64, g: f64, t0: f64, t1: f64) -> (f64, f64, f64, f64) {
    let e = |s: f64| (-c * s).exp();
    if t <= t0 {
        return (0.0, 0.0, 0.0, 0.0);
    }
    let k = a / c;
    // During the pulse, s = t - t0: p = k(1 - e), φ = k(s - (1-e)/c),
    // v = -g k(s²/2 - s/c + (1-e)/c²), y = -g k(s³/6 - s²/(2c) + s/c² - (1-e)/c³).
    let during = |s: f64| {
        let p = k * (1.0 - e(s));
        let phi = k * (s - (1.0 - e(s)) / c);
        let v = -g * k * (s * s / 2.0 - s / c + (1.0 - e(s)) / (c * c));
        let y =
            -g * k * (s.powi(3) / 6.0 - s * s / (2.0 * c) + s / (c * c) - (1.0 - e(s)) / c.powi(3));
        (p, phi, v, y)
    };
    if t <= t1 {
        return during(t - t0);
    }
    let (p1, phi1, v1, y1) = during(t1 - t0);
    // After the pulse, s = t - t1: p = p1 e, φ = φ1 + p1(1-e)/c,
    // v = v1 - g(φ1 s + p1(s - (1-e)/c)/c), y = y1 + v1 s - g(φ1 s²/2 + p1(s²/2 - s/c + (1-e)/c²)/c).
    let s = t - t1;
    let p = p1 * e(s);
    let phi = phi1 + p1 * (1.0 - e(s)) / c;
    let v = v1 - g * (phi1 * s + p1 * (s - (1.0 - e(s)) / c) / c);
    let y = y1 + v1 * s
        - g * (phi1 * s * s / 2.0 + p1 * (s * s / 2.0 - s / c + (1.0 - e(s)) / (c * c)) / c);
    (p, phi, v, y)
}

#[test]
fn linear_pulse_response_equals_its_closed_form() {
    // RK4 with the pulse switching on step boundaries: global error O(dt⁴) ~ (c·dt)⁴ relative to
    // the response, 1e-12 here; the polynomial growth of y over 15 s keeps that below 1e-9 of
    // each quantity's peak.
    let af = reference();
    let (amp, t0, t1) = (0.02, 5.0, 5.1);
    let pulses = [Pulse {
        channel: Channel::Roll,
        start_s: t0,
        duration_s: t1 - t0,
        amplitude: amp,
    }];
    let o = RunOptions::default().with(|o| {
        o.dt_s = 0.001;
        o.duration_s = 20.0;
        o.sample_s = 0.01;
    });
    let traj = fly(&af, ModelKind::Linear, &pulses, &o);
    let (a_mat, _) = linearize(&af);
    let c = -a_mat[(idx::P, idx::P)];
    let accel = 8.0 * 0.12 * amp / 0.0105; // ṗ = f_tδ l_y δ_r / I_x
    let mut worst = [0.0f64; 4];
    let mut peaks = [0.0f64; 4];
    for s in &traj.samples {
        let (p, phi, v, y) = roll_closed_form(s.t_s, accel, c, 9.81, t0, t1);
        let got = [
            s.state.rates_body_radps.x,
            s.state.attitude.roll_rad,
            s.state.velocity_body_mps.y,
            s.state.position_earth_m.y,
        ];
        for (k, want) in [p, phi, v, y].into_iter().enumerate() {
            worst[k] = worst[k].max((got[k] - want).abs());
            peaks[k] = peaks[k].max(want.abs());
        }
    }
    println!(
        "closed form vs linear model: p {:.2e}, φ {:.2e}, v {:.2e}, y {:.2e} (peaks {peaks:?})",
        worst[0], worst[1], worst[2], worst[3]
    );
    for (k, name) in ["p", "φ", "v", "y"].iter().enumerate() {
        assert!(
            worst[k] < 1e-9 * peaks[k],
            "{name}: {} from the closed form (peak {})",
            worst[k],
            peaks[k]
        );
    }
}
