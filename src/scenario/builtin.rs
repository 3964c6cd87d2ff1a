//! What the binary carries: the built-in scenarios, embedded at build time, so that
//! `scenario NAME` works with no source tree in reach (the airframes are built into
//! [`crate::airframe`]).

use super::error::ScenarioError;
use super::file::{Overrides, Scenario};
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
        "crazyflie_lqr12_wind",
        include_str!("../../scenarios/crazyflie_lqr12_wind.toml"),
    ),
    (
        "crazyflie_lqr_wind",
        include_str!("../../scenarios/crazyflie_lqr_wind.toml"),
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
        "figure8_fast",
        include_str!("../../scenarios/figure8_fast.toml"),
    ),
    ("flip", include_str!("../../scenarios/flip.toml")),
    (
        "ground_idle",
        include_str!("../../scenarios/ground_idle.toml"),
    ),
    (
        "gust_hover",
        include_str!("../../scenarios/gust_hover.toml"),
    ),
    ("head_on", include_str!("../../scenarios/head_on.toml")),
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
        "minsnap_race",
        include_str!("../../scenarios/minsnap_race.toml"),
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
        "stacked_hover",
        include_str!("../../scenarios/stacked_hover.toml"),
    ),
    (
        "swarm_swap",
        include_str!("../../scenarios/swarm_swap.toml"),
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
        "wall_strike",
        include_str!("../../scenarios/wall_strike.toml"),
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

impl Scenario {
    /// A built-in scenario by name (see [`Scenario::builtin_names`]), with `overrides`; a
    /// name that is not a built-in's is [`ScenarioError::Unknown`].
    pub fn builtin(name: &str, overrides: &Overrides) -> Result<Self, ScenarioError> {
        let text = builtin_text(name).ok_or_else(|| Self::unknown(name))?;
        let path = PathBuf::from(format!("scenarios/{name}.toml (built in)"));
        Self::parse_with(text, &path, overrides, true).map(|mut s| {
            s.name = name.to_string();
            s
        })
    }

    fn unknown(word: &str) -> ScenarioError {
        ScenarioError::Unknown {
            word: word.to_string(),
            builtins: Self::builtin_names().join(", "),
        }
    }

    /// The one rule for naming a scenario, which the `scenario` and `sweep` commands,
    /// `scenario design --scenario` and Python's `run_scenario` all follow:
    /// 1. a word that ends in `.toml` or holds a path separator is a file, relative to `dir`
    ///    (empty for the current folder, as the commands and Python give it; the sweep
    ///    file's folder for a sweep's base scenario);
    /// 2. otherwise a built-in's name is that built-in, even where a file of that name lies
    ///    in `dir` (write `./hover` for the file);
    /// 3. otherwise a file of that name in `dir`, if there is one;
    /// 4. otherwise it is refused, with the built-ins' names
    ///    ([`ScenarioError::Unknown`]).
    pub fn resolve(word: &str, dir: &Path, overrides: &Overrides) -> Result<Self, ScenarioError> {
        let as_path = Path::new(word);
        let path_like = as_path.extension().is_some_and(|e| e == "toml")
            || word.contains(std::path::MAIN_SEPARATOR)
            || word.contains('/');
        if !path_like && builtin_text(word).is_some() {
            return Self::builtin(word, overrides);
        }
        let path = dir.join(as_path);
        if path_like || path.is_file() {
            return Self::load_with(&path, overrides);
        }
        Err(Self::unknown(word))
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
