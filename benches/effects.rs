//! What the effects of issue 9 cost per step, each against its effect-free twin in the same
//! run (compare the ratios; the machine is shared, so absolute times move between runs):
//!
//! - `effects/rapier_paper` (the reference airframe hovering at trim) against
//!   `effects/rapier_every_effect` (the Crazyflie with its motor lag, rotor speeds, k_z inflow,
//!   rotor drag and body drag, in a steady wind with a gust and Dryden turbulence, open loop at
//!   trim): required within 1.3x;
//! - `effects/full_paper` against `effects/full_motor_lag` (the reference airframe with rotor
//!   speeds as RK4 state, τ = 50 ms): required within 2x;
//! - `effects/rapier_paper` against `effects/rapier_turbulence_sensors` (the reference airframe
//!   in Dryden turbulence, read every step by the IMU and motion capture with the issue's
//!   noise, 4 ms latency, measured every step and delivered every 4th, as to a 250 Hz
//!   controller): required under 1.1x.
//!
//! Each bench checks after its loop that the vehicle is in the state its name says (hovering in
//! place; or aloft, level within a few degrees, blown downwind), and panics otherwise.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::frames::State;
use quadsim::models::{build, ModelKind, ModelOptions, RapierOptions};
use quadsim::sensors::{ImuNoise, PoseNoise, SensorOptions, Sensors};
use quadsim::sim::Simulator;
use quadsim::wind::{Dryden, DrydenParams, Gust, WindField};

/// Steps of one episode (2 s): long enough to be representative, short enough that an open
/// loop vehicle in turbulence stays aloft and nearly level.
const EPISODE: u64 = 2_000;
const DT_S: f64 = 0.001;

fn airframe(name: &str) -> Airframe {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("models")
        .join(name);
    Airframe::from_urdf(&path).expect("airframe")
}

fn turbulence(seed: u64) -> Dryden {
    Dryden::new(DrydenParams {
        wind_speed_at_6m_mps: 7.7,
        altitude_m: 10.0,
        airspeed_mps: 7.7,
        along_earth: Vector3::x(),
        seed,
        dt_s: DT_S,
    })
}

/// Largest roll or pitch, rad.
fn tilt(s: &State) -> f64 {
    s.attitude.roll_rad.abs().max(s.attitude.pitch_rad.abs())
}

fn bench_effects(c: &mut Criterion) {
    let aloft = State::at_rest(Vector3::new(0.0, 0.0, 10.0));
    let paper = airframe("quadrotor.urdf");
    let trim = paper.hover_trim();

    // The paper's rapier step.
    let mut sim = Simulator::new(
        build(ModelKind::Rapier, &paper, &aloft, &ModelOptions::default()),
        DT_S,
    )
    .expect("dt");
    c.bench_function("effects/rapier_paper", |b| {
        b.iter(|| {
            if sim.steps() == EPISODE {
                sim.reset(&aloft);
            }
            sim.step(black_box(&trim)).expect("step")
        })
    });
    let drift = (sim.state().position_earth_m - aloft.position_earth_m).norm();
    assert!(drift < 1e-6, "rapier_paper left hover by {drift} m");

    // Every effect on.
    let mut cf = airframe("crazyflie.urdf");
    cf.body_drag_coeff_n_per_mps2 = Some(Vector3::new(1e-3, 1e-3, 2e-3));
    assert!(cf.has_motor_dynamics());
    let windy = WindField {
        steady_earth_mps: Vector3::new(2.0, 0.0, 0.0),
        gusts: vec![Gust {
            start_s: 0.5,
            duration_s: 1.0,
            peak_earth_mps: Vector3::new(0.0, 1.0, 0.0),
        }],
        turbulence: Some(turbulence(42)),
    };
    let cf_trim = cf.hover_trim();
    let model = build(
        ModelKind::Rapier,
        &cf,
        &aloft,
        &ModelOptions::default().with(|o| {
            o.rapier = RapierOptions::default();
            o.wind = Some(&windy);
        }),
    );
    let mut sim = Simulator::new(model, DT_S).expect("dt");
    c.bench_function("effects/rapier_every_effect", |b| {
        b.iter(|| {
            if sim.steps() == EPISODE {
                sim.reset(&aloft);
            }
            sim.step(black_box(&cf_trim)).expect("step")
        })
    });
    let s = sim.state();
    // (A bench left out by a filter never steps: nothing to check.)
    assert!(
        sim.steps() == 0
            || s.position_earth_m.x > 0.0 && s.position_earth_m.z > 5.0 && tilt(&s) < 0.2,
        "rapier_every_effect is not aloft, blown downwind and nearly level: {s:?}"
    );

    // full: the paper's, and with the rotor speeds as state.
    let mut lagged = paper.clone();
    for r in &mut lagged.rotors {
        r.max_speed_radps = Some(1000.0);
        r.motor_time_constant_s = 0.05;
        r.motor_time_constant_down_s = 0.05;
    }
    for (name, af) in [("full_paper", &paper), ("full_motor_lag", &lagged)] {
        let mut sim = Simulator::new(
            build(ModelKind::Full, af, &aloft, &ModelOptions::default()),
            DT_S,
        )
        .expect("dt");
        let t = af.hover_trim();
        c.bench_function(&format!("effects/{name}"), |b| {
            b.iter(|| {
                if sim.steps() == EPISODE {
                    sim.reset(&aloft);
                }
                sim.step(black_box(&t)).expect("step")
            })
        });
        let drift = (sim.state().position_earth_m - aloft.position_earth_m).norm();
        assert!(drift < 1e-6, "{name} left hover by {drift} m");
        if name == "full_motor_lag" {
            assert!(
                sim.rotor_speeds_radps(&t).is_some(),
                "rotor speeds are state"
            );
        }
    }

    // rapier in turbulence, read by the sensors every step.
    let turbulent = WindField {
        turbulence: Some(turbulence(7)),
        ..WindField::default()
    };
    let model = build(
        ModelKind::Rapier,
        &paper,
        &aloft,
        &ModelOptions::default().with(|o| {
            o.rapier = RapierOptions::default();
            o.wind = Some(&turbulent);
        }),
    );
    let mut sim = Simulator::new(model, DT_S).expect("dt");
    let options = SensorOptions::default().with(|o| {
        o.seed = 7;
        o.latency_s = 0.004;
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
    });
    let mut sensors = Sensors::new(options, DT_S).expect("sensors");
    let mut last = None;
    c.bench_function("effects/rapier_turbulence_sensors", |b| {
        b.iter(|| {
            if sim.steps() == EPISODE {
                sim.reset(&aloft);
                sensors.reset();
            }
            sim.step(black_box(&trim)).expect("step");
            let f = sim.specific_force_body_mps2(&trim);
            sensors.measure(&sim.state(), &f);
            // Delivered as a closed loop at 250 Hz reads them: every 4th step.
            if sim.steps().is_multiple_of(4) {
                last = sensors.reading();
            }
        })
    });
    let s = sim.state();
    let reading = last.unwrap_or_default();
    assert!(
        sim.steps() == 0
            || s.position_earth_m.z > 5.0 && tilt(&s) < 0.2 && (reading.specific_force_body_mps2.z - 9.81).abs() < 2.0,
        "rapier_turbulence_sensors is not aloft and nearly level, or its accelerometer is off: {s:?}, {reading:?}"
    );
}

criterion_group!(benches, bench_effects);
criterion_main!(benches);
