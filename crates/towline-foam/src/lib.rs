//! # towline-foam
//!
//! OpenFOAM (Debian package `openfoam`, ESI v1912) as the high-fidelity flow engine (docs/flow.md):
//! writes a complete SUBOFF case and drives its steps.
//!
//! * [`CaseSpec`] — the vehicle's state (body-frame V and Ω, docs/theory.md), fluid, propeller,
//!   target cell count, solver controls;
//! * [`write_case`] — the case directory (STL, blockMesh, snappyHexMesh, k-ω SST simpleFoam or
//!   SRFSimpleFoam, actuation disk, forces and probes) and `towline-case.json`;
//! * [`run_case`] — the steps from blockMesh to the solver, with logs, done-markers for
//!   resuming and live [`Progress`];
//! * [`read_forces`], [`read_probes`] — the results.
//!
//! See `docs/openfoam.md` for what the case contains and why, and measured timings.

pub mod case;
pub mod design;
pub mod dict;
pub mod disk;
pub mod domain;
pub mod error;
pub mod launcher;
pub mod layout;
pub mod log_parser;
pub mod manifest;
pub mod probes;
pub mod read;
pub mod regions;
pub mod runner;
pub mod sizing;
pub mod spec;
pub mod steps;
pub mod writers;

pub use case::{check_case_dir, write_case, write_case_into, CaseInfo};
pub use error::{FoamError, Result};
pub use manifest::Manifest;
pub use read::forces::{read_force_history, read_forces, ForceHistory, Forces};
pub use read::probes::{read_probes, ProbeValues};
pub use runner::command::{CommandRunner, Exit, SystemRunner};
pub use runner::progress::{Progress, SolverProgress};
pub use runner::{run_case, run_case_with, RunOptions, RunReport, StepOutcome, StepReport};
pub use spec::{CaseSpec, InflowTurbulence, Propeller, SolverControls};
