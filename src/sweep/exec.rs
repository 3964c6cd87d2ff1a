//! Running a sweep's runs, on all cores (rayon), each a function of its index alone.

use super::failure::{Failure, FLIP_DEG, LOST_M};
use super::file::Sweep;
use crate::airframe::Airframe;
use crate::control::ReferenceSchedule;
use crate::models::ModelKind;
use crate::scenario::{Hooks, Overrides, Scenario, ScenarioError, WorldSink};
use crate::sim::{RunError, Sample, SampleSink};
use nalgebra::Vector3;
use rayon::prelude::*;
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The outcome metrics of one model in one run (NaN where they do not apply).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunMetrics {
    /// Largest |roll| or |pitch|, deg.
    pub max_tilt_deg: f64,
    /// Largest distance of the centre of mass from the reference (the controller's, or the
    /// start for open-loop runs), m.
    pub max_position_error_m: f64,
    /// RMS of that distance over the samples, m.
    pub rms_position_error_m: f64,
    /// Settling time: the closed loop's 2% band, or (with a ground) the time from which the
    /// vehicle stays still, s.
    pub settling_time_s: f64,
    /// Speed at touch-down, m/s.
    pub touchdown_speed_mps: f64,
    /// Closed loop: rise time, s.
    pub rise_time_s: f64,
    /// Closed loop: overshoot of the step, %.
    pub overshoot_pct: f64,
    /// Closed loop: steady-state error, m.
    pub steady_state_error_m: f64,
    /// Closed loop: largest throttle.
    pub peak_throttle: f64,
    /// Closed loop: time with a throttle saturated, s.
    pub saturated_s: f64,
    /// A world: the smallest centre-to-centre distance between two vehicles, m.
    pub min_separation_m: f64,
    /// A world: collisions (contact starts with an obstacle or another vehicle; NaN where
    /// the model has no contact).
    pub collisions: f64,
    /// A world: when the first collision started, s (NaN: none).
    pub first_collision_s: f64,
}

/// The names of [`RunMetrics`]' fields, in its order (the run table's metric columns).
pub const METRIC_NAMES: [&str; 13] = [
    "max_tilt_deg",
    "max_position_error_m",
    "rms_position_error_m",
    "settling_time_s",
    "touchdown_speed_mps",
    "rise_time_s",
    "overshoot_pct",
    "steady_state_error_m",
    "peak_throttle",
    "saturated_s",
    "min_separation_m",
    "collisions",
    "first_collision_s",
];

impl RunMetrics {
    fn nan() -> Self {
        Self {
            max_tilt_deg: f64::NAN,
            max_position_error_m: f64::NAN,
            rms_position_error_m: f64::NAN,
            settling_time_s: f64::NAN,
            touchdown_speed_mps: f64::NAN,
            rise_time_s: f64::NAN,
            overshoot_pct: f64::NAN,
            steady_state_error_m: f64::NAN,
            peak_throttle: f64::NAN,
            saturated_s: f64::NAN,
            min_separation_m: f64::NAN,
            collisions: f64::NAN,
            first_collision_s: f64::NAN,
        }
    }

    /// The values in [`METRIC_NAMES`]' order.
    pub fn values(&self) -> [f64; METRIC_NAMES.len()] {
        [
            self.max_tilt_deg,
            self.max_position_error_m,
            self.rms_position_error_m,
            self.settling_time_s,
            self.touchdown_speed_mps,
            self.rise_time_s,
            self.overshoot_pct,
            self.steady_state_error_m,
            self.peak_throttle,
            self.saturated_s,
            self.min_separation_m,
            self.collisions,
            self.first_collision_s,
        ]
    }

    /// From values in [`METRIC_NAMES`]' order.
    pub fn from_values(v: [f64; METRIC_NAMES.len()]) -> Self {
        Self {
            max_tilt_deg: v[0],
            max_position_error_m: v[1],
            rms_position_error_m: v[2],
            settling_time_s: v[3],
            touchdown_speed_mps: v[4],
            rise_time_s: v[5],
            overshoot_pct: v[6],
            steady_state_error_m: v[7],
            peak_throttle: v[8],
            saturated_s: v[9],
            min_separation_m: v[10],
            collisions: v[11],
            first_collision_s: v[12],
        }
    }
}

/// One row of the run table: one model in one run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRecord {
    /// Run index, 0-based.
    pub run: u64,
    /// The model.
    pub model: ModelKind,
    /// The drawn parameter values, in the sweep file's order (NaN if the draw failed).
    pub params: Vec<f64>,
    /// Why it failed (`None`: it did not).
    pub failure: Option<Failure>,
    /// Its metrics.
    pub metrics: RunMetrics,
}

impl RunRecord {
    /// Whether it failed.
    pub fn failed(&self) -> bool {
        self.failure.is_some()
    }

    /// Why it failed, as the run table's `reason` column holds it (empty: it did not).
    pub fn reason(&self) -> &str {
        self.failure.as_ref().map_or("", Failure::reason)
    }
}

/// Position errors and tilt of each model, from every sample (and the samples, if asked).
struct Tracker<'a> {
    reference: Option<&'a ReferenceSchedule>,
    start: Vector3<f64>,
    /// Per model: largest tilt, largest error, sum of squared errors, samples, last error.
    per_model: Vec<(ModelKind, f64, f64, f64, u64, f64)>,
    keep: Option<Vec<(ModelKind, Sample)>>,
    /// The first model's decimated series, for the percentile bands.
    bands: Bands,
}

/// At most this many points of each run's series go into the percentile bands.
pub const BAND_POINTS: u64 = 200;

/// One run's band series as its samples come: every `stride`-th sample of one model (and, in
/// a world, of its first vehicle).
struct Bands {
    model: Option<ModelKind>,
    stride: u64,
    count: u64,
    series: RunSeries,
}

impl Bands {
    /// For run `i` of `scenario`: its first model, at most [`BAND_POINTS`] points.
    fn new(scenario: &Scenario, i: u64) -> Self {
        let samples = (scenario.run.duration_s / scenario.run.sample_s)
            .round()
            .max(1.0);
        Self {
            model: scenario.models.first().copied(),
            stride: ((samples + 1.0) / BAND_POINTS as f64)
                .ceil()
                .clamp(1.0, 1e12) as u64,
            count: 0,
            series: RunSeries {
                run: i,
                ..RunSeries::default()
            },
        }
    }

    /// Takes `s`, a sample of `model`.
    fn take(&mut self, model: ModelKind, s: &Sample) {
        if self.model != Some(model) {
            return;
        }
        if self.count.is_multiple_of(self.stride) {
            let a = s.state.attitude;
            let p = s.state.position_earth_m;
            self.series.times_s.push(s.t_s);
            self.series.values.push([
                a.roll_rad.to_degrees() as f32,
                a.pitch_rad.to_degrees() as f32,
                a.yaw_rad.to_degrees() as f32,
                p.z as f32,
                p.x as f32,
                p.y as f32,
            ]);
        }
        self.count += 1;
    }
}

/// One run's series for the percentile-band figure: the scenario's first model, every
/// `stride`-th sample: roll, pitch, yaw (deg), z, x, y (m).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunSeries {
    /// Run index.
    pub run: u64,
    /// Sample times, s.
    pub times_s: Vec<f64>,
    /// `[roll, pitch, yaw (deg), z, x, y (m)]` at those times.
    pub values: Vec<[f32; 6]>,
}

/// The samples of one run (every model's, in the order they came), for `--trajectories`.
#[derive(Debug, Clone, Default)]
pub struct RunSamples {
    /// Run index.
    pub run: u64,
    /// `(model, sample)` pairs.
    pub samples: Vec<(ModelKind, Sample)>,
}

impl SampleSink for Tracker<'_> {
    fn sample(&mut self, model: ModelKind, s: &Sample) -> Result<(), RunError> {
        if let Some(k) = self.keep.as_mut() {
            k.push((model, *s));
        }
        self.bands.take(model, s);
        let target = self
            .reference
            .map_or(self.start, |r| r.at(s.t_s).position_earth_m);
        let e = (s.state.position_earth_m - target).norm();
        let tilt = s
            .state
            .attitude
            .roll_rad
            .abs()
            .max(s.state.attitude.pitch_rad.abs())
            .to_degrees();
        if let Some(m) = self.per_model.iter_mut().find(|m| m.0 == model) {
            m.1 = m.1.max(tilt);
            m.2 = m.2.max(e);
            m.3 += e * e;
            m.4 += 1;
            m.5 = e;
        } else {
            self.per_model.push((model, tilt, e, e * e, 1, e));
        }
        Ok(())
    }
}

/// The base scenario of `sweep`, with the sweep's models.
pub fn base_scenario(sweep: &Sweep) -> Result<Scenario, ScenarioError> {
    let overrides = Overrides {
        models: sweep.models.clone(),
        ..Overrides::default()
    };
    let dir = sweep.source.parent().unwrap_or(Path::new(""));
    let base = Scenario::resolve(&sweep.scenario, dir, &overrides)?;
    // What only a world has: vehicles to address, and collisions.
    let vehicles: Vec<&str> = base
        .world
        .iter()
        .flat_map(|w| w.vehicles.iter().map(|(n, _)| n.as_str()))
        .collect();
    let invalid = |key: String, problem: String| ScenarioError::Invalid {
        path: sweep.source.clone(),
        key,
        problem,
    };
    for (k, target) in sweep.targets.iter().enumerate() {
        if let Some(t) = target.as_deref().filter(|t| !vehicles.contains(t)) {
            return Err(invalid(
                format!("vary[{}].parameter", k + 1),
                if vehicles.is_empty() {
                    format!("names vehicle '{t}', but scenario {} is one vehicle: leave out vehicle.{t}.", sweep.scenario)
                } else {
                    format!(
                        "names vehicle '{t}'; the world's vehicles: {}",
                        vehicles.join(", ")
                    )
                },
            ));
        }
    }
    if sweep.fail_on_collision && base.world.is_none() {
        return Err(invalid(
            "fail_on_collision".into(),
            format!("needs a world of [[vehicle]] tables; scenario {} is one vehicle, which collides with nothing", sweep.scenario),
        ));
    }
    Ok(base)
}

/// The base scenario's airframe, read and parsed once per sweep (issue 22: a URDF parse costs
/// about 2 M instructions, more than a short run); every run starts from a clone of it. An
/// airframe that cannot be loaded fails every run with its reason.
pub(crate) type BaseAirframe = Result<Airframe, String>;

/// Loads the base scenario's airframe once, for [`run_one_keeping`].
pub(crate) fn base_airframe(base: &Scenario) -> BaseAirframe {
    base.airframe.load().map_err(|e| e.to_string())
}

/// Runs run `i` of `sweep` on `base` and its loaded `airframe`: every model's row (one failed
/// row per model when the run cannot start), the run's samples when `keep` is set, and its
/// band series.
pub(crate) fn run_one_keeping(
    sweep: &Sweep,
    base: &Scenario,
    airframe: &BaseAirframe,
    i: u64,
    keep: bool,
) -> (Vec<RunRecord>, RunSamples, RunSeries) {
    let mut samples = RunSamples {
        run: i,
        samples: Vec::new(),
    };
    let mut series = RunSeries {
        run: i,
        ..RunSeries::default()
    };
    let rows = run_inner(
        sweep,
        base,
        airframe,
        i,
        keep.then_some(&mut samples.samples),
        &mut series,
    );
    (rows, samples, series)
}

fn run_inner(
    sweep: &Sweep,
    base: &Scenario,
    base_airframe: &BaseAirframe,
    i: u64,
    keep: Option<&mut Vec<(ModelKind, Sample)>>,
    series_out: &mut RunSeries,
) -> Vec<RunRecord> {
    let failed_rows = |params: Vec<f64>, reason: String| -> Vec<RunRecord> {
        let failure = Failure::setup(reason);
        base.models
            .iter()
            .map(|m| RunRecord {
                run: i,
                model: *m,
                params: params.clone(),
                failure: Some(failure.clone()),
                metrics: RunMetrics::nan(),
            })
            .collect()
    };
    let params = match sweep.draw(i) {
        Ok(p) => p,
        Err(why) => return failed_rows(vec![f64::NAN; sweep.vary.len()], why.to_string()),
    };
    if base.world.is_some() {
        return run_world(sweep, base, i, params, series_out)
            .unwrap_or_else(|(params, why)| failed_rows(params, why));
    }
    let mut scenario = base.clone();
    let mut airframe = match base_airframe {
        Ok(a) => a.clone(),
        Err(e) => return failed_rows(params, e.clone()),
    };
    for ((name, p, _), v) in sweep.vary.iter().zip(&params) {
        if p.is_airframe() {
            p.apply_to_airframe(&mut airframe, *v);
        } else if let Err(why) = p.apply_to_scenario(&mut scenario, *v) {
            return failed_rows(params.clone(), format!("{name}: {why}"));
        }
    }
    let prepared = match scenario.prepare_with(airframe) {
        Ok(p) => p,
        Err(e) => return failed_rows(params, e.to_string()),
    };
    let mut tracker = Tracker {
        reference: scenario.controller.as_ref().map(|c| &c.reference),
        start: scenario.initial.position_earth_m,
        per_model: Vec::new(),
        keep: keep.as_ref().map(|_| Vec::new()),
        bands: Bands::new(&scenario, i),
    };
    let outcome = prepared.run(&mut tracker, Hooks::default());
    if let (Some(out), Some(kept)) = (keep, tracker.keep.take()) {
        *out = kept;
    }
    *series_out = std::mem::take(&mut tracker.bands.series);
    let outcome = match outcome {
        Ok(o) => o,
        Err(e) => return failed_rows(params, e.to_string()),
    };
    outcome
        .runs
        .iter()
        .map(|r| {
            let kind = r.summary.model;
            let (tilt, max_e, sum2, n, last_e) = tracker
                .per_model
                .iter()
                .find(|m| m.0 == kind)
                .map_or((f64::NAN, f64::NAN, f64::NAN, 0, f64::NAN), |m| {
                    (m.1, m.2, m.3, m.4, m.5)
                });
            let m = r.metrics.as_ref();
            let opt = |v: Option<f64>| v.unwrap_or(f64::NAN);
            let metrics = RunMetrics {
                max_tilt_deg: tilt,
                max_position_error_m: max_e,
                rms_position_error_m: if n > 0 {
                    (sum2 / n as f64).sqrt()
                } else {
                    f64::NAN
                },
                settling_time_s: opt(m.and_then(|m| m.settling_time_s).or(r.settled_at_s)),
                touchdown_speed_mps: opt(r.summary.contact.and_then(|c| c.touchdown_speed_mps)),
                rise_time_s: opt(m.and_then(|m| m.rise_time_s)),
                overshoot_pct: opt(m.and_then(|m| m.overshoot.map(|o| 100.0 * o))),
                steady_state_error_m: opt(m.and_then(|m| m.steady_state_error_m)),
                peak_throttle: m.map_or(f64::NAN, |m| m.peak_throttle),
                saturated_s: m.map_or(f64::NAN, |m| m.saturated_s),
                ..RunMetrics::nan()
            };
            let failure = if let Some(stop) = &r.summary.stopped {
                Some(Failure::stopped(kind, stop))
            } else if tilt > FLIP_DEG {
                Some(Failure::tipped(kind, tilt))
            } else if scenario.controller.is_some() && last_e > LOST_M {
                Some(Failure::lost(kind, last_e, None))
            } else if !tilt.is_finite() {
                Some(Failure::no_sample(kind))
            } else {
                None
            };
            RunRecord {
                run: i,
                model: kind,
                params: params.clone(),
                failure,
                metrics,
            }
        })
        .collect()
}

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
fn run_world(
    sweep: &Sweep,
    base: &Scenario,
    i: u64,
    params: Vec<f64>,
    series_out: &mut RunSeries,
) -> Result<Vec<RunRecord>, (Vec<f64>, String)> {
    let mut scenario = base.clone();
    // The world's own parameters first: the wind blows on every vehicle, and vehicle i's
    // sensor noise has the world's seed + i, as in the file.
    for ((name, p, _), value) in sweep.vary.iter().zip(&params) {
        if p.is_world_wide() {
            if let Err(why) = p.apply_to_scenario(&mut scenario, *value) {
                return Err((params.clone(), format!("{name}: {why}")));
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
    for (((name, p, _), value), target) in sweep.vary.iter().zip(&params).zip(&sweep.targets) {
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
            // A collision comes first: what follows it (a tumble) is its consequence.
            let failure = if let Some(stop) = &r.stopped {
                Some(Failure::stopped(kind, stop))
            } else if let (true, Some(c)) = (sweep.fail_on_collision, first) {
                Some(Failure::collided(kind, &c.vehicle, &c.other, c.t_s))
            } else if tilt > FLIP_DEG {
                Some(Failure::tipped(kind, tilt))
            } else if let (true, Some((v, e))) = (closed_loop, lost.filter(|(_, e)| **e > LOST_M)) {
                Some(Failure::lost(
                    kind,
                    *e,
                    Some(names.get(v).copied().unwrap_or("?")),
                ))
            } else if !tilt.is_finite() {
                Some(Failure::no_sample(kind))
            } else {
                None
            };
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

/// Progress of a sweep in flight, for a progress bar.
#[derive(Debug, Default)]
pub struct Progress {
    /// Runs finished.
    pub done: AtomicU64,
    /// Runs with a failed row.
    pub failed: AtomicU64,
}

/// Runs per chunk: results are handed over (and a Ctrl-C honoured) between chunks, so memory
/// stays bounded by a chunk whatever the run count.
pub const CHUNK_RUNS: usize = 256;

/// How to execute a sweep's runs.
#[derive(Debug, Default, Clone, Copy)]
pub struct Execution<'a> {
    /// Worker threads (default `None`: rayon's, RAYON_NUM_THREADS or every core).
    pub threads: Option<usize>,
    /// Counters for a progress bar (default none).
    pub progress: Option<&'a Progress>,
    /// Set to stop before the next chunk, e.g. by Ctrl-C (default none).
    pub cancel: Option<&'a AtomicBool>,
    /// Keep every run's samples for the trajectory table (default false).
    pub keep_samples: bool,
}

/// Runs the runs of `indices` as `exec` says, a chunk of [`CHUNK_RUNS`] at a time, handing each
/// chunk's rows (in run order) and, when kept, its samples to `on_chunk`. Stops before the
/// next chunk once `exec.cancel` is set; returns whether every run ran.
pub fn run_chunked(
    sweep: &Sweep,
    base: &Scenario,
    indices: &[u64],
    exec: &Execution<'_>,
    on_chunk: &mut dyn FnMut(Vec<RunRecord>, Vec<RunSamples>, Vec<RunSeries>) -> Result<(), String>,
) -> Result<bool, String> {
    let (cancel, keep) = (exec.cancel, exec.keep_samples);
    let none = Progress::default();
    let progress = exec.progress.unwrap_or(&none);
    let pool = match exec.threads {
        Some(n) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| e.to_string())?,
        ),
        None => None,
    };
    let airframe = base_airframe(base);
    for chunk in indices.chunks(CHUNK_RUNS) {
        if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Ok(false);
        }
        let work = || {
            chunk
                .par_iter()
                .map(|&i| {
                    let out = run_one_keeping(sweep, base, &airframe, i, keep);
                    progress.done.fetch_add(1, Ordering::Relaxed);
                    if out.0.iter().any(|r| r.failure.is_some()) {
                        progress.failed.fetch_add(1, Ordering::Relaxed);
                    }
                    out
                })
                .collect::<Vec<_>>()
        };
        let results = match &pool {
            Some(p) => p.install(work),
            None => work(),
        };
        let mut rows = Vec::new();
        let mut samples = Vec::new();
        let mut series = Vec::new();
        for (r, s, b) in results {
            rows.extend(r);
            if keep {
                samples.push(s);
            }
            series.push(b);
        }
        on_chunk(rows, samples, series)?;
    }
    Ok(true)
}

/// Runs every run of `indices` (see [`run_chunked`]) and returns all rows in run order;
/// `Ok(None)` when cancelled.
pub fn run_all(
    sweep: &Sweep,
    base: &Scenario,
    indices: &[u64],
    exec: &Execution<'_>,
) -> Result<Option<Vec<RunRecord>>, String> {
    let mut all = Vec::new();
    let exec = Execution {
        keep_samples: false,
        ..*exec
    };
    let done = run_chunked(sweep, base, indices, &exec, &mut |rows, _, _| {
        all.extend(rows);
        Ok(())
    })?;
    Ok(done.then_some(all))
}
