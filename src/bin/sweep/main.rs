//! `sweep`: Monte Carlo runs and parameter grids over a scenario, on all cores or in shards.

use anyhow::{bail, Context, Result};
use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use quadsim::report::{OutputSet, ReplayFrames, ReplayInfo};
use quadsim::sweep::{
    bands_png, bands_svg, base_scenario, histograms_png, histograms_svg, read_series_parquet,
    read_table_parquet, run_chunked, run_one_keeping, series_parquet, summary_markdown, table_csv,
    table_parquet, Execution, Progress, RunRecord, RunSeries, Sweep, TableIdentity,
    TrajectoryWriter,
};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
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

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if INTERRUPTED.load(Ordering::Relaxed) {
                eprintln!("interrupted: {e:#}");
                return ExitCode::from(130);
            }
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// `K/N` with 0 <= K < N.
fn parse_shard(s: &str) -> Result<(u64, u64)> {
    let (k, n) = s
        .split_once('/')
        .context("--shard must be K/N, for example 0/4")?;
    let k: u64 = k
        .trim()
        .parse()
        .context("--shard K must be a whole number")?;
    let n: u64 = n
        .trim()
        .parse()
        .context("--shard N must be a whole number")?;
    if n == 0 || k >= n {
        bail!("--shard {k}/{n}: K must be 0 to N-1 and N at least 1");
    }
    Ok((k, n))
}

fn run() -> Result<()> {
    let low = LowArgs::parse();
    if let Some(Command::Merge(m)) = low.command {
        return merge(&m.dirs, &m.out);
    }
    let Some(file) = low.file else {
        bail!("give a sweep file");
    };
    if low.threads.is_some_and(|t| !(1..=1024).contains(&t)) {
        bail!("--threads must be 1 to 1024");
    }
    let shard = low.shard.as_deref().map(parse_shard).transpose()?;
    let text = std::fs::read_to_string(&file)
        .with_context(|| format!("{}: cannot read", file.display()))?;
    let sweep = Sweep::from_str(&text, &file)?;
    let base = base_scenario(&sweep)?;
    // The scenario and its airframe are checked once before any run.
    base.prepare()?;
    let (k, n) = shard.unwrap_or((0, 1));
    let stem = match shard {
        Some((k, n)) => format!("{}.shard-{k}-of-{n}", sweep.name),
        None => sweep.name.clone(),
    };
    let identity = TableIdentity {
        sweep_sha256: sweep.fingerprint.clone(),
        version: env!("CARGO_PKG_VERSION").into(),
        name: sweep.name.clone(),
        seed: sweep.seed,
        runs: sweep.runs,
        shard: (k, n),
        parameters: sweep.vary.iter().map(|(name, _, _)| name.clone()).collect(),
    };
    let partial_path = low.out.join(format!("{stem}.partial.parquet"));
    let mut kept: Vec<RunRecord> = Vec::new();
    let mut kept_series: Vec<RunSeries> = Vec::new();
    let partial_series = low.out.join(format!("{stem}.partial.series.parquet"));
    if low.resume {
        if low.trajectories {
            bail!(
                "--resume cannot continue --trajectories yet: run the sweep again without --resume"
            );
        }
        let (id, rows) = read_table_parquet(&partial_path)
            .map_err(|e| anyhow::anyhow!("--resume: {}: {e}", partial_path.display()))?;
        if id.sweep_sha256 != identity.sweep_sha256
            || id.version != identity.version
            || id.shard != identity.shard
        {
            bail!(
                "--resume: {} belongs to another sweep file, version or shard",
                partial_path.display()
            );
        }
        kept = rows;
        kept_series = read_series_parquet(&partial_series)
            .map_err(|e| anyhow::anyhow!("--resume: {}: {e}", partial_series.display()))?;
    }
    let done: std::collections::HashSet<u64> = kept.iter().map(|r| r.run).collect();
    let indices: Vec<u64> = (k..sweep.runs)
        .step_by(n as usize)
        .filter(|i| !done.contains(i))
        .collect();
    ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed))
        .context("cannot install the Ctrl-C handler")?;
    let progress = Progress::default();
    let started = Instant::now();
    let show = !low.quiet && std::io::stderr().is_terminal();
    let mut set = OutputSet::new(&low.out)?;
    let mut traj = if low.trajectories {
        Some(TrajectoryWriter::new(set.dir()).map_err(|e| anyhow::anyhow!(e))?)
    } else {
        None
    };
    let finished = AtomicBool::new(false);
    let mut rows: Vec<RunRecord> = Vec::new();
    let mut series: Vec<RunSeries> = Vec::new();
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
        let r = run_chunked(
            &sweep,
            &base,
            &indices,
            &exec,
            &mut |chunk, samples, bands| {
                rows.extend(chunk);
                series.extend(bands);
                match traj.as_mut() {
                    Some(t) => t.write(&samples),
                    None => Ok(()),
                }
            },
        );
        finished.store(true, Ordering::Relaxed);
        let _ = bar.join();
        r
    })
    .map_err(|e| anyhow::anyhow!(e))?;
    rows.extend(kept);
    rows.sort_by_key(|r| r.run);
    series.extend(kept_series);
    series.sort_by_key(|s| s.run);
    if !completed {
        // Only complete runs: each chunk is whole or absent.
        let bytes = table_parquet(&identity, &rows).map_err(|e| anyhow::anyhow!(e))?;
        set.stage_bytes(&format!("{stem}.partial.parquet"), &bytes)?;
        let bytes = series_parquet(&series).map_err(|e| anyhow::anyhow!(e))?;
        set.stage_bytes(&format!("{stem}.partial.series.parquet"), &bytes)?;
        set.commit()?;
        let runs: std::collections::HashSet<u64> = rows.iter().map(|r| r.run).collect();
        bail!(
            "stopped after {} complete runs, kept in {}; the same command with --resume runs the rest",
            runs.len(),
            partial_path.display()
        );
    }
    let wall = started.elapsed().as_secs_f64();
    if low.replay && shard.is_none() {
        let html = replay_page(&sweep, &base, &rows)?;
        set.stage_bytes(&format!("{}.html", sweep.name), html.as_bytes())?;
    }
    if let Some(t) = traj {
        let file = t.finish().map_err(|e| anyhow::anyhow!(e))?;
        set.stage_file(&format!("{stem}.trajectories.parquet"), file);
    }
    if shard.is_some() {
        let bytes = table_parquet(&identity, &rows).map_err(|e| anyhow::anyhow!(e))?;
        set.stage_bytes(&format!("{}.shard-{k}-of-{n}.parquet", sweep.name), &bytes)?;
        // The sweep file itself, for the merge's summary, and the band series for its figure.
        set.stage_bytes(
            &format!("{}.shard-{k}-of-{n}.toml", sweep.name),
            text.as_bytes(),
        )?;
        let bytes = series_parquet(&series).map_err(|e| anyhow::anyhow!(e))?;
        set.stage_bytes(
            &format!("{}.shard-{k}-of-{n}.series.parquet", sweep.name),
            &bytes,
        )?;
    } else {
        write_whole(&mut set, &sweep, &identity, &rows, &series)?;
    }
    let failed = rows.iter().filter(|r| r.failed).count();
    println!(
        "{}: {} runs ({} rows, {failed} failed) in {wall:.2} s, {:.1} runs/s",
        sweep.name,
        indices.len(),
        rows.len(),
        indices.len() as f64 / wall.max(1e-9)
    );
    for p in set.commit()? {
        println!("  wrote {}", p.display());
    }
    if low.resume {
        for p in [&partial_path, &partial_series] {
            std::fs::remove_file(p).with_context(|| format!("{}: cannot remove", p.display()))?;
        }
    }
    Ok(())
}

/// At most this many runs are overlaid in the replay.
const REPLAY_RUNS: u64 = 50;

/// The replay of the sweep's first runs: each run again (they are a function of their index,
/// so the same runs), its first model's samples as one vehicle; failed runs in red.
fn replay_page(
    sweep: &Sweep,
    base: &quadsim::scenario::Scenario,
    rows: &[RunRecord],
) -> Result<String> {
    let palette = [
        "#1f78b4", "#33a02c", "#6a3d9a", "#ff7f00", "#b15928", "#202020",
    ];
    let runs: Vec<u64> = (0..sweep.runs.min(REPLAY_RUNS)).collect();
    let Some(model) = base.models.first().copied() else {
        bail!("the scenario runs no model");
    };
    let failed = |i: u64| {
        rows.iter()
            .any(|r| r.run == i && r.model == model && r.failed)
    };
    let vehicles: Vec<(String, String)> = runs
        .iter()
        .map(|&i| {
            if failed(i) {
                (format!("run {i} (failed)"), "#d7191c".to_string())
            } else {
                (
                    format!("run {i}"),
                    palette[i as usize % palette.len()].to_string(),
                )
            }
        })
        .collect();
    let mut frames = ReplayFrames::for_vehicles(&vehicles, base.run.sample_s);
    for (k, &i) in runs.iter().enumerate() {
        let (_, samples, _) = run_one_keeping(sweep, base, i, true);
        for (m, s) in &samples.samples {
            if *m == model {
                frames.push(k, s);
            }
        }
    }
    let airframe = base.airframe.load()?;
    let description = format!(
        "sweep of {}: the first {} runs, {model}; failed runs in red",
        sweep.scenario,
        runs.len()
    );
    Ok(frames.into_html(&ReplayInfo {
        name: &sweep.name,
        description: &description,
        airframe: &airframe,
        ground: base.ground.is_some(),
        wind: base.wind.is_some(),
    }))
}

/// The files of a whole sweep.
fn write_whole(
    set: &mut OutputSet,
    sweep: &Sweep,
    identity: &TableIdentity,
    rows: &[RunRecord],
    series: &[RunSeries],
) -> Result<()> {
    let mut id = identity.clone();
    id.shard = (0, 1);
    let csv = table_csv(&id, rows).map_err(|e| anyhow::anyhow!(e))?;
    let parquet = table_parquet(&id, rows).map_err(|e| anyhow::anyhow!(e))?;
    let summary = summary_markdown(sweep, rows);
    // The histograms of the first model (in the scenario's order) of the table.
    if let Some(model) = rows.first().map(|r| r.model) {
        let title = format!("{}: sweep of {}", sweep.name, sweep.scenario);
        let svg = histograms_svg(&title, model, rows).map_err(|e| anyhow::anyhow!(e))?;
        let png = histograms_png(&svg).map_err(|e| anyhow::anyhow!(e))?;
        set.stage_bytes(&format!("{}.histograms.svg", sweep.name), svg.as_bytes())?;
        set.stage_bytes(&format!("{}.histograms.png", sweep.name), &png)?;
        let failed: std::collections::HashSet<u64> = rows
            .iter()
            .filter(|r| r.model == model && r.failed)
            .map(|r| r.run)
            .collect();
        let svg = bands_svg(&title, model, series, &failed).map_err(|e| anyhow::anyhow!(e))?;
        let png = bands_png(&svg).map_err(|e| anyhow::anyhow!(e))?;
        set.stage_bytes(&format!("{}.bands.svg", sweep.name), svg.as_bytes())?;
        set.stage_bytes(&format!("{}.bands.png", sweep.name), &png)?;
    }
    set.stage_bytes(&format!("{}.runs.csv", sweep.name), &csv)?;
    set.stage_bytes(&format!("{}.runs.parquet", sweep.name), &parquet)?;
    set.stage_bytes(&format!("{}.summary.md", sweep.name), summary.as_bytes())?;
    Ok(())
}

/// `sweep merge`: every shard of one sweep, each once, into the whole sweep's files.
fn merge(dirs: &[PathBuf], out: &Path) -> Result<()> {
    let mut shards = Vec::new();
    for dir in dirs {
        let entries =
            std::fs::read_dir(dir).with_context(|| format!("{}: cannot read", dir.display()))?;
        for e in entries {
            let path = e?.path();
            let name = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            // NAME.shard-K-of-N.parquet exactly (not the trajectories, not a partial table).
            let is_shard = name
                .strip_suffix(".parquet")
                .and_then(|s| s.rsplit_once(".shard-"))
                .and_then(|(_, kn)| kn.split_once("-of-"))
                .is_some_and(|(k, n)| {
                    !k.is_empty()
                        && !n.is_empty()
                        && k.chars().all(|c| c.is_ascii_digit())
                        && n.chars().all(|c| c.is_ascii_digit())
                });
            if is_shard {
                let (id, rows) = read_table_parquet(&path)
                    .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
                shards.push((path, id, rows));
            }
        }
    }
    let Some((first_path, first, _)) = shards.first() else {
        bail!("no NAME.shard-K-of-N.parquet file in {dirs:?}");
    };
    let (first_path, first) = (first_path.clone(), first.clone());
    let n = first.shard.1;
    let mut seen = vec![false; n.min(1 << 20) as usize];
    for (path, id, _) in &shards {
        let same = id.sweep_sha256 == first.sweep_sha256
            && id.version == first.version
            && id.shard.1 == n
            && id.parameters == first.parameters;
        if !same {
            bail!(
                "{} and {} are shards of different sweeps (sweep file SHA-256 {} vs {}, quadsim {} vs {}, {} vs {} shards): refusing to merge",
                first_path.display(),
                path.display(),
                first.sweep_sha256,
                id.sweep_sha256,
                first.version,
                id.version,
                n,
                id.shard.1
            );
        }
        let k = id.shard.0 as usize;
        if k >= seen.len() || seen[k] {
            bail!("{}: shard {}/{n} appears twice", path.display(), id.shard.0);
        }
        seen[k] = true;
    }
    if let Some(missing) = seen.iter().position(|s| !s) {
        bail!("shard {missing}/{n} of sweep {} is missing", first.name);
    }
    // The sweep file, which every shard carries beside its table.
    let toml = first_path.with_extension("toml");
    let text = std::fs::read_to_string(&toml)
        .with_context(|| format!("{}: cannot read the shard's sweep file", toml.display()))?;
    if quadsim::sweep::fingerprint(text.as_bytes()) != first.sweep_sha256 {
        bail!("{}: does not match its shard's SHA-256", toml.display());
    }
    let sweep = Sweep::from_str(&text, &PathBuf::from(format!("{}.toml", first.name)))?;
    let mut series: Vec<RunSeries> = Vec::new();
    for (path, _, _) in &shards {
        let s = path.with_extension("series.parquet");
        series
            .extend(read_series_parquet(&s).map_err(|e| anyhow::anyhow!("{}: {e}", s.display()))?);
    }
    series.sort_by_key(|s| s.run);
    let mut rows: Vec<RunRecord> = shards.into_iter().flat_map(|(_, _, r)| r).collect();
    rows.sort_by_key(|r| r.run);
    let mut set = OutputSet::new(out)?;
    write_whole(&mut set, &sweep, &first, &rows, &series)?;
    println!("{}: merged {n} shards, {} rows", sweep.name, rows.len());
    for p in set.commit()? {
        println!("  wrote {}", p.display());
    }
    Ok(())
}
