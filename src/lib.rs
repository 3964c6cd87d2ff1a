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
//!
//! ```
//! use quadsim::models::{build, ModelKind};
//! use quadsim::{airframe, run, Channel, InputSchedule, Pulse, RunOptions, State};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/quadrotor.urdf");
//! let af = airframe::urdf::load(path.as_ref())?;
//! // Hover trim m g / (4 f_tδ) = 1.2 * 9.81 / 32 on every rotor.
//! assert!((af.hover_trim()[0] - 0.367875).abs() < 1e-12);
//!
//! let options = RunOptions { dt_s: 0.001, duration_s: 1.0, sample_s: 0.01 };
//! let pulse = Pulse { channel: Channel::Yaw, start_s: 0.0, duration_s: 0.1, amplitude: 0.02 };
//! let schedule = InputSchedule::new(&af, &[pulse], options.dt_s)?;
//! let start = State::at_rest(nalgebra::Vector3::new(0.0, 0.0, 10.0));
//! let mut model = build(ModelKind::Full, &af, &start);
//! let trajectory = run(model.as_mut(), &schedule, &options)?;
//! // No yaw damping: after the pulse r = τ_zδ δ_y T / I_z.
//! let r = trajectory.samples[trajectory.samples.len() - 1].state.rates_body_radps.z;
//! assert!((r - 0.128 * 0.02 * 0.1 / 0.026).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod airframe;
pub mod control;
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
pub use sim::{
    run, run_with, Contact, ContactStats, Drive, RunError, RunOptions, Sample, Trajectory,
};
