//! Rotor forces with the induced disturbance: the one place where throttles become forces.
//!
//! Rotor i makes thrust `F_i = f_tδ δ_i + f_w (w + p y_i - q x_i)` along body +z at its hub
//! (the inflow is the body-z component of the hub velocity `v + ω × r_i`, eq 32), and a
//! reaction torque `s_i (τ_zδ δ_i + τ_zw (w + p y_i - q x_i))` about body +z. Summing gives
//! eqs 26-29 (eq 29 with the sign `s_i` the printed sum lacks) and 33-36. A rotor at throttle
//! 0 (or below) is stopped and exerts nothing: the inflow term is the sensitivity of a turning
//! rotor's thrust, not a force on a stopped one.

use crate::airframe::{Airframe, N_ROTORS};
use nalgebra::Vector3;

/// Absolute rotor throttles `δ_1..δ_4` (0 = off, 1 = full), in quadsim's rotor numbering.
pub type Throttles = [f64; N_ROTORS];

/// Force and torque about the centre of mass, body axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyWrench {
    /// Force, body axes, N.
    pub force_body_n: Vector3<f64>,
    /// Torque about the centre of mass, body axes, N·m.
    pub torque_body_nm: Vector3<f64>,
}

/// Velocity of each hub along body z: `w + p y_i - q x_i` (eq 32), m/s.
#[inline]
pub fn hub_inflow_mps(
    airframe: &Airframe,
    velocity_body_mps: &Vector3<f64>,
    rates_body_radps: &Vector3<f64>,
) -> [f64; N_ROTORS] {
    airframe.rotors.each_ref().map(|r| {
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

/// Thrust and reaction torque of each rotor, with the induced inflow.
#[inline]
pub fn rotor_loads(
    airframe: &Airframe,
    throttles: &Throttles,
    velocity_body_mps: &Vector3<f64>,
    rates_body_radps: &Vector3<f64>,
) -> [RotorLoad; N_ROTORS] {
    let inflow = hub_inflow_mps(airframe, velocity_body_mps, rates_body_radps);
    let mut out = [RotorLoad::default(); N_ROTORS];
    for (i, r) in airframe.rotors.iter().enumerate() {
        if throttles[i] <= 0.0 {
            // Throttle 0 is a stopped rotor: no thrust, no torque, no inflow term.
            continue;
        }
        out[i] = RotorLoad {
            thrust_n: r.thrust_per_throttle_n * throttles[i] + r.inflow_coeff_n_per_mps * inflow[i],
            yaw_torque_nm: r.yaw_sign
                * (r.yaw_torque_per_throttle_nm * throttles[i]
                    + r.inflow_yaw_torque_coeff_nm_per_mps * inflow[i]),
        };
    }
    out
}

/// Total rotor force and torque about the centre of mass (no gravity).
#[inline]
pub fn rotor_wrench(
    airframe: &Airframe,
    throttles: &Throttles,
    velocity_body_mps: &Vector3<f64>,
    rates_body_radps: &Vector3<f64>,
) -> BodyWrench {
    let loads = rotor_loads(airframe, throttles, velocity_body_mps, rates_body_radps);
    let mut force = 0.0;
    let mut torque = Vector3::zeros();
    for (r, load) in airframe.rotors.iter().zip(loads) {
        force += load.thrust_n;
        // r × (0, 0, F) = (y F, -x F, 0), plus the reaction torque about z.
        torque += Vector3::new(
            r.position_body_m.y * load.thrust_n,
            -r.position_body_m.x * load.thrust_n,
            load.yaw_torque_nm,
        );
    }
    BodyWrench {
        force_body_n: Vector3::new(0.0, 0.0, force),
        torque_body_nm: torque,
    }
}
