//! A log made ready to replay: its start points, the start states the models take there, the
//! measured state at each horizon's end, and the logged commands as each airframe's throttles.

use super::predicted::PredictedState;
use super::table::FlightLog;
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::frames::{EulerZyx, State, YawUnwrap};
use crate::models::ModelKind;
use nalgebra::Vector3;

/// The most start points one log gives (a 2.7-hour log at 10 Hz).
pub const MAX_STARTS: usize = 100_000;

/// How to predict.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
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

with_options!(PredictOptions);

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

/// Why a log cannot be predicted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PredictError {
    /// The options.
    #[error("{0}")]
    Options(String),
    /// What the log lacks.
    #[error("{0}")]
    Log(String),
}

/// The throttles of every log row.
pub(crate) fn throttles(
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
/// A log made ready to replay: its start points and start states, and the measured state
/// at each horizon's end, for any airframe's models ([`Replay::fly`]).
#[derive(Debug, Clone)]
pub(crate) struct Replay<'a> {
    /// The states compared: those the log has.
    pub compared: Vec<PredictedState>,
    /// How the start state was filled.
    pub filled: Vec<String>,
    /// Where the throttles come from.
    pub commands: String,
    /// The commands are measured rotor speeds (`omega1..4`): they drive the models as they
    /// are, with no motor lag and no clamp at the top speed.
    pub measured_speeds: bool,
    pub(crate) log: &'a FlightLog,
    /// Each start point's log row and state.
    pub starts: Vec<(usize, State)>,
    /// The measured value of each compared state at each horizon's end: [start][horizon][state].
    pub measured: Vec<Vec<Vec<Option<f64>>>>,
    /// The horizons, in steps of `dt_s`.
    pub horizon_steps: Vec<u64>,
    pub(crate) dt_s: f64,
    /// As [`PredictOptions::command_delay_s`].
    pub command_delay_s: f64,
    /// The measured state at every row (filled as the start states are), when asked for.
    pub rows: Vec<State>,
}

/// The errors of a set of predicted states against the measured ones, in [`Replay::compared`]'s
/// order, angles wrapped; `None` where the log has no value.
pub(crate) fn errors(
    compared: &[PredictedState],
    predicted: &State,
    measured: &[Option<f64>],
) -> Vec<Option<f64>> {
    // The measured attitude, for the geodesic angle: from the compared Euler angles (which
    // come from the quaternion where the log has one).
    let angle = |state: PredictedState| {
        compared
            .iter()
            .position(|c| *c == state)
            .and_then(|j| measured[j])
            .filter(|v| v.is_finite())
    };
    let measured_q = match (
        angle(PredictedState::Roll),
        angle(PredictedState::Pitch),
        angle(PredictedState::Yaw),
    ) {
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
            let Some(v) = c.of(predicted) else {
                // The attitude: the angle from the measured one.
                return measured_q.map(|q| predicted.attitude.q_earth_body().angle_to(&q));
            };
            m.filter(|m| m.is_finite()).map(|m| {
                if c.is_euler_angle() {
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
pub(crate) fn replay_with<'a>(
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
    let measured_column = |c: PredictedState| -> Option<&[f64]> {
        match c {
            PredictedState::Roll => angles[0],
            PredictedState::Pitch => angles[1],
            PredictedState::Yaw => angles[2],
            c => log.column(c.name()),
        }
    };
    let compared: Vec<PredictedState> = PredictedState::ALL
        .into_iter()
        .filter(|c| match c {
            PredictedState::Attitude => whole_attitude,
            c => measured_column(*c).is_some(),
        })
        .collect();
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
                        .map(|c| match c {
                            // The angle from the measured attitude to itself.
                            PredictedState::Attitude => Some(0.0),
                            c => measured_column(*c).and_then(|col| at(t, col, te)),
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
        use PredictedState::{Attitude, Pitch, Roll, Yaw};
        let compared = [Roll, Pitch, Yaw, Attitude];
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
