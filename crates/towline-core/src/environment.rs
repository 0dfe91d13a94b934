//! The surrounding water and gravity.

use crate::Vec3;

/// Properties of the water and gravity (docs/scenario.md `[environment]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Environment {
    /// Water density ρ, kg/m³. Default 1024 (sea water, the paper's Table 1).
    pub density: f64,
    /// Gravitational acceleration g, m/s². Gravity acts along −Z. Default 9.81.
    pub gravity: f64,
    /// Kinematic viscosity ν, m²/s. Default 1.05e-6 (used by flow models, not by the cable).
    pub kinematic_viscosity: f64,
}

impl Default for Environment {
    fn default() -> Self {
        Self { density: 1024.0, gravity: 9.81, kinematic_viscosity: 1.05e-6 }
    }
}

impl Environment {
    /// Gravity vector in frame E (m/s²).
    pub fn gravity_vector(&self) -> Vec3 {
        Vec3::new(0.0, 0.0, -self.gravity)
    }
}
