//! Contacts in a world (issue 18): a thin wall stops a fast vehicle with CCD and not without,
//! vehicles that start inside each other or an obstacle are refused, and every collision that
//! changes a vehicle's motion is logged at its step.

use crate::world::{cf2x_pyb, spec};
use nalgebra::Vector3;
use quadsim::airframe::Shape;
use quadsim::airframe::Throttles;
use quadsim::models::ModelKind;
use quadsim::world::{Obstacle, VehicleSpec, World, WorldOptions};

/// A 1 cm wall across x = 1 m, 4 m wide and high, centred at 1 m up.
fn wall() -> Obstacle {
    Obstacle {
        name: "wall".into(),
        shape: Shape::Box {
            size_m: Vector3::new(0.01, 4.0, 4.0),
        },
        position_m: Vector3::new(1.0, 0.0, 1.0),
        rotation_rpy_rad: [0.0; 3],
    }
}

/// A cf2x at trim flying at `speed_mps` along +x from the origin at 1 m up into [`wall`] for
/// 0.3 s of steps of `dt_s`, with CCD `ccd`: its largest x, and the contacts.
fn strike(speed_mps: f64, dt_s: f64, ccd: bool) -> (f64, Vec<quadsim::world::ContactEvent>) {
    let af = cf2x_pyb();
    let mut v = spec("cf", &af, [0.0, 0.0, 1.0]);
    v.initial.velocity_body_mps = Vector3::new(speed_mps, 0.0, 0.0);
    let options = WorldOptions::default().with(|o| o.ccd = ccd);
    let mut world = World::new(ModelKind::Rapier, &[v], &[wall()], &options).expect("a world");
    let trim = af.hover_trim();
    let mut max_x = f64::NEG_INFINITY;
    for k in 0..(0.3 / dt_s).round() as u64 {
        world.step(k as f64 * dt_s, &[trim], dt_s).expect("a step");
        max_x = max_x.max(world.state(0).expect("cf").position_earth_m.x);
    }
    (max_x, world.contacts().to_vec())
}

#[test]
fn a_thin_wall_stops_a_fast_vehicle_with_ccd_and_not_without() {
    // At 50 Hz a vehicle at 10 m/s covers 20 cm a step and at 20 m/s 40 cm: more than the
    // cf2x's 12 cm (its rotor disc collider) plus the wall's 1 cm, so from one step to the
    // next it can be wholly in front of the wall and then wholly behind it. With CCD the wall
    // must stop it: its centre never reaches the wall's face (x = 0.995 m). Its leading edge
    // (6 cm ahead of its centre) reaches the face at t = (0.995 - 0.06) / v, in the middle of
    // a step; the contact is recorded at the start of the step it strikes in (its speculative
    // contact, within the step's motion of the wall, pushes in that step): at most one step
    // before the predicted time. Without CCD the same vehicle must pass through.
    let dt = 0.02;
    let edge_m = 0.06;
    for speed in [10.0, 20.0] {
        let (max_x, contacts) = strike(speed, dt, true);
        assert!(max_x < 0.995, "{speed} m/s: reached x = {max_x}");
        let first = contacts.first().expect("a contact");
        assert_eq!(
            (first.vehicle.as_str(), first.other.as_str()),
            ("cf", "wall")
        );
        let predicted = (0.995 - edge_m) / speed;
        assert!(
            first.t_s <= predicted && first.t_s > predicted - dt,
            "{speed} m/s: contact at {} s, predicted {predicted} s",
            first.t_s
        );
        // The wall takes the vehicle's momentum (restitution 0): the contact's impulse, summed
        // while the two touch, is m v, to 2% (measured -0.32% at 10 m/s and 0.000% at 20:
        // what the steps' other forces and the contact's softness add or take).
        let momentum = cf2x_pyb().mass_kg * speed;
        assert!(
            (first.impulse_ns / momentum - 1.0).abs() < 0.02,
            "{speed} m/s: impulse {} N s against m v = {momentum}",
            first.impulse_ns
        );
        assert!((first.position_earth_m.x - 0.995).abs() < 0.01, "{first:?}");
        let (max_x, _) = strike(speed, dt, false);
        assert!(max_x > 1.005, "{speed} m/s without CCD: x = {max_x}");
    }
}

#[test]
fn vehicles_inside_each_other_or_an_obstacle_and_bad_obstacles_are_refused() {
    let af = cf2x_pyb();
    let d = WorldOptions::default();
    let refuse = |vehicles: &[VehicleSpec], obstacles: &[Obstacle]| -> String {
        match World::new(ModelKind::Rapier, vehicles, obstacles, &d) {
            Ok(_) => panic!("accepted"),
            Err(e) => e.to_string(),
        }
    };
    // 5 cm apart: the 12 cm rotor discs overlap; 20 cm apart they do not.
    let e = refuse(
        &[
            spec("a", &af, [0.0, 0.0, 1.0]),
            spec("b", &af, [0.05, 0.0, 1.0]),
        ],
        &[],
    );
    assert!(e.contains("vehicle 'b' starts inside vehicle 'a'"), "{e}");
    World::new(
        ModelKind::Rapier,
        &[
            spec("a", &af, [0.0, 0.0, 1.0]),
            spec("b", &af, [0.2, 0.0, 1.0]),
        ],
        &[],
        &d,
    )
    .expect("20 cm apart is clear");
    let e = refuse(&[spec("a", &af, [1.0, 0.0, 1.0])], &[wall()]);
    assert!(
        e.contains("vehicle 'a' starts inside obstacle 'wall'"),
        "{e}"
    );
    let mut thin = wall();
    thin.shape = Shape::Sphere { radius_m: -1.0 };
    let e = refuse(&[spec("a", &af, [0.0, 0.0, 1.0])], &[thin]);
    assert!(
        e.contains("obstacle 'wall': radius_m must be a positive number"),
        "{e}"
    );
    let mut ground = wall();
    ground.name = "ground".into();
    let e = refuse(&[spec("a", &af, [0.0, 0.0, 1.0])], &[ground]);
    assert!(e.contains("'ground'"), "{e}");
}

/// Each vehicle's first change of velocity (the start of its step, s), its lowest and highest
/// x (m), and the contacts logged.
type Strikes = (
    Vec<Option<f64>>,
    Vec<(f64, f64)>,
    Vec<quadsim::world::ContactEvent>,
);

/// Flies `vehicles` (with `obstacles`) open loop at trim for `steps` of `dt_s` on rapier:
/// for each vehicle, the start of the first step over which its earth velocity changed by
/// more than `dv_mps`; its lowest and highest x; and the contacts logged.
fn fly_into(
    vehicles: &[VehicleSpec],
    obstacles: &[Obstacle],
    dt_s: f64,
    steps: u64,
    dv_mps: f64,
) -> Strikes {
    let mut world = World::new(
        ModelKind::Rapier,
        vehicles,
        obstacles,
        &WorldOptions::default(),
    )
    .expect("a world");
    let trims: Vec<Throttles> = vehicles.iter().map(|v| v.airframe.hover_trim()).collect();
    let velocities = |w: &World| -> Vec<Vector3<f64>> {
        w.states()
            .iter()
            .map(|s| s.attitude.r_earth_body() * s.velocity_body_mps)
            .collect()
    };
    let mut changed: Vec<Option<f64>> = vec![None; vehicles.len()];
    let mut x_range = vec![(f64::INFINITY, f64::NEG_INFINITY); vehicles.len()];
    let mut before = velocities(&world);
    for k in 0..steps {
        let t = k as f64 * dt_s;
        world.step(t, &trims, dt_s).expect("a step");
        let now = velocities(&world);
        for (i, s) in world.states().iter().enumerate() {
            if changed[i].is_none() && (now[i] - before[i]).norm() > dv_mps {
                changed[i] = Some(t);
            }
            let x = s.position_earth_m.x;
            x_range[i] = (x_range[i].0.min(x), x_range[i].1.max(x));
        }
        before = now;
    }
    (changed, x_range, world.contacts().to_vec())
}

#[test]
fn every_collision_that_changes_a_vehicles_motion_is_logged_at_its_step() {
    // Two cf2x closing head on at 1 to 30 m/s from 0.5 to 3 m apart, and one flying into a
    // 1 cm wall at 5 to 30 m/s, at 1 and 4 ms steps (issue 30: before, 28 of these 56 struck
    // with no contact logged). At trim in gym-pybullet-drones' physics the thrust is the
    // weight, so only a contact changes a vehicle's velocity (measured otherwise: under 1e-14
    // m/s a step); 1 mm/s a step is an impulse of 2.7e-5 N s on the 27 g cf2x, far below any
    // strike's. Every vehicle must be stopped (neither passes the other nor the wall's face),
    // and a contact naming it must be logged at the start of the step its velocity changed
    // in (the solver pushes in the step whose contact detection found the pair), or of the
    // step before, when the two came within touching distance (rapier's allowed error) a step
    // before they pressed (measured: 1 of the 56, closing at 2 m/s from 1 m at 1 ms).
    let af = cf2x_pyb();
    let dv_mps = 1e-3;
    let (mut cases, mut failures) = (0, Vec::new());
    let mut check = |case: String,
                     dt: f64,
                     names: &[&str],
                     changed: &[Option<f64>],
                     passed: bool,
                     contacts: &[quadsim::world::ContactEvent]| {
        cases += 1;
        if passed {
            failures.push(format!("{case}: passed through"));
        }
        for (name, t) in names.iter().zip(changed) {
            let Some(t) = t else {
                failures.push(format!("{case}: {name} never struck"));
                continue;
            };
            match contacts
                .iter()
                .find(|c| c.vehicle == *name || c.other == *name)
            {
                None => failures.push(format!("{case}: {name} struck at {t} s, no contact")),
                Some(c) if !(t - dt - 1e-9..=t + 1e-9).contains(&c.t_s) => failures.push(format!(
                    "{case}: {name} struck at {t} s, contact logged at {} s",
                    c.t_s
                )),
                Some(_) => {}
            }
        }
    };
    for dt in [0.001, 0.004] {
        for closing in [1.0, 2.0, 4.0, 8.0, 15.0, 30.0] {
            for gap in [0.5, 1.0, 2.0, 3.0] {
                let mut a = spec("a", &af, [-gap / 2.0, 0.0, 1.0]);
                let mut b = spec("b", &af, [gap / 2.0, 0.0, 1.0]);
                a.initial.velocity_body_mps = Vector3::new(closing / 2.0, 0.0, 0.0);
                b.initial.velocity_body_mps = Vector3::new(-closing / 2.0, 0.0, 0.0);
                // The 12 cm rotor discs' rims meet when the centres are 12 cm apart.
                let meet_s = (gap - 0.12) / closing;
                let steps = ((meet_s + 0.05) / dt).ceil() as u64;
                let (changed, x, contacts) = fly_into(&[a, b], &[], dt, steps, dv_mps);
                check(
                    format!("dt {dt} s, closing at {closing} m/s from {gap} m"),
                    dt,
                    &["a", "b"],
                    &changed,
                    x[0].1 >= x[1].0,
                    &contacts,
                );
            }
        }
        for speed in [5.0, 10.0, 20.0, 30.0] {
            let mut v = spec("cf", &af, [0.0, 0.0, 1.0]);
            v.initial.velocity_body_mps = Vector3::new(speed, 0.0, 0.0);
            // Its leading edge, 6 cm ahead of its centre, reaches the face at x = 0.995 m.
            let steps = ((0.935 / speed + 0.05) / dt).ceil() as u64;
            let (changed, x, contacts) = fly_into(&[v], &[wall()], dt, steps, dv_mps);
            check(
                format!("dt {dt} s, {speed} m/s into the wall"),
                dt,
                &["cf"],
                &changed,
                x[0].1 >= 0.995,
                &contacts,
            );
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures in {cases} strikes: {failures:#?}",
        failures.len()
    );
}
