//! The exact rigid-body model (paper eqs 2-36, corrected), quaternion attitude.
//!
//! `ṗ_earth = R v_body`, `q̇ = ½ q ⊗ ω`, `m (v̇ + ω × v) = F_B` (eq 11 corrected),
//! `I ω̇ + ω × I ω = M_B` (eq 12 corrected), with the full inertia tensor, gravity
//! `-m g` along earth z, and every other force from the [`Forces`] list (per-rotor thrust with
//! the induced inflow first), the same list the rapier model applies.

use super::{Analytic, ModelKind, StepInput};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::forces::{
    air_velocity_body_mps, Actuators, BodyWrench, ForceContext, ForceOptions, Forces,
};
use crate::frames::{EulerZyx, State, StateVector};
use crate::integrate::OdeSystem;
use nalgebra::{Matrix3, Quaternion, SVector, UnitQuaternion, Vector3};

/// `[x y z | q_w q_i q_j q_k | u v w | p q r]`.
pub type FullVector = SVector<f64, 13>;

/// The exact model.
#[derive(Debug, Clone)]
pub struct FullModel {
    airframe: Airframe,
    forces: Forces,
    inertia_inv: Matrix3<f64>,
    /// The principal moments and their inverses, kg·m² and 1/(kg·m²), when the tensor is
    /// diagonal in body axes.
    principal: Option<(Vector3<f64>, Vector3<f64>)>,
}

/// Accelerations of the exact equations, body axes.
#[derive(Debug, Clone, Copy)]
pub struct BodyAccelerations {
    /// `[u̇ v̇ ẇ]`, m/s².
    pub velocity_dot_body: Vector3<f64>,
    /// `[ṗ q̇ ṙ]`, rad/s².
    pub rates_dot_body: Vector3<f64>,
}

impl FullModel {
    /// The model of `airframe` in open air: rotor forces only.
    pub fn new(airframe: &Airframe) -> Self {
        Self::with_forces(airframe, Forces::new(airframe, ForceOptions::default()))
    }

    /// The model of `airframe` under `forces` (plus gravity).
    pub fn with_forces(airframe: &Airframe, forces: Forces) -> Self {
        let inertia = airframe.inertia_body_kgm2;
        // Validated airframes have a positive-definite tensor, so this inverse exists.
        let inertia_inv = inertia.try_inverse().unwrap_or_else(Matrix3::zeros);
        Self {
            airframe: airframe.clone(),
            forces,
            inertia_inv,
            principal: (inertia == Matrix3::from_diagonal(&inertia.diagonal()))
                .then(|| (inertia.diagonal(), inertia_inv.diagonal())),
        }
    }

    /// Newton-Euler in body axes (eqs 11-25 corrected) at time `t_s`, given the centre of
    /// mass and the rotation body → earth.
    #[inline]
    pub fn accelerations(
        &self,
        t_s: f64,
        position_earth_m: &Vector3<f64>,
        r_earth_body: &Matrix3<f64>,
        velocity_body_mps: &Vector3<f64>,
        rates_body_radps: &Vector3<f64>,
        input: &StepInput,
    ) -> BodyAccelerations {
        let af = &self.airframe;
        let air = air_velocity_body_mps(velocity_body_mps, r_earth_body, &input.wind_earth_mps);
        let wrench = self.forces.total(match &input.affine_wrench {
            Some(affine) => affine.at(&air, rates_body_radps),
            None => self.forces.wrench(&ForceContext {
                t_s,
                position_earth_m,
                r_earth_body,
                air_velocity_body_mps: &air,
                rates_body_radps,
                actuators: &Actuators {
                    throttles: input.throttles,
                    rotor_speeds_radps: input.rotor_speeds_radps,
                },
            }),
        });
        // Gravity in body axes: R^T (0, 0, -g) = (g sθ, -g cθ sφ, -g cθ cφ) (eqs 20-22).
        let g_body = r_earth_body.row(2).transpose() * -af.gravity_mps2;
        let w = rates_body_radps;
        BodyAccelerations {
            velocity_dot_body: wrench.force_body_n / af.mass_kg + g_body
                - w.cross(velocity_body_mps),
            rates_dot_body: match &self.principal {
                // A diagonal tensor (every airframe shipped): three products, not nine.
                Some((i, i_inv)) => {
                    i_inv.component_mul(&(wrench.torque_body_nm - w.cross(&i.component_mul(w))))
                }
                None => {
                    self.inertia_inv
                        * (wrench.torque_body_nm - w.cross(&(af.inertia_body_kgm2 * w)))
                }
            },
        }
    }

    /// The exact equations in Euler-angle form (eqs 5-10 with 14-36), on the flat
    /// `x y z φ θ ψ u v w p q r` vector: what the linear model's `A` and `B` linearise.
    pub fn derivative_euler(
        &self,
        t_s: f64,
        x: &StateVector,
        throttles: &Throttles,
    ) -> StateVector {
        self.derivative_euler_with(t_s, x, &Actuators::steady(*throttles))
    }

    /// As [`FullModel::derivative_euler`], at the throttles and rotor speeds of `actuators`.
    pub fn derivative_euler_with(
        &self,
        t_s: f64,
        x: &StateVector,
        actuators: &Actuators,
    ) -> StateVector {
        let input = StepInput {
            rotor_speeds_radps: actuators.rotor_speeds_radps,
            ..StepInput::new(actuators.throttles, self.forces.wind_earth_mps(t_s))
        };
        let s = State::from_vector(x);
        let r = s.attitude.r_earth_body();
        let acc = self.accelerations(
            t_s,
            &s.position_earth_m,
            &r,
            &s.velocity_body_mps,
            &s.rates_body_radps,
            &input,
        );
        let pos_dot = r * s.velocity_body_mps;
        let euler_dot = s.attitude.rate_matrix() * s.rates_body_radps;
        let mut d = StateVector::zeros();
        d.fixed_rows_mut::<3>(0).copy_from(&pos_dot);
        d.fixed_rows_mut::<3>(3).copy_from(&euler_dot);
        d.fixed_rows_mut::<3>(6).copy_from(&acc.velocity_dot_body);
        d.fixed_rows_mut::<3>(9).copy_from(&acc.rates_dot_body);
        d
    }
}

fn quat_of(x: &FullVector) -> Quaternion<f64> {
    Quaternion::new(x[3], x[4], x[5], x[6])
}

impl OdeSystem for FullModel {
    type Vector = FullVector;
    type Input = StepInput;

    #[inline(always)]
    fn derivative(&self, t_s: f64, x: &FullVector, input: &StepInput) -> FullVector {
        let q = quat_of(x);
        // Between RK4 stages q is slightly off unit length; normalising here keeps R a rotation.
        let q_earth_body = UnitQuaternion::new_normalize(q);
        let r = *q_earth_body.to_rotation_matrix().matrix();
        let p = x.fixed_rows::<3>(0).into_owned();
        let v = x.fixed_rows::<3>(7).into_owned();
        let w = x.fixed_rows::<3>(10).into_owned();
        let acc = self.accelerations(t_s, &p, &r, &v, &w, input);
        let q_dot = q * Quaternion::from_imag(w) * 0.5;
        let pos_dot = r * v;
        let mut d = FullVector::zeros();
        d.fixed_rows_mut::<3>(0).copy_from(&pos_dot);
        d[3] = q_dot.w;
        d[4] = q_dot.i;
        d[5] = q_dot.j;
        d[6] = q_dot.k;
        d.fixed_rows_mut::<3>(7).copy_from(&acc.velocity_dot_body);
        d.fixed_rows_mut::<3>(10).copy_from(&acc.rates_dot_body);
        d
    }

    fn project(&self, x: &mut FullVector) {
        let n = quat_of(x).norm();
        for i in 3..7 {
            x[i] /= n;
        }
    }
}

impl Analytic for FullModel {
    fn kind(&self) -> ModelKind {
        ModelKind::Full
    }

    #[inline]
    /// The steady rotor speeds, and the force list as one affine map when it is affine (no
    /// ground effect, no body drag): the rotors' terms then cost RK4's stages 36
    /// multiplications each instead of a pass over the rotors.
    fn held(&self, input: StepInput) -> StepInput {
        let actuators = Actuators::held(&self.airframe, input.throttles, input.rotor_speeds_radps);
        StepInput {
            rotor_speeds_radps: actuators.rotor_speeds_radps,
            affine_wrench: self.forces.affine(&actuators),
            ..input
        }
    }

    fn wind_earth_mps(&self, t_s: f64) -> Vector3<f64> {
        self.forces.wind_earth_mps(t_s)
    }

    fn set_interaction(&mut self, wrench: Option<BodyWrench>) {
        self.forces.set_interaction(wrench);
    }

    fn vector_of(&self, s: &State) -> FullVector {
        let q = s.attitude.q_earth_body();
        let mut x = FullVector::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&s.position_earth_m);
        x[3] = q.w;
        x[4] = q.i;
        x[5] = q.j;
        x[6] = q.k;
        x.fixed_rows_mut::<3>(7).copy_from(&s.velocity_body_mps);
        x.fixed_rows_mut::<3>(10).copy_from(&s.rates_body_radps);
        x
    }

    fn specific_force_body_mps2(
        &self,
        t_s: f64,
        x: &FullVector,
        input: &StepInput,
    ) -> Vector3<f64> {
        let r = *UnitQuaternion::new_normalize(quat_of(x))
            .to_rotation_matrix()
            .matrix();
        let p = x.fixed_rows::<3>(0).into_owned();
        let v = x.fixed_rows::<3>(7).into_owned();
        let w = x.fixed_rows::<3>(10).into_owned();
        let air = air_velocity_body_mps(&v, &r, &input.wind_earth_mps);
        let wrench = self.forces.total(self.forces.wrench(&ForceContext {
            t_s,
            position_earth_m: &p,
            r_earth_body: &r,
            air_velocity_body_mps: &air,
            rates_body_radps: &w,
            actuators: &Actuators {
                throttles: input.throttles,
                rotor_speeds_radps: input.rotor_speeds_radps,
            },
        }));
        wrench.force_body_n / self.airframe.mass_kg
    }

    fn rotor_speeds_radps(
        &self,
        _x: &FullVector,
        throttles: &Throttles,
    ) -> Option<[f64; N_ROTORS]> {
        self.airframe.steady_speeds_radps(throttles)
    }

    fn to_state(&self, x: &FullVector) -> State {
        State {
            position_earth_m: x.fixed_rows::<3>(0).into_owned(),
            attitude: EulerZyx::from_q_earth_body(&UnitQuaternion::new_normalize(quat_of(x))),
            velocity_body_mps: x.fixed_rows::<3>(7).into_owned(),
            rates_body_radps: x.fixed_rows::<3>(10).into_owned(),
        }
    }
}
