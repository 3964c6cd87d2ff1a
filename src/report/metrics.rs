//! Closed-loop metrics, one sample at a time: the response to the last altitude step, the
//! tracking error along a path, and how hard the rotors worked.

use crate::frames::State;
use crate::sim::Sample;
use nalgebra::Vector3;

/// An altitude step to measure: from `from_m` to `to_m` at `at_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// When the reference changed, s.
    pub at_s: f64,
    /// Altitude before, m.
    pub from_m: f64,
    /// Altitude after, m.
    pub to_m: f64,
}

/// The metrics of one model's closed-loop run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Metrics {
    /// 10% to 90% of the altitude step, s.
    pub rise_time_s: Option<f64>,
    /// Peak past the new altitude, as a fraction of the step (0 when it never passes it).
    pub overshoot: Option<f64>,
    /// From the step until the altitude stays within 2% of the step of the new altitude, s.
    pub settling_time_s: Option<f64>,
    /// |altitude - new altitude| at the last sample, m.
    pub steady_state_error_m: Option<f64>,
    /// RMS of the 3-D position error along the path (or over the run, for a reference that
    /// holds still), m.
    pub path_rms_error_m: Option<f64>,
    /// Largest 3-D position error along the path, m.
    pub path_max_error_m: Option<f64>,
    /// Largest throttle of any rotor.
    pub peak_throttle: f64,
    /// Time with some rotor at 0 or 1, s (counted in samples).
    pub saturated_s: f64,
    /// Largest tilt of body z from the vertical over the run, deg.
    pub peak_tilt_deg: f64,
}

/// Builds [`Metrics`] from the samples and the reference at each.
#[derive(Debug, Clone)]
pub struct MetricsBuilder {
    step: Option<Step>,
    path: Option<(f64, f64)>,
    sample_s: f64,
    m: Metrics,
    t10: Option<f64>,
    t90: Option<f64>,
    peak_z: f64,
    last_outside: Option<f64>,
    sum_sq: f64,
    count: u64,
}

impl MetricsBuilder {
    /// Metrics for a run sampled every `sample_s`, with an altitude `step` and a path moving
    /// from `path.0` to `path.1` (s), each if there is one.
    pub fn new(step: Option<Step>, path: Option<(f64, f64)>, sample_s: f64) -> Self {
        Self {
            step,
            path,
            sample_s,
            m: Metrics::default(),
            t10: None,
            t90: None,
            peak_z: f64::NEG_INFINITY,
            last_outside: None,
            sum_sq: 0.0,
            count: 0,
        }
    }

    /// The next sample, with the reference position at its time.
    pub fn add(&mut self, s: &Sample, reference_m: &Vector3<f64>) {
        let st: &State = &s.state;
        self.m.peak_throttle = self
            .m
            .peak_throttle
            .max(s.throttles.iter().fold(0.0, |a, b| a.max(*b)));
        if s.throttles.iter().any(|d| *d <= 0.0 || *d >= 1.0) {
            self.m.saturated_s += self.sample_s;
        }
        // Body z's angle from the vertical: cos θ = R₃₃ = cos φ cos θ (Z-Y-X).
        let a = &st.attitude;
        let cos_tilt = (a.roll_rad.cos() * a.pitch_rad.cos()).clamp(-1.0, 1.0);
        self.m.peak_tilt_deg = self.m.peak_tilt_deg.max(cos_tilt.acos().to_degrees());
        let z = st.position_earth_m.z;
        if let Some(step) = self.step.filter(|k| s.t_s >= k.at_s) {
            let span = step.to_m - step.from_m;
            let progress = (z - step.from_m) / span;
            if progress >= 0.1 && self.t10.is_none() {
                self.t10 = Some(s.t_s);
            }
            if progress >= 0.9 && self.t90.is_none() {
                self.t90 = Some(s.t_s);
            }
            self.peak_z = self.peak_z.max(progress);
            if (z - step.to_m).abs() > 0.02 * span.abs() {
                self.last_outside = Some(s.t_s);
            }
            self.m.steady_state_error_m = Some((z - step.to_m).abs());
        }
        if let Some((t0, t1)) = self.path {
            if s.t_s >= t0 && s.t_s <= t1 {
                let e = (st.position_earth_m - reference_m).norm();
                self.sum_sq += e * e;
                self.count += 1;
                self.m.path_max_error_m = Some(self.m.path_max_error_m.unwrap_or(0.0).max(e));
            }
        }
    }

    /// The metrics so far.
    pub fn finish(&self) -> Metrics {
        let mut m = self.m;
        if let Some(step) = self.step {
            m.rise_time_s = self.t10.zip(self.t90).map(|(a, b)| b - a);
            m.overshoot = self
                .peak_z
                .is_finite()
                .then(|| (self.peak_z - 1.0).max(0.0));
            m.settling_time_s = Some(
                self.last_outside
                    .map_or(0.0, |t| t + self.sample_s - step.at_s),
            );
        }
        if self.count > 0 {
            m.path_rms_error_m = Some((self.sum_sq / self.count as f64).sqrt());
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(t_s: f64, z: f64, u: f64) -> Sample {
        Sample {
            t_s,
            state: State::at_rest(Vector3::new(0.0, 0.0, z)),
            throttles: [u; 4],
            contact: None,
            ..Default::default()
        }
    }

    #[test]
    fn a_first_order_step_has_its_textbook_figures() {
        // z = 1 - e^{-t/τ} with τ = 1 s: rise 10→90% = τ ln 9 = 2.197 s, no overshoot,
        // 2% settling at τ ln 50 = 3.912 s; sampled every 1 ms, each to a sample.
        let step = Step {
            at_s: 0.0,
            from_m: 0.0,
            to_m: 1.0,
        };
        let mut b = MetricsBuilder::new(Some(step), None, 0.001);
        for k in 0..=10_000 {
            let t = k as f64 * 0.001;
            b.add(
                &at(t, 1.0 - (-t).exp(), if t < 0.5 { 1.0 } else { 0.4 }),
                &Vector3::zeros(),
            );
        }
        let m = b.finish();
        assert!(
            m.rise_time_s.is_some_and(|r| (r - 9f64.ln()).abs() < 2e-3),
            "{m:?}"
        );
        assert_eq!(m.overshoot, Some(0.0));
        assert!(
            m.settling_time_s
                .is_some_and(|t| (t - 50f64.ln()).abs() < 2e-3),
            "{m:?}"
        );
        assert!(m.steady_state_error_m.is_some_and(|e| e < 1e-4), "{m:?}");
        assert_eq!(m.peak_throttle, 1.0);
        assert!((m.saturated_s - 0.5).abs() < 2e-3, "{m:?}");
    }
}
