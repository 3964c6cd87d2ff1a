//! The outputs of a world of several vehicles: the summary (the world's table of
//! separations and collisions, then each vehicle's cross-model table) and the contacts CSV.

use super::metrics::Metrics;
use super::summary::{escape_markdown, metrics_table, summary_table, Comparison};
use crate::models::ModelKind;
use crate::sim::RunOptions;
use crate::text::format_number as num;
use crate::world::ContactEvent;

/// The contacts CSV's header: model, start time (s), the vehicle, what it touched, the
/// impulse over the first step (N·s) and the deepest point (earth frame, m).
pub const CONTACTS_HEADER: [&str; 8] = ["model", "t", "vehicle", "other", "impulse", "x", "y", "z"];

/// One model's line of the world's table.
#[derive(Debug, Clone, Copy)]
pub struct WorldRow<'a> {
    /// The model.
    pub model: ModelKind,
    /// The closest two vehicles came: distance (m), time (s), the two names.
    pub min_separation: Option<(f64, f64, &'a str, &'a str)>,
    /// Every contact start, in time order (`None`: contact not modelled).
    pub contacts: Option<&'a [ContactEvent]>,
}

impl WorldRow<'_> {
    /// Contacts with anything but the ground.
    fn collisions(&self) -> Option<Vec<&ContactEvent>> {
        self.contacts
            .map(|c| c.iter().filter(|e| e.is_collision()).collect())
    }
}

/// One vehicle's part of the summary.
#[derive(Debug, Clone, Copy)]
pub struct WorldVehicleInfo<'a> {
    /// Its name.
    pub name: &'a str,
    /// Its airframe, as the scenario names it.
    pub airframe_label: &'a str,
    /// Its cross-model comparison.
    pub comparison: &'a Comparison,
    /// Its closed-loop metrics per model (empty in open loop).
    pub metrics: &'a [(ModelKind, Metrics)],
}

/// What the summary of a world's run says.
#[derive(Debug, Clone)]
pub struct WorldRunInfo<'a> {
    /// Scenario name.
    pub name: &'a str,
    /// One-line description.
    pub description: &'a str,
    /// Step, duration and sample period.
    pub options: RunOptions,
    /// Wall-clock time of the simulation, s.
    pub wall_time_s: f64,
    /// The obstacles' names.
    pub obstacles: Vec<&'a str>,
    /// Whether the vehicles' downwash was on.
    pub downwash: bool,
    /// One row per model.
    pub rows: Vec<WorldRow<'a>>,
    /// One entry per vehicle.
    pub vehicles: Vec<WorldVehicleInfo<'a>>,
    /// Notes: what did not run, is left out, or stopped early.
    pub notes: &'a [String],
    /// Warnings.
    pub warnings: &'a [String],
}

/// The world's table as Markdown: per model, the minimum separation, the collisions and the
/// first one.
pub fn world_table(rows: &[WorldRow<'_>]) -> String {
    let mut s = String::from(
        "| model | min separation (m) | at t (s) | between | collisions | first collision |\n\
         |---|---|---|---|---|---|\n",
    );
    for r in rows {
        let (d, t, pair) = match r.min_separation {
            Some((d, t, a, b)) => (format!("{d:.4}"), num(t), format!("{a}, {b}")),
            None => ("-".into(), "-".into(), "-".into()),
        };
        let (count, first) = match r.collisions() {
            Some(c) => (
                c.len().to_string(),
                c.first().map_or("none".into(), |e| {
                    format!("t = {} s: {} with {}", num(e.t_s), e.vehicle, e.other)
                }),
            ),
            None => ("not modelled".into(), "-".into()),
        };
        s.push_str(&format!(
            "| {} | {d} | {t} | {} | {count} | {} |\n",
            r.model,
            escape_markdown(&pair),
            escape_markdown(&first)
        ));
    }
    s.push_str("\nSeparation is centre to centre at the sample times; a collision is a contact start with an obstacle or another vehicle.\n");
    s
}

/// At most this many contacts per model in the summary (all are in the contacts CSV).
const CONTACTS_SHOWN: usize = 20;

/// The summary file of a world's run.
pub fn world_summary_markdown(info: &WorldRunInfo<'_>) -> String {
    let o = &info.options;
    let mut s = format!(
        "# {}\n\n{}\n\n{} vehicle{}, {}; downwash {}. dt = {} s, {} s, sampled every {} s; simulated in {:.3} s.\n\n## The world\n\n{}",
        escape_markdown(info.name),
        escape_markdown(info.description),
        info.vehicles.len(),
        if info.vehicles.len() == 1 { "" } else { "s" },
        if info.obstacles.is_empty() {
            "no obstacles".to_string()
        } else {
            format!("obstacles {}", escape_markdown(&info.obstacles.join(", ")))
        },
        if info.downwash {
            "gym-pybullet-drones'"
        } else {
            "off"
        },
        o.dt_s,
        o.duration_s,
        o.sample_s,
        info.wall_time_s,
        world_table(&info.rows),
    );
    for r in &info.rows {
        let Some(contacts) = r.contacts.filter(|c| !c.is_empty()) else {
            continue;
        };
        s.push_str(&format!(
            "\n## Contacts on {} ({} in all{})\n\n| t (s) | vehicle | with | impulse (N·s) | x (m) | y (m) | z (m) |\n|---|---|---|---|---|---|---|\n",
            r.model,
            contacts.len(),
            if contacts.len() > CONTACTS_SHOWN {
                format!("; the first {CONTACTS_SHOWN} here, all in the contacts CSV")
            } else {
                String::new()
            }
        ));
        for e in contacts.iter().take(CONTACTS_SHOWN) {
            let p = e.position_earth_m;
            s.push_str(&format!(
                "| {} | {} | {} | {:.4e} | {:.4} | {:.4} | {:.4} |\n",
                num(e.t_s),
                escape_markdown(&e.vehicle),
                escape_markdown(&e.other),
                e.impulse_ns,
                p.x,
                p.y,
                p.z
            ));
        }
    }
    for v in &info.vehicles {
        s.push_str(&format!(
            "\n## Vehicle {} (`{}`)\n\n{}",
            escape_markdown(v.name),
            escape_markdown(v.airframe_label),
            summary_table(v.comparison)
        ));
        if !v.metrics.is_empty() {
            s.push('\n');
            s.push_str(&metrics_table(v.metrics));
        }
    }
    for (title, items) in [("Warnings", info.warnings), ("Notes", info.notes)] {
        if !items.is_empty() {
            s.push_str(&format!("\n## {title}\n\n"));
            for w in items {
                s.push_str(&format!("- {}\n", escape_markdown(w)));
            }
        }
    }
    s
}

/// The contacts CSV: [`CONTACTS_HEADER`], then one row per contact start, model by model
/// (names quoted where they need it).
pub fn contacts_csv(rows: &[WorldRow<'_>]) -> Result<Vec<u8>, String> {
    let mut w = ::csv::Writer::from_writer(Vec::new());
    let e = |e: ::csv::Error| e.to_string();
    w.write_record(CONTACTS_HEADER).map_err(e)?;
    for r in rows {
        for c in r.contacts.unwrap_or_default() {
            let p = c.position_earth_m;
            w.write_record([
                r.model.name().to_string(),
                num(c.t_s),
                c.vehicle.clone(),
                c.other.clone(),
                num(c.impulse_ns),
                num(p.x),
                num(p.y),
                num(p.z),
            ])
            .map_err(e)?;
        }
    }
    w.into_inner().map_err(|e| e.to_string())
}
