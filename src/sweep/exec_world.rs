//! One run of a sweep over a world of vehicles: each model's worst vehicle's metrics.

use super::bands::{Bands, RunSeries};
use super::failure::Failure;
use super::file::Sweep;
use super::record::{RunMetrics, RunRecord};
use crate::control::ReferenceSchedule;
use crate::models::ModelKind;
use crate::scenario::{Hooks, Scenario, WorldSink};
use crate::sim::{RunError, Sample};
use nalgebra::Vector3;

/// Position errors and tilt of each model over a world's vehicles, from every sample.
struct WorldTracker<'a> {
    /// Each vehicle's reference (`None`: open loop) and start.
    vehicles: Vec<(Option<&'a ReferenceSchedule>, Vector3<f64>)>,
    /// Per model: largest tilt, largest error, sum of squared errors, samples, and each
    /// vehicle's last error.
    per_model: Vec<(ModelKind, f64, f64, f64, u64, Vec<f64>)>,
    /// The first model's first vehicle's decimated series, for the percentile bands.
    bands: Bands,
}

impl WorldSink for WorldTracker<'_> {
    fn sample(&mut self, model: ModelKind, vehicle: usize, s: &Sample) -> Result<(), RunError> {
        if vehicle == 0 {
            self.bands.take(model, s);
        }
        let Some((reference, start)) = self.vehicles.get(vehicle) else {
            return Ok(());
        };
        let target = reference.map_or(*start, |r| r.at(s.t_s).position_earth_m);
        let e = (s.state.position_earth_m - target).norm();
        let a = &s.state.attitude;
        let tilt = a.roll_rad.abs().max(a.pitch_rad.abs()).to_degrees();
        let n = self.vehicles.len();
        let k = match self.per_model.iter().position(|m| m.0 == model) {
            Some(k) => k,
            None => {
                self.per_model
                    .push((model, 0.0, 0.0, 0.0, 0, vec![f64::NAN; n]));
                self.per_model.len() - 1
            }
        };
        let m = &mut self.per_model[k];
        m.1 = m.1.max(tilt);
        m.2 = m.2.max(e);
        m.3 += e * e;
        m.4 += 1;
        m.5[vehicle] = e;
        Ok(())
    }
}

/// The largest finite value, NaN when there is none.
fn worst(values: impl Iterator<Item = f64>) -> f64 {
    values
        .filter(|v| v.is_finite())
        .fold(f64::NAN, |a, b| if a.is_nan() { b } else { a.max(b) })
}

/// Run `i` of a sweep of a world: the parameters set on their vehicle (or on every vehicle),
/// each vehicle's airframe loaded for the run, every model's row with each metric its worst
/// vehicle's, and the world's separation and collisions; `Err` with the parameters and why
/// when the run cannot start.
pub(super) fn run_world(
    sweep: &Sweep,
    base: &Scenario,
    i: u64,
    params: Vec<f64>,
    series_out: &mut RunSeries,
) -> Result<Vec<RunRecord>, (Vec<f64>, String)> {
    let mut scenario = base.clone();
    // The world's own parameters first: the wind blows on every vehicle, and vehicle i's
    // sensor noise has the world's seed + i, as in the file.
    for (varied, value) in sweep.vary.iter().zip(&params) {
        let p = varied.parameter;
        if p.is_world_wide() {
            if let Err(why) = p.apply_to_scenario(&mut scenario, *value) {
                return Err((params.clone(), format!("{}: {why}", varied.name)));
            }
        }
    }
    let (wind, sensors) = (scenario.wind.clone(), scenario.sensors);
    let Some(plan) = scenario.world.as_mut() else {
        return Err((params, "not a world".into()));
    };
    for (i, (_, sc)) in plan.vehicles.iter_mut().enumerate() {
        sc.wind = wind.clone();
        if let (Some(mine), Some(world)) = (sc.sensors.as_mut(), sensors) {
            mine.seed = world.seed.wrapping_add(i as u64);
        }
    }
    let mut airframes = Vec::new();
    for (name, v) in &plan.vehicles {
        match v.airframe.load() {
            Ok(a) => airframes.push(a),
            Err(e) => return Err((params, format!("vehicle '{name}': {e}"))),
        }
    }
    for (varied, value) in sweep.vary.iter().zip(&params) {
        let (name, p, target) = (&varied.name, varied.parameter, &varied.vehicle);
        if p.is_world_wide() {
            continue;
        }
        let mut found = false;
        for ((vehicle, sc), airframe) in plan.vehicles.iter_mut().zip(airframes.iter_mut()) {
            if target.as_ref().is_some_and(|t| t != vehicle) {
                continue;
            }
            found = true;
            if p.is_airframe() {
                p.apply_to_airframe(airframe, *value);
            } else if let Err(why) = p.apply_to_scenario(sc, *value) {
                return Err((params.clone(), format!("{name}: {why}")));
            }
        }
        if !found {
            return Err((
                params.clone(),
                format!("{name}: the world has no such vehicle"),
            ));
        }
    }
    let prepared = scenario
        .prepare_world_with(airframes)
        .map_err(|e| (params.clone(), e.to_string()))?;
    let mut tracker = WorldTracker {
        vehicles: prepared
            .vehicles
            .iter()
            .map(|(_, p)| {
                (
                    p.scenario.controller.as_ref().map(|c| &c.reference),
                    p.scenario.initial.position_earth_m,
                )
            })
            .collect(),
        per_model: Vec::new(),
        bands: Bands::new(&scenario, i),
    };
    let outcome = prepared.run(&mut tracker, Hooks::default());
    *series_out = std::mem::take(&mut tracker.bands.series);
    let outcome = outcome.map_err(|e| (params.clone(), e.to_string()))?;
    let closed_loop = prepared
        .vehicles
        .iter()
        .any(|(_, p)| p.scenario.controller.is_some());
    let names: Vec<&str> = prepared.vehicles.iter().map(|(n, _)| n.as_str()).collect();
    Ok(outcome
        .models
        .iter()
        .map(|r| {
            let kind = r.model;
            let (tilt, max_e, rms, last) = tracker
                .per_model
                .iter()
                .find(|m| m.0 == kind)
                .map_or((f64::NAN, f64::NAN, f64::NAN, Vec::new()), |m| {
                    (m.1, m.2, (m.3 / m.4.max(1) as f64).sqrt(), m.5.clone())
                });
            let of = |f: &dyn Fn(&crate::report::Metrics) -> Option<f64>| {
                worst(outcome.vehicles.iter().filter_map(|v| {
                    v.metrics
                        .iter()
                        .find(|(m, _)| *m == kind)
                        .and_then(|(_, m)| f(m))
                }))
            };
            let collisions = r.collisions();
            let metrics = RunMetrics {
                max_tilt_deg: tilt,
                max_position_error_m: max_e,
                rms_position_error_m: rms,
                settling_time_s: of(&|m| m.settling_time_s),
                touchdown_speed_mps: f64::NAN,
                rise_time_s: of(&|m| m.rise_time_s),
                overshoot_pct: of(&|m| m.overshoot.map(|o| 100.0 * o)),
                steady_state_error_m: of(&|m| m.steady_state_error_m),
                peak_throttle: of(&|m| Some(m.peak_throttle)),
                saturated_s: of(&|m| Some(m.saturated_s)),
                min_separation_m: r.min_separation.as_ref().map_or(f64::NAN, |s| s.distance_m),
                collisions: collisions.as_ref().map_or(f64::NAN, |c| c.len() as f64),
                first_collision_s: collisions
                    .as_ref()
                    .and_then(|c| c.first())
                    .map_or(f64::NAN, |c| c.t_s),
            };
            let lost = last
                .iter()
                .enumerate()
                .filter(|(_, e)| e.is_finite())
                .max_by(|a, b| a.1.total_cmp(b.1));
            let first = collisions.as_ref().and_then(|c| c.first().copied());
            // A collision comes before the rest: what follows it (a tumble) is its consequence.
            let failure = Failure::judge(
                kind,
                r.stopped.as_ref().map(|s| s as &dyn std::fmt::Display),
                first
                    .as_ref()
                    .filter(|_| sweep.fail_on_collision)
                    .map(|c| (&*c.vehicle, &*c.other, c.t_s)),
                tilt,
                closed_loop
                    .then_some(lost)
                    .flatten()
                    .map(|(v, e)| (*e, Some(names.get(v).copied().unwrap_or("?")))),
            );
            RunRecord {
                run: i,
                model: kind,
                params: params.clone(),
                failure,
                metrics,
            }
        })
        .collect())
}
