//! The `[wind]` table: a steady wind, `[[wind.gust]]`s and `[wind.turbulence]`, for the rapier
//! and full models.

use super::de::exactly;
use super::error::ScenarioError;
use crate::wind::{Dryden, DrydenParams, Gust, WindField};
use nalgebra::Vector3;
use serde::Deserialize;
use std::path::Path;

/// The `[wind]` table: a steady wind and `[[wind.gust]]`s.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WindSpec {
    /// Steady wind, earth frame, m/s (default 0).
    #[serde(default, deserialize_with = "exactly")]
    pub velocity_earth_mps: [f64; 3],
    /// Discrete 1 - cosine gusts.
    #[serde(default, rename = "gust")]
    pub gusts: Vec<GustSpec>,
    /// Turbulence on top.
    pub turbulence: Option<TurbulenceSpec>,
}

/// The turbulence models.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum TurbulenceModel {
    /// MIL-F-8785C Dryden, low-altitude forms.
    Dryden,
}

/// The `[wind.turbulence]` table.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TurbulenceSpec {
    /// `"dryden"`.
    pub model: TurbulenceModel,
    /// Wind speed at 20 ft (6.1 m), m/s: sets the intensities (σ_w = 0.1 W₂₀).
    pub wind_speed_at_6m_mps: f64,
    /// Generator seed.
    pub seed: u64,
    /// Height for the intensities and scales, m (default: the initial elevation).
    pub altitude_m: Option<f64>,
    /// Convection speed of the frozen turbulence, m/s (default: wind_speed_at_6m_mps).
    pub airspeed_mps: Option<f64>,
}

/// One `[[wind.gust]]`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GustSpec {
    /// When it starts, s.
    pub start_s: f64,
    /// How long it lasts, s.
    pub duration_s: f64,
    /// Its peak, halfway through, earth frame, m/s.
    #[serde(deserialize_with = "exactly")]
    pub peak_earth_mps: [f64; 3],
}

impl WindSpec {
    /// The wind field, its turbulence (if any) along the steady wind's horizontal direction
    /// (x in still air), at `default_altitude_m` unless the table gives one, stepped every
    /// `dt_s`. Turbulence speeds and the step must be finite and > 0, the altitude finite.
    pub(crate) fn field(
        &self,
        path: &Path,
        default_altitude_m: f64,
        dt_s: f64,
    ) -> Result<WindField, ScenarioError> {
        let turbulence = match self.turbulence {
            None => None,
            Some(t) => {
                let v = self.velocity_earth_mps;
                let along = Vector3::new(v[0], v[1], 0.0);
                let along = if along.norm() > 0.0 {
                    along.normalize()
                } else {
                    Vector3::x()
                };
                let params = DrydenParams {
                    wind_speed_at_6m_mps: t.wind_speed_at_6m_mps,
                    altitude_m: t.altitude_m.unwrap_or(default_altitude_m),
                    airspeed_mps: t.airspeed_mps.unwrap_or(t.wind_speed_at_6m_mps),
                    along_earth: along,
                    seed: t.seed,
                    dt_s,
                };
                let ok = [
                    params.wind_speed_at_6m_mps,
                    params.airspeed_mps,
                    params.dt_s,
                ]
                .iter()
                .all(|v| v.is_finite() && *v > 0.0)
                    && params.altitude_m.is_finite();
                if !ok {
                    return Err(ScenarioError::invalid(
                        path,
                        "wind.turbulence",
                        "wind_speed_at_6m_mps and airspeed_mps must be finite numbers > 0, altitude_m finite",
                    ));
                }
                Some(Dryden::new(params))
            }
        };
        Ok(WindField {
            turbulence,
            steady_earth_mps: Vector3::from(self.velocity_earth_mps),
            gusts: self
                .gusts
                .iter()
                .map(|g| Gust {
                    start_s: g.start_s,
                    duration_s: g.duration_s,
                    peak_earth_mps: Vector3::from(g.peak_earth_mps),
                })
                .collect(),
        })
    }
}

/// Checks a wind field: the steady wind finite, each gust starting at a finite time >= 0,
/// lasting a finite time > 0, with a finite peak.
pub(crate) fn check(path: &Path, w: &WindField) -> Result<(), ScenarioError> {
    let invalid = |key: String, problem: String| Err(ScenarioError::invalid(path, key, problem));
    if w.steady_earth_mps.iter().any(|v| !v.is_finite()) {
        return invalid("wind.velocity_earth_mps".into(), "must be finite".into());
    }
    for (i, g) in w.gusts.iter().enumerate() {
        let key = |f: &str| format!("wind.gust[{}].{f}", i + 1);
        if !(g.start_s.is_finite() && g.start_s >= 0.0) {
            return invalid(
                key("start_s"),
                format!("must be a finite number >= 0, got {}", g.start_s),
            );
        }
        if !(g.duration_s.is_finite() && g.duration_s > 0.0) {
            return invalid(
                key("duration_s"),
                format!("must be a finite number > 0, got {}", g.duration_s),
            );
        }
        if g.peak_earth_mps.iter().any(|v| !v.is_finite()) {
            return invalid(key("peak_earth_mps"), "must be finite".into());
        }
    }
    Ok(())
}
