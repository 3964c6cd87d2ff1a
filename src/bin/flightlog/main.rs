//! `flightlog`: real flight logs brought into quadsim's flight-log table.

// The exit status only: flightlog has no runs to stop cleanly on Ctrl-C.
#[allow(dead_code)]
#[path = "../common/cli.rs"]
mod cli;

mod args;
mod fit;
mod predict;

use anyhow::{bail, Context, Result};
use args::{Command, Format, LowArgs};
use clap::Parser;
use fit::run_fit;
use predict::run_predict;
use quadsim::flightlog::{
    import_cfusd, import_idsia, import_nanobench, import_ulog, BenchmarkFilter, CfusdOptions,
    CsvMap, FlightLog, UlogOptions,
};
use std::process::ExitCode;

fn run(args: LowArgs) -> Result<()> {
    match args.command {
        Command::Predict(a) => run_predict(a),
        Command::Fit(a) => run_fit(a),
        Command::Import(a) => {
            let (log, skipped): (FlightLog, Vec<String>) = match a.format {
                Format::Ulog => {
                    if a.map.is_some() || a.event.is_some() || a.ignore_crc {
                        bail!("--map, --event and --ignore-crc are not for --format ulog, which names its own topics");
                    }
                    let options = UlogOptions::default().with(|o| o.keep_partial = a.keep_partial);
                    (import_ulog(&a.file, &options)?, Vec::new())
                }
                Format::Cfusd => {
                    if a.keep_partial {
                        bail!("--keep-partial is for --format ulog (a uSD log's is --ignore-crc)");
                    }
                    if a.map.is_some() {
                        bail!("--map is for --format csv; a uSD log names its own variables");
                    }
                    let options = CfusdOptions::default().with(|o| o.check_crc = !a.ignore_crc);
                    (
                        import_cfusd(&a.file, &options, a.event.as_deref())?,
                        Vec::new(),
                    )
                }
                Format::Nanobench => {
                    if a.map.is_some() || a.event.is_some() || a.ignore_crc || a.keep_partial {
                        bail!("--map, --event, --ignore-crc and --keep-partial are not for --format nanobench, whose columns are NanoBench's");
                    }
                    (import_nanobench(&a.file)?, Vec::new())
                }
                Format::Idsia => {
                    if a.map.is_some() || a.event.is_some() || a.ignore_crc || a.keep_partial {
                        bail!("--map, --event, --ignore-crc and --keep-partial are not for --format idsia, whose columns are the benchmark's");
                    }
                    (import_idsia(&a.file)?, Vec::new())
                }
                Format::Csv => {
                    if a.event.is_some() || a.ignore_crc || a.keep_partial {
                        bail!("--event and --ignore-crc are for --format cfusd, --keep-partial for ulog");
                    }
                    let Some(map) = &a.map else {
                        bail!("--format csv needs --map MAP.toml: which column is the time, and which are standard columns (docs/flightlog.md)");
                    };
                    CsvMap::read(map)?.import(&a.file)?
                }
            };
            let log = if a.filter {
                BenchmarkFilter::default()
                    .apply(&log)
                    .with_context(|| format!("{}: --filter", a.file.display()))?
            } else {
                log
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
    crate::cli::exit_code(run(LowArgs::parse()))
}
