//! Axial tension with internal damping (docs/theory.md).
//!
//! Segment j joins nodes j and j+1. With `l_j` its stretched length, `e_j` its unit direction
//! and ε = (l_j − l0)/l0: `T_j = EA ε + φ(ε) BA dε/dt` while ε > 0, and 0 when the segment is
//! slack (a cable cannot push, and a slack cable has no axial resistance to damp).
//!
//! The damping switches on over a tiny strain band, `φ(ε) = min(ε/ε_d, 1)` with
//! ε_d = [`DAMPING_ONSET_STRAIN`] = 1e-6, so that the force stays continuous when a snapping
//! segment goes taut (a jump of `BA dε/dt` there would leave Newton's method in the implicit
//! integrator nothing to converge to). The band carries a tension of at most `EA · 1e-6`
//! (0.11 N for the paper's cable).
//! The force `T_j e_j` pulls node j toward node j+1 and node j+1 back.

use crate::blocktri::BlockTridiagonal;
use crate::cable::Cable;
use crate::{Mat3, Vec3};

/// Strain over which internal damping switches on, dimensionless (module docs).
pub const DAMPING_ONSET_STRAIN: f64 = 1e-6;

/// Geometry and force of one segment.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Segment {
    /// Unit direction from node j to node j+1.
    pub unit: Vec3,
    /// Stretched length, m.
    pub length: f64,
    /// Rate of change of the length, m/s.
    pub rate: f64,
    /// Elastic tension EA ε (0 when slack), N.
    pub tension: f64,
    /// Total axial force: elastic tension plus internal damping, N.
    pub force: f64,
}

/// Computes every segment's geometry and axial force from node positions and velocities.
pub fn update_segments(cable: &Cable, x: &[Vec3], v: &[Vec3], segments: &mut [Segment]) {
    let l0 = cable.segment_length;
    let inv_l0 = 1.0 / l0;
    let ea = cable.properties.axial_stiffness;
    let ba_per_l0 = cable.damping_coefficient * inv_l0;
    let inv_onset = 1.0 / DAMPING_ONSET_STRAIN;
    for (j, seg) in segments.iter_mut().enumerate() {
        let d = x[j + 1] - x[j];
        let length = d.norm();
        let unit = if length > 0.0 { d * (1.0 / length) } else { Vec3::zeros() };
        let rate = unit.dot(&(v[j + 1] - v[j]));
        let strain = (length - l0) * inv_l0;
        let (tension, force) = if strain > 0.0 {
            let t = ea * strain;
            (t, t + ba_per_l0 * rate * (strain * inv_onset).min(1.0))
        } else {
            (0.0, 0.0)
        };
        *seg = Segment { unit, length, rate, tension, force };
    }
}

/// Adds the axial forces of all segments to the nodal forces.
pub fn add_forces(segments: &[Segment], forces: &mut [Vec3]) {
    for (j, seg) in segments.iter().enumerate() {
        let f = seg.force * seg.unit;
        forces[j] += f;
        forces[j + 1] -= f;
    }
}

/// Adds the axial forces' derivatives to `k` (∂F/∂x) and `c` (∂F/∂v).
pub fn add_jacobian(cable: &Cable, v: &[Vec3], segments: &[Segment], k: &mut BlockTridiagonal, c: &mut BlockTridiagonal) {
    let l0 = cable.segment_length;
    let ea = cable.properties.axial_stiffness;
    let ba = cable.damping_coefficient;
    for (j, seg) in segments.iter().enumerate() {
        if seg.tension <= 0.0 || seg.length <= 0.0 {
            continue;
        }
        let e = seg.unit;
        let transverse = Mat3::identity() - e * e.transpose();
        let dv = v[j + 1] - v[j];
        let strain = seg.length / l0 - 1.0;
        let (phi, dphi) =
            if strain < DAMPING_ONSET_STRAIN { (strain / DAMPING_ONSET_STRAIN, 1.0 / DAMPING_ONSET_STRAIN) } else { (1.0, 0.0) };
        // ∂(S e)/∂x_{j+1} = e (∂S/∂x_{j+1})ᵀ + S (I − e eᵀ)/l, with
        // ∂S/∂x_{j+1} = (EA/l0) e + (BA/l0) [φ (I − e eᵀ) Δv / l + φ' (dl/dt) e / l0].
        let ds_dx = e * (ea / l0 + ba * seg.rate * dphi / (l0 * l0)) + transverse * dv * (ba * phi / (l0 * seg.length));
        let kb = e * ds_dx.transpose() + transverse * (seg.force / seg.length);
        let cb = e * e.transpose() * (ba * phi / l0);
        // Node j gets +S e, node j+1 gets −S e.
        k.diag[j] -= kb;
        k.upper[j] += kb;
        k.lower[j] += kb;
        k.diag[j + 1] -= kb;
        c.diag[j] -= cb;
        c.upper[j] += cb;
        c.lower[j] += cb;
        c.diag[j + 1] -= cb;
    }
}

/// Elastic energy stored in the segments, J: Σ ½ (EA/l0) (l − l0)² over taut segments.
pub fn elastic_energy(cable: &Cable, segments: &[Segment]) -> f64 {
    let l0 = cable.segment_length;
    let k = cable.segment_stiffness();
    segments.iter().map(|s| if s.length > l0 { 0.5 * k * (s.length - l0).powi(2) } else { 0.0 }).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{CableProperties, EndBody, EndCondition, InternalDamping};

    fn cable() -> Cable {
        let props = CableProperties { length: 2.0, internal_damping: InternalDamping::Coefficient(3.0), ..Default::default() };
        Cable::new(props, EndBody::default(), 2, EndCondition::Free).unwrap()
    }

    #[test]
    fn slack_segment_carries_no_force() {
        let c = cable();
        let x = [Vec3::zeros(), Vec3::new(0.5, 0.0, 0.0), Vec3::new(1.6, 0.0, 0.0)];
        let v = [Vec3::zeros(), Vec3::new(-1.0, 0.0, 0.0), Vec3::zeros()];
        let mut s = [Segment::default(); 2];
        update_segments(&c, &x, &v, &mut s);
        assert_eq!(s[0].force, 0.0);
        assert_eq!(s[0].tension, 0.0);
        assert!(s[1].tension > 0.0);
        assert!((s[1].tension - 110e3 * 0.1).abs() < 1e-6);
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let c = cable();
        let x = [Vec3::zeros(), Vec3::new(0.9, 0.5, 0.1), Vec3::new(1.8, 0.9, -0.3)];
        let v = [Vec3::zeros(), Vec3::new(0.1, -0.2, 0.3), Vec3::new(-0.3, 0.1, 0.2)];
        let forces = |x: &[Vec3], v: &[Vec3]| {
            let mut s = [Segment::default(); 2];
            update_segments(&c, x, v, &mut s);
            let mut f = [Vec3::zeros(); 3];
            add_forces(&s, &mut f);
            f
        };
        let mut s = [Segment::default(); 2];
        update_segments(&c, &x, &v, &mut s);
        let mut k = BlockTridiagonal::zeros(3);
        let mut cm = BlockTridiagonal::zeros(3);
        add_jacobian(&c, &v, &s, &mut k, &mut cm);
        let h = 1e-7;
        for node in 0..3 {
            for dim in 0..3 {
                let mut xp = x;
                xp[node][dim] += h;
                let mut xm = x;
                xm[node][dim] -= h;
                let (fp, fm) = (forces(&xp, &v), forces(&xm, &v));
                let mut vp = v;
                vp[node][dim] += h;
                let mut vm = v;
                vm[node][dim] -= h;
                let (gp, gm) = (forces(&x, &vp), forces(&x, &vm));
                for row in 0..3 {
                    let block = |m: &BlockTridiagonal| {
                        if row == node {
                            Some(m.diag[row])
                        } else if node == row + 1 {
                            Some(m.upper[row])
                        } else if row == node + 1 {
                            Some(m.lower[node])
                        } else {
                            None
                        }
                    };
                    let fd = (fp[row] - fm[row]) / (2.0 * h);
                    let gd = (gp[row] - gm[row]) / (2.0 * h);
                    match (block(&k), block(&cm)) {
                        (Some(kb), Some(cb)) => {
                            for r in 0..3 {
                                assert!((kb[(r, dim)] - fd[r]).abs() < 1e-3 * (1.0 + fd[r].abs()), "K row {row} node {node}");
                                assert!((cb[(r, dim)] - gd[r]).abs() < 1e-5 * (1.0 + gd[r].abs()), "C row {row} node {node}");
                            }
                        }
                        _ => assert!(fd.norm() < 1e-6 && gd.norm() < 1e-6),
                    }
                }
            }
        }
    }
}
