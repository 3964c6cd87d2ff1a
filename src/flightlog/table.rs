//! The flight-log table: `t` and named columns of numbers, read and written as CSV (or
//! Parquet, with the `parquet` feature), chosen by the file's extension.

use crate::text::format_number;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The most rows a flight log holds: 10 million (about 28 hours at 100 Hz). A file with more
/// is refused before its rows are read into memory.
pub const MAX_ROWS: usize = 10_000_000;

/// The most columns a flight log holds.
pub const MAX_COLUMNS: usize = 1_000;

/// The largest flight-log or raw log file read, bytes (1 GiB).
pub const MAX_FILE_BYTES: u64 = 1 << 30;

/// The standard columns, with their units and frames (quadsim's: earth x forward, y left, z
/// up; body x forward, y left, z up). A log holds any of them; the importers add those its
/// source has, beside the source's own columns.
pub const STANDARD_COLUMNS: &[(&str, &str)] = &[
    ("throttle1", "rotor 1 command as the models' throttle, 0 to 1 (likewise throttle2..4)"),
    ("omega1", "rotor 1 speed, rad/s (likewise omega2..4)"),
    ("pwm1", "rotor 1 raw command, as logged, for the airframe's command map (likewise pwm2..4)"),
    ("vbat_v", "battery voltage, V"),
    ("x", "position, earth frame, m (likewise y, z)"),
    ("qw", "attitude quaternion earth <- body, scalar first (qw qx qy qz)"),
    ("roll", "Z-Y-X Euler angles, rad (roll pitch yaw)"),
    ("vx", "velocity, earth frame, m/s (likewise vy, vz)"),
    ("p", "angular rates, body frame, rad/s (p q r)"),
    ("ax", "specific force (acceleration less gravity, as an accelerometer reads it), body frame, m/s^2 (likewise ay, az)"),
];

/// Every standard column's name, in the table's order.
pub fn standard_names() -> Vec<String> {
    let mut v = Vec::new();
    for prefix in ["throttle", "omega", "pwm"] {
        v.extend((1..=4).map(|i| format!("{prefix}{i}")));
    }
    for n in [
        "vbat_v", "x", "y", "z", "qw", "qx", "qy", "qz", "roll", "pitch", "yaw", "vx", "vy", "vz",
        "p", "q", "r", "ax", "ay", "az",
    ] {
        v.push(n.to_string());
    }
    v
}

/// The rule of every importer of a known schema (NanoBench, the IDSIA benchmark): the log of
/// `raw` at times `t_s`, with the standard columns of `map` (standard name, source column,
/// scale; each value through `value(source, v)`, which may mark a code as missing), then
/// every other column of `raw` under its own name or `rename`'s. A source `map` names that
/// `raw` lacks is refused as not a `schema` log, with `hint`.
pub(crate) fn mapped(
    raw: &FlightLog,
    t_s: Vec<f64>,
    map: &[(&str, &str, f64)],
    rename: &[(&str, &str)],
    value: impl Fn(&str, f64) -> f64,
    schema: &str,
    hint: &str,
) -> Result<FlightLog, TableError> {
    let missing: Vec<&str> = map
        .iter()
        .filter(|(_, source, _)| raw.column(source).is_none())
        .map(|(_, source, _)| *source)
        .collect();
    if !missing.is_empty() {
        return Err(TableError::Invalid(format!(
            "not {schema}: no column {} ({hint})",
            missing.join(", ")
        )));
    }
    let mut columns: Vec<Column> = map
        .iter()
        .map(|(standard, source, scale)| Column {
            name: standard.to_string(),
            values: raw
                .column(source)
                .unwrap_or_default()
                .iter()
                .map(|v| value(source, *v) * scale)
                .collect(),
        })
        .collect();
    for c in raw.columns() {
        let name = rename
            .iter()
            .find(|(from, _)| *from == c.name)
            .map_or(c.name.as_str(), |(_, to)| to);
        if !columns.iter().any(|s| s.name == name) {
            columns.push(Column {
                name: name.to_string(),
                values: c.values.clone(),
            });
        }
    }
    FlightLog::new(t_s, columns)
}

/// Reads the table at `path` and maps it with `from_table`, a schema's rule, its errors
/// naming the file.
pub(crate) fn read_mapped(
    path: &Path,
    from_table: impl Fn(&FlightLog) -> Result<FlightLog, TableError>,
) -> Result<FlightLog, TableError> {
    let raw = FlightLog::read(path)?;
    from_table(&raw).map_err(|e| match e {
        TableError::Invalid(why) => TableError::File {
            path: path.to_path_buf(),
            why,
        },
        e => e,
    })
}

/// One column: its name and a value per row (NaN where the row has none).
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Its name (`x`, `motor.m1`, ...).
    pub name: String,
    /// One value per row.
    pub values: Vec<f64>,
}

/// A flight log: time and columns of numbers, one row per sample.
#[derive(Debug, Clone, PartialEq)]
pub struct FlightLog {
    t_s: Vec<f64>,
    columns: Vec<Column>,
}

/// Why a flight log cannot be built, read or written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TableError {
    /// A problem with the table itself (its shape, a name, a time).
    #[error("{0}")]
    Invalid(String),
    /// A file's problem, with where.
    #[error("{path}: {why}")]
    File {
        /// The file.
        path: PathBuf,
        /// Why.
        why: String,
    },
}

impl FlightLog {
    /// A log of times `t_s` (s, finite and strictly increasing) and `columns` (each one value
    /// per time, names unique, non-empty, not `t`).
    pub fn new(t_s: Vec<f64>, columns: Vec<Column>) -> Result<Self, TableError> {
        let bad = |why: String| Err(TableError::Invalid(why));
        if t_s.len() > MAX_ROWS {
            return bad(format!(
                "{} rows: a flight log holds at most {MAX_ROWS}",
                t_s.len()
            ));
        }
        if columns.len() > MAX_COLUMNS {
            return bad(format!(
                "{} columns: a flight log holds at most {MAX_COLUMNS}",
                columns.len()
            ));
        }
        if let Some(k) = t_s.iter().position(|t| !t.is_finite()) {
            return bad(format!(
                "t at row {}: {} is not a finite time",
                k + 1,
                t_s[k]
            ));
        }
        if let Some(k) = t_s.windows(2).position(|w| w[1] <= w[0]) {
            return bad(format!(
                "t at row {}: {} s does not come after {} s (times must increase)",
                k + 2,
                t_s[k + 1],
                t_s[k]
            ));
        }
        let mut names: Vec<&str> = vec!["t"];
        for c in &columns {
            if c.name.is_empty() || c.name.trim() != c.name || c.name.contains(['\n', '\r']) {
                return bad(format!("column name {:?}: must be non-empty, without surrounding spaces or line breaks", c.name));
            }
            if names.contains(&c.name.as_str()) {
                return bad(format!("column '{}' appears twice", c.name));
            }
            if c.values.len() != t_s.len() {
                return bad(format!(
                    "column '{}' has {} values for {} times",
                    c.name,
                    c.values.len(),
                    t_s.len()
                ));
            }
            if let Some(k) = c.values.iter().position(|v| v.is_infinite()) {
                return bad(format!(
                    "column '{}' at row {}: {} (a missing value is empty, not infinite)",
                    c.name,
                    k + 1,
                    c.values[k]
                ));
            }
            names.push(&c.name);
        }
        Ok(Self { t_s, columns })
    }

    /// The times, s.
    pub fn t_s(&self) -> &[f64] {
        &self.t_s
    }

    /// The rows.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// Whether it has no rows.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// Every column but `t`, in order.
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// The column called `name` (`t` included).
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        if name == "t" {
            return Some(&self.t_s);
        }
        self.columns
            .iter()
            .find(|c| c.name == name)
            .map(|c| c.values.as_slice())
    }

    /// The standard columns it has, in the table's order.
    pub fn standard_columns(&self) -> Vec<String> {
        standard_names()
            .into_iter()
            .filter(|n| self.column(n).is_some())
            .collect()
    }

    /// The table as CSV: a header `t,NAME,...`, then one row per time, each number the
    /// shortest decimal that reads back to the same double, a missing value empty.
    pub fn write_csv<W: Write>(&self, out: W) -> std::io::Result<()> {
        let mut w = csv::Writer::from_writer(out);
        let header: Vec<&str> = std::iter::once("t")
            .chain(self.columns.iter().map(|c| c.name.as_str()))
            .collect();
        w.write_record(&header)?;
        let mut row: Vec<String> = Vec::with_capacity(header.len());
        for (k, t) in self.t_s.iter().enumerate() {
            row.clear();
            row.push(format_number(*t));
            for c in &self.columns {
                let v = c.values[k];
                row.push(if v.is_nan() {
                    String::new()
                } else {
                    format_number(v)
                });
            }
            w.write_record(&row)?;
        }
        w.flush()
    }

    /// Reads a CSV flight log: a header with `t` first, then numbers (an empty field is a
    /// missing value). Errors name the file and the line.
    pub fn read_csv(path: &Path) -> Result<Self, TableError> {
        let file_err = |why: String| TableError::File {
            path: path.to_path_buf(),
            why,
        };
        let file = open_bounded(path)?;
        let mut r = csv::ReaderBuilder::new()
            .has_headers(true)
            .from_reader(file);
        let header: Vec<String> = r
            .headers()
            .map_err(|e| file_err(format!("line 1: {e}")))?
            .iter()
            .map(|h| h.trim().to_string())
            .collect();
        if header.first().map(String::as_str) != Some("t") {
            return Err(file_err(format!(
                "line 1: the first column must be t (time, s), got {:?}",
                header.first().map(String::as_str).unwrap_or("")
            )));
        }
        if header.len() > MAX_COLUMNS + 1 {
            return Err(file_err(format!(
                "line 1: {} columns: a flight log holds at most {MAX_COLUMNS}",
                header.len() - 1
            )));
        }
        let mut t_s = Vec::new();
        let mut columns: Vec<Column> = header[1..]
            .iter()
            .map(|name| Column {
                name: name.clone(),
                values: Vec::new(),
            })
            .collect();
        for (k, record) in r.records().enumerate() {
            let line = k + 2;
            let record = record.map_err(|e| file_err(format!("line {line}: {e}")))?;
            if t_s.len() == MAX_ROWS {
                return Err(file_err(format!(
                    "line {line}: more than {MAX_ROWS} rows, the most a flight log holds"
                )));
            }
            let number = |j: usize, field: &str| -> Result<f64, TableError> {
                let field = field.trim();
                if field.is_empty() && j > 0 {
                    return Ok(f64::NAN);
                }
                field.parse::<f64>().map_err(|_| {
                    file_err(format!(
                        "line {line}, column '{}': {field:?} is not a number",
                        header[j]
                    ))
                })
            };
            for (j, field) in record.iter().enumerate() {
                let v = number(j, field)?;
                if j == 0 {
                    t_s.push(v);
                } else {
                    columns[j - 1].values.push(v);
                }
            }
        }
        Self::new(t_s, columns).map_err(|e| file_err(e.to_string()))
    }

    /// Writes the table to `path`, CSV or Parquet by its extension (`.csv`, `.parquet`),
    /// through a temporary file in the same folder: the file is replaced whole, or not at all.
    pub fn write(&self, path: &Path) -> Result<(), TableError> {
        let file_err = |why: String| TableError::File {
            path: path.to_path_buf(),
            why,
        };
        let format = Format::of(path).map_err(file_err)?;
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        let mut tmp = tempfile::NamedTempFile::new_in(dir)
            .map_err(|e| file_err(format!("cannot write in {}: {e}", dir.display())))?;
        match format {
            Format::Csv => self
                .write_csv(std::io::BufWriter::new(tmp.as_file_mut()))
                .map_err(|e| file_err(e.to_string()))?,
            Format::Parquet => self.write_parquet(tmp.as_file_mut()).map_err(file_err)?,
        }
        tmp.persist(path)
            .map(|_| ())
            .map_err(|e| file_err(e.error.to_string()))
    }

    /// Reads a flight log, CSV or Parquet by its extension.
    pub fn read(path: &Path) -> Result<Self, TableError> {
        let format = Format::of(path).map_err(|why| TableError::File {
            path: path.to_path_buf(),
            why,
        })?;
        match format {
            Format::Csv => Self::read_csv(path),
            Format::Parquet => Self::read_parquet(path),
        }
    }
}

/// A table file's format, by extension.
enum Format {
    Csv,
    Parquet,
}

impl Format {
    fn of(path: &Path) -> Result<Self, String> {
        match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("csv") => Ok(Self::Csv),
            Some(e) if e.eq_ignore_ascii_case("parquet") => Ok(Self::Parquet),
            _ => Err("a flight log is a .csv or a .parquet file".into()),
        }
    }
}

/// Opens `path` for reading, refusing a file larger than [`MAX_FILE_BYTES`].
pub(crate) fn open_bounded(path: &Path) -> Result<std::fs::File, TableError> {
    let file_err = |why: String| TableError::File {
        path: path.to_path_buf(),
        why,
    };
    let file = std::fs::File::open(path).map_err(|e| file_err(e.to_string()))?;
    let len = file.metadata().map_err(|e| file_err(e.to_string()))?.len();
    if len > MAX_FILE_BYTES {
        return Err(file_err(format!(
            "{len} bytes: the largest file read is {MAX_FILE_BYTES} bytes"
        )));
    }
    Ok(file)
}

#[cfg(feature = "parquet")]
mod parquet_io {
    use super::{open_bounded, Column, FlightLog, TableError, MAX_COLUMNS, MAX_ROWS};
    use arrow_array::{Array, ArrayRef, Float64Array, RecordBatch};
    use arrow_schema::{DataType, Field, Schema};
    use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
    use parquet::arrow::ArrowWriter;
    use std::path::Path;
    use std::sync::Arc;

    impl FlightLog {
        /// The table as Parquet: a `t` column and one per column, all float64, a missing
        /// value null.
        pub(super) fn write_parquet(&self, out: &mut std::fs::File) -> Result<(), String> {
            let fields: Vec<Field> = std::iter::once(Field::new("t", DataType::Float64, false))
                .chain(
                    self.columns
                        .iter()
                        .map(|c| Field::new(&c.name, DataType::Float64, true)),
                )
                .collect();
            let schema = Arc::new(Schema::new(fields));
            let mut arrays: Vec<ArrayRef> = vec![Arc::new(Float64Array::from(self.t_s.clone()))];
            for c in &self.columns {
                let values: Float64Array = c
                    .values
                    .iter()
                    .map(|v| (!v.is_nan()).then_some(*v))
                    .collect();
                arrays.push(Arc::new(values));
            }
            let batch = RecordBatch::try_new(schema.clone(), arrays).map_err(|e| e.to_string())?;
            let mut w = ArrowWriter::try_new(out, schema, None).map_err(|e| e.to_string())?;
            w.write(&batch).map_err(|e| e.to_string())?;
            w.close().map(|_| ()).map_err(|e| e.to_string())
        }

        /// Reads a Parquet flight log: `t` first, every column a float (or an integer, read
        /// as a float), a null a missing value.
        pub(super) fn read_parquet(path: &Path) -> Result<Self, TableError> {
            let file_err = |why: String| TableError::File {
                path: path.to_path_buf(),
                why,
            };
            let file = open_bounded(path)?;
            let builder = ParquetRecordBatchReaderBuilder::try_new(file)
                .map_err(|e| file_err(e.to_string()))?;
            let rows = builder.metadata().file_metadata().num_rows();
            if rows < 0 || rows as u64 > MAX_ROWS as u64 {
                return Err(file_err(format!(
                    "{rows} rows: a flight log holds at most {MAX_ROWS}"
                )));
            }
            let schema = builder.schema().clone();
            let names: Vec<String> = schema.fields().iter().map(|f| f.name().clone()).collect();
            if names.first().map(String::as_str) != Some("t") {
                return Err(file_err("the first column must be t (time, s)".into()));
            }
            if names.len() > MAX_COLUMNS + 1 {
                return Err(file_err(format!(
                    "{} columns: a flight log holds at most {MAX_COLUMNS}",
                    names.len() - 1
                )));
            }
            let reader = builder.build().map_err(|e| file_err(e.to_string()))?;
            let mut values: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
            for batch in reader {
                let batch = batch.map_err(|e| file_err(e.to_string()))?;
                for (j, array) in batch.columns().iter().enumerate() {
                    let floats = arrow::cast(array, &names[j]).map_err(file_err)?;
                    for k in 0..floats.len() {
                        values[j].push(if floats.is_null(k) {
                            f64::NAN
                        } else {
                            floats.value(k)
                        });
                    }
                }
            }
            let mut values = values.into_iter();
            let t_s = values.next().unwrap_or_default();
            if t_s.iter().any(|t| t.is_nan()) {
                return Err(file_err("t has a missing value".into()));
            }
            let columns = names[1..]
                .iter()
                .zip(values)
                .map(|(name, values)| Column {
                    name: name.clone(),
                    values,
                })
                .collect();
            FlightLog::new(t_s, columns).map_err(|e| file_err(e.to_string()))
        }
    }

    mod arrow {
        use arrow_array::{ArrayRef, Float64Array};
        use arrow_schema::DataType;

        /// A numeric column as float64, or why not.
        pub fn cast(array: &ArrayRef, name: &str) -> Result<Float64Array, String> {
            use arrow_array::cast::AsArray;
            use arrow_array::types::*;
            let f = |it: Vec<Option<f64>>| Float64Array::from(it);
            Ok(match array.data_type() {
                DataType::Float64 => array.as_primitive::<Float64Type>().clone(),
                DataType::Float32 => f(array
                    .as_primitive::<Float32Type>()
                    .iter()
                    .map(|v| v.map(f64::from))
                    .collect()),
                DataType::Int64 => f(array
                    .as_primitive::<Int64Type>()
                    .iter()
                    .map(|v| v.map(|x| x as f64))
                    .collect()),
                DataType::Int32 => f(array
                    .as_primitive::<Int32Type>()
                    .iter()
                    .map(|v| v.map(f64::from))
                    .collect()),
                DataType::UInt32 => f(array
                    .as_primitive::<UInt32Type>()
                    .iter()
                    .map(|v| v.map(f64::from))
                    .collect()),
                // A flag (IDSIA's `is_flying`, ...) as 0 or 1.
                DataType::Boolean => f(array
                    .as_boolean()
                    .iter()
                    .map(|v| v.map(|b| f64::from(u8::from(b))))
                    .collect()),
                DataType::UInt16 => f(array
                    .as_primitive::<UInt16Type>()
                    .iter()
                    .map(|v| v.map(f64::from))
                    .collect()),
                other => {
                    return Err(format!(
                        "column '{name}' is {other}: a flight log's columns are numbers"
                    ))
                }
            })
        }
    }
}

#[cfg(not(feature = "parquet"))]
impl FlightLog {
    fn write_parquet(&self, _out: &mut std::fs::File) -> Result<(), String> {
        Err("Parquet needs quadsim's `parquet` feature; write a .csv".into())
    }
    fn read_parquet(path: &Path) -> Result<Self, TableError> {
        Err(TableError::File {
            path: path.to_path_buf(),
            why: "Parquet needs quadsim's `parquet` feature; read a .csv".into(),
        })
    }
}
