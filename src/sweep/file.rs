//! The sweep file (TOML) and its checks; the draws of each run from (seed, run index).

use super::params::{Parameter, ParameterError};
use crate::models::ModelKind;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution as _, StandardNormal};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The most runs one sweep may have (a grid's product included): 10 million.
pub const MAX_RUNS: u64 = 10_000_000;
/// Draws a truncated normal may reject before the run is given up as failed.
const MAX_REJECTIONS: u32 = 100_000;

/// A sweep file as written.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// The base scenario: a built-in name or a path (relative to the sweep file).
    pub scenario: String,
    /// Runs (required unless a parameter has a grid, which replaces it).
    pub runs: Option<u64>,
    /// Seed of every draw (default 0).
    #[serde(default)]
    pub seed: u64,
    /// Models to run (default the scenario's).
    pub models: Option<Vec<ModelKind>>,
    /// The parameters varied.
    #[serde(default)]
    pub vary: Vec<VarySpec>,
    /// A run fails when a vehicle of a world collides (with an obstacle or another vehicle)
    /// on a model that has contact (default false).
    #[serde(default)]
    pub fail_on_collision: bool,
}

/// One `[[vary]]`.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct VarySpec {
    /// The parameter's name (see [`Parameter::known_names`]).
    pub parameter: String,
    /// A distribution to draw from...
    pub distribution: Option<Distribution>,
    /// ...or the values of a full grid.
    pub grid: Option<Vec<f64>>,
}

/// Where a parameter's values come from.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Distribution {
    /// Uniform on [min, max].
    Uniform {
        /// Lower end.
        min: f64,
        /// Upper end.
        max: f64,
    },
    /// Normal, optionally truncated to [min, max] (by rejection).
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (>= 0).
        std: f64,
        /// Lower end.
        min: Option<f64>,
        /// Upper end.
        max: Option<f64>,
    },
    /// Log-uniform on [min, max], 0 < min.
    LogUniform {
        /// Lower end.
        min: f64,
        /// Upper end.
        max: f64,
    },
    /// One of the values, each equally likely.
    Choice(Vec<f64>),
}

/// A checked sweep, ready to draw and run.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// Name: the file stem.
    pub name: String,
    /// The file.
    pub source: PathBuf,
    /// The base scenario as written (name or path, resolved against the file's folder).
    pub scenario: String,
    /// Runs.
    pub runs: u64,
    /// Seed.
    pub seed: u64,
    /// Models, when the file names them.
    pub models: Option<Vec<ModelKind>>,
    /// The parameters varied, in file order.
    pub vary: Vec<Varied>,
    /// Whether a collision fails a run.
    pub fail_on_collision: bool,
    /// SHA-256 of the file's text, hex, recorded by shards so that a merge refuses shards of
    /// different files.
    pub fingerprint: String,
}

/// One varied parameter, checked: what the file named, what it is, which vehicle it is set
/// on, and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Varied {
    /// The name as written (`airframe.mass_scale`, or `vehicle.cf1.airframe.mass_scale`): the
    /// run table's column.
    pub name: String,
    /// The parameter.
    pub parameter: Parameter,
    /// The vehicle of a world it is set on (`vehicle.NAME.PARAMETER`); `None`: every vehicle
    /// (or the one vehicle).
    pub vehicle: Option<String>,
    /// Its values.
    pub values: Values,
}

impl Varied {
    /// `parameter`, named `name`, set on every vehicle.
    pub fn every_vehicle(name: impl Into<String>, parameter: Parameter, values: Values) -> Self {
        Self {
            name: name.into(),
            parameter,
            vehicle: None,
            values,
        }
    }
}

/// The checked values of one parameter.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// Drawn per run.
    Drawn(Distribution),
    /// A grid axis: its values and the stride of its digit in the run index.
    Grid {
        /// The values, in file order.
        values: Vec<f64>,
        /// The stride of its digit in the run index.
        stride: u64,
    },
}

/// A sweep file that cannot be used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// The file cannot be read.
    #[error("{path}: cannot read: {error}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        error: std::io::Error,
    },
    /// The file is not valid TOML of a sweep.
    #[error("{path}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// A key has a value the sweep cannot use.
    #[error("{path}: {key}: {problem}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// The key at fault.
        key: String,
        /// What is wrong with it.
        problem: String,
    },
}

/// SHA-256 of `bytes`, lower-case hex.
pub fn fingerprint(bytes: &[u8]) -> String {
    use sha2::Digest;
    sha2::Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

impl Sweep {
    /// Reads and checks the sweep file at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, SweepError> {
        let path = path.as_ref();
        let text = crate::text::read_text_file(path).map_err(|error| SweepError::Io {
            path: path.to_path_buf(),
            error,
        })?;
        Self::from_str(&text, path)
    }

    /// Checks `text`, the sweep file at `path`.
    pub fn from_str(text: &str, path: &Path) -> Result<Self, SweepError> {
        let file: SweepFile = toml::from_str(text).map_err(|e| SweepError::Parse {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        let invalid = |key: &str, problem: String| SweepError::Invalid {
            path: path.to_path_buf(),
            key: key.to_string(),
            problem,
        };
        let mut vary: Vec<Varied> = Vec::new();
        let mut grid_runs: u64 = 1;
        let mut has_grid = false;
        for (i, v) in file.vary.iter().enumerate() {
            let key = format!("vary[{}]", i + 1);
            // `vehicle.NAME.PARAMETER`: one vehicle's of a world.
            let (target, name) = match v.parameter.strip_prefix("vehicle.") {
                Some(rest) => match rest.split_once('.') {
                    Some((vehicle, name)) if !vehicle.is_empty() => {
                        (Some(vehicle.to_string()), name)
                    }
                    _ => {
                        return Err(invalid(
                            &format!("{key}.parameter"),
                            format!(
                                "'{}' must be vehicle.NAME.PARAMETER, e.g. vehicle.cf1.airframe.mass_scale",
                                v.parameter
                            ),
                        ))
                    }
                },
                None => (None, v.parameter.as_str()),
            };
            let parameter = Parameter::parse(name).ok_or_else(|| {
                invalid(
                    &format!("{key}.parameter"),
                    format!(
                        "unknown parameter '{}'; known: {} (in a world of vehicles, each also as vehicle.NAME.PARAMETER)",
                        v.parameter,
                        Parameter::known_names().join(", ")
                    ),
                )
            })?;
            if target.is_some() && parameter.is_world_wide() {
                return Err(invalid(
                    &format!("{key}.parameter"),
                    format!(
                        "'{}': the wind and the sensors' seed are the world's, not one vehicle's: vary {name}",
                        v.parameter
                    ),
                ));
            }
            if vary.iter().any(|w| w.name == v.parameter) {
                return Err(invalid(
                    &format!("{key}.parameter"),
                    format!("'{}' is varied twice", v.parameter),
                ));
            }
            let values = match (&v.distribution, &v.grid) {
                (Some(d), None) => {
                    check_distribution(d)
                        .map_err(|p| invalid(&format!("{key}.distribution"), p))?;
                    Values::Drawn(d.clone())
                }
                (None, Some(g)) => {
                    if g.is_empty() || g.iter().any(|x| !x.is_finite()) {
                        return Err(invalid(
                            &format!("{key}.grid"),
                            "must be a non-empty list of finite numbers".into(),
                        ));
                    }
                    has_grid = true;
                    let stride = grid_runs;
                    grid_runs = grid_runs
                        .checked_mul(g.len() as u64)
                        .filter(|n| *n <= MAX_RUNS)
                        .ok_or_else(|| {
                            invalid(
                                &format!("{key}.grid"),
                                format!("the grid has more than {MAX_RUNS} points"),
                            )
                        })?;
                    Values::Grid {
                        values: g.clone(),
                        stride,
                    }
                }
                _ => {
                    return Err(invalid(
                        &key,
                        "give exactly one of distribution and grid".into(),
                    ))
                }
            };
            vary.push(Varied {
                name: v.parameter.clone(),
                parameter,
                vehicle: target,
                values,
            });
        }
        let runs = match (file.runs, has_grid) {
            (Some(_), true) => {
                return Err(invalid(
                    "runs",
                    "a grid sets the number of runs (the product of its axes): remove runs".into(),
                ))
            }
            (None, true) => grid_runs,
            (Some(n), false) if (1..=MAX_RUNS).contains(&n) => n,
            (Some(n), false) => {
                return Err(invalid("runs", format!("must be 1 to {MAX_RUNS}, got {n}")))
            }
            (None, false) => {
                return Err(invalid(
                    "runs",
                    "is missing (or give a parameter a grid)".into(),
                ))
            }
        };
        Ok(Self {
            name: path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "sweep".into()),
            source: path.to_path_buf(),
            scenario: file.scenario,
            runs,
            seed: file.seed,
            models: file.models,
            vary,
            fail_on_collision: file.fail_on_collision,
            fingerprint: fingerprint(text.as_bytes()),
        })
    }

    /// The parameter values of run `i`, in file order: a function of (seed, i) alone (a ChaCha8
    /// stream keyed by the seed, the run index its stream number), so the same whatever the
    /// thread count, order or sharding. `Err` when a truncated normal finds no value.
    pub fn draw(&self, i: u64) -> Result<Vec<f64>, ParameterError> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(i);
        self.vary
            .iter()
            .map(|Varied { name, values, .. }| match values {
                // A library user may build a sweep by hand: what `load` never gives is refused
                // here, not divided by.
                Values::Grid { values, stride } if values.is_empty() || *stride == 0 => {
                    Err(ParameterError::from(format!(
                        "{name}: a grid axis needs at least one value and a stride >= 1, got {} values and stride {stride}",
                        values.len()
                    )))
                }
                Values::Drawn(Distribution::Choice(values)) if values.is_empty() => Err(
                    ParameterError::from(format!("{name}: a choice needs at least one value")),
                ),
                Values::Grid { values, stride } => {
                    let n = values.len() as u64;
                    Ok(values[((i / stride) % n) as usize])
                }
                Values::Drawn(d) => draw_one(d, &mut rng).ok_or_else(|| {
                    ParameterError::from(format!(
                        "{name}: no draw inside [min, max] after {MAX_REJECTIONS} tries"
                    ))
                }),
            })
            .collect()
    }
}

fn check_distribution(d: &Distribution) -> Result<(), String> {
    let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
    match d {
        Distribution::Uniform { min, max } => {
            if !(finite(&[*min, *max]) && min <= max) {
                return Err(format!("uniform needs finite min <= max, got {min}, {max}"));
            }
        }
        Distribution::LogUniform { min, max } => {
            if !(finite(&[*min, *max]) && *min > 0.0 && min <= max) {
                return Err(format!(
                    "log_uniform needs finite 0 < min <= max, got {min}, {max}"
                ));
            }
        }
        Distribution::Normal {
            mean,
            std,
            min,
            max,
        } => {
            if !(finite(&[*mean, *std]) && *std >= 0.0) {
                return Err(format!(
                    "normal needs a finite mean and std >= 0, got {mean}, {std}"
                ));
            }
            let lo = min.unwrap_or(f64::NEG_INFINITY);
            let hi = max.unwrap_or(f64::INFINITY);
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Err(format!("normal needs min <= max, got {lo}, {hi}"));
            }
            if *std == 0.0 && !(lo..=hi).contains(mean) {
                return Err(format!(
                    "normal with std 0 has only its mean {mean}, outside [{lo}, {hi}]"
                ));
            }
        }
        Distribution::Choice(values) => {
            if values.is_empty() || !finite(values) {
                return Err("choice needs a non-empty list of finite numbers".into());
            }
        }
    }
    Ok(())
}

fn draw_one(d: &Distribution, rng: &mut ChaCha8Rng) -> Option<f64> {
    Some(match d {
        Distribution::Uniform { min, max } => min + (max - min) * rng.random::<f64>(),
        Distribution::LogUniform { min, max } => {
            (min.ln() + (max.ln() - min.ln()) * rng.random::<f64>()).exp()
        }
        Distribution::Normal {
            mean,
            std,
            min,
            max,
        } => {
            let lo = min.unwrap_or(f64::NEG_INFINITY);
            let hi = max.unwrap_or(f64::INFINITY);
            let mut tries = 0;
            loop {
                let z: f64 = StandardNormal.sample(rng);
                let x = mean + std * z;
                if (lo..=hi).contains(&x) {
                    break x;
                }
                tries += 1;
                if tries >= MAX_REJECTIONS {
                    return None;
                }
            }
        }
        Distribution::Choice(values) => values[rng.random_range(0..values.len())],
    })
}
