//! Closed-loop control: a controller sees time, the measured state and a reference, and returns
//! four throttles; it runs at its own rate (sample and hold) on any of the four models.

mod lqr;
mod pid;

pub use lqr::{
    dare_residual, eigenvalues, lqr_gain, solve_dare, zero_order_hold, LqrController, LqrDesign,
    LqrError, LqrWeights, MatrixK, MatrixR,
};
pub use pid::{CascadedPid, PidGains};

use crate::airframe::Throttles;
use crate::frames::State;
use crate::models::Contact;
use nalgebra::Vector3;

/// What the controller is asked to hold.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reference {
    /// Where the centre of mass should be, earth frame, m (`z`: the altitude).
    pub position_earth_m: Vector3<f64>,
    /// Heading, rad.
    pub yaw_rad: f64,
    /// Land: descend at the landing rate and cut the motors at touch-down.
    pub land: bool,
}

/// What the controller measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// The model's state (perfect measurement).
    pub state: State,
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

/// One change of the reference, from `at_s` on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setpoint {
    /// When it takes effect, s.
    pub at_s: f64,
    /// The reference from then on.
    pub reference: Reference,
}

/// A piecewise-constant reference.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceSchedule {
    initial: Reference,
    setpoints: Vec<Setpoint>,
}

impl ReferenceSchedule {
    /// Holds `initial`, then each setpoint from its time on (sorted here).
    pub fn new(initial: Reference, mut setpoints: Vec<Setpoint>) -> Self {
        setpoints.sort_by(|a, b| a.at_s.total_cmp(&b.at_s));
        Self { initial, setpoints }
    }

    /// The changes, in time order.
    pub fn setpoints(&self) -> &[Setpoint] {
        &self.setpoints
    }

    /// The reference at `t_s`.
    pub fn at(&self, t_s: f64) -> Reference {
        self.setpoints
            .iter()
            .rev()
            .find(|s| s.at_s <= t_s + 1e-12)
            .map(|s| s.reference)
            .unwrap_or(self.initial)
    }
}
