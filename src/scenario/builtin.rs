//! What the binary carries: the built-in scenarios and the project's airframes, embedded at
//! build time, so that `scenario NAME` works with no source tree in reach.

use super::file::{Overrides, Scenario, ScenarioError};
use crate::airframe::{Airframe, AirframeError};
use std::fmt;
use std::path::{Path, PathBuf};

/// The built-in scenarios, `(name, file text)`, sorted by name: every file of `scenarios/`
/// (a test checks that none is missing).
pub const BUILTIN_SCENARIOS: &[(&str, &str)] = &[
    (
        "attitude_impulse",
        include_str!("../../scenarios/attitude_impulse.toml"),
    ),
    (
        "attitude_impulse_closed_loop",
        include_str!("../../scenarios/attitude_impulse_closed_loop.toml"),
    ),
    (
        "crazyflie_wind",
        include_str!("../../scenarios/crazyflie_wind.toml"),
    ),
    ("drop", include_str!("../../scenarios/drop.toml")),
    (
        "drop_bounce",
        include_str!("../../scenarios/drop_bounce.toml"),
    ),
    (
        "dryden_hover",
        include_str!("../../scenarios/dryden_hover.toml"),
    ),
    (
        "elevation_impulse",
        include_str!("../../scenarios/elevation_impulse.toml"),
    ),
    (
        "elevation_impulse_closed_loop",
        include_str!("../../scenarios/elevation_impulse_closed_loop.toml"),
    ),
    (
        "ground_idle",
        include_str!("../../scenarios/ground_idle.toml"),
    ),
    (
        "gust_hover",
        include_str!("../../scenarios/gust_hover.toml"),
    ),
    ("hover", include_str!("../../scenarios/hover.toml")),
    (
        "hover_step",
        include_str!("../../scenarios/hover_step.toml"),
    ),
    (
        "lqr_figure8",
        include_str!("../../scenarios/lqr_figure8.toml"),
    ),
    (
        "lqr_hover_step",
        include_str!("../../scenarios/lqr_hover_step.toml"),
    ),
    (
        "lqr_impulse_rejection",
        include_str!("../../scenarios/lqr_impulse_rejection.toml"),
    ),
    (
        "motor_lag_step",
        include_str!("../../scenarios/motor_lag_step.toml"),
    ),
    (
        "noisy_hover_step",
        include_str!("../../scenarios/noisy_hover_step.toml"),
    ),
    (
        "pid_figure8",
        include_str!("../../scenarios/pid_figure8.toml"),
    ),
    (
        "pitch_impulse",
        include_str!("../../scenarios/pitch_impulse.toml"),
    ),
    (
        "pitch_impulse_closed_loop",
        include_str!("../../scenarios/pitch_impulse_closed_loop.toml"),
    ),
    (
        "roll_impulse",
        include_str!("../../scenarios/roll_impulse.toml"),
    ),
    (
        "roll_impulse_closed_loop",
        include_str!("../../scenarios/roll_impulse_closed_loop.toml"),
    ),
    (
        "takeoff_hover_land",
        include_str!("../../scenarios/takeoff_hover_land.toml"),
    ),
    (
        "takeoff_hover_land_ground_effect",
        include_str!("../../scenarios/takeoff_hover_land_ground_effect.toml"),
    ),
    (
        "yaw_impulse",
        include_str!("../../scenarios/yaw_impulse.toml"),
    ),
    (
        "yaw_impulse_closed_loop",
        include_str!("../../scenarios/yaw_impulse_closed_loop.toml"),
    ),
];

/// The project's airframes, `(file name, URDF text)`: every file of `models/`.
pub const BUILTIN_AIRFRAMES: &[(&str, &str)] = &[
    (
        "crazyflie.urdf",
        include_str!("../../models/crazyflie.urdf"),
    ),
    ("gym_x.urdf", include_str!("../../models/gym_x.urdf")),
    (
        "offset_body.urdf",
        include_str!("../../models/offset_body.urdf"),
    ),
    (
        "quadrotor.urdf",
        include_str!("../../models/quadrotor.urdf"),
    ),
    (
        "quadrotor_drag.urdf",
        include_str!("../../models/quadrotor_drag.urdf"),
    ),
    (
        "tumbling_body.urdf",
        include_str!("../../models/tumbling_body.urdf"),
    ),
];

/// The reference airframe's file name, used when a scenario names none.
pub const REFERENCE_AIRFRAME: &str = "quadrotor.urdf";

/// Where an airframe comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AirframeSource {
    /// A URDF file.
    File(PathBuf),
    /// One of [`BUILTIN_AIRFRAMES`], by file name.
    Builtin(&'static str),
}

impl AirframeSource {
    /// The reference airframe (`models/quadrotor.urdf`, built in).
    pub fn reference() -> Self {
        AirframeSource::Builtin(REFERENCE_AIRFRAME)
    }

    /// Where a scenario's `airframe` points: the file relative to the scenario file, or
    /// relative to the current folder. Failing both, a path into the project's `models/`
    /// (such as a built-in's `../models/quadrotor.urdf`, in a copy saved elsewhere) is the
    /// built-in airframe of that name; a built-in scenario always takes the built-in. When
    /// nothing matches, the path relative to the file is returned, and loading reports it.
    pub fn resolve(airframe: &Path, scenario_file: &Path, builtin: bool) -> Self {
        let embedded = || {
            let parent = airframe.parent()?.file_name()?;
            let name = airframe.file_name()?.to_str()?;
            (parent == "models")
                .then(|| BUILTIN_AIRFRAMES.iter().find(|(n, _)| *n == name))
                .flatten()
                .map(|(n, _)| AirframeSource::Builtin(n))
        };
        if builtin {
            if let Some(b) = embedded() {
                return b;
            }
        }
        if airframe.is_absolute() {
            return AirframeSource::File(airframe.to_path_buf());
        }
        let beside = scenario_file
            .parent()
            .unwrap_or(Path::new("."))
            .join(airframe);
        if beside.is_file() {
            return AirframeSource::File(beside);
        }
        if airframe.is_file() {
            return AirframeSource::File(airframe.to_path_buf());
        }
        embedded().unwrap_or(AirframeSource::File(beside))
    }

    /// Reads and checks the airframe.
    pub fn load(&self) -> Result<Airframe, AirframeError> {
        match self {
            AirframeSource::File(p) => Airframe::from_urdf(p),
            AirframeSource::Builtin(name) => {
                let text = BUILTIN_AIRFRAMES
                    .iter()
                    .find(|(n, _)| n == name)
                    .map(|(_, t)| *t)
                    .unwrap_or_default();
                let mut af = Airframe::from_urdf_str(text, &self.label())?;
                af.source = Some(self.label());
                Ok(af)
            }
        }
    }

    /// How errors and summaries name it.
    pub fn label(&self) -> PathBuf {
        match self {
            AirframeSource::File(p) => p.clone(),
            AirframeSource::Builtin(name) => PathBuf::from(format!("models/{name} (built in)")),
        }
    }
}

impl fmt::Display for AirframeSource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.label().display())
    }
}

impl Scenario {
    /// A built-in scenario by name (see [`Scenario::builtin_names`]), with `overrides`.
    pub fn builtin(name: &str, overrides: &Overrides) -> Option<Result<Self, ScenarioError>> {
        let text = builtin_text(name)?;
        let path = PathBuf::from(format!("scenarios/{name}.toml (built in)"));
        Some(Self::parse_with(text, &path, overrides, true).map(|mut s| {
            s.name = name.to_string();
            s
        }))
    }

    /// The names of the built-in scenarios, sorted.
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTIN_SCENARIOS.iter().map(|(n, _)| *n).collect()
    }
}

/// A built-in scenario's text by name.
fn builtin_text(name: &str) -> Option<&'static str> {
    BUILTIN_SCENARIOS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
}
