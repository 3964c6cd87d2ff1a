//! The robustness verdict of an LQR design: the design flown as it is on `full`, through the
//! sweep machinery, over seeded perturbations of the airframe, the wind and an attitude
//! impulse; the failure rate with its Wilson interval and the parameter most correlated with
//! failure.

use super::exec::{run_all, Execution};
use super::file::{fingerprint, Distribution, Sweep, Values, MAX_RUNS};
use super::params::Parameter;
use super::record::RunRecord;
use super::stats::{failure_correlations, summary_markdown, wilson_95, Tally};
use crate::airframe::Airframe;
use crate::control::LqrDesign;
use crate::input::{Channel, Pulse};
use crate::models::ModelKind;
use crate::scenario::{ControllerChoice, Scenario};
use crate::wind::WindField;
use nalgebra::Vector3;

/// Mass within ±10% of the design's.
pub const VERIFY_MASS: (f64, f64) = (0.9, 1.1);
/// The inertia tensor within ±20%, as a whole (each moment alone would make the
/// Crazyflie, whose `I_zz` is within 1% of `I_xx + I_yy`, physically impossible in half the
/// draws).
pub const VERIFY_INERTIA: (f64, f64) = (0.8, 1.2);
/// The motor time constant within ±30% (airframes whose rotors lag).
pub const VERIFY_MOTOR: (f64, f64) = (0.7, 1.3);
/// A steady horizontal wind of up to this speed, m/s, from a direction drawn uniformly.
pub const VERIFY_WIND_MPS: f64 = 2.0;
/// The roll and pitch impulses: this throttle amplitude at most, either sign, for 50 ms.
pub const VERIFY_PULSE: f64 = 0.01;

/// Why a verification could not run.
#[derive(Debug, thiserror::Error)]
pub enum VerifyError {
    #[error("--verify: the run count must be 1 to {MAX_RUNS}, got {0}")]
    Runs(u64),
    #[error("--verify: the scenario has no controller to replace with the design")]
    NoController,
    #[error("--verify: {0}")]
    Run(String),
}

/// The verdict.
#[derive(Debug, Clone)]
pub struct Verdict {
    /// The sweep that ran (its parameters, seed and run count).
    pub sweep: Sweep,
    /// One row per run.
    pub rows: Vec<RunRecord>,
    /// Failed runs.
    pub failed: u64,
    /// The failure rate's Wilson 95% interval.
    pub wilson_95: (f64, f64),
    /// The parameter with the largest |Spearman correlation| with failure, and that
    /// correlation (`None` when no run failed or every run did).
    pub most_correlated: Option<(String, f64)>,
    /// The sweep's summary (`summary_markdown`).
    pub summary: String,
}

impl Verdict {
    /// Runs.
    pub fn runs(&self) -> u64 {
        self.rows.len() as u64
    }
    /// The failure rate, 0..1.
    pub fn rate(&self) -> f64 {
        self.failed as f64 / self.runs().max(1) as f64
    }
}

/// Flies `design` as it is in `base` (its controller replaced by the design) on `full`, over
/// `runs` seeded draws (`seed`): mass ±10%, the inertia ±20%, the motor time constant ±30%
/// (when the airframe's rotors lag), a steady wind of 0 to 2 m/s from any direction, and
/// roll and pitch impulses of up to 0.01 throttle for 50 ms at a third of the run. A run
/// fails as a sweep's run does: diverged, past 90° of tilt, or ending more than 1 m from its
/// reference.
pub fn verify_lqr(
    base: &Scenario,
    airframe: &Airframe,
    design: &LqrDesign,
    runs: u64,
    seed: u64,
    exec: &Execution<'_>,
) -> Result<Verdict, VerifyError> {
    if runs == 0 || runs > MAX_RUNS {
        return Err(VerifyError::Runs(runs));
    }
    let mut sc = base.clone();
    let plan = sc.controller.as_mut().ok_or(VerifyError::NoController)?;
    plan.choice = ControllerChoice::LqrDesigned(Box::new(design.clone()));
    sc.models = vec![ModelKind::Full];
    // The steady wind: 1 m/s along x, scaled by a draw in [0, 2] and turned by one in
    // [0, 360); any turbulence the scenario has stays.
    let wind = sc.wind.get_or_insert_with(WindField::default);
    wind.steady_earth_mps = Vector3::new(1.0, 0.0, 0.0);
    let at_s = sc.run.duration_s / 3.0;
    let first_pulse = sc.pulses.len();
    for channel in [Channel::Roll, Channel::Pitch] {
        sc.pulses.push(Pulse {
            channel,
            start_s: at_s,
            duration_s: 0.05,
            amplitude: 0.0,
        });
    }
    let uniform = |(min, max): (f64, f64)| Values::Drawn(Distribution::Uniform { min, max });
    let mut vary = vec![(
        "airframe.mass_scale".to_string(),
        Parameter::MassScale,
        uniform(VERIFY_MASS),
    )];
    vary.push((
        "airframe.inertia_scale".into(),
        Parameter::InertiaScaleAll,
        uniform(VERIFY_INERTIA),
    ));
    let tau = airframe
        .rotors
        .iter()
        .map(|r| r.motor_time_constant_s)
        .fold(0.0, f64::max);
    if tau > 0.0 {
        vary.push((
            "motors.time_constant_s".into(),
            Parameter::MotorTimeConstant,
            uniform((VERIFY_MOTOR.0 * tau, VERIFY_MOTOR.1 * tau)),
        ));
    }
    vary.push((
        "wind.steady_scale".into(),
        Parameter::WindScale,
        uniform((0.0, VERIFY_WIND_MPS)),
    ));
    vary.push((
        "wind.steady_rotate_deg".into(),
        Parameter::WindRotate,
        uniform((0.0, 360.0)),
    ));
    for k in 0..2 {
        vary.push((
            format!("pulse{}.amplitude", first_pulse + k + 1),
            Parameter::PulseAmplitude(first_pulse + k),
            uniform((-VERIFY_PULSE, VERIFY_PULSE)),
        ));
    }
    // What identifies the verification in its summary: the scenario, the draws and the gain.
    let identity = format!(
        "{} {runs} {seed} {:?} {:?}",
        sc.name,
        vary.iter().map(|(n, _, v)| (n, v)).collect::<Vec<_>>(),
        design.k.as_slice()
    );
    let sweep = Sweep {
        name: format!("{}_verify", sc.name),
        source: sc.source.clone(),
        scenario: sc.name.clone(),
        runs,
        seed,
        models: Some(vec![ModelKind::Full]),
        targets: vec![None; vary.len()],
        vary,
        fail_on_collision: false,
        fingerprint: fingerprint(identity.as_bytes()),
    };
    let indices: Vec<u64> = (0..runs).collect();
    let rows = run_all(&sweep, &sc, &indices, exec)
        .map_err(VerifyError::Run)?
        .ok_or_else(|| VerifyError::Run("interrupted".into()))?;
    let failed = rows.iter().filter(|r| r.failed()).count() as u64;
    // One model (full), so its tally's rows are all the rows.
    let tally = Tally::from_rows(&rows);
    let most_correlated = tally
        .models
        .first()
        .map(|m| failure_correlations(&sweep, m))
        .unwrap_or_default()
        .into_iter()
        .filter(|(_, c)| c.is_finite())
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    let summary = summary_markdown(&sweep, &tally);
    Ok(Verdict {
        wilson_95: wilson_95(failed, rows.len() as u64),
        sweep,
        rows,
        failed,
        most_correlated,
        summary,
    })
}
