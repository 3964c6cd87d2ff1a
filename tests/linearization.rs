//! The linear model: its `A` and `B` are the Jacobian of the exact model at hover, they hold the
//! corrected entries of eq 61, and its pulse response equals the closed-form solution.

mod common;

use common::*;
use nalgebra::SMatrix;
use quadsim::airframe;
use quadsim::frames::{idx, State};
use quadsim::models::full::FullModel;
use quadsim::models::linear::{hover_jacobians, MatrixA, MatrixB};
use quadsim::models::ModelKind;
use quadsim::{Channel, Pulse, RunOptions};

/// Central differences of the exact Euler-form equations at hover. The truncation error is
/// O(h²) times the third derivative; with h = 1e-5 and derivatives of order 10 that is ~1e-9 of
/// an entry, and rounding adds ε·|f|/h ≈ 1e-10: so 1e-6 relative is a real check.
fn numerical_jacobians(af: &quadsim::Airframe) -> (MatrixA, MatrixB) {
    let model = FullModel::new(af);
    let x0 = State::at_rest(nalgebra::Vector3::new(0.0, 0.0, 10.0)).to_vector();
    let u0 = af.hover_trim();
    let h = 1e-5;
    let mut a = MatrixA::zeros();
    for j in 0..12 {
        let (mut xp, mut xm) = (x0, x0);
        xp[j] += h;
        xm[j] -= h;
        let col = (model.derivative_euler(&xp, &u0) - model.derivative_euler(&xm, &u0)) / (2.0 * h);
        a.set_column(j, &col);
    }
    let mut b = MatrixB::zeros();
    for j in 0..4 {
        let (mut up, mut um) = (u0, u0);
        up[j] += h;
        um[j] -= h;
        let col = (model.derivative_euler(&x0, &up) - model.derivative_euler(&x0, &um)) / (2.0 * h);
        b.set_column(j, &col);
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
fn a_and_b_equal_the_numerical_jacobian_of_the_full_model() {
    for file in ["quadrotor.urdf", "offset_body.urdf", "gym_x.urdf"] {
        let af = airframe::urdf::load(&model_path(file)).expect("loads");
        let (a, b) = hover_jacobians(&af);
        let (na, nb) = numerical_jacobians(&af);
        let (ea, eb) = (relative_error(&a, &na), relative_error(&b, &nb));
        println!("{file}: |A - J_x| / |J_x| = {ea:.2e}, |B - J_u| / |J_u| = {eb:.2e}");
        assert!(
            ea < 1e-6,
            "{file}: A differs from the Jacobian by {ea:e}\nA = {a}\nJ = {na}"
        );
        assert!(
            eb < 1e-6,
            "{file}: B differs from the Jacobian by {eb:e}\nB = {b}\nJ = {nb}"
        );
        // Every entry, not just the largest: zeros must be zeros too (to the difference noise).
        for (k, (x, y)) in a.iter().zip(na.iter()).enumerate() {
            assert!(
                (x - y).abs() <= 1e-6 * y.abs().max(1e-3),
                "{file}: A entry {k}: {x} vs {y}"
            );
        }
    }
}

#[test]
fn a_and_b_hold_the_corrected_eq_61_entries() {
    // Model notes, reference airframe: (ṗ,p) = 4 f_w l_y²/I_x, (q̇,q) = 4 f_w l_x²/I_y,
    // (ẇ,w) = 4 f_w/m, (u̇,θ) = g, (v̇,φ) = -g; B rows: ṗ ∓ f l_y/I_x, q̇ ± f l_x/I_y,
    // ṙ s_i τ/I_z, ẇ f/m. Parsed decimals: exact to rounding, 1e-14 relative.
    let af = reference();
    let (a, b) = hover_jacobians(&af);
    let (m, g, f, tau, fw, lx, ly, ix, iy, iz) = (
        1.2, 9.81, 8.0, 0.128, -0.25, 0.16, 0.12, 0.0105, 0.0175, 0.026,
    );
    let check = |what: &str, got: f64, want: f64| {
        assert!(
            (got - want).abs() <= 1e-14 * want.abs(),
            "{what}: {got} vs {want}"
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
    let o = RunOptions {
        dt_s: 0.001,
        duration_s: 20.0,
        sample_s: 0.01,
    };
    let traj = fly(&af, ModelKind::Linear, &pulses, &o);
    let (a_mat, _) = hover_jacobians(&af);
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
