//! Drag of the end body in the axes of the vehicle frame (docs/theory.md "End body", the
//! paper's Table 1).
//!
//! With `R` = R_ES, `w = Rᵀ v_r` the relative velocity in body axes and `c_k = ½ ρ Cd_k A_k`:
//!
//! - isotropic: `F = R [c_k |w| w_k]_k`, `∂F/∂v_r = R diag(c) (|w| I + w wᵀ/|w|) Rᵀ`;
//! - per-axis: `F = R [c_k |w_k| w_k]_k`, `∂F/∂v_r = R diag(2 c_k |w_k|) Rᵀ`.

use crate::cable::{DragLaw, EndBody};
use crate::{Mat3, Vec3};

/// Drag force on the end body, N (frame E).
pub fn drag(body: &EndBody, density: f64, rotation: &Mat3, vr: &Vec3) -> Vec3 {
    let w = rotation.transpose() * vr;
    let c = |k: usize| 0.5 * density * body.drag_coefficients[k] * body.drag_areas[k];
    let f = match body.drag_law {
        DragLaw::Isotropic => {
            let speed = w.norm();
            Vec3::from_fn(|k, _| c(k) * speed * w[k])
        }
        DragLaw::PerAxis => Vec3::from_fn(|k, _| c(k) * w[k].abs() * w[k]),
    };
    rotation * f
}

/// ∂(drag)/∂v_r, kg/s (frame E).
pub fn drag_derivative(body: &EndBody, density: f64, rotation: &Mat3, vr: &Vec3) -> Mat3 {
    let w = rotation.transpose() * vr;
    let c = Vec3::from_fn(|k, _| 0.5 * density * body.drag_coefficients[k] * body.drag_areas[k]);
    let d = match body.drag_law {
        DragLaw::Isotropic => {
            let speed = w.norm();
            if speed > 0.0 {
                Mat3::from_diagonal(&c) * (Mat3::identity() * speed + w * w.transpose() / speed)
            } else {
                Mat3::zeros()
            }
        }
        DragLaw::PerAxis => Mat3::from_diagonal(&Vec3::from_fn(|k, _| 2.0 * c[k] * w[k].abs())),
    };
    rotation * d * rotation.transpose()
}

/// The largest damping rate the body's drag can add at relative speed `speed` (m/s), per kg of
/// node mass: the largest eigenvalue of ∂F/∂v_r over all directions of `w`, kg/s (for the RK4
/// step rule).
pub fn drag_rate(body: &EndBody, density: f64, speed: f64) -> f64 {
    let c = (0..3).map(|k| 0.5 * density * body.drag_coefficients[k] * body.drag_areas[k]).fold(0.0, f64::max);
    // Isotropic: |w| + |w| along w; per-axis: 2 |w_k| ≤ 2 |w|.
    2.0 * c * speed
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
        let body = EndBody {
            drag_coefficients: [1.05, 0.0, 0.1],
            drag_areas: [0.0036, 0.0036, 0.0036],
            drag_law: DragLaw::PerAxis,
            ..EndBody::default()
        };
        let r = *nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), std::f64::consts::FRAC_PI_2).matrix();
        // Flow along E's Y is along the body's x after a 90° yaw.
        let f = drag(&body, 1000.0, &r, &Vec3::new(0.0, 2.0, 0.0));
        assert!((f.y - 0.5 * 1000.0 * 1.05 * 0.0036 * 4.0).abs() < 1e-12);
        assert!(f.x.abs() < 1e-12 && f.z.abs() < 1e-12);
    }

    #[test]
    fn isotropic_drag_of_equal_coefficients_lies_along_the_relative_velocity() {
        let body = EndBody { drag_coefficients: [1.0; 3], drag_areas: [0.0034; 3], ..EndBody::default() };
        let r = *nalgebra::Rotation3::from_euler_angles(0.1, -0.3, 0.7).matrix();
        let vr = Vec3::new(-4.0, 0.3, 1.0);
        let f = drag(&body, 1024.0, &r, &vr);
        assert!((f - vr * (0.5 * 1024.0 * 0.0034 * vr.norm())).norm() < 1e-12, "{f}");
        // A body crossing a 4 m/s stream at 1 m/s: the per-axis law gives a quarter of the
        // cross-stream drag the isotropic one does (|w_z| w_z against |w| w_z).
        let per = EndBody { drag_law: DragLaw::PerAxis, ..body };
        let id = Mat3::identity();
        let (a, b) = (drag(&body, 1024.0, &id, &Vec3::new(-4.0, 0.0, -1.0)), drag(&per, 1024.0, &id, &Vec3::new(-4.0, 0.0, -1.0)));
        assert!((b.z / a.z - 1.0 / 17f64.sqrt()).abs() < 1e-12, "{} {}", a.z, b.z);
    }

    #[test]
    fn drag_derivatives_match_finite_differences_for_both_laws() {
        let r = *nalgebra::Rotation3::from_euler_angles(0.2, 0.1, -0.5).matrix();
        for law in [DragLaw::Isotropic, DragLaw::PerAxis] {
            let body =
                EndBody { drag_coefficients: [1.0, 0.4, 0.7], drag_areas: [0.003, 0.005, 0.004], drag_law: law, ..EndBody::default() };
            let vr = Vec3::new(-3.0, 0.5, 0.8);
            let d = drag_derivative(&body, 1000.0, &r, &vr);
            for j in 0..3 {
                let h = 1e-6;
                let mut e = Vec3::zeros();
                e[j] = h;
                let fd = (drag(&body, 1000.0, &r, &(vr + e)) - drag(&body, 1000.0, &r, &(vr - e))) / (2.0 * h);
                assert!((fd - d.column(j)).norm() < 1e-6, "{law:?} column {j}: {fd} vs {}", d.column(j));
            }
        }
    }
}
