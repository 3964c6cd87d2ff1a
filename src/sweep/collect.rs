//! A sweep's results as they come, in run order: the run table streamed to its Parquet and
//! CSV files and the band series to a file of their own, with only what the summary and the
//! figures need kept in memory ([`Tally`], the band grid, the first failed runs), so that a
//! sweep's memory grows by about 100 bytes a run whatever its runs' length (issue 22).

use super::bands::RunSeries;
use super::file::{Sweep, SweepError};
use super::plot::{
    band_quantiles, bands_png, bands_svg, histograms_png, histograms_svg, Bands, FAILED_LINES,
};
use super::record::RunRecord;
use super::stats::{summary_markdown, Tally};
use super::table::{
    CsvTable, ParquetTable, SeriesReader, SeriesWriter, TableError, TableIdentity, TableReader,
};
use crate::models::ModelKind;
use crate::report::{output_file_builder, FigureError, OutputSet, ReportError};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, VecDeque};
use std::iter::Peekable;
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

/// Why a sweep's files could not be written, read back or merged.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file that is not what it should be, or a combination that cannot be merged.
    #[error("{0}")]
    Refused(String),
    /// A table or series, with the file it came from when it was read.
    #[error("{}{error}", path.as_ref().map(|p| format!("{}: ", p.display())).unwrap_or_default())]
    Table {
        path: Option<PathBuf>,
        error: TableError,
    },
    #[error(transparent)]
    Figure(#[from] FigureError),
    #[error(transparent)]
    Output(#[from] ReportError),
    #[error(transparent)]
    Sweep(#[from] SweepError),
    #[error("{path}: {what}: {error}")]
    Io {
        path: PathBuf,
        what: &'static str,
        error: std::io::Error,
    },
}

impl From<TableError> for OutputError {
    fn from(error: TableError) -> Self {
        OutputError::Table { path: None, error }
    }
}

impl OutputError {
    /// The error of reading the table or series at `path`.
    pub(crate) fn read(path: &Path) -> impl Fn(TableError) -> OutputError + '_ {
        move |error| OutputError::Table {
            path: Some(path.to_path_buf()),
            error,
        }
    }
}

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

fn temp(dir: &Path, what: &str) -> Result<NamedTempFile, OutputError> {
    output_file_builder()
        .prefix(".quadsim-")
        .suffix(&format!(".{what}.tmp"))
        .tempfile_in(dir)
        .map_err(|error| OutputError::Io {
            path: dir.to_path_buf(),
            what: "cannot create a file in",
            error,
        })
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

/// The band series of a whole sweep's runs in a temporary file, run after run: the point
/// count (u32), then each point's time (f64) and six values (f32), little-endian. Written
/// and read back sequentially, at a few nanoseconds a point where a Parquet file's encoder
/// costs a few hundred.
struct Spill {
    out: std::io::BufWriter<NamedTempFile>,
}

/// One point of a spill: its time and values.
type SpillPoint = (f64, [f32; 6]);

/// What is done with each run read back from a spill.
type EachRun<'a> = &'a mut dyn FnMut(u64, &[SpillPoint]) -> Result<(), OutputError>;

impl Spill {
    fn new(file: NamedTempFile) -> Self {
        Self {
            out: std::io::BufWriter::with_capacity(1 << 16, file),
        }
    }

    fn io(&self, error: std::io::Error) -> OutputError {
        OutputError::Io {
            path: self.out.get_ref().path().to_path_buf(),
            what: "cannot write",
            error,
        }
    }

    fn push(&mut self, s: &RunSeries) -> Result<(), OutputError> {
        use std::io::Write;
        let n = u32::try_from(s.times_s.len().min(s.values.len()))
            .map_err(|_| OutputError::Refused("a run's band series is too long".into()))?;
        let mut bytes = Vec::new();
        bytes.extend(s.run.to_le_bytes());
        bytes.extend(n.to_le_bytes());
        for (t, v) in s.times_s.iter().zip(&s.values) {
            bytes.extend(t.to_le_bytes());
            for x in v {
                bytes.extend(x.to_le_bytes());
            }
        }
        self.out.write_all(&bytes).map_err(|e| self.io(e))
    }

    /// The written spill, ready to read back.
    fn finish(self) -> Result<NamedTempFile, OutputError> {
        let path = self.out.get_ref().path().to_path_buf();
        self.out.into_inner().map_err(|e| OutputError::Io {
            path,
            what: "cannot write",
            error: e.into_error(),
        })
    }

    /// Reads the spill `file` run by run, handing each run's index and points to `each`.
    fn read(file: &NamedTempFile, each: EachRun<'_>) -> Result<(), OutputError> {
        use std::io::{Read, Seek};
        let io = |error| OutputError::Io {
            path: file.path().to_path_buf(),
            what: "cannot read back",
            error,
        };
        let mut f = file.reopen().map_err(io)?;
        f.rewind().map_err(io)?;
        let mut r = std::io::BufReader::with_capacity(1 << 16, f);
        let mut head = [0u8; 12];
        let mut points: Vec<SpillPoint> = Vec::new();
        let mut point = [0u8; 32];
        loop {
            match r.read_exact(&mut head) {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => return Ok(()),
                Err(e) => return Err(io(e)),
            }
            let run = u64::from_le_bytes(head[..8].try_into().unwrap_or_default());
            let n = u32::from_le_bytes(head[8..].try_into().unwrap_or_default());
            points.clear();
            for _ in 0..n {
                r.read_exact(&mut point).map_err(io)?;
                let t = f64::from_le_bytes(point[..8].try_into().unwrap_or_default());
                let v = std::array::from_fn(|c| {
                    f32::from_le_bytes(point[8 + 4 * c..12 + 4 * c].try_into().unwrap_or_default())
                });
                points.push((t, v));
            }
            each(run, &points)?;
        }
    }

    /// The spill as a series file (what a shard writes), into `out`.
    fn into_parquet(self, out: NamedTempFile) -> Result<NamedTempFile, OutputError> {
        let spill = self.finish()?;
        let mut w = SeriesWriter::new(out)?;
        Self::read(&spill, &mut |run, points| {
            let s = RunSeries {
                run,
                times_s: points.iter().map(|p| p.0).collect(),
                values: points.iter().map(|p| p.1).collect(),
            };
            Ok(w.push(&s)?)
        })?;
        Ok(w.finish()?)
    }
}

/// The band quantiles at each of `points` grid points from a whole sweep's spill of `runs`
/// runs: a point's values are those of the runs that reach it (the `k`-th point of each
/// run), read for as many points at a time as `pass_bytes` of values hold.
fn quantiles(
    spill: &NamedTempFile,
    points: usize,
    runs: usize,
    pass_bytes: usize,
) -> Result<[Vec<[f64; 5]>; 6], OutputError> {
    let mut out: [Vec<[f64; 5]>; 6] = Default::default();
    let per_pass = (pass_bytes / (6 * 4) / runs.max(1)).max(1);
    let mut k0 = 0;
    while k0 < points {
        let k1 = (k0 + per_pass).min(points);
        let mut values: Vec<[Vec<f32>; 6]> = (k0..k1).map(|_| Default::default()).collect();
        Spill::read(spill, &mut |_, points| {
            for (k, (_, v)) in points.iter().enumerate().take(k1).skip(k0) {
                for (c, x) in values[k - k0].iter_mut().zip(v) {
                    c.push(*x);
                }
            }
            Ok(())
        })?;
        for point in values {
            for (q, c) in out.iter_mut().zip(point) {
                q.push(band_quantiles(c.into_iter()));
            }
        }
        k0 = k1;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::stats::percentile;

    /// Runs of 0 to 12 points with values that are not in order and a NaN now and then.
    fn series(runs: u64) -> Vec<RunSeries> {
        (0..runs)
            .map(|i| {
                let n = (i * 7 % 13) as usize;
                RunSeries {
                    run: i,
                    times_s: (0..n).map(|k| k as f64 * 0.01).collect(),
                    values: (0..n)
                        .map(|k| {
                            std::array::from_fn(|c| {
                                if (i + k as u64 + c as u64).is_multiple_of(29) {
                                    f32::NAN
                                } else {
                                    ((i * 31 + k as u64 * 17 + c as u64 * 5) % 101) as f32 * 0.25
                                        - 3.0
                                }
                            })
                        })
                        .collect(),
                }
            })
            .collect()
    }

    fn spill_of(dir: &Path, all: &[RunSeries]) -> Spill {
        let mut spill = Spill::new(temp(dir, "series.spill").expect("a spill file"));
        for s in all {
            spill.push(s).expect("written");
        }
        spill
    }

    #[test]
    fn the_bands_read_in_passes_are_the_percentiles_of_all_runs_in_memory() {
        // The spill is read one grid point per pass, a few per pass, or all at once; each
        // must give exactly (to the bit) the percentiles of the values held in memory, the
        // k-th point of every run that has one, NaN left out: the bands of a million runs
        // are then those of the old in-memory figure.
        let all = series(300);
        let dir = tempfile::tempdir().expect("a temporary folder");
        let spill = spill_of(dir.path(), &all).finish().expect("finished");
        let points = all.iter().map(|s| s.times_s.len()).max().unwrap_or(0);
        assert_eq!(points, 12);
        let expect: Vec<Vec<[f64; 5]>> = (0..6)
            .map(|c| {
                (0..points)
                    .map(|k| {
                        let mut v: Vec<f64> = all
                            .iter()
                            .filter_map(|s| s.values.get(k).map(|x| f64::from(x[c])))
                            .filter(|x| x.is_finite())
                            .collect();
                        v.sort_by(f64::total_cmp);
                        [5.0, 25.0, 50.0, 75.0, 95.0].map(|p| percentile(&v, p))
                    })
                    .collect()
            })
            .collect();
        // 300 runs x 24 bytes: 7,200 bytes is one point a pass, 30,000 four, 1 MB all.
        for pass_bytes in [1, 7_200, 30_000, 1 << 20] {
            let q = quantiles(&spill, points, all.len(), pass_bytes).expect("read back");
            for c in 0..6 {
                assert_eq!(q[c].len(), points);
                for k in 0..points {
                    assert_eq!(
                        q[c][k].map(f64::to_bits),
                        expect[c][k].map(f64::to_bits),
                        "channel {c}, point {k}, {pass_bytes} bytes a pass"
                    );
                }
            }
        }
    }

    #[test]
    fn a_spill_turned_into_a_series_file_reads_back_run_for_run() {
        // A stopped whole sweep turns its spill into the series file a shard writes; read
        // back, each run with points is its series exactly, and the runs without points are
        // absent (a series file has no row for them).
        let all = series(40);
        let dir = tempfile::tempdir().expect("a temporary folder");
        let file = spill_of(dir.path(), &all)
            .into_parquet(temp(dir.path(), "series.parquet").expect("a file"))
            .expect("converted");
        let back: Vec<RunSeries> = SeriesReader::open(file.path())
            .expect("opened")
            .collect::<Result<_, _>>()
            .expect("read");
        let with_points: Vec<&RunSeries> = all.iter().filter(|s| !s.times_s.is_empty()).collect();
        assert_eq!(back.len(), with_points.len());
        for (b, a) in back.iter().zip(with_points) {
            assert_eq!(b.run, a.run);
            assert_eq!(b.times_s, a.times_s);
            let bits = |v: &[[f32; 6]]| -> Vec<[u32; 6]> {
                v.iter().map(|x| x.map(f32::to_bits)).collect()
            };
            assert_eq!(bits(&b.values), bits(&a.values), "run {}", a.run);
        }
    }
}
