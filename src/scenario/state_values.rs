//! Values by state name and by integrator axis, for the LQR's weights: the `q`,
//! `max_deviation` and `integral_weights` tables of `[controller.lqr]`, and the command line's
//! and Python's `name=value` pairs that go through the same parser.

use crate::control::{BODY_STATE_NAMES, INTEGRAL_AXES};
use serde::Deserialize;

/// Weights of the 12 states by name (unset: the default weight).
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StateValues {
    /// The value of x, the earth-frame position (as a maximum: m).
    pub x: Option<f64>,
    /// The value of y, the earth-frame position (as a maximum: m).
    pub y: Option<f64>,
    /// The value of z, the earth-frame height (as a maximum: m).
    pub z: Option<f64>,
    /// The value of roll φ (as a maximum: rad).
    pub roll: Option<f64>,
    /// The value of pitch θ (as a maximum: rad).
    pub pitch: Option<f64>,
    /// The value of yaw ψ (as a maximum: rad).
    pub yaw: Option<f64>,
    /// The value of u, body-frame velocity (as a maximum: m/s).
    pub u: Option<f64>,
    /// The value of v, body-frame velocity (as a maximum: m/s).
    pub v: Option<f64>,
    /// The value of w, body-frame velocity (as a maximum: m/s).
    pub w: Option<f64>,
    /// The value of p, body-frame roll rate (as a maximum: rad/s).
    pub p: Option<f64>,
    /// The value of q, body-frame pitch rate (as a maximum: rad/s).
    pub q: Option<f64>,
    /// The value of r, body-frame yaw rate (as a maximum: rad/s).
    pub r: Option<f64>,
}

impl StateValues {
    /// Sets the value of the state named `name` (one of [`BODY_STATE_NAMES`]), or says that no
    /// state has that name: for the command line's and Python's `name=value` pairs, which
    /// then go through [`LqrSpec::options`](crate::scenario::LqrSpec::options) like the file's.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), String> {
        let slot = match name {
            "x" => &mut self.x,
            "y" => &mut self.y,
            "z" => &mut self.z,
            "roll" => &mut self.roll,
            "pitch" => &mut self.pitch,
            "yaw" => &mut self.yaw,
            "u" => &mut self.u,
            "v" => &mut self.v,
            "w" => &mut self.w,
            "p" => &mut self.p,
            "q" => &mut self.q,
            "r" => &mut self.r,
            _ => {
                return Err(format!(
                    "unknown state '{name}'; states: {}",
                    BODY_STATE_NAMES.join(", ")
                ))
            }
        };
        *slot = Some(value);
        Ok(())
    }

    pub(super) fn fill(&self, defaults: [f64; 12]) -> [f64; 12] {
        let given = [
            self.x, self.y, self.z, self.roll, self.pitch, self.yaw, self.u, self.v, self.w,
            self.p, self.q, self.r,
        ];
        let mut out = defaults;
        for (o, g) in out.iter_mut().zip(given) {
            if let Some(v) = g {
                *o = v;
            }
        }
        out
    }
}

/// Weights of the integrated errors by axis (unset: [`crate::control::DEFAULT_INTEGRAL_WEIGHT`]).
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct IntegralValues {
    /// The weight of the integrated x position error.
    pub x: Option<f64>,
    /// The weight of the integrated y position error.
    pub y: Option<f64>,
    /// The weight of the integrated height error.
    pub z: Option<f64>,
    /// The weight of the integrated yaw error.
    pub yaw: Option<f64>,
}

/// Maximum deviations by state for Bryson's rule, in the state's units (m, rad, m/s, rad/s).
pub type StateMaxima = StateValues;

impl IntegralValues {
    /// Sets the weight of the integrator on `axis` (one of `x y z yaw`), or says that there
    /// is none.
    pub fn set(&mut self, axis: &str, value: f64) -> Result<(), String> {
        let slot = match axis {
            "x" => &mut self.x,
            "y" => &mut self.y,
            "z" => &mut self.z,
            "yaw" => &mut self.yaw,
            _ => {
                return Err(format!(
                    "unknown axis '{axis}'; axes: {}",
                    INTEGRAL_AXES.join(", ")
                ))
            }
        };
        *slot = Some(value);
        Ok(())
    }
}
