//! The command line: its subcommands and options, and reading the logs it names.

use anyhow::{Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use quadsim::flightlog::{BenchmarkFilter, FlightLog};
use std::path::{Path, PathBuf};

/// Real flight logs: import a vehicle's own log into quadsim's flight-log table (t, the
/// commands, the measured state; docs/flightlog.md), CSV or Parquet, predict it with every
/// model, and fit the airframe to it.
#[derive(Debug, Parser)]
#[command(name = "flightlog", version, after_help = AFTER_HELP)]
pub(crate) struct LowArgs {
    #[command(subcommand)]
    pub(crate) command: Command,
}

#[derive(Debug, Subcommand)]
pub(crate) enum Command {
    /// Convert a raw log to a flight-log table: the standard columns (throttle1..4 or
    /// pwm1..4, vbat_v, x y z, qw qx qy qz, roll pitch yaw, vx vy vz, p q r, ax ay az) where
    /// the log has their source, in quadsim's units and frames; a uSD log also keeps every
    /// logged variable under its firmware name.
    Import(ImportArgs),
    /// Replay logs through the models: from start points at regular times (in the air), each
    /// model starts from the measured state and flies the logged commands open loop; its error
    /// against the measured state after each horizon, as an RMSE per state, horizon and model.
    /// Writes DIR/NAME.predict.md, DIR/NAME.predict.csv and a figure (DIR/NAME.predict.svg,
    /// .png) per log.
    Predict(PredictArgs),
    /// Fit the airframe to logs: the chosen parameters by nonlinear least squares
    /// (Levenberg-Marquardt) on the multi-step prediction error, each within physical
    /// bounds, with standard errors and correlations. Writes DIR/fitted.urdf (any command's
    /// --airframe), DIR/fit.md, DIR/fit.csv and, with --test, DIR/test.csv: the held-out
    /// logs predicted with the nominal and the fitted airframe.
    Fit(FitArgs),
}

#[derive(Debug, clap::Args)]
pub(crate) struct FitArgs {
    /// Flight logs to fit (.csv or .parquet).
    #[arg(value_name = "LOG", required = true)]
    pub(crate) logs: Vec<PathBuf>,
    /// The nominal airframe: a built-in name or a URDF path; the fit starts from it.
    #[arg(long, value_name = "AIRFRAME")]
    pub(crate) airframe: PathBuf,
    /// What to estimate, comma-separated: thrust (one factor on every rotor's thrust and
    /// command map), rotor_thrust (a factor per rotor, in place of thrust), torque (the reaction torque), inertia (the moments about x, y, z),
    /// motor_lag (the motor time constant), rotor_drag (k_d), body_drag (c_x, c_y, c_z),
    /// inflow (k_z, the thrust lost per m/s of air through a rotor), flapping (k_flap, the moment of a rotor moving through the air, either sign),
    /// effectiveness (not physical: the share of the logged commands' roll and pitch torque
    /// the vehicle feels, about x and y), centre_of_mass (its offset in body x and y, whose
    /// static torque the firmware holds against), delay (the time from a logged command to its effect;
    /// predict with it as --command-delay). Default: thrust, torque, flapping, centre_of_mass,
    /// effectiveness (flapping left out for an airframe without rotor speeds).
    #[arg(long, value_delimiter = ',')]
    pub(crate) fit: Option<Vec<String>>,
    /// Held-out logs: predicted with the nominal and the fitted airframe, not fitted.
    #[arg(long, value_name = "LOG", num_args = 1..)]
    pub(crate) test: Vec<PathBuf>,
    /// The model whose prediction error is fitted.
    #[arg(long, default_value = "full")]
    pub(crate) model: String,
    /// The horizons whose errors are fitted, s, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "0.02,0.04,0.06,0.08,0.1")]
    pub(crate) horizons: Vec<f64>,
    /// Time between start points, s (longer than the longest horizon keeps start points
    /// independent, as the standard errors assume).
    #[arg(long, value_name = "S", default_value_t = 0.2)]
    pub(crate) every: f64,
    /// The model's step, s.
    #[arg(long, value_name = "S", default_value_t = 0.001)]
    pub(crate) dt: f64,
    /// A start point needs the vehicle this far above its first logged height, m (negative
    /// for a log that starts in the air and may go below its start).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.1,
        allow_negative_numbers = true
    )]
    pub(crate) min_height: f64,
    /// The models the held-out logs are predicted with, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "rapier,full,nonlinear,linear"
    )]
    pub(crate) test_models: Vec<String>,
    /// The held-out logs' horizons, s, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "0.1,0.25,0.5")]
    pub(crate) test_horizons: Vec<f64>,
    /// How the held-out logs are scored: `rmse` (test.csv, and fit.md's tables, at
    /// --test-horizons) or also `idsia`, the IDSIA benchmark's protocol with the nominal and
    /// the fitted airframe (its fitted delay) and hold, pooled over the test logs, beside the
    /// paper's published rows: test.idsia.csv and test.idsia.md.
    #[arg(long, value_enum, default_value = "rmse")]
    pub(crate) test_protocol: Protocol,
    /// The most evaluations of the residuals per round of the fit.
    #[arg(long, value_name = "N", default_value_t = 400)]
    pub(crate) max_evaluations: usize,
    /// Output folder, created if missing; its files are replaced together, or not at all.
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub(crate) out: PathBuf,
    /// No progress display.
    #[arg(long, short)]
    pub(crate) quiet: bool,
}

#[derive(Debug, clap::Args)]
pub(crate) struct PredictArgs {
    /// Flight logs (.csv or .parquet, as `flightlog import` writes them).
    #[arg(value_name = "LOG", required = true)]
    pub(crate) logs: Vec<PathBuf>,
    /// The airframe: a built-in name (crazyflie, cf2x, ...) or a URDF path. Raw commands
    /// (pwm1..4) need its command map.
    #[arg(long, value_name = "AIRFRAME")]
    pub(crate) airframe: PathBuf,
    /// The models, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "rapier,full,nonlinear,linear"
    )]
    pub(crate) models: Vec<String>,
    /// The horizons, s, comma-separated (each a whole number of steps).
    #[arg(long, value_delimiter = ',', default_value = "0.1,0.25,0.5")]
    pub(crate) horizons: Vec<f64>,
    /// Time between start points, s.
    #[arg(long, value_name = "S", default_value_t = 0.1)]
    pub(crate) every: f64,
    /// The models' step, s.
    #[arg(long, value_name = "S", default_value_t = 0.001)]
    pub(crate) dt: f64,
    /// A start point needs the vehicle this far above its first logged height for the
    /// longest horizon, m (the models fly in open air; negative for a log that starts in the
    /// air and may go below its start).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.1,
        allow_negative_numbers = true
    )]
    pub(crate) min_height: f64,
    /// The time from a logged command to its effect, s: each model step uses the commands
    /// logged this long before it (averaged over the step), as `flightlog fit --fit delay`
    /// estimates it (its fit.md gives the value); 0 to 1 s.
    #[arg(long, value_name = "S", default_value_t = 0.0)]
    pub(crate) command_delay: f64,
    /// Output folder, created if missing; each log's files replace their previous ones
    /// together, or not at all.
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub(crate) out: PathBuf,
    /// Also write DIR/NAME.predict.html: the 3D replay page, the log's measured flight and
    /// each model's prediction restarted from the measured state at every start point and
    /// flown until the next (one self-contained page that works offline).
    #[arg(long)]
    pub(crate) replay: bool,
    /// The protocol: `rmse` (start points every --every, RMSE per state at --horizons;
    /// DIR/NAME.predict.*) or `idsia`, the IDSIA nano-drone benchmark's (every sample a
    /// start point, horizons of 1, 10 and 50 log steps, the mean absolute error of the
    /// position, velocity and rate error norms and of the geodesic attitude angle, and
    /// SimErr, their sum over steps 1 to 50; DIR/NAME.idsia.csv per log and, for several
    /// logs, DIR/pooled.idsia.csv with the runs pooled; --horizons, --every and --replay
    /// do not apply).
    #[arg(long, value_enum, default_value = "rmse")]
    pub(crate) protocol: Protocol,
    /// Predict the logs as the IDSIA benchmark preprocesses them (off by default, for the
    /// raw logs): zero-phase 4th-order Butterworth low-passes (position 10 Hz, attitude
    /// 12 Hz, velocity and rates 18 Hz, the commands 20 Hz) and the commands delayed 3 rows.
    #[arg(long)]
    pub(crate) filter: bool,
    /// No progress bar.
    #[arg(long, short)]
    pub(crate) quiet: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum Protocol {
    /// RMSE per state and horizon, from start points every --every seconds.
    Rmse,
    /// The IDSIA nano-drone benchmark's metric.
    Idsia,
}

#[derive(Debug, clap::Args)]
pub(crate) struct ImportArgs {
    /// The raw log.
    #[arg(value_name = "FILE")]
    pub(crate) file: PathBuf,
    /// Its format: `cfusd`, the Crazyflie uSD-card deck's binary log (versions 1 and 2);
    /// `ulog`, PX4's ULog (.ulg); `nanobench`, a NanoBench flight's CSV (or a Parquet with
    /// its columns, as in data/nanobench); `idsia`, a raw flight of the IDSIA nano-drone
    /// benchmark (its .parquet); `csv`, any CSV with a column map (--map).
    #[arg(long, value_enum)]
    pub(crate) format: Format,
    /// The column map of a CSV log (TOML: its time column and unit, and which columns are
    /// standard ones, in which unit and frame; docs/flightlog.md).
    #[arg(long, value_name = "MAP.toml")]
    pub(crate) map: Option<PathBuf>,
    /// The event type to take, by name, when the log has records of several (a uSD log's
    /// `fixedFrequency`, ...).
    #[arg(long, value_name = "NAME")]
    pub(crate) event: Option<String>,
    /// Decode a log whose CRC does not match (a card pulled while writing), as far as its
    /// records are whole; without it such a log is refused.
    #[arg(long)]
    pub(crate) ignore_crc: bool,
    /// Keep the valid part of a ULog that ends inside a record or holds a malformed one;
    /// without it such a log is refused.
    #[arg(long)]
    pub(crate) keep_partial: bool,
    /// Write the log through the IDSIA benchmark's preprocessing: zero-phase 4th-order
    /// Butterworth low-passes (position 10 Hz, attitude 12 Hz, velocity and rates 18 Hz,
    /// the commands 20 Hz) and the commands delayed 3 rows.
    #[arg(long)]
    pub(crate) filter: bool,
    /// The table to write, LOG.csv or LOG.parquet (replaced whole, or not at all).
    #[arg(long, value_name = "LOG")]
    pub(crate) out: PathBuf,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
pub(crate) enum Format {
    /// The Crazyflie uSD-card deck's binary log.
    Cfusd,
    /// PX4's ULog.
    Ulog,
    /// A NanoBench flight (a Crazyflie 2.1 with Vicon, 100 Hz).
    Nanobench,
    /// A raw flight of the IDSIA nano-drone benchmark (a Crazyflie 2.1 Brushless, rotor
    /// speeds from DSHOT telemetry, 100 Hz).
    Idsia,
    /// A CSV log, with a column map.
    Csv,
}

pub(crate) const AFTER_HELP: &str = "Examples:
  fit the Crazyflie's thrust, inertia and motor lag to two flights, check on a third:
    flightlog fit E8_log00.csv E8_log01.csv --airframe crazyflie --fit thrust,inertia,motor_lag --test E8_log02.csv --out fit
  predict two real flights with the built-in Crazyflie, every model:
    flightlog predict E8_log00.csv E8_log01.csv --airframe crazyflie --out predict
  a PX4 flight log (one is vendored in data/px4):
    flightlog import data/px4/esc_status_log.ulg --format ulog --out px4.csv
  a CrazyPAD flight of a Crazyflie 2.1 (vendored in data/crazypad):
    flightlog import data/crazypad/motor_data/E8_log00 --format cfusd --out E8_log00.csv
  a NanoBench flight of a Crazyflie 2.1 (a subset is vendored in data/nanobench):
    flightlog import data/nanobench/B8_star_fast_rep1.parquet --format nanobench --out star.csv
  a raw flight of the IDSIA nano-drone benchmark (not vendored: docs/flightlog.md says how to get them):
    flightlog import melon_20251017_run1.parquet --format idsia --out melon1.csv
  any CSV, with a map naming its time column and its standard columns:
    flightlog import flight.csv --format csv --map flight.map.toml --out flight.parquet

The table and every importer's conversions: docs/flightlog.md.";

/// The log at `path`, through the IDSIA benchmark's preprocessing when `filter`.
pub(crate) fn read_log(path: &Path, filter: bool) -> Result<FlightLog> {
    let log = FlightLog::read(path)?;
    if !filter {
        return Ok(log);
    }
    BenchmarkFilter::default()
        .apply(&log)
        .with_context(|| format!("{}: --filter", path.display()))
}

/// The log's name for its outputs: its file stem.
pub(crate) fn stem(path: &Path) -> Result<String> {
    path.file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .map(String::from)
        .with_context(|| format!("{}: a log needs a file name", path.display()))
}
