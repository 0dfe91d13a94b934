//! The line type: the continuous properties of the cable (docs/theory.md, the paper's Table 1).

use crate::error::TowlineError;

/// Internal (Rayleigh-type) axial damping of each segment: a force `BA · dε/dt` along the
/// segment while it is taut, ε the strain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InternalDamping {
    /// Damping ratio ζ; the coefficient is `BA = ζ · l0 · √(EA · m')` in N·s, the same
    /// convention as MoorDyn's negative `BA/-zeta` so that numbers carry over between the two.
    Ratio(f64),
    /// The coefficient BA itself, N·s (force per unit strain rate).
    Coefficient(f64),
}

/// Properties of the cable per unit length (docs/scenario.md `[cable]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableProperties {
    /// Unstretched length L, m. Default 6.0 (the paper's long cable).
    pub length: f64,
    /// Hydrodynamic and volume diameter d, m. Default 0.01.
    pub diameter: f64,
    /// Mass per unit unstretched length m', kg/m. Default 0.0628.
    pub mass_per_length: f64,
    /// Axial stiffness EA, N. Default 110e3.
    pub axial_stiffness: f64,
    /// Bending stiffness EI, N·m². Default 0 (the paper neglects it).
    pub bending_stiffness: f64,
    /// Normal drag coefficient Cn on the projected area d·l. Default 1.8.
    pub normal_drag: f64,
    /// Tangential drag coefficient Ct on the wetted surface π·d·l (as MoorDyn). Default 0.025.
    pub tangential_drag: f64,
    /// Normal added-mass coefficient Ca_n. Default 1.0.
    pub normal_added_mass: f64,
    /// Tangential added-mass coefficient Ca_t. Default 0.0.
    pub tangential_added_mass: f64,
    /// Internal axial damping. Default ζ = 1 (critically damped segments).
    pub internal_damping: InternalDamping,
}

impl Default for CableProperties {
    fn default() -> Self {
        Self {
            length: 6.0,
            diameter: 0.01,
            mass_per_length: 0.0628,
            axial_stiffness: 110e3,
            bending_stiffness: 0.0,
            normal_drag: 1.8,
            tangential_drag: 0.025,
            normal_added_mass: 1.0,
            tangential_added_mass: 0.0,
            internal_damping: InternalDamping::Ratio(1.0),
        }
    }
}

impl CableProperties {
    /// Cross-section area A = π d²/4, m².
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.diameter * self.diameter / 4.0
    }

    /// Checks every field's physical range.
    pub fn validate(&self) -> Result<(), TowlineError> {
        positive("cable.length", self.length)?;
        positive("cable.diameter", self.diameter)?;
        positive("cable.mass_per_length", self.mass_per_length)?;
        positive("cable.axial_stiffness", self.axial_stiffness)?;
        non_negative("cable.bending_stiffness", self.bending_stiffness)?;
        non_negative("cable.normal_drag", self.normal_drag)?;
        non_negative("cable.tangential_drag", self.tangential_drag)?;
        non_negative("cable.normal_added_mass", self.normal_added_mass)?;
        non_negative("cable.tangential_added_mass", self.tangential_added_mass)?;
        match self.internal_damping {
            InternalDamping::Ratio(z) => non_negative("cable.damping_ratio", z),
            InternalDamping::Coefficient(c) => non_negative("cable.internal_damping", c),
        }
    }
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), TowlineError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(TowlineError::InvalidParameter { name, value, rule: "must be a finite number > 0" })
    }
}

pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), TowlineError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(TowlineError::InvalidParameter { name, value, rule: "must be a finite number >= 0" })
    }
}
