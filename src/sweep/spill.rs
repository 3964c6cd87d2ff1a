//! A whole sweep's band series spilled to a temporary file run after run, and the band
//! quantiles read back from it a pass at a time.

use super::bands::RunSeries;
use super::output_error::OutputError;
use super::plot::band_quantiles;
use super::series_table::SeriesWriter;
use crate::report::output_file_builder;
use std::path::Path;
use tempfile::NamedTempFile;

/// A new temporary file of `dir`, named for `what`.
pub(super) fn temp(dir: &Path, what: &str) -> Result<NamedTempFile, OutputError> {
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

/// The band series of a whole sweep's runs in a temporary file, run after run: the point
/// count (u32), then each point's time (f64) and six values (f32), little-endian. Written
/// and read back sequentially, at a few nanoseconds a point where a Parquet file's encoder
/// costs a few hundred.
pub(super) struct Spill {
    out: std::io::BufWriter<NamedTempFile>,
}

/// One point of a spill: its time and values.
type SpillPoint = (f64, [f32; 6]);

/// What is done with each run read back from a spill.
type EachRun<'a> = &'a mut dyn FnMut(u64, &[SpillPoint]) -> Result<(), OutputError>;

impl Spill {
    pub(super) fn new(file: NamedTempFile) -> Self {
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

    pub(super) fn push(&mut self, s: &RunSeries) -> Result<(), OutputError> {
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
    pub(super) fn finish(self) -> Result<NamedTempFile, OutputError> {
        let path = self.out.get_ref().path().to_path_buf();
        self.out.into_inner().map_err(|e| OutputError::Io {
            path,
            what: "cannot write",
            error: e.into_error(),
        })
    }

    /// Reads the spill `file` run by run, handing each run's index and points to `each`.
    pub(super) fn read(file: &NamedTempFile, each: EachRun<'_>) -> Result<(), OutputError> {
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
    pub(super) fn into_parquet(self, out: NamedTempFile) -> Result<NamedTempFile, OutputError> {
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
pub(super) fn quantiles(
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
    use crate::sweep::series_table::SeriesReader;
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
