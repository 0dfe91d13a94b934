//! The vehicle's state relative to the water: what a flow field is computed for.

use towline_core::kinematics::Pose;
use towline_core::onset::Onset;
use towline_core::Vec3;
use towline_flow::vehicle_flow::{state_vector, StateVector};

/// The SUBOFF hull length, m: scales the body rates in state vectors (docs/theory.md).
pub const STATE_LENGTH: f64 = 4.356;

/// A vehicle's state relative to the water, in its body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleState {
    /// Velocity of the body origin relative to the water, body frame, m/s.
    pub velocity: Vec3,
    /// Body rates (p, q, r), rad/s.
    pub rates: Vec3,
    /// Rudder deflection, rad (positive turns to port).
    pub rudder: f64,
}

impl VehicleState {
    /// The state of `pose` in water moving at `current` (frame E), with `rudder` (rad).
    pub fn of_pose(pose: &Pose, current: &Vec3, rudder: f64) -> Self {
        let inv = pose.rotation.inverse();
        Self { velocity: inv * (pose.velocity - current), rates: inv * pose.angular_velocity, rudder }
    }

    /// The undisturbed flow relative to the body in this state.
    pub fn onset(&self) -> Onset {
        Onset::new(self.velocity, self.rates)
    }

    /// The state as a vector for interpolation (rates times [`STATE_LENGTH`]).
    pub fn vector(&self) -> StateVector {
        state_vector(&self.velocity, &self.rates, STATE_LENGTH)
    }

    /// Rounded to 1e-9 m/s and rad/s: states that are equal but for round-off in the
    /// kinematics share one key, and so one flow field.
    pub fn quantized(&self) -> Self {
        let q = |x: f64| (x * 1e9).round() / 1e9 + 0.0;
        let v = |a: &Vec3| Vec3::new(q(a.x), q(a.y), q(a.z));
        Self { velocity: v(&self.velocity), rates: v(&self.rates), rudder: q(self.rudder) }
    }

    /// A key that names the (quantized) state exactly.
    pub fn key(&self) -> String {
        let s = self.quantized();
        format!("{:?}|{:?}|{:?}", s.velocity.as_slice(), s.rates.as_slice(), s.rudder)
    }

    /// The distance between two states in the state-vector metric, m/s.
    pub fn distance(&self, other: &Self) -> f64 {
        let (a, b) = (self.vector(), other.vector());
        a.iter().zip(&b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
    }
}
