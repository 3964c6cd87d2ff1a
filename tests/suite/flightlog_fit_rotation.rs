//! Issue 31: the terms that let a fit explain a real vehicle's rotation, each recovered from
//! synthetic truth within three standard errors: a delay between the logged commands and
//! their effect, the blade-flapping moment, the centre of mass's offset and the (not
//! physical) torque effectiveness. The logs are those of `flightlog_fit`: quadsim's Crazyflie
//! flown under its PID to random waypoints with shaken throttles, measured with
//! motion-capture noise.

use crate::flightlog_fit::flight_columns;
use quadsim::airframe::Airframe;
use quadsim::flightlog::{fit, FitOptions, FitParameter};

/// Every estimate of `names` within three standard errors of its truth: the estimates are
/// normal about the truth to first order, and the clustered standard errors account for the
/// errors that one start point's horizons share.
fn within_three_sigma(f: &quadsim::flightlog::Fit, expected: &[(&str, f64)]) {
    for (name, value) in expected {
        let e = f.estimates.iter().find(|e| e.name == *name).expect(name);
        assert!(
            (e.value - value).abs() < 3.0 * e.std_error && !e.at_bound,
            "{name}: {} ± {}, truth {value}",
            e.value,
            e.std_error
        );
    }
    assert!(f.trustworthy(), "{:?}", f.distrust);
}

#[test]
fn a_command_delay_flapping_and_the_torque_effectiveness_are_recovered() {
    // The truth: commands that act 30 ms after they are logged (the log's throttle row k is
    // what the vehicle got 3 rows later), a flapping moment of -5e-8 kg·m/rad (NanoBench's
    // Crazyflie fits -6e-8 with its torques taken as logged), the centre of mass 2 mm ahead
    // and 1 mm to the right, and then the rotors' arms at 0.7 and 0.8, which the fit must
    // read as effectiveness_x = 0.7 and _y = 0.8 (rotors at e (r - d), the fit's form).
    let nominal = Airframe::builtin("crazyflie").expect("built in");
    let mut truth = nominal.clone();
    for r in &mut truth.rotors {
        r.flapping_coeff_kg_m_per_rad = -5e-8;
        r.position_body_m.x = 0.8 * (r.position_body_m.x - 0.002);
        r.position_body_m.y = 0.7 * (r.position_body_m.y + 0.001);
    }
    let delayed = |seed| {
        let (mut t_s, names, mut cols) = flight_columns(&truth, 20.0, seed);
        for (c, name) in cols.iter_mut().zip(&names) {
            if name.starts_with("throttle") {
                c.drain(..3);
            } else {
                c.truncate(c.len() - 3);
            }
        }
        t_s.truncate(t_s.len() - 3);
        crate::common::log_of(t_s, &names, cols)
    };
    let train = [delayed(11), delayed(12)];
    let options = FitOptions::default().with(|o| {
        o.parameters = vec![
            FitParameter::Flapping,
            FitParameter::CentreOfMass,
            FitParameter::Effectiveness,
            FitParameter::Delay,
        ];
        o.min_height_m = -10.0;
    });
    let f = fit(&train, &nominal, &options, &|_| {}).expect("fits");
    within_three_sigma(
        &f,
        &[
            ("flapping_coeff_kg_m_per_rad", -5e-8),
            ("centre_of_mass_x_m", 0.002),
            ("centre_of_mass_y_m", -0.001),
            ("effectiveness_x", 0.7),
            ("effectiveness_y", 0.8),
            ("command_delay_s", 0.03),
        ],
    );
    let delay = f.estimates.last().expect("the delay");
    assert_eq!(f.command_delay_s, delay.value);
    // A delay known to a millisecond is one a 100 Hz log resolves (its rows are 10 ms).
    assert!(delay.std_error < 0.001, "{delay:?}");
}

#[test]
fn the_induced_inflow_is_recovered() {
    // The truth: an inflow coefficient k_z of 2e-6 kg/rad (nominal 7.553e-7), which damps
    // the climb and, through the hubs' motion when the body turns, the roll and pitch.
    let nominal = Airframe::builtin("crazyflie").expect("built in");
    let mut truth = nominal.clone();
    for r in &mut truth.rotors {
        r.inflow_coeff_kg_per_rad = Some(2e-6);
    }
    let train = [1, 2].map(|seed| {
        let (t_s, names, cols) = flight_columns(&truth, 20.0, 30 + seed);
        crate::common::log_of(t_s, &names, cols)
    });
    let options = FitOptions::default().with(|o| {
        o.parameters = vec![FitParameter::Inflow];
        o.min_height_m = -10.0;
    });
    let f = fit(&train, &nominal, &options, &|_| {}).expect("fits");
    within_three_sigma(&f, &[("inflow_coeff_kg_per_rad", 2e-6)]);
}
