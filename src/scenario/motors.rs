//! The `[motors]` table: motor settings that replace the airframe's on every rotor.

use crate::airframe::Airframe;
use serde::Deserialize;

/// The `[motors]` table: replaces these `<quadsim_rotor>` values on all four rotors.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct MotorsSpec {
    /// Rotor speed at full throttle ω_max, rad/s (default: the airframe's).
    pub max_speed_radps: Option<f64>,
    /// Spin-up time constant τ of `ω̇ = (ω_cmd - ω)/τ`, s; 0: no lag (default: the airframe's).
    pub time_constant_s: Option<f64>,
    /// Spin-down time constant, s (default: `time_constant_s` when that is given, else the
    /// airframe's).
    pub time_constant_down_s: Option<f64>,
}

impl MotorsSpec {
    /// Each given value, checked (finite, ω_max > 0, τ >= 0), with its key.
    pub(crate) fn check(&self) -> Result<(), (String, String)> {
        if let Some(w) = self.max_speed_radps {
            if !(w.is_finite() && w > 0.0) {
                return Err((
                    "motors.max_speed_radps".into(),
                    format!("must be a finite number > 0 rad/s, got {w}"),
                ));
            }
        }
        for (key, v) in [
            ("motors.time_constant_s", self.time_constant_s),
            ("motors.time_constant_down_s", self.time_constant_down_s),
        ] {
            if let Some(v) = v {
                if !(v.is_finite() && v >= 0.0) {
                    return Err((
                        key.into(),
                        format!("must be a finite number >= 0 s, got {v}"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// `airframe` with these values on every rotor.
    pub fn apply(&self, airframe: &mut Airframe) {
        for r in &mut airframe.rotors {
            if let Some(w) = self.max_speed_radps {
                r.max_speed_radps = Some(w);
            }
            if let Some(t) = self.time_constant_s {
                r.motor_time_constant_s = t;
                r.motor_time_constant_down_s = t;
            }
            if let Some(t) = self.time_constant_down_s {
                r.motor_time_constant_down_s = t;
            }
        }
    }
}
