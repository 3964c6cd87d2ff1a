//! The robustness verdict of an LQR design: the design flown as it is on `full`, through the
//! sweep machinery, over seeded perturbations of the airframe, the wind and an attitude
//! impulse; the failure rate with its Wilson interval and the parameter most correlated with
//! failure.

use super::exec::{run_all, Execution};
use super::file::{fingerprint, Distribution, Sweep, Values, Varied, MAX_RUNS};
use super::params::Parameter;
use super::record::RunRecord;
use super::stats::{failure_correlations, summary_markdown, wilson_95, Tally};
use crate::airframe::Airframe;
use crate::control::{Correlated, LqrDesign, Perturbations, Robustness};
use crate::input::{Channel, Pulse};
use crate::models::ModelKind;
use crate::scenario::{ControllerChoice, Scenario};
use crate::wind::WindField;
use nalgebra::Vector3;

/// Why a verification could not run.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum VerifyError {
    /// The run count is not 1 to [`MAX_RUNS`].
    #[error("--verify: the run count must be 1 to {MAX_RUNS}, got {0}")]
    Runs(u64),
    /// The scenario has no controller to replace with the design.
    #[error("--verify: the scenario has no controller to replace with the design")]
    NoController,
    /// The runs could not be made.
    #[error("--verify: {0}")]
    Run(String),
}

/// A verification flown: the verdict, and the sweep and rows behind it.
#[derive(Debug, Clone)]
pub struct Verification {
    /// The verdict.
    pub verdict: Robustness,
    /// The sweep that ran (its parameters, seed and run count).
    pub sweep: Sweep,
    /// One row per run.
    pub rows: Vec<RunRecord>,
    /// The sweep's summary (`summary_markdown`).
    pub summary: String,
}

/// Flies `design` as it is in `base` (its controller replaced by the design) on `full`, over
/// `runs` seeded draws (`seed`) of the [`Perturbations`] (the motor time constant only when
/// the airframe's rotors lag; the wind from any direction; the impulses at a third of the
/// run).
pub fn verify_lqr(
    base: &Scenario,
    airframe: &Airframe,
    design: &LqrDesign,
    perturbations: &Perturbations,
    runs: u64,
    seed: u64,
    exec: &Execution<'_>,
) -> Result<Verification, VerifyError> {
    let p = perturbations;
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
            duration_s: p.pulse_duration_s,
            amplitude: 0.0,
        });
    }
    let uniform = |(min, max): (f64, f64)| Values::Drawn(Distribution::Uniform { min, max });
    let mut vary = vec![Varied::every_vehicle(
        "airframe.mass_scale",
        Parameter::MassScale,
        uniform(p.mass_scale),
    )];
    vary.push(Varied::every_vehicle(
        "airframe.inertia_scale",
        Parameter::InertiaScaleAll,
        uniform(p.inertia_scale),
    ));
    let tau = airframe
        .rotors
        .iter()
        .map(|r| r.motor_time_constant_s)
        .fold(0.0, f64::max);
    if tau > 0.0 {
        vary.push(Varied::every_vehicle(
            "motors.time_constant_s",
            Parameter::MotorTimeConstant,
            uniform((
                p.motor_time_constant_scale.0 * tau,
                p.motor_time_constant_scale.1 * tau,
            )),
        ));
    }
    vary.push(Varied::every_vehicle(
        "wind.steady_scale",
        Parameter::WindScale,
        uniform((0.0, p.max_wind_mps)),
    ));
    vary.push(Varied::every_vehicle(
        "wind.steady_rotate_deg",
        Parameter::WindRotate,
        uniform((0.0, 360.0)),
    ));
    for k in 0..2 {
        vary.push(Varied::every_vehicle(
            format!("pulse{}.amplitude", first_pulse + k + 1),
            Parameter::PulseAmplitude(first_pulse + k),
            uniform((-p.max_pulse_throttle, p.max_pulse_throttle)),
        ));
    }
    // What identifies the verification in its summary: the scenario, the draws and the gain.
    let identity = format!(
        "{} {runs} {seed} {:?} {:?}",
        sc.name,
        vary.iter()
            .map(|v| (&v.name, &v.values))
            .collect::<Vec<_>>(),
        design.k.as_slice()
    );
    let sweep = Sweep {
        name: format!("{}_verify", sc.name),
        source: sc.source.clone(),
        scenario: sc.name.clone(),
        runs,
        seed,
        models: Some(vec![ModelKind::Full]),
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
    let (lo, hi) = wilson_95(failed, rows.len() as u64);
    Ok(Verification {
        verdict: Robustness {
            runs: rows.len() as u64,
            seed,
            model: ModelKind::Full.name(),
            failed,
            failure_rate: failed as f64 / (rows.len() as u64).max(1) as f64,
            wilson_95: [lo, hi],
            most_correlated: most_correlated.map(|(parameter, spearman)| Correlated {
                parameter,
                spearman,
            }),
            varied: sweep.vary.iter().map(|v| v.name.clone()).collect(),
        },
        sweep,
        rows,
        summary,
    })
}
