//! Pulse timing is counted in whole steps, so floating-point time never adds or drops a step.

use quadsim::input::{Channel, InputSchedule, Pulse};

#[test]
fn pulse_length_is_exact_in_steps() {
    // 0.1 s at 1 ms is 100 steps although 0.1/0.001 = 100.00000000000001 in f64; a pulse from
    // 5 s is on for steps 5000..5099 exactly.
    let af = crate::common::reference();
    for (dt, start, len, first, count) in [
        (0.001, 5.0, 0.1, 5000u64, 100usize),
        (0.0005, 5.0, 0.1, 10_000, 200),
        (0.003, 0.3, 0.03, 100, 10),
    ] {
        let pulse = Pulse {
            channel: Channel::Pitch,
            start_s: start,
            duration_s: len,
            amplitude: 0.02,
        };
        let s = InputSchedule::new(&af, &[pulse], dt).expect("valid pulse");
        let on: Vec<u64> = (0..(20.0 / dt) as u64)
            .filter(|k| s.throttles_at(*k) != s.trim())
            .collect();
        assert_eq!(on.len(), count, "dt {dt}: pulse on for {} steps", on.len());
        assert_eq!(on[0], first, "dt {dt}: first step {}", on[0]);
        assert_eq!(
            *on.last().expect("on"),
            first + count as u64 - 1,
            "dt {dt}: contiguous"
        );
    }
}

#[test]
fn maneuver_pulses_map_through_the_inverse_of_eq_62() {
    // M⁻¹ = Mᵀ/4 for the reference airframe: a unit roll maneuver is (-1, -1, 1, 1)/4 per rotor.
    let af = crate::common::reference();
    let expect = [
        (Channel::Roll, [-1.0, -1.0, 1.0, 1.0]),
        (Channel::Pitch, [1.0, -1.0, -1.0, 1.0]),
        (Channel::Yaw, [-1.0, 1.0, -1.0, 1.0]),
        (Channel::Heave, [1.0, 1.0, 1.0, 1.0]),
    ];
    for (channel, m_row) in expect {
        let d = channel.throttle_direction(&af).expect("invertible");
        for (got, want) in d.iter().zip(m_row) {
            assert!((got - want / 4.0).abs() < 1e-15, "{channel:?}: {d:?}");
        }
    }
    assert_eq!(
        Channel::Rotor3.throttle_direction(&af).expect("rotor"),
        [0.0, 0.0, 1.0, 0.0]
    );
}

#[test]
fn bad_pulses_and_steps_are_refused() {
    let af = crate::common::reference();
    let ok = Pulse {
        channel: Channel::Roll,
        start_s: 1.0,
        duration_s: 0.1,
        amplitude: 0.02,
    };
    for dt in [0.0, -0.001, f64::NAN, f64::INFINITY] {
        assert!(
            InputSchedule::new(&af, &[ok], dt).is_err(),
            "dt {dt} accepted"
        );
    }
    for bad in [
        Pulse {
            start_s: -1.0,
            ..ok
        },
        Pulse {
            duration_s: f64::NAN,
            ..ok
        },
        Pulse {
            amplitude: f64::INFINITY,
            ..ok
        },
    ] {
        let err = InputSchedule::new(&af, &[ok, bad], 0.001).expect_err("refused");
        assert!(err.to_string().contains("pulse 2"), "{err}");
    }
}
