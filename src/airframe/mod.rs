//! The airframe: mass properties, rotors and collision geometry of one rigid quadrotor.
//!
//! An [`Airframe`] is read once from URDF ([`Airframe::from_urdf`]; its private `urdf` module
//! is the only one that sees XML) and every model is built from it. Rotor positions are
//! relative to the centre of mass, in body axes.

mod builtin;
mod error;
mod urdf;

pub use builtin::{AirframeSource, BuiltinAirframe, BUILTIN_AIRFRAMES, REFERENCE_AIRFRAME};
pub use error::AirframeError;

use nalgebra::{Isometry3, Matrix3, Matrix4, Vector3, Vector4};
use std::path::PathBuf;

/// Number of rotors of a quadrotor.
pub const N_ROTORS: usize = 4;

/// Absolute rotor throttles `δ_1..δ_4` (0 = off, 1 = full), in quadsim's rotor numbering.
pub type Throttles = [f64; N_ROTORS];

/// The one rule for throttles, which every entry point holds (the library's `Simulator` and
/// `World`, the controllers' outputs, the scenario file's base throttles and pulses, the
/// tasks and Python): each a finite number in [0, 1]. A throttle above 1 would ask a rotor
/// for more than its full thrust; it is refused, not clamped.
pub fn throttles_in_range(throttles: &[f64]) -> bool {
    throttles
        .iter()
        .all(|d| d.is_finite() && (0.0..=1.0).contains(d))
}

/// Standard gravity used by every model, m/s² (model notes: g = 9.81).
pub const STANDARD_GRAVITY_MPS2: f64 = 9.81;

/// One rotor: where it is, which way its reaction torque acts, and its coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct Rotor {
    /// Name of the URDF link the rotor sits on.
    pub link: String,
    /// Hub position relative to the centre of mass, body axes, m.
    pub position_body_m: Vector3<f64>,
    /// Sign `s_i` of the reaction torque about body +z per unit throttle (eq 35): +1 or -1.
    /// A rotor spinning clockwise seen from above has `s_i = +1`.
    pub yaw_sign: f64,
    /// Thrust per unit throttle `f_tδ`, N (thrust along body +z).
    pub thrust_per_throttle_n: f64,
    /// Reaction-torque magnitude per unit throttle `τ_zδ`, N·m.
    pub yaw_torque_per_throttle_nm: f64,
    /// Inflow thrust coefficient `f_w`, N/(m/s): thrust changes by `f_w` times the hub's
    /// velocity along body z. Negative: climbing lowers thrust.
    pub inflow_coeff_n_per_mps: f64,
    /// Inflow reaction-torque coefficient `τ_zw`, N·m/(m/s) (eq 29, default 0): the reaction
    /// torque changes by `s_i τ_zw` times the hub's inflow, with the rotor's own sign `s_i`.
    pub inflow_yaw_torque_coeff_nm_per_mps: f64,
    /// Rotor radius, m, if known: needed only for ground effect.
    pub radius_m: Option<f64>,
    /// Rotor speed at full throttle ω_max, rad/s (default none: the paper's throttle-only
    /// rotor). With it, thrust is `f_tδ (ω/ω_max)²`, torque `τ_zδ (ω/ω_max)²`, and the steady
    /// speed for throttle δ is `ω_max √δ`.
    pub max_speed_radps: Option<f64>,
    /// Inflow coefficient k_z in RotorPy's form `ΔT = -k_z ω v_z,hub`, kg/rad (default none;
    /// replaces `inflow_coeff_n_per_mps`, which is then 0; needs `max_speed_radps`).
    pub inflow_coeff_kg_per_rad: Option<f64>,
    /// Rotor drag k_d, the H-force `-k_d ω (v_x,hub, v_y,hub)` in the rotor plane, kg/rad
    /// (default 0; needs `max_speed_radps`).
    pub rotor_drag_coeff_kg_per_rad: f64,
    /// Blade flapping k_flap, the moment `-k_flap ω (v_hub × e_z)`, kg·m/rad, of either sign
    /// (default 0; needs `max_speed_radps`). Negative is a nose-up moment when moving forward,
    /// the rotor disc tilting away from the relative wind, as a fit to NanoBench's Crazyflie
    /// finds.
    pub flapping_coeff_kg_m_per_rad: f64,
    /// Motor time constant τ of the first-order lag `ω̇ = (ω_cmd - ω)/τ` while spinning up, s
    /// (default 0: the rotor is at its commanded speed `ω_max √δ` at once; needs
    /// `max_speed_radps`).
    pub motor_time_constant_s: f64,
    /// Motor time constant while spinning down (`ω_cmd < ω`), s (default: the spin-up one).
    pub motor_time_constant_down_s: f64,
    /// How a logged raw command and the battery voltage give this rotor's thrust (default
    /// none: commands are throttles). Only flight logs use it.
    pub command_map: Option<CommandMap>,
}

/// A raw motor command (a PWM duty count) and the battery voltage to thrust, in Bitcraze's
/// published form for the Crazyflie (crazyflie-firmware, `platform_defaults_cf2.h`, the
/// `VMOTOR2THRUST0..3` coefficients): the motor sees `v = v_bat · command / full_scale` volts,
/// and its thrust is the cubic `c0 + c1 v + c2 v² + c3 v³`, N. URDF:
/// `<quadsim_rotor pwm_thrust_coeffs_n="c0 c1 c2 c3" pwm_full_scale="65535">`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CommandMap {
    /// `c0..c3`: N, N/V, N/V², N/V³.
    pub thrust_coeffs_n: [f64; 4],
    /// The command at full duty (default 65535).
    pub full_scale: f64,
}

impl CommandMap {
    /// The thrust for `command` at battery voltage `vbat_v`, N (at least 0: a rotor does not
    /// pull down, and the cubic's small negative offset at zero duty means a stopped rotor).
    pub fn thrust_n(&self, command: f64, vbat_v: f64) -> f64 {
        let v = vbat_v * command / self.full_scale;
        let [c0, c1, c2, c3] = self.thrust_coeffs_n;
        (c0 + v * (c1 + v * (c2 + v * c3))).max(0.0)
    }
}

impl Rotor {
    /// The rotor's speed for throttle `δ` held long enough (no motor lag), rad/s: `ω_max √δ`,
    /// 0 for a stopped rotor (`None` without `max_speed_radps`).
    #[inline]
    pub fn steady_speed_radps(&self, throttle: f64) -> Option<f64> {
        self.max_speed_radps.map(|w| w * throttle.max(0.0).sqrt())
    }

    /// True when a term needs the rotor speed.
    pub fn has_speed_terms(&self) -> bool {
        self.inflow_coeff_kg_per_rad.is_some()
            || self.rotor_drag_coeff_kg_per_rad != 0.0
            || self.flapping_coeff_kg_m_per_rad != 0.0
    }

    /// The throttle whose steady thrust `f_tδ δ` is the command map's thrust for `command`
    /// at `vbat_v` (`None` without a map). Not clamped: a throttle above 1 asks for more than
    /// the rotor's `f_tδ`.
    pub fn throttle_of_command(&self, command: f64, vbat_v: f64) -> Option<f64> {
        self.command_map
            .map(|m| m.thrust_n(command, vbat_v) / self.thrust_per_throttle_n)
    }

    /// True when the rotor speed lags its command (a motor time constant > 0).
    pub fn has_motor_lag(&self) -> bool {
        self.motor_time_constant_s > 0.0 || self.motor_time_constant_down_s > 0.0
    }
}

/// A collision primitive, in URDF conventions (cylinder and capsule along the shape's z).
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// Box with full side lengths, m.
    Box {
        /// Edge lengths along x, y, z, m.
        size_m: Vector3<f64>,
    },
    /// Cylinder along its local z, m.
    Cylinder {
        /// Radius, m.
        radius_m: f64,
        /// Length along its axis, m.
        length_m: f64,
    },
    /// Sphere, m.
    Sphere {
        /// Radius, m.
        radius_m: f64,
    },
    /// Capsule along its local z; `length_m` is the cylindrical part, m.
    Capsule {
        /// Radius, m.
        radius_m: f64,
        /// Length along its axis, m.
        length_m: f64,
    },
}

/// A collision primitive placed in the base-link frame.
#[derive(Debug, Clone, PartialEq)]
pub struct CollisionShape {
    /// Name of the `<collision>` element, or of its link when it has none.
    pub name: String,
    /// The primitive.
    pub shape: Shape,
    /// Pose of the primitive's frame in the base-link frame.
    pub pose_base: Isometry3<f64>,
}

/// One rigid quadrotor.
#[derive(Debug, Clone, PartialEq)]
pub struct Airframe {
    /// Robot name from the URDF.
    pub name: String,
    /// File it was read from, if any.
    pub source: Option<PathBuf>,
    /// Total mass, kg.
    pub mass_kg: f64,
    /// Centre of mass in the base-link frame, m.
    pub com_base_m: Vector3<f64>,
    /// Inertia tensor about the centre of mass, body (base-link) axes, kg·m².
    pub inertia_body_kgm2: Matrix3<f64>,
    /// The four rotors, in quadsim's numbering (rotor 1 first).
    pub rotors: [Rotor; N_ROTORS],
    /// Collision geometry, in the base-link frame.
    pub collision: Vec<CollisionShape>,
    /// Gravity, m/s² (default [`STANDARD_GRAVITY_MPS2`]).
    pub gravity_mps2: f64,
    /// Quadratic body drag `c = (c_x, c_y, c_z)`, N/(m/s)², body axes, at the centre of mass
    /// (`<quadsim_body_drag coeff_n_per_mps2="cx cy cz"/>`; default none).
    pub body_drag_coeff_n_per_mps2: Option<Vector3<f64>>,
    /// gym-pybullet-drones' `<properties>`, for airframes in its dialect (default none):
    /// what its own physics modes need (`tasks::Physics`).
    pub gym: Option<GymProperties>,
    /// What was read but not used (for example mesh collision shapes).
    pub warnings: Vec<String>,
}

/// gym-pybullet-drones' `<properties>` of an airframe in its dialect, as written (its
/// `BaseAviary._parseURDFParameters`); a missing optional one is 0.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GymProperties {
    /// Thrust per rpm², N/rpm² (`kf`).
    pub kf: f64,
    /// Reaction torque per rpm², N·m/rpm² (`km`).
    pub km: f64,
    /// Full thrust over weight (`thrust2weight`).
    pub thrust2weight: f64,
    /// Arm length, m (`arm`: gym-pybullet-drones' `L`, which spaces its drones' default
    /// starts).
    pub arm_m: f64,
    /// Ground-effect coefficient (`gnd_eff_coeff`).
    pub gnd_eff_coeff: f64,
    /// Propeller radius, m (`prop_radius`).
    pub prop_radius_m: f64,
    /// Drag per (rad/s of summed rotor speed) per (m/s), horizontal, N·s²/(m·rad)
    /// (`drag_coeff_xy`).
    pub drag_coeff_xy: f64,
    /// The same, vertical (`drag_coeff_z`).
    pub drag_coeff_z: f64,
    /// Downwash coefficients (`dw_coeff_1..3`).
    pub dw_coeff: [f64; 3],
}

impl AirframeError {
    pub(crate) fn field(
        path: &std::path::Path,
        field: impl Into<String>,
        problem: impl Into<String>,
    ) -> Self {
        Self::Field {
            path: path.to_path_buf(),
            field: field.into(),
            problem: problem.into(),
        }
    }
}

/// Checks that an inertia tensor is symmetric, positive definite and obeys the triangle
/// inequality on its principal moments. Returns the reason when it does not.
pub(crate) fn check_inertia(inertia: &Matrix3<f64>) -> Result<(), String> {
    if inertia.iter().any(|v| !v.is_finite()) {
        return Err("has a non-finite entry".into());
    }
    let scale = inertia.abs().max();
    if (inertia - inertia.transpose()).abs().max() > 1e-12 * scale {
        return Err("is not symmetric".into());
    }
    let eig = inertia.symmetric_eigenvalues();
    let (a, b, c) = (eig[0], eig[1], eig[2]);
    if eig.min() <= 0.0 {
        return Err(format!(
            "is not positive definite (principal moments {a:.6e}, {b:.6e}, {c:.6e} kg·m²)"
        ));
    }
    let tol = 1e-9 * (a + b + c);
    if a > b + c + tol || b > a + c + tol || c > a + b + tol {
        return Err(format!(
            "breaks the triangle inequality (principal moments {a:.6e}, {b:.6e}, {c:.6e} kg·m²: \
             each must be at most the sum of the other two)"
        ));
    }
    Ok(())
}

impl Airframe {
    /// Reads and checks a URDF airframe file (quadsim's `<quadsim_rotor>` dialect or
    /// gym-pybullet-drones' `<properties>`; docs/urdf.md).
    pub fn from_urdf(path: impl AsRef<std::path::Path>) -> Result<Self, AirframeError> {
        urdf::load(path.as_ref())
    }

    /// Parses URDF text; `path` names the file in errors only.
    pub fn from_urdf_str(
        text: &str,
        path: impl AsRef<std::path::Path>,
    ) -> Result<Self, AirframeError> {
        urdf::parse(text, path.as_ref())
    }

    /// The airframe as URDF text in quadsim's dialect, with `comment` at its head: reading it
    /// back ([`Airframe::from_urdf_str`]) gives this airframe (poses to rounding). Gravity
    /// is the standard one in every file, and gym-pybullet-drones' `<properties>` are not
    /// written (only that project's physics modes use them).
    pub fn to_urdf(&self, comment: &str) -> String {
        urdf::write(self, comment)
    }

    /// Where an error about this airframe should point.
    fn label(&self) -> PathBuf {
        self.source
            .clone()
            .unwrap_or_else(|| PathBuf::from(format!("<airframe {}>", self.name)))
    }

    /// Checks every number: finite, mass > 0, inertia physical, rotors usable.
    pub fn validate(&self) -> Result<(), AirframeError> {
        let path = self.label();
        let bad = |field: &str, problem: String| Err(AirframeError::field(&path, field, problem));
        if !(self.mass_kg.is_finite() && self.mass_kg > 0.0) {
            return bad(
                "mass",
                format!("must be a finite number > 0 kg, got {}", self.mass_kg),
            );
        }
        if self.com_base_m.iter().any(|v| !v.is_finite()) {
            return bad("centre of mass", "has a non-finite coordinate".into());
        }
        if let Err(why) = check_inertia(&self.inertia_body_kgm2) {
            return bad("inertia (merged, about the centre of mass)", why);
        }
        if !(self.gravity_mps2.is_finite() && self.gravity_mps2 >= 0.0) {
            return bad(
                "gravity",
                format!("must be finite and >= 0, got {}", self.gravity_mps2),
            );
        }
        for (i, r) in self.rotors.iter().enumerate() {
            let f = |what: &str| format!("rotor {} ({}) {what}", i + 1, r.link);
            if r.position_body_m.iter().any(|v| !v.is_finite()) {
                return bad(&f("position"), "has a non-finite coordinate".into());
            }
            if r.yaw_sign != 1.0 && r.yaw_sign != -1.0 {
                return bad(
                    &f("yaw sign"),
                    format!("must be +1 or -1, got {}", r.yaw_sign),
                );
            }
            if !(r.thrust_per_throttle_n.is_finite() && r.thrust_per_throttle_n > 0.0) {
                return bad(
                    &f("thrust per throttle"),
                    format!("must be finite and > 0 N, got {}", r.thrust_per_throttle_n),
                );
            }
            if !(r.yaw_torque_per_throttle_nm.is_finite() && r.yaw_torque_per_throttle_nm >= 0.0) {
                return bad(
                    &f("yaw torque per throttle"),
                    format!(
                        "must be finite and >= 0 N·m, got {}",
                        r.yaw_torque_per_throttle_nm
                    ),
                );
            }
            if !r.inflow_coeff_n_per_mps.is_finite() {
                return bad(&f("inflow coefficient"), "must be finite".into());
            }
            if r.radius_m.is_some_and(|v| !(v.is_finite() && v > 0.0)) {
                return bad(
                    &f("radius"),
                    format!("must be finite and > 0 m, got {:?}", r.radius_m),
                );
            }
            if !r.inflow_yaw_torque_coeff_nm_per_mps.is_finite() {
                return bad(&f("inflow yaw-torque coefficient"), "must be finite".into());
            }
            if r.max_speed_radps
                .is_some_and(|v| !(v.is_finite() && v > 0.0))
            {
                return bad(
                    &f("max_speed_radps"),
                    format!("must be finite and > 0 rad/s, got {:?}", r.max_speed_radps),
                );
            }
            for (name, v) in [
                (
                    "inflow_coeff_kg_per_rad",
                    r.inflow_coeff_kg_per_rad.unwrap_or(0.0),
                ),
                ("rotor_drag_coeff_kg_per_rad", r.rotor_drag_coeff_kg_per_rad),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return bad(&f(name), format!("must be finite and >= 0, got {v}"));
                }
            }
            // Flapping is a moment of either sign (see its field).
            if !r.flapping_coeff_kg_m_per_rad.is_finite() {
                return bad(
                    &f("flapping_coeff_kg_m_per_rad"),
                    format!("must be finite, got {}", r.flapping_coeff_kg_m_per_rad),
                );
            }
            for (name, v) in [
                ("motor_time_constant_s", r.motor_time_constant_s),
                ("motor_time_constant_down_s", r.motor_time_constant_down_s),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return bad(&f(name), format!("must be finite and >= 0 s, got {v}"));
                }
            }
            if r.has_motor_lag() && r.max_speed_radps.is_none() {
                return bad(
                    &f("max_speed_radps"),
                    "is needed by motor_time_constant_s (the motor lag acts on the rotor speed)"
                        .into(),
                );
            }
            if (r.motor_time_constant_s > 0.0) != (r.motor_time_constant_down_s > 0.0) {
                return bad(
                    &f("motor_time_constant_down_s"),
                    "and motor_time_constant_s must both be > 0 or both 0: a motor lags both ways or neither".into(),
                );
            }
            if let Some(m) = r.command_map {
                if !(m.thrust_coeffs_n.iter().all(|c| c.is_finite())
                    && m.full_scale.is_finite()
                    && m.full_scale > 0.0)
                {
                    return bad(
                        &f("pwm_thrust_coeffs_n"),
                        format!(
                            "the coefficients must be finite and pwm_full_scale finite and > 0, got {:?} and {}",
                            m.thrust_coeffs_n, m.full_scale
                        ),
                    );
                }
            }
            if r.has_speed_terms() && r.max_speed_radps.is_none() {
                return bad(
                    &f("max_speed_radps"),
                    "is needed by inflow_coeff_kg_per_rad, rotor_drag_coeff_kg_per_rad and flapping_coeff_kg_m_per_rad (they scale with the rotor speed)".into(),
                );
            }
        }
        if let Some(c) = self.body_drag_coeff_n_per_mps2 {
            if c.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
                return bad(
                    "<quadsim_body_drag coeff_n_per_mps2>",
                    format!(
                        "each must be a finite number >= 0 N/(m/s)², got {:?}",
                        c.as_slice()
                    ),
                );
            }
        }
        if self.allocation_matrix().try_inverse().is_none() {
            return bad(
                "rotors",
                "their layout cannot produce independent roll, pitch and yaw torques and thrust"
                    .into(),
            );
        }
        if self.maneuver_matrix().try_inverse().is_none() {
            return bad(
                "rotors",
                "the maneuver matrix of eq 62 is singular for this layout".into(),
            );
        }
        Ok(())
    }

    /// True when some rotor's speed lags its command: the rotor speeds are then model state.
    pub fn has_motor_dynamics(&self) -> bool {
        self.rotors.iter().any(Rotor::has_motor_lag)
    }

    /// The rotors' steady speeds `ω_max √δ` for `throttles`, rad/s, when every rotor has a
    /// `max_speed_radps` (`None` otherwise).
    pub fn steady_speeds_radps(&self, throttles: &Throttles) -> Option<[f64; N_ROTORS]> {
        let mut out = [0.0; N_ROTORS];
        for (i, r) in self.rotors.iter().enumerate() {
            out[i] = r.steady_speed_radps(throttles[i])?;
        }
        Some(out)
    }

    /// Principal-axis moments `(I_x, I_y, I_z)`: the diagonal of the inertia tensor, kg·m².
    pub fn inertia_diagonal_kgm2(&self) -> Vector3<f64> {
        self.inertia_body_kgm2.diagonal()
    }

    /// Maps throttles to `[τ_x, τ_y, τ_z, f_t]` at zero velocity (eqs 33-36):
    /// row i of column j is rotor j's contribution per unit throttle.
    pub fn allocation_matrix(&self) -> Matrix4<f64> {
        let mut g = Matrix4::zeros();
        for (j, r) in self.rotors.iter().enumerate() {
            let f = r.thrust_per_throttle_n;
            g[(0, j)] = f * r.position_body_m.y;
            g[(1, j)] = -f * r.position_body_m.x;
            g[(2, j)] = r.yaw_sign * r.yaw_torque_per_throttle_nm;
            g[(3, j)] = f;
        }
        g
    }

    /// Hover trim `δ_0`: the throttles that balance weight with zero torque. For the reference
    /// airframe it is `m g / (4 f_tδ)` on every rotor.
    pub fn hover_trim(&self) -> Throttles {
        let weight = Vector4::new(0.0, 0.0, 0.0, self.mass_kg * self.gravity_mps2);
        let d = self
            .allocation_matrix()
            .try_inverse()
            .map(|inv| inv * weight)
            .unwrap_or_else(|| Vector4::repeat(f64::NAN));
        [d[0], d[1], d[2], d[3]]
    }

    /// The maneuver matrix `M` of eq 62: `[δ_r δ_p δ_y δ_H] = M [δ_1..δ_4]`.
    ///
    /// Built from the layout: the roll row is `y_i / max|y|`, the pitch row `-x_i / max|x|`, the
    /// yaw row `s_i` and the heave row 1, which gives eq 62 exactly for the reference airframe.
    pub fn maneuver_matrix(&self) -> Matrix4<f64> {
        let max_x = self
            .rotors
            .iter()
            .map(|r| r.position_body_m.x.abs())
            .fold(0.0, f64::max);
        let max_y = self
            .rotors
            .iter()
            .map(|r| r.position_body_m.y.abs())
            .fold(0.0, f64::max);
        let mut m = Matrix4::zeros();
        for (j, r) in self.rotors.iter().enumerate() {
            m[(0, j)] = if max_y > 0.0 {
                r.position_body_m.y / max_y
            } else {
                0.0
            };
            m[(1, j)] = if max_x > 0.0 {
                -r.position_body_m.x / max_x
            } else {
                0.0
            };
            m[(2, j)] = r.yaw_sign;
            m[(3, j)] = 1.0;
        }
        m
    }
}
