//! quadsim: quadrotor flight dynamics with the disturbance induced by the vehicle's own motion.
//!
//! One airframe description ([`Airframe`], read from URDF in [`airframe::urdf`]) feeds four
//! models behind one interface ([`models::Model`]):
//!
//! - [`models::RapierModel`]: the airframe as one `rapier3d-f64` rigid body, rotor forces applied every step;
//! - [`models::full::FullModel`]: exact rigid-body 6-DOF equations (paper eqs 2-36), quaternion attitude;
//! - [`models::nonlinear::NonlinearModel`]: the paper's small-angle nonlinear model (eqs 37-48);
//! - [`models::linear::LinearModel`]: the paper's state-space model (eq 61), `A` and `B` from the airframe.
//!
//! Conventions (earth and body z up, Z-Y-X Euler angles, rotor numbering) follow
//! `docs/model-notes.md` of the project; see the README.

pub mod airframe;
pub mod frames;
pub mod input;
pub mod integrate;
pub mod models;
pub mod report;
pub mod rotor;
pub mod scenario;
pub mod sim;

pub use airframe::{Airframe, AirframeError, Rotor};
pub use frames::{EulerZyx, State};
pub use input::{Channel, InputError, InputSchedule, Pulse};
pub use models::{Model, ModelKind};
pub use rotor::Throttles;
pub use sim::{run, RunError, RunOptions, Sample, Trajectory};
