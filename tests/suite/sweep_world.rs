//! Sweeps over worlds of vehicles (issue 18): one vehicle's parameter, runs failed by a
//! collision, the world's wind and sensor seed, and what a world sweep refuses.

use crate::common::*;
use crate::sweep::{folder, outputs, s, sweep_cmd};

#[test]
fn a_world_sweep_sets_one_vehicle_and_fails_the_runs_that_collide() {
    // head_on: two cf2x closing at 4 m/s along y = 0. Shifting the west one sideways by
    // `vehicle.west.initial.y_m` (the east one stays): at 0 they collide, as the scenario
    // does, at t = 0.493 s; at 0.5 m they pass each other, their centres 0.5 m apart at the
    // closest (the x gap at the closest sample is under 2 mm at 4 m/s and 1 ms samples, which
    // adds under 4 µm). With fail_on_collision the first run fails by its collision and the
    // second does not. rapier only: full has no contact, and its collision count is NaN.
    let dir = folder(
        "sweep_world",
        &[(
            "miss.toml",
            "scenario = \"head_on\"\nmodels = [\"rapier\", \"full\"]\nfail_on_collision = true\n[[vary]]\nparameter = \"vehicle.west.initial.y_m\"\ngrid = [0.0, 0.5]\n",
        )],
    );
    let run = |threads: &str, out: &str| {
        let out = dir.join(out);
        let o = sweep_cmd(&[
            s(&dir.join("miss.toml")),
            "--quiet",
            "--threads",
            threads,
            "--out",
            s(&out),
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        out
    };
    let out = run("2", "out");
    let (header, rows) = read_csv(&out.join("miss.runs.csv"));
    let col = |name: &str| column(&header, name);
    let get = |run: &str, model: &str, name: &str| -> String {
        rows.iter()
            .find(|r| &r[0] == run && &r[1] == model)
            .map(|r| r[col(name)].to_string())
            .expect("row")
    };
    let num = |v: String| v.parse::<f64>().unwrap_or(f64::NAN);
    assert_eq!(get("0", "rapier", "failed"), "1");
    assert_eq!(
        get("0", "rapier", "reason"),
        "rapier: collided: west with east at t = 0.493 s"
    );
    assert_eq!(num(get("0", "rapier", "collisions")), 1.0);
    assert_eq!(num(get("0", "rapier", "first_collision_s")), 0.493);
    assert_eq!(get("1", "rapier", "failed"), "0");
    assert_eq!(num(get("1", "rapier", "collisions")), 0.0);
    let closest = num(get("1", "rapier", "min_separation_m"));
    assert!((closest - 0.5).abs() < 1e-4, "passed {closest} m apart");
    // full flies through in both; its collisions are not modelled.
    assert_eq!(get("0", "full", "failed"), "0");
    assert!(num(get("0", "full", "collisions")).is_nan());
    // The same bytes on one thread.
    let one = run("1", "one");
    assert_eq!(outputs(&out), outputs(&one));
    let summary = std::fs::read_to_string(out.join("miss.summary.md")).expect("summary");
    assert!(summary.contains("| collided | 1 |"), "{summary}");
}

#[test]
fn a_world_sweep_varies_the_worlds_wind_and_sensor_seed_for_every_vehicle() {
    // Two Crazyflies (rotor drag) 20 m apart hold their starts under the PID, with noisy
    // sensors (seed 7: vehicle b's noise has seed 8). `wind.steady_x_mps` is the world's: at
    // 0 m/s the worst vehicle's largest position error is that of the sensor noise alone
    // (0.29 mm measured, under 2 mm noise), at 3 m/s the drag pushes both downwind against
    // the PID's position gain (0.35 m measured); 2 mm and 0.1 m sit between. Varying
    // `sensors.seed` to the file's own 7 must give the same bytes as not varying it: each
    // vehicle keeps seed + i (were b given 7 too, its noise and its metrics would change).
    let world = "airframe = \"crazyflie\"\nduration_s = 2.0\nmodels = [\"full\"]\n[controller]\nkind = \"cascaded_pid\"\n[sensors]\nseed = 7\n[sensors.pose]\nposition_noise_std_m = 0.002\n[wind]\nvelocity_earth_mps = [0.0, 0.0, 0.0]\n[[vehicle]]\nname = \"a\"\ninitial_position_m = [0.0, 0.0, 2.0]\n[[vehicle]]\nname = \"b\"\ninitial_position_m = [20.0, 0.0, 2.0]\n";
    let dir = folder(
        "sweep_world_wind",
        &[
            ("pair.toml", world),
            ("windy.toml", "scenario = \"pair.toml\"\n[[vary]]\nparameter = \"wind.steady_x_mps\"\ngrid = [0.0, 3.0]\n"),
            ("plain.toml", "scenario = \"pair.toml\"\n[[vary]]\nparameter = \"wind.steady_x_mps\"\ngrid = [0.0]\n"),
            ("seeded.toml", "scenario = \"pair.toml\"\n[[vary]]\nparameter = \"wind.steady_x_mps\"\ngrid = [0.0]\n[[vary]]\nparameter = \"sensors.seed\"\ngrid = [7.0]\n"),
        ],
    );
    let run = |file: &str| {
        let out = dir.join(format!("out_{file}"));
        let o = sweep_cmd(&[s(&dir.join(file)), "--quiet", "--out", s(&out)]);
        assert!(o.status.success(), "{file}: {}", text(&o.stderr));
        read_csv(&out.join(file.replace(".toml", ".runs.csv")))
    };
    let (header, rows) = run("windy.toml");
    let error = |run: &str| -> f64 {
        rows.iter()
            .find(|r| &r[0] == run)
            .map(|r| {
                r[column(&header, "max_position_error_m")]
                    .parse()
                    .expect("a number")
            })
            .expect("row")
    };
    let (still, windy) = (error("0"), error("1"));
    assert!(
        still < 0.002 && windy > 0.1,
        "{still} m still, {windy} m in wind"
    );
    // The seed's column aside, the same metrics with the seed varied to its own value.
    let (h1, plain) = run("plain.toml");
    let (h2, seeded) = run("seeded.toml");
    let metrics = |h: &[String], r: &csv::StringRecord| -> Vec<String> {
        quadsim::sweep::METRIC_NAMES
            .iter()
            .map(|m| r[column(h, m)].to_string())
            .collect()
    };
    assert_eq!(metrics(&h1, &plain[0]), metrics(&h2, &seeded[0]));
}

#[test]
fn world_sweeps_refuse_what_they_cannot_do() {
    let dir = folder(
        "sweep_world_refused",
        &[
            ("nobody.toml", "scenario = \"head_on\"\n[[vary]]\nparameter = \"vehicle.north.airframe.mass_scale\"\ngrid = [1.0]\n"),
            ("single.toml", "scenario = \"hover\"\nruns = 2\nfail_on_collision = true\n"),
            ("lonely.toml", "scenario = \"hover\"\n[[vary]]\nparameter = \"vehicle.a.airframe.mass_scale\"\ngrid = [1.0]\n"),
            ("half.toml", "scenario = \"head_on\"\n[[vary]]\nparameter = \"vehicle.airframe\"\ngrid = [1.0]\n"),
            ("ok.toml", "scenario = \"head_on\"\nruns = 1\n"),
            ("gusty.toml", "scenario = \"head_on\"\n[[vary]]\nparameter = \"vehicle.west.wind.steady_x_mps\"\ngrid = [1.0]\n"),
        ],
    );
    for (file, needle, extra) in [
        (
            "nobody.toml",
            "vary[1].parameter: names vehicle 'north'; the world's vehicles: west, east",
            None,
        ),
        (
            "single.toml",
            "fail_on_collision: needs a world of [[vehicle]] tables",
            None,
        ),
        (
            "lonely.toml",
            "names vehicle 'a', but scenario hover is one vehicle",
            None,
        ),
        ("half.toml", "must be vehicle.NAME.PARAMETER", None),
        (
            "gusty.toml",
            "the wind and the sensors' seed are the world's, not one vehicle's: vary wind.steady_x_mps",
            None,
        ),
        (
            "ok.toml",
            "--trajectories and --replay are not available for a world",
            Some("--replay"),
        ),
    ] {
        let out = dir.join(format!("out_{file}"));
        let mut args = vec![
            s(&dir.join(file)).to_string(),
            "--quiet".into(),
            "--out".into(),
            s(&out).to_string(),
        ];
        args.extend(extra.map(String::from));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = sweep_cmd(&args);
        let err = text(&o.stderr);
        assert!(!o.status.success() && err.contains(needle), "{file}: {err}");
        assert!(files_in(&out).is_empty(), "{file}: nothing written");
    }
}
