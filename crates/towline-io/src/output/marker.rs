//! The marker that makes a folder recognisably towline's results: `.towline-result.json`,
//! written last into every results folder (docs/outputs.md).
//!
//! It lists the folder's entries that towline wrote, so a later run into the same folder knows
//! which files it may replace and which belong to someone else, and says whether the results
//! are complete (the run succeeded), partial (the run failed part-way) or being committed (a
//! process was killed while moving its files in: every entry listed is towline's, but the set
//! may be mixed).

use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::path::Path;

/// The marker's file name inside a results folder.
pub const MARKER: &str = ".towline-result.json";

/// What a results folder holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ResultState {
    /// The command finished: the results are whole.
    Complete,
    /// The command failed part-way; the files hold what was computed.
    Partial,
    /// A commit was under way (transient; seen only after a kill).
    Committing,
}

/// The marker's contents.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Marker {
    /// `towline <version>`.
    pub written_by: String,
    /// The command that wrote the folder (`run`, `sweep`, …).
    pub command: String,
    /// Whether the results are whole.
    pub state: ResultState,
    /// The folder's top-level entries that towline wrote (files and folders), the marker aside.
    pub entries: BTreeSet<String>,
}

impl Marker {
    /// A marker for `entries` written by `command`.
    pub fn new(command: &str, state: ResultState, entries: BTreeSet<String>) -> Self {
        Self { written_by: format!("towline {}", env!("CARGO_PKG_VERSION")), command: command.to_string(), state, entries }
    }

    /// The marker of folder `dir`, if it has a readable one.
    pub fn read(dir: &Path) -> Option<Self> {
        let text = std::fs::read_to_string(dir.join(MARKER)).ok()?;
        serde_json::from_str(&text).ok()
    }

    /// The marker as JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default() + "\n"
    }
}

/// The names of `dir`'s entries, without the marker and without towline temporaries.
pub fn listing(dir: &Path) -> std::io::Result<BTreeSet<String>> {
    let mut names = BTreeSet::new();
    for e in std::fs::read_dir(dir)? {
        let name = e?.file_name().to_string_lossy().into_owned();
        if name != MARKER && super::temporary::TempName::parse(&name).is_none() {
            names.insert(name);
        }
    }
    Ok(names)
}
