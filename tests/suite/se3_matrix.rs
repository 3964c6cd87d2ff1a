//! The SE(3) controller on every built-in airframe × full and rapier × still air, wind and
//! noisy sensors, on `figure8_fast` scaled to the airframe.

use quadsim::airframe::{Airframe, BuiltinAirframe};
use quadsim::scenario::Scenario;

/// The conditions: still air, a steady 2 m/s wind along x, and `noisy_hover_step`'s IMU and
/// motion-capture noise with a 4 ms latency.
const CONDITIONS: [(&str, &str); 3] = [
    ("still", ""),
    ("wind", "[wind]\nvelocity_earth_mps = [2.0, 0.0, 0.0]\n"),
    (
        "sensors",
        "[sensors]\nseed = 7\nlatency_s = 0.004\n[sensors.imu]\ngyro_noise_density_radps_per_sqrt_hz = 1.6e-4\naccel_noise_density_mps2_per_sqrt_hz = 2.0e-3\ngyro_bias_random_walk_radps2_per_sqrt_hz = 1.0e-5\naccel_bias_random_walk_mps3_per_sqrt_hz = 1.0e-4\n[sensors.pose]\nposition_noise_std_m = 0.001\nattitude_noise_std_rad = 0.002\n",
    ),
];

/// `figure8_fast` for `name`, Froude-scaled by its arm against the Crazyflie's 43 mm (at least
/// 1): lengths times `s`, times times `√s`, so that every airframe is asked the same
/// accelerations, hence the same tilts, at rates `1/√s` as fast. Returns the scenario text and
/// `s`.
fn scaled_figure8(name: &str, af: &Airframe, extra: &str) -> (String, f64) {
    let arm_m = af
        .rotors
        .iter()
        .map(|r| r.position_body_m.xy().norm())
        .fold(0.0, f64::max);
    let s = (arm_m / 0.043).max(1.0);
    let file: toml::Table = toml::from_str(include_str!("../../scenarios/figure8_fast.toml"))
        .expect("the built-in parses");
    let trajectory = file["trajectory"].as_table().expect("a [trajectory]");
    let floats = |v: &toml::Value| v.as_float().expect("a number");
    let points: Vec<String> = trajectory["waypoints_m"]
        .as_array()
        .expect("waypoints")
        .iter()
        .map(|p| {
            let p: Vec<String> = p
                .as_array()
                .expect("a point")
                .iter()
                .map(|x| format!("{:?}", floats(x) * s))
                .collect();
            format!("[{}]", p.join(", "))
        })
        .collect();
    let times: Vec<f64> = trajectory["times_s"]
        .as_array()
        .expect("times")
        .iter()
        .map(|t| 1.0 + (floats(t) - 1.0) * s.sqrt())
        .collect();
    let end = times.last().copied().expect("times");
    let text = format!(
        "description = \"figure8_fast x{s:.2} on {name}\"\nairframe = \"{name}\"\nmodels = [\"full\", \"rapier\"]\nduration_s = {:?}\ndt_s = 0.001\nsample_s = 0.01\ninitial_position_m = [0.0, 0.0, {s:?}]\n{extra}[controller]\nkind = \"se3\"\nperiod_s = 0.002\n[trajectory]\nwaypoints_m = [{}]\ntimes_s = {times:?}\n",
        (end + 2.0).ceil(),
        points.join(", "),
    );
    (text, s)
}

#[test]
fn figure8_fast_scaled_holds_on_every_airframe_model_wind_and_sensors() {
    // Each cell holds its bound, scaled with the course (s, 1 to 4.9):
    // - still air within 2 cm·s RMS (issue 34's bound for the Crazyflie; measured 0.002 to
    //   0.21 cm·s, the largest on the Crazyflie with its 72 ms motor lag);
    // - with the noisy sensors within 2 cm·s (the noise and 4 ms latency add 0.5 to 2 cm:
    //   measured 0.40 to 0.79 cm·s);
    // - in a steady 2 m/s wind within 10 cm·s, 5% of the course's half-width: the SE(3)
    //   controller has no integral action (RotorPy's has none either), so the wind's drag
    //   stands as a steady offset, `drag / (m k_p)`: on the Crazyflie Σ k_d ω_hover · 2 m/s /
    //   (0.03 kg · 6.5/s²) = 6.8 cm, measured 7.7 cm RMS with the course's own error (the
    //   largest, in cm·s; brushless and thrust-mapped airframes without rotor drag: 0.1 cm).
    // And no run stops early, no throttle saturates for more than 0.1 s, and nothing is
    // warned about (no airframe is asked past its thrust).
    let mut cells = 0;
    for name in BuiltinAirframe::names() {
        let af = Airframe::builtin(name).expect("built in");
        for (condition, extra) in CONDITIONS {
            let (text, s) = scaled_figure8(name, &af, extra);
            let sc = Scenario::parse(&text, "matrix.toml").expect("parses");
            let prepared = sc.prepare().expect("prepares");
            assert!(
                prepared.warnings.is_empty(),
                "{name} {condition}: {:?}",
                prepared.warnings
            );
            let bound = match condition {
                "wind" => 0.10 * s,
                _ => 0.02 * s,
            };
            let out = sc.simulate().expect("runs");
            for (r, t) in out.runs.iter().zip(&out.trajectories) {
                let m = r.metrics.expect("closed loop");
                let rms = m.path_rms_error_m.expect("a trajectory");
                let model = r.summary.model;
                assert!(
                    t.stopped.is_none(),
                    "{name} {condition} {model}: {:?}",
                    t.stopped
                );
                assert!(
                    rms <= bound,
                    "{name} {condition} {model}: {rms} m RMS against {bound} (x{s:.2})"
                );
                assert!(
                    m.saturated_s <= 0.1,
                    "{name} {condition} {model}: saturated {} s",
                    m.saturated_s
                );
                cells += 1;
            }
        }
    }
    assert_eq!(cells, BuiltinAirframe::names().count() * 3 * 2);
}
