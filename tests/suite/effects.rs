//! Effects beyond the paper (issue 9): wind (steady and gusts) and body drag, through the one
//! force list that rapier and full share.

use crate::common::*;
use nalgebra::Vector3;
use quadsim::airframe::Airframe;
use quadsim::frames::State;
use quadsim::models::{build, ModelKind, ModelOptions, RapierOptions};
use quadsim::scenario::{Overrides, Scenario};
use quadsim::sim::Simulator;
use quadsim::wind::{Gust, WindField};
use std::path::Path;

/// The reference airframe with quadratic body drag `c`, N/(m/s)².
fn with_body_drag(c: [f64; 3]) -> Airframe {
    let text = std::fs::read_to_string(model_path("quadrotor.urdf")).expect("reference");
    let text = text.replace(
        "</robot>",
        &format!(
            "  <quadsim_body_drag coeff_n_per_mps2=\"{} {} {}\"/>\n</robot>",
            c[0], c[1], c[2]
        ),
    );
    Airframe::from_urdf_str(&text, Path::new("drag.urdf")).expect("parses")
}

/// Steps `kind` for `seconds` at `dt` with fixed throttles, in `wind`.
fn fly(
    af: &Airframe,
    kind: ModelKind,
    start: &State,
    throttles: [f64; 4],
    wind: Option<&WindField>,
    seconds: f64,
    dt: f64,
) -> State {
    let model = build(
        kind,
        af,
        start,
        &ModelOptions::default().with(|o| {
            o.rapier = RapierOptions::default();
            o.wind = wind;
        }),
    );
    let mut sim = Simulator::new(model, dt).expect("dt");
    for _ in 0..(seconds / dt).round() as u64 {
        sim.step(&throttles).expect("step");
    }
    sim.state()
}

#[test]
fn body_drag_gives_the_terminal_fall_speed() {
    // Motors off, drag c_z = 0.3 N/(m/s)²: the fall settles at v_t = sqrt(m g / c_z) =
    // 6.264 m/s with time constant v_t / g = 0.64 s; after 10 s (15 time constants) the
    // speed is v_t to 1e-9. There drag balances gravity exactly, a fixed point of RK4 and of
    // rapier's symplectic Euler alike, so both are held to 1e-9 (rapier's first-order error
    // is in how it gets there, not where it stops).
    let af = with_body_drag([0.1, 0.1, 0.3]);
    let v_t = (1.2 * 9.81 / 0.3f64).sqrt();
    let start = State::at_rest(Vector3::new(0.0, 0.0, 1000.0));
    for (kind, tol) in [(ModelKind::Full, 1e-9), (ModelKind::Rapier, 1e-9)] {
        let s = fly(&af, kind, &start, [0.0; 4], None, 10.0, 0.001);
        let w = s.velocity_body_mps.z;
        println!("{kind}: fall speed {:.9} m/s, terminal {v_t:.9}", -w);
        assert!((-w - v_t).abs() < tol, "{kind}: {} against {v_t}", -w);
    }
    // Without drag the same fall reaches g t = 98 m/s: the drag term is what stops it.
    let s = fly(
        &reference(),
        ModelKind::Full,
        &start,
        [0.0; 4],
        None,
        10.0,
        0.001,
    );
    assert!(-s.velocity_body_mps.z > 90.0);
}

fn blown() -> WindField {
    WindField {
        steady_earth_mps: Vector3::new(3.0, 0.0, 0.0),
        gusts: vec![Gust {
            start_s: 1.0,
            duration_s: 1.0,
            peak_earth_mps: Vector3::new(0.0, 2.0, 1.0),
        }],
        turbulence: None,
    }
}

#[test]
fn rapier_and_full_agree_in_wind_to_first_order_in_dt() {
    // At trim, with body drag, in a 3 m/s wind and a gust: drag pushes the vehicle downwind
    // (and the vertical gust component, through drag and the inflow, moves it up), tilting
    // nothing. rapier (symplectic Euler) and full (RK4) differ by rapier's first-order error:
    // the difference halves with dt (ratio 0.4-0.6), while the drift itself is metres.
    let af = with_body_drag([0.1, 0.1, 0.3]);
    let start = paper_start();
    let wind = blown();
    let diff = |dt: f64| {
        let f = fly(
            &af,
            ModelKind::Full,
            &start,
            af.hover_trim(),
            Some(&wind),
            3.0,
            dt,
        );
        let r = fly(
            &af,
            ModelKind::Rapier,
            &start,
            af.hover_trim(),
            Some(&wind),
            3.0,
            dt,
        );
        (
            (f.position_earth_m - r.position_earth_m).norm(),
            f.position_earth_m - start.position_earth_m,
        )
    };
    let (d1, drift) = diff(0.001);
    let (d2, _) = diff(0.0005);
    println!("drift {drift:?}; rapier - full {d1:.3e} m at 1 ms, {d2:.3e} m at 0.5 ms");
    assert!(drift.x > 1.0, "blown downwind: {drift:?}");
    assert!(d1 < 1e-3 * drift.norm(), "rapier {d1} m off full");
    assert!((0.4..0.6).contains(&(d2 / d1)), "ratio {}", d2 / d1);
}

#[test]
fn still_air_and_no_drag_leave_the_paper_models_bit_for_bit() {
    // A [wind] of zero and an airframe without drag go through the wind and drag code paths;
    // they must change nothing: every model's trajectory is bit-identical to a run without
    // them (the air-relative velocity is the velocity itself, not v - Rᵀ0).
    let base = Scenario::builtin("attitude_impulse", &Overrides::default()).expect("parses");
    let mut still = base.clone();
    still.wind = Some(WindField::default());
    let (a, b) = (
        base.simulate().expect("runs"),
        still.simulate().expect("runs"),
    );
    for (x, y) in a.trajectories.iter().zip(&b.trajectories) {
        assert_eq!(x.samples.len(), y.samples.len());
        for (p, q) in x.samples.iter().zip(&y.samples) {
            assert_eq!(p.state, q.state, "{} at {}", x.model, p.t_s);
        }
    }
}

#[test]
fn the_csv_carries_the_exact_gust_shape_at_every_sample() {
    // wind_y = (peak / 2)(1 - cos(2π (t - start) / duration)) during the gust, the steady
    // wind outside: at each sample instant to rounding (1e-15 m/s).
    let (header, rows) = run_scenario_text(
        "effects_gust",
        "gust",
        "duration_s = 4.0\nmodels = [\"full\"]\n[wind]\nvelocity_earth_mps = [2.0, 0.0, 0.0]\n\
         [[wind.gust]]\nstart_s = 1.0\nduration_s = 1.0\npeak_earth_mps = [0.0, 3.0, 0.0]\n",
    );
    let (t, wx, wy) = (
        column(&header, "t"),
        column(&header, "wind_x"),
        column(&header, "wind_y"),
    );
    let mut n = 0;
    for r in &rows {
        let time: f64 = r[t].parse().expect("t");
        let tau = time - 1.0;
        let want = if (0.0..=1.0).contains(&tau) {
            1.5 * (1.0 - (std::f64::consts::TAU * tau).cos())
        } else {
            0.0
        };
        assert!(
            (r[wy].parse::<f64>().expect("wy") - want).abs() < 1e-15,
            "t = {time}"
        );
        assert_eq!(r[wx].parse::<f64>().expect("wx"), 2.0);
        n += 1;
    }
    assert_eq!(n, 401);
}

#[test]
fn bad_wind_and_drag_are_refused_by_key() {
    let dir = scratch("effects_bad");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let out = dir.join("out");
    let urdf = std::fs::read_to_string(model_path("quadrotor.urdf")).expect("reference");
    let neg = dir.join("neg_drag.urdf");
    std::fs::write(
        &neg,
        urdf.replace(
            "</robot>",
            "<quadsim_body_drag coeff_n_per_mps2=\"0.1 -0.1 0.3\"/></robot>",
        ),
    )
    .expect("write");
    let cases = [
        (format!("airframe = \"{}\"\n", neg.display()), vec!["neg_drag.urdf", "quadsim_body_drag", ">= 0"]),
        ("[wind]\nvelocity_earth_mps = [1.0, 2.0]\n".to_string(), vec!["3 numbers, got 2"]),
        ("[wind]\n[[wind.gust]]\nstart_s = 1.0\nduration_s = 0.0\npeak_earth_mps = [1.0, 0.0, 0.0]\n".to_string(), vec!["wind.gust[1].duration_s", "> 0"]),
        ("[wind]\nspeed = 3.0\n".to_string(), vec!["speed", "velocity_earth_mps"]),
    ];
    for (i, (body, needles)) in cases.iter().enumerate() {
        let f = dir.join(format!("case{i}.toml"));
        std::fs::write(&f, body).expect("write");
        let o = scenario_cmd(&[
            f.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
        ]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{body}: {err}");
        for n in needles {
            assert!(err.contains(n), "{body}: error lacks '{n}': {err}");
        }
        assert!(files_in(&out).is_empty());
    }
}

/// The reference airframe with rotor speeds and rotor drag `k_d` on every rotor.
fn with_rotor_drag(max_speed_radps: f64, k_d: f64) -> Airframe {
    let text = std::fs::read_to_string(model_path("quadrotor.urdf")).expect("reference");
    let text = text.replace(
        "radius_m=\"0.1\"/>",
        &format!(
            "radius_m=\"0.1\" max_speed_radps=\"{max_speed_radps}\" rotor_drag_coeff_kg_per_rad=\"{k_d}\"/>"
        ),
    );
    Airframe::from_urdf_str(&text, Path::new("rotor_drag.urdf")).expect("parses")
}

#[test]
fn rotor_drag_in_a_steady_wind_decays_the_air_relative_velocity_exponentially() {
    // Open loop at trim, in a steady 2 m/s wind along x, rotors in the plane of the centre of
    // mass: the H-forces -k_d ω (v_air,x, v_air,y) sum to -Σ k_d ω v_air, their torques cancel
    // over the symmetric layout, and the air-relative velocity decays as e^{-t/T} with
    // T = m / Σ k_d ω_i, ω_i = ω_max √δ_0 (here 0.618 s). Exact in full (RK4: 1e-9 m/s);
    // first order in dt in rapier (the error halves with dt).
    let (w_max, k_d) = (800.0, 1e-3);
    let af = with_rotor_drag(w_max, k_d);
    let omega = w_max * af.hover_trim()[0].sqrt();
    let t_const = 1.2 / (4.0 * k_d * omega);
    let wind = WindField {
        steady_earth_mps: Vector3::new(2.0, 0.0, 0.0),
        gusts: vec![],
        turbulence: None,
    };
    let t = 2.0;
    let exact = -2.0 * (-t / t_const).exp();
    let air_x = |kind, dt| {
        let s = fly(
            &af,
            kind,
            &paper_start(),
            af.hover_trim(),
            Some(&wind),
            t,
            dt,
        );
        s.velocity_body_mps.x - 2.0
    };
    let full = air_x(ModelKind::Full, 0.001);
    println!("T = {t_const:.4} s; air speed at 2 s: full {full:.12}, exact {exact:.12}");
    assert!((full - exact).abs() < 1e-9, "full {full} against {exact}");
    let (r1, r2) = (
        air_x(ModelKind::Rapier, 0.001),
        air_x(ModelKind::Rapier, 0.0005),
    );
    let (e1, e2) = ((r1 - exact).abs(), (r2 - exact).abs());
    println!("rapier error {e1:.3e} at 1 ms, {e2:.3e} at 0.5 ms");
    assert!((0.4..0.6).contains(&(e2 / e1)), "ratio {}", e2 / e1);
    // A first-order method on v̇ = -v/T lags by dt/(2T) per time constant: its global error
    // is about (dt / 2T) |v_0| (t/T) e^{-t/T} (2.1e-4 m/s here); allow twice that.
    let estimate = 0.001 / (2.0 * t_const) * 2.0 * (t / t_const) * (-t / t_const).exp();
    assert!(
        e1 < 2.0 * estimate,
        "rapier error {e1} against the estimate {estimate}"
    );
    // Without rotor drag nothing pushes the vehicle sideways: the air speed stays -2 m/s.
    let still = fly(
        &reference(),
        ModelKind::Full,
        &paper_start(),
        reference().hover_trim(),
        Some(&wind),
        t,
        0.001,
    );
    assert!((still.velocity_body_mps.x).abs() < 1e-12);
}

#[test]
fn speed_terms_without_a_rotor_speed_and_both_inflow_forms_are_refused() {
    let text = std::fs::read_to_string(model_path("quadrotor.urdf")).expect("reference");
    for (edit, needle) in [
        (
            "radius_m=\"0.1\" rotor_drag_coeff_kg_per_rad=\"1e-3\"/>",
            "max_speed_radps",
        ),
        (
            "radius_m=\"0.1\" max_speed_radps=\"800\" inflow_coeff_kg_per_rad=\"1e-3\"/>",
            "two forms of one term",
        ),
        (
            "radius_m=\"0.1\" max_speed_radps=\"-5\"/>",
            "max_speed_radps",
        ),
        (
            "radius_m=\"0.1\" max_speed_radps=\"800\" flapping_coeff_kg_m_per_rad=\"inf\"/>",
            "flapping_coeff_kg_m_per_rad",
        ),
    ] {
        let bad = text.replacen("radius_m=\"0.1\"/>", edit, 1);
        let err = Airframe::from_urdf_str(&bad, Path::new("bad.urdf")).expect_err("refused");
        let msg = err.to_string();
        assert!(
            msg.contains("bad.urdf") && msg.contains(needle),
            "{edit}: {msg}"
        );
    }
}

#[test]
fn the_crazyflie_drifts_downwind_as_its_published_rotor_drag_predicts() {
    // models/crazyflie.urdf (RotorPy's parameters): at trim δ_0 = m g / (4 k_eta ω_max²) the
    // rotors turn at ω = ω_max √δ_0 = 1789 rad/s, and k_d = 1.02506e-6 kg/rad gives
    // T = m / (4 k_d ω) = 4.09 s. From rest in a steady wind w, the ground speed is
    // w (1 - e^{-t/T}) and the drift x(t) = w (t - T (1 - e^{-t/T})): 4.228 m after 5 s.
    // full holds it to RK4's error (1e-9 m).
    let sc = Scenario::builtin("crazyflie_wind", &Overrides::default()).expect("parses");
    let af = sc.airframe.load().expect("the built-in crazyflie");
    let d0 = af.hover_trim()[0];
    assert!((d0 - 0.03 * 9.81 / (4.0 * 0.14375)).abs() < 1e-12);
    let omega = 2500.0 * d0.sqrt();
    let t_const = 0.03 / (4.0 * 1.02506e-6 * omega);
    let o = sc.simulate().expect("runs");
    let full = o
        .trajectories
        .iter()
        .find(|t| t.model == ModelKind::Full)
        .expect("full ran");
    for s in full.samples.iter().step_by(50) {
        let t = s.t_s;
        let x = 2.0 * (t - t_const * (1.0 - (-t / t_const).exp()));
        assert!(
            (s.state.position_earth_m.x - x).abs() < 1e-9,
            "t = {t}: {} against {x}",
            s.state.position_earth_m.x
        );
    }
    let last = full
        .samples
        .last()
        .expect("samples")
        .state
        .position_earth_m
        .x;
    println!("T = {t_const:.4} s, drift after 5 s {last:.6} m");
}

fn dryden(seed: u64, dt_s: f64) -> quadsim::wind::Dryden {
    quadsim::wind::Dryden::new(quadsim::wind::DrydenParams {
        wind_speed_at_6m_mps: 7.7,
        altitude_m: 10.0,
        airspeed_mps: 7.7,
        along_earth: Vector3::x(),
        seed,
        dt_s,
    })
}

#[test]
fn dryden_turbulence_has_the_variance_and_correlation_of_its_spectrum() {
    // Moderate turbulence, W₂₀ = 7.7 m/s at 10 m (32.8 ft): σ_w = 0.77 m/s,
    // σ_u = σ_v = σ_w / 0.204^0.4 = 1.453 m/s; L_u = L_v = 67.4 m, L_w = 10 m; convected at
    // 7.7 m/s, T_u = 8.75 s, T_w = 1.30 s. N = 4e6 steps of 0.05 s (2e5 s): the variance
    // estimate of a process with correlation time T has relative standard error
    // √(2 · 2T / (N dt)), 1.3% for u and v, 0.5% for w; we allow 4 of them (5.3% and 2%). The
    // autocorrelation at lag T has standard error about √(2T / (N dt)) ≈ 0.01 (u, v): allowed
    // 0.04 around e^{-1} = 0.368 (u) and (1 - 1/2) e^{-1} = 0.184 (v, w).
    let dt = 0.05;
    let d = dryden(42, dt);
    let ([su, sv, sw], [lu, lv, lw]) = d.params().intensities_and_scales();
    assert!((sw - 0.77).abs() < 1e-12);
    assert!((su - 0.77 / (0.177 + 0.000823 * 10.0 / 0.3048f64).powf(0.4)).abs() < 1e-12);
    let n = 4_000_000usize;
    let lags = [
        (lu / 7.7 / dt).round() as usize,
        (lv / 7.7 / dt).round() as usize,
        (lw / 7.7 / dt).round() as usize,
    ];
    let mut history: Vec<std::collections::VecDeque<f64>> =
        (0..3).map(|_| Default::default()).collect();
    let (mut sum2, mut sum_lag) = ([0.0f64; 3], [0.0f64; 3]);
    let mut count_lag = [0usize; 3];
    for k in 0..n as u64 {
        let c = d.components_at_step(k);
        for i in 0..3 {
            sum2[i] += c[i] * c[i];
            let h = &mut history[i];
            h.push_back(c[i]);
            if h.len() > lags[i] {
                let old = h.pop_front().expect("full");
                sum_lag[i] += old * c[i];
                count_lag[i] += 1;
            }
        }
    }
    let sigmas = [su, sv, sw];
    let tolerance = [0.053, 0.053, 0.02];
    let expected_corr = [
        (-1.0f64).exp(),
        0.5 * (-1.0f64).exp(),
        0.5 * (-1.0f64).exp(),
    ];
    for i in 0..3 {
        let var = sum2[i] / n as f64;
        let corr = sum_lag[i] / count_lag[i] as f64 / var;
        println!(
            "axis {i}: σ² {var:.4} against {:.4} ({:+.2}%), correlation at T {corr:.4} against {:.4}",
            sigmas[i] * sigmas[i],
            (var / (sigmas[i] * sigmas[i]) - 1.0) * 100.0,
            expected_corr[i]
        );
        assert!(
            (var / (sigmas[i] * sigmas[i]) - 1.0).abs() < tolerance[i],
            "axis {i}: variance {var}"
        );
        assert!(
            (corr - expected_corr[i]).abs() < 0.04,
            "axis {i}: correlation {corr}"
        );
    }
}

#[test]
fn the_same_seed_gives_the_same_turbulence_whatever_the_order_of_asking() {
    let (a, b, c) = (dryden(7, 0.001), dryden(7, 0.001), dryden(8, 0.001));
    let forward: Vec<[f64; 3]> = (0..2000).map(|k| a.components_at_step(k)).collect();
    // Asked backwards (a model reset), the series is regenerated from the seed, bit for bit.
    for k in (0..2000).rev().step_by(97) {
        assert_eq!(b.components_at_step(k), forward[k as usize], "step {k}");
    }
    assert_eq!(
        a.clone().components_at_step(1999),
        forward[1999],
        "a copy starts over"
    );
    let other: Vec<[f64; 3]> = (0..2000).map(|k| c.components_at_step(k)).collect();
    assert!(forward != other, "another seed, another series");
}

#[test]
fn rapier_and_full_fly_through_the_same_turbulence() {
    // Each model holds its own copy of the series; both ask for steps 0, 1, 2, ... and so see
    // the same wind, sample for sample (the CSV's wind columns of the two models are equal).
    let (header, rows) = run_scenario_text(
        "effects_dryden",
        "dryden",
        "duration_s = 2.0\nmodels = [\"rapier\", \"full\"]\n[wind]\nvelocity_earth_mps = [3.0, 0.0, 0.0]\n\
         [wind.turbulence]\nmodel = \"dryden\"\nwind_speed_at_6m_mps = 7.7\nseed = 42\n\
         [controller]\nkind = \"cascaded_pid\"\n",
    );
    let (m, wx, wy) = (
        column(&header, "model"),
        column(&header, "wind_x"),
        column(&header, "wind_y"),
    );
    let of = |model: &str| -> Vec<(String, String)> {
        rows.iter()
            .filter(|r| &r[m] == model)
            .map(|r| (r[wx].to_string(), r[wy].to_string()))
            .collect()
    };
    let (rapier, full) = (of("rapier"), of("full"));
    assert_eq!(rapier.len(), 201);
    assert_eq!(rapier, full);
    let distinct: std::collections::HashSet<&String> = full.iter().map(|(x, _)| x).collect();
    assert!(distinct.len() > 100, "the wind varies");
    // An unknown model is refused by name.
    let dir = scratch("effects_dryden_bad");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let out = dir.join("out");
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        "[wind]\n[wind.turbulence]\nmodel = \"karman\"\nwind_speed_at_6m_mps = 7.7\nseed = 1\n",
    )
    .expect("write");
    let o = scenario_cmd(&[
        bad.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("karman") && text(&o.stderr).contains("dryden"),
        "{}",
        text(&o.stderr)
    );
}

/// The full model evaluates an affine force list as one map `W₀ + J [v; ω]`, built once per
/// step from the rotors' coefficients (`Forces::affine`). It must be the same function as the
/// list itself: at throttles with a stopped rotor, at steady and at given (lagged) rotor
/// speeds, at any air-relative velocity up to 8 m/s and rates up to 12 rad/s, on the paper's
/// rotors, the Crazyflie's (k_z inflow, rotor drag), the cf2x, and a Crazyflie with every
/// term on (flapping, reaction torque of the inflow, hubs off the centre-of-mass plane). The
/// forces reach about 2 N and sum some 40 products in another order, so rounding alone
/// differs by a few tens of ulps of 2 N (4.4e-16 each): measured 7.1e-15. 1e-13 N (N·m) allows
/// 200 ulps; any dropped or mis-signed term is larger by orders of magnitude (dropping the
/// flapping term errs by 7e-5 N·m here).
#[test]
fn the_affine_force_map_equals_the_force_list_at_any_motion() {
    use quadsim::forces::{Actuators, ForceContext, ForceOptions, Forces};
    let crazyflie = Airframe::from_urdf(model_path("crazyflie.urdf")).expect("crazyflie");
    let mut every_term = crazyflie.clone();
    for (i, r) in every_term.rotors.iter_mut().enumerate() {
        r.flapping_coeff_kg_m_per_rad = 2e-9;
        r.inflow_yaw_torque_coeff_nm_per_mps = 1e-4 * (i as f64 + 1.0);
        r.position_body_m.z = 0.01 * (i as f64 - 1.5);
    }
    let airframes = [reference(), crazyflie, cf2x(), every_term];
    let r_earth_body = *nalgebra::UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0)
        .to_rotation_matrix()
        .matrix();
    let (mut checked, mut worst) = (0, 0.0f64);
    for af in &airframes {
        let forces = Forces::new(af, ForceOptions::default());
        let trim = af.hover_trim();
        for throttles in [trim, [0.9, 0.1, 0.0, 0.5], [1.0; 4]] {
            let steady = af.steady_speeds_radps(&throttles);
            let lagged = steady.map(|w| w.map(|x| 0.8 * x + 50.0));
            for speeds in [None, lagged] {
                let actuators = Actuators {
                    throttles,
                    rotor_speeds_radps: speeds,
                };
                let affine = forces.affine(&actuators).expect("rotors alone are affine");
                for k in 0..50 {
                    let a = k as f64;
                    let v = Vector3::new(
                        8.0 * (0.7 * a).sin(),
                        5.0 * (1.3 * a).cos(),
                        6.0 * (0.4 * a).sin(),
                    );
                    let w = Vector3::new(
                        12.0 * (0.9 * a).cos(),
                        9.0 * (0.5 * a).sin(),
                        4.0 * (1.7 * a).cos(),
                    );
                    let list = forces.wrench(&ForceContext {
                        t_s: 0.1 * a,
                        position_earth_m: &Vector3::new(1.0, 2.0, 3.0 + a),
                        r_earth_body: &r_earth_body,
                        air_velocity_body_mps: &v,
                        rates_body_radps: &w,
                        actuators: &actuators,
                    });
                    let map = affine.at(&v, &w);
                    let err = (list.force_body_n - map.force_body_n)
                        .norm()
                        .max((list.torque_body_nm - map.torque_body_nm).norm());
                    assert!(
                        err < 1e-13,
                        "{}: {throttles:?}, speeds {speeds:?}, v {v}, w {w}: {err:e}",
                        af.name
                    );
                    worst = worst.max(err);
                    checked += 1;
                }
            }
        }
    }
    println!("affine map against the force list: largest difference {worst:e}");
    // 4 airframes, 3 throttle sets, 2 speed cases (the paper rotor has no speed: twice None).
    assert_eq!(checked, 4 * 3 * 2 * 50);
    // Forces that depend on more than the motion are not affine: the list is evaluated then.
    let af = with_body_drag([1e-3, 1e-3, 2e-3]);
    let actuators = Actuators::steady(af.hover_trim());
    assert!(Forces::new(&af, ForceOptions::default())
        .affine(&actuators)
        .is_none());
    let gnd = Forces::new(
        &reference(),
        ForceOptions::default().with(|o| o.ground_effect = true),
    );
    assert!(gnd.affine(&actuators).is_none());
}
