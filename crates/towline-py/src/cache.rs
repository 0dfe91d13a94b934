//! The process's flow cache: every run, sample and study of one Python process shares the
//! fields it has built (a worker of a cluster builds each vehicle state's field once).

use std::sync::{Arc, Mutex, OnceLock};
use towline_app::FlowCache;

fn slot() -> &'static Mutex<Arc<FlowCache>> {
    static CACHE: OnceLock<Mutex<Arc<FlowCache>>> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(Arc::new(FlowCache::new())))
}

/// The process's flow cache.
pub fn shared() -> Arc<FlowCache> {
    slot().lock().unwrap_or_else(|p| p.into_inner()).clone()
}

/// Forgets every flow field this process has built or read (their memory is freed once no
/// run in progress holds them).
#[pyo3::pyfunction]
pub fn clear_cache() {
    *slot().lock().unwrap_or_else(|p| p.into_inner()) = Arc::new(FlowCache::new());
}
