//! The towed body or buoy at the free end (docs/theory.md, the paper's Table 1).

use super::properties::non_negative;
use crate::error::TowlineError;

/// How the end body's drag depends on the relative velocity `w` in the vehicle's axes
/// (`end_body.drag_law`; docs/theory.md "End body").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DragLaw {
    /// `F_k = ½ ρ Cd_k A_k |w| w_k`: the drag of a bluff body (and of MoorDyn's points), along
    /// the relative velocity when the coefficients are equal. The default.
    #[default]
    Isotropic,
    /// `F_k = ½ ρ Cd_k A_k |w_k| w_k`: each axis on its own (a body whose axial and lateral drag
    /// come from different parts, e.g. a streamlined towfish). A buoy rising across a stream
    /// feels almost no vertical drag this way.
    PerAxis,
}

impl DragLaw {
    /// The scenario name.
    pub fn name(&self) -> &'static str {
        match self {
            DragLaw::Isotropic => "isotropic",
            DragLaw::PerAxis => "per-axis",
        }
    }
}

/// A towed body or buoy lumped at the last node.
///
/// Its drag acts in the axes of the vehicle's body frame S (for `vehicle.model = "none"`, the
/// frame E), with the relative fluid velocity `w` in those axes, by [`DragLaw`].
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
    /// The drag law. Default [`DragLaw::Isotropic`].
    pub drag_law: DragLaw,
}

impl Default for EndBody {
    fn default() -> Self {
        Self {
            mass: 1e-4,
            volume: 1.5e-4,
            added_mass: 0.5,
            drag_coefficients: [1.0; 3],
            drag_areas: [0.0034; 3],
            drag_law: DragLaw::default(),
        }
    }
}

impl EndBody {
    /// No body at all: the cable simply ends.
    pub fn none() -> Self {
        Self { mass: 0.0, volume: 0.0, added_mass: 0.0, drag_coefficients: [0.0; 3], drag_areas: [0.0; 3], drag_law: DragLaw::default() }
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
