//! The automatic RK4 step (documented in `integrate::step_size`) is stable on the paper's cable,
//! and the rule is not needlessly small: 1.6 times the step diverges, and the run stops with the
//! time, node and quantity that went bad.

mod common;

use common::paper_cable;
use towline_core::environment::Environment;
use towline_core::flow::UniformFlow;
use towline_core::integrate::{step_size, Rk4};
use towline_core::kinematics::StraightMotion;
use towline_core::simulation::{run, RunParameters};
use towline_core::statics::seed;
use towline_core::system::CableSystem;
use towline_core::TowlineError;

fn run_with(dt: f64) -> Result<(), TowlineError> {
    let cable = paper_cable(60);
    let flow = UniformFlow::default();
    let motion = StraightMotion { speed: 4.0 };
    let sys = CableSystem::new(&cable, &flow, &motion);
    let dir = seed::stream_direction(&sys, 0.0);
    let mut state = seed::straight_line(&sys, 0.0, &dir, 0.0);
    let mut rk4 = Rk4::new(&sys);
    let params = RunParameters { duration: 1.0, time_step: dt, output_interval: 1.0, limits: Default::default() };
    run(&sys, &mut state, &mut rk4, &params, &mut |_, _| true).map(|_| ())
}

#[test]
fn auto_step_is_stable_and_near_the_limit() {
    let dt = step_size::rk4_auto(&paper_cable(60), &Environment::default(), None);
    run_with(dt).expect("the automatic step must be stable");
    match run_with(1.6 * dt) {
        Err(TowlineError::Runaway { time, node, .. }) | Err(TowlineError::NonFinite { time, node, .. }) => {
            assert!(time > 0.0 && time <= 1.0);
            assert!(node <= 60);
            let msg = run_with(1.6 * dt).unwrap_err().to_string();
            // When, where and what; the advice is the application's (it knows the scenario).
            assert!(msg.contains("t = ") && msg.contains("node") && (msg.contains("ran away") || msg.contains("non-finite")), "{msg}");
        }
        other => panic!("1.6 × the automatic step should diverge, got {other:?}"),
    }
}
