//! The fit's least-squares problem: the logs replayed with a candidate airframe, the weighted
//! residuals, their Jacobian, and the Levenberg-Marquardt crate's view of them.

use super::explain::{correlation_and_gain, RateExplained};
use super::fit_parameters::{apply, FitParameter, Unknown};
use super::predicted::PredictedState;
use super::replay::{errors, Replay};
use crate::airframe::Airframe;
use crate::models::ModelKind;
use nalgebra::DMatrix;
// The levenberg-marquardt crate is built on nalgebra 0.34; its matrices cross here only.
use nalgebra034::{DMatrix as LmMatrix, DVector as LmVector, Dyn as LmDyn, Owned as LmOwned};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The weighted cost and the RMSE of each state at each horizon, for one airframe.
#[derive(Debug, Clone, PartialEq)]
pub struct FitScore {
    /// The RMSE per compared state and horizon, SI units: (state, horizon_s, rmse).
    pub rmse: Vec<(PredictedState, f64, f64)>,
}

/// The logs prepared for replay, and the layout of the residual vector.
pub(super) struct Problem<'a> {
    pub(super) replays: Vec<Replay<'a>>,
    pub(super) nominal: &'a Airframe,
    pub(super) unknowns: Vec<Unknown>,
    pub(super) model: ModelKind,
    /// Each horizon and state's weight, [horizon][the state's place in PredictedState::ALL].
    pub(super) weights: Vec<Vec<f64>>,
    pub(super) horizons_s: Vec<f64>,
    pub(super) evaluations: &'a AtomicUsize,
    pub(super) progress: &'a (dyn Fn(usize) + Sync),
}

/// The raw errors of one airframe: per log, per start, per horizon, per compared state.
pub(super) type Errors = Vec<Vec<Vec<Vec<Option<f64>>>>>;

/// A residual for a prediction that failed (a non-finite state): large, so that the step
/// that made it is refused.
const FAILED: f64 = 1e3;

impl Problem<'_> {
    pub(super) fn airframe(&self, z: &[f64]) -> Airframe {
        let values: Vec<f64> = self
            .unknowns
            .iter()
            .zip(z)
            .map(|(u, z)| u.value(*z))
            .collect();
        apply(self.nominal, &self.unknowns, &values)
    }

    /// The command delay at `z`, s (0 when it is not fitted).
    pub(super) fn delay_s(&self, z: &[f64]) -> f64 {
        self.unknowns
            .iter()
            .zip(z)
            .find(|(u, _)| u.parameter == FitParameter::Delay)
            .map_or(0.0, |(u, z)| u.value(*z))
    }

    pub(super) fn errors(&self, z: &[f64]) -> Errors {
        self.errors_with(&self.airframe(z), self.delay_s(z))
    }

    pub(super) fn errors_with(&self, airframe: &Airframe, delay_s: f64) -> Errors {
        let n = self.evaluations.fetch_add(1, Ordering::Relaxed) + 1;
        (self.progress)(n);
        self.replays
            .iter()
            .map(|r| {
                // The throttles were checked when the replay was made, for this same log.
                let ends = match r.fly_delayed(self.model, airframe, delay_s) {
                    Ok((ends, _, _)) => ends,
                    Err(_) => return Vec::new(),
                };
                ends.iter()
                    .zip(&r.measured)
                    .map(|(at_ends, measured)| {
                        at_ends
                            .iter()
                            .zip(measured)
                            .map(|(s, m)| errors(&r.compared, s, m))
                            .collect()
                    })
                    .collect()
            })
            .collect()
    }

    pub(super) fn weight(&self, state: PredictedState, h: usize) -> f64 {
        self.weights
            .get(h)
            .and_then(|w| w.get(state.index()))
            .copied()
            .unwrap_or(0.0)
    }

    /// The weighted residuals, and the start point (cluster) of each.
    pub(super) fn residuals(&self, e: &Errors) -> (Vec<f64>, Vec<usize>) {
        let (mut out, mut cluster) = (Vec::new(), Vec::new());
        let mut start = 0;
        for (r, per_log) in self.replays.iter().zip(e) {
            for i in 0..r.starts.len() {
                for h in 0..self.horizons_s.len() {
                    for (j, state) in r.compared.iter().enumerate() {
                        // The geodesic angle is reported, not fitted: the Euler angles'
                        // errors already weigh the attitude.
                        if *state == PredictedState::Attitude {
                            continue;
                        }
                        let w = self.weight(*state, h);
                        let v = per_log.get(i).and_then(|s| s[h][j]).map_or(0.0, |e| {
                            if e.is_finite() {
                                e * w
                            } else {
                                FAILED
                            }
                        });
                        let logged = r.measured[i][h][j].is_some_and(f64::is_finite);
                        let failed = per_log.get(i).is_none() && logged;
                        out.push(if failed { FAILED } else { v });
                        cluster.push(start);
                    }
                }
                start += 1;
            }
        }
        (out, cluster)
    }

    /// The RMSE per compared state and horizon.
    pub(super) fn score(&self, e: &Errors) -> FitScore {
        let mut sums: Vec<(PredictedState, usize, f64, usize)> = Vec::new();
        for (r, per_log) in self.replays.iter().zip(e) {
            for at_start in per_log {
                for (h, at_h) in at_start.iter().enumerate() {
                    for (j, state) in r.compared.iter().enumerate() {
                        if let Some(v) = at_h[j] {
                            match sums.iter_mut().find(|s| s.0 == *state && s.1 == h) {
                                Some(s) => {
                                    s.2 += v * v;
                                    s.3 += 1;
                                }
                                None => sums.push((*state, h, v * v, 1)),
                            }
                        }
                    }
                }
            }
        }
        sums.sort_by_key(|s| (s.0, s.1));
        FitScore {
            rmse: sums
                .into_iter()
                .map(|(s, h, sum, n)| (s, self.horizons_s[h], (sum / n as f64).sqrt()))
                .collect(),
        }
    }

    /// What the commands explain of the rotation about each body axis with the errors `e`:
    /// the predicted against the measured change in rate over the longest horizon, pooled
    /// over every log's start points.
    pub(super) fn explained(&self, airframe: &'static str, e: &Errors) -> Vec<RateExplained> {
        let Some((h, horizon_s)) = self
            .horizons_s
            .iter()
            .copied()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
        else {
            return Vec::new();
        };
        [PredictedState::P, PredictedState::Q, PredictedState::R]
            .into_iter()
            .enumerate()
            .filter_map(|(axis, name)| {
                let mut pairs = Vec::new();
                for (r, per_log) in self.replays.iter().zip(e) {
                    let Some(j) = r.compared.iter().position(|c| *c == name) else {
                        continue;
                    };
                    for ((_, start), (m, err)) in
                        r.starts.iter().zip(r.measured.iter().zip(per_log))
                    {
                        let w0 = start.rates_body_radps[axis];
                        if let (Some(m), Some(err)) = (m[h][j], err[h][j]) {
                            if m.is_finite() && err.is_finite() {
                                pairs.push((err + m - w0, m - w0));
                            }
                        }
                    }
                }
                if pairs.is_empty() {
                    return None;
                }
                let (correlation, effective_gain) = correlation_and_gain(&pairs);
                Some(RateExplained {
                    airframe,
                    axis: name,
                    horizon_s,
                    correlation,
                    effective_gain,
                    starts: pairs.len(),
                })
            })
            .collect()
    }

    /// Weights from the RMSE of `e`: each state and horizon counts by its own scatter.
    pub(super) fn reweight(&mut self, e: &Errors) {
        let score = self.score(e);
        let states = PredictedState::ALL.len();
        self.weights = vec![vec![0.0; states]; self.horizons_s.len()];
        for (s, h_s, rmse) in score.rmse {
            if let Some(h) = self.horizons_s.iter().position(|h| *h == h_s) {
                self.weights[h][s.index()] = if rmse > 0.0 { 1.0 / rmse } else { 0.0 };
            }
        }
    }

    /// The Jacobian of the weighted residuals in `z`, by central differences.
    pub(super) fn jacobian(&self, z: &[f64], m: usize) -> DMatrix<f64> {
        const H: f64 = 1e-3;
        let mut j = DMatrix::zeros(m, z.len());
        for k in 0..z.len() {
            let mut zp = z.to_vec();
            zp[k] += H;
            let mut zm = z.to_vec();
            zm[k] -= H;
            let (rp, _) = self.residuals(&self.errors(&zp));
            let (rm, _) = self.residuals(&self.errors(&zm));
            for i in 0..m {
                j[(i, k)] = (rp[i] - rm[i]) / (2.0 * H);
            }
        }
        j
    }
}

/// The problem as the Levenberg-Marquardt crate sees it.
pub(super) struct Lm<'p, 'a> {
    pub(super) problem: &'p Problem<'a>,
    pub(super) z: LmVector<f64>,
    pub(super) m: usize,
}

impl levenberg_marquardt::LeastSquaresProblem<f64, LmDyn, LmDyn> for Lm<'_, '_> {
    type ResidualStorage = LmOwned<f64, LmDyn>;
    type JacobianStorage = LmOwned<f64, LmDyn, LmDyn>;
    type ParameterStorage = LmOwned<f64, LmDyn>;

    fn set_params(&mut self, z: &LmVector<f64>) {
        self.z.copy_from(z);
    }

    fn params(&self) -> LmVector<f64> {
        self.z.clone()
    }

    fn residuals(&self) -> Option<LmVector<f64>> {
        let z: Vec<f64> = self.z.iter().copied().collect();
        let (r, _) = self.problem.residuals(&self.problem.errors(&z));
        Some(LmVector::from_vec(r))
    }

    fn jacobian(&self) -> Option<LmMatrix<f64>> {
        let z: Vec<f64> = self.z.iter().copied().collect();
        let j = self.problem.jacobian(&z, self.m);
        Some(LmMatrix::from_column_slice(self.m, z.len(), j.as_slice()))
    }
}
