//! Ground contact, landing and closed-loop control (issue 4), on the scenarios in `scenarios/`.

use crate::common::*;
use nalgebra::Vector3;
use quadsim::frames::State;
use quadsim::models::{CollisionGeometry, GroundOptions, ModelKind, RapierModel, RapierOptions};
use quadsim::report::settling_time_s;
use quadsim::scenario::{Outcome, Overrides, Scenario};
use quadsim::sim::Trajectory;

pub(crate) fn outcome(name: &str) -> Outcome {
    let sc = Scenario::builtin(name, &Overrides::default()).expect("built-in parses");
    sc.simulate().unwrap_or_else(|e| panic!("{name}: {e}"))
}

pub(crate) fn of(o: &Outcome, kind: ModelKind) -> &Trajectory {
    o.trajectories
        .iter()
        .find(|t| t.model == kind)
        .expect("model ran")
}

/// Kinetic plus potential energy, J.
fn energy(af: &quadsim::airframe::Airframe, s: &State) -> f64 {
    let w = s.rates_body_radps;
    0.5 * af.mass_kg * s.velocity_body_mps.norm_squared()
        + 0.5 * w.dot(&(af.inertia_body_kgm2 * w))
        + af.mass_kg * af.gravity_mps2 * s.position_earth_m.z
}

/// The rapier model on a ground with these coefficients.
fn on_ground(
    af: &quadsim::airframe::Airframe,
    start: &State,
    friction: f64,
    restitution: f64,
) -> RapierModel {
    RapierModel::new(
        af,
        start,
        RapierOptions::default().with(|o| {
            o.ground = Some(GroundOptions::default().with(|o| {
                o.friction = friction;
                o.restitution = restitution;
            }))
        }),
    )
}

/// Steps with the motors off until the first bounce is over; returns the highest point the
/// lowest collider point reached between leaving the ground and touching it again, m.
fn first_bounce_m(m: &mut RapierModel, af: &quadsim::airframe::Airframe) -> f64 {
    use quadsim::models::Model;
    let geometry = CollisionGeometry::new(af);
    let (mut touched, mut left, mut apex) = (false, false, 0.0f64);
    for k in 0..2000 {
        m.step(k as f64 * 0.001, &[0.0; 4], 0.001);
        let c = m.contact().expect("ground");
        touched |= c.in_contact;
        left |= touched && !c.in_contact;
        if left && c.in_contact {
            break;
        }
        if left {
            apex = apex.max(geometry.lowest_point_m(&m.state()).expect("geometry"));
        }
    }
    apex
}

/// At rest on the reference airframe's feet: centre of mass 0.11 m up, level, below 1 mm/s.
fn assert_resting_on_feet(s: &State, what: &str) {
    assert!(
        s.attitude.roll_rad.abs() < 0.01 && s.attitude.pitch_rad.abs() < 0.01,
        "{what}: not level"
    );
    assert!(
        (s.position_earth_m.z - 0.11).abs() < 1e-3,
        "{what}: rests at {} m",
        s.position_earth_m.z
    );
    assert!(
        s.velocity_body_mps.norm() < 1e-3,
        "{what}: moves at {} m/s",
        s.velocity_body_mps.norm()
    );
}

#[test]
fn drop_lands_at_free_fall_speed_without_sinking_and_rests_on_its_feet() {
    let o = outcome("drop");
    let af = &o.airframe;
    let rapier = of(&o, ModelKind::Rapier);
    let c = rapier.contact.expect("rapier has a ground");
    let h = CollisionGeometry::new(af)
        .lowest_point_m(&o.scenario.initial)
        .expect("collision geometry");
    let expected = (2.0 * 9.81 * h).sqrt();
    let speed = c.touchdown_speed_mps.expect("touches down");
    let last = rapier.samples.last().expect("samples").state;
    let settle = settling_time_s(rapier, 1e-3);
    println!(
        "drop from {h:.3} m: touch-down {speed:.4} m/s (sqrt(2gh) = {expected:.4}) at {:?} s, peak force {:.0} N, \
         max penetration {:.3} mm, settled at {settle:?} s, final elevation {:.4} m, roll {:.3}°, pitch {:.3}°",
        c.touchdown_t_s,
        c.peak_force_n,
        c.max_penetration_m * 1e3,
        last.position_earth_m.z,
        last.attitude.roll_rad.to_degrees(),
        last.attitude.pitch_rad.to_degrees()
    );
    // Free fall from rest: v = sqrt(2 g h). The speed is read at the step before contact, so it
    // is low by at most g·dt = 0.01 m/s (0.3%), and speculative contact may start up to 2 mm
    // early (0.2%): 1% holds.
    assert!(
        (speed / expected - 1.0).abs() < 0.01,
        "touch-down {speed} m/s vs {expected}"
    );
    assert!(
        c.max_penetration_m < 2e-3,
        "sank {} mm",
        c.max_penetration_m * 1e3
    );
    // At rest on the feet: feet spheres (bottom 0.11 m below the centre of mass) on the
    // ground, level, still.
    assert!(
        settle.is_some_and(|t| t < 2.0),
        "not at rest below 1 mm/s: {settle:?}"
    );
    assert_resting_on_feet(&last, "drop");
    // The analytic models have no ground: they stop when the feet reach z = 0, as noted.
    for kind in [ModelKind::Full, ModelKind::Nonlinear, ModelKind::Linear] {
        let t = of(&o, kind);
        assert!(
            t.stopped.is_some() && t.samples.last().expect("samples").t_s < 0.4,
            "{kind} did not stop at the ground"
        );
    }
    assert_eq!(o.notes.len(), 3, "{:?}", o.notes);
}

#[test]
fn energy_never_rises_through_a_landing() {
    // Gravity and contact only: contact can only remove mechanical energy. rapier corrects
    // penetration with a velocity bias, which can add some: with its default settings the drop
    // rebounded at 0.10 m/s, about 6e-3 J. Rounding of the ~7 J sum is ~1e-15 relative per
    // step; we allow 1e-6 J of rise above the running minimum (measured: 0), so any real
    // injection fails.
    use quadsim::models::Model;
    let af = reference();
    for restitution in [0.0, 0.5] {
        let mut m = on_ground(
            &af,
            &State::at_rest(Vector3::new(0.0, 0.0, 0.61)),
            0.8,
            restitution,
        );
        let e0 = energy(&af, &m.state());
        let budget = 1e-6;
        let (mut lowest, mut worst_rise) = (e0, 0.0f64);
        for k in 0..3000 {
            m.step(k as f64 * 0.001, &[0.0; 4], 0.001);
            let e = energy(&af, &m.state());
            worst_rise = worst_rise.max(e - lowest);
            lowest = lowest.min(e);
        }
        println!("restitution {restitution}: energy {e0:.3} J → {lowest:.3} J, largest rise above the running minimum {worst_rise:.2e} J");
        assert!(
            worst_rise < budget,
            "restitution {restitution}: energy rose by {worst_rise} J"
        );
    }
}

#[test]
fn tilted_drop_lands_on_one_foot_and_ends_upright() {
    // Tilted by 5° to 20° in roll, feet 0.3 m up: the right feet touch first, the vehicle pivots
    // onto the left feet and stops there, upright. (From 0.5 m a rigid vehicle with sticking,
    // perfectly inelastic feet reaches the second impact with about 0.29 J of rotational energy
    // against the 0.30 J that tipping over the far feet needs: a borderline case, in which rapier
    // tips it over for some tilts. From 0.3 m the energy is 60% of that.)
    use quadsim::models::Model;
    let af = reference();
    for tilt_deg in [5.0f64, 10.0, 15.0, 20.0] {
        let mut start = State::at_rest(Vector3::new(0.0, 0.0, 0.41));
        start.attitude.roll_rad = tilt_deg.to_radians();
        let mut m = on_ground(&af, &start, 0.8, 0.0);
        let mut roll_at_contact = None;
        for k in 0..4000 {
            m.step(k as f64 * 0.001, &[0.0; 4], 0.001);
            if roll_at_contact.is_none() && m.contact().is_some_and(|c| c.in_contact) {
                roll_at_contact = Some(m.state().attitude.roll_rad);
            }
        }
        let s = m.state();
        println!(
            "tilted drop {tilt_deg}°: roll at first contact {:?}°, final roll {:.3}° pitch {:.3}°, elevation {:.4} m, speed {:.2e} m/s",
            roll_at_contact.map(f64::to_degrees),
            s.attitude.roll_rad.to_degrees(),
            s.attitude.pitch_rad.to_degrees(),
            s.position_earth_m.z,
            s.velocity_body_mps.norm()
        );
        // One side first: still tilted by more than half the initial tilt at first contact.
        assert!(
            roll_at_contact.is_some_and(|r| r > 0.5 * tilt_deg.to_radians()),
            "{tilt_deg}°: not one side first"
        );
        assert_resting_on_feet(&s, &format!("tilted drop {tilt_deg}°"));
    }
}

#[test]
fn bounce_rises_to_e_squared_h_on_a_single_contact() {
    // A body with one collision sphere at its centre of mass, dropped 0.5 m: rebound speed e·v,
    // so the first bounce rises to e²·h. rapier's restitution is exact for one contact point; the
    // rise is read at 1 ms steps, so the apex is low by at most g·dt²/2 and the touch-down and
    // rebound are each smeared by a step (≈ 2 g dt / v = 0.6% of the speed): 3% on the height.
    let h = 0.5;
    let mut ball = reference();
    ball.collision = vec![quadsim::airframe::CollisionShape {
        name: "ball".into(),
        shape: quadsim::airframe::Shape::Sphere { radius_m: 0.05 },
        pose_base: nalgebra::Isometry3::identity(),
    }];
    for e in [0.3, 0.5, 0.8] {
        let mut m = on_ground(
            &ball,
            &State::at_rest(Vector3::new(0.0, 0.0, 0.05 + h)),
            0.8,
            e,
        );
        let apex = first_bounce_m(&mut m, &ball);
        println!(
            "single contact, e = {e}: first bounce {apex:.4} m, e²h = {:.4} m",
            e * e * h
        );
        assert!(
            (apex / (e * e * h) - 1.0).abs() < 0.03,
            "e = {e}: bounce {apex} m vs {} m",
            e * e * h
        );
    }
    // On the four feet of the reference airframe rapier's end-of-step restitution pass treats
    // the contact points one after another, which sets the body spinning (about 2.8 rad/s
    // at e = 0.5) and sends it up a little higher: the lowest point rises 3% (e = 0.3) to 10%
    // (e = 0.5) above e²h. We
    // allow 15% for this multi-point case (docs/control.md).
    let af = reference();
    for e in [0.3, 0.5] {
        let mut m = on_ground(
            &af,
            &State::at_rest(Vector3::new(0.0, 0.0, 0.11 + h)),
            0.8,
            e,
        );
        let apex = first_bounce_m(&mut m, &af);
        println!(
            "four feet, e = {e}: first bounce of the lowest point {apex:.4} m (e²h = {:.4} m)",
            e * e * h
        );
        assert!(
            (apex / (e * e * h) - 1.0).abs() < 0.15,
            "four feet, e = {e}: bounce {apex} m vs {} m",
            e * e * h
        );
    }
}

#[test]
fn ground_idle_stays_put() {
    let o = outcome("ground_idle");
    let t = of(&o, ModelKind::Rapier);
    let start = o.scenario.initial.position_earth_m;
    let after: Vec<_> = t.samples.iter().filter(|s| s.t_s >= 0.5).collect();
    let speed = after
        .iter()
        .map(|s| s.state.velocity_body_mps.norm())
        .fold(0.0, f64::max);
    let drift = t
        .samples
        .iter()
        .map(|s| (s.state.position_earth_m - start).xy().norm())
        .fold(0.0, f64::max);
    let sink = t
        .samples
        .iter()
        .map(|s| (s.state.position_earth_m.z - start.z).abs())
        .fold(0.0, f64::max);
    println!("ground_idle: speed after 0.5 s below {speed:.2e} m/s, horizontal drift {drift:.2e} m, vertical motion {sink:.2e} m");
    // Rest: below 1 mm/s (issue 4) after settling. Nothing pushes it sideways (the feet touch
    // symmetrically, the rotors idle), so horizontal drift is solver creep only: measured
    // 9e-10 m over 5 s, and 1e-8 m allows ten times that (friction 0 and a sideways push
    // of 1e-9 of the weight give 6.9e-7 m, which the former 1e-6 m let pass). Vertically it first settles
    // into rapier's soft contact by the penetration seen at rest (0.02 mm): 0.1 mm.
    assert!(speed < 1e-3, "moves at {speed} m/s");
    assert!(drift < 1e-8, "drifted {drift} m");
    assert!(sink < 1e-4, "moved vertically {sink} m");
    assert_eq!(o.trajectories.len(), 1, "only rapier applies on the ground");
}

#[test]
fn takeoff_hover_land_climbs_holds_and_lands_softly() {
    let o = outcome("takeoff_hover_land");
    let t = of(&o, ModelKind::Rapier);
    let hold: Vec<_> = t
        .samples
        .iter()
        .filter(|s| (4.0..7.0).contains(&s.t_s))
        .collect();
    let hold_err = hold
        .iter()
        .map(|s| (s.state.position_earth_m.z - 1.0).abs())
        .fold(0.0, f64::max);
    let c = t.contact.expect("ground");
    // It lifts off at once (thrust above weight), so the first contact is the landing; its
    // speed is read at the step before contact.
    let landed_at = c.touchdown_t_s.expect("lands");
    let speed = c.touchdown_speed_mps.expect("lands");
    let after_cut: Vec<_> = t
        .samples
        .iter()
        .filter(|s| s.t_s > landed_at + 0.01)
        .collect();
    let last = t.samples.last().expect("samples").state;
    println!(
        "takeoff_hover_land: altitude error while holding {hold_err:.4} m, touch-down at {} s at {speed:.3} m/s, \
         peak contact force {:.0} N, final elevation {:.4} m, speed {:.2e} m/s",
        landed_at, c.peak_force_n, last.position_earth_m.z, last.velocity_body_mps.norm()
    );
    assert!(hold_err < 0.02, "holds 1 m within {hold_err} m");
    assert!(
        landed_at > 7.0,
        "first contact at {landed_at} s, before the landing was asked for"
    );
    assert!(speed < 0.5, "touch-down at {speed} m/s");
    assert!(
        after_cut.iter().all(|s| s.throttles == [0.0; 4]),
        "motors not cut after touch-down"
    );
    assert_resting_on_feet(&last, "takeoff_hover_land");
}
