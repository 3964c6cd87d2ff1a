//! One step of each model on the reference airframe, in hover with a small roll input so that
//! every force term is live. Targets (issue 2): an RK4 step of `full` under 1 µs; a `rapier`
//! step with rotor forces within 1.5x of a bare rapier step of the same body.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use quadsim::models::{build, Model, ModelKind, RapierModel, RapierOptions};
use quadsim::{airframe, State};

fn reference() -> quadsim::Airframe {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/quadrotor.urdf");
    airframe::urdf::load(&path).expect("reference airframe")
}

fn bench_steps(c: &mut Criterion) {
    let af = reference();
    let start = State::at_rest(Vector3::new(0.0, 0.0, 10.0));
    let trim = af.hover_trim();
    let throttles = [
        trim[0] - 0.001,
        trim[1] - 0.001,
        trim[2] + 0.001,
        trim[3] + 0.001,
    ];
    let dt = 0.001;
    for kind in ModelKind::ALL {
        let mut model = build(kind, &af, &start);
        c.bench_function(&format!("step/{kind}"), |b| {
            b.iter(|| model.step(black_box(&throttles), black_box(dt)))
        });
    }
    let mut bare = RapierModel::new(
        &af,
        &start,
        RapierOptions {
            rotor_forces: false,
            ..RapierOptions::default()
        },
    );
    c.bench_function("step/rapier_bare", |b| {
        b.iter(|| bare.step(black_box(&throttles), black_box(dt)))
    });
}

criterion_group!(benches, bench_steps);
criterion_main!(benches);
