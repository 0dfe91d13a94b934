//! The computational domain: a box about the hull, sized from the hull length L.
//!
//! Straight running: x ∈ [−3L, +L] (one hull length of free stream ahead of the nose, two of
//! wake behind the tail), y, z ∈ [−L, +L] (blockage 0.3 % for AFF-8). The far field is a
//! free-stream boundary on every face ([`crate::writers::fields`]), so an oblique onset may enter
//! or leave through any of them. For angle of attack, drift or a turn, the side toward which the
//! stern wake is carried (the onset streamline from the tail to the outlet plane) is moved out
//! so that the wake stays at least 0.6 L from it.

use towline_core::onset::Onset;
use towline_core::Vec3;
use towline_vehicle::geometry::suboff::hull;

/// Hull lengths of free stream ahead of the nose.
pub const UPSTREAM_L: f64 = 1.0;
/// Hull lengths of wake behind the tail.
pub const DOWNSTREAM_L: f64 = 2.0;
/// Half-width and half-height of the domain, hull lengths.
pub const HALF_SPAN_L: f64 = 1.0;
/// Least distance from the swept wake to a side, hull lengths.
pub const WAKE_CLEARANCE_L: f64 = 0.6;

/// An axis-aligned box, body frame, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Domain {
    /// Lower corner.
    pub min: Vec3,
    /// Upper corner.
    pub max: Vec3,
}

impl Domain {
    /// The domain for an onset (module docs).
    pub fn for_onset(onset: &Onset) -> Self {
        let l = hull::LENGTH;
        let mut min = Vec3::new(-l - DOWNSTREAM_L * l, -HALF_SPAN_L * l, -HALF_SPAN_L * l);
        let mut max = Vec3::new(UPSTREAM_L * l, HALF_SPAN_L * l, HALF_SPAN_L * l);
        let path = streamline(onset, Vec3::new(-l, 0.0, 0.0), min.x, 0.05 * l);
        for p in &path {
            for k in 1..3 {
                min[k] = min[k].min(p[k] - WAKE_CLEARANCE_L * l);
                max[k] = max[k].max(p[k] + WAKE_CLEARANCE_L * l);
            }
        }
        Self { min, max }
    }

    /// Edge lengths, m.
    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }

    /// Volume, m³.
    pub fn volume(&self) -> f64 {
        let s = self.size();
        s.x * s.y * s.z
    }

    /// Whether `p` lies inside (boundary included).
    pub fn contains(&self, p: &Vec3) -> bool {
        (0..3).all(|k| p[k] >= self.min[k] && p[k] <= self.max[k])
    }
}

/// The onset streamline from `start` downstream until x ≤ `x_end`, as points `step` m apart
/// (midpoint rule; the onset is a rigid motion, so this is a straight line or a helix). At most
/// 10 000 points.
pub fn streamline(onset: &Onset, start: Vec3, x_end: f64, step: f64) -> Vec<Vec3> {
    let mut pts = vec![start];
    let mut p = start;
    while p.x > x_end && pts.len() < 10_000 {
        let d1 = onset.direction_at(&p);
        let mid = p + 0.5 * step * d1;
        let d = onset.direction_at(&mid);
        if d.x >= -1e-6 {
            break;
        }
        let mut next = p + step * d;
        if next.x < x_end {
            let f = (p.x - x_end) / (p.x - next.x);
            next = p + f * (next - p);
        }
        p = next;
        pts.push(p);
    }
    pts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_running_domain_is_one_l_up_two_down() {
        let d = Domain::for_onset(&Onset::new(Vec3::new(4.0, 0.0, 0.0), Vec3::zeros()));
        let l = hull::LENGTH;
        assert!((d.min.x + 3.0 * l).abs() < 1e-9 && (d.max.x - l).abs() < 1e-9);
        assert!((d.max.y - l).abs() < 1e-9 && (d.min.z + l).abs() < 1e-9);
    }

    #[test]
    fn drift_moves_the_side_the_wake_goes_to() {
        // Drift β = 20°: V has a negative y component, the onset a positive one, so the wake
        // goes to port (+y).
        let v = Vec3::new(20f64.to_radians().cos(), -20f64.to_radians().sin(), 0.0) * 4.0;
        let d = Domain::for_onset(&Onset::new(v, Vec3::zeros()));
        let l = hull::LENGTH;
        let lateral = 2.0 * l * 20f64.to_radians().tan();
        assert!((d.max.y - (lateral + 0.6 * l)).abs() < 1e-6, "{}", d.max.y);
        assert!((d.min.y + l).abs() < 1e-9);
    }

    #[test]
    fn streamline_of_a_turn_is_a_circle_about_the_centre() {
        let o = Onset::new(Vec3::new(4.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 0.2));
        let c = o.rotation_centre().unwrap();
        let p = streamline(&o, Vec3::new(-4.356, 0.0, 0.0), -13.0, 0.1);
        let r0 = (p[0] - c).norm();
        assert!(p.iter().all(|q| ((q - c).norm() - r0).abs() < 1e-4));
        assert!((p.last().unwrap().x + 13.0).abs() < 1e-9);
    }
}
