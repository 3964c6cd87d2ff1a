//! The integration tests, one module per subject (`airframe`, `cross_model`, `sweep`, ...),
//! in one test binary: one link instead of one per file, which takes a third off the test
//! command's build (CHANGES.md, issue 17). `cargo test --release MODULE::` runs one subject.

mod common;

mod airframe;
mod bad_airframes;
mod cross_model;
mod effects;
mod errata;
mod flightlog;
mod flightlog_fit;
mod flightlog_fit_rotation;
mod flightlog_idsia;
mod flightlog_nanobench;
mod flightlog_nanobench_fit;
mod flightlog_predict;
mod flightlog_ulog;
mod ground_control;
mod gym_physics;
mod hostile_input;
mod hover;
mod inputs;
mod linearization;
mod lqr;
mod lqr_motors;
mod motors;
mod scenario_cli;
mod sensors;
mod sweep;
mod tasks;
mod torque_free;
mod world;
mod world_scenarios;
