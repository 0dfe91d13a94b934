//! The frame an imported file's coordinates and velocities are given in, and its map onto the
//! body frame of docs/theory.md (x forward toward the bow, y to port, z up, origin at the nose; velocity
//! of the fluid relative to the body).
//!
//! A file point `x_f` (file length units) and a file velocity `u_f` (m/s) map to the body frame as
//!
//! ```text
//! x_b = origin + s · A x_f          A = [e_x e_y e_z]  (the file axes in body components)
//! u_b = A u_f                       (+ onset(x_b) when the file holds absolute velocities)
//! ```
//!
//! where `s` is the length scale (m per file unit). An *absolute* velocity is the fluid velocity in
//! a non-rotating frame in which the far water is at rest; the velocity relative to the body is
//! then `u_abs − V − Ω × x_b = u_abs + onset(x_b)`, with the fallback [`Onset`] of the import.
//!
//! Presets:
//! - `body`: the identity (cases that towline writes itself).
//! - `suboff-report`: the SUBOFF report's axes (Groves, Huang & Chang 1989): x aft from the nose,
//!   y up, and, to be right-handed, z = x × y = (−x_b) × z_b = +y_b, i.e. to port. Origin at the
//!   nose. So `x_b = −x_f`, `y_b = z_f`, `z_b = y_f`.
//!
//! [`Onset`]: towline_flow::body_frame::Onset

use crate::error::{ImportError, Result};
use towline_core::Vec3;

/// Whether a file's velocities are relative to the body or absolute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VelocityReference {
    /// Velocity of the fluid relative to the body (the default; what a CFD run in the body frame
    /// with an inflow boundary stores).
    #[default]
    Relative,
    /// Fluid velocity in a non-rotating frame in which the undisturbed water is at rest;
    /// converted on load by adding the fallback onset `−V − Ω × x`.
    Absolute,
}

/// How an imported file's axes, origin, units and velocity reference relate to the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameConvention {
    /// The file's origin, expressed in the body frame, m. Default `(0, 0, 0)` (the nose).
    pub origin: Vec3,
    /// The file's x, y and z unit axes in body-frame components; orthonormal (a mirrored, i.e.
    /// left-handed, set is allowed). Default: the body axes.
    pub axes: [Vec3; 3],
    /// Metres per file length unit (1 for m, 0.001 for mm). Default 1. Velocities are always m/s.
    pub length_scale: f64,
    /// Whether stored velocities are relative to the body or absolute. Default relative.
    pub velocity: VelocityReference,
}

impl Default for FrameConvention {
    fn default() -> Self {
        Self::body()
    }
}

impl FrameConvention {
    /// The body frame itself (identity).
    pub fn body() -> Self {
        Self { origin: Vec3::zeros(), axes: [Vec3::x(), Vec3::y(), Vec3::z()], length_scale: 1.0, velocity: VelocityReference::Relative }
    }

    /// The SUBOFF report's frame: x aft from the nose, y up, z to port (right-handed), metres,
    /// velocity relative to the body.
    pub fn suboff_report() -> Self {
        Self { axes: [-Vec3::x(), Vec3::z(), Vec3::y()], ..Self::body() }
    }

    /// A preset by name: `"body"` or `"suboff-report"`.
    pub fn preset(name: &str) -> Result<Self> {
        match name.trim().to_ascii_lowercase().as_str() {
            "body" => Ok(Self::body()),
            "suboff-report" => Ok(Self::suboff_report()),
            other => Err(ImportError::Frame(format!("unknown frame preset '{other}' (known: body, suboff-report)"))),
        }
    }

    /// A general convention, validated: the axes must be unit length and mutually orthogonal
    /// (to 1e-6) and the length scale finite and positive.
    pub fn new(origin: Vec3, axes: [Vec3; 3], length_scale: f64, velocity: VelocityReference) -> Result<Self> {
        let f = Self { origin, axes, length_scale, velocity };
        f.validate()?;
        Ok(f)
    }

    /// Checks the invariants documented on [`FrameConvention::new`].
    pub fn validate(&self) -> Result<()> {
        if !(self.length_scale.is_finite() && self.length_scale > 0.0) {
            return Err(ImportError::Frame(format!("length scale must be finite and positive, got {}", self.length_scale)));
        }
        if !self.origin.iter().all(|c| c.is_finite()) {
            return Err(ImportError::Frame(format!("origin must be finite, got {:?}", self.origin.as_slice())));
        }
        let names = ["x", "y", "z"];
        for (i, a) in self.axes.iter().enumerate() {
            if !a.iter().all(|c| c.is_finite()) || (a.norm() - 1.0).abs() > 1e-6 {
                return Err(ImportError::Frame(format!(
                    "file {} axis {:?} is not a unit vector (length {})",
                    names[i],
                    a.as_slice(),
                    a.norm()
                )));
            }
            for j in i + 1..3 {
                let d = a.dot(&self.axes[j]);
                if d.abs() > 1e-6 {
                    return Err(ImportError::Frame(format!(
                        "file {} and {} axes are not orthogonal (dot product {d})",
                        names[i], names[j]
                    )));
                }
            }
        }
        Ok(())
    }

    /// The rotation `A` whose columns are the file axes in body components.
    pub fn rotation(&self) -> nalgebra::Matrix3<f64> {
        nalgebra::Matrix3::from_columns(&self.axes)
    }

    /// Whether this is the identity map with relative velocities.
    pub fn is_identity(&self) -> bool {
        *self == Self::body()
    }

    /// A file point (file length units) in the body frame (m).
    #[inline]
    pub fn position_to_body(&self, p: &Vec3) -> Vec3 {
        self.origin + self.rotation() * p * self.length_scale
    }

    /// A body-frame point (m) in file coordinates (file length units).
    #[inline]
    pub fn position_to_file(&self, p: &Vec3) -> Vec3 {
        self.rotation().transpose() * (p - self.origin) / self.length_scale
    }

    /// A file vector (a velocity, m/s) in body components, without the absolute-to-relative shift.
    #[inline]
    pub fn vector_to_body(&self, v: &Vec3) -> Vec3 {
        self.rotation() * v
    }

    /// When every file axis is a body axis up to sign, `Some([(body axis, sign); 3])` for the file
    /// x, y, z axes; `None` for a general rotation. Gridded data stay rectilinear only in the first
    /// case.
    pub fn axis_permutation(&self) -> Option<[(usize, f64); 3]> {
        let mut out = [(0usize, 1.0f64); 3];
        let mut used = [false; 3];
        for (i, a) in self.axes.iter().enumerate() {
            let k = (0..3).find(|&k| (a[k].abs() - 1.0).abs() < 1e-12)?;
            if used[k] {
                return None;
            }
            used[k] = true;
            out[i] = (k, a[k].signum());
        }
        Some(out)
    }
}

impl std::str::FromStr for FrameConvention {
    type Err = ImportError;
    fn from_str(s: &str) -> Result<Self> {
        Self::preset(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suboff_report_frame_is_right_handed_and_maps_aft_to_minus_x() {
        let f = FrameConvention::suboff_report();
        f.validate().unwrap();
        assert!((f.rotation().determinant() - 1.0).abs() < 1e-15);
        // A point 1 m aft of the nose, 0.2 m up and 0.1 m to port in the report's axes.
        let p = f.position_to_body(&Vec3::new(1.0, 0.2, 0.1));
        assert!((p - Vec3::new(-1.0, 0.1, 0.2)).norm() < 1e-15);
        // A stream flowing aft (+x_f) at 4 m/s is −x in the body frame.
        assert!((f.vector_to_body(&Vec3::new(4.0, 0.0, 0.0)) - Vec3::new(-4.0, 0.0, 0.0)).norm() < 1e-15);
        assert_eq!(f.axis_permutation(), Some([(0, -1.0), (2, 1.0), (1, 1.0)]));
    }

    #[test]
    fn general_frame_round_trips_and_is_validated() {
        let c = std::f64::consts::FRAC_1_SQRT_2;
        let f = FrameConvention::new(
            Vec3::new(-2.0, 0.0, 0.3),
            [Vec3::new(c, c, 0.0), Vec3::new(-c, c, 0.0), Vec3::z()],
            0.001,
            VelocityReference::Absolute,
        )
        .unwrap();
        let p = Vec3::new(100.0, -250.0, 40.0);
        assert!((f.position_to_file(&f.position_to_body(&p)) - p).norm() < 1e-9);
        assert!(f.axis_permutation().is_none());
        assert!(FrameConvention::new(Vec3::zeros(), [Vec3::x(), Vec3::x(), Vec3::z()], 1.0, VelocityReference::Relative).is_err());
        assert!(FrameConvention::new(Vec3::zeros(), [Vec3::x() * 2.0, Vec3::y(), Vec3::z()], 1.0, VelocityReference::Relative).is_err());
        assert!(FrameConvention::new(Vec3::zeros(), [Vec3::x(), Vec3::y(), Vec3::z()], 0.0, VelocityReference::Relative).is_err());
        assert!("nonsense".parse::<FrameConvention>().is_err());
        assert_eq!("SUBOFF-report".parse::<FrameConvention>().unwrap(), FrameConvention::suboff_report());
    }
}
