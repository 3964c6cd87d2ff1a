//! quadsim: quadrotor flight dynamics with the disturbance induced by the vehicle's own motion.
//!
//! One airframe description ([`airframe::Airframe`], read from URDF) feeds four models behind
//! one interface ([`models::Model`]):
//!
//! - [`models::RapierModel`]: the airframe as one `rapier3d-f64` rigid body, forces applied every step;
//! - [`models::FullModel`]: exact rigid-body 6-DOF equations (paper eqs 2-36), quaternion attitude;
//! - [`models::NonlinearModel`]: the paper's small-angle nonlinear model (eqs 37-48);
//! - [`models::LinearModel`]: the paper's state-space model (eq 61), `A` and `B` the Jacobian of `full`.
//!
//! `rapier` and `full` take their forces from one list ([`forces::Forces`]). A
//! [`sim::Simulator`] steps any model; runs stream their samples into [`sim::SampleSink`]s.
//! Conventions (earth and body z up, Z-Y-X Euler angles, rotor numbering) follow
//! `docs/model-notes.md`; the README and `docs/` are the manual.
//!
//! ```
//! use quadsim::airframe::Airframe;
//! use quadsim::frames::State;
//! use quadsim::input::{Channel, InputSchedule, Pulse};
//! use quadsim::models::{build, ModelKind, ModelOptions};
//! use quadsim::sim::{run, RunOptions};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/quadrotor.urdf");
//! let af = Airframe::from_urdf(path)?;
//! // Hover trim m g / (4 f_tδ) = 1.2 * 9.81 / 32 on every rotor.
//! assert!((af.hover_trim()[0] - 0.367875).abs() < 1e-12);
//!
//! let options = RunOptions::default().with(|o| (o.dt_s, o.duration_s, o.sample_s) = (0.001, 1.0, 0.01));
//! let pulse = Pulse { channel: Channel::Yaw, start_s: 0.0, duration_s: 0.1, amplitude: 0.02 };
//! let schedule = InputSchedule::new(&af, &[pulse], options.dt_s)?;
//! let start = State::at_rest(nalgebra::Vector3::new(0.0, 0.0, 10.0));
//! let mut model = build(ModelKind::Full, &af, &start, &ModelOptions::default());
//! let trajectory = run(model.as_mut(), &schedule, &options)?;
//! // No yaw damping: after the pulse r = τ_zδ δ_y T / I_z.
//! let r = trajectory.samples[trajectory.samples.len() - 1].state.rates_body_radps.z;
//! assert!((r - 0.128 * 0.02 * 0.1 / 0.026).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

/// `with` on an option struct, which is `#[non_exhaustive]` (a new option is not a breaking
/// change) and so cannot be written as a struct literal outside the crate:
/// `RunOptions::default().with(|o| o.duration_s = 2.0)`.
macro_rules! with_options {
    ($name:ident $(<$lt:lifetime>)?) => {
        impl$(<$lt>)? $name$(<$lt>)? {
            /// These options, changed by `change`: `Self::default().with(|o| o.field = value)`.
            #[must_use]
            pub fn with(mut self, change: impl FnOnce(&mut Self)) -> Self {
                change(&mut self);
                self
            }
        }
    };
}

pub mod airframe;
pub mod control;
pub mod flightlog;
pub mod forces;
pub mod frames;
pub mod input;
pub mod integrate;
pub mod models;
pub mod prelude;
pub mod report;
pub mod scenario;
pub mod sensors;
pub mod sim;
pub mod sweep;
pub mod tasks;
mod text;
pub mod trajectory;
pub mod wind;
pub mod world;

/// The README's and the docs' Rust examples, run as doctests.
#[cfg(doctest)]
mod docs {
    #[doc = include_str!("../README.md")]
    mod readme {}
    #[doc = include_str!("../docs/architecture.md")]
    mod architecture {}
    #[doc = include_str!("../docs/benchmarks.md")]
    mod benchmarks {}
    #[doc = include_str!("../docs/control.md")]
    mod control {}
    #[doc = include_str!("../docs/conventions.md")]
    mod conventions {}
    #[doc = include_str!("../docs/effects.md")]
    mod effects {}
    #[doc = include_str!("../docs/flightlog.md")]
    mod flightlog {}
    #[doc = include_str!("../docs/gym-pybullet-drones.md")]
    mod gym_pybullet_drones {}
    #[doc = include_str!("../docs/model-notes.md")]
    mod model_notes {}
    #[doc = include_str!("../docs/models.md")]
    mod models {}
    #[doc = include_str!("../docs/python.md")]
    mod python {}
    #[doc = include_str!("../docs/replay.md")]
    mod replay {}
    #[doc = include_str!("../docs/scenarios.md")]
    mod scenarios {}
    #[doc = include_str!("../docs/sweeps.md")]
    mod sweeps {}
    #[doc = include_str!("../docs/urdf.md")]
    mod urdf {}
    #[doc = include_str!("../docs/validation.md")]
    mod validation {}
    #[doc = include_str!("../docs/world.md")]
    mod world {}
}

/// The linear-algebra crate of every vector and matrix in the API.
pub use nalgebra;
