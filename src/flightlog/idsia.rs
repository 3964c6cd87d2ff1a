//! The IDSIA nano-drone identification benchmark (Busetto et al., arXiv 2512.14450): a
//! Crazyflie 2.1 Brushless's raw flights at 100 Hz, one Parquet a flight (its repository's
//! `data/real/raw/parquets/`, on the `model_export` branch): motion capture, the body rates,
//! and the rotor speeds from DSHOT telemetry.

use super::table::{mapped, read_mapped, FlightLog, TableError};

/// One eRPM in rad/s: the benchmark's conversion (`identification/dataset.py`: six
/// electrical revolutions per mechanical one), ω = eRPM · 2π / (6 · 60).
pub const RADPS_PER_ERPM: f64 = 2.0 * std::f64::consts::PI / 360.0;

/// The telemetry's code for a speed not received.
pub const ERPM_MISSING: f64 = 65535.0;

/// Where a standard column comes from in an IDSIA raw flight, and the scale to quadsim's
/// unit. Its frames are quadsim's (motion capture world z up; the body x forward, z up); its
/// Euler angles are Z-Y-X in radians; `m1_erpm..m4_erpm` are the motors M1..M4 at (+x,-y),
/// (-x,-y), (-x,+y), (+x,+y), which are quadsim's rotors 2, 1, 4, 3.
pub const IDSIA_COLUMNS: &[(&str, &str, f64)] = &[
    ("omega1", "m2_erpm", RADPS_PER_ERPM),
    ("omega2", "m1_erpm", RADPS_PER_ERPM),
    ("omega3", "m4_erpm", RADPS_PER_ERPM),
    ("omega4", "m3_erpm", RADPS_PER_ERPM),
    ("vbat_v", "Vbat", 1.0),
    ("x", "x", 1.0),
    ("y", "y", 1.0),
    ("z", "z", 1.0),
    ("qw", "qw", 1.0),
    ("qx", "qx", 1.0),
    ("qy", "qy", 1.0),
    ("qz", "qz", 1.0),
    ("roll", "roll", 1.0),
    ("pitch", "pitch", 1.0),
    ("yaw", "yaw", 1.0),
    ("vx", "vx", 1.0),
    ("vy", "vy", 1.0),
    ("vz", "vz", 1.0),
    ("p", "wx", 1.0),
    ("q", "wy", 1.0),
    ("r", "wz", 1.0),
];

/// The benchmark's own columns that a standard name would take with another meaning: its
/// `ax ay az` (not documented as the body's specific force) are kept as `idsia_ax..az`.
const RENAMED: &[(&str, &str)] = &[("ax", "idsia_ax"), ("ay", "idsia_ay"), ("az", "idsia_az")];

/// The flight log of an IDSIA raw flight already read as a table (`t` and the benchmark's
/// columns): the standard columns of [`IDSIA_COLUMNS`] (a speed of [`ERPM_MISSING`] eRPM
/// becomes a missing value), then every other column under its own name (or
/// `idsia_ax..az`).
pub fn from_table(raw: &FlightLog) -> Result<FlightLog, TableError> {
    mapped(
        raw,
        raw.t_s().to_vec(),
        IDSIA_COLUMNS,
        RENAMED,
        |source, v| {
            if source.ends_with("_erpm") && v == ERPM_MISSING {
                f64::NAN
            } else {
                v
            }
        },
        "an IDSIA raw flight",
        "the benchmark's raw Parquets have x, qw, wx, m1_erpm, Vbat, ...",
    )
}

/// Reads an IDSIA raw flight (`.parquet`, or a `.csv` with its columns) as a flight log
/// ([`from_table`]).
pub fn import(path: &std::path::Path) -> Result<FlightLog, TableError> {
    read_mapped(path, from_table)
}
