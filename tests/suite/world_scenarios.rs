//! Scenario files with `[[vehicle]]`, `[[obstacle]]` and `[downwash]` tables: each vehicle
//! flies as its single-vehicle scenario would, the CSV has a `vehicle` column, contacts go to
//! NAME.contacts.csv at the time the motion predicts, and bad tables are refused by name with
//! nothing written.

use crate::common::{
    assert_refused, column, read_csv, run_scenario_into as run, scenario_cmd, scratch, text,
};
use quadsim::models::ModelKind;
use quadsim::scenario::{Hooks, Overrides, Scenario, WorldSink};
use quadsim::sim::{RunError, Sample};
use std::path::Path;

/// The rows of a CSV for `model` (and `vehicle`, when the CSV has the column), with the
/// `model` and `vehicle` columns left out.
fn rows_of(path: &Path, model: &str, vehicle: Option<&str>) -> Vec<Vec<String>> {
    let (header, rows) = read_csv(path);
    let skip = if vehicle.is_some() { 2 } else { 1 };
    rows.iter()
        .filter(|r| &r[0] == model && vehicle.is_none_or(|v| &r[column(&header, "vehicle")] == v))
        .map(|r| r.iter().skip(skip).map(String::from).collect())
        .collect()
}

#[test]
fn each_vehicle_far_from_the_others_flies_its_single_vehicle_scenario_bit_for_bit() {
    // Two vehicles 20 m apart, one under the PID with a roll pulse, one open loop with a
    // pitch pulse: nothing couples them (the downwash reaches 10 m at most, and their
    // colliders never meet), so on `full` (each its own equations) and on the small-angle
    // models (each alone) every row of each is the row of its single-vehicle scenario, to the
    // last digit the CSV prints (the shortest decimal that reads back exactly). This checks
    // the vehicle tables' wiring: airframe, start, velocity, controller, pulses.
    let shared = "airframe = \"cf2x\"\nduration_s = 2.0\nmodels = [\"full\", \"nonlinear\"]\n";
    let world = format!(
        "{shared}
[downwash]
model = \"gym-pybullet-drones\"

[[vehicle]]
name = \"a\"
initial_position_m = [0.0, 0.0, 1.0]
initial_velocity_earth_mps = [0.3, 0.0, 0.0]
[vehicle.controller]
kind = \"cascaded_pid\"
[[vehicle.pulse]]
channel = \"roll\"
start_s = 0.5
duration_s = 0.1
amplitude = 0.01

[[vehicle]]
name = \"b\"
initial_position_m = [20.0, 0.0, 1.0]
initial_attitude_deg = {{ yaw = 30.0 }}
[[vehicle.pulse]]
channel = \"pitch\"
start_s = 0.2
duration_s = 0.1
amplitude = 0.005
"
    );
    let out = run("world_alone", "pair", &world);
    let a = run(
        "world_alone_a",
        "a",
        &format!(
            "{shared}initial_position_m = [0.0, 0.0, 1.0]\ninitial_velocity_body_mps = [0.3, 0.0, 0.0]\n[controller]\nkind = \"cascaded_pid\"\n[[pulse]]\nchannel = \"roll\"\nstart_s = 0.5\nduration_s = 0.1\namplitude = 0.01\n"
        ),
    );
    // Yawed 30°: the body velocity of a vehicle at rest is zero either way.
    let b = run(
        "world_alone_b",
        "b",
        &format!(
            "{shared}initial_position_m = [20.0, 0.0, 1.0]\ninitial_attitude_deg = {{ yaw = 30.0 }}\n[[pulse]]\nchannel = \"pitch\"\nstart_s = 0.2\nduration_s = 0.1\namplitude = 0.005\n"
        ),
    );
    let pair = out.join("pair.csv");
    let (header, _) = read_csv(&pair);
    assert_eq!(&header[..3], ["model", "vehicle", "t"]);
    for model in ["full", "nonlinear"] {
        for (vehicle, alone) in [("a", a.join("a.csv")), ("b", b.join("b.csv"))] {
            let together = rows_of(&pair, model, Some(vehicle));
            let single = rows_of(&alone, model, None);
            assert_eq!(together.len(), 201, "{model} {vehicle}: 2 s every 10 ms");
            assert_eq!(together, single, "{model} {vehicle}");
        }
    }
    // The vehicle under the PID moved: the comparison is not of two resting vehicles.
    let x = column(&header, "x");
    let last = rows_of(&pair, "full", Some("a")).pop().expect("rows");
    assert!(last[x - 2].parse::<f64>().expect("x") > 0.01, "{last:?}");
}

#[test]
fn the_wall_strike_stops_at_the_wall_at_the_predicted_time_and_reports_it() {
    // wall_strike: a cf2x at 10 m/s from x = 0 into a 1 cm wall whose face is at x = 0.995 m.
    // Its leading edge (the rotor disc's rim, 6 cm ahead of the centre) reaches the face at
    // (0.995 - 0.06) / 10 = 0.0935 s, in the middle of the 1 ms step from 0.093 s; the contact
    // is recorded at the start of the step whose detection finds the two touching, so at
    // 0.093 s or 0.094 s. Its impulse, summed while the two touch, takes the vehicle's
    // momentum m v = 0.27 N s (restitution 0), within 10% (measured +4.0%: the summed
    // magnitude also holds the friction of the steps it stays against the wall, and drag has
    // taken 0.1% of its speed by the strike).
    let out = scratch("world_wall");
    let o = scenario_cmd(&["wall_strike", "--out", out.to_str().expect("utf-8")]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (header, contacts) = read_csv(&out.join("wall_strike.contacts.csv"));
    assert_eq!(header, quadsim::report::CONTACTS_HEADER);
    assert_eq!(contacts.len(), 1, "{contacts:?}");
    let c = &contacts[0];
    assert_eq!((&c[0], &c[2], &c[3]), ("rapier", "cf1", "wall"));
    let t: f64 = c[1].parse().expect("t");
    assert!((0.093..=0.094 + 1e-12).contains(&t), "contact at {t} s");
    let impulse: f64 = c[4].parse().expect("impulse");
    let momentum = 0.027 * 10.0;
    assert!((impulse / momentum - 1.0).abs() < 0.1, "impulse {impulse}");
    // rapier's rim never passes the face: the centre stays behind 0.995 - 0.06 = 0.935 m, up
    // to the penetration rapier's solver allows (allowed_linear_error, 5 mm by default; measured
    // 0.9347 m, 0.3 mm short of touching, as the contact's prediction distance stops it). full
    // (no contact) flies through, as its note says.
    let csv = out.join("wall_strike.csv");
    let max_x = |model: &str| {
        rows_of(&csv, model, Some("cf1"))
            .iter()
            .map(|r| r[1].parse::<f64>().expect("x"))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    assert!(
        max_x("rapier") < 0.935 + 0.005,
        "rapier reached {}",
        max_x("rapier")
    );
    assert!(max_x("full") > 1.005, "full stopped at {}", max_x("full"));
    let summary = std::fs::read_to_string(out.join("wall_strike.summary.md")).expect("summary");
    assert!(
        summary.contains("| rapier | - | - | - | 1 | t = 0.09"),
        "{summary}"
    );
    assert!(
        summary.contains("| full | - | - | - | not modelled |"),
        "{summary}"
    );
    assert!(
        summary.contains("full: contact with the obstacles"),
        "{summary}"
    );
}

#[test]
fn head_on_vehicles_collide_when_their_rims_meet() {
    // head_on: two cf2x closing at 4 m/s. Until they touch, rapier and full fly the same
    // (they agree to 1e-9 m here), so full, which has no contact, says when the centres come
    // within two rim distances (2 x 6 cm) of each other: rapier's contact must start within
    // two steps of that (contact detection runs on the poses at each step's start).
    let out = scratch("world_head_on");
    let o = scenario_cmd(&["head_on", "--out", out.to_str().expect("utf-8")]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (_, contacts) = read_csv(&out.join("head_on.contacts.csv"));
    assert_eq!(contacts.len(), 1, "{contacts:?}");
    assert_eq!((&contacts[0][2], &contacts[0][3]), ("west", "east"));
    let t_contact: f64 = contacts[0][1].parse().expect("t");
    let csv = out.join("head_on.csv");
    let (west, east) = (
        rows_of(&csv, "full", Some("west")),
        rows_of(&csv, "full", Some("east")),
    );
    let meet = west
        .iter()
        .zip(&east)
        .find(|(w, e)| {
            let x = |r: &Vec<String>| r[1].parse::<f64>().expect("x");
            x(e) - x(w) <= 0.12
        })
        .map(|(w, _)| w[0].parse::<f64>().expect("t"))
        .expect("they meet");
    assert!(
        (t_contact - meet).abs() <= 0.002 + 1e-12,
        "contact at {t_contact} s, rims meet at {meet} s"
    );
    let summary = std::fs::read_to_string(out.join("head_on.summary.md")).expect("summary");
    assert!(
        summary.contains(&format!("t = {} s: west with east", &contacts[0][1])),
        "{summary}"
    );
}

/// Samples counted per model and vehicle.
#[derive(Default)]
struct Count(Vec<(ModelKind, usize, Sample)>);

impl WorldSink for Count {
    fn sample(&mut self, model: ModelKind, vehicle: usize, s: &Sample) -> Result<(), RunError> {
        self.0.push((model, vehicle, *s));
        Ok(())
    }
}

#[test]
fn stacked_hover_dips_the_lower_vehicle_and_rapier_and_full_agree() {
    // stacked_hover: the upper cf2x's wake pushes the lower one down with α = c1 (r/(4 Δz))² =
    // 0.30 N at Δz = 0.5 m, more than its 0.26 N weight: its PID cannot hold it, it sinks
    // (by more than 10 cm in 5 s) while the upper one holds (within 1 mm). rapier and full
    // carry the same push in their force lists: they agree to 1 mm (measured 0.14 mm, the
    // first-order gap of rapier's integrator at 1 ms); nonlinear flies each alone, so its
    // lower vehicle holds.
    let sc = Scenario::builtin("stacked_hover", &Overrides::default()).expect("parses");
    let w = sc.prepare_world().expect("prepares");
    let mut count = Count::default();
    let outcome = w.run(&mut count, Hooks::default()).expect("runs");
    let lowest = |model: ModelKind, vehicle: usize| {
        count
            .0
            .iter()
            .filter(|(m, v, _)| *m == model && *v == vehicle)
            .map(|(_, _, s)| s.state.position_earth_m.z)
            .fold(f64::INFINITY, f64::min)
    };
    for model in [ModelKind::Rapier, ModelKind::Full] {
        assert!(lowest(model, 0) < 0.9, "{model}: {}", lowest(model, 0));
        assert!(lowest(model, 1) > 1.499, "{model}: {}", lowest(model, 1));
    }
    assert!(lowest(ModelKind::Nonlinear, 0) > 0.999);
    let lower = &outcome.vehicles[0].comparison;
    let rapier = lower
        .rows()
        .iter()
        .find(|r| r.model == ModelKind::Rapier)
        .expect("row");
    assert!(rapier.max_diff[3] < 1e-3, "{:?}", rapier.max_diff);
    assert!(outcome
        .notes
        .iter()
        .any(|n| n.contains("nonlinear: each vehicle flies alone")));
}

#[test]
fn bad_world_tables_are_refused_by_name_with_nothing_written() {
    let v = |name: &str, x: f64| {
        format!("[[vehicle]]\nname = \"{name}\"\nairframe = \"cf2x\"\ninitial_position_m = [{x}, 0.0, 1.0]\n")
    };
    let two = format!("{}{}", v("a", 0.0), v("b", 1.0));
    let cases: Vec<(String, &str)> = vec![
        (format!("{}{}", v("a", 0.0), v("a", 1.0)), "vehicle[2].name: 'a' is also the name of vehicle[1].name"),
        (v("ground", 0.0), "'ground' is the ground's name"),
        (v("a b", 0.0), "must be a non-empty word"),
        (format!("{}wings = 4\n", v("a", 0.0)), "unknown field `wings`"),
        (format!("initial_position_m = [0.0, 0.0, 2.0]\n{two}"), "initial_position_m: belongs in each [[vehicle]] table"),
        (format!("[wind.turbulence]\nmodel = \"dryden\"\nwind_speed_at_6m_mps = 5.0\nseed = 1\n{two}"), "wind.turbulence.altitude_m: is needed in a world"),
        ("[[obstacle]]\nname = \"w\"\nshape = \"sphere\"\nradius_m = 1.0\nposition_m = [0.0, 0.0, 0.0]\n".into(), "obstacle: belongs to a world of [[vehicle]] tables"),
        (format!("{two}[[obstacle]]\nname = \"w\"\nshape = \"box\"\nradius_m = 1.0\nposition_m = [5.0, 0.0, 0.0]\n"), "obstacle 'w' radius_m: does not belong to shape = \"box\""),
        (format!("{two}[[obstacle]]\nname = \"w\"\nshape = \"cylinder\"\nradius_m = 1.0\nposition_m = [5.0, 0.0, 0.0]\n"), "obstacle 'w' height_m: is needed"),
        (format!("{two}[[obstacle]]\nname = \"w\"\nshape = \"sphere\"\nradius_m = -1.0\nposition_m = [5.0, 0.0, 0.0]\n"), "obstacle 'w': radius_m must be a positive number"),
        (format!("{}{}", v("a", 0.0), v("b", 0.05)), "vehicle 'b' starts inside vehicle 'a'"),
        (format!("{two}[[obstacle]]\nname = \"w\"\nshape = \"sphere\"\nradius_m = 0.5\nposition_m = [1.0, 0.0, 1.0]\n"), "vehicle 'b' starts inside obstacle 'w'"),
        (format!("{two}[[vehicle]]\nname = \"c\"\nairframe = \"quadrotor\"\ninitial_position_m = [9.0, 0.0, 1.0]\n[downwash]\nmodel = \"gym-pybullet-drones\"\n"), "vehicle 'c': the downwash needs"),
        (format!("{two}[downwash]\nmodel = \"rotorpy\"\n"), "unknown variant `rotorpy`"),
        (format!("{two}[[vehicle]]\nname = \"c\"\nairframe = \"cf2x\"\ninitial_position_m = [9.0, 0.0, 1.0]\n[vehicle.controller]\nkind = \"cascaded_pid\"\nperiod_s = 0.0015\n"), "vehicle 'c' controller.period_s"),
        (format!("{two}[[vehicle]]\nname = \"c\"\nairframe = \"cf2x\"\ninitial_position_m = [9.0, 0.0, 1.0]\ninitial_velocity_earth_mps = [nan, 0.0, 0.0]\n"), "vehicle 'c' initial_velocity_earth_mps: must be finite"),
        (format!("{two}[[vehicle]]\nname = \"c\"\nairframe = \"no_such.urdf\"\ninitial_position_m = [9.0, 0.0, 1.0]\n"), "vehicle 'c': "),
    ];
    let cases: Vec<(&str, &str)> = cases.iter().map(|(t, n)| (t.as_str(), *n)).collect();
    assert_refused("world_refused", &cases);
}

#[test]
fn a_big_world_draws_its_first_vehicles_and_writes_every_one() {
    // 70 cf2x on a 1 m grid, open loop for 20 ms: the CSV and the summary hold all 70; the
    // figure the first 32 and the replay the first 64, each saying so, so that their memory
    // stays bounded however many vehicles a world has.
    let mut body = String::from(
        "airframe = \"cf2x\"\nduration_s = 0.02\nsample_s = 0.01\nmodels = [\"full\"]\n",
    );
    for k in 0..70 {
        body.push_str(&format!(
            "[[vehicle]]\nname = \"v{k}\"\ninitial_position_m = [{}, {}, 1.0]\n",
            k % 10,
            k / 10
        ));
    }
    let dir = scratch("world_big");
    std::fs::create_dir_all(&dir).expect("mkdir");
    std::fs::write(dir.join("big.toml"), &body).expect("write");
    let out = dir.join("out");
    let o = scenario_cmd(&[
        dir.join("big.toml").to_str().expect("utf-8"),
        "--replay",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("the replay draws the first 64 of 70 vehicles"));
    let (_, rows) = read_csv(&out.join("big.csv"));
    assert_eq!(rows.len(), 70 * 3, "70 vehicles, 3 samples each");
    let svg = std::fs::read_to_string(out.join("big.svg")).expect("svg");
    assert!(svg.contains("the first 32 of 70 vehicles"));
    let html = std::fs::read_to_string(out.join("big.html")).expect("html");
    assert!(html.contains("\"full v63\"") && !html.contains("\"full v64\""));
    let summary = std::fs::read_to_string(out.join("big.summary.md")).expect("summary");
    assert!(summary.contains("## Vehicle v69"));
}

/// The matrix's wind: 2 m/s steady along x, a 1 m/s gust along y at 0.1 s, and light
/// Dryden turbulence at 5 m (W₂₀ = 2.5 m/s: σ_u = 0.49 m/s, with a correlation time
/// L_u / V of 15 s, so over the 0.6 s run wind_x stays near one draw; below 0.5 m/s it would
/// be 3 σ_u low, and the seed is fixed).
const WIND: &str = "[wind]\nvelocity_earth_mps = [2.0, 0.0, 0.0]\n[[wind.gust]]\nstart_s = 0.1\nduration_s = 0.3\npeak_earth_mps = [0.0, 1.0, 0.0]\n[wind.turbulence]\nmodel = \"dryden\"\nwind_speed_at_6m_mps = 2.5\nseed = 3\naltitude_m = 5.0\n";

#[test]
fn every_airframe_and_controller_flies_in_a_world_as_it_flies_alone() {
    // The matrix: every built-in airframe, open loop and under each controller (the cascaded
    // PID; the LQR, designed per vehicle on its own airframe), with motor lag where the
    // rotors have a top speed, with noisy, delayed sensors, and in a wind (steady, a gust and
    // Dryden turbulence). Two vehicles 20 m apart each under a pulse: on `full` and
    // `nonlinear` every row of each equals its single-vehicle scenario's (vehicle i's sensor
    // noise is seeded seed + i, so b's lone run has seed 8), the wind's columns included.
    let sensors = |seed: u64| {
        format!("[sensors]\nseed = {seed}\nlatency_s = 0.004\n[sensors.imu]\ngyro_noise_density_radps_per_sqrt_hz = 1.6e-4\naccel_noise_density_mps2_per_sqrt_hz = 2.0e-3\n[sensors.pose]\nposition_noise_std_m = 0.001\nattitude_noise_std_rad = 0.002\n")
    };
    // Every file of the matrix, written first and run in one invocation (a process per file
    // costs more than the 0.6 s flights).
    let dir = scratch("world_matrix");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let mut files = Vec::new();
    let mut tags = Vec::new();
    for b in quadsim::airframe::BUILTIN_AIRFRAMES {
        let af = quadsim::airframe::Airframe::builtin(b.name).expect("built in");
        let motors = if af.steady_speeds_radps(&[0.0; 4]).is_some() {
            "[motors]\ntime_constant_s = 0.02\n"
        } else {
            ""
        };
        for controller in [
            "",
            "[controller]\nkind = \"cascaded_pid\"\n",
            "[controller]\nkind = \"lqr\"\n",
        ] {
            let top = format!(
                "airframe = \"{}\"\nduration_s = 0.6\nmodels = [\"full\", \"nonlinear\"]\n",
                b.name
            );
            let tables = format!("{motors}{controller}{WIND}");
            let pulse = "[[vehicle.pulse]]\nchannel = \"roll\"\nstart_s = 0.1\nduration_s = 0.1\namplitude = 0.005\n";
            let world = format!(
                "{top}{tables}{}[[vehicle]]\nname = \"a\"\ninitial_position_m = [0.0, 0.0, 5.0]\n{pulse}[[vehicle]]\nname = \"b\"\ninitial_position_m = [20.0, 0.0, 5.0]\n{}",
                sensors(7),
                pulse.replace("roll", "pitch")
            );
            let lone = |x: f64, channel: &str, seed: u64| {
                format!(
                    "{top}initial_position_m = [{x}, 0.0, 5.0]\n{tables}{}{}",
                    sensors(seed),
                    pulse
                        .replace("vehicle.pulse", "pulse")
                        .replace("roll", channel)
                )
            };
            let tag = format!("{}_{}", b.name, tags.len());
            for (name, body) in [
                ("pair", world),
                ("a", lone(0.0, "roll", 7)),
                ("b", lone(20.0, "pitch", 8)),
            ] {
                let file = dir.join(format!("{tag}_{name}.toml"));
                std::fs::write(&file, body).expect("write the scenario");
                files.push(file.to_str().expect("utf-8").to_string());
            }
            tags.push(tag);
        }
    }
    assert_eq!(tags.len(), 3 * quadsim::airframe::BUILTIN_AIRFRAMES.len());
    let out = dir.join("out");
    let mut args: Vec<&str> = files.iter().map(String::as_str).collect();
    args.extend(["--out", out.to_str().expect("utf-8"), "--quiet"]);
    let o = scenario_cmd(&args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    for tag in &tags {
        let csv = |name: &str| out.join(format!("{tag}_{name}.csv"));
        let (pair, a, bb) = (csv("pair"), csv("a"), csv("b"));
        // The wind blows in the world: its columns are there and not still air.
        let (header, rows) = read_csv(&pair);
        let wind_x = column(&header, "wind_x");
        assert!(
            rows.iter()
                .all(|r| &r[0] != "full" || r[wind_x].parse::<f64>().expect("wind_x") > 0.5),
            "{tag}: full's wind_x"
        );
        for model in ["full", "nonlinear"] {
            for (vehicle, alone) in [("a", &a), ("b", &bb)] {
                let together = rows_of(&pair, model, Some(vehicle));
                assert_eq!(together.len(), 61, "{tag} {model} {vehicle}");
                assert_eq!(
                    together,
                    rows_of(alone, model, None),
                    "{tag} {model} {vehicle}"
                );
            }
        }
    }
}
