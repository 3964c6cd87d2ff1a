//! The Crazyflie uSD-card deck's binary log (firmware `usddeck.c`; Bitcraze's reference decoder
//! is `tools/usdlog/cfusdlog.py` in crazyflie-firmware), and its conversion to a flight log.
//!
//! The format, little-endian throughout:
//! - byte 0: the magic 0xBC; then `u16` version (1 or 2) and `u16` number of event types;
//! - per event type: `u16` id, its name (NUL-terminated), `u16` number of variables, and per
//!   variable `name(T)` (NUL-terminated), `T` a Python `struct` code (`b B h H i I q Q e f d`);
//! - records to the end: `u16` event id, the timestamp (`u32` ms in version 1, `u64` µs in
//!   version 2), then the event's variables packed without padding;
//! - the last 4 bytes: the CRC-32 (zlib's) of every byte before them.

use super::table::{Column, FlightLog, TableError};

/// Why a uSD log cannot be decoded. Offsets count bytes from the file's start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CfusdError {
    /// Too short for a header and a CRC.
    #[error("{len} bytes: too short for a uSD log (a header and a 4-byte CRC)")]
    TooShort {
        /// Its length, bytes.
        len: usize,
    },
    /// Not a uSD log.
    #[error("byte 0: 0x{found:02X} is not the uSD log's magic byte 0xBC")]
    Magic {
        /// The version byte found.
        found: u8,
    },
    /// The CRC does not match the bytes.
    #[error("the CRC-32 of bytes 0..{end} is 0x{computed:08X}, the file's last 4 bytes say 0x{stored:08X}: the file is damaged or truncated")]
    Crc {
        /// Where the checksummed bytes end.
        end: usize,
        /// The CRC-32 computed.
        computed: u32,
        /// The CRC-32 the file stores.
        stored: u32,
    },
    /// A version this decoder does not know.
    #[error("byte 1: version {0}; the uSD log has versions 1 and 2")]
    Version(u16),
    /// The bytes end inside something.
    #[error("byte {offset}: the log ends inside {what}")]
    Truncated {
        /// Byte offset in the file.
        offset: usize,
        /// What was being done.
        what: String,
    },
    /// A name that is not NUL-terminated UTF-8, or a variable without its `(T)`.
    #[error("byte {offset}: {why}")]
    BadHeader {
        /// Byte offset in the file.
        offset: usize,
        /// Why.
        why: String,
    },
    /// A record of an event type the header does not declare.
    #[error("byte {offset}: a record of event id {id}, which the header does not declare")]
    UnknownEvent {
        /// Byte offset in the file.
        offset: usize,
        /// The variable id.
        id: u16,
    },
}

/// One variable of an event type and its values (as `cfusdlog.py` gives them, as f64: every
/// integer and float the format holds is exact in f64).
#[derive(Debug, Clone, PartialEq)]
pub struct CfusdVariable {
    /// The firmware's name, `group.name` (`motor.m1`, `stateEstimate.x`).
    pub name: String,
    /// Its `struct` type code.
    pub kind: char,
    /// One value per record.
    pub values: Vec<f64>,
}

/// One event type and its records.
#[derive(Debug, Clone, PartialEq)]
pub struct CfusdEvent {
    /// The id its records carry.
    pub id: u16,
    /// Its name (`fixedFrequency`, ...).
    pub name: String,
    /// Each record's timestamp, ms (version 2's µs / 1000, as `cfusdlog.py` gives them).
    pub timestamps_ms: Vec<f64>,
    /// Its variables.
    pub variables: Vec<CfusdVariable>,
}

/// A decoded uSD log.
#[derive(Debug, Clone, PartialEq)]
pub struct CfusdLog {
    /// The format's version, 1 or 2.
    pub version: u16,
    /// The event types that have records, in the header's order (`cfusdlog.py` drops the
    /// others too).
    pub events: Vec<CfusdEvent>,
}

/// How to decode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct CfusdOptions {
    /// Refuse a log whose CRC does not match (default true). Off, a damaged log decodes as
    /// far as its records are whole, as `cfusdlog.py` does after its warning.
    pub check_crc: bool,
}

with_options!(CfusdOptions);

impl Default for CfusdOptions {
    fn default() -> Self {
        Self { check_crc: true }
    }
}

/// The byte size of a `struct` type code's value, or `None` for a code the log cannot hold.
fn size_of(kind: char) -> Option<usize> {
    Some(match kind {
        'b' | 'B' | 'c' | '?' => 1,
        'h' | 'H' | 'e' => 2,
        'i' | 'I' | 'l' | 'L' | 'f' => 4,
        'q' | 'Q' | 'd' => 8,
        _ => return None,
    })
}

/// The value of type `kind` in `b` (exactly `size_of(kind)` bytes), as f64.
fn value_of(kind: char, b: &[u8]) -> f64 {
    let a2 = || [b[0], b[1]];
    let a4 = || [b[0], b[1], b[2], b[3]];
    let a8 = || [b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]];
    match kind {
        'b' => f64::from(b[0] as i8),
        'B' | 'c' => f64::from(b[0]),
        '?' => f64::from(u8::from(b[0] != 0)),
        'h' => f64::from(i16::from_le_bytes(a2())),
        'H' => f64::from(u16::from_le_bytes(a2())),
        'e' => half::f16::from_le_bytes(a2()).to_f64(),
        'i' | 'l' => f64::from(i32::from_le_bytes(a4())),
        'I' | 'L' => f64::from(u32::from_le_bytes(a4())),
        'f' => f64::from(f32::from_le_bytes(a4())),
        // 64-bit integers as f64, as numpy's float conversion rounds them.
        'q' => i64::from_le_bytes(a8()) as f64,
        'Q' => u64::from_le_bytes(a8()) as f64,
        _ => f64::from_le_bytes(a8()),
    }
}

/// A cursor over the header and the records.
struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Bytes<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], CfusdError> {
        let end = self.at.checked_add(n).filter(|e| *e <= self.data.len());
        let Some(end) = end else {
            return Err(CfusdError::Truncated {
                offset: self.at,
                what: what.to_string(),
            });
        };
        let b = &self.data[self.at..end];
        self.at = end;
        Ok(b)
    }

    fn u16(&mut self, what: &str) -> Result<u16, CfusdError> {
        let b = self.take(2, what)?;
        Ok(u16::from_le_bytes([b[0], b[1]]))
    }

    /// A NUL-terminated UTF-8 name.
    fn name(&mut self, what: &str) -> Result<String, CfusdError> {
        let start = self.at;
        let rest = &self.data[start..];
        let Some(len) = rest.iter().position(|b| *b == 0) else {
            return Err(CfusdError::Truncated {
                offset: start,
                what: format!("{what} (no NUL ends it)"),
            });
        };
        let name = std::str::from_utf8(&rest[..len]).map_err(|e| CfusdError::BadHeader {
            offset: start,
            why: format!("{what} is not UTF-8 ({e})"),
        })?;
        self.at = start + len + 1;
        Ok(name.to_string())
    }
}

/// Decodes a uSD log's bytes.
pub fn decode(data: &[u8], options: &CfusdOptions) -> Result<CfusdLog, CfusdError> {
    if data.len() < 5 + 4 {
        return Err(CfusdError::TooShort { len: data.len() });
    }
    if data[0] != 0xBC {
        return Err(CfusdError::Magic { found: data[0] });
    }
    let end = data.len() - 4;
    if options.check_crc {
        let stored = u32::from_le_bytes([data[end], data[end + 1], data[end + 2], data[end + 3]]);
        let computed = crc32fast::hash(&data[..end]);
        if computed != stored {
            return Err(CfusdError::Crc {
                end,
                computed,
                stored,
            });
        }
    }
    // The header and records end where the CRC starts.
    let mut b = Bytes {
        data: &data[..end],
        at: 1,
    };
    let version = b.u16("the version")?;
    if version != 1 && version != 2 {
        return Err(CfusdError::Version(version));
    }
    let n_events = b.u16("the number of event types")?;
    // Event types and variables grow as the header declares them: each costs header bytes,
    // so the file's own length bounds them.
    let mut events: Vec<(CfusdEvent, usize)> = Vec::new();
    for k in 0..n_events {
        let at = b.at;
        let id = b.u16(&format!("event type {}'s id", k + 1))?;
        let name = b.name(&format!("event type {}'s name", k + 1))?;
        if events.iter().any(|(e, _)| e.id == id) {
            return Err(CfusdError::BadHeader {
                offset: at,
                why: format!("event type '{name}' has id {id}, as an earlier one does"),
            });
        }
        let n_vars = b.u16(&format!("event type '{name}''s number of variables"))?;
        let mut variables = Vec::new();
        let mut size = 0usize;
        for _ in 0..n_vars {
            let at = b.at;
            let typed = b.name(&format!("a variable name of event type '{name}'"))?;
            let chars: Vec<char> = typed.chars().collect();
            let n = chars.len();
            let kind = (n >= 4 && chars[n - 3] == '(' && chars[n - 1] == ')')
                .then(|| chars[n - 2])
                .ok_or_else(|| CfusdError::BadHeader {
                    offset: at,
                    why: format!("variable {typed:?} of event type '{name}' is not NAME(T)"),
                })?;
            let bytes = size_of(kind).ok_or_else(|| CfusdError::BadHeader {
                offset: at,
                why: format!("variable {typed:?} of event type '{name}': unknown type '{kind}'"),
            })?;
            size += bytes;
            variables.push(CfusdVariable {
                name: chars[..n - 3].iter().collect(),
                kind,
                values: Vec::new(),
            });
        }
        events.push((
            CfusdEvent {
                id,
                name,
                timestamps_ms: Vec::new(),
                variables,
            },
            size,
        ));
    }
    let stamp = if version == 1 { 4 } else { 8 };
    while b.at < end {
        let at = b.at;
        let id = b.u16("a record's event id")?;
        let Some((event, size)) = events.iter_mut().find(|(e, _)| e.id == id) else {
            return Err(CfusdError::UnknownEvent { offset: at, id });
        };
        let t = b.take(
            stamp,
            &format!("the timestamp of a '{}' record", event.name),
        )?;
        let t_ms = if version == 1 {
            f64::from(u32::from_le_bytes([t[0], t[1], t[2], t[3]]))
        } else {
            u64::from_le_bytes([t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7]]) as f64 / 1000.0
        };
        let mut fields = b.take(*size, &format!("a '{}' record", event.name))?;
        event.timestamps_ms.push(t_ms);
        for v in &mut event.variables {
            let n = size_of(v.kind).unwrap_or(8);
            let (mine, rest) = fields.split_at(n);
            v.values.push(value_of(v.kind, mine));
            fields = rest;
        }
    }
    Ok(CfusdLog {
        version,
        events: events
            .into_iter()
            .map(|(e, _)| e)
            .filter(|e| !e.timestamps_ms.is_empty())
            .collect(),
    })
}

/// Where a standard column comes from in a Crazyflie log: its firmware variable, and the
/// scale to quadsim's unit and frame. The Crazyflie's frames are quadsim's (world x forward,
/// y left, z up; body likewise), except the legacy pitch, logged with its sign inverted. Its
/// motors are numbered from the front right, clockwise seen from above (M1 front right, M2
/// rear right, M3 rear left, M4 front left); quadsim's rotors from the rear right,
/// counter-clockwise: quadsim's rotor 1 is M2, 2 is M1, 3 is M4 and 4 is M3.
pub const CRAZYFLIE_COLUMNS: &[(&str, &str, f64)] = &[
    ("pwm1", "pwm.m2_pwm", 1.0),
    ("pwm2", "pwm.m1_pwm", 1.0),
    ("pwm3", "pwm.m4_pwm", 1.0),
    ("pwm4", "pwm.m3_pwm", 1.0),
    ("vbat_v", "pm.vbatMV", 1e-3),
    ("vbat_v", "pm.vbat", 1.0),
    ("x", "stateEstimate.x", 1.0),
    ("y", "stateEstimate.y", 1.0),
    ("z", "stateEstimate.z", 1.0),
    ("qw", "stateEstimate.qw", 1.0),
    ("qx", "stateEstimate.qx", 1.0),
    ("qy", "stateEstimate.qy", 1.0),
    ("qz", "stateEstimate.qz", 1.0),
    ("roll", "stateEstimate.roll", DEG),
    ("pitch", "stateEstimate.pitch", -DEG),
    ("yaw", "stateEstimate.yaw", DEG),
    ("vx", "stateEstimate.vx", 1.0),
    ("vy", "stateEstimate.vy", 1.0),
    ("vz", "stateEstimate.vz", 1.0),
    ("p", "gyro.x", DEG),
    ("q", "gyro.y", DEG),
    ("r", "gyro.z", DEG),
    // The PID controller logs the gyro in rad/s, its pitch rate inverted like the legacy pitch.
    ("p", "controller.r_roll", 1.0),
    ("q", "controller.r_pitch", -1.0),
    ("r", "controller.r_yaw", 1.0),
    ("ax", "acc.x", G),
    ("ay", "acc.y", G),
    ("az", "acc.z", G),
];

/// Degrees to radians.
const DEG: f64 = std::f64::consts::PI / 180.0;
/// The firmware's gravity, m/s² per G (`GRAVITY_MAGNITUDE`).
const G: f64 = 9.81;

impl CfusdLog {
    /// The flight log of event type `event` (by name; `None`: the only one with records):
    /// `t` its timestamps in s, every variable under its firmware name, then the standard
    /// columns the variables give ([`CRAZYFLIE_COLUMNS`], the first source found for each).
    pub fn flight_log(&self, event: Option<&str>) -> Result<FlightLog, TableError> {
        let names = || {
            self.events
                .iter()
                .map(|e| format!("'{}' ({} records)", e.name, e.timestamps_ms.len()))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let e = match event {
            Some(name) => self.events.iter().find(|e| e.name == name).ok_or_else(|| {
                TableError::Invalid(format!(
                    "no event type '{name}' has records; the log's: {}",
                    names()
                ))
            })?,
            None => match self.events.as_slice() {
                [one] => one,
                [] => return Err(TableError::Invalid("the log has no records".into())),
                _ => {
                    return Err(TableError::Invalid(format!(
                        "the log has records of several event types: choose one ({})",
                        names()
                    )))
                }
            },
        };
        let mut columns: Vec<Column> = e
            .variables
            .iter()
            .map(|v| Column {
                name: v.name.clone(),
                values: v.values.clone(),
            })
            .collect();
        for (standard, source, scale) in CRAZYFLIE_COLUMNS {
            if columns.iter().any(|c| c.name == *standard) {
                continue;
            }
            if let Some(v) = e.variables.iter().find(|v| v.name == *source) {
                columns.push(Column {
                    name: standard.to_string(),
                    values: v.values.iter().map(|x| x * scale).collect(),
                });
            }
        }
        let t_s = e.timestamps_ms.iter().map(|t| t / 1000.0).collect();
        FlightLog::new(t_s, columns)
    }
}
