//! The vehicle surface the cable can touch (docs/vehicle.md, "Contact"): signed distance, outward
//! normal and closest point, in the body frame. Implemented by the SUBOFF geometry (exact hull,
//! meshed appendages) and, later, by user STL hulls.

use crate::Vec3;

/// The closest surface point to a query point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// Signed distance, m: negative inside the body.
    pub distance: f64,
    /// Unit outward normal at the closest point (body frame).
    pub normal: Vec3,
    /// The closest point on the surface (body frame), m.
    pub closest: Vec3,
}

/// A closed surface in the body frame.
pub trait Surface: Send + Sync {
    /// The closest point of the surface to `point` (body frame, m).
    fn query(&self, point: &Vec3) -> SurfacePoint;

    /// Like [`Surface::query`], but may return `None` when the point is certainly farther than
    /// `range` m outside the surface (a cheap bounding test first).
    fn query_within(&self, point: &Vec3, range: f64) -> Option<SurfacePoint> {
        let q = self.query(point);
        (q.distance <= range).then_some(q)
    }
}
