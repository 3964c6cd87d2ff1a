//! A flight log's report: the prediction's and the fit's summaries (Markdown) and tables (CSV), the IDSIA protocol's side-by-side table, and the prediction figure.

#[cfg(feature = "cli")]
mod figure;
mod fit;
mod idsia;
mod predict;

#[cfg(feature = "cli")]
pub use figure::{predict_png, predict_svg, PredictFigure, PREDICT_FIGURE_SIZE};
pub use fit::{held_out_csv, FitInfo};
pub use idsia::{idsia_markdown, idsia_protocol_text, IDSIA_PUBLISHED_SOURCE};
pub use predict::PredictInfo;
