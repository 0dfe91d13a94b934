//! The flow cache: every flow field a sweep or study needs is built or read once and shared.
//!
//! Keyed by flow source and vehicle state: the built-in SUBOFF model by its options and the
//! state it is built for; an imported field by its file, time, field and frame, and the state
//! its onset belongs to. Two threads asking for the same field at once wait for one build.

use crate::error::{AppError, Result};
use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};
use towline_flow::suboff_model::{SuboffFlow, SuboffFlowError, SuboffFlowOptions};
use towline_import::{ImportOptions, ImportSource, ImportedField};

/// A failure remembered by the cache (so every caller gets the same answer).
#[derive(Debug, Clone)]
struct Remembered {
    bad_input: bool,
    message: String,
}

impl From<Remembered> for AppError {
    fn from(r: Remembered) -> Self {
        if r.bad_input {
            AppError::Input(r.message)
        } else {
            AppError::Failed(r.message)
        }
    }
}

type Slot<T> = Arc<OnceLock<std::result::Result<Arc<T>, Remembered>>>;

/// Told when the cache starts building or reading a field.
type Notify = Box<dyn Fn(&str) + Send + Sync>;

/// Shared flow fields, built on first use.
#[derive(Default)]
pub struct FlowCache {
    suboff: Mutex<HashMap<String, Slot<SuboffFlow>>>,
    imported: Mutex<HashMap<String, Slot<ImportedField>>>,
    builds: AtomicUsize,
    loads: AtomicUsize,
    notify: Option<Notify>,
}

impl std::fmt::Debug for FlowCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FlowCache").field("builds", &self.builds()).field("loads", &self.loads()).finish()
    }
}

fn slot<T>(map: &Mutex<HashMap<String, Slot<T>>>, key: &str) -> Slot<T> {
    let mut m = map.lock().unwrap_or_else(|p| p.into_inner());
    m.entry(key.to_string()).or_default().clone()
}

impl FlowCache {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// An empty cache that tells `notify` whenever it starts building or reading a field (the
    /// command line prints it: the built-in model takes seconds, a large case longer).
    pub fn with_notify(notify: impl Fn(&str) + Send + Sync + 'static) -> Self {
        Self { notify: Some(Box::new(notify)), ..Self::default() }
    }

    /// How many built-in SUBOFF fields were built.
    pub fn builds(&self) -> usize {
        self.builds.load(Ordering::Relaxed)
    }

    /// How many imported fields were read from disk.
    pub fn loads(&self) -> usize {
        self.loads.load(Ordering::Relaxed)
    }

    fn say(&self, m: &str) {
        if let Some(n) = &self.notify {
            n(m);
        }
    }

    /// The built-in SUBOFF model for body velocity `velocity` and rates `rates` (body frame,
    /// relative to the water) with `options`; `what` names the state in the notice.
    pub fn suboff(
        &self,
        velocity: towline_core::Vec3,
        rates: towline_core::Vec3,
        options: &SuboffFlowOptions,
        what: &str,
    ) -> Result<Arc<SuboffFlow>> {
        let key = format!("{:?}|{:?}|{options:?}", velocity.as_slice(), rates.as_slice());
        let s = slot(&self.suboff, &key);
        let r = s.get_or_init(|| {
            self.say(&format!(
                "computing the SUBOFF flow field for {what} (potential flow, boundary layer, wakes, propeller; a few seconds)"
            ));
            self.builds.fetch_add(1, Ordering::Relaxed);
            SuboffFlow::new(velocity, rates, options).map(Arc::new).map_err(|e| match e {
                SuboffFlowError::State(m) => Remembered { bad_input: true, message: m },
                other => Remembered { bad_input: false, message: format!("the SUBOFF flow model failed: {other}") },
            })
        });
        r.clone().map_err(AppError::from)
    }

    /// An imported field of `source` read with `options`, its onset `fallback` (the state it is
    /// taken to hold); `state_key` names that state. Errors are bad input naming `key`.
    pub fn imported(
        &self,
        source: &ImportSource,
        options: &ImportOptions,
        fallback: towline_core::onset::Onset,
        blame: &dyn Fn(&dyn std::fmt::Display) -> AppError,
    ) -> Result<Arc<ImportedField>> {
        let key = format!("{source:?}|{options:?}|{:?}|{:?}", fallback.velocity.as_slice(), fallback.angular_velocity.as_slice());
        let s = slot(&self.imported, &key);
        let r = s.get_or_init(|| {
            self.say(&format!("reading the flow field {}", describe_source(source)));
            self.loads.fetch_add(1, Ordering::Relaxed);
            ImportedField::load(source, options, Arc::new(fallback))
                .map(Arc::new)
                .map_err(|e| Remembered { bad_input: true, message: e.to_string() })
        });
        r.clone().map_err(|e| blame(&e.message))
    }
}

fn describe_source(s: &ImportSource) -> String {
    match s {
        ImportSource::OpenFoam { case, time } => format!("{} (time {time})", case.display()),
        ImportSource::Vtk { path } | ImportSource::Csv { path } => path.display().to_string(),
    }
}
