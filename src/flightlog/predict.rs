//! Multi-step prediction of a flight log: every model re-initialised from the measured state at
//! regular start points, the logged commands replayed open loop over each horizon, and the
//! error against the measured state at its end (the protocol of the IDSIA nano-drone
//! identification benchmark).

use super::delay;
use super::table::FlightLog;
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::frames::{EulerZyx, State, YawUnwrap};
use crate::models::{build, Model, ModelKind, ModelOptions, MotorLag};
use nalgebra::Vector3;
use rayon::prelude::*;

/// The states a prediction can compare, with the log's column, the unit of its RMSE in the
/// report, and the factor from SI to that unit.
pub const PREDICTED_STATES: &[(&str, &str, f64)] = &[
    ("x", "m", 1.0),
    ("y", "m", 1.0),
    ("z", "m", 1.0),
    ("vx", "m/s", 1.0),
    ("vy", "m/s", 1.0),
    ("vz", "m/s", 1.0),
    ("roll", "deg", 180.0 / std::f64::consts::PI),
    ("pitch", "deg", 180.0 / std::f64::consts::PI),
    ("yaw", "deg", 180.0 / std::f64::consts::PI),
    // The geodesic angle between the predicted and the measured attitude: the one measure of
    // attitude error that no choice of Euler angles distorts (its measured value is 0).
    ("attitude", "deg", 180.0 / std::f64::consts::PI),
    ("p", "deg/s", 180.0 / std::f64::consts::PI),
    ("q", "deg/s", 180.0 / std::f64::consts::PI),
    ("r", "deg/s", 180.0 / std::f64::consts::PI),
];

/// The SI unit of a state of [`PREDICTED_STATES`], as the CSV tables give it.
pub fn si_unit(state: &str) -> &'static str {
    match state {
        "x" | "y" | "z" => "m",
        "vx" | "vy" | "vz" => "m/s",
        "roll" | "pitch" | "yaw" | "attitude" => "rad",
        _ => "rad/s",
    }
}

/// The most start points one log gives (a 2.7-hour log at 10 Hz).
pub const MAX_STARTS: usize = 100_000;

/// How to predict.
#[derive(Debug, Clone, PartialEq)]
pub struct PredictOptions {
    /// The models (default all four).
    pub models: Vec<ModelKind>,
    /// The horizons, s (default 0.1, 0.25 and 0.5).
    pub horizons_s: Vec<f64>,
    /// Time between start points, s (default 0.1).
    pub every_s: f64,
    /// The models' step, s (default 0.001).
    pub dt_s: f64,
    /// A start point needs the vehicle this far above its first logged height over the whole
    /// of its longest horizon, m (default 0.1): the models fly in open air. Negative for a
    /// log that starts in the air and may go below its start.
    pub min_height_m: f64,
    /// The time from a logged command to its effect, s (default 0): each model step uses the
    /// commands logged this long before it, averaged over the step; at most 1 s.
    pub command_delay_s: f64,
}

impl Default for PredictOptions {
    fn default() -> Self {
        Self {
            models: ModelKind::ALL.to_vec(),
            horizons_s: vec![0.1, 0.25, 0.5],
            every_s: 0.1,
            dt_s: 0.001,
            min_height_m: 0.1,
            command_delay_s: 0.0,
        }
    }
}

/// One RMSE: a model's error in one state after one horizon, over every start point.
#[derive(Debug, Clone, PartialEq)]
pub struct PredictRow {
    /// The model's name, or `hold` (the start state held: the baseline a model must beat).
    pub model: String,
    /// The horizon, s.
    pub horizon_s: f64,
    /// The state (a column of [`PREDICTED_STATES`]).
    pub state: &'static str,
    /// The root-mean-square error, SI units (m, m/s, rad, rad/s).
    pub rmse: f64,
}

/// One predicted end state: the model, the horizon, the start time and the state there.
#[derive(Debug, Clone, PartialEq)]
pub struct PredictedPoint {
    /// The model's name, or `hold`.
    pub model: String,
    /// The horizon, s.
    pub horizon_s: f64,
    /// The start point's time, s (the prediction is for `t0_s + horizon_s`).
    pub t0_s: f64,
    /// The predicted value of each compared state, in [`Prediction::compared`]'s order.
    pub values: Vec<f64>,
}

/// What a prediction found.
#[derive(Debug, Clone, PartialEq)]
pub struct Prediction {
    /// The states compared: those the log has.
    pub compared: Vec<&'static str>,
    /// How the start state was filled where the log has no column for it.
    pub filled: Vec<String>,
    /// Where the throttles came from.
    pub commands: String,
    /// The start points used.
    pub starts: usize,
    /// The share of replayed throttles outside 0..1: clamped to it, or for measured rotor
    /// speeds ([`Prediction::measured_speeds`]) the share above the top speed, driven as is.
    pub clamped_share: f64,
    /// The commands are measured rotor speeds, driven as they are (no lag, no clamp).
    pub measured_speeds: bool,
    /// The thrust the commands give at the start points, against what the vehicle felt.
    pub thrust_check: Option<ThrustCheck>,
    /// Every RMSE: per model (then `hold`), horizon and compared state.
    pub rows: Vec<PredictRow>,
    /// Every predicted end state at the longest horizon, for figures.
    pub points: Vec<PredictedPoint>,
}

/// The thrust the logged commands give through the airframe (each rotor's thrust per
/// throttle times its throttle, clamped to 0..1, summed), averaged over the start points,
/// against the thrust the vehicle felt there: the airframe's mass times the accelerometer's
/// body-z specific force where the log has `az`, else its weight. A ratio far from 1 says
/// that the command map, the mass or the battery voltage does not describe this vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct ThrustCheck {
    /// Commanded over felt.
    pub ratio: f64,
    /// What the commanded thrust is set against: `"mass × az"` or `"the weight"`.
    pub against: &'static str,
}

/// How far the thrust ratio may stray from 1 before the report warns: the command maps
/// built in carry the weight of the vehicles they were fitted on to 5% (CrazyPAD: -2.8% to
/// +4.3%), and a log's mean specific force can differ from g by a few percent in manoeuvres.
pub const THRUST_CHECK_TOLERANCE: f64 = 0.15;

impl ThrustCheck {
    /// The warning, when the ratio is beyond [`THRUST_CHECK_TOLERANCE`].
    pub fn warning(&self) -> Option<String> {
        ((self.ratio - 1.0).abs() > THRUST_CHECK_TOLERANCE).then(|| {
            format!(
                "the logged commands give {:.2} × the thrust the vehicle felt ({}) at the start points: the airframe's command map, mass or the battery voltage does not describe this vehicle, so its vertical motion cannot be predicted (`flightlog fit --fit thrust` estimates the factor)",
                self.ratio, self.against
            )
        })
    }
}

/// The thrust check of `log`'s commands through `airframe` at its start rows.
fn thrust_check(log: &FlightLog, airframe: &Airframe, rows: &[usize]) -> Option<ThrustCheck> {
    let (u, _) = throttles(log, airframe).ok()?;
    let az = log.column("az");
    let (mut commanded, mut felt, mut n) = (0.0, 0.0, 0usize);
    for &k in rows {
        let thrust: f64 = airframe
            .rotors
            .iter()
            .zip(&u[k])
            .map(|(r, d)| r.thrust_per_throttle_n * d.clamp(0.0, 1.0))
            .sum();
        let specific = az.map_or(airframe.gravity_mps2, |a| a[k]);
        if thrust.is_finite() && specific.is_finite() {
            commanded += thrust;
            felt += airframe.mass_kg * specific;
            n += 1;
        }
    }
    (n > 0 && felt > 0.0).then(|| ThrustCheck {
        ratio: commanded / felt,
        against: if az.is_some() {
            "mass × az"
        } else {
            "the weight"
        },
    })
}

/// Why a log cannot be predicted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PredictError {
    /// The options.
    #[error("{0}")]
    Options(String),
    /// What the log lacks.
    #[error("{0}")]
    Log(String),
}

/// The throttles of every log row.
fn throttles(
    log: &FlightLog,
    airframe: &Airframe,
) -> Result<(Vec<Throttles>, String), PredictError> {
    let cols = |prefix: &str| -> Option<[&[f64]; N_ROTORS]> {
        let c: Vec<&[f64]> = (1..=N_ROTORS)
            .filter_map(|i| log.column(&format!("{prefix}{i}")))
            .collect();
        c.try_into().ok()
    };
    let n = log.len();
    if let Some(c) = cols("throttle") {
        let u = (0..n).map(|k| std::array::from_fn(|i| c[i][k])).collect();
        return Ok((u, "throttle1..4, as logged".into()));
    }
    if let Some(c) = cols("omega") {
        let max: Option<Vec<f64>> = airframe.rotors.iter().map(|r| r.max_speed_radps).collect();
        let Some(max) = max else {
            return Err(PredictError::Log(format!(
                "the log's commands are rotor speeds (omega1..4), and airframe '{}' has no max_speed_radps to turn them into throttles",
                airframe.name
            )));
        };
        let u = (0..n)
            .map(|k| std::array::from_fn(|i| (c[i][k] / max[i]).powi(2)))
            .collect();
        return Ok((
            u,
            "omega1..4, measured, as (omega / max_speed_radps)²: driven as they are, without the motor lag and unclamped".into(),
        ));
    }
    if let Some(c) = cols("pwm") {
        let Some(vbat) = log.column("vbat_v") else {
            return Err(PredictError::Log(
                "the log's commands are raw (pwm1..4): the command map needs the battery voltage, vbat_v, which the log does not have".into(),
            ));
        };
        if airframe.rotors.iter().any(|r| r.command_map.is_none()) {
            return Err(PredictError::Log(format!(
                "the log's commands are raw (pwm1..4), and airframe '{}' has no command map (<quadsim_rotor pwm_thrust_coeffs_n>) to turn them into throttles",
                airframe.name
            )));
        }
        let u = (0..n)
            .map(|k| {
                std::array::from_fn(|i| {
                    airframe.rotors[i]
                        .throttle_of_command(c[i][k], vbat[k])
                        .unwrap_or(f64::NAN)
                })
            })
            .collect();
        return Ok((
            u,
            "pwm1..4 and vbat_v, through the airframe's command map".into(),
        ));
    }
    Err(PredictError::Log(
        "the log has no commands: throttle1..4, omega1..4 or pwm1..4".into(),
    ))
}

/// The central difference of `x` at row `k` (one-sided at the ends), per s.
fn rate(t: &[f64], x: &[f64], k: usize) -> f64 {
    let (a, b) = (k.saturating_sub(1), (k + 1).min(t.len() - 1));
    if b == a {
        return 0.0;
    }
    (x[b] - x[a]) / (t[b] - t[a])
}

/// The log's value of `column` at time `t` (linear between rows; `None` outside the log).
fn at(t_log: &[f64], x: &[f64], t: f64) -> Option<f64> {
    let k = t_log.partition_point(|s| *s <= t);
    if k == 0 || k > t_log.len() {
        return None;
    }
    if k == t_log.len() {
        return (t == t_log[k - 1]).then(|| x[k - 1]);
    }
    let (t0, t1) = (t_log[k - 1], t_log[k]);
    Some(x[k - 1] + (x[k] - x[k - 1]) * (t - t0) / (t1 - t0))
}

/// The wrapped difference of two angles, rad.
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

/// A state's value for the comparison.
fn value(s: &State, name: &str) -> f64 {
    let r = s.attitude.r_earth_body();
    let v_earth = r * s.velocity_body_mps;
    match name {
        "x" => s.position_earth_m.x,
        "y" => s.position_earth_m.y,
        "z" => s.position_earth_m.z,
        "vx" => v_earth.x,
        "vy" => v_earth.y,
        "vz" => v_earth.z,
        "roll" => s.attitude.roll_rad,
        "pitch" => s.attitude.pitch_rad,
        "yaw" => s.attitude.yaw_rad,
        // An angle from the measured attitude, which a state alone does not give.
        "attitude" => f64::NAN,
        "p" => s.rates_body_radps.x,
        "q" => s.rates_body_radps.y,
        _ => s.rates_body_radps.z,
    }
}

/// A log made ready to replay: its start points and start states, and the measured state
/// at each horizon's end, for any airframe's models ([`Replay::fly`]).
#[derive(Debug, Clone)]
pub(crate) struct Replay<'a> {
    /// The states compared: those the log has.
    pub compared: Vec<&'static str>,
    /// How the start state was filled.
    pub filled: Vec<String>,
    /// Where the throttles come from.
    pub commands: String,
    /// The commands are measured rotor speeds (`omega1..4`): they drive the models as they
    /// are, with no motor lag and no clamp at the top speed.
    pub measured_speeds: bool,
    log: &'a FlightLog,
    /// Each start point's log row and state.
    pub starts: Vec<(usize, State)>,
    /// The measured value of each compared state at each horizon's end: [start][horizon][state].
    pub measured: Vec<Vec<Vec<Option<f64>>>>,
    /// The horizons, in steps of `dt_s`.
    pub horizon_steps: Vec<u64>,
    dt_s: f64,
    /// As [`PredictOptions::command_delay_s`].
    pub command_delay_s: f64,
    /// The measured state at every row (filled as the start states are), when asked for.
    pub rows: Vec<State>,
}

/// The errors of a set of predicted states against the measured ones, in [`Replay::compared`]'s
/// order, angles wrapped; `None` where the log has no value.
pub(crate) fn errors(
    compared: &[&str],
    predicted: &State,
    measured: &[Option<f64>],
) -> Vec<Option<f64>> {
    // The measured attitude, for the geodesic angle: from the compared Euler angles (which
    // come from the quaternion where the log has one).
    let angle = |name: &str| {
        compared
            .iter()
            .position(|c| *c == name)
            .and_then(|j| measured[j])
            .filter(|v| v.is_finite())
    };
    let measured_q = match (angle("roll"), angle("pitch"), angle("yaw")) {
        (Some(roll_rad), Some(pitch_rad), Some(yaw_rad)) => Some(
            EulerZyx {
                roll_rad,
                pitch_rad,
                yaw_rad,
            }
            .q_earth_body(),
        ),
        _ => None,
    };
    compared
        .iter()
        .zip(measured)
        .map(|(c, m)| {
            if *c == "attitude" {
                return measured_q.map(|q| predicted.attitude.q_earth_body().angle_to(&q));
            }
            let v = value(predicted, c);
            m.filter(|m| m.is_finite()).map(|m| {
                if matches!(*c, "roll" | "pitch" | "yaw") {
                    angle_diff(v, m)
                } else {
                    v - m
                }
            })
        })
        .collect()
}

/// Makes `log` ready to replay with `airframe` (see [`PredictOptions`] for the start points).
pub(crate) fn replay<'a>(
    log: &'a FlightLog,
    airframe: &Airframe,
    options: &PredictOptions,
) -> Result<Replay<'a>, PredictError> {
    replay_with(log, airframe, options, false)
}

/// As [`replay`], with the measured state of every row when `all_rows`.
fn replay_with<'a>(
    log: &'a FlightLog,
    airframe: &Airframe,
    options: &PredictOptions,
    all_rows: bool,
) -> Result<Replay<'a>, PredictError> {
    let bad = |why: String| Err(PredictError::Options(why));
    if options.models.is_empty() {
        return bad("models: give at least one".into());
    }
    if options.horizons_s.is_empty() || options.horizons_s.len() > 100 {
        return bad("horizons: give 1 to 100".into());
    }
    if !(options.dt_s.is_finite() && options.dt_s > 0.0 && options.dt_s <= 0.1) {
        return bad(format!(
            "dt: must be > 0 s and at most 0.1 s, got {}",
            options.dt_s
        ));
    }
    for h in &options.horizons_s {
        let steps = h / options.dt_s;
        if !(h.is_finite() && *h > 0.0 && *h <= 60.0 && (steps - steps.round()).abs() < 1e-9) {
            return bad(format!(
                "horizons: each must be > 0 s, at most 60 s and a whole number of steps of {} s, got {h}",
                options.dt_s
            ));
        }
    }
    let span = match log.t_s() {
        [] => 0.0,
        t => t[t.len() - 1] - t[0],
    };
    if !(options.every_s.is_finite() && options.every_s > 0.0)
        || span / options.every_s > MAX_STARTS as f64
    {
        return bad(format!(
            "every: must be > 0 s and give at most {MAX_STARTS} start points over the log's {span:.1} s, got {}",
            options.every_s
        ));
    }
    if !(options.command_delay_s.is_finite() && (0.0..=1.0).contains(&options.command_delay_s)) {
        return bad(format!(
            "command delay: must be 0 to 1 s, got {}",
            options.command_delay_s
        ));
    }
    if !options.min_height_m.is_finite() {
        return bad(format!(
            "min_height: must be a finite height, m, got {}",
            options.min_height_m
        ));
    }
    let t = log.t_s();
    let need = |name: &str| {
        log.column(name).ok_or_else(|| {
            PredictError::Log(format!(
                "the log has no '{name}': a start state needs the position x, y, z"
            ))
        })
    };
    let (x, y, z) = (need("x")?, need("y")?, need("z")?);
    let (u, commands) = throttles(log, airframe)?;
    let mut filled = Vec::new();
    // The attitude: Euler angles, else the quaternion, each angle 0 where missing.
    let quaternion: Option<[&[f64]; 4]> = ["qw", "qx", "qy", "qz"]
        .iter()
        .map(|c| log.column(c))
        .collect::<Option<Vec<_>>>()
        .and_then(|v| v.try_into().ok());
    let angles: [Option<&[f64]>; 3] = [log.column("roll"), log.column("pitch"), log.column("yaw")];
    // The quaternion, where the log has one, is the attitude: its Z-Y-X angles, the yaw
    // unwrapped so that it interpolates between rows, stand for the Euler columns in the
    // start states and in the comparison (a log's Euler columns can come from another stream:
    // NanoBench's disagree with its Vicon quaternion by about 6° RMS).
    let from_q: Option<[Vec<f64>; 3]> = quaternion.map(|q| {
        let mut out: [Vec<f64>; 3] = Default::default();
        let mut yaw = YawUnwrap::new(0.0);
        for (((w, x), y), z) in q[0].iter().zip(q[1]).zip(q[2]).zip(q[3]) {
            let e = EulerZyx::from_q_earth_body(&nalgebra::UnitQuaternion::from_quaternion(
                nalgebra::Quaternion::new(*w, *x, *y, *z),
            ));
            out[0].push(e.roll_rad);
            out[1].push(e.pitch_rad);
            out[2].push(if e.yaw_rad.is_finite() {
                yaw.unwrap(e.yaw_rad)
            } else {
                f64::NAN
            });
        }
        out
    });
    let angles: [Option<&[f64]>; 3] = match &from_q {
        Some(a) => [Some(&a[0]), Some(&a[1]), Some(&a[2])],
        None => angles,
    };
    let euler_at = |k: usize| -> EulerZyx {
        let a = |i: usize| angles[i].map_or(0.0, |c| c[k]);
        EulerZyx {
            roll_rad: a(0),
            pitch_rad: a(1),
            yaw_rad: a(2),
        }
    };
    if from_q.is_some() {
        filled.push("attitude: from the quaternion qw qx qy qz".to_string());
    } else {
        for (i, name) in ["roll", "pitch", "yaw"].iter().enumerate() {
            if angles[i].is_none() {
                filled.push(format!("{name}: not logged, taken as 0"));
            }
        }
    }
    let vel: Option<[&[f64]; 3]> = ["vx", "vy", "vz"]
        .iter()
        .map(|c| log.column(c))
        .collect::<Option<Vec<_>>>()
        .and_then(|v| v.try_into().ok());
    if vel.is_none() {
        filled.push("velocity: not logged, from the position's central differences".into());
    }
    let rates: Option<[&[f64]; 3]> = ["p", "q", "r"]
        .iter()
        .map(|c| log.column(c))
        .collect::<Option<Vec<_>>>()
        .and_then(|v| v.try_into().ok());
    if rates.is_none() {
        filled.push(
            "rates p q r: not logged, from the logged angles' central differences through the Z-Y-X kinematics (an angle not logged changes at 0)".into(),
        );
    }
    if airframe.has_motor_dynamics() {
        filled.push(
            "rotor speeds (motor lag): the logged commands through the airframe's motor lag, from the steady speed of the first logged command"
                .into(),
        );
    }
    let start_state = |k: usize| -> State {
        let attitude = euler_at(k);
        let r = attitude.r_earth_body();
        let v_earth = match vel {
            Some(v) => Vector3::new(v[0][k], v[1][k], v[2][k]),
            None => Vector3::new(rate(t, x, k), rate(t, y, k), rate(t, z, k)),
        };
        let rates_body = match rates {
            Some(w) => Vector3::new(w[0][k], w[1][k], w[2][k]),
            None => {
                let d = |i: usize| angles[i].map_or(0.0, |c| rate(t, c, k));
                let (phi_dot, theta_dot, psi_dot) = (d(0), d(1), d(2));
                let (sf, cf) = attitude.roll_rad.sin_cos();
                let (st, ct) = attitude.pitch_rad.sin_cos();
                Vector3::new(
                    phi_dot - psi_dot * st,
                    theta_dot * cf + psi_dot * sf * ct,
                    -theta_dot * sf + psi_dot * cf * ct,
                )
            }
        };
        State {
            position_earth_m: Vector3::new(x[k], y[k], z[k]),
            attitude,
            velocity_body_mps: r.transpose() * v_earth,
            rates_body_radps: rates_body,
        }
    };
    // The attitude is compared where the log gives all of it: a quaternion, or the three
    // Euler angles; its angles are then those the start states take.
    let whole_attitude = angles.iter().all(Option::is_some);
    let compared: Vec<&'static str> = PREDICTED_STATES
        .iter()
        .map(|(n, _, _)| *n)
        .filter(|n| match *n {
            "roll" => angles[0].is_some(),
            "pitch" => angles[1].is_some(),
            "yaw" => angles[2].is_some(),
            "attitude" => whole_attitude,
            n => log.column(n).is_some(),
        })
        .collect();
    let measured_column = |c: &str| -> Option<&[f64]> {
        match c {
            "roll" => angles[0],
            "pitch" => angles[1],
            "yaw" => angles[2],
            c => log.column(c),
        }
    };
    // The start points: a log row every `every_s`, in the air over the longest horizon,
    // with every value it needs.
    let longest = options.horizons_s.iter().cloned().fold(0.0, f64::max);
    let ground = z.first().copied().unwrap_or(0.0);
    let mut starts = Vec::new();
    let mut next = t.first().copied().unwrap_or(0.0);
    for k in 0..t.len() {
        if t[k] < next {
            continue;
        }
        let end = t[k] + longest;
        if end > t[t.len() - 1] {
            break;
        }
        let window = k..t.partition_point(|s| *s <= end);
        let airborne = window.clone().all(|j| z[j] > ground + options.min_height_m);
        let finite = window.clone().all(|j| u[j].iter().all(|v| v.is_finite()))
            && [x[k], y[k], z[k]].iter().all(|v| v.is_finite());
        if airborne && finite {
            starts.push(k);
            next = t[k] + options.every_s;
        }
    }
    if starts.is_empty() {
        return Err(PredictError::Log(no_start_point(
            z,
            ground,
            options.min_height_m,
            longest,
        )));
    }
    let horizon_steps: Vec<u64> = options
        .horizons_s
        .iter()
        .map(|h| (h / options.dt_s).round() as u64)
        .collect();
    let starts: Vec<(usize, State)> = starts.into_iter().map(|k| (k, start_state(k))).collect();
    let measured = starts
        .iter()
        .map(|(k, _)| {
            horizon_steps
                .iter()
                .map(|n| {
                    let te = t[*k] + *n as f64 * options.dt_s;
                    compared
                        .iter()
                        .map(|c| match *c {
                            // The angle from the measured attitude to itself.
                            "attitude" => Some(0.0),
                            c => measured_column(c).and_then(|col| at(t, col, te)),
                        })
                        .collect()
                })
                .collect()
        })
        .collect();
    let rows = if all_rows {
        (0..t.len()).map(start_state).collect()
    } else {
        Vec::new()
    };
    Ok(Replay {
        rows,
        compared,
        filled,
        measured_speeds: commands.starts_with("omega"),
        commands,
        log,
        starts,
        measured,
        horizon_steps,
        dt_s: options.dt_s,
        command_delay_s: options.command_delay_s,
    })
}

/// A log's commands made ready for one airframe: its throttles at every row, and the rotor
/// speeds the logged commands drive through its motor lag.
struct Drive {
    u: Vec<Throttles>,
    speeds: Option<Vec<[f64; N_ROTORS]>>,
    lag: Option<MotorLag>,
}

/// A throttle set clamped to 0..1.
fn clamped(u: &Throttles) -> Throttles {
    std::array::from_fn(|i| u[i].clamp(0.0, 1.0))
}

impl Replay<'_> {
    fn drive(&self, airframe: &Airframe) -> Result<Drive, PredictError> {
        let (u, _) = throttles(self.log, airframe)?;
        let t = self.log.t_s();
        // The rotor speeds at every row: the logged commands, held from row to row, through
        // the motors' first-order lag (exact for a held command), from the steady speed of
        // the first row's with every command logged (a row without is held through).
        let lag = MotorLag::new(airframe);
        let speeds: Option<Vec<[f64; N_ROTORS]>> = lag.as_ref().map(|lag| {
            let first = u
                .iter()
                .find(|u| u.iter().all(|v| v.is_finite()))
                .copied()
                .unwrap_or([0.0; N_ROTORS]);
            let mut w = lag.command_radps(&clamped(&first));
            let mut out = Vec::new();
            for k in 0..t.len() {
                out.push(w);
                if k + 1 < t.len() && u[k].iter().all(|v| v.is_finite()) {
                    w = lag.step_exact(&w, &clamped(&u[k]), t[k + 1] - t[k]);
                }
            }
            out
        });
        Ok(Drive { u, speeds, lag })
    }

    /// The start point at row `k`, state `start`, flown by `kind` for `steps` steps with the
    /// logged commands; `each(step, model, held)` sees the model after each step. Returns the
    /// throttle steps replayed and how many were clamped to 0..1.
    #[allow(clippy::too_many_arguments)]
    fn fly_one(
        &self,
        kind: ModelKind,
        airframe: &Airframe,
        drive: &Drive,
        k: usize,
        start: &State,
        (steps, delay): (u64, f64),
        each: &mut dyn FnMut(u64, &dyn Model, &Throttles),
    ) -> (usize, usize) {
        let t = self.log.t_s();
        let t0 = t[k];
        // With a delay, the motors start as they were at t0 - delay: the speeds at the row
        // before it, carried on with that row's command.
        let start_speeds = drive.speeds.as_ref().map(|w| {
            if delay == 0.0 {
                return w[k];
            }
            let j = delay::row_at(t, t0 - delay);
            match &drive.lag {
                Some(lag) if t0 - delay > t[j] && drive.u[j].iter().all(|v| v.is_finite()) => {
                    lag.step_exact(&w[j], &clamped(&drive.u[j]), t0 - delay - t[j])
                }
                _ => w[j],
            }
        });
        let options = ModelOptions {
            rotor_speeds_radps: start_speeds,
            ..ModelOptions::default()
        };
        let mut model = build(kind, airframe, start, &options);
        let mut row = k;
        let (mut clamps, mut replayed) = (0usize, 0usize);
        for step in 0..steps {
            let ts = t0 + step as f64 * self.dt_s;
            // The command of the last row at or before the step's start (a row a rounding
            // error after it counts as at it).
            while row + 1 < t.len() && t[row + 1] <= ts + 1e-6 * self.dt_s {
                row += 1;
            }
            let raw = if delay == 0.0 {
                drive.u[row]
            } else {
                delay::held_mean(t, &drive.u, ts - delay, ts - delay + self.dt_s)
            };
            let held = if self.measured_speeds {
                raw
            } else {
                clamped(&raw)
            };
            replayed += 1;
            clamps += usize::from(clamped(&raw) != raw);
            model.step(ts, &held, self.dt_s);
            each(step, model.as_ref(), &held);
        }
        (clamps, replayed)
    }

    /// Each start point flown by `kind` on `airframe` with the logged commands (turned into
    /// throttles for this airframe): the state at each horizon's end, [start][horizon]; and
    /// the replayed throttle steps and how many were clamped to 0..1.
    pub(crate) fn fly(
        &self,
        kind: ModelKind,
        airframe: &Airframe,
    ) -> Result<(Vec<Vec<State>>, usize, usize), PredictError> {
        self.fly_delayed(kind, airframe, self.command_delay_s)
    }

    /// As [`Replay::fly`], with the commands taking effect `delay_s` after they were logged.
    pub(crate) fn fly_delayed(
        &self,
        kind: ModelKind,
        airframe: &Airframe,
        delay_s: f64,
    ) -> Result<(Vec<Vec<State>>, usize, usize), PredictError> {
        // Measured rotor speeds are the rotors' speeds: the motor lag has already acted.
        let unlagged;
        let airframe = if self.measured_speeds && airframe.has_motor_dynamics() {
            let mut a = airframe.clone();
            for r in &mut a.rotors {
                r.motor_time_constant_s = 0.0;
                r.motor_time_constant_down_s = 0.0;
            }
            unlagged = a;
            &unlagged
        } else {
            airframe
        };
        let drive = self.drive(airframe)?;
        let last_step = self.horizon_steps.iter().copied().max().unwrap_or(0);
        // The start points fly on every core, each alone, collected in order: the same
        // numbers whatever the thread count.
        let flown: Vec<(Vec<State>, usize, usize)> = self
            .starts
            .par_iter()
            .map(|(k, start)| {
                let mut at_ends = vec![*start; self.horizon_steps.len()];
                let (clamps, replayed) = self.fly_one(
                    kind,
                    airframe,
                    &drive,
                    *k,
                    start,
                    (last_step, delay_s),
                    &mut |step, m, _| {
                        for (h, n) in self.horizon_steps.iter().enumerate() {
                            if *n == step + 1 {
                                at_ends[h] = m.state();
                            }
                        }
                    },
                );
                (at_ends, clamps, replayed)
            })
            .collect();
        let clamps = flown.iter().map(|f| f.1).sum();
        let replayed = flown.iter().map(|f| f.2).sum();
        let ends = flown.into_iter().map(|f| f.0).collect();
        Ok((ends, clamps, replayed))
    }
}

/// One track of a replay page: its name, and its states with their times and the throttles
/// applied from each.
pub type Track = (String, Vec<(f64, State, Throttles)>);

/// The tracks a replay page overlays: the log's measured states at its rows (`measured`),
/// and for each model its prediction restarted from the measured state at every start point
/// and flown with the logged commands until the next start point (or the longest horizon),
/// a state every `frame_s` (a whole number of steps).
pub fn predict_tracks(
    log: &FlightLog,
    airframe: &Airframe,
    options: &PredictOptions,
    frame_s: f64,
) -> Result<Vec<Track>, PredictError> {
    let r = replay_with(log, airframe, options, true)?;
    let per_frame = (frame_s / options.dt_s).round().max(1.0) as u64;
    let t = log.t_s();
    let drive = r.drive(airframe)?;
    // The measured rows, one at least `frame_s` after the last kept (and the last row).
    let mut measured: Vec<(f64, State, Throttles)> = Vec::new();
    for (k, s) in r.rows.iter().enumerate() {
        let due = measured
            .last()
            .is_none_or(|(t_last, _, _)| t[k] >= t_last + frame_s);
        if due || k + 1 == t.len() {
            measured.push((t[k], *s, clamped(&drive.u[k])));
        }
    }
    let mut out: Vec<Track> = vec![("measured".into(), measured)];
    let longest = options.horizons_s.iter().cloned().fold(0.0, f64::max);
    for kind in &options.models {
        let mut states = Vec::new();
        for (i, (k, start)) in r.starts.iter().enumerate() {
            let t0 = t[*k];
            // To the next start point, or the longest horizon when that comes first; the
            // segment's last frame is kept only when no restart follows at its time.
            let next = r.starts.get(i + 1).map(|(k1, _)| t[*k1]);
            let end = next.map_or(t0 + longest, |n| n.min(t0 + longest));
            let keep_end = next.is_none_or(|n| end < n - 0.5 * options.dt_s);
            let steps = ((end - t0) / options.dt_s).round() as u64;
            states.push((t0, *start, clamped(&drive.u[*k])));
            r.fly_one(
                *kind,
                airframe,
                &drive,
                *k,
                start,
                (steps, r.command_delay_s),
                &mut |step, m, held| {
                    let last = step + 1 == steps;
                    if ((step + 1) % per_frame == 0 && !last) || (last && keep_end) {
                        states.push((t0 + (step + 1) as f64 * options.dt_s, m.state(), *held));
                    }
                },
            );
        }
        out.push((kind.name().to_string(), states));
    }
    Ok(out)
}

/// Predicts `log` with `airframe`'s models (see the module).
pub fn predict(
    log: &FlightLog,
    airframe: &Airframe,
    options: &PredictOptions,
) -> Result<Prediction, PredictError> {
    let r = replay(log, airframe, options)?;
    let t = log.t_s();
    let longest = options.horizons_s.iter().cloned().fold(0.0, f64::max);
    let names: Vec<String> = options
        .models
        .iter()
        .map(|m| m.to_string())
        .chain(["hold".to_string()])
        .collect();
    let (nh, ns) = (r.horizon_steps.len(), r.compared.len());
    // Squared errors summed: [model][horizon][state], and their counts.
    let mut sums = vec![vec![vec![0.0f64; ns]; nh]; names.len()];
    let mut counts = vec![vec![vec![0usize; ns]; nh]; names.len()];
    let mut points = Vec::new();
    let (mut clamped, mut replayed) = (0usize, 0usize);
    for (m, name) in names.iter().enumerate() {
        let ends: Vec<Vec<State>> = match options.models.get(m) {
            Some(kind) => {
                let (ends, c, n) = r.fly(*kind, airframe)?;
                if m == 0 {
                    (clamped, replayed) = (c, n);
                }
                ends
            }
            None => r.starts.iter().map(|(_, s)| vec![*s; nh]).collect(),
        };
        for (i, at_ends) in ends.iter().enumerate() {
            for (h, s) in at_ends.iter().enumerate() {
                for (j, e) in errors(&r.compared, s, &r.measured[i][h]).iter().enumerate() {
                    if let Some(e) = e {
                        sums[m][h][j] += e * e;
                        counts[m][h][j] += 1;
                    }
                }
                if options.horizons_s[h] == longest {
                    points.push(PredictedPoint {
                        model: name.clone(),
                        horizon_s: longest,
                        t0_s: t[r.starts[i].0],
                        values: r.compared.iter().map(|c| value(s, c)).collect(),
                    });
                }
            }
        }
    }
    let mut rows = Vec::new();
    for (m, name) in names.iter().enumerate() {
        for (h, horizon) in options.horizons_s.iter().enumerate() {
            for (j, state) in r.compared.iter().enumerate() {
                let n = counts[m][h][j];
                rows.push(PredictRow {
                    model: name.clone(),
                    horizon_s: *horizon,
                    state,
                    rmse: if n == 0 {
                        f64::NAN
                    } else {
                        (sums[m][h][j] / n as f64).sqrt()
                    },
                });
            }
        }
    }
    let start_rows: Vec<usize> = r.starts.iter().map(|(k, _)| *k).collect();
    Ok(Prediction {
        thrust_check: thrust_check(log, airframe, &start_rows),
        measured_speeds: r.measured_speeds,
        compared: r.compared,
        filled: r.filled,
        commands: r.commands,
        starts: r.starts.len(),
        clamped_share: if replayed == 0 {
            0.0
        } else {
            clamped as f64 / replayed as f64
        },
        rows,
        points,
    })
}

/// Why a log has no start point, and what to change: the heights it reaches above its first
/// (the ground, for a log that starts there), against `min_height_m`.
fn no_start_point(z: &[f64], ground_m: f64, min_height_m: f64, longest_s: f64) -> String {
    let above: Vec<f64> = z
        .iter()
        .filter(|v| v.is_finite())
        .map(|v| v - ground_m)
        .collect();
    let rise = above.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let low = above.iter().cloned().fold(f64::INFINITY, f64::min);
    let num = crate::text::format_number;
    let why = format!(
        "no start point: the log is never {} m above its first height for {} s (the longest horizon) with every command logged",
        num(min_height_m),
        num(longest_s)
    );
    if !rise.is_finite() {
        return why + "; it has no finite height";
    }
    let span = format!(
        "it reaches {low:.2} m to {rise:.2} m relative to its first height ({ground_m:.2} m)"
    );
    // A log that goes below where it starts started in the air: the threshold must lie
    // below the lowest height it reaches, relative to the first, so negative.
    if low < -0.05 {
        let suggest = (((low - 0.05) * 10.0).floor() / 10.0).min(min_height_m);
        format!("{why}; {span}, so it starts in the air: give a negative min_height_m below {low:.2} m (--min-height {} on the command line)", num(suggest))
    } else if rise <= min_height_m {
        let suggest = (rise / 2.0 * 100.0).floor() / 100.0;
        format!("{why}; {span}: give a min_height_m below {rise:.2} m (--min-height {} on the command line)", num(suggest))
    } else {
        format!("{why}; {span}, so the commands are missing (not finite) wherever it is that high: check the log's command columns")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(roll_rad: f64, pitch_rad: f64, yaw_rad: f64) -> State {
        State {
            attitude: EulerZyx {
                roll_rad,
                pitch_rad,
                yaw_rad,
            },
            ..State::at_rest(Vector3::zeros())
        }
    }

    #[test]
    fn the_attitude_error_is_the_geodesic_angle_by_hand() {
        // Z-Y-X angles compose as R = Rz(ψ) Ry(θ) Rx(φ): with θ = 0, (φ, ψ) = (0.1, 0.2)
        // is (0, 0.2) turned a further 0.1 rad about its body x, so the angle between them
        // is exactly 0.1; a yaw of π - 0.05 and one of -π + 0.05 are 0.1 apart across the
        // wrap; and at a pitch of 1.5 rad, near the gimbal lock, a roll and a yaw of 0.5 rad
        // nearly cancel: the Euler errors say 0.5 rad each, while the angle between the two
        // attitudes (here from nalgebra's axis-angle of the relative rotation, not through
        // `errors`) is under 0.1 rad.
        let compared = ["roll", "pitch", "yaw", "attitude"];
        let error = |predicted: State, measured: [f64; 3]| {
            let m: Vec<Option<f64>> = vec![
                Some(measured[0]),
                Some(measured[1]),
                Some(measured[2]),
                Some(0.0),
            ];
            errors(&compared, &predicted, &m)[3].expect("compared")
        };
        assert!((error(state(0.0, 0.0, 0.2), [0.1, 0.0, 0.2]) - 0.1).abs() < 1e-15);
        let pi = std::f64::consts::PI;
        assert!((error(state(0.0, 0.0, pi - 0.05), [0.0, 0.0, -pi + 0.05]) - 0.1).abs() < 1e-12);
        let (a, b) = (state(0.0, 1.5, 0.0), state(0.5, 1.5, 0.5));
        let by_hand = (a.attitude.q_earth_body().inverse() * b.attitude.q_earth_body())
            .axis_angle()
            .map_or(0.0, |(_, angle)| angle);
        let e = error(a, [0.5, 1.5, 0.5]);
        assert!((e - by_hand).abs() < 1e-12, "{e} against {by_hand}");
        assert!(e < 0.1, "{e}: the near-lock pair is close");
        // Without the three angles there is no attitude to compare.
        let partial = errors(&compared, &a, &[Some(0.1), None, Some(0.2), Some(0.0)]);
        assert_eq!(partial[3], None);
    }
}
