//! A sweep's results as they come, in run order: the run table streamed to its Parquet and
//! CSV files and the band series to a file of their own, with only what the summary and the
//! figures need kept in memory ([`Tally`], the band grid, the first failed runs), so that a
//! sweep's memory grows by about 100 bytes a run whatever its runs' length (issue 22).

use super::bands::RunSeries;
use super::file::Sweep;
use super::output_error::OutputError;
use super::plot::{bands_png, bands_svg, histograms_png, histograms_svg, Bands, FAILED_LINES};
use super::record::RunRecord;
use super::series_table::{SeriesReader, SeriesWriter};
use super::spill::{quantiles, temp, Spill};
use super::stats::{summary_markdown, Tally};
use super::table::{CsvTable, ParquetTable, TableIdentity, TableReader};
use crate::models::ModelKind;
use crate::report::OutputSet;
use std::cmp::Reverse;
use std::collections::{BinaryHeap, VecDeque};
use std::iter::Peekable;
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

/// At most this many bytes of one band point's values are held at a time while the bands are
/// computed: the series file is read once per this many bytes of points.
const BAND_PASS_BYTES: usize = 48 << 20;

/// At most this many runs are overlaid in a sweep's replay page.
pub const REPLAY_RUNS: u64 = 50;

/// Runs already written, read back from a table and its series in run order: a stopped
/// sweep's partial files, or a shard's.
pub struct RunSource {
    table: Peekable<TableReader>,
    series: Peekable<SeriesReader>,
    /// The two files, for the errors of reading them.
    paths: (PathBuf, PathBuf),
}

impl RunSource {
    /// Opens `table` (whose identity it returns) and its `series`.
    pub fn open(table: &Path, series: &Path) -> Result<(TableIdentity, Self), OutputError> {
        let t = TableReader::open(table).map_err(OutputError::read(table))?;
        let s = SeriesReader::open(series).map_err(OutputError::read(series))?;
        Ok((
            t.identity.clone(),
            Self {
                table: t.peekable(),
                series: s.peekable(),
                paths: (table.to_path_buf(), series.to_path_buf()),
            },
        ))
    }

    /// The next run's index, `None` at the end.
    fn peek_run(&mut self) -> Result<Option<u64>, OutputError> {
        match self.table.peek() {
            None => Ok(None),
            Some(Ok(r)) => Ok(Some(r.run)),
            Some(Err(_)) => match self.table.next() {
                Some(Err(e)) => Err(OutputError::read(&self.paths.0)(e)),
                _ => Ok(None),
            },
        }
    }

    /// The next run's rows and series (empty when the file has none of its points).
    fn next_run(&mut self) -> Result<Option<(Vec<RunRecord>, RunSeries)>, OutputError> {
        let Some(run) = self.peek_run()? else {
            return Ok(None);
        };
        let mut rows = Vec::new();
        while self.peek_run()? == Some(run) {
            if let Some(r) = self.table.next() {
                rows.push(r.map_err(OutputError::read(&self.paths.0))?);
            }
        }
        let series = match self.series.peek() {
            Some(Ok(s)) if s.run == run => self.series.next(),
            Some(Ok(s)) if s.run < run => {
                return Err(OutputError::Refused(format!(
                    "{}: run {} is not in its table {}",
                    self.paths.1.display(),
                    s.run,
                    self.paths.0.display()
                )))
            }
            Some(Err(_)) => self.series.next(),
            _ => None,
        };
        let series = match series {
            Some(s) => s.map_err(OutputError::read(&self.paths.1))?,
            None => RunSeries {
                run,
                ..RunSeries::default()
            },
        };
        Ok(Some((rows, series)))
    }
}

/// What a finished collection counted.
#[derive(Debug, Clone, Copy, Default)]
pub struct Counts {
    /// Runs.
    pub runs: usize,
    /// Rows (one per run and model).
    pub rows: usize,
    /// Failed rows.
    pub failed: usize,
}

/// Collects a sweep's (or a shard's) runs, in run order, into its files.
pub struct Collector {
    table: ParquetTable<NamedTempFile>,
    /// The CSV table: a whole sweep's (which also tallies the summary and draws the bands),
    /// none for a shard or a partial table.
    csv: Option<CsvTable<NamedTempFile>>,
    series: SeriesOut,
    tally: Tally,
    first_model: Option<ModelKind>,
    grid_s: Vec<f64>,
    failed_series: Vec<RunSeries>,
    replay_failed: Vec<u64>,
    counts: Counts,
    last_run: Option<u64>,
    /// Runs already written (`--resume`), or each shard's (`merge`), merged in by run.
    sources: Vec<RunSource>,
}

fn synced(file: NamedTempFile) -> Result<NamedTempFile, OutputError> {
    file.as_file().sync_all().map_err(|error| OutputError::Io {
        path: file.path().to_path_buf(),
        what: "cannot write",
        error,
    })?;
    Ok(file)
}

impl Collector {
    /// A collector writing into temporary files of `dir`: `whole` for a whole sweep's files
    /// (with `identity`'s shard 0/1), else a shard's or a partial table and series.
    pub fn new(dir: &Path, identity: &TableIdentity, whole: bool) -> Result<Self, OutputError> {
        Ok(Self {
            table: ParquetTable::new(temp(dir, "runs.parquet")?, identity)?,
            csv: if whole {
                Some(CsvTable::new(temp(dir, "runs.csv")?, identity)?)
            } else {
                None
            },
            series: if whole {
                SeriesOut::Spill(Spill::new(temp(dir, "series.spill")?))
            } else {
                SeriesOut::Parquet(Box::new(SeriesWriter::new(temp(dir, "series.parquet")?)?))
            },
            tally: Tally::default(),
            first_model: None,
            grid_s: Vec::new(),
            failed_series: Vec::new(),
            replay_failed: Vec::new(),
            counts: Counts::default(),
            last_run: None,
            sources: Vec::new(),
        })
    }

    /// Merges `source`'s runs in with those pushed, by run index.
    pub fn merge_in(&mut self, source: RunSource) {
        self.sources.push(source);
    }

    /// Takes a chunk of runs in run order: their rows (each run's together, in model order)
    /// and their series (one per run).
    pub fn push_chunk(
        &mut self,
        rows: Vec<RunRecord>,
        series: Vec<RunSeries>,
    ) -> Result<(), OutputError> {
        let mut rows: VecDeque<RunRecord> = rows.into();
        for s in series {
            let mut mine = Vec::new();
            while rows.front().is_some_and(|r| r.run == s.run) {
                mine.extend(rows.pop_front());
            }
            self.drain_sources(Some(s.run))?;
            self.accept(mine, s)?;
        }
        if let Some(r) = rows.front() {
            return Err(OutputError::Refused(format!(
                "run {} has rows but no series",
                r.run
            )));
        }
        Ok(())
    }

    /// Takes the runs of the sources below `before` (all of them for `None`), smallest first.
    fn drain_sources(&mut self, before: Option<u64>) -> Result<(), OutputError> {
        if self.sources.is_empty() {
            return Ok(());
        }
        let mut heap = BinaryHeap::new();
        for (k, s) in self.sources.iter_mut().enumerate() {
            if let Some(run) = s.peek_run()? {
                heap.push(Reverse((run, k)));
            }
        }
        while let Some(Reverse((run, k))) = heap.pop() {
            if before.is_some_and(|b| run >= b) {
                break;
            }
            if let Some((rows, series)) = self.sources[k].next_run()? {
                self.accept(rows, series)?;
            }
            if let Some(next) = self.sources[k].peek_run()? {
                heap.push(Reverse((next, k)));
            }
        }
        Ok(())
    }

    fn accept(&mut self, rows: Vec<RunRecord>, series: RunSeries) -> Result<(), OutputError> {
        let run = series.run;
        if self.last_run.is_some_and(|last| run <= last) {
            return Err(OutputError::Refused(format!(
                "run {run} comes twice or out of order"
            )));
        }
        self.last_run = Some(run);
        if self.first_model.is_none() {
            self.first_model = rows.first().map(|r| r.model);
        }
        let failed = rows
            .iter()
            .any(|r| Some(r.model) == self.first_model && r.failed());
        self.counts.runs += 1;
        let whole = self.csv.is_some();
        for r in rows {
            self.counts.rows += 1;
            self.counts.failed += usize::from(r.failed());
            if whole {
                self.tally.push(&r);
            }
            if let Some(c) = self.csv.as_mut() {
                c.push(&r)?;
            }
            self.table.push(r)?;
        }
        if whole {
            // The grid is the longest run's times, the last of equally long runs.
            if series.times_s.len() >= self.grid_s.len() {
                self.grid_s.clone_from(&series.times_s);
            }
            if failed && self.failed_series.len() < FAILED_LINES {
                self.failed_series.push(series.clone());
            }
        }
        if failed && run < REPLAY_RUNS {
            self.replay_failed.push(run);
        }
        match &mut self.series {
            SeriesOut::Parquet(w) => w.push(&series)?,
            SeriesOut::Spill(spill) => spill.push(&series)?,
        }
        Ok(())
    }

    /// Takes every remaining run of the sources; the counts and failures are then complete.
    pub fn complete(&mut self) -> Result<Counts, OutputError> {
        self.drain_sources(None)?;
        Ok(self.counts)
    }

    /// The runs below [`REPLAY_RUNS`] whose first model failed (complete after
    /// [`Collector::complete`]).
    pub fn replay_failed(&self) -> &[u64] {
        &self.replay_failed
    }

    /// Stages the table and series as `STEM.parquet` and `STEM.series.parquet` (a shard's,
    /// or with a stem ending in `.partial` a stopped sweep's).
    pub fn stage_table(
        mut self,
        set: &mut OutputSet,
        stem: &str,
        toml: Option<&str>,
    ) -> Result<Counts, OutputError> {
        let counts = self.complete()?;
        set.stage_file(&format!("{stem}.parquet"), synced(self.table.finish()?)?);
        if let Some(text) = toml {
            set.stage_bytes(&format!("{stem}.toml"), text.as_bytes())?;
        }
        let series = match self.series {
            SeriesOut::Parquet(w) => w.finish()?,
            SeriesOut::Spill(spill) => spill.into_parquet(temp(set.dir(), "series.parquet")?)?,
        };
        set.stage_file(&format!("{stem}.series.parquet"), synced(series)?);
        Ok(counts)
    }

    /// Stages a whole sweep's files: `NAME.runs.csv` and `.parquet`, `NAME.summary.md`, and
    /// the first model's histograms and bands (SVG and PNG).
    pub fn stage_whole(
        mut self,
        set: &mut OutputSet,
        sweep: &Sweep,
    ) -> Result<Counts, OutputError> {
        let counts = self.complete()?;
        let table = synced(self.table.finish()?)?;
        let csv = match self.csv {
            Some(c) => Some(synced(c.finish()?)?),
            None => None,
        };
        let series = match self.series {
            SeriesOut::Spill(spill) => spill.finish()?,
            SeriesOut::Parquet(_) => {
                return Err(OutputError::Refused(
                    "a shard's collector cannot stage a whole sweep".into(),
                ))
            }
        };
        let summary = summary_markdown(sweep, &self.tally);
        // The histograms and bands of the first model (in the scenario's order).
        if let Some(mine) = self.tally.models.first() {
            let title = format!("{}: sweep of {}", sweep.name, sweep.scenario);
            let svg = histograms_svg(&title, mine)?;
            let png = histograms_png(&svg)?;
            set.stage_bytes(&format!("{}.histograms.svg", sweep.name), svg.as_bytes())?;
            set.stage_bytes(&format!("{}.histograms.png", sweep.name), &png)?;
            let bands = Bands {
                quantiles: quantiles(&series, self.grid_s.len(), counts.runs, BAND_PASS_BYTES)?,
                grid_s: self.grid_s,
                runs: counts.runs,
                failed: self.failed_series,
            };
            let svg = bands_svg(&title, mine.model, &bands)?;
            let png = bands_png(&svg)?;
            set.stage_bytes(&format!("{}.bands.svg", sweep.name), svg.as_bytes())?;
            set.stage_bytes(&format!("{}.bands.png", sweep.name), &png)?;
        }
        if let Some(csv) = csv {
            set.stage_file(&format!("{}.runs.csv", sweep.name), csv);
        }
        set.stage_file(&format!("{}.runs.parquet", sweep.name), table);
        set.stage_bytes(&format!("{}.summary.md", sweep.name), summary.as_bytes())?;
        Ok(counts)
    }
}

/// Where a collector's band series go: a shard's series file, or a whole sweep's spill (read
/// back for the bands, or turned into a series file if the sweep stops).
enum SeriesOut {
    Parquet(Box<SeriesWriter<NamedTempFile>>),
    Spill(Spill),
}
