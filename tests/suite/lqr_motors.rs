//! Control designs that hold on the real vehicle (issue 20): on the Crazyflie, whose rotors
//! lag with τ = 0.072 s, the 12-state LQR is unstable and says so; the 16-state design with its
//! rotor-speed observer holds, in wind, with integral action; its gain is a Riccati solution
//! checked by an independent iteration; and each gain margin it reports is where a simulation
//! turns unstable.

use crate::common::*;
use nalgebra::{DMatrix, Vector3};
use quadsim::airframe::{Airframe, Throttles};
use quadsim::control::{
    analyse, eigenvalues, Controller, DesignModel, LqrController, LqrDesign, LqrOptions,
    Measurement, Reference, ReferenceSchedule, SpeedSource, DEFAULT_INTEGRAL_WEIGHT,
};
use quadsim::frames::State;
use quadsim::input::InputSchedule;
use quadsim::models::{build, ModelKind, ModelOptions};
use quadsim::scenario::Scenario;
use quadsim::sim::{run_with, Drive, RunError, RunOptions, Trajectory};

pub(crate) const PERIOD_S: f64 = 0.004;

pub(crate) fn crazyflie() -> Airframe {
    Airframe::builtin("crazyflie").expect("the built-in crazyflie loads")
}

pub(crate) fn design(model: DesignModel, integral: bool, delay: bool) -> LqrDesign {
    design_with(model, integral, delay, SpeedSource::Observer)
}

pub(crate) fn design_with(
    model: DesignModel,
    integral: bool,
    delay: bool,
    speeds: SpeedSource,
) -> LqrDesign {
    let options = LqrOptions::default().with(|o| {
        o.model = model;
        o.rotor_speeds = speeds;
        o.integral = if integral {
            [Some(DEFAULT_INTEGRAL_WEIGHT); 4]
        } else {
            [None; 4]
        };
        o.computation_delay = delay;
    });
    LqrDesign::new(&crazyflie(), &options, PERIOD_S).expect("a design")
}

#[test]
fn the_12_state_design_on_the_crazyflie_is_unstable_and_says_why() {
    // The finding: with the 72 ms lag the continuous loop's slowest pair is
    // -0.16 ± 22.9j rad/s, and the 250 Hz hold pushes it across. The analysis must find a pair
    // outside the unit circle near 22.9 rad/s (within 1 rad/s: the hold moves it a little),
    // and the warning must name the lag.
    let d = design(DesignModel::Body12, false, false);
    assert_eq!(d.layout.plant(), 12);
    let a = analyse(&d, &crazyflie());
    assert_eq!(a.plant_states, 16, "the truth has the rotor speeds");
    assert!(a.lag_left_out);
    let worst = a
        .eigenvalues
        .iter()
        .max_by(|x, y| x.norm().total_cmp(&y.norm()))
        .expect("eigenvalues");
    let s = worst.ln() / PERIOD_S;
    println!(
        "12-state design on the 16-state plant: |z| = {}, s = {s}",
        worst.norm()
    );
    assert!(
        a.spectral_radius > 1.0,
        "not unstable: {}",
        a.spectral_radius
    );
    assert!((s.im.abs() - 22.9).abs() < 1.0, "unstable mode at {s}");
    assert!(
        a.margins.is_none(),
        "margins of an unstable loop mean nothing"
    );
    assert!(
        a.warnings.len() == 1
            && a.warnings[0].contains("unstable")
            && a.warnings[0].contains("motor lag"),
        "{:?}",
        a.warnings
    );
    // On the reference airframe, whose rotors do not lag, the same design is the truth.
    let r = LqrDesign::new(&reference(), &LqrOptions::default(), PERIOD_S).expect("design");
    let ra = analyse(&r, &reference());
    assert!(ra.stable() && ra.warnings.is_empty() && !ra.lag_left_out);
}

#[test]
fn the_16_state_loop_has_the_design_poles_and_the_observer_poles() {
    // Separation: the observer runs the motors' own model on the commands, so its error
    // e = ω - ω̂ obeys e⁺ = e^{-T/τ} e whatever the loop does. The loop that flies then has
    // exactly the design model's closed-loop eigenvalues plus four at e^{-T/τ}. Matching each
    // to 1e-9 checks the whole interconnection (plant, observer, integrators, delay states)
    // far above the eigenvalue solver's rounding (~1e-13 here).
    let tau = 0.072;
    for (integral, delay) in [(false, false), (true, false), (true, true)] {
        let d = design(DesignModel::Auto, integral, delay);
        assert_eq!(
            d.layout.plant(),
            16,
            "the default design has the rotor speeds"
        );
        let a = analyse(&d, &crazyflie());
        let mut expected = eigenvalues(&d.closed_loop()).expect("design eigenvalues");
        expected.extend([nalgebra::Complex::new((-PERIOD_S / tau).exp(), 0.0); 4]);
        assert_eq!(a.eigenvalues.len(), expected.len());
        for z in &a.eigenvalues {
            let nearest = expected
                .iter()
                .map(|e| (e - z).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1e-9,
                "integral {integral}, delay {delay}: loop eigenvalue {z} is {nearest:e} from the design's"
            );
        }
        assert!(a.stable() && a.warnings.is_empty(), "{:?}", a.warnings);
        // With ESC telemetry there is no observer: the loop is the design's, eigenvalue for
        // eigenvalue.
        let dt = design_with(DesignModel::Auto, integral, delay, SpeedSource::Telemetry);
        let at = analyse(&dt, &crazyflie());
        let design_only = eigenvalues(&dt.closed_loop()).expect("design eigenvalues");
        assert_eq!(at.eigenvalues.len(), design_only.len());
        assert_eq!(at.controller_states, a.controller_states - 4);
        for z in &at.eigenvalues {
            let nearest = design_only
                .iter()
                .map(|e| (e - z).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1e-9,
                "telemetry: {z} is {nearest:e} from the design's"
            );
        }
        let m = a.margins.expect("margins");
        for (j, c) in m.iter().enumerate() {
            // Conventional margins, and the disk margin within them: it guarantees any gain
            // in its range and any phase within its angle at once, so it can be no larger.
            let (lo, hi) = c.disk_gain_range();
            let pm = c.phase_deg.expect("a crossover");
            println!(
                "integral {integral}, delay {delay}, rotor {}: GM {:.2}/{:.2} dB, PM {pm:.1}°, delay {:.1} ms, disk α {:.3}",
                j + 1,
                c.gain_down_db(),
                c.gain_up_db(),
                c.delay_s.expect("delay margin") * 1e3,
                c.disk_alpha
            );
            assert!(c.gain_up_db() > 6.0 && c.gain_down_db() < -6.0 && pm > 30.0);
            assert!(hi <= c.gain_up.unwrap_or(f64::INFINITY) * (1.0 + 1e-9));
            assert!(lo >= c.gain_down.unwrap_or(0.0) * (1.0 - 1e-9));
            assert!(c.disk_phase_deg() <= pm + 1e-6);
            // The delay margin is the phase margin spent at the crossover.
            let w = c.crossover_radps.expect("crossover");
            let dm = c.delay_s.expect("delay margin");
            assert!((dm - pm.to_radians() / w).abs() < 1e-9 * dm);
        }
    }
}

/// The LQR with one throttle channel's deviation from trim scaled by `gain`, as the margin
/// analysis breaks it: the controller's observer still sees what it sent.
struct Scaled {
    inner: LqrController,
    channel: usize,
    gain: f64,
    trim: Throttles,
}

impl Controller for Scaled {
    fn period_s(&self) -> f64 {
        self.inner.period_s()
    }
    fn reset(&mut self) {
        self.inner.reset();
    }
    fn update(&mut self, t_s: f64, m: &Measurement, r: &Reference) -> Throttles {
        let mut u = self.inner.update(t_s, m, r);
        let j = self.channel;
        u[j] = self.trim[j] + self.gain * (u[j] - self.trim[j]);
        u
    }
}

/// The largest state deviation from hover over `[from, to)` s.
fn envelope(t: &Trajectory, hover: &State, from: f64, to: f64) -> f64 {
    t.samples
        .iter()
        .filter(|s| s.t_s >= from && s.t_s < to)
        .map(|s| (s.state.to_vector() - hover.to_vector()).amax())
        .fold(0.0, f64::max)
}

/// Flies the linear model (with its motor lag) under `d` with channel `j` scaled by `gain`,
/// from a small roll and yaw offset, and returns the envelope's growth from [2, 6) s to
/// [16, 20) s (infinite when a throttle leaves [0, 1]).
fn growth(d: &LqrDesign, j: usize, gain: f64) -> f64 {
    let af = crazyflie();
    let hover_at = Vector3::new(0.0, 0.0, 2.0);
    let hover = State::at_rest(hover_at);
    let mut start = hover;
    // Small enough that a 30x gain keeps every throttle far inside [0, 1].
    start.attitude.roll_rad = 1e-5;
    start.attitude.yaw_rad = 2e-5;
    let options = RunOptions::default().with(|o| {
        o.dt_s = 0.001;
        o.duration_s = 20.0;
        o.sample_s = 0.004;
    });
    let schedule = InputSchedule::new(&af, &[], options.dt_s).expect("schedule");
    let mut c = Scaled {
        inner: LqrController::new(d.clone()),
        channel: j,
        gain,
        trim: d.trim,
    };
    let reference = ReferenceSchedule::new(Reference::hold(hover_at, 0.0), vec![]);
    let mut model = build(ModelKind::Linear, &af, &start, &ModelOptions::default());
    let drive = Drive::ClosedLoop {
        controller: &mut c,
        reference: &reference,
        disturbance: &schedule,
    };
    match run_with(model.as_mut(), drive, &options, None) {
        Ok(t) => envelope(&t, &hover, 16.0, 20.0) / envelope(&t, &hover, 2.0, 6.0),
        // A throttle driven out of [0, 1] from a 1e-5 rad offset: it grew by 1e4 and more.
        Err(RunError::BadControllerOutput { .. }) => f64::INFINITY,
        Err(e) => panic!("the run failed: {e}"),
    }
}

#[test]
fn each_gain_margin_is_where_a_simulation_turns_unstable() {
    // The margins are the gains at which a closed-loop eigenvalue reaches the unit circle.
    // Scaling one channel by 0.98x and 1.02x of its margin must leave the simulated loop
    // decaying and growing: the envelope over [16, 20) s below and above that over [2, 6) s.
    // 2% is the band; the margin itself is bisected to ~1e-12, and the simulation
    // (RK4 at 1 ms on the continuous model, held over 4 ms) matches the zero-order hold to
    // ~1e-12, so only the band decides. Both the upper margin and, with integral action,
    // the lower one are checked, on every channel.
    for (integral, speeds) in [
        (false, SpeedSource::Observer),
        (true, SpeedSource::Observer),
        (true, SpeedSource::Telemetry),
    ] {
        let d = design_with(DesignModel::Auto, integral, false, speeds);
        let m = analyse(&d, &crazyflie()).margins.expect("a stable loop");
        for (j, c) in m.iter().enumerate() {
            let mut cases = vec![(c.gain_up.expect("an upper margin"), "up")];
            if let Some(k) = c.gain_down {
                cases.push((k, "down"));
            }
            for (k, side) in cases {
                let (inside, outside) = if side == "up" {
                    (0.98 * k, 1.02 * k)
                } else {
                    (1.02 * k, 0.98 * k)
                };
                let (g_in, g_out) = (growth(&d, j, inside), growth(&d, j, outside));
                println!(
                    "integral {integral}, {speeds:?}, rotor {}, {side} margin {k:.4}: growth {g_in:.3e} at {inside:.4}, {g_out:.3e} at {outside:.4}",
                    j + 1
                );
                assert!(
                    g_in < 1.0,
                    "rotor {}: unstable inside the margin {k}",
                    j + 1
                );
                assert!(
                    g_out > 1.0,
                    "rotor {}: stable outside the margin {k}",
                    j + 1
                );
            }
        }
        if integral {
            assert!(
                m.iter().all(|c| c.gain_down.is_some()),
                "integral action gives a lower margin to check"
            );
        }
    }
}

/// Position error from `setpoint` of each sample after `from_s`: the largest, and the mean
/// position's over the last 2 s (the steady-state error).
fn hold_errors(t: &Trajectory, setpoint: Vector3<f64>, from_s: f64) -> (f64, f64) {
    let end = t.samples.last().expect("samples").t_s;
    let late: Vec<Vector3<f64>> = t
        .samples
        .iter()
        .filter(|s| s.t_s >= end - 2.0)
        .map(|s| s.state.position_earth_m)
        .collect();
    let mean = late.iter().sum::<Vector3<f64>>() / late.len() as f64;
    let worst = t
        .samples
        .iter()
        .filter(|s| s.t_s >= from_s)
        .map(|s| (s.state.position_earth_m - setpoint).norm())
        .fold(0.0, f64::max);
    (worst, (mean - setpoint).norm())
}

#[test]
fn the_motor_aware_lqi_holds_the_crazyflie_in_wind_and_the_12_state_design_diverges() {
    // crazyflie_lqr_wind: 2 m/s of steady wind from t = 0 and a roll pulse at 3 s. The
    // 16-state design must stay within 0.1 m of its setpoint after 5 s on rapier and full,
    // with a steady error below 1 cm thanks to the integrators (the figures). Without
    // integral action the rotor drag's steady push leaves a larger error (more than 1 cm),
    // which shows that the integrators are what removes it. The 12-state design diverges
    // (more than 1 m off) on both, and its summary carries the warning.
    let setpoint = Vector3::new(0.0, 0.0, 2.0);
    let run = |body: &str| {
        let sc = Scenario::parse(body, "test.toml").expect("the scenario parses");
        sc.simulate().expect("runs")
    };
    let lqi = quadsim::scenario::BUILTIN_SCENARIOS
        .iter()
        .find(|(n, _)| *n == "crazyflie_lqr_wind")
        .expect("built in")
        .1;
    let out = run(lqi);
    assert!(out.warnings.is_empty(), "{:?}", out.warnings);
    for t in &out.trajectories {
        let (worst, steady) = hold_errors(t, setpoint, 5.0);
        println!(
            "LQI, {}: within {worst:.4} m after 5 s, steady error {steady:.2e} m",
            t.model
        );
        assert!(worst < 0.1, "{}: {worst} m off", t.model);
        assert!(steady < 0.01, "{}: steady error {steady} m", t.model);
    }
    // The same with ESC telemetry of 20 rad/s noise (1.4% of the hover speed) in place of
    // the observer: the noise moves the position by well under the 0.1 m band.
    let telemetry = lqi.replace(
        "integral = [\"x\", \"y\", \"z\", \"yaw\"]",
        "integral = [\"x\", \"y\", \"z\", \"yaw\"]\nrotor_speeds = \"telemetry\"\n\n[sensors]\nseed = 3\n[sensors.esc]\nspeed_noise_std_radps = 20.0",
    );
    assert_ne!(telemetry, lqi);
    let out = run(&telemetry);
    assert!(out.warnings.is_empty(), "{:?}", out.warnings);
    for t in &out.trajectories {
        let (worst, steady) = hold_errors(t, setpoint, 5.0);
        println!("LQI with noisy telemetry, {}: within {worst:.4} m after 5 s, steady error {steady:.2e} m", t.model);
        assert!(
            worst < 0.1 && steady < 0.01,
            "{}: {worst}, {steady}",
            t.model
        );
    }
    let no_integral = lqi.replace("integral = [\"x\", \"y\", \"z\", \"yaw\"]", "");
    assert_ne!(no_integral, lqi);
    for t in &run(&no_integral).trajectories {
        let (worst, steady) = hold_errors(t, setpoint, 5.0);
        println!(
            "LQR without integrators, {}: within {worst:.4} m, steady error {steady:.3} m",
            t.model
        );
        assert!(
            worst < 0.1 && steady > 0.01,
            "{}: {worst}, {steady}",
            t.model
        );
    }
    let twelve = quadsim::scenario::BUILTIN_SCENARIOS
        .iter()
        .find(|(n, _)| *n == "crazyflie_lqr12_wind")
        .expect("built in")
        .1;
    let out = run(twelve);
    assert!(
        out.warnings
            .iter()
            .any(|w| w.contains("unstable") && w.contains("motor lag")),
        "{:?}",
        out.warnings
    );
    for t in &out.trajectories {
        let (worst, _) = hold_errors(t, setpoint, 0.0);
        println!("12-state design, {}: {worst:.1} m off at worst", t.model);
        assert!(worst > 1.0, "{}: held within {worst} m", t.model);
    }
}

/// A matrix from one of the design command's CSV files (a header, then rows).
fn matrix_csv(path: &std::path::Path) -> DMatrix<f64> {
    let (header, rows) = read_csv(path);
    DMatrix::from_fn(rows.len(), header.len(), |i, j| {
        rows[i][j].parse::<f64>().expect("a number")
    })
}

#[test]
fn the_exported_gain_solves_the_riccati_equation_by_an_independent_iteration() {
    // The 16-state design with integral action, exported by `scenario design lqr`. On its
    // exported A_d and B_d (and Q, R from the JSON), the Riccati difference equation
    // P ← Q + AᵀPA - AᵀPB (R + BᵀPB)⁻¹ BᵀPA, iterated from P = Q, converges to the
    // stabilising solution at the rate of the slowest closed-loop |z|² per step: a method
    // that shares nothing with the doubling algorithm. Its K must match the exported K to
    // 1e-9 relative (the figure); iterating to a change below 1e-15 leaves ~1e-13.
    let dir = scratch("design_lqr_crazyflie");
    let o = scenario_cmd(&[
        "design",
        "lqr",
        "--airframe",
        "crazyflie",
        "--integral",
        "x,y,z,yaw",
        "--out",
        dir.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (names, _) = read_csv(&dir.join("lqr_K.csv"));
    assert_eq!(names.len(), 20);
    assert_eq!(
        &names[12..],
        ["omega1", "omega2", "omega3", "omega4", "int_x", "int_y", "int_z", "int_yaw"]
    );
    let a = matrix_csv(&dir.join("lqr_A_d.csv"));
    let b = matrix_csv(&dir.join("lqr_B_d.csv"));
    let k = matrix_csv(&dir.join("lqr_K.csv"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("lqr_design.json")).expect("json"))
            .expect("valid JSON");
    let from_json = |key: &str| {
        let rows = json[key].as_array().expect("rows");
        DMatrix::from_fn(
            rows.len(),
            rows[0].as_array().expect("a row").len(),
            |i, j| rows[i][j].as_f64().expect("a number"),
        )
    };
    let (q, r) = (from_json("Q"), from_json("R"));
    let mut p = q.clone();
    let mut steps = 0;
    loop {
        let s = &r + b.transpose() * &p * &b;
        let gain = s.clone().try_inverse().expect("R + BᵀPB invertible") * b.transpose() * &p * &a;
        let next = &q + a.transpose() * &p * &a - a.transpose() * &p * &b * &gain;
        let change = (&next - &p).norm() / next.norm();
        p = next;
        steps += 1;
        if change < 1e-15 || steps > 200_000 {
            break;
        }
    }
    let s = &r + b.transpose() * &p * &b;
    let k_ref = s.try_inverse().expect("invertible") * b.transpose() * &p * &a;
    let err = (&k - &k_ref).amax() / k_ref.amax();
    let residual = json["dare_residual"].as_f64().expect("the residual");
    println!("{steps} Riccati steps; K differs by {err:e} of its largest entry; exported DARE residual {residual:e}");
    assert!(steps < 200_000, "the iteration did not converge");
    assert!(err < 1e-9, "K differs by {err:e}");
    assert!(residual < 1e-12, "residual {residual:e}");
}

#[test]
fn bad_design_options_are_refused_by_key() {
    let lqr = "[controller]\nkind = \"lqr\"\n[controller.lqr]\n";
    let cf = "airframe = \"crazyflie\"\n";
    let cases = [
        (
            format!("{cf}{lqr}model = 14\n"),
            "controller.lqr.model: must be 12",
        ),
        (format!("{cf}{lqr}integral = [\"w\"]\n"), "unknown axis 'w'"),
        (
            format!("{cf}{lqr}integral = [\"x\", \"x\"]\n"),
            "'x' is listed twice",
        ),
        (
            format!("{cf}{lqr}integral_weights = {{ z = 4.0 }}\n"),
            "controller.lqr.integral_weights.z",
        ),
        (
            format!("{cf}{lqr}integral = [\"z\"]\nintegral_weights = {{ z = -1.0 }}\n"),
            "must be a finite number > 0",
        ),
        (
            format!("{cf}{lqr}speed_weight = nan\n"),
            "controller.lqr.speed_weight",
        ),
        (
            format!("{cf}{lqr}rotor_speeds = \"esc\"\n"),
            "must be \"observer\" or \"telemetry\"",
        ),
        (
            format!("{cf}{lqr}model = 12\nrotor_speeds = \"telemetry\"\n"),
            "has no rotor speeds to read",
        ),
        (
            format!("{cf}[sensors.esc]\nspeed_noise_std_radps = -1.0\n"),
            "esc.speed_noise_std_radps",
        ),
        // The reference airframe's rotors do not lag: no 16-state model to design on.
        (
            format!("{lqr}model = 16\n"),
            "16-state model needs every rotor to lag",
        ),
    ];
    let cases: Vec<(&str, &str)> = cases.iter().map(|(t, n)| (t.as_str(), *n)).collect();
    assert_refused("lqr_motors_refused", &cases);
    // And the command line's.
    for (args, needle) in [
        (vec!["--model", "14"], "possible values: 12, 16"),
        (vec!["--integral", "w"], "unknown axis 'w'"),
        (
            vec!["--airframe", "crazyflie", "--model", "12", "--telemetry"],
            "no rotor speeds to read",
        ),
        (
            vec!["--airframe", "quadrotor", "--model", "16"],
            "needs every rotor to lag",
        ),
    ] {
        let mut all = vec!["design", "lqr", "--out", "/nonexistent/never"];
        all.extend(args);
        let o = scenario_cmd(&all);
        assert!(
            !o.status.success() && text(&o.stderr).contains(needle),
            "{all:?}: {}",
            text(&o.stderr)
        );
    }
}
