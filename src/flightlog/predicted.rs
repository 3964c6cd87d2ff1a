//! What a prediction compares (the states, each with its log column and units) and who
//! predicts (a model, or holding the start state).

use crate::frames::State;
use crate::models::ModelKind;
use std::fmt;
use std::str::FromStr;

/// A state a prediction compares with the log.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PredictedState {
    /// Position, earth x, m.
    X,
    /// Position, earth y, m.
    Y,
    /// Position, earth z (up), m.
    Z,
    /// Velocity, earth x, m/s.
    Vx,
    /// Velocity, earth y, m/s.
    Vy,
    /// Velocity, earth z, m/s.
    Vz,
    /// Z-Y-X roll, rad.
    Roll,
    /// Z-Y-X pitch, rad.
    Pitch,
    /// Z-Y-X yaw, rad.
    Yaw,
    /// The geodesic angle between the predicted and the measured attitude, rad: the one
    /// measure of attitude error that no choice of Euler angles distorts (its measured value
    /// is 0).
    Attitude,
    /// Body rate about x, rad/s.
    P,
    /// Body rate about y, rad/s.
    Q,
    /// Body rate about z, rad/s.
    R,
}

const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

impl PredictedState {
    /// Every state, in the reports' order.
    pub const ALL: [PredictedState; 13] = [
        Self::X,
        Self::Y,
        Self::Z,
        Self::Vx,
        Self::Vy,
        Self::Vz,
        Self::Roll,
        Self::Pitch,
        Self::Yaw,
        Self::Attitude,
        Self::P,
        Self::Q,
        Self::R,
    ];

    /// Its name: the log's column (`attitude` has none: it comes from the attitude's columns).
    pub fn name(self) -> &'static str {
        match self {
            Self::X => "x",
            Self::Y => "y",
            Self::Z => "z",
            Self::Vx => "vx",
            Self::Vy => "vy",
            Self::Vz => "vz",
            Self::Roll => "roll",
            Self::Pitch => "pitch",
            Self::Yaw => "yaw",
            Self::Attitude => "attitude",
            Self::P => "p",
            Self::Q => "q",
            Self::R => "r",
        }
    }

    /// Its place in [`PredictedState::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// Its SI unit, as the CSV tables give it.
    pub fn si_unit(self) -> &'static str {
        match self {
            Self::X | Self::Y | Self::Z => "m",
            Self::Vx | Self::Vy | Self::Vz => "m/s",
            Self::Roll | Self::Pitch | Self::Yaw | Self::Attitude => "rad",
            Self::P | Self::Q | Self::R => "rad/s",
        }
    }

    /// The unit the reports and figures give it in, and the factor from SI to that unit.
    pub fn report_unit(self) -> (&'static str, f64) {
        match self.si_unit() {
            "rad" => ("deg", DEG_PER_RAD),
            "rad/s" => ("deg/s", DEG_PER_RAD),
            si => (si, 1.0),
        }
    }

    /// An Euler angle, whose errors wrap at ±π.
    pub fn is_euler_angle(self) -> bool {
        matches!(self, Self::Roll | Self::Pitch | Self::Yaw)
    }

    /// Its value in `s` (velocities in the earth frame); `None` for `attitude`, an angle from
    /// the measured attitude, which a state alone does not give.
    pub fn of(self, s: &State) -> Option<f64> {
        let v_earth = || s.attitude.r_earth_body() * s.velocity_body_mps;
        Some(match self {
            Self::X => s.position_earth_m.x,
            Self::Y => s.position_earth_m.y,
            Self::Z => s.position_earth_m.z,
            Self::Vx => v_earth().x,
            Self::Vy => v_earth().y,
            Self::Vz => v_earth().z,
            Self::Roll => s.attitude.roll_rad,
            Self::Pitch => s.attitude.pitch_rad,
            Self::Yaw => s.attitude.yaw_rad,
            Self::Attitude => return None,
            Self::P => s.rates_body_radps.x,
            Self::Q => s.rates_body_radps.y,
            Self::R => s.rates_body_radps.z,
        })
    }
}

impl fmt::Display for PredictedState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is no [`PredictedState`]'s.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "unknown state '{0}': the states are x, y, z, vx, vy, vz, roll, pitch, yaw, attitude, p, q, r"
)]
pub struct UnknownState(pub String);

impl FromStr for PredictedState {
    type Err = UnknownState;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|x| x.name() == s)
            .ok_or_else(|| UnknownState(s.to_string()))
    }
}

/// Who predicts: a model, or holding the start state (the baseline a model must beat).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Predictor {
    /// A model, replaying the logged commands.
    Model(ModelKind),
    /// The start state held.
    Hold,
}

impl Predictor {
    /// The model, if it is one.
    pub fn model(self) -> Option<ModelKind> {
        match self {
            Self::Model(m) => Some(m),
            Self::Hold => None,
        }
    }
}

impl fmt::Display for Predictor {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Model(m) => write!(f, "{m}"),
            Self::Hold => f.write_str("hold"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_state_reads_back_from_its_name_and_has_its_place() {
        for (i, s) in PredictedState::ALL.into_iter().enumerate() {
            assert_eq!(s.index(), i);
            assert_eq!(s.name().parse::<PredictedState>(), Ok(s));
        }
        assert!("w".parse::<PredictedState>().is_err());
        assert_eq!(PredictedState::Q.report_unit().0, "deg/s");
        assert_eq!(PredictedState::Vz.report_unit(), ("m/s", 1.0));
        assert_eq!(Predictor::Hold.to_string(), "hold");
        assert_eq!(Predictor::Model(ModelKind::Full).to_string(), "full");
    }
}
