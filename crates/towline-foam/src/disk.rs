//! The propeller as an actuator disk: v1912's `actuationDiskSource` and the choice of its
//! coefficients so that the disk delivers a given thrust.
//!
//! # What v1912 applies
//!
//! With `a = 1 − Cp/Ct`, the reference velocity `U₀` sampled in the cell containing
//! `upstreamPoint` and `E = diag(diskDir)` (unit vector), v1912 spreads over the disk cells, in
//! proportion to their volumes, the kinematic force of magnitude
//!
//! ```text
//! T/ρ = 2 A |U₀| |E·U₀| a (1 − a)           (m⁴/s²; = 2 A U₀² a(1 − a) for U₀ along the axis)
//! ```
//!
//! the 1-D momentum-theory thrust. The total does not depend on how many cells the disk has.
//!
//! **Sign (measured).** `diskDir` is the direction of the thrust *on the vehicle*: the disk
//! pushes the fluid along −diskDir. In the body frame the onset flows toward −x, so a
//! propeller is `diskDir (1 0 0)` and towline writes that. Measured on a 23k-cell AFF-8 case at
//! 4 m/s with T = 200 N: with `(1 0 0)` the axial velocity 1 D behind the tail went from
//! −3.32 m/s (no disk) to −3.96 m/s (a jet) and the hull's resistance rose from 325 N to 347 N
//! (thrust deduction); with `(−1 0 0)` it fell to −2.43 m/s (a turbine). The note's case, with
//! the flow toward +x, needed `(−1 0 0)` for a jet: the same rule.
//!
//! **Magnitude (measured).** In a 4 m × 2 m × 2 m slip-walled channel at −4 m/s, the momentum
//! balance over the channel, ∮ u (u·n) dA + ∮ p n dA, gave a disk force of −0.195 m⁴/s² × ρ
//! = −200 N for a disk designed here for 200 N.
//!
//! # Coefficients for a thrust T
//!
//! towline places `upstreamPoint` in the undisturbed stream half a hull length ahead of the nose
//! (x = +L/2 on the axis, where the body's potential-flow slow-down is below 1 %), so
//! `U₀ ≈ u∞` there, known in advance. Then
//!
//! ```text
//! a(1 − a) = T / (2 ρ A |U₀| |U₀ₓ|),   a = (1 − √(1 − 4 a(1 − a))) / 2   (a ≤ ½)
//! Ct = 4 a (1 − a),   Cp = 4 a (1 − a)²   (so Cp/Ct = 1 − a)
//! ```
//!
//! Ct and Cp are then the usual thrust and power coefficients on ½ρA U₀² and ½ρA U₀³.
//! Momentum theory caps the thrust at `Ct = 1`, `T_max = ½ ρ A U₀²` (a = ½): a larger T is
//! an error. A zero thrust writes no disk.

use crate::error::{FoamError, Result};
use towline_core::onset::Onset;
use towline_core::Vec3;
use towline_vehicle::geometry::suboff::hull;

/// The stern propeller, modelled as an actuator disk (`actuationDiskSource`, see
/// [`crate::disk`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Propeller {
    /// Disk centre on the hull axis, body-frame x, m. Default: the propeller plane
    /// x/L = 0.978, i.e. x = −0.978 · 4.356 = −4.260 m (the aft perpendicular).
    pub centre_x: f64,
    /// Disk diameter, m. Default 0.262 m (INSEAN E1619, the SUBOFF self-propulsion propeller).
    pub diameter: f64,
    /// Thrust, N. The caller computes it, e.g. from the built-in model's resistance R and a
    /// thrust deduction t: `T = R / (1 − t)`.
    pub thrust: f64,
}

impl Propeller {
    /// The default propeller (plane x/L = 0.978, D = 0.262 m) with a given thrust, N.
    pub fn with_thrust(thrust: f64) -> Self {
        Self { centre_x: -hull::AFT_PERPENDICULAR, diameter: 0.262, thrust }
    }

    /// Disk area π D²/4, m².
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.diameter * self.diameter / 4.0
    }
}

/// The disk as written to `constant/fvOptions` and `system/topoSetDict`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorDisk {
    /// Disk centre, body frame, m.
    pub centre: Vec3,
    /// Diameter, m.
    pub diameter: f64,
    /// Axial thickness of the cell set (a cylinder of the disk's radius), m.
    pub thickness: f64,
    /// Disk area π D²/4, m².
    pub area: f64,
    /// `diskDir`, unit: the thrust's direction on the vehicle, (1, 0, 0) (module docs).
    pub direction: Vec3,
    /// Reference point for U₀, body frame, m.
    pub upstream_point: Vec3,
    /// Onset speed |U₀| expected at the reference point, m/s.
    pub reference_speed: f64,
    /// Axial induction factor a.
    pub induction: f64,
    /// Thrust coefficient Ct = 4a(1 − a).
    pub ct: f64,
    /// Power coefficient Cp = 4a(1 − a)².
    pub cp: f64,
    /// Design thrust, N.
    pub thrust: f64,
}

impl ActuatorDisk {
    /// Name of the cell set and cell zone.
    pub const SET: &'static str = "propellerDisk";

    /// Chooses the disk's coefficients for the propeller's thrust (module docs). Errors when the
    /// thrust exceeds momentum theory's limit. The disk thickness is set later from the mesh
    /// size ([`Self::with_thickness`]); the default here is 0.05 D.
    pub fn design(p: &Propeller, onset: &Onset, density: f64) -> Result<Self> {
        let upstream_point = Vec3::new(0.5 * hull::LENGTH, 0.0, 0.0);
        let u0 = onset.at(&upstream_point);
        let (speed, ux) = (u0.norm(), u0.x.abs());
        let area = p.area();
        let q = p.thrust / (2.0 * density * area * speed * ux);
        if !(0.0..=0.25).contains(&q) {
            return Err(FoamError::spec(
                "propeller.thrust",
                format!("{} N", p.thrust),
                format!("at most ½ρA U₀² = {:.1} N for momentum theory (Ct ≤ 1)", 0.5 * density * area * speed * ux),
            ));
        }
        let a = 0.5 * (1.0 - (1.0 - 4.0 * q).max(0.0).sqrt());
        Ok(Self {
            centre: Vec3::new(p.centre_x, 0.0, 0.0),
            diameter: p.diameter,
            thickness: 0.05 * p.diameter,
            area,
            direction: Vec3::new(1.0, 0.0, 0.0),
            upstream_point,
            reference_speed: speed,
            induction: a,
            ct: 4.0 * a * (1.0 - a),
            cp: 4.0 * a * (1.0 - a) * (1.0 - a),
            thrust: p.thrust,
        })
    }

    /// The same disk with another axial thickness, m.
    pub fn with_thickness(self, thickness: f64) -> Self {
        Self { thickness, ..self }
    }

    /// The thrust v1912 applies, N, for a reference velocity `u0` (m/s): `2ρA|U₀||U₀ₓ|a(1−a)`.
    pub fn applied_thrust(&self, u0: &Vec3, density: f64) -> f64 {
        let a = 1.0 - self.cp / self.ct;
        2.0 * density * self.area * u0.norm() * (self.direction.x * u0.x).abs() * a * (1.0 - a)
    }

    /// End points of the disk's cell-set cylinder (forward, aft), m.
    pub fn cylinder(&self) -> (Vec3, Vec3) {
        let h = Vec3::new(0.5 * self.thickness, 0.0, 0.0);
        (self.centre + h, self.centre - h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_reproduce_the_thrust() {
        let onset = Onset::new(Vec3::new(4.0, 0.0, 0.0), Vec3::zeros());
        let p = Propeller::with_thrust(180.0);
        let d = ActuatorDisk::design(&p, &onset, 1024.0).unwrap();
        let t = d.applied_thrust(&onset.at(&d.upstream_point), 1024.0);
        assert!((t - 180.0).abs() < 1e-9, "{t}");
        assert!((d.cp / d.ct - (1.0 - d.induction)).abs() < 1e-12);
        assert!(d.induction > 0.0 && d.induction < 0.5);
        // T = Ct ½ρA U².
        assert!((d.ct * 0.5 * 1024.0 * d.area * 16.0 - 180.0).abs() < 1e-9);
    }

    #[test]
    fn thrust_beyond_momentum_theory_is_an_error() {
        let onset = Onset::new(Vec3::new(1.0, 0.0, 0.0), Vec3::zeros());
        let p = Propeller::with_thrust(100.0);
        assert!(matches!(ActuatorDisk::design(&p, &onset, 1024.0), Err(FoamError::InvalidSpec { field: "propeller.thrust", .. })));
        let zero = ActuatorDisk::design(&Propeller::with_thrust(0.0), &onset, 1024.0).unwrap();
        assert_eq!(zero.induction, 0.0);
    }
}
