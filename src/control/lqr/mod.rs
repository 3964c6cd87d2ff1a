//! Discrete LQR designed on the project's own linear model, with the motor lag, integral
//! action and the computation delay where asked, and the analysis of the loop that will fly.

mod analysis;
mod controller;
mod design;
mod report;
mod riccati;
mod robustness;

pub use analysis::{analyse, LoopAnalysis, MIN_GAIN_MARGIN_DB, MIN_PHASE_MARGIN_DEG};
pub use controller::LqrController;
pub use design::{
    integral_axis, DesignModel, LqrDesign, LqrError, LqrOptions, LqrWeights, SpeedSource,
    StateLayout, BODY_STATE_NAMES, DEFAULT_INTEGRAL_WEIGHT, INPUT_NAMES, INTEGRAL_AXES,
};
pub use report::{DesignReport, LoopReport, MarginReport};
pub use riccati::{dare_residual, eigenvalues, lqr_gain, solve_dare, zero_order_hold};
pub use robustness::{Correlated, Perturbations, Robustness};
