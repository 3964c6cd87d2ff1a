//! The cross-model summary: largest differences from a reference model, final values, ground
//! contact and the airframe's rotors, as Markdown.

use super::metrics::Metrics;
use crate::airframe::Airframe;
use crate::frames::State;
use crate::models::{ContactStats, ModelKind};
use crate::sim::{RunError, RunOptions, Sample, SampleSink, Trajectory};

/// Largest differences of one model from the reference model, and its final values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelSummary {
    /// The model.
    pub model: ModelKind,
    /// max |Δroll|, |Δpitch|, |Δyaw| (deg) and |Δelevation| (m) against the reference.
    pub max_diff: [f64; 4],
    /// Final roll, pitch, yaw (deg) and elevation (m).
    pub final_values: [f64; 4],
}

fn channels(s: &State) -> [f64; 4] {
    [
        s.attitude.roll_rad.to_degrees(),
        s.attitude.pitch_rad.to_degrees(),
        s.attitude.yaw_rad.to_degrees(),
        s.position_earth_m.z,
    ]
}

/// The cross-model comparison, built one sample at a time: sample i of each model against
/// sample i of the reference (`full`, or the first model when `full` does not run), for as
/// long as both run. Feed it round by round, the reference's sample i before the others'
/// sample i, as a lockstep run does: only the reference's latest sample is kept.
#[derive(Debug, Clone)]
pub struct Comparison {
    reference: Option<ModelKind>,
    rows: Vec<ModelSummary>,
    counts: Vec<u64>,
    /// The reference's latest sample: its index and channels.
    latest_reference: Option<(u64, [f64; 4])>,
}

impl Comparison {
    /// A comparison of these models, in this order.
    pub fn new(models: &[ModelKind]) -> Self {
        let reference = models
            .iter()
            .copied()
            .find(|m| *m == ModelKind::Full)
            .or(models.first().copied());
        Self {
            reference,
            rows: models
                .iter()
                .map(|&model| ModelSummary {
                    model,
                    max_diff: [0.0; 4],
                    final_values: [0.0; 4],
                })
                .collect(),
            counts: vec![0; models.len()],
            latest_reference: None,
        }
    }

    /// The reference model.
    pub fn reference(&self) -> Option<ModelKind> {
        self.reference
    }

    /// One row per model, in the order given.
    pub fn rows(&self) -> &[ModelSummary] {
        &self.rows
    }

    /// Samples seen of each model.
    pub fn counts(&self) -> &[u64] {
        &self.counts
    }

    /// Same as [`SampleSink::sample`], infallible.
    pub fn add(&mut self, model: ModelKind, sample: &Sample) {
        let Some(i) = self.rows.iter().position(|r| r.model == model) else {
            return;
        };
        let c = channels(&sample.state);
        let index = self.counts[i];
        self.counts[i] += 1;
        self.rows[i].final_values = c;
        if Some(model) == self.reference {
            self.latest_reference = Some((index, c));
        }
        if let Some((_, r)) = self.latest_reference.filter(|(k, _)| *k == index) {
            let row = &mut self.rows[i];
            for k in 0..4 {
                row.max_diff[k] = row.max_diff[k].max((c[k] - r[k]).abs());
            }
        }
    }

    /// Compares whole trajectories (the reference's first).
    pub fn of_trajectories(trajectories: &[Trajectory]) -> Self {
        let models: Vec<ModelKind> = trajectories.iter().map(|t| t.model).collect();
        let mut c = Self::new(&models);
        let n = trajectories
            .iter()
            .map(|t| t.samples.len())
            .max()
            .unwrap_or(0);
        let order: Vec<&Trajectory> = trajectories
            .iter()
            .filter(|t| Some(t.model) == c.reference)
            .chain(trajectories.iter().filter(|t| Some(t.model) != c.reference))
            .collect();
        for i in 0..n {
            for t in &order {
                if let Some(s) = t.samples.get(i) {
                    c.add(t.model, s);
                }
            }
        }
        c
    }
}

impl SampleSink for Comparison {
    fn sample(&mut self, model: ModelKind, sample: &Sample) -> Result<(), RunError> {
        self.add(model, sample);
        Ok(())
    }
}

/// The cross-model table as Markdown: largest differences from the reference model and final
/// values, one row per model.
pub fn summary_table(comparison: &Comparison) -> String {
    let mut s = String::from(
        "| model | max \\|Δroll\\| (deg) | max \\|Δpitch\\| (deg) | max \\|Δyaw\\| (deg) | max \\|Δelevation\\| (m) \
         | final roll (deg) | final pitch (deg) | final yaw (deg) | final elevation (m) |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for r in comparison.rows() {
        let [d0, d1, d2, d3] = r.max_diff;
        let [f0, f1, f2, f3] = r.final_values;
        s.push_str(&format!(
            "| {} | {d0:.3e} | {d1:.3e} | {d2:.3e} | {d3:.3e} | {} | {} | {} | {} |\n",
            r.model,
            fixed(f0, 4),
            fixed(f1, 4),
            fixed(f2, 4),
            fixed(f3, 4),
        ));
    }
    if let Some(reference) = comparison.reference() {
        s.push_str(&format!(
            "\nDifferences are against `{reference}`, over all samples.\n"
        ));
    }
    s
}

/// `x` with `decimals` decimals, never `-0.0000`.
pub(crate) fn fixed(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// When a run comes to rest, found one sample at a time: the time after which the speed
/// stays below a threshold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settling {
    speed_mps: f64,
    settled_at_s: Option<f64>,
}

impl Settling {
    /// Watches for the speed to stay below `speed_mps`.
    pub fn new(speed_mps: f64) -> Self {
        Self {
            speed_mps,
            settled_at_s: None,
        }
    }

    /// The next sample.
    pub fn add(&mut self, sample: &Sample) {
        let fast = sample.state.velocity_body_mps.norm() >= self.speed_mps;
        if fast {
            self.settled_at_s = None;
        } else if self.settled_at_s.is_none() {
            self.settled_at_s = Some(sample.t_s);
        }
    }

    /// Time after which the speed stayed below the threshold, s (`None` if it never did, or
    /// was still above it at the last sample).
    pub fn settled_at_s(&self) -> Option<f64> {
        self.settled_at_s
    }
}

/// Time after which the speed stays below `speed_mps`, s (`None` if it never settles).
pub fn settling_time_s(t: &Trajectory, speed_mps: f64) -> Option<f64> {
    let mut s = Settling::new(speed_mps);
    for x in &t.samples {
        s.add(x);
    }
    s.settled_at_s()
}

/// Ground contact per model with a ground: touch-down, peak force, penetration, settling.
/// Rows are `(model, contact figures, settled below 1 mm/s at)`.
pub fn contact_table(rows: &[(ModelKind, ContactStats, Option<f64>)]) -> String {
    let mut s = String::from(
        "| model | touch-down at (s) | touch-down speed (m/s) | peak contact force (N) | max penetration (mm) | settled below 1 mm/s at (s) |\n\
         |---|---|---|---|---|---|\n",
    );
    let opt = |v: Option<f64>, prec: usize| {
        v.map(|x| format!("{x:.prec$}"))
            .unwrap_or_else(|| "-".into())
    };
    for (model, c, settled) in rows {
        s.push_str(&format!(
            "| {} | {} | {} | {:.1} | {:.3} | {} |\n",
            model,
            opt(c.touchdown_t_s, 3),
            opt(c.touchdown_speed_mps, 4),
            c.peak_force_n,
            c.max_penetration_m * 1e3,
            opt(*settled, 2)
        ));
    }
    s
}

/// Closed-loop metrics per model as Markdown: the last altitude step's rise time (10-90%),
/// overshoot, 2% settling time and steady-state error; the RMS and largest position error
/// along the path (or over the run, when the reference holds still); the peak throttle and
/// the time with a rotor saturated.
pub fn metrics_table(rows: &[(ModelKind, Metrics)]) -> String {
    let mut s = String::from(
        "| model | rise time (s) | overshoot (%) | settling 2% (s) | steady-state error (m) | position RMS error (m) | position max error (m) | peak tilt (deg) | peak throttle | saturated (s) |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    let opt = |v: Option<f64>, prec: usize| v.map_or("-".into(), |x| fixed(x, prec));
    for (model, m) in rows {
        s.push_str(&format!(
            "| {model} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            opt(m.rise_time_s, 3),
            opt(m.overshoot.map(|o| o * 100.0), 2),
            opt(m.settling_time_s, 3),
            m.steady_state_error_m
                .map_or("-".into(), |e| format!("{e:.2e}")),
            opt(m.path_rms_error_m, 4),
            opt(m.path_max_error_m, 4),
            fixed(m.peak_tilt_deg, 1),
            fixed(m.peak_throttle, 3),
            fixed(m.saturated_s, 2),
        ));
    }
    s
}

/// The airframe's rotors as Markdown: number, link, hub position relative to the centre of
/// mass (body axes) and spin seen from above.
pub fn rotor_table(airframe: &Airframe) -> String {
    let mut s = String::from(
        "| rotor | link | x (m) | y (m) | z (m) | spin (from above) |\n|---|---|---|---|---|---|\n",
    );
    for (i, r) in airframe.rotors.iter().enumerate() {
        let p = r.position_body_m;
        let spin = if r.yaw_sign > 0.0 { "cw" } else { "ccw" };
        s.push_str(&format!(
            "| {} | {} | {:.4} | {:.4} | {:.4} | {spin} |\n",
            i + 1,
            escape_markdown(&r.link),
            p.x,
            p.y,
            p.z
        ));
    }
    s
}

pub(crate) fn escape_markdown(text: &str) -> String {
    crate::text::escape_controls(text).replace('|', "\\|")
}

/// What the summary file says about a run besides its tables.
#[derive(Debug, Clone)]
pub struct RunInfo<'a> {
    /// Scenario name.
    pub name: &'a str,
    /// One-line description.
    pub description: &'a str,
    /// Where the airframe came from.
    pub airframe_label: String,
    /// The airframe.
    pub airframe: &'a Airframe,
    /// Step, duration and sample period.
    pub options: RunOptions,
    /// Wall-clock time of the simulation, s.
    pub wall_time_s: f64,
    /// Ground contact per model with a ground (empty without a ground).
    pub contact_rows: Vec<(ModelKind, ContactStats, Option<f64>)>,
    /// Closed-loop metrics per model (empty in open loop).
    pub metrics_rows: Vec<(ModelKind, Metrics)>,
    /// Notes: what did not run or stopped early.
    pub notes: &'a [String],
    /// Warnings: what may not mean what the user meant.
    pub warnings: &'a [String],
}

/// The summary file: scenario, airframe, run settings, rotors and the cross-model table.
pub fn summary_markdown(info: &RunInfo<'_>, comparison: &Comparison) -> String {
    let mut extra = String::new();
    if !info.metrics_rows.is_empty() {
        extra.push_str("\n## Closed loop\n\n");
        extra.push_str(&metrics_table(&info.metrics_rows));
    }
    if !info.contact_rows.is_empty() {
        extra.push_str("\n## Ground contact\n\n");
        extra.push_str(&contact_table(&info.contact_rows));
    }
    if !info.warnings.is_empty() {
        extra.push_str("\n## Warnings\n\n");
        for w in info.warnings {
            extra.push_str(&format!("- {}\n", escape_markdown(w)));
        }
    }
    if !info.notes.is_empty() {
        extra.push_str("\n## Notes\n\n");
        for n in info.notes {
            extra.push_str(&format!("- {}\n", escape_markdown(n)));
        }
    }
    let o = &info.options;
    format!(
        "# {}\n\n{}\n\nAirframe `{}` ({}), dt = {} s, {} s, sampled every {} s; simulated in {:.3} s.\n\n{}\n## Rotors\n\n{}{extra}",
        escape_markdown(info.name),
        escape_markdown(info.description),
        escape_markdown(&info.airframe.name),
        escape_markdown(&info.airframe_label),
        o.dt_s,
        o.duration_s,
        o.sample_s,
        info.wall_time_s,
        summary_table(comparison),
        rotor_table(info.airframe),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::State;

    fn trajectory(model: ModelKind, elevations: &[f64]) -> Trajectory {
        Trajectory {
            model,
            samples: elevations
                .iter()
                .enumerate()
                .map(|(i, z)| Sample {
                    t_s: i as f64,
                    state: State::at_rest(nalgebra::Vector3::new(0.0, 0.0, *z)),
                    throttles: [0.0; 4],
                    contact: None,
                    ..Default::default()
                })
                .collect(),
            stopped: None,
            contact: None,
        }
    }

    #[test]
    fn differences_are_taken_sample_by_sample_while_both_run() {
        // The reference (full) stops after three samples: rapier's later samples, however far
        // off, are not compared; its final value is its own last sample.
        let full = trajectory(ModelKind::Full, &[10.0, 9.0, 8.0]);
        let rapier = trajectory(ModelKind::Rapier, &[10.0, 9.5, 7.0, 100.0, -5.0]);
        let c = Comparison::of_trajectories(&[rapier, full]);
        assert_eq!(c.reference(), Some(ModelKind::Full));
        let rapier_row = c.rows()[0];
        assert_eq!(rapier_row.model, ModelKind::Rapier);
        assert_eq!(
            rapier_row.max_diff[3], 1.0,
            "|7 - 8| is the largest compared"
        );
        assert_eq!(rapier_row.final_values[3], -5.0);
        assert_eq!(
            c.rows()[1].max_diff,
            [0.0; 4],
            "the reference against itself"
        );
    }
}
