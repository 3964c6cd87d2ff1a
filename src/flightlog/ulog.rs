//! PX4's ULog, through the `px4-ulog` crate: the topics a flight needs, resampled onto the
//! commands' times and converted from PX4's frames (earth north-east-down, body
//! front-right-down) to quadsim's (earth x forward, y left, z up; body x forward, z up).

use super::table::{Column, FlightLog, TableError, MAX_FILE_BYTES};
use crate::frames::EulerZyx;
use nalgebra::{Quaternion, UnitQuaternion};
use px4_ulog::full_parser::{Completeness, ParsedData, SomeVec};
use std::collections::HashMap;
use std::path::Path;

/// PX4's quadrotor-x motor order (1 front right, 2 rear left, 3 front left, 4 rear right)
/// for quadsim's rotors 1..4 (rear right, front right, front left, rear left): quadsim's
/// rotor i is PX4's motor `PX4_MOTOR[i]` (0-based).
pub const PX4_MOTOR: [usize; 4] = [3, 0, 2, 1];

/// How to read a ULog.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub struct UlogOptions {
    /// Keep the valid part of a log that ends inside a record or holds a malformed one (a
    /// card pulled while writing); without it such a log is refused (default false).
    pub keep_partial: bool,
}

with_options!(UlogOptions);

/// Why a ULog cannot be imported.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum UlogError {
    /// The file is larger than [`MAX_FILE_BYTES`].
    #[error("larger than {MAX_FILE_BYTES} bytes")]
    TooLarge,
    /// The parser refused it.
    #[error("not a ULog the parser can read: {0}")]
    Parse(String),
    /// The log is cut or damaged (and `keep_partial` is off).
    #[error("{0}; --keep-partial keeps what comes before it")]
    Incomplete(String),
    /// A topic the table needs is missing.
    #[error("{0}")]
    Missing(String),
    /// The table.
    #[error("{0}")]
    Table(#[from] TableError),
}

/// One topic instance's fields, as f64.
struct Topic {
    t_s: Vec<f64>,
    fields: HashMap<String, Vec<f64>>,
}

fn to_f64(v: &SomeVec) -> Option<Vec<f64>> {
    Some(match v {
        SomeVec::Float(x) => x.iter().map(|v| f64::from(*v)).collect(),
        SomeVec::Double(x) => x.clone(),
        SomeVec::Int8(x) => x.iter().map(|v| f64::from(*v)).collect(),
        SomeVec::UInt8(x) => x.iter().map(|v| f64::from(*v)).collect(),
        SomeVec::Int16(x) => x.iter().map(|v| f64::from(*v)).collect(),
        SomeVec::UInt16(x) => x.iter().map(|v| f64::from(*v)).collect(),
        SomeVec::Int32(x) => x.iter().map(|v| f64::from(*v)).collect(),
        SomeVec::UInt32(x) => x.iter().map(|v| f64::from(*v)).collect(),
        SomeVec::Int64(_) | SomeVec::UInt64(_) | SomeVec::Bool(_) | SomeVec::Char(_) => {
            return None
        }
    })
}

/// The instance `id` of `topic`, its timestamps in s (sorted, as PX4 writes them).
fn topic(parsed: &ParsedData, name: &str, id: u8) -> Option<Topic> {
    let instances = parsed.messages.get(name)?;
    let (_, fields) = instances.iter().find(|(m, _)| m.value() == id)?;
    let t_s: Vec<f64> = match fields.get("timestamp")? {
        SomeVec::UInt64(t) => t.iter().map(|t| *t as f64 * 1e-6).collect(),
        _ => return None,
    };
    let fields = fields
        .iter()
        .filter_map(|(k, v)| {
            to_f64(v)
                .filter(|v| v.len() == t_s.len())
                .map(|v| (k.clone(), v))
        })
        .collect();
    Some(Topic { t_s, fields })
}

/// `x` (at times `t`) at time `at`, linear between samples; NaN outside them.
fn resample(t: &[f64], x: &[f64], at: &[f64]) -> Vec<f64> {
    at.iter()
        .map(|s| {
            let k = t.partition_point(|v| v <= s);
            if k == 0 {
                return f64::NAN;
            }
            if k == t.len() {
                return if *s == t[k - 1] { x[k - 1] } else { f64::NAN };
            }
            let (t0, t1) = (t[k - 1], t[k]);
            if t1 <= t0 {
                return x[k - 1];
            }
            x[k - 1] + (x[k] - x[k - 1]) * (s - t0) / (t1 - t0)
        })
        .collect()
}

impl Topic {
    /// Field `name` at times `at`, or `None` when the topic has no such field.
    fn at(&self, name: &str, at: &[f64]) -> Option<Vec<f64>> {
        self.fields.get(name).map(|x| resample(&self.t_s, x, at))
    }

    /// True when the first four of `output[0..3]` move (a motor instance, not a spare).
    fn moves(&self, prefix: &str) -> bool {
        (0..4).all(|i| {
            self.fields
                .get(&format!("{prefix}[{i}]"))
                .is_some_and(|x| x.iter().any(|v| *v != x[0]))
        })
    }
}

/// The records that px4-ulog 0.6.1 reads without checking their length (file_reader.rs: an
/// `A` record's id and a `P` record's key are indexed as they stand), each with its type
/// letter and what it needs.
fn unchecked_record_fault(kind: u8, data: &[u8]) -> Option<&'static str> {
    match kind {
        b'A' if data.len() < 3 => Some("a subscription (A) record shorter than its 3-byte header"),
        b'P' if data
            .first()
            .is_none_or(|k| 1 + usize::from(*k) > data.len()) =>
        {
            Some("a parameter (P) record whose key runs past its end")
        }
        _ => None,
    }
}

/// Walks the records of a ULog's sections (the primary one, and any appended ones that its
/// flag-bits record points at) and refuses, by byte offset, a record that the parser would
/// index past its end (px4-ulog 0.6.1 panics there; found by the seeded damage test). A
/// file that is not a ULog, or is cut inside a record, is left to the parser to refuse.
fn guard_records(bytes: &[u8]) -> Result<(), UlogError> {
    const HEADER: usize = 16;
    let record = |at: usize| -> Option<(u8, &[u8])> {
        let size = usize::from(u16::from_le_bytes([*bytes.get(at)?, *bytes.get(at + 1)?]));
        Some((*bytes.get(at + 2)?, bytes.get(at + 3..at + 3 + size)?))
    };
    // The flag bits come first, if at all: three u64 offsets of appended data at 16..40.
    let mut sections: Vec<usize> = vec![HEADER];
    if let Some((b'B', data)) = record(HEADER) {
        for k in 0..3 {
            if let Some(o) = data.get(16 + 8 * k..24 + 8 * k) {
                let mut le = [0u8; 8];
                le.copy_from_slice(o);
                let offset = u64::from_le_bytes(le);
                if offset != 0 {
                    sections.push(usize::try_from(offset).unwrap_or(usize::MAX));
                }
            }
        }
    }
    sections.sort_unstable();
    sections.dedup();
    for (k, &start) in sections.iter().enumerate() {
        let end = sections
            .get(k + 1)
            .copied()
            .unwrap_or(bytes.len())
            .min(bytes.len());
        let mut at = start;
        while at < end {
            let Some((kind, data)) = record(at) else {
                break;
            };
            if let Some(fault) = unchecked_record_fault(kind, data) {
                return Err(UlogError::Parse(format!("{fault}, at byte {at}")));
            }
            at += 3 + data.len();
        }
    }
    Ok(())
}

/// Reads a ULog at `path` as a flight log (see the module; docs/flightlog.md has the
/// columns and their sources).
pub fn import(path: &Path, options: &UlogOptions) -> Result<FlightLog, UlogError> {
    let size = std::fs::metadata(path)
        .map_err(|e| UlogError::Parse(e.to_string()))?
        .len();
    if size > MAX_FILE_BYTES {
        return Err(UlogError::TooLarge);
    }
    let bytes = std::fs::read(path).map_err(|e| UlogError::Parse(e.to_string()))?;
    guard_records(&bytes)?;
    let name = path.to_string_lossy().into_owned();
    // The parser does not panic on any record that `guard_records` lets through (the
    // seeded damage test); should some other input still make it panic, that panic is
    // caught here and refused as this file's error. No panic hook is swapped: that is the
    // whole process's, and other threads' panics must reach it.
    let parsed = std::panic::catch_unwind(|| px4_ulog::full_parser::read_file(&name));
    let parsed = parsed
        .map_err(|_| UlogError::Parse("the parser failed on this input (a damaged record)".into()))?
        .map_err(|e| UlogError::Parse(e.to_string()))?;
    match &parsed.completeness {
        Completeness::Complete => {}
        _ if options.keep_partial => {}
        Completeness::Truncated => {
            return Err(UlogError::Incomplete(
                "the file ends inside a record (a log cut short)".into(),
            ))
        }
        Completeness::MalformedRecord(why) => {
            return Err(UlogError::Incomplete(format!("a malformed record: {why}")))
        }
    }
    let position = topic(&parsed, "vehicle_local_position", 0).ok_or_else(|| {
        UlogError::Missing("no vehicle_local_position: a flight log needs the position".into())
    })?;
    let motors = topic(&parsed, "actuator_motors", 0).filter(|t| t.moves("control"));
    let outputs = (0..8u8)
        .filter_map(|id| topic(&parsed, "actuator_outputs", id))
        .find(|t| t.moves("output"));
    // The commands' times are the table's: each is held from its row to the next, as the
    // replay holds it; the states are interpolated onto them.
    let base: &[f64] = match (&motors, &outputs) {
        (Some(m), _) => &m.t_s,
        (None, Some(o)) => &o.t_s,
        (None, None) => &position.t_s,
    };
    let t: Vec<f64> = base.to_vec();
    let mut columns: Vec<Column> = Vec::new();
    let mut push = |name: &str, values: Vec<f64>| {
        columns.push(Column {
            name: name.to_string(),
            values,
        })
    };
    if let Some(m) = &motors {
        for (i, px4) in PX4_MOTOR.iter().enumerate() {
            if let Some(v) = m.at(&format!("control[{px4}]"), &t) {
                push(&format!("throttle{}", i + 1), v);
            }
        }
    }
    if let Some(o) = &outputs {
        for (i, px4) in PX4_MOTOR.iter().enumerate() {
            if let Some(v) = o.at(&format!("output[{px4}]"), &t) {
                push(&format!("pwm{}", i + 1), v);
            }
        }
    }
    if let Some(b) = topic(&parsed, "battery_status", 0) {
        if let Some(v) = b.at("voltage_v", &t) {
            push("vbat_v", v);
        }
    }
    // Earth: north, east, down → x, -y, -z.
    for (name, sign) in [
        ("x", 1.0),
        ("y", -1.0),
        ("z", -1.0),
        ("vx", 1.0),
        ("vy", -1.0),
        ("vz", -1.0),
    ] {
        if let Some(v) = position.at(name, &t) {
            push(name, v.into_iter().map(|v| sign * v).collect());
        }
    }

    if let Some(a) = topic(&parsed, "vehicle_attitude", 0) {
        // q (w, x, y, z): body FRD → earth NED. Both frames turned by π about their x axes:
        // the same rotation with its axis's y and z negated.
        let q: Option<Vec<Vec<f64>>> = (0..4).map(|i| a.at(&format!("q[{i}]"), &t)).collect();
        if let Some(q) = q {
            let (mut qw, mut qx, mut qy, mut qz) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            let (mut roll, mut pitch, mut yaw) = (Vec::new(), Vec::new(), Vec::new());
            let rows = q[0].iter().zip(&q[1]).zip(&q[2]).zip(&q[3]);
            for (((w, x), y), z) in rows {
                let raw = Quaternion::new(*w, *x, -*y, -*z);
                let finite = raw.coords.iter().all(|v| v.is_finite()) && raw.norm() > 0.0;
                let (w, x, y, z, e) = if finite {
                    let u = UnitQuaternion::from_quaternion(raw);
                    let e = EulerZyx::from_q_earth_body(&u);
                    (u.w, u.i, u.j, u.k, [e.roll_rad, e.pitch_rad, e.yaw_rad])
                } else {
                    (f64::NAN, f64::NAN, f64::NAN, f64::NAN, [f64::NAN; 3])
                };
                qw.push(w);
                qx.push(x);
                qy.push(y);
                qz.push(z);
                roll.push(e[0]);
                pitch.push(e[1]);
                yaw.push(e[2]);
            }
            for (name, v) in [
                ("qw", qw),
                ("qx", qx),
                ("qy", qy),
                ("qz", qz),
                ("roll", roll),
                ("pitch", pitch),
                ("yaw", yaw),
            ] {
                push(name, v);
            }
        }
    }
    // Body: front, right, down → x, -y, -z.
    let rates = topic(&parsed, "vehicle_angular_velocity", 0)
        .and_then(|w| {
            (0..3)
                .map(|i| w.at(&format!("xyz[{i}]"), &t))
                .collect::<Option<Vec<_>>>()
        })
        .or_else(|| {
            let a = topic(&parsed, "vehicle_attitude", 0)?;
            ["rollspeed", "pitchspeed", "yawspeed"]
                .iter()
                .map(|f| a.at(f, &t))
                .collect::<Option<Vec<_>>>()
        });
    if let Some(w) = rates {
        for ((name, sign), v) in [("p", 1.0), ("q", -1.0), ("r", -1.0)].iter().zip(w) {
            push(name, v.into_iter().map(|v| sign * v).collect());
        }
    }
    if let Some(s) = topic(&parsed, "sensor_combined", 0) {
        let acc: Option<Vec<Vec<f64>>> = (0..3)
            .map(|i| s.at(&format!("accelerometer_m_s2[{i}]"), &t))
            .collect();
        if let Some(acc) = acc {
            for ((name, sign), v) in [("ax", 1.0), ("ay", -1.0), ("az", -1.0)].iter().zip(acc) {
                push(name, v.into_iter().map(|v| sign * v).collect());
            }
        }
    }
    Ok(FlightLog::new(t, columns)?)
}
