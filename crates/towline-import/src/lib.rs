//! # towline-import
//!
//! Velocity fields computed elsewhere (OpenFOAM, VTK, CSV), read into the same body-frame flow
//! interface as the built-in model (docs/flow.md): an [`ImportedField`] is a
//! [`BodyField`](towline_flow::body_frame::BodyField) giving the fluid velocity relative to the
//! body, in the body frame, at any point; outside its data it answers with a fallback free stream
//! (normally the vehicle's [`Onset`](towline_flow::body_frame::Onset)) and counts those samples.
//!
//! ```no_run
//! use std::sync::Arc;
//! use towline_core::Vec3;
//! use towline_flow::body_frame::{BodyField, Onset};
//! use towline_import::{ImportOptions, ImportSource, ImportedField, TimeSelection};
//!
//! let onset = Arc::new(Onset { velocity: Vec3::new(4.0, 0.0, 0.0), angular_velocity: Vec3::zeros() });
//! let source = ImportSource::OpenFoam { case: "runs/suboff".into(), time: TimeSelection::Latest };
//! let field = ImportedField::load(&source, &ImportOptions::default(), onset)?;
//! let u = field.relative_velocity(&Vec3::new(-4.5, 0.0, 0.1));
//! println!("{u:?}, {} samples outside the CFD domain", field.outside_count());
//! # Ok::<(), towline_import::ImportError>(())
//! ```
//!
//! Layout, one concept per module:
//! - readers: [`foam`] (OpenFOAM cases, ASCII/binary, decomposed), [`vtk`] (legacy and XML),
//!   [`csv`] (point clouds), each producing a [`Dataset`];
//! - [`mesh`]: the face-based polyhedral mesh every unstructured source becomes, its OpenFOAM
//!   geometry and point location;
//! - [`interp`]: the interpolation schemes;
//! - [`coverage`]: the check that data span a volume at all;
//! - [`frame`]: how a file's axes, origin, units and velocity reference map to the body frame;
//! - [`field`]: [`ImportedField`] itself;
//! - [`lagrange`]: the paper's Lagrange interpolation along the cable, and [`along_cable`], the
//!   flow-field adapter that couples a field to the cable that way.

pub mod along_cable;
pub mod coverage;
pub mod csv;
pub mod dataset;
pub mod error;
pub mod field;
pub mod foam;
pub mod frame;
pub mod interp;
pub mod lagrange;
pub mod mesh;
pub mod vtk;

pub use along_cable::AlongCable;
pub use dataset::{BoundaryValue, Dataset, Loaded, Location, SourceInfo};
pub use error::{ImportError, Result};
pub use field::{CellScheme, FieldInfo, ImportOptions, ImportSource, ImportedField};
pub use foam::case::TimeSelection;
pub use frame::{FrameConvention, VelocityReference};
pub use interp::cloud::CloudOptions;
pub use lagrange::{lagrange_interpolate, LagrangeStencil};
