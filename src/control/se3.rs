//! The geometric tracking controller on SE(3) (Lee, Leok and McClamroch 2010), as RotorPy's
//! `SE3Control` writes it: the thrust vector from the position and velocity errors and the
//! reference acceleration, the attitude that points body z along it with body x toward the
//! heading, and the moment from the rotation error `e_R = ½ (R_dᵀ R - Rᵀ R_d)^∨` and the rate
//! error. Gains are per unit mass and inertia (`F = m (...)`, `M = J (...)`), so one set flies
//! every airframe whose rotors are fast enough for them. Its feed-forward is the reference's
//! flatness (body rates and angular accelerations from jerk and snap) or, as RotorPy's, the
//! heading rate alone. Earth z up, body z up.

use super::attitude::{desired_rotation, vee};
use super::SpeedSource;
use super::{Controller, Measurement, Reference};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::forces::{rotor_affine, Actuators};
use crate::models::{hover_speeds_radps, MotorCompensator, MotorLag};
use crate::trajectory::{Drag, FlatOutput};
use nalgebra::{Matrix3, Matrix4, Rotation3, Vector3, Vector4};

/// What the rate error is taken against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FeedForward {
    /// The reference's differential flatness: its body rates `Ω_d` and angular
    /// accelerations `Ω̇_d` from jerk, snap and the heading's derivatives, with Lee's terms
    /// `e_Ω = ω - Rᵀ R_d Ω_d` and `- J (ω̂ Rᵀ R_d Ω_d - Rᵀ R_d Ω̇_d)` (the default).
    #[default]
    Flatness,
    /// The heading rate about body z alone, `e_ω = ω - (0, 0, ψ̇)`: RotorPy's `SE3Control`.
    YawRate,
}

/// Gains, the `[controller.se3]` table (every key optional; unit in its name). The defaults
/// are RotorPy's for its Crazyflie: position 6.5, 6.5 and 15 1/s² with damping 4, 4 and 9
/// 1/s (about 2.5 rad/s horizontally, 3.9 vertically), attitude 310 1/s² and 57 1/s (17.6
/// rad/s, damping ratio 1.6).
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[non_exhaustive]
pub struct Se3Gains {
    /// Controller period, s (default 0.002: 500 Hz); `period_s` of `[controller]`.
    #[serde(skip)]
    pub period_s: f64,
    /// Position error → acceleration, per axis (x, y, z), 1/s² (`kp_pos`).
    pub kp_pos_per_s2: [f64; 3],
    /// Velocity error → acceleration, per axis, 1/s (`kd_pos`).
    pub kd_pos_per_s: [f64; 3],
    /// Integrated position error → acceleration, per axis, 1/s³ (default 0: RotorPy's
    /// controller has no integral; a steady force the model does not know, a wind's drag,
    /// then stands as an offset `F / (m k_p)`).
    pub ki_pos_per_s3: [f64; 3],
    /// The integral's share of the acceleration is held within ± this per axis, m/s²
    /// (default 2), and it stops integrating while a throttle saturates (anti-windup).
    pub integral_limit_mps2: f64,
    /// Rotation error → angular acceleration, 1/s² (`kp_att`).
    pub kp_att_per_s2: f64,
    /// Rate error → angular acceleration, 1/s (`kd_att`).
    pub kd_att_per_s: f64,
    /// The feed-forward of the rate loop (default `flatness`).
    pub feed_forward: FeedForward,
    /// Feeds the drag at the reference velocity forward (default true): the rotors' H-force
    /// in their plane and the inflow's loss of thrust along their axis, linear in the
    /// velocity at the hover speeds, and the body's quadratic drag (Faessler et al. 2018,
    /// [`Drag`]), in the force asked for and in the flatness of the reference. Nothing on
    /// airframes without drag; false: RotorPy's controller, which has none.
    pub rotor_drag_feed_forward: bool,
    /// On airframes whose motors lag, drives each rotor's speed through the motor model
    /// (default true): the throttles that take the estimated speed toward the one asked for as
    /// a motor of `motor_time_constant_s` would, past it while the motor catches up (as
    /// issue 20's LQR accounts for the lag in its design). False: the speeds asked for are
    /// commanded as they are.
    pub motor_lag_compensation: bool,
    /// The time constant the compensated motors follow, s (default 0.02, a third of the
    /// attitude loop's at the default gains); motors already faster get their speed as is.
    pub motor_time_constant_s: f64,
    /// Where the compensation gets the rotor speeds (`rotor_speeds`: `"observer"`, the
    /// default, the motor model run on the controller's own commands; `"telemetry"`, the
    /// measured speeds where the run has them).
    pub rotor_speeds: SpeedSource,
}

impl Default for Se3Gains {
    fn default() -> Self {
        Self {
            period_s: 0.002,
            kp_pos_per_s2: [6.5, 6.5, 15.0],
            kd_pos_per_s: [4.0, 4.0, 9.0],
            ki_pos_per_s3: [0.0; 3],
            integral_limit_mps2: 2.0,
            kp_att_per_s2: 310.0,
            kd_att_per_s: 57.0,
            feed_forward: FeedForward::Flatness,
            rotor_drag_feed_forward: true,
            motor_lag_compensation: true,
            motor_time_constant_s: 0.02,
            rotor_speeds: SpeedSource::Observer,
        }
    }
}

with_options!(Se3Gains);

impl Se3Gains {
    /// Checks every gain: finite and >= 0. Returns the key at fault.
    pub fn check(&self) -> Result<(), (&'static str, f64)> {
        let all = [
            ("kp_pos_per_s2", self.kp_pos_per_s2[0]),
            ("kp_pos_per_s2", self.kp_pos_per_s2[1]),
            ("kp_pos_per_s2", self.kp_pos_per_s2[2]),
            ("kd_pos_per_s", self.kd_pos_per_s[0]),
            ("kd_pos_per_s", self.kd_pos_per_s[1]),
            ("kd_pos_per_s", self.kd_pos_per_s[2]),
            ("ki_pos_per_s3", self.ki_pos_per_s3[0]),
            ("ki_pos_per_s3", self.ki_pos_per_s3[1]),
            ("ki_pos_per_s3", self.ki_pos_per_s3[2]),
            ("integral_limit_mps2", self.integral_limit_mps2),
            ("kp_att_per_s2", self.kp_att_per_s2),
            ("kd_att_per_s", self.kd_att_per_s),
        ];
        for (key, v) in all {
            if !(v.is_finite() && v >= 0.0) {
                return Err((key, v));
            }
        }
        let tau = self.motor_time_constant_s;
        if !(tau.is_finite() && tau > 0.0) {
            return Err(("motor_time_constant_s", tau));
        }
        Ok(())
    }
}

/// What the SE(3) controller asks of the airframe at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Se3Command {
    /// Collective thrust along body z, `F_des · b_3`, N.
    pub thrust_n: f64,
    /// Moment, body frame, N·m.
    pub moment_body_nm: Vector3<f64>,
    /// The attitude asked for: body axes in earth coordinates.
    pub rotation_desired: Rotation3<f64>,
}

/// The SE(3) controller of one airframe.
#[derive(Debug, Clone)]
pub struct Se3Controller {
    gains: Se3Gains,
    mass_kg: f64,
    gravity_mps2: f64,
    inertia_kgm2: Matrix3<f64>,
    allocation_inv: Matrix4<f64>,
    /// The rotors' drag at hover and the body's.
    drag: Drag,
    /// The airframe's motor lag at the controller's period, when it has one and the gains
    /// compensate it.
    motors: Option<MotorCompensator>,
    /// The rotor speeds at hover trim, where the observer starts, rad/s.
    hover_speeds_radps: [f64; N_ROTORS],
    /// The rotor speeds the observer estimates, rad/s.
    speeds_radps: [f64; N_ROTORS],
    /// The integrated position error, earth frame, m·s.
    integral_m_s: Vector3<f64>,
}

/// The drag the airframe will meet, as [`Drag`] writes it: the rotors' velocity terms at
/// hover trim (`forces::rotor_affine`'s gradient over the body velocity: the mean of the
/// in-plane diagonal, and the axial one) and the body drag's coefficients (the mean of x and
/// y, and z).
fn hover_drag(airframe: &Airframe) -> Drag {
    let j = rotor_affine(
        &airframe.rotors,
        &Actuators::steady(airframe.hover_trim()),
        true,
    )
    .jacobian;
    let body = airframe
        .body_drag_coeff_n_per_mps2
        .unwrap_or_else(Vector3::zeros);
    Drag {
        rotor_in_plane_n_per_mps: -0.5 * (j[(0, 0)] + j[(1, 1)]),
        rotor_axial_n_per_mps: -j[(2, 2)],
        body_in_plane_n_per_mps2: 0.5 * (body.x + body.y),
        body_axial_n_per_mps2: body.z,
    }
}

impl Se3Controller {
    /// A controller for `airframe` with `gains`.
    pub fn new(airframe: &Airframe, gains: Se3Gains) -> Self {
        Self {
            gains,
            mass_kg: airframe.mass_kg,
            gravity_mps2: airframe.gravity_mps2,
            inertia_kgm2: airframe.inertia_body_kgm2,
            // Validated airframes have an invertible allocation matrix.
            allocation_inv: airframe
                .allocation_matrix()
                .try_inverse()
                .unwrap_or_else(Matrix4::zeros),
            drag: hover_drag(airframe),
            motors: MotorLag::new(airframe)
                .filter(|_| gains.motor_lag_compensation)
                .map(|m| MotorCompensator::new(m, gains.motor_time_constant_s, gains.period_s)),
            hover_speeds_radps: hover_speeds_radps(airframe).unwrap_or([0.0; N_ROTORS]),
            speeds_radps: hover_speeds_radps(airframe).unwrap_or([0.0; N_ROTORS]),
            integral_m_s: Vector3::zeros(),
        }
    }

    /// The gains.
    pub fn gains(&self) -> &Se3Gains {
        &self.gains
    }

    /// The thrust and moment for a vehicle at `position_earth_m` with `velocity_earth_mps`,
    /// attitude `rotation_body_to_earth` and body rates `rates_body_radps`, asked to fly
    /// `flat` (RotorPy's `update` with its `state` and `flat_output`).
    pub fn command(
        &self,
        position_earth_m: &Vector3<f64>,
        velocity_earth_mps: &Vector3<f64>,
        rotation_body_to_earth: &Rotation3<f64>,
        rates_body_radps: &Vector3<f64>,
        flat: &FlatOutput,
    ) -> Se3Command {
        self.command_with(
            position_earth_m,
            velocity_earth_mps,
            rotation_body_to_earth,
            rates_body_radps,
            flat,
            &Vector3::zeros(),
        )
    }

    /// [`Self::command`] with `integral_mps2` added to the acceleration asked for.
    fn command_with(
        &self,
        position_earth_m: &Vector3<f64>,
        velocity_earth_mps: &Vector3<f64>,
        rotation_body_to_earth: &Rotation3<f64>,
        rates_body_radps: &Vector3<f64>,
        flat: &FlatOutput,
        integral_mps2: &Vector3<f64>,
    ) -> Se3Command {
        let g = &self.gains;
        let kp = Vector3::from(g.kp_pos_per_s2);
        let kd = Vector3::from(g.kd_pos_per_s);
        let e_p = position_earth_m - flat.position_m;
        let e_v = velocity_earth_mps - flat.velocity_mps;
        let r = rotation_body_to_earth.matrix();
        let drag = if g.rotor_drag_feed_forward {
            self.drag
        } else {
            Drag::default()
        };
        // The drag at the reference velocity asked for on top (Faessler et al.): the thrust
        // axis along m (...) + k(v) v, the thrust less the axial correction along b_3.
        let in_plane = drag.in_plane_n(flat);
        let in_plane_n = in_plane[0];
        let f_des = self.mass_kg
            * (-kp.component_mul(&e_p) - kd.component_mul(&e_v)
                + integral_mps2
                + flat.acceleration_mps2
                + Vector3::new(0.0, 0.0, self.gravity_mps2))
            + in_plane_n;
        let b3 = r.column(2).into_owned();
        let thrust_n = f_des.dot(&b3) - drag.axial_correction_n(&flat.velocity_mps, &b3);
        // The attitude asked for: body z along F_des, body x toward the heading.
        let heading = flat.yaw_rad.sin_cos();
        let r_des = desired_rotation(&f_des, heading, r);
        // R_dᵀ R once: e_R = ½ (R_dᵀ R - (R_dᵀ R)ᵀ)^∨, and Rᵀ R_d is its transpose.
        let error_rotation = r_des.transpose() * r;
        let e_r = vee(&(0.5 * (error_rotation - error_rotation.transpose())));
        let w = rates_body_radps;
        let j = &self.inertia_kgm2;
        let gyro = w.cross(&(j * w));
        let moment_body_nm = match g.feed_forward {
            FeedForward::YawRate => {
                let e_w = w - Vector3::new(0.0, 0.0, flat.yaw_rate_radps);
                j * (-g.kp_att_per_s2 * e_r - g.kd_att_per_s * e_w) + gyro
            }
            FeedForward::Flatness => {
                match flat.state_with_heading(
                    self.mass_kg,
                    j,
                    self.gravity_mps2,
                    &drag,
                    &in_plane,
                    heading,
                ) {
                    Some(s) => {
                        let map = error_rotation.transpose();
                        let w_d = map * s.rates_body_radps;
                        let w_d_dot = map * s.angular_accel_body_radps2;
                        let e_w = w - w_d;
                        j * (-g.kp_att_per_s2 * e_r - g.kd_att_per_s * e_w) + gyro
                            - j * (w.cross(&w_d) - w_d_dot)
                    }
                    // A reference in free fall has no flat attitude: the heading rate alone.
                    None => {
                        let e_w = w - Vector3::new(0.0, 0.0, flat.yaw_rate_radps);
                        j * (-g.kp_att_per_s2 * e_r - g.kd_att_per_s * e_w) + gyro
                    }
                }
            }
        };
        Se3Command {
            thrust_n,
            moment_body_nm,
            rotation_desired: Rotation3::from_matrix_unchecked(r_des),
        }
    }
}

impl Controller for Se3Controller {
    fn period_s(&self) -> f64 {
        self.gains.period_s
    }

    fn reset(&mut self) {
        // The models start at hover, their rotors at the trim speeds.
        self.speeds_radps = self.hover_speeds_radps;
        self.integral_m_s = Vector3::zeros();
    }

    fn update(&mut self, _t_s: f64, measured: &Measurement, reference: &Reference) -> Throttles {
        let s = &measured.state;
        // Straight from the Euler angles (three sin_cos), no quaternion between.
        let a = &s.attitude;
        let rotation = Rotation3::from_euler_angles(a.roll_rad, a.pitch_rad, a.yaw_rad);
        let velocity_earth = rotation * s.velocity_body_mps;
        let flat = reference.flat();
        let ki = Vector3::from(self.gains.ki_pos_per_s3);
        let limit = self.gains.integral_limit_mps2;
        let integral_mps2 = (-ki.component_mul(&self.integral_m_s)).map(|a| a.clamp(-limit, limit));
        let c = self.command_with(
            &s.position_earth_m,
            &velocity_earth,
            &rotation,
            &s.rates_body_radps,
            &flat,
            &integral_mps2,
        );
        let m = c.moment_body_nm;
        let raw = self.allocation_inv * Vector4::new(m.x, m.y, m.z, c.thrust_n.max(0.0));
        // A NaN (from a NaN state) passes through clamp and is caught by the run loop.
        let asked = [raw[0], raw[1], raw[2], raw[3]].map(|d| d.clamp(0.0, 1.0));
        // Integrate while nothing saturates (conditional integration, as the LQR's).
        if ki != Vector3::zeros() && raw.iter().all(|d| (0.0..=1.0).contains(d)) {
            self.integral_m_s += (s.position_earth_m - flat.position_m) * self.gains.period_s;
            // Held where its share reaches the limit, so that it unwinds at once.
            for (x, k) in self.integral_m_s.iter_mut().zip(ki.iter()) {
                if *k > 0.0 {
                    *x = x.clamp(-limit / k, limit / k);
                }
            }
        }
        let Some(m) = &self.motors else {
            return asked;
        };
        let speeds = match (self.gains.rotor_speeds, measured.rotor_speeds_radps) {
            (SpeedSource::Telemetry, Some(w)) => w,
            _ => self.speeds_radps,
        };
        let sent = m.throttles(&speeds, &m.command_radps(&asked));
        self.speeds_radps = m.step(&self.speeds_radps, &sent);
        sent
    }
}
