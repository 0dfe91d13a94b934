//! What every command shares on the way in and out: reading the scenario, turning output
//! errors into exit codes, and telling the user what was cleaned up.

use crate::Failure;
use std::path::Path;
use towline_io::{OutputError, Scenario};

/// Reads the scenario at `path` (or the bundled default) with `--set` overrides; every check
/// that needs no flow field runs here, before any work (docs/scenario.md).
pub fn load_scenario(path: Option<&Path>, set: &[String]) -> Result<Scenario, Failure> {
    let s = match path {
        Some(p) => Scenario::from_file(&p.to_string_lossy(), set),
        None => Scenario::default_with(set),
    }
    .map_err(|e| Failure::BadInput(e.to_string()))?;
    if s.vehicle.tow_point_lift > 0.0 {
        eprintln!(
            "towline: note: {} lies {:.1} mm inside the {} surface; placed on its top at z = {:.4} m",
            s.vehicle.tow_point_label,
            1e3 * s.vehicle.tow_point_lift,
            s.vehicle.model.name(),
            s.vehicle.tow_point.z
        );
    }
    Ok(s)
}

/// An output error as a failure: refusals and unusable paths are bad input (exit 2, nothing
/// written); a failure while writing is exit 1.
pub fn output_failure(e: OutputError) -> Failure {
    if e.is_bad_input() {
        Failure::BadInput(e.to_string())
    } else {
        Failure::RunFailed(e.to_string())
    }
}

/// Prints the clean-up notes of a results folder or output file.
pub fn say_notes(notes: &[String]) {
    for n in notes {
        eprintln!("towline: note: {n}");
    }
}
