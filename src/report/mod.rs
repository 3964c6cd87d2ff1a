//! Scenario outputs: tidy CSV, four-panel figures (SVG and PNG), and a cross-model summary,
//! each written atomically (temporary file, then rename).

pub mod plot;

use crate::models::ModelKind;
use crate::scenario::Outcome;
use crate::sim::Trajectory;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The CSV header: state in SI units (angles in radians, earth z up, body-frame velocities
/// and rates), then the four throttles.
pub const CSV_HEADER: [&str; 18] = [
    "model", "t", "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r", "delta1",
    "delta2", "delta3", "delta4",
];

/// Why an output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("{path}: cannot write: {error}")]
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    #[error("{path}: cannot draw the figure: {message}")]
    Plot { path: PathBuf, message: String },
}

/// Writes `path` through a temporary file in the same folder, renamed into place only when
/// `fill` succeeded: a failure leaves no partial file behind.
pub fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&Path) -> Result<(), ReportError>,
) -> Result<(), ReportError> {
    let io = |error| ReportError::Io {
        path: path.to_path_buf(),
        error,
    };
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().into_owned())
        .unwrap_or_default();
    // Keep the extension last: the PNG encoder picks its format from it.
    let tmp = dir.join(format!(".{name}.{}.tmp.{ext}", std::process::id()));
    let result = fill(&tmp).and_then(|()| std::fs::rename(&tmp, path).map_err(io));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Writes bytes atomically.
pub fn write_bytes_atomic(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    write_atomic(path, |tmp| {
        let mut f = std::fs::File::create(tmp).map_err(|error| ReportError::Io {
            path: path.to_path_buf(),
            error,
        })?;
        f.write_all(bytes)
            .and_then(|()| f.sync_all())
            .map_err(|error| ReportError::Io {
                path: path.to_path_buf(),
                error,
            })
    })
}

/// Extra CSV columns of scenarios with a ground: contact (0/1) and total normal force (N);
/// empty for models without a ground.
pub const CSV_CONTACT_HEADER: [&str; 2] = ["in_contact", "normal_force"];

/// The tidy CSV of all trajectories: one row per model per sample; with `contact_columns`,
/// [`CSV_CONTACT_HEADER`] follows the throttles.
pub fn csv_bytes(trajectories: &[Trajectory], contact_columns: bool) -> Vec<u8> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut push = |rec: &[String]| {
        // Writing to a Vec cannot fail.
        let _ = w.write_record(rec);
    };
    let mut header: Vec<String> = CSV_HEADER.map(String::from).to_vec();
    if contact_columns {
        header.extend(CSV_CONTACT_HEADER.map(String::from));
    }
    push(&header);
    for t in trajectories {
        for s in &t.samples {
            let x = s.state.to_vector();
            let mut rec = Vec::with_capacity(CSV_HEADER.len());
            rec.push(t.model.name().to_string());
            rec.push(format!("{}", s.t_s));
            rec.extend(x.iter().map(|v| format!("{v:e}")));
            rec.extend(s.throttles.iter().map(|v| format!("{v}")));
            if contact_columns {
                match s.contact {
                    Some(c) => {
                        rec.push(if c.in_contact { "1" } else { "0" }.into());
                        rec.push(format!("{:e}", c.normal_force_n));
                    }
                    None => rec.extend([String::new(), String::new()]),
                }
            }
            push(&rec);
        }
    }
    w.into_inner().unwrap_or_default()
}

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

fn channels(s: &crate::State) -> [f64; 4] {
    [
        s.attitude.roll_rad.to_degrees(),
        s.attitude.pitch_rad.to_degrees(),
        s.attitude.yaw_rad.to_degrees(),
        s.position_earth_m.z,
    ]
}

/// Summaries against `full` (or the first model when `full` did not run).
pub fn summarize(trajectories: &[Trajectory]) -> (ModelKind, Vec<ModelSummary>) {
    let reference = trajectories
        .iter()
        .find(|t| t.model == ModelKind::Full)
        .or(trajectories.first());
    let Some(reference) = reference else {
        return (ModelKind::Full, Vec::new());
    };
    let rows = trajectories
        .iter()
        .map(|t| {
            let mut max_diff = [0.0f64; 4];
            for (a, b) in t.samples.iter().zip(&reference.samples) {
                let (ca, cb) = (channels(&a.state), channels(&b.state));
                for k in 0..4 {
                    max_diff[k] = max_diff[k].max((ca[k] - cb[k]).abs());
                }
            }
            let final_values = t
                .samples
                .last()
                .map(|s| channels(&s.state))
                .unwrap_or_default();
            ModelSummary {
                model: t.model,
                max_diff,
                final_values,
            }
        })
        .collect();
    (reference.model, rows)
}

/// The cross-model table as Markdown: largest differences from the reference model and final
/// values, one row per model.
pub fn summary_table(trajectories: &[Trajectory]) -> String {
    let (reference, rows) = summarize(trajectories);
    let mut s = String::from(
        "| model | max \\|Δroll\\| (deg) | max \\|Δpitch\\| (deg) | max \\|Δyaw\\| (deg) | max \\|Δelevation\\| (m) \
         | final roll (deg) | final pitch (deg) | final yaw (deg) | final elevation (m) |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for r in &rows {
        let [d0, d1, d2, d3] = r.max_diff;
        let [f0, f1, f2, f3] = r.final_values;
        s.push_str(&format!(
            "| {} | {d0:.3e} | {d1:.3e} | {d2:.3e} | {d3:.3e} | {f0:.4} | {f1:.4} | {f2:.4} | {f3:.4} |\n",
            r.model
        ));
    }
    s.push_str(&format!(
        "\nDifferences are against `{reference}`, over all samples.\n"
    ));
    s
}

/// Time after which the speed stays below `speed_mps`, s (`None` if it never settles).
pub fn settling_time_s(t: &Trajectory, speed_mps: f64) -> Option<f64> {
    let last_fast = t
        .samples
        .iter()
        .rposition(|s| s.state.velocity_body_mps.norm() >= speed_mps);
    match last_fast {
        None => t.samples.first().map(|s| s.t_s),
        Some(i) if i + 1 < t.samples.len() => Some(t.samples[i + 1].t_s),
        Some(_) => None,
    }
}

/// Ground contact per model with a ground: touch-down, peak force, penetration, settling.
pub fn contact_table(trajectories: &[Trajectory]) -> String {
    let mut s = String::from(
        "| model | touch-down at (s) | touch-down speed (m/s) | peak contact force (N) | max penetration (mm) | settled below 1 mm/s at (s) |\n\
         |---|---|---|---|---|---|\n",
    );
    let opt = |v: Option<f64>, prec: usize| {
        v.map(|x| format!("{x:.prec$}"))
            .unwrap_or_else(|| "-".into())
    };
    for t in trajectories {
        if let Some(c) = t.contact {
            s.push_str(&format!(
                "| {} | {} | {} | {:.1} | {:.3} | {} |\n",
                t.model,
                opt(c.touchdown_t_s, 3),
                opt(c.touchdown_speed_mps, 4),
                c.peak_force_n,
                c.max_penetration_m * 1e3,
                opt(settling_time_s(t, 1e-3), 2)
            ));
        }
    }
    s
}

/// The summary file: scenario, airframe, run settings and the cross-model table.
pub fn summary_markdown(outcome: &Outcome) -> String {
    let sc = &outcome.scenario;
    let mut extra = String::new();
    if sc.ground.is_some() {
        extra.push_str("\n## Ground contact\n\n");
        extra.push_str(&contact_table(&outcome.trajectories));
    }
    if !outcome.notes.is_empty() {
        extra.push_str("\n## Notes\n\n");
        for n in &outcome.notes {
            extra.push_str(&format!("- {n}\n"));
        }
    }
    format!(
        "# {}\n\n{}\n\nAirframe `{}` ({}), dt = {} s, {} s, sampled every {} s; simulated in {:.3} s.\n\n{}{extra}",
        sc.name,
        sc.description,
        outcome.airframe.name,
        sc.airframe.display(),
        sc.run.dt_s,
        sc.run.duration_s,
        sc.run.sample_s,
        outcome.wall_time.as_secs_f64(),
        summary_table(&outcome.trajectories)
    )
}

/// Paths of the outputs of scenario `name` in `dir`.
pub fn output_paths(dir: &Path, name: &str) -> [PathBuf; 4] {
    [
        dir.join(format!("{name}.csv")),
        dir.join(format!("{name}.svg")),
        dir.join(format!("{name}.png")),
        dir.join(format!("{name}.summary.md")),
    ]
}

/// Writes the CSV, SVG, PNG and summary of `outcome` into `dir` (created if missing) and
/// returns their paths.
pub fn write_all(outcome: &Outcome, dir: &Path) -> Result<[PathBuf; 4], ReportError> {
    std::fs::create_dir_all(dir).map_err(|error| ReportError::Io {
        path: dir.to_path_buf(),
        error,
    })?;
    let paths = output_paths(dir, &outcome.scenario.name);
    // Draw everything before writing anything, so that a drawing error writes no file.
    let csv = csv_bytes(&outcome.trajectories, outcome.scenario.ground.is_some());
    let svg = plot::svg(outcome).map_err(|message| ReportError::Plot {
        path: paths[1].clone(),
        message,
    })?;
    let png = plot::png(outcome).map_err(|message| ReportError::Plot {
        path: paths[2].clone(),
        message,
    })?;
    let summary = summary_markdown(outcome);
    write_bytes_atomic(&paths[0], &csv)?;
    write_bytes_atomic(&paths[1], svg.as_bytes())?;
    write_bytes_atomic(&paths[2], &png)?;
    write_bytes_atomic(&paths[3], summary.as_bytes())?;
    Ok(paths)
}
