//! The Crazyflie firmware's Mellinger controller (`controller_mellinger.c`, MIT, Hönig and
//! Preiss, after Mellinger and Kumar 2011), in its own units: a position PID whose output is a
//! force (N), the thrust and moments in PWM counts (the legacy command: a fraction of the
//! platform's full thrust scaled to 65535), the rotation error without the paper's ½, a rate
//! term and a D-term on the roll and pitch rate error, integrals with their ranges, and the
//! legacy mix (`thrust ± roll/2 ± pitch/2 ± yaw` on each motor). Written from the firmware's
//! equations in quadsim's frames (earth z up, body x forward, z up): the firmware's "legacy"
//! pitch sign flips cancel out, so every quantity here is the physical one. Its feed-forward
//! is the reference's acceleration and, as a full-state setpoint carries them, the body rates
//! of its flatness.

use super::attitude::{desired_rotation, vee};
use super::{Controller, Measurement, Reference};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use nalgebra::{Matrix3, Rotation3, Vector3};

/// The firmware's PWM full scale: the legacy thrust command at full thrust.
const PWM_FULL_SCALE: f64 = 65535.0;
/// The firmware's clamp on each moment command, PWM.
const MOMENT_LIMIT_PWM: f64 = 32000.0;

/// Gains, the `[controller.mellinger]` table (every key optional; the firmware's parameter
/// name and unit in each). The defaults are the firmware's (`ctrlMel`), tuned on a Crazyflie
/// 2.x: its position gains are forces and its attitude gains PWM counts, so they fly a
/// Crazyflie (the scenario refuses the kind on an airframe without the Crazyflie's PWM map).
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[non_exhaustive]
pub struct MellingerGains {
    /// Controller period, s (default 0.002: the firmware's 500 Hz `ATTITUDE_RATE`);
    /// `period_s` of `[controller]`.
    #[serde(skip)]
    pub period_s: f64,
    /// `kp_xy`, N/m (0.4).
    pub kp_xy_n_per_m: f64,
    /// `kd_xy`, N/(m/s) (0.2).
    pub kd_xy_n_per_mps: f64,
    /// `ki_xy`, N/(m·s) (0.05).
    pub ki_xy_n_per_m_s: f64,
    /// `i_range_xy`, the integral's bound, m·s (2).
    pub i_range_xy_m_s: f64,
    /// `kp_z`, N/m (1.25).
    pub kp_z_n_per_m: f64,
    /// `kd_z`, N/(m/s) (0.4).
    pub kd_z_n_per_mps: f64,
    /// `ki_z`, N/(m·s) (0.05).
    pub ki_z_n_per_m_s: f64,
    /// `i_range_z`, m·s (0.4).
    pub i_range_z_m_s: f64,
    /// `kR_xy`, PWM per rad of rotation error (70,000).
    pub kr_xy_pwm_per_rad: f64,
    /// `kw_xy`, PWM per rad/s (20,000).
    pub kw_xy_pwm_per_radps: f64,
    /// `ki_m_xy`, PWM per rad·s (0).
    pub ki_m_xy_pwm_per_rad_s: f64,
    /// `i_range_m_xy`, rad·s (1).
    pub i_range_m_xy_rad_s: f64,
    /// `kR_z`, PWM per rad (60,000).
    pub kr_z_pwm_per_rad: f64,
    /// `kw_z`, PWM per rad/s (12,000).
    pub kw_z_pwm_per_radps: f64,
    /// `ki_m_z`, PWM per rad·s (500).
    pub ki_m_z_pwm_per_rad_s: f64,
    /// `i_range_m_z`, rad·s (1,500).
    pub i_range_m_z_rad_s: f64,
    /// `kd_omega_rp`, PWM per rad/s² of the roll and pitch rate error's change (200).
    pub kd_omega_rp_pwm_per_radps2: f64,
}

impl Default for MellingerGains {
    fn default() -> Self {
        Self {
            period_s: 0.002,
            kp_xy_n_per_m: 0.4,
            kd_xy_n_per_mps: 0.2,
            ki_xy_n_per_m_s: 0.05,
            i_range_xy_m_s: 2.0,
            kp_z_n_per_m: 1.25,
            kd_z_n_per_mps: 0.4,
            ki_z_n_per_m_s: 0.05,
            i_range_z_m_s: 0.4,
            kr_xy_pwm_per_rad: 70_000.0,
            kw_xy_pwm_per_radps: 20_000.0,
            ki_m_xy_pwm_per_rad_s: 0.0,
            i_range_m_xy_rad_s: 1.0,
            kr_z_pwm_per_rad: 60_000.0,
            kw_z_pwm_per_radps: 12_000.0,
            ki_m_z_pwm_per_rad_s: 500.0,
            i_range_m_z_rad_s: 1500.0,
            kd_omega_rp_pwm_per_radps2: 200.0,
        }
    }
}

with_options!(MellingerGains);

impl MellingerGains {
    /// The apparent inertia its `kd_omega_rp` adds to the roll loop of `airframe`, kg·m²:
    /// the D-term on the rate error, `M = -k_d ω̇` in PWM counts, times the roll moment of a
    /// count (each of the rotors moves by half a count: `Σ |y_i| f_tδ / 2 / 65535`). Past the
    /// airframe's own `I_xx`, a sampled loop without a motor lag to filter it is unstable.
    pub fn rate_d_inertia_kgm2(&self, airframe: &Airframe) -> f64 {
        let per_count: f64 = airframe
            .rotors
            .iter()
            .map(|r| r.position_body_m.y.abs() * r.thrust_per_throttle_n)
            .sum::<f64>()
            / 2.0
            / PWM_FULL_SCALE;
        self.kd_omega_rp_pwm_per_radps2 * per_count
    }

    /// Checks every gain: finite and >= 0. Returns the key at fault.
    pub fn check(&self) -> Result<(), (&'static str, f64)> {
        let all = [
            ("kp_xy_n_per_m", self.kp_xy_n_per_m),
            ("kd_xy_n_per_mps", self.kd_xy_n_per_mps),
            ("ki_xy_n_per_m_s", self.ki_xy_n_per_m_s),
            ("i_range_xy_m_s", self.i_range_xy_m_s),
            ("kp_z_n_per_m", self.kp_z_n_per_m),
            ("kd_z_n_per_mps", self.kd_z_n_per_mps),
            ("ki_z_n_per_m_s", self.ki_z_n_per_m_s),
            ("i_range_z_m_s", self.i_range_z_m_s),
            ("kr_xy_pwm_per_rad", self.kr_xy_pwm_per_rad),
            ("kw_xy_pwm_per_radps", self.kw_xy_pwm_per_radps),
            ("ki_m_xy_pwm_per_rad_s", self.ki_m_xy_pwm_per_rad_s),
            ("i_range_m_xy_rad_s", self.i_range_m_xy_rad_s),
            ("kr_z_pwm_per_rad", self.kr_z_pwm_per_rad),
            ("kw_z_pwm_per_radps", self.kw_z_pwm_per_radps),
            ("ki_m_z_pwm_per_rad_s", self.ki_m_z_pwm_per_rad_s),
            ("i_range_m_z_rad_s", self.i_range_m_z_rad_s),
            (
                "kd_omega_rp_pwm_per_radps2",
                self.kd_omega_rp_pwm_per_radps2,
            ),
        ];
        for (key, v) in all {
            if !(v.is_finite() && v >= 0.0) {
                return Err((key, v));
            }
        }
        Ok(())
    }
}

/// The Mellinger controller of one airframe, with its integrals and last rate error.
#[derive(Debug, Clone)]
pub struct MellingerController {
    gains: MellingerGains,
    mass_kg: f64,
    gravity_mps2: f64,
    inertia_kgm2: Matrix3<f64>,
    /// PWM per newton of collective thrust: 65535 over the rotors' full thrust.
    force_to_pwm: f64,
    /// Per rotor: the signs of its share of the roll, pitch and yaw commands in the legacy
    /// mix (`+y` side, `-x` side, its reaction torque's sense).
    mix: [[f64; 3]; N_ROTORS],
    /// The integrated position error (reference minus state), m·s.
    i_position_m_s: Vector3<f64>,
    /// The integrated rotation error, `-e_R`, rad·s.
    i_attitude_rad_s: Vector3<f64>,
    /// The last roll and pitch rate errors, rad/s (`None` before the first update).
    last_rate_error_radps: Option<[f64; 2]>,
}

impl MellingerController {
    /// A controller for `airframe` with `gains`.
    pub fn new(airframe: &Airframe, gains: MellingerGains) -> Self {
        let full_thrust_n: f64 = airframe
            .rotors
            .iter()
            .map(|r| r.thrust_per_throttle_n)
            .sum();
        // A rotor on an axis (a + layout) takes no share of the other axis's command.
        let side = |v: f64| if v.abs() < 1e-9 { 0.0 } else { v.signum() };
        let mix = airframe.rotors.each_ref().map(|r| {
            [
                side(r.position_body_m.y),
                -side(r.position_body_m.x),
                r.yaw_sign,
            ]
        });
        Self {
            gains,
            mass_kg: airframe.mass_kg,
            gravity_mps2: airframe.gravity_mps2,
            inertia_kgm2: airframe.inertia_body_kgm2,
            force_to_pwm: PWM_FULL_SCALE / full_thrust_n,
            mix,
            i_position_m_s: Vector3::zeros(),
            i_attitude_rad_s: Vector3::zeros(),
            last_rate_error_radps: None,
        }
    }

    /// The gains.
    pub fn gains(&self) -> &MellingerGains {
        &self.gains
    }
}

impl Controller for MellingerController {
    fn period_s(&self) -> f64 {
        self.gains.period_s
    }

    fn reset(&mut self) {
        self.i_position_m_s = Vector3::zeros();
        self.i_attitude_rad_s = Vector3::zeros();
        self.last_rate_error_radps = None;
    }

    fn update(&mut self, _t_s: f64, measured: &Measurement, reference: &Reference) -> Throttles {
        let g = self.gains;
        let dt = g.period_s;
        let s = &measured.state;
        let a = &s.attitude;
        let rotation = Rotation3::from_euler_angles(a.roll_rad, a.pitch_rad, a.yaw_rad);
        let r = rotation.matrix();
        let velocity = rotation * s.velocity_body_mps;
        // Position and velocity errors, reference minus state; their integrals, clamped.
        let r_error = reference.position_earth_m - s.position_earth_m;
        let v_error = reference.velocity_earth_mps - velocity;
        let range = Vector3::new(g.i_range_xy_m_s, g.i_range_xy_m_s, g.i_range_z_m_s);
        self.i_position_m_s =
            (self.i_position_m_s + r_error * dt).zip_map(&range, |x, b| x.clamp(-b, b));
        let kp = Vector3::new(g.kp_xy_n_per_m, g.kp_xy_n_per_m, g.kp_z_n_per_m);
        let kd = Vector3::new(g.kd_xy_n_per_mps, g.kd_xy_n_per_mps, g.kd_z_n_per_mps);
        let ki = Vector3::new(g.ki_xy_n_per_m_s, g.ki_xy_n_per_m_s, g.ki_z_n_per_m_s);
        let target_n = self.mass_kg
            * (reference.acceleration_earth_mps2 + Vector3::new(0.0, 0.0, self.gravity_mps2))
            + kp.component_mul(&r_error)
            + kd.component_mul(&v_error)
            + ki.component_mul(&self.i_position_m_s);
        let b3 = r.column(2).into_owned();
        let thrust_pwm = self.force_to_pwm * target_n.dot(&b3);
        // The attitude asked for: body z along the force, body x toward the heading.
        let r_des = desired_rotation(&target_n, reference.yaw_rad.sin_cos(), r);
        // e_R = (R_dᵀ R - Rᵀ R_d)^∨, without the paper's ½ (the firmware's).
        let m = r_des.transpose() * r;
        let e_r = vee(&(m - m.transpose()));
        // The rates asked for: the reference's flatness (a full-state setpoint's), in the
        // body frame; none where it has no answer.
        let w_des = reference
            .flat()
            .state(self.mass_kg, &self.inertia_kgm2, self.gravity_mps2)
            .map_or(Vector3::zeros(), |f| m.transpose() * f.rates_body_radps);
        let e_w = w_des - s.rates_body_radps;
        let d_rp = self
            .last_rate_error_radps
            .map_or([0.0, 0.0], |[x, y]| [(e_w.x - x) / dt, (e_w.y - y) / dt]);
        self.last_rate_error_radps = Some([e_w.x, e_w.y]);
        let range_m = Vector3::new(
            g.i_range_m_xy_rad_s,
            g.i_range_m_xy_rad_s,
            g.i_range_m_z_rad_s,
        );
        self.i_attitude_rad_s =
            (self.i_attitude_rad_s - e_r * dt).zip_map(&range_m, |x, b| x.clamp(-b, b));
        let moment_pwm = Vector3::new(
            -g.kr_xy_pwm_per_rad * e_r.x
                + g.kw_xy_pwm_per_radps * e_w.x
                + g.ki_m_xy_pwm_per_rad_s * self.i_attitude_rad_s.x
                + g.kd_omega_rp_pwm_per_radps2 * d_rp[0],
            -g.kr_xy_pwm_per_rad * e_r.y
                + g.kw_xy_pwm_per_radps * e_w.y
                + g.ki_m_xy_pwm_per_rad_s * self.i_attitude_rad_s.y
                + g.kd_omega_rp_pwm_per_radps2 * d_rp[1],
            -g.kr_z_pwm_per_rad * e_r.z
                + g.kw_z_pwm_per_radps * e_w.z
                + g.ki_m_z_pwm_per_rad_s * self.i_attitude_rad_s.z,
        );
        if thrust_pwm <= 0.0 {
            // The firmware cuts the moments and forgets its integrals at zero thrust (a NaN
            // passes on to the run loop, which stops on it).
            self.reset();
            return [0.0; N_ROTORS];
        }
        let moment_pwm = moment_pwm.map(|x| x.clamp(-MOMENT_LIMIT_PWM, MOMENT_LIMIT_PWM));
        // The legacy mix: thrust, half the roll and pitch commands, the yaw command whole, on
        // each motor by its side and spin; a motor's command is its share of full thrust.
        self.mix.map(|[sr, sp, sy]| {
            let pwm =
                thrust_pwm + sr * moment_pwm.x / 2.0 + sp * moment_pwm.y / 2.0 + sy * moment_pwm.z;
            (pwm / PWM_FULL_SCALE).clamp(0.0, 1.0)
        })
    }
}
