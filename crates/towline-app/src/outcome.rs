//! A run's outcome in memory, and writing it as result files (docs/outputs.md): summary.json,
//! final_shape.csv, timeseries.csv, cable.pvd with its frames, final_shape.svg, timeseries.svg,
//! tension_range.svg.

use crate::error::{AppError, Result};
use std::path::Path;
use towline_core::{TowlineError, Vec3};
use towline_io::output::{self, Committed, Frame, ResultState, ResultsDir, Summary, TimeseriesRow};
use towline_io::Scenario;

/// The top-level entries a run writes into its results folder.
pub const RUN_ENTRIES: &[&str] = &[
    "summary.json",
    "scenario.resolved.toml",
    "final_shape.csv",
    "timeseries.csv",
    "final_shape.svg",
    "timeseries.svg",
    "tension_range.svg",
    "cable.pvd",
    "cable",
    "cable_body.pvd",
    "cable_body",
    "vehicle.vtp",
];

/// What a run produced.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The headline numbers (summary.json).
    pub summary: Summary,
    /// The cable at every output time.
    pub frames: Vec<Frame>,
    /// The time series at every output time.
    pub rows: Vec<TimeseriesRow>,
    /// Why the run stopped early, if it did (the results are then partial).
    pub error: Option<TowlineError>,
    /// What to try next, for a run that diverged.
    pub advice: Option<String>,
    /// The time step used, s.
    pub time_step: f64,
    /// Unstretched segment length, m.
    pub segment_length: f64,
    /// The final node positions in the body frame, m.
    pub shape_body: Vec<Vec3>,
    /// Notes for the user.
    pub notes: Vec<String>,
}

impl Outcome {
    /// Whether the results are complete or partial.
    pub fn state(&self) -> ResultState {
        if self.error.is_some() {
            ResultState::Partial
        } else {
            ResultState::Complete
        }
    }

    /// The error with its advice, as one message.
    pub fn failure(&self) -> Option<String> {
        self.error.as_ref().map(|e| match &self.advice {
            Some(a) => format!("{e}; {a}"),
            None => e.to_string(),
        })
    }

    /// Writes the result files into folder `dir` (a staging folder, or one tow point's folder
    /// inside a sweep's) and marks it as towline's.
    pub fn write_into(&self, dir: &Path, scenario: &Scenario) -> Result<()> {
        let io = |name: &str| {
            let path = dir.join(name);
            move |e: std::io::Error| AppError::Failed(format!("cannot write {}: {e}", path.display()))
        };
        let put = |name: &str, contents: &[u8]| -> Result<()> {
            let path = dir.join(name);
            if let Some(parent) = path.parent() {
                std::fs::create_dir_all(parent).map_err(io(name))?;
            }
            std::fs::write(&path, contents).map_err(io(name))
        };
        let l0 = self.segment_length;
        let last = self.frames.last().ok_or_else(|| AppError::Failed("internal: a run without frames".into()))?;
        put("final_shape.csv", output::write_final_shape(last, l0).as_bytes())?;
        // Every key with its value, defaults and overrides applied: `towline run` on it again
        // reproduces this run.
        let resolved = format!(
            "# The scenario of this run as towline {} read it: every key, defaults and --set overrides\n# applied, paths absolute. `towline run` on this file reproduces the run.\n{}",
            crate::version::long_version(),
            scenario.resolved
        );
        put("scenario.resolved.toml", resolved.as_bytes())?;
        put("timeseries.csv", output::write_timeseries(&self.rows).as_bytes())?;
        if scenario.simulation.vtk {
            for (name, contents) in output::write_pvd_series(&self.frames) {
                put(&name, &contents)?;
            }
            // In the body frame too, with the vehicle that stands still in it.
            if let Some(mesh) = scenario.vehicle.model.mesh(&towline_vehicle::geometry::suboff::triangulate::Resolution::around(48)) {
                for (name, contents) in output::write_pvd_series_in(&self.frames, output::SeriesFrame::Body) {
                    put(&name, &contents)?;
                }
                put("vehicle.vtp", &output::vehicle_vtp(&mesh))?;
            }
        }
        let title = format!("{} at t = {:.2} s{}", scenario.name, last.time, if self.summary.partial { " (partial)" } else { "" });
        let outlines = scenario.vehicle.model.outlines();
        let svg = output::final_shape_svg(last, l0, &title, outlines.as_ref())
            .map_err(|e| AppError::Failed(format!("cannot draw final_shape.svg: {e}")))?;
        put("final_shape.svg", svg.as_bytes())?;
        let histories = crate::run_plots::timeseries_svg(&scenario.name, &self.rows, &self.frames)
            .map_err(|e| AppError::Failed(format!("cannot draw timeseries.svg: {e}")))?;
        put("timeseries.svg", histories.as_bytes())?;
        let range = output::TensionRange::of(&self.frames, l0);
        let ranges = crate::run_plots::tension_range_svg(&scenario.name, &range)
            .map_err(|e| AppError::Failed(format!("cannot draw tension_range.svg: {e}")))?;
        put("tension_range.svg", ranges.as_bytes())?;
        let json = serde_json::to_string_pretty(&self.summary).map_err(|e| AppError::Failed(e.to_string()))?;
        put("summary.json", json.as_bytes())?;
        output::mark_folder(dir, "run", self.state()).map_err(io(output::MARKER))
    }

    /// Writes the results into `results` (prepared before the run) and puts them in place.
    pub fn commit(&self, scenario: &Scenario, results: ResultsDir) -> Result<Committed> {
        self.write_into(results.staging(), scenario)?;
        Ok(results.commit(self.state())?)
    }
}

/// The results folder of a run of `scenario` (`out`, or `out/<name>`), checked against the
/// results policy and with its staging folder made, before any work.
pub fn prepare_results(scenario: &Scenario, out: Option<&Path>, force: bool) -> Result<ResultsDir> {
    let dir = out.map_or_else(|| Path::new("out").join(&scenario.name), Path::to_path_buf);
    Ok(ResultsDir::prepare(&dir, "run", RUN_ENTRIES, force)?)
}
