//! The steady towed cable in a uniform stream (weight, buoyancy, both drags, end body) against
//! an independent high-accuracy integration of the continuous steady cable equations from the
//! free end (issue 2, item 5): node positions within 0.5% of L at N = 60 for the static solver
//! and for RK4 and implicit runs to steady state.

mod common;

use common::*;
use towline_core::cable::Cable;
use towline_core::environment::Environment;
use towline_core::flow::UniformFlow;
use towline_core::integrate::{step_size, GeneralizedAlpha, GeneralizedAlphaParameters, Integrator, Rk4};
use towline_core::kinematics::StraightMotion;
use towline_core::simulation::{is_steady, run, RunParameters};
use towline_core::statics::{seed, solve_steady, SteadyParameters};
use towline_core::system::CableSystem;
use towline_core::Vec3;

fn system<'a>(cable: &'a Cable, flow: &'a UniformFlow, motion: &'a StraightMotion) -> CableSystem<'a> {
    CableSystem::new(cable, flow, motion)
}

/// Tow point moving at `speed` along +X through still water.
fn check_static(cable: &Cable, speed: f64, tolerance_fraction: f64) -> f64 {
    let flow = UniformFlow::default();
    let motion = StraightMotion { speed };
    let sys = system(cable, &flow, &motion);
    let mut state = seed::straight(&sys, 0.0);
    solve_steady(&sys, &mut state, SteadyParameters::default()).unwrap();
    let reference = continuous_steady_shape(cable, &sys.env, Vec3::new(-speed, 0.0, 0.0), &node_arc_lengths(cable));
    let dev = max_deviation(&state, &reference);
    let l = cable.properties.length;
    eprintln!("static N={} at {speed} m/s: max deviation {dev:.3e} m = {:.4}% of L", cable.segments, 100.0 * dev / l);
    assert!(dev < tolerance_fraction * l, "static: deviation {dev:.3e} m exceeds {:.3e} m", tolerance_fraction * l);
    dev
}

#[test]
fn static_solver_matches_continuous_solution_paper_cable() {
    let dev60 = check_static(&paper_cable(60), 4.0, 0.001);
    let dev15 = check_static(&paper_cable(15), 4.0, 0.005);
    // Second-order convergence of the lumped model toward the continuous cable.
    assert!(dev60 < dev15 / 8.0, "N=15: {dev15:.3e}, N=60: {dev60:.3e}");
}

#[test]
fn static_solver_matches_continuous_solution_tank_cable() {
    for speed in [0.3, 1.5] {
        let dev60 = check_static(&tank_cable(60), speed, 0.001);
        let dev15 = check_static(&tank_cable(15), speed, 0.005);
        assert!(dev60 < dev15 / 8.0, "{speed} m/s: N=15: {dev15:.3e}, N=60: {dev60:.3e}");
    }
}

fn dynamic_to_steady(cable: &Cable, speed: f64, integrator: &mut dyn Integrator, dt: f64, duration: f64) {
    let flow = UniformFlow::default();
    let motion = StraightMotion { speed };
    let sys = system(cable, &flow, &motion);
    // Start straight along the stream, unstretched.
    let dir = seed::stream_direction(&sys, 0.0);
    let mut state = seed::straight_line(&sys, 0.0, &dir, 0.0);
    let params = RunParameters { duration, time_step: dt, output_interval: duration, limits: Default::default() };
    run(&sys, &mut state, integrator, &params, &mut |_, _| true).unwrap();
    assert!(is_steady(&sys, &state, 1e-3), "not steady after {duration} s");
    let reference = continuous_steady_shape(cable, &sys.env, Vec3::new(-speed, 0.0, 0.0), &node_arc_lengths(cable));
    let dev = max_deviation(&state, &reference);
    eprintln!("dynamic N={} at {speed} m/s, dt {dt}: max deviation {dev:.3e} m", cable.segments);
    assert!(dev < 0.001 * cable.properties.length, "deviation {dev:.3e} m");
}

#[test]
fn rk4_run_reaches_the_continuous_steady_shape() {
    let cable = paper_cable(60);
    let dt = step_size::rk4_auto(&cable, &Environment::default(), None);
    let mut rk4 = Rk4::new(&system(&cable, &UniformFlow::default(), &StraightMotion { speed: 4.0 }));
    dynamic_to_steady(&cable, 4.0, &mut rk4, dt, 15.0);
}

#[test]
fn rk4_run_reaches_the_continuous_steady_shape_tank_cable() {
    let cable = tank_cable(60);
    let dt = step_size::rk4_auto(&cable, &Environment::default(), None);
    let mut rk4 = Rk4::new(&system(&cable, &UniformFlow::default(), &StraightMotion { speed: 1.5 }));
    dynamic_to_steady(&cable, 1.5, &mut rk4, dt, 25.0);
}

#[test]
fn implicit_run_reaches_the_continuous_steady_shape() {
    for (cable, speed, duration) in [(paper_cable(60), 4.0, 20.0), (tank_cable(60), 1.5, 40.0), (tank_cable(60), 0.3, 60.0)] {
        let (flow, motion) = (UniformFlow::default(), StraightMotion { speed });
        let sys = system(&cable, &flow, &motion);
        let mut ga = GeneralizedAlpha::new(&sys, GeneralizedAlphaParameters::default());
        dynamic_to_steady(&cable, speed, &mut ga, 0.01, duration);
    }
}
