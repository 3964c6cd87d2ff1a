//! `flightlog fit`: the airframe fitted to logs, and held-out logs predicted with it.

use crate::args::{FitArgs, Protocol};
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use quadsim::airframe::{Airframe, AirframeSource};
use quadsim::flightlog::{
    fit, held_out, idsia_scores, FitError, FitOptions, FitParameter, FlightLog, IdsiaScores,
    PredictOptions,
};
use quadsim::models::ModelKind;
use quadsim::report::{
    held_out_csv, idsia_markdown, idsia_protocol_text, FitInfo, OutputSet, IDSIA_PUBLISHED_SOURCE,
};
use std::io::IsTerminal;
use std::path::PathBuf;

/// A fit's error, a log's naming its file.
fn fit_error(paths: &[PathBuf], e: FitError) -> anyhow::Error {
    match e {
        FitError::Log { index, error } => match paths.get(index) {
            Some(p) => anyhow::anyhow!("{}: {error}", p.display()),
            None => anyhow::anyhow!("log {index}: {error}"),
        },
        other => anyhow::anyhow!(other),
    }
}

pub(crate) fn run_fit(a: FitArgs) -> Result<()> {
    let source = AirframeSource::named(&a.airframe);
    let nominal = source.load()?;
    let parameters = match &a.fit {
        Some(names) => names
            .iter()
            .map(|p| p.parse::<FitParameter>().map_err(anyhow::Error::msg))
            .collect::<Result<Vec<_>>>()
            .context("--fit")?,
        None => FitParameter::defaults_for(&nominal),
    };
    let model: ModelKind = a.model.parse().context("--model")?;
    let options = FitOptions::default().with(|o| {
        o.parameters = parameters;
        o.model = model;
        o.horizons_s = a.horizons.clone();
        o.every_s = a.every;
        o.dt_s = a.dt;
        o.min_height_m = a.min_height;
        o.max_evaluations = a.max_evaluations;
    });
    let test_models = a
        .test_models
        .iter()
        .map(|m| m.parse::<ModelKind>())
        .collect::<Result<Vec<_>, _>>()
        .context("--test-models")?;
    let test_options = PredictOptions::default().with(|o| {
        o.models = test_models;
        o.horizons_s = a.test_horizons.clone();
        o.every_s = 0.1;
        o.dt_s = a.dt;
        o.min_height_m = a.min_height;
        o.command_delay_s = 0.0;
    });
    let read = |paths: &[PathBuf]| -> Result<Vec<FlightLog>> {
        paths.iter().map(|p| Ok(FlightLog::read(p)?)).collect()
    };
    let (logs, tests) = (read(&a.logs)?, read(&a.test)?);
    let label = |paths: &[PathBuf]| -> Vec<String> {
        paths.iter().map(|p| p.display().to_string()).collect()
    };
    let bar = if a.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        ProgressBar::new_spinner().with_style(
            ProgressStyle::with_template("{spinner} fitting: {pos} evaluations, {elapsed}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        )
    };
    let progress = |n: usize| bar.set_position(n as u64);
    let f = fit(&logs, &nominal, &options, &progress).map_err(|e| fit_error(&a.logs, e))?;
    for d in &f.distrust {
        eprintln!("warning: the fitted airframe is not trustworthy: {d}");
    }
    bar.finish_and_clear();
    let test_rows = if tests.is_empty() {
        Vec::new()
    } else {
        held_out(
            &tests,
            &[
                ("nominal", &nominal, 0.0),
                ("fitted", &f.airframe, f.command_delay_s),
            ],
            &test_options,
        )
        .map_err(|e| fit_error(&a.test, e))?
    };
    let (logs_l, tests_l) = (label(&a.logs), label(&a.test));
    let airframe_label = format!("{} ({source})", nominal.name);
    let info = FitInfo {
        logs: &logs_l,
        test_logs: &tests_l,
        airframe: &airframe_label,
        model: model.name(),
        horizons_s: &a.horizons,
        every_s: a.every,
        dt_s: a.dt,
    };
    let estimates: Vec<String> = f
        .estimates
        .iter()
        .map(|e| format!("{} = {} ± {} {}", e.name, e.value, e.std_error, e.unit))
        .collect();
    let comment = format!(
        "{} fitted by quadsim's flightlog fit ({}) to {}. Estimates (± one standard error): {}. The report: fit.md beside this file.{}",
        airframe_label,
        env!("CARGO_PKG_VERSION"),
        logs_l.join(", "),
        estimates.join("; "),
        if f.trustworthy() {
            String::new()
        } else {
            format!(
                " NOT A TRUSTWORTHY AIRFRAME: {}.",
                f.distrust.join("; ")
            )
        }
    );
    let mut set = OutputSet::new(&a.out)?;
    set.stage_bytes("fitted.urdf", f.airframe.to_urdf(&comment).as_bytes())?;
    set.stage_bytes("fit.md", f.markdown(&info, &test_rows).as_bytes())?;
    set.stage_bytes("fit.csv", f.csv().as_bytes())?;
    if !test_rows.is_empty() {
        set.stage_bytes("test.csv", held_out_csv(&test_rows).as_bytes())?;
    }
    if a.test_protocol == Protocol::Idsia && !tests.is_empty() {
        let score = |af: &Airframe, delay: f64| {
            idsia_scores(&tests, af, &test_options.models, a.dt, a.min_height, delay)
                .context("--test-protocol idsia")
        };
        let (s_nominal, s_fitted) = (
            score(&nominal, 0.0)?,
            score(&f.airframe, f.command_delay_s)?,
        );
        let body = |label: &str, s: &IdsiaScores| -> String {
            s.csv()
                .lines()
                .skip(1)
                .map(|l| format!("{label},{l}\n"))
                .collect()
        };
        let header = s_nominal
            .csv()
            .lines()
            .next()
            .unwrap_or_default()
            .to_string();
        let csv = format!(
            "airframe,{header}\n{}{}",
            body("nominal", &s_nominal),
            body("fitted", &s_fitted)
        );
        set.stage_bytes("test.idsia.csv", csv.as_bytes())?;
        let md = format!(
            "# Held-out logs by the IDSIA benchmark's protocol\n\nLogs: {}. {} The nominal airframe is {airframe_label}; the fitted one is fit.md's (its command delay {:.4} s). {IDSIA_PUBLISHED_SOURCE}\n{}",
            tests_l.join(", "),
            idsia_protocol_text(s_nominal.step_s),
            f.command_delay_s,
            idsia_markdown(&[("nominal", &s_nominal), ("fitted", &s_fitted)])
        );
        set.stage_bytes("test.idsia.md", md.as_bytes())?;
    }
    let written = set.commit()?;
    for e in &f.estimates {
        let unit = if e.unit == "1" { "" } else { e.unit };
        println!(
            "{}: {} ± {} {unit} (nominal {}){}",
            e.name,
            e.value,
            e.std_error,
            e.nominal,
            if e.at_bound { ", at a bound" } else { "" }
        );
    }
    for n in &f.notes {
        println!("note: {n}");
    }
    println!(
        "{} start points, {} evaluations; wrote {}",
        f.starts,
        f.evaluations,
        written
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(())
}
