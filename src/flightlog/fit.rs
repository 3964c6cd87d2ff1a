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

use super::explain::{correlation_and_gain, RateExplained};
use super::predict::{errors, replay, PredictError, PredictOptions, Replay};
use super::table::FlightLog;
use crate::airframe::{Airframe, N_ROTORS};
use crate::models::ModelKind;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
// The levenberg-marquardt crate is built on nalgebra 0.34; its matrices cross here only.
use nalgebra034::{DMatrix as LmMatrix, DVector as LmVector, Dyn as LmDyn, Owned as LmOwned};
use std::fmt;
use std::str::FromStr;
use std::sync::atomic::{AtomicUsize, Ordering};

/// What a fit can estimate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FitParameter {
    /// Every rotor's thrust, one factor on `thrust_per_throttle_n` and on the command map's
    /// coefficients (the two stay in proportion, so raw commands and throttles agree).
    Thrust,
    /// Each rotor's thrust apart, four factors as `thrust`'s (a vehicle whose rotors differ,
    /// or whose centre of mass is off, needs different commands on each to hover; one
    /// factor for all reads that as torques). In place of `thrust`.
    RotorThrust,
    /// Every rotor's reaction torque, one factor on `yaw_torque_per_throttle_nm`.
    Torque,
    /// The moments of inertia about body x, y and z, three factors (`S^½ I S^½`, which keeps
    /// the tensor positive definite and scales its diagonal).
    Inertia,
    /// The motors' time constant, s (spin-up; spin-down in the same ratio, or equal when
    /// there was none); needs `max_speed_radps`.
    MotorLag,
    /// The rotor drag k_d, kg/rad, one for every rotor; needs `max_speed_radps`.
    RotorDrag,
    /// The quadratic body drag c_x, c_y, c_z, N/(m/s)².
    BodyDrag,
    /// The blade-flapping moment k_flap, kg·m/rad, one for every rotor (the moment
    /// `-k_flap ω (v_hub × e_z)` that the rotors' flapping, and their drag acting above the
    /// centre of mass, give a vehicle moving through the air); either sign, from 0 when the
    /// airframe has none; needs `max_speed_radps`.
    Flapping,
    /// Not physical: how much of the roll and pitch torque that the command map gives the
    /// commands' differences between rotors the vehicle feels, two factors (about body x and
    /// y), put in as the rotors' arms scaled (y for x, x for y). A value far from 1 says the
    /// logged commands do not describe the torque the rotors gave, and by how much.
    Effectiveness,
    /// The centre of mass's offset from the airframe's, in body x and y, m (the rotors' arms
    /// moved by minus it, before `effectiveness` scales them): the static torque the thrust
    /// then has, which the firmware's integrators hold against; either sign.
    CentreOfMass,
    /// The time from a logged command to its effect, s (the firmware's and the motors'
    /// latency, and the log's sampling of its commands); the prediction then reads the
    /// commands that long before each step (`flightlog predict --command-delay`).
    Delay,
}

impl FitParameter {
    /// Every parameter, in report order.
    pub const ALL: [FitParameter; 11] = [
        FitParameter::Thrust,
        FitParameter::RotorThrust,
        FitParameter::Torque,
        FitParameter::Inertia,
        FitParameter::MotorLag,
        FitParameter::RotorDrag,
        FitParameter::BodyDrag,
        FitParameter::Flapping,
        FitParameter::CentreOfMass,
        FitParameter::Effectiveness,
        FitParameter::Delay,
    ];

    /// The name on the command line.
    pub fn name(&self) -> &'static str {
        match self {
            FitParameter::Thrust => "thrust",
            FitParameter::RotorThrust => "rotor_thrust",
            FitParameter::Torque => "torque",
            FitParameter::Inertia => "inertia",
            FitParameter::MotorLag => "motor_lag",
            FitParameter::RotorDrag => "rotor_drag",
            FitParameter::BodyDrag => "body_drag",
            FitParameter::Flapping => "flapping",
            FitParameter::Effectiveness => "effectiveness",
            FitParameter::CentreOfMass => "centre_of_mass",
            FitParameter::Delay => "delay",
        }
    }
}

impl fmt::Display for FitParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for FitParameter {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        FitParameter::ALL
            .into_iter()
            .find(|p| p.name() == s.trim())
            .ok_or_else(|| {
                format!(
                    "unknown fit parameter '{s}'; known: thrust, rotor_thrust, torque, inertia, motor_lag, rotor_drag, body_drag, flapping, effectiveness, centre_of_mass, delay"
                )
            })
    }
}

/// How to fit.
#[derive(Debug, Clone, PartialEq)]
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

/// The weighted cost and the RMSE of each state at each horizon, for one airframe.
#[derive(Debug, Clone, PartialEq)]
pub struct FitScore {
    /// The RMSE per compared state and horizon, SI units: (state, horizon_s, rmse).
    pub rmse: Vec<(&'static str, f64, f64)>,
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
    /// The correlations between estimates (clustered), [i][j].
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

/// Why a fit cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    /// The options or the airframe.
    #[error("{0}")]
    Options(String),
    /// A log, by its index among those given.
    #[error("log {index}: {error}")]
    Log { index: usize, error: PredictError },
}

/// One unknown: which parameter, which component, and its bounds and start.
#[derive(Debug, Clone)]
struct Unknown {
    parameter: FitParameter,
    component: usize,
    name: String,
    unit: &'static str,
    nominal: f64,
    start: f64,
    lo: f64,
    hi: f64,
    /// Uniform between the bounds (a parameter of either sign), not log-uniform.
    signed: bool,
}

impl Unknown {
    fn value(&self, z: f64) -> f64 {
        let u = 0.5 * (1.0 + z.tanh());
        if self.signed {
            self.lo + (self.hi - self.lo) * u
        } else {
            self.lo * (self.hi / self.lo).powf(u)
        }
    }
    fn dvalue_dz(&self, z: f64) -> f64 {
        let t = z.tanh();
        let du_dz = 0.5 * (1.0 - t * t);
        if self.signed {
            (self.hi - self.lo) * du_dz
        } else {
            self.value(z) * (self.hi / self.lo).ln() * du_dz
        }
    }
    fn z_of(&self, v: f64) -> f64 {
        let u = if self.signed {
            (v - self.lo) / (self.hi - self.lo)
        } else {
            (v / self.lo).ln() / (self.hi / self.lo).ln()
        };
        (2.0 * u.clamp(1e-6, 1.0 - 1e-6) - 1.0).atanh()
    }
    fn share(&self, z: f64) -> f64 {
        0.5 * (1.0 + z.tanh())
    }
}

/// The unknowns of `parameters` for `airframe`, with their bounds.
fn unknowns(airframe: &Airframe, parameters: &[FitParameter]) -> Result<Vec<Unknown>, FitError> {
    let r0 = &airframe.rotors[0];
    let needs_speed = |p: FitParameter| -> Result<f64, FitError> {
        let speeds = airframe.steady_speeds_radps(&airframe.hover_trim());
        match speeds {
            Some(w) if w.iter().all(|w| *w > 0.0) => Ok(w.iter().sum::<f64>() / N_ROTORS as f64),
            _ => Err(FitError::Options(format!(
                "fit {p}: airframe '{}' gives no rotor speeds (every rotor needs max_speed_radps)",
                airframe.name
            ))),
        }
    };
    let mut out = Vec::new();
    let mut push =
        |parameter, component, name: String, unit, nominal: f64, start: f64, lo: f64, hi: f64| {
            out.push(Unknown {
                parameter,
                component,
                name,
                unit,
                nominal,
                start: start.clamp(lo, hi),
                lo,
                hi,
                signed: lo < 0.0,
            })
        };
    let weight_n = airframe.mass_kg * airframe.gravity_mps2;
    let drags = [
        FitParameter::RotorDrag,
        FitParameter::BodyDrag,
        FitParameter::Flapping,
    ];
    let weighs = weight_n > 0.0;
    if !weighs && parameters.iter().any(|p| drags.contains(p)) {
        return Err(FitError::Options(format!(
            "fit rotor_drag, body_drag, flapping: their bounds scale with the weight, and airframe '{}' weighs {weight_n} N",
            airframe.name
        )));
    }
    for p in FitParameter::ALL {
        if !parameters.contains(&p) {
            continue;
        }
        match p {
            FitParameter::Thrust => push(p, 0, "thrust_scale".into(), "1", 1.0, 1.0, 0.5, 2.0),
            FitParameter::RotorThrust => {
                for i in 0..N_ROTORS {
                    push(
                        p,
                        i,
                        format!("thrust_scale_{}", i + 1),
                        "1",
                        1.0,
                        1.0,
                        0.5,
                        2.0,
                    );
                }
            }
            FitParameter::Torque => push(p, 0, "torque_scale".into(), "1", 1.0, 1.0, 0.002, 20.0),
            FitParameter::Inertia => {
                for (i, axis) in ["xx", "yy", "zz"].iter().enumerate() {
                    push(
                        p,
                        i,
                        format!("inertia_{axis}_scale"),
                        "1",
                        1.0,
                        1.0,
                        0.25,
                        4.0,
                    );
                }
            }
            FitParameter::MotorLag => {
                needs_speed(p)?;
                let tau = r0.motor_time_constant_s;
                let start = if tau > 0.0 { tau } else { 0.03 };
                push(
                    p,
                    0,
                    "motor_time_constant_s".into(),
                    "s",
                    tau,
                    start,
                    0.001,
                    0.5,
                );
            }
            FitParameter::RotorDrag => {
                // The H-force per rotor at hover speed and 1 m/s, from 0.01% to 50% of a
                // rotor's share of the weight.
                let w_hover = needs_speed(p)?;
                let per = weight_n / N_ROTORS as f64 / w_hover;
                let k = r0.rotor_drag_coeff_kg_per_rad;
                let (lo, hi) = (1e-4 * per, 0.5 * per);
                let start = if k > 0.0 { k } else { 0.02 * per };
                push(
                    p,
                    0,
                    "rotor_drag_coeff_kg_per_rad".into(),
                    "kg/rad",
                    k,
                    start,
                    lo,
                    hi,
                );
            }
            FitParameter::Flapping => {
                // The moment of the four rotors at hover speed and 1 m/s, up to the weight
                // acting at the longest arm, either way.
                let w_hover = needs_speed(p)?;
                let arm_m = airframe
                    .rotors
                    .iter()
                    .map(|r| r.position_body_m.xy().norm())
                    .fold(0.0, f64::max);
                let k_max = weight_n * arm_m / (N_ROTORS as f64 * w_hover);
                push(
                    p,
                    0,
                    "flapping_coeff_kg_m_per_rad".into(),
                    "kg·m/rad",
                    r0.flapping_coeff_kg_m_per_rad,
                    r0.flapping_coeff_kg_m_per_rad,
                    -k_max,
                    k_max,
                );
            }
            FitParameter::Effectiveness => {
                for (i, axis) in ["x", "y"].iter().enumerate() {
                    push(
                        p,
                        i,
                        format!("effectiveness_{axis}"),
                        "1",
                        1.0,
                        1.0,
                        0.02,
                        2.0,
                    );
                }
            }
            FitParameter::CentreOfMass => {
                // Up to a tenth of the longest arm, either way.
                let arm_m = airframe
                    .rotors
                    .iter()
                    .map(|r| r.position_body_m.xy().norm())
                    .fold(0.0, f64::max);
                for (i, axis) in ["x", "y"].iter().enumerate() {
                    push(
                        p,
                        i,
                        format!("centre_of_mass_{axis}_m"),
                        "m",
                        0.0,
                        0.0,
                        -0.1 * arm_m,
                        0.1 * arm_m,
                    );
                }
            }
            FitParameter::Delay => push(p, 0, "command_delay_s".into(), "s", 0.0, 0.02, 1e-4, 0.2),
            FitParameter::BodyDrag => {
                // Drag at 1 m/s from 0.001% to 100% of the weight.
                let c = airframe
                    .body_drag_coeff_n_per_mps2
                    .unwrap_or_else(Vector3::zeros);
                for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                    let start = if c[i] > 0.0 { c[i] } else { 0.01 * weight_n };
                    push(
                        p,
                        i,
                        format!("body_drag_{axis}_n_per_mps2"),
                        "N/(m/s)²",
                        c[i],
                        start,
                        1e-5 * weight_n,
                        weight_n,
                    );
                }
            }
        }
    }
    Ok(out)
}

/// `nominal` with the unknowns set to `values`.
fn apply(nominal: &Airframe, unknowns: &[Unknown], values: &[f64]) -> Airframe {
    let mut a = nominal.clone();
    let mut inertia_scale = Vector3::new(1.0, 1.0, 1.0);
    let mut drag = a.body_drag_coeff_n_per_mps2.unwrap_or_else(Vector3::zeros);
    let mut has_drag = false;
    for (u, v) in unknowns.iter().zip(values) {
        match u.parameter {
            FitParameter::Thrust | FitParameter::RotorThrust => {
                for (i, (r, r0)) in a.rotors.iter_mut().zip(&nominal.rotors).enumerate() {
                    if u.parameter == FitParameter::RotorThrust && i != u.component {
                        continue;
                    }
                    r.thrust_per_throttle_n = r0.thrust_per_throttle_n * v;
                    if let (Some(m), Some(m0)) = (r.command_map.as_mut(), r0.command_map) {
                        m.thrust_coeffs_n = m0.thrust_coeffs_n.map(|c| c * v);
                    }
                }
            }
            FitParameter::Torque => {
                for (r, r0) in a.rotors.iter_mut().zip(&nominal.rotors) {
                    r.yaw_torque_per_throttle_nm = r0.yaw_torque_per_throttle_nm * v;
                }
            }
            FitParameter::Inertia => inertia_scale[u.component] = *v,
            FitParameter::MotorLag => {
                for (r, r0) in a.rotors.iter_mut().zip(&nominal.rotors) {
                    r.motor_time_constant_down_s = if r0.motor_time_constant_s > 0.0 {
                        r0.motor_time_constant_down_s * v / r0.motor_time_constant_s
                    } else {
                        *v
                    };
                    r.motor_time_constant_s = *v;
                }
            }
            FitParameter::RotorDrag => {
                for r in a.rotors.iter_mut() {
                    r.rotor_drag_coeff_kg_per_rad = *v;
                }
            }
            FitParameter::Flapping => {
                for r in a.rotors.iter_mut() {
                    r.flapping_coeff_kg_m_per_rad = *v;
                }
            }
            FitParameter::Effectiveness => {
                // x torque from y arms, y torque from x arms; after centre_of_mass's shift
                // (which comes before it in ALL's order), so that the shift's static torque
                // is scaled with the arms' and the two are told apart.
                let c = 1 - u.component;
                for r in a.rotors.iter_mut() {
                    r.position_body_m[c] *= v;
                }
            }
            FitParameter::CentreOfMass => {
                for r in a.rotors.iter_mut() {
                    r.position_body_m[u.component] -= v;
                }
            }
            // Not the airframe's: the replay's (Problem::delay_s).
            FitParameter::Delay => {}
            FitParameter::BodyDrag => {
                drag[u.component] = *v;
                has_drag = true;
            }
        }
    }
    let s = Matrix3::from_diagonal(&inertia_scale.map(f64::sqrt));
    a.inertia_body_kgm2 = s * nominal.inertia_body_kgm2 * s;
    if has_drag {
        a.body_drag_coeff_n_per_mps2 = Some(drag);
    }
    a
}

/// The logs prepared for replay, and the layout of the residual vector.
struct Problem<'a> {
    replays: Vec<Replay<'a>>,
    nominal: &'a Airframe,
    unknowns: Vec<Unknown>,
    model: ModelKind,
    /// Each horizon and state's weight, [horizon][the state's place in PREDICTED_STATES].
    weights: Vec<Vec<f64>>,
    horizons_s: Vec<f64>,
    evaluations: &'a AtomicUsize,
    progress: &'a (dyn Fn(usize) + Sync),
}

/// The raw errors of one airframe: per log, per start, per horizon, per compared state.
type Errors = Vec<Vec<Vec<Vec<Option<f64>>>>>;

/// A residual for a prediction that failed (a non-finite state): large, so that the step
/// that made it is refused.
const FAILED: f64 = 1e3;

impl Problem<'_> {
    fn airframe(&self, z: &[f64]) -> Airframe {
        let values: Vec<f64> = self
            .unknowns
            .iter()
            .zip(z)
            .map(|(u, z)| u.value(*z))
            .collect();
        apply(self.nominal, &self.unknowns, &values)
    }

    /// The command delay at `z`, s (0 when it is not fitted).
    fn delay_s(&self, z: &[f64]) -> f64 {
        self.unknowns
            .iter()
            .zip(z)
            .find(|(u, _)| u.parameter == FitParameter::Delay)
            .map_or(0.0, |(u, z)| u.value(*z))
    }

    fn errors(&self, z: &[f64]) -> Errors {
        self.errors_with(&self.airframe(z), self.delay_s(z))
    }

    fn errors_with(&self, airframe: &Airframe, delay_s: f64) -> Errors {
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

    fn weight(&self, state: &str, h: usize) -> f64 {
        self.weights
            .get(h)
            .and_then(|w| w.get(order(state)))
            .copied()
            .unwrap_or(0.0)
    }

    /// The weighted residuals, and the start point (cluster) of each.
    fn residuals(&self, e: &Errors) -> (Vec<f64>, Vec<usize>) {
        let (mut out, mut cluster) = (Vec::new(), Vec::new());
        let mut start = 0;
        for (r, per_log) in self.replays.iter().zip(e) {
            for i in 0..r.starts.len() {
                for h in 0..self.horizons_s.len() {
                    for (j, state) in r.compared.iter().enumerate() {
                        // The geodesic angle is reported, not fitted: the Euler angles'
                        // errors already weigh the attitude.
                        if *state == "attitude" {
                            continue;
                        }
                        let w = self.weight(state, h);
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
    fn score(&self, e: &Errors) -> FitScore {
        let mut sums: Vec<(&'static str, usize, f64, usize)> = Vec::new();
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
                                None => sums.push((state, h, v * v, 1)),
                            }
                        }
                    }
                }
            }
        }
        sums.sort_by_key(|s| (order(s.0), s.1));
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
    fn explained(&self, airframe: &'static str, e: &Errors) -> Vec<RateExplained> {
        let Some((h, horizon_s)) = self
            .horizons_s
            .iter()
            .copied()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
        else {
            return Vec::new();
        };
        ["p", "q", "r"]
            .iter()
            .enumerate()
            .filter_map(|(axis, name)| {
                let mut pairs = Vec::new();
                for (r, per_log) in self.replays.iter().zip(e) {
                    let Some(j) = r.compared.iter().position(|c| c == name) else {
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
    fn reweight(&mut self, e: &Errors) {
        let score = self.score(e);
        let states = super::predict::PREDICTED_STATES.len();
        self.weights = vec![vec![0.0; states]; self.horizons_s.len()];
        for (s, h_s, rmse) in score.rmse {
            if let Some(h) = self.horizons_s.iter().position(|h| *h == h_s) {
                self.weights[h][order(s)] = if rmse > 0.0 { 1.0 / rmse } else { 0.0 };
            }
        }
    }

    /// The Jacobian of the weighted residuals in `z`, by central differences.
    fn jacobian(&self, z: &[f64], m: usize) -> DMatrix<f64> {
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

/// The report order of a state.
fn order(state: &str) -> usize {
    super::predict::PREDICTED_STATES
        .iter()
        .position(|(n, _, _)| *n == state)
        .unwrap_or(usize::MAX)
}

/// The problem as the Levenberg-Marquardt crate sees it.
struct Lm<'p, 'a> {
    problem: &'p Problem<'a>,
    z: LmVector<f64>,
    m: usize,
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

/// One pooled RMSE of held-out logs: an airframe's model, a horizon and a state.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldOutRow {
    /// Which airframe (`nominal`, `fitted`, or the name given).
    pub airframe: String,
    /// The model, or `hold`.
    pub model: String,
    /// The horizon, s.
    pub horizon_s: f64,
    /// The state.
    pub state: &'static str,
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
        let mut sums: Vec<(String, f64, &'static str, f64, usize)> = Vec::new();
        for (index, log) in logs.iter().enumerate() {
            let p = super::predict::predict(log, airframe, options)
                .map_err(|error| FitError::Log { index, error })?;
            for r in &p.rows {
                if !r.rmse.is_finite() {
                    continue;
                }
                let key = |s: &&mut (String, f64, &'static str, f64, usize)| {
                    s.0 == r.model && s.1 == r.horizon_s && s.2 == r.state
                };
                match sums.iter_mut().find(key) {
                    Some(s) => {
                        s.3 += p.starts as f64 * r.rmse * r.rmse;
                        s.4 += p.starts;
                    }
                    None => sums.push((
                        r.model.clone(),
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
