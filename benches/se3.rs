//! What the SE(3) controller and the minimum-snap sample cost against a `full` step: per
//! 1 ms step, `full` alone at trim; `full` with the cascaded PID holding hover (updated every
//! step, its worst case); `full` with the SE(3) controller on a minimum-snap course, the
//! trajectory sampled and the controller updated every step. Issue 34 asks that the SE(3)
//! controller and the sample add at most 20% to a closed-loop `full` step: compare
//! `se3_course/full` against `pid_hold/full` in one run (the machine is shared; ratios hold),
//! and against `pid_course/full`, the PID on the same course with its reference sampled.
//! Each bench checks after its timing loop that the vehicle did what its name says.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::control::{
    CascadedPid, Controller, Measurement, PidGains, Reference, Se3Controller, Se3Gains,
};
use quadsim::frames::State;
use quadsim::models::{build, ModelKind, ModelOptions};
use quadsim::sim::Simulator;
use quadsim::trajectory::{MinSnap, Timing};

/// Steps of one episode (10 s simulated), then start again: every measured step is one of
/// the flight the bench names.
const EPISODE: u64 = 10_000;

fn measured(state: State) -> Measurement {
    Measurement {
        state,
        specific_force_body_mps2: None,
        rotor_speeds_radps: None,
        contact: None,
    }
}

fn bench_se3(c: &mut Criterion) {
    let af = Airframe::builtin("quadrotor").expect("built in");
    let aloft = State::at_rest(Vector3::new(0.0, 0.0, 10.0));
    let trim = af.hover_trim();
    let full = || {
        Simulator::new(
            build(ModelKind::Full, &af, &aloft, &ModelOptions::default()),
            0.001,
        )
        .expect("dt")
    };
    let mut group = c.benchmark_group("closed_loop");
    let mut sim = full();
    group.bench_function("open_loop/full", |b| {
        b.iter(|| {
            if sim.steps() == EPISODE {
                sim.reset(&aloft);
            }
            sim.step(black_box(&trim)).expect("step")
        })
    });
    assert!((sim.state().position_earth_m - aloft.position_earth_m).norm() < 1e-6);

    let mut sim = full();
    let mut pid = CascadedPid::new(&af, PidGains::default());
    let hold = Reference::hold(aloft.position_earth_m, 0.0);
    group.bench_function("pid_hold/full", |b| {
        b.iter(|| {
            if sim.steps() == EPISODE {
                sim.reset(&aloft);
                pid.reset();
            }
            let t = sim.t_s();
            let d = pid.update(t, &measured(sim.state()), black_box(&hold));
            sim.step(&d).expect("step")
        })
    });
    assert!((sim.state().position_earth_m - aloft.position_earth_m).norm() < 1e-3);

    // A course of five waypoints at 1.5 m/s, 8 s long, then held: each episode flies it.
    let points: Vec<Vector3<f64>> = [
        [0.0, 0.0, 10.0],
        [3.0, 1.0, 10.5],
        [5.0, 4.0, 10.0],
        [2.0, 6.0, 10.5],
        [0.0, 3.0, 10.0],
    ]
    .iter()
    .map(|p| Vector3::from(*p))
    .collect();
    let traj = MinSnap::new(&points, None, &Timing::Speed(1.5), 7).expect("trajectory");
    // The PID on the same course, its reference sampled every step as the SE(3) one's: what
    // the SE(3) controller costs over the PID in the same flight.
    let mut sim = full();
    let mut pid = CascadedPid::new(&af, PidGains::default());
    let mut worst_pid = 0.0f64;
    group.bench_function("pid_course/full", |b| {
        b.iter(|| {
            if sim.steps() == EPISODE {
                sim.reset(&aloft);
                pid.reset();
            }
            let t = sim.t_s();
            let reference = Reference::from_flat(&traj.sample(t));
            let d = pid.update(t, &measured(sim.state()), black_box(&reference));
            sim.step(&d).expect("step");
            if sim.steps() % 100 == 0 {
                let e = sim.state().position_earth_m - traj.sample(sim.t_s()).position_m;
                worst_pid = worst_pid.max(e.norm());
            }
        })
    });
    // The PID follows it too, more loosely (it feeds no jerk or snap forward): within 50 cm.
    assert!(worst_pid < 0.5, "the PID left the course by {worst_pid} m");
    let mut sim = full();
    let mut se3 = Se3Controller::new(&af, Se3Gains::default());
    let mut worst = 0.0f64;
    group.bench_function("se3_course/full", |b| {
        b.iter(|| {
            if sim.steps() == EPISODE {
                sim.reset(&aloft);
            }
            let t = sim.t_s();
            let f = traj.sample(t);
            let reference = Reference::from_flat(&f);
            let d = se3.update(t, &measured(sim.state()), black_box(&reference));
            sim.step(&d).expect("step");
            // The check, every 100th step (a sample is part of what is timed; the check's
            // own is not).
            if sim.steps() % 100 == 0 {
                let e = sim.state().position_earth_m - traj.sample(sim.t_s()).position_m;
                worst = worst.max(e.norm());
            }
        })
    });
    group.finish();
    // It flew the course: within 5 cm of it throughout (1.5 m/s, the SE(3) controller's
    // reach on this airframe is about 2 cm RMS).
    assert!(worst < 0.05, "left the course by {worst} m");
}

criterion_group!(benches, bench_se3);
criterion_main!(benches);
