//! Open-loop inputs: rectangular pulses on top of hover trim.
//!
//! A pulse is given on a maneuver channel of eq 62 (`roll`, `pitch`, `yaw`, `heave`, in the
//! units of `[δ_r δ_p δ_y δ_H] = M δ`) or on one rotor's throttle. Time is counted in whole
//! steps: a pulse starting at `start_s` and lasting `duration_s` at step `dt` is on for the
//! steps `k` with `round(start_s/dt) <= k < round(start_s/dt) + round(duration_s/dt)`, so that
//! floating-point time never adds or drops a step.

use crate::airframe::{Airframe, Throttles, N_ROTORS};
use nalgebra::Vector4;
use serde::Deserialize;

/// Where a pulse acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Channel {
    /// Roll maneuver `δ_r` (eq 62).
    Roll,
    /// Pitch maneuver `δ_p`.
    Pitch,
    /// Yaw maneuver `δ_y`.
    Yaw,
    /// Heave maneuver `δ_H`.
    Heave,
    /// Throttle of rotor 1.
    Rotor1,
    /// Throttle of rotor 2.
    Rotor2,
    /// Throttle of rotor 3.
    Rotor3,
    /// Throttle of rotor 4.
    Rotor4,
}

impl Channel {
    /// All channels, with the names scenario files use.
    pub const ALL: [(Channel, &'static str); 8] = [
        (Channel::Roll, "roll"),
        (Channel::Pitch, "pitch"),
        (Channel::Yaw, "yaw"),
        (Channel::Heave, "heave"),
        (Channel::Rotor1, "rotor1"),
        (Channel::Rotor2, "rotor2"),
        (Channel::Rotor3, "rotor3"),
        (Channel::Rotor4, "rotor4"),
    ];

    /// Throttle change per unit amplitude on this channel.
    pub fn throttle_direction(&self, airframe: &Airframe) -> Result<Throttles, InputError> {
        let maneuver = |k: usize| -> Result<Throttles, InputError> {
            let inv = airframe
                .maneuver_matrix()
                .try_inverse()
                .ok_or(InputError::SingularManeuverMatrix)?;
            let col = inv * Vector4::from_fn(|i, _| if i == k { 1.0 } else { 0.0 });
            Ok([col[0], col[1], col[2], col[3]])
        };
        let rotor = |k: usize| {
            let mut t = [0.0; N_ROTORS];
            t[k] = 1.0;
            Ok(t)
        };
        match self {
            Channel::Roll => maneuver(0),
            Channel::Pitch => maneuver(1),
            Channel::Yaw => maneuver(2),
            Channel::Heave => maneuver(3),
            Channel::Rotor1 => rotor(0),
            Channel::Rotor2 => rotor(1),
            Channel::Rotor3 => rotor(2),
            Channel::Rotor4 => rotor(3),
        }
    }
}

/// A rectangular pulse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pulse {
    /// Where it acts.
    pub channel: Channel,
    /// Start time, s (>= 0).
    pub start_s: f64,
    /// Length, s (>= 0).
    pub duration_s: f64,
    /// Height: maneuver units for roll/pitch/yaw/heave, throttle for a rotor.
    pub amplitude: f64,
}

impl Pulse {
    /// Checks the numbers of the pulse at position `index` of its list: start and length
    /// finite and >= 0, amplitude finite.
    pub fn check(&self, index: usize) -> Result<(), InputError> {
        for (field, value, nonneg) in [
            ("start_s", self.start_s, true),
            ("duration_s", self.duration_s, true),
            ("amplitude", self.amplitude, false),
        ] {
            if !value.is_finite() || (nonneg && value < 0.0) {
                return Err(InputError::BadPulse {
                    index,
                    field,
                    extra: if nonneg { " and >= 0" } else { "" },
                    value,
                });
            }
        }
        Ok(())
    }
}

/// Why an input was refused.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum InputError {
    /// The step is not a finite number > 0 s.
    #[error("dt must be a finite number > 0 s, got {0}")]
    BadStep(f64),
    /// A pulse has a field out of range.
    #[error("pulse {}: {field} must be finite{extra}, got {value}", .index + 1)]
    BadPulse {
        /// Its index, from 0.
        index: usize,
        /// The field at fault.
        field: &'static str,
        /// What else the field must be.
        extra: &'static str,
        /// The value given.
        value: f64,
    },
    /// The base throttles are not finite.
    #[error("base throttles must be finite, got {0:?}")]
    BadBase(Throttles),
    /// The airframe's maneuver matrix cannot be inverted.
    #[error("the maneuver matrix of this airframe is singular")]
    SingularManeuverMatrix,
}

#[derive(Debug, Clone)]
struct ActivePulse {
    first_step: u64,
    end_step: u64,
    delta: Throttles,
}

/// Throttles for every step: trim plus the pulses that are on.
#[derive(Debug, Clone)]
pub struct InputSchedule {
    trim: Throttles,
    pulses: Vec<ActivePulse>,
}

/// `round(t / dt)` as a step count, for `t >= 0`.
pub(crate) fn steps_for(t_s: f64, dt_s: f64) -> u64 {
    (t_s / dt_s).round() as u64
}

impl InputSchedule {
    /// Schedule for `pulses` on top of the airframe's hover trim, at step `dt_s`.
    pub fn new(airframe: &Airframe, pulses: &[Pulse], dt_s: f64) -> Result<Self, InputError> {
        Self::with_base(airframe, airframe.hover_trim(), pulses, dt_s)
    }

    /// Schedule for `pulses` on top of fixed `base` throttles (for example all zero: motors off).
    pub fn with_base(
        airframe: &Airframe,
        base: Throttles,
        pulses: &[Pulse],
        dt_s: f64,
    ) -> Result<Self, InputError> {
        if base.iter().any(|b| !b.is_finite()) {
            return Err(InputError::BadBase(base));
        }
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(InputError::BadStep(dt_s));
        }
        let mut active = Vec::new();
        for (index, p) in pulses.iter().enumerate() {
            p.check(index)?;
            let dir = p.channel.throttle_direction(airframe)?;
            let first_step = steps_for(p.start_s, dt_s);
            active.push(ActivePulse {
                first_step,
                end_step: first_step + steps_for(p.duration_s, dt_s),
                delta: dir.map(|d| d * p.amplitude),
            });
        }
        Ok(Self {
            trim: base,
            pulses: active,
        })
    }

    /// The pulses alone at step `k`, without the base throttles: the disturbance added to a
    /// controller's output in closed loop.
    #[inline]
    pub fn pulses_at(&self, k: u64) -> Throttles {
        let mut t = [0.0; N_ROTORS];
        for p in &self.pulses {
            if (p.first_step..p.end_step).contains(&k) {
                for (ti, di) in t.iter_mut().zip(p.delta) {
                    *ti += di;
                }
            }
        }
        t
    }

    /// The base throttles: hover trim `δ_0` unless given.
    pub fn trim(&self) -> Throttles {
        self.trim
    }

    /// Throttles held over step `k` (from `k dt` to `(k+1) dt`).
    #[inline]
    pub fn throttles_at(&self, k: u64) -> Throttles {
        let mut t = self.pulses_at(k);
        for (ti, b) in t.iter_mut().zip(self.trim) {
            *ti += b;
        }
        t
    }
}
