//! Sensors and latency (issue 9): an IMU (gyro and accelerometer with white noise and bias
//! random walk) and a motion-capture pose, delayed by whole steps, between model and
//! controller.

use crate::common::*;
use nalgebra::Vector3;
use quadsim::airframe::{Airframe, Throttles};
use quadsim::frames::State;
use quadsim::input::{Channel, InputSchedule, Pulse};
use quadsim::models::{build, GroundOptions, ModelKind, ModelOptions, RapierOptions};
use quadsim::sensors::{EscNoise, ImuNoise, PoseNoise, Reading, SensorOptions, Sensors};
use quadsim::sim::{Drive, RunOptions, Runner, Sample, Simulator};

/// Every sample of `kind` flying `schedule` from `start` for `seconds`, sampled every step,
/// with `sensors`.
fn sensed(
    af: &Airframe,
    kind: ModelKind,
    start: &State,
    base: Throttles,
    pulses: &[Pulse],
    seconds: f64,
    sensors: SensorOptions,
) -> Vec<Sample> {
    let dt = 0.001;
    let schedule = InputSchedule::with_base(af, base, pulses, dt).expect("schedule");
    let options = RunOptions::default().with(|o| {
        o.dt_s = dt;
        o.duration_s = seconds;
        o.sample_s = dt;
    });
    let sim = Simulator::new(build(kind, af, start, &ModelOptions::default()), dt).expect("dt");
    let mut runner = Runner::new(sim, Drive::OpenLoop(&schedule), &options, None)
        .expect("run")
        .with_sensors(Sensors::new(sensors, dt).expect("sensors"), base);
    let mut out = Vec::new();
    while let Some(s) = runner.next_sample().expect("sample") {
        out.push(s);
    }
    out
}

fn reading(s: &Sample) -> Reading {
    s.measured.expect("a reading at every sample")
}

#[test]
fn the_accelerometer_reads_g_at_hover_and_nothing_in_free_fall() {
    // Perfect sensors. At hover trim the rotors' thrust balances the weight, so the specific
    // force (acceleration less gravity) is +g along body z; with the motors off every model
    // falls freely and reads 0. Rounding only: 1e-9 m/s² (the forces are sums of a few terms
    // of ~10 N). The linear model does not know its rotors stopped: its inflow damping
    // (ẇ, w) = 4 f_w/m still acts on the falling vehicle, and its accelerometer reads exactly
    // that, 4 f_w w/m.
    let af = reference();
    let g = af.gravity_mps2;
    for kind in ModelKind::ALL {
        let hover = sensed(
            &af,
            kind,
            &paper_start(),
            af.hover_trim(),
            &[],
            1.0,
            SensorOptions::default(),
        );
        for s in &hover {
            let f = reading(s).specific_force_body_mps2;
            assert!(
                (f - Vector3::new(0.0, 0.0, g)).norm() < 1e-9,
                "{kind} hover at {}: {f}",
                s.t_s
            );
        }
        let fall = sensed(
            &af,
            kind,
            &paper_start(),
            [0.0; 4],
            &[],
            1.0,
            SensorOptions::default(),
        );
        let f_w = af.rotors[0].inflow_coeff_n_per_mps;
        for s in fall.iter().skip(1) {
            let f = reading(s).specific_force_body_mps2;
            let expected = match kind {
                ModelKind::Linear => 4.0 * f_w * s.state.velocity_body_mps.z / af.mass_kg,
                _ => 0.0,
            };
            assert!(
                (f - Vector3::new(0.0, 0.0, expected)).norm() < 1e-9,
                "{kind} free fall at {}: {f}",
                s.t_s
            );
        }
        // It is falling: 1 s of free fall is 4.9 m (the linear model's damped fall less).
        let z = fall.last().expect("samples").state.position_earth_m.z;
        if kind != ModelKind::Linear {
            assert!((10.0 - z - 0.5 * g).abs() < 1e-2, "{kind}: z = {z}");
        } else {
            assert!(z < 10.0 - 0.25 * g, "{kind}: z = {z}");
        }
    }
}

#[test]
fn the_accelerometer_of_a_vehicle_resting_on_the_ground_reads_g() {
    // rapier on the ground, motors off: the ground's normal force carries the weight, so the
    // specific force is +g up, as for hover. The normal force is rapier's contact impulse over
    // the step, which settles to m g within the solver's tolerance: 1 % allowed.
    let af = reference();
    let dt = 0.001;
    let start = State::at_rest(Vector3::new(0.0, 0.0, 0.0505));
    let model = build(
        ModelKind::Rapier,
        &af,
        &start,
        &ModelOptions::default().with(|o| {
            o.rapier = RapierOptions::default().with(|o| o.ground = Some(GroundOptions::default()))
        }),
    );
    let mut sim = Simulator::new(model, dt).expect("dt");
    for _ in 0..2000 {
        sim.step(&[0.0; 4]).expect("step");
    }
    assert!(
        sim.contact().is_some_and(|c| c.in_contact),
        "resting on the ground"
    );
    let f = sim.specific_force_body_mps2(&[0.0; 4]);
    println!("at rest on the ground: {f}");
    assert!(
        (f.z - af.gravity_mps2).abs() < 0.01 * af.gravity_mps2,
        "{f}"
    );
}

#[test]
fn the_gyro_reads_the_true_rate_in_a_constant_spin() {
    // Torque-free spin about the principal z axis (motors off, in free fall): r = 2 rad/s
    // stays constant. A perfect gyro reads it exactly; with the white noise
    // (1.6e-4 rad/s/√Hz, σ = 5.1e-3 rad/s at 1 kHz) and no bias, the mean over 2,000 readings
    // is within 4σ/√2000 = 4.5e-4 rad/s of it on every axis.
    let af = reference();
    let mut start = paper_start();
    start.rates_body_radps = Vector3::new(0.0, 0.0, 2.0);
    let noisy = SensorOptions::default().with(|o| {
        o.seed = 3;
        o.imu = ImuNoise {
            gyro_noise_density_radps_per_sqrt_hz: 1.6e-4,
            ..ImuNoise::default()
        };
    });
    for kind in ModelKind::ALL {
        let perfect = sensed(
            &af,
            kind,
            &start,
            [0.0; 4],
            &[],
            2.0,
            SensorOptions::default(),
        );
        for s in &perfect {
            assert_eq!(reading(s).state.rates_body_radps, s.state.rates_body_radps);
            assert!((s.state.rates_body_radps - Vector3::new(0.0, 0.0, 2.0)).norm() < 1e-9);
        }
        let samples = sensed(&af, kind, &start, [0.0; 4], &[], 2.0, noisy);
        let n = samples.len() as f64;
        let mean = samples
            .iter()
            .map(|s| reading(s).state.rates_body_radps)
            .sum::<Vector3<f64>>()
            / n;
        let bound = 4.0 * 1.6e-4 * 1000f64.sqrt() / n.sqrt();
        assert!(
            (mean - Vector3::new(0.0, 0.0, 2.0)).amax() < bound,
            "{kind}: mean {mean}, bound {bound}"
        );
    }
}

/// Sample standard deviation over every axis of the vectors `v`.
fn std_of(v: &[Vector3<f64>]) -> f64 {
    let n = (v.len() * 3) as f64;
    let mean = v.iter().map(|x| x.sum()).sum::<f64>() / n;
    (v.iter()
        .map(|x| x.iter().map(|c| (c - mean).powi(2)).sum::<f64>())
        .sum::<f64>()
        / (n - 1.0))
        .sqrt()
}

#[test]
fn white_noise_has_the_standard_deviation_of_its_density() {
    // A still vehicle (constant true state) read 20,000 times at dt = 1 ms: each channel's
    // white noise has σ = density · √(1/dt) (gyro 5.06e-3 rad/s, accelerometer 0.0632 m/s²)
    // or the given std (position 1 mm, attitude 2 mrad, velocity 5 mm/s). Over 60,000 draws
    // (3 axes) the sample std has relative error 1/√(2N) = 0.29 %; allowed 4 of those, 1.2 %.
    // Attitude noise is a rotation vector; at level its Euler angles equal it to O(σ²), a
    // relative 2e-3, so 1.5 % there.
    let dt = 0.001;
    // ESC telemetry (20 rad/s) likewise, over 80,000 draws (4 rotors): 1.0 %.
    let options = SensorOptions::default().with(|o| {
        o.seed = 11;
        o.latency_s = 0.0;
        o.imu = ImuNoise {
            gyro_noise_density_radps_per_sqrt_hz: 1.6e-4,
            accel_noise_density_mps2_per_sqrt_hz: 2.0e-3,
            ..ImuNoise::default()
        };
        o.pose = PoseNoise {
            position_noise_std_m: 0.001,
            attitude_noise_std_rad: 0.002,
            velocity_noise_std_mps: 0.005,
        };
        o.esc = EscNoise {
            speed_noise_std_radps: 20.0,
        };
    });
    let mut sensors = Sensors::new(options, dt).expect("sensors");
    let truth = paper_start();
    let g = Vector3::new(0.0, 0.0, 9.81);
    let speeds = [1400.0, 1410.0, 1420.0, 1430.0];
    let readings: Vec<Reading> = (0..20_000)
        .map(|_| {
            sensors.measure_with_speeds(&truth, &g, Some(speeds));
            sensors.reading().expect("a reading")
        })
        .collect();
    let esc: Vec<f64> = readings
        .iter()
        .flat_map(|r| {
            let w = r.rotor_speeds_radps.expect("telemetry");
            (0..4).map(move |i| w[i] - speeds[i])
        })
        .collect();
    let esc_std = (esc.iter().map(|x| x * x).sum::<f64>() / esc.len() as f64).sqrt();
    println!("esc: std {esc_std:.4}, expected 20");
    assert!((esc_std / 20.0 - 1.0).abs() < 0.01, "esc: {esc_std}");
    let channel = |f: &dyn Fn(&Reading) -> Vector3<f64>| readings.iter().map(f).collect::<Vec<_>>();
    let cases: [(&str, Vector3<f64>, f64, f64); 5] = [
        ("gyro", Vector3::zeros(), 1.6e-4 / dt.sqrt(), 0.012),
        ("accel", g, 2.0e-3 / dt.sqrt(), 0.012),
        ("position", truth.position_earth_m, 0.001, 0.012),
        ("attitude", Vector3::zeros(), 0.002, 0.015),
        ("velocity", Vector3::zeros(), 0.005, 0.012),
    ];
    for (name, centre, sigma, tol) in cases {
        let v = channel(&|r: &Reading| match name {
            "gyro" => r.state.rates_body_radps,
            "accel" => r.specific_force_body_mps2,
            "position" => r.state.position_earth_m,
            "attitude" => Vector3::new(
                r.state.attitude.roll_rad,
                r.state.attitude.pitch_rad,
                r.state.attitude.yaw_rad,
            ),
            _ => r.state.velocity_body_mps,
        });
        let centred: Vec<Vector3<f64>> = v.iter().map(|x| x - centre).collect();
        let s = std_of(&centred);
        println!("{name}: std {s:.5e}, expected {sigma:.5e}");
        assert!((s / sigma - 1.0).abs() < tol, "{name}: {s} against {sigma}");
    }
}

#[test]
fn the_bias_random_walk_variance_grows_linearly_in_time() {
    // With only the gyro bias walk on (σ_b = 1e-5 rad/s²/√Hz), the reading minus the truth is
    // the bias, a random walk: its increments over L steps have variance σ_b² L dt, whatever L.
    // Over 2e6 steps the non-overlapping windows give 6e5, 6e4 and 6e3 increments (3 axes) for
    // L = 10, 100, 1000, so the sample variances have relative errors √(2/n) of 0.18 %,
    // 0.58 % and 1.8 %; each is required within 4 of its own. A white noise in place of the
    // walk would have a variance flat in L, and fail.
    let dt = 0.001;
    let sigma_b = 1e-5;
    let options = SensorOptions::default().with(|o| {
        o.seed = 5;
        o.imu = ImuNoise {
            gyro_bias_random_walk_radps2_per_sqrt_hz: sigma_b,
            ..ImuNoise::default()
        };
    });
    let mut sensors = Sensors::new(options, dt).expect("sensors");
    let truth = paper_start();
    let bias: Vec<Vector3<f64>> = (0..2_000_000)
        .map(|_| {
            sensors.measure(&truth, &Vector3::zeros());
            sensors.reading().expect("a reading").state.rates_body_radps
        })
        .collect();
    for l in [10usize, 100, 1000] {
        let increments: Vec<Vector3<f64>> = bias
            .chunks_exact(l)
            .zip(bias.chunks_exact(l).skip(1))
            .step_by(1)
            .map(|(a, b)| b[0] - a[0])
            .collect();
        let n = (increments.len() * 3) as f64;
        let var = increments.iter().map(|d| d.norm_squared()).sum::<f64>() / n;
        let expected = sigma_b * sigma_b * l as f64 * dt;
        let tol = 4.0 * (2.0 / n).sqrt();
        println!(
            "L = {l}: variance {var:.4e}, expected {expected:.4e} (±{:.2} %)",
            100.0 * tol
        );
        assert!(
            (var / expected - 1.0).abs() < tol,
            "L = {l}: {var} against {expected}"
        );
    }
}

#[test]
fn latency_shifts_every_reading_by_exactly_k_steps() {
    // The same seed with latency 0 and 4 ms (4 steps): the delayed reading at step n is the
    // undelayed one of step n - 4, bit for bit (noise is drawn when the reading is taken);
    // before step 4 it is the first reading.
    let af = reference();
    let pulse = Pulse {
        channel: Channel::Roll,
        start_s: 0.01,
        duration_s: 0.05,
        amplitude: 0.02,
    };
    let options = |latency_s| {
        SensorOptions::default().with(|o| {
            o.seed = 9;
            o.latency_s = latency_s;
            o.imu = ImuNoise {
                gyro_noise_density_radps_per_sqrt_hz: 1.6e-4,
                accel_noise_density_mps2_per_sqrt_hz: 2.0e-3,
                gyro_bias_random_walk_radps2_per_sqrt_hz: 1.0e-5,
                accel_bias_random_walk_mps3_per_sqrt_hz: 1.0e-4,
            };
            o.pose = PoseNoise {
                position_noise_std_m: 0.001,
                attitude_noise_std_rad: 0.002,
                velocity_noise_std_mps: 0.0,
            };
        })
    };
    for kind in ModelKind::ALL {
        let now = sensed(
            &af,
            kind,
            &paper_start(),
            af.hover_trim(),
            &[pulse],
            0.2,
            options(0.0),
        );
        let late = sensed(
            &af,
            kind,
            &paper_start(),
            af.hover_trim(),
            &[pulse],
            0.2,
            options(0.004),
        );
        assert_eq!(now.len(), late.len());
        for (n, s) in late.iter().enumerate() {
            let want = reading(&now[n.saturating_sub(4)]);
            assert_eq!(reading(s), want, "{kind} at step {n}");
        }
        // And the latency is visible: the delayed roll lags the true one during the pulse.
        let k = 60;
        assert_ne!(
            reading(&late[k]).state.attitude,
            reading(&now[k]).state.attitude
        );
    }
}

#[test]
fn perfect_sensors_change_nothing_and_a_latency_changes_the_closed_loop() {
    // A [sensors] table with no noise and no latency hands the controller the true state, so
    // hover_step's CSV rows equal the sensor-free run's in every state and throttle column.
    // A 20 ms latency (5 controller periods) delays the loop: the trajectory differs.
    let dir = scratch("sensor_transparency");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let base = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/hover_step.toml"),
    )
    .expect("hover_step");
    let run = |name: &str, extra: &str| {
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, format!("{base}\n{extra}")).expect("write");
        let out = dir.join("out");
        let o = scenario_cmd(&[
            file.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
            "--models",
            "full",
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        read_csv(&out.join(format!("{name}.csv")))
    };
    let (h0, plain) = run("plain", "");
    let (h1, perfect) = run("perfect", "[sensors]\nseed = 1\n");
    let (_, late) = run("late", "[sensors]\nlatency_s = 0.02\n");
    assert!(h1.iter().any(|c| c == "meas_accel_z") && !h0.iter().any(|c| c == "meas_x"));
    assert_eq!(plain.len(), perfect.len());
    for (a, b) in plain.iter().zip(&perfect) {
        for c in 0..h0.len() {
            assert_eq!(a[c], b[c], "column {}", h0[c]);
        }
    }
    let z = column(&h0, "z");
    assert!(
        plain.iter().zip(&late).any(|(a, b)| a[z] != b[z]),
        "latency changed nothing"
    );
}

#[test]
fn the_same_seed_gives_the_same_noise_and_another_seed_other_noise() {
    let af = reference();
    let opts = |seed| {
        SensorOptions::default().with(|o| {
            o.seed = seed;
            o.pose = PoseNoise {
                position_noise_std_m: 0.001,
                ..PoseNoise::default()
            };
        })
    };
    let a = sensed(
        &af,
        ModelKind::Full,
        &paper_start(),
        af.hover_trim(),
        &[],
        0.1,
        opts(1),
    );
    let b = sensed(
        &af,
        ModelKind::Full,
        &paper_start(),
        af.hover_trim(),
        &[],
        0.1,
        opts(1),
    );
    let c = sensed(
        &af,
        ModelKind::Full,
        &paper_start(),
        af.hover_trim(),
        &[],
        0.1,
        opts(2),
    );
    assert_eq!(a, b);
    assert!(a.iter().zip(&c).all(|(x, y)| reading(x) != reading(y)));
}

#[test]
fn bad_sensor_settings_are_refused_by_key() {
    assert_refused(
        "bad_sensors",
        &[
            ("[sensors]\nlatency_s = 0.0015\n", "sensors.latency_s"),
            ("[sensors]\nlatency_s = -0.001\n", "sensors.latency_s"),
            ("[sensors]\nlatency_s = 100.0\n", "sensors.latency_s"),
            (
                "[sensors.imu]\ngyro_noise_density_radps_per_sqrt_hz = -1e-4\n",
                "sensors.imu.gyro_noise_density_radps_per_sqrt_hz",
            ),
            (
                "[sensors.imu]\naccel_bias_random_walk_mps3_per_sqrt_hz = nan\n",
                "sensors.imu.accel_bias_random_walk_mps3_per_sqrt_hz",
            ),
            (
                "[sensors.pose]\nposition_noise_std_m = -0.001\n",
                "sensors.pose.position_noise_std_m",
            ),
            ("[sensors.imu]\ngyro_noise = 1e-4\n", "gyro_noise"),
        ],
    );
}
