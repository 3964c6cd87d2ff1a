//! A torque-free asymmetric body (I_x < I_y < I_z, zero throttle, no inflow term: only gravity,
//! which acts at the centre of mass and exerts no torque). Rotational energy ½ωᵀIω and the
//! earth-frame angular momentum R I ω are conserved, and a spin about the intermediate axis is
//! unstable: it flips (the Dzhanibekov effect). Checked on full (RK4) and rapier.

use crate::common::*;
use nalgebra::{Matrix3, Vector3};
use quadsim::airframe::Airframe;
use quadsim::frames::State;
use quadsim::models::{build, ModelKind, ModelOptions, RapierOptions};

struct Tumble {
    energy_drift: f64,
    momentum_drift: f64,
    min_wy: f64,
    first_flip_s: Option<f64>,
}

fn tumble(kind: ModelKind, dt: f64) -> Tumble {
    tumble_with(kind, dt, RapierOptions::default())
}

fn tumble_with(kind: ModelKind, dt: f64, rapier: RapierOptions) -> Tumble {
    let af = Airframe::from_urdf(model_path("tumbling_body.urdf")).expect("loads");
    let inertia: Matrix3<f64> = af.inertia_body_kgm2;
    let w0 = Vector3::new(0.01, 2.0, 0.01);
    let start = State {
        rates_body_radps: w0,
        ..paper_start()
    };
    let mut model = build(
        kind,
        &af,
        &start,
        &ModelOptions::default().with(|o| o.rapier = rapier),
    );
    let energy = |w: &Vector3<f64>| 0.5 * w.dot(&(inertia * w));
    let momentum = |s: &State| s.attitude.q_earth_body() * (inertia * s.rates_body_radps);
    let (e0, l0) = (energy(&w0), momentum(&start));
    let mut out = Tumble {
        energy_drift: 0.0,
        momentum_drift: 0.0,
        min_wy: f64::INFINITY,
        first_flip_s: None,
    };
    let steps = (20.0 / dt).round() as usize;
    for k in 1..=steps {
        model.step((k - 1) as f64 * dt, &[0.0; 4], dt);
        let s = model.state();
        let w = s.rates_body_radps;
        out.energy_drift = out.energy_drift.max((energy(&w) - e0).abs() / e0);
        out.momentum_drift = out
            .momentum_drift
            .max((momentum(&s) - l0).norm() / l0.norm());
        out.min_wy = out.min_wy.min(w.y);
        if out.first_flip_s.is_none() && w.y < 0.0 {
            out.first_flip_s = Some(k as f64 * dt);
        }
    }
    out
}

/// Growth rate of a small perturbation of a spin ω about the intermediate axis:
/// λ = ω sqrt((I_y - I_x)(I_z - I_y) / (I_x I_z)); starting ε = 0.005 off the axis, the first flip
/// comes after about ln(ω/ε)/λ, i.e. within a few seconds and well inside 20 s.
fn flip_rate() -> f64 {
    2.0 * ((0.02f64 - 0.01) * (0.03 - 0.02) / (0.01 * 0.03)).sqrt()
}

#[test]
fn full_model_conserves_energy_and_momentum_and_flips() {
    let t = tumble(ModelKind::Full, 0.001);
    println!(
        "full: energy drift {:.2e}, momentum drift {:.2e}, min ω_y {:.4} rad/s, first flip at {:?} s (λ = {:.3} 1/s)",
        t.energy_drift, t.momentum_drift, t.min_wy, t.first_flip_s, flip_rate()
    );
    // RK4: local error C (ω dt)⁵ with ω dt = 2e-3, i.e. ~3e-14 C per step (measured drift after
    // 2e4 steps: ~1e-13). We allow 1e-10: a second-order method (~(ω dt)² = 4e-6) cannot pass.
    assert!(
        t.energy_drift < 1e-10,
        "energy drifted {:e}",
        t.energy_drift
    );
    assert!(
        t.momentum_drift < 1e-10,
        "angular momentum drifted {:e}",
        t.momentum_drift
    );
    // The flip reverses ω_y almost completely (energy conservation bounds it by -2.0).
    assert!(t.min_wy < -1.9, "ω_y only reached {}", t.min_wy);
    let flip = t.first_flip_s.expect("flips");
    assert!(
        flip > 1.0 / flip_rate() && flip < 10.0 / flip_rate(),
        "first flip at {flip} s"
    );
}

#[test]
fn rapier_conserves_energy_and_momentum_within_its_first_order_error_and_flips() {
    let t1 = tumble(ModelKind::Rapier, 0.001);
    let t2 = tumble(ModelKind::Rapier, 0.0005);
    println!(
        "rapier 1 ms: energy drift {:.2e}, momentum drift {:.2e}, min ω_y {:.4}, first flip {:?} s; \
         0.5 ms: energy {:.2e}, momentum {:.2e}",
        t1.energy_drift, t1.momentum_drift, t1.min_wy, t1.first_flip_s, t2.energy_drift, t2.momentum_drift
    );
    // rapier's documented error: its explicit gyroscopic step rescales the body momentum to keep
    // |I ω| (rapier's `gyroscopic_corrected_angvel`), so the momentum direction carries a
    // first-order error of about half a substep's rotation, dt·|ω|/(2·4 substeps) = 2.5e-4 at
    // 1 ms; we allow twice that. Energy moves only through that direction error shifting
    // momentum between axes: measured 8e-8; we allow 3e-7, which an integrator without the cap
    // (error ~dt·|ω| = 2e-3) would not meet. Both are first order: they halve with dt (0.35..0.65).
    let substeps = quadsim::models::RapierOptions::default().substeps as f64;
    let bound = 0.001 * 2.0 / substeps;
    assert!(
        t1.momentum_drift < bound,
        "momentum drifted {:e} at 1 ms (bound {bound:e})",
        t1.momentum_drift
    );
    assert!(
        t1.energy_drift < 3e-7,
        "energy drifted {:e} at 1 ms",
        t1.energy_drift
    );
    for (what, a, b) in [
        ("energy", t1.energy_drift, t2.energy_drift),
        ("momentum", t1.momentum_drift, t2.momentum_drift),
    ] {
        assert!(
            (0.35..0.65).contains(&(b / a)),
            "{what}: drift ratio {} when dt halves",
            b / a
        );
    }
    assert!(t1.min_wy < -1.9, "ω_y only reached {}", t1.min_wy);
    let flip = t1.first_flip_s.expect("flips");
    let full_flip = tumble(ModelKind::Full, 0.001)
        .first_flip_s
        .expect("full flips");
    // Same flip time as the exact model to within rapier's first-order phase error (5%).
    assert!(
        (flip - full_flip).abs() < 0.05 * full_flip,
        "rapier flips at {flip} s, full at {full_flip} s"
    );
}

#[test]
fn without_the_gyroscopic_term_rapier_does_not_flip() {
    // The control for the flip checks above: with rapier's gyroscopic term off, nothing turns ω
    // in the body frame, so ω_y stays at its initial 2 rad/s (to rounding, 1e-12) and there is no
    // flip. The flip seen with the term on is the rigid-body dynamics, not a numerical artefact.
    let off = RapierOptions::default().with(|o| o.gyroscopic = false);
    let t = tumble_with(ModelKind::Rapier, 0.001, off);
    println!(
        "rapier without gyroscopic term: min ω_y {:.6} rad/s, first flip {:?}",
        t.min_wy, t.first_flip_s
    );
    assert!(
        t.first_flip_s.is_none(),
        "flipped at {:?} s",
        t.first_flip_s
    );
    assert!((t.min_wy - 2.0).abs() < 1e-12, "ω_y moved to {}", t.min_wy);
}
