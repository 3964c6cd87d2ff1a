//! Updates one controller N times along a minimum-snap course, without stepping a model, for
//! instruction counts under valgrind: `valgrind --tool=callgrind
//! target/release/examples/se3_cost se3 2000` (and `pid`, the cascaded PID on the same
//! reference; `sample`, the trajectory sampled alone; `se3_crazyflie`, the SE(3) controller
//! on the Crazyflie, with its drag and motor-lag compensation). The per-update cost is the
//! difference between two counts. Each variant checks at the end that its throttles are
//! finite and in [0, 1].

use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::control::{
    CascadedPid, Controller, Measurement, PidGains, Reference, Se3Controller, Se3Gains,
};
use quadsim::frames::State;
use quadsim::trajectory::{MinSnap, Timing};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let which = args.next().unwrap_or_else(|| "se3".into());
    let updates: u64 = args.next().map(|n| n.parse()).transpose()?.unwrap_or(2000);
    let name = if which == "se3_crazyflie" {
        "crazyflie"
    } else {
        "quadrotor"
    };
    let af = Airframe::builtin(name)?;
    let points: Vec<Vector3<f64>> = [
        [0.0, 0.0, 10.0],
        [3.0, 1.0, 10.5],
        [5.0, 4.0, 10.0],
        [2.0, 6.0, 10.5],
        [0.0, 3.0, 10.0],
    ]
    .iter()
    .map(|p| Vector3::from(*p))
    .collect();
    let traj = MinSnap::new(&points, None, &Timing::Speed(1.5), 7)?;
    let mut controller: Box<dyn Controller> = match which.as_str() {
        "pid" => Box::new(CascadedPid::new(&af, PidGains::default())),
        _ => Box::new(Se3Controller::new(&af, Se3Gains::default())),
    };
    let mut sum = [0.0; 4];
    for k in 0..updates {
        let t = k as f64 * 0.001 % traj.end_s();
        let f = traj.sample(t);
        if which == "sample" {
            sum[0] += f.snap_mps4.x;
            continue;
        }
        // The vehicle 1 cm off the reference, level, moving with it.
        let state = State {
            velocity_body_mps: f.velocity_mps,
            ..State::at_rest(f.position_m + Vector3::new(0.01, 0.0, 0.0))
        };
        let measured = Measurement {
            state,
            specific_force_body_mps2: None,
            rotor_speeds_radps: None,
            contact: None,
        };
        let d = controller.update(t, &measured, &Reference::from_flat(&f));
        assert!(d.iter().all(|d| (0.0..=1.0).contains(d)), "{d:?}");
        for (s, d) in sum.iter_mut().zip(d) {
            *s += d;
        }
    }
    println!("{which}: {updates} updates, sums {sum:?}");
    Ok(())
}
