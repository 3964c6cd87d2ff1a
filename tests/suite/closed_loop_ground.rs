//! The controllers near and on the ground: the models agree on a hover step, closed-loop
//! impulses are rejected on every model, bad controller output is caught, ground effect
//! cushions a landing, the PID saturates without winding up, and reaching the ground agrees
//! with the lowest point.

use crate::common::*;
use crate::ground_control::{of, outcome};
use nalgebra::Vector3;
use quadsim::airframe::Throttles;
use quadsim::control::{Controller, Measurement, Reference, ReferenceSchedule};
use quadsim::frames::State;
use quadsim::input::InputSchedule;
use quadsim::models::{build, CollisionGeometry, ModelKind, ModelOptions};
use quadsim::sim::{run_with, Drive, RunError, Trajectory};

/// In open air the controller keeps the angles small (here exactly zero: the references change
/// only altitude and yaw, which do not tilt the vehicle), so the four models agree: rapier to
/// its first-order error, dt · peak rate ≈ 1e-3 s · 0.6 rad/s = 6e-4 rad in yaw and as much in
/// metres of elevation; the analytic ones to rounding, since the small-angle terms vanish.
#[test]
fn hover_step_agrees_across_models() {
    let o = outcome("hover_step");
    let full = of(&o, ModelKind::Full);
    for t in &o.trajectories {
        let d = max_diff(t, full);
        let last = t.samples.last().expect("samples").state;
        println!(
            "hover_step {}: vs full yaw {:.2e} rad, elevation {:.2e} m; final elevation {:.4} m, yaw {:.3}°",
            t.model, d.yaw, d.elevation, last.position_earth_m.z, last.attitude.yaw_rad.to_degrees()
        );
        let tol = if t.model == ModelKind::Rapier {
            6e-4
        } else {
            1e-9
        };
        assert!(
            d.attitude() < tol && d.elevation < tol,
            "{}: yaw {} rad, elevation {} m from full",
            t.model,
            d.yaw,
            d.elevation
        );
        // The steps are reached: 11 m within 1 cm and 10° within 0.1° by t = 10 s.
        assert!(
            (last.position_earth_m.z - 11.0).abs() < 0.01,
            "{}: elevation {}",
            t.model,
            last.position_earth_m.z
        );
        assert!(
            (last.attitude.yaw_rad.to_degrees() - 10.0).abs() < 0.1,
            "{}: yaw {}",
            t.model,
            last.attitude.yaw_rad.to_degrees()
        );
    }
}

/// With the controller engaged the paper's impulses are rejected: by t = 20 s (15 s after the
/// pulse) the angles are back within 0.01° and the elevation within 1 mm on every model, and
/// the models agree within 1e-4 rad: the small-angle terms are second order in angles below
/// 0.34° (6e-3 rad), ~4e-5 rad, and rapier's first-order error is dt · peak rate ≈ 5e-5 rad
/// (measured: at most 1e-5).
#[test]
fn closed_loop_impulses_are_rejected_on_every_model() {
    for name in ["roll", "pitch", "yaw", "elevation", "attitude"] {
        let o = outcome(&format!("{name}_impulse_closed_loop"));
        let full = of(&o, ModelKind::Full);
        for t in &o.trajectories {
            let last = t.samples.last().expect("samples").state;
            let peak_angle = peak(t, |s| {
                s.attitude
                    .roll_rad
                    .abs()
                    .max(s.attitude.pitch_rad.abs())
                    .max(s.attitude.yaw_rad.abs())
            });
            let d = max_diff(t, full);
            let a = last.attitude;
            let worst_final = a.roll_rad.abs().max(a.pitch_rad.abs()).max(a.yaw_rad.abs());
            println!(
                "{name}_impulse_closed_loop {}: peak angle {:.3}°, final {:.1e}°, elevation error {:.1e} m, vs full {:.1e} rad",
                t.model,
                peak_angle.to_degrees(),
                worst_final.to_degrees(),
                (last.position_earth_m.z - 10.0).abs(),
                d.attitude()
            );
            assert!(
                worst_final.to_degrees() < 0.01,
                "{name} {}: final angle {}°",
                t.model,
                worst_final.to_degrees()
            );
            assert!(
                (last.position_earth_m.z - 10.0).abs() < 1e-3,
                "{name} {}: elevation {}",
                t.model,
                last.position_earth_m.z
            );
            assert!(
                d.attitude() < 1e-4,
                "{name} {}: {} rad from full",
                t.model,
                d.attitude()
            );
        }
    }
}

/// A controller returning NaN or a throttle outside [0, 1] stops the run with a clear error.
#[test]
fn bad_controller_output_is_caught() {
    struct Broken(f64);
    impl Controller for Broken {
        fn period_s(&self) -> f64 {
            0.004
        }
        fn reset(&mut self) {}
        fn update(&mut self, t_s: f64, _: &Measurement, _: &Reference) -> Throttles {
            if t_s < 0.1 {
                [0.37; 4]
            } else {
                [0.37, self.0, 0.37, 0.37]
            }
        }
    }
    let af = reference();
    let schedule = InputSchedule::new(&af, &[], 0.001).expect("schedule");
    let reference = ReferenceSchedule::new(Reference::default(), vec![]);
    for bad in [f64::NAN, 1.5, -0.1] {
        for kind in ModelKind::ALL {
            let mut model = build(kind, &af, &paper_start(), &ModelOptions::default());
            let mut ctrl = Broken(bad);
            let drive = Drive::ClosedLoop {
                controller: &mut ctrl,
                reference: &reference,
                disturbance: &schedule,
            };
            let err =
                run_with(model.as_mut(), drive, &paper_options(0.001), None).expect_err("refused");
            let msg = err.to_string();
            assert!(
                matches!(err, RunError::BadControllerOutput { t_s, .. } if (t_s - 0.1).abs() < 1e-9),
                "{kind}: {msg}"
            );
            assert!(msg.contains("[0, 1]") && msg.contains(kind.name()), "{msg}");
        }
    }
}

#[test]
fn ground_effect_cushions_the_landing_and_fades_with_height() {
    // Cheeseman-Bennett: T/T∞ = 1 / (1 - (R/4z)²): 16/15 at z = R, 1.0006 at z = 10 R.
    let r = 0.1;
    assert!((quadsim::forces::ground_effect_factor(r, r) - 16.0 / 15.0).abs() < 1e-15);
    assert!(
        (quadsim::forces::ground_effect_factor(r, 10.0 * r) - 1.0 / (1.0 - 1.0 / 1600.0)).abs()
            < 1e-15
    );
    assert!(
        (quadsim::forces::ground_effect_factor(r, 0.0) - 4.0 / 3.0).abs() < 1e-15,
        "held at z = R/2"
    );
    // In takeoff_hover_land the extra thrust near the ground lifts the vehicle to 0.5 m sooner
    // and slows the last centimetres of the descent: a later, softer touch-down. Far from the
    // ground (the 1 m hold, rotors 0.9 m = 9 R up) the two runs agree within 1 mm.
    let off = outcome("takeoff_hover_land");
    let on = outcome("takeoff_hover_land_ground_effect");
    let (t_off, t_on) = (of(&off, ModelKind::Rapier), of(&on, ModelKind::Rapier));
    let reach = |t: &Trajectory| {
        t.samples
            .iter()
            .find(|s| s.state.position_earth_m.z >= 0.5)
            .map(|s| s.t_s)
            .expect("climbs")
    };
    let (c_off, c_on) = (
        t_off.contact.expect("ground"),
        t_on.contact.expect("ground"),
    );
    let hold = |t: &Trajectory| {
        t.samples
            .iter()
            .find(|s| (s.t_s - 6.0).abs() < 1e-9)
            .expect("t = 6 s")
            .state
            .position_earth_m
            .z
    };
    println!(
        "ground effect off / on: 0.5 m reached at {} / {} s; touch-down {:?} / {:?} s at {:?} / {:?} m/s; peak contact force {:.0} / {:.0} N; elevation at 6 s {:.4} / {:.4} m",
        reach(t_off), reach(t_on), c_off.touchdown_t_s, c_on.touchdown_t_s, c_off.touchdown_speed_mps, c_on.touchdown_speed_mps,
        c_off.peak_force_n, c_on.peak_force_n, hold(t_off), hold(t_on)
    );
    assert!(
        reach(t_on) < reach(t_off),
        "ground effect does not speed the lift-off"
    );
    assert!(
        c_on.touchdown_t_s > c_off.touchdown_t_s,
        "ground effect does not delay the touch-down"
    );
    assert!(
        c_on.touchdown_speed_mps < c_off.touchdown_speed_mps,
        "ground effect does not soften the touch-down"
    );
    assert!(
        (hold(t_on) - hold(t_off)).abs() < 1e-3,
        "runs differ at 1 m"
    );
}

#[test]
fn pid_saturates_without_winding_up() {
    // A 90° heading step asks for far more yaw torque than the rotors have (the rate loop wants
    // I_z · 8 · 3 · π/2 ≈ 1 N·m, the rotors give about 0.19 N·m), so rotors sit at 0 or 1. With
    // the integrators frozen while saturated, the heading settles with little overshoot; letting
    // them wind up during the saturated turn overshoots (measured: 3.7%, against none).
    use quadsim::control::{CascadedPid, PidGains, Setpoint};
    let af = reference();
    let schedule = InputSchedule::new(&af, &[], 0.001).expect("schedule");
    let target = 90f64.to_radians();
    let reference = ReferenceSchedule::new(
        Reference::hold(Vector3::new(0.0, 0.0, 10.0), 0.0),
        vec![Setpoint {
            at_s: 0.5,
            reference: Reference::hold(Vector3::new(0.0, 0.0, 10.0), target),
        }],
    );
    let options = quadsim::sim::RunOptions::default().with(|o| {
        o.dt_s = 0.001;
        o.duration_s = 15.0;
        o.sample_s = 0.01;
    });
    let mut overshoot = [0.0; 2];
    for (k, anti_windup) in [true, false].into_iter().enumerate() {
        let mut pid = CascadedPid::new(
            &af,
            PidGains {
                anti_windup,
                ..PidGains::default()
            },
        );
        let mut model = build(
            ModelKind::Full,
            &af,
            &paper_start(),
            &ModelOptions::default(),
        );
        let drive = Drive::ClosedLoop {
            controller: &mut pid,
            reference: &reference,
            disturbance: &schedule,
        };
        let t = run_with(model.as_mut(), drive, &options, None).expect("runs");
        let saturated = t
            .samples
            .iter()
            .filter(|s| s.throttles.iter().any(|d| *d == 0.0 || *d == 1.0))
            .count();
        let peak_yaw = t
            .samples
            .iter()
            .map(|s| s.state.attitude.yaw_rad)
            .fold(f64::MIN, f64::max);
        let last = t.samples.last().expect("samples").state;
        overshoot[k] = (peak_yaw - target) / target;
        println!(
            "90° yaw step, anti-windup {anti_windup}: {saturated} saturated samples, overshoot {:.2}%, final yaw {:.3}°",
            overshoot[k] * 100.0,
            last.attitude.yaw_rad.to_degrees()
        );
        assert!(saturated > 10, "the step does not saturate the rotors");
        assert!(
            t.samples
                .iter()
                .all(|s| s.throttles.iter().all(|d| (0.0..=1.0).contains(d))),
            "throttle outside [0, 1]"
        );
        if anti_windup {
            assert!(
                (last.attitude.yaw_rad - target).abs() < 0.5f64.to_radians(),
                "settles at {}°",
                last.attitude.yaw_rad.to_degrees()
            );
        }
    }
    assert!(
        overshoot[0] < 0.05,
        "overshoot with anti-windup {:.2}%",
        overshoot[0] * 100.0
    );
    assert!(
        overshoot[1] > 2.0 * overshoot[0].max(0.005),
        "windup does not show: {overshoot:?}"
    );
}

/// `reaches_ground` skips the per-primitive lowest point while the centre of mass is higher
/// than the geometry's reach; it must still say exactly what `lowest_point_m <= 0` says. Over
/// a grid of tilts up to 180° and heights from -0.1 to 0.3 m (the reference airframe reaches
/// about 0.2 m from its centre of mass), the two agree everywhere, and the lowest point never
/// lies farther below the centre of mass than the reach (a geometric bound, so no tolerance).
#[test]
fn reaches_ground_agrees_with_the_lowest_point_at_every_tilt_and_height() {
    for af in [reference(), cf2x()] {
        let geometry = CollisionGeometry::new(&af);
        let mut deepest_m: f64 = 0.0;
        let mut near_misses = 0;
        for i in 0..=24 {
            for j in 0..=12 {
                for k in 0..=40 {
                    let mut s = State::at_rest(Vector3::new(0.0, 0.0, -0.1 + 0.01 * k as f64));
                    s.attitude.roll_rad =
                        -std::f64::consts::PI + i as f64 * std::f64::consts::PI / 12.0;
                    s.attitude.pitch_rad = -1.5 + j as f64 * 0.25;
                    let lowest = geometry.lowest_point_m(&s).expect("collision geometry");
                    deepest_m = deepest_m.max(s.position_earth_m.z - lowest);
                    let exact = lowest <= 0.0;
                    assert_eq!(geometry.reaches_ground(&s), exact, "{} at {s:?}", af.name);
                    near_misses += usize::from(!exact && lowest < 0.01);
                }
            }
        }
        // The grid does probe the boundary: states whose lowest point is within 1 cm of z = 0.
        assert!(near_misses > 50, "{}: {near_misses} near misses", af.name);
        println!(
            "{}: deepest point {deepest_m:.4} m below the centre of mass, reach {:.4} m",
            af.name,
            geometry.reach_m()
        );
        assert!(deepest_m <= geometry.reach_m(), "{}", af.name);
    }
}
