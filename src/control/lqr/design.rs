//! What an LQR is designed on: the linear plant the airframe has (12 body states, and the four
//! rotor speeds when its motors lag), discretised with a zero-order hold, augmented with the
//! integrators of integral action and the one-period computation delay, and solved.

use super::riccati::{dare_residual, lqr_gain, solve_dare, zero_order_hold};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::frames::idx;
use crate::models::{linearize, linearize_with_motors, MotorLag};
use nalgebra::{DMatrix, DVector};

/// Names of the 12 body states, in the order of [`crate::frames::idx`].
pub const BODY_STATE_NAMES: [&str; 12] = [
    "x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w", "p", "q", "r",
];

/// Names of the four inputs, the rotor throttles.
pub const INPUT_NAMES: [&str; N_ROTORS] = ["delta1", "delta2", "delta3", "delta4"];

/// Why a design failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LqrError {
    /// The controller period is not a finite number > 0 s.
    #[error("the controller period must be a finite number > 0 s, got {0}")]
    BadPeriod(f64),
    /// Q is not symmetric positive semidefinite: its smallest eigenvalue.
    #[error("Q must be symmetric positive semidefinite (smallest eigenvalue {0:e})")]
    BadQ(f64),
    /// R is not symmetric positive definite: its smallest eigenvalue.
    #[error("R must be symmetric positive definite (smallest eigenvalue {0:e})")]
    BadR(f64),
    /// The Riccati iteration met a singular matrix.
    #[error("the Riccati iteration met a singular matrix: is (A, B) stabilisable?")]
    Singular,
    /// The Riccati iteration did not converge in this many doublings.
    #[error("the Riccati iteration did not converge in {0} doublings: is (A, B) stabilisable and (A, Q) detectable?")]
    NoConvergence(usize),
    /// The 16-state model needs every rotor to lag: which does not.
    #[error("the 16-state model needs every rotor to lag (motor_time_constant_s > 0, and a max_speed_radps); {0}")]
    NoMotorLag(String),
    /// An integrated error's weight (the axis, the value) is not a finite number > 0.
    #[error("the {0} weight must be a finite number > 0 for an integrated error, got {1}")]
    BadIntegralWeight(&'static str, f64),
    /// The rotor-speed weight is not a finite number >= 0.
    #[error("the rotor-speed weight must be a finite number >= 0, got {0}")]
    BadSpeedWeight(f64),
    /// Rotor speeds from telemetry asked of a 12-state design, which has none.
    #[error(
        "rotor speeds from telemetry: a 12-state design (model = 12) has no rotor speeds to read"
    )]
    TelemetryWithoutSpeeds,
}

/// The weights of the body states and the inputs: the diagonals of `Q` (12, state order
/// `x y z φ θ ψ u v w p q r`) and `R` (4, rotors 1..4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LqrWeights {
    /// Diagonal of `Q`, in 1/(state unit)².
    pub q_diag: [f64; 12],
    /// Diagonal of `R`, in 1/throttle².
    pub r_diag: [f64; N_ROTORS],
}

impl LqrWeights {
    /// Bryson's rule: `Q_ii = 1 / x_i,max²`, `R_jj = 1 / u_j,max²`.
    pub fn bryson(max_state: &[f64; 12], max_input: &[f64; N_ROTORS]) -> Self {
        Self {
            q_diag: max_state.map(|m| 1.0 / (m * m)),
            r_diag: max_input.map(|m| 1.0 / (m * m)),
        }
    }
}

impl Default for LqrWeights {
    /// Bryson's rule with position 0.1 m, angles 0.2 rad (11°), heading 0.5 rad, velocities
    /// 0.5 m/s, rates 2 rad/s, and 0.1 of throttle per rotor: a design with about 1 s settling
    /// in position that stays well inside the rotors' range for 1 m steps.
    fn default() -> Self {
        Self::bryson(
            &[0.1, 0.1, 0.1, 0.2, 0.2, 0.5, 0.5, 0.5, 0.5, 2.0, 2.0, 2.0],
            &[0.1; N_ROTORS],
        )
    }
}

/// Which linear model a design is made on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DesignModel {
    /// The 16-state model when every rotor of the airframe lags, else the 12-state one.
    #[default]
    Auto,
    /// The 12 body states: the throttles act on the body at once (the motor lag left out).
    Body12,
    /// The 12 body states and the four rotor speeds (`models::linearize_with_motors`).
    WithMotors16,
}

/// Where a 16-state design's controller gets the rotor speeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SpeedSource {
    /// An observer that runs the motor model on the controller's own commands (default: a
    /// flight controller knows its commands, not its rotor speeds).
    #[default]
    Observer,
    /// ESC telemetry: the measured speeds (`Measurement::rotor_speeds_radps`, with the
    /// `[sensors.esc]` noise), the observer's estimate where a model gives none.
    Telemetry,
}

impl std::str::FromStr for SpeedSource {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "observer" => Ok(SpeedSource::Observer),
            "telemetry" => Ok(SpeedSource::Telemetry),
            _ => Err(format!(
                "must be \"observer\" or \"telemetry\", got \"{s}\""
            )),
        }
    }
}

impl<'de> serde::Deserialize<'de> for SpeedSource {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

impl DesignModel {
    /// The model of `states` states: 12 or 16.
    pub fn from_states(states: u32) -> Result<Self, String> {
        match states {
            12 => Ok(DesignModel::Body12),
            16 => Ok(DesignModel::WithMotors16),
            n => Err(format!(
                "must be 12 (body states) or 16 (with the rotor speeds), got {n}"
            )),
        }
    }
}

/// The index in [`INTEGRAL_AXES`] of the axis `name`, or why there is none.
pub fn integral_axis(name: &str) -> Result<usize, String> {
    INTEGRAL_AXES
        .iter()
        .position(|a| *a == name)
        .ok_or_else(|| format!("unknown axis '{name}'; axes: {}", INTEGRAL_AXES.join(", ")))
}

/// The axes integral action can hold, in the order of [`LqrOptions::integral`].
pub const INTEGRAL_AXES: [&str; 4] = ["x", "y", "z", "yaw"];

/// The body-state index of each integral axis.
pub(crate) const INTEGRAL_STATES: [usize; 4] = [idx::X, idx::Y, idx::Z, idx::YAW];

/// Bryson's default weight of an integrated error: 0.1 m·s (or rad·s) of accumulated error,
/// the position weight's 0.1 m held for 1 s.
pub const DEFAULT_INTEGRAL_WEIGHT: f64 = 100.0;

/// Everything a design is made from, beside the airframe and the period.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub struct LqrOptions {
    /// `Q` of the body states and `R` of the throttles (default [`LqrWeights::default`]).
    pub weights: LqrWeights,
    /// The model designed on (default [`DesignModel::Auto`]).
    pub model: DesignModel,
    /// Where the controller gets the rotor speeds (16-state designs; default the observer).
    pub rotor_speeds: SpeedSource,
    /// `Q` of each rotor speed's deviation, 1/(rad/s)² (default 0: the speeds are left free;
    /// their own poles are stable, so the design stays detectable).
    pub speed_weight: f64,
    /// Integral action on `x y z yaw` ([`INTEGRAL_AXES`]): the `Q` of each integrated error,
    /// 1/(m·s)² or 1/(rad·s)², or `None` for no integrator on that axis (default: none).
    pub integral: [Option<f64>; 4],
    /// The controller's one-period computation delay: the throttles computed from the
    /// measurement at `t_k` reach the motors at `t_k + T`, as on a flight controller that
    /// computes during the period (default false). The design then carries the command in
    /// flight as four more states, which the controller knows.
    pub computation_delay: bool,
}

with_options!(LqrOptions);

/// Where each block of the design's state sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateLayout {
    /// Rotor-speed states: 4 after the 12 body states, or none.
    pub speeds: bool,
    /// Which integral axes have an integrator, in [`INTEGRAL_AXES`] order.
    pub integral: [bool; 4],
    /// Whether the command in flight is four more states (the computation delay).
    pub delay: bool,
}

impl StateLayout {
    /// States of the plant: 12, or 16 with the rotor speeds.
    pub fn plant(&self) -> usize {
        if self.speeds {
            16
        } else {
            12
        }
    }
    /// Number of integrators.
    pub fn integrators(&self) -> usize {
        self.integral.iter().filter(|b| **b).count()
    }
    /// First integrator state.
    pub fn integral_start(&self) -> usize {
        self.plant()
    }
    /// First delay state.
    pub fn delay_start(&self) -> usize {
        self.plant() + self.integrators()
    }
    /// All states.
    pub fn len(&self) -> usize {
        self.delay_start() + if self.delay { N_ROTORS } else { 0 }
    }
    /// Never empty (the 12 body states are always there).
    pub fn is_empty(&self) -> bool {
        false
    }
    /// The names of the states, in order: the body's, `omega1..4` (rad/s), `int_x`,
    /// `int_y`, `int_z`, `int_yaw` (m·s, rad·s), `delta1_prev..delta4_prev` (the command in
    /// flight).
    pub fn names(&self) -> Vec<String> {
        let mut out: Vec<String> = BODY_STATE_NAMES.iter().map(|s| s.to_string()).collect();
        if self.speeds {
            out.extend((1..=N_ROTORS).map(|i| format!("omega{i}")));
        }
        for (axis, on) in INTEGRAL_AXES.iter().zip(self.integral) {
            if on {
                out.push(format!("int_{axis}"));
            }
        }
        if self.delay {
            out.extend((1..=N_ROTORS).map(|i| format!("delta{i}_prev")));
        }
        out
    }
}

/// A complete design, with everything needed to reproduce it. States are laid out as
/// [`StateLayout::names`] says; inputs are the throttles' deviations from trim.
#[derive(Debug, Clone, PartialEq)]
pub struct LqrDesign {
    /// The options it was made with.
    pub options: LqrOptions,
    /// Its states.
    pub layout: StateLayout,
    /// Continuous-time `A` of the plant designed on (12 × 12 or 16 × 16), at hover.
    pub a: DMatrix<f64>,
    /// Continuous-time input matrix of that plant.
    pub b: DMatrix<f64>,
    /// The discrete design model: the plant's zero-order hold at `period_s`, with the
    /// integrators (`ξ⁺ = ξ + T e`) and the delay states (`d⁺ = u`) appended.
    pub a_d: DMatrix<f64>,
    /// Discrete input matrix of the design model.
    pub b_d: DMatrix<f64>,
    /// Weights, the design model's size.
    pub q: DMatrix<f64>,
    /// Input weights, 4 × 4.
    pub r: DMatrix<f64>,
    /// Riccati solution.
    pub p: DMatrix<f64>,
    /// Gain, 4 × states: `u = δ_0 - K z`.
    pub k: DMatrix<f64>,
    /// Controller period, s.
    pub period_s: f64,
    /// Hover trim `δ_0`.
    pub trim: Throttles,
    /// The rotor speeds at trim, rad/s, when the airframe gives them.
    pub trim_speeds_radps: Option<[f64; N_ROTORS]>,
    /// Gravity of the airframe, m/s² (for the tilt a moving reference needs).
    pub gravity_mps2: f64,
    /// The motor model of the airframe designed for, which the controller's rotor-speed
    /// observer runs (16-state designs); a design flown on another airframe (a robustness
    /// check) keeps the one it was made for, as a flight controller would.
    pub motors: Option<MotorLag>,
}

/// Why the airframe has no 16-state model, or `None` if it has one.
fn why_no_motor_model(airframe: &Airframe) -> Option<String> {
    let lagging = airframe
        .rotors
        .iter()
        .filter(|r| r.motor_time_constant_s > 0.0)
        .count();
    if lagging < N_ROTORS {
        return Some(format!(
            "{} of the {N_ROTORS} rotors of {} lag",
            lagging, airframe.name
        ));
    }
    if airframe.steady_speeds_radps(&[0.0; N_ROTORS]).is_none() {
        return Some(format!(
            "a rotor of {} has no max_speed_radps",
            airframe.name
        ));
    }
    None
}

impl LqrDesign {
    /// Designs for `airframe` at hover with `options`, sampled every `period_s`.
    pub fn new(airframe: &Airframe, options: &LqrOptions, period_s: f64) -> Result<Self, LqrError> {
        if !(period_s.is_finite() && period_s > 0.0) {
            return Err(LqrError::BadPeriod(period_s));
        }
        for (axis, w) in INTEGRAL_AXES.iter().zip(options.integral) {
            if let Some(w) = w {
                if !(w.is_finite() && w > 0.0) {
                    return Err(LqrError::BadIntegralWeight(axis, w));
                }
            }
        }
        if !(options.speed_weight.is_finite() && options.speed_weight >= 0.0) {
            return Err(LqrError::BadSpeedWeight(options.speed_weight));
        }
        if options.rotor_speeds == SpeedSource::Telemetry && options.model == DesignModel::Body12 {
            return Err(LqrError::TelemetryWithoutSpeeds);
        }
        let speeds = match options.model {
            DesignModel::Body12 => false,
            DesignModel::WithMotors16 => match why_no_motor_model(airframe) {
                Some(why) => return Err(LqrError::NoMotorLag(why)),
                None => true,
            },
            DesignModel::Auto => why_no_motor_model(airframe).is_none(),
        };
        let layout = StateLayout {
            speeds,
            integral: options.integral.map(|w| w.is_some()),
            delay: options.computation_delay,
        };
        let (a, b) = plant(airframe, speeds);
        let (ad, bd) = zero_order_hold(&a, &b, period_s);
        let (a_d, b_d) = augment(&layout, &ad, &bd, period_s);
        let n = layout.len();
        let mut q_diag = DVector::<f64>::zeros(n);
        for (i, w) in options.weights.q_diag.iter().enumerate() {
            q_diag[i] = *w;
        }
        if speeds {
            for i in 12..16 {
                q_diag[i] = options.speed_weight;
            }
        }
        for (row, w) in (layout.integral_start()..).zip(options.integral.iter().flatten()) {
            q_diag[row] = *w;
        }
        let q = DMatrix::from_diagonal(&q_diag);
        let r = DMatrix::from_diagonal(&DVector::from_row_slice(&options.weights.r_diag));
        let p = solve_dare(&a_d, &b_d, &q, &r)?;
        let k = lqr_gain(&a_d, &b_d, &r, &p).ok_or(LqrError::Singular)?;
        let trim = airframe.hover_trim();
        Ok(Self {
            options: *options,
            layout,
            a,
            b,
            a_d,
            b_d,
            q,
            r,
            p,
            k,
            period_s,
            trim,
            trim_speeds_radps: airframe.steady_speeds_radps(&trim),
            gravity_mps2: airframe.gravity_mps2,
            motors: if speeds {
                MotorLag::new(airframe)
            } else {
                None
            },
        })
    }

    /// `A_d - B_d K`, the design model's closed loop at the sampling instants.
    pub fn closed_loop(&self) -> DMatrix<f64> {
        &self.a_d - &self.b_d * &self.k
    }

    /// The DARE residual of `P`.
    pub fn residual(&self) -> f64 {
        dare_residual(&self.a_d, &self.b_d, &self.q, &self.r, &self.p)
    }

    /// The names of the design's states, in order.
    pub fn state_names(&self) -> Vec<String> {
        self.layout.names()
    }
}

/// The continuous linear plant of `airframe` at hover: 12 body states, or 16 with the rotor
/// speeds (the caller has checked that the airframe has them).
pub(crate) fn plant(airframe: &Airframe, speeds: bool) -> (DMatrix<f64>, DMatrix<f64>) {
    if speeds {
        if let Some((a, b)) = linearize_with_motors(airframe) {
            return (
                DMatrix::from_column_slice(16, 16, a.as_slice()),
                DMatrix::from_column_slice(16, N_ROTORS, b.as_slice()),
            );
        }
    }
    let (a, b) = linearize(airframe);
    (
        DMatrix::from_column_slice(12, 12, a.as_slice()),
        DMatrix::from_column_slice(12, N_ROTORS, b.as_slice()),
    )
}

/// The discrete design model: the plant's `(A_d, B_d)`, then the integrators
/// `ξ⁺ = ξ + T e` of the chosen axes and, with the computation delay, the command in flight
/// `d⁺ = u` (the plant then sees `d`, not `u`).
fn augment(
    layout: &StateLayout,
    ad: &DMatrix<f64>,
    bd: &DMatrix<f64>,
    period_s: f64,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let (np, n) = (layout.plant(), layout.len());
    let mut a = DMatrix::<f64>::zeros(n, n);
    let mut b = DMatrix::<f64>::zeros(n, N_ROTORS);
    a.view_mut((0, 0), (np, np)).copy_from(ad);
    let mut row = layout.integral_start();
    for (on, state) in layout.integral.iter().zip(INTEGRAL_STATES) {
        if *on {
            a[(row, row)] = 1.0;
            a[(row, state)] = period_s;
            row += 1;
        }
    }
    if layout.delay {
        let d = layout.delay_start();
        a.view_mut((0, d), (np, N_ROTORS)).copy_from(bd);
        for i in 0..N_ROTORS {
            b[(d + i, i)] = 1.0;
        }
    } else {
        b.view_mut((0, 0), (np, N_ROTORS)).copy_from(bd);
    }
    (a, b)
}
