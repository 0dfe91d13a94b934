//! Reading scenarios, and what the user should hear about one before it runs.

use crate::error::Result;
use std::path::Path;
use towline_io::Scenario;

/// Reads the scenario at `path` (or the bundled default) with `--set` overrides; every check
/// that needs no flow field runs here, before any work (docs/scenario.md).
pub fn load_scenario(path: Option<&Path>, set: &[String]) -> Result<Scenario> {
    Ok(match path {
        Some(p) => Scenario::from_file(&p.to_string_lossy(), set),
        None => Scenario::default_with(set),
    }?)
}

/// Notes about a scenario as read (a paper preset lifted onto the sail).
pub fn scenario_notes(s: &Scenario) -> Vec<String> {
    let mut notes = Vec::new();
    if s.vehicle.tow_point_lift > 0.0 {
        notes.push(format!(
            "{} lies {:.1} mm inside the {} surface; placed on its top at z = {:.4} m",
            s.vehicle.tow_point_label,
            1e3 * s.vehicle.tow_point_lift,
            s.vehicle.model.name(),
            s.vehicle.tow_point.z
        ));
    }
    notes
}
