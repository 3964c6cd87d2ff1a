//! A sweep's files: shards and their names, the partial table Ctrl-C leaves and `--resume`
//! reads back, a whole sweep's tables, summary and figures, the merge of shards, and the
//! replay of its first runs. The `sweep` command keeps only its arguments, progress bar and
//! Ctrl-C; everything it writes is decided here.

use super::collect::{Collector, Counts, RunSource, REPLAY_RUNS};
use super::exec::{base_airframe, run_one_keeping};
use super::file::{fingerprint, Sweep};
use super::output_error::OutputError;
use super::table::{TableIdentity, TableReader};
use crate::report::{OutputSet, ReplayFrames, ReplayInfo};
use crate::scenario::Scenario;
use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

/// Shard `k` of `n`: the runs with `i mod n = k`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which shard, 0 to `n - 1`.
    pub k: u64,
    /// How many shards.
    pub n: u64,
}

impl Shard {
    /// The whole sweep, one shard.
    pub const WHOLE: Shard = Shard { k: 0, n: 1 };

    /// The run indices of this shard below `runs`, in order, without those in `done`
    /// (sorted).
    pub fn indices(&self, runs: u64, done: &[u64]) -> Vec<u64> {
        (self.k..runs)
            .step_by(self.n as usize)
            .filter(|i| done.binary_search(i).is_err())
            .collect()
    }

    /// The stem of this shard's files: `NAME.shard-K-of-N`.
    pub fn stem(&self, name: &str) -> String {
        format!("{name}.shard-{}-of-{}", self.k, self.n)
    }

    /// Whether `file_name` is a shard's table, `NAME.shard-K-of-N.parquet` exactly (not its
    /// trajectories, series or a partial table).
    pub fn is_table(file_name: &str) -> bool {
        file_name
            .strip_suffix(".parquet")
            .and_then(|s| s.rsplit_once(".shard-"))
            .and_then(|(_, kn)| kn.split_once("-of-"))
            .is_some_and(|(k, n)| {
                !k.is_empty()
                    && !n.is_empty()
                    && k.chars().all(|c| c.is_ascii_digit())
                    && n.chars().all(|c| c.is_ascii_digit())
            })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

impl FromStr for Shard {
    type Err = String;
    /// `K/N` with 0 <= K < N.
    fn from_str(s: &str) -> Result<Self, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or("--shard must be K/N, for example 0/4")?;
        let k: u64 = k
            .trim()
            .parse()
            .map_err(|_| "--shard K must be a whole number")?;
        let n: u64 = n
            .trim()
            .parse()
            .map_err(|_| "--shard N must be a whole number")?;
        if n == 0 || k >= n {
            return Err(format!(
                "--shard {k}/{n}: K must be 0 to N-1 and N at least 1"
            ));
        }
        Ok(Shard { k, n })
    }
}

/// Where one invocation's files go: the sweep's name, or its shard's stem.
#[derive(Debug, Clone)]
pub struct Destination {
    /// The output folder.
    pub dir: PathBuf,
    /// The sweep's name.
    pub name: String,
    /// The shard run, `None` for the whole sweep.
    pub shard: Option<Shard>,
}

impl Destination {
    /// The stem of this invocation's files.
    pub fn stem(&self) -> String {
        match self.shard {
            Some(s) => s.stem(&self.name),
            None => self.name.clone(),
        }
    }

    /// The table Ctrl-C leaves: `DIR/STEM.partial.parquet`.
    pub fn partial_table(&self) -> PathBuf {
        self.dir.join(format!("{}.partial.parquet", self.stem()))
    }

    /// Its band series: `DIR/STEM.partial.series.parquet`.
    pub fn partial_series(&self) -> PathBuf {
        self.dir
            .join(format!("{}.partial.series.parquet", self.stem()))
    }

    /// The runs a stopped sweep kept, for `--resume`: their indices (sorted) and the runs
    /// themselves, to merge into the new ones; refused when they belong to another sweep
    /// file, version or shard.
    pub fn resume(&self, identity: &TableIdentity) -> Result<(Vec<u64>, RunSource), OutputError> {
        let (table, series) = (self.partial_table(), self.partial_series());
        let (id, source) = RunSource::open(&table, &series)?;
        if id.sweep_sha256 != identity.sweep_sha256
            || id.version != identity.version
            || id.shard != identity.shard
            || id.parameters != identity.parameters
        {
            return Err(OutputError::Refused(format!(
                "{} belongs to another sweep file, version or shard",
                table.display()
            )));
        }
        let mut done = TableReader::runs(&table).map_err(OutputError::read(&table))?;
        done.sort_unstable();
        done.dedup();
        Ok((done, source))
    }

    /// Removes the partial files after a resumed sweep completed.
    pub fn remove_partial(&self) -> Result<(), OutputError> {
        for path in [self.partial_table(), self.partial_series()] {
            std::fs::remove_file(&path).map_err(|error| OutputError::Io {
                path: path.clone(),
                what: "cannot remove",
                error,
            })?;
        }
        Ok(())
    }

    /// The collector of this invocation's runs, writing into `set`'s folder.
    pub fn collector(
        &self,
        set: &OutputSet,
        identity: &TableIdentity,
    ) -> Result<Collector, OutputError> {
        Collector::new(set.dir(), identity, self.shard.is_none())
    }

    /// Stages the complete runs of a stopped sweep as its partial table and series.
    pub fn stage_partial(
        &self,
        set: &mut OutputSet,
        runs: Collector,
    ) -> Result<Counts, OutputError> {
        runs.stage_table(set, &format!("{}.partial", self.stem()), None)
    }

    /// Stages a finished run's files: a shard's table, its sweep file (`text`, for the
    /// merge's summary) and band series; or the whole sweep's files.
    pub fn stage_finished(
        &self,
        set: &mut OutputSet,
        sweep: &Sweep,
        text: &str,
        runs: Collector,
    ) -> Result<Counts, OutputError> {
        match self.shard {
            Some(_) => runs.stage_table(set, &self.stem(), Some(text)),
            None => runs.stage_whole(set, sweep),
        }
    }
}

/// The table's identity for `sweep` run as `shard`.
pub fn identity(sweep: &Sweep, shard: Shard) -> TableIdentity {
    TableIdentity {
        sweep_sha256: sweep.fingerprint.clone(),
        version: env!("CARGO_PKG_VERSION").into(),
        name: sweep.name.clone(),
        seed: sweep.seed,
        runs: sweep.runs,
        shard: (shard.k, shard.n),
        parameters: sweep.vary.iter().map(|v| v.name.clone()).collect(),
    }
}

/// What a merge found.
#[derive(Debug)]
pub struct Merged {
    /// The sweep the shards came from.
    pub sweep: Sweep,
    /// How many shards.
    pub shards: u64,
    /// The merged table's rows.
    pub rows: usize,
}

/// `sweep merge`: every shard table `NAME.shard-K-of-N.parquet` in `dirs`, all N of one sweep
/// file, each once, staged into `set` as exactly the files one run writes. Shards of
/// different sweeps, a shard twice or a missing shard are refused.
pub fn merge(dirs: &[PathBuf], set: &mut OutputSet) -> Result<Merged, OutputError> {
    let mut shards = Vec::new();
    for dir in dirs {
        let io = |error| OutputError::Io {
            path: dir.clone(),
            what: "cannot read",
            error,
        };
        for e in std::fs::read_dir(dir).map_err(io)? {
            let path = e.map_err(io)?.path();
            let name = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            if Shard::is_table(&name) {
                let id = TableReader::open(&path)
                    .map_err(OutputError::read(&path))?
                    .identity;
                shards.push((path, id));
            }
        }
    }
    // In the order of their shard numbers, so that the error for a shard twice is the same
    // whatever order the folder lists them in.
    shards.sort_by(|a, b| a.1.shard.cmp(&b.1.shard).then_with(|| a.0.cmp(&b.0)));
    let Some((first_path, first)) = shards.first().cloned() else {
        return Err(OutputError::Refused(format!(
            "no NAME.shard-K-of-N.parquet file in {dirs:?}"
        )));
    };
    let n = first.shard.1;
    let mut seen = vec![false; n.min(1 << 20) as usize];
    for (path, id) in &shards {
        let same = id.sweep_sha256 == first.sweep_sha256
            && id.version == first.version
            && id.shard.1 == n
            && id.parameters == first.parameters;
        if !same {
            return Err(OutputError::Refused(format!(
                "{} and {} are shards of different sweeps (sweep file SHA-256 {} vs {}, quadsim {} vs {}, {} vs {} shards): refusing to merge",
                first_path.display(),
                path.display(),
                first.sweep_sha256,
                id.sweep_sha256,
                first.version,
                id.version,
                n,
                id.shard.1
            )));
        }
        let k = id.shard.0 as usize;
        if k >= seen.len() || seen[k] {
            return Err(OutputError::Refused(format!(
                "{}: shard {}/{n} appears twice",
                path.display(),
                id.shard.0
            )));
        }
        seen[k] = true;
    }
    if let Some(missing) = seen.iter().position(|s| !s) {
        return Err(OutputError::Refused(format!(
            "shard {missing}/{n} of sweep {} is missing",
            first.name
        )));
    }
    // The sweep file, which every shard carries beside its table.
    let toml = first_path.with_extension("toml");
    let text = crate::text::read_text_file(&toml).map_err(|error| OutputError::Io {
        path: toml.clone(),
        what: "cannot read the shard's sweep file",
        error,
    })?;
    if fingerprint(text.as_bytes()) != first.sweep_sha256 {
        return Err(OutputError::Refused(format!(
            "{}: does not match its shard's SHA-256",
            toml.display()
        )));
    }
    let sweep = Sweep::from_str(&text, &PathBuf::from(format!("{}.toml", first.name)))?;
    let mut whole = first.clone();
    whole.shard = (0, 1);
    let mut runs = Collector::new(set.dir(), &whole, true)?;
    for (path, _) in &shards {
        let (_, source) = RunSource::open(path, &path.with_extension("series.parquet"))?;
        runs.merge_in(source);
    }
    let counts = runs.stage_whole(set, &sweep)?;
    Ok(Merged {
        sweep,
        shards: n,
        rows: counts.rows,
    })
}

/// The replay page of the sweep's first `REPLAY_RUNS` (50) runs: each run again (a run is a
/// function of its index, so these are the same runs), its first model's samples as one
/// vehicle; the runs in `failed` (those whose first model failed) in red.
pub fn replay_page(sweep: &Sweep, base: &Scenario, failed: &[u64]) -> Result<String, OutputError> {
    let palette = [
        "#1f78b4", "#33a02c", "#6a3d9a", "#ff7f00", "#b15928", "#202020",
    ];
    let runs: Vec<u64> = (0..sweep.runs.min(REPLAY_RUNS)).collect();
    let Some(model) = base.models.first().copied() else {
        return Err(OutputError::Refused("the scenario runs no model".into()));
    };
    let failed = |i: u64| failed.contains(&i);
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
    // Loaded once, for the runs and the page's vehicle alike.
    let loaded = base_airframe(base);
    let airframe = loaded
        .as_ref()
        .map_err(|e| OutputError::Refused(e.clone()))?;
    let mut frames = ReplayFrames::for_vehicles(&vehicles, base.run.sample_s);
    for (k, &i) in runs.iter().enumerate() {
        let (_, samples, _) = run_one_keeping(sweep, base, &loaded, i, true);
        for (m, s) in &samples.samples {
            if *m == model {
                frames.push(k, s);
            }
        }
    }
    let description = format!(
        "sweep of {}: the first {} runs, {model}; failed runs in red",
        sweep.scenario,
        runs.len()
    );
    Ok(frames.into_html(&ReplayInfo {
        name: &sweep.name,
        description: &description,
        airframe,
        ground: base.ground.is_some(),
        wind: base.wind.is_some(),
        world: None,
        courses: &[],
    }))
}
