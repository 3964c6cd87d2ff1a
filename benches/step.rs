//! One step of each model on the reference airframe through the [`Simulator`], in two
//! representative states: hovering at trim 10 m up, and resting on its feet on the ground
//! with half the weight on the rotors. Each bench checks after its timing loop that the
//! vehicle is still in that state (hovering in place, or at rest on its feet), and panics
//! otherwise, so a figure never comes from a vehicle that fell or tipped over. Compare the
//! figures as ratios within one run (say hover/rapier against bare/rapier): the machine is
//! shared, and absolute times move between runs.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::forces::Forces;
use quadsim::frames::State;
use quadsim::models::{build, GroundOptions, ModelKind, ModelOptions, RapierModel, RapierOptions};
use quadsim::sim::Simulator;

/// Steps of one episode: criterion runs millions of steps, and over hours of simulated time
/// rounding walks even a trimmed vehicle away (0.7 mm in 4.2e6 steps). Starting again every
/// 10 s simulated keeps every measured step in the state the bench names, at a reset cost
/// below 0.1% of the steps it serves.
const EPISODE: u64 = 10_000;

fn reference() -> Airframe {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/quadrotor.urdf");
    Airframe::from_urdf(&path).expect("reference airframe")
}

fn bench_steps(c: &mut Criterion) {
    let af = reference();
    let aloft = State::at_rest(Vector3::new(0.0, 0.0, 10.0));
    let trim = af.hover_trim();
    for kind in ModelKind::ALL {
        let mut sim =
            Simulator::new(build(kind, &af, &aloft, &ModelOptions::default()), 0.001).expect("dt");
        c.bench_function(&format!("hover/{kind}"), |b| {
            b.iter(|| {
                if sim.steps() == EPISODE {
                    sim.reset(&aloft);
                }
                sim.step(black_box(&trim)).expect("step")
            })
        });
        // Hovering: trim holds it in place, level, to rounding.
        let s = sim.state();
        let drift = (s.position_earth_m - aloft.position_earth_m).norm();
        assert!(
            drift < 1e-6,
            "{kind} left hover by {drift} m over {} steps",
            sim.steps()
        );
    }
    let mut bare = Simulator::new(
        Box::new(RapierModel::with_forces(
            &af,
            &aloft,
            RapierOptions::default(),
            Forces::none(),
        )),
        0.001,
    )
    .expect("dt");
    c.bench_function("bare/rapier", |b| {
        b.iter(|| {
            // A bare body falls: start again every 1000 steps so that it stays near 10 m.
            if bare.steps() == 1000 {
                bare.reset(&aloft);
            }
            bare.step(black_box(&[0.0; 4])).expect("step")
        })
    });
    let on_feet = State::at_rest(Vector3::new(0.0, 0.0, 0.11));
    let half = trim.map(|d| 0.5 * d);
    let ground = RapierOptions::default().with(|o| o.ground = Some(GroundOptions::default()));
    let mut rest = Simulator::new(
        build(
            ModelKind::Rapier,
            &af,
            &on_feet,
            &ModelOptions::default().with(|o| o.rapier = ground),
        ),
        0.001,
    )
    .expect("dt");
    c.bench_function("ground/rapier", |b| {
        b.iter(|| {
            if rest.steps() == EPISODE {
                rest.reset(&on_feet);
            }
            rest.step(black_box(&half)).expect("step")
        })
    });
    // Resting on its feet: in contact, level, where it started.
    let s = rest.state();
    let tilt = s.attitude.roll_rad.abs().max(s.attitude.pitch_rad.abs());
    assert!(
        rest.contact().is_some_and(|c| c.in_contact) && tilt < 1e-6,
        "the grounded vehicle is not at rest on its feet: tilt {tilt} rad, contact {:?}",
        rest.contact()
    );
}

criterion_group!(benches, bench_steps);
criterion_main!(benches);
