//! The forces on the lumped-mass nodes (docs/theory.md, the paper's §2.3), one force per file.
//!
//! Every force adds into a per-node force array (N, frame E); where the implicit integrator
//! and the static solver need it, a force also adds its derivatives with respect to node
//! positions (`K = ∂F/∂x`) and velocities (`C = ∂F/∂v`) into block-tridiagonal Jacobians.
//!
//! Cost per node of one force evaluation without Jacobian: one square root per segment and per
//! tangent, two per drag term, about 150 flops in all.

pub mod added_mass;
pub mod axial;
pub mod bending;
pub mod contact;
pub mod drag;
pub mod end_body;
pub mod weight;

use crate::Vec3;
use axial::Segment;

/// The unit tangent q_i of node i: the normalised mean of the adjacent segment directions,
/// and the single segment's direction at the two ends (docs/theory.md).
#[inline]
pub fn node_tangent(segments: &[Segment], i: usize) -> Vec3 {
    let n = segments.len();
    if i == 0 {
        return segments[0].unit;
    }
    if i == n {
        return segments[n - 1].unit;
    }
    let s = segments[i - 1].unit + segments[i].unit;
    let norm_sq = s.norm_squared();
    // A node folded back on itself (a kink of 180°) has no mean direction; either segment
    // then serves as well as the other.
    if norm_sq > 1e-24 {
        s * (1.0 / norm_sq.sqrt())
    } else {
        segments[i].unit
    }
}

/// All node tangents.
pub fn node_tangents(segments: &[Segment], tangents: &mut [Vec3]) {
    for (i, q) in tangents.iter_mut().enumerate() {
        *q = node_tangent(segments, i);
    }
}

/// Derivatives of node i's tangent with respect to the positions of nodes i−1, i, i+1
/// (`None` where the neighbour does not exist or the tangent is degenerate).
pub fn tangent_derivatives(segments: &[Segment], tangents: &[Vec3], i: usize) -> [Option<crate::Mat3>; 3] {
    use crate::Mat3;
    let n = segments.len();
    let proj = |s: &Segment| {
        if s.length > 0.0 {
            (Mat3::identity() - s.unit * s.unit.transpose()) / s.length
        } else {
            Mat3::zeros()
        }
    };
    if i == 0 {
        let p = proj(&segments[0]);
        return [None, Some(-p), Some(p)];
    }
    if i == n {
        let p = proj(&segments[n - 1]);
        return [Some(-p), Some(p), None];
    }
    let m = segments[i - 1].unit + segments[i].unit;
    let norm = m.norm();
    if norm <= 1e-12 {
        return [None, None, None];
    }
    let q = tangents[i];
    let dq = (Mat3::identity() - q * q.transpose()) / norm;
    let (pa, pb) = (proj(&segments[i - 1]), proj(&segments[i]));
    [Some(dq * -pa), Some(dq * (pa - pb)), Some(dq * pb)]
}
