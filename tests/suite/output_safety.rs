//! Output sets under stress: Ctrl-C leaves the previous set and no temporary file, concurrent
//! runs into one folder never mix their sets, and a symlink planted at an output name is
//! replaced, not written through.

use crate::common::{files_in, scenario_cmd, scratch, text};
use crate::hostile_input::reference_urdf;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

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
    use quadsim::sweep::{Distribution, Parameter, Sweep, Values, Varied};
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
        s.vary = vec![Varied {
            name: "airframe.mass_scale".into(),
            parameter: Parameter::MassScale,
            vehicle: None,
            values,
        }];
        let e = s.draw(3).map(|_| ()).expect_err("refused").to_string();
        assert!(e.contains("airframe.mass_scale"), "{e}");
    }
}
