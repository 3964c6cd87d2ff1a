#[path = "../tests/common/mod.rs"]
mod common;
use common::*;
use quadsim::models::ModelKind;
fn main() {
    let af = reference();
    let exps = experiments();
    let (_, att) = &exps[4];
    for dt in [0.001] {
        let o = paper_options(dt);
        let full = fly(&af, ModelKind::Full, att, &o);
        let non = fly(&af, ModelKind::Nonlinear, att, &o);
        let lin = fly(&af, ModelKind::Linear, att, &o);
        let rap = fly(&af, ModelKind::Rapier, att, &o);
        println!("full-nonl {:?}", max_diff(&full, &non));
        println!("nonl-lin {:?}", max_diff(&non, &lin));
        println!("rap-full {:?}", max_diff(&rap, &full));
        for t in [&full, &non, &lin, &rap] {
            let l = t.samples.last().unwrap().state;
            println!(
                "{} final {:?} z {}",
                t.model, l.attitude, l.position_earth_m.z
            );
        }
        for t in [&full, &non, &lin] {
            let l = &t.samples[1000];
            println!("{} t={} {:?}", t.model, l.t_s, l.state.attitude);
        }
    }
    // hover drift
    for k in ModelKind::ALL {
        let t = fly(&af, k, &[], &paper_options(0.001));
        let l = t.samples.last().unwrap().state;
        println!(
            "hover {k} {:?} {:?} {:?}",
            l.position_earth_m - paper_start().position_earth_m,
            l.attitude,
            l.velocity_body_mps
        );
    }
}
