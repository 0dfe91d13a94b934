//! Drag of the end body, per axis of the vehicle frame (docs/theory.md, the paper's Table 1).
//!
//! With `R` = R_ES and `w = Rᵀ v_r` the relative velocity in body axes,
//! `F = R [½ ρ Cd_k A_k |w_k| w_k]_k`.

use crate::cable::EndBody;
use crate::{Mat3, Vec3};

/// Drag force on the end body, N (frame E).
pub fn drag(body: &EndBody, density: f64, rotation: &Mat3, vr: &Vec3) -> Vec3 {
    let w = rotation.transpose() * vr;
    let f = Vec3::from_fn(|k, _| 0.5 * density * body.drag_coefficients[k] * body.drag_areas[k] * w[k].abs() * w[k]);
    rotation * f
}

/// ∂(drag)/∂v_r, kg/s (frame E).
pub fn drag_derivative(body: &EndBody, density: f64, rotation: &Mat3, vr: &Vec3) -> Mat3 {
    let w = rotation.transpose() * vr;
    let d = Mat3::from_diagonal(&Vec3::from_fn(|k, _| density * body.drag_coefficients[k] * body.drag_areas[k] * w[k].abs()));
    rotation * d * rotation.transpose()
}

/// Net upward force of weight and buoyancy on the body, N: (ρ V − m) g.
pub fn net_buoyancy(body: &EndBody, density: f64, gravity: f64) -> f64 {
    (density * body.volume - body.mass) * gravity
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_axis_drag_in_rotated_axes() {
        let body = EndBody { drag_coefficients: [1.05, 0.0, 0.1], drag_areas: [0.0036, 0.0036, 0.0036], ..EndBody::default() };
        let r = *nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), std::f64::consts::FRAC_PI_2).matrix();
        // Flow along E's Y is along the body's x after a 90° yaw.
        let f = drag(&body, 1000.0, &r, &Vec3::new(0.0, 2.0, 0.0));
        assert!((f.y - 0.5 * 1000.0 * 1.05 * 0.0036 * 4.0).abs() < 1e-12);
        assert!(f.x.abs() < 1e-12 && f.z.abs() < 1e-12);
    }
}
