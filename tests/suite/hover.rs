//! Every model holds hover at trim for 20 s.
//!
//! At trim the thrust balances the weight and the torques cancel, so every derivative is zero
//! up to the rounding of the trim itself (about 1e-16 relative). Over 20 000 steps that rounding
//! can move the vehicle by at most ~½·(1e-15 m/s²)·(20 s)² plus the same in the attitude
//! channels amplified by g·t²: we allow 1e-8 m and 1e-10 rad, far below anything physical and
//! far above rounding, so a wrong sign or a missing gravity term (metres) cannot pass.

use crate::common::*;
use quadsim::airframe::Airframe;
use quadsim::input::InputSchedule;
use quadsim::models::{build, ModelKind, ModelOptions};
use quadsim::sim::run;

fn holds_hover(file: &str) {
    let af = Airframe::from_urdf(model_path(file)).expect("loads");
    let options = paper_options(0.001);
    let schedule = InputSchedule::new(&af, &[], options.dt_s).expect("no pulses");
    for kind in ModelKind::ALL {
        let start = paper_start();
        let mut model = build(kind, &af, &start, &ModelOptions::default());
        let t = run(model.as_mut(), &schedule, &options).expect("runs");
        let worst_pos = t
            .samples
            .iter()
            .map(|s| (s.state.position_earth_m - start.position_earth_m).amax())
            .fold(0.0, f64::max);
        let worst_att = peak(&t, |s| {
            s.attitude
                .roll_rad
                .abs()
                .max(s.attitude.pitch_rad.abs())
                .max(s.attitude.yaw_rad.abs())
        });
        println!("{file} {kind}: drift {worst_pos:.3e} m, {worst_att:.3e} rad");
        assert!(
            worst_pos < 1e-8,
            "{file} {kind}: position drifted {worst_pos:e} m in 20 s"
        );
        assert!(
            worst_att < 1e-10,
            "{file} {kind}: attitude drifted {worst_att:e} rad in 20 s"
        );
        assert_eq!(t.samples.len(), 2001, "{kind}: 0..20 s every 10 ms");
    }
}

#[test]
fn every_model_holds_hover_on_the_reference_airframe() {
    holds_hover("quadrotor.urdf");
}

#[test]
fn every_model_holds_hover_with_an_offset_centre_of_mass() {
    // Uneven trim: the rotors must balance the payload's moment about the centre of mass.
    holds_hover("offset_body.urdf");
}

#[test]
fn every_model_holds_hover_on_the_gym_dialect_airframe() {
    holds_hover("gym_x.urdf");
}

#[test]
fn step_n_is_n_steps_bit_for_bit_on_every_model() {
    // Model::step_n may skip reporting the state between its steps, never the dynamics: after
    // 8 steps of 1/240 s (HoverAviary's physics per control step) from a tumbling start, the
    // state equals 8 calls of step exactly, on the three analytic models (their own step_n,
    // which reports the state once), with motor lag too. rapier has no step_n of its own (the
    // trait's default loop of step), so comparing it would compare the code with itself.
    let mut start = crate::common::paper_start();
    start.rates_body_radps = nalgebra::Vector3::new(0.3, -0.2, 0.5);
    start.attitude.roll_rad = 0.1;
    let d = [0.4, 0.35, 0.38, 0.36];
    let dt = 1.0 / 240.0;
    let mut lagged = crate::common::reference();
    for r in &mut lagged.rotors {
        r.max_speed_radps = Some(1000.0);
        r.motor_time_constant_s = 0.03;
        r.motor_time_constant_down_s = 0.03;
    }
    for af in [crate::common::reference(), lagged] {
        for kind in quadsim::models::ModelKind::ALL
            .into_iter()
            .filter(|k| *k != ModelKind::Rapier)
        {
            let mut a = quadsim::models::build(kind, &af, &start, &Default::default());
            let mut b = quadsim::models::build(kind, &af, &start, &Default::default());
            for round in 0..5 {
                let t0 = round as f64 * 8.0 * dt;
                for k in 0..8 {
                    a.step(t0 + k as f64 * dt, &d, dt);
                }
                b.step_n(t0, &d, dt, 8);
                assert_eq!(a.state(), b.state(), "{kind}, round {round}");
                assert_eq!(a.rotor_speeds_radps(&d), b.rotor_speeds_radps(&d));
            }
        }
    }
}

#[test]
fn the_simulators_step_changes_only_before_an_episodes_first_step() {
    // The clock is steps × dt: a new dt is accepted at the start (and after a reset), refused
    // within an episode, where it would make t wrong by (dt' - dt) × steps.
    use quadsim::sim::{RunError, Simulator};
    let af = reference();
    let start = paper_start();
    let model = build(ModelKind::Full, &af, &start, &ModelOptions::default());
    let mut sim = Simulator::new(model, 0.001).expect("dt");
    sim.set_dt_s(0.002).expect("before the first step");
    sim.step(&af.hover_trim()).expect("step");
    assert_eq!(sim.t_s(), 0.002);
    sim.set_dt_s(0.002).expect("the same dt is fine");
    assert!(matches!(
        sim.set_dt_s(0.001),
        Err(RunError::StepChanged { .. })
    ));
    assert!(matches!(sim.set_dt_s(f64::NAN), Err(RunError::BadStep(_))));
    sim.reset(&start);
    sim.set_dt_s(0.0005).expect("after a reset");
    sim.step(&af.hover_trim()).expect("step");
    assert_eq!(sim.t_s(), 0.0005);
}
