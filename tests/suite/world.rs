//! Many vehicles in one world (issue 18): vehicles far apart fly as they would alone, and a
//! vehicle under another feels gym-pybullet-drones' downwash as its closed form says.

use crate::common::{cf2x, reference};
use nalgebra::Vector3;
use quadsim::airframe::{Airframe, Throttles};
use quadsim::frames::State;
use quadsim::models::{build, Model, ModelKind, ModelOptions};
use quadsim::tasks::Physics;
use quadsim::wind::{Gust, WindField};
use quadsim::world::Downwash;
use quadsim::world::{VehicleSpec, World, WorldError, WorldOptions, MAX_VEHICLES};

pub(crate) fn spec(name: &str, airframe: &Airframe, position_m: [f64; 3]) -> VehicleSpec {
    VehicleSpec {
        name: name.into(),
        airframe: airframe.clone(),
        initial: State::at_rest(Vector3::from(position_m)),
    }
}

/// gym-pybullet-drones' cf2x as its `Physics.PYB` flies it (thrust kf ω², g = 9.8), without
/// PyBullet's damping: at trim its thrust is its weight whatever its speed.
pub(crate) fn cf2x_pyb() -> Airframe {
    Physics::Pyb
        .apply(&cf2x())
        .expect("cf2x has the properties")
        .0
}

/// Trim with a pulse of `extra` on rotor `rotor` over steps `from..to`.
fn pulsed(trim: Throttles, rotor: usize, extra: f64, from: u64, to: u64, k: u64) -> Throttles {
    let mut u = trim;
    if (from..to).contains(&k) {
        u[rotor] += extra;
    }
    u
}

#[test]
fn vehicles_far_apart_fly_as_they_would_alone() {
    // Two vehicles 20 m apart, of two airframes with two gravities (9.80665 and 9.8 m/s²: on
    // rapier the world's gravity is scaled for the second), each under its own pulses. Nothing
    // couples them, so each must fly as its lone model does: bit for bit on `full`, whose
    // vehicles are separate equations, and to 1e-12 m on `rapier`, where both bodies share
    // one world's solver (its arithmetic per body is the same, and measured they agree bit
    // for bit; the bound is the issue's).
    let (a, b) = (reference(), cf2x_pyb());
    let specs = [
        spec("a", &a, [0.0, 0.0, 10.0]),
        spec("b", &b, [20.0, 0.0, 10.0]),
    ];
    let (trim_a, trim_b) = (a.hover_trim(), b.hover_trim());
    let dt = 0.001;
    for kind in [ModelKind::Full, ModelKind::Rapier] {
        let mut world = World::new(kind, &specs, &[], &WorldOptions::default()).expect("a world");
        let mut alone: Vec<Box<dyn Model>> = specs
            .iter()
            .map(|s| build(kind, &s.airframe, &s.initial, &ModelOptions::default()))
            .collect();
        let mut worst = 0.0f64;
        for k in 0..2000u64 {
            let t = k as f64 * dt;
            let u = [
                pulsed(trim_a, 0, 0.02, 100, 200, k),
                pulsed(trim_b, 1, 0.01, 300, 400, k),
            ];
            world.step(t, &u, dt).expect("a step");
            for (i, m) in alone.iter_mut().enumerate() {
                m.step(t, &u[i], dt);
                let (w, l) = (world.state(i).expect("vehicle"), m.state());
                let dp = (w.position_earth_m - l.position_earth_m).abs().max();
                let da = [
                    w.attitude.roll_rad - l.attitude.roll_rad,
                    w.attitude.pitch_rad - l.attitude.pitch_rad,
                    w.attitude.yaw_rad - l.attitude.yaw_rad,
                ]
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs()));
                match kind {
                    ModelKind::Full => assert!(w == l, "vehicle {i} at step {k}: {w:?} vs {l:?}"),
                    _ => worst = worst.max(dp).max(da),
                }
            }
        }
        assert!(worst <= 1e-12, "{kind}: {worst:e}");
        // The pulses moved them: a test of two vehicles at rest would prove nothing.
        let tilt = world.state(0).expect("a").attitude.roll_rad.abs()
            + world.state(0).expect("a").attitude.pitch_rad.abs();
        assert!(tilt > 1e-3, "{kind}: {tilt}");
    }
}

#[test]
fn the_wind_blows_on_every_vehicle_of_a_world_as_on_each_alone() {
    // A steady 3 m/s wind along x with a 2 m/s gust along y, on the body-drag reference and
    // the Crazyflie (rotor drag) 20 m apart, open loop at trim: each must fly as its lone
    // model does in the same wind, bit for bit on `full` and to 1e-12 m on `rapier` (as
    // above), and be blown downwind (a world that left the wind out would fail both).
    let (a, b) = (
        Airframe::builtin("quadrotor_drag").expect("built in"),
        Airframe::builtin("crazyflie").expect("built in"),
    );
    let wind = WindField {
        steady_earth_mps: Vector3::new(3.0, 0.0, 0.0),
        gusts: vec![Gust {
            start_s: 0.3,
            duration_s: 0.5,
            peak_earth_mps: Vector3::new(0.0, 2.0, 0.0),
        }],
        turbulence: None,
    };
    let specs = [
        spec("a", &a, [0.0, 0.0, 10.0]),
        spec("b", &b, [20.0, 0.0, 10.0]),
    ];
    let u = [a.hover_trim(), b.hover_trim()];
    let options = WorldOptions::default().with(|o| o.wind = Some(wind.clone()));
    let dt = 0.001;
    for kind in [ModelKind::Full, ModelKind::Rapier] {
        let mut world = World::new(kind, &specs, &[], &options).expect("a world");
        let lone_options = ModelOptions::default().with(|o| o.wind = Some(&wind));
        let mut alone: Vec<Box<dyn Model>> = specs
            .iter()
            .map(|s| build(kind, &s.airframe, &s.initial, &lone_options))
            .collect();
        let mut worst = 0.0f64;
        for k in 0..1000u64 {
            let t = k as f64 * dt;
            world.step(t, &u, dt).expect("a step");
            assert_eq!(world.wind_earth_mps(t), wind.velocity_earth_mps(t));
            for (i, m) in alone.iter_mut().enumerate() {
                m.step(t, &u[i], dt);
                let (w, l) = (world.state(i).expect("vehicle"), m.state());
                match kind {
                    ModelKind::Full => assert!(w == l, "vehicle {i} at step {k}: {w:?} vs {l:?}"),
                    _ => {
                        let dp = (w.position_earth_m - l.position_earth_m).abs().max();
                        let dv = (w.velocity_body_mps - l.velocity_body_mps).abs().max();
                        worst = worst.max(dp).max(dv);
                    }
                }
            }
        }
        assert!(worst <= 1e-12, "{kind}: {worst:e}");
        for (i, s) in specs.iter().enumerate() {
            let moved =
                world.state(i).expect("vehicle").position_earth_m - s.initial.position_earth_m;
            // In 1 s the drag of the 3 m/s wind moves them 0.18 and 0.34 m downwind and the
            // gust 3 and 5 cm across (measured): 1 cm and 1 mm are far above rounding and
            // far below either.
            assert!(
                moved.x > 1e-2 && moved.y > 1e-3,
                "{kind} {}: {moved:?}",
                s.name
            );
        }
    }
}

/// The lower vehicle's height under the upper one held at `z_upper_m`, from the closed-form
/// push integrated independently: over each step the push is that of the gap at the step's
/// start, so the motion is exactly uniformly accelerated.
fn closed_form_fall(
    downwash: &Downwash,
    mass_kg: f64,
    z0_m: f64,
    z_upper_m: f64,
    dt_s: f64,
    steps: u64,
) -> f64 {
    let (mut z, mut w) = (z0_m, 0.0);
    for _ in 0..steps {
        let a = -downwash.force_n(z_upper_m - z, 0.0) / mass_kg;
        z += w * dt_s + 0.5 * a * dt_s * dt_s;
        w += a * dt_s;
    }
    z
}

#[test]
fn a_vehicle_under_another_falls_as_the_closed_form_downwash_says() {
    // A cf2x held open loop at trim 0.5 m under another (gym-pybullet-drones' PYB_DW
    // coefficients, c1 = 2267.18 N, c2 = 0.16, c3 = −0.11 m): the push, 0.30 N at first
    // against its 0.26 N weight, takes it down through the wake's zero-width height
    // (Δz = 0.6875 m) by 0.90 m in 0.5 s, to 1.40 m below the other. The upper one, with none
    // above, holds still. On `full` RK4 integrates a push held over each step exactly, so
    // the lower's height must equal the closed form's to rounding: 1e-9 m allows a million
    // steps' worth. On `rapier` (symplectic Euler) the error against the continuous motion
    // is first order in dt: halving dt must halve it (a ratio of 1.6 to 2.5).
    let af = cf2x_pyb();
    let downwash = Downwash::of(&af).expect("cf2x has dw_coeff");
    let trim = af.hover_trim();
    let specs = [
        spec("low", &af, [0.0, 0.0, 1.0]),
        spec("high", &af, [0.0, 0.0, 1.5]),
    ];
    let options = WorldOptions::default().with(|o| o.downwash = true);
    let duration_s = 0.5;
    let fly = |kind: ModelKind, dt: f64| -> (f64, f64) {
        let mut world = World::new(kind, &specs, &[], &options).expect("a world");
        let steps = (duration_s / dt).round() as u64;
        for k in 0..steps {
            world
                .step(k as f64 * dt, &[trim, trim], dt)
                .expect("a step");
        }
        let z = |i| world.state(i).expect("vehicle").position_earth_m.z;
        (z(0), z(1))
    };
    let dt = 0.001;
    let (low, high) = fly(ModelKind::Full, dt);
    let expect = closed_form_fall(&downwash, af.mass_kg, 1.0, 1.5, dt, 500);
    assert!(
        (high - 1.5).abs() < 1e-12,
        "the upper vehicle moved to {high}"
    );
    assert!(expect < 0.3, "the closed form fell only to {expect}");
    assert!(
        (low - expect).abs() < 1e-9,
        "full {low} vs closed form {expect}"
    );
    // rapier against the continuous motion (the closed form at dt = 1 µs, within 1e-6 m of
    // its limit).
    let exact = closed_form_fall(&downwash, af.mass_kg, 1.0, 1.5, 1e-6, 500_000);
    let errors: Vec<f64> = [0.002, 0.001, 0.0005]
        .iter()
        .map(|&dt| (fly(ModelKind::Rapier, dt).0 - exact).abs())
        .collect();
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!((1.6..2.5).contains(&ratio), "rapier errors {errors:?}");
    }
    // Without the downwash nothing falls: the test sees the push, not something else.
    let mut still =
        World::new(ModelKind::Full, &specs, &[], &WorldOptions::default()).expect("world");
    for k in 0..500 {
        still
            .step(k as f64 * dt, &[trim, trim], dt)
            .expect("a step");
    }
    let z = still.state(0).expect("low").position_earth_m.z;
    assert!((z - 1.0).abs() < 1e-9, "{z}");
}

#[test]
fn impossible_worlds_are_refused_by_name() {
    let af = cf2x_pyb();
    let one = [spec("a", &af, [0.0, 0.0, 1.0])];
    let err = |kind, specs: &[VehicleSpec], options: &WorldOptions| match World::new(
        kind,
        specs,
        &[],
        options,
    ) {
        Ok(_) => panic!("accepted"),
        Err(e) => e,
    };
    let d = WorldOptions::default();
    assert_eq!(err(ModelKind::Full, &[], &d), WorldError::Empty);
    assert_eq!(
        err(ModelKind::Linear, &one, &d),
        WorldError::Model(ModelKind::Linear)
    );
    let twice = [
        spec("a", &af, [0.0, 0.0, 1.0]),
        spec("a", &af, [5.0, 0.0, 1.0]),
    ];
    assert_eq!(
        err(ModelKind::Full, &twice, &d),
        WorldError::DuplicateName("a".into())
    );
    let many: Vec<VehicleSpec> = (0..=MAX_VEHICLES)
        .map(|i| spec(&format!("v{i}"), &af, [i as f64, 0.0, 1.0]))
        .collect();
    assert_eq!(
        err(ModelKind::Full, &many, &d),
        WorldError::TooMany(MAX_VEHICLES + 1)
    );
    // The downwash needs every airframe's coefficients; the reference airframe has none.
    let mixed = [
        spec("cf", &af, [0.0, 0.0, 1.0]),
        spec("ref", &reference(), [5.0, 0.0, 1.0]),
    ];
    let dw = d.clone().with(|o| o.downwash = true);
    let e = err(ModelKind::Rapier, &mixed, &dw);
    assert!(e.to_string().contains("vehicle 'ref'"), "{e}");
    let mut world = World::new(ModelKind::Full, &one, &[], &d).expect("one vehicle");
    assert_eq!(
        world.step(0.0, &[], 0.001),
        Err(WorldError::Throttles {
            given: 0,
            vehicles: 1
        })
    );
}

#[test]
fn rapier_and_full_agree_on_eight_vehicles_in_each_others_wake_to_first_order() {
    // Four stacks of two cf2x, 0.5 m apart in height and 1 cm apart sideways (inside the
    // wake, 3 cm wide there), each lower one pushed down by its upper one while its own
    // pulse tilts it: the interactions and the bodies' motion differ per vehicle. rapier
    // (symplectic Euler) and full (RK4) differ by a first-order error in dt, so halving dt
    // must halve their largest difference over every vehicle (a ratio of 1.6 to 2.5), and
    // it must be small: below 0.5 mm at 1 ms, where the lower vehicles fall about 0.9 m
    // (measured 91 µm).
    let af = cf2x_pyb();
    let trim = af.hover_trim();
    let mut specs = Vec::new();
    for (c, (x, y)) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)]
        .into_iter()
        .enumerate()
    {
        specs.push(spec(&format!("low{c}"), &af, [x, y, 1.0]));
        specs.push(spec(&format!("high{c}"), &af, [x + 0.01, y, 1.5]));
    }
    let options = WorldOptions::default().with(|o| o.downwash = true);
    let fly = |kind: ModelKind, dt: f64| -> Vec<State> {
        let mut world = World::new(kind, &specs, &[], &options).expect("a world");
        let steps = (0.5 / dt).round() as u64;
        let ms = (0.001 / dt).round() as u64;
        for k in 0..steps {
            let u: Vec<Throttles> = (0..specs.len())
                .map(|i| {
                    pulsed(
                        trim,
                        i % 4,
                        0.002,
                        50 * ms * (i as u64 % 3),
                        50 * ms * (i as u64 % 3 + 1),
                        k,
                    )
                })
                .collect();
            world.step(k as f64 * dt, &u, dt).expect("a step");
        }
        world.states()
    };
    let gap = |dt: f64| -> f64 {
        let (r, f) = (fly(ModelKind::Rapier, dt), fly(ModelKind::Full, dt));
        r.iter()
            .zip(&f)
            .map(|(a, b)| (a.position_earth_m - b.position_earth_m).abs().max())
            .fold(0.0, f64::max)
    };
    let (coarse, fine) = (gap(0.001), gap(0.0005));
    assert!(coarse < 5e-4, "{coarse}");
    let ratio = coarse / fine;
    assert!((1.6..2.5).contains(&ratio), "{coarse} {fine}");
    // The lower vehicles did fall, and tipped.
    let states = fly(ModelKind::Full, 0.001);
    assert!(states[0].position_earth_m.z < 0.5, "{:?}", states[0]);
    assert!(states.iter().any(|s| s.attitude.roll_rad.abs() > 1e-3));
}

#[test]
fn pilots_fly_each_vehicle_of_a_world_as_its_lone_run_does() {
    // Two vehicles 20 m apart: one under the cascaded PID through noisy sensors (IMU and
    // motion capture with a 4 ms latency) stepping up 1 m at t = 0.5 s, the other open loop
    // under a roll pulse. Flown together by world::fly, each one's samples (states, throttles,
    // the sensors' readings) must equal its single-vehicle Runner's with the same pilot: bit
    // for bit on full, where the pilot is the same code and the world steps each vehicle's
    // own model; to 1e-12 on rapier (m, rad, m/s, rad/s and throttle), whose world has CCD on
    // and a collider per primitive, which moves the last bits of the PID's vehicle (measured: at
    // most 2.4e-14).
    use quadsim::control::{CascadedPid, PidGains, Reference, ReferenceSchedule, Setpoint};
    use quadsim::input::{Channel, InputSchedule, Pulse};
    use quadsim::sensors::{ImuNoise, PoseNoise, SensorOptions, Sensors};
    use quadsim::sim::{Drive, Pilot, RunOptions, Runner, Sample, Simulator};
    let (a, b) = (reference(), cf2x_pyb());
    let specs = [
        spec("pid", &a, [0.0, 0.0, 10.0]),
        spec("open", &b, [20.0, 0.0, 10.0]),
    ];
    let options = RunOptions::default().with(|o| {
        o.dt_s = 0.001;
        o.duration_s = 1.5;
        o.sample_s = 0.01;
    });
    let start = Reference::hold(Vector3::new(0.0, 0.0, 10.0), 0.0);
    let reference = ReferenceSchedule::new(
        start,
        vec![Setpoint {
            at_s: 0.5,
            reference: Reference::hold(Vector3::new(0.0, 0.0, 11.0), 0.0),
        }],
    );
    let none = InputSchedule::new(&a, &[], options.dt_s).expect("no pulses");
    let pulse = [Pulse {
        channel: Channel::Roll,
        start_s: 0.2,
        duration_s: 0.1,
        amplitude: 0.005,
    }];
    let open = InputSchedule::new(&b, &pulse, options.dt_s).expect("a pulse");
    let sensors = || {
        Sensors::new(
            SensorOptions::default().with(|o| {
                o.seed = 11;
                o.latency_s = 0.004;
                o.imu = ImuNoise {
                    gyro_noise_density_radps_per_sqrt_hz: 1.6e-4,
                    accel_noise_density_mps2_per_sqrt_hz: 2.0e-3,
                    ..ImuNoise::default()
                };
                o.pose = PoseNoise {
                    position_noise_std_m: 0.001,
                    attitude_noise_std_rad: 0.002,
                    velocity_noise_std_mps: 0.0,
                };
            }),
            options.dt_s,
        )
        .expect("sensors")
    };
    for kind in [ModelKind::Full, ModelKind::Rapier] {
        let (mut pid_w, mut pid_l) = (
            CascadedPid::new(&a, PidGains::default()),
            CascadedPid::new(&a, PidGains::default()),
        );
        let mut pilots = vec![
            Pilot::new(
                Drive::ClosedLoop {
                    controller: &mut pid_w,
                    reference: &reference,
                    disturbance: &none,
                },
                options.dt_s,
            )
            .expect("pilot")
            .with_sensors(sensors(), a.hover_trim()),
            Pilot::new(Drive::OpenLoop(&open), options.dt_s).expect("pilot"),
        ];
        let mut world = World::new(kind, &specs, &[], &WorldOptions::default()).expect("world");
        let mut together: Vec<Vec<Sample>> = vec![Vec::new(), Vec::new()];
        quadsim::world::fly(&mut world, &mut pilots, &options, &mut |i, s| {
            together[i].push(*s);
            Ok(())
        })
        .expect("flown");
        let lone = |spec: &VehicleSpec, drive: Drive<'_>, with: Option<Sensors>| -> Vec<Sample> {
            let model = build(
                kind,
                &spec.airframe,
                &spec.initial,
                &ModelOptions::default(),
            );
            let sim = Simulator::new(model, options.dt_s).expect("sim");
            let mut r = Runner::new(sim, drive, &options, None).expect("runner");
            if let Some(s) = with {
                r = r.with_sensors(s, spec.airframe.hover_trim());
            }
            let mut out = Vec::new();
            while let Some(s) = r.next_sample().expect("sample") {
                out.push(s);
            }
            out
        };
        let pid_alone = lone(
            &specs[0],
            Drive::ClosedLoop {
                controller: &mut pid_l,
                reference: &reference,
                disturbance: &none,
            },
            Some(sensors()),
        );
        let open_alone = lone(&specs[1], Drive::OpenLoop(&open), None);
        for (i, alone) in [pid_alone, open_alone].iter().enumerate() {
            assert_eq!(together[i].len(), 151, "{kind}: vehicle {i}");
            for (w, l) in together[i].iter().zip(alone) {
                // A world reports contacts as events, not as the single-vehicle ground
                // contact: open air has neither.
                if kind == ModelKind::Full {
                    assert!(w == l, "{kind}: vehicle {i} at {} s:\n{w:?}\n{l:?}", w.t_s);
                    continue;
                }
                let numbers = |s: &Sample| -> Vec<f64> {
                    let mut v = s.state.to_vector().as_slice().to_vec();
                    v.extend(s.throttles);
                    if let Some(m) = s.measured {
                        v.extend(m.state.to_vector().as_slice());
                    }
                    v
                };
                let (nw, nl) = (numbers(w), numbers(l));
                assert_eq!(nw.len(), nl.len());
                let worst = nw
                    .iter()
                    .zip(&nl)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                assert!(
                    worst <= 1e-12 && w.t_s == l.t_s,
                    "{kind}: vehicle {i} at {} s: {worst:e}",
                    w.t_s
                );
            }
        }
        // The PID climbed to its new setpoint, the open-loop vehicle rolled.
        let last = |i: usize| together[i].last().expect("samples").state;
        assert!(last(0).position_earth_m.z > 10.5, "{kind}: {:?}", last(0));
        assert!(
            last(1).attitude.roll_rad.abs() > 1e-3,
            "{kind}: {:?}",
            last(1)
        );
    }
}
