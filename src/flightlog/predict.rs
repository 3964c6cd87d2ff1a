//! Multi-step prediction of a flight log: every model re-initialised from the measured state at
//! regular start points, the logged commands replayed open loop over each horizon, and the
//! error against the measured state at its end (the protocol of the IDSIA nano-drone
//! identification benchmark).

use super::predicted::{PredictedState, Predictor};
use super::replay::{errors, replay, replay_with, throttles, PredictError, PredictOptions};
use super::replay_fly::clamped;
use super::table::FlightLog;
use crate::airframe::{Airframe, Throttles};
use crate::frames::State;

/// One RMSE: a model's error in one state after one horizon, over every start point.
#[derive(Debug, Clone, PartialEq)]
pub struct PredictRow {
    /// Who predicted: a model, or holding the start state (the baseline a model must beat).
    pub model: Predictor,
    /// The horizon, s.
    pub horizon_s: f64,
    /// The state.
    pub state: PredictedState,
    /// The root-mean-square error, SI units (m, m/s, rad, rad/s).
    pub rmse: f64,
}

/// One predicted end state: the model, the horizon, the start time and the state there.
#[derive(Debug, Clone, PartialEq)]
pub struct PredictedPoint {
    /// Who predicted.
    pub model: Predictor,
    /// The horizon, s.
    pub horizon_s: f64,
    /// The start point's time, s (the prediction is for `t0_s + horizon_s`).
    pub t0_s: f64,
    /// The predicted value of each compared state, in [`Prediction::compared`]'s order.
    pub values: Vec<f64>,
}

/// What a prediction found.
#[derive(Debug, Clone, PartialEq)]
pub struct Prediction {
    /// The states compared: those the log has.
    pub compared: Vec<PredictedState>,
    /// How the start state was filled where the log has no column for it.
    pub filled: Vec<String>,
    /// Where the throttles came from.
    pub commands: String,
    /// The start points used.
    pub starts: usize,
    /// The share of replayed throttles outside 0..1: clamped to it, or for measured rotor
    /// speeds ([`Prediction::measured_speeds`]) the share above the top speed, driven as is.
    pub clamped_share: f64,
    /// The commands are measured rotor speeds, driven as they are (no lag, no clamp).
    pub measured_speeds: bool,
    /// The thrust the commands give at the start points, against what the vehicle felt.
    pub thrust_check: Option<ThrustCheck>,
    /// Every RMSE: per model (then `hold`), horizon and compared state.
    pub rows: Vec<PredictRow>,
    /// Every predicted end state at the longest horizon, for figures.
    pub points: Vec<PredictedPoint>,
}

/// The thrust the logged commands give through the airframe (each rotor's thrust per
/// throttle times its throttle, clamped to 0..1, summed), averaged over the start points,
/// against the thrust the vehicle felt there: the airframe's mass times the accelerometer's
/// body-z specific force where the log has `az`, else its weight. A ratio far from 1 says
/// that the command map, the mass or the battery voltage does not describe this vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct ThrustCheck {
    /// Commanded over felt.
    pub ratio: f64,
    /// What the commanded thrust is set against: `"mass × az"` or `"the weight"`.
    pub against: &'static str,
}

/// How far the thrust ratio may stray from 1 before the report warns: the command maps
/// built in carry the weight of the vehicles they were fitted on to 5% (CrazyPAD: -2.8% to
/// +4.3%), and a log's mean specific force can differ from g by a few percent in manoeuvres.
pub const THRUST_CHECK_TOLERANCE: f64 = 0.15;

impl ThrustCheck {
    /// The warning, when the ratio is beyond [`THRUST_CHECK_TOLERANCE`].
    pub fn warning(&self) -> Option<String> {
        ((self.ratio - 1.0).abs() > THRUST_CHECK_TOLERANCE).then(|| {
            format!(
                "the logged commands give {:.2} × the thrust the vehicle felt ({}) at the start points: the airframe's command map, mass or the battery voltage does not describe this vehicle, so its vertical motion cannot be predicted (`flightlog fit --fit thrust` estimates the factor)",
                self.ratio, self.against
            )
        })
    }
}

/// The thrust check of `log`'s commands through `airframe` at its start rows.
fn thrust_check(log: &FlightLog, airframe: &Airframe, rows: &[usize]) -> Option<ThrustCheck> {
    let (u, _) = throttles(log, airframe).ok()?;
    let az = log.column("az");
    let (mut commanded, mut felt, mut n) = (0.0, 0.0, 0usize);
    for &k in rows {
        let thrust: f64 = airframe
            .rotors
            .iter()
            .zip(&u[k])
            .map(|(r, d)| r.thrust_per_throttle_n * d.clamp(0.0, 1.0))
            .sum();
        let specific = az.map_or(airframe.gravity_mps2, |a| a[k]);
        if thrust.is_finite() && specific.is_finite() {
            commanded += thrust;
            felt += airframe.mass_kg * specific;
            n += 1;
        }
    }
    (n > 0 && felt > 0.0).then(|| ThrustCheck {
        ratio: commanded / felt,
        against: if az.is_some() {
            "mass × az"
        } else {
            "the weight"
        },
    })
}

/// One track of a replay page: its name, and its states with their times and the throttles
/// applied from each.
pub type Track = (String, Vec<(f64, State, Throttles)>);

/// The tracks a replay page overlays: the log's measured states at its rows (`measured`),
/// and for each model its prediction restarted from the measured state at every start point
/// and flown with the logged commands until the next start point (or the longest horizon),
/// a state every `frame_s` (a whole number of steps).
pub fn predict_tracks(
    log: &FlightLog,
    airframe: &Airframe,
    options: &PredictOptions,
    frame_s: f64,
) -> Result<Vec<Track>, PredictError> {
    let r = replay_with(log, airframe, options, true)?;
    let per_frame = (frame_s / options.dt_s).round().max(1.0) as u64;
    let t = log.t_s();
    let drive = r.drive(airframe)?;
    // The measured rows, one at least `frame_s` after the last kept (and the last row).
    let mut measured: Vec<(f64, State, Throttles)> = Vec::new();
    for (k, s) in r.rows.iter().enumerate() {
        let due = measured
            .last()
            .is_none_or(|(t_last, _, _)| t[k] >= t_last + frame_s);
        if due || k + 1 == t.len() {
            measured.push((t[k], *s, clamped(&drive.u[k])));
        }
    }
    let mut out: Vec<Track> = vec![("measured".into(), measured)];
    let longest = options.horizons_s.iter().cloned().fold(0.0, f64::max);
    for kind in &options.models {
        let mut states = Vec::new();
        for (i, (k, start)) in r.starts.iter().enumerate() {
            let t0 = t[*k];
            // To the next start point, or the longest horizon when that comes first; the
            // segment's last frame is kept only when no restart follows at its time.
            let next = r.starts.get(i + 1).map(|(k1, _)| t[*k1]);
            let end = next.map_or(t0 + longest, |n| n.min(t0 + longest));
            let keep_end = next.is_none_or(|n| end < n - 0.5 * options.dt_s);
            let steps = ((end - t0) / options.dt_s).round() as u64;
            states.push((t0, *start, clamped(&drive.u[*k])));
            r.fly_one(
                *kind,
                airframe,
                &drive,
                *k,
                start,
                (steps, r.command_delay_s),
                &mut |step, m, held| {
                    let last = step + 1 == steps;
                    if ((step + 1) % per_frame == 0 && !last) || (last && keep_end) {
                        states.push((t0 + (step + 1) as f64 * options.dt_s, m.state(), *held));
                    }
                },
            );
        }
        out.push((kind.name().to_string(), states));
    }
    Ok(out)
}

/// Predicts `log` with `airframe`'s models (see the module).
pub fn predict(
    log: &FlightLog,
    airframe: &Airframe,
    options: &PredictOptions,
) -> Result<Prediction, PredictError> {
    let r = replay(log, airframe, options)?;
    let t = log.t_s();
    let longest = options.horizons_s.iter().cloned().fold(0.0, f64::max);
    let names: Vec<Predictor> = options
        .models
        .iter()
        .map(|m| Predictor::Model(*m))
        .chain([Predictor::Hold])
        .collect();
    let (nh, ns) = (r.horizon_steps.len(), r.compared.len());
    // Squared errors summed: [model][horizon][state], and their counts.
    let mut sums = vec![vec![vec![0.0f64; ns]; nh]; names.len()];
    let mut counts = vec![vec![vec![0usize; ns]; nh]; names.len()];
    let mut points = Vec::new();
    let (mut clamped, mut replayed) = (0usize, 0usize);
    for (m, name) in names.iter().enumerate() {
        let ends: Vec<Vec<State>> = match name.model() {
            Some(kind) => {
                let (ends, c, n) = r.fly(kind, airframe)?;
                if m == 0 {
                    (clamped, replayed) = (c, n);
                }
                ends
            }
            None => r.starts.iter().map(|(_, s)| vec![*s; nh]).collect(),
        };
        for (i, at_ends) in ends.iter().enumerate() {
            for (h, s) in at_ends.iter().enumerate() {
                for (j, e) in errors(&r.compared, s, &r.measured[i][h]).iter().enumerate() {
                    if let Some(e) = e {
                        sums[m][h][j] += e * e;
                        counts[m][h][j] += 1;
                    }
                }
                if options.horizons_s[h] == longest {
                    points.push(PredictedPoint {
                        model: *name,
                        horizon_s: longest,
                        t0_s: t[r.starts[i].0],
                        values: r
                            .compared
                            .iter()
                            .map(|c| c.of(s).unwrap_or(f64::NAN))
                            .collect(),
                    });
                }
            }
        }
    }
    let mut rows = Vec::new();
    for (m, name) in names.iter().enumerate() {
        for (h, horizon) in options.horizons_s.iter().enumerate() {
            for (j, state) in r.compared.iter().enumerate() {
                let n = counts[m][h][j];
                rows.push(PredictRow {
                    model: *name,
                    horizon_s: *horizon,
                    state: *state,
                    rmse: if n == 0 {
                        f64::NAN
                    } else {
                        (sums[m][h][j] / n as f64).sqrt()
                    },
                });
            }
        }
    }
    let start_rows: Vec<usize> = r.starts.iter().map(|(k, _)| *k).collect();
    Ok(Prediction {
        thrust_check: thrust_check(log, airframe, &start_rows),
        measured_speeds: r.measured_speeds,
        compared: r.compared,
        filled: r.filled,
        commands: r.commands,
        starts: r.starts.len(),
        clamped_share: if replayed == 0 {
            0.0
        } else {
            clamped as f64 / replayed as f64
        },
        rows,
        points,
    })
}
