//! Running a model through an input schedule and sampling its state.

use crate::frames::State;
use crate::input::{steps_for, InputSchedule};
use crate::models::{Model, ModelKind};
use crate::rotor::Throttles;

/// How long and how finely to run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Integration step, s (default 0.001).
    pub dt_s: f64,
    /// Simulated time, s (default 20).
    pub duration_s: f64,
    /// Output period, s; a whole number of steps (default 0.01).
    pub sample_s: f64,
}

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
pub enum RunError {
    #[error("dt_s must be a finite number > 0, got {0}")]
    BadStep(f64),
    #[error("duration_s must be a finite number >= 0, got {0}")]
    BadDuration(f64),
    #[error("sample_s must be a whole multiple (>= 1) of dt_s = {dt_s}, got {sample_s}")]
    BadSample { sample_s: f64, dt_s: f64 },
    #[error("the {model} model's state is no longer finite at t = {t_s} s")]
    Diverged { model: ModelKind, t_s: f64 },
}

/// One output sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// State at `t_s`.
    pub state: State,
    /// Throttles applied from `t_s` on.
    pub throttles: Throttles,
}

/// The samples of one model's run.
#[derive(Debug, Clone)]
pub struct Trajectory {
    /// Which model ran.
    pub model: ModelKind,
    /// Samples, the first at t = 0.
    pub samples: Vec<Sample>,
}

impl RunOptions {
    /// Checks the options and returns `(steps, steps_per_sample)`.
    pub fn steps(&self) -> Result<(u64, u64), RunError> {
        if !(self.dt_s.is_finite() && self.dt_s > 0.0) {
            return Err(RunError::BadStep(self.dt_s));
        }
        if !(self.duration_s.is_finite() && self.duration_s >= 0.0) {
            return Err(RunError::BadDuration(self.duration_s));
        }
        let ratio = self.sample_s / self.dt_s;
        let every = ratio.round();
        if !(self.sample_s.is_finite() && every >= 1.0 && (ratio - every).abs() < 1e-6 * every) {
            return Err(RunError::BadSample {
                sample_s: self.sample_s,
                dt_s: self.dt_s,
            });
        }
        Ok((steps_for(self.duration_s, self.dt_s), every as u64))
    }
}

/// Steps `model` through `schedule` and samples it every `sample_s` (t = 0 first, and the
/// last step always).
pub fn run(
    model: &mut dyn Model,
    schedule: &InputSchedule,
    options: &RunOptions,
) -> Result<Trajectory, RunError> {
    let (steps, every) = options.steps()?;
    let dt = options.dt_s;
    let mut samples = Vec::with_capacity((steps / every + 2) as usize);
    samples.push(Sample {
        t_s: 0.0,
        state: model.state(),
        throttles: schedule.throttles_at(0),
    });
    for k in 0..steps {
        model.step(&schedule.throttles_at(k), dt);
        let done = k + 1;
        if done % every == 0 || done == steps {
            let state = model.state();
            let t_s = done as f64 * dt;
            if !state.is_finite() {
                return Err(RunError::Diverged {
                    model: model.kind(),
                    t_s,
                });
            }
            samples.push(Sample {
                t_s,
                state,
                throttles: schedule.throttles_at(done),
            });
        }
    }
    Ok(Trajectory {
        model: model.kind(),
        samples,
    })
}
