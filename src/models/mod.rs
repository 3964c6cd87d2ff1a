//! The four dynamics models behind one interface.
//!
//! Every model takes the four throttles, held constant over a step, and reports the same
//! [`State`]. The analytic models are [`OdeSystem`]s stepped by [`Rk4`] through
//! [`Integrated`]; the rapier model steps its own physics world.

pub mod full;
pub mod linear;
pub mod nonlinear;
pub mod rapier;

pub use self::rapier::{
    ground_effect_factor, CollisionGeometry, GroundOptions, RapierModel, RapierOptions,
};
use crate::airframe::Airframe;
use crate::frames::{State, YawUnwrap};
use crate::integrate::{Integrator, OdeSystem, Rk4};
use crate::rotor::Throttles;
use std::fmt;
use std::str::FromStr;

/// A quadrotor model that can be stepped.
pub trait Model {
    /// Which model this is.
    fn kind(&self) -> ModelKind;
    /// The current state.
    fn state(&self) -> State;
    /// Advance by `dt_s` seconds with `throttles` held constant.
    fn step(&mut self, throttles: &Throttles, dt_s: f64);
    /// Ground contact after the last step; `None` for models without a ground.
    fn contact(&self) -> Option<crate::sim::Contact> {
        None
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

/// Builds a model of `kind` for `airframe`, starting from `initial` (rapier with its default
/// options: open air).
pub fn build(kind: ModelKind, airframe: &Airframe, initial: &State) -> Box<dyn Model> {
    build_with(kind, airframe, initial, RapierOptions::default())
}

/// As [`build`], with the rapier world's options (substeps, ground); the analytic models
/// ignore them.
pub fn build_with(
    kind: ModelKind,
    airframe: &Airframe,
    initial: &State,
    rapier: RapierOptions,
) -> Box<dyn Model> {
    match kind {
        ModelKind::Rapier => Box::new(RapierModel::new(airframe, initial, rapier)),
        ModelKind::Full => Box::new(Integrated::new(full::FullModel::new(airframe), initial)),
        ModelKind::Nonlinear => Box::new(Integrated::new(
            nonlinear::NonlinearModel::new(airframe),
            initial,
        )),
        ModelKind::Linear => Box::new(Integrated::new(
            linear::LinearModel::about_hover(airframe, initial),
            initial,
        )),
    }
}

/// An analytic model: an [`OdeSystem`] whose vector maps to and from [`State`].
pub trait Analytic: OdeSystem<Input = Throttles> {
    /// Which model this is.
    fn kind(&self) -> ModelKind;
    /// The model's vector for a state.
    fn vector_of(&self, state: &State) -> Self::Vector;
    /// The state for a model vector (yaw may be wrapped; [`Integrated`] unwraps it).
    fn to_state(&self, x: &Self::Vector) -> State;
}

/// An analytic model stepped by RK4.
#[derive(Debug, Clone)]
pub struct Integrated<S: Analytic> {
    /// The equations.
    pub system: S,
    x: S::Vector,
    reported: State,
    yaw: YawUnwrap,
}

impl<S: Analytic> Integrated<S> {
    /// Starts `system` at `initial`.
    pub fn new(system: S, initial: &State) -> Self {
        let x = system.vector_of(initial);
        Self {
            reported: system.to_state(&x),
            yaw: YawUnwrap::new(initial.attitude.yaw_rad),
            system,
            x,
        }
    }
}

impl<S: Analytic> Model for Integrated<S> {
    fn kind(&self) -> ModelKind {
        self.system.kind()
    }

    fn state(&self) -> State {
        self.reported
    }

    #[inline]
    fn step(&mut self, throttles: &Throttles, dt_s: f64) {
        self.x = Rk4.step(&self.system, &self.x, throttles, dt_s);
        let mut s = self.system.to_state(&self.x);
        s.attitude.yaw_rad = self.yaw.unwrap(s.attitude.yaw_rad);
        self.reported = s;
    }
}
