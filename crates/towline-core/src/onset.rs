//! The onset: the undisturbed flow relative to the body, in the body frame (the one definition
//! every flow source, the OpenFOAM case writer and the manoeuvre flow use).
//!
//! A body moving with velocity V and angular velocity Ω through fluid at rest sees, at a point x
//! of the body frame, the relative flow
//!
//! ```text
//! u∞(x) = −V − Ω × x            (m/s)
//! ```
//!
//! For Ω ≠ 0 this is a rigid rotation about an axis through the turn centre c plus a uniform
//! flow along the axis: with V = V∥ + V⊥ (parallel and normal to Ω),
//! `c = Ω × V / |Ω|²` gives `Ω × c = −V⊥`, so `u∞(x) = −V∥ − Ω × (x − c)`. This is exactly the
//! single-rotating-frame (SRF) description: the frame rotates about c with Ω, and the absolute
//! velocity far away is `−V∥` (zero for a level turn).

use crate::Vec3;

/// Below this |Ω| (rad/s) a case is treated as not rotating.
pub const ROTATION_EPS: f64 = 1e-9;

/// The body's rigid motion: velocity V (m/s) and angular velocity Ω (rad/s), body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Onset {
    /// Velocity of the body origin (the nose), m/s.
    pub velocity: Vec3,
    /// Angular velocity, rad/s.
    pub angular_velocity: Vec3,
}

impl Onset {
    /// The onset of a body moving with `velocity` and `angular_velocity`.
    pub fn new(velocity: Vec3, angular_velocity: Vec3) -> Self {
        Self { velocity, angular_velocity }
    }

    /// The undisturbed relative flow at `x`, m/s: `−V − Ω × x`.
    pub fn at(&self, x: &Vec3) -> Vec3 {
        -self.velocity - self.angular_velocity.cross(x)
    }

    /// The unit direction of the onset at `x` (toward where the fluid goes).
    pub fn direction_at(&self, x: &Vec3) -> Vec3 {
        let u = self.at(x);
        let n = u.norm();
        if n > 0.0 {
            u / n
        } else {
            Vec3::new(-1.0, 0.0, 0.0)
        }
    }

    /// Whether the body rotates (|Ω| > [`ROTATION_EPS`]).
    pub fn is_rotating(&self) -> bool {
        self.angular_velocity.norm() > ROTATION_EPS
    }

    /// The turn centre c (on the rotation axis, nearest the body origin), m; `None` without
    /// rotation.
    pub fn rotation_centre(&self) -> Option<Vec3> {
        let w2 = self.angular_velocity.norm_squared();
        self.is_rotating().then(|| self.angular_velocity.cross(&self.velocity) / w2)
    }

    /// The velocity component along the rotation axis V∥ (all of V without rotation), m/s.
    pub fn axial_velocity(&self) -> Vec3 {
        if !self.is_rotating() {
            return self.velocity;
        }
        let a = self.angular_velocity.normalize();
        a * a.dot(&self.velocity)
    }

    /// The turning radius |c|, m (infinite without rotation).
    pub fn turn_radius(&self) -> f64 {
        self.rotation_centre().map_or(f64::INFINITY, |c| c.norm())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srf_decomposition_reproduces_the_onset() {
        let o = Onset::new(Vec3::new(4.0, -0.3, 0.2), Vec3::new(0.0, 0.01, 0.2));
        let c = o.rotation_centre().unwrap();
        for x in [Vec3::zeros(), Vec3::new(-4.356, 0.0, 0.0), Vec3::new(-2.0, 1.0, 0.5)] {
            let srf = -o.axial_velocity() - o.angular_velocity.cross(&(x - c));
            assert!((srf - o.at(&x)).norm() < 1e-12);
        }
    }

    #[test]
    fn port_turn_has_its_centre_to_port() {
        let o = Onset::new(Vec3::new(4.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 0.2));
        let c = o.rotation_centre().unwrap();
        assert!((c - Vec3::new(0.0, 20.0, 0.0)).norm() < 1e-12);
        assert!((o.turn_radius() - 20.0).abs() < 1e-12);
        // Aft of the nose the onset turns toward port (the tail swings to starboard).
        assert!(o.at(&Vec3::new(-4.0, 0.0, 0.0)).y > 0.0);
        assert_eq!(o.at(&Vec3::zeros()), Vec3::new(-4.0, 0.0, 0.0));
    }

    #[test]
    fn straight_running_is_uniform() {
        let o = Onset::new(Vec3::new(4.0, 0.0, 0.0), Vec3::zeros());
        assert!(!o.is_rotating());
        assert_eq!(o.rotation_centre(), None);
        assert_eq!(o.direction_at(&Vec3::new(-3.0, 1.0, 2.0)), Vec3::new(-1.0, 0.0, 0.0));
    }
}
