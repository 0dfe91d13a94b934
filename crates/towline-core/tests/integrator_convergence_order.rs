//! Observed convergence order of each integrator on a smooth transient (issue 2, item 5):
//! a heavy cable swings back after the current that held it streamed out drops. The reference is
//! RK4 at a step 16 times finer than the finest tested step.

mod common;

use towline_core::cable::{Cable, CableProperties, CableState, EndBody, EndCondition, InternalDamping};
use towline_core::environment::Environment;
use towline_core::flow::UniformFlow;
use towline_core::integrate::{step_size, GeneralizedAlpha, GeneralizedAlphaParameters, Integrator, Rk4};
use towline_core::kinematics::FixedMotion;
use towline_core::simulation::{run, RunParameters};
use towline_core::statics::{seed, solve_steady, SteadyParameters};
use towline_core::system::CableSystem;
use towline_core::Vec3;

fn cable() -> Cable {
    let props = CableProperties {
        length: 1.0,
        mass_per_length: 0.5,
        axial_stiffness: 2e3,
        internal_damping: InternalDamping::Ratio(1.0),
        // |v|v drag is only C¹ where its argument changes sign, which would cap the observed
        // order; axial flow reverses during the swing, so tangential drag is off, and the body
        // has drag only across the current (whose relative velocity never vanishes).
        tangential_drag: 0.0,
        ..CableProperties::default()
    };
    // The per-axis law, with which this transient keeps every segment taut (with the isotropic
    // law's larger body drag the error stops falling near 1e-8 m, the mark of a kink).
    let body = EndBody {
        mass: 0.3,
        volume: 1e-4,
        drag_coefficients: [0.0, 1.0, 0.0],
        drag_law: towline_core::cable::DragLaw::PerAxis,
        ..EndBody::default()
    };
    Cable::new(props, body, 5, EndCondition::Free).unwrap()
}

fn final_state(make: &dyn Fn(&CableSystem) -> Box<dyn Integrator>, dt: f64) -> CableState {
    let cable = cable();
    // A cross current keeps the relative velocity away from zero, where |v|v is only C¹.
    let flow = UniformFlow::new(Vec3::new(0.0, 0.8, 0.0));
    let sys = CableSystem::new(&cable, &flow, &FixedMotion);
    // Start from the steady shape in a stronger current with an along-stream part, then let the
    // cable swing back: a smooth transient in which every segment stays taut.
    let start_flow = UniformFlow::new(Vec3::new(1.5, 0.8, 0.0));
    let start = CableSystem { flow: &start_flow, ..sys };
    let mut state = seed::straight(&start, 0.0);
    solve_steady(&start, &mut state, SteadyParameters::default()).unwrap();
    let mut integrator = make(&sys);
    let params = RunParameters { duration: 0.4, time_step: dt, output_interval: 1.0, limits: Default::default() };
    run(&sys, &mut state, integrator.as_mut(), &params, &mut |_, _| true).unwrap();
    state
}

fn error(a: &CableState, b: &CableState) -> f64 {
    a.positions.iter().zip(&b.positions).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max)
}

fn observed_orders(make: &dyn Fn(&CableSystem) -> Box<dyn Integrator>, steps: &[f64]) -> Vec<f64> {
    let rk4 = |s: &CableSystem| -> Box<dyn Integrator> { Box::new(Rk4::new(s)) };
    let reference = final_state(&rk4, steps[steps.len() - 1] / 16.0);
    let errors: Vec<f64> = steps.iter().map(|&dt| error(&final_state(make, dt), &reference)).collect();
    eprintln!("steps {steps:?} errors {errors:?}");
    errors.windows(2).zip(steps.windows(2)).map(|(e, h)| (e[0] / e[1]).ln() / (h[0] / h[1]).ln()).collect()
}

fn auto_step() -> f64 {
    step_size::rk4_auto(&cable(), &Environment::default(), None)
}

#[test]
fn rk4_is_fourth_order() {
    let h = auto_step();
    let make = |s: &CableSystem| -> Box<dyn Integrator> { Box::new(Rk4::new(s)) };
    let orders = observed_orders(&make, &[h / 8.0, h / 16.0, h / 32.0]);
    eprintln!("RK4 observed orders {orders:?}");
    for p in orders {
        assert!((3.7..=4.3).contains(&p), "observed order {p}");
    }
}

#[test]
fn generalized_alpha_is_second_order() {
    let h = auto_step();
    for rho in [1.0, 0.6, 0.0] {
        let make = move |s: &CableSystem| -> Box<dyn Integrator> {
            let params = GeneralizedAlphaParameters { rho_infinity: rho, tolerance: 1e-13, ..Default::default() };
            Box::new(GeneralizedAlpha::new(s, params))
        };
        let orders = observed_orders(&make, &[h / 4.0, h / 8.0, h / 16.0]);
        eprintln!("generalised-alpha rho_inf={rho}: observed orders {orders:?}");
        for p in orders {
            assert!((1.9..=2.1).contains(&p), "rho_inf {rho}: observed order {p}");
        }
    }
}
