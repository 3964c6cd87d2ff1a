//! Runs: a model stepped under a [`Drive`] to the end of its duration, sampled at a fixed
//! period, open loop or under a controller.

use super::sink::SampleSink;
use super::stepper::Simulator;
use super::types::{
    time_of, whole_steps, RunError, RunOptions, RunSummary, Sample, StopReason, Trajectory,
};
use crate::airframe::Throttles;
use crate::control::{Controller, Measurement, ReferenceSchedule};
use crate::frames::State;
use crate::input::InputSchedule;
use crate::models::{Contact, Model};
use crate::sensors::{Reading, Sensors};

/// What sets the throttles.
pub enum Drive<'a> {
    /// The schedule's throttles (trim or base plus pulses).
    OpenLoop(&'a InputSchedule),
    /// A controller, sampled and held at its own period, with the schedule's pulses added to
    /// its output as a disturbance.
    ClosedLoop {
        /// The controller.
        controller: &'a mut dyn Controller,
        /// Its reference over time.
        reference: &'a ReferenceSchedule,
        /// Disturbance pulses (the schedule's base is ignored).
        disturbance: &'a InputSchedule,
    },
}

/// A state at which a run stops early, with the reason.
pub type StopCondition<'a> = &'a (dyn Fn(&State) -> Option<StopReason> + Sync);

/// What a [`Pilot`] reads of the vehicle it flies: a [`Simulator`], or one vehicle of a world
/// of many.
pub trait Plant {
    /// Which model steps it.
    fn kind(&self) -> crate::models::ModelKind;
    /// Its state now.
    fn state(&self) -> State;
    /// Time now, s.
    fn t_s(&self) -> f64;
    /// The step, s.
    fn dt_s(&self) -> f64;
    /// Ground contact now, for models with a ground.
    fn contact(&self) -> Option<Contact>;
    /// The wind now, earth frame, m/s.
    fn wind_earth_mps(&self) -> nalgebra::Vector3<f64>;
    /// Rotor speeds now with `throttles` applied from now on, rad/s.
    fn rotor_speeds_radps(&self, throttles: &Throttles)
        -> Option<[f64; crate::airframe::N_ROTORS]>;
    /// What an accelerometer reads now with `throttles` applied, body axes, m/s².
    fn specific_force_body_mps2(&self, throttles: &Throttles) -> nalgebra::Vector3<f64>;
}

impl<M: Model + ?Sized> Plant for Simulator<M> {
    fn kind(&self) -> crate::models::ModelKind {
        Simulator::kind(self)
    }
    fn state(&self) -> State {
        Simulator::state(self)
    }
    fn t_s(&self) -> f64 {
        Simulator::t_s(self)
    }
    fn dt_s(&self) -> f64 {
        Simulator::dt_s(self)
    }
    fn contact(&self) -> Option<Contact> {
        Simulator::contact(self)
    }
    fn wind_earth_mps(&self) -> nalgebra::Vector3<f64> {
        Simulator::wind_earth_mps(self)
    }
    fn rotor_speeds_radps(
        &self,
        throttles: &Throttles,
    ) -> Option<[f64; crate::airframe::N_ROTORS]> {
        Simulator::rotor_speeds_radps(self, throttles)
    }
    fn specific_force_body_mps2(&self, throttles: &Throttles) -> nalgebra::Vector3<f64> {
        Simulator::specific_force_body_mps2(self, throttles)
    }
}

/// What sets one vehicle's throttles step by step: its [`Drive`], the controller's held
/// output and period, and its sensors. A [`Runner`] is a pilot and a [`Simulator`]; a world
/// of many vehicles has a pilot each.
pub struct Pilot<'a> {
    drive: Drive<'a>,
    ctrl_every: u64,
    held: Throttles,
    /// Contact seen at any step since the controller's last update: a touch shorter than the
    /// controller period is not missed.
    touched: bool,
    /// The sensors, and the throttles held before t = 0.
    sensors: Option<(Sensors, Throttles)>,
}

impl<'a> Pilot<'a> {
    /// A pilot for `drive` at step `dt_s`: refused when a controller's period is not a whole
    /// number of steps.
    pub fn new(drive: Drive<'a>, dt_s: f64) -> Result<Self, RunError> {
        let ctrl_every = match &drive {
            Drive::ClosedLoop { controller, .. } => whole_steps(controller.period_s(), dt_s)
                .ok_or(RunError::BadControllerPeriod {
                    period_s: controller.period_s(),
                    dt_s,
                })?,
            Drive::OpenLoop(_) => 1,
        };
        Ok(Self {
            drive,
            ctrl_every,
            held: [0.0; 4],
            touched: false,
            sensors: None,
        })
    }

    /// The same pilot with `sensors` between the vehicle and the controller (see
    /// [`Runner::with_sensors`]).
    pub fn with_sensors(mut self, sensors: Sensors, before_start: Throttles) -> Self {
        self.sensors = Some((sensors, before_start));
        self
    }

    /// The sensors measure the vehicle now, `held` the throttles of the step that led here
    /// (`None` at the start).
    pub fn read_sensors(&mut self, plant: &dyn Plant, held: Option<&Throttles>) {
        if let Some((sensors, before)) = self.sensors.as_mut() {
            let throttles = held.unwrap_or(before);
            let force = plant.specific_force_body_mps2(throttles);
            let speeds = plant.rotor_speeds_radps(throttles);
            sensors.measure_with_speeds(&plant.state(), &force, speeds);
        }
    }

    /// What the sensors deliver now (`None` without sensors).
    fn reading(&self) -> Option<Reading> {
        self.sensors.as_ref().and_then(|(s, _)| s.reading())
    }

    /// The throttles from step `k` on, the vehicle being as `plant` says.
    pub fn throttles_for(&mut self, k: u64, plant: &dyn Plant) -> Result<Throttles, RunError> {
        self.touched |= plant.contact().is_some_and(|c| c.in_contact);
        match &mut self.drive {
            Drive::OpenLoop(s) => Ok(s.throttles_at(k)),
            Drive::ClosedLoop {
                controller,
                reference,
                disturbance,
            } => {
                if k.is_multiple_of(self.ctrl_every) {
                    let t_s = time_of(k, plant.dt_s());
                    let reading = self.sensors.as_ref().and_then(|(s, _)| s.reading());
                    let measured = Measurement {
                        state: reading.map_or_else(|| plant.state(), |r| r.state),
                        specific_force_body_mps2: reading.map(|r| r.specific_force_body_mps2),
                        rotor_speeds_radps: match reading {
                            Some(r) => r.rotor_speeds_radps,
                            None => plant.rotor_speeds_radps(&self.held),
                        },
                        contact: plant.contact().map(|c| Contact {
                            in_contact: self.touched,
                            ..c
                        }),
                    };
                    self.touched = false;
                    let out = controller.update(t_s, &measured, &reference.at(t_s));
                    if !crate::airframe::throttles_in_range(&out) {
                        return Err(RunError::BadControllerOutput {
                            model: plant.kind(),
                            t_s,
                            throttles: out,
                        });
                    }
                    self.held = out;
                }
                let d = disturbance.pulses_at(k);
                let h = self.held;
                Ok([h[0] + d[0], h[1] + d[1], h[2] + d[2], h[3] + d[3]])
            }
        }
    }

    /// The sample of the vehicle now, with `throttles` applied from now on.
    pub fn sample(&self, plant: &dyn Plant, throttles: Throttles) -> Sample {
        Sample {
            t_s: plant.t_s(),
            state: plant.state(),
            throttles,
            contact: plant.contact(),
            wind_earth_mps: plant.wind_earth_mps(),
            rotor_speeds_radps: plant.rotor_speeds_radps(&throttles),
            measured: self.reading(),
        }
    }
}

/// One model's run, a sample at a time: a loop over a [`Simulator`].
pub struct Runner<'a, M: Model + ?Sized = dyn Model> {
    sim: Simulator<M>,
    pilot: Pilot<'a>,
    stop: Option<StopCondition<'a>>,
    steps: u64,
    every: u64,
    /// The throttles from the current step on.
    next: Option<Throttles>,
    stopped: Option<StopReason>,
    done: bool,
}

impl<'a, M: Model + ?Sized> Runner<'a, M> {
    /// A run of `sim` (from its current state, at t = 0) under `drive` for `options`;
    /// `stop` ends it early at the first step where it gives a reason (that sample is kept).
    pub fn new(
        sim: Simulator<M>,
        drive: Drive<'a>,
        options: &RunOptions,
        stop: Option<StopCondition<'a>>,
    ) -> Result<Self, RunError> {
        let (steps, every) = options.steps()?;
        let dt = options.dt_s;
        if sim.dt_s() != dt {
            return Err(RunError::StepMismatch {
                simulator_s: sim.dt_s(),
                run_s: dt,
            });
        }
        Ok(Self {
            sim,
            pilot: Pilot::new(drive, dt)?,
            stop,
            steps,
            every,
            next: None,
            stopped: None,
            done: false,
        })
    }

    /// The same run with `sensors` between the model and the controller (and in the samples);
    /// `before_start` are the throttles held before t = 0, for the accelerometer's first
    /// reading (hover trim for a vehicle that was flying).
    pub fn with_sensors(mut self, sensors: Sensors, before_start: Throttles) -> Self {
        self.pilot = self.pilot.with_sensors(sensors, before_start);
        self
    }

    /// The next sample (t = 0 first, then every `sample_s`, and the last step always), or
    /// `None` when the run has ended.
    pub fn next_sample(&mut self) -> Result<Option<Sample>, RunError> {
        if self.done {
            return Ok(None);
        }
        let Some(mut u) = self.next else {
            self.pilot.read_sensors(&self.sim, None);
            let u = self.pilot.throttles_for(0, &self.sim)?;
            self.next = Some(u);
            self.stopped = self.stop.and_then(|f| f(&self.sim.state()));
            self.done = self.steps == 0 || self.stopped.is_some();
            return Ok(Some(self.pilot.sample(&self.sim, u)));
        };
        loop {
            self.sim.step(&u)?;
            self.pilot.read_sensors(&self.sim, Some(&u));
            let k = self.sim.steps();
            self.stopped = self.stop.and_then(|f| f(&self.sim.state()));
            let last = k == self.steps || self.stopped.is_some();
            // The throttles from this step on (at the last step: what would be applied
            // next, so the last sample shows it like every other).
            u = self.pilot.throttles_for(k, &self.sim)?;
            self.next = Some(u);
            if last {
                self.done = true;
            }
            if k.is_multiple_of(self.every) || last {
                return Ok(Some(self.pilot.sample(&self.sim, u)));
            }
        }
    }

    /// True once the last sample has been given.
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// How the run ended (so far).
    pub fn summary(&self) -> RunSummary {
        RunSummary {
            model: self.sim.kind(),
            steps: self.sim.steps(),
            end_t_s: self.sim.t_s(),
            stopped: self.stopped.clone(),
            contact: self.sim.contact_stats(),
        }
    }

    /// The simulator, in the state the run left it.
    pub fn into_simulator(self) -> Simulator<M> {
        self.sim
    }
}

/// Steps `model` through `schedule` and samples it every `sample_s` (t = 0 first, and the
/// last step always), keeping every sample.
pub fn run(
    model: &mut dyn Model,
    schedule: &InputSchedule,
    options: &RunOptions,
) -> Result<Trajectory, RunError> {
    run_with(model, Drive::OpenLoop(schedule), options, None)
}

/// Steps `model` under `drive`, sampling every `sample_s` and keeping every sample; stops
/// early at the first step where `stop` returns a reason (that sample is kept).
pub fn run_with<'a>(
    model: &'a mut dyn Model,
    drive: Drive<'a>,
    options: &RunOptions,
    stop: Option<StopCondition<'a>>,
) -> Result<Trajectory, RunError> {
    let mut samples = Vec::new();
    let summary = run_into(model, drive, options, stop, &mut samples)?;
    Ok(Trajectory {
        model: summary.model,
        samples,
        stopped: summary.stopped,
        contact: summary.contact,
    })
}

/// As [`run_with`], streaming every sample into `sink` instead of keeping them.
pub fn run_into<'a>(
    model: &'a mut dyn Model,
    drive: Drive<'a>,
    options: &RunOptions,
    stop: Option<StopCondition<'a>>,
    sink: &mut dyn SampleSink,
) -> Result<RunSummary, RunError> {
    let sim = Simulator::new(Box::new(model), options.dt_s)?;
    let mut runner = Runner::new(sim, drive, options, stop)?;
    let kind = runner.sim.kind();
    while let Some(s) = runner.next_sample()? {
        sink.sample(kind, &s)?;
    }
    Ok(runner.summary())
}
