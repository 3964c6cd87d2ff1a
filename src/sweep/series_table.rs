//! A sweep's series in Parquet: every run's trajectories (`--trajectories`) and the
//! decimated series the percentile bands are drawn from, written a chunk at a time and read
//! back for `sweep merge`.

use super::bands::{RunSamples, RunSeries};

use super::table::{RunTableError, BATCH_ROWS};
use arrow_array::{Array, ArrayRef, Float64Array, RecordBatch, StringArray, UInt64Array};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::arrow::ArrowWriter;
use parquet::file::properties::WriterProperties;
use std::sync::Arc;

/// The trajectories of a sweep's runs in long format, streamed into a Parquet file of the
/// output folder a chunk at a time: `run, model, t, x, y, z, phi, theta, psi, u, v, w, p, q,
/// r, delta1..delta4` (the CSV's units).
pub struct TrajectoryWriter {
    writer: ArrowWriter<tempfile::NamedTempFile>,
    schema: Arc<Schema>,
}

impl TrajectoryWriter {
    /// A writer into a new temporary file of `dir`.
    pub fn new(dir: &std::path::Path) -> Result<Self, RunTableError> {
        let file = crate::report::output_file_builder()
            .prefix(".quadsim-")
            .suffix(".trajectories.tmp")
            .tempfile_in(dir)
            .map_err(|e| format!("{}: {e}", dir.display()))?;
        let mut fields = vec![
            Field::new("run", DataType::UInt64, false),
            Field::new("model", DataType::Utf8, false),
        ];
        for name in crate::report::CSV_HEADER[1..].iter() {
            fields.push(Field::new(*name, DataType::Float64, false));
        }
        let schema = Arc::new(Schema::new(fields));
        let props = WriterProperties::builder()
            .set_compression(parquet::basic::Compression::SNAPPY)
            .build();
        let writer =
            ArrowWriter::try_new(file, schema.clone(), Some(props)).map_err(|e| e.to_string())?;
        Ok(Self { writer, schema })
    }

    /// Appends these runs' samples.
    pub fn write(&mut self, runs: &[RunSamples]) -> Result<(), RunTableError> {
        let mut run = Vec::new();
        let mut model = Vec::new();
        let mut cols: Vec<Vec<f64>> = vec![Vec::new(); crate::report::CSV_HEADER.len() - 1];
        for r in runs {
            for (m, s) in &r.samples {
                run.push(r.run);
                model.push(m.name());
                let mut values = vec![s.t_s];
                values.extend(s.state.to_vector().iter());
                values.extend(s.throttles);
                for (c, v) in cols.iter_mut().zip(values) {
                    c.push(v);
                }
            }
        }
        if run.is_empty() {
            return Ok(());
        }
        let mut columns: Vec<ArrayRef> = vec![
            Arc::new(UInt64Array::from(run)),
            Arc::new(StringArray::from(model)),
        ];
        columns.extend(
            cols.into_iter()
                .map(|c| Arc::new(Float64Array::from(c)) as ArrayRef),
        );
        let batch =
            RecordBatch::try_new(self.schema.clone(), columns).map_err(|e| e.to_string())?;
        Ok(self.writer.write(&batch).map_err(|e| e.to_string())?)
    }

    /// Closes the file, ready to stage in an [`OutputSet`](crate::report::OutputSet).
    pub fn finish(self) -> Result<tempfile::NamedTempFile, RunTableError> {
        Ok(self.writer.into_inner().map_err(|e| e.to_string())?)
    }
}

/// The band series of a sweep's runs (see [`crate::sweep::RunSeries`]) as Parquet, long
/// format, a run at a time: `run, t, roll_deg, pitch_deg, yaw_deg, z_m, x_m, y_m`.
pub struct SeriesWriter<W: std::io::Write + Send> {
    writer: ArrowWriter<W>,
    schema: Arc<Schema>,
    run: Vec<u64>,
    t: Vec<f64>,
    cols: [Vec<f32>; 6],
}

const SERIES_NAMES: [&str; 6] = ["roll_deg", "pitch_deg", "yaw_deg", "z_m", "x_m", "y_m"];

impl<W: std::io::Write + Send> SeriesWriter<W> {
    /// A series file into `out`.
    pub fn new(out: W) -> Result<Self, RunTableError> {
        let mut fields = vec![
            Field::new("run", DataType::UInt64, false),
            Field::new("t", DataType::Float64, false),
        ];
        fields.extend(
            SERIES_NAMES
                .iter()
                .map(|n| Field::new(*n, DataType::Float32, false)),
        );
        let schema = Arc::new(Schema::new(fields));
        let writer = ArrowWriter::try_new(out, schema.clone(), None).map_err(|e| e.to_string())?;
        Ok(Self {
            writer,
            schema,
            run: Vec::new(),
            t: Vec::new(),
            cols: Default::default(),
        })
    }

    /// Appends run `s`'s points.
    pub fn push(&mut self, s: &RunSeries) -> Result<(), RunTableError> {
        for (ti, v) in s.times_s.iter().zip(&s.values) {
            self.run.push(s.run);
            self.t.push(*ti);
            for (c, x) in self.cols.iter_mut().zip(v) {
                c.push(*x);
            }
            if self.run.len() == BATCH_ROWS {
                self.flush()?;
            }
        }
        Ok(())
    }

    fn flush(&mut self) -> Result<(), RunTableError> {
        if self.run.is_empty() {
            return Ok(());
        }
        let mut columns: Vec<ArrayRef> = vec![
            Arc::new(UInt64Array::from(std::mem::take(&mut self.run))),
            Arc::new(Float64Array::from(std::mem::take(&mut self.t))),
        ];
        for c in &mut self.cols {
            columns.push(Arc::new(arrow_array::Float32Array::from(std::mem::take(c))));
        }
        let batch =
            RecordBatch::try_new(self.schema.clone(), columns).map_err(|e| e.to_string())?;
        Ok(self.writer.write(&batch).map_err(|e| e.to_string())?)
    }

    /// Writes the rest and the footer, and returns the output.
    pub fn finish(mut self) -> Result<W, RunTableError> {
        self.flush()?;
        Ok(self.writer.into_inner().map_err(|e| e.to_string())?)
    }
}

type SeriesColumns = (UInt64Array, Float64Array, Vec<arrow_array::Float32Array>);

/// Reads what [`SeriesWriter`] wrote, a run at a time (a run without points is not in the
/// file).
pub struct SeriesReader {
    reader: parquet::arrow::arrow_reader::ParquetRecordBatchReader,
    /// The batch being read: its run, time and six value columns.
    batch: Option<SeriesColumns>,
    at: usize,
    /// The first point of the next run, read with the run before.
    held: Option<(u64, f64, [f32; 6])>,
}

impl SeriesReader {
    /// Opens the series at `path`.
    pub fn open(path: &std::path::Path) -> Result<Self, RunTableError> {
        let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
        let builder = ParquetRecordBatchReaderBuilder::try_new(file).map_err(|e| e.to_string())?;
        let names: Vec<&str> = builder
            .schema()
            .fields()
            .iter()
            .map(|f| f.name().as_str())
            .collect();
        if names.len() != 8 || names[0] != "run" || names[1] != "t" || names[2..] != SERIES_NAMES {
            return Err(format!("not a quadsim band series: its columns are {names:?}").into());
        }
        Ok(Self {
            reader: builder.build().map_err(|e| e.to_string())?,
            batch: None,
            at: 0,
            held: None,
        })
    }

    /// The next point: `(run, t, values)`.
    fn point(&mut self) -> Result<Option<(u64, f64, [f32; 6])>, RunTableError> {
        loop {
            if let Some((run, t, cols)) = &self.batch {
                if self.at < run.len() {
                    let r = self.at;
                    self.at += 1;
                    return Ok(Some((
                        run.value(r),
                        t.value(r),
                        std::array::from_fn(|c| cols[c].value(r)),
                    )));
                }
            }
            let Some(b) = self.reader.next() else {
                return Ok(None);
            };
            let b = b.map_err(|e| e.to_string())?;
            let column = |c: usize| b.column(c).as_any();
            let run = column(0)
                .downcast_ref::<UInt64Array>()
                .ok_or("run is not u64")?
                .clone();
            let t = column(1)
                .downcast_ref::<Float64Array>()
                .ok_or("t is not f64")?
                .clone();
            let mut cols = Vec::with_capacity(6);
            for c in 2..8 {
                cols.push(
                    column(c)
                        .downcast_ref::<arrow_array::Float32Array>()
                        .ok_or("a series column is not f32")?
                        .clone(),
                );
            }
            self.batch = Some((run, t, cols));
            self.at = 0;
        }
    }

    /// The next run's series, `None` at the end.
    fn next_run(&mut self) -> Result<Option<RunSeries>, RunTableError> {
        let first = match self.held.take() {
            Some(p) => p,
            None => match self.point()? {
                Some(p) => p,
                None => return Ok(None),
            },
        };
        let mut s = RunSeries {
            run: first.0,
            times_s: vec![first.1],
            values: vec![first.2],
        };
        while let Some(p) = self.point()? {
            if p.0 != s.run {
                self.held = Some(p);
                break;
            }
            s.times_s.push(p.1);
            s.values.push(p.2);
        }
        Ok(Some(s))
    }
}

impl Iterator for SeriesReader {
    type Item = Result<RunSeries, RunTableError>;
    fn next(&mut self) -> Option<Self::Item> {
        self.next_run().transpose()
    }
}
