//! The IDSIA nano-drone benchmark's metric (Busetto et al., arXiv 2512.14450): every sample
//! of a log a start point, each model flown open loop with the logged commands for 50 of the
//! log's steps, and per horizon the mean absolute error of the norm of the position, velocity
//! and body-rate errors and of the geodesic attitude angle; `SimErr` is the sum of those
//! means over steps 1 to 50. Runs pool their start points.

use super::predicted::{PredictedState, Predictor};
use super::replay::{errors, replay, PredictError, PredictOptions};
use super::table::FlightLog;
use crate::airframe::Airframe;
use crate::frames::State;
use crate::models::ModelKind;

/// The steps of the log's rate the benchmark reports (and `SimErr` sums 1 to the last).
pub const IDSIA_HORIZON_STEPS: [usize; 3] = [1, 10, 50];

/// The longest horizon, in steps of the log's rate.
const LONGEST: usize = 50;

/// One row of the benchmark's table: a model (or `hold`), a horizon in the log's steps (0
/// for `SimErr`) and the four group errors, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct IdsiaRow {
    /// Who predicted: a model, or `hold`.
    pub model: Predictor,
    /// The horizon in steps of the log's rate; 0 for `SimErr`, the sum over steps 1 to 50.
    pub h_steps: usize,
    /// Mean absolute position error norm, m.
    pub position_m: f64,
    /// Mean absolute velocity error norm (earth frame), m/s.
    pub velocity_mps: f64,
    /// Mean geodesic attitude angle, rad.
    pub attitude_rad: f64,
    /// Mean absolute body-rate error norm, rad/s.
    pub rates_radps: f64,
}

/// The benchmark's scores over a set of runs.
#[derive(Debug, Clone, PartialEq)]
pub struct IdsiaScores {
    /// The log's step, s (the horizons' unit).
    pub step_s: f64,
    /// Start points pooled.
    pub starts: usize,
    /// Per model and `hold`: the rows at [`IDSIA_HORIZON_STEPS`], then `SimErr`.
    pub rows: Vec<IdsiaRow>,
}

/// The benchmark paper's published rows (its repository's `results/model_comparison.ipynb`,
/// Melon runs 1-3 pooled, processed files): per model, per group (position m, velocity m/s,
/// attitude rad, rates rad/s), the errors at 1, 10 and 50 steps.
pub const IDSIA_PUBLISHED: [(&str, [[f64; 3]; 4]); 5] = [
    (
        "naive (hold)",
        [
            [0.0143, 0.1430, 0.6797],
            [0.0329, 0.3182, 1.4749],
            [0.0071, 0.0692, 0.3041],
            [0.0796, 0.3596, 0.8837],
        ],
    ),
    (
        "physics",
        [
            [0.0013, 0.0126, 0.1269],
            [0.0080, 0.0570, 0.5781],
            [0.0011, 0.0205, 0.2544],
            [0.0796, 0.3596, 0.8837],
        ],
    ),
    (
        "MLP",
        [
            [0.0032, 0.0305, 0.1712],
            [0.0116, 0.0890, 0.5720],
            [0.0022, 0.0331, 0.2268],
            [0.1138, 0.5949, 0.9005],
        ],
    ),
    (
        "physics + residual",
        [
            [0.0016, 0.0166, 0.1119],
            [0.0092, 0.0613, 0.5556],
            [0.0027, 0.0376, 0.2306],
            [0.0912, 0.4880, 0.5979],
        ],
    ),
    (
        "LSTM",
        [
            [0.0079, 0.0390, 0.2572],
            [0.0247, 0.1175, 0.7407],
            [0.0066, 0.0372, 0.2325],
            [0.1021, 0.4292, 1.2407],
        ],
    ),
];

/// The best published `SimErr` per group (position, velocity, attitude, rates), the paper's.
pub const IDSIA_PUBLISHED_BEST_SIMERR: [f64; 4] = [2.3223, 10.4033, 5.1013, 28.9873];

/// The groups' states, in the order the errors' norms take them.
const GROUPS: [&[PredictedState]; 4] = {
    use PredictedState::*;
    [&[X, Y, Z], &[Vx, Vy, Vz], &[Attitude], &[P, Q, R]]
};

/// Scores `models` (and `hold`) on `logs` with `airframe` by the benchmark's protocol, the
/// models stepped every `dt_s`; a start point needs the vehicle `min_height_m` above its
/// first height over the 50 steps, as [`PredictOptions::min_height_m`].
pub fn idsia_scores(
    logs: &[FlightLog],
    airframe: &Airframe,
    models: &[ModelKind],
    dt_s: f64,
    min_height_m: f64,
    command_delay_s: f64,
) -> Result<IdsiaScores, PredictError> {
    let Some(first) = logs.first() else {
        return Err(PredictError::Options("give at least one log".into()));
    };
    let step_s = log_step_s(first)?;
    for (i, log) in logs.iter().enumerate() {
        let s = log_step_s(log)?;
        if (s - step_s).abs() > 1e-6 * step_s {
            return Err(PredictError::Log(format!(
                "log {}: its step is {s} s, the first log's {step_s} s: the protocol's horizons are steps of one rate",
                i + 1
            )));
        }
    }
    // Horizons 1..50 log steps, each a whole number of model steps.
    let per_row = (step_s / dt_s).round();
    if !(per_row >= 1.0 && (step_s / dt_s - per_row).abs() < 1e-6) {
        return Err(PredictError::Options(format!(
            "dt: the log's step, {step_s} s, must be a whole number of model steps of {dt_s} s"
        )));
    }
    let options = PredictOptions {
        models: models.to_vec(),
        horizons_s: (1..=LONGEST).map(|h| h as f64 * per_row * dt_s).collect(),
        // Every row a start point (half a step, so that a row a rounding early still counts).
        every_s: 0.5 * step_s,
        dt_s,
        min_height_m,
        command_delay_s,
    };
    let names: Vec<Predictor> = models
        .iter()
        .map(|m| Predictor::Model(*m))
        .chain([Predictor::Hold])
        .collect();
    // Sums of each group's error at each step: [model][step][group], and the count.
    let mut sums = vec![vec![[0.0f64; 4]; LONGEST]; names.len()];
    let mut counts = vec![vec![[0usize; 4]; LONGEST]; names.len()];
    let mut starts = 0;
    for log in logs {
        let r = replay(log, airframe, &options)?;
        let missing: Vec<&str> = GROUPS
            .iter()
            .flat_map(|g| g.iter())
            .filter(|s| !r.compared.contains(s))
            .map(|s| s.name())
            .collect();
        if !missing.is_empty() {
            return Err(PredictError::Log(format!(
                "the protocol compares position, velocity, the whole attitude and the body rates; the log lacks {}",
                missing.join(", ")
            )));
        }
        let index: Vec<Vec<usize>> = GROUPS
            .iter()
            .map(|g| {
                g.iter()
                    .filter_map(|s| r.compared.iter().position(|c| c == s))
                    .collect()
            })
            .collect();
        starts += r.starts.len();
        for (m, name) in names.iter().enumerate() {
            let ends: Vec<Vec<State>> = match name.model() {
                Some(kind) => r.fly(kind, airframe)?.0,
                None => r.starts.iter().map(|(_, s)| vec![*s; LONGEST]).collect(),
            };
            for (i, at_ends) in ends.iter().enumerate() {
                for (h, s) in at_ends.iter().enumerate() {
                    let e = errors(&r.compared, s, &r.measured[i][h]);
                    for (g, idx) in index.iter().enumerate() {
                        let parts: Option<Vec<f64>> = idx.iter().map(|j| e[*j]).collect();
                        if let Some(parts) = parts {
                            let norm = parts.iter().map(|v| v * v).sum::<f64>().sqrt();
                            if norm.is_finite() {
                                sums[m][h][g] += norm;
                                counts[m][h][g] += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    let mean = |m: usize, h: usize| -> [f64; 4] {
        std::array::from_fn(|g| {
            let n = counts[m][h][g];
            if n == 0 {
                f64::NAN
            } else {
                sums[m][h][g] / n as f64
            }
        })
    };
    let row = |model: Predictor, h_steps: usize, v: [f64; 4]| IdsiaRow {
        model,
        h_steps,
        position_m: v[0],
        velocity_mps: v[1],
        attitude_rad: v[2],
        rates_radps: v[3],
    };
    let mut rows = Vec::new();
    for (m, name) in names.iter().enumerate() {
        for h in IDSIA_HORIZON_STEPS {
            rows.push(row(*name, h, mean(m, h - 1)));
        }
        let sim: [f64; 4] =
            std::array::from_fn(|g| (0..LONGEST).map(|h| mean(m, h)[g]).sum::<f64>());
        rows.push(row(*name, 0, sim));
    }
    Ok(IdsiaScores {
        step_s,
        starts,
        rows,
    })
}

/// A log's step, s: the median of its row intervals.
fn log_step_s(log: &FlightLog) -> Result<f64, PredictError> {
    let t = log.t_s();
    let mut d: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    if d.is_empty() {
        return Err(PredictError::Log("the log has fewer than two rows".into()));
    }
    d.sort_by(f64::total_cmp);
    let step = d[d.len() / 2];
    if !(step.is_finite() && step > 0.0) {
        return Err(PredictError::Log(format!("the log's step is {step} s")));
    }
    Ok(step)
}
