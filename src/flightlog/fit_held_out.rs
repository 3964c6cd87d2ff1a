//! A fit's held-out comparison: logs predicted with several airframes, each RMSE pooled over
//! the logs.

use super::fit_parameters::FitError;
use super::predicted::{PredictedState, Predictor};
use super::replay::PredictOptions;
use super::table::FlightLog;
use crate::airframe::Airframe;

/// One pooled RMSE of held-out logs: an airframe's model, a horizon and a state.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldOutRow {
    /// Which airframe (`nominal`, `fitted`, or the name given).
    pub airframe: String,
    /// Who predicted: a model, or `hold`.
    pub model: Predictor,
    /// The horizon, s.
    pub horizon_s: f64,
    /// The state.
    pub state: PredictedState,
    /// The RMSE over every held-out log's start points, SI units.
    pub rmse: f64,
    /// The start points pooled.
    pub starts: usize,
}

/// Predicts every log of `logs` with each airframe of `airframes` (label, airframe, command delay in s) and pools
/// each RMSE over the logs, weighted by their start points: the held-out comparison of a fit.
pub fn held_out(
    logs: &[FlightLog],
    airframes: &[(&str, &Airframe, f64)],
    options: &PredictOptions,
) -> Result<Vec<HeldOutRow>, FitError> {
    let mut out: Vec<HeldOutRow> = Vec::new();
    for (label, airframe, command_delay_s) in airframes {
        let options = &PredictOptions {
            command_delay_s: *command_delay_s,
            ..options.clone()
        };
        // (model, horizon, state) → (Σ n·rmse², Σ n), in first-seen order.
        let mut sums: Vec<(Predictor, f64, PredictedState, f64, usize)> = Vec::new();
        for (index, log) in logs.iter().enumerate() {
            let p = super::predict::predict(log, airframe, options)
                .map_err(|error| FitError::Log { index, error })?;
            for r in &p.rows {
                if !r.rmse.is_finite() {
                    continue;
                }
                let key = |s: &&mut (Predictor, f64, PredictedState, f64, usize)| {
                    s.0 == r.model && s.1 == r.horizon_s && s.2 == r.state
                };
                match sums.iter_mut().find(key) {
                    Some(s) => {
                        s.3 += p.starts as f64 * r.rmse * r.rmse;
                        s.4 += p.starts;
                    }
                    None => sums.push((
                        r.model,
                        r.horizon_s,
                        r.state,
                        p.starts as f64 * r.rmse * r.rmse,
                        p.starts,
                    )),
                }
            }
        }
        out.extend(
            sums.into_iter()
                .map(|(model, horizon_s, state, sum, n)| HeldOutRow {
                    airframe: label.to_string(),
                    model,
                    horizon_s,
                    state,
                    rmse: (sum / n as f64).sqrt(),
                    starts: n,
                }),
        );
    }
    Ok(out)
}
