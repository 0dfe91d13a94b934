//! The flow-field interface the cable queries at its node positions (docs/flow.md).
//!
//! A flow field gives the fluid velocity in frame E at points in frame E, at a time. Body-frame
//! fields (the built-in SUBOFF model, CFD imports) implement it by transforming with the
//! vehicle's pose: `u_E = R_ES (u_rel(x_b) + V_S + ω × x_b)`. The cable asks for all its nodes at
//! once so that a field can vectorise, cache or batch the query. Two-way coupling can be added
//! by a field that also accepts the cable's nodal drag forces as momentum sources.

mod uniform;

pub use uniform::UniformFlow;

use crate::Vec3;

/// A source of fluid velocity.
pub trait FlowField: Send + Sync {
    /// Writes the fluid velocity (frame E, m/s) at each of `points` (frame E, m) at time `t` (s)
    /// into `out` (same length as `points`).
    fn velocities(&self, t: f64, points: &[Vec3], out: &mut [Vec3]);

    /// Whether the field is the same everywhere and at all times (lets solvers skip queries).
    fn is_uniform(&self) -> bool {
        false
    }

    /// The undisturbed fluid velocity far from any body, frame E, m/s, if the field has one
    /// (used to lay out starting shapes along the stream rather than along a local wake).
    fn free_stream(&self, _t: f64) -> Option<Vec3> {
        None
    }

    /// Writes the part of the velocity at `points` induced by a propeller (frame E, m/s) into
    /// `out`: what the energy budget books as exchanged with the jet (docs/theory.md "Energy
    /// budget"). Zero for a field without one.
    fn propeller_velocities(&self, _t: f64, _points: &[Vec3], out: &mut [Vec3]) {
        out.fill(Vec3::zeros());
    }
}
