//! The scenario: one TOML file describing a run (docs/scenario.md). Every key has a documented default
//! and unit (docs/scenario.md); unknown keys are errors.

mod limits;
mod model;
mod overrides;
mod reader;

pub use limits::{WorkEstimate, MAX_FRAMES, MAX_NODE_FRAMES, MAX_STEPS};
pub use model::*;
pub use overrides::apply_override;

/// The longest scenario `name`, in characters (it names the output folder `out/<name>`).
pub const MAX_NAME_CHARS: usize = 100;

/// One `--set KEY=VALUE` as given.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Override {
    /// The dotted key.
    pub key: String,
    /// The whole argument, `KEY=VALUE`.
    pub argument: String,
}

use crate::error::ScenarioError;

/// The bundled default scenario (`towline run` without a file).
pub const DEFAULT_SCENARIO: &str = include_str!("../../../../scenarios/default.toml");

impl Scenario {
    /// Reads and validates the scenario at `path`, applying `overrides` (`KEY=VALUE`).
    pub fn from_file(path: &str, overrides: &[String]) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Read { file: path.to_string(), reason: e.to_string() })?;
        Self::from_str_with(&text, path, overrides)
    }

    /// The bundled default scenario with `overrides`.
    pub fn default_with(overrides: &[String]) -> Result<Self, ScenarioError> {
        Self::from_str_with(DEFAULT_SCENARIO, "<bundled default scenario>", overrides)
    }

    /// Parses and validates scenario text; `file` names it in errors.
    pub fn from_str_with(text: &str, file: &str, overrides: &[String]) -> Result<Self, ScenarioError> {
        let mut table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| ScenarioError::Syntax { file: file.to_string(), message: e.to_string().trim().to_string() })?;
        let mut overridden = Vec::new();
        for o in overrides {
            let key = apply_override(&mut table, o)?;
            overridden.push(Override { key, argument: o.trim().to_string() });
        }
        let scenario = reader::read(&table, file, &overridden)?;
        scenario.check_work()?;
        Ok(scenario)
    }

    /// Who gave `key` (or the table holding it): `--set KEY=VALUE` when an override did, else
    /// the scenario file. Errors found after reading blame it, as the reader's own do.
    pub fn origin(&self, key: &str) -> String {
        reader::origin(&self.source, &self.overrides, key)
    }

    /// The error for `key` = `value` breaking `rule`, blamed on its [origin](Scenario::origin).
    pub fn invalid(&self, key: &str, value: impl ToString, rule: impl ToString) -> ScenarioError {
        ScenarioError::Invalid { file: self.origin(key), key: key.to_string(), value: value.to_string(), rule: rule.to_string() }
    }
}
