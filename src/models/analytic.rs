//! An analytic model (an ODE on a flat vector) stepped by RK4, behind the [`Model`] interface.

use super::{Model, ModelKind};
use crate::airframe::{Throttles, N_ROTORS};
use crate::forces::{AffineWrench, BodyWrench};
use crate::frames::{State, YawUnwrap};
use crate::integrate::{Integrator, OdeSystem, Rk4};
use nalgebra::Vector3;

/// What is held over one step: the throttles, and the wind sampled at the step's start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInput {
    /// Throttles, 0..1.
    pub throttles: Throttles,
    /// Wind, earth frame, m/s (zero for the paper's models, which have none).
    pub wind_earth_mps: Vector3<f64>,
    /// Rotor speeds, rad/s, where they are state ([`WithMotors`](super::WithMotors)); `None`:
    /// the steady speeds of the throttles.
    pub rotor_speeds_radps: Option<[f64; N_ROTORS]>,
    /// The force list as one affine map of the motion, where the model found it affine with
    /// these actuators held ([`Analytic::held`]); `None`: the list is evaluated at each stage.
    pub affine_wrench: Option<AffineWrench>,
}

impl StepInput {
    /// `throttles` held, in `wind_earth_mps`, at the throttles' steady rotor speeds.
    pub fn new(throttles: Throttles, wind_earth_mps: Vector3<f64>) -> Self {
        Self {
            throttles,
            wind_earth_mps,
            rotor_speeds_radps: None,
            affine_wrench: None,
        }
    }
}

/// An analytic model: an [`OdeSystem`] whose vector maps to and from [`State`].
pub trait Analytic: OdeSystem<Input = StepInput> + Send + Sync {
    /// Which model this is.
    fn kind(&self) -> ModelKind;
    /// The wind at `t_s`, earth frame, m/s (default none).
    fn wind_earth_mps(&self, _t_s: f64) -> Vector3<f64> {
        Vector3::zeros()
    }
    /// Sets the push of a world's other vehicles, body axes, held over the next steps
    /// (default: ignored, as the small-angle models, which fly alone, do).
    fn set_interaction(&mut self, _wrench: Option<BodyWrench>) {}
    /// The model's vector for a state.
    fn vector_of(&self, state: &State) -> Self::Vector;
    /// The state for a model vector (yaw may be wrapped; `Integrated` unwraps it).
    fn to_state(&self, x: &Self::Vector) -> State;
    /// What an accelerometer at the centre of mass reads at `x` under `input`: the
    /// acceleration less gravity, body axes, m/s² (`+g` up at hover, 0 in free fall).
    fn specific_force_body_mps2(
        &self,
        t_s: f64,
        x: &Self::Vector,
        input: &StepInput,
    ) -> Vector3<f64>;
    /// The input a step holds over its stages, from the step's `input` (default: as given).
    /// `full` and `nonlinear` fill in the rotors' steady speeds here, once per step, instead of
    /// each of RK4's four stages taking the same square roots (the values are the same), and
    /// `full` its affine force map. What it adds may depend on the throttles only, not on the
    /// wind or the time: `Integrated` keeps it while the throttles stay the same.
    #[inline]
    fn held(&self, input: StepInput) -> StepInput {
        input
    }
    /// The rotor speeds at `x` with `throttles` applied from now on, rad/s, for airframes
    /// whose every rotor has a `max_speed_radps` (default: none).
    fn rotor_speeds_radps(
        &self,
        _x: &Self::Vector,
        _throttles: &Throttles,
    ) -> Option<[f64; N_ROTORS]> {
        None
    }
}

/// An analytic model stepped by RK4.
#[derive(Debug, Clone)]
pub struct Integrated<S: Analytic> {
    /// The equations (after changing them, call `reset`: it drops the held input taken from
    /// them).
    pub system: S,
    x: S::Vector,
    reported: State,
    yaw: YawUnwrap,
    /// The last [`Analytic::held`] input, kept while the throttles stay the same (a controller
    /// holds them over several steps, an open-loop run for long stretches).
    held: Option<StepInput>,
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
            held: None,
        }
    }

    /// One RK4 step from `t_s` with `throttles` held: the held input is taken again only when
    /// the throttles changed (what `held` adds depends on them alone), and its wind is
    /// updated in place, so the input (with its affine map) is not copied per step.
    #[inline]
    fn advance(&mut self, t_s: f64, throttles: &Throttles, dt_s: f64) {
        if self.held.as_ref().is_none_or(|h| h.throttles != *throttles) {
            self.held = Some(
                self.system
                    .held(StepInput::new(*throttles, Vector3::zeros())),
            );
        }
        if let Some(input) = &mut self.held {
            input.wind_earth_mps = self.system.wind_earth_mps(t_s);
            self.x = Rk4.step(&self.system, t_s, &self.x, input, dt_s);
        }
    }
}

impl<S: Analytic> Model for Integrated<S>
where
    S::Vector: Send + Sync,
{
    fn kind(&self) -> ModelKind {
        self.system.kind()
    }

    fn state(&self) -> State {
        self.reported
    }

    #[inline]
    fn step(&mut self, t_s: f64, throttles: &Throttles, dt_s: f64) {
        self.advance(t_s, throttles, dt_s);
        let mut s = self.system.to_state(&self.x);
        s.attitude.yaw_rad = self.yaw.unwrap(s.attitude.yaw_rad);
        self.reported = s;
    }

    fn step_n(&mut self, t_s: f64, throttles: &Throttles, dt_s: f64, n: u64) {
        if n == 0 {
            return;
        }
        for k in 0..n {
            let t = t_s + k as f64 * dt_s;
            self.advance(t, throttles, dt_s);
        }
        // The state is reported once, at the end.
        let mut s = self.system.to_state(&self.x);
        s.attitude.yaw_rad = self.yaw.unwrap(s.attitude.yaw_rad);
        self.reported = s;
    }

    fn wind_earth_mps(&self, t_s: f64) -> Vector3<f64> {
        self.system.wind_earth_mps(t_s)
    }

    fn reset(&mut self, state: &State) {
        self.x = self.system.vector_of(state);
        self.reported = self.system.to_state(&self.x);
        self.yaw = YawUnwrap::new(state.attitude.yaw_rad);
        self.held = None;
    }

    fn rotor_speeds_radps(&self, throttles: &Throttles) -> Option<[f64; N_ROTORS]> {
        self.system.rotor_speeds_radps(&self.x, throttles)
    }

    fn set_interaction(&mut self, wrench: Option<BodyWrench>) {
        self.system.set_interaction(wrench);
    }

    fn specific_force_body_mps2(&self, t_s: f64, throttles: &Throttles) -> Vector3<f64> {
        let input = StepInput::new(*throttles, self.system.wind_earth_mps(t_s));
        self.system.specific_force_body_mps2(t_s, &self.x, &input)
    }
}
