//! `scenario design lqr`: an LQR designed on the linear model, printed and written as CSV and
//! JSON for MATLAB and Python users.

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use quadsim::airframe::AirframeSource;
use quadsim::control::{eigenvalues, LqrDesign, LqrWeights};
use quadsim::report::{format_number, OutputSet};
use quadsim::scenario::{ControllerChoice, Overrides, Scenario, STATE_NAMES};
use std::path::PathBuf;

/// What can be designed.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum DesignKind {
    /// Discrete LQR at hover: zero-order hold, DARE, K.
    Lqr,
}

/// Design a controller on the linear model and write A, B, A_d, B_d and K as CSV and JSON.
#[derive(Debug, Args)]
pub struct DesignArgs {
    /// What to design.
    kind: DesignKind,

    /// Airframe: a URDF file or a built-in airframe's name such as cf2x (default: the
    /// built-in reference airframe, quadrotor).
    #[arg(long, value_name = "PATH")]
    airframe: Option<PathBuf>,

    /// Take the airframe, period and [controller.lqr] weights from this scenario file (or
    /// built-in name).
    #[arg(long, value_name = "SCENARIO", conflicts_with_all = ["airframe", "q", "r", "period"])]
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

    /// Output folder, created if missing.
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
}

/// The weights, airframe and period the arguments name.
fn inputs(args: &DesignArgs) -> Result<(AirframeSource, LqrWeights, f64)> {
    if let Some(word) = &args.scenario {
        let sc = match Scenario::builtin(word, &Overrides::default()) {
            Some(s) => s?,
            None => Scenario::load(word)?,
        };
        let Some(plan) = &sc.controller else {
            bail!("{word}: has no [controller]; give one with kind = \"lqr\"");
        };
        let ControllerChoice::Lqr(weights) = &plan.choice else {
            bail!("{word}: its controller is not kind = \"lqr\"");
        };
        return Ok((sc.airframe.clone(), *weights, plan.period_s));
    }
    let mut weights = LqrWeights::default();
    for item in &args.q {
        let (name, value) = item
            .split_once('=')
            .with_context(|| format!("--q: '{item}' is not NAME=VALUE"))?;
        let i = STATE_NAMES
            .iter()
            .position(|n| *n == name.trim())
            .with_context(|| {
                format!(
                    "--q: unknown state '{}'; states: {}",
                    name.trim(),
                    STATE_NAMES.join(", ")
                )
            })?;
        let v: f64 = value
            .trim()
            .parse()
            .with_context(|| format!("--q: {name} = '{value}' is not a number"))?;
        if !(v.is_finite() && v >= 0.0) {
            bail!("--q: {name} must be a finite number >= 0 (Q positive semidefinite), got {v}");
        }
        weights.q_diag[i] = v;
    }
    if let Some(r) = args.r {
        if !(r.is_finite() && r > 0.0) {
            bail!("--r must be a finite number > 0 (R positive definite), got {r}");
        }
        weights.r_diag = [r; 4];
    }
    let airframe = args
        .airframe
        .as_deref()
        .map(AirframeSource::named)
        .unwrap_or_else(AirframeSource::reference);
    let period = args.period.unwrap_or(0.004);
    Ok((airframe, weights, period))
}

/// Rows of a matrix.
fn rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Vec<Vec<f64>> {
    (0..R)
        .map(|i| (0..C).map(|j| m[(i, j)]).collect())
        .collect()
}

/// A matrix as CSV: a header of column names, then one line per row.
fn csv<const R: usize, const C: usize>(
    m: &nalgebra::SMatrix<f64, R, C>,
    columns: &[&str],
) -> String {
    let mut s = columns.join(",");
    s.push('\n');
    for row in rows(m) {
        let cells: Vec<String> = row.iter().map(|v| format_number(*v)).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

const INPUTS: [&str; 4] = ["delta1", "delta2", "delta3", "delta4"];

pub fn run(args: DesignArgs) -> Result<()> {
    let DesignKind::Lqr = args.kind;
    let (source, weights, period_s) = inputs(&args)?;
    let airframe = source.load()?;
    let design = LqrDesign::new(&airframe, &weights, period_s)
        .with_context(|| format!("LQR design for {source}"))?;
    let residual = design.residual();
    let discrete = eigenvalues(&design.closed_loop()).context("eigenvalues of A_d - B_d K")?;
    // Continuous-time equivalents s = ln(z) / T.
    let continuous: Vec<(f64, f64)> = discrete
        .iter()
        .map(|z| {
            let l = z.ln() / period_s;
            (l.re, l.im)
        })
        .collect();
    println!(
        "LQR for {} ({source}) at hover, period {} s (zero-order hold)",
        airframe.name,
        format_number(period_s)
    );
    println!(
        "state order: {}; inputs: {}",
        STATE_NAMES.join(" "),
        INPUTS.join(" ")
    );
    println!("K (4 × 12, u = δ0 - K (x - x_ref)):");
    for row in rows(&design.k) {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:10.4}")).collect();
        println!("  {}", cells.join(" "));
    }
    println!("closed-loop eigenvalues (discrete |z|, continuous s = ln z / T in 1/s):");
    for (z, (re, im)) in discrete.iter().zip(&continuous) {
        println!("  |z| = {:.6}  s = {re:9.4} {:+9.4}i", z.norm(), im);
    }
    println!("DARE residual ‖AᵀPA - P - AᵀPB(R + BᵀPB)⁻¹BᵀPA + Q‖ / ‖P‖ = {residual:.3e}");
    let json = serde_json::json!({
        "airframe": source.to_string(),
        "period_s": period_s,
        "state_order": STATE_NAMES,
        "input_order": INPUTS,
        "controller": "u = delta0 - K (x - x_ref), each rotor saturated to [0, 1], yaw error wrapped",
        "delta0": design.trim,
        "Q": rows(&design.q),
        "R": rows(&design.r),
        "A": rows(&design.a),
        "B": rows(&design.b),
        "A_d": rows(&design.a_d),
        "B_d": rows(&design.b_d),
        "P": rows(&design.p),
        "K": rows(&design.k),
        "dare_residual": residual,
        "eigenvalues_discrete": discrete.iter().map(|z| [z.re, z.im]).collect::<Vec<_>>(),
        "eigenvalues_continuous_per_s": continuous.iter().map(|(re, im)| [*re, *im]).collect::<Vec<_>>(),
    });
    let mut set = OutputSet::new(&args.out)?;
    set.stage_bytes("lqr_A.csv", csv(&design.a, &STATE_NAMES).as_bytes())?;
    set.stage_bytes("lqr_B.csv", csv(&design.b, &INPUTS).as_bytes())?;
    set.stage_bytes("lqr_A_d.csv", csv(&design.a_d, &STATE_NAMES).as_bytes())?;
    set.stage_bytes("lqr_B_d.csv", csv(&design.b_d, &INPUTS).as_bytes())?;
    set.stage_bytes("lqr_K.csv", csv(&design.k, &STATE_NAMES).as_bytes())?;
    let text = serde_json::to_string_pretty(&json).context("JSON")?;
    set.stage_bytes("lqr_design.json", text.as_bytes())?;
    for p in set.commit()? {
        println!("  wrote {}", p.display());
    }
    Ok(())
}
