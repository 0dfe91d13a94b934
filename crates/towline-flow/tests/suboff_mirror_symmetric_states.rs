//! States without drift, roll, yaw rate or rudder are mirror-symmetric about the centreplane, and
//! the built-in model fills only the half grid y ≥ 0 for them (docs/flow.md). These tests check the
//! assumption behind that shortcut on the model itself, evaluated directly on both sides at points
//! where cables go (over the hull, beside the sail, in the wake), and that a state which is not
//! symmetric is not mirrored.

use towline_core::Vec3;
use towline_flow::body_frame::BodyField;
use towline_flow::suboff_model::{SuboffFlow, SuboffFlowOptions};

/// Points on the starboard side (y < 0) from the nose to 3 m behind the stern, near the hull top,
/// leaving out the stern fins' surroundings (x from −3.5 to −4.6 m): within a few centimetres of
/// those thin surfaces the panel mesh's triangulation alone makes the two sides differ by up to
/// 0.1 U, which the mirrored fill replaces by the port side's values.
fn starboard_points() -> Vec<Vec3> {
    (0..400)
        .map(|k| {
            let f = ((k * 37) % 400) as f64 / 400.0;
            let g = ((k * 91) % 400) as f64 / 400.0;
            let x = if f < 0.5 { -0.2 - 3.3 * 2.0 * f } else { -4.6 - 2.6 * (2.0 * f - 1.0) };
            Vec3::new(x, -0.02 - 0.5 * g, 0.1 + 0.6 * ((k % 13) as f64 / 13.0))
        })
        .collect()
}

fn mirror(v: &Vec3) -> Vec3 {
    Vec3::new(v.x, -v.y, v.z)
}

/// Largest |u(p̄) − M u(p)| / U over the points, for the field `u`.
fn asymmetry(u: impl Fn(&Vec3) -> Vec3, speed: f64) -> f64 {
    starboard_points().iter().map(|p| (u(&mirror(p)) - mirror(&u(p))).norm() / speed).fold(0.0, f64::max)
}

#[test]
fn straight_and_pitched_states_are_mirror_symmetric_in_the_model_itself() {
    let speed = 4.0;
    for (name, alpha_deg) in [("straight", 0.0f64), ("angle of attack 8°", 8.0)] {
        let a = alpha_deg.to_radians();
        let direct = SuboffFlow::new(
            Vec3::new(speed * a.cos(), 0.0, -speed * a.sin()),
            Vec3::zeros(),
            &SuboffFlowOptions { grid_spacing: 0.0, ..Default::default() },
        )
        .expect("model");
        // Only the triangulation of the panel mesh is not exactly symmetric: measured 0.5% U at
        // most (the panel method's own error near the hull is of that order).
        let d = asymmetry(|p| direct.direct(p), speed);
        println!("{name}: direct model's largest mirror asymmetry {d:.2e} U");
        assert!(d < 1e-2, "{name}: the model is not mirror-symmetric ({d:.2e} U)");
        // The half-filled grid agrees with the direct model on the side it mirrored.
        let gridded = SuboffFlow::new(Vec3::new(speed * a.cos(), 0.0, -speed * a.sin()), Vec3::zeros(), &SuboffFlowOptions::default())
            .expect("model");
        let rms = |ps: &[Vec3]| {
            let s: f64 = ps.iter().map(|p| (gridded.relative_velocity(p) - direct.direct(p)).norm_squared()).sum();
            (s / ps.len() as f64).sqrt() / speed
        };
        let starboard = starboard_points();
        let port: Vec<Vec3> = starboard.iter().map(mirror).collect();
        let (rs, rp) = (rms(&starboard), rms(&port));
        println!("{name}: grid against direct, RMS {rs:.2e} U starboard (mirrored), {rp:.2e} U port (filled)");
        assert!(rs < rp + 5e-3, "{name}: mirrored side {rs:.2e} U against filled side {rp:.2e} U");
    }
}

#[test]
fn a_drifting_state_is_not_mirrored() {
    let speed = 4.0;
    let b = 8f64.to_radians();
    let flow =
        SuboffFlow::new(Vec3::new(speed * b.cos(), -speed * b.sin(), 0.0), Vec3::zeros(), &SuboffFlowOptions::default()).expect("model");
    let d = asymmetry(|p| flow.relative_velocity(p), speed);
    println!("drift 8°: grid's largest mirror asymmetry {d:.2} U");
    assert!(d > 0.05, "a drifting vehicle's flow must differ between port and starboard ({d:.2e} U)");
}
