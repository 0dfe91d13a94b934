//! `towline.study`, and a study's runs one at a time for a task scheduler
//! (`towline.plan_study`, `towline.run_planned`; docs/python.md "On a Dask cluster").

use crate::errors::{input, to_py, RunError};
use pyo3::prelude::*;
use serde_json::{json, Value};
use std::path::PathBuf;
use towline_app::study::{StudyRow, StudyRun};
use towline_app::study_request::{parse_vary, StudyRequest};
use towline_app::{load_scenario, run as run_case, Case, Silent};

fn to_json(v: &impl serde::Serialize) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| RunError::new_err(e.to_string()))
}

/// Every run of a study as JSON: a list of objects with `id`, `tow_point`, `condition`,
/// `cable`, `varied`, `set` (the overrides that make it from the base scenario) and
/// `scenario` (the base scenario file, or null for the bundled default).
#[pyfunction]
#[pyo3(signature = (study=None, set=Vec::new(), vary=Vec::new()))]
pub fn plan_study(py: Python<'_>, study: Option<PathBuf>, set: Vec<String>, vary: Vec<String>) -> PyResult<String> {
    let runs = py.detach(|| {
        let request = StudyRequest { study, set, vary, ..Default::default() };
        request.prepare().map(|p| (p.spec.scenario.clone(), p.runs)).map_err(to_py)
    })?;
    let (base, runs) = runs;
    let base = base.map(|p| p.display().to_string());
    let list: Vec<Value> = runs
        .iter()
        .map(|r| {
            json!({
                "id": r.id, "tow_point": r.tow_point, "condition": r.condition, "cable": r.cable,
                "varied": r.varied, "set": r.set, "scenario": base,
            })
        })
        .collect();
    to_json(&list)
}

/// Runs one planned run (an object of `plan_study`, as JSON) and returns its study row as
/// JSON: the row `towline study` would write for it in study.csv.
#[pyfunction]
pub fn run_planned(py: Python<'_>, planned: &str) -> PyResult<String> {
    let v: Value = serde_json::from_str(planned).map_err(|e| input(format!("planned run: not the JSON of plan_study: {e}")))?;
    let text = |k: &str| -> PyResult<String> {
        v.get(k).and_then(Value::as_str).map(str::to_string).ok_or_else(|| input(format!("planned run: `{k}` must be a string")))
    };
    let list = |k: &str| -> PyResult<Vec<String>> {
        v.get(k)
            .and_then(Value::as_array)
            .and_then(|a| a.iter().map(|x| x.as_str().map(str::to_string)).collect::<Option<Vec<_>>>())
            .ok_or_else(|| input(format!("planned run: `{k}` must be a list of strings")))
    };
    let (id, tow_point, condition, cable) = (text("id")?, text("tow_point")?, text("condition")?, text("cable")?);
    let (varied, set) = (list("varied")?, list("set")?);
    let base = v.get("scenario").and_then(Value::as_str).map(PathBuf::from);
    let row = py.detach(move || {
        let scenario = load_scenario(base.as_deref(), &set).map_err(to_py)?;
        let r = StudyRun { id, tow_point, condition, cable, varied, set, scenario };
        let row = match Case::build(&r.scenario, &crate::cache::shared()) {
            Ok(case) => StudyRow::of(&r, &run_case(&case, &mut Silent)),
            Err(e) => return Err(to_py(e)),
        };
        Ok::<_, PyErr>(row)
    })?;
    to_json(&row)
}

/// Runs a study (see `towline.study`); returns (the rows as JSON, the results folder or
/// None, where the time went as JSON).
#[pyfunction]
#[pyo3(signature = (study=None, set=Vec::new(), vary=Vec::new(), shard=None, collect=Vec::new(), out=None, force=false, jobs=0))]
#[allow(clippy::too_many_arguments)]
pub fn study(
    py: Python<'_>,
    study: Option<PathBuf>,
    set: Vec<String>,
    vary: Vec<String>,
    shard: Option<String>,
    collect: Vec<PathBuf>,
    out: Option<PathBuf>,
    force: bool,
    jobs: usize,
) -> PyResult<(String, Option<String>, String)> {
    for v in &vary {
        parse_vary(v).map_err(to_py)?;
    }
    let request = StudyRequest { study, set, vary, shard, collect, out, force, jobs };
    let report = py.detach(|| {
        let prepared = request.prepare()?;
        prepared.execute(&crate::cache::shared(), &|_, _| {})
    });
    let report = report.map_err(to_py)?;
    let rows: Vec<&StudyRow> = report.runs.iter().map(|d| &d.row).collect();
    let times = json!({
        "planning_s": report.planning_s, "fields_s": report.fields_s, "runs_s": report.runs_s,
        "writing_s": report.writing_s, "threads": report.threads, "taken_over": report.taken_over(),
    });
    Ok((to_json(&rows)?, report.committed.map(|c| c.dir.display().to_string()), times.to_string()))
}
