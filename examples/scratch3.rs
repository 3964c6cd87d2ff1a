#[path = "../tests/common/mod.rs"]
mod common;
use common::*;
use quadsim::models::*;
use quadsim::*;
fn main() {
    let af = reference();
    let (_, pulses) = &experiments()[4];
    let o = paper_options(0.001);
    let full = fly(&af, ModelKind::Full, pulses, &o);
    for sub in [1usize, 2, 4, 8] {
        let sched = InputSchedule::new(&af, pulses, o.dt_s).unwrap();
        let mut m = RapierModel::new(
            &af,
            &paper_start(),
            RapierOptions {
                substeps: sub,
                ..Default::default()
            },
        );
        let t0 = std::time::Instant::now();
        let t = run(&mut m, &sched, &o).unwrap();
        println!(
            "substeps {sub}: {:?} in {:?}",
            max_diff(&t, &full),
            t0.elapsed()
        );
    }
}
