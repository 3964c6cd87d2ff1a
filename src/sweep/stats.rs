//! Statistics over a sweep's runs: metric percentiles, the failure rate with its Wilson
//! interval, and the parameters' rank correlation with failure; the summary in Markdown.

use super::failure::FailureKind;
use super::file::Sweep;
use super::record::{RunRecord, METRIC_NAMES};
use crate::models::ModelKind;
use crate::text::escape_controls;

/// `p`-th percentile (0..100) of sorted `x`, linear between ranks (numpy's default).
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        1 => sorted[0],
        n => {
            let pos = p / 100.0 * (n - 1) as f64;
            let lo = pos.floor() as usize;
            let hi = (lo + 1).min(n - 1);
            sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
        }
    }
}

/// The Wilson score interval of `k` successes in `n` trials at 95% (z = 1.959964).
pub fn wilson_95(k: u64, n: u64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let z = 1.959963984540054;
    let n_f = n as f64;
    let p = k as f64 / n_f;
    let denom = 1.0 + z * z / n_f;
    let centre = (p + z * z / (2.0 * n_f)) / denom;
    let half = z / denom * (p * (1.0 - p) / n_f + z * z / (4.0 * n_f * n_f)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// Ranks of `x` from 1, ties sharing their mean rank.
fn ranks(x: &[f64]) -> Vec<f64> {
    let mut idx: Vec<usize> = (0..x.len()).collect();
    idx.sort_by(|a, b| x[*a].total_cmp(&x[*b]));
    let mut r = vec![0.0; x.len()];
    let mut i = 0;
    while i < idx.len() {
        let mut j = i;
        while j + 1 < idx.len() && x[idx[j + 1]] == x[idx[i]] {
            j += 1;
        }
        let mean = (i + j) as f64 / 2.0 + 1.0;
        for k in &idx[i..=j] {
            r[*k] = mean;
        }
        i = j + 1;
    }
    r
}

/// Spearman's rank correlation of `x` and `y` (NaN when either is constant).
pub fn spearman(x: &[f64], y: &[f64]) -> f64 {
    let (rx, ry) = (ranks(x), ranks(y));
    let n = rx.len() as f64;
    let (mx, my) = (rx.iter().sum::<f64>() / n, ry.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in rx.iter().zip(&ry) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    sxy / (sxx * syy).sqrt()
}

/// What a sweep's summary and histograms need of one model's rows, in run order: the
/// failure flags, each metric and each parameter as a column (exact quantiles and rank
/// correlations), and the failures counted by kind. About 81 + 8 x parameters bytes a row,
/// whatever the run's length, where a row itself holds its reason text and vectors.
#[derive(Debug, Clone)]
pub(crate) struct ModelTally {
    /// The model.
    pub model: ModelKind,
    /// Each row's failure flag.
    pub failed: Vec<bool>,
    /// Each metric's values, in [`METRIC_NAMES`]' order.
    pub metrics: [Vec<f64>; METRIC_NAMES.len()],
    /// Each varied parameter's values, in the sweep's order.
    pub params: Vec<Vec<f64>>,
    /// Failures by kind, in order of first appearance.
    pub kinds: Vec<(FailureKind, usize)>,
}

impl ModelTally {
    fn new(model: ModelKind, parameters: usize) -> Self {
        Self {
            model,
            failed: Vec::new(),
            metrics: Default::default(),
            params: vec![Vec::new(); parameters],
            kinds: Vec::new(),
        }
    }

    /// Rows tallied.
    pub fn rows(&self) -> usize {
        self.failed.len()
    }
}

/// A sweep's rows tallied per model, in the order the models first appear.
#[derive(Debug, Clone, Default)]
pub(crate) struct Tally {
    /// Per model.
    pub models: Vec<ModelTally>,
}

impl Tally {
    /// Tallies `r` (rows come in run order).
    pub fn push(&mut self, r: &RunRecord) {
        let at = match self.models.iter().position(|m| m.model == r.model) {
            Some(at) => at,
            None => {
                self.models.push(ModelTally::new(r.model, r.params.len()));
                self.models.len() - 1
            }
        };
        let m = &mut self.models[at];
        m.failed.push(r.failed());
        for (c, v) in m.metrics.iter_mut().zip(r.metrics.values()) {
            c.push(v);
        }
        for (j, c) in m.params.iter_mut().enumerate() {
            c.push(r.params.get(j).copied().unwrap_or(f64::NAN));
        }
        if let Some(f) = &r.failure {
            let kind = f.kind();
            match m.kinds.iter_mut().find(|(k, _)| *k == kind) {
                Some((_, n)) => *n += 1,
                None => m.kinds.push((kind, 1)),
            }
        }
    }

    /// The tally of `rows`.
    pub fn from_rows(rows: &[RunRecord]) -> Self {
        let mut t = Self::default();
        for r in rows {
            t.push(r);
        }
        t
    }
}

/// Each varied parameter's Spearman correlation with failure over one model's rows, in the
/// sweep's order (NaN where either is constant).
pub(crate) fn failure_correlations(sweep: &Sweep, rows: &ModelTally) -> Vec<(String, f64)> {
    let failed: Vec<f64> = rows
        .failed
        .iter()
        .map(|f| f64::from(u8::from(*f)))
        .collect();
    sweep
        .vary
        .iter()
        .zip(&rows.params)
        .map(|(varied, x)| (varied.name.clone(), spearman(x, &failed)))
        .collect()
}

fn num(x: f64) -> String {
    if x.is_nan() {
        "-".into()
    } else {
        format!("{x:.4}")
    }
}

/// `SWEEP.summary.md`: per model, the failure rate with its 95% interval, each metric's mean,
/// std, p5, p50 and p95 (over the runs where it is defined), and the parameters ranked by
/// the size of their rank correlation with failure.
pub(crate) fn summary_markdown(sweep: &Sweep, tally: &Tally) -> String {
    let mut out = format!(
        "# {}\n\nSweep of `{}`: {} runs, seed {}, {} parameter(s) varied.\n",
        escape_controls(&sweep.name),
        escape_controls(&sweep.scenario),
        sweep.runs,
        sweep.seed,
        sweep.vary.len()
    );
    let mut models: Vec<&ModelTally> = tally.models.iter().collect();
    models.sort_by_key(|m| m.model);
    for mine in models {
        let model = mine.model;
        let n = mine.rows() as u64;
        let k = mine.failed.iter().filter(|f| **f).count() as u64;
        let (lo, hi) = wilson_95(k, n);
        out += &format!(
            "\n## {model}\n\nFailed: {k} of {n} runs ({:.2}%), Wilson 95% interval {:.2}% to {:.2}%.\n\n",
            100.0 * k as f64 / n.max(1) as f64,
            100.0 * lo,
            100.0 * hi
        );
        out += "| metric | runs | mean | std | p5 | p50 | p95 |\n|---|---|---|---|---|---|---|\n";
        for (name, column) in METRIC_NAMES.iter().zip(&mine.metrics) {
            let mut v: Vec<f64> = column.iter().copied().filter(|x| x.is_finite()).collect();
            if v.is_empty() {
                continue;
            }
            v.sort_by(f64::total_cmp);
            let m = v.iter().sum::<f64>() / v.len() as f64;
            let sd = if v.len() > 1 {
                (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
            } else {
                0.0
            };
            out += &format!(
                "| {name} | {} | {} | {} | {} | {} | {} |\n",
                v.len(),
                num(m),
                num(sd),
                num(percentile(&v, 5.0)),
                num(percentile(&v, 50.0)),
                num(percentile(&v, 95.0))
            );
        }
        if !sweep.vary.is_empty() {
            let mut corr = failure_correlations(sweep, mine);
            corr.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
            out += "\nParameters by rank correlation with failure (Spearman):\n\n| parameter | ρ |\n|---|---|\n";
            for (name, rho) in corr {
                out += &format!("| {} | {} |\n", escape_controls(&name), num(rho));
            }
        }
        // Failures by kind, most frequent first (ties by name): 283 runs that ended at 283
        // distances count as one kind.
        let mut kinds: Vec<(String, usize)> = mine
            .kinds
            .iter()
            .map(|(k, n)| (k.to_string(), *n))
            .collect();
        kinds.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
        if !kinds.is_empty() {
            out += "\nFailures by kind:\n\n| kind | runs |\n|---|---|\n";
            for (kind, n) in kinds {
                out += &format!("| {} | {n} |\n", escape_controls(&kind).replace('|', "\\|"));
            }
        }
    }
    out += &format!(
        "\nSweep file SHA-256 {}, quadsim {}.\n",
        sweep.fingerprint,
        env!("CARGO_PKG_VERSION")
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_matches_its_published_values() {
        // Wilson (1927) as tabulated by Newcombe (1998), Table I: 81 of 263 gives 0.2553 to
        // 0.3662; 0 of 10 gives 0 to 0.2775.
        let (lo, hi) = wilson_95(81, 263);
        assert!(
            (lo - 0.2553).abs() < 5e-5 && (hi - 0.3662).abs() < 5e-5,
            "{lo} {hi}"
        );
        let (lo, hi) = wilson_95(0, 10);
        assert!(lo == 0.0 && (hi - 0.2775).abs() < 5e-5, "{lo} {hi}");
    }

    #[test]
    fn spearman_is_one_for_monotone_and_handles_ties() {
        let x = [1.0, 2.0, 3.0, 4.0, 5.0];
        let y = [1.0, 8.0, 27.0, 64.0, 125.0];
        assert!((spearman(&x, &y) - 1.0).abs() < 1e-15);
        let rev: Vec<f64> = y.iter().rev().copied().collect();
        assert!((spearman(&x, &rev) + 1.0).abs() < 1e-15);
        // Ties share ranks: a 0/1 flag that is 1 exactly for x > 3.
        let f = [0.0, 0.0, 0.0, 1.0, 1.0];
        assert!(spearman(&x, &f) > 0.8);
    }

    #[test]
    fn percentiles_interpolate_between_ranks() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(percentile(&v, 50.0), 2.5);
        assert_eq!(percentile(&v, 0.0), 1.0);
        assert_eq!(percentile(&v, 100.0), 4.0);
    }
}
