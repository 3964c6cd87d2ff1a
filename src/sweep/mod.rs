//! Monte Carlo and parameter sweeps: a sweep file's runs drawn from (seed, run index), run on
//! all cores, with per-run metrics, failure statistics, and shards that merge bit for bit.

mod bands;
#[cfg(feature = "cli")]
mod collect;
mod exec;
mod exec_world;
mod failure;
mod file;
#[cfg(feature = "cli")]
mod output_error;
#[cfg(feature = "cli")]
mod outputs;
mod params;
#[cfg(feature = "cli")]
mod plot;
mod record;
#[cfg(feature = "cli")]
mod series_table;
#[cfg(feature = "cli")]
mod spill;
mod stats;
#[cfg(feature = "cli")]
mod table;
mod verify;

pub use bands::{RunSamples, RunSeries};
#[cfg(feature = "cli")]
pub use collect::{Collector, Counts, RunSource, REPLAY_RUNS};
pub use exec::{base_scenario, run_all, run_chunked, Execution, Progress, CHUNK_RUNS};
pub use failure::{Failure, FailureKind, FLIP_DEG, LOST_M};
pub use file::{Distribution, Sweep, SweepError, Values, Varied, MAX_RUNS};
#[cfg(feature = "cli")]
pub use output_error::OutputError;
#[cfg(feature = "cli")]
pub use outputs::{identity, merge, replay_page, Destination, Merged, Shard};
pub use params::{Parameter, ParameterError};
pub use record::{RunMetrics, RunRecord, METRIC_NAMES};
#[cfg(feature = "cli")]
pub use series_table::TrajectoryWriter;
pub use stats::{spearman, wilson_95};
#[cfg(feature = "cli")]
pub use table::{read_table_parquet, RunTableError, TableIdentity};
pub use verify::{verify_lqr, Verification, VerifyError};
