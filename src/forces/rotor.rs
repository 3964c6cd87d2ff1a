//! Rotor thrust and reaction torque with the induced disturbance.
//!
//! Rotor i makes thrust `F_i = f_tδ δ_i + f_w (w + p y_i - q x_i)` along body +z at its hub
//! (the inflow is the body-z component of the hub velocity `v + ω × r_i`, eq 32, with `v`
//! relative to the air), and a reaction torque `s_i (τ_zδ δ_i + τ_zw (w + p y_i - q x_i))`
//! about body +z. Summing gives eqs 26-29 (eq 29 with the sign `s_i` the printed sum lacks)
//! and 33-36. A rotor at throttle 0 (or below) is stopped and exerts nothing: the inflow term
//! is the sensitivity of a turning rotor's thrust, not a force on a stopped one.
//!
//! A rotor with `max_speed_radps` scales thrust and torque by `(ω/ω_max)²` instead of `δ`, with
//! ω the rotor speed of the [`Actuators`]: the motor-lag state where the model has one, else the
//! steady `ω_max √δ` (so the steady thrust is the paper's `f_tδ δ`).

use super::{Actuators, AffineWrench, BodyForce, BodyWrench, ForceContext};
use crate::airframe::{Airframe, Rotor, Throttles, N_ROTORS};
use nalgebra::{RowVector6, Vector3};

/// Velocity of each hub along body z: `w + p y_i - q x_i` (eq 32), m/s.
#[inline(always)]
pub fn hub_inflow_mps(
    rotors: &[Rotor; N_ROTORS],
    velocity_body_mps: &Vector3<f64>,
    rates_body_radps: &Vector3<f64>,
) -> [f64; N_ROTORS] {
    rotors.each_ref().map(|r| {
        velocity_body_mps.z + rates_body_radps.x * r.position_body_m.y
            - rates_body_radps.y * r.position_body_m.x
    })
}

/// What one rotor exerts: thrust along body +z at its hub, and reaction torque about body +z.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RotorLoad {
    /// Thrust `f_tδ δ_i + f_w (w + p y_i - q x_i)`, N.
    pub thrust_n: f64,
    /// Reaction torque `s_i (τ_zδ δ_i + τ_zw (w + p y_i - q x_i))`, N·m.
    pub yaw_torque_nm: f64,
}

/// Rotor `i`'s thrust share (`δ`, or `(ω/ω_max)²` with a rotor speed) and inflow
/// coefficient `f_w`, N/(m/s); `None` for a stopped rotor, which exerts nothing.
#[inline(always)]
fn share_and_inflow_coeff(i: usize, r: &Rotor, actuators: &Actuators) -> Option<(f64, f64)> {
    match (r.max_speed_radps, actuators.speed_radps(i, r)) {
        // The paper's rotor: thrust linear in throttle, a constant inflow coefficient.
        // Throttle 0 is a stopped rotor: no thrust, no torque, no inflow term.
        (None, _) | (_, None) => {
            let throttle = actuators.throttles[i];
            if throttle <= 0.0 {
                return None;
            }
            Some((throttle, r.inflow_coeff_n_per_mps))
        }
        // With a rotor speed: thrust ∝ (ω/ω_max)² (at the steady ω = ω_max √δ without a
        // motor lag), and RotorPy's inflow -k_z ω when k_z is given. A stopped rotor
        // (ω = 0) exerts nothing.
        (Some(w_max), Some(w)) => {
            if w <= 0.0 {
                return None;
            }
            let ratio = w / w_max;
            let f_w = r
                .inflow_coeff_kg_per_rad
                .map_or(r.inflow_coeff_n_per_mps, |k_z| -k_z * w);
            Some((ratio * ratio, f_w))
        }
    }
}

/// Thrust and reaction torque of each rotor, with the induced inflow, at the throttles and
/// rotor speeds of `actuators`.
#[inline(always)]
pub fn rotor_loads(
    rotors: &[Rotor; N_ROTORS],
    actuators: &Actuators,
    velocity_body_mps: &Vector3<f64>,
    rates_body_radps: &Vector3<f64>,
) -> [RotorLoad; N_ROTORS] {
    let inflow = hub_inflow_mps(rotors, velocity_body_mps, rates_body_radps);
    let mut out = [RotorLoad::default(); N_ROTORS];
    for (i, r) in rotors.iter().enumerate() {
        let Some((share, f_w)) = share_and_inflow_coeff(i, r, actuators) else {
            continue;
        };
        out[i] = RotorLoad {
            thrust_n: r.thrust_per_throttle_n * share + f_w * inflow[i],
            yaw_torque_nm: r.yaw_sign
                * (r.yaw_torque_per_throttle_nm * share
                    + r.inflow_yaw_torque_coeff_nm_per_mps * inflow[i]),
        };
    }
    out
}

/// The rotor-plane terms that scale with rotor speed (RotorPy `vehicles/multirotor.py`):
/// the H-force `-k_d ω (v_x, v_y, 0)` at each hub and the flapping moment
/// `-k_flap ω (v × e_z)`, `v` the hub's air-relative velocity `v_air + ω_body × r_i`.
#[inline(always)]
fn add_rotor_plane_terms(
    rotors: &[Rotor; N_ROTORS],
    actuators: &Actuators,
    air_velocity_body_mps: &Vector3<f64>,
    rates_body_radps: &Vector3<f64>,
    w: &mut BodyWrench,
) {
    for (i, r) in rotors.iter().enumerate() {
        let Some(speed) = actuators.speed_radps(i, r) else {
            continue;
        };
        let hub = air_velocity_body_mps + rates_body_radps.cross(&r.position_body_m);
        if r.rotor_drag_coeff_kg_per_rad != 0.0 {
            let h = Vector3::new(hub.x, hub.y, 0.0) * (-r.rotor_drag_coeff_kg_per_rad * speed);
            w.add_force_at(&h, &r.position_body_m);
        }
        if r.flapping_coeff_kg_m_per_rad != 0.0 {
            // v × e_z = (v_y, -v_x, 0).
            w.torque_body_nm +=
                Vector3::new(hub.y, -hub.x, 0.0) * (-r.flapping_coeff_kg_m_per_rad * speed);
        }
    }
}

/// Adds the rotors' force and torque about the centre of mass to `w`.
#[inline(always)]
fn add_loads(rotors: &[Rotor; N_ROTORS], loads: &[RotorLoad; N_ROTORS], w: &mut BodyWrench) {
    for (r, load) in rotors.iter().zip(loads) {
        w.force_body_n.z += load.thrust_n;
        // r × (0, 0, F) = (y F, -x F, 0), plus the reaction torque about z.
        w.torque_body_nm += Vector3::new(
            r.position_body_m.y * load.thrust_n,
            -r.position_body_m.x * load.thrust_n,
            load.yaw_torque_nm,
        );
    }
}

/// Total rotor force and torque about the centre of mass (no gravity), thrust and reaction
/// torque only, at the steady rotor speeds of `throttles`.
#[inline(always)]
pub fn rotor_wrench(
    rotors: &[Rotor; N_ROTORS],
    throttles: &Throttles,
    velocity_body_mps: &Vector3<f64>,
    rates_body_radps: &Vector3<f64>,
) -> BodyWrench {
    rotor_wrench_of(
        rotors,
        &Actuators::steady(*throttles),
        velocity_body_mps,
        rates_body_radps,
    )
}

/// As [`rotor_wrench`], at the throttles and rotor speeds of `actuators`.
#[inline(always)]
pub fn rotor_wrench_of(
    rotors: &[Rotor; N_ROTORS],
    actuators: &Actuators,
    velocity_body_mps: &Vector3<f64>,
    rates_body_radps: &Vector3<f64>,
) -> BodyWrench {
    let loads = rotor_loads(rotors, actuators, velocity_body_mps, rates_body_radps);
    let mut w = BodyWrench::zero();
    add_loads(rotors, &loads, &mut w);
    w
}

/// The rotors' wrench as an affine map of `[v; ω]` with `actuators` held: thrust and reaction
/// torque with the inflow, and with `plane_terms` the H-force and flapping moment. Each is
/// linear in the hub velocities once the rotor speeds are held, and the hub velocities are
/// linear in `[v; ω]`: the same terms as [`rotor_loads`] and the plane terms, gathered by
/// coefficient. The `full` model takes it from [`RotorThrust`] (with the plane terms), the
/// `nonlinear` model directly (without: eqs 26-36 have none), so at equal states the two
/// round their rotor forces alike.
pub fn rotor_affine(
    rotors: &[Rotor; N_ROTORS],
    actuators: &Actuators,
    plane_terms: bool,
) -> AffineWrench {
    let mut out = AffineWrench::zero();
    let j = &mut out.jacobian;
    for (i, r) in rotors.iter().enumerate() {
        let (x, y, z) = (
            r.position_body_m.x,
            r.position_body_m.y,
            r.position_body_m.z,
        );
        let speed = actuators.speed_radps(i, r);
        // The same share and inflow as `rotor_loads`: a stopped rotor exerts no thrust.
        if let Some((share, f_w)) = share_and_inflow_coeff(i, r, actuators) {
            // Thrust f_tδ share + f_w inflow at the hub, along body z; the inflow
            // w + p y - q x (eq 32) has this gradient over [u v w p q r].
            let inflow = RowVector6::new(0.0, 0.0, 1.0, y, -x, 0.0);
            let thrust0 = r.thrust_per_throttle_n * share;
            out.at_rest.force_body_n.z += thrust0;
            out.at_rest.torque_body_nm += Vector3::new(
                y * thrust0,
                -x * thrust0,
                r.yaw_sign * (r.yaw_torque_per_throttle_nm * share),
            );
            let mut row = |k: usize, c: f64| {
                let next = j.row(k) + inflow * c;
                j.set_row(k, &next);
            };
            row(2, f_w);
            row(3, y * f_w);
            row(4, -x * f_w);
            row(5, r.yaw_sign * r.inflow_yaw_torque_coeff_nm_per_mps);
        }
        let c = speed.map_or(0.0, |w| -r.rotor_drag_coeff_kg_per_rad * w);
        let flap = speed.map_or(0.0, |w| -r.flapping_coeff_kg_m_per_rad * w);
        if !plane_terms || (c == 0.0 && flap == 0.0) {
            continue;
        }
        // Hub velocity v + ω × r: the gradients of its x and y components.
        let hub_x = RowVector6::new(1.0, 0.0, 0.0, 0.0, z, -y);
        let hub_y = RowVector6::new(0.0, 1.0, 0.0, -z, 0.0, x);
        // The H-force c (hub_x, hub_y, 0) at the hub, its moment r × H, and the flapping
        // moment flap (hub_y, -hub_x, 0).
        let rows = [
            hub_x * c,
            hub_y * c,
            RowVector6::zeros(),
            hub_y * (-z * c + flap),
            hub_x * (z * c - flap),
            hub_y * (x * c) - hub_x * (y * c),
        ];
        for (k, add) in rows.iter().enumerate() {
            let next = j.row(k) + add;
            j.set_row(k, &next);
        }
    }
    out
}

/// The rotors as a [`BodyForce`]: thrust and reaction torque, inflow from the air-relative
/// velocity.
#[derive(Debug, Clone)]
pub struct RotorThrust {
    rotors: [Rotor; N_ROTORS],
    /// Some rotor has an H-force or flapping term.
    plane_terms: bool,
}

impl RotorThrust {
    /// The rotors of `airframe`.
    pub fn new(airframe: &Airframe) -> Self {
        Self {
            plane_terms: airframe.rotors.iter().any(|r| {
                r.rotor_drag_coeff_kg_per_rad != 0.0 || r.flapping_coeff_kg_m_per_rad != 0.0
            }),
            rotors: airframe.rotors.clone(),
        }
    }

    /// The rotors.
    pub fn rotors(&self) -> &[Rotor; N_ROTORS] {
        &self.rotors
    }

    /// Each rotor's thrust and reaction torque in `ctx`.
    #[inline]
    pub fn loads(&self, ctx: &ForceContext<'_>) -> [RotorLoad; N_ROTORS] {
        rotor_loads(
            &self.rotors,
            ctx.actuators,
            ctx.air_velocity_body_mps,
            ctx.rates_body_radps,
        )
    }
}

impl BodyForce for RotorThrust {
    fn affine(&self, actuators: &Actuators) -> Option<AffineWrench> {
        Some(rotor_affine(&self.rotors, actuators, self.plane_terms))
    }

    #[inline]
    fn add_to(&self, ctx: &ForceContext<'_>, wrench: &mut BodyWrench) {
        add_loads(&self.rotors, &self.loads(ctx), wrench);
        if self.plane_terms {
            add_rotor_plane_terms(
                &self.rotors,
                ctx.actuators,
                ctx.air_velocity_body_mps,
                ctx.rates_body_radps,
                wrench,
            );
        }
    }
}
