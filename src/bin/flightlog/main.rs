//! `flightlog`: real flight logs brought into quadsim's flight-log table.

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use quadsim::airframe::AirframeSource;
use quadsim::flightlog::{
    import_cfusd, predict, CfusdOptions, CsvMap, FlightLog, PredictInfo, PredictOptions,
};
use quadsim::models::ModelKind;
use quadsim::report::{predict_png, predict_svg, OutputSet, PredictFigure};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Real flight logs: import a vehicle's own log into quadsim's flight-log table (t, the
/// commands, the measured state; docs/flightlog.md), CSV or Parquet, and predict it with every
/// model.
#[derive(Debug, Parser)]
#[command(name = "flightlog", version, after_help = AFTER_HELP)]
struct LowArgs {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Convert a raw log to a flight-log table: every logged variable under its own name,
    /// plus the standard columns (pwm1..4, vbat_v, x y z, roll pitch yaw, vx vy vz, p q r,
    /// ax ay az) where the log has their source, in quadsim's units and frames.
    Import(ImportArgs),
    /// Replay logs through the models: from start points at regular times (in the air), each
    /// model starts from the measured state and flies the logged commands open loop; its error
    /// against the measured state after each horizon, as an RMSE per state, horizon and model.
    /// Writes DIR/NAME.predict.md, DIR/NAME.predict.csv and a figure (DIR/NAME.predict.svg,
    /// .png) per log.
    Predict(PredictArgs),
}

#[derive(Debug, clap::Args)]
struct PredictArgs {
    /// Flight logs (.csv or .parquet, as `flightlog import` writes them).
    #[arg(value_name = "LOG", required = true)]
    logs: Vec<PathBuf>,
    /// The airframe: a built-in name (crazyflie, cf2x, ...) or a URDF path. Raw commands
    /// (pwm1..4) need its command map.
    #[arg(long, value_name = "AIRFRAME")]
    airframe: PathBuf,
    /// The models, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "rapier,full,nonlinear,linear"
    )]
    models: Vec<String>,
    /// The horizons, s, comma-separated (each a whole number of steps).
    #[arg(long, value_delimiter = ',', default_value = "0.1,0.25,0.5")]
    horizons: Vec<f64>,
    /// Time between start points, s.
    #[arg(long, value_name = "S", default_value_t = 0.1)]
    every: f64,
    /// The models' step, s.
    #[arg(long, value_name = "S", default_value_t = 0.001)]
    dt: f64,
    /// A start point needs the vehicle this far above its first logged height for the
    /// longest horizon, m (the models fly in open air).
    #[arg(long, value_name = "M", default_value_t = 0.1)]
    min_height: f64,
    /// Output folder, created if missing; each log's files replace their previous ones
    /// together, or not at all.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(Debug, clap::Args)]
struct ImportArgs {
    /// The raw log.
    #[arg(value_name = "FILE")]
    file: PathBuf,
    /// Its format: `cfusd`, the Crazyflie uSD-card deck's binary log (versions 1 and 2);
    /// `csv`, any CSV with a column map (--map).
    #[arg(long, value_enum)]
    format: Format,
    /// The column map of a CSV log (TOML: its time column and unit, and which columns are
    /// standard ones, in which unit and frame; docs/flightlog.md).
    #[arg(long, value_name = "MAP.toml")]
    map: Option<PathBuf>,
    /// The event type to take, by name, when the log has records of several (a uSD log's
    /// `fixedFrequency`, ...).
    #[arg(long, value_name = "NAME")]
    event: Option<String>,
    /// Decode a log whose CRC does not match (a card pulled while writing), as far as its
    /// records are whole; without it such a log is refused.
    #[arg(long)]
    ignore_crc: bool,
    /// The table to write, LOG.csv or LOG.parquet (replaced whole, or not at all).
    #[arg(long, value_name = "LOG")]
    out: PathBuf,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Format {
    /// The Crazyflie uSD-card deck's binary log.
    Cfusd,
    /// A CSV log, with a column map.
    Csv,
}

const AFTER_HELP: &str = "Examples:
  predict two real flights with the built-in Crazyflie, every model:
    flightlog predict E8_log00.csv E8_log01.csv --airframe crazyflie --out predict
  a CrazyPAD flight of a Crazyflie 2.1 (vendored in data/crazypad):
    flightlog import data/crazypad/motor_data/E8_log00 --format cfusd --out E8_log00.csv
  any CSV, with a map naming its time column and its standard columns:
    flightlog import flight.csv --format csv --map flight.map.toml --out flight.parquet

The table and every importer's conversions: docs/flightlog.md.";

fn run(args: LowArgs) -> Result<()> {
    match args.command {
        Command::Predict(a) => run_predict(a),
        Command::Import(a) => {
            let (log, skipped): (FlightLog, Vec<String>) = match a.format {
                Format::Cfusd => {
                    if a.map.is_some() {
                        bail!("--map is for --format csv; a uSD log names its own variables");
                    }
                    let options = CfusdOptions {
                        check_crc: !a.ignore_crc,
                    };
                    (
                        import_cfusd(&a.file, &options, a.event.as_deref())?,
                        Vec::new(),
                    )
                }
                Format::Csv => {
                    if a.event.is_some() || a.ignore_crc {
                        bail!("--event and --ignore-crc are for --format cfusd");
                    }
                    let Some(map) = &a.map else {
                        bail!("--format csv needs --map MAP.toml: which column is the time, and which are standard columns (docs/flightlog.md)");
                    };
                    CsvMap::read(map)?.import(&a.file)?
                }
            };
            log.write(&a.out)
                .with_context(|| format!("writing {}", a.out.display()))?;
            let standard = log.standard_columns();
            let (t0, t1) = match log.t_s() {
                [] => (0.0, 0.0),
                t => (t[0], t[t.len() - 1]),
            };
            println!(
                "{}: {} rows over {:.2} s, {} columns; standard: {}",
                a.out.display(),
                log.len(),
                t1 - t0,
                log.columns().len(),
                if standard.is_empty() {
                    "none".to_string()
                } else {
                    standard.join(" ")
                }
            );
            if !skipped.is_empty() {
                println!(
                    "left out (not numbers, or a name a mapped column takes): {}",
                    skipped.join(", ")
                );
            }
            Ok(())
        }
    }
}

/// The log's name for its outputs: its file stem.
fn stem(path: &Path) -> Result<String> {
    path.file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .map(String::from)
        .with_context(|| format!("{}: a log needs a file name", path.display()))
}

fn run_predict(a: PredictArgs) -> Result<()> {
    let source = AirframeSource::named(&a.airframe);
    let airframe = source.load()?;
    let models = a
        .models
        .iter()
        .map(|m| m.parse::<ModelKind>())
        .collect::<Result<Vec<_>, _>>()
        .context("--models")?;
    let options = PredictOptions {
        models,
        horizons_s: a.horizons.clone(),
        every_s: a.every,
        dt_s: a.dt,
        min_height_m: a.min_height,
    };
    // Every log's name once: two logs of one name would write the same files.
    let names = a.logs.iter().map(|p| stem(p)).collect::<Result<Vec<_>>>()?;
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            bail!("two logs are named '{n}': their outputs would overwrite each other");
        }
    }
    let bar = if a.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(a.logs.len() as u64).with_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} logs, {elapsed} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        )
    };
    let longest = options.horizons_s.iter().cloned().fold(0.0, f64::max);
    for (path, name) in a.logs.iter().zip(&names) {
        bar.set_message(name.clone());
        let log = FlightLog::read(path)?;
        let prediction = predict(&log, &airframe, &options)
            .with_context(|| format!("{}: predicting", path.display()))?;
        let span = match log.t_s() {
            [] => 0.0,
            t => t[t.len() - 1] - t[0],
        };
        let label = path.display().to_string();
        let info = PredictInfo {
            name,
            log_path: &label,
            rows: log.len(),
            span_s: span,
            airframe: &format!("{} ({source})", airframe.name),
            every_s: a.every,
            dt_s: a.dt,
            min_height_m: a.min_height,
        };
        let title = format!("{name}: measured, and each model's prediction {longest} s ahead");
        let figure = PredictFigure {
            title: &title,
            log: &log,
            prediction: &prediction,
            horizon_s: longest,
        };
        let mut set = OutputSet::new(&a.out)?;
        set.stage_bytes(
            &format!("{name}.predict.md"),
            prediction.markdown(&info).as_bytes(),
        )?;
        set.stage_bytes(&format!("{name}.predict.csv"), prediction.csv().as_bytes())?;
        set.stage_bytes(
            &format!("{name}.predict.svg"),
            predict_svg(&figure)?.as_bytes(),
        )?;
        set.stage_bytes(&format!("{name}.predict.png"), &predict_png(&figure)?)?;
        let written = set.commit()?;
        bar.suspend(|| {
            println!(
                "{name}: {} start points; wrote {}",
                prediction.starts,
                written
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        });
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(())
}

fn main() -> ExitCode {
    quadsim::cli::exit_code(run(LowArgs::parse()))
}
