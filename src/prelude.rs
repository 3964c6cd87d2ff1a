//! The common imports in one line: `use quadsim::prelude::*;`.
//!
//! An airframe, a state, a model and its options, the stepper and runs, pulse schedules,
//! controllers and scenarios. Everything here keeps its one public path too.

pub use crate::airframe::{Airframe, Throttles};
pub use crate::control::{CascadedPid, Controller, LqrController, LqrDesign, Reference};
pub use crate::frames::{idx, EulerZyx, State};
pub use crate::input::{Channel, InputSchedule, Pulse};
pub use crate::models::{build, linearize, Model, ModelKind, ModelOptions, RapierOptions};
pub use crate::scenario::{Overrides, Scenario};
pub use crate::sim::{run, RunOptions, Simulator, Trajectory};
pub use nalgebra::Vector3;
