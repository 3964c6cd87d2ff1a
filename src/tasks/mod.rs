//! Tasks for learning controllers: the environments' own logic (actions, observation, reward,
//! termination), in Rust so that any caller can run and test them; the Python package wraps
//! them as Gymnasium environments.

mod hover;
mod hover_batch;
mod multi_hover;
mod physics;

pub use hover::{
    HoverAction, HoverConfig, HoverError, HoverStep, HoverTask, HOVER_AVIARY_AIRFRAME,
    MAX_PHYSICS_HZ,
};
pub use hover_batch::{HoverBatchTask, ENVS_PER_WORLD, MAX_BATCH_ENVS};
pub use multi_hover::{MultiHoverConfig, MultiHoverStep, MultiHoverTask};
pub use physics::{Physics, GYM_GRAVITY_MPS2};
