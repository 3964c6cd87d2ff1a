//! A sweep's run table, one row per run and model: as CSV, and as Parquet (arrow) with the
//! shard's identity in its key-value metadata, which `sweep merge` reads back exactly.

use super::exec::{RunMetrics, RunRecord, RunSamples, RunSeries, METRIC_NAMES};

crate::text::message_error!(
    /// Why a run table or series could not be written or read back (Parquet's, Arrow's or
    /// the CSV writer's message, or what in the file is not what a sweep writes).
    TableError
);
use crate::models::ModelKind;
use crate::text::format_number;
use arrow_array::{
    Array, ArrayRef, BooleanArray, Float64Array, RecordBatch, StringArray, UInt64Array,
};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::arrow::ArrowWriter;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use std::sync::Arc;

/// What a table file says of the sweep it belongs to.
#[derive(Debug, Clone, PartialEq)]
pub struct TableIdentity {
    /// SHA-256 of the sweep file.
    pub sweep_sha256: String,
    /// quadsim's version.
    pub version: String,
    /// The sweep's name.
    pub name: String,
    /// Seed.
    pub seed: u64,
    /// Runs of the whole sweep.
    pub runs: u64,
    /// This shard, `(k, n)`; `(0, 1)` for a whole sweep.
    pub shard: (u64, u64),
    /// The varied parameters' names, in order.
    pub parameters: Vec<String>,
}

/// The run table as CSV: `run, model, seed, <parameters>, failed, reason, <metrics>`; numbers
/// are the shortest decimals that read back exactly, a metric that does not apply is empty.
pub fn table_csv(identity: &TableIdentity, rows: &[RunRecord]) -> Result<Vec<u8>, TableError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["run".to_string(), "model".into(), "seed".into()];
    header.extend(identity.parameters.iter().cloned());
    header.extend(["failed".into(), "reason".into()]);
    header.extend(METRIC_NAMES.iter().map(|s| s.to_string()));
    w.write_record(&header).map_err(|e| e.to_string())?;
    let cell = |x: f64| {
        if x.is_nan() {
            String::new()
        } else {
            format_number(x)
        }
    };
    for r in rows {
        let mut rec = vec![
            r.run.to_string(),
            r.model.name().to_string(),
            identity.seed.to_string(),
        ];
        rec.extend(r.params.iter().map(|x| cell(*x)));
        rec.push(if r.failed { "1" } else { "0" }.into());
        rec.push(r.reason.clone());
        rec.extend(r.metrics.values().iter().map(|x| cell(*x)));
        w.write_record(&rec).map_err(|e| e.to_string())?;
    }
    Ok(w.into_inner().map_err(|e| e.to_string())?)
}

fn schema(identity: &TableIdentity) -> Schema {
    let mut fields = vec![
        Field::new("run", DataType::UInt64, false),
        Field::new("model", DataType::Utf8, false),
        Field::new("seed", DataType::UInt64, false),
    ];
    fields.extend(
        identity
            .parameters
            .iter()
            .map(|p| Field::new(p, DataType::Float64, false)),
    );
    fields.push(Field::new("failed", DataType::Boolean, false));
    fields.push(Field::new("reason", DataType::Utf8, false));
    fields.extend(
        METRIC_NAMES
            .iter()
            .map(|m| Field::new(*m, DataType::Float64, false)),
    );
    Schema::new(fields)
}

/// The run table as Parquet (snappy), with the identity in the key-value metadata.
pub fn table_parquet(identity: &TableIdentity, rows: &[RunRecord]) -> Result<Vec<u8>, TableError> {
    let schema = Arc::new(schema(identity));
    let mut columns: Vec<ArrayRef> = vec![
        Arc::new(UInt64Array::from_iter_values(rows.iter().map(|r| r.run))),
        Arc::new(StringArray::from_iter_values(
            rows.iter().map(|r| r.model.name()),
        )),
        Arc::new(UInt64Array::from_iter_values(
            rows.iter().map(|_| identity.seed),
        )),
    ];
    for j in 0..identity.parameters.len() {
        columns.push(Arc::new(Float64Array::from_iter_values(
            rows.iter()
                .map(|r| r.params.get(j).copied().unwrap_or(f64::NAN)),
        )));
    }
    columns.push(Arc::new(BooleanArray::from(
        rows.iter().map(|r| r.failed).collect::<Vec<_>>(),
    )));
    columns.push(Arc::new(StringArray::from_iter_values(
        rows.iter().map(|r| r.reason.as_str()),
    )));
    for j in 0..METRIC_NAMES.len() {
        columns.push(Arc::new(Float64Array::from_iter_values(
            rows.iter().map(|r| r.metrics.values()[j]),
        )));
    }
    let batch = RecordBatch::try_new(schema.clone(), columns).map_err(|e| e.to_string())?;
    let kv = |k: &str, v: String| KeyValue::new(format!("quadsim.{k}"), v);
    let props = WriterProperties::builder()
        .set_compression(parquet::basic::Compression::SNAPPY)
        .set_key_value_metadata(Some(vec![
            kv("sweep_sha256", identity.sweep_sha256.clone()),
            kv("version", identity.version.clone()),
            kv("name", identity.name.clone()),
            kv("seed", identity.seed.to_string()),
            kv("runs", identity.runs.to_string()),
            kv(
                "shard",
                format!("{}/{}", identity.shard.0, identity.shard.1),
            ),
        ]))
        .build();
    let mut buf = Vec::new();
    let mut w = ArrowWriter::try_new(&mut buf, schema, Some(props)).map_err(|e| e.to_string())?;
    w.write(&batch).map_err(|e| e.to_string())?;
    w.close().map_err(|e| e.to_string())?;
    Ok(buf)
}

/// Reads a run table written by `table_parquet` (a sweep's or a shard's) from `path`: its identity and rows.
pub fn read_table_parquet(
    path: &std::path::Path,
) -> Result<(TableIdentity, Vec<RunRecord>), TableError> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file).map_err(|e| e.to_string())?;
    let meta = builder
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .cloned()
        .unwrap_or_default();
    let get = |k: &str| -> Result<String, String> {
        meta.iter()
            .find(|kv| kv.key == format!("quadsim.{k}"))
            .and_then(|kv| kv.value.clone())
            .ok_or_else(|| format!("not a quadsim run table: no quadsim.{k} in its metadata"))
    };
    let num = |k: &str| -> Result<u64, String> {
        get(k)?
            .parse()
            .map_err(|_| format!("quadsim.{k} is not a number"))
    };
    let shard = get("shard")?;
    let (k, n) = shard
        .split_once('/')
        .and_then(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?)))
        .ok_or_else(|| format!("quadsim.shard '{shard}' is not K/N"))?;
    let schema = builder.schema().clone();
    let names: Vec<String> = schema.fields().iter().map(|f| f.name().clone()).collect();
    let failed_at = names
        .iter()
        .position(|n| n == "failed")
        .ok_or("no 'failed' column")?;
    let parameters: Vec<String> = names[3..failed_at].to_vec();
    let identity = TableIdentity {
        sweep_sha256: get("sweep_sha256")?,
        version: get("version")?,
        name: get("name")?,
        seed: num("seed")?,
        runs: num("runs")?,
        shard: (k, n),
        parameters: parameters.clone(),
    };
    let reader = builder.build().map_err(|e| e.to_string())?;
    let mut rows = Vec::new();
    for batch in reader {
        let batch = batch.map_err(|e| e.to_string())?;
        let col = |i: usize| batch.column(i).clone();
        let u64s = |i: usize| -> Result<Vec<u64>, String> {
            col(i)
                .as_any()
                .downcast_ref::<UInt64Array>()
                .map(|a| a.values().to_vec())
                .ok_or_else(|| format!("column {} is not u64", names[i]))
        };
        let f64s = |i: usize| -> Result<Vec<f64>, String> {
            col(i)
                .as_any()
                .downcast_ref::<Float64Array>()
                .map(|a| a.values().to_vec())
                .ok_or_else(|| format!("column {} is not f64", names[i]))
        };
        let strs = |i: usize| -> Result<Vec<String>, String> {
            col(i)
                .as_any()
                .downcast_ref::<StringArray>()
                .map(|a| (0..a.len()).map(|j| a.value(j).to_string()).collect())
                .ok_or_else(|| format!("column {} is not text", names[i]))
        };
        let runs = u64s(0)?;
        let models = strs(1)?;
        let params: Vec<Vec<f64>> = (3..failed_at).map(f64s).collect::<Result<_, _>>()?;
        let failed: Vec<bool> = col(failed_at)
            .as_any()
            .downcast_ref::<BooleanArray>()
            .map(|a| (0..a.len()).map(|j| a.value(j)).collect())
            .ok_or("column failed is not boolean")?;
        let reasons = strs(failed_at + 1)?;
        let metrics: Vec<Vec<f64>> = (0..METRIC_NAMES.len())
            .map(|j| f64s(failed_at + 2 + j))
            .collect::<Result<_, _>>()?;
        for r in 0..batch.num_rows() {
            let model: ModelKind = models[r].parse().map_err(|e| format!("{e}"))?;
            let mut m = [0.0; 10];
            for (j, v) in m.iter_mut().enumerate() {
                *v = metrics[j][r];
            }
            rows.push(RunRecord {
                run: runs[r],
                model,
                params: params.iter().map(|c| c[r]).collect(),
                failed: failed[r],
                reason: reasons[r].clone(),
                metrics: RunMetrics::from_values(m),
            });
        }
    }
    Ok((identity, rows))
}

/// The trajectories of a sweep's runs in long format, streamed into a Parquet file of the
/// output folder a chunk at a time: `run, model, t, x, y, z, phi, theta, psi, u, v, w, p, q,
/// r, delta1..delta4` (the CSV's units).
pub struct TrajectoryWriter {
    writer: ArrowWriter<tempfile::NamedTempFile>,
    schema: Arc<Schema>,
}

impl TrajectoryWriter {
    /// A writer into a new temporary file of `dir`.
    pub fn new(dir: &std::path::Path) -> Result<Self, TableError> {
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
    pub fn write(&mut self, runs: &[RunSamples]) -> Result<(), TableError> {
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
    pub fn finish(self) -> Result<tempfile::NamedTempFile, TableError> {
        Ok(self.writer.into_inner().map_err(|e| e.to_string())?)
    }
}

/// The band series of a sweep's runs (see [`crate::sweep::RunSeries`]) as Parquet, long
/// format: `run, t, roll_deg, pitch_deg, yaw_deg, z_m, x_m, y_m`.
pub fn series_parquet(series: &[RunSeries]) -> Result<Vec<u8>, TableError> {
    let names = ["roll_deg", "pitch_deg", "yaw_deg", "z_m", "x_m", "y_m"];
    let mut fields = vec![
        Field::new("run", DataType::UInt64, false),
        Field::new("t", DataType::Float64, false),
    ];
    fields.extend(
        names
            .iter()
            .map(|n| Field::new(*n, DataType::Float32, false)),
    );
    let schema = Arc::new(Schema::new(fields));
    let mut run = Vec::new();
    let mut t = Vec::new();
    let mut cols: [Vec<f32>; 6] = Default::default();
    for s in series {
        for (ti, v) in s.times_s.iter().zip(&s.values) {
            run.push(s.run);
            t.push(*ti);
            for (c, x) in cols.iter_mut().zip(v) {
                c.push(*x);
            }
        }
    }
    let mut columns: Vec<ArrayRef> = vec![
        Arc::new(UInt64Array::from(run)),
        Arc::new(Float64Array::from(t)),
    ];
    for c in cols {
        columns.push(Arc::new(arrow_array::Float32Array::from(c)));
    }
    let batch = RecordBatch::try_new(schema.clone(), columns).map_err(|e| e.to_string())?;
    let mut buf = Vec::new();
    let mut w = ArrowWriter::try_new(&mut buf, schema, None).map_err(|e| e.to_string())?;
    w.write(&batch).map_err(|e| e.to_string())?;
    w.close().map_err(|e| e.to_string())?;
    Ok(buf)
}

/// Reads what [`series_parquet`] wrote.
pub fn read_series_parquet(path: &std::path::Path) -> Result<Vec<RunSeries>, TableError> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let reader = ParquetRecordBatchReaderBuilder::try_new(file)
        .map_err(|e| e.to_string())?
        .build()
        .map_err(|e| e.to_string())?;
    let mut out: Vec<RunSeries> = Vec::new();
    for batch in reader {
        let batch = batch.map_err(|e| e.to_string())?;
        let run = batch
            .column(0)
            .as_any()
            .downcast_ref::<UInt64Array>()
            .ok_or("run is not u64")?;
        let t = batch
            .column(1)
            .as_any()
            .downcast_ref::<Float64Array>()
            .ok_or("t is not f64")?;
        let cols: Vec<&arrow_array::Float32Array> = (2..8)
            .map(|c| {
                batch
                    .column(c)
                    .as_any()
                    .downcast_ref::<arrow_array::Float32Array>()
                    .ok_or("a series column is not f32")
            })
            .collect::<Result<_, _>>()?;
        for r in 0..batch.num_rows() {
            let id = run.value(r);
            if out.last().is_none_or(|s| s.run != id) {
                out.push(RunSeries {
                    run: id,
                    ..Default::default()
                });
            }
            if let Some(s) = out.last_mut() {
                s.times_s.push(t.value(r));
                s.values.push(std::array::from_fn(|c| cols[c].value(r)));
            }
        }
    }
    Ok(out)
}
