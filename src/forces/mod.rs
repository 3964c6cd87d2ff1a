//! One force pipeline: every force and torque on the body other than gravity and contact.
//!
//! A [`BodyForce`] adds its force and torque about the centre of mass, in body axes, to a
//! [`BodyWrench`] from a [`ForceContext`]: the state, the air-relative body velocity, time and
//! the actuator state. [`Forces`] is the list of them that the `rapier` and `full` models both
//! consume (RotorPy's `compute_body_wrench`), so every contribution is cross-validated rapier
//! against full with no extra code, and the linear model's `A` and `B` (a Jacobian of `full`)
//! include it too. To add a force: implement [`BodyForce`] in its own file here, and add it in
//! [`Forces::new`] behind an option whose default leaves it out.

mod body_drag;
mod ground_effect;
mod gym;
mod rotor;

pub use body_drag::BodyDrag;
pub use ground_effect::{ground_effect_factor, GroundEffect};
pub use gym::{GymDrag, GymGroundEffect, PybulletDamping, PYBULLET_DAMPING};
pub use rotor::{hub_inflow_mps, rotor_wrench, RotorLoad, RotorThrust};
pub(crate) use rotor::{rotor_affine, rotor_wrench_of};

use crate::airframe::{Airframe, Rotor, Throttles, N_ROTORS};
use crate::wind::WindField;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
use std::sync::Arc;

/// Force and torque about the centre of mass, body axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyWrench {
    /// Force, body axes, N.
    pub force_body_n: Vector3<f64>,
    /// Torque about the centre of mass, body axes, N·m.
    pub torque_body_nm: Vector3<f64>,
}

impl BodyWrench {
    /// No force, no torque.
    pub fn zero() -> Self {
        Self {
            force_body_n: Vector3::zeros(),
            torque_body_nm: Vector3::zeros(),
        }
    }

    /// Adds a force acting at `point_body_m` (relative to the centre of mass, body axes).
    #[inline]
    pub fn add_force_at(&mut self, force_body_n: &Vector3<f64>, point_body_m: &Vector3<f64>) {
        self.force_body_n += force_body_n;
        self.torque_body_nm += point_body_m.cross(force_body_n);
    }
}

/// A wrench affine in the body's motion: `W(v, ω) = W₀ + J [v; ω]`, with `v` the velocity
/// relative to the air and `ω` the rates, both body axes. Forces that depend on nothing else
/// once the actuators are held (the rotors' thrust, inflow, H-force and flapping) reduce to one
/// such map per step, which RK4's four stages then evaluate in 36 multiplications.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AffineWrench {
    /// `W₀`: the wrench at `v = ω = 0`.
    pub at_rest: BodyWrench,
    /// `J`: rows force x y z (N), torque x y z (N·m); columns `u v w` (per m/s), `p q r`
    /// (per rad/s).
    pub jacobian: Matrix6<f64>,
}

impl AffineWrench {
    /// No force, no torque.
    pub fn zero() -> Self {
        Self {
            at_rest: BodyWrench::zero(),
            jacobian: Matrix6::zeros(),
        }
    }

    /// The wrench at air-relative velocity `v` and rates `ω`, body axes.
    #[inline(always)]
    pub fn at(
        &self,
        air_velocity_body_mps: &Vector3<f64>,
        rates_body_radps: &Vector3<f64>,
    ) -> BodyWrench {
        let z = Vector6::new(
            air_velocity_body_mps.x,
            air_velocity_body_mps.y,
            air_velocity_body_mps.z,
            rates_body_radps.x,
            rates_body_radps.y,
            rates_body_radps.z,
        );
        let dw = self.jacobian * z;
        BodyWrench {
            force_body_n: self.at_rest.force_body_n + dw.fixed_rows::<3>(0),
            torque_body_nm: self.at_rest.torque_body_nm + dw.fixed_rows::<3>(3),
        }
    }

    /// Adds `other`'s map to this one.
    fn add(&mut self, other: &AffineWrench) {
        self.at_rest.force_body_n += other.at_rest.force_body_n;
        self.at_rest.torque_body_nm += other.at_rest.torque_body_nm;
        self.jacobian += other.jacobian;
    }
}

/// The velocity relative to the air, body axes: `v - Rᵀ w` (in still air the velocity
/// itself, with no arithmetic, so the paper's models are unchanged bit for bit).
#[inline]
pub fn air_velocity_body_mps(
    velocity_body_mps: &Vector3<f64>,
    r_earth_body: &Matrix3<f64>,
    wind_earth_mps: &Vector3<f64>,
) -> Vector3<f64> {
    if *wind_earth_mps == Vector3::zeros() {
        *velocity_body_mps
    } else {
        velocity_body_mps - r_earth_body.transpose() * wind_earth_mps
    }
}

/// The actuators' state: what a force may depend on besides the body's motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuators {
    /// Throttles held over the step, 0..1, quadsim's rotor numbering.
    pub throttles: Throttles,
    /// Rotor speeds, rad/s, where the model carries them as state (motor lag); `None`: each
    /// rotor with a `max_speed_radps` turns at its steady speed `ω_max √δ`.
    pub rotor_speeds_radps: Option<[f64; N_ROTORS]>,
}

impl Actuators {
    /// Rotors at the steady speeds of `throttles` (no motor lag).
    #[inline]
    pub fn steady(throttles: Throttles) -> Self {
        Self {
            throttles,
            rotor_speeds_radps: None,
        }
    }

    /// `throttles` at `speeds` where given (a motor-lag state), else at `airframe`'s steady
    /// speeds when every rotor has a `max_speed_radps`: what a step holds over its stages.
    pub fn held(
        airframe: &Airframe,
        throttles: Throttles,
        speeds: Option<[f64; N_ROTORS]>,
    ) -> Self {
        Self {
            throttles,
            rotor_speeds_radps: speeds.or_else(|| airframe.steady_speeds_radps(&throttles)),
        }
    }

    /// Speed of rotor `i` (which is `rotor`), rad/s: `None` for the paper's throttle-only
    /// rotor (no `max_speed_radps`).
    #[inline(always)]
    pub fn speed_radps(&self, i: usize, rotor: &Rotor) -> Option<f64> {
        match self.rotor_speeds_radps {
            Some(w) if rotor.max_speed_radps.is_some() => Some(w[i]),
            _ => rotor.steady_speed_radps(self.throttles[i]),
        }
    }
}

/// What a force is computed from.
#[derive(Debug, Clone, Copy)]
pub struct ForceContext<'a> {
    /// Simulated time, s.
    pub t_s: f64,
    /// Centre of mass, earth frame, m.
    pub position_earth_m: &'a Vector3<f64>,
    /// Rotation body → earth (`R_zyx`).
    pub r_earth_body: &'a Matrix3<f64>,
    /// Velocity of the centre of mass relative to the air, body axes, m/s (no wind: the
    /// velocity itself).
    pub air_velocity_body_mps: &'a Vector3<f64>,
    /// Angular velocity, body axes, rad/s.
    pub rates_body_radps: &'a Vector3<f64>,
    /// Throttles and rotor speeds.
    pub actuators: &'a Actuators,
}

/// Something that pushes on the body: adds its force and torque about the centre of mass.
pub trait BodyForce: Send + Sync + std::fmt::Debug {
    /// Adds this contribution, body axes, to `wrench`.
    fn add_to(&self, ctx: &ForceContext<'_>, wrench: &mut BodyWrench);

    /// This contribution as an affine map of the air-relative velocity and rates, when with
    /// `actuators` held it depends on nothing else (not on position, attitude or time), so
    /// that `add_to` adds `affine(actuators).at(v, ω)` up to rounding. Default `None`: not
    /// affine (the models then call `add_to` at every stage).
    fn affine(&self, _actuators: &Actuators) -> Option<AffineWrench> {
        None
    }
}

/// Which optional forces to include.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub struct ForceOptions {
    /// Cheeseman-Bennett ground effect on every rotor with a radius (default off).
    pub ground_effect: bool,
    /// gym-pybullet-drones' drag ([`GymDrag`]), for airframes with its `<properties>`
    /// (default off).
    pub gym_drag: bool,
    /// gym-pybullet-drones' ground effect ([`GymGroundEffect`]), likewise (default off).
    pub gym_ground_effect: bool,
    /// PyBullet's default damping of the body ([`PybulletDamping`], default off).
    pub pybullet_damping: bool,
}

with_options!(ForceOptions);

/// The forces on one airframe, in the order they are added, and the wind they all see.
#[derive(Debug, Clone)]
pub struct Forces {
    /// The rotors, always first. Held by value, not behind `dyn`, so the model's derivative
    /// inlines them: they are most of its cost (`None`: a bare body).
    rotors: Option<RotorThrust>,
    /// Everything after the rotors, in order.
    list: Vec<Arc<dyn BodyForce>>,
    wind: Option<WindField>,
    /// The push of the other vehicles of a world (their downwash), body axes, held over the
    /// step; set before each step by the world, `None` for a vehicle alone.
    interaction: Option<BodyWrench>,
}

impl Forces {
    /// Rotor thrust and reaction torque with the induced inflow, then the options' extras.
    pub fn new(airframe: &Airframe, options: ForceOptions) -> Self {
        let mut list: Vec<Arc<dyn BodyForce>> = Vec::new();
        if options.ground_effect {
            list.push(Arc::new(GroundEffect::new(airframe)));
        }
        if let Some(c) = airframe.body_drag_coeff_n_per_mps2 {
            list.push(Arc::new(BodyDrag::new(c)));
        }
        if options.pybullet_damping {
            list.push(Arc::new(PybulletDamping::new(airframe)));
        }
        if let Some(g) = &airframe.gym {
            if options.gym_ground_effect {
                list.push(Arc::new(GymGroundEffect::new(airframe, g)));
            }
            if options.gym_drag {
                list.push(Arc::new(GymDrag::new(airframe, g)));
            }
        }
        Self {
            rotors: Some(RotorThrust::new(airframe)),
            list,
            wind: None,
            interaction: None,
        }
    }

    /// No force at all (a bare body).
    pub fn none() -> Self {
        Self {
            rotors: None,
            list: Vec::new(),
            wind: None,
            interaction: None,
        }
    }

    /// Sets the push of the other vehicles held over the next steps, body axes (`None`: none).
    /// Not part of [`Forces::wrench`] or [`Forces::affine`], whose maps a model keeps while
    /// the throttles hold: `rapier` and `full` add it to their sum, with [`Forces::total`].
    pub fn set_interaction(&mut self, wrench: Option<BodyWrench>) {
        self.interaction = wrench;
    }

    /// `wrench` with the other vehicles' push added, when there is one (alone: `wrench`
    /// itself, with no arithmetic, so a lone vehicle is unchanged bit for bit).
    #[inline(always)]
    pub fn total(&self, wrench: BodyWrench) -> BodyWrench {
        match &self.interaction {
            None => wrench,
            Some(i) => BodyWrench {
                force_body_n: wrench.force_body_n + i.force_body_n,
                torque_body_nm: wrench.torque_body_nm + i.torque_body_nm,
            },
        }
    }

    /// The same forces in `wind`.
    pub fn with_wind(mut self, wind: WindField) -> Self {
        self.wind = Some(wind);
        self
    }

    /// The wind at `t_s`, earth frame, m/s (zero without wind).
    #[inline]
    pub fn wind_earth_mps(&self, t_s: f64) -> Vector3<f64> {
        self.wind
            .as_ref()
            .map_or_else(Vector3::zeros, |w| w.velocity_earth_mps(t_s))
    }

    /// Adds a force of the caller's.
    pub fn push(&mut self, force: Arc<dyn BodyForce>) {
        self.list.push(force);
    }

    /// The whole list as one affine map of the air-relative velocity and rates with
    /// `actuators` held, when every force in it is affine ([`BodyForce::affine`]); `None`
    /// otherwise.
    pub fn affine(&self, actuators: &Actuators) -> Option<AffineWrench> {
        let mut sum = AffineWrench::zero();
        if let Some(r) = &self.rotors {
            sum.add(&r.affine(actuators)?);
        }
        for f in &self.list {
            sum.add(&f.affine(actuators)?);
        }
        Some(sum)
    }

    /// The sum of every contribution.
    #[inline]
    pub fn wrench(&self, ctx: &ForceContext<'_>) -> BodyWrench {
        let mut w = BodyWrench::zero();
        if let Some(r) = &self.rotors {
            r.add_to(ctx, &mut w);
        }
        for f in &self.list {
            f.add_to(ctx, &mut w);
        }
        w
    }
}
