//! Shared helpers: the reference airframe, the paper's experiments, and trajectory differences.
#![allow(dead_code)]

use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::frames::State;
use quadsim::input::{Channel, InputSchedule, Pulse};
use quadsim::models::{build, ModelKind, ModelOptions};
use quadsim::sim::{run, RunOptions, Trajectory};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A file in `models/`.
pub fn model_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("models")
        .join(name)
}

/// The reference airframe of the model notes.
pub fn reference() -> Airframe {
    Airframe::from_urdf(model_path("quadrotor.urdf")).expect("models/quadrotor.urdf loads")
}

/// gym-pybullet-drones' cf2x, built in (what `quadsim.gym.HoverEnv` flies).
pub fn cf2x() -> Airframe {
    Airframe::builtin("cf2x").expect("the built-in cf2x loads")
}

/// Start of every paper experiment: at rest, level, 10 m up.
pub fn paper_start() -> State {
    State::at_rest(Vector3::new(0.0, 0.0, 10.0))
}

/// The paper's experiments (model notes): impulse at 5 s for 0.1 s; 0.02 on roll, pitch and
/// yaw, 0.04 on heave.
pub fn experiments() -> Vec<(&'static str, Vec<Pulse>)> {
    let p = |channel, amplitude| Pulse {
        channel,
        start_s: 5.0,
        duration_s: 0.1,
        amplitude,
    };
    vec![
        ("roll", vec![p(Channel::Roll, 0.02)]),
        ("pitch", vec![p(Channel::Pitch, 0.02)]),
        ("yaw", vec![p(Channel::Yaw, 0.02)]),
        ("elevation", vec![p(Channel::Heave, 0.04)]),
        (
            "attitude",
            vec![
                p(Channel::Roll, 0.02),
                p(Channel::Pitch, 0.02),
                p(Channel::Yaw, 0.02),
            ],
        ),
    ]
}

/// Runs one model of `airframe` through `pulses`.
pub fn fly(
    airframe: &Airframe,
    kind: ModelKind,
    pulses: &[Pulse],
    options: &RunOptions,
) -> Trajectory {
    let schedule = InputSchedule::new(airframe, pulses, options.dt_s).expect("valid pulses");
    let mut model = build(kind, airframe, &paper_start(), &ModelOptions::default());
    run(model.as_mut(), &schedule, options).expect("run completes")
}

/// Paper run: 20 s, sampled every 10 ms, at step `dt_s`.
pub fn paper_options(dt_s: f64) -> RunOptions {
    RunOptions::default().with(|o| {
        o.dt_s = dt_s;
        o.duration_s = 20.0;
        o.sample_s = 0.01;
    })
}

/// Largest |a - b| over the common samples, per quantity: roll, pitch, yaw (rad), elevation (m).
pub fn max_diff(a: &Trajectory, b: &Trajectory) -> Diff {
    assert_eq!(
        a.samples.len(),
        b.samples.len(),
        "trajectories sampled alike"
    );
    let mut d = Diff::default();
    for (x, y) in a.samples.iter().zip(&b.samples) {
        assert!((x.t_s - y.t_s).abs() < 1e-9);
        let (s, r) = (&x.state, &y.state);
        d.roll = d
            .roll
            .max((s.attitude.roll_rad - r.attitude.roll_rad).abs());
        d.pitch = d
            .pitch
            .max((s.attitude.pitch_rad - r.attitude.pitch_rad).abs());
        d.yaw = d.yaw.max((s.attitude.yaw_rad - r.attitude.yaw_rad).abs());
        d.elevation = d
            .elevation
            .max((s.position_earth_m.z - r.position_earth_m.z).abs());
        d.rates = d
            .rates
            .max((s.rates_body_radps - r.rates_body_radps).amax());
    }
    d
}

/// Largest differences between two trajectories.
#[derive(Debug, Default, Clone, Copy)]
pub struct Diff {
    pub roll: f64,
    pub pitch: f64,
    pub yaw: f64,
    pub elevation: f64,
    pub rates: f64,
}

impl Diff {
    pub fn attitude(&self) -> f64 {
        self.roll.max(self.pitch).max(self.yaw)
    }
}

/// Largest |value| of a quantity over a trajectory.
pub fn peak(t: &Trajectory, f: impl Fn(&State) -> f64) -> f64 {
    t.samples
        .iter()
        .map(|s| f(&s.state).abs())
        .fold(0.0, f64::max)
}

/// The `scenario` binary with these arguments.
pub fn scenario_cmd(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_scenario"))
        .args(args)
        .output()
        .expect("the scenario binary runs")
}

/// The `flightlog` binary with these arguments.
pub fn flightlog_cmd(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flightlog"))
        .args(args)
        .output()
        .expect("the flightlog binary runs")
}

/// The vendored CrazyPAD flights (`data/crazypad`).
pub fn crazypad() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/crazypad")
}

pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A fresh, empty folder under the target directory.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

pub fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// Header and rows of a CSV file.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<csv::StringRecord>) {
    let mut rd = csv::Reader::from_path(path).expect("csv opens");
    let header = rd
        .headers()
        .expect("header")
        .iter()
        .map(String::from)
        .collect();
    let rows = rd.records().map(|r| r.expect("row")).collect();
    (header, rows)
}

/// Index of column `name` in a CSV header.
pub fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}

/// Writes scenario `body` to `scratch(dir)/NAME.toml`, runs it into `scratch(dir)/out`, checks
/// that it succeeded, and returns the output folder.
pub fn run_scenario_into(dir: &str, name: &str, body: &str) -> PathBuf {
    let dir = scratch(dir);
    std::fs::create_dir_all(&dir).expect("mkdir");
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, body).expect("write the scenario");
    let out = dir.join("out");
    let o = scenario_cmd(&[
        file.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{name}: {}", text(&o.stderr));
    out
}

/// As [`run_scenario_into`], returning the CSV's header and rows.
pub fn run_scenario_text(
    dir: &str,
    name: &str,
    body: &str,
) -> (Vec<String>, Vec<csv::StringRecord>) {
    read_csv(&run_scenario_into(dir, name, body).join(format!("{name}.csv")))
}

/// For each `(toml, needle)`: a scenario of 0.1 s with `toml` appended is refused, the error
/// contains `needle`, and nothing is written.
pub fn assert_refused(dir: &str, cases: &[(&str, &str)]) {
    let dir = scratch(dir);
    std::fs::create_dir_all(&dir).expect("mkdir");
    for (i, (toml, needle)) in cases.iter().enumerate() {
        let file = dir.join(format!("case{i}.toml"));
        std::fs::write(&file, format!("duration_s = 0.1\n{toml}")).expect("write");
        let out_dir = dir.join("out");
        let o = scenario_cmd(&[
            file.to_str().expect("utf-8"),
            "--out",
            out_dir.to_str().expect("utf-8"),
        ]);
        let err = text(&o.stderr);
        assert!(!o.status.success() && err.contains(needle), "{toml}: {err}");
        assert!(files_in(&out_dir).is_empty(), "nothing written for {toml}");
    }
}

/// One RMSE of a prediction: `model`'s error in `state` after `horizon` s.
pub fn rmse(p: &quadsim::flightlog::Prediction, model: &str, horizon: f64, state: &str) -> f64 {
    p.rows
        .iter()
        .find(|r| r.model.to_string() == model && r.horizon_s == horizon && r.state.name() == state)
        .map(|r| r.rmse)
        .unwrap_or_else(|| panic!("{model} {horizon} {state}"))
}

/// The least-squares slope of `y` on `x` and their correlation.
pub fn fit_line(x: &[f64], y: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    (sxy / sxx, sxy / (sxx * syy).sqrt())
}

/// Central differences of `x` over `t`, with the values at the same rows, where both are
/// finite: (rate, value).
pub fn central_rates(t: &[f64], x: &[f64], v: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let (mut d, mut at) = (Vec::new(), Vec::new());
    for k in 1..t.len() - 1 {
        let r = (x[k + 1] - x[k - 1]) / (t[k + 1] - t[k - 1]);
        if r.is_finite() && v[k].is_finite() {
            d.push(r);
            at.push(v[k]);
        }
    }
    (d, at)
}

/// A flight log of times `t_s` and one column per name, the values in `names`' order.
pub fn log_of(t_s: Vec<f64>, names: &[&str], cols: Vec<Vec<f64>>) -> quadsim::flightlog::FlightLog {
    let columns = names
        .iter()
        .zip(cols)
        .map(|(n, values)| quadsim::flightlog::Column {
            name: n.to_string(),
            values,
        })
        .collect();
    quadsim::flightlog::FlightLog::new(t_s, columns).expect("a log")
}

/// The rotors' in-plane drag at `speed_mps` at the hover speeds, `Σ k_d ω_hover v`, N
/// (RotorPy's linear rotor drag), of the built-in airframe `name`.
pub fn hover_rotor_drag_n(name: &str, speed_mps: f64) -> f64 {
    let af = Airframe::builtin(name).expect("built in");
    let hover = af.steady_speeds_radps(&af.hover_trim()).expect("speeds");
    af.rotors
        .iter()
        .zip(hover)
        .map(|(r, w)| r.rotor_drag_coeff_kg_per_rad * w * speed_mps)
        .sum()
}

/// `sc` flown by the cascaded PID (`"pid"`) or the LQR (anything else) at 250 Hz instead of
/// its own controller, on the same reference.
pub fn under_pid_or_lqr(
    sc: &quadsim::scenario::Scenario,
    which: &str,
) -> quadsim::scenario::Scenario {
    use quadsim::control::{LqrOptions, PidGains};
    use quadsim::scenario::ControllerChoice;
    let mut alt = sc.clone();
    let plan = alt.controller.as_mut().expect("a controller");
    plan.period_s = 0.004;
    plan.choice = match which {
        "pid" => ControllerChoice::Pid(PidGains {
            period_s: 0.004,
            ..PidGains::default()
        }),
        _ => ControllerChoice::Lqr(LqrOptions::default()),
    };
    alt
}
