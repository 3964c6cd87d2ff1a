//! `scenario`: run the paper's experiments, or any scenario file, on the four models.

use anyhow::{bail, Context, Result};
use clap::Parser;
use quadsim::models::ModelKind;
use quadsim::report;
use quadsim::scenario::{builtin_dir, builtins, Scenario};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Run quadrotor scenarios on the rapier, full, nonlinear and linear models and write, per
/// scenario, DIR/NAME.csv (tidy: one row per model per sample), DIR/NAME.svg and DIR/NAME.png
/// (roll, pitch, yaw, elevation against time) and DIR/NAME.summary.md (largest differences
/// from the full model, final values).
#[derive(Debug, Parser)]
#[command(name = "scenario", version, after_help = AFTER_HELP)]
struct Cli {
    /// Built-in scenario names (see --list), paths to scenario .toml files, or `all`.
    #[arg(value_name = "SCENARIO", required_unless_present = "list")]
    scenarios: Vec<String>,

    /// List the built-in scenarios with their descriptions and exit.
    #[arg(long)]
    list: bool,

    /// Output folder, created if missing.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,

    /// Models to run, comma-separated (overrides the file's `models`).
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    models: Option<Vec<ModelKind>>,

    /// Airframe URDF (overrides the file's `airframe`).
    #[arg(long, value_name = "PATH")]
    airframe: Option<PathBuf>,

    /// Integration step in seconds (overrides `dt_s`).
    #[arg(long, value_name = "SECONDS")]
    dt: Option<f64>,

    /// Simulated time in seconds (overrides `duration_s`).
    #[arg(long, value_name = "SECONDS")]
    duration: Option<f64>,
}

const AFTER_HELP: &str = "\
Examples:
  scenario pitch_impulse                 the paper's Fig. 5 on all four models
  scenario all --out results/            every built-in scenario
  scenario my_test.toml --models full,linear --dt 0.0005

CSV columns: model,t,x,y,z,phi,theta,psi,u,v,w,p,q,r,delta1..delta4 in SI units (m, rad,
m/s, rad/s; earth z up; u v w and p q r in body axes; throttles 0..1); scenarios with a
[ground] add in_contact,normal_force (0/1, N; empty for the models without a ground).";

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}

/// Resolves a command-line word to scenario files.
fn resolve(word: &str, known: &[(String, PathBuf)]) -> Result<Vec<PathBuf>> {
    if word == "all" {
        return Ok(known.iter().map(|(_, p)| p.clone()).collect());
    }
    if let Some((_, p)) = known.iter().find(|(n, _)| n == word) {
        return Ok(vec![p.clone()]);
    }
    let path = Path::new(word);
    if path.extension().is_some_and(|e| e == "toml") || path.is_file() {
        return Ok(vec![path.to_path_buf()]);
    }
    let names: Vec<&str> = known.iter().map(|(n, _)| n.as_str()).collect();
    bail!(
        "unknown scenario '{word}'; built-in scenarios: {} (or give a path to a .toml file, or `all`)",
        names.join(", ")
    )
}

fn run() -> Result<()> {
    let cli = Cli::parse();
    let known = builtins().with_context(|| {
        format!(
            "cannot list the built-in scenarios in {}",
            builtin_dir().display()
        )
    })?;
    if cli.list {
        let width = known.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
        for (name, path) in &known {
            let description = Scenario::load(path)
                .map(|s| s.description)
                .unwrap_or_else(|e| format!("(unreadable: {e})"));
            println!("{name:width$}  {description}");
        }
        return Ok(());
    }
    let mut files = Vec::new();
    for word in &cli.scenarios {
        files.extend(resolve(word, &known)?);
    }
    // Check every scenario before running any, so a typo in the last one costs nothing.
    let mut scenarios = Vec::with_capacity(files.len());
    for file in &files {
        let mut sc = Scenario::load(file)?;
        if let Some(models) = &cli.models {
            sc.models = models.clone();
        }
        if let Some(a) = &cli.airframe {
            sc.airframe = a.clone();
        }
        if let Some(dt) = cli.dt {
            sc.run.dt_s = dt;
        }
        if let Some(d) = cli.duration {
            sc.run.duration_s = d;
        }
        sc.validate()
            .context("after applying the command-line options")?;
        scenarios.push(sc);
    }
    for sc in &scenarios {
        let outcome = sc.simulate()?;
        let paths = report::write_all(&outcome, &cli.out)?;
        println!(
            "{}: {} model(s), {} steps each, simulated in {:.3} s",
            sc.name,
            outcome.trajectories.len(),
            sc.run.steps().map(|(n, _)| n).unwrap_or(0),
            outcome.wall_time.as_secs_f64()
        );
        print!("{}", report::summary_table(&outcome.trajectories));
        if sc.ground.is_some() {
            print!("{}", report::contact_table(&outcome.trajectories));
        }
        for note in &outcome.notes {
            println!("note: {note}");
        }
        for p in &paths {
            println!("  wrote {}", p.display());
        }
    }
    Ok(())
}
