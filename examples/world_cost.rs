//! Steps a world of N cf2x hovering at trim, for instruction counts under valgrind and a
//! real-time factor: `valgrind --tool=callgrind target/release/examples/world_cost rapier 64
//! 200` (`rapier` or `full`, N vehicles, steps at 1 kHz; add `downwash` for two layers 0.5 m
//! apart in height, with the downwash on). The per-vehicle-step cost is the difference
//! between two step counts divided by N. The vehicles stand 1 m apart on a square grid (the
//! upper layer, with `downwash`, 0.5 m to the side of the lower, so that both hover); at the
//! end every vehicle must still hover in place (1e-6 m, 1e-9 rad), or it fails. Wall-clock
//! figures are printed for information: the machine is shared.

use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::frames::State;
use quadsim::models::ModelKind;
use quadsim::world::{VehicleSpec, World, WorldOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let kind: ModelKind = args.next().unwrap_or_else(|| "rapier".into()).parse()?;
    let n: usize = args.next().map(|n| n.parse()).transpose()?.unwrap_or(64);
    let steps: u64 = args.next().map(|n| n.parse()).transpose()?.unwrap_or(200);
    let downwash = args.next().as_deref() == Some("downwash");
    let af = Airframe::builtin("cf2x")?;
    let side = (n as f64).sqrt().ceil() as usize;
    let vehicles: Vec<VehicleSpec> = (0..n)
        .map(|i| {
            let (row, col) = (i / side, i % side);
            let upper = downwash && i % 2 == 1;
            let x = col as f64 + if upper { 0.5 } else { 0.0 };
            let z = if upper { 2.5 } else { 2.0 };
            VehicleSpec {
                name: format!("cf{i}"),
                airframe: af.clone(),
                initial: State::at_rest(Vector3::new(x, row as f64, z)),
            }
        })
        .collect();
    let options = WorldOptions::default().with(|o| o.downwash = downwash);
    let mut world = World::new(kind, &vehicles, &[], &options)?;
    let trim = vec![af.hover_trim(); n];
    let dt = 0.001;
    let started = std::time::Instant::now();
    for k in 0..steps {
        world.step(k as f64 * dt, &trim, dt)?;
    }
    let wall = started.elapsed().as_secs_f64();
    let (mut drift, mut tilt) = (0.0f64, 0.0f64);
    for (v, s) in vehicles.iter().zip(world.states()) {
        drift = drift.max((s.position_earth_m - v.initial.position_earth_m).norm());
        tilt = tilt.max(s.attitude.roll_rad.abs().max(s.attitude.pitch_rad.abs()));
    }
    println!(
        "{kind}: {n} vehicles{}, {steps} steps, drift {drift:.3e} m, tilt {tilt:.3e} rad; {wall:.3} s wall, real-time factor {:.2}, {:.0} vehicle-steps/s",
        if downwash { " with downwash" } else { "" },
        steps as f64 * dt / wall,
        (n as u64 * steps) as f64 / wall
    );
    if !(drift < 1e-6 && tilt < 1e-9) {
        return Err("the vehicles did not hover in place".into());
    }
    Ok(())
}
