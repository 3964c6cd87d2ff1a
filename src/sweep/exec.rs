//! Running a sweep's runs, on all cores (rayon), each a function of its index alone.

use super::bands::{Bands, RunSamples, RunSeries};
use super::exec_world::run_world;
use super::failure::Failure;
use super::file::Sweep;
use super::record::{RunMetrics, RunRecord};
use crate::airframe::Airframe;
use crate::control::ReferenceSchedule;
use crate::models::ModelKind;
use crate::scenario::{Hooks, Overrides, Scenario, ScenarioError};
use crate::sim::{RunError, Sample, SampleSink};
use nalgebra::Vector3;
use rayon::prelude::*;
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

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
    for (k, varied) in sweep.vary.iter().enumerate() {
        if let Some(t) = varied.vehicle.as_deref().filter(|t| !vehicles.contains(t)) {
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
    for (varied, v) in sweep.vary.iter().zip(&params) {
        let p = varied.parameter;
        if p.is_airframe() {
            p.apply_to_airframe(&mut airframe, *v);
        } else if let Err(why) = p.apply_to_scenario(&mut scenario, *v) {
            return failed_rows(params.clone(), format!("{}: {why}", varied.name));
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
            let failure = Failure::judge(
                kind,
                r.summary
                    .stopped
                    .as_ref()
                    .map(|s| s as &dyn std::fmt::Display),
                None,
                tilt,
                scenario.controller.is_some().then_some((last_e, None)),
            );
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
