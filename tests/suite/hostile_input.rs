//! Input tried as a careless or hostile user would: each case must end in a clear error (or a
//! warning, where a user may mean it), a non-zero exit status, no panic or abort, and no
//! output file; and the outputs that are written are safe and whole.

use crate::common::{files_in, model_path, scenario_cmd, scratch, text};
use std::path::Path;
use std::process::Command;

/// Writes `body` to `dir/name` and returns the path as a string.
fn fixture(dir: &Path, name: &str, body: &str) -> String {
    std::fs::create_dir_all(dir).expect("mkdir");
    let p = dir.join(name);
    std::fs::write(&p, body).expect("write fixture");
    p.to_str().expect("utf-8").to_string()
}

/// The reference airframe's text, changed by `edit`.
pub(crate) fn reference_urdf(edit: impl Fn(String) -> String) -> String {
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
