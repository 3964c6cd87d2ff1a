//! gym-pybullet-drones' own extra forces, in its own form, for its physics modes
//! (`tasks::Physics`): `BaseAviary._drag` (`Physics.PYB_DRAG`) and `BaseAviary._groundEffect`
//! (`Physics.PYB_GND`), from the airframe's `<properties>` ([`GymProperties`]).

use super::{BodyForce, BodyWrench, ForceContext};
use crate::airframe::{Airframe, GymProperties, N_ROTORS};
use nalgebra::{Matrix3, Vector3};

/// rad/s per rpm.
const RADPS_PER_RPM: f64 = 2.0 * std::f64::consts::PI / 60.0;

/// The rotor speeds of `ctx`, rad/s: the model's, or `ω_max √δ` (each rotor's
/// `max_speed_radps`; 0 without one).
fn speeds_radps(airframe_max: &[f64; N_ROTORS], ctx: &ForceContext<'_>) -> [f64; N_ROTORS] {
    ctx.actuators.rotor_speeds_radps.unwrap_or_else(|| {
        std::array::from_fn(|i| airframe_max[i] * ctx.actuators.throttles[i].max(0.0).sqrt())
    })
}

fn max_speeds(airframe: &Airframe) -> [f64; N_ROTORS] {
    std::array::from_fn(|i| airframe.rotors[i].max_speed_radps.unwrap_or(0.0))
}

/// `BaseAviary._drag`: `F_body = Rᵀ (-(Σ_i ω_i) diag(c_xy, c_xy, c_z) v_earth)` at the centre
/// of mass, ω in rad/s (`2π rpm / 60`), `v_earth` the velocity (here: relative to the air).
/// The coefficients act on the earth-frame velocity, then the force is turned into the body
/// frame, as gym-pybullet-drones writes it.
#[derive(Debug, Clone)]
pub struct GymDrag {
    coeff: Vector3<f64>,
    max_speeds_radps: [f64; N_ROTORS],
}

impl GymDrag {
    /// The drag of `airframe` with gym-pybullet-drones' `properties`.
    pub fn new(airframe: &Airframe, properties: &GymProperties) -> Self {
        Self {
            coeff: Vector3::new(
                properties.drag_coeff_xy,
                properties.drag_coeff_xy,
                properties.drag_coeff_z,
            ),
            max_speeds_radps: max_speeds(airframe),
        }
    }
}

impl BodyForce for GymDrag {
    fn add_to(&self, ctx: &ForceContext<'_>, wrench: &mut BodyWrench) {
        let sum: f64 = speeds_radps(&self.max_speeds_radps, ctx).iter().sum();
        let r: &Matrix3<f64> = ctx.r_earth_body;
        let v_earth = r * ctx.air_velocity_body_mps;
        let drag_earth = -sum * self.coeff.component_mul(&v_earth);
        wrench.force_body_n += r.transpose() * drag_earth;
    }
}

/// `BaseAviary._groundEffect`: each rotor gains `k_f rpm_i² c_gnd (R / 4h_i)²` along body +z
/// at its hub, `h_i` the hub's height, held at least at
/// `h_clip = R/4 √(15 rpm_max² k_f c_gnd / T_max) = R/4 √(15 c_gnd / 4)`; none unless
/// |roll| and |pitch| are below π/2.
#[derive(Debug, Clone)]
pub struct GymGroundEffect {
    properties: GymProperties,
    max_speeds_radps: [f64; N_ROTORS],
    hubs_body_m: [Vector3<f64>; N_ROTORS],
    h_clip_m: f64,
}

impl GymGroundEffect {
    /// The ground effect of `airframe` with gym-pybullet-drones' `properties`.
    pub fn new(airframe: &Airframe, properties: &GymProperties) -> Self {
        let p = properties;
        Self {
            properties: *p,
            max_speeds_radps: max_speeds(airframe),
            hubs_body_m: std::array::from_fn(|i| airframe.rotors[i].position_body_m),
            h_clip_m: 0.25 * p.prop_radius_m * (15.0 * p.gnd_eff_coeff / 4.0).sqrt(),
        }
    }

    /// The lowest hub height used, m.
    pub fn clip_height_m(&self) -> f64 {
        self.h_clip_m
    }
}

impl BodyForce for GymGroundEffect {
    fn add_to(&self, ctx: &ForceContext<'_>, wrench: &mut BodyWrench) {
        let r: &Matrix3<f64> = ctx.r_earth_body;
        // Z-Y-X Euler angles, as PyBullet's getEulerFromQuaternion gives them.
        let roll = r[(2, 1)].atan2(r[(2, 2)]);
        let pitch = (-r[(2, 0)]).clamp(-1.0, 1.0).asin();
        let half_pi = std::f64::consts::FRAC_PI_2;
        if !(roll.abs() < half_pi && pitch.abs() < half_pi) {
            return;
        }
        let p = &self.properties;
        let speeds = speeds_radps(&self.max_speeds_radps, ctx);
        for (hub, w) in self.hubs_body_m.iter().zip(speeds) {
            let h = (ctx.position_earth_m.z + (r.row(2) * hub)[0]).max(self.h_clip_m);
            let rpm = w / RADPS_PER_RPM;
            let k = p.prop_radius_m / (4.0 * h);
            let extra = rpm * rpm * p.kf * p.gnd_eff_coeff * k * k;
            wrench.add_force_at(&Vector3::new(0.0, 0.0, extra), hub);
        }
    }
}

/// PyBullet's default damping of a multibody's base (Bullet's `btMultiBody`, linear and
/// angular damping 0.04 each, which gym-pybullet-drones leaves in place): the force
/// `-m v (k₁ + k₂ |v|)` and the torque `-I ω (k₁ + k₂ |ω|)`, body axes, `k₁ = k₂ = 0.04`.
#[derive(Debug, Clone)]
pub struct PybulletDamping {
    mass_kg: f64,
    inertia_kgm2: Vector3<f64>,
    k: f64,
}

/// PyBullet's default linear and angular damping.
pub const PYBULLET_DAMPING: f64 = 0.04;

impl PybulletDamping {
    /// The damping of `airframe`'s body.
    pub fn new(airframe: &Airframe) -> Self {
        Self {
            mass_kg: airframe.mass_kg,
            inertia_kgm2: airframe.inertia_diagonal_kgm2(),
            k: PYBULLET_DAMPING,
        }
    }
}

impl BodyForce for PybulletDamping {
    fn add_to(&self, ctx: &ForceContext<'_>, wrench: &mut BodyWrench) {
        let v = ctx.air_velocity_body_mps;
        let w = ctx.rates_body_radps;
        wrench.force_body_n -= v * (self.mass_kg * (self.k + self.k * v.norm()));
        wrench.torque_body_nm -= self.inertia_kgm2.component_mul(w) * (self.k + self.k * w.norm());
    }
}
