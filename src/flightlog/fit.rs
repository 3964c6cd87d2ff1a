//! Fitting an airframe to flight logs: chosen parameters estimated by nonlinear least squares
//! (Levenberg-Marquardt) on the multi-step prediction error of [`predict`](super::predict),
//! with standard errors from the Jacobian, clustered by start point.
//!
//! Each parameter moves inside physical bounds through a smooth map of an unbounded unknown
//! `z`: `value = lo (hi/lo)^((1 + tanh z)/2)`, log-uniform between the bounds. The residuals
//! are the errors of every compared state at every horizon of every start point, each state
//! and horizon weighted by the inverse of its RMSE: first the nominal airframe's, then,
//! fitted once, the fit's own, and fitted again from there (so that each group weighs by its
//! own scatter, the condition for the standard errors to hold).

use super::explain::RateExplained;
use super::fit_parameters::{apply, unknowns, FitError, FitParameter};
use super::fit_problem::{FitScore, Lm, Problem};
use super::replay::{replay, PredictOptions};
use super::table::FlightLog;
use crate::airframe::Airframe;
use crate::models::ModelKind;
use nalgebra::{DMatrix, DVector};
use nalgebra034::DVector as LmVector;
use std::sync::atomic::{AtomicUsize, Ordering};

/// How to fit.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct FitOptions {
    /// What to estimate (default thrust, torque, flapping, centre_of_mass, effectiveness:
    /// the set that did best on held-out NanoBench flights, with every estimate identified;
    /// inertia then stays the published one, as effectiveness and inertia are one gain to
    /// such logs).
    pub parameters: Vec<FitParameter>,
    /// The model the prediction error is taken with (default `full`).
    pub model: ModelKind,
    /// The horizons whose errors are the residuals, s (default 0.02 to 0.1 every 0.02: short
    /// enough that an open-loop flight stays near the log, long enough to see inertia and
    /// motor lag).
    pub horizons_s: Vec<f64>,
    /// Time between start points, s (default 0.2, longer than the longest horizon, so that
    /// no two start points share a measured row and their errors are independent).
    pub every_s: f64,
    /// The model's step, s (default 0.001).
    pub dt_s: f64,
    /// As [`PredictOptions::min_height_m`] (default 0.1 m).
    pub min_height_m: f64,
    /// The most evaluations of every residual, per round of the fit (default 400).
    pub max_evaluations: usize,
}

with_options!(FitOptions);

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            parameters: vec![
                FitParameter::Thrust,
                FitParameter::Torque,
                FitParameter::Flapping,
                FitParameter::CentreOfMass,
                FitParameter::Effectiveness,
            ],
            model: ModelKind::Full,
            horizons_s: vec![0.02, 0.04, 0.06, 0.08, 0.1],
            every_s: 0.2,
            dt_s: 0.001,
            min_height_m: 0.1,
            max_evaluations: 400,
        }
    }
}

/// One estimated number.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// Its name: `thrust_scale` (`thrust_scale_1` .. `_4` per rotor), `torque_scale`, `inertia_xx_scale` .. `_zz_scale`,
    /// `motor_time_constant_s`, `rotor_drag_coeff_kg_per_rad`, `body_drag_x` .. `_z`.
    pub name: String,
    /// Its unit (`1` for a factor).
    pub unit: &'static str,
    /// Its value on the nominal airframe.
    pub nominal: f64,
    /// The estimate.
    pub value: f64,
    /// Its standard error (clustered by start point), in the same unit; NaN when the logs
    /// do not determine it.
    pub std_error: f64,
    /// The bounds the fit keeps it within.
    pub bounds: (f64, f64),
    /// True when it ended within 1% (in the log-uniform map) of a bound: its standard error
    /// then does not describe it.
    pub at_bound: bool,
}

/// What a fit found.
#[derive(Debug, Clone)]
pub struct Fit {
    /// The fitted airframe (the nominal one with the estimates put in).
    pub airframe: Airframe,
    /// The fitted command delay, s (0 when not fitted): not the airframe's, so predict with
    /// it as [`PredictOptions::command_delay_s`].
    pub command_delay_s: f64,
    /// Every estimate, in [`FitParameter::ALL`]'s order.
    pub estimates: Vec<Estimate>,
    /// The correlations between estimates (clustered), \[i\]\[j\].
    pub correlations: Vec<Vec<f64>>,
    /// The start points used, over every log.
    pub starts: usize,
    /// The residuals (logged state errors) fitted.
    pub residuals: usize,
    /// The training logs' errors with the nominal airframe and with the fitted one.
    pub nominal: FitScore,
    /// See `nominal`.
    pub fitted: FitScore,
    /// What the logged commands explain of the rotation, with the nominal and the fitted
    /// airframe, per body axis, over the longest horizon.
    pub explained: Vec<RateExplained>,
    /// How many times every start point was flown.
    pub evaluations: usize,
    /// Why the last round stopped.
    pub termination: String,
    /// What the reader should know (the inertia held at a physical limit, ...).
    pub notes: Vec<String>,
    /// Why the fitted airframe is not offered as trustworthy: an estimate held at a bound
    /// (the model lacks something the logs need, and that parameter stands in for it), two
    /// estimates the logs do not tell apart, or a singular Jacobian. Empty when it is.
    pub distrust: Vec<String>,
}

/// Two estimates correlated beyond this are not identified apart.
pub const MAX_IDENTIFIED_CORRELATION: f64 = 0.95;

impl Fit {
    /// True when nothing in [`Fit::distrust`] speaks against the fitted airframe.
    pub fn trustworthy(&self) -> bool {
        self.distrust.is_empty()
    }
}

/// Fits `nominal` to `logs` (see the module); `progress` hears the count of evaluations.
pub fn fit(
    logs: &[FlightLog],
    nominal: &Airframe,
    options: &FitOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Fit, FitError> {
    if logs.is_empty() {
        return Err(FitError::Options("give at least one log to fit".into()));
    }
    if options.parameters.is_empty() {
        return Err(FitError::Options(
            "fit: give at least one parameter (thrust, torque, inertia, motor_lag, rotor_drag, body_drag)".into(),
        ));
    }
    if !(1..=100_000).contains(&options.max_evaluations) {
        return Err(FitError::Options(format!(
            "max_evaluations: must be 1 to 100000, got {}",
            options.max_evaluations
        )));
    }
    if options.parameters.contains(&FitParameter::Thrust)
        && options.parameters.contains(&FitParameter::RotorThrust)
    {
        return Err(FitError::Options(
            "fit: thrust and rotor_thrust are one thrust two ways: give one".into(),
        ));
    }
    let unknowns = unknowns(nominal, &options.parameters)?;
    let predict_options = PredictOptions {
        models: vec![options.model],
        horizons_s: options.horizons_s.clone(),
        every_s: options.every_s,
        dt_s: options.dt_s,
        min_height_m: options.min_height_m,
        command_delay_s: 0.0,
    };
    let replays = logs
        .iter()
        .enumerate()
        .map(|(index, log)| {
            replay(log, nominal, &predict_options).map_err(|error| FitError::Log { index, error })
        })
        .collect::<Result<Vec<_>, _>>()?;
    if options.parameters.contains(&FitParameter::MotorLag)
        && replays.iter().any(|r| r.measured_speeds)
    {
        return Err(FitError::Options(
            "fit motor_lag: these logs' commands are measured rotor speeds (omega1..4), which the motor lag has already shaped; leave motor_lag out".into(),
        ));
    }
    let evaluations = AtomicUsize::new(0);
    let mut problem = Problem {
        replays,
        nominal,
        unknowns,
        model: options.model,
        weights: Vec::new(),
        horizons_s: options.horizons_s.clone(),
        evaluations: &evaluations,
        progress,
    };
    let z0: Vec<f64> = problem.unknowns.iter().map(|u| u.z_of(u.start)).collect();
    let nominal_errors = problem.errors_with(nominal, 0.0);
    let nominal_score = problem.score(&nominal_errors);
    // Round one weighs by the starting airframe's scatter, round two by round one's.
    let start_errors = problem.errors(&z0);
    problem.reweight(&start_errors);
    let n = z0.len();
    let m = problem.residuals(&start_errors).0.len();
    if m < 2 * n {
        return Err(FitError::Options(format!(
            "the logs give {m} state errors for {n} unknowns: the fit needs at least twice as many (more logs, start points or horizons)"
        )));
    }
    let mut z = z0;
    let mut termination = String::new();
    // The errors at the latest z (the residuals' layout, and so m, is the same at every z).
    let mut latest = start_errors;
    for _round in 0..2 {
        let lm = Lm {
            problem: &problem,
            z: LmVector::from_vec(z.clone()),
            m,
        };
        let n = z.len();
        let solver = levenberg_marquardt::LevenbergMarquardt::new()
            .with_patience((options.max_evaluations / (n + 1)).max(1));
        let (done, report) = solver.minimize(lm);
        z = done.z.iter().copied().collect();
        termination = format!("{:?}", report.termination);
        latest = problem.errors(&z);
        problem.reweight(&latest);
    }
    // The covariance of z: the sandwich (JᵀJ)⁻¹ (Σ_c g_c g_cᵀ) (JᵀJ)⁻¹ over start points c,
    // g_c = J_cᵀ r_c, with the small-sample factor G/(G-1): the errors along one start's
    // horizons share its start state's error, those of different starts do not.
    let fitted_errors = latest;
    let (r, cluster) = problem.residuals(&fitted_errors);
    let m = r.len();
    let n = z.len();
    let j = problem.jacobian(&z, m);
    let groups = cluster.last().map_or(0, |c| c + 1);
    let mut meat = DMatrix::<f64>::zeros(n, n);
    let mut g = DVector::<f64>::zeros(n);
    let mut current = usize::MAX;
    for i in 0..=m {
        if i == m || cluster[i] != current {
            if current != usize::MAX {
                meat += &g * g.transpose();
            }
            g.fill(0.0);
            if i == m {
                break;
            }
            current = cluster[i];
        }
        for k in 0..n {
            g[k] += j[(i, k)] * r[i];
        }
    }
    // An estimate at a bound has no slope in z and no error to give: the covariance is of
    // the others, those at a bound held.
    let free: Vec<usize> = (0..n)
        .filter(|k| (0.01..=0.99).contains(&problem.unknowns[*k].share(z[*k])))
        .collect();
    let jtj = j.transpose() * &j;
    let pick =
        |a: &DMatrix<f64>| DMatrix::from_fn(free.len(), free.len(), |r, c| a[(free[r], free[c])]);
    let cov_free = pick(&jtj).try_inverse().map(|inv| {
        let factor = if groups > 1 {
            groups as f64 / (groups as f64 - 1.0)
        } else {
            f64::NAN
        };
        &inv * pick(&meat) * &inv * factor
    });
    let cov = cov_free.map(|c| {
        let mut full = DMatrix::from_element(n, n, f64::NAN);
        for (r, a) in free.iter().enumerate() {
            for (col, b) in free.iter().enumerate() {
                full[(*a, *b)] = c[(r, col)];
            }
        }
        full
    });
    let values: Vec<f64> = problem
        .unknowns
        .iter()
        .zip(&z)
        .map(|(u, z)| u.value(*z))
        .collect();
    let mut notes = Vec::new();
    for (u, v) in problem.unknowns.iter().zip(&values) {
        match u.parameter {
            FitParameter::Effectiveness => notes.push(format!(
                "{} = {v:.4}: not physical; the vehicle felt this share of the torque about body {} that the command map gives the logged commands' differences between rotors (fitted.urdf's rotor arms carry it)",
                u.name,
                ["x", "y"][u.component]
            )),
            FitParameter::Delay => notes.push(format!(
                "command_delay_s = {v:.4} s: not the airframe's; predict with it as `flightlog predict --command-delay {v:.4}`"
            )),
            _ => {}
        }
    }
    let mut fitted = apply(nominal, &problem.unknowns, &values);
    // A rigid body's principal moments obey the triangle inequality; a fit at a flat body's
    // limit may step past it by less than its error: held at the limit.
    let d = fitted.inertia_body_kgm2.diagonal();
    for (a, b, c, name) in [(0, 1, 2, "zz"), (1, 2, 0, "xx"), (2, 0, 1, "yy")] {
        if d[c] > d[a] + d[b] {
            fitted.inertia_body_kgm2[(c, c)] = d[a] + d[b];
            notes.push(format!(
                "inertia_{name}: the fit's {:.6e} kg·m² exceeds the sum of the other two moments, which no rigid body can; held at that limit, {:.6e}",
                d[c],
                d[a] + d[b]
            ));
        }
    }
    if nominal.gym.is_some() {
        notes.push("the nominal airframe is in gym-pybullet-drones' dialect: fitted.urdf is in quadsim's, without its <properties>, which only that project's own physics modes use".into());
    }
    if cov.is_none() {
        notes.push("the Jacobian is singular: some estimate is not determined by these logs (the standard errors are not given)".into());
    }
    let estimates: Vec<Estimate> = problem
        .unknowns
        .iter()
        .enumerate()
        .map(|(k, u)| {
            // A variance is NaN for an estimate at a bound (f64::max would turn it into 0).
            let se_z = cov.as_ref().map_or(f64::NAN, |c| {
                if c[(k, k)] >= 0.0 {
                    c[(k, k)].sqrt()
                } else {
                    f64::NAN
                }
            });
            let share = u.share(z[k]);
            Estimate {
                name: u.name.clone(),
                unit: u.unit,
                nominal: u.nominal,
                value: values[k],
                std_error: se_z * u.dvalue_dz(z[k]).abs(),
                bounds: (u.lo, u.hi),
                at_bound: !(0.01..=0.99).contains(&share),
            }
        })
        .collect();
    let mut distrust = Vec::new();
    for e in &estimates {
        if e.at_bound {
            let which = if e.value > (e.bounds.0 * e.bounds.1).sqrt() {
                "upper"
            } else {
                "lower"
            };
            notes.push(format!(
                "{}: held at its {which} bound ({:e} to {:e}), not an estimate: its standard error does not describe it",
                e.name, e.bounds.0, e.bounds.1
            ));
            distrust.push(format!(
                "{} ended at its {which} bound: the model lacks something these logs need, and {} stands in for it",
                e.name, e.name
            ));
        }
    }
    if cov.is_none() {
        distrust
            .push("the Jacobian is singular: some estimate is not determined by these logs".into());
    }
    let correlations: Vec<Vec<f64>> = (0..n)
        .map(|a| {
            (0..n)
                .map(|b| match &cov {
                    Some(c) => c[(a, b)] / (c[(a, a)] * c[(b, b)]).sqrt(),
                    None => f64::NAN,
                })
                .collect()
        })
        .collect();
    for a in 0..n {
        for b in a + 1..n {
            let r = correlations[a][b];
            if r.abs() > MAX_IDENTIFIED_CORRELATION {
                distrust.push(format!(
                    "{} and {} are correlated at {r:.2}: these logs do not tell them apart",
                    estimates[a].name, estimates[b].name
                ));
            }
        }
    }
    let starts = problem.replays.iter().map(|r| r.starts.len()).sum();
    let residuals = problem
        .replays
        .iter()
        .map(|r| {
            r.measured
                .iter()
                .flatten()
                .flatten()
                .filter(|m| m.is_some_and(f64::is_finite))
                .count()
        })
        .sum();
    // The fitted airframe's errors: the last round's, unless a moment was held at its limit.
    let fitted_errors = if fitted == problem.airframe(&z) {
        fitted_errors
    } else {
        problem.errors_with(&fitted, problem.delay_s(&z))
    };
    let fitted_score = problem.score(&fitted_errors);
    let mut explained = problem.explained("nominal", &nominal_errors);
    explained.extend(problem.explained("fitted", &fitted_errors));
    Ok(Fit {
        command_delay_s: problem.delay_s(&z),
        airframe: fitted,
        estimates,
        correlations,
        starts,
        residuals,
        nominal: nominal_score,
        fitted: fitted_score,
        explained,
        evaluations: evaluations.load(Ordering::Relaxed),
        termination,
        notes,
        distrust,
    })
}
