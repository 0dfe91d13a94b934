//! `towline.run`: one run in memory, and its outcome (summary, tables, the files on request).

use crate::errors::to_py;
use crate::source::load;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use towline_app::{prepare_results, run as run_case, Case, Outcome, Scenario, Silent};
use towline_io::output;

/// A run's outcome, held in Rust: the Python class `towline.RunResult` reads it.
#[pyclass(frozen, module = "towline._towline")]
pub struct RunOutcome {
    outcome: Outcome,
    scenario: Scenario,
}

/// A CSV table of numbers as (its columns, its rows × columns as little-endian float64
/// bytes, the number of rows). towline's own CSV writers give the text, so the columns are
/// exactly the files'.
pub fn numeric_table<'py>(py: Python<'py>, csv: &str) -> (Vec<String>, Bound<'py, PyBytes>, usize) {
    let mut lines = csv.lines();
    let columns: Vec<String> = lines.next().unwrap_or_default().split(',').map(str::to_string).collect();
    let mut bytes = Vec::new();
    let mut rows = 0;
    for line in lines.filter(|l| !l.is_empty()) {
        for cell in line.split(',') {
            // towline writes every number with Rust's shortest round-trip form, so parsing
            // gives back the exact float; a non-number (none today) reads as NaN.
            bytes.extend_from_slice(&cell.parse::<f64>().unwrap_or(f64::NAN).to_le_bytes());
        }
        rows += 1;
    }
    (columns, PyBytes::new(py, &bytes), rows)
}

#[pymethods]
impl RunOutcome {
    /// summary.json's text.
    fn summary_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.outcome.summary).map_err(|e| crate::errors::RunError::new_err(e.to_string()))
    }

    /// final_shape.csv as (columns, float64 bytes, rows).
    fn final_shape<'py>(&self, py: Python<'py>) -> (Vec<String>, Bound<'py, PyBytes>, usize) {
        let text = self.outcome.frames.last().map_or_else(String::new, |f| output::write_final_shape(f, self.outcome.segment_length));
        numeric_table(py, &text)
    }

    /// timeseries.csv as (columns, float64 bytes, rows).
    fn timeseries<'py>(&self, py: Python<'py>) -> (Vec<String>, Bound<'py, PyBytes>, usize) {
        numeric_table(py, &output::write_timeseries(&self.outcome.rows))
    }

    /// Why the run stopped early (with what to try), or None.
    fn error(&self) -> Option<String> {
        self.outcome.failure()
    }

    /// Notes for the user (the command line prints them as `towline: note: …`).
    fn notes(&self) -> Vec<String> {
        self.outcome.notes.clone()
    }

    /// The scenario as run, every default and override applied (scenario.resolved.toml).
    fn resolved(&self) -> String {
        self.scenario.resolved.to_string()
    }

    /// Writes the result files of `towline run` into `out` (default `out/<name>`) under the
    /// results policy; returns the folder.
    #[pyo3(signature = (out=None, force=false))]
    fn write(&self, py: Python<'_>, out: Option<std::path::PathBuf>, force: bool) -> PyResult<String> {
        py.detach(|| {
            let results = prepare_results(&self.scenario, out.as_deref(), force)?;
            self.outcome.commit(&self.scenario, results)
        })
        .map(|c| c.dir.display().to_string())
        .map_err(to_py)
    }
}

/// Runs a scenario (see `towline.run`); the GIL is released while it runs.
#[pyfunction]
#[pyo3(signature = (path=None, text=None, origin="<scenario built in Python>", set=Vec::new()))]
pub fn run(py: Python<'_>, path: Option<String>, text: Option<String>, origin: &str, set: Vec<String>) -> PyResult<RunOutcome> {
    let origin = origin.to_string();
    py.detach(move || {
        let scenario = load(path.as_deref(), text.as_deref(), &origin, &set)?;
        let cache = crate::cache::shared();
        let case = Case::build(&scenario, &cache).map_err(to_py)?;
        let mut outcome = run_case(&case, &mut Silent);
        let mut notes = towline_app::scenario_notes(&scenario);
        notes.extend(case.notes().iter().cloned());
        notes.append(&mut outcome.notes);
        outcome.notes = notes;
        Ok(RunOutcome { outcome, scenario })
    })
}
