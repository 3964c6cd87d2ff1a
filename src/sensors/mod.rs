//! What a controller sees: an IMU and a motion-capture pose, sampled every step with seeded
//! noise, delayed by a whole number of steps.
//!
//! - Gyro: `ω_meas = ω + b_g + n_g`, accelerometer: `f_meas = f + b_a + n_a`, with `f` the
//!   model's specific force ([`Model::specific_force_body_mps2`](crate::models::Model)), body
//!   axes. The white noise `n` has standard deviation `density · √(1/dt)` per axis (the
//!   density in units per √Hz, sampled at `1/dt`), and each bias walks, `b ← b + σ_b √dt ν`,
//!   from 0. These are RotorPy's `sensors/imu.py` forms.
//! - Pose (motion capture): position `p + n_p`, attitude `q ⊗ exp(n_θ)` (a body-axes rotation
//!   vector of standard deviation `σ_θ` per axis), velocity `v + n_v`.
//! - ESC telemetry: the rotor speeds `ω + n_ω`, rad/s, for a controller that reads them
//!   (the LQR with `rotor_speeds = "telemetry"`).
//! - Latency: the controller and the CSV get the reading taken `latency_s` earlier; before
//!   the first reading is that old, the first reading.
//!
//! Every channel draws from its own ChaCha8 stream of the seed (stream = channel), so the same
//! seed gives the same noise on every machine and model, and turning one channel's noise on
//! does not change another's.

use crate::frames::{wrap_pi, EulerZyx, State};
use nalgebra::{UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::collections::VecDeque;

/// The longest latency, in steps (10 s at 1 ms): the delay line holds one reading per step.
pub const MAX_LATENCY_STEPS: u64 = 10_000;

/// IMU noise (every value >= 0; default 0: a perfect IMU).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ImuNoise {
    /// Gyro white-noise density, rad/s/√Hz (default 0).
    pub gyro_noise_density_radps_per_sqrt_hz: f64,
    /// Accelerometer white-noise density, m/s²/√Hz (default 0).
    pub accel_noise_density_mps2_per_sqrt_hz: f64,
    /// Gyro bias random walk, rad/s²/√Hz (default 0).
    pub gyro_bias_random_walk_radps2_per_sqrt_hz: f64,
    /// Accelerometer bias random walk, m/s³/√Hz (default 0).
    pub accel_bias_random_walk_mps3_per_sqrt_hz: f64,
}

/// Motion-capture noise, standard deviations per axis (every value >= 0; default 0).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PoseNoise {
    /// Position, m (default 0).
    pub position_noise_std_m: f64,
    /// Attitude, as a body-axes rotation vector, rad (default 0).
    pub attitude_noise_std_rad: f64,
    /// Velocity, body axes, m/s (default 0).
    pub velocity_noise_std_mps: f64,
}

/// ESC telemetry noise (default 0: the true rotor speeds).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EscNoise {
    /// Rotor-speed noise, standard deviation per rotor, rad/s (default 0).
    pub speed_noise_std_radps: f64,
}

/// The sensors of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub struct SensorOptions {
    /// Seed of every noise stream (default 0).
    pub seed: u64,
    /// Delay from measuring to the controller, s; a whole number of steps (default 0).
    pub latency_s: f64,
    /// IMU noise (default none).
    pub imu: ImuNoise,
    /// Motion-capture noise (default none).
    pub pose: PoseNoise,
    /// ESC telemetry noise (default none).
    pub esc: EscNoise,
}

with_options!(SensorOptions);

/// Sensor options that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SensorError {
    /// A noise value is negative or not finite.
    #[error("{key} must be a finite number >= 0, got {value}")]
    BadNoise {
        /// The key at fault.
        key: &'static str,
        /// The value given.
        value: f64,
    },
    /// The latency is not a whole number of steps, or too long.
    #[error("latency_s = {latency_s} s must be a whole number (0 to {MAX_LATENCY_STEPS}) of steps of dt_s = {dt_s} s")]
    BadLatency {
        /// The latency, s.
        latency_s: f64,
        /// The models' step, s.
        dt_s: f64,
    },
}

impl SensorOptions {
    /// Checks every value; returns the latency in steps of `dt_s`.
    pub fn latency_steps(&self, dt_s: f64) -> Result<u64, SensorError> {
        let i = &self.imu;
        let p = &self.pose;
        for (key, value) in [
            (
                "imu.gyro_noise_density_radps_per_sqrt_hz",
                i.gyro_noise_density_radps_per_sqrt_hz,
            ),
            (
                "imu.accel_noise_density_mps2_per_sqrt_hz",
                i.accel_noise_density_mps2_per_sqrt_hz,
            ),
            (
                "imu.gyro_bias_random_walk_radps2_per_sqrt_hz",
                i.gyro_bias_random_walk_radps2_per_sqrt_hz,
            ),
            (
                "imu.accel_bias_random_walk_mps3_per_sqrt_hz",
                i.accel_bias_random_walk_mps3_per_sqrt_hz,
            ),
            ("pose.position_noise_std_m", p.position_noise_std_m),
            ("pose.attitude_noise_std_rad", p.attitude_noise_std_rad),
            ("pose.velocity_noise_std_mps", p.velocity_noise_std_mps),
            ("esc.speed_noise_std_radps", self.esc.speed_noise_std_radps),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(SensorError::BadNoise { key, value });
            }
        }
        let bad = SensorError::BadLatency {
            latency_s: self.latency_s,
            dt_s,
        };
        if self.latency_s == 0.0 {
            return Ok(0);
        }
        let ratio = self.latency_s / dt_s;
        let n = ratio.round();
        if !(ratio.is_finite() && n >= 1.0 && (ratio - n).abs() < 1e-6 * n) {
            return Err(bad);
        }
        if n > MAX_LATENCY_STEPS as f64 {
            return Err(bad);
        }
        Ok(n as u64)
    }
}

/// What the sensors report: the state as measured, and the accelerometer.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reading {
    /// Position (motion capture), attitude (motion capture), velocity (motion capture, body
    /// axes) and rates (gyro, body axes).
    pub state: State,
    /// Accelerometer: specific force, body axes, m/s².
    pub specific_force_body_mps2: Vector3<f64>,
    /// ESC telemetry: the rotor speeds, rad/s, when the model has them.
    pub rotor_speeds_radps: Option<[f64; 4]>,
}

/// One noise channel: three axes of unit normals from its own stream.
#[derive(Debug, Clone)]
struct Channel {
    rng: ChaCha8Rng,
    std: f64,
}

impl Channel {
    fn new(seed: u64, stream: u64, std: f64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        Self { rng, std }
    }

    /// Three draws of standard deviation `std` (no draw, zeros, when it is 0).
    #[inline]
    fn draw(&mut self) -> Vector3<f64> {
        if self.std == 0.0 {
            return Vector3::zeros();
        }
        let mut n = || -> f64 { StandardNormal.sample(&mut self.rng) };
        Vector3::new(n(), n(), n()) * self.std
    }
}

/// The sensors of one model's run: noise generators, IMU biases and the delay line.
#[derive(Debug, Clone)]
pub struct Sensors {
    options: SensorOptions,
    dt_s: f64,
    latency_steps: u64,
    gyro: Channel,
    accel: Channel,
    gyro_walk: Channel,
    accel_walk: Channel,
    position: Channel,
    attitude: Channel,
    velocity: Channel,
    esc: [Channel; 2],
    gyro_bias_radps: Vector3<f64>,
    accel_bias_mps2: Vector3<f64>,
    line: VecDeque<Taken>,
}

impl Sensors {
    /// Sensors sampled every `dt_s` (> 0), the options checked.
    pub fn new(options: SensorOptions, dt_s: f64) -> Result<Self, SensorError> {
        let latency_steps = options.latency_steps(dt_s)?;
        let white = 1.0 / dt_s.sqrt();
        let walk = dt_s.sqrt();
        let (i, p, seed) = (&options.imu, &options.pose, options.seed);
        Ok(Self {
            options,
            dt_s,
            latency_steps,
            gyro: Channel::new(seed, 0, i.gyro_noise_density_radps_per_sqrt_hz * white),
            accel: Channel::new(seed, 1, i.accel_noise_density_mps2_per_sqrt_hz * white),
            gyro_walk: Channel::new(seed, 2, i.gyro_bias_random_walk_radps2_per_sqrt_hz * walk),
            accel_walk: Channel::new(seed, 3, i.accel_bias_random_walk_mps3_per_sqrt_hz * walk),
            position: Channel::new(seed, 4, p.position_noise_std_m),
            attitude: Channel::new(seed, 5, p.attitude_noise_std_rad),
            velocity: Channel::new(seed, 6, p.velocity_noise_std_mps),
            // Rotors 1-3 and rotor 4 (with two unused draws): four numbers per step.
            esc: [
                Channel::new(seed, 7, options.esc.speed_noise_std_radps),
                Channel::new(seed, 8, options.esc.speed_noise_std_radps),
            ],
            gyro_bias_radps: Vector3::zeros(),
            accel_bias_mps2: Vector3::zeros(),
            line: VecDeque::new(),
        })
    }

    /// The same sensors started again: biases 0, every stream from its seed, the line empty.
    pub fn reset(&mut self) {
        if let Ok(fresh) = Self::new(self.options, self.dt_s) {
            *self = fresh;
        }
    }

    /// The latency in steps.
    pub fn latency_steps(&self) -> u64 {
        self.latency_steps
    }

    /// The IMU biases now: gyro (rad/s) and accelerometer (m/s²), body axes.
    pub fn biases(&self) -> (Vector3<f64>, Vector3<f64>) {
        (self.gyro_bias_radps, self.accel_bias_mps2)
    }

    /// Takes this step's measurement of the true `state` and `specific_force_body_mps2`
    /// (noise drawn now, biases as they are now); [`Sensors::reading`] delivers it `latency`
    /// steps later.
    pub fn measure(&mut self, state: &State, specific_force_body_mps2: &Vector3<f64>) {
        self.measure_with_speeds(state, specific_force_body_mps2, None);
    }

    /// [`Sensors::measure`], with the true rotor speeds for the ESC telemetry.
    pub fn measure_with_speeds(
        &mut self,
        state: &State,
        specific_force_body_mps2: &Vector3<f64>,
        rotor_speeds_radps: Option<[f64; 4]>,
    ) {
        let rotor_speeds_radps = rotor_speeds_radps.map(|w| {
            let (a, b) = (self.esc[0].draw(), self.esc[1].draw());
            [w[0] + a.x, w[1] + a.y, w[2] + a.z, w[3] + b.x]
        });
        let taken = Taken {
            rotor_speeds_radps,
            position_earth_m: state.position_earth_m + self.position.draw(),
            attitude: state.attitude,
            attitude_noise_body_rad: self.attitude.draw(),
            velocity_body_mps: state.velocity_body_mps + self.velocity.draw(),
            rates_body_radps: state.rates_body_radps + self.gyro_bias_radps + self.gyro.draw(),
            specific_force_body_mps2: specific_force_body_mps2
                + self.accel_bias_mps2
                + self.accel.draw(),
        };
        // The biases walk on for the next step.
        self.gyro_bias_radps += self.gyro_walk.draw();
        self.accel_bias_mps2 += self.accel_walk.draw();
        // The delay line holds at most latency + 1 measurements (bounded by MAX_LATENCY_STEPS).
        self.line.push_back(taken);
        if self.line.len() as u64 > self.latency_steps + 1 {
            self.line.pop_front();
        }
    }

    /// The reading the controller gets now: the measurement of `latency` steps ago, or the
    /// first one while none is that old (`None` before the first measurement).
    pub fn reading(&self) -> Option<Reading> {
        let m = self.line.front()?;
        // The attitude noise is applied here, when a reading is delivered, not at every step:
        // it is the one costly conversion (Euler → quaternion → Euler).
        let attitude = if m.attitude_noise_body_rad == Vector3::zeros() {
            m.attitude
        } else {
            let q = m.attitude.q_earth_body()
                * UnitQuaternion::from_scaled_axis(m.attitude_noise_body_rad);
            let mut a = EulerZyx::from_q_earth_body(&q);
            // Yaw near the true (unwrapped) yaw, not wrapped to ±π.
            a.yaw_rad = m.attitude.yaw_rad + wrap_pi(a.yaw_rad - m.attitude.yaw_rad);
            a
        };
        Some(Reading {
            state: State {
                position_earth_m: m.position_earth_m,
                attitude,
                velocity_body_mps: m.velocity_body_mps,
                rates_body_radps: m.rates_body_radps,
            },
            specific_force_body_mps2: m.specific_force_body_mps2,
            rotor_speeds_radps: m.rotor_speeds_radps,
        })
    }
}

/// One step's measurement as taken: the attitude noise kept apart until delivery.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Taken {
    position_earth_m: Vector3<f64>,
    attitude: EulerZyx,
    attitude_noise_body_rad: Vector3<f64>,
    velocity_body_mps: Vector3<f64>,
    rates_body_radps: Vector3<f64>,
    specific_force_body_mps2: Vector3<f64>,
    rotor_speeds_radps: Option<[f64; 4]>,
}
