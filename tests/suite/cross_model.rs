//! Cross-model validation on the paper's five experiments (impulse at 5 s for 0.1 s, 20 s,
//! start at rest at 10 m): rapier against full, full against nonlinear, nonlinear against
//! linear, and the paper's claims C1-C6 (model notes) as assertions with numbers.

use crate::common::*;
use quadsim::input::{Channel, Pulse};
use quadsim::models::ModelKind;
use quadsim::sim::Trajectory;

/// Peak |rate| (p, q, r) along a trajectory, rad/s.
fn peak_rate(t: &Trajectory) -> f64 {
    peak(t, |s| s.rates_body_radps.amax())
}

/// Peak elevation change from the 10 m start, m.
fn peak_elevation_change(t: &Trajectory) -> f64 {
    peak(t, |s| s.position_earth_m.z - 10.0)
}

fn final_state(t: &Trajectory) -> quadsim::frames::State {
    t.samples.last().expect("samples").state
}

/// rapier integrates with symplectic Euler (first order) while full uses RK4 at the same step
/// (its error is ~1e-12 here, negligible). So rapier - full must (a) halve when dt halves,
/// (b) for the angles, stay below dt · peak rate: symplectic Euler's pose lags its velocity by
/// about half a step, and we allow twice that, and (c) for every quantity, equal rapier's own
/// discretisation error estimated by Richardson extrapolation, |r(dt) - r(dt/2)| ≈ ½|r(dt) - exact|,
/// within a factor 2.5 (2 in the limit): a modelling difference between rapier and full would
/// not shrink with dt and would break (a) and (c).
#[test]
fn rapier_matches_full_to_first_order_in_dt() {
    let af = reference();
    let dt = 0.001;
    for (name, pulses) in experiments() {
        let full = fly(&af, ModelKind::Full, &pulses, &paper_options(dt));
        let r1 = fly(&af, ModelKind::Rapier, &pulses, &paper_options(dt));
        let r2 = fly(&af, ModelKind::Rapier, &pulses, &paper_options(dt / 2.0));
        let e1 = max_diff(&r1, &full);
        let e2 = max_diff(&r2, &full);
        let self_err = max_diff(&r1, &r2);
        let rate = peak_rate(&full);
        println!(
            "{name:9}: rapier-full at 1 ms: roll {:.2e} pitch {:.2e} yaw {:.2e} rad, elevation {:.2e} m, rates {:.2e} rad/s; \
             at 0.5 ms: roll {:.2e} pitch {:.2e} yaw {:.2e} elevation {:.2e}",
            e1.roll, e1.pitch, e1.yaw, e1.elevation, e1.rates, e2.roll, e2.pitch, e2.yaw, e2.elevation
        );
        let quantities = [
            (
                "roll",
                e1.roll,
                e2.roll,
                self_err.roll,
                peak(&full, |s| s.attitude.roll_rad),
            ),
            (
                "pitch",
                e1.pitch,
                e2.pitch,
                self_err.pitch,
                peak(&full, |s| s.attitude.pitch_rad),
            ),
            (
                "yaw",
                e1.yaw,
                e2.yaw,
                self_err.yaw,
                peak(&full, |s| s.attitude.yaw_rad),
            ),
            (
                "elevation",
                e1.elevation,
                e2.elevation,
                self_err.elevation,
                peak_elevation_change(&full),
            ),
            ("rates", e1.rates, e2.rates, self_err.rates, rate),
        ];
        for (q, err1, err2, own, excursion) in quantities {
            if excursion < 1e-6 {
                // Not excited by this experiment: both models stay at rounding level.
                assert!(
                    err1 < 1e-9,
                    "{name} {q}: unexcited but rapier-full = {err1:e}"
                );
                continue;
            }
            if err1 < 1e-9 {
                // Exact in rapier too: after the yaw pulse ṙ = 0, which symplectic Euler
                // integrates without error, so only rounding is left.
                continue;
            }
            let ratio = err2 / err1;
            assert!(
                (0.4..0.6).contains(&ratio),
                "{name} {q}: error ratio {ratio:.3} when dt halves (first order: 0.5)"
            );
            assert!(
                err1 <= 2.5 * own,
                "{name} {q}: rapier-full {err1:e} is not rapier's own discretisation error {own:e}"
            );
            if q != "elevation" && q != "rates" {
                assert!(
                    err1 <= dt * rate,
                    "{name} {q}: {err1:e} rad above dt·peak rate = {:e}",
                    dt * rate
                );
            }
        }
    }
}

/// For a single-axis impulse only one angle and its rate move, and for one axis the small-angle
/// equations (37-42) equal the exact ones (eqs 8-10, 17-19: the couplings are products of
/// angles and rates that stay zero). So full and nonlinear attitudes agree to rounding, 1e-9.
/// Under the combined impulse, the dropped terms are third order: e.g. r (cφ tθ - θ)
/// ≈ rθ(θ²/3 - φ²/2) ≈ 1e-5 rad/s with r ≈ 0.01 rad/s and φ, θ ≈ 0.1-0.14 rad, which over 15 s is
/// ~1e-4 rad: we allow 1e-3. The elevation change is itself second order in the angle (thrust
/// tilts, cos φ), and the small-angle model keeps its leading term: the two must agree within
/// 15% of the change.
#[test]
fn full_and_nonlinear_agree_where_small_angles_hold() {
    let af = reference();
    let o = paper_options(0.001);
    for (name, pulses) in experiments() {
        let full = fly(&af, ModelKind::Full, &pulses, &o);
        let non = fly(&af, ModelKind::Nonlinear, &pulses, &o);
        let d = max_diff(&full, &non);
        let dz_full = final_state(&full).position_earth_m.z - 10.0;
        let dz_non = final_state(&non).position_earth_m.z - 10.0;
        println!(
            "{name:9}: full-nonlinear roll {:.2e} pitch {:.2e} yaw {:.2e} rad; elevation change full {dz_full:.4} m, nonlinear {dz_non:.4} m",
            d.roll, d.pitch, d.yaw
        );
        let tol = if name == "attitude" { 1e-3 } else { 1e-9 };
        assert!(
            d.attitude() < tol,
            "{name}: attitude differs by {:e} rad (tolerance {tol:e})",
            d.attitude()
        );
        if dz_full.abs() > 1e-3 {
            let rel = (dz_non - dz_full).abs() / dz_full.abs();
            assert!(
                rel < 0.15,
                "{name}: elevation change {dz_non} m vs {dz_full} m ({:.1}%)",
                rel * 100.0
            );
        } else {
            assert!(
                (dz_non - dz_full).abs() < 1e-9,
                "{name}: elevation {dz_non} vs {dz_full}"
            );
        }
    }
}

/// C1: for a single roll, pitch or yaw impulse the attitudes of the linear and nonlinear models
/// are "nearly the same". With one axis moving, the couplings of eqs 37-42 vanish and the two
/// models are the same equations, so they agree to rounding: 1e-9 rad.
#[test]
fn c1_single_impulse_attitudes_of_linear_and_nonlinear_coincide() {
    let af = reference();
    let o = paper_options(0.001);
    for (name, pulses) in experiments().into_iter().take(3) {
        let non = fly(&af, ModelKind::Nonlinear, &pulses, &o);
        let lin = fly(&af, ModelKind::Linear, &pulses, &o);
        let d = max_diff(&non, &lin);
        let excursion = peak(&non, |s| {
            s.attitude
                .roll_rad
                .abs()
                .max(s.attitude.pitch_rad.abs())
                .max(s.attitude.yaw_rad.abs())
        });
        println!(
            "C1 {name}: peak angle {excursion:.4} rad, linear-nonlinear {:.2e} rad",
            d.attitude()
        );
        assert!(
            excursion > 0.05,
            "{name}: the impulse moves the attitude ({excursion} rad)"
        );
        assert!(
            d.attitude() < 1e-9,
            "{name}: linear and nonlinear attitudes differ by {:e} rad",
            d.attitude()
        );
    }
}

/// C2: pitch is slower than roll because I_xx < I_yy. The initial angular acceleration per unit
/// maneuver is f_tδ l / I: pitch/roll = (l_x/I_y)/(l_y/I_x) = 0.8 for the reference airframe, and
/// the peak rate at the end of the 0.1 s pulse keeps that ratio to within the different damping
/// over the pulse (e^{-0.146} vs e^{-0.137}: 0.5%); we allow 1%.
#[test]
fn c2_pitch_responds_slower_than_roll() {
    let af = reference();
    let i = af.inertia_diagonal_kgm2();
    let (lx, ly) = (0.16, 0.12);
    let predicted = (lx / i.y) / (ly / i.x);
    let exps = experiments();
    for kind in [ModelKind::Full, ModelKind::Nonlinear, ModelKind::Linear] {
        let roll = fly(&af, kind, &exps[0].1, &paper_options(0.001));
        let pitch = fly(&af, kind, &exps[1].1, &paper_options(0.001));
        let p_peak = peak(&roll, |s| s.rates_body_radps.x);
        let q_peak = peak(&pitch, |s| s.rates_body_radps.y);
        let at = |t: &Trajectory, f: fn(&quadsim::frames::State) -> f64| f(&t.samples[510].state); // t = 5.1 s
        let phi = at(&roll, |s| s.attitude.roll_rad);
        let theta = at(&pitch, |s| s.attitude.pitch_rad);
        println!("C2 {kind}: peak p {p_peak:.5} rad/s, peak q {q_peak:.5} rad/s (ratio {:.4}, predicted {predicted:.4}); at 5.1 s φ {phi:.5}, θ {theta:.5}", q_peak / p_peak);
        assert!(
            q_peak < p_peak && theta < phi,
            "{kind}: pitch is not slower than roll"
        );
        assert!(
            (q_peak / p_peak / predicted - 1.0).abs() < 0.01,
            "{kind}: rate ratio {} vs {predicted}",
            q_peak / p_peak
        );
    }
}

/// C3: after a yaw impulse yaw grows linearly for ever: no yaw damping (τ_wz = 0), so r stays at
/// r = τ_zδ δ_y T / I_z and ψ rises by r per second. The input is piecewise constant on step
/// boundaries, where RK4 is exact for ṙ = const: 1e-12 relative.
#[test]
fn c3_yaw_keeps_growing_linearly() {
    let af = reference();
    let r_expected = 0.128 * 0.02 * 0.1 / 0.026;
    for kind in ModelKind::ALL {
        let t = fly(&af, kind, &experiments()[2].1, &paper_options(0.001));
        let after: Vec<_> = t.samples.iter().filter(|s| s.t_s >= 5.1 - 1e-9).collect();
        let r_spread = after
            .iter()
            .map(|s| (s.state.rates_body_radps.z - r_expected).abs())
            .fold(0.0, f64::max);
        let slope = (after.last().expect("samples").state.attitude.yaw_rad
            - after[0].state.attitude.yaw_rad)
            / (after.last().expect("samples").t_s - after[0].t_s);
        println!("C3 {kind}: r after the pulse within {r_spread:.2e} of {r_expected:.6} rad/s; yaw slope {slope:.6} rad/s");
        // rapier holds r to its own first-order error: r is constant after the pulse there too,
        // but the pulse's impulse is integrated with dt-first-order accuracy (≈ dt · ṙ = 1e-4 relative).
        let tol = if kind == ModelKind::Rapier {
            1e-4
        } else {
            1e-12
        };
        assert!(
            r_spread < tol * r_expected,
            "{kind}: yaw rate not constant at {r_expected} ({r_spread:e})"
        );
        assert!(
            (slope / r_expected - 1.0).abs() < tol.max(1e-9),
            "{kind}: yaw slope {slope} vs {r_expected}"
        );
    }
}

/// C4: under attitude impulses the linear model keeps elevation constant (z depends only on w,
/// and w only on heave), while the nonlinear model loses height (thrust tilts away from
/// vertical): more than 0.5 m over 15 s after a roll, pitch or combined impulse. A pure yaw
/// changes no model's elevation: rotation about the thrust axis tilts nothing.
#[test]
fn c4_linear_elevation_stays_constant_under_attitude_impulses() {
    let af = reference();
    let o = paper_options(0.001);
    for (name, pulses) in experiments() {
        if name == "elevation" {
            continue;
        }
        let lin = fly(&af, ModelKind::Linear, &pulses, &o);
        let non = fly(&af, ModelKind::Nonlinear, &pulses, &o);
        let lin_dz = peak_elevation_change(&lin);
        let non_dz = peak_elevation_change(&non);
        println!("C4 {name}: elevation change linear {lin_dz:.2e} m, nonlinear {non_dz:.3} m");
        assert!(lin_dz < 1e-9, "{name}: linear elevation moved {lin_dz} m");
        if name == "yaw" {
            assert!(non_dz < 1e-9, "yaw: nonlinear elevation moved {non_dz} m");
        } else {
            assert!(
                non_dz > 0.5,
                "{name}: nonlinear elevation change only {non_dz} m"
            );
        }
    }
}

/// C5 (not reproduced): the paper sees the nonlinear elevation response slower than the linear
/// one. With the corrected eq 45 (weight enters as -g) and the attitude untouched by a pure heave
/// pulse, eq 45 reduces to ẇ = (4 f_w w + f_t - m g)/m: exactly the linear model's row. So the
/// two coincide (to rounding, 1e-9 m), and both equal the closed form: the 0.1 s pulse gives an
/// impulse f_tδ δ_H T, the inflow damps w with time constant m / (4|f_w|), and the final rise is
/// f_tδ δ_H T / (4|f_w|) = 0.032 m. RK4 at 1 ms is exact to ~1e-12 there; 1e-9 m.
#[test]
fn c5_elevation_impulse_linear_and_nonlinear_coincide() {
    let af = reference();
    let pulses = &experiments()[3].1;
    let o = paper_options(0.001);
    let lin = fly(&af, ModelKind::Linear, pulses, &o);
    let non = fly(&af, ModelKind::Nonlinear, pulses, &o);
    let full = fly(&af, ModelKind::Full, pulses, &o);
    let rise = 8.0 * 0.04 * 0.1 / (4.0 * 0.25);
    let tau: f64 = 1.2 / (4.0 * 0.25);
    let closed = |t: f64| {
        // w jumps to (f δ_H/m) τ (1 - e^{-T/τ}) over the pulse and then decays: z(∞) - z(5.1) =
        // w(5.1) τ, and z(5.1) - z(5) = (fδ_H/m) τ (T - τ(1 - e^{-T/τ})).
        let a = 8.0 * 0.04 / 1.2;
        let w1 = a * tau * (1.0 - (-0.1 / tau).exp());
        let z1 = a * tau * (0.1 - tau * (1.0 - (-0.1 / tau).exp()));
        if t <= 5.0 {
            0.0
        } else if t <= 5.1 {
            let s = t - 5.0;
            a * tau * (s - tau * (1.0 - (-s / tau).exp()))
        } else {
            z1 + w1 * tau * (1.0 - (-(t - 5.1) / tau).exp())
        }
    };
    let worst = lin
        .samples
        .iter()
        .map(|s| (s.state.position_earth_m.z - 10.0 - closed(s.t_s)).abs())
        .fold(0.0, f64::max);
    let d = max_diff(&lin, &non);
    let d_full = max_diff(&full, &non);
    println!(
        "C5: linear-nonlinear elevation {:.2e} m, full-nonlinear {:.2e} m, linear vs closed form {worst:.2e} m, final rise {:.5} m (closed form {rise:.5} m at t = ∞, {:.5} m at 20 s)",
        d.elevation,
        d_full.elevation,
        final_state(&lin).position_earth_m.z - 10.0,
        closed(20.0)
    );
    assert!(
        d.elevation < 1e-9,
        "linear and nonlinear elevation differ by {} m",
        d.elevation
    );
    assert!(
        d_full.elevation < 1e-9,
        "full and nonlinear elevation differ by {} m",
        d_full.elevation
    );
    assert!(
        worst < 1e-9,
        "linear elevation is {worst} m from the closed form"
    );
}

/// C6: under roll + pitch + yaw together, roll and pitch agree between linear and nonlinear and
/// the linear yaw is higher. The nonlinear couplings are products of two small quantities
/// (rθ, rφ with φ, θ ≈ 0.1 rad; the (I_x - I_y)/I_z pq term during the pulse) acting for 15 s,
/// so roll and pitch agree within 15% of their peaks; the pq term (I_x < I_y, p q > 0) brakes
/// the yaw rate, so the nonlinear yaw ends below the linear one.
#[test]
fn c6_combined_impulse_roll_pitch_agree_and_linear_yaw_is_higher() {
    let af = reference();
    let pulses = &experiments()[4].1;
    let o = paper_options(0.001);
    let lin = fly(&af, ModelKind::Linear, pulses, &o);
    let non = fly(&af, ModelKind::Nonlinear, pulses, &o);
    let full = fly(&af, ModelKind::Full, pulses, &o);
    let d = max_diff(&lin, &non);
    let roll_peak = peak(&lin, |s| s.attitude.roll_rad);
    let pitch_peak = peak(&lin, |s| s.attitude.pitch_rad);
    let (yl, yn, yf) = (
        final_state(&lin).attitude.yaw_rad,
        final_state(&non).attitude.yaw_rad,
        final_state(&full).attitude.yaw_rad,
    );
    println!(
        "C6: roll differs by {:.4} rad ({:.1}% of {roll_peak:.4}), pitch by {:.4} rad ({:.1}% of {pitch_peak:.4}); final yaw linear {yl:.4}, nonlinear {yn:.4}, full {yf:.4} rad",
        d.roll,
        100.0 * d.roll / roll_peak,
        d.pitch,
        100.0 * d.pitch / pitch_peak
    );
    assert!(d.roll < 0.15 * roll_peak, "roll differs by {} rad", d.roll);
    assert!(
        d.pitch < 0.15 * pitch_peak,
        "pitch differs by {} rad",
        d.pitch
    );
    assert!(
        yl > yn && yl > yf,
        "linear yaw {yl} is not above nonlinear {yn} / full {yf}"
    );
}

/// Single-rotor pulses (not in the paper) excite every axis at once: the models still agree as
/// above (rapier to first order, nonlinear to the small-angle error).
#[test]
fn single_rotor_pulse_agrees_across_models() {
    let af = reference();
    let pulses = [Pulse {
        channel: Channel::Rotor2,
        start_s: 1.0,
        duration_s: 0.05,
        amplitude: 0.05,
    }];
    let o = quadsim::sim::RunOptions::default().with(|o| {
        o.dt_s = 0.001;
        o.duration_s = 5.0;
        o.sample_s = 0.01;
    });
    let full = fly(&af, ModelKind::Full, &pulses, &o);
    let rap = fly(&af, ModelKind::Rapier, &pulses, &o);
    let non = fly(&af, ModelKind::Nonlinear, &pulses, &o);
    let rate = peak_rate(&full);
    let dr = max_diff(&rap, &full);
    let dn = max_diff(&non, &full);
    let angle = peak(&full, |s| {
        s.attitude.roll_rad.abs().max(s.attitude.pitch_rad.abs())
    });
    println!("rotor2 pulse: peak angle {angle:.4} rad, rapier-full {:.2e} rad, nonlinear-full {:.2e} rad", dr.attitude(), dn.attitude());
    // Same bound as the paper experiments for rapier (dt · peak rate). The small-angle model
    // drops terms of relative size angle²/2 = 1.4% at the 0.17 rad reached here: allow 2% of
    // the peak angle.
    assert!(
        dr.attitude() <= 0.001 * rate,
        "rapier-full {:e}",
        dr.attitude()
    );
    assert!(
        dn.attitude() <= 0.02 * angle,
        "nonlinear-full {:e}",
        dn.attitude()
    );
}

#[test]
fn a_force_of_the_shared_list_is_cross_validated_rapier_against_full() {
    // Ground effect is one `BodyForce` of the list that rapier and full both consume. Hovering
    // at trim with the hubs 0.3 m up (3 rotor radii), it adds (k - 1) = 0.7% thrust, so the
    // vehicle climbs, by ~2 cm in 1 s. If either model lacked the force, the two would differ by
    // the whole climb; sharing it, they differ by rapier's first-order error, under 1% of it.
    use quadsim::forces::ForceOptions;
    use quadsim::frames::State;
    use quadsim::models::{build, GroundOptions, ModelOptions, RapierOptions};
    use quadsim::sim::Simulator;
    let af = reference();
    let start = State::at_rest(nalgebra::Vector3::new(0.0, 0.0, 0.3));
    let climb = |kind: ModelKind, ground_effect: bool| {
        let options = ModelOptions::default().with(|o| {
            o.rapier = RapierOptions::default().with(|o| o.ground = Some(GroundOptions::default()));
            o.forces = ForceOptions::default().with(|o| o.ground_effect = ground_effect);
            o.wind = None;
            o.rotor_speeds_radps = None;
        });
        let mut sim = Simulator::new(build(kind, &af, &start, &options), 0.001).expect("dt");
        for _ in 0..1000 {
            sim.step(&af.hover_trim()).expect("step");
        }
        assert!(
            sim.contact().is_none_or(|c| !c.in_contact),
            "{kind} stays clear of the ground"
        );
        sim.state().position_earth_m.z - 0.3
    };
    let (full, rapier) = (climb(ModelKind::Full, true), climb(ModelKind::Rapier, true));
    let (full_off, rapier_off) = (
        climb(ModelKind::Full, false),
        climb(ModelKind::Rapier, false),
    );
    println!("climb in 1 s with ground effect: full {full:.6} m, rapier {rapier:.6} m; without: {full_off:e}, {rapier_off:e}");
    assert!(full > 5e-3, "ground effect lifts the vehicle: {full} m");
    assert!(
        full_off.abs() < 1e-8 && rapier_off.abs() < 1e-8,
        "trim alone holds hover"
    );
    assert!(
        (rapier - full).abs() < 0.01 * full,
        "rapier {rapier} m against full {full} m"
    );
}
