//! An LQR design and the analysis of its loop in one serialisable shape: what
//! `scenario design lqr` writes as `lqr_design.json` and what Python's `design_lqr` returns.

use super::analysis::LoopAnalysis;
use super::design::{LqrDesign, SpeedSource, INPUT_NAMES};
use super::riccati::eigenvalues;
use crate::control::margins::LoopMargins;
use nalgebra::{Complex, DMatrix};
use serde::Serialize;

/// A number where infinity is a possible value: `None` (JSON `null`, Python `None`) for ±∞
/// and NaN, the number otherwise.
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

fn pairs(v: &[Complex<f64>]) -> Vec<[f64; 2]> {
    v.iter().map(|z| [z.re, z.im]).collect()
}

/// One rotor's margins at the plant input, its throttle channel broken alone. Each `None`
/// is an infinite margin, or one that does not exist (no crossover, no phase margin).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct MarginReport {
    /// The rotor, 1..4.
    pub rotor: usize,
    /// Gain margin upward, a factor (`None`: infinite).
    pub gain_margin_up: Option<f64>,
    /// The same in dB.
    pub gain_margin_up_db: Option<f64>,
    /// Gain margin downward, a factor in (0, 1) (`None`: down to 0).
    pub gain_margin_down: Option<f64>,
    /// The same in dB (negative).
    pub gain_margin_down_db: Option<f64>,
    /// Phase margin, deg.
    pub phase_margin_deg: Option<f64>,
    /// Gain crossover, rad/s.
    pub crossover_radps: Option<f64>,
    /// Delay margin, s: the phase margin spent at the crossover.
    pub delay_margin_s: Option<f64>,
    /// Disk margin α.
    pub disk_margin_alpha: f64,
    /// The gain factors that disk guarantees, low and high (`None`: infinite).
    pub disk_gain_range: [Option<f64>; 2],
    /// The phase that disk guarantees, ± deg.
    pub disk_phase_deg: f64,
}

impl MarginReport {
    fn new(rotor: usize, c: &LoopMargins) -> Self {
        let (lo, hi) = c.disk_gain_range();
        Self {
            rotor,
            gain_margin_up: c.gain_up.and_then(finite),
            gain_margin_up_db: finite(c.gain_up_db()),
            gain_margin_down: c.gain_down.and_then(finite),
            gain_margin_down_db: finite(c.gain_down_db()),
            phase_margin_deg: c.phase_deg,
            crossover_radps: c.crossover_radps,
            delay_margin_s: c.delay_s,
            disk_margin_alpha: c.disk_alpha,
            disk_gain_range: [finite(lo), finite(hi)],
            disk_phase_deg: c.disk_phase_deg(),
        }
    }
}

/// The loop that will fly: the airframe's full linear plant under the design's controller.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct LoopReport {
    /// The plant's states.
    pub plant_states: usize,
    /// The controller's own states (observer, integrators, the command in flight).
    pub controller_states: usize,
    /// Its eigenvalues, discrete, `[re, im]`.
    pub eigenvalues_discrete: Vec<[f64; 2]>,
    /// The same as `ln z / T`, 1/s.
    pub eigenvalues_continuous_per_s: Vec<[f64; 2]>,
    /// The largest |z|.
    pub spectral_radius: f64,
    /// Whether every |z| < 1.
    pub stable: bool,
    /// Per rotor, when the loop is stable (`None` otherwise).
    pub margins: Option<Vec<MarginReport>>,
}

/// An LQR design, its matrices, and the analysis of the loop it closes.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
#[allow(non_snake_case)] // The matrices keep their names.
pub struct DesignReport {
    /// The airframe, as it was given (a built-in's name or a path).
    pub airframe: String,
    /// The controller period, s.
    pub period_s: f64,
    /// The states of the plant it was designed on: 12 or 16.
    pub design_model_states: usize,
    /// Designed for a one-period computation delay.
    pub computation_delay: bool,
    /// Where a 16-state design gets the rotor speeds (`None` on 12 states).
    pub rotor_speeds: Option<&'static str>,
    /// The design model's state order.
    pub state_order: Vec<String>,
    /// The inputs' order.
    pub input_order: Vec<&'static str>,
    /// The control law, in words.
    pub controller: &'static str,
    /// The hover throttles.
    pub delta0: [f64; 4],
    /// The hover rotor speeds, rad/s (airframes with rotor speeds).
    pub omega0_radps: Option<[f64; 4]>,
    /// Q.
    pub Q: Vec<Vec<f64>>,
    /// R.
    pub R: Vec<Vec<f64>>,
    /// The continuous plant's A.
    pub A: Vec<Vec<f64>>,
    /// The continuous plant's B.
    pub B: Vec<Vec<f64>>,
    /// The discrete design model's A.
    pub A_d: Vec<Vec<f64>>,
    /// The discrete design model's B.
    pub B_d: Vec<Vec<f64>>,
    /// The Riccati solution.
    pub P: Vec<Vec<f64>>,
    /// The gain, 4 × n.
    pub K: Vec<Vec<f64>>,
    /// ‖AᵀPA − P − AᵀPB(R + BᵀPB)⁻¹BᵀPA + Q‖ / ‖P‖.
    pub dare_residual: f64,
    /// The design model's closed-loop eigenvalues, discrete, `[re, im]`.
    pub eigenvalues_discrete: Vec<[f64; 2]>,
    /// The same as `ln z / T`, 1/s.
    pub eigenvalues_continuous_per_s: Vec<[f64; 2]>,
    /// The loop that will fly.
    #[serde(rename = "loop")]
    pub loop_: LoopReport,
    /// What the analysis warns of.
    pub warnings: Vec<String>,
}

/// The control law of every design, in words.
const CONTROLLER: &str = "u = delta0 - K (z - z_ref), each rotor saturated to [0, 1], yaw error wrapped; z: the body states, the observer's rotor speeds (omega*), the integrated errors (int_*), the command in flight (delta*_prev)";

impl DesignReport {
    /// The report of `design` for the airframe given as `airframe`, with `analysis` of its
    /// loop ([`super::analyse`]).
    pub fn new(airframe: &str, design: &LqrDesign, analysis: &LoopAnalysis) -> Self {
        let period_s = design.period_s;
        let discrete = eigenvalues(&design.closed_loop()).unwrap_or_default();
        Self {
            airframe: airframe.to_string(),
            period_s,
            design_model_states: design.layout.plant(),
            computation_delay: design.layout.delay,
            rotor_speeds: design
                .layout
                .speeds
                .then_some(match design.options.rotor_speeds {
                    SpeedSource::Observer => "observer",
                    SpeedSource::Telemetry => "telemetry",
                }),
            state_order: design.state_names(),
            input_order: INPUT_NAMES.to_vec(),
            controller: CONTROLLER,
            delta0: design.trim,
            omega0_radps: design.trim_speeds_radps,
            Q: rows(&design.q),
            R: rows(&design.r),
            A: rows(&design.a),
            B: rows(&design.b),
            A_d: rows(&design.a_d),
            B_d: rows(&design.b_d),
            P: rows(&design.p),
            K: rows(&design.k),
            dare_residual: design.residual(),
            eigenvalues_discrete: pairs(&discrete),
            eigenvalues_continuous_per_s: discrete
                .iter()
                .map(|z| {
                    let s = z.ln() / period_s;
                    [s.re, s.im]
                })
                .collect(),
            loop_: LoopReport {
                plant_states: analysis.plant_states,
                controller_states: analysis.controller_states,
                eigenvalues_discrete: pairs(&analysis.eigenvalues),
                eigenvalues_continuous_per_s: pairs(&analysis.continuous_eigenvalues(period_s)),
                spectral_radius: analysis.spectral_radius,
                stable: analysis.stable(),
                margins: analysis.margins.as_ref().map(|m| {
                    m.iter()
                        .enumerate()
                        .map(|(j, c)| MarginReport::new(j + 1, c))
                        .collect()
                }),
            },
            warnings: analysis.warnings.clone(),
        }
    }
}
