//! The robustness an LQR design is judged on: the perturbations it is flown through, and the
//! verdict (the failure rate with its interval, and what failure follows). The sweep runs
//! the flights (`quadsim::sweep::verify_lqr`); what is asked and what is concluded is here.

use serde::Serialize;

/// The perturbations a design is flown through, each drawn uniformly per run. A run fails as
/// a sweep's run does: diverged, past 90° of tilt, or ending more than 1 m from its reference.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Perturbations {
    /// The mass, as a factor on the design's: within ±10% by default.
    pub mass_scale: (f64, f64),
    /// The inertia tensor as a whole, a factor: ±20% by default (each moment alone would make
    /// the Crazyflie, whose `I_zz` is within 1% of `I_xx + I_yy`, physically impossible in
    /// half the draws).
    pub inertia_scale: (f64, f64),
    /// The motor time constant, a factor (airframes whose rotors lag): ±30% by default.
    pub motor_time_constant_scale: (f64, f64),
    /// A steady horizontal wind of up to this speed, m/s (default 2), from a direction drawn
    /// uniformly.
    pub max_wind_mps: f64,
    /// Roll and pitch impulses at a third of the run: this throttle amplitude at most, either
    /// sign (default 0.01).
    pub max_pulse_throttle: f64,
    /// How long each impulse lasts, s (default 0.05).
    pub pulse_duration_s: f64,
}

impl Default for Perturbations {
    fn default() -> Self {
        Self {
            mass_scale: (0.9, 1.1),
            inertia_scale: (0.8, 1.2),
            motor_time_constant_scale: (0.7, 1.3),
            max_wind_mps: 2.0,
            max_pulse_throttle: 0.01,
            pulse_duration_s: 0.05,
        }
    }
}

/// A parameter's rank correlation with failure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Correlated {
    /// The parameter, as a sweep file names it.
    pub parameter: String,
    /// Its Spearman correlation with failure, -1 to 1.
    pub spearman: f64,
}

/// The verdict on a design, as `lqr_design.json`'s `verify` holds it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Robustness {
    /// Runs flown.
    pub runs: u64,
    /// The seed of the draws.
    pub seed: u64,
    /// The model flown (`full`).
    pub model: &'static str,
    /// Runs that failed.
    pub failed: u64,
    /// `failed / runs`, 0..1.
    pub failure_rate: f64,
    /// The failure rate's Wilson 95% interval, 0..1.
    pub wilson_95: [f64; 2],
    /// The parameter with the largest |Spearman correlation| with failure (`None` when no
    /// run failed or every run did).
    pub most_correlated: Option<Correlated>,
    /// The parameters drawn, as a sweep file names them.
    pub varied: Vec<String>,
}

impl Robustness {
    /// The verdict in the words the command prints: the rate with its interval, then what
    /// failure follows most.
    pub fn lines(&self) -> [String; 2] {
        let [lo, hi] = self.wilson_95;
        [
            format!(
                "robustness verdict ({} runs on {}, seed {}): {} failed, {:.2}% (Wilson 95% {:.2}% to {:.2}%)",
                self.runs,
                self.model,
                self.seed,
                self.failed,
                100.0 * self.failure_rate,
                100.0 * lo,
                100.0 * hi
            ),
            match &self.most_correlated {
                Some(c) => format!(
                    "  most correlated with failure: {} (Spearman {:+.3})",
                    c.parameter, c.spearman
                ),
                None => {
                    "  most correlated with failure: none (no run failed, or every run did)".into()
                }
            },
        ]
    }
}
