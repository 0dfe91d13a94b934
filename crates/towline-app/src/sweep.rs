//! A sweep: one scenario run from many tow points, every run sharing the flow cache (one field
//! per vehicle state), with a table of the runs and their final shapes over the hull.

use crate::case::Case;
use crate::error::Result;
use crate::flow_cache::FlowCache;
use crate::outcome::Outcome;
use crate::run::{run, Silent};
use crate::scenario::load_scenario;
use std::fmt::Write;
use std::path::Path;
use towline_io::output::{sweep_shapes_svg, Committed, ResultState, ResultsDir};
use towline_io::Scenario;

/// The twelve tow points of the paper's Table 2.
pub fn paper_points() -> Vec<String> {
    (1..=12).map(|k| format!("paper-{k}")).collect()
}

/// A folder name for tow point `label`, the `k`-th (`[x, y, z]` lists become `point-<k+1>`).
pub fn folder_name(label: &str, k: usize) -> String {
    if label.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_') {
        label.to_string()
    } else {
        format!("point-{}", k + 1)
    }
}

/// One tow point's run.
pub struct SweepRun {
    /// The tow point as given.
    pub label: String,
    /// Its folder in the sweep's results.
    pub folder: String,
    /// Its scenario.
    pub scenario: Scenario,
    /// What it produced.
    pub outcome: Outcome,
}

/// The scenarios of a sweep: the scenario at `path` (or the bundled default) with overrides
/// `set`, once per tow point. All are read, and checked, before anything runs.
pub fn sweep_scenarios(path: Option<&Path>, set: &[String], points: &[String]) -> Result<Vec<(String, Scenario)>> {
    points
        .iter()
        .map(|p| {
            let mut all = set.to_vec();
            all.push(format!("vehicle.tow_point={p}"));
            load_scenario(path, &all).map(|s| (p.clone(), s))
        })
        .collect()
}

/// The top-level entries a sweep of these tow points writes.
pub fn sweep_entries(points: &[String]) -> Vec<String> {
    let mut e = vec!["sweep.csv".to_string(), "sweep.svg".to_string()];
    e.extend(points.iter().enumerate().map(|(k, p)| folder_name(p, k)));
    e
}

/// Runs every scenario, in order, calling `each` after each run.
pub fn run_sweep(scenarios: Vec<(String, Scenario)>, cache: &FlowCache, each: &mut dyn FnMut(&SweepRun)) -> Result<Vec<SweepRun>> {
    let mut runs = Vec::with_capacity(scenarios.len());
    for (k, (label, scenario)) in scenarios.into_iter().enumerate() {
        let case = Case::build(&scenario, cache)?;
        let outcome = run(&case, &mut Silent);
        let r = SweepRun { folder: folder_name(&label, k), label, scenario, outcome };
        each(&r);
        runs.push(r);
    }
    Ok(runs)
}

/// `sweep.csv`: one row per tow point.
pub fn table(runs: &[SweepRun]) -> String {
    let mut t = String::from(
        "tow_point,xb,yb,zb,cable_angle_deg,lateral_deviation_deg,min_clearance,attached_length,tow_tension,steady,partial,wall_time_s\n",
    );
    for r in runs {
        let m = &r.outcome.summary;
        let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.6}"));
        let name = if r.label.contains(',') { format!("\"{}\"", r.label) } else { r.label.clone() };
        let _ = writeln!(
            t,
            "{name},{:.4},{:.4},{:.4},{:.4},{:.4},{},{},{:.4},{},{},{:.3}",
            m.tow_point_body[0],
            m.tow_point_body[1],
            m.tow_point_body[2],
            m.cable_angle_deg,
            m.lateral_deviation_deg,
            opt(m.min_clearance),
            opt(m.attached_length),
            m.tow_tension,
            m.steady,
            m.partial,
            m.wall_time_s
        );
    }
    t
}

/// Writes the sweep's results into `results` and puts them in place: each run's files in its
/// folder, `sweep.csv`, `sweep.svg`. A sweep with a failed run is partial. Returns where they
/// went, and a note if the plot could not be drawn.
pub fn commit(runs: &[SweepRun], results: ResultsDir) -> Result<(Committed, Option<String>)> {
    for r in runs {
        r.outcome.write_into(&results.path(&r.folder), &r.scenario)?;
    }
    results.write("sweep.csv", table(runs).as_bytes())?;
    let mut note = None;
    if let Some(first) = runs.first() {
        let shapes: Vec<(String, Vec<[f64; 3]>)> =
            runs.iter().map(|r| (r.label.clone(), r.outcome.shape_body.iter().map(|p| [p.x, p.y, p.z]).collect())).collect();
        let title = format!("{}: final cable shapes from {} tow points", first.scenario.name, runs.len());
        match sweep_shapes_svg(&shapes, &title, first.scenario.vehicle.model.outlines().as_ref()) {
            Ok(svg) => results.write("sweep.svg", svg.as_bytes())?,
            Err(e) => note = Some(format!("no sweep plot: {e}")),
        }
    }
    let state = if runs.iter().any(|r| r.outcome.error.is_some()) { ResultState::Partial } else { ResultState::Complete };
    Ok((results.commit(state)?, note))
}
