//! The stepper: one model, a fixed step, a clock, and the contact figures of every step.

use super::types::{time_of, RunError};
use crate::airframe::Throttles;
use crate::frames::State;
use crate::models::{Contact, ContactStats, Model, ModelKind};

/// Steps one model at a fixed `dt`: `reset`, `step`, `state`, and the time.
///
/// ```
/// use quadsim::airframe::Airframe;
/// use quadsim::frames::State;
/// use quadsim::models::{build, ModelKind, ModelOptions};
/// use quadsim::sim::Simulator;
///
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/quadrotor.urdf");
/// let af = Airframe::from_urdf(path)?;
/// let start = State::at_rest(nalgebra::Vector3::new(0.0, 0.0, 10.0));
/// let mut sim = Simulator::new(build(ModelKind::Full, &af, &start, &ModelOptions::default()), 0.001)?;
/// for _ in 0..1000 {
///     sim.step(&af.hover_trim())?;
/// }
/// // Hover trim holds the vehicle: after 1 s it is still 10 m up, to rounding.
/// assert!((sim.state().position_earth_m.z - 10.0).abs() < 1e-9);
/// assert_eq!(sim.t_s(), 1.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct Simulator<M: Model + ?Sized = dyn Model> {
    dt_s: f64,
    k: u64,
    stats: Option<ContactStats>,
    was_in_contact: bool,
    model: Box<M>,
}

impl<M: Model + ?Sized> Simulator<M> {
    /// A simulator for `model` at step `dt_s` (finite, > 0), at t = 0.
    pub fn new(model: Box<M>, dt_s: f64) -> Result<Self, RunError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(RunError::BadStep(dt_s));
        }
        let mut sim = Self {
            dt_s,
            k: 0,
            stats: None,
            was_in_contact: false,
            model,
        };
        sim.restart_stats();
        Ok(sim)
    }

    fn restart_stats(&mut self) {
        let contact = self.model.contact();
        self.stats = contact.map(|_| ContactStats::default());
        self.was_in_contact = contact.is_some_and(|c| c.in_contact);
    }

    /// Changes the step to `dt_s` (finite, > 0) before the first step after a start or a
    /// reset; refused after it, since the clock counts steps of one `dt_s`.
    pub fn set_dt_s(&mut self, dt_s: f64) -> Result<(), RunError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(RunError::BadStep(dt_s));
        }
        if self.k > 0 && dt_s != self.dt_s {
            return Err(RunError::StepChanged {
                from_s: self.dt_s,
                to_s: dt_s,
            });
        }
        self.dt_s = dt_s;
        Ok(())
    }

    /// Starts again from `state` at t = 0.
    pub fn reset(&mut self, state: &State) {
        self.model.reset(state);
        self.k = 0;
        self.restart_stats();
    }

    /// Advances one step with `throttles` held, each a finite number in [0, 1]
    /// ([`crate::airframe::throttles_in_range`]); others are refused, the model not stepped.
    pub fn step(&mut self, throttles: &Throttles) -> Result<(), RunError> {
        let t_s = self.t_s();
        if !crate::airframe::throttles_in_range(throttles) {
            return Err(RunError::BadThrottles {
                model: self.model.kind(),
                t_s,
                throttles: *throttles,
            });
        }
        // The speed before the step, for the touch-down figure (models with a ground only).
        let speed_before = self
            .stats
            .map(|_| self.model.state().velocity_body_mps.norm());
        self.model.step(t_s, throttles, self.dt_s);
        self.k += 1;
        let state = self.model.state();
        if !state.is_finite() {
            return Err(RunError::Diverged {
                model: self.model.kind(),
                t_s: self.t_s(),
            });
        }
        if let (Some(st), Some(c)) = (self.stats.as_mut(), self.model.contact()) {
            st.peak_force_n = st.peak_force_n.max(c.normal_force_n);
            st.max_penetration_m = st.max_penetration_m.max(c.penetration_m);
            if c.in_contact && !self.was_in_contact && st.touchdown_t_s.is_none() {
                st.touchdown_t_s = Some(time_of(self.k, self.dt_s));
                st.touchdown_speed_mps = speed_before;
            }
            self.was_in_contact = c.in_contact;
        }
        Ok(())
    }

    /// The model's state now.
    pub fn state(&self) -> State {
        self.model.state()
    }

    /// Time now, s: steps × dt, rounded to the nanosecond.
    pub fn t_s(&self) -> f64 {
        time_of(self.k, self.dt_s)
    }

    /// Steps taken since the start or the last reset.
    pub fn steps(&self) -> u64 {
        self.k
    }

    /// The step, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Which model steps.
    pub fn kind(&self) -> ModelKind {
        self.model.kind()
    }

    /// Ground contact now, for models with a ground.
    pub fn contact(&self) -> Option<Contact> {
        self.model.contact()
    }

    /// The wind now, earth frame, m/s.
    pub fn wind_earth_mps(&self) -> nalgebra::Vector3<f64> {
        self.model.wind_earth_mps(self.t_s())
    }

    /// Rotor speeds now, rad/s, with `throttles` applied from now on, for airframes whose
    /// rotors have a `max_speed_radps` ([`Model::rotor_speeds_radps`]).
    pub fn rotor_speeds_radps(
        &self,
        throttles: &Throttles,
    ) -> Option<[f64; crate::airframe::N_ROTORS]> {
        self.model.rotor_speeds_radps(throttles)
    }

    /// What an accelerometer reads now with `throttles` applied
    /// ([`Model::specific_force_body_mps2`]), body axes, m/s².
    pub fn specific_force_body_mps2(&self, throttles: &Throttles) -> nalgebra::Vector3<f64> {
        self.model.specific_force_body_mps2(self.t_s(), throttles)
    }

    /// Contact figures over every step since the start, for models with a ground.
    pub fn contact_stats(&self) -> Option<ContactStats> {
        self.stats
    }

    /// The model.
    pub fn model(&self) -> &M {
        &self.model
    }
}
