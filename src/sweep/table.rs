//! A sweep's run table, one row per run and model: as CSV, and as Parquet (arrow) with the
//! shard's identity in its key-value metadata, which `sweep merge` reads back exactly.

use super::failure::Failure;
use super::record::{RunMetrics, RunRecord, METRIC_NAMES};

crate::text::message_error!(
    /// Why a run table or series could not be written or read back (Parquet's, Arrow's or
    /// the CSV writer's message, or what in the file is not what a sweep writes).
    RunTableError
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

/// Rows per batch handed to a Parquet writer. A multiple of the writer's 1024-value
/// mini-batches (at which it checks its page and dictionary limits), so that a table written
/// a batch at a time is byte for byte the table written in one batch.
pub(super) const BATCH_ROWS: usize = 8 * 1024;

/// The run table as CSV, a row at a time: `run, model, seed, <parameters>, failed, reason,
/// <metrics>`; numbers are the shortest decimals that read back exactly, a metric that does
/// not apply is empty.
pub struct CsvTable<W: std::io::Write> {
    writer: csv::Writer<W>,
    seed: String,
}

impl<W: std::io::Write> CsvTable<W> {
    /// Writes the header of `identity`'s table into `out`.
    pub fn new(out: W, identity: &TableIdentity) -> Result<Self, RunTableError> {
        let mut writer = csv::Writer::from_writer(out);
        let mut header = vec!["run".to_string(), "model".into(), "seed".into()];
        header.extend(identity.parameters.iter().cloned());
        header.extend(["failed".into(), "reason".into()]);
        header.extend(METRIC_NAMES.iter().map(|s| s.to_string()));
        writer.write_record(&header).map_err(|e| e.to_string())?;
        Ok(Self {
            writer,
            seed: identity.seed.to_string(),
        })
    }

    /// Appends `r`.
    pub fn push(&mut self, r: &RunRecord) -> Result<(), RunTableError> {
        let cell = |x: f64| {
            if x.is_nan() {
                String::new()
            } else {
                format_number(x)
            }
        };
        let mut rec = vec![
            r.run.to_string(),
            r.model.name().to_string(),
            self.seed.clone(),
        ];
        rec.extend(r.params.iter().map(|x| cell(*x)));
        rec.push(if r.failed() { "1" } else { "0" }.into());
        rec.push(r.reason().to_string());
        rec.extend(r.metrics.values().iter().map(|x| cell(*x)));
        Ok(self.writer.write_record(&rec).map_err(|e| e.to_string())?)
    }

    /// Flushes and returns the output.
    pub fn finish(self) -> Result<W, RunTableError> {
        Ok(self.writer.into_inner().map_err(|e| e.to_string())?)
    }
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

/// The run table as Parquet (snappy), with the identity in the key-value metadata, written
/// [`BATCH_ROWS`] rows at a time.
pub struct ParquetTable<W: std::io::Write + Send> {
    writer: ArrowWriter<W>,
    schema: Arc<Schema>,
    seed: u64,
    parameters: usize,
    rows: Vec<RunRecord>,
}

impl<W: std::io::Write + Send> ParquetTable<W> {
    /// A table of `identity`'s sweep into `out`.
    pub fn new(out: W, identity: &TableIdentity) -> Result<Self, RunTableError> {
        let schema = Arc::new(schema(identity));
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
        let writer =
            ArrowWriter::try_new(out, schema.clone(), Some(props)).map_err(|e| e.to_string())?;
        Ok(Self {
            writer,
            schema,
            seed: identity.seed,
            parameters: identity.parameters.len(),
            rows: Vec::with_capacity(BATCH_ROWS),
        })
    }

    /// Appends `r`.
    pub fn push(&mut self, r: RunRecord) -> Result<(), RunTableError> {
        self.rows.push(r);
        if self.rows.len() == BATCH_ROWS {
            self.flush()?;
        }
        Ok(())
    }

    fn flush(&mut self) -> Result<(), RunTableError> {
        if self.rows.is_empty() {
            return Ok(());
        }
        let rows = &self.rows;
        let mut columns: Vec<ArrayRef> = vec![
            Arc::new(UInt64Array::from_iter_values(rows.iter().map(|r| r.run))),
            Arc::new(StringArray::from_iter_values(
                rows.iter().map(|r| r.model.name()),
            )),
            Arc::new(UInt64Array::from_iter_values(
                rows.iter().map(|_| self.seed),
            )),
        ];
        for j in 0..self.parameters {
            columns.push(Arc::new(Float64Array::from_iter_values(
                rows.iter()
                    .map(|r| r.params.get(j).copied().unwrap_or(f64::NAN)),
            )));
        }
        columns.push(Arc::new(BooleanArray::from(
            rows.iter().map(|r| r.failed()).collect::<Vec<_>>(),
        )));
        columns.push(Arc::new(StringArray::from_iter_values(
            rows.iter().map(|r| r.reason()),
        )));
        for j in 0..METRIC_NAMES.len() {
            columns.push(Arc::new(Float64Array::from_iter_values(
                rows.iter().map(|r| r.metrics.values()[j]),
            )));
        }
        let batch =
            RecordBatch::try_new(self.schema.clone(), columns).map_err(|e| e.to_string())?;
        self.writer.write(&batch).map_err(|e| e.to_string())?;
        self.rows.clear();
        Ok(())
    }

    /// Writes the rest and the footer, and returns the output.
    pub fn finish(mut self) -> Result<W, RunTableError> {
        self.flush()?;
        Ok(self.writer.into_inner().map_err(|e| e.to_string())?)
    }
}

/// A run table written by [`ParquetTable`] (a sweep's or a shard's), read a batch at a time:
/// its identity, then its rows in order.
pub struct TableReader {
    /// What the table says of its sweep.
    pub identity: TableIdentity,
    reader: parquet::arrow::arrow_reader::ParquetRecordBatchReader,
    names: Vec<String>,
    failed_at: usize,
    rows: std::collections::VecDeque<RunRecord>,
}

impl TableReader {
    /// Opens the table at `path` and reads its identity.
    pub fn open(path: &std::path::Path) -> Result<Self, RunTableError> {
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
        let names: Vec<String> = builder
            .schema()
            .fields()
            .iter()
            .map(|f| f.name().clone())
            .collect();
        let failed_at = names
            .iter()
            .position(|n| n == "failed")
            .filter(|at| *at >= 3 && names.len() == at + 2 + METRIC_NAMES.len())
            .ok_or("not a quadsim run table: its columns are not run, model, seed, the parameters, failed, reason and the metrics")?;
        let identity = TableIdentity {
            sweep_sha256: get("sweep_sha256")?,
            version: get("version")?,
            name: get("name")?,
            seed: num("seed")?,
            runs: num("runs")?,
            shard: (k, n),
            parameters: names[3..failed_at].to_vec(),
        };
        Ok(Self {
            identity,
            reader: builder.build().map_err(|e| e.to_string())?,
            names,
            failed_at,
            rows: Default::default(),
        })
    }

    fn read_batch(&mut self, batch: &RecordBatch) -> Result<(), String> {
        let (names, failed_at) = (&self.names, self.failed_at);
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
            self.rows.push_back(RunRecord {
                run: runs[r],
                model,
                params: params.iter().map(|c| c[r]).collect(),
                failure: failed[r].then(|| Failure::from_reason(reasons[r].clone())),
                metrics: RunMetrics::from_values(std::array::from_fn(|j| metrics[j][r])),
            });
        }
        Ok(())
    }

    /// The run column alone, in order (for `--resume`, which skips these runs).
    pub fn runs(path: &std::path::Path) -> Result<Vec<u64>, RunTableError> {
        let mut t = Self::open(path)?;
        let mut runs = Vec::new();
        for batch in t.reader.by_ref() {
            let batch = batch.map_err(|e| e.to_string())?;
            let a = batch
                .column(0)
                .as_any()
                .downcast_ref::<UInt64Array>()
                .ok_or("column run is not u64")?;
            runs.extend(a.values().iter());
        }
        Ok(runs)
    }
}

impl Iterator for TableReader {
    type Item = Result<RunRecord, RunTableError>;
    fn next(&mut self) -> Option<Self::Item> {
        while self.rows.is_empty() {
            match self.reader.next()? {
                Ok(batch) => {
                    if let Err(e) = self.read_batch(&batch) {
                        return Some(Err(e.into()));
                    }
                }
                Err(e) => return Some(Err(e.to_string().into())),
            }
        }
        self.rows.pop_front().map(Ok)
    }
}

/// Reads a whole run table written by `ParquetTable` (a sweep's or a shard's) from
/// `path`: its identity and rows.
pub fn read_table_parquet(
    path: &std::path::Path,
) -> Result<(TableIdentity, Vec<RunRecord>), RunTableError> {
    let mut t = TableReader::open(path)?;
    let rows = t.by_ref().collect::<Result<Vec<_>, _>>()?;
    Ok((t.identity, rows))
}
