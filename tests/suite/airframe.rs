//! Airframes from URDF: the reference airframe loads with the exact values of the model notes,
//! fixed-joint links merge by the parallel-axis theorem, the gym-pybullet-drones dialect maps
//! as the notes say, and the rapier body carries the airframe's mass properties.

use crate::common::*;
use nalgebra::{Matrix3, Vector3};
use quadsim::airframe::{Airframe, Shape};
use quadsim::models::{RapierModel, RapierOptions};

/// Parsed decimals are exact to the last bit of the printed value: 1e-15 relative is rounding.
const EXACT: f64 = 1e-15;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn reference_airframe_has_the_model_notes_values() {
    let af = reference();
    assert_eq!(af.mass_kg, 1.2, "mass {}", af.mass_kg);
    assert_eq!(
        af.com_base_m,
        Vector3::zeros(),
        "centre of mass {:?}",
        af.com_base_m
    );
    let expected_i = Matrix3::from_diagonal(&Vector3::new(0.0105, 0.0175, 0.026));
    assert_eq!(
        af.inertia_body_kgm2, expected_i,
        "inertia {:?}",
        af.inertia_body_kgm2
    );
    // Rotor table of the notes: positions (x_i, y_i) and yaw signs s_i.
    let (lx, ly) = (0.16, 0.12);
    let table = [
        (-lx, -ly, -1.0),
        (lx, -ly, 1.0),
        (lx, ly, -1.0),
        (-lx, ly, 1.0),
    ];
    for (r, (x, y, s)) in af.rotors.iter().zip(table) {
        assert_eq!(
            r.position_body_m,
            Vector3::new(x, y, 0.0),
            "{} at {:?}",
            r.link,
            r.position_body_m
        );
        assert_eq!(r.yaw_sign, s, "{} yaw sign {}", r.link, r.yaw_sign);
        assert_eq!(r.thrust_per_throttle_n, 8.0);
        assert_eq!(r.yaw_torque_per_throttle_nm, 0.128);
        assert_eq!(r.inflow_coeff_n_per_mps, -0.25);
    }
    assert_eq!(af.gravity_mps2, 9.81);
    // Hover trim δ_0 = m g / (4 f_tδ) on every rotor.
    let d0 = 1.2 * 9.81 / (4.0 * 8.0);
    for d in af.hover_trim() {
        assert!(close(d, d0, 1e-14), "trim {d} vs {d0}");
    }
    // Eq 62's M as printed.
    let m = af.maneuver_matrix();
    let printed = [
        [-1.0, -1.0, 1.0, 1.0],
        [1.0, -1.0, -1.0, 1.0],
        [-1.0, 1.0, -1.0, 1.0],
        [1.0, 1.0, 1.0, 1.0],
    ];
    for (i, row) in printed.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            assert_eq!(m[(i, j)], *v, "M[{i}][{j}] = {}", m[(i, j)]);
        }
    }
    // Collision: body box and four feet.
    assert_eq!(af.collision.len(), 5, "{:?}", af.collision);
    assert_eq!(
        af.collision[0].shape,
        Shape::Box {
            size_m: Vector3::new(0.24, 0.18, 0.05)
        }
    );
    let mut feet: Vec<_> = af.collision[1..]
        .iter()
        .map(|c| {
            assert_eq!(c.shape, Shape::Sphere { radius_m: 0.01 });
            let t = c.pose_base.translation.vector;
            (t.x, t.y, t.z)
        })
        .collect();
    feet.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    assert_eq!(
        feet,
        vec![
            (-0.1, -0.08, -0.1),
            (-0.1, 0.08, -0.1),
            (0.1, -0.08, -0.1),
            (0.1, 0.08, -0.1)
        ]
    );
}

#[test]
fn fixed_links_merge_by_the_parallel_axis_theorem() {
    // Base: m1 = 1 at the origin, diag(0.01, 0.02, 0.025). Payload: m2 = 0.5 at s = (0.1, 0, -0.05),
    // diag(0.001, 0.002, 0.003) turned 90° in yaw, i.e. diag(0.002, 0.001, 0.003) in base axes.
    // Two-body parallel-axis theorem: I = I1 + I2 + μ (|s|² E - s sᵀ), μ = m1 m2 / (m1 + m2).
    let af = Airframe::from_urdf(model_path("offset_body.urdf")).expect("offset_body loads");
    let s = Vector3::new(0.1, 0.0, -0.05);
    let mu = 1.0 * 0.5 / 1.5;
    let expected = Matrix3::from_diagonal(&Vector3::new(0.012, 0.021, 0.028))
        + (Matrix3::identity() * s.norm_squared() - s * s.transpose()) * mu;
    assert!(close(af.mass_kg, 1.5, EXACT), "mass {}", af.mass_kg);
    let com = s * (0.5 / 1.5);
    assert!(
        (af.com_base_m - com).amax() < 1e-16,
        "com {:?} vs {:?}",
        af.com_base_m,
        com
    );
    // Rotated inertia carries cos(π/2) ≈ 6e-17 rounding: 1e-12 of the largest entry.
    let err = (af.inertia_body_kgm2 - expected).amax();
    assert!(
        err < 1e-12 * expected.amax(),
        "inertia {:?} vs {:?} (err {err:e})",
        af.inertia_body_kgm2,
        expected
    );
    assert!(
        af.inertia_body_kgm2[(0, 2)] > 1e-3,
        "product of inertia I_xz = {}",
        af.inertia_body_kgm2[(0, 2)]
    );
    // Rotor positions are relative to the centre of mass.
    let r1 = af.rotors[0].position_body_m;
    assert!(
        (r1 - (Vector3::new(-0.15, -0.15, 0.02) - com)).amax() < 1e-16,
        "rotor 1 at {r1:?}"
    );
    // Capsule collision on the payload, placed by the joint.
    let capsule = af
        .collision
        .iter()
        .find(|c| matches!(c.shape, Shape::Capsule { .. }))
        .expect("capsule");
    assert!((capsule.pose_base.translation.vector - s).amax() < 1e-16);
}

#[test]
fn gym_pybullet_drones_dialect_maps_as_the_notes_say() {
    let af = Airframe::from_urdf(model_path("gym_x.urdf")).expect("gym_x loads");
    let (m, g, kf, km, t2w, dz): (f64, f64, f64, f64, f64, f64) =
        (0.5, 9.81, 2.0e-9, 4.0e-11, 2.0, 2.0e-6);
    // Full throttle = max thrust: kf * max_rpm², max_rpm² = t2w m g / (4 kf).
    let f = kf * (t2w * m * g / (4.0 * kf));
    let hover_rpm = (m * g / (4.0 * kf)).sqrt();
    let fw = -dz * 2.0 * std::f64::consts::PI * hover_rpm / 60.0;
    let signs = [-1.0, 1.0, -1.0, 1.0];
    let xy = [(0.07, -0.07), (-0.07, -0.07), (-0.07, 0.07), (0.07, 0.07)];
    for (i, r) in af.rotors.iter().enumerate() {
        assert_eq!(r.link, format!("prop{i}_link"));
        assert!(
            close(r.thrust_per_throttle_n, f, 1e-14),
            "f_tδ {} vs {f}",
            r.thrust_per_throttle_n
        );
        assert!(
            close(r.yaw_torque_per_throttle_nm, km / kf * f, 1e-14),
            "τ_zδ {}",
            r.yaw_torque_per_throttle_nm
        );
        assert!(
            close(r.inflow_coeff_n_per_mps, fw, 1e-14),
            "f_w {} vs {fw}",
            r.inflow_coeff_n_per_mps
        );
        assert_eq!(r.yaw_sign, signs[i], "prop{i} sign");
        assert_eq!(
            r.position_body_m,
            Vector3::new(xy[i].0, xy[i].1, 0.0),
            "prop{i} at {:?}",
            r.position_body_m
        );
    }
    // Hover trim is 1 / thrust2weight of full throttle.
    for d in af.hover_trim() {
        assert!(close(d, 1.0 / t2w, 1e-12), "trim {d}");
    }
    assert_eq!(
        af.collision[0].shape,
        Shape::Cylinder {
            radius_m: 0.12,
            length_m: 0.04
        }
    );
    // The robot named "racer" has its spin signs reversed.
    let text = std::fs::read_to_string(model_path("gym_x.urdf")).expect("readable");
    let racer = Airframe::from_urdf_str(
        &text.replace("name=\"gym_x\"", "name=\"racer\""),
        model_path("gym_x.urdf"),
    )
    .expect("racer variant parses");
    for (r, s) in racer.rotors.iter().zip(signs) {
        assert_eq!(r.yaw_sign, -s, "racer {} sign", r.link);
    }
}

#[test]
fn gym_pybullet_drones_files_load_unmodified() {
    // gym-pybullet-drones' own files, vendored unmodified in models/gym-pybullet-drones/ and
    // built in: by name, and from the file on disk, they give the same airframe. Mass and arm
    // are the files' own <inertial> mass and prop0 origin.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/gym-pybullet-drones");
    for (file, mass, arm) in [
        ("cf2x.urdf", 0.027, 0.028),
        ("cf2p.urdf", 0.027, 0.0397),
        ("racer.urdf", 0.830, 0.085),
    ] {
        let mut af = Airframe::from_urdf(dir.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let mut builtin = Airframe::builtin(file).unwrap_or_else(|e| panic!("{file}: {e}"));
        af.source = None;
        builtin.source = None;
        assert_eq!(af, builtin, "{file}: built in and on disk");
        assert_eq!(af.mass_kg, mass, "{file} mass");
        let max_x = af
            .rotors
            .iter()
            .map(|r| r.position_body_m.x.abs())
            .fold(0.0, f64::max);
        assert_eq!(max_x, arm, "{file} rotor x extent");
        // Hover trim 1 / thrust2weight, and a valid hover equilibrium.
        let trim = af.hover_trim();
        assert!(
            trim.iter().all(|d| *d > 0.0 && *d < 1.0),
            "{file} trim {trim:?}"
        );
    }
}

#[test]
fn rapier_body_carries_the_airframe_mass_properties() {
    for file in ["quadrotor.urdf", "offset_body.urdf", "gym_x.urdf"] {
        let af = Airframe::from_urdf(model_path(file)).expect("loads");
        let model = RapierModel::new(&af, &paper_start(), RapierOptions::default());
        // Mass is stored as its inverse: one rounding, 1e-15 relative.
        assert!(
            close(model.body_mass_kg(), af.mass_kg, 1e-15),
            "{file}: rapier mass {} vs {}",
            model.body_mass_kg(),
            af.mass_kg
        );
        // The inertia goes through rapier's eigen-decomposition and back: 1e-12 of its largest
        // entry covers the f64 rounding of a 3×3 symmetric eigen-solve.
        let err = (model.body_inertia_kgm2() - af.inertia_body_kgm2).amax();
        assert!(
            err < 1e-12 * af.inertia_body_kgm2.amax(),
            "{file}: rapier inertia {:?} vs {:?}",
            model.body_inertia_kgm2(),
            af.inertia_body_kgm2
        );
        let com_err = (model.body_local_com_m() - af.com_base_m).amax();
        assert!(
            com_err < 1e-16,
            "{file}: rapier com {:?}",
            model.body_local_com_m()
        );
        // Colliders are massless (density 0): the body has no mass but the airframe's. The
        // URDF primitives form one compound collider, so rapier solves their ground contacts
        // as one manifold.
        let expected = usize::from(!af.collision.is_empty());
        assert_eq!(model.collider_count(), expected, "{file} colliders");
    }
}

#[test]
fn every_builtin_airframe_written_back_as_urdf_reads_as_itself() {
    // `Airframe::to_urdf` (what `flightlog fit` writes as fitted.urdf) must lose nothing a
    // model uses: numbers are written in shortest round-trip form, so mass, inertia, every
    // rotor coefficient and the command map come back bit for bit. Positions pass through
    // `com + p` and back, and poses through roll-pitch-yaw: 1e-15 m and 1e-12 rad are a few
    // ulps of those sums and angles, far below anything physical.
    for b in quadsim::airframe::BUILTIN_AIRFRAMES {
        let a = Airframe::builtin(b.name).expect("built in");
        let text = a.to_urdf("written back -- by a test");
        let back = Airframe::from_urdf_str(&text, "back.urdf")
            .unwrap_or_else(|e| panic!("{}: {e}\n{text}", b.name));
        assert_eq!(back.name, a.name);
        assert_eq!(back.mass_kg, a.mass_kg, "{}", b.name);
        assert_eq!(back.inertia_body_kgm2, a.inertia_body_kgm2, "{}", b.name);
        assert!(
            (back.com_base_m - a.com_base_m).norm() < 1e-15,
            "{}",
            b.name
        );
        assert_eq!(
            back.body_drag_coeff_n_per_mps2,
            a.body_drag_coeff_n_per_mps2
        );
        for (r, s) in a.rotors.iter().zip(&back.rotors) {
            assert!(
                (r.position_body_m - s.position_body_m).norm() < 1e-15,
                "{}",
                b.name
            );
            let mut s = s.clone();
            s.position_body_m = r.position_body_m;
            s.link = r.link.clone();
            assert_eq!(&s, r, "{}", b.name);
        }
        assert_eq!(back.collision.len(), a.collision.len(), "{}", b.name);
        for (c, d) in a.collision.iter().zip(&back.collision) {
            assert_eq!((&c.name, &c.shape), (&d.name, &d.shape), "{}", b.name);
            let moved = c.pose_base.inverse() * d.pose_base;
            assert!(moved.translation.vector.norm() < 1e-15, "{}", b.name);
            assert!(moved.rotation.angle() < 1e-12, "{}", b.name);
        }
    }
}
