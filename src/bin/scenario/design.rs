//! `scenario design lqr`: an LQR designed on the linear model, analysed on the loop that will
//! fly, printed and written as CSV and JSON for MATLAB and Python users.

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use nalgebra::{Complex, DMatrix};
use quadsim::airframe::AirframeSource;
use quadsim::control::Perturbations;
use quadsim::control::{analyse, eigenvalues, DesignReport, LqrDesign, LqrOptions, INPUT_NAMES};
use quadsim::report::{format_number, OutputSet};
use quadsim::scenario::{ControllerChoice, LqrSpec, Overrides, Scenario, StateValues};
use quadsim::sweep::{verify_lqr, Execution};
use std::path::{Path, PathBuf};

/// What can be designed.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum DesignKind {
    /// Discrete LQR at hover: zero-order hold, DARE, K.
    Lqr,
}

/// Design a controller on the linear model, analyse the loop it closes on the airframe's full
/// linear plant (motor lag, zero-order hold, computation delay), and write A, B, A_d, B_d, K,
/// the eigenvalues and the margins as CSV and JSON.
#[derive(Debug, Args)]
pub struct DesignArgs {
    /// What to design.
    kind: DesignKind,

    /// Airframe: a URDF file or a built-in airframe's name such as crazyflie (default: the
    /// built-in reference airframe, quadrotor).
    #[arg(long, value_name = "PATH")]
    airframe: Option<PathBuf>,

    /// Take the airframe, period and [controller.lqr] options from this scenario file (or
    /// built-in name).
    #[arg(long, value_name = "SCENARIO", conflicts_with_all = ["airframe", "q", "r", "period", "model", "integral", "delay", "telemetry"])]
    scenario: Option<String>,

    /// Diagonal entries of Q by state name, comma-separated: `x=100,roll=25` (names: x y z
    /// roll pitch yaw u v w p q r; unset entries take the defaults, Bryson's rule with
    /// 0.1 m, 0.2 rad, 0.5 rad yaw, 0.5 m/s, 2 rad/s).
    #[arg(long, value_name = "NAME=VALUE,...", value_delimiter = ',')]
    q: Vec<String>,

    /// The diagonal of R, one value for every rotor (default 100: 0.1 of throttle).
    #[arg(long, value_name = "VALUE")]
    r: Option<f64>,

    /// Controller period in seconds (default 0.004: 250 Hz).
    #[arg(long, value_name = "SECONDS")]
    period: Option<f64>,

    /// The model designed on: 16 (body states and rotor speeds: the default when every
    /// rotor lags) or 12 (body states only: the motor lag left out, for comparison).
    #[arg(long, value_name = "STATES", value_parser = ["12", "16"])]
    model: Option<String>,

    /// Integral action on these axes, comma-separated (x, y, z, yaw), each with the default
    /// weight (0.1 m·s of integrated error: 100).
    #[arg(long, value_name = "AXIS,...", value_delimiter = ',')]
    integral: Vec<String>,

    /// The controller reads the rotor speeds from ESC telemetry instead of estimating them
    /// (16-state designs).
    #[arg(long)]
    telemetry: bool,

    /// Design for a one-period computation delay (the throttles computed at t_k reach the
    /// motors at t_k + T).
    #[arg(long)]
    delay: bool,

    /// Robustness verdict: fly the design as it is, on `full`, in N seeded runs of its
    /// scenario (or of a 10 s hover at 2 m) with mass ±10%, the inertia tensor ±20%, the motor time
    /// constant ±30%, a 0-2 m/s wind from any direction and roll and pitch impulses of up to
    /// 0.01 for 50 ms; report the failure rate with its Wilson interval and the parameter most
    /// correlated with failure, and write lqr_verify.summary.md.
    #[arg(long, value_name = "N")]
    verify: Option<u64>,

    /// The verification's seed: its draws depend on (seed, run) alone.
    #[arg(long, value_name = "S", default_value_t = 1, requires = "verify")]
    seed: u64,

    /// Worker threads for the verification (default: every core).
    #[arg(long, value_name = "N", requires = "verify")]
    threads: Option<usize>,

    /// Output folder, created if missing.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
}

/// The scenario a verification flies when the design names none: hover at 2 m for 10 s.
const VERIFY_SCENARIO: &str = r#"
description = "LQR robustness check: hold 2 m for 10 s"
duration_s = 10.0
dt_s = 0.001
sample_s = 0.01
initial_position_m = [0.0, 0.0, 2.0]
models = ["full"]

[controller]
kind = "lqr"
"#;

/// The scenario of the verification: the design's own, or [`VERIFY_SCENARIO`] for its
/// airframe and period.
fn verify_base(args: &DesignArgs, source: &AirframeSource, period_s: f64) -> Result<Scenario> {
    if let Some(word) = &args.scenario {
        return Ok(Scenario::resolve(
            word,
            Path::new(""),
            &Overrides::default(),
        )?);
    }
    let mut sc = Scenario::parse(
        &format!("{VERIFY_SCENARIO}period_s = {period_s:?}\n"),
        "lqr_verify.toml",
    )?;
    sc.name = "lqr".into();
    sc.airframe = source.clone();
    Ok(sc)
}

/// The options, airframe and period the arguments name.
fn inputs(args: &DesignArgs) -> Result<(AirframeSource, LqrOptions, f64)> {
    if let Some(word) = &args.scenario {
        let sc = Scenario::resolve(word, Path::new(""), &Overrides::default())?;
        let Some(plan) = &sc.controller else {
            bail!("{word}: has no [controller]; give one with kind = \"lqr\"");
        };
        let ControllerChoice::Lqr(options) = &plan.choice else {
            bail!("{word}: its controller is not kind = \"lqr\"");
        };
        return Ok((sc.airframe.clone(), *options, plan.period_s));
    }
    // The command line's options are a `[controller.lqr]` table, read by the same parser.
    let mut spec = LqrSpec {
        r: args.r,
        model: args
            .model
            .as_deref()
            .map(|m| if m == "12" { 12 } else { 16 }),
        computation_delay: args.delay,
        rotor_speeds: args.telemetry.then(|| "telemetry".to_string()),
        ..LqrSpec::default()
    };
    if !args.q.is_empty() {
        let mut q = StateValues::default();
        for item in &args.q {
            let (name, value) = item
                .split_once('=')
                .with_context(|| format!("--q: '{item}' is not NAME=VALUE"))?;
            let v: f64 = value
                .trim()
                .parse()
                .with_context(|| format!("--q: {} = '{value}' is not a number", name.trim()))?;
            q.set(name.trim(), v)
                .map_err(|e| anyhow::anyhow!("--q: {e}"))?;
        }
        spec.q = Some(q);
    }
    if !args.integral.is_empty() {
        spec.integral = Some(args.integral.iter().map(|a| a.trim().to_string()).collect());
    }
    let options = spec.options().map_err(|(key, problem)| {
        let flag = key
            .trim_start_matches("controller.lqr.")
            .replace("computation_delay", "delay");
        anyhow::anyhow!("--{flag}: {problem}")
    })?;
    let airframe = args
        .airframe
        .as_deref()
        .map(AirframeSource::named)
        .unwrap_or_else(AirframeSource::reference);
    let period = args.period.unwrap_or(0.004);
    Ok((airframe, options, period))
}

/// Rows of a matrix.
fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// A matrix as CSV: a header of column names, then one line per row.
fn csv<S: AsRef<str>>(m: &DMatrix<f64>, columns: &[S]) -> String {
    let names: Vec<&str> = columns.iter().map(|c| c.as_ref()).collect();
    let mut s = names.join(",");
    s.push('\n');
    for row in rows(m) {
        let cells: Vec<String> = row.iter().map(|v| format_number(*v)).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

/// A design's closed-loop eigenvalues, printed as `|z|` and `s = ln z / T`.
fn print_eigenvalues(title: &str, eig: &[Complex<f64>], period_s: f64) {
    println!("{title}");
    let mut sorted: Vec<Complex<f64>> = eig.to_vec();
    sorted.sort_by(|a, b| b.norm().total_cmp(&a.norm()).then(b.im.total_cmp(&a.im)));
    for z in sorted {
        let s = z.ln() / period_s;
        println!("  |z| = {:.6}  s = {:9.4} {:+9.4}i", z.norm(), s.re, s.im);
    }
}

pub fn run(args: DesignArgs) -> Result<()> {
    let DesignKind::Lqr = args.kind;
    let (source, options, period_s) = inputs(&args)?;
    let airframe = source.load()?;
    let design = LqrDesign::new(&airframe, &options, period_s)
        .with_context(|| format!("LQR design for {source}"))?;
    let residual = design.residual();
    let discrete = eigenvalues(&design.closed_loop()).context("eigenvalues of A_d - B_d K")?;
    let analysis = analyse(&design, &airframe);
    let names = design.state_names();
    let n = names.len();
    println!(
        "LQR for {} ({source}) at hover, period {} s (zero-order hold), designed on the {}-state model{}{}",
        airframe.name,
        format_number(period_s),
        design.layout.plant(),
        if design.layout.integrators() > 0 {
            format!(" with {} integrator(s)", design.layout.integrators())
        } else {
            String::new()
        },
        if design.layout.delay {
            " and the one-period computation delay"
        } else {
            ""
        }
    );
    println!(
        "state order ({n}): {}; inputs: {}",
        names.join(" "),
        INPUT_NAMES.join(" ")
    );
    println!("K (4 × {n}, u = δ0 - K (z - z_ref)):");
    for row in rows(&design.k) {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:10.4}")).collect();
        println!("  {}", cells.join(" "));
    }
    print_eigenvalues(
        "design model's closed-loop eigenvalues (discrete |z|, continuous s = ln z / T in 1/s):",
        &discrete,
        period_s,
    );
    println!("DARE residual ‖AᵀPA - P - AᵀPB(R + BᵀPB)⁻¹BᵀPA + Q‖ / ‖P‖ = {residual:.3e}");
    print_eigenvalues(
        &format!(
            "the loop that will fly ({}-state plant, {} controller state(s)): eigenvalues, spectral radius {:.6} ({}):",
            analysis.plant_states,
            analysis.controller_states,
            analysis.spectral_radius,
            if analysis.stable() { "stable" } else { "UNSTABLE" }
        ),
        &analysis.eigenvalues,
        period_s,
    );
    if let Some(m) = &analysis.margins {
        println!("margins at the plant input, one throttle channel broken at a time:");
        println!("  rotor  gain margin (dB)   phase margin  crossover   delay margin  disk margin α (gain range, phase)");
        for (j, c) in m.iter().enumerate() {
            let (lo, hi) = c.disk_gain_range();
            println!(
                "  {}      {:+6.2} / {:+6.2}    {:>7}      {:>9}   {:>9}     {:.3} ({:.2}..{:.2}, ±{:.1}°)",
                j + 1,
                c.gain_down_db(),
                c.gain_up_db(),
                c.phase_deg.map_or("-".into(), |p| format!("{p:.1}°")),
                c.crossover_radps.map_or("-".into(), |w| format!("{w:.1} rad/s")),
                c.delay_s.map_or("-".into(), |d| format!("{:.1} ms", d * 1e3)),
                c.disk_alpha,
                lo,
                hi,
                c.disk_phase_deg()
            );
        }
    }
    for w in &analysis.warnings {
        eprintln!("warning: {w}");
    }
    let verdict = match args.verify {
        Some(n) => {
            let base = verify_base(&args, &source, period_s)?;
            let exec = Execution {
                threads: args.threads,
                cancel: Some(&crate::cli::INTERRUPTED),
                ..Execution::default()
            };
            let v = verify_lqr(
                &base,
                &airframe,
                &design,
                &Perturbations::default(),
                n,
                args.seed,
                &exec,
            )?;
            for line in v.verdict.lines() {
                println!("{line}");
            }
            Some(v)
        }
        None => None,
    };
    let report = DesignReport::new(&source.to_string(), &design, &analysis);
    let verify = match &verdict {
        Some(v) => serde_json::to_value(&v.verdict).context("JSON")?,
        None => serde_json::Value::Null,
    };
    let mut json = serde_json::to_value(&report).context("JSON")?;
    if let Some(object) = json.as_object_mut() {
        object.insert("verify".into(), verify);
    }
    let plant_names: Vec<String> = names[..design.layout.plant()].to_vec();
    let mut set = OutputSet::new(&args.out)?;
    set.stage_bytes("lqr_A.csv", csv(&design.a, &plant_names).as_bytes())?;
    set.stage_bytes("lqr_B.csv", csv(&design.b, &INPUT_NAMES).as_bytes())?;
    set.stage_bytes("lqr_A_d.csv", csv(&design.a_d, &names).as_bytes())?;
    set.stage_bytes("lqr_B_d.csv", csv(&design.b_d, &INPUT_NAMES).as_bytes())?;
    set.stage_bytes("lqr_K.csv", csv(&design.k, &names).as_bytes())?;
    let text = serde_json::to_string_pretty(&json).context("JSON")?;
    set.stage_bytes("lqr_design.json", text.as_bytes())?;
    if let Some(v) = &verdict {
        set.stage_bytes("lqr_verify.summary.md", v.summary.as_bytes())?;
    }
    for p in set.commit()? {
        println!("  wrote {}", p.display());
    }
    Ok(())
}
