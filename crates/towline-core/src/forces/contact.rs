//! Contact of the cable with the vehicle's surface (docs/theory.md): a node whose centre is closer than
//! the cable radius d/2 to the hull, sail or fins gets a normal penalty spring-damper and
//! regularised Coulomb friction, so a cable lies on the hull and does not pass through it.
//!
//! With penetration δ = d/2 − (signed distance), outward normal n and the node's velocity
//! relative to the surface point under it, v = ẋ − (V + ω × r):
//! `F_n = max(0, k s(δ) − φ(δ) c (v·n))`, `F = F_n n − μ F_n v_t / √(|v_t|² + v_ε²)`,
//! with `k = k' l_i` and `c = 2 ζ √(k m_i)` per node (m_i the node's mass with normal added mass).
//! The damping switches on over the first [`DAMPING_ONSET`] = 0.1 mm of penetration,
//! `φ(δ) = min(δ/δ_d, 1)`: a node arriving at speed v would otherwise feel a force jump of `c v`
//! at first touch (220 N for the paper's cable arriving at 1 m/s), which the implicit
//! integrator's Newton iteration cannot converge on. Over the same 0.1 mm the spring stiffens
//! smoothly, `s(δ) = δ²/(2δ_d)` below δ_d and `δ − δ_d/2` beyond, so the force has a continuous
//! derivative at first touch: a node resting at the onset of contact would otherwise make
//! Newton cycle between the two sides of the kink (the resting penetration moves by 0.05 mm).

use crate::kinematics::Pose;
use crate::surface::{Surface, SurfacePoint};
use crate::{Mat3, Vec3};

/// Penetration over which the contact damping switches on, m (module docs).
pub const DAMPING_ONSET: f64 = 1e-4;

/// Contact parameters (`[contact]` in a scenario).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactParameters {
    /// Normal stiffness per unit cable length k', N/m². Default 2e6: the paper's cable wrapped
    /// over the hull at 60 N tension (24 N per node) sinks in by 0.12 mm.
    pub stiffness: f64,
    /// Damping ratio ζ of the normal spring on the node mass. Default 1 (no bounce).
    pub damping_ratio: f64,
    /// Coulomb friction coefficient μ. Default 0.3 (a synthetic rope on a painted hull, wet).
    pub friction: f64,
    /// Regularisation speed v_ε of the friction law, m/s. Default 0.01.
    pub slip_velocity: f64,
}

impl Default for ContactParameters {
    fn default() -> Self {
        Self { stiffness: 2e6, damping_ratio: 1.0, friction: 0.3, slip_velocity: 0.01 }
    }
}

/// A surface with its contact law.
#[derive(Clone, Copy)]
pub struct Contact<'a> {
    /// The vehicle surface (body frame).
    pub surface: &'a dyn Surface,
    /// The contact law.
    pub parameters: ContactParameters,
}

/// Contact force on one node and its derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NodeContact {
    /// Force on the node, N (frame E).
    pub force: Vec3,
    /// ∂F/∂x, N/m.
    pub stiffness: Mat3,
    /// ∂F/∂v, N·s/m.
    pub damping: Mat3,
    /// Penetration δ, m (0 when not touching).
    pub penetration: f64,
    /// Frame-E velocity of the surface point under the node, m/s (what the hull's push and
    /// friction work against, for the energy budget).
    pub surface_velocity: Vec3,
}

impl<'a> Contact<'a> {
    /// The contact on a node at `x` with velocity `v` (frame E) of cable radius `radius`,
    /// representing the length `li` with mass `mass`; `None` when it does not touch.
    pub fn node(&self, pose: &Pose, x: &Vec3, v: &Vec3, radius: f64, li: f64, mass: f64) -> Option<NodeContact> {
        let p = pose.to_body(x);
        let q: SurfacePoint = self.surface.query_within(&p, radius)?;
        let penetration = radius - q.distance;
        if penetration <= 0.0 {
            return None;
        }
        let par = &self.parameters;
        let k = par.stiffness * li;
        let c = 2.0 * par.damping_ratio * (k * mass).sqrt();
        let n = pose.rotation * q.normal;
        let surface_velocity = pose.point_velocity(&q.closest);
        let rel = v - surface_velocity;
        let vn = rel.dot(&n);
        let (phi, dphi) = if penetration < DAMPING_ONSET { (penetration / DAMPING_ONSET, 1.0 / DAMPING_ONSET) } else { (1.0, 0.0) };
        // The spring's C¹ onset s(δ) and its slope s'(δ) = φ(δ).
        let spring =
            if penetration < DAMPING_ONSET { 0.5 * penetration * penetration / DAMPING_ONSET } else { penetration - 0.5 * DAMPING_ONSET };
        let fn_ = k * spring - phi * c * vn;
        if fn_ <= 0.0 {
            return None;
        }
        let vt = rel - n * vn;
        let reg = (vt.norm_squared() + par.slip_velocity * par.slip_velocity).sqrt();
        let friction = -vt * (par.friction * fn_ / reg);
        let nn = n * n.transpose();
        let tangential = Mat3::identity() - nn;
        // δ = r − distance decreases along n, so ∂F_n/∂x = −(k − φ' c v_n) nᵀ and
        // ∂F_n/∂v = −φ c nᵀ; the friction −μ F_n v_t/|v_t|_ε follows F_n, and in v also the
        // direction of slip: ∂(v_t/|v_t|_ε)/∂v = (P_t − v_t v_tᵀ/|v_t|²_ε)/|v_t|_ε (the
        // surface's curvature is left out).
        let mu_reg = par.friction / reg;
        let lever = n - vt * mu_reg;
        let slip = tangential - vt * vt.transpose() / (reg * reg);
        Some(NodeContact {
            force: n * fn_ + friction,
            stiffness: -lever * n.transpose() * (k * phi - dphi * c * vn),
            damping: -lever * n.transpose() * (phi * c) - slip * (mu_reg * fn_),
            penetration,
            surface_velocity,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The half-space z < 0.
    struct Floor;
    impl Surface for Floor {
        fn query(&self, p: &Vec3) -> SurfacePoint {
            SurfacePoint { distance: p.z, normal: Vec3::z(), closest: Vec3::new(p.x, p.y, 0.0) }
        }
    }

    #[test]
    fn pushes_out_along_the_normal_and_resists_sliding() {
        let c = Contact { surface: &Floor, parameters: ContactParameters::default() };
        let pose = Pose::identity();
        assert!(c.node(&pose, &Vec3::new(0.0, 0.0, 0.006), &Vec3::zeros(), 0.005, 0.1, 0.01).is_none());
        let f = c.node(&pose, &Vec3::new(0.0, 0.0, 0.004), &Vec3::zeros(), 0.005, 0.1, 0.01).unwrap();
        assert!((f.force.z - 2e6 * 0.1 * (0.001 - 0.5 * DAMPING_ONSET)).abs() < 1e-9);
        let sliding = c.node(&pose, &Vec3::new(0.0, 0.0, 0.004), &Vec3::new(1.0, 0.0, 0.0), 0.005, 0.1, 0.01).unwrap();
        // Friction opposes the slip with nearly μ F_n.
        assert!(sliding.force.x < 0.0 && (sliding.force.x.abs() - 0.3 * sliding.force.z).abs() < 1e-3 * sliding.force.z);
    }

    #[test]
    fn the_contact_jacobians_match_finite_differences_while_sliding() {
        let c = Contact { surface: &Floor, parameters: ContactParameters::default() };
        let pose = Pose::identity();
        let (r, li, m) = (0.005, 0.1, 0.01);
        // Inside the damping ramp and beyond it, slow and fast slip, approaching the surface.
        for (z, v) in
            [(0.00497, Vec3::new(0.004, -0.003, -0.002)), (0.0042, Vec3::new(0.3, 0.1, -0.01)), (0.0046, Vec3::new(0.0, 0.02, 0.001))]
        {
            let x = Vec3::new(0.1, 0.2, z);
            let at = c.node(&pose, &x, &v, r, li, m).unwrap();
            let h = 1e-8;
            for j in 0..3 {
                let mut e = Vec3::zeros();
                e[j] = h;
                let fx = (c.node(&pose, &(x + e), &v, r, li, m).unwrap().force - c.node(&pose, &(x - e), &v, r, li, m).unwrap().force)
                    / (2.0 * h);
                let fv = (c.node(&pose, &x, &(v + e), r, li, m).unwrap().force - c.node(&pose, &x, &(v - e), r, li, m).unwrap().force)
                    / (2.0 * h);
                let scale_x = at.stiffness.norm().max(1.0);
                let scale_v = at.damping.norm().max(1.0);
                assert!(
                    (fx - at.stiffness.column(j)).norm() < 1e-5 * scale_x,
                    "∂F/∂x col {j} at z = {z}: {fx} vs {}",
                    at.stiffness.column(j)
                );
                assert!((fv - at.damping.column(j)).norm() < 1e-5 * scale_v, "∂F/∂v col {j} at z = {z}: {fv} vs {}", at.damping.column(j));
            }
        }
    }
}
