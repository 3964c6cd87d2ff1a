//! Motor lag: the rotor speeds as model state, `ω̇_i = (ω_cmd,i - ω_i)/τ_i` with
//! `ω_cmd,i = ω_max,i √δ_i` (RotorPy `vehicles/multirotor.py`, its `rotor_speed_dot`; the
//! spin-down constant may differ, as in PX4's gazebo motor model).
//!
//! [`WithMotors`] adds the four speeds to any [`Analytic`] model: RK4 integrates them with the
//! body, and the body's forces see them through [`StepInput::rotor_speeds_radps`]. The rapier
//! model steps them with [`MotorLag::step_exact`] beside its rigid body.

use super::{Analytic, ModelKind, StepInput};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::frames::State;
use crate::integrate::OdeSystem;
use nalgebra::{Vector3, Vector4};
use std::ops::{Add, Mul};

/// One motor: its top speed and time constants.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Motor {
    max_speed_radps: f64,
    up_s: f64,
    down_s: f64,
}

/// How the commanded speed follows the throttle.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Command {
    /// `ω_cmd = ω_max √δ`.
    Steady,
    /// Its tangent at hover trim, `ω_0 + (ω_0 / 2δ_0)(δ - δ_0)`, for the linear model.
    Tangent {
        trim: Throttles,
        speeds0_radps: [f64; N_ROTORS],
    },
}

/// The first-order lag of the four motors of an airframe.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorLag {
    motors: [Motor; N_ROTORS],
    command: Command,
}

impl MotorLag {
    /// The motors of `airframe`, when it has motor dynamics (some rotor's time constant > 0,
    /// every rotor with a `max_speed_radps`).
    pub fn new(airframe: &Airframe) -> Option<Self> {
        if !airframe.has_motor_dynamics() {
            return None;
        }
        let mut motors = [Motor {
            max_speed_radps: 0.0,
            up_s: 0.0,
            down_s: 0.0,
        }; N_ROTORS];
        for (m, r) in motors.iter_mut().zip(&airframe.rotors) {
            *m = Motor {
                max_speed_radps: r.max_speed_radps?,
                up_s: r.motor_time_constant_s,
                down_s: r.motor_time_constant_down_s,
            };
        }
        Some(Self {
            motors,
            command: Command::Steady,
        })
    }

    /// The motors linearised about hover trim, for the linear model: the commanded speed is
    /// the tangent of `ω_max √δ` at trim, and the spin-up time constant acts both ways (the
    /// switch between the two constants at `ω = ω_cmd` has no derivative).
    pub fn linearized(airframe: &Airframe) -> Option<Self> {
        let mut lag = Self::new(airframe)?;
        let trim = airframe.hover_trim();
        let speeds0_radps = airframe.steady_speeds_radps(&trim)?;
        for m in &mut lag.motors {
            m.down_s = m.up_s;
        }
        lag.command = Command::Tangent {
            trim,
            speeds0_radps,
        };
        Some(lag)
    }

    /// The commanded speeds for `throttles`, rad/s.
    #[inline]
    pub fn command_radps(&self, throttles: &Throttles) -> [f64; N_ROTORS] {
        let mut out = [0.0; N_ROTORS];
        for (i, m) in self.motors.iter().enumerate() {
            out[i] = match &self.command {
                Command::Steady => m.max_speed_radps * throttles[i].max(0.0).sqrt(),
                Command::Tangent {
                    trim,
                    speeds0_radps,
                } => {
                    let w0 = speeds0_radps[i];
                    w0 + w0 / (2.0 * trim[i]) * (throttles[i] - trim[i])
                }
            };
        }
        out
    }

    /// The speeds the rotors turn at: the state for a motor that lags, the command for one
    /// with time constant 0.
    #[inline]
    pub fn effective_radps(
        &self,
        speeds_radps: &[f64; N_ROTORS],
        throttles: &Throttles,
    ) -> [f64; N_ROTORS] {
        let cmd = self.command_radps(throttles);
        let mut out = *speeds_radps;
        for (i, m) in self.motors.iter().enumerate() {
            if m.up_s == 0.0 {
                out[i] = cmd[i];
            }
        }
        out
    }

    /// `ω̇ = (ω_cmd - ω)/τ`, τ the spin-up or spin-down constant (0 for a motor without lag).
    #[inline]
    pub fn derivative(
        &self,
        speeds_radps: &[f64; N_ROTORS],
        throttles: &Throttles,
    ) -> Vector4<f64> {
        let cmd = self.command_radps(throttles);
        let mut d = Vector4::zeros();
        for (i, m) in self.motors.iter().enumerate() {
            let tau = if cmd[i] > speeds_radps[i] {
                m.up_s
            } else {
                m.down_s
            };
            if tau > 0.0 {
                d[i] = (cmd[i] - speeds_radps[i]) / tau;
            }
        }
        d
    }

    /// The throttle whose commanded speed is `speed_radps` for motor `i` (the inverse of
    /// [`Self::command_radps`]), clamped to [0, 1].
    fn throttle_for_radps(&self, i: usize, speed_radps: f64) -> f64 {
        let d = match &self.command {
            Command::Steady => (speed_radps / self.motors[i].max_speed_radps).powi(2),
            Command::Tangent {
                trim,
                speeds0_radps,
            } => {
                let w0 = speeds0_radps[i];
                trim[i] + (speed_radps - w0) * 2.0 * trim[i] / w0
            }
        };
        d.clamp(0.0, 1.0)
    }

    /// The speeds after `dt_s` with `throttles` held: `ω_cmd + (ω - ω_cmd) e^(-dt/τ)`, exact for
    /// a held command (the speed approaches it without crossing, so one constant serves the
    /// whole step).
    #[inline]
    pub fn step_exact(
        &self,
        speeds_radps: &[f64; N_ROTORS],
        throttles: &Throttles,
        dt_s: f64,
    ) -> [f64; N_ROTORS] {
        let cmd = self.command_radps(throttles);
        let mut out = cmd;
        for (i, m) in self.motors.iter().enumerate() {
            let tau = if cmd[i] > speeds_radps[i] {
                m.up_s
            } else {
                m.down_s
            };
            if tau > 0.0 {
                out[i] = cmd[i] + (speeds_radps[i] - cmd[i]) * (-dt_s / tau).exp();
            }
        }
        out
    }
}

/// A controller's view of the motors at its period `dt_s`: the throttles that take the
/// rotors toward the speeds it asks for as motors of time constant `target_s` would, and the
/// speeds they reach, with every `e^(-dt/τ)` computed once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorCompensator {
    lag: MotorLag,
    /// Per motor, spinning up then down: `(1 - e^(-dt/τ_t)) / (1 - e^(-dt/τ))`, 1 for a motor
    /// as fast as the target or faster.
    gain: [[f64; 2]; N_ROTORS],
    /// Per motor, up then down: `e^(-dt/τ)` (0 without lag).
    decay: [[f64; 2]; N_ROTORS],
}

impl MotorCompensator {
    /// The compensator of `lag` at period `dt_s`, toward motors of `target_s` (> 0).
    pub fn new(lag: MotorLag, target_s: f64, dt_s: f64) -> Self {
        let reach = 1.0 - (-dt_s / target_s).exp();
        let decay_of = |tau: f64| if tau > 0.0 { (-dt_s / tau).exp() } else { 0.0 };
        let gain_of = |tau: f64| {
            if tau > target_s {
                reach / (1.0 - decay_of(tau))
            } else {
                1.0
            }
        };
        Self {
            gain: lag.motors.map(|m| [gain_of(m.up_s), gain_of(m.down_s)]),
            decay: lag.motors.map(|m| [decay_of(m.up_s), decay_of(m.down_s)]),
            lag,
        }
    }

    /// The throttles that take the rotors from `speeds_radps` toward `desired_radps` over one
    /// period as motors of the target time constant would: the inverse of the exact step,
    /// `ω_cmd = ω + (ω_d - ω) (1 - e^(-dt/τ_t)) / (1 - e^(-dt/τ))`, held within [0, ω_max].
    pub fn throttles(
        &self,
        speeds_radps: &[f64; N_ROTORS],
        desired_radps: &[f64; N_ROTORS],
    ) -> Throttles {
        let mut out = [0.0; N_ROTORS];
        for (i, m) in self.lag.motors.iter().enumerate() {
            let (w, w_d) = (speeds_radps[i], desired_radps[i]);
            let gain = self.gain[i][usize::from(w_d <= w)];
            let command = if gain == 1.0 {
                w_d
            } else {
                (w + gain * (w_d - w)).clamp(0.0, m.max_speed_radps)
            };
            out[i] = self.lag.throttle_for_radps(i, command);
        }
        out
    }

    /// The speeds after one period with `throttles` held: [`MotorLag::step_exact`] with its
    /// exponentials computed once.
    pub fn step(&self, speeds_radps: &[f64; N_ROTORS], throttles: &Throttles) -> [f64; N_ROTORS] {
        let cmd = self.lag.command_radps(throttles);
        let mut out = cmd;
        for (i, m) in self.lag.motors.iter().enumerate() {
            let up = cmd[i] > speeds_radps[i];
            let tau = if up { m.up_s } else { m.down_s };
            if tau > 0.0 {
                out[i] = cmd[i] + (speeds_radps[i] - cmd[i]) * self.decay[i][usize::from(!up)];
            }
        }
        out
    }

    /// The speeds asked for by `throttles`: the motor model's commanded speeds.
    pub fn command_radps(&self, throttles: &Throttles) -> [f64; N_ROTORS] {
        self.lag.command_radps(throttles)
    }
}

/// The speeds a model starts with: those of hover trim (the vehicle flying, as RotorPy's
/// examples start), rad/s.
pub fn hover_speeds_radps(airframe: &Airframe) -> Option<[f64; N_ROTORS]> {
    airframe.steady_speeds_radps(&airframe.hover_trim())
}

/// A model vector with the four rotor speeds after it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WithSpeeds<V> {
    /// The body's vector.
    pub body: V,
    /// Rotor speeds, rad/s.
    pub speeds_radps: Vector4<f64>,
}

impl<V: Add<Output = V>> Add for WithSpeeds<V> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self {
            body: self.body + o.body,
            speeds_radps: self.speeds_radps + o.speeds_radps,
        }
    }
}

impl<V: Mul<f64, Output = V>> Mul<f64> for WithSpeeds<V> {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self {
            body: self.body * k,
            speeds_radps: self.speeds_radps * k,
        }
    }
}

/// An analytic model whose rotor speeds lag their command.
#[derive(Debug, Clone)]
pub struct WithMotors<S> {
    /// The body's equations, which see the rotor speeds.
    pub body: S,
    motors: MotorLag,
    initial_radps: [f64; N_ROTORS],
}

impl<S> WithMotors<S> {
    /// `body` driven through `motors`, the rotors starting at `initial_radps`.
    pub fn new(body: S, motors: MotorLag, initial_radps: [f64; N_ROTORS]) -> Self {
        Self {
            body,
            motors,
            initial_radps,
        }
    }
}

fn array_of(v: &Vector4<f64>) -> [f64; N_ROTORS] {
    [v[0], v[1], v[2], v[3]]
}

impl<S: Analytic> OdeSystem for WithMotors<S> {
    type Vector = WithSpeeds<S::Vector>;
    type Input = StepInput;

    #[inline]
    fn derivative(&self, t_s: f64, x: &Self::Vector, u: &StepInput) -> Self::Vector {
        let speeds = array_of(&x.speeds_radps);
        let body_input = StepInput {
            rotor_speeds_radps: Some(self.motors.effective_radps(&speeds, &u.throttles)),
            // The speeds move within the step: the forces are evaluated at each stage.
            affine_wrench: None,
            ..*u
        };
        WithSpeeds {
            body: self.body.derivative(t_s, &x.body, &body_input),
            speeds_radps: self.motors.derivative(&speeds, &u.throttles),
        }
    }

    fn project(&self, x: &mut Self::Vector) {
        self.body.project(&mut x.body);
    }
}

impl<S: Analytic> Analytic for WithMotors<S>
where
    S::Vector: Send + Sync,
{
    fn kind(&self) -> ModelKind {
        self.body.kind()
    }
    fn wind_earth_mps(&self, t_s: f64) -> Vector3<f64> {
        self.body.wind_earth_mps(t_s)
    }
    fn set_interaction(&mut self, wrench: Option<crate::forces::BodyWrench>) {
        self.body.set_interaction(wrench);
    }
    fn vector_of(&self, state: &State) -> Self::Vector {
        WithSpeeds {
            body: self.body.vector_of(state),
            speeds_radps: Vector4::from(self.initial_radps),
        }
    }
    fn to_state(&self, x: &Self::Vector) -> State {
        self.body.to_state(&x.body)
    }
    fn specific_force_body_mps2(
        &self,
        t_s: f64,
        x: &Self::Vector,
        input: &StepInput,
    ) -> Vector3<f64> {
        let body_input = StepInput {
            rotor_speeds_radps: Some(
                self.motors
                    .effective_radps(&array_of(&x.speeds_radps), &input.throttles),
            ),
            affine_wrench: None,
            ..*input
        };
        self.body
            .specific_force_body_mps2(t_s, &x.body, &body_input)
    }
    fn rotor_speeds_radps(
        &self,
        x: &Self::Vector,
        throttles: &Throttles,
    ) -> Option<[f64; N_ROTORS]> {
        Some(
            self.motors
                .effective_radps(&array_of(&x.speeds_radps), throttles),
        )
    }
}
