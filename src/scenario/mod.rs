//! Scenarios: a file format for runs ([`Scenario`]), the scenarios built into the binary, and
//! the runner that checks a scenario against its airframe and steps its models in lockstep.
//!
//! One file per table of the format, each with its spec, its conversion to runtime types and
//! its checks: `controller`, `wind`, `sensors`, `motors`, `pulses`; `file` holds the scenario
//! itself and `error` its errors. The tables' own types (`ScenarioFile`, `ControllerSpec`,
//! ...) stay inside: what the library hands out is the checked [`Scenario`], built from a file
//! or a built-in by name.

mod builtin;
mod controller;
mod de;
mod error;
mod file;
mod motors;
mod path;
mod prepare;
mod prepared;
mod pulses;
mod runner;
mod sensors;
mod state_values;
mod trajectory;
mod vehicles;
mod wind;
mod world;

pub use builtin::BUILTIN_SCENARIOS;
pub use controller::{ControllerChoice, ControllerPlan, LqrSpec};
pub use error::ScenarioError;
pub use file::{Overrides, Scenario, WorldPlan};
pub use motors::MotorsSpec;
pub use prepared::{Hooks, ModelRun, Outcome, Prepared, MAX_SAMPLES_HELD};
pub use state_values::{IntegralValues, StateValues};
pub use trajectory::TrajectorySpec;
pub use world::{
    PreparedWorld, Separation, VehicleOutcome, WorldModelRun, WorldOutcome, WorldSink,
};
