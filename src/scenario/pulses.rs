//! The `[[pulse]]` tables: rectangular throttle or maneuver pulses, and their errors named by
//! scenario key.

use super::error::ScenarioError;
use crate::input::{Channel, InputError, Pulse};
use serde::Deserialize;
use std::path::Path;

/// One `[[pulse]]` table.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PulseSpec {
    /// `roll | pitch | yaw | heave` (eq 62 maneuver units) or `rotor1 .. rotor4` (throttle).
    pub channel: Channel,
    /// Start, s.
    pub start_s: f64,
    /// Length, s.
    pub duration_s: f64,
    /// Height, maneuver units or throttle.
    pub amplitude: f64,
}

impl PulseSpec {
    /// The pulse this table describes (checked with the scenario, [`Pulse::check`]).
    pub(crate) fn pulse(&self) -> Pulse {
        Pulse {
            channel: self.channel,
            start_s: self.start_s,
            duration_s: self.duration_s,
            amplitude: self.amplitude,
        }
    }
}

/// An input error of the file at `path`, named by its scenario key (`pulse[2].start_s`).
pub(crate) fn input_error(path: &Path, e: InputError) -> ScenarioError {
    match e {
        InputError::BadPulse {
            index,
            field,
            extra,
            value,
        } => ScenarioError::invalid(
            path,
            format!("pulse[{}].{field}", index + 1),
            format!("must be finite{extra}, got {value}"),
        ),
        other => ScenarioError::invalid(path, "pulse", other.to_string()),
    }
}

/// Checks every pulse.
pub(crate) fn check(path: &Path, pulses: &[Pulse]) -> Result<(), ScenarioError> {
    for (i, p) in pulses.iter().enumerate() {
        p.check(i).map_err(|e| input_error(path, e))?;
    }
    Ok(())
}
