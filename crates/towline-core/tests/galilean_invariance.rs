//! A tow point moving at U through still water and a fixed tow point in a current U give the
//! same motion relative to the tow point, for every integrator (issue 2, item 5).

mod common;

use common::paper_cable;
use towline_core::cable::CableState;
use towline_core::flow::UniformFlow;
use towline_core::integrate::IntegratorKind;
use towline_core::kinematics::{FixedMotion, Motion, StraightMotion};
use towline_core::simulation::{run, RunParameters};
use towline_core::statics::seed;
use towline_core::system::CableSystem;
use towline_core::Vec3;

fn history(kind: IntegratorKind, flow: &UniformFlow, motion: &dyn Motion, dt: f64) -> Vec<CableState> {
    let cable = paper_cable(20);
    let sys = CableSystem::new(&cable, flow, motion).with_tow_point(Vec3::new(-1.0, 0.0, 0.3));
    // The same initial shape relative to the tow point in both frames: straight, 20° below aft.
    let dir = Vec3::new(-(20f64.to_radians().cos()), 0.0, -(20f64.to_radians().sin()));
    let mut state = seed::straight_line(&sys, 0.0, &dir, 0.0);
    let mut integrator = kind.build(&sys);
    let mut frames = Vec::new();
    let params = RunParameters { duration: 2.0, time_step: dt, output_interval: 0.1, limits: Default::default() };
    run(&sys, &mut state, integrator.as_mut(), &params, &mut |s, _| {
        frames.push(s.clone());
        true
    })
    .unwrap();
    frames
}

#[test]
fn towing_through_still_water_equals_holding_in_a_current() {
    let u = 4.0;
    for (kind, dt) in [(IntegratorKind::Rk4, 2e-4), (IntegratorKind::Implicit, 5e-3)] {
        let moving = history(kind, &UniformFlow::default(), &StraightMotion { speed: u }, dt);
        let held = history(kind, &UniformFlow::new(Vec3::new(-u, 0.0, 0.0)), &FixedMotion, dt);
        assert_eq!(moving.len(), held.len());
        let mut worst: f64 = 0.0;
        let mut travel: f64 = 0.0;
        for (a, b) in moving.iter().zip(&held) {
            for i in 0..a.nodes() {
                let ra = a.positions[i] - a.positions[0];
                let rb = b.positions[i] - b.positions[0];
                worst = worst.max((ra - rb).norm());
                let va = a.velocities[i] - a.velocities[0];
                let vb = b.velocities[i] - b.velocities[0];
                worst = worst.max((va - vb).norm() * dt);
                travel = travel.max((b.positions[i] - held[0].positions[i]).norm());
            }
        }
        eprintln!("{}: largest difference {worst:.3e} m while nodes moved up to {travel:.3} m", kind.name());
        assert!(travel > 0.5, "the test case must actually move");
        // RK4 is exact arithmetic on the same equations; the implicit steps agree to the
        // Newton tolerance (1e-9 m per step), since rounding at X = 8 m and X = 0 differs.
        let tolerance = match kind {
            IntegratorKind::Rk4 => 1e-9,
            IntegratorKind::Implicit => 1e-7,
        };
        assert!(worst < tolerance, "{}: frames differ by {worst:.3e} m", kind.name());
    }
}
