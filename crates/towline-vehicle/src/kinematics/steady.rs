//! Steady rectilinear motions (docs/kinematics.md): a straight run, and a run at a steady angle of attack
//! and drift.
//!
//! The body origin moves along +X of frame E at `speed`, so the tow point's path and the frame E
//! stay those of a straight run; the body is set at a fixed attitude relative to that path.
//! The velocity in body axes is (u, v, w) = R_ESᵀ (U, 0, 0), and (docs/theory.md)
//!
//! - angle of attack α = atan2(−w, u): positive **bow up** relative to the path (w < 0: the body
//!   moves toward its own −z, so the flow relative to the body comes from below);
//! - drift β = atan2(−v, u): positive when the bow points to **port** of the path (v < 0: the body
//!   moves toward its starboard side, so the flow relative to the body comes from starboard, as on
//!   a vehicle in a turn to port, whose outside is starboard).
//!
//! The attitude is R_ES = R_z(ψ) R_y(−θ) (no roll; the signs of [`super::euler`]) with pitch
//! θ = α and yaw ψ = atan(tan β cos α), which give exactly
//! (u, v, w) = U (cos ψ cos α, −sin ψ, −cos ψ sin α), hence atan2(−w, u) = α and
//! atan2(−v, u) = β. For small angles ψ ≈ β.

use super::error::{finite, MotionError};
use super::euler;
use nalgebra::Rotation3;
use towline_core::kinematics::{Motion, Pose};
use towline_core::Vec3;

/// A steady rectilinear motion along +X at a fixed attitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyMotion {
    speed: f64,
    alpha: f64,
    drift: f64,
    rotation: Rotation3<f64>,
}

impl SteadyMotion {
    /// A straight run at `speed` (m/s) along +X with the body axes aligned with E
    /// (`motion.type = "straight"`). A negative speed runs astern.
    pub fn straight(speed: f64) -> Result<Self, MotionError> {
        Self::angle_of_attack(speed, 0.0, 0.0)
    }

    /// A steady run at `speed` (m/s) along +X with angle of attack `alpha_deg` (deg, bow up) and
    /// drift `drift_deg` (deg, bow to port of the path), as defined in the module docs. Both
    /// angles must lie strictly between −90° and 90°.
    pub fn angle_of_attack(speed: f64, alpha_deg: f64, drift_deg: f64) -> Result<Self, MotionError> {
        let speed = finite("speed (m/s)", speed)?;
        let alpha = check_angle("angle of attack (deg)", alpha_deg)?;
        let drift = check_angle("drift angle (deg)", drift_deg)?;
        let psi = (drift.tan() * alpha.cos()).atan();
        Ok(Self { speed, alpha, drift, rotation: euler::rotation(0.0, alpha, psi) })
    }

    /// Speed of the body origin along +X, m/s.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Angle of attack α, deg (bow up).
    pub fn angle_of_attack_deg(&self) -> f64 {
        self.alpha.to_degrees()
    }

    /// Drift angle β, deg (bow to port of the path).
    pub fn drift_deg(&self) -> f64 {
        self.drift.to_degrees()
    }

    /// The body's attitude R_ES.
    pub fn rotation(&self) -> Rotation3<f64> {
        self.rotation
    }

    /// Velocity of the body origin in body axes (u, v, w), m/s.
    pub fn body_velocity(&self) -> Vec3 {
        self.rotation.inverse() * Vec3::new(self.speed, 0.0, 0.0)
    }
}

fn check_angle(parameter: &'static str, degrees: f64) -> Result<f64, MotionError> {
    let degrees = finite(parameter, degrees)?;
    if degrees.abs() >= 90.0 {
        return Err(MotionError::OutOfRange { parameter, value: degrees, rule: "must lie strictly between -90 and 90 degrees" });
    }
    Ok(degrees.to_radians())
}

impl Motion for SteadyMotion {
    fn pose(&self, t: f64) -> Pose {
        let velocity = Vec3::new(self.speed, 0.0, 0.0);
        Pose { position: velocity * t, rotation: self.rotation, velocity, angular_velocity: Vec3::zeros() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_are_recovered_from_the_body_velocity() {
        for &(a, b) in &[(8.0, 0.0), (0.0, 8.0), (5.0, -12.0), (-20.0, 30.0), (45.0, 45.0)] {
            let m = SteadyMotion::angle_of_attack(4.0, a, b).unwrap();
            let v = m.body_velocity();
            assert!(((-v.z).atan2(v.x).to_degrees() - a).abs() < 1e-12);
            assert!(((-v.y).atan2(v.x).to_degrees() - b).abs() < 1e-12);
            assert!((v.norm() - 4.0).abs() < 1e-12);
        }
    }

    #[test]
    fn bow_up_and_flow_from_below() {
        let m = SteadyMotion::angle_of_attack(4.0, 8.0, 0.0).unwrap();
        assert!((m.rotation() * Vec3::x()).z > 0.0);
        assert!(m.body_velocity().z < 0.0);
        let p = m.pose(2.0);
        assert_eq!(p.position, Vec3::new(8.0, 0.0, 0.0));
    }

    #[test]
    fn straight_equals_the_core_straight_motion() {
        let core = towline_core::kinematics::StraightMotion { speed: 3.0 };
        let ours = SteadyMotion::straight(3.0).unwrap();
        for t in [0.0, 1.5, 10.0] {
            assert_eq!(core.pose(t), ours.pose(t));
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(SteadyMotion::straight(f64::NAN).is_err());
        assert!(SteadyMotion::angle_of_attack(4.0, 90.0, 0.0).is_err());
        assert!(SteadyMotion::angle_of_attack(4.0, 0.0, f64::INFINITY).is_err());
    }
}
