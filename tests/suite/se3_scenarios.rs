//! The SE(3) controller in scenario files: `kind = "se3"` with a `[trajectory]` table, the
//! built-in `minsnap_race` tracked within its bound and better than the PID and the LQR on
//! the same trajectory, and bad tables refused by key with nothing written.

use crate::common::assert_refused;
use quadsim::control::LqrOptions;
use quadsim::models::ModelKind;
use quadsim::scenario::{ControllerChoice, Overrides, Scenario};

/// The closed-loop RMS and largest position error along the trajectory, and the peak speed,
/// of each model of `sc`.
fn tracking(sc: &Scenario) -> Vec<(ModelKind, f64, f64, f64)> {
    let out = sc.simulate().expect("runs");
    out.runs
        .iter()
        .zip(&out.trajectories)
        .map(|(r, t)| {
            let m = r.metrics.expect("closed loop");
            let speed = t
                .samples
                .iter()
                .map(|s| s.state.velocity_body_mps.norm())
                .fold(0.0, f64::max);
            (
                r.summary.model,
                m.path_rms_error_m.expect("a trajectory"),
                m.path_max_error_m.expect("a trajectory"),
                speed,
            )
        })
        .collect()
}

#[test]
fn minsnap_race_is_tracked_within_5_cm_at_3_m_per_s_and_better_than_the_pid_and_the_lqr() {
    // The built-in race, seven waypoints on the reference airframe, SE(3) at 500 Hz with its
    // flatness feed-forward: at least 3 m/s at its fastest (measured 3.54), within 5 cm RMS
    // along the trajectory (issue 34's bound; measured 0.18 cm, 0.37 at worst, with the
    // inflow fed forward) on full and rapier. The PID and the LQR fly the same trajectory
    // (its position, velocity and acceleration fed forward as they take them) at 250 Hz:
    // ten times the error at least (measured 19.9 and 13.0 cm, 70 times), since neither feeds the
    // trajectory's jerk and snap forward and the LQR is designed about hover.
    let overrides = Overrides {
        models: Some(vec![ModelKind::Full, ModelKind::Rapier]),
        ..Overrides::default()
    };
    let sc = Scenario::builtin("minsnap_race", &overrides).expect("built in");
    let se3 = tracking(&sc);
    for (model, rms, worst, speed) in &se3 {
        assert!(*speed >= 3.0, "{model}: {speed} m/s");
        assert!(
            *rms <= 0.05 && *worst <= 0.10,
            "{model}: {rms} m RMS, {worst} at worst"
        );
    }
    for other in ["pid", "lqr"] {
        let alt = crate::common::under_pid_or_lqr(&sc, other);
        for ((model, rms, ..), (_, rms_se3, ..)) in tracking(&alt).iter().zip(&se3) {
            assert!(
                *rms > 10.0 * rms_se3,
                "{other} on {model}: {rms} against SE(3)'s {rms_se3}"
            );
        }
    }
}

#[test]
fn bad_trajectory_and_se3_tables_are_refused_by_key() {
    let se3 = "[controller]\nkind = \"se3\"\nperiod_s = 0.002\n";
    let line = "waypoints_m = [[0.0, 0.0, 10.0], [1.0, 0.0, 10.0]]\n";
    let cases: Vec<(String, &str)> = vec![
        (format!("[trajectory]\n{line}speed_mps = 1.0\n"), "trajectory: needs a [controller]"),
        (format!("{se3}[trajectory]\nwaypoints_m = [[0.0, 0.0, 10.0]]\nspeed_mps = 1.0\n"), "trajectory.waypoints_m: needs 2 to 200"),
        (format!("{se3}[trajectory]\n{line}times_s = [0.0, 0.0]\n"), "trajectory.times_s[1]: must be after"),
        (format!("{se3}[trajectory]\n{line}"), "give exactly one of times_s"),
        (format!("{se3}[trajectory]\n{line}speed_mps = 1.0\ntimes_s = [0.0, 1.0]\n"), "give exactly one of times_s"),
        (format!("{se3}[trajectory]\nwaypoints_m = [[0.0, 0.0, 10.0], [0.0, 0.0, 10.0]]\nspeed_mps = 1.0\n"), "trajectory.waypoints_m[1]: repeats"),
        (format!("{se3}[trajectory]\n{line}speed_mps = 1.0\norder = 8\n"), "trajectory.order"),
        (format!("{se3}[trajectory]\n{line}speed_mps = 1.0\nyaw_rad = [0.0]\n"), "trajectory.yaw_rad"),
        (format!("{se3}[controller.path]\nshape = \"circle\"\nstart_s = 0.0\nradius_m = 1.0\nperiod_s = 4.0\n[trajectory]\n{line}speed_mps = 1.0\n"), "not both"),
        (format!("{se3}[controller.se3]\nkp_att_per_s2 = -1.0\n"), "controller.se3.kp_att_per_s2"),
        (format!("{se3}[controller.se3]\nkp_pos = 1.0\n"), "unknown field"),
        (format!("{se3}[controller.pid]\naltitude_kp_per_s = 1.0\n"), "controller.pid: belongs to kind = \"cascaded_pid\""),
        ("[controller]\nkind = \"lqr\"\n[controller.se3]\n".to_string(), "controller.se3: belongs to kind = \"se3\""),
        (format!("{se3}[[controller.setpoint]]\nat_s = 0.05\nland = true\n"), "landing is the cascaded PID's"),
    ];
    let cases: Vec<(&str, &str)> = cases.iter().map(|(t, n)| (t.as_str(), *n)).collect();
    assert_refused("se3_refused", &cases);
}

#[test]
fn the_lqr_warns_when_its_reference_tilts_past_its_linearisation() {
    // The LQR is designed about hover: a trajectory whose flatness asks for more than the
    // 30° the small-angle models describe gets a warning naming the tilt; the race (20° at
    // most) and the SE(3) controller on the fast one get none.
    let fast = "description = \"fast\"\nduration_s = 0.1\nairframe = \"crazyflie\"\ninitial_position_m = [0.0, 0.0, 1.0]\n[controller]\nkind = \"KIND\"\nperiod_s = 0.002\n[trajectory]\nwaypoints_m = [[0.0, 0.0, 1.0], [1.0, 0.5, 1.0], [2.0, 0.0, 1.0], [1.0, -0.5, 1.0], [0.0, 0.0, 1.0]]\nspeed_mps = 1.5\n";
    let warned = |text: &str| -> Vec<String> {
        let sc = Scenario::parse(text, "fast.toml").expect("parses");
        sc.prepare()
            .expect("prepares")
            .warnings
            .into_iter()
            .filter(|w| w.contains("designed about hover"))
            .collect()
    };
    let lqr = warned(&fast.replace("KIND", "lqr"));
    assert_eq!(lqr.len(), 1, "{lqr:?}");
    assert!(lqr[0].contains("past the 30°"), "{}", lqr[0]);
    assert!(warned(&fast.replace("KIND", "se3")).is_empty());
    let mut race = Scenario::builtin("minsnap_race", &Overrides::default()).expect("built in");
    race.controller.as_mut().expect("a controller").choice =
        ControllerChoice::Lqr(LqrOptions::default());
    race.run.duration_s = 0.1;
    let w = race.prepare().expect("prepares").warnings;
    assert!(
        !w.iter().any(|w| w.contains("designed about hover")),
        "{w:?}"
    );
}
