//! Scenarios: a file format for runs ([`Scenario`]), the scenarios built into the binary, and
//! the runner that checks a scenario against its airframe and steps its models in lockstep.

mod builtin;
mod file;
mod runner;

pub use builtin::{AirframeSource, BUILTIN_AIRFRAMES, BUILTIN_SCENARIOS, REFERENCE_AIRFRAME};
pub use file::{
    AttitudeDeg, ControllerChoice, ControllerKind, ControllerPlan, ControllerSpec, GroundSpec,
    GustSpec, ImuSpec, LineSpec, LoopSpec, LqrSpec, MotorsSpec, Overrides, PathSpec, PoseSpec,
    PulseSpec, Scenario, ScenarioError, ScenarioFile, SensorsSpec, SetpointSpec, StateValues,
    WindSpec, STATE_NAMES,
};
pub use runner::{Hooks, ModelRun, Outcome, Prepared};
