//! Running a world scenario (`[[vehicle]]` tables): every vehicle checked against its
//! airframe as a scenario of its own, then every model flown in lockstep. `rapier` and `full`
//! fly all the vehicles in one [`World`] (downwash between them; contact with the obstacles
//! and each other on `rapier`), `nonlinear` and `linear` fly each vehicle alone.

use super::error::ScenarioError;
use super::file::Scenario;
use super::prepared::{Hooks, Prepared, SMALL_ANGLE_LIMIT_DEG};
use crate::control::Controller;
use crate::frames::State;
use crate::models::{CollisionGeometry, ModelKind, RapierOptions};
use crate::report::{Comparison, Metrics, MetricsBuilder};
use crate::sim::{Pilot, RunError, Runner, Sample, Simulator, StopCondition, StopReason};
use crate::world::{
    ContactEvent, Flight, FlyError, Obstacle, VehicleSpec, World, WorldOptions, WorldStop,
};
use nalgebra::Vector3;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// Where a world's samples go: each with its model and the vehicle's index.
pub trait WorldSink {
    /// Takes vehicle `vehicle`'s sample on `model`.
    fn sample(&mut self, model: ModelKind, vehicle: usize, sample: &Sample)
        -> Result<(), RunError>;
}

/// A world scenario checked against its vehicles' airframes, ready to run.
#[derive(Debug, Clone)]
pub struct PreparedWorld {
    /// The scenario.
    pub scenario: Scenario,
    /// Each vehicle's name and its own scenario, prepared.
    pub vehicles: Vec<(String, Prepared)>,
    /// The obstacles.
    pub obstacles: Vec<Obstacle>,
    /// gym-pybullet-drones' downwash between the vehicles.
    pub downwash: bool,
    /// What may not mean what the user meant, each vehicle's named.
    pub warnings: Vec<String>,
}

/// The closest two vehicles came (centre to centre).
#[derive(Debug, Clone, PartialEq)]
pub struct Separation {
    /// Their distance, m.
    pub distance_m: f64,
    /// When, s (a sample time).
    pub t_s: f64,
    /// The two vehicles, in the world's order.
    pub vehicles: (String, String),
}

/// One model's flight of the world.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldModelRun {
    /// The model.
    pub model: ModelKind,
    /// Time of the last sample, s.
    pub end_t_s: f64,
    /// Why it stopped early, naming the vehicle.
    pub stopped: Option<String>,
    /// The smallest centre-to-centre distance between two vehicles at a sample time
    /// (`None` with one vehicle).
    pub min_separation: Option<Separation>,
    /// Every contact that started, in time order (`None`: the model has no contact).
    pub contacts: Option<Vec<ContactEvent>>,
}

impl WorldModelRun {
    /// The contacts with an obstacle or another vehicle (touching the ground is landing, not
    /// a collision); `None` where contact is not modelled.
    pub fn collisions(&self) -> Option<Vec<&ContactEvent>> {
        self.contacts
            .as_ref()
            .map(|c| c.iter().filter(|e| e.is_collision()).collect())
    }
}

/// One vehicle's part of a world's run.
#[derive(Debug, Clone)]
pub struct VehicleOutcome {
    /// Its name.
    pub name: String,
    /// Its airframe, as the scenario names it.
    pub airframe_label: String,
    /// The cross-model comparison of its samples.
    pub comparison: Comparison,
    /// Its closed-loop metrics per model, with a controller.
    pub metrics: Vec<(ModelKind, Metrics)>,
}

/// The result of running a world scenario.
#[derive(Debug, Clone)]
pub struct WorldOutcome {
    /// What ran.
    pub scenario: Scenario,
    /// One entry per model that ran, in the scenario's order.
    pub models: Vec<WorldModelRun>,
    /// One entry per vehicle, in the world's order.
    pub vehicles: Vec<VehicleOutcome>,
    /// What was not run, or left out, or stopped early, and why.
    pub notes: Vec<String>,
    /// What may not mean what the user meant.
    pub warnings: Vec<String>,
    /// Wall-clock time of the simulation itself.
    pub wall_time: Duration,
}

/// Warnings of several vehicles merged: one line per text, naming every vehicle it is of.
fn merge_warnings(each: &[(String, Vec<String>)]) -> Vec<String> {
    let mut texts: Vec<(String, Vec<&str>)> = Vec::new();
    for (name, warnings) in each {
        for w in warnings {
            match texts.iter_mut().find(|(t, _)| t == w) {
                Some((_, names)) => names.push(name),
                None => texts.push((w.clone(), vec![name])),
            }
        }
    }
    texts
        .into_iter()
        .map(|(text, names)| {
            let who = if names.len() == 1 {
                format!("vehicle '{}'", names[0])
            } else {
                format!("vehicles {}", names.join(", "))
            };
            format!("{who}: {text}")
        })
        .collect()
}

impl Scenario {
    /// Loads every vehicle's airframe and checks everything that depends on them (as
    /// [`Scenario::prepare`] does for one vehicle, each error naming its vehicle), then the
    /// world: vehicles overlapping each other or an obstacle at the start, and downwash
    /// coefficients, are refused.
    pub fn prepare_world(&self) -> Result<PreparedWorld, ScenarioError> {
        let plan = self.world_plan()?;
        let mut vehicles = Vec::new();
        for (name, sc) in &plan.vehicles {
            let p = sc
                .prepare()
                .map_err(|e| super::vehicles::in_vehicle(name, e))?;
            vehicles.push((name.clone(), p));
        }
        self.assemble(vehicles)
    }

    /// As [`Scenario::prepare_world`], on `airframes` (one per vehicle, in the world's
    /// order: already loaded, perhaps changed) instead of the vehicles' own, without the LQR
    /// loops' analysis: a sweep's runs call it per run.
    pub fn prepare_world_with(
        &self,
        airframes: Vec<crate::airframe::Airframe>,
    ) -> Result<PreparedWorld, ScenarioError> {
        let plan = self.world_plan()?;
        if airframes.len() != plan.vehicles.len() {
            return Err(self.invalid(
                "vehicle",
                format!(
                    "{} airframes for {} vehicles",
                    airframes.len(),
                    plan.vehicles.len()
                ),
            ));
        }
        let mut vehicles = Vec::new();
        for ((name, sc), airframe) in plan.vehicles.iter().zip(airframes) {
            let p = sc
                .prepare_with(airframe)
                .map_err(|e| super::vehicles::in_vehicle(name, e))?;
            vehicles.push((name.clone(), p));
        }
        self.assemble(vehicles)
    }

    fn world_plan(&self) -> Result<&super::file::WorldPlan, ScenarioError> {
        self.world.as_ref().ok_or_else(|| {
            self.invalid(
                "vehicle",
                "has no [[vehicle]] tables: prepare it with Scenario::prepare",
            )
        })
    }

    /// The world of these prepared vehicles, checked as a whole.
    fn assemble(&self, vehicles: Vec<(String, Prepared)>) -> Result<PreparedWorld, ScenarioError> {
        let plan = self.world_plan()?;
        let each: Vec<(String, Vec<String>)> = vehicles
            .iter()
            .map(|(n, p)| (n.clone(), p.warnings.clone()))
            .collect();
        let prepared = PreparedWorld {
            scenario: self.clone(),
            vehicles,
            obstacles: plan.obstacles.clone(),
            downwash: plan.downwash,
            warnings: merge_warnings(&each),
        };
        // The world's own checks, on the cheaper of its two engines.
        World::new(
            ModelKind::Full,
            &prepared.specs(),
            &prepared.obstacles,
            &prepared.world_options(),
        )
        .map_err(|e| self.invalid("vehicle", e.to_string()))?;
        Ok(prepared)
    }
}

/// A model's vehicles as they fly: together in a world, or each alone.
enum Fleet<'a> {
    World(Box<Flight<'a>>),
    Alone(Vec<Runner<'a>>),
}

/// The closest pair among `positions` (index, position), by sort and sweep along x:
/// `(distance, i, j)` with `i < j`.
fn closest_pair(positions: &mut [(usize, Vector3<f64>)]) -> Option<(f64, usize, usize)> {
    positions.sort_by(|a, b| a.1.x.total_cmp(&b.1.x).then(a.0.cmp(&b.0)));
    let mut best: Option<(f64, usize, usize)> = None;
    for (k, (i, p)) in positions.iter().enumerate() {
        for (j, q) in &positions[k + 1..] {
            if best.is_some_and(|(d, _, _)| q.x - p.x >= d) {
                break;
            }
            let d = (p - q).norm();
            if best.is_none_or(|(b, _, _)| d < b) {
                best = Some((d, *i.min(j), *i.max(j)));
            }
        }
    }
    best
}

impl PreparedWorld {
    /// The vehicles as a world builds them.
    fn specs(&self) -> Vec<VehicleSpec> {
        self.vehicles
            .iter()
            .map(|(name, p)| VehicleSpec {
                name: name.clone(),
                airframe: p.airframe.clone(),
                initial: p.scenario.initial,
            })
            .collect()
    }

    /// The columns of this world's CSV: a `vehicle` column, the wind's when it has one, the
    /// rotor speeds when any vehicle's airframe has them, and the sensors' readings.
    pub fn csv_columns(&self) -> crate::report::CsvColumns {
        crate::report::CsvColumns {
            vehicle: true,
            contact: false,
            wind: self.scenario.wind.is_some(),
            rotor_speeds: self
                .vehicles
                .iter()
                .any(|(_, p)| p.airframe.steady_speeds_radps(&[0.0; 4]).is_some()),
            measured: self.scenario.sensors.is_some(),
        }
    }

    fn world_options(&self) -> WorldOptions {
        let sc = &self.scenario;
        WorldOptions {
            rapier: RapierOptions {
                ground: sc.ground,
                ..RapierOptions::default()
            },
            forces: sc.forces,
            downwash: self.downwash,
            ccd: true,
            vehicles_collide: true,
            wind: sc.wind.clone(),
        }
    }

    /// Runs every model in lockstep, a sample round at a time, streaming each vehicle's
    /// samples to `sink`. With a ground, the models without one (`full`, `nonlinear`,
    /// `linear`) stop when a vehicle's collision geometry reaches z = 0, and do not run when
    /// one starts on the ground; [`WorldOutcome::notes`] says so, and what each model leaves
    /// out.
    pub fn run(
        &self,
        sink: &mut dyn WorldSink,
        mut hooks: Hooks<'_>,
    ) -> Result<WorldOutcome, ScenarioError> {
        let sc = &self.scenario;
        let fly_err = |e: FlyError| match e {
            FlyError::Run { vehicle, error } => super::vehicles::in_vehicle(
                &vehicle,
                ScenarioError::Run {
                    path: sc.source.clone(),
                    error,
                },
            ),
            other => sc.invalid("vehicle", other.to_string()),
        };
        let run_err = |name: &str, error: RunError| {
            super::vehicles::in_vehicle(
                name,
                ScenarioError::Run {
                    path: sc.source.clone(),
                    error,
                },
            )
        };
        let started = Instant::now();
        let n = self.vehicles.len();
        let names: Vec<&str> = self.vehicles.iter().map(|(n, _)| n.as_str()).collect();
        let geometry: Vec<&CollisionGeometry> =
            self.vehicles.iter().map(|(_, p)| p.geometry()).collect();
        let on_ground = |i: usize, s: &State| geometry[i].reaches_ground(s);
        let mut notes = Vec::new();
        let mut kinds = Vec::new();
        for kind in &sc.models {
            let has_ground = *kind == ModelKind::Rapier;
            if sc.ground.is_some() && !has_ground {
                if let Some(i) =
                    (0..n).find(|&i| on_ground(i, &self.vehicles[i].1.scenario.initial))
                {
                    notes.push(format!(
                        "{kind}: not run: vehicle '{}' starts on the ground, and the {kind} model has no ground",
                        names[i]
                    ));
                    continue;
                }
            }
            match kind {
                ModelKind::Rapier => {}
                ModelKind::Full if n > 1 || !self.obstacles.is_empty() => notes.push(
                    "full: contact with the obstacles and between the vehicles is not modelled (rapier models it)".into(),
                ),
                ModelKind::Full => {}
                other => notes.push(format!(
                    "{other}: each vehicle flies alone: the {other} model leaves out the downwash, the obstacles and the vehicles' contact"
                )),
            }
            if sc.wind.is_some() && kind.small_angle() {
                notes.push(super::prepared::still_air(*kind));
            }
            kinds.push(*kind);
        }
        // Every controller first, so the pilots can borrow them.
        let mut controllers: Vec<Vec<Option<Box<dyn Controller>>>> = kinds
            .iter()
            .map(|_| self.vehicles.iter().map(|(_, p)| p.controller()).collect())
            .collect();
        let ground_stop =
            |i: usize, s: &State| on_ground(i, s).then_some(StopReason::ReachedGround);
        let ground_stop: WorldStop<'_> = &ground_stop;
        type AloneStop<'g> = Box<dyn Fn(&State) -> Option<StopReason> + Sync + 'g>;
        let alone_stops: Vec<AloneStop<'_>> = geometry
            .iter()
            .map(|g| {
                let g: &CollisionGeometry = g;
                Box::new(move |s: &State| g.reaches_ground(s).then_some(StopReason::ReachedGround))
                    as AloneStop<'_>
            })
            .collect();
        let mut fleets: Vec<Fleet<'_>> = Vec::new();
        for (kind, ctrls) in kinds.iter().zip(controllers.iter_mut()) {
            let stop = (sc.ground.is_some() && *kind != ModelKind::Rapier).then_some(ground_stop);
            if kind.small_angle() {
                let mut runners = Vec::new();
                for (i, ((name, p), ctrl)) in self.vehicles.iter().zip(ctrls.iter_mut()).enumerate()
                {
                    let options = crate::models::ModelOptions {
                        rapier: RapierOptions::default(),
                        forces: sc.forces,
                        wind: sc.wind.as_ref(),
                        ..Default::default()
                    };
                    let model =
                        crate::models::build(*kind, &p.airframe, &p.scenario.initial, &options);
                    let sim = Simulator::new(model, sc.run.dt_s).map_err(|e| run_err(name, e))?;
                    let stop_i: Option<StopCondition<'_>> = stop.map(|_| &*alone_stops[i]);
                    let mut runner = Runner::new(sim, p.drive(ctrl.as_mut()), &sc.run, stop_i)
                        .map_err(|e| run_err(name, e))?;
                    if let Some((sensors, before)) = p.sensors()? {
                        runner = runner.with_sensors(sensors, before);
                    }
                    runners.push(runner);
                }
                fleets.push(Fleet::Alone(runners));
            } else {
                let world =
                    World::new(*kind, &self.specs(), &self.obstacles, &self.world_options())
                        .map_err(|e| sc.invalid("vehicle", e.to_string()))?;
                let mut pilots = Vec::new();
                for ((name, p), ctrl) in self.vehicles.iter().zip(ctrls.iter_mut()) {
                    let mut pilot = Pilot::new(p.drive(ctrl.as_mut()), sc.run.dt_s)
                        .map_err(|e| run_err(name, e))?;
                    if let Some((sensors, before)) = p.sensors()? {
                        pilot = pilot.with_sensors(sensors, before);
                    }
                    pilots.push(pilot);
                }
                let flight = Flight::new(world, pilots, &sc.run, stop).map_err(fly_err)?;
                fleets.push(Fleet::World(Box::new(flight)));
            }
        }
        let mut comparisons: Vec<Comparison> = (0..n).map(|_| Comparison::new(&kinds)).collect();
        let mut order: Vec<usize> = (0..kinds.len()).collect();
        if let Some(r) = comparisons.first().and_then(Comparison::reference) {
            order.sort_by_key(|&m| kinds[m] != r);
        }
        let mut metrics: Vec<Vec<Option<MetricsBuilder>>> = kinds
            .iter()
            .map(|_| {
                self.vehicles
                    .iter()
                    .map(|(_, p)| p.metrics_builder())
                    .collect()
            })
            .collect();
        let mut tilt = vec![vec![0.0f64; n]; kinds.len()];
        let mut closest: Vec<Option<(f64, f64, usize, usize)>> = vec![None; kinds.len()];
        let mut end_t = vec![0.0f64; kinds.len()];
        let mut round: Vec<Option<Sample>> = vec![None; n];
        let mut positions: Vec<(usize, Vector3<f64>)> = Vec::new();
        let duration = sc.run.duration_s;
        loop {
            if hooks.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(sc.invalid("run", RunError::Interrupted.to_string()));
            }
            let mut any = false;
            let mut t_now = 0.0f64;
            for &m in &order {
                round.iter_mut().for_each(|s| *s = None);
                match &mut fleets[m] {
                    Fleet::World(flight) => {
                        flight
                            .next_round(&mut |i, s| {
                                round[i] = Some(*s);
                                Ok(())
                            })
                            .map_err(fly_err)?;
                    }
                    Fleet::Alone(runners) => {
                        for (i, r) in runners.iter_mut().enumerate() {
                            round[i] = r.next_sample().map_err(|e| run_err(names[i], e))?;
                        }
                    }
                }
                positions.clear();
                for (i, s) in round.iter().enumerate() {
                    let Some(s) = s else { continue };
                    any = true;
                    t_now = t_now.max(s.t_s);
                    end_t[m] = s.t_s;
                    comparisons[i].add(kinds[m], s);
                    if let (Some(b), Some(plan)) = (
                        metrics[m][i].as_mut(),
                        &self.vehicles[i].1.scenario.controller,
                    ) {
                        b.add(s, &plan.reference.at(s.t_s).position_earth_m);
                    }
                    let a = &s.state.attitude;
                    tilt[m][i] =
                        tilt[m][i].max(a.roll_rad.abs().max(a.pitch_rad.abs()).to_degrees());
                    positions.push((i, s.state.position_earth_m));
                    sink.sample(kinds[m], i, s)
                        .map_err(|e| run_err(names[i], e))?;
                }
                if let (Some((d, i, j)), Some(t)) = (
                    closest_pair(&mut positions),
                    round.iter().flatten().next().map(|s| s.t_s),
                ) {
                    if closest[m].is_none_or(|(best, ..)| d < best) {
                        closest[m] = Some((d, t, i, j));
                    }
                }
            }
            if !any {
                break;
            }
            hooks.reached(t_now, duration);
        }
        let mut warnings = self.warnings.clone();
        let mut models = Vec::new();
        for (m, fleet) in fleets.iter().enumerate() {
            let kind = kinds[m];
            let (stopped, contacts) = match fleet {
                Fleet::World(flight) => (
                    flight
                        .stopped()
                        .map(|(i, why)| format!("vehicle '{}' {why}", names[*i])),
                    flight
                        .world()
                        .models_contact()
                        .then(|| flight.world().contacts().to_vec()),
                ),
                Fleet::Alone(runners) => {
                    let why: Vec<String> = runners
                        .iter()
                        .enumerate()
                        .filter_map(|(i, r)| {
                            let s = r.summary();
                            Some(format!(
                                "vehicle '{}' {} at t = {} s",
                                names[i], s.stopped?, s.end_t_s
                            ))
                        })
                        .collect();
                    ((!why.is_empty()).then(|| why.join("; ")), None)
                }
            };
            if let Some(why) = &stopped {
                notes.push(format!("{kind}: stopped at t = {} s: {why}", end_t[m]));
            }
            for (i, t) in tilt[m].iter().enumerate() {
                if kind.small_angle() && *t > SMALL_ANGLE_LIMIT_DEG {
                    warnings.push(format!(
                        "{kind}: vehicle '{}': roll or pitch reached {t:.1}°, past the {SMALL_ANGLE_LIMIT_DEG}° up to which the small-angle {kind} model is trusted",
                        names[i]
                    ));
                }
            }
            models.push(WorldModelRun {
                model: kind,
                end_t_s: end_t[m],
                stopped,
                min_separation: closest[m].map(|(d, t, i, j)| Separation {
                    distance_m: d,
                    t_s: t,
                    vehicles: (names[i].to_string(), names[j].to_string()),
                }),
                contacts,
            });
        }
        let vehicles = self
            .vehicles
            .iter()
            .enumerate()
            .zip(comparisons)
            .map(|((i, (name, p)), comparison)| VehicleOutcome {
                name: name.clone(),
                airframe_label: p.scenario.airframe.to_string(),
                comparison,
                metrics: kinds
                    .iter()
                    .enumerate()
                    .filter_map(|(m, k)| Some((*k, metrics[m][i].as_ref()?.finish())))
                    .collect(),
            })
            .collect();
        Ok(WorldOutcome {
            scenario: sc.clone(),
            models,
            vehicles,
            notes,
            warnings,
            wall_time: started.elapsed(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_closest_pair_is_found_by_the_sweep_as_by_every_pair() {
        // A scattered set: the sweep's early exit must not skip the closest pair.
        let mut x = 0.37f64;
        let mut next = || {
            x = (x * 3.9 * (1.0 - x)).clamp(1e-6, 1.0 - 1e-6);
            x
        };
        let points: Vec<(usize, Vector3<f64>)> = (0..200)
            .map(|i| (i, Vector3::new(10.0 * next(), 10.0 * next(), next())))
            .collect();
        let mut brute = (f64::INFINITY, 0, 0);
        for a in 0..points.len() {
            for b in a + 1..points.len() {
                let d = (points[a].1 - points[b].1).norm();
                if d < brute.0 {
                    brute = (d, a, b);
                }
            }
        }
        let mut shuffled = points.clone();
        shuffled.reverse();
        assert_eq!(closest_pair(&mut shuffled), Some(brute));
        assert_eq!(closest_pair(&mut shuffled[..1].to_vec()), None);
    }
}
