//! Where a scenario comes from: the bundled default, a file, or TOML text built in Python
//! (`towline.Scenario`), with `KEY=VALUE` overrides — read with every check the command line
//! makes before any work.

use crate::errors::to_py;
use pyo3::prelude::*;
use towline_app::Scenario;

/// Reads a scenario: from `text` (named `origin` in errors) if given, else from the file
/// `path`, else the bundled default; `set` holds `KEY=VALUE` overrides.
pub fn load(path: Option<&str>, text: Option<&str>, origin: &str, set: &[String]) -> PyResult<Scenario> {
    let read = match (text, path) {
        (Some(t), _) => Scenario::from_str_with(t, origin, set).map_err(towline_app::AppError::from),
        (None, p) => towline_app::load_scenario(p.map(std::path::Path::new), set),
    };
    read.map_err(to_py)
}

/// The scenario as towline reads it: (the resolved TOML text, the resolved keys as JSON);
/// raises `InputError` for a scenario that breaks a rule.
#[pyfunction]
#[pyo3(signature = (path=None, text=None, origin="<scenario built in Python>", set=Vec::new()))]
pub fn resolve(path: Option<&str>, text: Option<&str>, origin: &str, set: Vec<String>) -> PyResult<(String, String, Vec<String>)> {
    let s = load(path, text, origin, &set)?;
    let toml_text = s.resolved.to_string();
    let json = serde_json::to_string(&s.resolved).map_err(|e| crate::errors::RunError::new_err(e.to_string()))?;
    Ok((toml_text, json, towline_app::scenario_notes(&s)))
}
