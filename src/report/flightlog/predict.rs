//! A prediction's report: the summary (Markdown) and the RMSE table (CSV).

use crate::flightlog::{PredictedState, Prediction, Predictor};
use crate::text::format_number;
use std::fmt::Write as _;

/// What the report says about the run, besides the prediction.
#[derive(Debug, Clone, Copy)]
pub struct PredictInfo<'a> {
    /// The log's name (its file stem).
    pub name: &'a str,
    /// The log's path as given.
    pub log_path: &'a str,
    /// Its rows and span, s.
    pub rows: usize,
    /// Its span, s.
    pub span_s: f64,
    /// The airframe's name and where it came from.
    pub airframe: &'a str,
    /// The time between start points, s.
    pub every_s: f64,
    /// The models' step, s.
    pub dt_s: f64,
    /// The height above the first one a start point needs, m.
    pub min_height_m: f64,
}

/// Four significant digits.
pub(super) fn sig(x: f64) -> String {
    if !x.is_finite() {
        return "-".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.digits$}")
}

impl Prediction {
    /// The RMSE table as CSV: `model,horizon_s,state,unit,rmse,starts`, the RMSE in SI units
    /// (m, m/s, rad, rad/s; `unit` names it).
    pub fn csv(&self) -> String {
        let mut out = String::from("model,horizon_s,state,unit,rmse,starts\n");
        for r in &self.rows {
            let unit = r.state.si_unit();
            let _ = writeln!(
                out,
                "{},{},{},{unit},{},{}",
                r.model,
                format_number(r.horizon_s),
                r.state,
                if r.rmse.is_nan() {
                    String::new()
                } else {
                    format_number(r.rmse)
                },
                self.starts
            );
        }
        out
    }

    /// The summary: what was run, how the start state was filled, and per horizon a table of
    /// each model's RMSE in each compared state (angles in degrees).
    pub fn markdown(&self, info: &PredictInfo<'_>) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "# {}: multi-step prediction\n", info.name);
        let _ = writeln!(
            s,
            "- **Log:** `{}`, {} rows over {:.2} s. **Airframe:** {}.",
            info.log_path, info.rows, info.span_s, info.airframe
        );
        let _ = writeln!(
            s,
            "- **Protocol:** {} start points, one every {} s while the vehicle is {} m above its first height for the longest horizon. Each model starts from the measured state and replays the logged commands open loop, stepped every {} s, the commands held between log rows. `hold` keeps the start state: the baseline a model must beat.",
            self.starts,
            format_number(info.every_s),
            format_number(info.min_height_m),
            format_number(info.dt_s)
        );
        let _ = writeln!(
            s,
            "- **Commands:** {}; {:.2}% of the replayed {}.",
            self.commands,
            100.0 * self.clamped_share,
            if self.measured_speeds {
                "rotor speeds were above max_speed_radps (driven as they are)"
            } else {
                "throttles were outside 0..1 and clamped"
            }
        );
        if let Some(c) = &self.thrust_check {
            let _ = writeln!(
                s,
                "- **Thrust:** the logged commands give {:.3} × the thrust the vehicle felt ({}), averaged over the start points.",
                c.ratio, c.against,
            );
            if let Some(w) = c.warning() {
                let _ = writeln!(s, "- **Warning:** {w}.");
            }
        }
        let missing: Vec<&str> = PredictedState::ALL
            .into_iter()
            .filter(|n| !self.compared.contains(n))
            .map(PredictedState::name)
            .collect();
        let _ = writeln!(
            s,
            "- **Compared:** {} (the states the log has){}.",
            self.compared
                .iter()
                .map(|c| c.name())
                .collect::<Vec<_>>()
                .join(", "),
            if missing.is_empty() {
                String::new()
            } else {
                format!("; not logged, so not compared: {}", missing.join(", "))
            }
        );
        let _ = writeln!(s, "- **Start state filled:**");
        for f in &self.filled {
            let _ = writeln!(s, "  - {f}");
        }
        let mut horizons: Vec<f64> = Vec::new();
        let mut models: Vec<Predictor> = Vec::new();
        for r in &self.rows {
            if !horizons.contains(&r.horizon_s) {
                horizons.push(r.horizon_s);
            }
            if !models.contains(&r.model) {
                models.push(r.model);
            }
        }
        for h in horizons {
            let _ = writeln!(s, "\n## RMSE after {} s\n", format_number(h));
            let header: Vec<String> = self
                .compared
                .iter()
                .map(|c| format!("{c} ({})", c.report_unit().0))
                .collect();
            let _ = writeln!(s, "| model | {} |", header.join(" | "));
            let _ = writeln!(s, "|---|{}", "---|".repeat(header.len()));
            for m in &models {
                let cells: Vec<String> = self
                    .compared
                    .iter()
                    .map(|c| {
                        let scale = c.report_unit().1;
                        self.rows
                            .iter()
                            .find(|r| r.model == *m && r.horizon_s == h && r.state == *c)
                            .map_or("-".into(), |r| sig(r.rmse * scale))
                    })
                    .collect();
                let _ = writeln!(s, "| {m} | {} |", cells.join(" | "));
            }
        }
        s
    }
}
