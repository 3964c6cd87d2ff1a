//! `sweep`: Monte Carlo runs and parameter grids over a scenario, on all cores or in shards.

#[path = "../common/cli.rs"]
mod cli;

use crate::cli::INTERRUPTED;
use anyhow::{bail, Context, Result};
use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use quadsim::report::OutputSet;
use quadsim::sweep::{
    base_scenario, identity, merge, replay_page, run_chunked, Destination, Execution, Progress,
    RunSamples, Shard, Sweep, TrajectoryWriter,
};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Run a sweep file: a base scenario, a run count, a seed, and the parameters to vary. Writes
/// DIR/NAME.runs.csv and DIR/NAME.runs.parquet (one row per run and model: the drawn
/// parameters, the failure flag and reason, the metrics) and DIR/NAME.summary.md (metric
/// percentiles, the failure rate with its Wilson 95% interval, the parameters most
/// correlated with failure). Run i's parameters depend only on the seed and i, so the results
/// are the same whatever the thread count or the sharding.
#[derive(Debug, Parser)]
#[command(name = "sweep", version, after_help = AFTER_HELP, args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
struct LowArgs {
    /// The sweep file (.toml).
    #[arg(value_name = "FILE", required = true)]
    file: Option<PathBuf>,

    #[command(subcommand)]
    command: Option<Command>,

    /// Output folder, created if missing; the sweep's files replace their previous ones
    /// together, or not at all.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,

    /// Worker threads (default: RAYON_NUM_THREADS, else every core).
    #[arg(long, value_name = "N")]
    threads: Option<usize>,

    /// Run only the runs with i mod N = K, and write that shard's table
    /// (NAME.shard-K-of-N.parquet) for `sweep merge`.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,

    /// Continue a sweep that Ctrl-C stopped: the runs in DIR/NAME.partial.parquet are kept,
    /// the others run.
    #[arg(long)]
    resume: bool,

    /// Also write every run's samples, long format: DIR/NAME.trajectories.parquet (a shard:
    /// NAME.shard-K-of-N.trajectories.parquet).
    #[arg(long)]
    trajectories: bool,

    /// Also write DIR/NAME.html: a 3D replay of up to 50 runs overlaid (the first model of
    /// each), failed runs in red.
    #[arg(long)]
    replay: bool,

    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Combine the shard tables found in DIR... into exactly the files one run writes.
    Merge(MergeArgs),
}

#[derive(Debug, Args)]
struct MergeArgs {
    /// Folders holding NAME.shard-K-of-N.parquet files (all N of one sweep).
    #[arg(value_name = "DIR", required = true)]
    dirs: Vec<PathBuf>,
    /// Output folder.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
}

const AFTER_HELP: &str = "\
Example sweep file:
  scenario = \"hover_step\"          # a built-in or a path (relative to the sweep file)
  runs = 1000
  seed = 1
  models = [\"rapier\"]

  [[vary]]
  parameter = \"airframe.mass_scale\"
  distribution = { normal = { mean = 1.0, std = 0.05, min = 0.8, max = 1.2 } }

  [[vary]]
  parameter = \"initial.roll_deg\"
  distribution = { uniform = { min = -10, max = 10 } }

Distributions: uniform {min, max}, normal {mean, std, min?, max?} (truncated by rejection),
log_uniform {min, max}, choice [..]; or grid = [..] (a full grid, which replaces runs).

On a Slurm cluster: scripts/slurm/submit.sh FILE N (an array of N shards, then the merge).

Ctrl-C stops after the runs in flight: the complete runs go to DIR/NAME.partial.parquet, and
the same command with --resume runs the rest (the result equals an uninterrupted sweep).

Exit status: 0 on success (failed runs are results, not errors), 1 on an error, 130 on
Ctrl-C.";

fn main() -> ExitCode {
    crate::cli::exit_code(run())
}

fn run() -> Result<()> {
    let low = LowArgs::parse();
    if let Some(Command::Merge(m)) = low.command {
        let mut set = OutputSet::new(&m.out)?;
        let merged = merge(&m.dirs, &mut set)?;
        println!(
            "{}: merged {} shards, {} rows",
            merged.sweep.name, merged.shards, merged.rows
        );
        for p in set.commit()? {
            println!("  wrote {}", p.display());
        }
        return Ok(());
    }
    let Some(file) = low.file else {
        bail!("give a sweep file");
    };
    if low.threads.is_some_and(|t| !(1..=1024).contains(&t)) {
        bail!("--threads must be 1 to 1024");
    }
    let shard = low
        .shard
        .as_deref()
        .map(str::parse::<Shard>)
        .transpose()
        .map_err(|e| anyhow::anyhow!(e))?;
    let text = std::fs::read_to_string(&file)
        .with_context(|| format!("{}: cannot read", file.display()))?;
    let sweep = Sweep::from_str(&text, &file)?;
    let base = base_scenario(&sweep)?;
    // The scenario and its airframe (a world's vehicles and theirs) are checked once
    // before any run.
    if base.world.is_some() {
        base.prepare_world()?;
        if low.trajectories || low.replay {
            bail!(
                "{}: --trajectories and --replay are not available for a world of vehicles yet: run its scenario with `scenario --replay` for one run's replay",
                file.display()
            );
        }
    } else {
        base.prepare()?;
    }
    let dest = Destination {
        dir: low.out.clone(),
        name: sweep.name.clone(),
        shard,
    };
    let identity = identity(&sweep, shard.unwrap_or(Shard::WHOLE));
    let mut set = OutputSet::new(&low.out)?;
    // The runs stream into their files as they finish, in run order.
    let mut collector = dest.collector(&set, &identity)?;
    let mut done = Vec::new();
    if low.resume {
        if low.trajectories {
            bail!(
                "--resume cannot continue --trajectories yet: run the sweep again without --resume"
            );
        }
        let (kept, source) = dest.resume(&identity).context("--resume")?;
        collector.merge_in(source);
        done = kept;
    }
    let indices = shard.unwrap_or(Shard::WHOLE).indices(sweep.runs, &done);
    crate::cli::catch_interrupts()?;
    let progress = Progress::default();
    let started = Instant::now();
    let show = !low.quiet && std::io::stderr().is_terminal();
    let traj = if low.trajectories {
        Some(TrajectoryWriter::new(set.dir())?)
    } else {
        None
    };
    let finished = AtomicBool::new(false);
    let completed = std::thread::scope(|scope| {
        let bar = scope.spawn(|| {
            if !show {
                return;
            }
            let bar = ProgressBar::new(indices.len() as u64);
            bar.set_style(
                ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} runs, ETA {eta}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            while !finished.load(Ordering::Relaxed) {
                bar.set_position(progress.done.load(Ordering::Relaxed));
                bar.set_message(format!(
                    "{}: {} failed",
                    sweep.name,
                    progress.failed.load(Ordering::Relaxed)
                ));
                std::thread::sleep(Duration::from_millis(100));
            }
            bar.finish_and_clear();
        });
        let exec = Execution {
            threads: low.threads,
            progress: Some(&progress),
            cancel: Some(&INTERRUPTED),
            keep_samples: traj.is_some(),
        };
        // The results are written on a thread of their own while the next chunk runs; at
        // most two chunks wait for it.
        let (tx, rx) = std::sync::mpsc::sync_channel::<(_, Vec<RunSamples>, _)>(2);
        let (mut collector, mut traj) = (collector, traj);
        let writer = scope.spawn(move || -> Result<_> {
            for (chunk, samples, bands) in rx {
                collector.push_chunk(chunk, bands)?;
                if let Some(t) = traj.as_mut() {
                    t.write(&samples)?;
                }
            }
            Ok((collector, traj))
        });
        let r = run_chunked(
            &sweep,
            &base,
            &indices,
            &exec,
            &mut |chunk, samples, bands| {
                tx.send((chunk, samples, bands))
                    .map_err(|_| "the writer of the results stopped".to_string())
            },
        );
        drop(tx);
        let written = writer
            .join()
            .unwrap_or_else(|_| Err(anyhow::anyhow!("the writer of the results panicked")));
        finished.store(true, Ordering::Relaxed);
        let _ = bar.join();
        // The writer's own error first: it is why the runs could not be handed over.
        let (collector, traj) = written?;
        Ok::<_, anyhow::Error>((r.map_err(|e| anyhow::anyhow!(e))?, collector, traj))
    })?;
    let (completed, mut collector, traj) = completed;
    if !completed {
        // Only complete runs: each chunk is whole or absent.
        let kept = dest.stage_partial(&mut set, collector)?;
        set.commit()?;
        bail!(
            "stopped after {} complete runs, kept in {}; the same command with --resume runs the rest",
            kept.runs,
            dest.partial_table().display()
        );
    }
    let wall = started.elapsed().as_secs_f64();
    let counts = collector.complete()?;
    if low.replay && shard.is_none() {
        let html = replay_page(&sweep, &base, collector.replay_failed())?;
        set.stage_bytes(&format!("{}.html", sweep.name), html.as_bytes())?;
    }
    if let Some(t) = traj {
        set.stage_file(
            &format!("{}.trajectories.parquet", dest.stem()),
            t.finish()?,
        );
    }
    dest.stage_finished(&mut set, &sweep, &text, collector)?;
    println!(
        "{}: {} runs ({} rows, {} failed) in {wall:.2} s, {:.1} runs/s",
        sweep.name,
        indices.len(),
        counts.rows,
        counts.failed,
        indices.len() as f64 / wall.max(1e-9)
    );
    for p in set.commit()? {
        println!("  wrote {}", p.display());
    }
    if low.resume {
        dest.remove_partial()?;
    }
    Ok(())
}
