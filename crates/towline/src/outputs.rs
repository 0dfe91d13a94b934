//! What every command shares on the way in and out: reading the scenario, turning errors into
//! exit codes, and telling the user what happened along the way.

use crate::Failure;
use std::path::Path;
use towline_app::{AppError, FlowCache, Scenario};
use towline_io::OutputError;

/// An application error as a failure: bad input is exit 2 (nothing written), the rest exit 1.
pub fn failure(e: AppError) -> Failure {
    if e.is_bad_input() {
        Failure::BadInput(e.to_string())
    } else {
        Failure::RunFailed(e.to_string())
    }
}

/// An output error as a failure.
pub fn output_failure(e: OutputError) -> Failure {
    failure(AppError::Output(e))
}

/// Reads the scenario (or the bundled default) with `--set` overrides and prints its notes.
pub fn load_scenario(path: Option<&Path>, set: &[String]) -> Result<Scenario, Failure> {
    let s = towline_app::load_scenario(path, set).map_err(failure)?;
    say_notes(&towline_app::scenario_notes(&s));
    Ok(s)
}

/// Prints notes for the user on stderr.
pub fn say_notes(notes: &[String]) {
    for n in notes {
        if n.starts_with("warning:") {
            eprintln!("towline: {n}");
        } else {
            eprintln!("towline: note: {n}");
        }
    }
}

/// A flow cache that says on stderr when it builds or reads a field.
pub fn flow_cache() -> FlowCache {
    FlowCache::with_notify(|m| eprintln!("towline: {m}"))
}
