//! Bad airframes get clear errors, never a panic: each error names the file and the field.

use quadsim::airframe::{Airframe, AirframeError};
use std::path::Path;

const FILE: &str = "models/broken.urdf";

/// The reference airframe's text with one substitution.
fn reference_with(from: &str, to: &str) -> String {
    let text =
        std::fs::read_to_string(crate::common::model_path("quadrotor.urdf")).expect("readable");
    assert!(
        text.contains(from),
        "fixture text '{from}' is in the reference airframe"
    );
    text.replacen(from, to, 1)
}

fn refuse(text: &str) -> (AirframeError, String) {
    let err = Airframe::from_urdf_str(text, Path::new(FILE)).expect_err("must be refused");
    let msg = err.to_string();
    assert!(msg.starts_with(FILE), "error names the file: {msg}");
    (err, msg)
}

#[test]
fn malformed_xml_names_line_and_column() {
    let (err, msg) = refuse("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
    assert!(matches!(err, AirframeError::Xml { line: 3, .. }), "{msg}");
    assert!(msg.contains("malformed XML"), "{msg}");
}

#[test]
fn no_inertial_is_refused() {
    let text = reference_with(
        "<inertial>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <mass value=\"1.2\"/>\n      <inertia ixx=\"0.0105\" ixy=\"0\" ixz=\"0\" iyy=\"0.0175\" iyz=\"0\" izz=\"0.026\"/>\n    </inertial>",
        "",
    );
    let (err, msg) = refuse(&text);
    assert!(matches!(err, AirframeError::NoInertial { .. }), "{msg}");
    assert!(msg.contains("<inertial>"), "{msg}");
}

#[test]
fn non_positive_mass_is_refused() {
    for (value, needle) in [("0", "total mass must be > 0"), ("-1.2", "must be >= 0")] {
        let text = reference_with(
            "<mass value=\"1.2\"/>",
            &format!("<mass value=\"{value}\"/>"),
        );
        let text = if value == "0" {
            text.replace(
                "ixx=\"0.0105\" ixy=\"0\" ixz=\"0\" iyy=\"0.0175\" iyz=\"0\" izz=\"0.026\"",
                "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"",
            )
        } else {
            text
        };
        let (_, msg) = refuse(&text);
        assert!(
            msg.contains("mass value") && msg.contains(needle),
            "mass {value}: {msg}"
        );
    }
}

#[test]
fn unphysical_inertia_is_refused() {
    for (inertia, needle) in [
        (
            "ixx=\"-0.0105\" ixy=\"0\" ixz=\"0\" iyy=\"0.0175\" iyz=\"0\" izz=\"0.026\"",
            "not positive definite",
        ),
        (
            "ixx=\"0.01\" ixy=\"0.02\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.026\"",
            "not positive definite",
        ),
        (
            "ixx=\"0.0105\" ixy=\"0\" ixz=\"0\" iyy=\"0.0175\" iyz=\"0\" izz=\"0.05\"",
            "triangle inequality",
        ),
    ] {
        let text = reference_with(
            "ixx=\"0.0105\" ixy=\"0\" ixz=\"0\" iyy=\"0.0175\" iyz=\"0\" izz=\"0.026\"",
            inertia,
        );
        let (_, msg) = refuse(&text);
        assert!(
            msg.contains("link 'base_link' <inertial> <inertia>") && msg.contains(needle),
            "{inertia}: {msg}"
        );
    }
}

#[test]
fn nan_is_refused_wherever_it_appears() {
    for (from, to, field) in [
        (
            "<mass value=\"1.2\"/>",
            "<mass value=\"NaN\"/>",
            "<mass value>",
        ),
        ("izz=\"0.026\"", "izz=\"nan\"", "<inertia>"),
        (
            "<origin xyz=\"-0.16 -0.12 0\"",
            "<origin xyz=\"-0.16 NaN 0\"",
            "joint 'rotor1_joint' <origin xyz>",
        ),
        (
            "thrust_per_throttle_n=\"8.0\"",
            "thrust_per_throttle_n=\"NaN\"",
            "thrust_per_throttle_n",
        ),
        (
            "<sphere radius=\"0.01\"/>",
            "<sphere radius=\"inf\"/>",
            "<sphere radius>",
        ),
    ] {
        let (_, msg) = refuse(&reference_with(from, to));
        assert!(msg.contains(field) && msg.contains("finite"), "{to}: {msg}");
    }
}

#[test]
fn missing_or_bad_rotors_are_refused() {
    let text =
        std::fs::read_to_string(crate::common::model_path("quadrotor.urdf")).expect("readable");
    let no_rotors: String = text
        .lines()
        .filter(|l| !l.contains("<quadsim_rotor"))
        .collect::<Vec<_>>()
        .join("\n");
    let (err, msg) = refuse(&no_rotors);
    assert!(matches!(err, AirframeError::NoRotors { .. }), "{msg}");
    let three: String = text
        .lines()
        .filter(|l| !l.contains("number=\"4\""))
        .collect::<Vec<_>>()
        .join("\n");
    let (_, msg) = refuse(&three);
    assert!(msg.contains("missing [4]"), "{msg}");
    let (_, msg) = refuse(&reference_with("spin=\"ccw\"", "spin=\"left\""));
    assert!(
        msg.contains("spin") && msg.contains("'cw' or 'ccw'"),
        "{msg}"
    );
    let (_, msg) = refuse(&reference_with(
        "link=\"rotor1\" number=\"1\"",
        "link=\"rotor9\" number=\"1\"",
    ));
    assert!(msg.contains("rotor9"), "{msg}");
    let (_, msg) = refuse(&reference_with(
        "number=\"1\" spin",
        "number=\"1\" colour=\"red\" spin",
    ));
    assert!(
        msg.contains("colour") && msg.contains("not a known attribute"),
        "{msg}"
    );
}

#[test]
fn bad_command_maps_are_refused_and_a_good_one_reads() {
    let rotor1 = "number=\"1\" spin";
    for (attrs, needle) in [
        (
            "pwm_thrust_coeffs_n=\"0.1 0.2 0.3\"",
            "pwm_thrust_coeffs_n: must be four numbers c0 c1 c2 c3, got 3",
        ),
        (
            "pwm_thrust_coeffs_n=\"0.1 0.2 x 0.4\"",
            "must be four numbers c0 c1 c2 c3 (N, N/V, N/V², N/V³), got '0.1 0.2 x 0.4'",
        ),
        (
            "pwm_thrust_coeffs_n=\"0.1 0.2 NaN 0.4\"",
            "the coefficients must be finite",
        ),
        (
            "pwm_thrust_coeffs_n=\"0 1 0 0\" pwm_full_scale=\"0\"",
            "pwm_full_scale finite and > 0",
        ),
        (
            "pwm_full_scale=\"255\"",
            "pwm_full_scale: needs pwm_thrust_coeffs_n",
        ),
    ] {
        let (_, msg) = refuse(&reference_with(
            rotor1,
            &format!("number=\"1\" {attrs} spin"),
        ));
        assert!(msg.contains(needle), "{attrs}: {msg}");
    }
    // A map of 1 N/V: v = 4 V x 32768 / 65536 = 2 V gives 2 N, a quarter of f_tδ = 8 N.
    let text = reference_with(
        rotor1,
        "number=\"1\" pwm_thrust_coeffs_n=\"0 1 0 0\" pwm_full_scale=\"65536\" spin",
    );
    let af = Airframe::from_urdf_str(&text, Path::new(FILE)).expect("reads");
    assert_eq!(af.rotors[0].throttle_of_command(32768.0, 4.0), Some(0.25));
    assert_eq!(af.rotors[1].throttle_of_command(32768.0, 4.0), None);
}

#[test]
fn moving_joints_and_missing_files_are_refused() {
    let (_, msg) = refuse(&reference_with(
        "name=\"rotor1_joint\" type=\"fixed\"",
        "name=\"rotor1_joint\" type=\"continuous\"",
    ));
    assert!(
        msg.contains("joint 'rotor1_joint' type") && msg.contains("only fixed joints"),
        "{msg}"
    );
    let err =
        Airframe::from_urdf(Path::new("models/does_not_exist.urdf")).expect_err("missing file");
    assert!(
        matches!(err, AirframeError::Io { .. }) && err.to_string().contains("does_not_exist.urdf"),
        "{err}"
    );
}
