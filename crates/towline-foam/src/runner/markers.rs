//! Done-markers: `.towline/done.<step>` in the case directory, written when a step succeeds,
//! so that a resumed run skips finished steps and reruns the one that failed (and everything
//! after it).

use crate::error::{FoamError, Result};
use std::path::{Path, PathBuf};

/// The marker directory inside a case.
pub const DIR: &str = crate::layout::MARKERS_DIR;

/// The marker file of a step.
pub fn path(case: &Path, step: &str) -> PathBuf {
    case.join(DIR).join(format!("done.{step}"))
}

/// Whether the step finished successfully before.
pub fn is_done(case: &Path, step: &str) -> bool {
    path(case, step).is_file()
}

/// Records a finished step with its wall time, s.
pub fn mark_done(case: &Path, step: &str, seconds: f64) -> Result<()> {
    let p = path(case, step);
    towline_io::output::write_atomic(&p, format!("{{\"step\":\"{step}\",\"seconds\":{seconds:.3}}}\n").as_bytes())
        .map_err(|e| FoamError::io(&p, e))
}

/// Forgets a step.
pub fn clear(case: &Path, step: &str) -> Result<()> {
    let p = path(case, step);
    match std::fs::remove_file(&p) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(FoamError::io(p, e)),
    }
}
