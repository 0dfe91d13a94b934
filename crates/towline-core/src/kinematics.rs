//! Vehicle poses and the prescribed motion of the tow point (docs/theory.md).
//!
//! The tow point is node 0. It follows the vehicle: `P_LE = P_SE + R_ES P_LS` and
//! `V_LE = V_SE + ω × (R_ES P_LS)` (the paper's Equation (2) and §2.2), where `P_LS` is the tow
//! point in the body frame S.

use crate::{Mat3, Vec3};
use nalgebra::Rotation3;

/// The vehicle's pose and rates at one instant, all in frame E.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Position of the body origin P_SE, m.
    pub position: Vec3,
    /// Rotation R_ES taking body-frame vectors into frame E.
    pub rotation: Rotation3<f64>,
    /// Velocity of the body origin, m/s.
    pub velocity: Vec3,
    /// Angular velocity ω, rad/s.
    pub angular_velocity: Vec3,
}

impl Pose {
    /// A pose at rest at the origin with identity attitude.
    pub fn identity() -> Self {
        Self { position: Vec3::zeros(), rotation: Rotation3::identity(), velocity: Vec3::zeros(), angular_velocity: Vec3::zeros() }
    }

    /// Frame-E position of a body-frame point, m.
    pub fn to_inertial(&self, body_point: &Vec3) -> Vec3 {
        self.position + self.rotation * body_point
    }

    /// Body-frame coordinates of a frame-E point, m.
    pub fn to_body(&self, inertial_point: &Vec3) -> Vec3 {
        self.rotation.inverse() * (inertial_point - self.position)
    }

    /// Frame-E velocity of a point fixed in the body, m/s: V_SE + ω × r.
    pub fn point_velocity(&self, body_point: &Vec3) -> Vec3 {
        self.velocity + self.angular_velocity.cross(&(self.rotation * body_point))
    }

    /// The rotation matrix R_ES.
    pub fn matrix(&self) -> Mat3 {
        *self.rotation.matrix()
    }
}

/// A prescribed vehicle motion: the pose as a function of time.
pub trait Motion: Send + Sync {
    /// The vehicle's pose at time `t`, s.
    fn pose(&self, t: f64) -> Pose;

    /// Whether the motion is steady in a frame moving (and, for turns, rotating) with the vehicle,
    /// so that a static solution exists.
    fn is_steady(&self) -> bool {
        true
    }
}

/// `motion.type = "fixed"`: the vehicle (and tow point) held still at the origin.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FixedMotion;

impl Motion for FixedMotion {
    fn pose(&self, _t: f64) -> Pose {
        Pose::identity()
    }
}

/// `motion.type = "straight"`: constant speed along +X with the body axes aligned with E.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StraightMotion {
    /// Speed along +X, m/s.
    pub speed: f64,
}

impl Motion for StraightMotion {
    fn pose(&self, t: f64) -> Pose {
        Pose {
            position: Vec3::new(self.speed * t, 0.0, 0.0),
            rotation: Rotation3::identity(),
            velocity: Vec3::new(self.speed, 0.0, 0.0),
            angular_velocity: Vec3::zeros(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn body_point_round_trip_and_rigid_velocity() {
        let pose = Pose {
            position: Vec3::new(1.0, 2.0, 3.0),
            rotation: Rotation3::from_euler_angles(0.1, -0.2, 0.3),
            velocity: Vec3::new(4.0, 0.0, 0.0),
            angular_velocity: Vec3::new(0.0, 0.0, 0.5),
        };
        let p = Vec3::new(-1.0, 0.2, 0.3);
        assert!((pose.to_body(&pose.to_inertial(&p)) - p).norm() < 1e-14);
        let r = pose.rotation * p;
        let expected = Vec3::new(4.0 - 0.5 * r.y, 0.5 * r.x, 0.0);
        assert!((pose.point_velocity(&p) - expected).norm() < 1e-14);
    }
}
