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

impl PidGains {
    /// Checks every gain: finite and >= 0, limits > 0. Returns the key at fault.
    pub fn check(&self) -> Result<(), (&'static str, f64)> {
        for (key, v, positive) in [
            ("altitude_kp_per_s", self.altitude_kp_per_s, false),
            ("climb_kp_per_s", self.climb_kp_per_s, false),
            ("climb_ki_per_s2", self.climb_ki_per_s2, false),
            ("max_climb_rate_mps", self.max_climb_rate_mps, true),
            ("landing_rate_mps", self.landing_rate_mps, true),
            ("position_kp_per_s", self.position_kp_per_s, false),
            ("max_speed_mps", self.max_speed_mps, true),
            ("velocity_kp_per_s", self.velocity_kp_per_s, false),
            ("max_tilt_deg", self.max_tilt_deg, true),
            ("attitude_kp_per_s", self.attitude_kp_per_s, false),
            ("rate_kp_per_s", self.rate_kp_per_s, false),
            ("rate_ki_per_s2", self.rate_ki_per_s2, false),
            ("yaw_kp_per_s", self.yaw_kp_per_s, false),
            ("yaw_rate_kp_per_s", self.yaw_rate_kp_per_s, false),
            ("yaw_rate_ki_per_s2", self.yaw_rate_ki_per_s2, false),
        ] {
            if !(v.is_finite() && (v > 0.0 || (!positive && v == 0.0))) {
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
