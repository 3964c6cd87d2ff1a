//! One run's series for the percentile bands, and the samples kept for `--trajectories`.

use crate::models::ModelKind;
use crate::scenario::Scenario;
use crate::sim::Sample;

/// At most this many points of each run's series go into the percentile bands.
pub(super) const BAND_POINTS: u64 = 200;

/// One run's band series as its samples come: every `stride`-th sample of one model (and, in
/// a world, of its first vehicle).
pub(super) struct Bands {
    model: Option<ModelKind>,
    stride: u64,
    count: u64,
    pub(super) series: RunSeries,
}

impl Bands {
    /// For run `i` of `scenario`: its first model, at most [`BAND_POINTS`] points.
    pub(super) fn new(scenario: &Scenario, i: u64) -> Self {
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
    pub(super) fn take(&mut self, model: ModelKind, s: &Sample) {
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
