//! Aggressive flight under the SE(3) controller: `figure8_fast` on the Crazyflie with its
//! motor lag within 2 cm on full and rapier, what each of its feed-forwards is worth, the PID
//! and the LQR on the same course; `flip`, a loop that rolls the racer through a full turn and
//! brings it back to its start; and the warnings when a controller or an airframe cannot fly
//! the reference asked.

use quadsim::models::ModelKind;
use quadsim::scenario::{ControllerChoice, Overrides, Scenario};
use quadsim::sim::Trajectory;

fn both_models() -> Overrides {
    Overrides {
        models: Some(vec![ModelKind::Full, ModelKind::Rapier]),
        ..Overrides::default()
    }
}

/// Each model's run of `sc`: its RMS position error along the trajectory, m, and its samples.
fn flown(sc: &Scenario) -> Vec<(ModelKind, f64, Trajectory)> {
    let out = sc.simulate().expect("runs");
    out.runs
        .iter()
        .zip(out.trajectories)
        .map(|(r, t)| {
            let m = r.metrics.expect("closed loop");
            assert!(t.stopped.is_none(), "{:?}", t.stopped);
            (
                r.summary.model,
                m.path_rms_error_m.expect("a trajectory"),
                t,
            )
        })
        .collect()
}

/// `sc` with its SE(3) gains changed by `f`.
fn with_se3(sc: &Scenario, f: impl Fn(&mut quadsim::control::Se3Gains)) -> Scenario {
    let mut alt = sc.clone();
    let plan = alt.controller.as_mut().expect("a controller");
    if let ControllerChoice::Se3(g) = &mut plan.choice {
        f(g);
    }
    alt
}

#[test]
fn figure8_fast_holds_the_crazyflie_within_2_cm_through_its_motor_lag() {
    // The Crazyflie (72 ms motor lag, rotor drag, inflow) on two laps of a 4 m figure-8 at
    // 2.0 m/s average (3.0 at its fastest): within 2 cm RMS on full and rapier (issue 34's
    // bound; measured 0.21 cm on both).
    let sc = Scenario::builtin("figure8_fast", &both_models()).expect("built in");
    let se3 = flown(&sc);
    for (model, rms, _) in &se3 {
        assert!(*rms <= 0.02, "{model}: {rms} m");
    }
    let rms_full = se3[0].1;
    // Each feed-forward is worth its keep. Without the motor-lag compensation the attitude
    // loop waits on rotors that answer in 72 ms, not 20: more than twice the error (measured
    // 0.57 cm). Without the drag feed-forward the rotors' drag, 0.0066 N per m/s on a 0.03
    // kg vehicle, is met by the position loop alone: ten times the error at least (measured
    // 7.0 cm).
    let no_lag = flown(&with_se3(&sc, |g| g.motor_lag_compensation = false))[0].1;
    assert!(no_lag > 2.0 * rms_full, "{no_lag} against {rms_full}");
    let no_drag = flown(&with_se3(&sc, |g| g.rotor_drag_feed_forward = false))[0].1;
    assert!(no_drag > 10.0 * rms_full, "{no_drag} against {rms_full}");
    // The PID (tilt held within 20°) and the LQR (about hover) on the same course, the
    // trajectory's position, velocity and acceleration fed forward as they take them: ten
    // times the error at least (measured 33 and 26 cm), and each is warned about it.
    for which in ["pid", "lqr"] {
        let alt = crate::common::under_pid_or_lqr(&sc, which);
        let warnings = alt.prepare().expect("prepares").warnings;
        assert!(
            warnings
                .iter()
                .any(|w| w.contains("of tilt") || w.contains("max_tilt_deg")),
            "{which}: {warnings:?}"
        );
        for ((model, rms, _), (_, rms_se3, _)) in flown(&alt).iter().zip(&se3) {
            assert!(
                *rms > 10.0 * rms_se3,
                "{which} on {model}: {rms} against {rms_se3}"
            );
        }
    }
}

#[test]
fn flip_rolls_the_racer_through_a_full_turn_and_brings_it_back() {
    // A loop of 1 m radius at 4.4 m/s on the racer: the thrust axis turns once about body x,
    // so the roll rate integrates to one full turn, 2π (within 2%: the 10 ms samples'
    // trapezoids over a 1.4 s turn at 4.4 rad/s; measured 1.00001 turns), the vehicle passes
    // upside down (tilt past 170°; 178° measured, the top of a min-snap circle), and it comes
    // back to its start within 10 cm (issue 34's bound) on full and rapier, tracked within 2
    // cm RMS throughout (measured 0.18 and 0.12 cm).
    let sc = Scenario::builtin("flip", &both_models()).expect("built in");
    for (model, rms, t) in flown(&sc) {
        let s = &t.samples;
        let turns: f64 = s
            .windows(2)
            .map(|w| {
                0.5 * (w[0].state.rates_body_radps.x + w[1].state.rates_body_radps.x)
                    * (w[1].t_s - w[0].t_s)
            })
            .sum::<f64>()
            / std::f64::consts::TAU;
        assert!((turns - 1.0).abs() < 0.02, "{model}: {turns} turns");
        let tilt = s
            .iter()
            .map(|x| {
                let r = x.state.attitude.q_earth_body().to_rotation_matrix();
                r[(2, 2)].clamp(-1.0, 1.0).acos().to_degrees()
            })
            .fold(0.0, f64::max);
        assert!(tilt > 170.0, "{model}: {tilt}°");
        let end = s.last().expect("samples").state.position_earth_m;
        let back = (end - s[0].state.position_earth_m).norm();
        assert!(back < 0.10, "{model}: {back} m from its start");
        assert!(rms < 0.02, "{model}: {rms} m");
    }
}

#[test]
fn a_reference_the_controller_or_the_airframe_cannot_fly_is_warned_about() {
    // The loop asks for 178° of tilt and 2.9 g of thrust: the PID (max_tilt_deg = 20) and the
    // LQR (30° of small angles) are each warned, the SE(3) controller on the racer (thrust-
    // to-weight 4.2) not at all; on the Crazyflie (1.95) the thrust it asks is past what its
    // rotors give, and that is said with when.
    let sc = Scenario::builtin("flip", &Overrides::default()).expect("built in");
    let warned = |s: &Scenario| s.prepare().expect("prepares").warnings;
    assert!(warned(&sc).is_empty(), "{:?}", warned(&sc));
    let pid = warned(&crate::common::under_pid_or_lqr(&sc, "pid"));
    assert!(
        pid.iter().any(|w| w.contains("max_tilt_deg = 20°")),
        "{pid:?}"
    );
    let lqr = warned(&crate::common::under_pid_or_lqr(&sc, "lqr"));
    assert!(
        lqr.iter().any(|w| w.contains("designed about hover")),
        "{lqr:?}"
    );
    let text = include_str!("../../scenarios/flip.toml")
        .replace("airframe = \"racer\"", "airframe = \"crazyflie\"");
    let cf = Scenario::parse(&text, "flip.toml").expect("parses");
    let w = warned(&cf);
    assert!(
        w.iter()
            .any(|w| w.contains("N of thrust at t =") && w.contains("0.575 N")),
        "{w:?}"
    );
}

/// A sink that keeps nothing: the world's metrics are what the test reads.
struct Discard;

impl quadsim::scenario::WorldSink for Discard {
    fn sample(
        &mut self,
        _: ModelKind,
        _: usize,
        _: &quadsim::sim::Sample,
    ) -> Result<(), quadsim::sim::RunError> {
        Ok(())
    }
}

/// Three gym-pybullet-drones Crazyflies on figure-8s of waypoints 4 m by 1 m at 1.5 m/s, each
/// its own `[vehicle.trajectory]` under the SE(3) controller: `a` at 1 m, `b` 2 m beside it,
/// `c` 0.6 m above `a`; with gym-pybullet-drones' downwash or without.
fn three_figure_8s(downwash: bool) -> String {
    let course = |y: f64, z: f64| {
        let p: Vec<String> = [
            (0.0, 0.0),
            (1.0, 0.5),
            (2.0, 0.0),
            (1.0, -0.5),
            (0.0, 0.0),
            (-1.0, 0.5),
            (-2.0, 0.0),
            (-1.0, -0.5),
            (0.0, 0.0),
        ]
        .iter()
        .map(|(a, b)| format!("[{a:?}, {:?}, {z:?}]", b + y))
        .collect();
        format!(
            "[vehicle.trajectory]\nwaypoints_m = [{}]\nspeed_mps = 1.5\n",
            p.join(", ")
        )
    };
    let vehicle = |name: &str, airframe: &str, y: f64, z: f64| {
        format!(
            "[[vehicle]]\nname = \"{name}\"\nairframe = \"{airframe}\"\ninitial_position_m = [0.0, {y:?}, {z:?}]\n{}",
            course(y, z)
        )
    };
    format!(
        "description = \"three figure-8s\"\nduration_s = 9.0\nmodels = [\"rapier\", \"full\"]\n{}[controller]\nkind = \"se3\"\nperiod_s = 0.002\n{}{}{}",
        if downwash { "[downwash]\nmodel = \"gym-pybullet-drones\"\n" } else { "" },
        vehicle("a", "cf2p", 0.0, 1.0),
        vehicle("b", "cf2x", 2.0, 1.0),
        vehicle("c", "cf2x", 0.0, 1.6),
    )
}

#[test]
fn a_world_of_vehicles_flies_its_own_trajectories_and_the_one_beneath_feels_the_wake() {
    // Each vehicle flies its own trajectory in one world, on rapier and full. Without the
    // downwash each is within 2 cm RMS (measured 0.19 to 0.22 cm), as alone. With it, `a`
    // flies in `c`'s wake 0.6 m above: gym-pybullet-drones' push, about its weight, drives it
    // down, ten times the error at least (measured 6.5 cm, and 26 cm low at the end); `b`
    // and `c`, in no one's wake, fly as without it (within 5%: measured the same to 1e-4).
    let rms = |downwash: bool| -> Vec<Vec<f64>> {
        let sc = Scenario::parse(&three_figure_8s(downwash), "three.toml").expect("parses");
        let outcome = sc
            .prepare_world()
            .expect("prepares")
            .run(&mut Discard, quadsim::scenario::Hooks::default())
            .expect("runs");
        outcome
            .vehicles
            .iter()
            .map(|v| {
                v.metrics
                    .iter()
                    .map(|(_, m)| m.path_rms_error_m.expect("a trajectory"))
                    .collect()
            })
            .collect()
    };
    let (calm, wake) = (rms(false), rms(true));
    for (name, (calm, wake)) in ["a", "b", "c"].iter().zip(calm.iter().zip(&wake)) {
        for (c, w) in calm.iter().zip(wake) {
            assert!(*c <= 0.02, "{name} without downwash: {c} m");
            if *name == "a" {
                assert!(*w > 10.0 * c, "{name}: {w} in the wake against {c}");
            } else {
                assert!((w - c).abs() <= 0.05 * c, "{name}: {w} against {c}");
            }
        }
    }
    // A world's file gives no [trajectory] of its own: it would send every vehicle along one
    // course.
    let shared = three_figure_8s(false).replace(
        "[controller]",
        "[trajectory]\nwaypoints_m = [[0.0, 0.0, 1.0], [1.0, 0.0, 1.0]]\nspeed_mps = 1.0\n[controller]",
    );
    let e = Scenario::parse(&shared, "three.toml").expect_err("refused");
    assert!(
        e.to_string()
            .contains("trajectory: belongs in each [[vehicle]] table"),
        "{e}"
    );
}

#[test]
fn integral_action_takes_out_the_winds_steady_offset() {
    // figure8_fast in a steady 2 m/s wind along x. Without integral action (RotorPy's gains)
    // the wind's drag on the rotors, Σ k_d ω_hover · 2 m/s, stands as an offset F / (m k_p):
    // the RMS error is that prediction within 30% (the course's own error and the drag's
    // change with the rotor speeds around it; measured 7.7 cm against 6.8 predicted). With
    // ki_pos_per_s3 = [4, 4, 10] (within the Routh bound k_d k_p > k_i: 26 and 135) a third of
    // it at most (measured 1.8 cm, most of it before the integral has built up), and in still
    // air no worse than 1.5 times (measured 0.24 against 0.21 cm).
    let text = include_str!("../../scenarios/figure8_fast.toml");
    let windy = text.replace(
        "[controller]",
        "[wind]\nvelocity_earth_mps = [2.0, 0.0, 0.0]\n\n[controller]",
    );
    let with_ki = |t: &str| {
        t.replace(
            "period_s = 0.002\n",
            "period_s = 0.002\n[controller.se3]\nki_pos_per_s3 = [4.0, 4.0, 10.0]\n",
        )
    };
    let rms = |t: &str| flown(&Scenario::parse(t, "figure8_fast.toml").expect("parses"))[0].1;
    let mass_kg = quadsim::airframe::Airframe::builtin("crazyflie")
        .expect("built in")
        .mass_kg;
    let predicted_m = crate::common::hover_rotor_drag_n("crazyflie", 2.0) / (mass_kg * 6.5);
    let (plain, integral) = (rms(&windy), rms(&with_ki(&windy)));
    assert!(
        (plain - predicted_m).abs() < 0.3 * predicted_m,
        "{plain} m against {predicted_m} predicted"
    );
    assert!(integral < plain / 3.0, "{integral} against {plain}");
    let (calm, calm_ki) = (rms(text), rms(&with_ki(text)));
    assert!(calm_ki < 1.5 * calm, "{calm_ki} against {calm}");
}
