//! Built-ins and names: every file of scenarios/ and models/ is built into the binary, a built-
//! in airframe flies by name from any folder, and a scenario word means the same to every
//! command.

use crate::common::{files_in, read_csv, scratch, text};
use quadsim::scenario::Scenario;
use std::path::{Path, PathBuf};

#[test]
fn every_file_of_scenarios_and_models_is_built_into_the_binary() {
    // The binary carries the built-ins (include_str!): a file added to scenarios/ or models/
    // and not to the lists in src/scenario/builtin.rs would silently be missing from it.
    let stems = |dir: &str, ext: &str| {
        let mut v: Vec<String> = std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join(dir))
            .expect("readable")
            .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
            .filter(|n| n.ends_with(ext))
            .collect();
        v.sort();
        v
    };
    let scenarios: Vec<String> = stems("scenarios", ".toml")
        .iter()
        .map(|n| n.trim_end_matches(".toml").to_string())
        .collect();
    assert_eq!(scenarios, Scenario::builtin_names());
    // Every .urdf under models/ (its subfolders too) is built in under its stem.
    let mut on_disk: Vec<String> = Vec::new();
    let mut folders = vec![PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("models")];
    while let Some(dir) = folders.pop() {
        for entry in std::fs::read_dir(&dir).expect("models/ readable") {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                folders.push(path);
            } else if path.extension().is_some_and(|e| e == "urdf") {
                let rel = path
                    .strip_prefix(env!("CARGO_MANIFEST_DIR"))
                    .expect("inside");
                on_disk.push(rel.to_string_lossy().into_owned());
            }
        }
    }
    on_disk.sort();
    let mut built_in: Vec<String> = quadsim::airframe::BUILTIN_AIRFRAMES
        .iter()
        .map(|b| b.path.to_string())
        .collect();
    built_in.sort();
    assert_eq!(on_disk, built_in);
    // Reached by their stems, and each embedded text is the file's, byte for byte.
    for b in quadsim::airframe::BUILTIN_AIRFRAMES {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(b.path);
        assert_eq!(path.file_stem().and_then(|s| s.to_str()), Some(b.name));
        let text = std::fs::read_to_string(&path).expect("readable");
        assert_eq!(text, b.urdf, "{}", b.path);
    }
}

#[test]
fn a_builtin_airframe_is_flown_by_name_from_any_folder() {
    // `--airframe cf2x` names the built-in gym-pybullet-drones file, from a folder that has
    // no models/ (the binary carries it); an unknown name is an error that lists the known
    // ones and writes nothing.
    let dir = scratch("builtin_airframe");
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let out = dir.join("out");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_scenario"))
        .args([
            "hover",
            "--airframe",
            "cf2x",
            "--duration",
            "1",
            "--models",
            "full",
        ])
        .args(["--quiet", "--out", out.to_str().expect("utf-8")])
        .current_dir(&dir)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let summary = std::fs::read_to_string(out.join("hover.summary.md")).expect("summary");
    assert!(
        summary.contains("models/gym-pybullet-drones/cf2x.urdf (built in)"),
        "{summary}"
    );
    // Hover trim holds the cf2x where it started: the last row's z is the start's 10 m, to
    // the rounding of its trim over 1000 steps (far below a millimetre).
    let (header, rows) = read_csv(&out.join("hover.csv"));
    let z = header.iter().position(|h| h == "z").expect("z column");
    let last: f64 = rows.last().expect("rows")[z].parse().expect("number");
    assert!((last - 10.0).abs() < 1e-6, "z {last}");
    // The same name in a scenario file.
    std::fs::write(
        dir.join("named.toml"),
        "airframe = \"cf2x\"\nduration_s = 1.0\nmodels = [\"full\"]\n",
    )
    .expect("writes");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_scenario"))
        .args([
            "named.toml",
            "--quiet",
            "--out",
            out.to_str().expect("utf-8"),
        ])
        .current_dir(&dir)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let summary = std::fs::read_to_string(out.join("named.summary.md")).expect("summary");
    assert!(summary.contains("cf2x.urdf (built in)"), "{summary}");
    let bad = dir.join("bad");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_scenario"))
        .args(["hover", "--airframe", "cf3x", "--quiet", "--out"])
        .arg(&bad)
        .current_dir(&dir)
        .output()
        .expect("runs");
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(err.contains("cf3x") && err.contains("cf2x"), "{err}");
    assert!(
        !bad.exists() || files_in(&bad).is_empty(),
        "nothing written"
    );
}

#[test]
fn a_scenario_word_means_the_same_to_every_command() {
    // Issue 30: `scenario` tried a file first and `design`, a sweep's base and Python the
    // built-in first, so a file named like a built-in meant different things to each. One
    // rule now (Scenario::resolve): a word with `.toml` or a path separator is a file; else a
    // built-in's name is the built-in; else a file of that name; else refused. Here, in a
    // folder whose files `lqr_hover_step` and `mine` are not scenarios, every command must
    // take `lqr_hover_step` for the built-in (and so succeed), and `./lqr_hover_step` and
    // `mine` for the files (and so fail, naming them).
    let dir = scratch("scenario_word");
    std::fs::create_dir_all(&dir).expect("mkdir");
    for name in ["lqr_hover_step", "mine"] {
        std::fs::write(dir.join(name), "this is not a scenario [\n").expect("write");
    }
    std::fs::write(
        dir.join("sweep.toml"),
        "scenario = \"lqr_hover_step\"\nruns = 2\nseed = 1\nmodels = [\"linear\"]\n\n\
         [[vary]]\nparameter = \"airframe.mass_scale\"\n\
         distribution = { uniform = { min = 0.99, max = 1.01 } }\n",
    )
    .expect("write");
    let run = |bin: &str, args: &[&str]| {
        std::process::Command::new(bin)
            .args(args)
            .current_dir(&dir)
            .output()
            .expect("runs")
    };
    let scenario = env!("CARGO_BIN_EXE_scenario");
    let quick = [
        "--duration",
        "0.2",
        "--models",
        "linear",
        "--quiet",
        "--out",
        "out",
    ];
    let with = |word: &'static str| -> Vec<&str> {
        let mut v = vec![word];
        v.extend(quick);
        v
    };
    for (bin, args) in [
        (scenario, with("lqr_hover_step")),
        (
            scenario,
            vec![
                "design",
                "lqr",
                "--scenario",
                "lqr_hover_step",
                "--out",
                "design",
            ],
        ),
        (
            env!("CARGO_BIN_EXE_sweep"),
            vec!["sweep.toml", "--quiet", "--out", "sweep_out"],
        ),
    ] {
        let o = run(bin, &args);
        assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    }
    for (word, needle) in [
        ("./lqr_hover_step", "lqr_hover_step"),
        ("mine", "mine"),
        ("no_such_thing", "unknown scenario 'no_such_thing'"),
    ] {
        for args in [
            with(word),
            vec!["design", "lqr", "--scenario", word, "--out", "design"],
        ] {
            let o = run(scenario, &args);
            let err = text(&o.stderr);
            assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
            assert!(err.contains(needle), "{args:?}: {err}");
        }
    }
}
