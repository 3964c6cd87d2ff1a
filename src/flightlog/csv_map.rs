//! Any CSV log, through a small TOML map: which column is the time, and which columns are
//! standard columns, in which unit and frame.
//!
//! ```toml
//! [time]
//! column = "timestamp"    # the CSV's time column
//! unit = "us"             # s | ms | us | ns
//!
//! [[column]]
//! name = "z"              # a standard column (docs/flightlog.md)
//! from = "pos_d"          # the CSV's column
//! unit = "mm"             # its unit, converted to the standard one
//! frame = "ned"           # optional: "ned" for earth NED / body FRD (PX4's); default quadsim's
//! ```

use super::table::{
    open_bounded, standard_names, Column, FlightLog, TableError, MAX_COLUMNS, MAX_ROWS,
};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A CSV log's map.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CsvMap {
    /// The time column.
    pub time: TimeMap,
    /// The standard columns the CSV has.
    #[serde(default, rename = "column")]
    pub columns: Vec<ColumnMap>,
}

/// The `[time]` table.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TimeMap {
    /// The CSV's column.
    pub column: String,
    /// `s`, `ms`, `us` or `ns` (default `s`).
    #[serde(default = "seconds")]
    pub unit: String,
}

fn seconds() -> String {
    "s".into()
}

/// One `[[column]]`.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ColumnMap {
    /// The standard column it becomes.
    pub name: String,
    /// The CSV's column.
    pub from: String,
    /// Its unit (default the standard one).
    pub unit: Option<String>,
    /// `"quadsim"` (default: earth x forward, y left, z up; body x forward, y left, z up) or
    /// `"ned"` (earth north-east-down, body forward-right-down): `ned` negates the y and z
    /// components, pitch and yaw, and qy and qz (a half turn about x takes one to the other).
    pub frame: Option<String>,
}

/// Why a CSV map or its CSV cannot be imported.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {why}")]
pub struct CsvMapError {
    /// The map or the CSV.
    pub path: PathBuf,
    /// What is wrong, and where.
    pub why: String,
}

/// What a standard column measures, for its units.
fn quantity(name: &str) -> &'static str {
    match name {
        "x" | "y" | "z" => "length",
        "vx" | "vy" | "vz" => "speed",
        "roll" | "pitch" | "yaw" => "angle",
        "p" | "q" | "r" => "rate",
        "ax" | "ay" | "az" => "acceleration",
        "vbat_v" => "voltage",
        n if n.starts_with("omega") => "rotor speed",
        n if n.starts_with("throttle") => "throttle",
        _ => "raw",
    }
}

/// The factor from `unit` to the standard unit of a `quantity`, with the units known.
fn scale(quantity: &str, unit: &str) -> Result<f64, String> {
    let units: &[(&str, f64)] = match quantity {
        "length" => &[("m", 1.0), ("cm", 0.01), ("mm", 0.001)],
        "speed" => &[("m/s", 1.0), ("cm/s", 0.01), ("mm/s", 0.001)],
        "angle" => &[("rad", 1.0), ("deg", std::f64::consts::PI / 180.0)],
        "rate" => &[("rad/s", 1.0), ("deg/s", std::f64::consts::PI / 180.0)],
        "acceleration" => &[("m/s^2", 1.0), ("g", 9.80665)],
        "voltage" => &[("V", 1.0), ("mV", 0.001)],
        "rotor speed" => &[("rad/s", 1.0), ("rpm", std::f64::consts::PI / 30.0)],
        "throttle" => &[("fraction", 1.0), ("percent", 0.01)],
        _ => &[("raw", 1.0)],
    };
    units
        .iter()
        .find(|(u, _)| *u == unit)
        .map(|(_, s)| *s)
        .ok_or_else(|| {
            format!(
                "unit {unit:?} is not one of a {quantity}'s: {}",
                units.iter().map(|(u, _)| *u).collect::<Vec<_>>().join(", ")
            )
        })
}

/// The components a half turn about x negates (NED/FRD to quadsim's frames).
const NED_NEGATED: &[&str] = &[
    "y", "z", "vy", "vz", "pitch", "yaw", "qy", "qz", "q", "r", "ay", "az",
];

impl CsvMap {
    /// Reads and checks a map file.
    pub fn read(path: &Path) -> Result<Self, CsvMapError> {
        let err = |why: String| CsvMapError {
            path: path.to_path_buf(),
            why,
        };
        let text = crate::text::read_text_file(path).map_err(|e| err(e.to_string()))?;
        let map: Self =
            toml::from_str(&text).map_err(|e| err(e.to_string().trim_end().to_string()))?;
        let standard = standard_names();
        if !["s", "ms", "us", "ns"].contains(&map.time.unit.as_str()) {
            return Err(err(format!(
                "time.unit: {:?} is not one of s, ms, us, ns",
                map.time.unit
            )));
        }
        for (k, c) in map.columns.iter().enumerate() {
            let key = format!("column[{}]", k + 1);
            if !standard.contains(&c.name) {
                return Err(err(format!(
                    "{key}.name: '{}' is not a standard column; they are: {}",
                    c.name,
                    standard.join(", ")
                )));
            }
            if map.columns[..k].iter().any(|o| o.name == c.name) {
                return Err(err(format!("{key}.name: '{}' is mapped twice", c.name)));
            }
            if let Some(u) = &c.unit {
                scale(quantity(&c.name), u).map_err(|w| err(format!("{key}.unit: {w}")))?;
            }
            match c.frame.as_deref() {
                None | Some("quadsim") | Some("ned") => {}
                Some(f) => {
                    return Err(err(format!(
                        "{key}.frame: {f:?} is not \"quadsim\" or \"ned\""
                    )))
                }
            }
        }
        Ok(map)
    }

    /// Imports the CSV at `path` with this map: `t` from the time column (in s), each mapped
    /// column converted to its standard unit and frame, then every other column of numbers
    /// under its own name. Columns holding anything but numbers (a flight mode's name, ...)
    /// are left out, as is a column whose name a mapped standard column takes; their names are
    /// returned beside the log.
    pub fn import(&self, path: &Path) -> Result<(FlightLog, Vec<String>), CsvMapError> {
        let err = |why: String| CsvMapError {
            path: path.to_path_buf(),
            why,
        };
        let file = open_bounded(path).map_err(|e| match e {
            TableError::File { why, .. } => err(why),
            other => err(other.to_string()),
        })?;
        let mut r = csv::ReaderBuilder::new()
            .has_headers(true)
            .from_reader(file);
        let header: Vec<String> = r
            .headers()
            .map_err(|e| err(format!("line 1: {e}")))?
            .iter()
            .map(|h| h.trim().to_string())
            .collect();
        if header.len() > MAX_COLUMNS + 1 {
            return Err(err(format!(
                "line 1: {} columns: a flight log holds at most {MAX_COLUMNS}",
                header.len()
            )));
        }
        let find = |name: &str, key: &str| {
            header.iter().position(|h| h == name).ok_or_else(|| {
                err(format!(
                    "line 1: no column '{name}' (the map's {key}); the CSV's: {}",
                    header.join(", ")
                ))
            })
        };
        let time = find(&self.time.column, "time.column")?;
        let sources: Vec<usize> = self
            .columns
            .iter()
            .enumerate()
            .map(|(k, c)| find(&c.from, &format!("column[{}].from", k + 1)))
            .collect::<Result<_, _>>()?;
        // Every column's values (NaN for an empty field), and whether it held a non-number.
        let mut values: Vec<Vec<f64>> = vec![Vec::new(); header.len()];
        let mut text = vec![false; header.len()];
        for (k, record) in r.records().enumerate() {
            let line = k + 2;
            let record = record.map_err(|e| err(format!("line {line}: {e}")))?;
            if values[0].len() == MAX_ROWS {
                return Err(err(format!(
                    "line {line}: more than {MAX_ROWS} rows, the most a flight log holds"
                )));
            }
            for (j, field) in record.iter().enumerate() {
                let field = field.trim();
                let v = if field.is_empty() {
                    f64::NAN
                } else {
                    match field.parse::<f64>() {
                        Ok(v) => v,
                        Err(_) if j == time || sources.contains(&j) => {
                            return Err(err(format!(
                                "line {line}, column '{}': {field:?} is not a number",
                                header[j]
                            )))
                        }
                        Err(_) => {
                            text[j] = true;
                            f64::NAN
                        }
                    }
                };
                values[j].push(v);
            }
        }
        let per_s = match self.time.unit.as_str() {
            "ms" => 1e-3,
            "us" => 1e-6,
            "ns" => 1e-9,
            _ => 1.0,
        };
        let t_s: Vec<f64> = values[time].iter().map(|t| t * per_s).collect();
        if let Some(k) = t_s.iter().position(|t| t.is_nan()) {
            return Err(err(format!(
                "line {}, column '{}': the time is missing",
                k + 2,
                header[time]
            )));
        }
        let mut columns = Vec::new();
        for (c, &j) in self.columns.iter().zip(&sources) {
            let mut s = match &c.unit {
                Some(u) => scale(quantity(&c.name), u).map_err(&err)?,
                None => 1.0,
            };
            if c.frame.as_deref() == Some("ned") && NED_NEGATED.contains(&c.name.as_str()) {
                s = -s;
            }
            columns.push(Column {
                name: c.name.clone(),
                values: values[j].iter().map(|v| v * s).collect(),
            });
        }
        let mut skipped = Vec::new();
        for (j, name) in header.iter().enumerate() {
            if j == time {
                continue;
            }
            // Text, or a name that a mapped standard column takes.
            if text[j] || columns.iter().any(|c| c.name == *name) {
                skipped.push(name.clone());
                continue;
            }
            columns.push(Column {
                name: name.clone(),
                values: std::mem::take(&mut values[j]),
            });
        }
        let log = FlightLog::new(t_s, columns).map_err(|e| err(e.to_string()))?;
        Ok((log, skipped))
    }
}
