//! The IDSIA benchmark's protocol in a report: its sentence, and the side-by-side table of
//! the scored models against the paper's published rows.

use crate::flightlog::{IdsiaScores, Predictor, IDSIA_PUBLISHED, IDSIA_PUBLISHED_BEST_SIMERR};
use std::fmt::Write as _;

/// The protocol in one sentence for a report, with the log's step: what every figure of
/// [`idsia_markdown`] is.
pub fn idsia_protocol_text(step_s: f64) -> String {
    format!(
        "Every sample a start point; each model flies the logged commands open loop for 50 of the log's steps ({step_s:.4} s each); per horizon the mean absolute error of the norm of the position, velocity and body-rate errors and of the geodesic attitude angle; SimErr sums steps 1 to 50."
    )
}

/// Where [`IDSIA_PUBLISHED`] comes from, for a report.
pub const IDSIA_PUBLISHED_SOURCE: &str = "The published rows are the benchmark paper's (Melon runs 1-3 pooled, from its processed, filtered files).";

/// A side-by-side Markdown report: per group, a row per scored (label, model) and `hold`
/// at 1, 10 and 50 steps and `SimErr`, then the paper's published rows.
pub fn idsia_markdown(scored: &[(&str, &IdsiaScores)]) -> String {
    let mut s = String::new();
    let groups = [
        ("Position", "m"),
        ("Velocity", "m/s"),
        ("Attitude (geodesic angle)", "rad"),
        ("Body rates", "rad/s"),
    ];
    for (g, (title, unit)) in groups.iter().enumerate() {
        let _ = writeln!(
            s,
            "\n## {title} ({unit}), mean absolute error of the norm\n\n| source | h = 1 | h = 10 | h = 50 | SimErr |\n|---|---|---|---|---|"
        );
        let mut hold_shown = false;
        for (label, scores) in scored {
            let mut models: Vec<Predictor> = Vec::new();
            for r in &scores.rows {
                if !models.contains(&r.model) {
                    models.push(r.model);
                }
            }
            for m in models {
                // hold is the same whatever the airframe: once.
                if m == Predictor::Hold {
                    if hold_shown {
                        continue;
                    }
                    hold_shown = true;
                }
                let at = |h: usize| {
                    scores
                        .rows
                        .iter()
                        .find(|r| r.model == m && r.h_steps == h)
                        .map_or(f64::NAN, |r| {
                            [r.position_m, r.velocity_mps, r.attitude_rad, r.rates_radps][g]
                        })
                };
                let name = if m == Predictor::Hold {
                    m.to_string()
                } else {
                    format!("{m}, {label}")
                };
                let _ = writeln!(
                    s,
                    "| {name} ({} start points) | {:.4} | {:.4} | {:.4} | {:.4} |",
                    scores.starts,
                    at(1),
                    at(10),
                    at(50),
                    at(0)
                );
            }
        }
        for (name, v) in IDSIA_PUBLISHED {
            let _ = writeln!(
                s,
                "| published: {name} | {:.4} | {:.4} | {:.4} | - |",
                v[g][0], v[g][1], v[g][2]
            );
        }
        let _ = writeln!(
            s,
            "| published: the best | - | - | - | {:.4} |",
            IDSIA_PUBLISHED_BEST_SIMERR[g]
        );
    }
    s
}

impl IdsiaScores {
    /// `model,h_steps,position_m,velocity_mps,attitude_rad,rates_radps`, a row each.
    pub fn csv(&self) -> String {
        let mut s =
            String::from("model,h_steps,position_m,velocity_mps,attitude_rad,rates_radps\n");
        for r in &self.rows {
            let _ = writeln!(
                s,
                "{},{},{},{},{},{}",
                r.model, r.h_steps, r.position_m, r.velocity_mps, r.attitude_rad, r.rates_radps
            );
        }
        s
    }
}
