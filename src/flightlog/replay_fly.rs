//! Flying a replay: each start point's model driven by the logged commands over its horizons,
//! on every core.

use super::delay;
use super::replay::{throttles, PredictError, Replay};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::frames::State;
use crate::models::{build, Model, ModelKind, ModelOptions, MotorLag};
use rayon::prelude::*;

/// A log's commands made ready for one airframe: its throttles at every row, and the rotor
/// speeds the logged commands drive through its motor lag.
pub(crate) struct Drive {
    pub(crate) u: Vec<Throttles>,
    speeds: Option<Vec<[f64; N_ROTORS]>>,
    lag: Option<MotorLag>,
}

/// A throttle set clamped to 0..1.
pub(crate) fn clamped(u: &Throttles) -> Throttles {
    std::array::from_fn(|i| u[i].clamp(0.0, 1.0))
}

impl Replay<'_> {
    pub(crate) fn drive(&self, airframe: &Airframe) -> Result<Drive, PredictError> {
        let (u, _) = throttles(self.log, airframe)?;
        let t = self.log.t_s();
        // The rotor speeds at every row: the logged commands, held from row to row, through
        // the motors' first-order lag (exact for a held command), from the steady speed of
        // the first row's with every command logged (a row without is held through).
        let lag = MotorLag::new(airframe);
        let speeds: Option<Vec<[f64; N_ROTORS]>> = lag.as_ref().map(|lag| {
            let first = u
                .iter()
                .find(|u| u.iter().all(|v| v.is_finite()))
                .copied()
                .unwrap_or([0.0; N_ROTORS]);
            let mut w = lag.command_radps(&clamped(&first));
            let mut out = Vec::new();
            for k in 0..t.len() {
                out.push(w);
                if k + 1 < t.len() && u[k].iter().all(|v| v.is_finite()) {
                    w = lag.step_exact(&w, &clamped(&u[k]), t[k + 1] - t[k]);
                }
            }
            out
        });
        Ok(Drive { u, speeds, lag })
    }

    /// The start point at row `k`, state `start`, flown by `kind` for `steps` steps with the
    /// logged commands; `each(step, model, held)` sees the model after each step. Returns the
    /// throttle steps replayed and how many were clamped to 0..1.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn fly_one(
        &self,
        kind: ModelKind,
        airframe: &Airframe,
        drive: &Drive,
        k: usize,
        start: &State,
        (steps, delay): (u64, f64),
        each: &mut dyn FnMut(u64, &dyn Model, &Throttles),
    ) -> (usize, usize) {
        let t = self.log.t_s();
        let t0 = t[k];
        // With a delay, the motors start as they were at t0 - delay: the speeds at the row
        // before it, carried on with that row's command.
        let start_speeds = drive.speeds.as_ref().map(|w| {
            if delay == 0.0 {
                return w[k];
            }
            let j = delay::row_at(t, t0 - delay);
            match &drive.lag {
                Some(lag) if t0 - delay > t[j] && drive.u[j].iter().all(|v| v.is_finite()) => {
                    lag.step_exact(&w[j], &clamped(&drive.u[j]), t0 - delay - t[j])
                }
                _ => w[j],
            }
        });
        let options = ModelOptions {
            rotor_speeds_radps: start_speeds,
            ..ModelOptions::default()
        };
        let mut model = build(kind, airframe, start, &options);
        let mut row = k;
        let (mut clamps, mut replayed) = (0usize, 0usize);
        for step in 0..steps {
            let ts = t0 + step as f64 * self.dt_s;
            // The command of the last row at or before the step's start (a row a rounding
            // error after it counts as at it).
            while row + 1 < t.len() && t[row + 1] <= ts + 1e-6 * self.dt_s {
                row += 1;
            }
            let raw = if delay == 0.0 {
                drive.u[row]
            } else {
                delay::held_mean(t, &drive.u, ts - delay, ts - delay + self.dt_s)
            };
            let held = if self.measured_speeds {
                raw
            } else {
                clamped(&raw)
            };
            replayed += 1;
            clamps += usize::from(clamped(&raw) != raw);
            model.step(ts, &held, self.dt_s);
            each(step, model.as_ref(), &held);
        }
        (clamps, replayed)
    }

    /// Each start point flown by `kind` on `airframe` with the logged commands (turned into
    /// throttles for this airframe): the state at each horizon's end, [start][horizon]; and
    /// the replayed throttle steps and how many were clamped to 0..1.
    pub(crate) fn fly(
        &self,
        kind: ModelKind,
        airframe: &Airframe,
    ) -> Result<(Vec<Vec<State>>, usize, usize), PredictError> {
        self.fly_delayed(kind, airframe, self.command_delay_s)
    }

    /// As [`Replay::fly`], with the commands taking effect `delay_s` after they were logged.
    pub(crate) fn fly_delayed(
        &self,
        kind: ModelKind,
        airframe: &Airframe,
        delay_s: f64,
    ) -> Result<(Vec<Vec<State>>, usize, usize), PredictError> {
        // Measured rotor speeds are the rotors' speeds: the motor lag has already acted.
        let unlagged;
        let airframe = if self.measured_speeds && airframe.has_motor_dynamics() {
            let mut a = airframe.clone();
            for r in &mut a.rotors {
                r.motor_time_constant_s = 0.0;
                r.motor_time_constant_down_s = 0.0;
            }
            unlagged = a;
            &unlagged
        } else {
            airframe
        };
        let drive = self.drive(airframe)?;
        let last_step = self.horizon_steps.iter().copied().max().unwrap_or(0);
        // The start points fly on every core, each alone, collected in order: the same
        // numbers whatever the thread count.
        let flown: Vec<(Vec<State>, usize, usize)> = self
            .starts
            .par_iter()
            .map(|(k, start)| {
                let mut at_ends = vec![*start; self.horizon_steps.len()];
                let (clamps, replayed) = self.fly_one(
                    kind,
                    airframe,
                    &drive,
                    *k,
                    start,
                    (last_step, delay_s),
                    &mut |step, m, _| {
                        for (h, n) in self.horizon_steps.iter().enumerate() {
                            if *n == step + 1 {
                                at_ends[h] = m.state();
                            }
                        }
                    },
                );
                (at_ends, clamps, replayed)
            })
            .collect();
        let clamps = flown.iter().map(|f| f.1).sum();
        let replayed = flown.iter().map(|f| f.2).sum();
        let ends = flown.into_iter().map(|f| f.0).collect();
        Ok((ends, clamps, replayed))
    }
}
