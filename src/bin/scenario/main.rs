//! `scenario`: run the paper's experiments, or any scenario file, on the four models.
//!
//! `main` → `run() -> anyhow::Result` → exit code. Raw arguments ([`LowArgs`]) become checked
//! configuration ([`HiArgs`]) once, and every scenario and airframe of the invocation is
//! loaded and checked before the first run writes anything.

#[path = "../common/cli.rs"]
mod cli;

mod design;
mod progress;
mod world;

use progress::Progress;

use anyhow::Result;
use clap::{Parser, Subcommand};
use quadsim::airframe::BUILTIN_AIRFRAMES;
use quadsim::models::ModelKind;
use quadsim::report::{
    self, CsvParts, Figure, OutputSet, ReferencePoint, ReplayFrames, ReplayInfo, RunInfo,
};
use quadsim::scenario::{Hooks, Overrides, Prepared, Scenario, ScenarioError};
use quadsim::sim::{Decimated, RunError, Sample, SampleSink, Trajectory};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Run quadrotor scenarios on the rapier, full, nonlinear and linear models and write, per
/// scenario, DIR/NAME.csv (tidy: one row per model per sample), DIR/NAME.svg and DIR/NAME.png
/// (roll, pitch, yaw, elevation, x, y and throttles against time) and DIR/NAME.summary.md (largest
/// differences from the full model, final values, rotors, warnings).
#[derive(Debug, Parser)]
#[command(
    name = "scenario",
    version,
    after_help = AFTER_HELP,
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
struct LowArgs {
    /// Built-in scenario names (see --list), paths to scenario .toml files, or `all`.
    #[arg(value_name = "SCENARIO", required_unless_present = "list")]
    scenarios: Vec<String>,

    #[command(subcommand)]
    command: Option<Command>,

    /// List the built-in scenarios with their descriptions, then the built-in airframes, and
    /// exit.
    #[arg(long)]
    list: bool,

    /// Output folder, created if missing. Each scenario's files replace its previous ones
    /// together, or not at all.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,

    /// Models to run, comma-separated (overrides the file's `models`).
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    models: Option<Vec<ModelKind>>,

    /// Airframe: a URDF file, or a built-in airframe's name (quadrotor, crazyflie, cf2x, cf2p,
    /// racer, ...; `--list` shows them). Overrides the file's `airframe`.
    #[arg(long, value_name = "PATH")]
    airframe: Option<PathBuf>,

    /// Integration step in seconds (overrides `dt_s`; default 0.001).
    #[arg(long, value_name = "SECONDS")]
    dt: Option<f64>,

    /// Simulated time in seconds (overrides `duration_s`; default 20). At most 1e9 steps.
    #[arg(long, value_name = "SECONDS")]
    duration: Option<f64>,

    /// Output period in seconds, a whole number of steps (overrides `sample_s`; default 0.01).
    #[arg(long, value_name = "SECONDS")]
    sample: Option<f64>,

    /// Motor time constant in seconds on every rotor, spin-up and spin-down (overrides
    /// `[motors] time_constant_s`; 0: no lag). Needs rotors with a `max_speed_radps`.
    #[arg(long, value_name = "SECONDS")]
    motor_time_constant: Option<f64>,

    /// Also write DIR/NAME.html: a 3D replay of every model (three.js, one self-contained page
    /// that works offline; at most 60 frames per simulated second).
    #[arg(long)]
    replay: bool,

    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

/// Commands besides running scenarios.
#[derive(Debug, Subcommand)]
enum Command {
    /// Design a controller on the linear model (`scenario design lqr --help`).
    Design(design::DesignArgs),
}

const AFTER_HELP: &str = "\
Examples:
  scenario pitch_impulse                 the paper's Fig. 5 on all four models
  scenario design lqr --q x=100,y=100 --out design/   an LQR gain, as CSV and JSON
  scenario all --out results/            every built-in scenario
  scenario my_test.toml --models full,linear --dt 0.0005 --sample 0.001

CSV columns: model,t,x,y,z,phi,theta,psi,u,v,w,p,q,r,delta1..delta4 in SI units (m, rad,
m/s, rad/s; earth z up; u v w and p q r in body axes; throttles 0..1); scenarios with a
[ground] add in_contact,normal_force (0/1, N; empty for the models without a ground);
[wind] adds wind_x,wind_y,wind_z (earth frame, m/s); airframes whose rotors have a
max_speed_radps add omega1..omega4 (rotor speeds, rad/s). Worlds of several vehicles
([[vehicle]] tables) add vehicle after model, leave out the ground-contact columns, and
write NAME.contacts.csv: model,t,vehicle,other,impulse,x,y,z (every contact start; s, N s,
m) instead.
Numbers are the shortest decimals that read back exactly.

Exit status: 0 on success, 1 on an error (nothing of that scenario is written), 130 on
Ctrl-C (the files of the interrupted scenario are left as they were).";

fn main() -> ExitCode {
    crate::cli::exit_code(run().map_err(|e| {
        if crate::cli::interrupted() {
            anyhow::anyhow!("the interrupted scenario's files were left as they were")
        } else {
            e
        }
    }))
}

/// A scenario ready to run: one vehicle, or a world of several.
enum Job {
    One(Box<Prepared>),
    World(Box<quadsim::scenario::PreparedWorld>),
}

/// Checked configuration: every scenario loaded, overridden, checked against its airframe.
struct HiArgs {
    prepared: Vec<Job>,
    out: PathBuf,
    progress: bool,
    replay: bool,
}

impl HiArgs {
    fn from_low(low: LowArgs) -> Result<Self> {
        let overrides = Overrides {
            models: low.models,
            airframe: low.airframe,
            dt_s: low.dt,
            duration_s: low.duration,
            sample_s: low.sample,
            motor_time_constant_s: low.motor_time_constant,
        };
        let mut scenarios: Vec<Scenario> = Vec::new();
        for word in &low.scenarios {
            scenarios.extend(resolve(word, &overrides)?);
        }
        for (i, sc) in scenarios.iter().enumerate() {
            if let Some(first) = scenarios[..i].iter().find(|o| o.name == sc.name) {
                return Err(ScenarioError::DuplicateName {
                    name: sc.name.clone(),
                    first: first.source.clone(),
                    second: sc.source.clone(),
                }
                .into());
            }
        }
        let mut prepared = Vec::new();
        for sc in &scenarios {
            prepared.push(match sc.world {
                Some(_) => Job::World(Box::new(sc.prepare_world()?)),
                None => Job::One(Box::new(sc.prepare()?)),
            });
        }
        Ok(Self {
            prepared,
            out: low.out,
            progress: !low.quiet && std::io::stderr().is_terminal(),
            replay: low.replay,
        })
    }
}

/// A command-line word as scenarios: `all`, or one scenario by the library's rule
/// ([`Scenario::resolve`]: a path, a built-in's name, or a file).
fn resolve(word: &str, overrides: &Overrides) -> Result<Vec<Scenario>> {
    if word == "all" {
        return Scenario::builtin_names()
            .into_iter()
            .map(|n| Scenario::builtin(n, overrides).map_err(Into::into))
            .collect();
    }
    Ok(vec![Scenario::resolve(word, Path::new(""), overrides)?])
}

/// The CSV parts and a decimated copy of each model for the figure.
struct Outputs {
    csv: CsvParts,
    figure: Vec<(ModelKind, Decimated)>,
    replay: Option<ReplayFrames>,
}

impl SampleSink for Outputs {
    fn sample(&mut self, model: ModelKind, sample: &Sample) -> Result<(), RunError> {
        self.csv.sample(model, sample)?;
        if let Some((_, d)) = self.figure.iter_mut().find(|(m, _)| *m == model) {
            d.sample(model, sample)?;
        }
        if let Some(r) = self.replay.as_mut() {
            r.sample(model, sample)?;
        }
        Ok(())
    }
}

fn run() -> Result<()> {
    let low = LowArgs::parse();
    if let Some(Command::Design(args)) = low.command {
        return design::run(args);
    }
    if low.list {
        let names = Scenario::builtin_names();
        let width = names.iter().map(|n| n.len()).max().unwrap_or(0);
        for name in names {
            let description = match Scenario::builtin(name, &Overrides::default()) {
                Ok(s) => match &s.world {
                    Some(w) => format!(
                        "[{} vehicle{}] {}",
                        w.vehicles.len(),
                        if w.vehicles.len() == 1 { "" } else { "s" },
                        s.description
                    ),
                    None => s.description,
                },
                Err(e) => format!("(unreadable: {e})"),
            };
            println!("{name:width$}  {description}");
        }
        println!(
            "\nbuilt-in airframes (--airframe NAME, or airframe = \"NAME\" in a scenario file):"
        );
        for b in BUILTIN_AIRFRAMES {
            println!("{:width$}  {}", b.name, b.path);
        }
        return Ok(());
    }
    let hi = HiArgs::from_low(low)?;
    crate::cli::catch_interrupts()?;
    for job in &hi.prepared {
        match job {
            Job::One(p) => run_one(p, &hi)?,
            Job::World(w) => world::run_world(w, &hi.out, hi.progress, hi.replay)?,
        }
    }
    Ok(())
}

fn run_one(p: &Prepared, hi: &HiArgs) -> Result<()> {
    let sc = &p.scenario;
    let mut set = OutputSet::new(&hi.out)?;
    let mut sink = Outputs {
        csv: CsvParts::new(set.dir(), &sc.models, p.csv_columns())?,
        figure: sc.models.iter().map(|m| (*m, Decimated::new())).collect(),
        replay: hi
            .replay
            .then(|| ReplayFrames::new(&sc.models, sc.run.sample_s)),
    };
    let mut progress = Progress::new(hi.progress, &sc.name);
    let mut on_progress = |f: f64| progress.update(f);
    let outcome = p.run(
        &mut sink,
        Hooks {
            cancel: Some(&crate::cli::INTERRUPTED),
            progress: Some(&mut on_progress),
        },
    );
    progress.finish();
    let outcome = outcome?;
    let trajectories: Vec<Trajectory> = outcome
        .runs
        .iter()
        .map(|r| Trajectory {
            model: r.summary.model,
            samples: sink
                .figure
                .iter()
                .find(|(m, _)| *m == r.summary.model)
                .map(|(_, d)| d.samples())
                .unwrap_or_default(),
            stopped: r.summary.stopped.clone(),
            contact: r.summary.contact,
        })
        .collect();
    let title = if sc.description.is_empty() {
        sc.name.clone()
    } else {
        format!("{}: {}", sc.name, sc.description)
    };
    // The reference at the figure's sample times, for closed-loop runs.
    let reference: Vec<ReferencePoint> = match (&sc.controller, trajectories.first()) {
        (Some(plan), Some(t)) => t
            .samples
            .iter()
            .map(|s| {
                let r = plan.reference.at(s.t_s);
                ReferencePoint {
                    t_s: s.t_s,
                    xy_m: [r.position_earth_m.x, r.position_earth_m.y],
                    altitude_m: (!r.land).then_some(r.position_earth_m.z),
                    yaw_deg: r.yaw_rad.to_degrees(),
                }
            })
            .collect(),
        _ => Vec::new(),
    };
    let figure = Figure {
        title: &title,
        duration_s: sc.run.duration_s,
        trajectories: &trajectories,
        reference: &reference,
    };
    let names = [
        format!("{}.csv", sc.name),
        format!("{}.svg", sc.name),
        format!("{}.png", sc.name),
        format!("{}.summary.md", sc.name),
    ];
    let plot_error = |name: &str, message: String| report::ReportError::Plot {
        path: hi.out.join(name),
        message,
    };
    let svg = report::svg(&figure).map_err(|m| plot_error(&names[1], m.to_string()))?;
    let png = report::png(&figure).map_err(|m| plot_error(&names[2], m.to_string()))?;
    let info = RunInfo {
        name: &sc.name,
        description: &sc.description,
        airframe_label: sc.airframe.to_string(),
        airframe: &outcome.airframe,
        options: sc.run,
        wall_time_s: outcome.wall_time.as_secs_f64(),
        contact_rows: outcome.contact_rows(),
        metrics_rows: outcome.metrics_rows(),
        notes: &outcome.notes,
        warnings: &outcome.warnings,
    };
    let summary = report::summary_markdown(&info, &outcome.comparison);
    set.stage_file(&names[0], sink.csv.finish()?);
    set.stage_bytes(&names[1], svg.as_bytes())?;
    set.stage_bytes(&names[2], &png)?;
    set.stage_bytes(&names[3], summary.as_bytes())?;
    let mut replay_note = None;
    if let Some(frames) = sink.replay.take() {
        if outcome.airframe.collision.is_empty() {
            replay_note = Some(format!(
                "the replay draws the rotors only: airframe {} has no collision shape",
                sc.airframe
            ));
        }
        // The reference drawn every 20 ms (50 Hz) of its span.
        let courses: Vec<(usize, Vec<nalgebra::Vector3<f64>>)> = sc
            .controller
            .as_ref()
            .and_then(|c| c.reference.course_m(0.02))
            .map(|c| (0, c))
            .into_iter()
            .collect();
        let html = frames.into_html(&ReplayInfo {
            name: &sc.name,
            description: &sc.description,
            airframe: &outcome.airframe,
            ground: sc.ground.is_some(),
            wind: sc.wind.is_some(),
            world: None,
            courses: &courses,
        });
        set.stage_bytes(&format!("{}.html", sc.name), html.as_bytes())?;
    }
    let paths = set.commit()?;
    let steps = outcome
        .runs
        .iter()
        .map(|r| r.summary.steps)
        .max()
        .unwrap_or(0);
    println!(
        "{}: {} model(s), {} steps each, simulated in {:.3} s",
        sc.name,
        outcome.runs.len(),
        steps,
        outcome.wall_time.as_secs_f64()
    );
    print!("{}", report::summary_table(&outcome.comparison));
    if sc.controller.is_some() {
        print!("{}", report::metrics_table(&outcome.metrics_rows()));
    }
    if sc.ground.is_some() {
        print!("{}", report::contact_table(&outcome.contact_rows()));
    }
    for w in &outcome.warnings {
        eprintln!("warning: {}: {w}", sc.name);
    }
    if let Some(note) = replay_note {
        eprintln!("note: {}: {note}", sc.name);
    }
    for note in &outcome.notes {
        println!("note: {note}");
    }
    for p in &paths {
        println!("  wrote {}", p.display());
    }
    Ok(())
}
