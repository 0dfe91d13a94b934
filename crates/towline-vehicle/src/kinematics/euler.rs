//! Attitude from Euler angles and the Euler-rate relation (the paper's Eq. 1 and §2.2, docs/theory.md).
//!
//! Frames: E is inertial (X along the initial heading, Y to port, Z up); the body frame S has x
//! forward, y to port, z up. R_ES rotates body vectors into E. The angles are applied in z-y-x
//! order, as the paper's Equation (1):
//!
//! R_ES(φ, θ, ψ) = R_z(ψ) R_y(−θ) R_x(φ),
//!
//! where R_a(γ) is the right-handed rotation by γ about axis a. Signs (docs/theory.md):
//! - **yaw ψ** positive turns the bow to port: a rotation about +z;
//! - **pitch θ** positive is **bow up**. With z up and y to port a right-handed rotation about +y
//!   lowers the bow, so bow-up pitch θ is the rotation by −θ about +y;
//! - **roll φ** positive lowers the starboard side: a rotation about +x (port side up).
//!
//! This is the paper's matrix (Fossen's z-y-x convention, z down) carried into a z-up frame: roll
//! and pitch keep their sense, and yaw is positive to port instead of starboard.
//!
//! **Euler rates.** With body rates ω_b = (p, q, r) about the body x, y, z axes, the angular
//! velocity is ψ̇ e_Z + R_z(ψ)(−θ̇ e_y) + R_z(ψ) R_y(−θ)(φ̇ e_x); projected on the body axes,
//!
//! p = φ̇ + ψ̇ sin θ,   q = −θ̇ cos φ + ψ̇ sin φ cos θ,   r = θ̇ sin φ + ψ̇ cos φ cos θ,
//!
//! and, inverted (the paper's T_ES, re-derived for these signs),
//!
//! φ̇ = p − (q sin φ + r cos φ) tan θ,   θ̇ = r sin φ − q cos φ,   ψ̇ = (q sin φ + r cos φ) / cos θ.
//!
//! The inverse is singular at θ = ±90° (gimbal lock); the integrators of this module therefore
//! integrate the rotation itself (a unit quaternion), never the Euler angles.

use nalgebra::Rotation3;
use towline_core::Vec3;

/// R_ES from roll `phi`, pitch `theta` (bow up) and yaw `psi` (to port), all in radians:
/// R_z(ψ) R_y(−θ) R_x(φ) (the paper's Eq. 1 in the z-up frame of docs/theory.md).
pub fn rotation(phi: f64, theta: f64, psi: f64) -> Rotation3<f64> {
    // nalgebra's from_euler_angles(roll, pitch, yaw) is R_z(yaw) R_y(pitch) R_x(roll).
    Rotation3::from_euler_angles(phi, -theta, psi)
}

/// The Euler angles (φ, θ, ψ) of `rotation`, radians: the inverse of [`rotation`], with
/// θ in [−90°, 90°] and φ, ψ in (−180°, 180°].
///
/// From the matrix R = R_ES: sin θ = R₂₀, tan φ = R₂₁/R₂₂, tan ψ = R₁₀/R₀₀. At gimbal lock
/// (|R₂₀| = 1) only φ − ψ or φ + ψ is defined; φ = 0 is returned there.
pub fn euler_angles(rotation: &Rotation3<f64>) -> (f64, f64, f64) {
    let m = rotation.matrix();
    let s = m[(2, 0)].clamp(-1.0, 1.0);
    let theta = s.asin();
    if s.abs() > 1.0 - 1e-12 {
        // R = R_z(ψ) R_y(∓90°): column 1 is (−sin ψ, cos ψ, 0).
        return (0.0, theta, (-m[(0, 1)]).atan2(m[(1, 1)]));
    }
    (m[(2, 1)].atan2(m[(2, 2)]), theta, m[(1, 0)].atan2(m[(0, 0)]))
}

/// Euler-angle rates (φ̇, θ̇, ψ̇), rad/s, from the body rates `body_rates` = (p, q, r), rad/s,
/// about the body x, y, z axes, at attitude (φ, θ, ψ), rad (the paper's T_ES for the signs of
/// this module). ψ does not enter. Not finite at θ = ±90°.
pub fn euler_rates(phi: f64, theta: f64, _psi: f64, body_rates: Vec3) -> Vec3 {
    let (p, q, r) = (body_rates.x, body_rates.y, body_rates.z);
    let (sp, cp) = phi.sin_cos();
    let a = q * sp + r * cp;
    Vec3::new(p - a * theta.tan(), r * sp - q * cp, a / theta.cos())
}

/// Body rates (p, q, r), rad/s, from the Euler-angle rates `rates` = (φ̇, θ̇, ψ̇), rad/s, at
/// attitude (φ, θ, ψ), rad: the inverse of [`euler_rates`], defined at every attitude.
pub fn body_rates(phi: f64, theta: f64, _psi: f64, rates: Vec3) -> Vec3 {
    let (dphi, dtheta, dpsi) = (rates.x, rates.y, rates.z);
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    Vec3::new(dphi + dpsi * st, -dtheta * cp + dpsi * sp * ct, dtheta * sp + dpsi * cp * ct)
}

#[cfg(test)]
mod tests {
    use super::*;
    use towline_core::Mat3;

    fn axis_rotation(axis: Vec3, angle: f64) -> Rotation3<f64> {
        Rotation3::new(axis * angle)
    }

    #[test]
    fn signs_of_the_angles() {
        let d = 10f64.to_radians();
        // Yaw to port: the bow (x) swings toward +Y.
        assert!((rotation(0.0, 0.0, d) * Vec3::x()).y > 0.0);
        // Pitch bow up: the bow rises.
        assert!((rotation(0.0, d, 0.0) * Vec3::x()).z > 0.0);
        // Roll positive: the starboard side (−y) goes down.
        assert!((rotation(d, 0.0, 0.0) * -Vec3::y()).z < 0.0);
    }

    #[test]
    fn matches_the_product_of_axis_rotations() {
        let (phi, theta, psi) = (0.3, -0.4, 1.2);
        let expected = axis_rotation(Vec3::z(), psi) * axis_rotation(Vec3::y(), -theta) * axis_rotation(Vec3::x(), phi);
        assert!((rotation(phi, theta, psi).matrix() - expected.matrix()).norm() < 1e-14);
    }

    #[test]
    fn round_trip_and_gimbal_lock() {
        for &(phi, theta, psi) in &[(0.1, 0.2, 0.3), (-3.0, 1.4, 3.1), (2.0, -1.5, -2.5)] {
            let (a, b, c) = euler_angles(&rotation(phi, theta, psi));
            assert!((a - phi).abs() < 1e-12 && (b - theta).abs() < 1e-12 && (c - psi).abs() < 1e-12);
        }
        let r = rotation(0.0, std::f64::consts::FRAC_PI_2, 0.7);
        let (a, b, c) = euler_angles(&r);
        assert!((rotation(a, b, c).matrix() - r.matrix()).norm() < 1e-12);
    }

    /// Moving the angles at their Euler rates turns R as Ṙ = R [ω_b]× (central differences).
    #[test]
    fn euler_rates_reproduce_the_body_rates() {
        let h = 1e-6;
        for &(phi, theta, psi) in &[(0.2, 0.3, -0.5), (-1.0, -1.2, 2.0), (2.5, 0.9, 0.1)] {
            let w = Vec3::new(0.3, -0.7, 0.45);
            let rates = euler_rates(phi, theta, psi, w);
            let at = |s: f64| rotation(phi + s * rates.x, theta + s * rates.y, psi + s * rates.z).into_inner();
            let r_dot = (at(h) - at(-h)) / (2.0 * h);
            let skew = Mat3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0);
            let expected = rotation(phi, theta, psi).into_inner() * skew;
            assert!((r_dot - expected).norm() < 1e-8, "{:e}", (r_dot - expected).norm());
            assert!((body_rates(phi, theta, psi, rates) - w).norm() < 1e-12);
        }
    }
}
