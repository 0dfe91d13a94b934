//! How many threads towline's parallel work uses (docs/architecture.md "Threads"): by default one
//! per core; `RAYON_NUM_THREADS=N` or [`use_threads`] (the command line's `--threads N`) set it
//! for the whole process. A study's `-j N` sets it for the study's runs and the fields they build.

use crate::error::{AppError, Result};

/// Makes the process's parallel work (field builds, `flow export`, sweeps, studies without `-j`)
/// use `n` threads; 0 keeps the default. Must be called before any parallel work starts.
pub fn use_threads(n: usize) -> Result<()> {
    if n == 0 {
        return Ok(());
    }
    rayon::ThreadPoolBuilder::new().num_threads(n).build_global().map_err(|e| AppError::Failed(format!("cannot set up {n} threads: {e}")))
}
