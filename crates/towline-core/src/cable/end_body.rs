//! The towed body or buoy at the free end (docs/theory.md, the paper's Table 1).

use super::properties::non_negative;
use crate::error::TowlineError;

/// A towed body or buoy lumped at the last node.
///
/// Its drag acts per axis of the vehicle's body frame S (for `vehicle.model = "none"`, the
/// frame E): `F_k = ½ ρ Cd_k A_k |v_k| v_k` with `v` the fluid velocity relative to the body in
/// those axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EndBody {
    /// Mass, kg. Default 1e-4 (the paper's buoy).
    pub mass: f64,
    /// Displaced volume, m³. Default 1.5e-4.
    pub volume: f64,
    /// Added-mass coefficient on ρ·volume (isotropic). Default 0.5 (a sphere).
    pub added_mass: f64,
    /// Drag coefficients along the vehicle's x, y, z axes. Default [1, 1, 1].
    pub drag_coefficients: [f64; 3],
    /// Projected areas along the vehicle's x, y, z axes, m². Default 0.0034 each.
    pub drag_areas: [f64; 3],
}

impl Default for EndBody {
    fn default() -> Self {
        Self { mass: 1e-4, volume: 1.5e-4, added_mass: 0.5, drag_coefficients: [1.0; 3], drag_areas: [0.0034; 3] }
    }
}

impl EndBody {
    /// No body at all: the cable simply ends.
    pub fn none() -> Self {
        Self { mass: 0.0, volume: 0.0, added_mass: 0.0, drag_coefficients: [0.0; 3], drag_areas: [0.0; 3] }
    }

    /// Checks every field's physical range.
    pub fn validate(&self) -> Result<(), TowlineError> {
        non_negative("end_body.mass", self.mass)?;
        non_negative("end_body.volume", self.volume)?;
        non_negative("end_body.added_mass", self.added_mass)?;
        for c in self.drag_coefficients {
            non_negative("end_body.drag_coefficients", c)?;
        }
        for a in self.drag_areas {
            non_negative("end_body.drag_areas", a)?;
        }
        Ok(())
    }
}
