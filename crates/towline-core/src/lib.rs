//! # towline-core
//!
//! The lumped-mass towed-cable model of docs/theory.md (after Gu & Wang 2024, §2), its integrators and
//! its static solver. This crate does no I/O: files, scenarios and printing live in `towline-io`
//! and the `towline` command line.
//!
//! The pieces, kept apart as data and the solvers that act on them:
//! - [`cable`]: what the cable is ([`cable::CableProperties`], [`cable::EndBody`], the
//!   discretised [`cable::Cable`]) and where it is ([`cable::CableState`]).
//! - [`forces`]: one physical force per file, each with its Jacobian blocks.
//! - [`system`]: the assembled equations of motion `M(x) a = F(x, v, t)` with the tow point as a
//!   prescribed-motion node.
//! - [`integrate`]: explicit RK4 and the implicit generalised-α integrator (Newton on the
//!   block-tridiagonal Jacobian), plus the documented automatic step rule.
//! - [`statics`]: steady solutions by Newton with line search.
//! - [`flow`]: the [`flow::FlowField`] interface the cable queries at its node positions.
//! - [`kinematics`]: vehicle poses and the prescribed motion of the tow point.
//!
//! Frames follow docs/theory.md: inertial frame E with Z up, body frame S with x forward, y to port,
//! z up. All quantities are SI; angles are radians.

pub mod blocktri;
pub mod cable;
pub mod energy;
pub mod energy_budget;
pub mod environment;
pub mod error;
pub mod flow;
pub mod forces;
pub mod integrate;
pub mod kinematics;
pub mod onset;
pub mod simulation;
pub mod statics;
pub mod surface;
pub mod system;

pub use nalgebra;

/// A 3-vector of `f64` (positions in m, velocities in m/s, forces in N).
pub type Vec3 = nalgebra::Vector3<f64>;
/// A 3×3 matrix of `f64` (mass blocks in kg, stiffness blocks in N/m, damping blocks in N·s/m).
pub type Mat3 = nalgebra::Matrix3<f64>;

pub use error::TowlineError;
