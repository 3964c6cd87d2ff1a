//! Sweeps (issue 10): draws from (seed, run index), determinism across threads and shards,
//! failure statistics against a computable boundary, and bad input.

use crate::common::*;
use quadsim::sweep::{wilson_95, Sweep};
use std::path::{Path, PathBuf};
use std::process::Command;

pub(crate) fn sweep_cmd(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_sweep"))
        .args(args)
        .output()
        .expect("the sweep binary runs")
}

/// Writes `files` into a fresh scratch folder and returns it.
pub(crate) fn folder(name: &str, files: &[(&str, &str)]) -> PathBuf {
    let dir = scratch(name);
    std::fs::create_dir_all(&dir).expect("mkdir");
    for (f, text) in files {
        std::fs::write(dir.join(f), text).expect("write");
    }
    dir
}

pub(crate) fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

const SMALL: &str = r#"
scenario = "hover_step"
runs = 24
seed = 7
models = ["rapier", "full"]

[[vary]]
parameter = "airframe.mass_scale"
distribution = { normal = { mean = 1.0, std = 0.05, min = 0.9, max = 1.1 } }

[[vary]]
parameter = "rotor3.thrust_per_throttle_n_scale"
distribution = { uniform = { min = 0.9, max = 1.0 } }

[[vary]]
parameter = "initial.roll_deg"
distribution = { uniform = { min = -10, max = 10 } }
"#;

pub(crate) fn outputs(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = files_in(dir)
        .into_iter()
        .map(|f| {
            let bytes = std::fs::read(dir.join(&f)).expect("read");
            (f, bytes)
        })
        .collect();
    v.sort();
    v
}

#[test]
fn results_are_bit_identical_with_1_and_2_threads_and_with_3_shards_merged() {
    let dir = folder("sweep_determinism", &[("small.toml", SMALL)]);
    let file = dir.join("small.toml");
    let run = |out: &str, extra: &[&str]| {
        let out = dir.join(out);
        let mut args = vec![s(&file), "--quiet", "--out", s(&out)];
        args.extend_from_slice(extra);
        let o = sweep_cmd(&args);
        assert!(o.status.success(), "{}", text(&o.stderr));
        out
    };
    let one = outputs(&run("t1", &["--threads", "1"]));
    let two = outputs(&run("t2", &["--threads", "2"]));
    assert_eq!(
        one.iter().map(|f| &f.0).collect::<Vec<_>>(),
        [
            "small.bands.png",
            "small.bands.svg",
            "small.histograms.png",
            "small.histograms.svg",
            "small.runs.csv",
            "small.runs.parquet",
            "small.summary.md"
        ]
    );
    assert_eq!(one, two, "1 thread against 2");
    for k in 0..3 {
        run(&format!("shard{k}"), &["--shard", &format!("{k}/3")]);
    }
    let merged = dir.join("merged");
    let o = sweep_cmd(&[
        "merge",
        s(&dir.join("shard2")),
        s(&dir.join("shard0")),
        s(&dir.join("shard1")),
        "--out",
        s(&merged),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(outputs(&merged), one, "3 shards merged against one run");
    // Each run has one row per model, the run's parameters on both.
    let (header, rows) = read_csv(&dir.join("t1/small.runs.csv"));
    assert_eq!(rows.len(), 48);
    let mass = column(&header, "airframe.mass_scale");
    for pair in rows.chunks(2) {
        assert_eq!(pair[0][mass], pair[1][mass]);
    }
}

#[test]
fn the_failure_rate_matches_the_mass_beyond_which_hover_is_impossible() {
    // A PID hold at 10 m for 30 s with the mass scaled uniformly in [2, 3]: four rotors of
    // f_tδ = 8 N lift at most 32 N, so the vehicle can hold only while m g <= 32 N, mass scale
    // s0 = 32 / (1.2 · 9.81) = 2.7183; beyond it, it sinks at (m g - 32 N)/(4|f_w|) and ends
    // more than 1 m low (a failed run) once s > 2.7214 (the 1 m in 30 s, less the 3 s time
    // constant). The expected failure rate is 1 - (s0 - 2) = 0.2817 (0.2786 with that
    // margin); over 600 runs the Wilson 95% interval of the measured rate must contain it.
    let hold = "duration_s = 30.0\ndt_s = 0.004\nsample_s = 0.02\ninitial_position_m = [0.0, 0.0, 10.0]\nmodels = [\"full\"]\n\n[controller]\nkind = \"cascaded_pid\"\n";
    let sweep = "scenario = \"hold.toml\"\nruns = 600\nseed = 3\n\n[[vary]]\nparameter = \"airframe.mass_scale\"\ndistribution = { uniform = { min = 2.0, max = 3.0 } }\n";
    let dir = folder(
        "sweep_failures",
        &[("hold.toml", hold), ("mass.toml", sweep)],
    );
    let out = dir.join("out");
    let o = sweep_cmd(&[s(&dir.join("mass.toml")), "--quiet", "--out", s(&out)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (header, rows) = read_csv(&out.join("mass.runs.csv"));
    let (failed, mass) = (
        column(&header, "failed"),
        column(&header, "airframe.mass_scale"),
    );
    let n = rows.len() as u64;
    let k = rows.iter().filter(|r| &r[failed] == "1").count() as u64;
    let (lo, hi) = wilson_95(k, n);
    let s0 = 32.0 / (1.2 * 9.81);
    let expected = 3.0 - s0;
    println!(
        "failed {k} of {n}: {:.4} in [{lo:.4}, {hi:.4}], expected {expected:.4}",
        k as f64 / n as f64
    );
    assert!(
        (lo..=hi).contains(&expected),
        "{lo}..{hi} against {expected}"
    );
    // And every failure is above s0, every success below 2.722.
    for r in &rows {
        let m: f64 = r[mass].parse().expect("mass");
        if &r[failed] == "1" {
            assert!(m > s0, "failed at mass scale {m}");
        } else {
            assert!(m < 2.722, "held at mass scale {m}");
        }
    }
    let summary = std::fs::read_to_string(out.join("mass.summary.md")).expect("summary");
    assert!(summary.contains("Wilson 95% interval"), "{summary}");
    assert!(summary.contains("| airframe.mass_scale | 0."), "{summary}");
    // Every failure here is the vehicle sinking away from its reference: one kind, counted
    // once per failed run, whatever distance each run ended at.
    assert!(
        summary.contains(&format!("| ended beyond 1 m from its reference | {k} |")),
        "{summary}"
    );
    assert!(!summary.contains("distinct"), "{summary}");
}

#[test]
fn failures_are_counted_by_their_kind() {
    // A kind is the failure's type, not its words: runs that ended at different distances,
    // or tipped to different angles, are one kind each.
    use quadsim::models::ModelKind;
    use quadsim::sweep::{Failure, FailureKind};
    let a = Failure::lost(ModelKind::Full, 1.066, None);
    let b = Failure::lost(ModelKind::Rapier, 2.5, Some("cf2"));
    assert_eq!((a.kind(), b.kind()), (FailureKind::Lost, FailureKind::Lost));
    assert_eq!(
        a.reason(),
        "full: ended 1.066 m from its reference (beyond 1 m)"
    );
    assert_eq!(
        FailureKind::Lost.to_string(),
        "ended beyond 1 m from its reference"
    );
    assert_eq!(
        Failure::tipped(ModelKind::Linear, 123.44)
            .kind()
            .to_string(),
        "tipped beyond 90 deg"
    );
}

#[test]
fn distributions_have_their_moments_bounds_and_grids_their_points() {
    // 20,000 draws each: the sample mean is within 4 standard errors (σ/√n) of the mean, the
    // variance within 4 of its own (σ² √(2/n), for the normal; the uniform's variance has
    // (b-a)⁴/180n as its variance), truncation bounds hold, and a choice's frequencies are
    // within 4 binomial standard errors of 1/k.
    let text = r#"
scenario = "hover"
runs = 20000
seed = 11
[[vary]]
parameter = "initial.x_m"
distribution = { uniform = { min = -2.0, max = 4.0 } }
[[vary]]
parameter = "initial.y_m"
distribution = { normal = { mean = 1.0, std = 0.5 } }
[[vary]]
parameter = "initial.z_m"
distribution = { normal = { mean = 10.0, std = 1.0, min = 9.5, max = 11.0 } }
[[vary]]
parameter = "airframe.mass_scale"
distribution = { log_uniform = { min = 0.5, max = 2.0 } }
[[vary]]
parameter = "initial.yaw_deg"
distribution = { choice = [0.0, 90.0, 180.0] }
"#;
    let sweep = Sweep::from_str(text, Path::new("d.toml")).expect("valid");
    let n = 20000usize;
    let draws: Vec<Vec<f64>> = (0..n as u64)
        .map(|i| sweep.draw(i).expect("draw"))
        .collect();
    let col = |j: usize| draws.iter().map(|d| d[j]).collect::<Vec<f64>>();
    let moments = |x: &[f64]| {
        let m = x.iter().sum::<f64>() / x.len() as f64;
        let v = x.iter().map(|a| (a - m) * (a - m)).sum::<f64>() / (x.len() - 1) as f64;
        (m, v)
    };
    let nf = n as f64;
    let (m, v) = moments(&col(0));
    let (mu, var) = (1.0, 36.0 / 12.0);
    assert!((m - mu).abs() < 4.0 * (var / nf).sqrt(), "uniform mean {m}");
    assert!(
        (v - var).abs() < 4.0 * (6f64.powi(4) / 180.0 / nf).sqrt(),
        "uniform variance {v}"
    );
    assert!(col(0).iter().all(|x| (-2.0..=4.0).contains(x)));
    let (m, v) = moments(&col(1));
    assert!((m - 1.0).abs() < 4.0 * 0.5 / nf.sqrt(), "normal mean {m}");
    assert!(
        (v - 0.25).abs() < 4.0 * 0.25 * (2.0 / nf).sqrt(),
        "normal variance {v}"
    );
    assert!(
        col(2).iter().all(|x| (9.5..=11.0).contains(x)),
        "truncation"
    );
    let ln: Vec<f64> = col(3).iter().map(|x| x.ln()).collect();
    let (m, _) = moments(&ln);
    let width = 4f64.ln();
    assert!(
        (m - 0.0).abs() < 4.0 * (width * width / 12.0 / nf).sqrt(),
        "log-uniform mean of ln {m}"
    );
    for value in [0.0, 90.0, 180.0] {
        let f = col(4).iter().filter(|x| **x == value).count() as f64 / nf;
        assert!(
            (f - 1.0 / 3.0).abs() < 4.0 * (2.0 / 9.0 / nf).sqrt(),
            "choice {value}: {f}"
        );
    }
    // A grid: every combination exactly once, runs = the product.
    let grid = "scenario = \"hover\"\n[[vary]]\nparameter = \"initial.x_m\"\ngrid = [1.0, 2.0, 3.0]\n[[vary]]\nparameter = \"initial.y_m\"\ngrid = [-1.0, 1.0]\n";
    let g = Sweep::from_str(grid, Path::new("g.toml")).expect("grid");
    assert_eq!(g.runs, 6);
    let mut points: Vec<(f64, f64)> = (0..6)
        .map(|i| {
            let d = g.draw(i).expect("draw");
            (d[0], d[1])
        })
        .collect();
    points.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    assert_eq!(
        points,
        [
            (1.0, -1.0),
            (1.0, 1.0),
            (2.0, -1.0),
            (2.0, 1.0),
            (3.0, -1.0),
            (3.0, 1.0)
        ]
    );
    // The same (seed, i) gives the same draw whatever else was drawn before.
    assert_eq!(sweep.draw(12345), sweep.draw(12345));
    assert_ne!(sweep.draw(1), sweep.draw(2));
}

#[test]
fn bad_sweeps_are_refused_by_key_and_bad_draws_become_failed_runs() {
    let cases = [
        ("scenario = \"hover\"\nruns = 10\n[[vary]]\nparameter = \"airframe.weight\"\ndistribution = { uniform = { min = 0, max = 1 } }\n", "known: airframe.mass_scale"),
        ("scenario = \"hover\"\nruns = 10\n[[vary]]\nparameter = \"airframe.mass_scale\"\ndistribution = { normal = { mean = 1, std = -1 } }\n", "std >= 0"),
        ("scenario = \"hover\"\nruns = 10\n[[vary]]\nparameter = \"airframe.mass_scale\"\ndistribution = { uniform = { min = 2, max = 1 } }\n", "min <= max"),
        ("scenario = \"hover\"\nruns = 10\n[[vary]]\nparameter = \"airframe.mass_scale\"\ndistribution = { choice = [] }\n", "non-empty"),
        ("scenario = \"hover\"\nruns = 0\n", "runs"),
        ("scenario = \"hover\"\nruns = 5\n[[vary]]\nparameter = \"initial.x_m\"\ngrid = [1.0]\n", "a grid sets the number of runs"),
        ("scenario = \"no_such\"\nruns = 5\n", "no_such"),
    ];
    for (i, (toml, needle)) in cases.iter().enumerate() {
        let dir = folder(&format!("sweep_bad_{i}"), &[("bad.toml", toml)]);
        let out = dir.join("out");
        let o = sweep_cmd(&[s(&dir.join("bad.toml")), "--out", s(&out)]);
        let err = text(&o.stderr);
        assert!(!o.status.success() && err.contains(needle), "{toml}: {err}");
        assert!(files_in(&out).is_empty(), "nothing written for {toml}");
    }
    let dir = folder("sweep_bad_shard", &[("small.toml", SMALL)]);
    let o = sweep_cmd(&[
        s(&dir.join("small.toml")),
        "--shard",
        "3/3",
        "--out",
        s(&dir.join("out")),
    ]);
    assert!(!o.status.success() && text(&o.stderr).contains("K must be 0 to N-1"));
    // A drawn mass scale that makes the airframe invalid is a failed run with its reason.
    let neg = "scenario = \"hover\"\nruns = 4\n[[vary]]\nparameter = \"airframe.mass_scale\"\ndistribution = { choice = [1.0, -1.0] }\n";
    let dir = folder("sweep_bad_draw", &[("neg.toml", neg)]);
    let out = dir.join("out");
    let o = sweep_cmd(&[s(&dir.join("neg.toml")), "--quiet", "--out", s(&out)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (header, rows) = read_csv(&out.join("neg.runs.csv"));
    let (m, f, why) = (
        column(&header, "airframe.mass_scale"),
        column(&header, "failed"),
        column(&header, "reason"),
    );
    for r in &rows {
        let bad = &r[m] == "-1";
        assert_eq!(&r[f] == "1", bad, "{r:?}");
        if bad {
            assert!(r[why].contains("mass"), "{:?}", &r[why]);
        }
    }
    // Shards of different sweep files are refused.
    let other = SMALL.replace("seed = 7", "seed = 8");
    let dir = folder("sweep_mismatch", &[("a.toml", SMALL), ("b.toml", &other)]);
    for (f, k) in [("a.toml", "0/2"), ("b.toml", "1/2")] {
        let o = sweep_cmd(&[
            s(&dir.join(f)),
            "--quiet",
            "--shard",
            k,
            "--out",
            s(&dir.join(f.replace(".toml", ""))),
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
    }
    // Rename b's shard so both carry one sweep's name: only the fingerprints differ.
    for ext in ["parquet", "toml"] {
        std::fs::rename(
            dir.join(format!("b/b.shard-1-of-2.{ext}")),
            dir.join(format!("b/a.shard-1-of-2.{ext}")),
        )
        .expect("rename");
    }
    let o = sweep_cmd(&[
        "merge",
        s(&dir.join("a")),
        s(&dir.join("b")),
        "--out",
        s(&dir.join("merged")),
    ]);
    assert!(
        !o.status.success() && text(&o.stderr).contains("different sweeps"),
        "{}",
        text(&o.stderr)
    );
    assert!(files_in(&dir.join("merged")).is_empty());
    // A shard whose band series is not one (here its run table in its place) is refused by
    // name, with nothing written: the merge streams the series, and must not panic on them.
    let c = dir.join("c");
    let o = sweep_cmd(&[
        s(&dir.join("a.toml")),
        "--quiet",
        "--shard",
        "0/1",
        "--out",
        s(&c),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    std::fs::copy(
        c.join("a.shard-0-of-1.parquet"),
        c.join("a.shard-0-of-1.series.parquet"),
    )
    .expect("copy");
    let o = sweep_cmd(&["merge", s(&c), "--out", s(&dir.join("merged"))]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("a.shard-0-of-1.series.parquet") && err.contains("not a quadsim band series"),
        "{err}"
    );
    assert!(files_in(&dir.join("merged")).is_empty());
}

#[test]
fn an_interrupted_sweep_resumed_equals_an_uninterrupted_one() {
    // 600 runs of hover_step on full: three chunks of 256, 256 and 88 runs, about 0.6 s a
    // chunk on two cores (twice that with a test beside it). Ctrl-C (SIGINT) at 0.4 s lands
    // in the first or second chunk, well after the handler is installed (milliseconds in);
    // the sweep stops after the chunk in flight (exit 130) and keeps the complete runs in
    // NAME.partial.parquet; --resume runs the rest. The final files equal a sweep run through.
    let long = SMALL
        .replace("runs = 24", "runs = 600")
        .replace("models = [\"rapier\", \"full\"]", "models = [\"full\"]");
    let dir = folder("sweep_resume", &[("long.toml", &long)]);
    let file = dir.join("long.toml");
    let (cut, whole) = (dir.join("cut"), dir.join("whole"));
    let mut child = Command::new(env!("CARGO_BIN_EXE_sweep"))
        .args([s(&file), "--quiet", "--out", s(&cut)])
        .spawn()
        .expect("starts");
    std::thread::sleep(std::time::Duration::from_millis(400));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(killed.success());
    let status = child.wait().expect("waits");
    assert_eq!(status.code(), Some(130), "interrupted exit status");
    let partial = cut.join("long.partial.parquet");
    assert!(
        partial.exists(),
        "the complete runs are kept: {:?}",
        files_in(&cut)
    );
    let (_, kept) = quadsim::sweep::read_table_parquet(&partial).expect("readable");
    let n_kept = kept.len();
    assert!(
        n_kept > 0 && n_kept < 600 && n_kept % quadsim::sweep::CHUNK_RUNS == 0,
        "{n_kept} runs kept"
    );
    let o = sweep_cmd(&[s(&file), "--quiet", "--resume", "--out", s(&cut)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(
        !partial.exists(),
        "the partial table is gone after the resume"
    );
    let o = sweep_cmd(&[s(&file), "--quiet", "--out", s(&whole)]);
    assert!(o.status.success());
    assert_eq!(outputs(&cut), outputs(&whole));
}

#[test]
fn trajectories_hold_every_sample_of_every_run_as_the_scenario_command_writes_them() {
    // A 2-point grid on the start's x; run 0 (x = 0) is the built-in hover itself, whose CSV
    // the scenario command writes: the trajectory table's rows of run 0 equal it bit for bit.
    let grid = "scenario = \"hover\"\nmodels = [\"full\"]\n[[vary]]\nparameter = \"initial.x_m\"\ngrid = [0.0, 1.0]\n";
    let dir = folder("sweep_trajectories", &[("traj.toml", grid)]);
    let out = dir.join("out");
    let o = sweep_cmd(&[
        s(&dir.join("traj.toml")),
        "--quiet",
        "--trajectories",
        "--out",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let path = out.join("traj.trajectories.parquet");
    let file = std::fs::File::open(&path).expect("written");
    let reader = parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(file)
        .expect("parquet")
        .build()
        .expect("reader");
    let mut run0: Vec<Vec<f64>> = Vec::new();
    let mut total = 0;
    for batch in reader {
        let batch = batch.expect("batch");
        total += batch.num_rows();
        let runs = batch
            .column(0)
            .as_any()
            .downcast_ref::<arrow_array::UInt64Array>()
            .expect("u64");
        let cols: Vec<&arrow_array::Float64Array> = (2..batch.num_columns())
            .map(|c| {
                batch
                    .column(c)
                    .as_any()
                    .downcast_ref::<arrow_array::Float64Array>()
                    .expect("f64")
            })
            .collect();
        for r in 0..batch.num_rows() {
            if runs.value(r) == 0 {
                run0.push(cols.iter().map(|c| c.value(r)).collect());
            }
        }
    }
    let csv_dir = dir.join("cli");
    let o = scenario_cmd(&["hover", "--models", "full", "--quiet", "--out", s(&csv_dir)]);
    assert!(o.status.success());
    let (_, rows) = read_csv(&csv_dir.join("hover.csv"));
    assert_eq!(total, 2 * rows.len(), "every sample of both runs");
    assert_eq!(run0.len(), rows.len());
    for (a, b) in run0.iter().zip(&rows) {
        let want: Vec<f64> = b
            .iter()
            .skip(1)
            .map(|v| v.parse().expect("number"))
            .collect();
        assert_eq!(a, &want);
    }
}

#[test]
fn seeds_of_the_turbulence_and_the_sensors_are_sweep_parameters() {
    // dryden_hover on full with the turbulence seed on a grid [1, 1, 2]: the same seed gives
    // the same run to the last digit, another seed another run; a seed that is not a whole
    // number, or a sensor seed on a scenario without sensors, is a failed run with its reason.
    let seeds = "scenario = \"dryden_hover\"\nmodels = [\"full\"]\n[[vary]]\nparameter = \"wind.turbulence.seed\"\ngrid = [1.0, 1.0, 2.0, 1.5]\n";
    let dir = folder("sweep_seeds", &[("seeds.toml", seeds), ("sensor.toml", "scenario = \"hover\"\nruns = 1\n[[vary]]\nparameter = \"sensors.seed\"\ndistribution = { choice = [3.0] }\n")]);
    let out = dir.join("out");
    let o = sweep_cmd(&[s(&dir.join("seeds.toml")), "--quiet", "--out", s(&out)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (header, rows) = read_csv(&out.join("seeds.runs.csv"));
    let rms = column(&header, "rms_position_error_m");
    let why = column(&header, "reason");
    assert_eq!(rows[0][rms], rows[1][rms]);
    assert_ne!(rows[0][rms], rows[2][rms]);
    assert!(rows[3][why].contains("whole number"), "{:?}", &rows[3][why]);
    let o = sweep_cmd(&[s(&dir.join("sensor.toml")), "--quiet", "--out", s(&out)]);
    assert!(o.status.success());
    let (header, rows) = read_csv(&out.join("sensor.runs.csv"));
    assert!(rows
        .iter()
        .all(|r| r[column(&header, "reason")].contains("no [sensors]")));
}

#[test]
fn the_wind_scale_and_turn_commute_and_need_a_wind() {
    // wind.steady_scale and wind.steady_rotate_deg draw a wind of any speed from any
    // direction (the robustness verdict uses them): a scaling and a rotation about the
    // vertical commute, so the file order of the two does not matter. crazyflie_wind blows
    // 2 m/s along x: scaled by 0.75 and turned by 120° it is 1.5 m/s towards 120°, to
    // rounding (1e-15).
    use quadsim::scenario::{Overrides, Scenario};
    use quadsim::sweep::Parameter;
    let base = Scenario::builtin("crazyflie_wind", &Overrides::default()).expect("loads");
    let scale = Parameter::parse("wind.steady_scale").expect("a parameter");
    let turn = Parameter::parse("wind.steady_rotate_deg").expect("a parameter");
    let (mut a, mut b) = (base.clone(), base.clone());
    scale.apply_to_scenario(&mut a, 0.75).expect("applies");
    turn.apply_to_scenario(&mut a, 120.0).expect("applies");
    turn.apply_to_scenario(&mut b, 120.0).expect("applies");
    scale.apply_to_scenario(&mut b, 0.75).expect("applies");
    let wa = a.wind.expect("wind").steady_earth_mps;
    let wb = b.wind.expect("wind").steady_earth_mps;
    let want = nalgebra::Vector3::new(
        1.5 * 120f64.to_radians().cos(),
        1.5 * 120f64.to_radians().sin(),
        0.0,
    );
    assert!(
        (wa - want).amax() < 1e-15 && (wb - want).amax() < 1e-15,
        "{wa} {wb}"
    );
    // Without a [wind] there is nothing to scale: the run fails with that reason.
    let mut still = Scenario::builtin("hover", &Overrides::default()).expect("loads");
    let err = scale
        .apply_to_scenario(&mut still, 2.0)
        .expect_err("no wind");
    assert!(err.to_string().contains("has no [wind]"), "{err}");
}
