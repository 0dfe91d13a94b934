//! Normal and tangential drag of the cable on the fluid velocity relative to each node
//! (docs/theory.md, as MoorDyn's line drag).
//!
//! With `v_r = u(x_i, t) − ẋ_i` split along the node tangent q into `v_t = (v_r·q) q` and
//! `v_n = v_r − v_t`, node i representing the unstretched length `l_i` gets
//! `½ ρ Cn d l_i |v_n| v_n + ½ ρ Ct π d l_i |v_t| v_t`.

use crate::cable::Cable;
use crate::{Mat3, Vec3};

/// Coefficients `½ ρ Cn d` and `½ ρ Ct π d` per unit length, kg/m².
#[derive(Debug, Clone, Copy)]
pub struct DragCoefficients {
    /// Normal: ½ ρ Cn d.
    pub normal: f64,
    /// Tangential: ½ ρ Ct π d.
    pub tangential: f64,
}

impl DragCoefficients {
    /// The coefficients of `cable` in water of density `density`.
    pub fn new(cable: &Cable, density: f64) -> Self {
        let p = &cable.properties;
        Self {
            normal: 0.5 * density * p.normal_drag * p.diameter,
            tangential: 0.5 * density * p.tangential_drag * std::f64::consts::PI * p.diameter,
        }
    }
}

/// Drag force on one node, N, for relative velocity `vr`, tangent `q` and length `li`.
#[inline]
pub fn node_drag(coef: DragCoefficients, li: f64, q: &Vec3, vr: &Vec3) -> Vec3 {
    let s = q.dot(vr);
    let vt = q * s;
    let vn = vr - vt;
    // |v_n|² = |v_r|² − s² for unit q: one square root per node.
    let vn_mag = (vr.norm_squared() - s * s).max(0.0).sqrt();
    vn * (coef.normal * li * vn_mag) + vt * (coef.tangential * li * s.abs())
}

/// ∂(drag)/∂v_r of one node at fixed tangent, kg/s. The node velocity derivative is its
/// negative. (Dependence on the tangent, i.e. on neighbour positions, is left out of the
/// Jacobians; the residuals stay exact, so only Newton's rate is affected.)
#[inline]
pub fn node_drag_derivative(coef: DragCoefficients, li: f64, q: &Vec3, vr: &Vec3) -> Mat3 {
    let qq = q * q.transpose();
    let vt_mag = q.dot(vr).abs();
    let vn = vr - q * q.dot(vr);
    let vn_mag = vn.norm();
    let mut d = qq * (2.0 * coef.tangential * li * vt_mag);
    if vn_mag > 0.0 {
        d += ((Mat3::identity() - qq) * vn_mag + vn * vn.transpose() / vn_mag) * (coef.normal * li);
    }
    d
}

/// ∂(drag)/∂q of one node at fixed relative velocity, N (per unit change of the tangent).
/// With `s = q·v_r`, `∂v_t/∂q = s I + q v_rᵀ = −∂v_n/∂q` and `∂(|a| a)/∂a = |a| I + a aᵀ/|a|`.
#[inline]
pub fn node_drag_tangent_derivative(coef: DragCoefficients, li: f64, q: &Vec3, vr: &Vec3) -> Mat3 {
    let s = q.dot(vr);
    let dvt = Mat3::identity() * s + q * vr.transpose();
    let vt = q * s;
    let vn = vr - vt;
    let quad = |a: &Vec3| {
        let m = a.norm();
        if m > 0.0 {
            Mat3::identity() * m + a * a.transpose() / m
        } else {
            Mat3::zeros()
        }
    };
    (quad(&vt) * (coef.tangential * li) - quad(&vn) * (coef.normal * li)) * dvt
}

/// Work rate of drag on a node (W): force · node velocity.
pub fn power(drag: &Vec3, velocity: &Vec3) -> f64 {
    drag.dot(velocity)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{CableProperties, EndBody, EndCondition};

    #[test]
    fn drag_opposes_relative_motion_and_has_the_textbook_magnitudes() {
        let cable = Cable::new(CableProperties::default(), EndBody::default(), 60, EndCondition::Free).unwrap();
        let c = DragCoefficients::new(&cable, 1024.0);
        let q = Vec3::new(1.0, 0.0, 0.0);
        // Cross flow: ½ ρ Cn d l U².
        let f = node_drag(c, 0.1, &q, &Vec3::new(0.0, 0.0, 2.0));
        assert!((f.z - 0.5 * 1024.0 * 1.8 * 0.01 * 0.1 * 4.0).abs() < 1e-12);
        // Axial flow: ½ ρ Ct π d l U².
        let f = node_drag(c, 0.1, &q, &Vec3::new(-3.0, 0.0, 0.0));
        assert!((f.x + 0.5 * 1024.0 * 0.025 * std::f64::consts::PI * 0.01 * 0.1 * 9.0).abs() < 1e-12);
        // Any direction: the force has a positive component along the relative velocity.
        for vr in [Vec3::new(1.0, 2.0, -0.5), Vec3::new(-0.3, 0.1, 0.9)] {
            assert!(node_drag(c, 0.1, &q, &vr).dot(&vr) > 0.0);
        }
    }

    #[test]
    fn derivative_matches_finite_differences() {
        let cable = Cable::new(CableProperties::default(), EndBody::default(), 60, EndCondition::Free).unwrap();
        let c = DragCoefficients::new(&cable, 1024.0);
        let q = Vec3::new(0.6, 0.0, 0.8);
        let vr = Vec3::new(1.0, -0.4, 0.3);
        let d = node_drag_derivative(c, 0.1, &q, &vr);
        let h = 1e-7;
        for k in 0..3 {
            let mut p = vr;
            p[k] += h;
            let mut m = vr;
            m[k] -= h;
            let fd = (node_drag(c, 0.1, &q, &p) - node_drag(c, 0.1, &q, &m)) / (2.0 * h);
            for r in 0..3 {
                assert!((d[(r, k)] - fd[r]).abs() < 1e-6);
            }
        }
    }
}
