//! A world's vehicles flown together, each under its own [`Pilot`] (open loop, or its
//! controller with its sensors and disturbance pulses), the world stepped once per step for
//! all of them: the single-vehicle run of [`crate::sim::Runner`], vehicle by vehicle.

use super::{World, WorldError};
use crate::airframe::Throttles;
use crate::frames::State;
use crate::models::{Contact, ModelKind};
use crate::sim::{Pilot, Plant, RunError, RunOptions, Sample};
use nalgebra::Vector3;

/// Why a world's flight stopped.
#[derive(Debug, thiserror::Error)]
pub enum FlyError {
    /// A vehicle's run (a diverged state, a controller's bad output, bad options).
    #[error("vehicle '{vehicle}': {error}")]
    Run { vehicle: String, error: RunError },
    /// The world's own.
    #[error(transparent)]
    World(#[from] WorldError),
    /// The run's step, duration and sample period.
    #[error(transparent)]
    Options(RunError),
    /// A pilot for each vehicle is needed.
    #[error("{pilots} pilots for {vehicles} vehicles")]
    Pilots { pilots: usize, vehicles: usize },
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
    /// A world has no wind yet.
    fn wind_earth_mps(&self) -> Vector3<f64> {
        Vector3::zeros()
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
    let n = world.len();
    if pilots.len() != n {
        return Err(FlyError::Pilots {
            pilots: pilots.len(),
            vehicles: n,
        });
    }
    let names = world.names().to_vec();
    let run = |i: usize| {
        let vehicle = names[i].clone();
        move |error| FlyError::Run { vehicle, error }
    };
    let (steps, every) = options.steps().map_err(FlyError::Options)?;
    let dt = options.dt_s;
    let mut u: Vec<Throttles> = Vec::new();
    for (i, pilot) in pilots.iter_mut().enumerate() {
        let seat = Seat {
            world,
            i,
            k: 0,
            dt_s: dt,
        };
        pilot.read_sensors(&seat, None);
        let throttles = pilot.throttles_for(0, &seat).map_err(run(i))?;
        sink(i, &pilot.sample(&seat, throttles)).map_err(FlyError::Sink)?;
        u.push(throttles);
    }
    for k in 1..=steps {
        let t_s = crate::sim::time_of(k - 1, dt);
        if let Some(i) = u.iter().position(|d| d.iter().any(|x| !x.is_finite())) {
            return Err(run(i)(RunError::BadThrottles {
                model: world.kind(),
                t_s,
                throttles: u[i],
            }));
        }
        world.step(t_s, &u, dt)?;
        for (i, pilot) in pilots.iter_mut().enumerate() {
            let seat = Seat {
                world,
                i,
                k,
                dt_s: dt,
            };
            if !seat.state().is_finite() {
                return Err(run(i)(RunError::Diverged {
                    model: world.kind(),
                    t_s: seat.t_s(),
                }));
            }
            pilot.read_sensors(&seat, Some(&u[i]));
            u[i] = pilot.throttles_for(k, &seat).map_err(run(i))?;
            if k.is_multiple_of(every) || k == steps {
                sink(i, &pilot.sample(&seat, u[i])).map_err(FlyError::Sink)?;
            }
        }
    }
    Ok(())
}
