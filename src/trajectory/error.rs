//! Why a trajectory cannot be made.

/// A trajectory that cannot be made: the field at fault and what is wrong with it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TrajectoryError {
    /// A field has a value the trajectory cannot use.
    #[error("{field}: {problem}")]
    Invalid {
        /// The field, as the scenario file's `[trajectory]` table names it.
        field: String,
        /// What is wrong with it.
        problem: String,
    },
}
