//! # towline-vehicle
//!
//! The vehicle side of towline (docs/theory.md, docs/kinematics.md): the DARPA SUBOFF geometry and its surface queries,
//! triangulated surfaces (STL), tow points in the body frame, and the prescribed kinematics of
//! the vehicle's manoeuvres.

pub mod geometry;
pub mod kinematics;
pub mod tow_points;
pub mod vehicle;
