//! gym-pybullet-drones' physics modes (issue 21): each pyb mode's rotors and extra forces
//! equal gym-pybullet-drones' formulas (`BaseAviary._physics`, `_drag`, `_groundEffect`, and
//! Bullet's default damping), written out here from their sources, on the same state and
//! action.

use crate::common::*;
use nalgebra::{Matrix3, Rotation3, Vector3};
use quadsim::forces::{Actuators, BodyWrench, ForceContext, Forces, GymGroundEffect};
use quadsim::tasks::{HoverConfig, HoverTask, Physics, GYM_GRAVITY_MPS2};

/// gym-pybullet-drones' figures of cf2x (its `<properties>`), and its derived ones.
struct Gpd {
    kf: f64,
    km: f64,
    hover_rpm: f64,
    drag: Vector3<f64>,
    gnd_eff_coeff: f64,
    prop_radius: f64,
    gnd_eff_h_clip: f64,
}

fn gpd() -> Gpd {
    let (m, kf, t2w, g): (f64, f64, f64, f64) = (0.027, 3.16e-10, 2.25, 9.8);
    let max_rpm = (t2w * m * g / (4.0 * kf)).sqrt();
    let max_thrust = 4.0 * kf * max_rpm * max_rpm;
    let (gnd, r) = (11.36859, 2.31348e-2);
    Gpd {
        kf,
        km: 7.94e-12,
        hover_rpm: (m * g / (4.0 * kf)).sqrt(),
        drag: Vector3::new(9.1785e-7, 9.1785e-7, 10.311e-7),
        gnd_eff_coeff: gnd,
        prop_radius: r,
        gnd_eff_h_clip: 0.25 * r * (15.0 * max_rpm * max_rpm * kf * gnd / max_thrust).sqrt(),
    }
}

/// The wrench of `forces` on a vehicle at `position`, turned by `r`, moving at `v_body`, with
/// `throttles`.
fn wrench(
    forces: &Forces,
    position: &Vector3<f64>,
    r: &Matrix3<f64>,
    v_body: &Vector3<f64>,
    throttles: [f64; 4],
) -> BodyWrench {
    let actuators = Actuators::steady(throttles);
    let rates = Vector3::new(0.3, -0.2, 0.1);
    forces.wrench(&ForceContext {
        t_s: 0.0,
        position_earth_m: position,
        r_earth_body: r,
        air_velocity_body_mps: v_body,
        rates_body_radps: &rates,
        actuators: &actuators,
    })
}

#[test]
fn each_pyb_mode_adds_gym_pybullet_drones_own_forces() {
    // One state and one HoverAviary `rpm` action: rpm_i = hover_rpm (1 + 0.05 a_i), and the
    // throttle quadsim's task sends for it. Thrust, reaction torque, drag and ground effect
    // must equal gym-pybullet-drones' expressions to 1e-12 of their size: the same
    // arithmetic in another order, so only rounding (~1e-16) separates them.
    let g = gpd();
    let cf2x = cf2x();
    let action = [0.3, -0.7, 0.55, -0.1];
    let rpm: Vec<f64> = action
        .iter()
        .map(|a| g.hover_rpm * (1.0 + 0.05 * a))
        .collect();
    let position = Vector3::new(0.1, -0.2, 0.03);
    let r = *Rotation3::from_euler_angles(0.2, -0.1, 0.7).matrix();
    let v_body = Vector3::new(0.4, -0.3, 0.2);
    let close = |a: &Vector3<f64>, b: &Vector3<f64>, what: &str| {
        let err = (a - b).norm();
        assert!(err <= 1e-12 * b.norm(), "{what}: {a} against {b} ({err:e})");
    };
    let mut pyb: Option<BodyWrench> = None;
    for physics in [
        Physics::Pyb,
        Physics::PybDrag,
        Physics::PybGnd,
        Physics::PybGndDragDw,
    ] {
        let (af, options) = physics.apply(&cf2x).expect("cf2x has gym properties");
        assert_eq!(af.gravity_mps2, GYM_GRAVITY_MPS2);
        let trim = af.hover_trim();
        let throttles: [f64; 4] =
            std::array::from_fn(|i| trim[i] * (1.0 + 0.05 * action[i]).powi(2));
        let w = wrench(
            &Forces::new(&af, options),
            &position,
            &r,
            &v_body,
            throttles,
        );
        // _physics: kf rpm² up each prop link, z torque from km rpm² with the spin signs
        // (-1, +1, -1, +1), about the centre of mass.
        let mut thrust_torque = Vector3::zeros();
        let mut expected = BodyWrench::zero();
        for (i, rotor) in af.rotors.iter().enumerate() {
            let f = Vector3::new(0.0, 0.0, g.kf * rpm[i] * rpm[i]);
            expected.add_force_at(&f, &rotor.position_body_m);
            thrust_torque.z += [-1.0, 1.0, -1.0, 1.0][i] * g.km * rpm[i] * rpm[i];
        }
        expected.torque_body_nm += thrust_torque;
        // PyBullet's default damping of the base (btMultiBody, 0.04 linear and angular):
        // -m v (k + k|v|) and -I ω (k + k|ω|), body axes.
        let rates = Vector3::new(0.3, -0.2, 0.1);
        let k = 0.04;
        expected.force_body_n -= v_body * (af.mass_kg * (k + k * v_body.norm()));
        expected.torque_body_nm -=
            af.inertia_diagonal_kgm2().component_mul(&rates) * (k + k * rates.norm());
        if matches!(physics, Physics::PybDrag | Physics::PybGndDragDw) {
            // _drag: base_rot.T @ (-DRAG_COEFF * sum(2π rpm / 60) * vel), vel in the world.
            let sum: f64 = rpm
                .iter()
                .map(|x| 2.0 * std::f64::consts::PI * x / 60.0)
                .sum();
            let vel = r * v_body;
            expected.force_body_n += r.transpose() * (-g.drag * sum).component_mul(&vel);
        }
        if matches!(physics, Physics::PybGnd | Physics::PybGndDragDw) {
            // _groundEffect: per prop, rpm² kf gnd_eff_coeff (R / 4h)², h the prop's world
            // height clipped at GND_EFF_H_CLIP, up the prop link (|roll|, |pitch| < π/2).
            for (i, rotor) in af.rotors.iter().enumerate() {
                let h = (position + r * rotor.position_body_m)
                    .z
                    .max(g.gnd_eff_h_clip);
                let k = g.prop_radius / (4.0 * h);
                let f = Vector3::new(0.0, 0.0, rpm[i] * rpm[i] * g.kf * g.gnd_eff_coeff * k * k);
                expected.add_force_at(&f, &rotor.position_body_m);
            }
        }
        close(
            &w.force_body_n,
            &expected.force_body_n,
            &format!("{physics}: force"),
        );
        close(
            &w.torque_body_nm,
            &expected.torque_body_nm,
            &format!("{physics}: torque"),
        );
        // Each extra force is really there: the modes differ from pyb by more than rounding.
        match &pyb {
            Some(p) => assert!(
                (w.force_body_n - p.force_body_n).norm() > 1e-9,
                "{physics} adds nothing"
            ),
            None => pyb = Some(w),
        }
    }
    // The clip is gym-pybullet-drones' (3.8 cm for cf2x), and the state above tests both
    // sides of it: tilted at 3 cm, some hubs are below it (the clipped height is the one
    // compared) and some above.
    let (af, _) = Physics::PybGnd.apply(&cf2x).expect("cf2x");
    let props = af.gym.expect("gym properties");
    let clip = GymGroundEffect::new(&af, &props).clip_height_m();
    assert!(
        (clip - g.gnd_eff_h_clip).abs() <= 1e-15 * clip,
        "{clip} against {}",
        g.gnd_eff_h_clip
    );
    let heights: Vec<f64> = af
        .rotors
        .iter()
        .map(|rotor| (position + r * rotor.position_body_m).z)
        .collect();
    assert!(
        heights.iter().any(|h| *h < clip) && heights.iter().any(|h| *h > clip),
        "hub heights {heights:?} against the clip {clip}"
    );
}

#[test]
fn the_pyb_modes_need_gym_properties_and_quadsim_keeps_the_airframe() {
    // The reference airframe has no <properties>: a pyb mode is refused by name, and by
    // default it flies "quadsim". cf2x defaults to "pyb", as HoverAviary, at g = 9.8.
    let r = reference();
    let err = Physics::Pyb.apply(&r).expect_err("no gym properties");
    assert!(err.contains("use physics 'quadsim'"), "{err}");
    assert_eq!(Physics::default_for(&r), Physics::Quadsim);
    assert_eq!(Physics::default_for(&cf2x()), Physics::Pyb);
    let (same, _) = Physics::Quadsim.apply(&cf2x()).expect("quadsim");
    assert_eq!(same, cf2x());
    let mut config = HoverConfig::new(quadsim::models::ModelKind::Full, r);
    config.physics = Some(Physics::PybDrag);
    let err = HoverTask::new(&config).err().expect("refused");
    assert!(err.to_string().starts_with("physics: "), "{err}");
    assert!("pyb_gnd_drag_dw".parse::<Physics>().is_ok());
    assert!("pyb_dyn"
        .parse::<Physics>()
        .expect_err("unknown")
        .contains("known: pyb, pyb_drag"));
}
