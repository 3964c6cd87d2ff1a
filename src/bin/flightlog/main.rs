//! `flightlog`: real flight logs brought into quadsim's flight-log table.

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use quadsim::airframe::{Airframe, AirframeSource};
use quadsim::flightlog::{
    fit, held_out, held_out_csv, idsia_markdown, idsia_protocol_text, idsia_scores, import_cfusd,
    import_idsia, import_nanobench, import_ulog, predict, predict_tracks, BenchmarkFilter,
    CfusdOptions, CsvMap, FitError, FitInfo, FitOptions, FitParameter, FlightLog, IdsiaScores,
    PredictInfo, PredictOptions, UlogOptions, IDSIA_PUBLISHED_SOURCE,
};
use quadsim::models::ModelKind;
use quadsim::report::{
    predict_png, predict_replay_html, predict_svg, OutputSet, PredictFigure, REPLAY_FPS,
};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Real flight logs: import a vehicle's own log into quadsim's flight-log table (t, the
/// commands, the measured state; docs/flightlog.md), CSV or Parquet, predict it with every
/// model, and fit the airframe to it.
#[derive(Debug, Parser)]
#[command(name = "flightlog", version, after_help = AFTER_HELP)]
struct LowArgs {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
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
struct FitArgs {
    /// Flight logs to fit (.csv or .parquet).
    #[arg(value_name = "LOG", required = true)]
    logs: Vec<PathBuf>,
    /// The nominal airframe: a built-in name or a URDF path; the fit starts from it.
    #[arg(long, value_name = "AIRFRAME")]
    airframe: PathBuf,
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
    fit: Option<Vec<String>>,
    /// Held-out logs: predicted with the nominal and the fitted airframe, not fitted.
    #[arg(long, value_name = "LOG", num_args = 1..)]
    test: Vec<PathBuf>,
    /// The model whose prediction error is fitted.
    #[arg(long, default_value = "full")]
    model: String,
    /// The horizons whose errors are fitted, s, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "0.02,0.04,0.06,0.08,0.1")]
    horizons: Vec<f64>,
    /// Time between start points, s (longer than the longest horizon keeps start points
    /// independent, as the standard errors assume).
    #[arg(long, value_name = "S", default_value_t = 0.2)]
    every: f64,
    /// The model's step, s.
    #[arg(long, value_name = "S", default_value_t = 0.001)]
    dt: f64,
    /// A start point needs the vehicle this far above its first logged height, m (negative
    /// for a log that starts in the air and may go below its start).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.1,
        allow_negative_numbers = true
    )]
    min_height: f64,
    /// The models the held-out logs are predicted with, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "rapier,full,nonlinear,linear"
    )]
    test_models: Vec<String>,
    /// The held-out logs' horizons, s, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "0.1,0.25,0.5")]
    test_horizons: Vec<f64>,
    /// How the held-out logs are scored: `rmse` (test.csv, and fit.md's tables, at
    /// --test-horizons) or also `idsia`, the IDSIA benchmark's protocol with the nominal and
    /// the fitted airframe (its fitted delay) and hold, pooled over the test logs, beside the
    /// paper's published rows: test.idsia.csv and test.idsia.md.
    #[arg(long, value_enum, default_value = "rmse")]
    test_protocol: Protocol,
    /// The most evaluations of the residuals per round of the fit.
    #[arg(long, value_name = "N", default_value_t = 400)]
    max_evaluations: usize,
    /// Output folder, created if missing; its files are replaced together, or not at all.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// No progress display.
    #[arg(long, short)]
    quiet: bool,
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
    /// longest horizon, m (the models fly in open air; negative for a log that starts in the
    /// air and may go below its start).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.1,
        allow_negative_numbers = true
    )]
    min_height: f64,
    /// The time from a logged command to its effect, s: each model step uses the commands
    /// logged this long before it (averaged over the step), as `flightlog fit --fit delay`
    /// estimates it (its fit.md gives the value); 0 to 1 s.
    #[arg(long, value_name = "S", default_value_t = 0.0)]
    command_delay: f64,
    /// Output folder, created if missing; each log's files replace their previous ones
    /// together, or not at all.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// Also write DIR/NAME.predict.html: the 3D replay page, the log's measured flight and
    /// each model's prediction restarted from the measured state at every start point and
    /// flown until the next (one self-contained page that works offline).
    #[arg(long)]
    replay: bool,
    /// The protocol: `rmse` (start points every --every, RMSE per state at --horizons;
    /// DIR/NAME.predict.*) or `idsia`, the IDSIA nano-drone benchmark's (every sample a
    /// start point, horizons of 1, 10 and 50 log steps, the mean absolute error of the
    /// position, velocity and rate error norms and of the geodesic attitude angle, and
    /// SimErr, their sum over steps 1 to 50; DIR/NAME.idsia.csv per log and, for several
    /// logs, DIR/pooled.idsia.csv with the runs pooled; --horizons, --every and --replay
    /// do not apply).
    #[arg(long, value_enum, default_value = "rmse")]
    protocol: Protocol,
    /// Predict the logs as the IDSIA benchmark preprocesses them (off by default, for the
    /// raw logs): zero-phase 4th-order Butterworth low-passes (position 10 Hz, attitude
    /// 12 Hz, velocity and rates 18 Hz, the commands 20 Hz) and the commands delayed 3 rows.
    #[arg(long)]
    filter: bool,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Protocol {
    /// RMSE per state and horizon, from start points every --every seconds.
    Rmse,
    /// The IDSIA nano-drone benchmark's metric.
    Idsia,
}

#[derive(Debug, clap::Args)]
struct ImportArgs {
    /// The raw log.
    #[arg(value_name = "FILE")]
    file: PathBuf,
    /// Its format: `cfusd`, the Crazyflie uSD-card deck's binary log (versions 1 and 2);
    /// `ulog`, PX4's ULog (.ulg); `nanobench`, a NanoBench flight's CSV (or a Parquet with
    /// its columns, as in data/nanobench); `idsia`, a raw flight of the IDSIA nano-drone
    /// benchmark (its .parquet); `csv`, any CSV with a column map (--map).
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
    /// Keep the valid part of a ULog that ends inside a record or holds a malformed one;
    /// without it such a log is refused.
    #[arg(long)]
    keep_partial: bool,
    /// Write the log through the IDSIA benchmark's preprocessing: zero-phase 4th-order
    /// Butterworth low-passes (position 10 Hz, attitude 12 Hz, velocity and rates 18 Hz,
    /// the commands 20 Hz) and the commands delayed 3 rows.
    #[arg(long)]
    filter: bool,
    /// The table to write, LOG.csv or LOG.parquet (replaced whole, or not at all).
    #[arg(long, value_name = "LOG")]
    out: PathBuf,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Format {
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

const AFTER_HELP: &str = "Examples:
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
                    let options = UlogOptions {
                        keep_partial: a.keep_partial,
                    };
                    (import_ulog(&a.file, &options)?, Vec::new())
                }
                Format::Cfusd => {
                    if a.keep_partial {
                        bail!("--keep-partial is for --format ulog (a uSD log's is --ignore-crc)");
                    }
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

/// `flightlog predict --protocol idsia`: each log's scores, and the runs pooled.
fn run_idsia(
    a: &PredictArgs,
    airframe: &quadsim::airframe::Airframe,
    models: &[ModelKind],
) -> Result<()> {
    if a.replay {
        bail!("--replay is for --protocol rmse");
    }
    let names = a.logs.iter().map(|p| stem(p)).collect::<Result<Vec<_>>>()?;
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) || (n == "pooled" && a.logs.len() > 1) {
            bail!("two outputs would be named '{n}.idsia.csv': rename the log");
        }
    }
    let logs = a
        .logs
        .iter()
        .map(|p| read_log(p, a.filter))
        .collect::<Result<Vec<_>>>()?;
    let mut set = OutputSet::new(&a.out)?;
    let mut scored = Vec::new();
    for ((log, name), path) in logs.iter().zip(&names).zip(&a.logs) {
        let s = idsia_scores(
            std::slice::from_ref(log),
            airframe,
            models,
            a.dt,
            a.min_height,
            a.command_delay,
        )
        .with_context(|| format!("{}: the IDSIA protocol", path.display()))?;
        set.stage_bytes(&format!("{name}.idsia.csv"), s.csv().as_bytes())?;
        scored.push((name.clone(), s));
    }
    if logs.len() > 1 {
        let s = idsia_scores(&logs, airframe, models, a.dt, a.min_height, a.command_delay)
            .context("the IDSIA protocol, runs pooled")?;
        set.stage_bytes("pooled.idsia.csv", s.csv().as_bytes())?;
        scored.push(("pooled".into(), s));
    }
    if let Some((name, s)) = scored.last() {
        let md = format!(
            "# {} by the IDSIA benchmark's protocol\n\nLogs: {}{}. Airframe {}, command delay {} s. {} {IDSIA_PUBLISHED_SOURCE}\n{}",
            if name == "pooled" { "The logs, pooled," } else { name.as_str() },
            a.logs.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", "),
            if a.filter { ", filtered as the benchmark's preprocessing (--filter)" } else { ", raw" },
            airframe.name,
            a.command_delay,
            idsia_protocol_text(s.step_s),
            idsia_markdown(&[(airframe.name.as_str(), s)])
        );
        set.stage_bytes(&format!("{name}.idsia.md"), md.as_bytes())?;
    }
    for (name, s) in &scored {
        println!(
            "{name}: {} start points, the log's step {:.4} s; mean absolute error of the norm (m, m/s, rad, rad/s), h in log steps, h = 0: SimErr",
            s.starts,
            s.step_s
        );
        println!(
            "  {:<10} {:>4} {:>11} {:>11} {:>11} {:>11}",
            "model", "h", "position", "velocity", "attitude", "rates"
        );
        for r in &s.rows {
            println!(
                "  {:<10} {:>4} {:>11.4} {:>11.4} {:>11.4} {:>11.4}",
                r.model, r.h_steps, r.position_m, r.velocity_mps, r.attitude_rad, r.rates_radps
            );
        }
    }
    for p in set.commit()? {
        println!("  wrote {}", p.display());
    }
    Ok(())
}

/// The log at `path`, through the IDSIA benchmark's preprocessing when `filter`.
fn read_log(path: &Path, filter: bool) -> Result<FlightLog> {
    let log = FlightLog::read(path)?;
    if !filter {
        return Ok(log);
    }
    BenchmarkFilter::default()
        .apply(&log)
        .with_context(|| format!("{}: --filter", path.display()))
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
    if a.protocol == Protocol::Idsia {
        return run_idsia(&a, &airframe, &models);
    }
    let options = PredictOptions {
        models,
        horizons_s: a.horizons.clone(),
        every_s: a.every,
        dt_s: a.dt,
        min_height_m: a.min_height,
        command_delay_s: a.command_delay,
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
        let log = read_log(path, a.filter)?;
        let mut prediction = predict(&log, &airframe, &options)
            .with_context(|| format!("{}: predicting", path.display()))?;
        if a.filter {
            prediction.filled.insert(
                0,
                "the whole log: the IDSIA benchmark's preprocessing (--filter: zero-phase 4th-order Butterworth low-passes, position 10 Hz, attitude 12 Hz, velocity and rates 18 Hz, commands 20 Hz; the commands delayed 3 rows)".into(),
            );
        }
        if let Some(w) = prediction.thrust_check.as_ref().and_then(|c| c.warning()) {
            bar.suspend(|| eprintln!("warning: {name}: {w}"));
        }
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
        if a.replay {
            let tracks = predict_tracks(&log, &airframe, &options, 1.0 / REPLAY_FPS)
                .with_context(|| format!("{}: the replay's tracks", path.display()))?;
            let description = format!(
                "measured (green) and each model restarted from it every {} s, flying the logged commands",
                a.every
            );
            set.stage_bytes(
                &format!("{name}.predict.html"),
                predict_replay_html(name, &description, &airframe, &tracks).as_bytes(),
            )?;
        }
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

/// A fit's error, a log's naming its file.
fn fit_error(paths: &[PathBuf], e: FitError) -> anyhow::Error {
    match e {
        FitError::Log { index, error } => match paths.get(index) {
            Some(p) => anyhow::anyhow!("{}: {error}", p.display()),
            None => anyhow::anyhow!("log {index}: {error}"),
        },
        other => anyhow::anyhow!(other),
    }
}

fn run_fit(a: FitArgs) -> Result<()> {
    let source = AirframeSource::named(&a.airframe);
    let nominal = source.load()?;
    let parameters = match &a.fit {
        Some(names) => names
            .iter()
            .map(|p| p.parse::<FitParameter>().map_err(anyhow::Error::msg))
            .collect::<Result<Vec<_>>>()
            .context("--fit")?,
        None => FitParameter::defaults_for(&nominal),
    };
    let model: ModelKind = a.model.parse().context("--model")?;
    let options = FitOptions {
        parameters,
        model,
        horizons_s: a.horizons.clone(),
        every_s: a.every,
        dt_s: a.dt,
        min_height_m: a.min_height,
        max_evaluations: a.max_evaluations,
    };
    let test_models = a
        .test_models
        .iter()
        .map(|m| m.parse::<ModelKind>())
        .collect::<Result<Vec<_>, _>>()
        .context("--test-models")?;
    let test_options = PredictOptions {
        models: test_models,
        horizons_s: a.test_horizons.clone(),
        every_s: 0.1,
        dt_s: a.dt,
        min_height_m: a.min_height,
        command_delay_s: 0.0,
    };
    let read = |paths: &[PathBuf]| -> Result<Vec<FlightLog>> {
        paths.iter().map(|p| Ok(FlightLog::read(p)?)).collect()
    };
    let (logs, tests) = (read(&a.logs)?, read(&a.test)?);
    let label = |paths: &[PathBuf]| -> Vec<String> {
        paths.iter().map(|p| p.display().to_string()).collect()
    };
    let bar = if a.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        ProgressBar::new_spinner().with_style(
            ProgressStyle::with_template("{spinner} fitting: {pos} evaluations, {elapsed}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        )
    };
    let progress = |n: usize| bar.set_position(n as u64);
    let f = fit(&logs, &nominal, &options, &progress).map_err(|e| fit_error(&a.logs, e))?;
    for d in &f.distrust {
        eprintln!("warning: the fitted airframe is not trustworthy: {d}");
    }
    bar.finish_and_clear();
    let test_rows = if tests.is_empty() {
        Vec::new()
    } else {
        held_out(
            &tests,
            &[
                ("nominal", &nominal, 0.0),
                ("fitted", &f.airframe, f.command_delay_s),
            ],
            &test_options,
        )
        .map_err(|e| fit_error(&a.test, e))?
    };
    let (logs_l, tests_l) = (label(&a.logs), label(&a.test));
    let airframe_label = format!("{} ({source})", nominal.name);
    let info = FitInfo {
        logs: &logs_l,
        test_logs: &tests_l,
        airframe: &airframe_label,
        model: model.name(),
        horizons_s: &a.horizons,
        every_s: a.every,
        dt_s: a.dt,
    };
    let estimates: Vec<String> = f
        .estimates
        .iter()
        .map(|e| format!("{} = {} ± {} {}", e.name, e.value, e.std_error, e.unit))
        .collect();
    let comment = format!(
        "{} fitted by quadsim's flightlog fit ({}) to {}. Estimates (± one standard error): {}. The report: fit.md beside this file.{}",
        airframe_label,
        env!("CARGO_PKG_VERSION"),
        logs_l.join(", "),
        estimates.join("; "),
        if f.trustworthy() {
            String::new()
        } else {
            format!(
                " NOT A TRUSTWORTHY AIRFRAME: {}.",
                f.distrust.join("; ")
            )
        }
    );
    let mut set = OutputSet::new(&a.out)?;
    set.stage_bytes("fitted.urdf", f.airframe.to_urdf(&comment).as_bytes())?;
    set.stage_bytes("fit.md", f.markdown(&info, &test_rows).as_bytes())?;
    set.stage_bytes("fit.csv", f.csv().as_bytes())?;
    if !test_rows.is_empty() {
        set.stage_bytes("test.csv", held_out_csv(&test_rows).as_bytes())?;
    }
    if a.test_protocol == Protocol::Idsia && !tests.is_empty() {
        let score = |af: &Airframe, delay: f64| {
            idsia_scores(&tests, af, &test_options.models, a.dt, a.min_height, delay)
                .context("--test-protocol idsia")
        };
        let (s_nominal, s_fitted) = (
            score(&nominal, 0.0)?,
            score(&f.airframe, f.command_delay_s)?,
        );
        let body = |label: &str, s: &IdsiaScores| -> String {
            s.csv()
                .lines()
                .skip(1)
                .map(|l| format!("{label},{l}\n"))
                .collect()
        };
        let header = s_nominal
            .csv()
            .lines()
            .next()
            .unwrap_or_default()
            .to_string();
        let csv = format!(
            "airframe,{header}\n{}{}",
            body("nominal", &s_nominal),
            body("fitted", &s_fitted)
        );
        set.stage_bytes("test.idsia.csv", csv.as_bytes())?;
        let md = format!(
            "# Held-out logs by the IDSIA benchmark's protocol\n\nLogs: {}. {} The nominal airframe is {airframe_label}; the fitted one is fit.md's (its command delay {:.4} s). {IDSIA_PUBLISHED_SOURCE}\n{}",
            tests_l.join(", "),
            idsia_protocol_text(s_nominal.step_s),
            f.command_delay_s,
            idsia_markdown(&[("nominal", &s_nominal), ("fitted", &s_fitted)])
        );
        set.stage_bytes("test.idsia.md", md.as_bytes())?;
    }
    let written = set.commit()?;
    for e in &f.estimates {
        let unit = if e.unit == "1" { "" } else { e.unit };
        println!(
            "{}: {} ± {} {unit} (nominal {}){}",
            e.name,
            e.value,
            e.std_error,
            e.nominal,
            if e.at_bound { ", at a bound" } else { "" }
        );
    }
    for n in &f.notes {
        println!("note: {n}");
    }
    println!(
        "{} start points, {} evaluations; wrote {}",
        f.starts,
        f.evaluations,
        written
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(())
}

fn main() -> ExitCode {
    quadsim::cli::exit_code(run(LowArgs::parse()))
}
