//! The data of a run: its options, samples, results and errors.

use crate::airframe::Throttles;
use crate::frames::State;
use crate::models::{Contact, ContactStats, ModelKind};
use crate::text::format_number as num;
use std::fmt;

/// The most steps one run may take: 1e9 (11.6 days at 1 ms, some hours of computing). Nothing
/// is allocated per step, but a run this long is almost always a typo in `duration_s` or
/// `dt_s`, and it is refused before it starts.
pub const MAX_STEPS: u64 = 1_000_000_000;

/// How long and how finely to run.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct RunOptions {
    /// Integration step, s (default 0.001).
    pub dt_s: f64,
    /// Simulated time, s (default 20).
    pub duration_s: f64,
    /// Output period, s; a whole number of steps (default 0.01).
    pub sample_s: f64,
}

with_options!(RunOptions);

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            dt_s: 0.001,
            duration_s: 20.0,
            sample_s: 0.01,
        }
    }
}

/// Why a run was refused or stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RunError {
    /// The step is not a finite number > 0 s.
    #[error("dt_s must be a finite number > 0, got {}", num(*.0))]
    BadStep(f64),
    /// The step changed within a run.
    #[error("dt changed from {} s to {} s within a run: the clock counts steps of one dt; reset to start again with another", num(*.from_s), num(*.to_s))]
    StepChanged {
        /// The step before, s.
        from_s: f64,
        /// The step asked for, s.
        to_s: f64,
    },
    /// The duration is not a finite number >= 0 s.
    #[error("duration_s must be a finite number >= 0, got {}", num(*.0))]
    BadDuration(f64),
    /// The sample interval is not a whole multiple of the step.
    #[error("sample_s = {} s is not a whole multiple (>= 1) of dt_s = {} s{hint}", num(*.sample_s), num(*.dt_s))]
    BadSample {
        /// The sample interval, s.
        sample_s: f64,
        /// The step, s.
        dt_s: f64,
        /// A suggestion, such as "; dt_s = 0.0025 divides it".
        hint: String,
    },
    /// The run would take more than [`MAX_STEPS`] steps.
    #[error("duration_s / dt_s = {} / {} is {steps:.3e} steps, more than the limit of {MAX_STEPS} steps per run", num(*.duration_s), num(*.dt_s))]
    TooManySteps {
        /// The duration, s.
        duration_s: f64,
        /// The step, s.
        dt_s: f64,
        /// The steps it would take.
        steps: f64,
    },
    /// The controller period is not a whole multiple of the step.
    #[error(
        "the controller period must be a whole multiple (>= 1) of dt_s = {dt_s}, got {period_s}"
    )]
    BadControllerPeriod {
        /// The controller period, s.
        period_s: f64,
        /// The step, s.
        dt_s: f64,
    },
    /// The model's state is no longer finite.
    #[error("the {model} model's state is no longer finite at t = {t_s} s")]
    Diverged {
        /// The model.
        model: ModelKind,
        /// When, s.
        t_s: f64,
    },
    /// The controller returned throttles outside [0, 1] or not finite.
    #[error("the controller returned throttles {throttles:?} at t = {t_s} s on the {model} model: each must be a finite number in [0, 1]")]
    BadControllerOutput {
        /// The model.
        model: ModelKind,
        /// When, s.
        t_s: f64,
        /// The throttles.
        throttles: Throttles,
    },
    /// Throttles outside [0, 1] or not finite.
    #[error(
        "throttles {throttles:?} at t = {t_s} s on the {model} model: each must be a finite number in [0, 1]"
    )]
    BadThrottles {
        /// The model.
        model: ModelKind,
        /// When, s.
        t_s: f64,
        /// The throttles.
        throttles: Throttles,
    },
    /// The simulator's step is not the run's.
    #[error("the simulator steps at {} s but the run asks for dt_s = {} s", num(*.simulator_s), num(*.run_s))]
    StepMismatch {
        /// The simulator's step, s.
        simulator_s: f64,
        /// The run's step, s.
        run_s: f64,
    },
    /// A sample sink could not record a sample.
    #[error("cannot record a sample: {0}")]
    Sink(String),
    /// The run was interrupted (Ctrl-C, or a cancel flag).
    #[error("interrupted")]
    Interrupted,
}

/// One output sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// State at `t_s`.
    pub state: State,
    /// Throttles applied from `t_s` on.
    pub throttles: Throttles,
    /// Ground contact at `t_s`, for models with a ground.
    pub contact: Option<Contact>,
    /// Wind at `t_s`, earth frame, m/s (zero in still air).
    pub wind_earth_mps: nalgebra::Vector3<f64>,
    /// What the sensors report at `t_s` (delayed by their latency), when the run has them.
    pub measured: Option<crate::sensors::Reading>,
    /// Rotor speeds at `t_s`, rad/s, for airframes whose rotors have a `max_speed_radps` (a
    /// motor without lag: the steady speed of `throttles`).
    pub rotor_speeds_radps: Option<[f64; crate::airframe::N_ROTORS]>,
}

/// Why a run ended before its duration.
#[derive(Debug, Clone, PartialEq)]
pub enum StopReason {
    /// The collision geometry of a model that has no ground reached z = 0.
    ReachedGround,
    /// A stop condition of the caller's, with its words.
    Condition(String),
}

impl fmt::Display for StopReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StopReason::ReachedGround => {
                f.write_str("reached the ground, which this model does not have")
            }
            StopReason::Condition(why) => f.write_str(why),
        }
    }
}

/// How one model's run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Which model ran.
    pub model: ModelKind,
    /// Steps taken.
    pub steps: u64,
    /// Time of the last sample, s.
    pub end_t_s: f64,
    /// Set when the run stopped early.
    pub stopped: Option<StopReason>,
    /// Ground-contact figures, for models with a ground.
    pub contact: Option<ContactStats>,
}

/// The samples of one model's run, all kept in memory.
#[derive(Debug, Clone)]
pub struct Trajectory {
    /// Which model ran.
    pub model: ModelKind,
    /// Samples, the first at t = 0.
    pub samples: Vec<Sample>,
    /// Set when the run stopped early, with the reason.
    pub stopped: Option<StopReason>,
    /// Ground-contact figures, for models with a ground.
    pub contact: Option<ContactStats>,
}

impl RunOptions {
    /// Checks the options and returns `(steps, steps_per_sample)`.
    pub fn steps(&self) -> Result<(u64, u64), RunError> {
        let dt = self.dt_s;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(RunError::BadStep(dt));
        }
        if !(self.duration_s.is_finite() && self.duration_s >= 0.0) {
            return Err(RunError::BadDuration(self.duration_s));
        }
        let steps = (self.duration_s / dt).round();
        if steps.is_nan() || steps > MAX_STEPS as f64 {
            return Err(RunError::TooManySteps {
                duration_s: self.duration_s,
                dt_s: dt,
                steps,
            });
        }
        let every = whole_steps(self.sample_s, dt).ok_or_else(|| RunError::BadSample {
            sample_s: self.sample_s,
            dt_s: dt,
            hint: sample_hint(self.sample_s, dt),
        })?;
        Ok((steps as u64, every))
    }
}

/// A step near `dt_s` that divides `sample_s`, as a hint for the error message.
fn sample_hint(sample_s: f64, dt_s: f64) -> String {
    if !(sample_s.is_finite() && sample_s > 0.0) {
        return "; sample_s must be a finite number > 0".into();
    }
    if sample_s < dt_s {
        return format!(
            "; sample_s must be at least dt_s, or dt_s = {} would do",
            num(sample_s)
        );
    }
    // Of the two whole step counts around sample_s / dt_s, the one whose step is the shorter
    // decimal (0.003 → 0.0025, not 0.00333…).
    let ratio = sample_s / dt_s;
    let best = [ratio.floor().max(1.0), ratio.ceil().max(1.0)]
        .into_iter()
        .map(|n| (num(shortest(sample_s / n)), n))
        .min_by_key(|(text, _)| text.len());
    match best {
        Some((dt, n)) => format!("; dt_s = {dt} divides it ({n} steps per sample)"),
        None => String::new(),
    }
}

/// `x` with at most 12 significant digits, as the shortest decimal.
fn shortest(x: f64) -> f64 {
    format!("{x:.12e}").parse().unwrap_or(x)
}

/// `period / dt` when it is a whole number >= 1.
pub(crate) fn whole_steps(period_s: f64, dt_s: f64) -> Option<u64> {
    let ratio = period_s / dt_s;
    let n = ratio.round();
    (period_s.is_finite() && n >= 1.0 && n <= MAX_STEPS as f64 && (ratio - n).abs() < 1e-6 * n)
        .then_some(n as u64)
}

/// Time of step `k`, rounded to the nanosecond so that 350 steps of 1 ms print as 0.35.
pub(crate) fn time_of(k: u64, dt_s: f64) -> f64 {
    (k as f64 * dt_s * 1e9).round() / 1e9
}
