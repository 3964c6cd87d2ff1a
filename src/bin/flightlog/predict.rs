//! `flightlog predict`: each log replayed through the models, by the RMSE or the IDSIA protocol.

use crate::args::{read_log, stem, PredictArgs, Protocol};
use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use quadsim::airframe::AirframeSource;
use quadsim::flightlog::{idsia_scores, predict, predict_tracks, PredictOptions};
use quadsim::models::ModelKind;
use quadsim::report::{
    idsia_markdown, idsia_protocol_text, predict_png, predict_replay_html, predict_svg, OutputSet,
    PredictFigure, PredictInfo, IDSIA_PUBLISHED_SOURCE, REPLAY_FPS,
};
use std::io::IsTerminal;

/// `flightlog predict --protocol idsia`: each log's scores, and the runs pooled.
fn run_idsia(
    a: &PredictArgs,
    airframe: &quadsim::airframe::Airframe,
    models: &[ModelKind],
) -> Result<()> {
    if a.replay {
        bail!("--replay is for --protocol rmse");
    }
    let names = a.logs.iter().map(|p| stem(p)).collect::<Result<Vec<_>>>()?;
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) || (n == "pooled" && a.logs.len() > 1) {
            bail!("two outputs would be named '{n}.idsia.csv': rename the log");
        }
    }
    let logs = a
        .logs
        .iter()
        .map(|p| read_log(p, a.filter))
        .collect::<Result<Vec<_>>>()?;
    let mut set = OutputSet::new(&a.out)?;
    let mut scored = Vec::new();
    for ((log, name), path) in logs.iter().zip(&names).zip(&a.logs) {
        let s = idsia_scores(
            std::slice::from_ref(log),
            airframe,
            models,
            a.dt,
            a.min_height,
            a.command_delay,
        )
        .with_context(|| format!("{}: the IDSIA protocol", path.display()))?;
        set.stage_bytes(&format!("{name}.idsia.csv"), s.csv().as_bytes())?;
        scored.push((name.clone(), s));
    }
    if logs.len() > 1 {
        let s = idsia_scores(&logs, airframe, models, a.dt, a.min_height, a.command_delay)
            .context("the IDSIA protocol, runs pooled")?;
        set.stage_bytes("pooled.idsia.csv", s.csv().as_bytes())?;
        scored.push(("pooled".into(), s));
    }
    if let Some((name, s)) = scored.last() {
        let md = format!(
            "# {} by the IDSIA benchmark's protocol\n\nLogs: {}{}. Airframe {}, command delay {} s. {} {IDSIA_PUBLISHED_SOURCE}\n{}",
            if name == "pooled" { "The logs, pooled," } else { name.as_str() },
            a.logs.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", "),
            if a.filter { ", filtered as the benchmark's preprocessing (--filter)" } else { ", raw" },
            airframe.name,
            a.command_delay,
            idsia_protocol_text(s.step_s),
            idsia_markdown(&[(airframe.name.as_str(), s)])
        );
        set.stage_bytes(&format!("{name}.idsia.md"), md.as_bytes())?;
    }
    for (name, s) in &scored {
        println!(
            "{name}: {} start points, the log's step {:.4} s; mean absolute error of the norm (m, m/s, rad, rad/s), h in log steps, h = 0: SimErr",
            s.starts,
            s.step_s
        );
        println!(
            "  {:<10} {:>4} {:>11} {:>11} {:>11} {:>11}",
            "model", "h", "position", "velocity", "attitude", "rates"
        );
        for r in &s.rows {
            println!(
                "  {:<10} {:>4} {:>11.4} {:>11.4} {:>11.4} {:>11.4}",
                r.model, r.h_steps, r.position_m, r.velocity_mps, r.attitude_rad, r.rates_radps
            );
        }
    }
    for p in set.commit()? {
        println!("  wrote {}", p.display());
    }
    Ok(())
}

pub(crate) fn run_predict(a: PredictArgs) -> Result<()> {
    let source = AirframeSource::named(&a.airframe);
    let airframe = source.load()?;
    let models = a
        .models
        .iter()
        .map(|m| m.parse::<ModelKind>())
        .collect::<Result<Vec<_>, _>>()
        .context("--models")?;
    if a.protocol == Protocol::Idsia {
        return run_idsia(&a, &airframe, &models);
    }
    let options = PredictOptions::default().with(|o| {
        o.models = models;
        o.horizons_s = a.horizons.clone();
        o.every_s = a.every;
        o.dt_s = a.dt;
        o.min_height_m = a.min_height;
        o.command_delay_s = a.command_delay;
    });
    // Every log's name once: two logs of one name would write the same files.
    let names = a.logs.iter().map(|p| stem(p)).collect::<Result<Vec<_>>>()?;
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            bail!("two logs are named '{n}': their outputs would overwrite each other");
        }
    }
    let bar = if a.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(a.logs.len() as u64).with_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} logs, {elapsed} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        )
    };
    let longest = options.horizons_s.iter().cloned().fold(0.0, f64::max);
    for (path, name) in a.logs.iter().zip(&names) {
        bar.set_message(name.clone());
        let log = read_log(path, a.filter)?;
        let mut prediction = predict(&log, &airframe, &options)
            .with_context(|| format!("{}: predicting", path.display()))?;
        if a.filter {
            prediction.filled.insert(
                0,
                "the whole log: the IDSIA benchmark's preprocessing (--filter: zero-phase 4th-order Butterworth low-passes, position 10 Hz, attitude 12 Hz, velocity and rates 18 Hz, commands 20 Hz; the commands delayed 3 rows)".into(),
            );
        }
        if let Some(w) = prediction.thrust_check.as_ref().and_then(|c| c.warning()) {
            bar.suspend(|| eprintln!("warning: {name}: {w}"));
        }
        let span = match log.t_s() {
            [] => 0.0,
            t => t[t.len() - 1] - t[0],
        };
        let label = path.display().to_string();
        let info = PredictInfo {
            name,
            log_path: &label,
            rows: log.len(),
            span_s: span,
            airframe: &format!("{} ({source})", airframe.name),
            every_s: a.every,
            dt_s: a.dt,
            min_height_m: a.min_height,
        };
        let title = format!("{name}: measured, and each model's prediction {longest} s ahead");
        let figure = PredictFigure {
            title: &title,
            log: &log,
            prediction: &prediction,
            horizon_s: longest,
        };
        let mut set = OutputSet::new(&a.out)?;
        set.stage_bytes(
            &format!("{name}.predict.md"),
            prediction.markdown(&info).as_bytes(),
        )?;
        set.stage_bytes(&format!("{name}.predict.csv"), prediction.csv().as_bytes())?;
        set.stage_bytes(
            &format!("{name}.predict.svg"),
            predict_svg(&figure)?.as_bytes(),
        )?;
        set.stage_bytes(&format!("{name}.predict.png"), &predict_png(&figure)?)?;
        if a.replay {
            let tracks = predict_tracks(&log, &airframe, &options, 1.0 / REPLAY_FPS)
                .with_context(|| format!("{}: the replay's tracks", path.display()))?;
            let description = format!(
                "measured (green) and each model restarted from it every {} s, flying the logged commands",
                a.every
            );
            set.stage_bytes(
                &format!("{name}.predict.html"),
                predict_replay_html(name, &description, &airframe, &tracks).as_bytes(),
            )?;
        }
        let written = set.commit()?;
        bar.suspend(|| {
            println!(
                "{name}: {} start points; wrote {}",
                prediction.starts,
                written
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        });
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(())
}
