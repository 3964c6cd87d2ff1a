//! The four dynamics models behind one interface, and the ground contact they report.
//!
//! Every model takes the four throttles, held constant over a step, and reports the same
//! [`State`]. The analytic models are [`OdeSystem`](crate::integrate::OdeSystem)s stepped by
//! RK4 through `Integrated`; the rapier model steps its own physics world. `rapier` and
//! `full` take their forces from one [`Forces`] list; the linear model's `A` and `B` are the
//! Jacobian of `full` ([`linearize`]). A new model implements [`Model`] and gets a
//! [`ModelKind`].

mod analytic;
mod full;
mod geometry;
mod glam;
mod linear;
mod motors;
mod nonlinear;
mod rapier;

pub use analytic::Analytic;
pub(crate) use analytic::{Integrated, StepInput};
pub use full::{BodyAccelerations, FullModel, FullVector};
pub(crate) use geometry::collision_shape;
pub use geometry::CollisionGeometry;
pub(crate) use glam::{pose_to_rapier, vec_from_rapier};
pub use linear::{
    linearize, linearize_with_motors, LinearModel, MatrixA, MatrixA16, MatrixB, MatrixB16,
};
pub use motors::{hover_speeds_radps, MotorCompensator, MotorLag, WithMotors, WithSpeeds};
pub use nonlinear::NonlinearModel;
pub(crate) use rapier::{insert_ground, new_world, RapierBody};
pub use rapier::{GroundOptions, RapierModel, RapierOptions};

use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::forces::{BodyWrench, ForceOptions, Forces};
use crate::frames::State;
use crate::wind::WindField;
use std::fmt;
use std::str::FromStr;

/// Ground contact of a model that has a ground.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Contact {
    /// Some collider touches the ground.
    pub in_contact: bool,
    /// Total normal force from the ground, N.
    pub normal_force_n: f64,
    /// Depth of the deepest collider point below the ground, m (0 when above).
    pub penetration_m: f64,
}

/// Ground-contact figures gathered at every step (not only at samples).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactStats {
    /// Time of the first step that ends in contact after one that did not (a landing; a run
    /// that starts on the ground has none until it leaves it), s.
    pub touchdown_t_s: Option<f64>,
    /// Speed of the centre of mass at the step before that, m/s.
    pub touchdown_speed_mps: Option<f64>,
    /// Largest total normal force, N.
    pub peak_force_n: f64,
    /// Deepest penetration of any collider, m.
    pub max_penetration_m: f64,
}

/// A quadrotor model that can be stepped. `Send`, so that runs can go to other threads.
pub trait Model: Send + Sync {
    /// Which model this is.
    fn kind(&self) -> ModelKind;
    /// The current state.
    fn state(&self) -> State;
    /// Advance from time `t_s` by `dt_s` seconds with `throttles` held constant.
    fn step(&mut self, t_s: f64, throttles: &Throttles, dt_s: f64);
    /// `n` steps of `dt_s` from `t_s` with `throttles` held. The same as `n` calls of
    /// [`Model::step`], except that a model may skip the work of reporting its state between
    /// them: the reported yaw is then unwrapped once per call, so a yaw that turns more than π
    /// within one call is not followed.
    fn step_n(&mut self, t_s: f64, throttles: &Throttles, dt_s: f64, n: u64) {
        for k in 0..n {
            self.step(t_s + k as f64 * dt_s, throttles, dt_s);
        }
    }
    /// Start again from `state` (at rest on the ground, in the air, anywhere).
    fn reset(&mut self, state: &State);
    /// Sets the push of a world's other vehicles on this one (their downwash), body axes,
    /// held over the next steps (`None`: none). `rapier` and `full` add it to their force
    /// list's sum; the small-angle models, which fly each vehicle alone, ignore it (default).
    fn set_interaction(&mut self, _wrench: Option<BodyWrench>) {}
    /// Ground contact after the last step; `None` for models without a ground.
    fn contact(&self) -> Option<Contact> {
        None
    }
    /// The wind this model flies through at `t_s`, earth frame, m/s (default none).
    fn wind_earth_mps(&self, _t_s: f64) -> nalgebra::Vector3<f64> {
        nalgebra::Vector3::zeros()
    }
    /// What an accelerometer at the centre of mass reads now: the acceleration less gravity,
    /// body axes, m/s² (`+g` along body z at hover, 0 in free fall). The analytic models
    /// evaluate their forces at the current state with `throttles`; rapier reports the force
    /// it integrated over the last step (with `throttles` only before the first).
    fn specific_force_body_mps2(&self, t_s: f64, throttles: &Throttles) -> nalgebra::Vector3<f64>;
    /// Rotor speeds now, rad/s, for airframes whose every rotor has a `max_speed_radps`: the
    /// motor-lag state, or for a motor without lag the steady `ω_max √δ` of `throttles`, those
    /// applied from now on (default none).
    fn rotor_speeds_radps(&self, _throttles: &Throttles) -> Option<[f64; N_ROTORS]> {
        None
    }
}

/// A borrowed model steps like the model itself (so a [`Simulator`](crate::sim::Simulator)
/// can run a model it does not own).
impl<T: Model + ?Sized> Model for &mut T {
    fn kind(&self) -> ModelKind {
        (**self).kind()
    }
    fn state(&self) -> State {
        (**self).state()
    }
    fn step(&mut self, t_s: f64, throttles: &Throttles, dt_s: f64) {
        (**self).step(t_s, throttles, dt_s)
    }
    fn step_n(&mut self, t_s: f64, throttles: &Throttles, dt_s: f64, n: u64) {
        (**self).step_n(t_s, throttles, dt_s, n)
    }
    fn reset(&mut self, state: &State) {
        (**self).reset(state)
    }
    fn set_interaction(&mut self, wrench: Option<BodyWrench>) {
        (**self).set_interaction(wrench)
    }
    fn contact(&self) -> Option<Contact> {
        (**self).contact()
    }
    fn wind_earth_mps(&self, t_s: f64) -> nalgebra::Vector3<f64> {
        (**self).wind_earth_mps(t_s)
    }
    fn rotor_speeds_radps(&self, throttles: &Throttles) -> Option<[f64; N_ROTORS]> {
        (**self).rotor_speeds_radps(throttles)
    }
    fn specific_force_body_mps2(&self, t_s: f64, throttles: &Throttles) -> nalgebra::Vector3<f64> {
        (**self).specific_force_body_mps2(t_s, throttles)
    }
}

/// The four models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    /// rapier3d-f64 rigid body.
    Rapier,
    /// Exact rigid-body equations (eqs 2-36), quaternion attitude.
    Full,
    /// Small-angle nonlinear model (eqs 37-48).
    Nonlinear,
    /// State-space model (eq 61) with position states.
    Linear,
}

impl ModelKind {
    /// All four, in report order.
    pub const ALL: [ModelKind; 4] = [
        ModelKind::Rapier,
        ModelKind::Full,
        ModelKind::Nonlinear,
        ModelKind::Linear,
    ];

    /// The name used on the command line, in scenario files and in the CSV.
    pub fn name(&self) -> &'static str {
        match self {
            ModelKind::Rapier => "rapier",
            ModelKind::Full => "full",
            ModelKind::Nonlinear => "nonlinear",
            ModelKind::Linear => "linear",
        }
    }

    /// True for the models that assume small angles (nonlinear, linear).
    pub fn small_angle(&self) -> bool {
        matches!(self, ModelKind::Nonlinear | ModelKind::Linear)
    }
}

impl fmt::Display for ModelKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown model name.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("unknown model '{0}'; known models: rapier, full, nonlinear, linear")]
pub struct UnknownModel(pub String);

impl FromStr for ModelKind {
    type Err = UnknownModel;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        ModelKind::ALL
            .into_iter()
            .find(|k| k.name() == s.trim())
            .ok_or_else(|| UnknownModel(s.to_string()))
    }
}

/// What a model is built with besides its kind, airframe and start; the default is the
/// paper's setting: open air, still, the rotor forces alone.
#[derive(Debug, Clone, Default)]
#[non_exhaustive]
pub struct ModelOptions<'a> {
    /// The rapier world: substeps, gyroscopic term, ground plane (rapier only; default
    /// [`RapierOptions::default`]).
    pub rapier: RapierOptions,
    /// The optional forces of the list that `rapier` and `full` share, such as ground effect
    /// (default none; the small-angle models keep the paper's rotor forces alone).
    pub forces: ForceOptions,
    /// Wind that `rapier` and `full` fly through (default none: still air; the paper's
    /// small-angle models have no wind).
    pub wind: Option<&'a WindField>,
    /// The rotor speeds the model starts with, rad/s, for an airframe with motor lag
    /// (default none: those of hover trim, the vehicle flying). A flight log's replay starts
    /// them where the logged commands have driven them.
    pub rotor_speeds_radps: Option<[f64; N_ROTORS]>,
}

with_options!(ModelOptions<'a>);

/// Builds a model of `kind` for `airframe`, starting from `initial`, with `options`
/// (`&ModelOptions::default()`: the paper's open air).
pub fn build(
    kind: ModelKind,
    airframe: &Airframe,
    initial: &State,
    options: &ModelOptions<'_>,
) -> Box<dyn Model> {
    let rapier = options.rapier;
    let mut forces = Forces::new(airframe, options.forces);
    if let Some(w) = options.wind {
        forces = forces.with_wind(w.clone());
    }
    // With motor lag the analytic models gain the rotor speeds as state (the linear model
    // its tangent at trim); without, they are exactly the paper's.
    let lag = MotorLag::new(airframe);
    let start = options
        .rotor_speeds_radps
        .or_else(|| hover_speeds_radps(airframe))
        .unwrap_or([0.0; N_ROTORS]);
    fn boxed<S: Analytic + 'static>(
        system: S,
        lag: Option<MotorLag>,
        start: [f64; N_ROTORS],
        initial: &State,
    ) -> Box<dyn Model>
    where
        S::Vector: Send + Sync,
    {
        match lag {
            Some(m) => Box::new(Integrated::new(WithMotors::new(system, m, start), initial)),
            None => Box::new(Integrated::new(system, initial)),
        }
    }
    match kind {
        ModelKind::Rapier => {
            let mut model = RapierModel::with_forces(airframe, initial, rapier, forces);
            if let Some(speeds) = options.rotor_speeds_radps {
                model.start_rotor_speeds(speeds);
            }
            Box::new(model)
        }
        ModelKind::Full => boxed(
            FullModel::with_forces(airframe, forces),
            lag,
            start,
            initial,
        ),
        ModelKind::Nonlinear => boxed(NonlinearModel::new(airframe), lag, start, initial),
        ModelKind::Linear => boxed(
            LinearModel::about_hover(airframe, initial),
            MotorLag::linearized(airframe),
            start,
            initial,
        ),
    }
}
