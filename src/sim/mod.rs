//! Stepping a model: the [`Simulator`] (reset, step, state, time), runs under a [`Drive`], and
//! the [`SampleSink`]s that samples stream into.
//!
//! A run is a loop over the simulator ([`Runner`]); its samples go to a sink as they are
//! made, so a run's memory does not grow with its length unless the sink keeps them
//! ([`Trajectory`] does; the CSV writer and the [`Decimated`] figure copy do not).

mod run;
mod sink;
mod stepper;
mod types;

pub use run::{run, run_into, run_with, Drive, Pilot, Plant, Runner, StopCondition};
pub use sink::{Decimated, SampleSink};
pub use stepper::Simulator;
pub use types::{RunError, RunOptions, RunSummary, Sample, StopReason, Trajectory, MAX_STEPS};

pub(crate) use types::{time_of, whole_steps};
