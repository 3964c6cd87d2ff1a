//! The CrazyPAD motor logs against the real vehicle: the Crazyflie command map holds it up, and
//! the rotor numbering and the roll sign hold.

use crate::common::crazypad;
use quadsim::flightlog::{CfusdOptions, FlightLog};

/// A motor log's table, imported in the library.
fn motor_log(name: &str) -> FlightLog {
    quadsim::flightlog::import_cfusd(
        &crazypad().join("motor_data").join(name),
        &CfusdOptions::default(),
        None,
    )
    .expect("imports")
}

/// Each rotor's thrust (N) through the built-in Crazyflie's command map, row by row.
fn thrusts(log: &FlightLog) -> [Vec<f64>; 4] {
    let af = quadsim::airframe::Airframe::builtin("crazyflie").expect("built in");
    let vbat = log.column("vbat_v").expect("vbat_v");
    std::array::from_fn(|i| {
        let pwm = log.column(&format!("pwm{}", i + 1)).expect("pwm");
        let r = &af.rotors[i];
        pwm.iter()
            .zip(vbat)
            .map(|(c, v)| r.throttle_of_command(*c, *v).expect("a map") * r.thrust_per_throttle_n)
            .collect()
    })
}

#[test]
fn the_crazyflie_command_map_holds_the_real_vehicle_up() {
    // Bitcraze's PWM-and-voltage thrust cubic (legacy propellers) on six real flights: over
    // the time in the air (above 0.3 m) the mean of the four thrusts must carry the
    // airframe's 0.03 kg (a Crazyflie 2.1 with its uSD deck), since the mean vertical
    // acceleration over a flight that climbs, holds and descends is about 0 (the estimate's
    // vz starts and ends near 0). Measured -2.8% to +4.3% of the weight over the six (0.294 N
    // against 0.2943 N on E8_log00); 8% allows for the cubic's own fit to Bitcraze's thrust
    // stand and the battery's sag under load, and a map read in the wrong unit, with a wrong
    // voltage or full scale would be off by far more (a 10% error in the voltage moves the
    // thrust by about 20%).
    let weight = 0.03 * 9.81;
    for name in [
        "E8_log00", "E8_log01", "E8_log02", "E9_log00", "E9_log01", "E9_log02",
    ] {
        let log = motor_log(name);
        let f = thrusts(&log);
        let z = log.column("z").expect("z");
        let air: Vec<usize> = (0..log.len()).filter(|k| z[*k] > 0.3).collect();
        let mean = air
            .iter()
            .map(|k| f.iter().map(|r| r[*k]).sum::<f64>())
            .sum::<f64>()
            / air.len() as f64;
        assert!(air.len() > 1000, "{name}: {} samples in the air", air.len());
        assert!(
            (mean / weight - 1.0).abs() < 0.08,
            "{name}: {mean} N against {weight} N"
        );
    }
}

#[test]
fn the_rotor_numbering_and_roll_sign_hold_on_the_real_vehicle() {
    // In quadsim's numbering rotors 3 and 4 are on the left: more thrust there rolls the
    // vehicle right side down, positive roll. On six real flights the roll acceleration
    // (the logged roll differentiated twice, 50 ms smoothing) follows the left-right thrust
    // difference a few samples later (the motors lag): correlation at 40 ms measured 0.51 to
    // 0.75. A swapped side or sign gives the negative; 0.25 is far from both and from noise
    // (about 0.03 over 2,000 samples).
    for name in [
        "E8_log00", "E8_log01", "E8_log02", "E9_log00", "E9_log01", "E9_log02",
    ] {
        let log = motor_log(name);
        let f = thrusts(&log);
        let (t, roll, z) = (
            log.t_s(),
            log.column("roll").expect("roll"),
            log.column("z").expect("z"),
        );
        let n = log.len();
        let diff = |x: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|k| {
                    let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
                    (x[b] - x[a]) / (t[b] - t[a])
                })
                .collect()
        };
        let smooth = |x: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|k| {
                    let (a, b) = (k.saturating_sub(2), (k + 2).min(n - 1));
                    x[a..=b].iter().sum::<f64>() / (b - a + 1) as f64
                })
                .collect()
        };
        // The correlation of an angular acceleration with a thrust pattern 40 ms before.
        let corr = |angle: &[f64], pattern: [f64; 4]| -> f64 {
            let accel = smooth(&diff(&diff(angle)));
            let moment: Vec<f64> = smooth(
                &(0..n)
                    .map(|k| (0..4).map(|i| pattern[i] * f[i][k]).sum())
                    .collect::<Vec<_>>(),
            );
            let lag = 4;
            let (a, b): (Vec<f64>, Vec<f64>) = (0..n - lag)
                .filter(|k| z[*k] > 0.3)
                .map(|k| (accel[k + lag], moment[k]))
                .unzip();
            let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
            let (ma, mb) = (mean(&a), mean(&b));
            let cov: f64 = a.iter().zip(&b).map(|(x, y)| (x - ma) * (y - mb)).sum();
            let var = |v: &[f64], m: f64| v.iter().map(|x| (x - m) * (x - m)).sum::<f64>();
            cov / (var(&a, ma) * var(&b, mb)).sqrt()
        };
        let roll_corr = corr(roll, [-1.0, -1.0, 1.0, 1.0]);
        assert!(roll_corr > 0.25, "{name}: roll correlation {roll_corr}");
        // Yaw tells front from back: each rotor's reaction torque is its yaw sign s_i times
        // a fixed fraction of its thrust, s = (+1, -1, +1, -1) in quadsim's numbering
        // (crazyflie.urdf). Measured 0.16-0.29; the Crazyflie's own numbering read as
        // quadsim's (rotors 1 and 2 swapped with their spins) gives the negative of it.
        let yaw = log.column("yaw").expect("yaw");
        let yaw_corr = corr(yaw, [1.0, -1.0, 1.0, -1.0]);
        assert!(yaw_corr > 0.1, "{name}: yaw correlation {yaw_corr}");
    }
}
