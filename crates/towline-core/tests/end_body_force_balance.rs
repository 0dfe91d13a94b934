//! At steady tow the end body's forces, worked out by hand from its coefficients, balance the
//! pull of the last segment; and the tow point's force balances every external force on the
//! cable (issue 2, item 5).

mod common;

use common::tank_cable;
use towline_core::environment::Environment;
use towline_core::flow::UniformFlow;
use towline_core::kinematics::StraightMotion;
use towline_core::statics::{seed, solve_steady, SteadyParameters};
use towline_core::system::CableSystem;
use towline_core::Vec3;

#[test]
fn end_body_forces_balance_the_last_segment() {
    let cable = tank_cable(30);
    let env = Environment::default();
    let speed = 1.5;
    let flow = UniformFlow::default();
    let motion = StraightMotion { speed };
    let sys = CableSystem::new(&cable, &flow, &motion).with_env(env);
    let mut state = seed::straight(&sys, 0.0);
    solve_steady(&sys, &mut state, SteadyParameters::default()).unwrap();
    let mut ws = sys.workspace();
    sys.evaluate(0.0, &state.positions, &state.velocities, &mut ws, false);

    let n = cable.segments;
    let rho = env.density;
    let g = env.gravity;
    // By hand: the body sees the water at (−U, 0, 0) relative to it; Cdx = 1.05 on 0.0036 m².
    let body_drag = Vec3::new(-0.5 * rho * 1.05 * 0.0036 * speed * speed, 0.0, 0.0);
    let body_lift = Vec3::new(0.0, 0.0, (rho * 0.075 * 0.048 * 0.056 - 1.0) * g);
    // The half segment of cable lumped at node N, with the last segment's direction q.
    let d = state.positions[n] - state.positions[n - 1];
    let q = d / d.norm();
    let half = 0.5 * cable.segment_length;
    let vr = Vec3::new(-speed, 0.0, 0.0);
    let vt = q * q.dot(&vr);
    let vn = vr - vt;
    let p = cable.properties;
    let cable_drag = vn * (0.5 * rho * p.normal_drag * p.diameter * half * vn.norm())
        + vt * (0.5 * rho * p.tangential_drag * std::f64::consts::PI * p.diameter * half * vt.norm());
    let cable_lift = Vec3::new(0.0, 0.0, (rho * p.area() - p.mass_per_length) * g * half);
    // Tension of the last segment from Hooke's law on its stretched length.
    let strain = d.norm() / cable.segment_length - 1.0;
    let pull = -q * (p.axial_stiffness * strain);
    let imbalance = body_drag + body_lift + cable_drag + cable_lift + pull;
    eprintln!(
        "body drag {body_drag:?}, wet weight {body_lift:?}, last-segment tension {:.4} N, imbalance {:.3e} N",
        pull.norm(),
        imbalance.norm()
    );
    assert!(imbalance.norm() < 1e-6 * pull.norm(), "imbalance {imbalance:?}");

    // Global balance: the tow force equals minus the sum of all external forces on the cable.
    let tow = sys.tow_force(&ws, &Vec3::zeros());
    let external: Vec3 = ws.weight.iter().zip(&ws.drag).map(|(w, d)| w + d).sum();
    assert!((tow + external).norm() < 1e-6 * tow.norm(), "tow {tow:?} external {external:?}");
    // And the tow force is the first segment's tension along it.
    let e0 = (state.positions[1] - state.positions[0]).normalize();
    let t0 = p.axial_stiffness * ((state.positions[1] - state.positions[0]).norm() / cable.segment_length - 1.0);
    let node0_external = ws.weight[0] + ws.drag[0];
    assert!((tow - (-(e0 * t0) - node0_external)).norm() < 1e-6 * tow.norm());
}
