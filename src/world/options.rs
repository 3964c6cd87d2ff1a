//! What a world is built from: each vehicle as it starts, the world's options, and why a
//! world cannot be built or stepped.

use crate::airframe::{Airframe, Throttles};
use crate::forces::{ForceOptions, Forces};
use crate::frames::State;
use crate::models::{ModelKind, RapierOptions};
use crate::wind::WindField;

/// The most vehicles one world holds.
pub const MAX_VEHICLES: usize = 10_000;

/// One vehicle of a world as it starts.
#[derive(Debug, Clone)]
pub struct VehicleSpec {
    /// Its name (unique in the world).
    pub name: String,
    /// Its airframe.
    pub airframe: Airframe,
    /// Its state at t = 0.
    pub initial: State,
}

/// How a world is built.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct WorldOptions {
    /// The rapier world: substeps, gyroscopic term, ground plane (`rapier` only; default
    /// [`RapierOptions::default`], open air).
    pub rapier: RapierOptions,
    /// The optional forces of every vehicle's list (default none).
    pub forces: ForceOptions,
    /// gym-pybullet-drones' downwash between the vehicles (default off).
    pub downwash: bool,
    /// rapier's continuous collision detection on every vehicle, so that a vehicle crossing
    /// more than its own thickness (or an obstacle's) in one step does not pass through it
    /// (`rapier` only; default on).
    pub ccd: bool,
    /// Whether the vehicles collide with each other (default true). Off, rapier's collision
    /// groups let each touch the ground and the obstacles only, and vehicles may start inside
    /// each other: a batch of independent environments sharing one world.
    pub vehicles_collide: bool,
    /// The wind every vehicle flies through (default none, still air). It is uniform in
    /// space: each vehicle sees the same wind at the same time, gusts and turbulence
    /// included. A vehicle's wake does not change it (the downwash is a force of its own).
    pub wind: Option<WindField>,
}

with_options!(WorldOptions);

impl Default for WorldOptions {
    fn default() -> Self {
        Self {
            rapier: RapierOptions::default(),
            forces: ForceOptions::default(),
            downwash: false,
            ccd: true,
            vehicles_collide: true,
            wind: None,
        }
    }
}

impl WorldOptions {
    /// A vehicle's force list: its airframe's forces with the options' extras, in the
    /// world's wind.
    pub(super) fn forces(&self, airframe: &Airframe) -> Forces {
        let forces = Forces::new(airframe, self.forces);
        match &self.wind {
            Some(w) => forces.with_wind(w.clone()),
            None => forces,
        }
    }
}

/// Why a world cannot be built or stepped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum WorldError {
    /// No vehicle.
    #[error("a world needs at least one vehicle")]
    Empty,
    /// More than [`MAX_VEHICLES`].
    #[error("{0} vehicles: a world holds at most {MAX_VEHICLES}")]
    TooMany(usize),
    /// Two vehicles or obstacles with one name, or one named `ground`.
    #[error("two vehicles or obstacles are named '{0}' (and 'ground' is the ground's)")]
    DuplicateName(String),
    /// An obstacle that cannot be.
    #[error("obstacle '{name}': {why}")]
    Obstacle {
        /// The obstacle's or vehicle's name.
        name: String,
        /// Why.
        why: String,
    },
    /// Two vehicles, or a vehicle and an obstacle, overlap at the start.
    #[error("vehicle '{vehicle}' starts inside {other}")]
    Overlap {
        /// The vehicle's name.
        vehicle: String,
        /// The other vehicle's name.
        other: String,
    },
    /// A model without the vehicles' interactions.
    #[error(
        "a world of vehicles runs on rapier or full, not {0} (which flies each vehicle alone)"
    )]
    Model(ModelKind),
    /// The downwash asked for a vehicle whose airframe has no coefficients.
    #[error("vehicle '{vehicle}': the downwash needs gym-pybullet-drones' dw_coeff_1..3 and prop_radius in its airframe's <properties>, which {airframe} has not")]
    NoDownwash {
        /// The vehicle's name.
        vehicle: String,
        /// The airframe's name.
        airframe: String,
    },
    /// A vehicle index past the last.
    #[error("no vehicle {index}: the world has {vehicles}")]
    NoVehicle {
        /// The vehicle's index, from 0.
        index: usize,
        /// How many vehicles the world has.
        vehicles: usize,
    },
    /// Throttles for another number of vehicles.
    #[error("{given} throttle sets for {vehicles} vehicles")]
    Throttles {
        /// How many were given.
        given: usize,
        /// How many vehicles the world has.
        vehicles: usize,
    },
    /// A vehicle's throttles outside [0, 1] ([`crate::airframe::throttles_in_range`]).
    #[error(
        "vehicle '{vehicle}': throttles {throttles:?}: each must be a finite number in [0, 1]"
    )]
    BadThrottles {
        /// The vehicle's name.
        vehicle: String,
        /// The throttles.
        throttles: Throttles,
    },
}
