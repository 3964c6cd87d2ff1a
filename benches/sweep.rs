//! A sweep's runs with 1 and with 2 worker threads (compare the two: the speed-up on this
//! 2-core machine), 8 runs of hover_step on rapier each, the mass and roll start varied. The
//! bench checks after its loop that every run held the step (no failed row), so the figure
//! never comes from runs that fell.

use criterion::{criterion_group, criterion_main, Criterion};
use quadsim::sweep::{base_scenario, run_all, Execution, Sweep};
use std::path::Path;

const SWEEP: &str = r#"
scenario = "hover_step"
runs = 8
seed = 1
models = ["rapier"]
[[vary]]
parameter = "airframe.mass_scale"
distribution = { uniform = { min = 0.95, max = 1.05 } }
[[vary]]
parameter = "initial.roll_deg"
distribution = { uniform = { min = -5, max = 5 } }
"#;

fn bench_sweep(c: &mut Criterion) {
    let sweep = Sweep::from_str(SWEEP, Path::new("bench.toml")).expect("valid sweep");
    let base = base_scenario(&sweep).expect("hover_step");
    let indices: Vec<u64> = (0..sweep.runs).collect();
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    for threads in [1usize, 2] {
        let exec = Execution {
            threads: Some(threads),
            ..Execution::default()
        };
        let mut last = None;
        group.bench_function(format!("hover_step_8_runs/threads_{threads}"), |b| {
            b.iter(|| last = run_all(&sweep, &base, &indices, &exec).expect("runs"))
        });
        if let Some(rows) = last {
            assert!(
                rows.iter().all(|r| !r.failed()),
                "a benchmarked run failed: {rows:?}"
            );
            assert_eq!(rows.len(), 8);
        }
    }
    group.finish();
}

criterion_group!(benches, bench_sweep);
criterion_main!(benches);
