//! The application's errors: what went wrong, sorted by who can fix it.

use thiserror::Error;
use towline_io::{OutputError, ScenarioError};

/// Why a command could not do its work.
#[derive(Debug, Error)]
pub enum AppError {
    /// A scenario key breaks a rule (the message names the file or `--set`, key, value, rule).
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// Other bad input: an imported file that cannot be used, a points file, an option. The
    /// message names the file or option and the place.
    #[error("{0}")]
    Input(String),
    /// A results folder or output file refused by the results policy, or not writable.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// The work itself failed (a flow model that could not be built, a solver that gave up).
    #[error("{0}")]
    Failed(String),
}

impl AppError {
    /// Whether this is the user's input (exit 2, nothing written) rather than a failure (exit 1).
    pub fn is_bad_input(&self) -> bool {
        match self {
            AppError::Scenario(_) | AppError::Input(_) => true,
            AppError::Output(e) => e.is_bad_input(),
            AppError::Failed(_) => false,
        }
    }
}

/// Result alias.
pub type Result<T> = std::result::Result<T, AppError>;
