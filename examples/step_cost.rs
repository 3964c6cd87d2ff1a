//! Steps one model variant N times through the [`Simulator`], for instruction counts under
//! valgrind: `valgrind --tool=callgrind target/release/examples/step_cost rapier 2000` (and
//! `rapier_bare`, `rapier_ground`, `full`, `nonlinear`, `linear`, and `rapier_effects`,
//! `full_effects`: the Crazyflie with every effect on, body drag added, in a steady wind and a
//! gust; `full_cf2x`, `rapier_cf2x`: gym-pybullet-drones' cf2x, as `quadsim.gym.HoverEnv` steps it; `full_motor_lag`: the rotor speeds as state; `rapier_turbulence_sensors`: Dryden
//! turbulence and the IMU and motion capture read every step). Instruction counts repeat
//! exactly, unlike wall-clock times on a shared machine; the per-step cost is the difference
//! between two step counts. Each variant checks, at the end, that the vehicle did what its
//! name says (hovering in place, or resting on its feet), and fails otherwise.

use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::forces::Forces;
use quadsim::frames::State;
use quadsim::models::{
    build, GroundOptions, Model, ModelKind, ModelOptions, RapierModel, RapierOptions,
};
use quadsim::sensors::{ImuNoise, PoseNoise, SensorOptions, Sensors};
use quadsim::sim::Simulator;
use quadsim::wind::{Dryden, DrydenParams, Gust, WindField};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let which = args.next().unwrap_or_else(|| "rapier".into());
    let steps: u64 = args.next().map(|n| n.parse()).transpose()?.unwrap_or(2000);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/quadrotor.urdf");
    let af = Airframe::from_urdf(&path)?;
    let aloft = State::at_rest(Vector3::new(0.0, 0.0, 10.0));
    // Resting on its feet: centre of mass 0.11 m up, feet at z = 0.
    let on_feet = State::at_rest(Vector3::new(0.0, 0.0, 0.11));
    let trim = af.hover_trim();
    let (model, throttles, start): (Box<dyn Model>, _, _) = match which.as_str() {
        // A bare body falls freely: no forces at all.
        "rapier_bare" => (
            Box::new(RapierModel::with_forces(
                &af,
                &aloft,
                RapierOptions::default(),
                Forces::none(),
            )),
            [0.0; 4],
            aloft,
        ),
        // Half the weight on the rotors, half on the feet: contact at every step.
        "rapier_ground" => (
            build(
                ModelKind::Rapier,
                &af,
                &on_feet,
                &ModelOptions::default().with(|o| {
                    o.rapier =
                        RapierOptions::default().with(|o| o.ground = Some(GroundOptions::default()))
                }),
            ),
            trim.map(|d| 0.5 * d),
            on_feet,
        ),
        // Every effect on: rotor speed, k_z inflow, rotor drag (the Crazyflie), body drag, a
        // steady wind and a gust; open loop at trim, drifting downwind, level.
        "rapier_effects" | "full_effects" => {
            let cf = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/crazyflie.urdf");
            let text = std::fs::read_to_string(cf)?.replace(
                "</robot>",
                "<quadsim_body_drag coeff_n_per_mps2=\"1e-3 1e-3 2e-3\"/></robot>",
            );
            let cf = Airframe::from_urdf_str(&text, "crazyflie_drag.urdf")?;
            let wind = WindField {
                steady_earth_mps: Vector3::new(2.0, 0.0, 0.0),
                gusts: vec![Gust {
                    start_s: 0.5,
                    duration_s: 1.0,
                    peak_earth_mps: Vector3::new(1.0, 0.0, 0.0),
                }],
                turbulence: None,
            };
            let kind = if which == "rapier_effects" {
                ModelKind::Rapier
            } else {
                ModelKind::Full
            };
            let model = build(
                kind,
                &cf,
                &aloft,
                &ModelOptions::default().with(|o| {
                    o.rapier = RapierOptions::default();
                    o.wind = Some(&wind);
                }),
            );
            (model, cf.hover_trim(), aloft)
        }
        // The rotor speeds as RK4 state (τ = 50 ms), hovering at trim.
        "full_motor_lag" => {
            let mut lagged = af.clone();
            for r in &mut lagged.rotors {
                r.max_speed_radps = Some(1000.0);
                r.motor_time_constant_s = 0.05;
                r.motor_time_constant_down_s = 0.05;
            }
            (
                build(ModelKind::Full, &lagged, &aloft, &ModelOptions::default()),
                trim,
                aloft,
            )
        }
        // Dryden turbulence, and (with `_sensors`) the sensors read every step (below).
        "rapier_turbulence" | "rapier_turbulence_sensors" => {
            let wind = WindField {
                turbulence: Some(Dryden::new(DrydenParams {
                    wind_speed_at_6m_mps: 7.7,
                    altitude_m: 10.0,
                    airspeed_mps: 7.7,
                    along_earth: Vector3::x(),
                    seed: 7,
                    dt_s: 0.001,
                })),
                ..WindField::default()
            };
            let model = build(
                ModelKind::Rapier,
                &af,
                &aloft,
                &ModelOptions::default().with(|o| {
                    o.rapier = RapierOptions::default();
                    o.wind = Some(&wind);
                }),
            );
            (model, trim, aloft)
        }
        // gym-pybullet-drones' cf2x (built in), hovering at trim: what
        // `quadsim.gym.HoverEnv` steps (its rotor speeds and rotor drag on).
        "full_cf2x" | "rapier_cf2x" => {
            let cf2x = Airframe::builtin("cf2x")?;
            let kind = if which == "full_cf2x" {
                ModelKind::Full
            } else {
                ModelKind::Rapier
            };
            (
                build(kind, &cf2x, &aloft, &ModelOptions::default()),
                cf2x.hover_trim(),
                aloft,
            )
        }
        // Hovering at trim.
        name => (
            build(
                name.parse::<ModelKind>()?,
                &af,
                &aloft,
                &ModelOptions::default(),
            ),
            trim,
            aloft,
        ),
    };
    let mut sim = Simulator::new(model, 0.001)?;
    let mut sensors = (which == "rapier_turbulence_sensors")
        .then(|| {
            Sensors::new(
                SensorOptions::default().with(|o| {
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
                }),
                0.001,
            )
        })
        .transpose()?;
    let mut accel_z = f64::NAN;
    for _ in 0..steps {
        sim.step(&throttles)?;
        if let Some(s) = sensors.as_mut() {
            let f = sim.specific_force_body_mps2(&throttles);
            s.measure(&sim.state(), &f);
            // Delivered as a closed loop at 250 Hz reads them: every 4th step.
            if sim.steps().is_multiple_of(4) {
                accel_z = s
                    .reading()
                    .map_or(f64::NAN, |r| r.specific_force_body_mps2.z);
            }
        }
    }
    let s = sim.state();
    let tilt = s.attitude.roll_rad.abs().max(s.attitude.pitch_rad.abs());
    let drift = (s.position_earth_m - start.position_earth_m).norm();
    let as_named = match which.as_str() {
        // Free fall: z = 10 - g t²/2 to 1e-3 m (symplectic Euler's O(dt) error).
        "rapier_bare" => {
            let t = sim.t_s();
            (s.position_earth_m.z - (10.0 - 0.5 * af.gravity_mps2 * t * t)).abs()
                < 1e-3 * t.max(1.0)
        }
        "rapier_ground" => {
            sim.contact().is_some_and(|c| c.in_contact) && tilt < 1e-6 && drift < 1e-4
        }
        // Blown downwind, level.
        "rapier_effects" | "full_effects" => s.position_earth_m.x > 0.5 && tilt < 1e-6,
        // Aloft in turbulence, nearly level, the accelerometer reading about g.
        "rapier_turbulence" => s.position_earth_m.z > 5.0 && tilt < 0.2,
        "rapier_turbulence_sensors" => {
            s.position_earth_m.z > 5.0 && tilt < 0.2 && (accel_z - 9.81).abs() < 2.0
        }
        _ => tilt < 1e-9 && drift < 1e-6,
    };
    println!(
        "{which}: {steps} steps, t = {} s, drift {drift:.3e} m, tilt {tilt:.3e} rad, at {:?}",
        sim.t_s(),
        s.position_earth_m.as_slice()
    );
    if !as_named {
        return Err(format!("{which} did not stay in the state its name says").into());
    }
    Ok(())
}
