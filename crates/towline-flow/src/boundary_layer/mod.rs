//! Axisymmetric potential flow and integral boundary layers on bodies of revolution (docs/flow.md;
//! issue 4 items 2 and 7).
//!
//! - [`axisymmetric`]: ring-source panel method on the meridian (Hess & Smith 1967) giving the
//!   surface speed U_e(s)/U∞, C_p and the velocity at any point (x, r); exact ring kernels by
//!   complete elliptic integrals ([`elliptic`], arithmetic–geometric mean).
//! - [`edge`]: the boundary layer's outer condition U_e(s), r(s), x(s) along a meridian.
//! - [`integral`]: laminar Thwaites to the trip, turbulent Head entrainment with
//!   Ludwieg–Tillmann friction after it, separation detection; [`BoundaryLayer::solve`] is the
//!   entry point.
//! - [`profile`]: velocity profiles u(n) inside the layer (Spalding + Coles wake; Pohlhausen).
//! - [`resistance`]: friction, Squire–Young total and pressure drag.
//! - [`suboff`]: the SUBOFF AFF-1 hull and its trip wire.
//!
//! Conventions here: x is measured aft from the nose (a body-frame point of docs/theory.md has
//! x_body = −x), the free stream flows from nose to tail, r is the distance from the axis, s the
//! arc length along the meridian from the nose, n the distance from the wall; SI units.

pub mod axisymmetric;
pub mod correlations;
pub mod edge;
pub mod elliptic;
pub mod error;
pub mod integral;
pub mod profile;
pub mod resistance;
pub mod spline;
pub mod suboff;

pub use axisymmetric::{AxisymmetricFlow, Meridian, SurfaceSample};
pub use edge::EdgeVelocity;
pub use error::BoundaryLayerError;
pub use integral::{
    BoundaryLayer, BoundaryLayerConfig, BoundaryLayerSolution, BoundaryLayerStation, Regime, Separation, SeparationCause, Transition,
    TransitionCause,
};
pub use profile::{LaminarProfile, TurbulentProfile, VelocityProfile};
pub use resistance::{resistance, squire_young_drag, Closure, ClosureRule, Resistance, Water};
pub use suboff::Aff1;
