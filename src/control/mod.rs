//! Closed-loop control: a controller sees time, the measured state and a reference, and returns
//! four throttles; it runs at its own rate (sample and hold) on any of the four models.

mod attitude;
mod lqr;
mod margins;
mod mellinger;
mod path;
mod pid;
mod se3;

pub use lqr::{
    analyse, dare_residual, eigenvalues, integral_axis, lqr_gain, solve_dare, zero_order_hold,
    Correlated, DesignModel, DesignReport, LoopAnalysis, LoopReport, LqrController, LqrDesign,
    LqrError, LqrOptions, LqrWeights, MarginReport, Perturbations, Robustness, SpeedSource,
    StateLayout, BODY_STATE_NAMES, DEFAULT_INTEGRAL_WEIGHT, INPUT_NAMES, INTEGRAL_AXES,
    MIN_GAIN_MARGIN_DB, MIN_PHASE_MARGIN_DEG,
};
pub use margins::{loop_margins, LoopMargins};
pub use mellinger::{MellingerController, MellingerGains};
pub use path::{PathPoint, ReferencePath};
pub use pid::{CascadedPid, PidGains};
pub use se3::{FeedForward, Se3Command, Se3Controller, Se3Gains};

use crate::airframe::Throttles;
use crate::frames::State;
use crate::models::Contact;
use nalgebra::Vector3;

/// What the controller is asked to hold.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reference {
    /// Where the centre of mass should be, earth frame, m (`z`: the altitude).
    pub position_earth_m: Vector3<f64>,
    /// How fast it should move there, earth frame, m/s (zero for a setpoint): fed forward.
    pub velocity_earth_mps: Vector3<f64>,
    /// Its acceleration, earth frame, m/s² (zero for a setpoint): fed forward as tilt.
    pub acceleration_earth_mps2: Vector3<f64>,
    /// Its jerk, earth frame, m/s³ (zero but on a trajectory): the SE(3) controller's body
    /// rates fed forward.
    pub jerk_earth_mps3: Vector3<f64>,
    /// Its snap, earth frame, m/s⁴ (zero but on a trajectory): the SE(3) controller's angular
    /// accelerations fed forward.
    pub snap_earth_mps4: Vector3<f64>,
    /// Heading, rad.
    pub yaw_rad: f64,
    /// Heading rate, rad/s (zero but on a trajectory).
    pub yaw_rate_radps: f64,
    /// Heading acceleration, rad/s² (zero but on a trajectory).
    pub yaw_accel_radps2: f64,
    /// Land: descend at the landing rate and cut the motors at touch-down.
    pub land: bool,
}

/// What the controller measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// The state as measured: the model's own without sensors; with them, position, attitude
    /// and velocity from the motion capture and rates from the gyro, delayed by the latency
    /// ([`crate::sensors`]).
    pub state: State,
    /// The accelerometer's specific force, body axes, m/s², when the run has sensors.
    pub specific_force_body_mps2: Option<Vector3<f64>>,
    /// The rotor speeds, rad/s, where the model has them: ESC telemetry, from the sensors
    /// (with their noise and latency) when the run has them, else the true speeds.
    pub rotor_speeds_radps: Option<[f64; crate::airframe::N_ROTORS]>,
    /// Ground contact, where the model has a ground (rapier with `[ground]`); `in_contact` is
    /// true when any step since the last update ended in contact.
    pub contact: Option<Contact>,
}

/// A controller. `Send`, so that closed-loop runs can go to other threads.
pub trait Controller: Send {
    /// Its sample period, s: its output is held between updates.
    fn period_s(&self) -> f64;
    /// Forgets everything learned so far (integrators, latches), as at its construction.
    fn reset(&mut self);
    /// New throttles, absolute, each in [0, 1].
    fn update(&mut self, t_s: f64, measured: &Measurement, reference: &Reference) -> Throttles;
}

/// The most points [`ReferenceSchedule::course_m`] gives.
pub const MAX_COURSE_POINTS: usize = 20_000;

/// One change of the reference, from `at_s` on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setpoint {
    /// When it takes effect, s.
    pub at_s: f64,
    /// The reference from then on.
    pub reference: Reference,
}

impl Reference {
    /// The flat output this reference holds (position to snap, heading to its second
    /// derivative), for controllers that fly flatness.
    pub fn flat(&self) -> crate::trajectory::FlatOutput {
        crate::trajectory::FlatOutput {
            position_m: self.position_earth_m,
            velocity_mps: self.velocity_earth_mps,
            acceleration_mps2: self.acceleration_earth_mps2,
            jerk_mps3: self.jerk_earth_mps3,
            snap_mps4: self.snap_earth_mps4,
            yaw_rad: self.yaw_rad,
            yaw_rate_radps: self.yaw_rate_radps,
            yaw_accel_radps2: self.yaw_accel_radps2,
        }
    }

    /// The reference that holds `flat` (position to snap, the heading to its second
    /// derivative), not landing: what [`Reference::flat`] reads back.
    pub fn from_flat(flat: &crate::trajectory::FlatOutput) -> Self {
        Self {
            position_earth_m: flat.position_m,
            velocity_earth_mps: flat.velocity_mps,
            acceleration_earth_mps2: flat.acceleration_mps2,
            jerk_earth_mps3: flat.jerk_mps3,
            snap_earth_mps4: flat.snap_mps4,
            yaw_rad: flat.yaw_rad,
            yaw_rate_radps: flat.yaw_rate_radps,
            yaw_accel_radps2: flat.yaw_accel_radps2,
            land: false,
        }
    }

    /// Hover at `position_earth_m` with heading `yaw_rad`.
    pub fn hold(position_earth_m: Vector3<f64>, yaw_rad: f64) -> Self {
        Self {
            position_earth_m,
            yaw_rad,
            ..Self::default()
        }
    }
}

/// A piecewise-constant reference, and a path that takes over the position from its start.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceSchedule {
    initial: Reference,
    setpoints: Vec<Setpoint>,
    path: Option<ReferencePath>,
    trajectory: Option<std::sync::Arc<crate::trajectory::MinSnap>>,
}

impl ReferenceSchedule {
    /// Holds `initial`, then each setpoint from its time on (sorted here).
    pub fn new(initial: Reference, mut setpoints: Vec<Setpoint>) -> Self {
        setpoints.sort_by(|a, b| a.at_s.total_cmp(&b.at_s));
        Self {
            initial,
            setpoints,
            path: None,
            trajectory: None,
        }
    }

    /// Follows `trajectory` (position to snap and the heading to its second derivative;
    /// the first waypoint before it starts, the last after it ends); landing stays the
    /// setpoints'.
    pub fn with_trajectory(mut self, trajectory: crate::trajectory::MinSnap) -> Self {
        self.trajectory = Some(std::sync::Arc::new(trajectory));
        self
    }

    /// The trajectory, if any.
    pub fn trajectory(&self) -> Option<&crate::trajectory::MinSnap> {
        self.trajectory.as_deref()
    }

    /// Follows `path` from its start on (position, velocity and acceleration; the heading and
    /// landing stay the setpoints').
    pub fn with_path(mut self, path: ReferencePath) -> Self {
        self.path = Some(path);
        self
    }

    /// The path, if any.
    pub fn path(&self) -> Option<&ReferencePath> {
        self.path.as_ref()
    }

    /// The positions of its moving part, a trajectory's or else a path's, every `step_s` over
    /// its span and at its end, for drawing it: at most [`MAX_COURSE_POINTS`] (the step
    /// widened to fit); `None` for setpoints alone.
    pub fn course_m(&self, step_s: f64) -> Option<Vec<Vector3<f64>>> {
        let (start_s, end_s) = match (&self.trajectory, &self.path) {
            (Some(t), _) => (t.start_s(), t.end_s()),
            (None, Some(p)) => (p.start_s(), p.start_s() + p.duration_s()),
            (None, None) => return None,
        };
        let span_s = (end_s - start_s).max(0.0);
        let step_s = step_s.max(span_s / (MAX_COURSE_POINTS - 2) as f64);
        let n = if step_s > 0.0 {
            ((span_s / step_s).floor() as usize).min(MAX_COURSE_POINTS - 2)
        } else {
            0
        };
        let times = (0..=n)
            .map(|k| start_s + k as f64 * step_s)
            .chain((n as f64 * step_s < span_s).then_some(end_s));
        Some(
            times
                .map(|t| match (&self.trajectory, &self.path) {
                    (Some(traj), _) => traj.sample(t).position_m,
                    (None, Some(p)) => p
                        .at(t)
                        .map_or(self.initial.position_earth_m, |q| q.position_m),
                    (None, None) => self.initial.position_earth_m,
                })
                .collect(),
        )
    }

    /// The changes, in time order.
    pub fn setpoints(&self) -> &[Setpoint] {
        &self.setpoints
    }

    /// The reference at `t_s`.
    pub fn at(&self, t_s: f64) -> Reference {
        let mut r = self
            .setpoints
            .iter()
            .rev()
            .find(|s| s.at_s <= t_s + 1e-12)
            .map(|s| s.reference)
            .unwrap_or(self.initial);
        if let Some(p) = self.path.and_then(|p| p.at(t_s)) {
            r.position_earth_m = p.position_m;
            r.velocity_earth_mps = p.velocity_mps;
            r.acceleration_earth_mps2 = p.acceleration_mps2;
        }
        if let Some(traj) = &self.trajectory {
            r = Reference {
                land: r.land,
                ..Reference::from_flat(&traj.sample(t_s))
            };
        }
        r
    }
}
