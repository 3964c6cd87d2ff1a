//! Input tried as a careless or hostile user would: each case must end in a clear error (or a
//! warning, where a user may mean it), a non-zero exit status, no panic or abort, and no
//! output file; and the outputs that are written are safe and whole.

use crate::common::{files_in, model_path, scenario_cmd, scratch, text};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Writes `body` to `dir/name` and returns the path as a string.
fn fixture(dir: &Path, name: &str, body: &str) -> String {
    std::fs::create_dir_all(dir).expect("mkdir");
    let p = dir.join(name);
    std::fs::write(&p, body).expect("write fixture");
    p.to_str().expect("utf-8").to_string()
}

/// The reference airframe's text, changed by `edit`.
fn reference_urdf(edit: impl Fn(String) -> String) -> String {
    edit(std::fs::read_to_string(model_path("quadrotor.urdf")).expect("reference airframe"))
}

/// Runs `args`, expects failure with every needle in stderr, and no file in `out`.
fn refused(args: &[&str], out: &Path, needles: &[&str]) {
    let o = scenario_cmd(args);
    let err = text(&o.stderr);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{args:?}: exit {:?}: {err}",
        o.status
    );
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: error lacks '{n}': {err}");
    }
    assert!(
        files_in(out).is_empty(),
        "{args:?} left {:?}",
        files_in(out)
    );
}

#[test]
fn runs_past_the_step_limit_are_refused_before_they_start() {
    // 1e12, 1e23 and 2e301 steps: each used to abort or panic allocating its samples up
    // front. Now refused before anything is allocated or stepped (speed is not timed here).
    let dir = scratch("hostile_steps");
    let out = dir.join("out");
    let out_s = out.to_str().expect("utf-8");
    let tiny = fixture(&dir, "tiny.toml", "dt_s = 1e-300\n");
    for args in [
        vec!["hover", "--duration", "1e9", "--out", out_s],
        vec!["hover", "--duration", "1e20", "--out", out_s],
        vec![tiny.as_str(), "--out", out_s],
    ] {
        refused(&args, &out, &["steps", "limit of 1000000000"]);
    }
    // A pulse whose step count overflows used to be dropped silently.
    let late = fixture(
        &dir,
        "late.toml",
        "[[pulse]]\nchannel = \"roll\"\nstart_s = 1e17\nduration_s = 0.1\namplitude = 0.01\n",
    );
    refused(
        &[&late, "--out", out_s],
        &out,
        &["late.toml", "pulse[1].start_s", "limit"],
    );
}

#[test]
fn an_extreme_elevation_still_draws_valid_figures() {
    // z = 1e308 used to panic inside plotters; the figure now falls back to a unit range.
    let dir = scratch("hostile_high");
    let high = fixture(
        &dir,
        "high.toml",
        "initial_position_m = [0.0, 0.0, 1e308]\nduration_s = 0.1\n",
    );
    let out = dir.join("out");
    let o = scenario_cmd(&[&high, "--out", out.to_str().expect("utf-8")]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let svg = std::fs::read_to_string(out.join("high.svg")).expect("svg");
    roxmltree::Document::parse(&svg).expect("the SVG is well-formed XML");
}

#[test]
fn a_deeply_nested_urdf_is_refused_without_overflowing_the_stack() {
    // 20,000 nested elements overflowed the stack in the XML parser (an abort, exit 134).
    let dir = scratch("hostile_deep");
    let n = 20_000;
    let body = format!(
        "<robot name=\"deep\">\n<link name=\"base\"/>\n{}{}</robot>\n",
        "<a>".repeat(n),
        "</a>".repeat(n)
    );
    let urdf = fixture(&dir, "deep.urdf", &body);
    let sc = fixture(&dir, "deep.toml", &format!("airframe = \"{urdf}\"\n"));
    let out = dir.join("out");
    refused(
        &[&sc, "--out", out.to_str().expect("utf-8")],
        &out,
        &["deep.urdf:3:", "nested more than 64"],
    );
}

#[test]
fn the_binary_runs_without_its_build_tree() {
    // Copied into an empty folder and run from there: the built-ins, and a file whose
    // airframe path points into a `models/` folder that does not exist there, both run on
    // the airframes embedded in the binary.
    let dir = scratch("hostile_alone");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let bin = dir.join("scenario");
    std::fs::copy(env!("CARGO_BIN_EXE_scenario"), &bin).expect("copy the binary");
    fixture(
        &dir,
        "mine.toml",
        "airframe = \"../models/quadrotor.urdf\"\nduration_s = 0.2\n",
    );
    for args in [
        vec!["hover", "--duration", "0.2", "--out", "o"],
        vec!["mine.toml", "--out", "o"],
        vec!["--list"],
    ] {
        // The copy was open for writing in this process: another test thread that forks
        // while it is (to spawn its own command) holds it open in its child until that
        // child's exec, and exec then fails with "text file busy" (ETXTBSY). That ends within
        // milliseconds, so the run is retried for up to 2 s.
        let mut tries = 0;
        let o = loop {
            match Command::new(&bin)
                .args(&args)
                .current_dir(&dir)
                .env_clear()
                .output()
            {
                Err(e) if e.kind() == std::io::ErrorKind::ExecutableFileBusy && tries < 100 => {
                    tries += 1;
                    std::thread::sleep(std::time::Duration::from_millis(20));
                }
                other => break other.expect("runs"),
            }
        };
        assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    }
    let summary = std::fs::read_to_string(dir.join("o/mine.summary.md")).expect("summary");
    assert!(
        summary.contains("models/quadrotor.urdf (built in)"),
        "{summary}"
    );
}

#[test]
fn scenarios_of_one_invocation_are_all_checked_before_any_writes() {
    // `scenario hover bad.toml` used to write hover's files, then fail on bad.toml.
    let dir = scratch("hostile_check_first");
    let bad = fixture(&dir, "bad.toml", "duration_s = -1\n");
    let out = dir.join("out");
    let out_s = out.to_str().expect("utf-8");
    refused(
        &["hover", &bad, "--out", out_s],
        &out,
        &["bad.toml", "duration_s"],
    );
    // Two scenarios named alike would overwrite each other's files.
    let other = fixture(&dir.join("elsewhere"), "hover.toml", "duration_s = 0.1\n");
    refused(&["hover", &other, "--out", out_s], &out, &["named 'hover'"]);
    refused(
        &["hover", "hover", "--out", out_s],
        &out,
        &["named 'hover'"],
    );
}

#[test]
fn silent_wrong_results_are_errors_that_name_their_source() {
    let dir = scratch("hostile_wrong");
    let out = dir.join("out");
    let out_s = out.to_str().expect("utf-8");
    let gym = quadsim::airframe::BuiltinAirframe::find("cf2x")
        .expect("cf2x is built in")
        .urdf;
    // thrust2weight 0.5: the vehicle cannot hover; it used to "hover" at throttle 2.0.
    let weak = fixture(
        &dir,
        "weak.urdf",
        &gym.replace("thrust2weight=\"2.25\"", "thrust2weight=\"0.5\""),
    );
    // A mass of 1e300 kg is the airframe's fault, and the error says so.
    let heavy = fixture(
        &dir,
        "heavy.urdf",
        &reference_urdf(|t| t.replace("<mass value=\"1.2\"/>", "<mass value=\"1e300\"/>")),
    );
    let no_collision = fixture(
        &dir,
        "bare.urdf",
        &reference_urdf(|t| {
            let (a, b) = (
                t.find("    <collision").expect("collision"),
                t.rfind("</collision>").expect("end"),
            );
            format!("{}{}", &t[..a], &t[b + "</collision>".len()..])
        }),
    );
    let cases: Vec<(String, Vec<&str>)> = vec![
        (fixture(&dir, "weak.toml", &format!("airframe = \"{weak}\"\n")), vec!["weak.urdf", "hover trim", "2, 2, 2, 2"]),
        (fixture(&dir, "heavy.toml", &format!("airframe = \"{heavy}\"\n")), vec!["heavy.urdf", "hover trim", "1e300 kg"]),
        (
            fixture(&dir, "rotor_pulse.toml", "[[pulse]]\nchannel = \"rotor1\"\nstart_s = 1.0\nduration_s = 0.1\namplitude = 0.9\n"),
            vec!["rotor_pulse.toml", "pulse[1]", "outside [0, 1]"],
        ),
        (
            fixture(&dir, "overlap.toml", "[[pulse]]\nchannel = \"heave\"\nstart_s = 1.0\nduration_s = 1.0\namplitude = 1.4\n[[pulse]]\nchannel = \"heave\"\nstart_s = 1.5\nduration_s = 0.1\namplitude = 1.4\n"),
            vec!["overlap.toml", "pulse[2]", "outside [0, 1]"],
        ),
        (fixture(&dir, "four.toml", "initial_position_m = [0.0, 0.0, 10.0, 5.0]\n"), vec!["four.toml", "line 1", "3 numbers, got 4"]),
        (fixture(&dir, "below.toml", "initial_position_m = [0.0, 0.0, 0.05]\n[ground]\n"), vec!["below.toml", "initial_position_m", "below the ground"]),
        (
            fixture(&dir, "no_shape.toml", &format!("airframe = \"{no_collision}\"\ninitial_position_m = [0.0, 0.0, 1.0]\n[ground]\n")),
            vec!["no_shape.toml", "ground", "no usable collision shape"],
        ),
        (
            fixture(&dir, "nan_attr.toml", &format!("airframe = \"{}\"\n", fixture(&dir, "nan_attr.urdf", &reference_urdf(|t| t.replace("<mass value=\"1.2\"/>", "<mass value=\"heavy\"/>"))))),
            vec!["nan_attr.urdf", "<mass value> (line 14)", "'heavy'"],
        ),
        (
            fixture(&dir, "gym_attr.toml", &format!("airframe = \"{}\"\n", fixture(&dir, "gym_attr.urdf", &gym.replace("kf=\"3.16e-10\"", "kf=\"fast\"")))),
            vec!["gym_attr.urdf", "<properties kf> (line 5)", "'fast'"],
        ),
        (
            fixture(&dir, "broken.toml", &format!("airframe = \"{}\"\n", fixture(&dir, "broken.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n    <inertial>\n      <mass value=\"1\"/>\n  </link>\n</robot>\n"))),
            vec!["broken.urdf:5:3", "malformed XML"],
        ),
    ];
    for (arg, needles) in cases {
        refused(&[&arg, "--out", out_s], &out, &needles);
    }
}

#[test]
fn what_a_user_may_mean_is_run_with_a_warning() {
    let dir = scratch("hostile_warn");
    let out = dir.join("out");
    let out_s = out.to_str().expect("utf-8");
    // A mesh collision shape is ignored; a pulse after the end has no effect; a 40° start
    // drives the small-angle models past their validity.
    let meshy = fixture(
        &dir,
        "meshy.urdf",
        &reference_urdf(|t| {
            t.replacen(
                "    <collision name=\"body\">",
                "    <collision name=\"shell\"><geometry><mesh filename=\"shell.stl\"/></geometry></collision>\n    <collision name=\"body\">",
                1,
            )
        }),
    );
    let sc = fixture(
        &dir,
        "warned.toml",
        &format!(
            "airframe = \"{meshy}\"\nduration_s = 0.5\ninitial_attitude_deg = {{ roll = 40.0 }}\n\
             [[pulse]]\nchannel = \"roll\"\nstart_s = 2.0\nduration_s = 0.1\namplitude = 0.01\n"
        ),
    );
    let o = scenario_cmd(&[&sc, "--out", out_s]);
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    let summary = std::fs::read_to_string(out.join("warned.summary.md")).expect("summary");
    for needle in [
        "mesh 'shell.stl' is not used for collision",
        "pulse[1] starts at 2 s, at or after the end of the run (0.5 s)",
        "nonlinear: roll or pitch reached 40.0°",
        "linear: roll or pitch reached",
    ] {
        assert!(err.contains(needle), "stderr lacks '{needle}': {err}");
        assert!(
            summary.contains(needle),
            "summary lacks '{needle}': {summary}"
        );
    }
    assert!(
        !summary.contains("full: roll or pitch"),
        "full has no small-angle limit"
    );
}

#[test]
fn control_characters_in_a_description_are_escaped_in_the_svg() {
    let dir = scratch("hostile_ctrl");
    let sc = fixture(
        &dir,
        "ctrl.toml",
        "description = \"bell\\u0007 escape\\u001b[31m <b> & more\"\nduration_s = 0.1\n",
    );
    let out = dir.join("out");
    let o = scenario_cmd(&[&sc, "--out", out.to_str().expect("utf-8")]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let svg = std::fs::read_to_string(out.join("ctrl.svg")).expect("svg");
    // Before the fix the raw BEL made the SVG ill-formed XML.
    let doc = roxmltree::Document::parse(&svg).expect("the SVG is well-formed XML");
    let title = doc
        .descendants()
        .filter_map(|n| n.text())
        .find(|t| t.contains("bell"))
        .expect("title text");
    assert!(
        title.contains("bell\\u{7} escape\\u{1b}[31m <b> & more"),
        "{title}"
    );
}

/// Starts a long run of `hover` into `out`, in the background.
fn long_run(out: &Path, duration: &str, models: &str) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_scenario"))
        .args(["hover", "--duration", duration, "--models", models, "--out"])
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts")
}

#[test]
fn ctrl_c_leaves_the_previous_set_and_no_temporary_file() {
    let dir = scratch("hostile_sigint");
    let out = dir.join("out");
    let o = scenario_cmd(&[
        "hover",
        "--duration",
        "0.5",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let before: Vec<Vec<u8>> = files_in(&out)
        .iter()
        .map(|f| std::fs::read(out.join(f)).expect("read"))
        .collect();
    // 2,000 s on four models takes minutes: it is still running when interrupted.
    let child = long_run(&out, "2000", "rapier,full,nonlinear,linear");
    // Wait until the run is under way (its CSV parts exist, so the Ctrl-C handler, installed
    // before, is in place), at most 20 s.
    let started = Instant::now();
    while files_in(&out).len() == 4 && started.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(files_in(&out).len() > 4, "the run did not start");
    std::thread::sleep(Duration::from_millis(100));
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(status.success());
    let o = child.wait_with_output().expect("exits");
    assert_eq!(o.status.code(), Some(130), "{}", text(&o.stderr));
    assert_eq!(
        files_in(&out).len(),
        4,
        "only the old set: {:?}",
        files_in(&out)
    );
    let after: Vec<Vec<u8>> = files_in(&out)
        .iter()
        .map(|f| std::fs::read(out.join(f)).expect("read"))
        .collect();
    assert!(before == after, "the old set changed");
}

#[test]
fn concurrent_runs_into_one_folder_never_mix_their_sets() {
    // Two runs of `hover` that differ in model and length, committing at about the same
    // time, three times over: whichever set is there at the end is one run's, whole.
    let dir = scratch("hostile_concurrent");
    let out = dir.join("out");
    for _ in 0..3 {
        let a = long_run(&out, "2", "full");
        let b = long_run(&out, "3", "linear");
        for c in [a, b] {
            let o = c.wait_with_output().expect("exits");
            assert!(o.status.success(), "{}", text(&o.stderr));
        }
        let csv = std::fs::read_to_string(out.join("hover.csv")).expect("csv");
        let summary = std::fs::read_to_string(out.join("hover.summary.md")).expect("summary");
        let last = csv.lines().last().expect("rows");
        let model = last.split(',').next().expect("model");
        let t: f64 = last.split(',').nth(1).expect("t").parse().expect("t");
        let (want_t, want_summary) = if model == "full" {
            (2.0, "| full |")
        } else {
            (3.0, "| linear |")
        };
        assert_eq!(t, want_t, "{model} ends at {t}");
        assert!(
            summary.contains(want_summary),
            "CSV of {model}, summary of another:\n{summary}"
        );
        assert!(
            csv.lines().skip(1).all(|l| l.starts_with(model)),
            "rows of two runs in one CSV"
        );
        assert_eq!(files_in(&out).len(), 4, "{:?}", files_in(&out));
    }
}

#[test]
fn a_symlink_planted_at_an_output_name_is_replaced_not_written_through() {
    // Outputs are written to fresh temporary files and renamed over the old names, so a
    // symlink at `out/hover.csv` pointing elsewhere is replaced by the new file and its
    // target is left untouched.
    let dir = scratch("hostile_symlink");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).expect("mkdir");
    let victim = dir.join("victim.txt");
    std::fs::write(&victim, b"precious").expect("victim");
    std::os::unix::fs::symlink(&victim, out.join("hover.csv")).expect("symlink");
    let o = scenario_cmd(&[
        "hover",
        "--duration",
        "0.1",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(std::fs::read(&victim).expect("read"), b"precious");
    let meta = std::fs::symlink_metadata(out.join("hover.csv")).expect("csv");
    assert!(
        meta.file_type().is_file(),
        "hover.csv is a regular file now"
    );
}

#[test]
fn a_throttle_outside_zero_to_one_is_refused_by_the_library_as_by_the_file() {
    // Issue 30: the scenario file and Python refused a throttle of 2.0, but the library's
    // Simulator::step took it and gave double thrust. One rule now (throttles_in_range):
    // each finite and in [0, 1], refused (not clamped) by the stepper and the world alike,
    // with the model left unstepped and the offending values named.
    use nalgebra::Vector3;
    use quadsim::airframe::{throttles_in_range, Airframe};
    use quadsim::frames::State;
    use quadsim::models::{build, ModelKind, ModelOptions};
    use quadsim::sim::Simulator;
    use quadsim::world::{VehicleSpec, World, WorldOptions};
    let af = Airframe::builtin("cf2x").expect("cf2x");
    let trim = af.hover_trim();
    let start = State::at_rest(Vector3::new(0.0, 0.0, 1.0));
    let bad = [
        [2.0, trim[1], trim[2], trim[3]],
        [trim[0], -0.1, trim[2], trim[3]],
        [trim[0], trim[1], f64::NAN, trim[3]],
        [trim[0], trim[1], trim[2], f64::INFINITY],
        [1.0 + 1e-12, 0.0, 0.0, 0.0],
    ];
    for u in bad {
        assert!(!throttles_in_range(&u), "{u:?}");
        for kind in ModelKind::ALL {
            let model = build(kind, &af, &start, &ModelOptions::default());
            let mut sim = Simulator::new(model, 0.001).expect("a simulator");
            let e = sim.step(&u).expect_err("refused").to_string();
            assert!(e.contains("in [0, 1]"), "{kind}: {e}");
            assert_eq!(sim.steps(), 0, "{kind}: stepped");
            assert_eq!(sim.state(), start, "{kind}: moved");
        }
        for kind in [ModelKind::Rapier, ModelKind::Full] {
            let vehicles = ["a", "b"].map(|name| VehicleSpec {
                name: name.into(),
                airframe: af.clone(),
                initial: State::at_rest(Vector3::new(
                    if name == "a" { 0.0 } else { 5.0 },
                    0.0,
                    1.0,
                )),
            });
            let mut w =
                World::new(kind, &vehicles, &[], &WorldOptions::default()).expect("a world");
            for e in [
                w.step(0.0, &[trim, u], 0.001).expect_err("refused"),
                w.step_n(0.0, &[trim, u], 0.001, 10).expect_err("refused"),
            ] {
                assert!(e.to_string().contains("vehicle 'b'"), "{kind}: {e}");
            }
            assert_eq!(w.state(0), Some(vehicles[0].initial), "{kind}: moved");
        }
    }
    // The bounds themselves are throttles.
    for u in [[0.0; 4], [1.0; 4], trim] {
        assert!(throttles_in_range(&u));
    }
}

#[test]
fn sizes_from_the_user_are_bounded_before_anything_is_held() {
    // Issue 30, bounded memory. (1) A run kept in memory (Scenario::simulate, Python's
    // run_scenario) that would hold more than MAX_SAMPLES_HELD samples is refused before it
    // runs: hover for 2,000 s sampled every 1 ms on four models is 8e6 samples (about 2.4 GB),
    // under the step limit, and was held whole.
    use quadsim::scenario::{Overrides, Scenario, MAX_SAMPLES_HELD};
    let long = Overrides {
        duration_s: Some(2000.0),
        sample_s: Some(0.001),
        ..Overrides::default()
    };
    let sc = Scenario::builtin("hover", &long).expect("valid");
    assert!(sc.samples_held() > MAX_SAMPLES_HELD as f64);
    let e = sc.simulate().map(|_| ()).expect_err("refused").to_string();
    assert!(
        e.contains("duration_s") && e.contains("samples in memory"),
        "{e}"
    );
    // The same run at 0.1 s samples holds 80,004 and is not refused by the check.
    let sparse = Overrides {
        duration_s: Some(2000.0),
        sample_s: Some(0.1),
        ..Overrides::default()
    };
    let sc = Scenario::builtin("hover", &sparse).expect("valid");
    assert!(sc.check_samples_held().is_ok());

    // (2) The text files a user gives are read with a bound (16 MiB): a valid scenario, sweep,
    // URDF and column map each padded past it with a comment are refused by name, where
    // before they were read whole and accepted.
    let dir = scratch("text_bounds");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let pad = |comment: &str| format!("{comment}{}\n", "x".repeat(17 << 20));
    let scenario = dir.join("big.toml");
    std::fs::write(
        &scenario,
        format!(
            "{}{}",
            std::fs::read_to_string(
                std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/hover.toml"),
            )
            .expect("hover"),
            pad("# ")
        ),
    )
    .expect("write");
    let e = Scenario::load(&scenario)
        .map(|_| ())
        .expect_err("refused")
        .to_string();
    assert!(
        e.contains("big.toml") && e.contains("larger than 16 MiB"),
        "{e}"
    );
    let sweep = dir.join("big_sweep.toml");
    std::fs::write(
        &sweep,
        format!(
            "scenario = \"hover\"\nruns = 2\nseed = 1\n\n[[vary]]\nparameter = \"airframe.mass_scale\"\ndistribution = {{ uniform = {{ min = 0.9, max = 1.1 }} }}\n{}",
            pad("# ")
        ),
    )
    .expect("write");
    let e = quadsim::sweep::Sweep::load(&sweep)
        .map(|_| ())
        .expect_err("refused")
        .to_string();
    assert!(
        e.contains("big_sweep.toml") && e.contains("larger than 16 MiB"),
        "{e}"
    );
    let urdf = dir.join("big.urdf");
    std::fs::write(
        &urdf,
        reference_urdf(|t| format!("{t}<!-- {} -->\n", pad(""))),
    )
    .expect("write");
    let e = quadsim::airframe::Airframe::from_urdf(&urdf)
        .map(|_| ())
        .expect_err("refused")
        .to_string();
    assert!(
        e.contains("big.urdf") && e.contains("larger than 16 MiB"),
        "{e}"
    );
    let map = dir.join("big_map.toml");
    std::fs::write(&map, pad("# ")).expect("write");
    let e = quadsim::flightlog::CsvMap::read(&map)
        .map(|_| ())
        .expect_err("refused")
        .to_string();
    assert!(e.contains("larger than 16 MiB"), "{e}");

    // (3) A sweep built by hand in the library with an empty grid axis, a zero stride or an
    // empty choice is refused by draw (it divided by zero, or indexed an empty list).
    use quadsim::sweep::{Distribution, Parameter, Sweep, Values};
    let base = Sweep::load(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sweeps/hover_step_robustness.toml"),
    )
    .expect("a sweep");
    for values in [
        Values::Grid {
            values: vec![],
            stride: 1,
        },
        Values::Grid {
            values: vec![1.0],
            stride: 0,
        },
        Values::Drawn(Distribution::Choice(vec![])),
    ] {
        let mut s = base.clone();
        s.vary = vec![("airframe.mass_scale".into(), Parameter::MassScale, values)];
        s.targets = vec![None];
        let e = s.draw(3).map(|_| ()).expect_err("refused").to_string();
        assert!(e.contains("airframe.mass_scale"), "{e}");
    }
}
