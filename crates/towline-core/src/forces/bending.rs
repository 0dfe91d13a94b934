//! Optional bending stiffness EI (docs/theory.md; default 0 as in the paper).
//!
//! A discrete bending energy at each interior node, `E_i = (EI/l0) (1 − e_{i−1}·e_i)`, which for
//! small angles is `EI κ² l0 / 2` with curvature κ = θ/l0. Nodal forces are `−∂E/∂x`. The ends
//! are pinned (no end moment). The Jacobians leave bending out: the implicit integrator then
//! runs a modified Newton iteration, which still converges to the exact residual.

use super::axial::Segment;
use crate::Vec3;

/// Adds bending forces for bending stiffness `ei` (N·m²) and unstretched segment length `l0`.
pub fn add_forces(ei: f64, l0: f64, segments: &[Segment], forces: &mut [Vec3]) {
    if ei == 0.0 {
        return;
    }
    let k = ei / l0;
    for i in 1..segments.len() {
        let (ea, eb) = (segments[i - 1].unit, segments[i].unit);
        let (la, lb) = (segments[i - 1].length, segments[i].length);
        if la <= 0.0 || lb <= 0.0 {
            continue;
        }
        // ∂c/∂d_a = (I − e_a e_aᵀ) e_b / l_a and ∂c/∂d_b = (I − e_b e_bᵀ) e_a / l_b, c = e_a·e_b,
        // d_a = x_i − x_{i−1}, d_b = x_{i+1} − x_i.
        let c = ea.dot(&eb);
        let ga = (eb - ea * c) / la;
        let gb = (ea - eb * c) / lb;
        forces[i - 1] -= ga * k;
        forces[i] += (ga - gb) * k;
        forces[i + 1] += gb * k;
    }
}

/// Bending energy, J.
pub fn energy(ei: f64, l0: f64, segments: &[Segment]) -> f64 {
    (1..segments.len()).map(|i| ei / l0 * (1.0 - segments[i - 1].unit.dot(&segments[i].unit))).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forces_are_minus_the_energy_gradient() {
        let x = [Vec3::zeros(), Vec3::new(1.0, 0.1, 0.0), Vec3::new(2.0, 0.4, 0.2), Vec3::new(2.9, 0.3, 0.6)];
        let geom = |x: &[Vec3; 4]| {
            let mut s = [Segment::default(); 3];
            for j in 0..3 {
                let d = x[j + 1] - x[j];
                s[j].length = d.norm();
                s[j].unit = d / s[j].length;
            }
            s
        };
        let mut f = [Vec3::zeros(); 4];
        add_forces(2.0, 1.0, &geom(&x), &mut f);
        let h = 1e-6;
        for n in 0..4 {
            for d in 0..3 {
                let mut xp = x;
                xp[n][d] += h;
                let mut xm = x;
                xm[n][d] -= h;
                let g = (energy(2.0, 1.0, &geom(&xp)) - energy(2.0, 1.0, &geom(&xm))) / (2.0 * h);
                assert!((f[n][d] + g).abs() < 1e-6, "node {n} dim {d}");
            }
        }
    }
}
