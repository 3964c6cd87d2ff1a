//! Errata found by quadsim beyond the model notes, each proved against the physics.
//!
//! Eq 29 prints the induced yaw torque as `τ_wz = Σ τ_zw (w + p y_i - q x_i) = 0`. Without the
//! rotor's own sign that sum is `4 τ_zw w`, not 0: a climbing vehicle would start to spin. Each
//! rotor's reaction torque acts with the sign `s_i` of eq 35, so the sum is
//! `Σ s_i τ_zw (w + p y_i - q x_i)`, which vanishes for the paper's layout because
//! `Σ s_i = Σ s_i x_i = Σ s_i y_i = 0`. quadsim carries `τ_zw` per rotor with that sign.

use crate::common::*;
use nalgebra::Vector3;
use quadsim::forces::{hub_inflow_mps, rotor_wrench};
use quadsim::frames::idx;
use quadsim::input::{Channel, Pulse};
use quadsim::models::linearize;
use quadsim::models::ModelKind;

/// The reference airframe with a non-zero inflow yaw-torque coefficient τ_zw.
fn with_tau_zw(tau_zw: f64) -> quadsim::airframe::Airframe {
    let mut af = reference();
    for r in af.rotors.iter_mut() {
        r.inflow_yaw_torque_coeff_nm_per_mps = tau_zw;
    }
    af.validate().expect("still valid");
    af
}

#[test]
fn eq29_induced_yaw_torque_cancels_only_with_the_rotor_signs() {
    let tau_zw = 0.01;
    let af = with_tau_zw(tau_zw);
    let v = Vector3::new(0.0, 0.0, 1.0);
    let w = Vector3::new(0.3, -0.2, 0.0);
    let inflow = hub_inflow_mps(&af.rotors, &v, &w);
    let printed: f64 = inflow.iter().map(|i| tau_zw * i).sum();
    let signed: f64 = af
        .rotors
        .iter()
        .zip(inflow)
        .map(|(r, i)| r.yaw_sign * tau_zw * i)
        .sum();
    // quadsim's induced yaw torque: the wrench at trim with this motion minus at rest (a rotor at
    // throttle 0 is stopped and has no inflow term, so the comparison is made at trim).
    let trim = af.hover_trim();
    let model = rotor_wrench(&af.rotors, &trim, &v, &w).torque_body_nm.z
        - rotor_wrench(&af.rotors, &trim, &Vector3::zeros(), &Vector3::zeros())
            .torque_body_nm
            .z;
    println!("eq 29 at w = 1 m/s: printed sum {printed:.3e} N·m, with s_i {signed:.3e} N·m, quadsim {model:.3e} N·m");
    // The printed form gives 4 τ_zw w exactly (Σ y_i = Σ x_i = 0); the signed one 0 to rounding.
    assert!(
        (printed - 4.0 * tau_zw).abs() < 1e-15,
        "printed sum {printed}"
    );
    assert!(
        signed.abs() < 1e-15 && model.abs() < 1e-12,
        "signed {signed}, model {model}"
    );
    // So the linearisation has no yaw row in w, p or q, and a heave pulse leaves r = 0 exactly.
    let (a, _) = linearize(&af);
    for col in [idx::W, idx::P, idx::Q] {
        assert_eq!(a[(idx::R, col)], 0.0, "A(ṙ, {col}) = {}", a[(idx::R, col)]);
    }
    let heave = [Pulse {
        channel: Channel::Heave,
        start_s: 1.0,
        duration_s: 0.1,
        amplitude: 0.04,
    }];
    for kind in ModelKind::ALL {
        let t = fly(&af, kind, &heave, &paper_options(0.001));
        let r_peak = peak(&t, |s| s.rates_body_radps.z);
        let w_peak = peak(&t, |s| s.velocity_body_mps.z);
        // The printed form would give ṙ = 4 τ_zw w / I_z, r ≈ 1e-2 rad/s here; rounding is ~1e-15.
        assert!(
            w_peak > 0.01 && r_peak < 1e-12,
            "{kind}: w up to {w_peak} m/s spins r up to {r_peak} rad/s"
        );
    }
}

#[test]
fn eq29_signed_torque_still_acts_on_an_asymmetric_layout() {
    // The sign matters, not only the cancellation: move rotor 2 forward by 5 cm and
    // Σ s_i x_i = 0.05 m, so a pitch rate q makes an induced yaw torque -q τ_zw Σ s_i x_i. The
    // full model's Jacobian (central differences, truncation ~1e-10 relative) and the linear
    // model's A both show it, to 1e-6.
    let tau_zw = 0.02;
    let mut af = with_tau_zw(tau_zw);
    af.rotors[1].position_body_m.x += 0.05;
    let sum_sx: f64 = af
        .rotors
        .iter()
        .map(|r| r.yaw_sign * r.position_body_m.x)
        .sum();
    let expected = -tau_zw * sum_sx;
    let trim = af.hover_trim();
    let got = rotor_wrench(
        &af.rotors,
        &trim,
        &Vector3::zeros(),
        &Vector3::new(0.0, 1.0, 0.0),
    )
    .torque_body_nm
    .z - rotor_wrench(&af.rotors, &trim, &Vector3::zeros(), &Vector3::zeros())
        .torque_body_nm
        .z;
    let model = quadsim::models::FullModel::new(&af);
    let x0 = paper_start().to_vector();
    let u0 = af.hover_trim();
    let h = 1e-5;
    let (mut xp, mut xm) = (x0, x0);
    xp[idx::Q] += h;
    xm[idx::Q] -= h;
    let numeric = (model.derivative_euler(0.0, &xp, &u0) - model.derivative_euler(0.0, &xm, &u0))
        [idx::R]
        / (2.0 * h);
    let (a, _) = linearize(&af);
    let linear = a[(idx::R, idx::Q)];
    println!("asymmetric layout: induced yaw torque per unit q {got:.6e} N·m (expected {expected:.6e}); ∂ṙ/∂q numeric {numeric:.6e}, A {linear:.6e}");
    assert!(
        (got - expected).abs() < 1e-12 && expected.abs() > 1e-4,
        "{got} vs {expected}"
    );
    assert!(
        (linear - numeric).abs() < 1e-6 * linear.abs(),
        "A(ṙ,q) {linear} vs Jacobian {numeric}"
    );
}

#[test]
fn eq26_inflow_uses_p_y_minus_q_x() {
    // A roll rate p lifts the left side (y > 0): hubs move up by p y_i. A pitch rate q lowers the
    // nose: hubs move up by -q x_i. The printed `w + p x_i - q y_i` would swap the arms.
    let af = reference();
    let roll = hub_inflow_mps(&af.rotors, &Vector3::zeros(), &Vector3::new(1.0, 0.0, 0.0));
    let pitch = hub_inflow_mps(&af.rotors, &Vector3::zeros(), &Vector3::new(0.0, 1.0, 0.0));
    for (i, r) in af.rotors.iter().enumerate() {
        assert_eq!(roll[i], r.position_body_m.y, "rotor {} under p", i + 1);
        assert_eq!(pitch[i], -r.position_body_m.x, "rotor {} under q", i + 1);
    }
}
