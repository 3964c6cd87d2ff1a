//! Running a world scenario (`[[vehicle]]` tables) and writing its files: NAME.csv (with a
//! `vehicle` column), NAME.contacts.csv, NAME.svg and NAME.png (the world figure),
//! NAME.summary.md and, with `--replay`, NAME.html.

use crate::progress::Progress;
use anyhow::Result;
use quadsim::models::ModelKind;
use quadsim::report::{
    self, CsvParts, OutputSet, ReplayFrames, ReplayInfo, WorldFigure, WorldReplay, WorldRow,
    WorldRunInfo, WorldVehicleInfo,
};
use quadsim::scenario::{Hooks, PreparedWorld, WorldSink};
use quadsim::sim::{Decimated, RunError, Sample, SampleSink};
use std::path::Path;

/// The figure draws at most this many vehicles (the first), the replay at most
/// [`REPLAY_VEHICLES`]: each keeps up to 4,096 samples (the figure) or 60 frames per second
/// (the replay) of every vehicle it draws, so memory stays bounded in a world of thousands.
/// The CSV, the contacts and the summary hold every vehicle.
const FIGURE_VEHICLES: usize = 32;
/// See [`FIGURE_VEHICLES`].
const REPLAY_VEHICLES: usize = 64;

/// Where a world's samples go: the CSV, a decimated copy per model and vehicle for the
/// figure, and the replay's frames.
struct Outputs<'a> {
    names: &'a [String],
    models: Vec<ModelKind>,
    csv: CsvParts,
    figure: Vec<Vec<Decimated>>,
    replay: Option<ReplayFrames>,
}

impl WorldSink for Outputs<'_> {
    fn sample(&mut self, model: ModelKind, vehicle: usize, s: &Sample) -> Result<(), RunError> {
        self.csv.sample_of(model, &self.names[vehicle], s)?;
        if let Some(m) = self.models.iter().position(|k| *k == model) {
            if let Some(d) = self.figure[m].get_mut(vehicle) {
                d.sample(model, s)?;
            }
            if let Some(r) = self.replay.as_mut() {
                r.push_world(model, vehicle, s);
            }
        }
        Ok(())
    }
}

pub(crate) fn run_world(w: &PreparedWorld, out: &Path, progress: bool, replay: bool) -> Result<()> {
    let sc = &w.scenario;
    let names: Vec<String> = w.vehicles.iter().map(|(n, _)| n.clone()).collect();
    let mut set = OutputSet::new(out)?;
    let columns = w.csv_columns();
    let models = sc.models.clone();
    let mut sink = Outputs {
        names: &names,
        csv: CsvParts::new(set.dir(), &models, columns)?,
        figure: models
            .iter()
            .map(|_| {
                names
                    .iter()
                    .take(FIGURE_VEHICLES)
                    .map(|_| Decimated::new())
                    .collect()
            })
            .collect(),
        replay: replay.then(|| {
            ReplayFrames::for_world(
                &models,
                &names[..names.len().min(REPLAY_VEHICLES)],
                sc.run.sample_s,
            )
        }),
        models: models.clone(),
    };
    let mut bar = Progress::new(progress, &sc.name);
    let mut on_progress = |f: f64| bar.update(f);
    let outcome = w.run(
        &mut sink,
        Hooks {
            cancel: Some(&crate::cli::INTERRUPTED),
            progress: Some(&mut on_progress),
        },
    );
    bar.finish();
    let outcome = outcome?;
    let ran: Vec<ModelKind> = outcome.models.iter().map(|r| r.model).collect();
    let tracks: Vec<(ModelKind, Vec<Vec<Sample>>)> = models
        .iter()
        .zip(&sink.figure)
        .filter(|(m, _)| ran.contains(m))
        .map(|(m, d)| (*m, d.iter().map(Decimated::samples).collect()))
        .collect();
    let mut title = if sc.description.is_empty() {
        sc.name.clone()
    } else {
        format!("{}: {}", sc.name, sc.description)
    };
    if names.len() > FIGURE_VEHICLES {
        title.push_str(&format!(
            " (the first {FIGURE_VEHICLES} of {} vehicles)",
            names.len()
        ));
    }
    let figure = WorldFigure {
        title: &title,
        duration_s: sc.run.duration_s,
        vehicles: &names[..names.len().min(FIGURE_VEHICLES)],
        tracks: &tracks,
    };
    let file = |ext: &str| format!("{}.{ext}", sc.name);
    let plot_error = |name: String, message: String| report::ReportError::Plot {
        path: out.join(name),
        message,
    };
    let svg = report::world_svg(&figure).map_err(|m| plot_error(file("svg"), m.to_string()))?;
    let png = report::world_png(&figure).map_err(|m| plot_error(file("png"), m.to_string()))?;
    let rows: Vec<WorldRow<'_>> = outcome
        .models
        .iter()
        .map(|r| WorldRow {
            model: r.model,
            min_separation: r.min_separation.as_ref().map(|s| {
                (
                    s.distance_m,
                    s.t_s,
                    s.vehicles.0.as_str(),
                    s.vehicles.1.as_str(),
                )
            }),
            contacts: r.contacts.as_deref(),
        })
        .collect();
    let info = WorldRunInfo {
        name: &sc.name,
        description: &sc.description,
        options: sc.run,
        wall_time_s: outcome.wall_time.as_secs_f64(),
        obstacles: w.obstacles.iter().map(|o| o.name.as_str()).collect(),
        downwash: w.downwash,
        rows: rows.clone(),
        vehicles: outcome
            .vehicles
            .iter()
            .map(|v| WorldVehicleInfo {
                name: &v.name,
                airframe_label: &v.airframe_label,
                comparison: &v.comparison,
                metrics: &v.metrics,
            })
            .collect(),
        notes: &outcome.notes,
        warnings: &outcome.warnings,
    };
    let contacts = report::contacts_csv(&rows).map_err(|m| report::ReportError::Plot {
        path: out.join(file("contacts.csv")),
        message: m,
    })?;
    set.stage_file(&file("csv"), sink.csv.finish()?);
    set.stage_bytes(&file("contacts.csv"), &contacts)?;
    set.stage_bytes(&file("svg"), svg.as_bytes())?;
    set.stage_bytes(&file("png"), &png)?;
    set.stage_bytes(
        &file("summary.md"),
        report::world_summary_markdown(&info).as_bytes(),
    )?;
    if let (Some(frames), Some((_, first))) = (sink.replay.take(), w.vehicles.first()) {
        let shown = names.len().min(REPLAY_VEHICLES);
        if shown < names.len() {
            eprintln!(
                "note: {}: the replay draws the first {shown} of {} vehicles",
                sc.name,
                names.len()
            );
        }
        let airframes: Vec<&quadsim::airframe::Airframe> = w
            .vehicles
            .iter()
            .take(shown)
            .map(|(_, p)| &p.airframe)
            .collect();
        let contacts: Vec<(ModelKind, &quadsim::world::ContactEvent)> = outcome
            .models
            .iter()
            .flat_map(|r| r.contacts.iter().flatten().map(move |c| (r.model, c)))
            .collect();
        // Each shown vehicle's reference, every 20 ms of its span.
        let courses: Vec<(usize, Vec<nalgebra::Vector3<f64>>)> = w
            .vehicles
            .iter()
            .take(shown)
            .enumerate()
            .filter_map(|(i, (_, p))| {
                p.scenario
                    .controller
                    .as_ref()
                    .and_then(|c| c.reference.course_m(0.02))
                    .map(|c| (i, c))
            })
            .collect();
        let html = frames.into_html(&ReplayInfo {
            name: &sc.name,
            description: &sc.description,
            airframe: &first.airframe,
            ground: sc.ground.is_some(),
            wind: sc.wind.is_some(),
            world: Some(WorldReplay {
                vehicles: &names[..shown],
                airframes: &airframes,
                obstacles: &w.obstacles,
                contacts: &contacts,
            }),
            courses: &courses,
        });
        set.stage_bytes(&file("html"), html.as_bytes())?;
    }
    let paths = set.commit()?;
    println!(
        "{}: {} vehicle(s) on {} model(s), simulated in {:.3} s",
        sc.name,
        names.len(),
        outcome.models.len(),
        outcome.wall_time.as_secs_f64()
    );
    print!("{}", report::world_table(&rows));
    for warning in &outcome.warnings {
        eprintln!("warning: {}: {warning}", sc.name);
    }
    for note in &outcome.notes {
        println!("note: {note}");
    }
    for p in &paths {
        println!("  wrote {}", p.display());
    }
    Ok(())
}
