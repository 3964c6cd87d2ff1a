//! A world's vehicles flown together, each under its own [`Pilot`] (open loop, or its
//! controller with its sensors and disturbance pulses), the world stepped once per step for
//! all of them: the single-vehicle run of [`crate::sim::Runner`], vehicle by vehicle.

use super::{World, WorldError};
use crate::airframe::Throttles;
use crate::frames::State;
use crate::models::{Contact, ModelKind};
use crate::sim::{Pilot, Plant, RunError, RunOptions, Sample, StopReason};

/// A state of vehicle `i` at which a world's flight stops early, with the reason.
pub type WorldStop<'a> = &'a (dyn Fn(usize, &State) -> Option<StopReason> + Sync);
use nalgebra::Vector3;

/// Why a world's flight stopped.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FlyError {
    /// A vehicle's run (a diverged state, a controller's bad output, bad options).
    #[error("vehicle '{vehicle}': {error}")]
    Run {
        /// The vehicle's name.
        vehicle: String,
        /// The underlying error.
        error: RunError,
    },
    /// The world's own.
    #[error(transparent)]
    World(#[from] WorldError),
    /// The run's step, duration and sample period.
    #[error(transparent)]
    Options(RunError),
    /// A pilot for each vehicle is needed.
    #[error("{pilots} pilots for {vehicles} vehicles")]
    Pilots {
        /// How many pilots were given.
        pilots: usize,
        /// How many vehicles the world has.
        vehicles: usize,
    },
    /// The caller's sink refused a sample.
    #[error("{0}")]
    Sink(String),
}

/// Vehicle `i` of a world after `k` steps of `dt_s`, as its pilot sees it.
struct Seat<'w> {
    world: &'w World,
    i: usize,
    k: u64,
    dt_s: f64,
}

impl Plant for Seat<'_> {
    fn kind(&self) -> ModelKind {
        self.world.kind()
    }
    fn state(&self) -> State {
        self.world.state(self.i).unwrap_or_default()
    }
    fn t_s(&self) -> f64 {
        crate::sim::time_of(self.k, self.dt_s)
    }
    fn dt_s(&self) -> f64 {
        self.dt_s
    }
    /// A world reports its vehicles' contacts as events ([`World::contacts`]), not as the
    /// single-vehicle ground contact.
    fn contact(&self) -> Option<Contact> {
        None
    }
    fn wind_earth_mps(&self) -> Vector3<f64> {
        self.world.wind_earth_mps(self.t_s())
    }
    fn rotor_speeds_radps(
        &self,
        throttles: &Throttles,
    ) -> Option<[f64; crate::airframe::N_ROTORS]> {
        self.world.rotor_speeds_radps(self.i, throttles)
    }
    fn specific_force_body_mps2(&self, throttles: &Throttles) -> Vector3<f64> {
        self.world
            .specific_force_body_mps2(self.i, self.t_s(), throttles)
    }
}

/// The clock of a world's flight: where it is, and the throttles from the current step on.
struct Clock {
    steps: u64,
    every: u64,
    dt_s: f64,
    /// Steps taken.
    k: u64,
    /// The throttles from step `k` on; empty before the first round.
    u: Vec<Throttles>,
    /// The vehicle whose stop condition ended the flight, and why.
    stopped: Option<(usize, StopReason)>,
    done: bool,
}

impl Clock {
    fn new(world: &World, pilots: usize, options: &RunOptions) -> Result<Self, FlyError> {
        if pilots != world.len() {
            return Err(FlyError::Pilots {
                pilots,
                vehicles: world.len(),
            });
        }
        let (steps, every) = options.steps().map_err(FlyError::Options)?;
        Ok(Self {
            steps,
            every,
            dt_s: options.dt_s,
            k: 0,
            u: Vec::new(),
            stopped: None,
            done: false,
        })
    }

    fn run_error(world: &World, i: usize, error: RunError) -> FlyError {
        FlyError::Run {
            vehicle: world.names()[i].clone(),
            error,
        }
    }

    /// Steps to the next sample time and gives every vehicle's sample there to `sink`;
    /// false once the flight has ended (nothing more is given).
    fn next_round(
        &mut self,
        world: &mut World,
        pilots: &mut [Pilot<'_>],
        stop: Option<WorldStop<'_>>,
        sink: &mut dyn FnMut(usize, &Sample) -> Result<(), String>,
    ) -> Result<bool, FlyError> {
        if self.done {
            return Ok(false);
        }
        let dt = self.dt_s;
        if self.u.is_empty() {
            for (i, pilot) in pilots.iter_mut().enumerate() {
                let seat = Seat {
                    world,
                    i,
                    k: 0,
                    dt_s: dt,
                };
                pilot.read_sensors(&seat, None);
                let throttles = pilot
                    .throttles_for(0, &seat)
                    .map_err(|e| Self::run_error(world, i, e))?;
                if self.stopped.is_none() {
                    self.stopped = stop.and_then(|f| f(i, &seat.state())).map(|why| (i, why));
                }
                sink(i, &pilot.sample(&seat, throttles)).map_err(FlyError::Sink)?;
                self.u.push(throttles);
            }
            self.done = self.steps == 0 || self.stopped.is_some();
            return Ok(true);
        }
        loop {
            let t_s = crate::sim::time_of(self.k, dt);
            if let Some(i) = self
                .u
                .iter()
                .position(|d| !crate::airframe::throttles_in_range(d))
            {
                return Err(Self::run_error(
                    world,
                    i,
                    RunError::BadThrottles {
                        model: world.kind(),
                        t_s,
                        throttles: self.u[i],
                    },
                ));
            }
            world.step(t_s, &self.u, dt)?;
            self.k += 1;
            let k = self.k;
            for (i, pilot) in pilots.iter_mut().enumerate() {
                let seat = Seat {
                    world,
                    i,
                    k,
                    dt_s: dt,
                };
                let state = seat.state();
                if !state.is_finite() {
                    return Err(Self::run_error(
                        world,
                        i,
                        RunError::Diverged {
                            model: world.kind(),
                            t_s: seat.t_s(),
                        },
                    ));
                }
                pilot.read_sensors(&seat, Some(&self.u[i]));
                self.u[i] = pilot
                    .throttles_for(k, &seat)
                    .map_err(|e| Self::run_error(world, i, e))?;
                if self.stopped.is_none() {
                    self.stopped = stop.and_then(|f| f(i, &state)).map(|why| (i, why));
                }
            }
            let last = k == self.steps || self.stopped.is_some();
            if k.is_multiple_of(self.every) || last {
                for (i, pilot) in pilots.iter().enumerate() {
                    let seat = Seat {
                        world,
                        i,
                        k,
                        dt_s: dt,
                    };
                    sink(i, &pilot.sample(&seat, self.u[i])).map_err(FlyError::Sink)?;
                }
                self.done = last;
                return Ok(true);
            }
        }
    }
}

/// A world's vehicles flown together, a sample round at a time: the world stepped for all
/// of them, each under its own [`Pilot`]. Each round gives every vehicle's sample at one
/// sample time (t = 0 first, then every `sample_s`, and the last step), in vehicle order.
pub struct Flight<'a> {
    world: World,
    pilots: Vec<Pilot<'a>>,
    stop: Option<WorldStop<'a>>,
    clock: Clock,
}

impl<'a> Flight<'a> {
    /// A flight of `world` for `options`, vehicle `i` under `pilots[i]`; `stop` ends it at
    /// the first step where it gives a reason for any vehicle's state (that round is kept).
    pub fn new(
        world: World,
        pilots: Vec<Pilot<'a>>,
        options: &RunOptions,
        stop: Option<WorldStop<'a>>,
    ) -> Result<Self, FlyError> {
        let clock = Clock::new(&world, pilots.len(), options)?;
        Ok(Self {
            world,
            pilots,
            stop,
            clock,
        })
    }

    /// Gives the next round's samples to `sink` with each vehicle's index; false once the
    /// flight has ended.
    pub fn next_round(
        &mut self,
        sink: &mut dyn FnMut(usize, &Sample) -> Result<(), String>,
    ) -> Result<bool, FlyError> {
        self.clock
            .next_round(&mut self.world, &mut self.pilots, self.stop, sink)
    }

    /// The world, as the flight has left it so far.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// Steps taken so far.
    pub fn steps_taken(&self) -> u64 {
        self.clock.k
    }

    /// Time now, s.
    pub fn t_s(&self) -> f64 {
        crate::sim::time_of(self.clock.k, self.clock.dt_s)
    }

    /// The vehicle (its index) whose stop condition ended the flight, and why.
    pub fn stopped(&self) -> Option<&(usize, StopReason)> {
        self.clock.stopped.as_ref()
    }
}

/// Flies `world` for `options` (its step, duration and sample period), vehicle `i` under
/// `pilots[i]`: every vehicle's samples (t = 0 first, then every `sample_s`, and the last
/// step) go to `sink` with the vehicle's index, in vehicle order at each sample time. A
/// vehicle alone in a world (or far from the others) gets exactly the samples of its
/// single-vehicle run with the same pilot.
pub fn fly(
    world: &mut World,
    pilots: &mut [Pilot<'_>],
    options: &RunOptions,
    sink: &mut dyn FnMut(usize, &Sample) -> Result<(), String>,
) -> Result<(), FlyError> {
    let mut clock = Clock::new(world, pilots.len(), options)?;
    while clock.next_round(world, pilots, None, sink)? {}
    Ok(())
}
