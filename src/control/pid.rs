//! A cascaded PID for the reference airframe: altitude (P on position → PI on climb rate),
//! horizontal position (P on position → P on velocity → tilt setpoints), attitude (P on angle
//! → PI on rate) and yaw (P on heading → PI on yaw rate), mixed through the airframe's
//! allocation matrix, saturated to [0, 1] with conditional-integration anti-windup.

use super::{Controller, Measurement, Reference};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::frames::wrap_pi;
use nalgebra::{Matrix4, Vector3, Vector4};

/// Gains and limits, the `[controller.pid]` table of a scenario file (every key optional; unit
/// in its name). Each loop is tuned for the reference airframe: rate loops at ~20 rad/s (well
/// below the 250 Hz update), angle loops at ~6 rad/s, horizontal velocity at ~2 rad/s,
/// position and altitude at ~1 rad/s.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PidGains {
    /// Controller period, s (default 0.004: 250 Hz); `period_s` of `[controller]`.
    #[serde(skip)]
    pub period_s: f64,
    /// Altitude error → climb-rate setpoint, 1/s (default 1.5).
    pub altitude_kp_per_s: f64,
    /// Climb-rate error → vertical acceleration, 1/s (default 4.0).
    pub climb_kp_per_s: f64,
    /// Integral of climb-rate error → vertical acceleration, 1/s² (default 2.0).
    pub climb_ki_per_s2: f64,
    /// Largest climb rate asked for, m/s (default 1.0).
    pub max_climb_rate_mps: f64,
    /// Descent rate when landing, m/s (default 0.3).
    pub landing_rate_mps: f64,
    /// Hold the horizontal position (default true; false: roll and pitch held level, as
    /// before position hold existed).
    pub position_hold: bool,
    /// Horizontal position error → velocity setpoint, 1/s (default 1.0).
    pub position_kp_per_s: f64,
    /// Largest horizontal speed asked for, m/s (default 2.0).
    pub max_speed_mps: f64,
    /// Horizontal velocity error → acceleration, hence tilt `a/g`, 1/s (default 2.0).
    pub velocity_kp_per_s: f64,
    /// Largest roll or pitch asked for, deg (default 20).
    pub max_tilt_deg: f64,
    /// Roll/pitch angle error → rate setpoint, 1/s (default 6.0).
    pub attitude_kp_per_s: f64,
    /// Roll/pitch rate error → angular acceleration, 1/s (default 20.0).
    pub rate_kp_per_s: f64,
    /// Integral of roll/pitch rate error → angular acceleration, 1/s² (default 10.0).
    pub rate_ki_per_s2: f64,
    /// Heading error → yaw-rate setpoint, 1/s (default 3.0).
    pub yaw_kp_per_s: f64,
    /// Yaw-rate error → yaw acceleration, 1/s (default 8.0).
    pub yaw_rate_kp_per_s: f64,
    /// Integral of yaw-rate error → yaw acceleration, 1/s² (default 2.0).
    pub yaw_rate_ki_per_s2: f64,
    /// Freeze the integrators while a rotor saturates (default true; false only to show what
    /// windup does).
    pub anti_windup: bool,
}

impl Default for PidGains {
    fn default() -> Self {
        Self {
            period_s: 0.004,
            altitude_kp_per_s: 1.5,
            climb_kp_per_s: 4.0,
            climb_ki_per_s2: 2.0,
            max_climb_rate_mps: 1.0,
            landing_rate_mps: 0.3,
            position_hold: true,
            position_kp_per_s: 1.0,
            max_speed_mps: 2.0,
            velocity_kp_per_s: 2.0,
            max_tilt_deg: 20.0,
            attitude_kp_per_s: 6.0,
            rate_kp_per_s: 20.0,
            rate_ki_per_s2: 10.0,
            yaw_kp_per_s: 3.0,
            yaw_rate_kp_per_s: 8.0,
            yaw_rate_ki_per_s2: 2.0,
            anti_windup: true,
        }
    }
}

/// What a numeric key of [`PidGains`] may hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// A gain: finite and >= 0.
    Gain,
    /// A limit: finite and > 0.
    Limit,
    /// The controller period, checked with `[controller]`.
    Period,
}

/// A field of [`PidGains`].
type Field = fn(&mut PidGains) -> &mut f64;

/// Every numeric key of [`PidGains`], by scenario-file key (the field's name), in the file's
/// order: the one list that the checks and the sweep's `controller.pid.KEY` read.
const NUMERIC: [(&str, Field, Kind); 16] = [
    (
        "altitude_kp_per_s",
        |g| &mut g.altitude_kp_per_s,
        Kind::Gain,
    ),
    ("climb_kp_per_s", |g| &mut g.climb_kp_per_s, Kind::Gain),
    ("climb_ki_per_s2", |g| &mut g.climb_ki_per_s2, Kind::Gain),
    (
        "max_climb_rate_mps",
        |g| &mut g.max_climb_rate_mps,
        Kind::Limit,
    ),
    ("landing_rate_mps", |g| &mut g.landing_rate_mps, Kind::Limit),
    (
        "position_kp_per_s",
        |g| &mut g.position_kp_per_s,
        Kind::Gain,
    ),
    ("max_speed_mps", |g| &mut g.max_speed_mps, Kind::Limit),
    (
        "velocity_kp_per_s",
        |g| &mut g.velocity_kp_per_s,
        Kind::Gain,
    ),
    ("max_tilt_deg", |g| &mut g.max_tilt_deg, Kind::Limit),
    (
        "attitude_kp_per_s",
        |g| &mut g.attitude_kp_per_s,
        Kind::Gain,
    ),
    ("rate_kp_per_s", |g| &mut g.rate_kp_per_s, Kind::Gain),
    ("rate_ki_per_s2", |g| &mut g.rate_ki_per_s2, Kind::Gain),
    ("yaw_kp_per_s", |g| &mut g.yaw_kp_per_s, Kind::Gain),
    (
        "yaw_rate_kp_per_s",
        |g| &mut g.yaw_rate_kp_per_s,
        Kind::Gain,
    ),
    (
        "yaw_rate_ki_per_s2",
        |g| &mut g.yaw_rate_ki_per_s2,
        Kind::Gain,
    ),
    ("period_s", |g| &mut g.period_s, Kind::Period),
];

impl PidGains {
    /// Every numeric key (the gains, the limits and `period_s`), in the scenario file's order.
    pub fn numeric_keys() -> impl Iterator<Item = &'static str> {
        NUMERIC.iter().map(|(key, _, _)| *key)
    }

    /// The numeric value at `key` (one of [`PidGains::numeric_keys`]), to read or set.
    pub fn numeric_mut(&mut self, key: &str) -> Option<&mut f64> {
        let (_, field, _) = NUMERIC.iter().find(|(k, _, _)| *k == key)?;
        Some(field(self))
    }

    /// Checks every gain: finite and >= 0, limits > 0. Returns the key at fault.
    pub fn check(&self) -> Result<(), (&'static str, f64)> {
        let mut gains = *self;
        for (key, field, kind) in NUMERIC {
            let v = *field(&mut gains);
            let ok = match kind {
                Kind::Gain => v.is_finite() && v >= 0.0,
                Kind::Limit => v.is_finite() && v > 0.0,
                Kind::Period => true,
            };
            if !ok {
                return Err((key, v));
            }
        }
        if self.max_tilt_deg >= 90.0 {
            return Err(("max_tilt_deg", self.max_tilt_deg));
        }
        Ok(())
    }
}

/// The cascaded PID.
#[derive(Debug, Clone)]
pub struct CascadedPid {
    gains: PidGains,
    mass_kg: f64,
    gravity_mps2: f64,
    inertia: Vector3<f64>,
    allocation_inv: Matrix4<f64>,
    max_thrust_n: f64,
    climb_integral: f64,
    rate_integral: Vector3<f64>,
    motors_cut: bool,
}

impl CascadedPid {
    /// A controller for `airframe` with `gains`.
    pub fn new(airframe: &Airframe, gains: PidGains) -> Self {
        Self {
            gains,
            mass_kg: airframe.mass_kg,
            gravity_mps2: airframe.gravity_mps2,
            inertia: airframe.inertia_diagonal_kgm2(),
            // Validated airframes have an invertible allocation matrix.
            allocation_inv: airframe
                .allocation_matrix()
                .try_inverse()
                .unwrap_or_else(Matrix4::zeros),
            max_thrust_n: airframe
                .rotors
                .iter()
                .map(|r| r.thrust_per_throttle_n)
                .sum(),
            climb_integral: 0.0,
            rate_integral: Vector3::zeros(),
            motors_cut: false,
        }
    }
}

impl Controller for CascadedPid {
    fn period_s(&self) -> f64 {
        self.gains.period_s
    }

    fn reset(&mut self) {
        self.climb_integral = 0.0;
        self.rate_integral = Vector3::zeros();
        self.motors_cut = false;
    }

    fn update(&mut self, _t_s: f64, measured: &Measurement, reference: &Reference) -> Throttles {
        let g = &self.gains;
        let s = &measured.state;
        if reference.land && measured.contact.is_some_and(|c| c.in_contact) {
            self.motors_cut = true;
        }
        if self.motors_cut {
            return [0.0; N_ROTORS];
        }
        let dt = g.period_s;
        let att = &s.attitude;
        let rates = s.rates_body_radps;
        // Altitude: position P → climb-rate PI → vertical acceleration → collective thrust.
        let velocity_earth = att.q_earth_body() * s.velocity_body_mps;
        let climb = velocity_earth.z;
        let climb_ref = if reference.land {
            -g.landing_rate_mps
        } else {
            (g.altitude_kp_per_s * (reference.position_earth_m.z - s.position_earth_m.z))
                .clamp(-g.max_climb_rate_mps, g.max_climb_rate_mps)
                + reference.velocity_earth_mps.z
        };
        let climb_err = climb_ref - climb;
        let accel = g.climb_kp_per_s * climb_err + g.climb_ki_per_s2 * self.climb_integral;
        let tilt = (att.roll_rad.cos() * att.pitch_rad.cos()).max(0.5);
        let thrust =
            (self.mass_kg * (self.gravity_mps2 + accel) / tilt).clamp(0.0, self.max_thrust_n);
        // Horizontal position: P → velocity setpoint (at most max_speed) → P → acceleration,
        // turned into tilt setpoints in the heading frame: u̇ = gθ, v̇ = -gφ (eqs 43-44).
        let (roll_ref, pitch_ref) = if g.position_hold {
            let error = reference.position_earth_m - s.position_earth_m;
            let mut v_ref = Vector3::new(error.x, error.y, 0.0) * g.position_kp_per_s;
            let speed = v_ref.norm();
            if speed > g.max_speed_mps {
                v_ref *= g.max_speed_mps / speed;
            }
            // The path's own velocity and acceleration are fed forward.
            let v_path = reference.velocity_earth_mps;
            v_ref += Vector3::new(v_path.x, v_path.y, 0.0);
            let a_path = reference.acceleration_earth_mps2;
            let a = (v_ref - Vector3::new(velocity_earth.x, velocity_earth.y, 0.0))
                * g.velocity_kp_per_s
                + Vector3::new(a_path.x, a_path.y, 0.0);
            let (sy, cy) = att.yaw_rad.sin_cos();
            let (forward, left) = (cy * a.x + sy * a.y, -sy * a.x + cy * a.y);
            let max = g.max_tilt_deg.to_radians();
            (
                (-left / self.gravity_mps2).clamp(-max, max),
                (forward / self.gravity_mps2).clamp(-max, max),
            )
        } else {
            (0.0, 0.0)
        };
        // Attitude: angle P → rate PI → torque; heading from the reference.
        let rate_ref = Vector3::new(
            g.attitude_kp_per_s * (roll_ref - att.roll_rad),
            g.attitude_kp_per_s * (pitch_ref - att.pitch_rad),
            g.yaw_kp_per_s * wrap_pi(reference.yaw_rad - att.yaw_rad),
        );
        let rate_err = rate_ref - rates;
        let kp = Vector3::new(g.rate_kp_per_s, g.rate_kp_per_s, g.yaw_rate_kp_per_s);
        let ki = Vector3::new(g.rate_ki_per_s2, g.rate_ki_per_s2, g.yaw_rate_ki_per_s2);
        let alpha = kp.component_mul(&rate_err) + ki.component_mul(&self.rate_integral);
        let torque = self.inertia.component_mul(&alpha);
        let raw = self.allocation_inv * Vector4::new(torque.x, torque.y, torque.z, thrust);
        let saturated = raw.iter().any(|d| !(0.0..=1.0).contains(d));
        // Conditional integration: integrate only while no rotor saturates.
        if !(saturated && g.anti_windup) {
            self.climb_integral += climb_err * dt;
            self.rate_integral += rate_err * dt;
        }
        // A NaN (from a NaN state) passes through clamp and is caught by the run loop.
        [raw[0], raw[1], raw[2], raw[3]].map(|d| d.clamp(0.0, 1.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each numeric key is the scenario file's: `KEY = 7.25` in `[controller.pid]` lands in
    /// the field the key names, and only there. A key misspelt in the list, or pointing at the
    /// wrong field, fails this (7.25 is no default).
    #[test]
    fn each_numeric_key_is_its_scenario_field() {
        for key in PidGains::numeric_keys().filter(|k| *k != "period_s") {
            let parsed: PidGains = toml::from_str(&format!("{key} = 7.25")).expect(key);
            let mut by_key = PidGains::default();
            *by_key.numeric_mut(key).expect(key) = 7.25;
            assert_eq!(parsed, by_key, "{key}");
        }
        let mut g = PidGains::default();
        *g.numeric_mut("period_s").expect("period_s") = 0.01;
        assert_eq!(g.period_s, 0.01);
        assert!(g.numeric_mut("nope").is_none());
    }
}
