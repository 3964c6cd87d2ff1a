//! The integration tests, one module per subject (`airframe`, `cross_model`, `sweep`, ...),
//! in one test binary: one link instead of one per file, which takes a third off the test
//! command's build (CHANGES.md, issue 17). `cargo test --release MODULE::` runs one subject.

mod common;

mod airframe;
mod bad_airframes;
mod closed_loop_ground;
mod cross_model;
mod effects;
mod errata;
mod flightlog;
mod flightlog_csv;
mod flightlog_fit;
mod flightlog_fit_rotation;
mod flightlog_idsia;
mod flightlog_nanobench;
mod flightlog_nanobench_fit;
mod flightlog_predict;
mod flightlog_ulog;
mod flightlog_vehicle;
mod ground_control;
mod gym_physics;
mod hostile_input;
mod hover;
mod inputs;
mod linearization;
mod lqr;
mod lqr_motors;
mod lqr_verdict;
mod mellinger;
mod motors;
mod output_safety;
mod scenario_cli;
mod scenario_names;
mod se3_flight;
mod se3_matrix;
mod se3_scenarios;
mod sensors;
mod sweep;
mod sweep_world;
mod tasks;
mod torque_free;
mod trajectory;
mod world;
mod world_contacts;
mod world_scenarios;
