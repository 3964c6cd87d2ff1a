//! A fit's report: the summary (Markdown), the estimates and the held-out errors (CSV).

use super::predict::sig;
use crate::flightlog::{Fit, HeldOutRow, PredictedState, Predictor};
use crate::text::format_number;
use std::fmt::Write as _;

/// What the report says about the run, besides the fit.
#[derive(Debug, Clone, Copy)]
pub struct FitInfo<'a> {
    /// The training logs' paths, as given.
    pub logs: &'a [String],
    /// The held-out logs' paths.
    pub test_logs: &'a [String],
    /// The nominal airframe's name and where it came from.
    pub airframe: &'a str,
    /// The model, horizons (s), time between start points (s) and step (s) of the fit.
    pub model: &'a str,
    /// See `model`.
    pub horizons_s: &'a [f64],
    /// See `model`.
    pub every_s: f64,
    /// See `model`.
    pub dt_s: f64,
}

/// Four significant digits, in exponent form outside 0.001..100000 (coefficients such as
/// 1.971e-6 kg/rad).
fn sig_e(x: f64) -> String {
    if x.is_finite() && x != 0.0 && !(1e-3..1e5).contains(&x.abs()) {
        format!("{x:.3e}")
    } else {
        sig(x)
    }
}

impl Fit {
    /// The estimates as CSV: `parameter,unit,nominal,fitted,std_error,lower,upper,at_bound`.
    pub fn csv(&self) -> String {
        let mut out =
            String::from("parameter,unit,nominal,fitted,std_error,lower,upper,at_bound\n");
        for e in &self.estimates {
            let _ = writeln!(
                out,
                "{},{},{},{},{},{},{},{}",
                e.name,
                e.unit,
                format_number(e.nominal),
                format_number(e.value),
                if e.std_error.is_finite() {
                    format_number(e.std_error)
                } else {
                    String::new()
                },
                format_number(e.bounds.0),
                format_number(e.bounds.1),
                e.at_bound
            );
        }
        out
    }

    /// The summary: the protocol, the estimates with their standard errors, the
    /// correlations, the training error before and after, and the held-out comparison.
    pub fn markdown(&self, info: &FitInfo<'_>, held_out: &[HeldOutRow]) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# Fit of {} to {} flight logs\n",
            info.airframe,
            info.logs.len()
        );
        let _ = writeln!(
            s,
            "- **Logs:** {}.",
            info.logs
                .iter()
                .map(|l| format!("`{l}`"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let _ = writeln!(
            s,
            "- **Protocol:** the multi-step error of `{}`: from {} start points (one every {} s, in the air) it flies the logged commands open loop, stepped every {} s, and its error in every logged state after {} s is a residual ({} in all). Each state and horizon is weighted by the inverse of its RMSE, first the nominal airframe's, then the fit's own, and fitted again. Levenberg-Marquardt: {} evaluations, last stop: {}.",
            info.model,
            self.starts,
            format_number(info.every_s),
            format_number(info.dt_s),
            info.horizons_s
                .iter()
                .map(|h| format_number(*h))
                .collect::<Vec<_>>()
                .join(", "),
            self.residuals,
            self.evaluations,
            self.termination
        );
        let _ = writeln!(
            s,
            "- **Standard errors:** from the Jacobian, clustered by start point (the errors along one start's horizons share its start state's error), so correlated errors do not pass for information.",
        );
        if self.trustworthy() {
            let _ = writeln!(
                s,
                "- **Fitted airframe:** `fitted.urdf` (`{}`), which every command reads as `--airframe`.",
                self.airframe.name
            );
        } else {
            let _ = writeln!(
                s,
                "- **Fitted airframe:** `fitted.urdf` (`{}`) is written for inspection and is **not offered as a trustworthy airframe**:",
                self.airframe.name
            );
            for d in &self.distrust {
                let _ = writeln!(s, "  - {d};");
            }
        }
        let _ = writeln!(s, "\n## Estimates\n");
        let _ = writeln!(
            s,
            "| parameter | unit | nominal | fitted | standard error | change | bounds |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        for e in &self.estimates {
            let change = if e.nominal != 0.0 {
                format!("{:+.1}%", 100.0 * (e.value / e.nominal - 1.0))
            } else {
                "-".into()
            };
            let _ = writeln!(
                s,
                "| {}{} | {} | {} | {} | {} | {change} | {} to {} |",
                e.name,
                if e.at_bound { " (at a bound)" } else { "" },
                e.unit,
                sig_e(e.nominal),
                if e.at_bound {
                    format!("held at {}, not an estimate", sig_e(e.value))
                } else {
                    sig_e(e.value)
                },
                if e.at_bound {
                    "-".to_string()
                } else {
                    sig_e(e.std_error)
                },
                sig_e(e.bounds.0),
                sig_e(e.bounds.1)
            );
        }
        if !self.notes.is_empty() {
            let _ = writeln!(s);
        }
        for n in &self.notes {
            let _ = writeln!(s, "- {n}");
        }
        if self.estimates.len() > 1 {
            let _ = writeln!(s, "\n## Correlations of the estimates\n");
            let names: Vec<&str> = self.estimates.iter().map(|e| e.name.as_str()).collect();
            let _ = writeln!(s, "| | {} |", names.join(" | "));
            let _ = writeln!(s, "|---|{}", "---|".repeat(names.len()));
            for (a, row) in self.correlations.iter().enumerate() {
                let cells: Vec<String> = row
                    .iter()
                    .map(|c| {
                        if c.is_finite() {
                            format!("{c:.2}")
                        } else {
                            "-".into()
                        }
                    })
                    .collect();
                let _ = writeln!(s, "| {} | {} |", names[a], cells.join(" | "));
            }
        }
        if let Some(first) = self.explained.first() {
            let _ = writeln!(
                s,
                "\n## What the logged commands explain of the rotation\n\nOver the training logs' start points, the change in each body rate in {} s that `{}` predicts from the logged commands (the torque they imply, integrated), against the change measured: their correlation, and the gain of the measured on the predicted change (least squares). A gain of 1 means the model's torques are the vehicle's; well below 1, the commands imply more rotation than the vehicle made.\n",
                format_number(first.horizon_s),
                info.model
            );
            let _ = writeln!(
                s,
                "| airframe | axis | correlation | effective gain | start points |"
            );
            let _ = writeln!(s, "|---|---|---|---|---|");
            for e in &self.explained {
                let _ = writeln!(
                    s,
                    "| {} | {} | {:.2} | {:.3} | {} |",
                    e.airframe, e.axis, e.correlation, e.effective_gain, e.starts
                );
            }
        }
        let _ = writeln!(s, "\n## Training error, nominal → fitted (RMSE)\n");
        let horizons: Vec<f64> = info.horizons_s.to_vec();
        let _ = writeln!(
            s,
            "| state | {} |",
            horizons
                .iter()
                .map(|h| format!("{} s", format_number(*h)))
                .collect::<Vec<_>>()
                .join(" | ")
        );
        let _ = writeln!(s, "|---|{}", "---|".repeat(horizons.len()));
        let mut states: Vec<PredictedState> = Vec::new();
        for (st, _, _) in &self.nominal.rmse {
            if !states.contains(st) {
                states.push(*st);
            }
        }
        for st in states {
            let (unit, f) = st.report_unit();
            let cell = |score: &crate::flightlog::FitScore, h: f64| {
                score
                    .rmse
                    .iter()
                    .find(|(s, hh, _)| *s == st && *hh == h)
                    .map_or("-".into(), |(_, _, r)| sig(r * f))
            };
            let cells: Vec<String> = horizons
                .iter()
                .map(|h| format!("{} → {}", cell(&self.nominal, *h), cell(&self.fitted, *h)))
                .collect();
            let _ = writeln!(s, "| {st} ({unit}) | {} |", cells.join(" | "));
        }
        if !held_out.is_empty() {
            let _ = writeln!(
                s,
                "\n## Held-out logs: nominal against fitted (RMSE, pooled over {} start points)\n",
                held_out.first().map_or(0, |r| r.starts)
            );
            let _ = writeln!(
                s,
                "Logs not fitted: {}. Each model starts from the measured state at each start point and flies the logged commands open loop (`flightlog predict`'s protocol); `hold` keeps the start state.",
                info.test_logs
                    .iter()
                    .map(|l| format!("`{l}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            let mut horizons: Vec<f64> = Vec::new();
            let mut states: Vec<PredictedState> = Vec::new();
            let mut rows: Vec<(Predictor, String)> = Vec::new();
            for r in held_out {
                if !horizons.contains(&r.horizon_s) {
                    horizons.push(r.horizon_s);
                }
                if !states.contains(&r.state) {
                    states.push(r.state);
                }
                let key = (r.model, r.airframe.clone());
                // One `hold` row: it does not depend on the airframe.
                let hold_seen =
                    r.model == Predictor::Hold && rows.iter().any(|k| k.0 == Predictor::Hold);
                if !hold_seen && !rows.contains(&key) {
                    rows.push(key);
                }
            }
            states.sort();
            rows.sort_by_key(|(m, _)| *m == Predictor::Hold);
            for h in horizons {
                let _ = writeln!(s, "\n### After {} s\n", format_number(h));
                let header: Vec<String> = states
                    .iter()
                    .map(|st| format!("{st} ({})", st.report_unit().0))
                    .collect();
                let _ = writeln!(s, "| model | airframe | {} |", header.join(" | "));
                let _ = writeln!(s, "|---|---|{}", "---|".repeat(header.len()));
                for (m, a) in &rows {
                    let cells: Vec<String> = states
                        .iter()
                        .map(|st| {
                            held_out
                                .iter()
                                .find(|r| {
                                    r.model == *m
                                        && r.airframe == *a
                                        && r.horizon_s == h
                                        && r.state == *st
                                })
                                .map_or("-".into(), |r| sig(r.rmse * st.report_unit().1))
                        })
                        .collect();
                    let label = if *m == Predictor::Hold {
                        "-"
                    } else {
                        a.as_str()
                    };
                    let _ = writeln!(s, "| {m} | {label} | {} |", cells.join(" | "));
                }
            }
        }
        s
    }
}

/// Held-out errors as CSV: `airframe,model,horizon_s,state,unit,rmse,starts`, SI units.
pub fn held_out_csv(rows: &[HeldOutRow]) -> String {
    let mut out = String::from("airframe,model,horizon_s,state,unit,rmse,starts\n");
    for r in rows {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{}",
            r.airframe,
            r.model,
            format_number(r.horizon_s),
            r.state,
            r.state.si_unit(),
            format_number(r.rmse),
            r.starts
        );
    }
    out
}
