//! The `[sensors]` table: IMU, motion-capture and ESC-telemetry noise, latency and seed, between the model and
//! the controller.

use super::error::ScenarioError;
use crate::sensors::{
    EscNoise, ImuNoise, PoseNoise, SensorError, SensorOptions, MAX_LATENCY_STEPS,
};
use serde::Deserialize;
use std::path::Path;

/// The `[sensors]` table.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct SensorsSpec {
    /// Seed of the noise (default 0).
    #[serde(default)]
    pub seed: u64,
    /// Delay from measurement to controller, s, a whole number of steps (default 0).
    #[serde(default)]
    pub latency_s: f64,
    /// `[sensors.imu]` noise densities (default none).
    #[serde(default)]
    pub imu: ImuSpec,
    /// `[sensors.pose]` motion-capture noise (default none).
    #[serde(default)]
    pub pose: PoseSpec,
    /// `[sensors.esc]` ESC telemetry noise (default none).
    #[serde(default)]
    pub esc: EscSpec,
}

/// `[sensors.esc]`: ESC telemetry of the rotor speeds, default 0.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields, default)]
pub struct EscSpec {
    /// Rotor-speed noise, standard deviation per rotor, rad/s.
    pub speed_noise_std_radps: f64,
}

/// `[sensors.imu]`: noise densities and bias random walks, each default 0.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields, default)]
pub struct ImuSpec {
    /// Gyro white noise, rad/s/√Hz.
    pub gyro_noise_density_radps_per_sqrt_hz: f64,
    /// Accelerometer white noise, m/s²/√Hz.
    pub accel_noise_density_mps2_per_sqrt_hz: f64,
    /// Gyro bias random walk, rad/s²/√Hz.
    pub gyro_bias_random_walk_radps2_per_sqrt_hz: f64,
    /// Accelerometer bias random walk, m/s³/√Hz.
    pub accel_bias_random_walk_mps3_per_sqrt_hz: f64,
}

/// `[sensors.pose]`: motion-capture noise, standard deviations per axis, each default 0.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields, default)]
pub struct PoseSpec {
    /// Position, m.
    pub position_noise_std_m: f64,
    /// Attitude (a body-axes rotation vector), rad.
    pub attitude_noise_std_rad: f64,
    /// Velocity, body axes, m/s.
    pub velocity_noise_std_mps: f64,
}

impl SensorsSpec {
    /// The sensor options these keys give.
    pub fn options(&self) -> SensorOptions {
        let (i, p) = (&self.imu, &self.pose);
        SensorOptions {
            seed: self.seed,
            latency_s: self.latency_s,
            imu: ImuNoise {
                gyro_noise_density_radps_per_sqrt_hz: i.gyro_noise_density_radps_per_sqrt_hz,
                accel_noise_density_mps2_per_sqrt_hz: i.accel_noise_density_mps2_per_sqrt_hz,
                gyro_bias_random_walk_radps2_per_sqrt_hz: i
                    .gyro_bias_random_walk_radps2_per_sqrt_hz,
                accel_bias_random_walk_mps3_per_sqrt_hz: i.accel_bias_random_walk_mps3_per_sqrt_hz,
            },
            pose: PoseNoise {
                position_noise_std_m: p.position_noise_std_m,
                attitude_noise_std_rad: p.attitude_noise_std_rad,
                velocity_noise_std_mps: p.velocity_noise_std_mps,
            },
            esc: EscNoise {
                speed_noise_std_radps: self.esc.speed_noise_std_radps,
            },
        }
    }
}

/// Checks the sensor options against the step `dt_s`: noise finite and >= 0, the latency a
/// whole number of steps within the limit.
pub(crate) fn check(path: &Path, s: &SensorOptions, dt_s: f64) -> Result<(), ScenarioError> {
    s.latency_steps(dt_s).map_err(|e| match e {
        SensorError::BadNoise { key, value } => ScenarioError::invalid(
            path,
            format!("sensors.{key}"),
            format!("must be a finite number >= 0, got {value}"),
        ),
        SensorError::BadLatency { latency_s, dt_s } => ScenarioError::invalid(
            path,
            "sensors.latency_s",
            format!(
                "must be a whole number of steps of dt_s = {dt_s} s (0 to {MAX_LATENCY_STEPS} steps), got {latency_s} s"
            ),
        ),
    })?;
    Ok(())
}
