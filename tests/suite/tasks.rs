//! The HoverAviary task in the core library (`quadsim::tasks`): its start, action map,
//! observation, reward, termination and truncation, against HoverAviary's definitions
//! (gym-pybullet-drones `envs/HoverAviary.py`, `envs/BaseRLAviary.py`).

use quadsim::airframe::{Airframe, STANDARD_GRAVITY_MPS2};
use quadsim::models::ModelKind;
use quadsim::tasks::{HoverAction, HoverConfig, HoverError, HoverTask};

fn config(model: ModelKind) -> HoverConfig {
    HoverConfig::new(model, Airframe::builtin("cf2x").expect("cf2x is built in"))
}

#[test]
fn the_start_is_hover_aviarys_and_the_observation_has_its_shape() {
    let mut task = HoverTask::new(&config(ModelKind::Full)).expect("valid");
    let obs = task.reset(Some(0));
    // 12 kinematic numbers and ctrl_freq // 2 = 15 past actions of 4.
    assert_eq!(obs.len(), 72);
    assert_eq!(task.obs_size(), 72);
    // The collision cylinder's bottom 0.1 m above the ground: cf2x's cylinder is 25 mm high,
    // so the centre starts at 0.1125 m (float32 of it), level and at rest.
    assert_eq!(obs[2], 0.1125f32);
    assert!(
        obs[..2].iter().chain(&obs[3..]).all(|v| *v == 0.0),
        "{obs:?}"
    );
}

#[test]
fn hover_rpm_holds_and_the_reward_is_hover_aviarys() {
    // Zero action is hover RPM: on full (no ground) the vehicle stays where it started, and
    // the reward is max(0, 2 - d⁴) with d its distance from (0, 0, 1).
    let mut task = HoverTask::new(&config(ModelKind::Full)).expect("valid");
    task.reset(Some(0));
    let out = task.step(&[0.0; 4]).expect("steps");
    let p = task.state().position_earth_m;
    // Trim holds the weight exactly; what is left over 8 physics steps is rounding.
    assert!((p.z - 0.1125).abs() < 1e-12, "z {}", p.z);
    let d = ((p.x).powi(2) + (p.y).powi(2) + (1.0 - p.z).powi(2)).sqrt();
    assert!(
        (out.reward - (2.0 - d.powi(4))).abs() < 1e-12,
        "{}",
        out.reward
    );
    assert!(!out.terminated && !out.truncated);
}

#[test]
fn an_rpm_action_scales_rotor_speed_by_five_percent() {
    // a = +1 on every rotor: rpm 1.05 × hover, thrust 1.05² = 1.1025 × weight, so the vehicle
    // climbs at a = 0.1025 g from rest, less cf2x's axial drag -drag_coeff_z Σω w (read at
    // hover rpm as each rotor's inflow coefficient f_w): z̈ = a - k ż with k = -Σ f_w / m, so
    // Δz = (a/k) (t - (1 - e^{-kt})/k). Over one environment step (1/30 s, 8 physics steps at
    // 240 Hz) RK4's error on this linear ODE is of order (k dt)⁵ a t², far below 1e-12 m.
    // This is quadsim's reading of cf2x (physics "quadsim", g = 9.80665).
    let af = Airframe::builtin("cf2x").expect("built in");
    let quadsim_mode = |c: HoverConfig| HoverConfig {
        physics: Some(quadsim::tasks::Physics::Quadsim),
        ..c
    };
    let mut task = HoverTask::new(&quadsim_mode(config(ModelKind::Full))).expect("valid");
    task.reset(Some(0));
    task.step(&[1.0; 4]).expect("steps");
    let t = 1.0 / 30.0;
    let k = -af
        .rotors
        .iter()
        .map(|r| r.inflow_coeff_n_per_mps)
        .sum::<f64>()
        / af.mass_kg;
    assert!(k > 0.1, "cf2x's axial drag: k = {k} 1/s");
    let a = 0.1025 * STANDARD_GRAVITY_MPS2;
    let expected = a / k * (t - (1.0 - (-k * t).exp()) / k);
    let dz = task.state().position_earth_m.z - 0.1125;
    assert!((dz - expected).abs() < 1e-12, "dz {dz} vs {expected}");
    // Without the drag the climb would be a t²/2, 0.27% more: the test tells them apart.
    assert!((dz - 0.5 * a * t * t).abs() > 1e-6);
    // one_d_rpm: one number for the four rotors, the same climb.
    let mut one = HoverTask::new(&quadsim_mode(HoverConfig {
        act: HoverAction::OneDRpm,
        ..config(ModelKind::Full)
    }))
    .expect("valid");
    one.reset(Some(0));
    one.step(&[1.0]).expect("steps");
    assert_eq!(
        one.state().position_earth_m.z,
        task.state().position_earth_m.z
    );
}

#[test]
fn an_episode_truncates_after_eight_seconds_and_then_refuses_to_step() {
    // HoverAviary truncates once step_counter / pyb_freq > 8 s: at 30 Hz the 242nd step (its
    // counter 241 × 8 at the check, 8.03 s).
    for model in [ModelKind::Rapier, ModelKind::Full] {
        let mut task = HoverTask::new(&config(model)).expect("valid");
        task.reset(Some(0));
        let mut steps = 0;
        loop {
            steps += 1;
            let out = task.step(&[0.0; 4]).expect("steps");
            if out.truncated || out.terminated {
                assert!(out.truncated && !out.terminated, "{model}");
                break;
            }
            assert!(steps < 1000, "{model}: never truncated");
        }
        assert_eq!(steps, 242, "{model}");
        assert!(matches!(task.step(&[0.0; 4]), Err(HoverError::Ended)));
        // reset starts again.
        task.reset(None);
        assert!(task.step(&[0.0; 4]).is_ok());
    }
}

#[test]
fn a_tilt_past_point_four_radians_truncates() {
    // Rotors 1 and 2 (rear right, front right) at +1, 3 and 4 at -1: a roll moment that tips
    // the vehicle past 0.4 rad within a second; HoverAviary truncates there.
    let mut task = HoverTask::new(&config(ModelKind::Full)).expect("valid");
    task.reset(Some(0));
    for _ in 0..60 {
        let out = task.step(&[1.0, 1.0, -1.0, -1.0]).expect("steps");
        if out.truncated {
            let a = task.state().attitude;
            assert!(a.roll_rad.abs() > 0.4 || a.pitch_rad.abs() > 0.4, "{a:?}");
            return;
        }
    }
    panic!("a full differential roll input never truncated");
}

#[test]
fn seeded_starts_reproduce_and_stay_within_their_noise() {
    let cfg = HoverConfig {
        initial_xyz_noise_m: 0.05,
        ..config(ModelKind::Full)
    };
    let mut a = HoverTask::new(&cfg).expect("valid");
    let mut b = HoverTask::new(&cfg).expect("valid");
    let (x, y) = (a.reset(Some(7)), b.reset(Some(7)));
    assert_eq!(x, y);
    assert_ne!(a.reset(Some(8)), x);
    // Uniform in ±0.05 m about the start (float32 rounding of 0.1125 and of the sum).
    for (v, c) in x[..3].iter().zip([0.0f32, 0.0, 0.1125]) {
        assert!((v - c).abs() <= 0.05 + 1e-6, "{x:?}");
    }
}

#[test]
fn bad_settings_and_actions_are_errors_not_panics() {
    let bad = [
        HoverConfig {
            pyb_freq_hz: 100,
            ..config(ModelKind::Full)
        },
        HoverConfig {
            ctrl_freq_hz: 0,
            ..config(ModelKind::Full)
        },
        HoverConfig {
            pyb_freq_hz: u32::MAX,
            ctrl_freq_hz: 1,
            ..config(ModelKind::Full)
        },
        HoverConfig {
            initial_xyz_noise_m: f64::NAN,
            ..config(ModelKind::Full)
        },
        HoverConfig {
            ground: Some(true),
            ..config(ModelKind::Linear)
        },
        HoverConfig {
            initial_xyz_m: Some([0.0, f64::INFINITY, 1.0]),
            ..config(ModelKind::Full)
        },
    ];
    for cfg in bad {
        assert!(
            matches!(HoverTask::new(&cfg), Err(HoverError::Config { .. })),
            "{cfg:?}"
        );
    }
    assert!("warp".parse::<HoverAction>().is_err());
    let mut task = HoverTask::new(&config(ModelKind::Full)).expect("valid");
    task.reset(Some(0));
    for a in [
        &[0.0; 3][..],
        &[0.0, 0.0, 0.0, 1.5],
        &[0.0, f64::NAN, 0.0, 0.0],
    ] {
        assert!(matches!(task.step(a), Err(HoverError::Action(_))), "{a:?}");
    }
}

#[test]
fn each_drone_of_a_multi_hover_task_flies_as_a_lone_hover_task_does() {
    // MultiHoverAviary's default starts are 4 arm lengths apart along the diagonal (22 cm
    // between centres, more than the cf2x's 12 cm disc), so without the downwash (physics
    // `pyb`) nothing couples them: under the same actions, each drone's observation must be
    // that of a lone HoverTask started where it starts, bit for bit on `full`, and to 1e-5
    // on `rapier` in the air (observations are f32; the world's CCD and collider per
    // primitive move the last bits of f64, which can flip an f32 rounding). Its reward is then MultiHoverAviary's:
    // the sum of each drone's max(0, 2 - |target - p|⁴) with target i 1/(i+1) m above start i.
    use quadsim::tasks::{MultiHoverConfig, MultiHoverTask};
    let af = Airframe::builtin("cf2x").expect("cf2x");
    for model in [ModelKind::Full, ModelKind::Rapier] {
        let mut config = MultiHoverConfig::new(model, af.clone(), 3);
        config.hover.ground = Some(model == ModelKind::Rapier);
        let mut multi = MultiHoverTask::new(&config).expect("a task");
        let starts: Vec<_> = multi.states().iter().map(|s| s.position_earth_m).collect();
        assert!(
            (starts[1] - starts[0] - nalgebra::Vector3::new(0.1588, 0.1588, 0.0)).norm() < 1e-12,
            "{starts:?}"
        );
        let mut lone: Vec<HoverTask> = starts
            .iter()
            .map(|p| {
                let mut c = config.hover.clone();
                c.initial_xyz_m = Some([p.x, p.y, p.z]);
                HoverTask::new(&c).expect("a lone task")
            })
            .collect();
        let n = multi.obs_size();
        let first = multi.reset().expect("reset");
        for (i, l) in lone.iter_mut().enumerate() {
            assert_eq!(
                &first[i * n..(i + 1) * n],
                &l.reset(None)[..],
                "{model}: drone {i}"
            );
        }
        // A lone task ends at HoverAviary's own bounds (1.5 m): compared while it flies.
        let mut flying = [true; 3];
        let mut compared = 0;
        for k in 0..60 {
            // Each drone its own action, changing every step, 1 to 3% above hover rpm: they
            // climb clear of the ground (on rapier a drone sliding on the ground touches it
            // with a collider per primitive in a world and one compound alone, which differ).
            let actions: Vec<f64> = (0..3 * 4)
                .map(|j| 0.4 + 0.4 * (((k * 7 + j * 3) % 11) as f64 / 10.0 - 0.5))
                .collect();
            let step = multi.step(&actions).expect("a step");
            let mut reward = 0.0;
            for (i, l) in lone.iter_mut().enumerate() {
                let p = multi.states()[i].position_earth_m;
                reward += (2.0 - (multi.targets()[i] - p).norm().powi(4)).max(0.0);
                if !flying[i] {
                    continue;
                }
                let s = l.step(&actions[i * 4..(i + 1) * 4]).expect("a lone step");
                flying[i] = !(s.truncated || s.terminated);
                compared += 1;
                let mine = &step.observation[i * n..(i + 1) * n];
                let worst = mine
                    .iter()
                    .zip(&s.observation)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0f32, f32::max);
                match model {
                    ModelKind::Full => assert!(worst == 0.0, "{model}: drone {i}, step {k}"),
                    _ => assert!(worst <= 1e-5, "{model}: drone {i}, step {k}: {worst}"),
                }
            }
            assert_eq!(step.reward, reward, "{model}, step {k}");
            if step.truncated || step.terminated {
                break;
            }
        }
        // Enough flight compared to mean something: over a second of each drone's.
        assert!(compared >= 90, "{model}: {compared} drone-steps compared");
    }
}

#[test]
fn the_multi_hover_tasks_downwash_mode_pushes_a_lower_drone_down() {
    // Two drones 0.5 m apart in height, one above the other, at hover rpm (action 0) in
    // `pyb_dw`: the lower one sinks in the upper's wake (0.30 N against its 0.26 N weight),
    // the upper holds. In `pyb` neither moves. 30 environment steps at 30 Hz: 1 s.
    use quadsim::tasks::{MultiHoverConfig, MultiHoverTask, Physics};
    let af = Airframe::builtin("cf2x").expect("cf2x");
    let fly = |physics| {
        let mut config = MultiHoverConfig::new(ModelKind::Full, af.clone(), 2);
        config.hover.physics = Some(physics);
        config.hover.ground = Some(false);
        config.initial_xyzs_m = Some(vec![[0.0, 0.0, 1.0], [0.0, 0.0, 1.5]]);
        let mut task = MultiHoverTask::new(&config).expect("a task");
        for _ in 0..30 {
            if task.step(&[0.0; 8]).expect("a step").truncated {
                break;
            }
        }
        task.states()
    };
    let (dw, plain) = (fly(Physics::PybDw), fly(Physics::Pyb));
    assert!(dw[0].position_earth_m.z < 0.9, "{:?}", dw[0]);
    assert!((dw[1].position_earth_m.z - 1.5).abs() < 1e-9, "{:?}", dw[1]);
    assert!(
        (plain[0].position_earth_m.z - 1.0).abs() < 1e-9,
        "{:?}",
        plain[0]
    );
    assert!(
        (plain[1].position_earth_m.z - 1.5).abs() < 1e-9,
        "{:?}",
        plain[1]
    );
}

#[test]
fn each_environment_of_a_shared_world_batch_flies_as_a_lone_hover_task_does() {
    // 300 environments in five rapier worlds (4 x 64 and 44), the vehicles touching the ground
    // but not each other, every one under its own action sequence and start noise, with
    // next-step auto-reset, against 300 lone HoverTasks (a world each) given the same: every
    // observation, reward and end the same. The bodies share a world but no contact and no
    // island, so rapier solves each as it would alone.
    use quadsim::tasks::HoverBatchTask;
    let mut cfg = config(ModelKind::Rapier);
    cfg.initial_xyz_noise_m = 0.05;
    let n = 300;
    let mut batch = HoverBatchTask::new(&cfg, n).expect("a batch");
    let mut lone: Vec<HoverTask> = (0..n)
        .map(|_| HoverTask::new(&cfg).expect("a task"))
        .collect();
    let first = batch.reset(Some(11)).expect("reset");
    let k = batch.obs_size();
    let mut worst = 0.0f64;
    let mut resets = 0;
    for (i, t) in lone.iter_mut().enumerate() {
        let o = t.reset(Some(11 + i as u64));
        assert_eq!(&first[i * k..(i + 1) * k], &o[..], "env {i} at reset");
    }
    let mut need = vec![false; n];
    for step in 0..300 {
        // Each environment its own thrust pattern, some hard enough to tip it (and end its
        // episode) within the run.
        let actions: Vec<f64> = (0..n)
            .flat_map(|i| {
                let phase = 0.07 * step as f64 + i as f64;
                let amp = 0.05 + 0.3 * (i % 7) as f64 / 6.0;
                [
                    amp * phase.sin(),
                    -amp * phase.sin(),
                    amp * phase.cos(),
                    -amp * phase.cos(),
                ]
            })
            .collect();
        let got = batch.step(&actions).expect("valid actions");
        for (i, t) in lone.iter_mut().enumerate() {
            let want = if need[i] {
                need[i] = false;
                resets += 1;
                quadsim::tasks::HoverStep {
                    observation: t.reset(None),
                    reward: 0.0,
                    terminated: false,
                    truncated: false,
                }
            } else {
                let s = t.step(&actions[i * 4..i * 4 + 4]).expect("a lone step");
                need[i] = s.terminated || s.truncated;
                s
            };
            let g = got[i].as_ref().expect("a batch step");
            assert_eq!(
                (g.terminated, g.truncated),
                (want.terminated, want.truncated),
                "env {i} step {step}"
            );
            for (a, b) in g.observation.iter().zip(&want.observation) {
                worst = worst.max((a - b).abs() as f64);
            }
            worst = worst.max((g.reward - want.reward).abs());
        }
    }
    assert!(
        resets > 10,
        "only {resets} resets: the auto-reset is not exercised"
    );
    assert_eq!(worst, 0.0, "largest difference from the lone runs: {worst}");
}
