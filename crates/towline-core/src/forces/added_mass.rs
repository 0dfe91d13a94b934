//! Node mass matrices with added mass (docs/theory.md, the paper's `(M + M_a) V̇ = G + B + T + D`).
//!
//! `M_i = m_i I + ρ A l_i [Ca_n (I − q qᵀ) + Ca_t q qᵀ] (+ ρ V Ca_body I at node N)`, stored as
//! `M_i = a_i I + b_i q qᵀ`, whose inverse is `(I − b/(a+b) q qᵀ)/a`. The fluid's own
//! acceleration (Froude–Krylov) is neglected, as in the paper and MoorDyn.

use crate::cable::Cable;
use crate::{Mat3, Vec3};

/// A node mass matrix `a I + b q qᵀ`, kg.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct NodeMass {
    /// Isotropic part a, kg.
    pub a: f64,
    /// Part along the tangent b, kg (may be negative; a + b > 0).
    pub b: f64,
    /// The tangent q.
    pub q: Vec3,
}

impl NodeMass {
    /// `M v`.
    #[inline]
    pub fn apply(&self, v: &Vec3) -> Vec3 {
        v * self.a + self.q * (self.b * self.q.dot(v))
    }

    /// `M⁻¹ f`.
    #[inline]
    pub fn solve(&self, f: &Vec3) -> Vec3 {
        (f - self.q * (self.b / (self.a + self.b) * self.q.dot(f))) / self.a
    }

    /// The full 3×3 matrix.
    pub fn matrix(&self) -> Mat3 {
        Mat3::identity() * self.a + self.q * self.q.transpose() * self.b
    }
}

/// The mass matrix of node i with tangent q.
#[inline]
pub fn node_mass(cable: &Cable, density: f64, q: Vec3, i: usize) -> NodeMass {
    let p = &cable.properties;
    let rho_a_l = density * p.area() * cable.node_length[i];
    let mut a = cable.node_mass[i] + rho_a_l * p.normal_added_mass;
    if i == cable.segments && cable.has_end_body() {
        a += density * cable.end_body.volume * cable.end_body.added_mass;
    }
    NodeMass { a, b: rho_a_l * (p.tangential_added_mass - p.normal_added_mass), q }
}

/// Computes the mass matrix of every node from the tangents.
pub fn node_masses(cable: &Cable, density: f64, tangents: &[Vec3], out: &mut [NodeMass]) {
    for (i, m) in out.iter_mut().enumerate() {
        *m = node_mass(cable, density, tangents[i], i);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_is_exact() {
        let m = NodeMass { a: 2.0, b: -1.5, q: Vec3::new(0.0, 0.6, 0.8) };
        let f = Vec3::new(1.0, -2.0, 0.5);
        assert!((m.apply(&m.solve(&f)) - f).norm() < 1e-14);
        assert!((m.matrix() * m.solve(&f) - f).norm() < 1e-14);
    }
}
