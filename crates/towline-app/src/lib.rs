//! # towline-app
//!
//! towline's application library: everything a user can do, in memory, for the thin front
//! ends (the `towline` command line, the Python package) to call. The layers
//! (docs/architecture.md):
//!
//! ```text
//! Scenario (towline-io: read, typed, checked)
//!   → Case::build(&scenario, &FlowCache)   cable, manoeuvre, the flow that follows the vehicle
//!   → run(&case, &mut observer) → Outcome  results in memory, the error if any, with its counts
//!   → Outcome::commit(results)              result files under the results policy
//! ```
//!
//! ```no_run
//! use towline_app::{load_scenario, prepare_results, run, Case, FlowCache, Silent};
//!
//! let scenario = load_scenario(None, &["simulation.duration=5".into()])?;
//! let results = prepare_results(&scenario, None, false)?; // checked before any work
//! let cache = FlowCache::new();
//! let case = Case::build(&scenario, &cache)?;
//! let outcome = run(&case, &mut Silent);
//! println!("tow tension {:.2} N", outcome.summary.tow_tension);
//! outcome.commit(&scenario, results)?;
//! # Ok::<(), towline_app::AppError>(())
//! ```
//!
//! A [`FlowCache`] shared by many cases (a sweep, a study) builds or reads each flow field once.
//! The flow of a case follows the vehicle's state through a manoeuvre ([`track`]).

pub mod advice;
pub mod case;
pub mod error;
pub mod flow_cache;
pub mod flow_lines;
pub mod flow_query;
pub mod foam;
pub mod geometry;
pub mod manoeuvre;
pub mod outcome;
pub mod regime;
pub mod report;
pub mod run;
pub mod run_plots;
pub mod scenario;
pub mod state;
pub mod study;
pub mod study_request;
pub mod sweep;
pub mod threads;
pub mod track;
pub mod version;

pub use case::Case;
pub use error::{AppError, Result};
pub use flow_cache::FlowCache;
pub use outcome::{prepare_results, Outcome, RUN_ENTRIES};
pub use run::{run, Observer, Silent};
pub use scenario::{load_scenario, scenario_notes};
pub use towline_io::Scenario;
