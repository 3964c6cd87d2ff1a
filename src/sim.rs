//! Running a model, open loop or under a controller, and sampling its state.

use crate::control::{Controller, Measurement, ReferenceSchedule};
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

/// Why a run was refused or stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    #[error("dt_s must be a finite number > 0, got {0}")]
    BadStep(f64),
    #[error("duration_s must be a finite number >= 0, got {0}")]
    BadDuration(f64),
    #[error("sample_s must be a whole multiple (>= 1) of dt_s = {dt_s}, got {sample_s}")]
    BadSample { sample_s: f64, dt_s: f64 },
    #[error(
        "the controller period must be a whole multiple (>= 1) of dt_s = {dt_s}, got {period_s}"
    )]
    BadControllerPeriod { period_s: f64, dt_s: f64 },
    #[error("the {model} model's state is no longer finite at t = {t_s} s")]
    Diverged { model: ModelKind, t_s: f64 },
    #[error("the controller returned throttles {throttles:?} at t = {t_s} s on the {model} model: each must be a finite number in [0, 1]")]
    BadControllerOutput {
        model: ModelKind,
        t_s: f64,
        throttles: Throttles,
    },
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
    /// Ground contact at `t_s`, for models with a ground.
    pub contact: Option<Contact>,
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

/// The samples of one model's run.
#[derive(Debug, Clone)]
pub struct Trajectory {
    /// Which model ran.
    pub model: ModelKind,
    /// Samples, the first at t = 0.
    pub samples: Vec<Sample>,
    /// Set when the run stopped early, with the reason (for example "ground contact").
    pub stopped: Option<String>,
    /// Ground-contact figures, for models with a ground.
    pub contact: Option<ContactStats>,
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
        let every = whole_steps(self.sample_s, self.dt_s).ok_or(RunError::BadSample {
            sample_s: self.sample_s,
            dt_s: self.dt_s,
        })?;
        Ok((steps_for(self.duration_s, self.dt_s), every))
    }
}

/// `period / dt` when it is a whole number >= 1.
pub fn whole_steps(period_s: f64, dt_s: f64) -> Option<u64> {
    let ratio = period_s / dt_s;
    let n = ratio.round();
    (period_s.is_finite() && n >= 1.0 && (ratio - n).abs() < 1e-6 * n).then_some(n as u64)
}

/// Time of step `k`, rounded to the nanosecond so that 350 steps of 1 ms print as 0.35.
fn time_of(k: u64, dt_s: f64) -> f64 {
    (k as f64 * dt_s * 1e9).round() / 1e9
}

/// What sets the throttles.
pub enum Drive<'a> {
    /// The schedule's throttles (trim or base plus pulses).
    OpenLoop(&'a InputSchedule),
    /// A controller, sampled and held at its own period, with the schedule's pulses added to
    /// its output as a disturbance.
    ClosedLoop {
        /// The controller.
        controller: &'a mut dyn Controller,
        /// Its reference over time.
        reference: &'a ReferenceSchedule,
        /// Disturbance pulses (the schedule's base is ignored).
        disturbance: &'a InputSchedule,
    },
}

/// Steps `model` through `schedule` and samples it every `sample_s` (t = 0 first, and the
/// last step always).
pub fn run(
    model: &mut dyn Model,
    schedule: &InputSchedule,
    options: &RunOptions,
) -> Result<Trajectory, RunError> {
    run_with(model, Drive::OpenLoop(schedule), options, None)
}

/// A state at which a run stops early, with the reason.
pub type StopCondition<'a> = &'a dyn Fn(&State) -> Option<String>;

/// Steps `model` under `drive`, sampling every `sample_s`; stops early at the first step where
/// `stop` returns a reason (that sample is kept).
pub fn run_with(
    model: &mut dyn Model,
    mut drive: Drive<'_>,
    options: &RunOptions,
    stop: Option<StopCondition<'_>>,
) -> Result<Trajectory, RunError> {
    let (steps, every) = options.steps()?;
    let dt = options.dt_s;
    let ctrl_every = match &drive {
        Drive::ClosedLoop { controller, .. } => {
            whole_steps(controller.period_s(), dt).ok_or(RunError::BadControllerPeriod {
                period_s: controller.period_s(),
                dt_s: dt,
            })?
        }
        Drive::OpenLoop(_) => 1,
    };
    let kind = model.kind();
    let mut held = [0.0; 4];
    // Contact seen at any step since the controller's last update: a touch shorter than the
    // controller period is not missed.
    let mut touched = false;
    let mut throttles_for = |k: u64, model: &dyn Model| -> Result<Throttles, RunError> {
        touched |= model.contact().is_some_and(|c| c.in_contact);
        match &mut drive {
            Drive::OpenLoop(s) => Ok(s.throttles_at(k)),
            Drive::ClosedLoop {
                controller,
                reference,
                disturbance,
            } => {
                if k.is_multiple_of(ctrl_every) {
                    let t_s = time_of(k, dt);
                    let measured = Measurement {
                        state: model.state(),
                        contact: model.contact().map(|c| Contact {
                            in_contact: touched,
                            ..c
                        }),
                    };
                    touched = false;
                    let out = controller.update(t_s, &measured, &reference.at(t_s));
                    if out
                        .iter()
                        .any(|d| !(d.is_finite() && (0.0..=1.0).contains(d)))
                    {
                        return Err(RunError::BadControllerOutput {
                            model: kind,
                            t_s,
                            throttles: out,
                        });
                    }
                    held = out;
                }
                let d = disturbance.pulses_at(k);
                Ok([
                    held[0] + d[0],
                    held[1] + d[1],
                    held[2] + d[2],
                    held[3] + d[3],
                ])
            }
        }
    };
    let mut samples = Vec::with_capacity((steps / every + 2) as usize);
    let mut u = throttles_for(0, model)?;
    samples.push(Sample {
        t_s: 0.0,
        state: model.state(),
        throttles: u,
        contact: model.contact(),
    });
    let mut stopped = stop.and_then(|f| f(&model.state()));
    let mut stats = model.contact().map(|_| ContactStats::default());
    let mut was_in_contact = model.contact().is_some_and(|c| c.in_contact);
    let mut k = 0;
    while k < steps && stopped.is_none() {
        let before = model.state();
        model.step(&u, dt);
        k += 1;
        let state = model.state();
        if let (Some(st), Some(c)) = (stats.as_mut(), model.contact()) {
            st.peak_force_n = st.peak_force_n.max(c.normal_force_n);
            st.max_penetration_m = st.max_penetration_m.max(c.penetration_m);
            if c.in_contact && !was_in_contact && st.touchdown_t_s.is_none() {
                st.touchdown_t_s = Some(time_of(k, dt));
                st.touchdown_speed_mps = Some(before.velocity_body_mps.norm());
            }
            was_in_contact = c.in_contact;
        }
        let t_s = time_of(k, dt);
        if !state.is_finite() {
            return Err(RunError::Diverged { model: kind, t_s });
        }
        stopped = stop.and_then(|f| f(&state));
        let last = k == steps || stopped.is_some();
        // The throttles from this step on (at the last step: what would be applied next, so the
        // last sample shows it like every other).
        u = throttles_for(k, model)?;
        if k.is_multiple_of(every) || last {
            samples.push(Sample {
                t_s,
                state,
                throttles: u,
                contact: model.contact(),
            });
        }
    }
    Ok(Trajectory {
        model: kind,
        samples,
        stopped,
        contact: stats,
    })
}
