//! `flightlog`: real flight logs brought into quadsim's flight-log table.

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use quadsim::flightlog::{import_cfusd, CfusdOptions, CsvMap, FlightLog};
use std::path::PathBuf;
use std::process::ExitCode;

/// Real flight logs: import a vehicle's own log into quadsim's flight-log table (t, the
/// commands, the measured state; docs/flightlog.md), CSV or Parquet.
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
  a CrazyPAD flight of a Crazyflie 2.1 (vendored in data/crazypad):
    flightlog import data/crazypad/motor_data/E8_log00 --format cfusd --out E8_log00.csv
  any CSV, with a map naming its time column and its standard columns:
    flightlog import flight.csv --format csv --map flight.map.toml --out flight.parquet

The table and every importer's conversions: docs/flightlog.md.";

fn run(args: LowArgs) -> Result<()> {
    match args.command {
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

fn main() -> ExitCode {
    quadsim::cli::exit_code(run(LowArgs::parse()))
}
