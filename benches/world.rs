//! One step of a world of cf2x hovering at trim 1 m apart on a square grid: 1 vehicle, 64
//! and 1,000, on `rapier` (one physics world) and `full`, and 1,000 on `rapier` in two layers
//! 0.5 m apart with the downwash on (the upper layer 0.5 m to the side, so that all hover).
//! Each bench checks after its timing loop that every vehicle still hovers in place, and
//! panics otherwise. The figure of interest is the cost per vehicle-step, a step's time over
//! N, compared as ratios within one run (the machine is shared): 64 vehicles against 1.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::frames::State;
use quadsim::models::ModelKind;
use quadsim::world::{VehicleSpec, World, WorldOptions};

/// Steps of one episode before the world is built again: rounding walks even trimmed
/// vehicles away over hours of simulated time.
const EPISODE: u64 = 10_000;

fn grid(af: &Airframe, n: usize, downwash: bool) -> Vec<VehicleSpec> {
    let side = (n as f64).sqrt().ceil() as usize;
    (0..n)
        .map(|i| {
            let upper = downwash && i % 2 == 1;
            let x = (i % side) as f64 + if upper { 0.5 } else { 0.0 };
            VehicleSpec {
                name: format!("cf{i}"),
                airframe: af.clone(),
                initial: State::at_rest(Vector3::new(
                    x,
                    (i / side) as f64,
                    2.0 + if upper { 0.5 } else { 0.0 },
                )),
            }
        })
        .collect()
}

fn bench_worlds(c: &mut Criterion) {
    let af = Airframe::builtin("cf2x").expect("cf2x");
    let trim = af.hover_trim();
    let mut group = c.benchmark_group("world");
    group.sample_size(20);
    for (kind, n, downwash) in [
        (ModelKind::Rapier, 1, false),
        (ModelKind::Rapier, 64, false),
        (ModelKind::Full, 64, false),
        (ModelKind::Rapier, 1000, false),
        (ModelKind::Full, 1000, false),
        (ModelKind::Rapier, 1000, true),
    ] {
        let specs = grid(&af, n, downwash);
        let options = WorldOptions::default().with(|o| o.downwash = downwash);
        let build = || World::new(kind, &specs, &[], &options).expect("a world");
        let mut world = build();
        let u = vec![trim; n];
        let mut k = 0u64;
        let name = format!("{kind}/{n}{}", if downwash { "/downwash" } else { "" });
        group.bench_function(&name, |b| {
            b.iter(|| {
                if k == EPISODE {
                    world = build();
                    k = 0;
                }
                world.step(k as f64 * 0.001, &u, 0.001).expect("step");
                k += 1;
            })
        });
        for (v, s) in specs.iter().zip(world.states()) {
            let drift = (s.position_earth_m - v.initial.position_earth_m).norm();
            assert!(drift < 1e-6, "{name}: {} left hover by {drift} m", v.name);
        }
    }
    group.finish();
}

criterion_group!(benches, bench_worlds);
criterion_main!(benches);
