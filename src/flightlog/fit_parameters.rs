//! What a fit can estimate: the parameters, their unknowns with bounds (each a smooth map of
//! an unbounded z), and the nominal airframe with them put in.

use super::replay::PredictError;
use crate::airframe::{Airframe, N_ROTORS};
use nalgebra::{Matrix3, Vector3};
use std::fmt;
use std::str::FromStr;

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
    /// The induced-inflow coefficient k_z, kg/rad, one for every rotor: a rotor's thrust
    /// falls by `k_z ω` per m/s of air through it (its hub's velocity along body z, the body's
    /// rotation included, so that it also damps roll and pitch); needs `max_speed_radps`.
    Inflow,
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
    pub const ALL: [FitParameter; 12] = [
        FitParameter::Thrust,
        FitParameter::RotorThrust,
        FitParameter::Torque,
        FitParameter::Inertia,
        FitParameter::MotorLag,
        FitParameter::RotorDrag,
        FitParameter::BodyDrag,
        FitParameter::Inflow,
        FitParameter::Flapping,
        FitParameter::CentreOfMass,
        FitParameter::Effectiveness,
        FitParameter::Delay,
    ];

    /// The default set for `airframe`: thrust, torque, flapping, centre_of_mass and
    /// effectiveness ([`FitOptions::default`](super::FitOptions)'s), without flapping when
    /// the airframe gives no rotor speeds (flapping scales with them).
    pub fn defaults_for(airframe: &Airframe) -> Vec<FitParameter> {
        let speeds = hover_speed_radps(airframe).is_some();
        [
            FitParameter::Thrust,
            FitParameter::Torque,
            FitParameter::Flapping,
            FitParameter::CentreOfMass,
            FitParameter::Effectiveness,
        ]
        .into_iter()
        .filter(|p| speeds || *p != FitParameter::Flapping)
        .collect()
    }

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
            FitParameter::Inflow => "inflow",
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
                    "unknown fit parameter '{s}'; known: thrust, rotor_thrust, torque, inertia, motor_lag, rotor_drag, body_drag, inflow, flapping, effectiveness, centre_of_mass, delay"
                )
            })
    }
}

/// Why a fit cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FitError {
    /// The options or the airframe.
    #[error("{0}")]
    Options(String),
    /// A log, by its index among those given.
    #[error("log {index}: {error}")]
    Log {
        /// Which log, from 0.
        index: usize,
        /// The underlying error.
        error: PredictError,
    },
}

/// One unknown: which parameter, which component, and its bounds and start.
#[derive(Debug, Clone)]
pub(super) struct Unknown {
    pub(super) parameter: FitParameter,
    pub(super) component: usize,
    pub(super) name: String,
    pub(super) unit: &'static str,
    pub(super) nominal: f64,
    pub(super) start: f64,
    pub(super) lo: f64,
    pub(super) hi: f64,
    /// Uniform between the bounds (a parameter of either sign), not log-uniform.
    pub(super) signed: bool,
}

impl Unknown {
    pub(super) fn value(&self, z: f64) -> f64 {
        let u = 0.5 * (1.0 + z.tanh());
        if self.signed {
            self.lo + (self.hi - self.lo) * u
        } else {
            self.lo * (self.hi / self.lo).powf(u)
        }
    }
    pub(super) fn dvalue_dz(&self, z: f64) -> f64 {
        let t = z.tanh();
        let du_dz = 0.5 * (1.0 - t * t);
        if self.signed {
            (self.hi - self.lo) * du_dz
        } else {
            self.value(z) * (self.hi / self.lo).ln() * du_dz
        }
    }
    pub(super) fn z_of(&self, v: f64) -> f64 {
        let u = if self.signed {
            (v - self.lo) / (self.hi - self.lo)
        } else {
            (v / self.lo).ln() / (self.hi / self.lo).ln()
        };
        (2.0 * u.clamp(1e-6, 1.0 - 1e-6) - 1.0).atanh()
    }
    pub(super) fn share(&self, z: f64) -> f64 {
        0.5 * (1.0 + z.tanh())
    }
}

/// The unknowns of `parameters` for `airframe`, with their bounds.
pub(super) fn unknowns(
    airframe: &Airframe,
    parameters: &[FitParameter],
) -> Result<Vec<Unknown>, FitError> {
    let r0 = &airframe.rotors[0];
    let needs_speed = |p: FitParameter| -> Result<f64, FitError> {
        hover_speed_radps(airframe).ok_or_else(|| {
            FitError::Options(format!(
                "fit {p}: airframe '{}' gives no rotor speeds (every rotor needs max_speed_radps)",
                airframe.name
            ))
        })
    };
    let arm_m = longest_arm_m(airframe);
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
        FitParameter::Inflow,
        FitParameter::Flapping,
    ];
    let weighs = weight_n > 0.0;
    if !weighs && parameters.iter().any(|p| drags.contains(p)) {
        return Err(FitError::Options(format!(
            "fit rotor_drag, body_drag, inflow, flapping: their bounds scale with the weight, and airframe '{}' weighs {weight_n} N",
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
            FitParameter::Inflow => {
                // The thrust change per rotor at hover speed and 1 m/s of inflow, from 0.01%
                // to 100% of a rotor's share of the weight.
                let w_hover = needs_speed(p)?;
                let per = weight_n / N_ROTORS as f64 / w_hover;
                let k = r0.inflow_coeff_kg_per_rad.unwrap_or(0.0);
                let start = if k > 0.0 { k } else { 0.02 * per };
                push(
                    p,
                    0,
                    "inflow_coeff_kg_per_rad".into(),
                    "kg/rad",
                    k,
                    start,
                    1e-4 * per,
                    per,
                );
            }
            FitParameter::Flapping => {
                // The moment of the four rotors at hover speed and 1 m/s, up to the weight
                // acting at the longest arm, either way.
                let w_hover = needs_speed(p)?;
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

/// The rotors' mean speed at hover trim, rad/s; `None` when the airframe gives no rotor
/// speeds (a rotor without `max_speed_radps`) or one is stopped.
fn hover_speed_radps(airframe: &Airframe) -> Option<f64> {
    airframe
        .steady_speeds_radps(&airframe.hover_trim())
        .filter(|w| w.iter().all(|w| *w > 0.0))
        .map(|w| w.iter().sum::<f64>() / N_ROTORS as f64)
}

/// The longest rotor arm in the body's x-y plane, m.
fn longest_arm_m(airframe: &Airframe) -> f64 {
    airframe
        .rotors
        .iter()
        .map(|r| r.position_body_m.xy().norm())
        .fold(0.0, f64::max)
}

/// `nominal` with the unknowns set to `values`.
pub(super) fn apply(nominal: &Airframe, unknowns: &[Unknown], values: &[f64]) -> Airframe {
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
            FitParameter::Inflow => {
                for r in a.rotors.iter_mut() {
                    r.inflow_coeff_kg_per_rad = Some(*v);
                    r.inflow_coeff_n_per_mps = 0.0;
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
