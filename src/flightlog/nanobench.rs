//! NanoBench (Ullah and Baca, 2026): a Crazyflie 2.1's flights at 100 Hz, one CSV a flight
//! (or the Parquet subset quadsim vendors, with the same columns): Vicon position, quaternion,
//! Euler angles and velocity, the IMU, the motors' PWM, the battery, the firmware's estimate
//! and controller.

use super::table::{mapped, read_mapped, FlightLog, TableError};
use std::path::Path;

/// Degrees to radians.
/// NanoBench's unit of specific force, m/s² per g (the Crazyflie firmware's
/// `GRAVITY_MAGNITUDE`, as the uSD importer takes it).
const G: f64 = 9.81;

/// Where a standard column comes from in a NanoBench file, and the scale to quadsim's unit.
/// NanoBench's frames are quadsim's (Vicon world x forward, y left, z up; the Crazyflie's
/// body likewise); its Euler angles are Z-Y-X in degrees; `motor_motor_m1..m4` are the
/// Crazyflie's motors M1..M4, which are quadsim's rotors 2, 1, 4, 3 (as in
/// [`crate::flightlog::CRAZYFLIE_COLUMNS`]); the body rates are the IMU's gyro (the Vicon's `w*_vicon` are in
/// the world frame, differentiated, and kept under their own names).
pub const NANOBENCH_COLUMNS: &[(&str, &str, f64)] = &[
    ("pwm1", "motor_motor_m2", 1.0),
    ("pwm2", "motor_motor_m1", 1.0),
    ("pwm3", "motor_motor_m4", 1.0),
    ("pwm4", "motor_motor_m3", 1.0),
    ("vbat_v", "pwr_pm_vbat", 1.0),
    ("x", "px", 1.0),
    ("y", "py", 1.0),
    ("z", "pz", 1.0),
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
    ("p", "imu_gyro_x", 1.0),
    ("q", "imu_gyro_y", 1.0),
    ("r", "imu_gyro_z", 1.0),
    ("ax", "imu_acc_x", G),
    ("ay", "imu_acc_y", G),
    ("az", "imu_acc_z", G),
];

/// The flight log of a NanoBench file already read as a table (`t` and NanoBench's
/// columns): `t` from the first row's time (NanoBench's is the Vicon host's clock, seconds
/// since 1970), the standard columns of [`NANOBENCH_COLUMNS`], then every other column under
/// its own name (NanoBench's Euler angles in degrees give way to the standard ones in
/// radians).
pub fn from_table(raw: &FlightLog) -> Result<FlightLog, TableError> {
    let t0 = raw.t_s().first().copied().unwrap_or(0.0);
    mapped(
        raw,
        raw.t_s().iter().map(|t| t - t0).collect(),
        NANOBENCH_COLUMNS,
        &[],
        |_, v| v,
        "a NanoBench log",
        "NanoBench's CSVs have px, qw, motor_motor_m1, pwr_pm_vbat, ...",
    )
}

/// Reads a NanoBench file (`.csv` as NanoBench publishes them, or `.parquet` with the same
/// columns) as a flight log ([`from_table`]).
pub fn import(path: &Path) -> Result<FlightLog, TableError> {
    read_mapped(path, from_table)
}

#[cfg(test)]
mod tests {
    use super::super::cfusd::CRAZYFLIE_COLUMNS;
    use super::*;

    #[test]
    fn the_motor_order_is_the_crazyflie_importers() {
        // One rule for the Crazyflie's motors: NanoBench's M1..M4 go where the uSD
        // importer puts pm.m1..m4.
        for i in 1..=4 {
            let standard = format!("pwm{i}");
            let nb = NANOBENCH_COLUMNS
                .iter()
                .find(|c| c.0 == standard)
                .map(|c| c.1);
            let cf = CRAZYFLIE_COLUMNS
                .iter()
                .find(|c| c.0 == standard)
                .map(|c| c.1);
            let (Some(nb), Some(cf)) = (nb, cf) else {
                panic!("{standard} missing");
            };
            assert_eq!(
                nb.strip_prefix("motor_motor_"),
                cf.strip_prefix("pwm.").and_then(|m| m.strip_suffix("_pwm"))
            );
        }
    }
}
