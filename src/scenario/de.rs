//! Deserialising helpers shared by the scenario tables.

use serde::{Deserialize, Deserializer};

/// Initial attitude by name, degrees.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AttitudeDeg {
    /// Roll φ, deg (default 0).
    #[serde(default)]
    pub roll: f64,
    /// Pitch θ, deg (default 0).
    #[serde(default)]
    pub pitch: f64,
    /// Yaw ψ, deg (default 0).
    #[serde(default)]
    pub yaw: f64,
}

/// An array of exactly `N` numbers: serde's own fixed-size arrays ignore extra elements, so
/// `initial_position_m = [0, 0, 10, 5]` would pass silently.
pub(crate) fn exactly<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<[f64; N], D::Error> {
    let v = Vec::<f64>::deserialize(d)?;
    let n = v.len();
    v.try_into()
        .map_err(|_| serde::de::Error::custom(format!("expected an array of {N} numbers, got {n}")))
}

pub(crate) fn exactly_opt<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<[f64; N]>, D::Error> {
    exactly::<D, N>(d).map(Some)
}
