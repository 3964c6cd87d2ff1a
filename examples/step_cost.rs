//! Steps one model variant N times, for instruction counts under valgrind:
//! `valgrind --tool=callgrind target/release/examples/step_cost rapier 2000` (and `rapier_bare`,
//! `rapier_ground`: resting on the ground, `full`, ...). Instruction counts repeat exactly,
//! unlike wall-clock times on a shared machine.

use nalgebra::Vector3;
use quadsim::models::{build, GroundOptions, Model, ModelKind, RapierModel, RapierOptions};
use quadsim::{airframe, State};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let which = args.next().unwrap_or_else(|| "rapier".into());
    let steps: usize = args.next().map(|n| n.parse()).transpose()?.unwrap_or(2000);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/quadrotor.urdf");
    let af = airframe::urdf::load(&path)?;
    let start = State::at_rest(Vector3::new(0.0, 0.0, 10.0));
    let mut model: Box<dyn Model> = if which == "rapier_bare" {
        let options = RapierOptions {
            rotor_forces: false,
            ..RapierOptions::default()
        };
        Box::new(RapierModel::new(&af, &start, options))
    } else if which == "rapier_ground" {
        // On its feet (centre of mass 0.11 m up), throttles as below: contact every step.
        let on_feet = State::at_rest(Vector3::new(0.0, 0.0, 0.11));
        let options = RapierOptions {
            ground: Some(GroundOptions::default()),
            ..RapierOptions::default()
        };
        Box::new(RapierModel::new(&af, &on_feet, options))
    } else {
        build(which.parse::<ModelKind>()?, &af, &start)
    };
    let trim = af.hover_trim();
    let throttles = [
        trim[0] - 0.001,
        trim[1] - 0.001,
        trim[2] + 0.001,
        trim[3] + 0.001,
    ];
    for _ in 0..steps {
        model.step(&throttles, 0.001);
    }
    println!(
        "{which}: {steps} steps, final z {:.6} m",
        model.state().position_earth_m.z
    );
    Ok(())
}
