//! The LQR controller: `u = δ_0 - K z` on the design's state `z`, which it assembles from the
//! measured body state, its own estimate of the rotor speeds, its integrators and the command
//! in flight.

use super::design::{LqrDesign, SpeedSource, INTEGRAL_STATES};
use crate::airframe::{Throttles, N_ROTORS};
use crate::control::{Controller, Measurement, Reference};
use crate::frames::{idx, wrap_pi};
use nalgebra::DVector;

/// The LQR controller.
///
/// - Body states: `x - x_ref` on the measured state, the heading error wrapped to (-π, π]; a
///   moving reference enters with its velocity and the tilt its acceleration needs.
/// - Rotor speeds (16-state designs): an observer that runs the airframe's motor model
///   (`ω_cmd = ω_max √δ`, the lag exact over each period) on the throttles the controller
///   sends; a flight controller knows its commands, not its rotor speeds. Or, with
///   [`SpeedSource::Telemetry`], the measured speeds.
/// - Integrators (`ξ⁺ = ξ + T e` on the chosen axes), frozen while a throttle saturates
///   (anti-windup by conditional integration).
/// - The computation delay, when the design has it: the throttles computed at `t_k` are sent
///   at `t_k + T`, and the command in flight is part of the state.
///
/// Each throttle is saturated to [0, 1].
#[derive(Debug, Clone)]
pub struct LqrController {
    design: LqrDesign,
    /// The estimated rotor speeds, rad/s.
    speeds_radps: [f64; N_ROTORS],
    /// The integrated errors, in [`super::INTEGRAL_AXES`] order.
    integral: [f64; 4],
    /// The command computed last period, sent this one (computation delay).
    in_flight: Throttles,
    /// The design's state, reused.
    z: DVector<f64>,
    /// `K z`, reused (no allocation per update).
    du: DVector<f64>,
}

impl LqrController {
    /// A controller from a design (whose motor model the rotor-speed observer runs).
    pub fn new(design: LqrDesign) -> Self {
        let n = design.layout.len();
        let mut c = Self {
            speeds_radps: [0.0; N_ROTORS],
            in_flight: [0.0; N_ROTORS],
            integral: [0.0; 4],
            design,
            z: DVector::zeros(n),
            du: DVector::zeros(N_ROTORS),
        };
        c.reset();
        c
    }

    /// Its design.
    pub fn design(&self) -> &LqrDesign {
        &self.design
    }

    /// The integrated errors of `x y z yaw` ([`super::INTEGRAL_AXES`]), m·s and rad·s (0 on
    /// the axes without an integrator).
    pub fn integrals(&self) -> [f64; 4] {
        self.integral
    }
}

impl Controller for LqrController {
    fn period_s(&self) -> f64 {
        self.design.period_s
    }

    fn reset(&mut self) {
        // The models start at hover, their rotors at the trim speeds.
        self.speeds_radps = self.design.trim_speeds_radps.unwrap_or([0.0; N_ROTORS]);
        self.integral = [0.0; 4];
        self.in_flight = self.design.trim;
    }

    fn update(&mut self, _t_s: f64, measured: &Measurement, reference: &Reference) -> Throttles {
        let layout = self.design.layout;
        let mut dx = measured.state.to_vector();
        dx[idx::X] -= reference.position_earth_m.x;
        dx[idx::Y] -= reference.position_earth_m.y;
        dx[idx::Z] -= reference.position_earth_m.z;
        dx[idx::YAW] = wrap_pi(dx[idx::YAW] - reference.yaw_rad);
        // A moving reference: its velocity in the heading frame (body axes, level), and the
        // tilt that its acceleration needs at hover (u̇ = gθ, v̇ = -gφ), as the state to hold.
        let (sy, cy) = reference.yaw_rad.sin_cos();
        let heading = |v: &nalgebra::Vector3<f64>| (cy * v.x + sy * v.y, -sy * v.x + cy * v.y);
        let (u_ref, v_ref) = heading(&reference.velocity_earth_mps);
        let (a_forward, a_left) = heading(&reference.acceleration_earth_mps2);
        let g = self.design.gravity_mps2;
        dx[idx::U] -= u_ref;
        dx[idx::V] -= v_ref;
        dx[idx::W] -= reference.velocity_earth_mps.z;
        dx[idx::PITCH] -= a_forward / g;
        dx[idx::ROLL] -= -a_left / g;
        let t = self.design.trim;
        let z = &mut self.z;
        z.rows_mut(0, 12).copy_from(&dx);
        if layout.speeds {
            let w0 = self.design.trim_speeds_radps.unwrap_or([0.0; N_ROTORS]);
            let speeds = match (
                self.design.options.rotor_speeds,
                measured.rotor_speeds_radps,
            ) {
                (SpeedSource::Telemetry, Some(w)) => w,
                _ => self.speeds_radps,
            };
            for i in 0..N_ROTORS {
                z[12 + i] = speeds[i] - w0[i];
            }
        }
        let mut row = layout.integral_start();
        for (on, xi) in layout.integral.iter().zip(&self.integral) {
            if *on {
                z[row] = *xi;
                row += 1;
            }
        }
        if layout.delay {
            let d = layout.delay_start();
            for i in 0..N_ROTORS {
                z[d + i] = self.in_flight[i] - t[i];
            }
        }
        self.design.k.mul_to(&*z, &mut self.du);
        let du = &self.du;
        let raw = [0, 1, 2, 3].map(|j| t[j] - du[j]);
        // A NaN (from a NaN state) passes through clamp and is caught by the run loop.
        let command = raw.map(|d| d.clamp(0.0, 1.0));
        if raw.iter().all(|d| (0.0..=1.0).contains(d)) {
            let period = self.design.period_s;
            for ((on, xi), state) in layout
                .integral
                .iter()
                .zip(&mut self.integral)
                .zip(INTEGRAL_STATES)
            {
                if *on {
                    *xi += period * dx[state];
                }
            }
        }
        let sent = if layout.delay {
            std::mem::replace(&mut self.in_flight, command)
        } else {
            command
        };
        if let Some(m) = &self.design.motors {
            self.speeds_radps = m.step_exact(&self.speeds_radps, &sent, self.design.period_s);
        }
        sent
    }
}
