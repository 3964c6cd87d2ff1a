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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::State;

    #[test]
    fn the_figure_copy_stays_bounded_and_evenly_spaced() {
        // 100,001 samples (1,000 s at 10 ms): at most CAPACITY + 1 are kept, from t = 0 to
        // the last, every `stride`-th one, so memory does not grow with the run.
        let mut d = Decimated::new();
        let n = 100_001u64;
        for k in 0..n {
            let s = Sample {
                t_s: k as f64 * 0.01,
                state: State::default(),
                throttles: [0.0; 4],
                contact: None,
                ..Default::default()
            };
            assert!(d.sample(ModelKind::Full, &s).is_ok());
        }
        let kept = d.samples();
        assert!(kept.len() <= Decimated::CAPACITY + 1, "{}", kept.len());
        assert!(kept.len() > Decimated::CAPACITY / 2, "{}", kept.len());
        assert_eq!(kept[0].t_s, 0.0);
        assert_eq!(kept.last().map(|s| s.t_s), Some((n - 1) as f64 * 0.01));
        let step = kept[1].t_s - kept[0].t_s;
        for w in kept[..kept.len() - 1].windows(2) {
            assert!((w[1].t_s - w[0].t_s - step).abs() < 1e-6, "uneven spacing");
        }
        assert_eq!(d.seen(), n);
    }
}
