//! Potential flow by a 3D source-panel method (Hess–Smith) on a closed triangle mesh.
//!
//! The body's surface carries plane triangles of constant source density (Hess & Smith 1967,
//! "Calculation of potential flow about arbitrary bodies", Prog. Aerospace Sci. 8, 1–138;
//! Katz & Plotkin, "Low-Speed Aerodynamics", 2nd ed., Cambridge 2001, Ch. 10). Their densities
//! are found once for the six unit rigid motions of the body; any steady state (speed, angle of
//! attack, drift, turn rate) is then a linear combination, and the flow relative to the body
//! can be evaluated anywhere outside it, directly or by a treecode.
//!
//! - [`influence`]: the velocity of one unit-density triangle (exact, quadrature, point source).
//! - [`solver`]: [`PanelBody`] (assembly, LU, the six unit solutions) and [`PanelSolution`]
//!   (velocities, surface velocity and Cp for one motion).
//! - [`dense`]: the dense LU solve (single precision refined in double).
//! - [`tree`]: the Barnes–Hut treecode for many field points and the nearest-panel search.
//! - [`surface`]: local quadratic patches of the surface, for the surface velocity.
//! - [`meshes`]: panel meshes of the sphere, spheroids and the SUBOFF AFF-1 hull.
//! - [`exact`]: exact sphere and spheroid flows for the checks.
//!
//! Frames and units: body frame of docs/theory.md (x forward, y port, z up, origin at the nose), SI.
//! Velocities returned are relative to the body, in the body frame.

pub mod dense;
pub mod error;
pub mod exact;
pub mod influence;
pub mod meshes;
pub mod solver;
pub mod surface;
pub mod tree;

pub use error::PanelError;
pub use influence::{InfluenceZones, SourceTriangle};
pub use meshes::{geodesic_sphere, revolution_mesh, spheroid_mesh, suboff_hull_default, suboff_hull_mesh, RingSpacing};
pub use solver::{BuildTimings, PanelBody, PanelOptions, PanelSolution};
