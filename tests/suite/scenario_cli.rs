//! The `scenario` command and scenario files: every built-in parses and runs, the CSV is tidy
//! with the documented header and row count, figures and summaries are produced, and bad input
//! gets a clear error, a non-zero exit status and no output file.

use crate::common::{files_in, read_csv, scenario_cmd, scratch, text};
use quadsim::models::ModelKind;
use quadsim::report;
use quadsim::scenario::{Overrides, Scenario};

#[test]
fn every_builtin_scenario_parses_and_runs() {
    let known = Scenario::builtin_names();
    let names = &known;
    for required in [
        "hover",
        "roll_impulse",
        "pitch_impulse",
        "yaw_impulse",
        "elevation_impulse",
        "attitude_impulse",
    ] {
        assert!(
            names.contains(&required),
            "built-in '{required}' missing from {names:?}"
        );
    }
    // A name that is no built-in's is an error that lists them, not a panic or a None.
    let unknown = Scenario::builtin("no_such", &Overrides::default()).map(|_| ());
    assert!(
        matches!(&unknown, Err(quadsim::scenario::ScenarioError::Unknown { builtins, .. }) if builtins.contains("pitch_impulse")),
        "{unknown:?}"
    );
    let mut compared = 0;
    for name in &known {
        let mut sc = Scenario::builtin(name, &Overrides::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(!sc.description.is_empty(), "{name} has a description");
        // Shortened: past the 5 s pulse and 0.4 s more.
        sc.run.duration_s = sc.run.duration_s.min(5.5);
        if let Some(plan) = sc.world.as_mut() {
            // A world: every model's flight reaches the end with every vehicle finite.
            for (_, v) in plan.vehicles.iter_mut() {
                v.run.duration_s = sc.run.duration_s;
            }
            let w = sc.prepare_world().unwrap_or_else(|e| panic!("{name}: {e}"));
            let mut last = std::collections::HashMap::new();
            struct Last<'a>(
                &'a mut std::collections::HashMap<(ModelKind, usize), quadsim::sim::Sample>,
            );
            impl quadsim::scenario::WorldSink for Last<'_> {
                fn sample(
                    &mut self,
                    m: ModelKind,
                    v: usize,
                    s: &quadsim::sim::Sample,
                ) -> Result<(), quadsim::sim::RunError> {
                    self.0.insert((m, v), *s);
                    Ok(())
                }
            }
            let out = w
                .run(&mut Last(&mut last), quadsim::scenario::Hooks::default())
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(out.models.len(), sc.models.len(), "{name}");
            assert_eq!(last.len(), sc.models.len() * w.vehicles.len(), "{name}");
            for ((m, v), s) in &last {
                assert!(
                    (s.t_s - sc.run.duration_s).abs() < 1e-9,
                    "{name} {m} {v}: ends at {}",
                    s.t_s
                );
                assert!(s.state.is_finite(), "{name} {m} {v}");
            }
            continue;
        }
        let out = sc.simulate().unwrap_or_else(|e| panic!("{name}: {e}"));
        // Every model runs to the end, except analytic models in ground scenarios, which stop
        // at the ground (or do not start on it) and say so in a note.
        assert_eq!(
            out.trajectories.len() + out.notes.iter().filter(|n| n.contains("not run")).count(),
            sc.models.len(),
            "{name}"
        );
        for t in &out.trajectories {
            let last = t.samples.last().expect("samples");
            let full_length = (last.t_s - sc.run.duration_s).abs() < 1e-9;
            assert!(
                full_length || (sc.ground.is_some() && t.stopped.is_some()),
                "{name} {}: ends at {}",
                t.model,
                last.t_s
            );
            assert!(last.state.is_finite(), "{name} {}", t.model);
        }
        // The models check each other: where rapier and full both fly in the air, they end
        // where the other does. rapier's symplectic Euler against full's RK4 at the same dt
        // is a first-order difference, O(dt · rate) of the motion: measured at most 1.0e-3 of
        // the largest excursion (lqr_impulse_rejection 2.4e-6 m of 2.4 mm, roll_impulse
        // 9.9e-4, pid_figure8 3.7e-4, a hover 2e-13 m), so 2e-3 of it, plus 1e-9 m of
        // rounding. The one scenario whose loop is unstable on purpose (its outcome warns so)
        // diverges and is not compared.
        let flight = |kind| {
            out.trajectories
                .iter()
                .find(|t| t.model == kind && t.stopped.is_none())
        };
        let unstable = out.warnings.iter().any(|w| w.contains("unstable"));
        if let (Some(r), Some(f), false) =
            (flight(ModelKind::Rapier), flight(ModelKind::Full), unstable)
        {
            let start = sc.initial.position_earth_m;
            let flown = f
                .samples
                .iter()
                .map(|s| (s.state.position_earth_m - start).norm())
                .fold(0.0, f64::max);
            let last = |t: &quadsim::sim::Trajectory| t.samples.last().expect("samples").state;
            let apart = (last(r).position_earth_m - last(f).position_earth_m).norm();
            println!(
                "{name}: {apart:.2e} m apart, {:.2e} of {flown:.3} m",
                apart / flown
            );
            assert!(
                apart < 2e-3 * flown + 1e-9,
                "{name}: rapier ends {apart:.2e} m from full after {flown:.3} m"
            );
            compared += 1;
        }
    }
    // Every airborne built-in that flies both (22 today): all but the grounds, the worlds and
    // the counter-example.
    assert!(compared >= 22, "compared {compared}");
}

#[test]
fn paper_scenarios_match_the_model_notes() {
    // 20 s, 1 ms, start at rest at 10 m, impulse at 5 s for 0.1 s; 0.02 on roll, pitch and yaw,
    // 0.04 on heave; all four models.
    let expect = [
        ("roll_impulse", vec![("roll", 0.02)]),
        ("pitch_impulse", vec![("pitch", 0.02)]),
        ("yaw_impulse", vec![("yaw", 0.02)]),
        ("elevation_impulse", vec![("heave", 0.04)]),
        (
            "attitude_impulse",
            vec![("roll", 0.02), ("pitch", 0.02), ("yaw", 0.02)],
        ),
    ];
    for (name, pulses) in expect {
        let sc = Scenario::builtin(name, &Overrides::default()).expect("parses");
        assert_eq!((sc.run.duration_s, sc.run.dt_s), (20.0, 0.001), "{name}");
        assert_eq!(sc.initial, crate::common::paper_start(), "{name}");
        assert_eq!(sc.models, ModelKind::ALL.to_vec(), "{name}");
        assert_eq!(sc.pulses.len(), pulses.len(), "{name}");
        for (p, (channel, amp)) in sc.pulses.iter().zip(pulses) {
            let ch = quadsim::input::Channel::ALL
                .iter()
                .find(|(_, n)| *n == channel)
                .expect("channel")
                .0;
            assert_eq!(
                (p.channel, p.start_s, p.duration_s, p.amplitude),
                (ch, 5.0, 0.1, amp),
                "{name}"
            );
        }
    }
}

#[test]
fn run_writes_tidy_csv_figures_and_summary() {
    let dir = scratch("out_missing/nested");
    assert!(!dir.exists());
    let o = scenario_cmd(&[
        "pitch_impulse",
        "--out",
        dir.to_str().expect("utf-8"),
        "--duration",
        "6",
        "--models",
        "full,linear",
    ]);
    assert!(
        o.status.success(),
        "exit {:?}: {}",
        o.status,
        text(&o.stderr)
    );
    assert_eq!(
        files_in(&dir),
        vec![
            "pitch_impulse.csv",
            "pitch_impulse.png",
            "pitch_impulse.summary.md",
            "pitch_impulse.svg"
        ]
    );
    // CSV: documented header, one row per model per sample (6 s every 10 ms, t = 0 included).
    let (header, rows) = read_csv(&dir.join("pitch_impulse.csv"));
    assert_eq!(header, report::CSV_HEADER.map(String::from).to_vec());
    assert_eq!(rows.len(), 2 * 601, "rows");
    assert_eq!(
        (&rows[0][0], &rows[0][1]),
        ("full", "0"),
        "first sample is t = 0"
    );
    assert_eq!(&rows[601][0], "linear");
    let num = |r: &csv::StringRecord, k: usize| -> f64 { r[k].parse().expect("numeric") };
    for r in &rows {
        for k in 1..18 {
            assert!(num(r, k).is_finite(), "row {r:?}");
        }
    }
    // The pulse shows in the throttles at t = 5 s: δ_p = 0.02 is ±0.005 on each rotor (M^T/4).
    let at5 = rows
        .iter()
        .find(|r| &r[0] == "full" && (num(r, 1) - 5.0).abs() < 1e-9)
        .expect("t = 5 s row");
    let trim = 1.2 * 9.81 / 32.0;
    let signs = [1.0, -1.0, -1.0, 1.0];
    for (k, s) in signs.iter().enumerate() {
        assert!(
            (num(at5, 14 + k) - (trim + s * 0.005)).abs() < 1e-12,
            "delta{} at 5 s = {}",
            k + 1,
            &at5[14 + k]
        );
    }
    // Figures: a real PNG and an SVG with the panel labels as text.
    let png = std::fs::read(dir.join("pitch_impulse.png")).expect("png");
    assert!(
        png.len() > 10_000 && png.starts_with(b"\x89PNG\r\n\x1a\n"),
        "PNG of {} bytes",
        png.len()
    );
    let svg = std::fs::read_to_string(dir.join("pitch_impulse.svg")).expect("svg");
    for label in [
        "<svg",
        "pitch (deg)",
        "elevation (m)",
        "t (s)",
        "full",
        "linear",
    ] {
        assert!(svg.contains(label), "SVG lacks '{label}'");
    }
    let summary = std::fs::read_to_string(dir.join("pitch_impulse.summary.md")).expect("summary");
    assert!(
        summary.contains("| full |") && summary.contains("| linear |"),
        "{summary}"
    );
    assert!(
        text(&o.stdout).contains("| linear |"),
        "the table is printed too"
    );
}

#[test]
fn ground_scenarios_add_contact_columns() {
    let dir = scratch("ground_csv");
    let o = scenario_cmd(&["drop", "--out", dir.to_str().expect("utf-8")]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (header, rows) = read_csv(&dir.join("drop.csv"));
    assert_eq!(
        &header[..18],
        &report::CSV_HEADER.map(String::from)[..],
        "the open-air columns come first"
    );
    assert_eq!(
        &header[18..],
        &report::CSV_CONTACT_HEADER.map(String::from)[..]
    );
    // rapier rows carry contact; the analytic models' rows (until they reach the ground) leave
    // the columns empty. At rest on the ground (t = 3 s) the normal force equals the weight
    // m g = 11.772 N to the solver's convergence (1e-6 relative).
    let rapier_last = rows
        .iter()
        .rev()
        .find(|r| &r[0] == "rapier")
        .expect("rapier rows");
    assert_eq!(&rapier_last[18], "1", "in contact at rest");
    let force: f64 = rapier_last[19].parse().expect("number");
    assert!(
        (force / (1.2 * 9.81) - 1.0).abs() < 1e-6,
        "normal force {force} N"
    );
    assert!(rows
        .iter()
        .filter(|r| &r[0] == "full")
        .all(|r| r[18].is_empty() && r[19].is_empty()));
    let summary = std::fs::read_to_string(dir.join("drop.summary.md")).expect("summary");
    for needle in [
        "touch-down speed (m/s)",
        "peak contact force (N)",
        "max penetration (mm)",
        "settled",
        "full: stopped at t = ",
    ] {
        assert!(
            summary.contains(needle),
            "summary lacks '{needle}':\n{summary}"
        );
    }
}

#[test]
fn list_shows_builtins_with_descriptions() {
    let o = scenario_cmd(&["--list"]);
    assert!(o.status.success());
    let out = text(&o.stdout);
    assert!(
        out.contains("pitch_impulse") && out.contains("paper, Fig. 5"),
        "{out}"
    );
    // One line per scenario, a blank line and a heading, then one line per airframe.
    assert_eq!(
        out.lines().count(),
        Scenario::builtin_names().len() + 2 + quadsim::airframe::BUILTIN_AIRFRAMES.len(),
        "{out}"
    );
    assert!(
        out.lines()
            .any(|l| l.split_whitespace().next() == Some("cf2x")),
        "{out}"
    );
}

#[test]
fn bad_input_fails_clearly_and_writes_nothing() {
    let dir = scratch("bad_input");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let out = dir.join("out");
    let out_s = out.to_str().expect("utf-8");
    let write = |name: &str, body: &str| {
        let p = dir.join(name);
        std::fs::write(&p, body).expect("write fixture");
        p.to_str().expect("utf-8").to_string()
    };
    let cases = [
        (write("unknown_key.toml", "duration_s = 1.0\nwind_mps = 3.0\n"), vec!["unknown_key.toml", "line 2", "wind_mps"]),
        (write("malformed.toml", "duration_s = 1.0\ndt_s = = 0.001\n"), vec!["malformed.toml", "line 2"]),
        (write("nan.toml", "duration_s = nan\n"), vec!["nan.toml", "duration_s", "finite"]),
        (write("zero_dt.toml", "dt_s = 0.0\n"), vec!["zero_dt.toml", "dt_s", "> 0"]),
        (write("channel.toml", "[[pulse]]\nchannel = \"sideways\"\nstart_s = 1.0\nduration_s = 0.1\namplitude = 0.1\n"), vec!["channel.toml", "sideways", "pitch"]),
        (write("pulse_key.toml", "[[pulse]]\nchannel = \"roll\"\nstart = 1.0\nduration_s = 0.1\namplitude = 0.1\n"), vec!["pulse_key.toml", "start"]),
        (write("no_airframe.toml", "airframe = \"nowhere.urdf\"\n"), vec!["nowhere.urdf", "cannot read"]),
        (write("bad_airframe.toml", &format!("airframe = \"{}\"\n", write("broken.urdf", "<robot name=\"x\"><link name=\"a\"></robot>"))), vec!["broken.urdf", "malformed XML"]),
        ("no_such_scenario".to_string(), vec!["unknown scenario", "pitch_impulse", "hover"]),
        (
            write(
                "ground_effect_no_radius.toml",
                &format!(
                    "airframe = \"{}\"\n[ground]\nground_effect = true\n",
                    crate::common::model_path("offset_body.urdf").display()
                ),
            ),
            vec!["ground.ground_effect", "radius_m", "rotor 1"],
        ),
        (write("bad_restitution.toml", "[ground]\nrestitution = 1.5\n"), vec!["ground.restitution", "[0, 1]"]),
        (write("bad_controller.toml", "[controller]\nkind = \"mpc\"\n"), vec!["bad_controller.toml", "mpc", "cascaded_pid", "lqr"]),
        (write("no_kind.toml", "[controller]\nperiod_s = 0.004\n"), vec!["no_kind.toml", "kind"]),
        (write("pid_key.toml", "[controller]\nkind = \"cascaded_pid\"\n[controller.pid]\nrate_kp = 3.0\n"), vec!["pid_key.toml", "rate_kp", "rate_kp_per_s"]),
        (write("pid_neg.toml", "[controller]\nkind = \"cascaded_pid\"\n[controller.pid]\nrate_kp_per_s = -3.0\n"), vec!["pid_neg.toml", "controller.pid.rate_kp_per_s"]),
        (write("wrong_table.toml", "[controller]\nkind = \"lqr\"\n[controller.pid]\nrate_kp_per_s = 3.0\n"), vec!["wrong_table.toml", "controller.pid", "kind = \"cascaded_pid\""]),
        (write("lqr_state.toml", "[controller]\nkind = \"lqr\"\n[controller.lqr]\nq = { x = 1.0, altitude = 2.0 }\n"), vec!["lqr_state.toml", "altitude", "roll"]),
        (write("lqr_neg_q.toml", "[controller]\nkind = \"lqr\"\n[controller.lqr]\nq = { roll = -1.0 }\n"), vec!["lqr_neg_q.toml", "controller.lqr.q.roll", "semidefinite"]),
        (write("lqr_zero_r.toml", "[controller]\nkind = \"lqr\"\n[controller.lqr]\nr = 0.0\n"), vec!["lqr_zero_r.toml", "controller.lqr.r", "positive definite"]),
        (write("lqr_both.toml", "[controller]\nkind = \"lqr\"\n[controller.lqr]\nq = { x = 1.0 }\nmax_deviation = { x = 0.1 }\n"), vec!["lqr_both.toml", "not both"]),
        (write("underground.toml", "initial_position_m = [0.0, 0.0, 0.11]\n[ground]\n[controller]\nkind = \"cascaded_pid\"\n[[controller.setpoint]]\nat_s = 1.0\naltitude_m = -0.5\n"), vec!["underground.toml", "controller.setpoint[1].altitude_m", "below the ground"]),
        (write("lqr_land.toml", "[controller]\nkind = \"lqr\"\n[[controller.setpoint]]\nat_s = 1.0\nland = true\n"), vec!["lqr_land.toml", "controller.setpoint[1].land"]),
        (write("bad_period.toml", "[controller]\nkind = \"cascaded_pid\"\nperiod_s = 0.0045\n"), vec!["controller.period_s", "whole multiple"]),
    ];
    for (arg, needles) in cases {
        let o = scenario_cmd(&[&arg, "--out", out_s]);
        let err = text(&o.stderr);
        assert!(!o.status.success(), "{arg}: exit status {:?}", o.status);
        assert!(!err.contains("panicked"), "{arg}: {err}");
        for n in needles {
            assert!(err.contains(n), "{arg}: error lacks '{n}': {err}");
        }
        assert!(
            files_in(&out).is_empty(),
            "{arg}: left {:?}",
            files_in(&out)
        );
    }
    let o = scenario_cmd(&["hover", "--models", "full,warp"]);
    assert!(
        !o.status.success() && text(&o.stderr).contains("known models"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn an_output_set_is_written_whole_or_not_at_all() {
    // Staged files live under unpredictable temporary names until the commit; dropping the set
    // (an error, a drawing failure) deletes them and leaves the folder as it was.
    let dir = scratch("atomic");
    std::fs::create_dir_all(&dir).expect("mkdir");
    std::fs::write(dir.join("result.csv"), b"old").expect("old file");
    {
        let mut set = report::OutputSet::new(&dir).expect("set");
        set.stage_bytes("result.csv", b"half of a new set")
            .expect("stage");
        set.stage_bytes("result.svg", b"<svg/>").expect("stage");
        assert_eq!(files_in(&dir).len(), 3, "staged under temporary names");
    }
    assert_eq!(
        files_in(&dir),
        vec!["result.csv"],
        "dropped set leaves nothing"
    );
    assert_eq!(std::fs::read(dir.join("result.csv")).expect("read"), b"old");
    let mut set = report::OutputSet::new(&dir).expect("set");
    set.stage_bytes("result.csv", b"whole").expect("stage");
    set.stage_bytes("result.svg", b"<svg/>").expect("stage");
    set.commit().expect("commit");
    assert_eq!(
        std::fs::read(dir.join("result.csv")).expect("read"),
        b"whole"
    );
    assert_eq!(files_in(&dir), vec!["result.csv", "result.svg"]);
}

#[test]
fn csv_numbers_are_short_exact_decimals_and_the_summary_lists_the_rotors() {
    // Hover trim is 1.2 * 9.81 / 32 = 0.367875 exactly as a decimal: the CSV writes it so, and
    // 10 m as `10`, never `1e1` or `-0e0`; every number reads back to a finite f64.
    let dir = scratch("csv_numbers");
    let o = scenario_cmd(&[
        "hover",
        "--duration",
        "0.05",
        "--models",
        "full",
        "--out",
        dir.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (_, rows) = read_csv(&dir.join("hover.csv"));
    let first = &rows[0];
    assert_eq!(&first[4], "10", "z at t = 0");
    assert_eq!(&first[14], "0.367875", "delta1 at trim");
    for r in &rows {
        for field in r.iter().skip(1) {
            assert!(!field.ends_with("e0") && field != "-0", "{field} in {r:?}");
            assert!(field.parse::<f64>().is_ok_and(f64::is_finite), "{field}");
        }
    }
    // The reference airframe's rotors: number, link, position about the centre of mass, spin.
    let summary = std::fs::read_to_string(dir.join("hover.summary.md")).expect("summary");
    for row in [
        "| 1 | rotor1 | -0.1600 | -0.1200 | 0.0000 | ccw |",
        "| 2 | rotor2 | 0.1600 | -0.1200 | 0.0000 | cw |",
        "| 3 | rotor3 | 0.1600 | 0.1200 | 0.0000 | ccw |",
        "| 4 | rotor4 | -0.1600 | 0.1200 | 0.0000 | cw |",
    ] {
        assert!(summary.contains(row), "summary lacks '{row}':\n{summary}");
    }
}
