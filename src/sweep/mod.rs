//! Monte Carlo and parameter sweeps: a sweep file's runs drawn from (seed, run index), run on
//! all cores, with per-run metrics, failure statistics, and shards that merge bit for bit.

mod exec;
mod file;
#[cfg(feature = "cli")]
mod outputs;
mod params;
#[cfg(feature = "cli")]
mod plot;
mod stats;
#[cfg(feature = "cli")]
mod table;

pub use exec::{
    base_scenario, failure_kind, run_all, run_chunked, run_one, run_one_keeping, Execution,
    Progress, RunMetrics, RunRecord, RunSamples, RunSeries, BAND_POINTS, CHUNK_RUNS, FLIP_DEG,
    LOST_M, METRIC_NAMES,
};
pub use file::{
    fingerprint, Distribution, Sweep, SweepError, SweepFile, Values, VarySpec, MAX_RUNS,
};
#[cfg(feature = "cli")]
pub use outputs::{
    identity, merge, replay_page, stage_whole, Destination, Merged, OutputError, Shard, REPLAY_RUNS,
};
pub use params::Parameter;
#[cfg(feature = "cli")]
pub use plot::{bands_png, bands_svg, histograms_png, histograms_svg, BANDS_SIZE, HISTOGRAM_SIZE};
pub use stats::{percentile, spearman, summary_markdown, wilson_95};
#[cfg(feature = "cli")]
pub use table::{
    read_series_parquet, read_table_parquet, series_parquet, table_csv, table_parquet, TableError,
    TableIdentity, TrajectoryWriter,
};
