//! Scenario outputs: a tidy CSV written as the run goes, figures (SVG and PNG, with the `cli`
//! feature), and a cross-model summary; one run's files replace the previous set together;
//! a flight log's prediction and fit reports (`flightlog`).
//!
//! Nothing here knows about scenario files: it takes samples, trajectories and plain run
//! information, so a library user can write the same outputs from their own runs.

mod csv;
mod flightlog;
mod metrics;
mod output;
#[cfg(feature = "cli")]
mod plot;
#[cfg(feature = "cli")]
mod replay;
mod summary;
mod world;
#[cfg(feature = "cli")]
mod world_plot;

pub use self::csv::{
    CsvColumns, CsvParts, CSV_CONTACT_HEADER, CSV_HEADER, CSV_MEASURED_HEADER,
    CSV_ROTOR_SPEED_HEADER, CSV_WIND_HEADER,
};
pub use crate::text::format_number;
pub use flightlog::{
    held_out_csv, idsia_markdown, idsia_protocol_text, FitInfo, PredictInfo, IDSIA_PUBLISHED_SOURCE,
};
#[cfg(feature = "cli")]
pub use flightlog::{predict_png, predict_svg, PredictFigure, PREDICT_FIGURE_SIZE};
pub use metrics::{Metrics, MetricsBuilder, Step};
#[cfg(feature = "cli")]
pub(crate) use output::output_file_builder;
pub use output::{OutputSet, ReportError};
#[cfg(feature = "cli")]
pub(crate) use plot::{padded_range, register_font, svg_to_png, FONT, SVG_FONTS};
#[cfg(feature = "cli")]
pub use plot::{png, svg, Figure, FigureError, ReferencePoint, FIGURE_SIZE};
#[cfg(feature = "cli")]
pub use replay::{
    predict_replay_html, replay_colour, ReplayFrames, ReplayInfo, WorldReplay, MEASURED_COLOUR,
    REPLAY_FPS,
};
pub use summary::{
    contact_table, metrics_table, rotor_table, settling_time_s, summary_markdown, summary_table,
    Comparison, ModelSummary, RunInfo, Settling,
};
pub use world::{
    contacts_csv, world_summary_markdown, world_table, WorldRow, WorldRunInfo, WorldVehicleInfo,
    CONTACTS_HEADER,
};
#[cfg(feature = "cli")]
pub use world_plot::{world_png, world_svg, WorldFigure, WORLD_FIGURE_SIZE};
