//! Shared helpers of the OpenFOAM integration tests.

use std::path::PathBuf;

/// A fresh scratch directory under the system temp dir.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("towline-foam-it-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}
