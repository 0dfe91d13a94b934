//! # towline-io
//!
//! File formats and the scenario of towline: the TOML scenario (docs/scenario.md) with validation that
//! names the file, key, value and rule of every error, `--set KEY=VALUE` overrides, and the
//! result files of `towline run` (docs/outputs.md: JSON summary, CSV tables, VTK polylines), written
//! atomically.

pub mod error;
pub mod output;
pub mod scenario;

pub use error::{OutputError, ScenarioError};
pub use scenario::Scenario;
