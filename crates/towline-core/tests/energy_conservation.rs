//! With drag and damping off, the cable is a conservative system: kinetic (with added mass)
//! plus elastic, bending and gravitational energy stays constant (issue 2, item 5). RK4
//! conserves it to its truncation error; generalised-α with ρ∞ = 1 (the trapezoidal rule)
//! keeps it bounded; with ρ∞ < 1 it only ever removes energy, never adds it.

use towline_core::cable::{Cable, CableProperties, CableState, EndBody, EndCondition, InternalDamping};
use towline_core::energy::energies;
use towline_core::environment::Environment;
use towline_core::flow::UniformFlow;
use towline_core::integrate::{step_size, GeneralizedAlpha, GeneralizedAlphaParameters, Integrator, Rk4};
use towline_core::kinematics::FixedMotion;
use towline_core::simulation::{run, RunParameters};
use towline_core::statics::{seed, solve_steady, SteadyParameters};
use towline_core::system::CableSystem;
use towline_core::Vec3;

fn conservative_cable() -> Cable {
    let props = CableProperties {
        length: 2.0,
        mass_per_length: 0.4,
        axial_stiffness: 5e3,
        bending_stiffness: 0.02,
        normal_drag: 0.0,
        tangential_drag: 0.0,
        // Isotropic added mass keeps the mass matrix independent of the shape, so the system
        // is exactly Hamiltonian.
        normal_added_mass: 1.0,
        tangential_added_mass: 1.0,
        internal_damping: InternalDamping::Ratio(0.0),
        ..CableProperties::default()
    };
    let body = EndBody { mass: 0.5, volume: 1e-4, drag_coefficients: [0.0; 3], ..EndBody::default() };
    Cable::new(props, body, 10, EndCondition::Free).unwrap()
}

/// The hanging equilibrium set swinging as a rigid pendulum at (0.3, 1.5, 0) rad/s.
fn swinging_start(sys: &CableSystem) -> CableState {
    let mut state = seed::straight(sys, 0.0);
    solve_steady(sys, &mut state, SteadyParameters::default()).unwrap();
    let omega = Vec3::new(0.3, 1.5, 0.0);
    for (x, v) in state.positions.iter().zip(state.velocities.iter_mut()) {
        *v = omega.cross(x);
    }
    state
}

/// Total energy at every output over a 3 s swing: the cable hangs in equilibrium and is set
/// swinging as a rigid pendulum at 1.5 rad/s about the tow point, so that it stays taut and
/// smooth (a snapping slack cable would send energy into axial waves that no fixed step
/// resolves).
fn energy_history(make: &dyn Fn(&CableSystem) -> Box<dyn Integrator>, dt: f64) -> Vec<f64> {
    let cable = conservative_cable();
    let flow = UniformFlow::default();
    let sys = CableSystem::new(&cable, &flow, &FixedMotion);
    let mut state = swinging_start(&sys);
    let mut ws = sys.workspace();
    let mut integrator = make(&sys);
    let mut totals = Vec::new();
    let params = RunParameters { duration: 3.0, time_step: dt, output_interval: 0.01, limits: Default::default() };
    run(&sys, &mut state, integrator.as_mut(), &params, &mut |s, _| {
        totals.push(energies(&sys, s, &mut ws).total());
        true
    })
    .unwrap();
    totals
}

/// Energy scale: the initial kinetic energy of the swing, J.
fn scale() -> f64 {
    let cable = conservative_cable();
    let flow = UniformFlow::default();
    let sys = CableSystem::new(&cable, &flow, &FixedMotion);
    energies(&sys, &swinging_start(&sys), &mut sys.workspace()).kinetic
}

#[test]
fn rk4_conserves_energy() {
    let dt = step_size::rk4_auto(&conservative_cable(), &Environment::default(), None);
    let e = energy_history(&|s| Box::new(Rk4::new(s)), dt);
    let drift = e.iter().map(|x| (x - e[0]).abs()).fold(0.0, f64::max);
    eprintln!("RK4 dt {dt:.3e}: largest energy change {drift:.3e} J of scale {:.3} J", scale());
    assert!(drift < 1e-6 * scale(), "energy changed by {drift:.3e} J");
}

#[test]
fn trapezoidal_generalized_alpha_keeps_energy_bounded() {
    let make = |s: &CableSystem| -> Box<dyn Integrator> {
        Box::new(GeneralizedAlpha::new(s, GeneralizedAlphaParameters { rho_infinity: 1.0, tolerance: 1e-12, ..Default::default() }))
    };
    let e = energy_history(&make, 1e-3);
    let drift = e.iter().map(|x| (x - e[0]).abs()).fold(0.0, f64::max);
    eprintln!("generalised-alpha rho=1 dt 1e-3: largest energy change {drift:.3e} J");
    assert!(drift < 1e-5 * scale(), "energy changed by {drift:.3e} J");
}

#[test]
fn dissipative_generalized_alpha_never_adds_energy() {
    let make = |s: &CableSystem| -> Box<dyn Integrator> { Box::new(GeneralizedAlpha::new(s, GeneralizedAlphaParameters::default())) };
    let e = energy_history(&make, 5e-3);
    let gain = e.iter().map(|x| x - e[0]).fold(f64::MIN, f64::max);
    let loss = e[0] - e[e.len() - 1];
    eprintln!("generalised-alpha rho=0.6 dt 5e-3: largest gain {gain:.3e} J, loss over 3 s {loss:.3e} J");
    assert!(gain < 1e-6 * scale());
    assert!(loss > 0.0);
}
