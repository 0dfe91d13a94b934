//! A steady turn in the horizontal plane (docs/kinematics.md): constant speed, yaw rate and drift.
//!
//! A reference point P_ref of the body (the body origin unless given; the centre of buoyancy
//! when the turn comes from a rudder angle, [`Turn::from_rudder`]) moves at speed U along its
//! path with drift β (docs/theory.md: β = atan2(−v, u), positive when the bow points inside a turn to
//! port), so its velocity in body axes is constant, V_ref = (U cos β, −U sin β, 0); the body
//! rates are (0, 0, r), r > 0 turning to port. The body origin then moves at
//! V_b = V_ref + ω_b × (0 − P_ref) = V_ref + r (P_ref,y, −P_ref,x, 0).
//!
//! With heading ψ = r t (roll and pitch zero) the kinematic equations of the paper's §2.2 give a
//! rotation about a fixed vertical axis through the turn centre
//!
//! c = e_z × V_b / r   (in E, and in the body frame at t = 0),
//!
//! the point of the body with zero velocity. The body origin is at P(t) = c − R_z(rt) c, every
//! body point p at distance |p − c| (horizontally) from the axis, and the reference point at
//! |U / r|. The signed turning radius R = U / r is positive to port. The angular velocity in E is
//! (0, 0, r). For r = 0 the motion is a straight run with drift.

use super::error::{finite, MotionError};
use super::screw;
use nalgebra::Rotation3;
use towline_core::kinematics::{Motion, Pose};
use towline_core::Vec3;

/// A steady horizontal turn (or, with zero yaw rate, a straight run with drift).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turn {
    speed: f64,
    yaw_rate: f64,
    drift: f64,
    reference: Vec3,
    body_velocity: Vec3,
}

impl Turn {
    /// A turn of the body origin at `speed` (m/s, along its path) with yaw rate `yaw_rate`
    /// (rad/s, positive to port) and drift `drift_deg` (deg, docs/theory.md).
    pub fn new(speed: f64, yaw_rate: f64, drift_deg: f64) -> Result<Self, MotionError> {
        Self::at_point(speed, yaw_rate, drift_deg, Vec3::zeros())
    }

    /// A turn of radius `radius` (m, positive to port; r = U / R) of the body origin at `speed`
    /// (m/s) with drift `drift_deg` (deg). An infinite radius is a straight run with drift.
    pub fn from_radius(speed: f64, radius: f64, drift_deg: f64) -> Result<Self, MotionError> {
        if radius == 0.0 || radius.is_nan() {
            return Err(MotionError::OutOfRange { parameter: "turning radius (m)", value: radius, rule: "must be non-zero" });
        }
        Self::new(speed, finite("speed (m/s)", speed)? / radius, drift_deg)
    }

    /// A turn in which the body point `point` (body frame, m) moves at `speed` (m/s, along its
    /// path) with drift `drift_deg` (deg) while the body yaws at `yaw_rate` (rad/s, positive to
    /// port).
    pub fn at_point(speed: f64, yaw_rate: f64, drift_deg: f64, point: Vec3) -> Result<Self, MotionError> {
        let speed = finite("speed (m/s)", speed)?;
        let yaw_rate = finite("yaw rate (rad/s)", yaw_rate)?;
        let drift_deg = finite("drift angle (deg)", drift_deg)?;
        if drift_deg.abs() >= 90.0 {
            return Err(MotionError::OutOfRange {
                parameter: "drift angle (deg)",
                value: drift_deg,
                rule: "must lie strictly between -90 and 90 degrees",
            });
        }
        if !(point.x.is_finite() && point.y.is_finite() && point.z.is_finite()) {
            return Err(MotionError::NotFinite { parameter: "reference point (m)", value: point.norm() });
        }
        let drift = drift_deg.to_radians();
        let v_ref = Vec3::new(speed * drift.cos(), -speed * drift.sin(), 0.0);
        let body_velocity = v_ref + yaw_rate * Vec3::new(point.y, -point.x, 0.0);
        Ok(Self { speed, yaw_rate, drift, reference: point, body_velocity })
    }

    /// Speed of the reference point along its path, m/s.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Yaw rate r, rad/s (positive to port).
    pub fn yaw_rate(&self) -> f64 {
        self.yaw_rate
    }

    /// Drift angle β of the reference point, deg.
    pub fn drift_deg(&self) -> f64 {
        self.drift.to_degrees()
    }

    /// The reference point, body frame, m.
    pub fn reference_point(&self) -> Vec3 {
        self.reference
    }

    /// Velocity of the body origin in body axes, m/s (constant).
    pub fn body_velocity(&self) -> Vec3 {
        self.body_velocity
    }

    /// Body rates (0, 0, r), rad/s.
    pub fn body_rates(&self) -> Vec3 {
        Vec3::new(0.0, 0.0, self.yaw_rate)
    }

    /// Signed turning radius of the reference point U / r, m (positive to port; infinite when
    /// r = 0).
    pub fn radius(&self) -> f64 {
        if self.yaw_rate == 0.0 {
            f64::INFINITY
        } else {
            self.speed / self.yaw_rate
        }
    }

    /// The turn centre c = e_z × V_b / r in frame E, m (fixed; also its body-frame position at
    /// t = 0). `None` for a straight run (r = 0).
    pub fn centre(&self) -> Option<Vec3> {
        (self.yaw_rate != 0.0).then(|| Vec3::z().cross(&self.body_velocity) / self.yaw_rate)
    }

    /// Radius of the circle that the body point `point` (body frame, m) traces, m: its horizontal
    /// distance from the turn axis. Infinite for a straight run.
    pub fn radius_of(&self, point: &Vec3) -> f64 {
        match self.centre() {
            Some(c) => (point - c).xy().norm(),
            None => f64::INFINITY,
        }
    }
}

impl Motion for Turn {
    fn pose(&self, t: f64) -> Pose {
        let omega_b = self.body_rates();
        let rotation = Rotation3::from_axis_angle(&Vec3::z_axis(), self.yaw_rate * t);
        Pose {
            position: screw::displacement(&omega_b, &self.body_velocity, t),
            rotation,
            velocity: rotation * self.body_velocity,
            angular_velocity: omega_b,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn origin_circles_the_centre() {
        let turn = Turn::from_radius(4.0, 40.0, 3.0).unwrap();
        let c = turn.centre().unwrap();
        assert!((c.norm() - 40.0).abs() < 1e-12);
        for t in [0.0, 3.0, 17.0, 55.0] {
            let p = turn.pose(t);
            assert!(((p.position - c).norm() - 40.0).abs() < 1e-9);
            // The heading is r t and the velocity is tangent to the circle.
            assert!((p.position - c).dot(&p.velocity).abs() < 1e-9);
        }
        // A turn to port: the centre lies to port of the bow, +Y.
        assert!(c.y > 0.0);
    }

    #[test]
    fn drift_is_measured_at_the_reference_point() {
        let p_ref = Vec3::new(-2.0, 0.0, 0.0);
        let turn = Turn::at_point(4.0, 0.1, 5.0, p_ref).unwrap();
        let pose = turn.pose(0.0);
        let v_ref = pose.rotation.inverse() * pose.point_velocity(&p_ref);
        assert!(((-v_ref.y).atan2(v_ref.x).to_degrees() - 5.0).abs() < 1e-12);
        assert!((v_ref.norm() - 4.0).abs() < 1e-12);
        assert!((turn.radius_of(&p_ref) - 40.0).abs() < 1e-12);
    }

    #[test]
    fn zero_yaw_rate_is_a_straight_run_with_drift() {
        let turn = Turn::new(2.0, 0.0, 10.0).unwrap();
        assert!(turn.centre().is_none() && turn.radius().is_infinite());
        let p = turn.pose(5.0);
        assert!((p.position - turn.body_velocity() * 5.0).norm() < 1e-12);
        assert!(Turn::from_radius(2.0, 0.0, 0.0).is_err());
        assert!(Turn::new(2.0, f64::NAN, 0.0).is_err());
    }
}
