//! Where samples go as a run makes them.

use super::types::{RunError, Sample};
use crate::models::ModelKind;

/// Receives every sample of a run, in time order, as it is made.
pub trait SampleSink {
    /// One sample of `model`'s run.
    fn sample(&mut self, model: ModelKind, sample: &Sample) -> Result<(), RunError>;
}

/// Keeps nothing.
impl SampleSink for () {
    fn sample(&mut self, _: ModelKind, _: &Sample) -> Result<(), RunError> {
        Ok(())
    }
}

/// Keeps every sample (memory grows with the run).
impl SampleSink for Vec<Sample> {
    fn sample(&mut self, _: ModelKind, sample: &Sample) -> Result<(), RunError> {
        self.push(*sample);
        Ok(())
    }
}

/// A bounded copy of a run for figures: every `stride`-th sample, at most
/// [`Decimated::CAPACITY`] of them; when full, every other one is dropped and the stride
/// doubles. The last sample is always kept. Memory stays flat however long the run.
#[derive(Debug, Clone, Default)]
pub struct Decimated {
    kept: Vec<Sample>,
    last: Option<Sample>,
    stride: u64,
    seen: u64,
}

impl Decimated {
    /// Samples kept at most (plus the last one): 4096, more points than a figure has pixels
    /// across.
    pub const CAPACITY: usize = 4096;

    /// An empty copy.
    pub fn new() -> Self {
        Self {
            stride: 1,
            ..Self::default()
        }
    }

    /// The samples kept, in time order, the last sample of the run included.
    pub fn samples(&self) -> Vec<Sample> {
        let mut out = self.kept.clone();
        if let Some(last) = self.last {
            if out.last().is_none_or(|s| s.t_s != last.t_s) {
                out.push(last);
            }
        }
        out
    }

    /// How many samples were offered.
    pub fn seen(&self) -> u64 {
        self.seen
    }
}

impl SampleSink for Decimated {
    fn sample(&mut self, _: ModelKind, sample: &Sample) -> Result<(), RunError> {
        if self.stride == 0 {
            self.stride = 1;
        }
        if self.seen.is_multiple_of(self.stride) {
            if self.kept.len() == Self::CAPACITY {
                let mut i = 0;
                self.kept.retain(|_| {
                    i += 1;
                    i % 2 == 1
                });
                self.stride *= 2;
            }
            if self.seen.is_multiple_of(self.stride) {
                self.kept.push(*sample);
            }
        }
        self.last = Some(*sample);
        self.seen += 1;
        Ok(())
    }
}
