//! Cable–hull contact (issue 3, items 5 and 6): a heavy cable hanging from a point above the
//! hull drapes over it with no node inside, for the implicit integrator, RK4 and the static
//! solver; the paper's buoyant cable towed from paper-6 at 4 m/s streams free of the hull.

use towline_core::cable::{Cable, CableProperties, CableState, EndBody, EndCondition};
use towline_core::environment::Environment;
use towline_core::flow::UniformFlow;
use towline_core::forces::contact::{Contact, ContactParameters};
use towline_core::integrate::{step_size, GeneralizedAlpha, GeneralizedAlphaParameters, Integrator, Rk4};
use towline_core::kinematics::{FixedMotion, Motion, StraightMotion};
use towline_core::simulation::{run, RunParameters};
use towline_core::statics::{seed, solve_steady, SteadyParameters};
use towline_core::surface::Surface;
use towline_core::system::CableSystem;
use towline_core::Vec3;
use towline_vehicle::geometry::suboff::hull;
use towline_vehicle::geometry::suboff::surface::SuboffSurface;
use towline_vehicle::tow_points;

fn heavy_cable() -> Cable {
    let props = CableProperties { length: 1.6, mass_per_length: 0.3, axial_stiffness: 2e4, ..CableProperties::default() };
    Cable::new(props, EndBody::none(), 32, EndCondition::Free).unwrap()
}

/// Least signed distance of any node centre after the tow point, m.
fn least_distance(surface: &dyn Surface, state: &CableState) -> f64 {
    state.positions.iter().skip(1).map(|x| surface.query(x).distance).fold(f64::MAX, f64::min)
}

/// The heavy cable hanging from a point above the hull's top, aft of the sail, 0.25 m clear,
/// with contact on.
fn drape_system<'a>(cable: &'a Cable, flow: &'a UniformFlow, surface: &'a SuboffSurface) -> CableSystem<'a> {
    CableSystem::new(cable, flow, &FixedMotion)
        .with_tow_point(Vec3::new(-2.3, 0.0, hull::R_MAX + 0.25))
        .with_contact(Contact { surface, parameters: ContactParameters::default() })
}

fn drape(make: &dyn Fn(&CableSystem) -> Box<dyn Integrator>, dt: f64, duration: f64) -> (f64, CableState) {
    let surface = SuboffSurface::aff8();
    let cable = heavy_cable();
    let flow = UniformFlow::default();
    let sys = drape_system(&cable, &flow, &surface);
    // Released horizontally to port, clear of the hull: it falls onto the hull's side.
    let mut state = seed::straight_line(&sys, 0.0, &Vec3::new(0.0, 1.0, 0.0), 0.0);
    let mut integrator = make(&sys);
    let mut worst = f64::MAX;
    let params = RunParameters { duration, time_step: dt, output_interval: 0.01, limits: Default::default() };
    run(&sys, &mut state, integrator.as_mut(), &params, &mut |s, _| {
        worst = worst.min(least_distance(&surface, s));
        true
    })
    .unwrap();
    (worst, state)
}

fn check_draped(worst: f64, state: &CableState) {
    let surface = SuboffSurface::aff8();
    let touching = state.positions.iter().skip(1).filter(|x| surface.query(x).distance < 0.005 + 1e-3).count();
    let below_top = state.positions.iter().filter(|x| x.z < 0.0).count();
    eprintln!("least node distance over the run {worst:.2e} m; {touching} nodes touching, {below_top} below the axis");
    assert!(worst >= -1e-3, "a node went {:.2e} m inside the hull", -worst);
    assert!(touching >= 5, "the cable lies on the hull");
    assert!(below_top >= 3, "the cable hangs down the hull's side");
}

#[test]
fn heavy_cable_drapes_over_the_hull_implicit() {
    let make = |s: &CableSystem| -> Box<dyn Integrator> { Box::new(GeneralizedAlpha::new(s, GeneralizedAlphaParameters::default())) };
    let (worst, state) = drape(&make, 2e-3, 8.0);
    check_draped(worst, &state);
}

#[test]
fn heavy_cable_drapes_over_the_hull_rk4() {
    let cable = heavy_cable();
    let dt = step_size::rk4_auto(&cable, &Environment::default(), Some(&ContactParameters::default()));
    let make = |s: &CableSystem| -> Box<dyn Integrator> { Box::new(Rk4::new(s)) };
    let (worst, state) = drape(&make, dt, 3.0);
    let surface = SuboffSurface::aff8();
    assert!(worst >= -1e-3, "a node went {:.2e} m inside the hull", -worst);
    assert!(state.positions.iter().skip(1).any(|x| surface.query(x).distance < 0.006), "in contact after 3 s");
}

#[test]
fn static_solver_drapes_with_contact() {
    let surface = SuboffSurface::aff8();
    let cable = heavy_cable();
    let flow = UniformFlow::default();
    let sys = drape_system(&cable, &flow, &surface);
    // Start from the implicit run's end state, perturbed, and solve for equilibrium.
    let make = |s: &CableSystem| -> Box<dyn Integrator> { Box::new(GeneralizedAlpha::new(s, GeneralizedAlphaParameters::default())) };
    let (_, mut state) = drape(&make, 2e-3, 4.0);
    for (i, x) in state.positions.iter_mut().enumerate().skip(1) {
        x.y += 0.01 * (i as f64 * 0.7).sin();
    }
    solve_steady(&sys, &mut state, SteadyParameters::default()).unwrap();
    let worst = least_distance(&surface, &state);
    check_draped(worst, &state);
}

#[test]
fn paper_cable_at_paper6_streams_free_of_the_hull() {
    let surface = SuboffSurface::aff8();
    let cable = Cable::new(CableProperties::default(), EndBody::default(), 60, EndCondition::Free).unwrap();
    let flow = UniformFlow::default();
    let motion = StraightMotion { speed: 4.0 };
    let tow = tow_points::preset("paper-6").unwrap();
    let contact = Contact { surface: &surface, parameters: ContactParameters::default() };
    let sys = CableSystem::new(&cable, &flow, &motion).with_tow_point(tow).with_contact(contact);
    let mut state = seed::straight(&sys, 0.0);
    solve_steady(&sys, &mut state, SteadyParameters::default()).unwrap();
    let mut ga = GeneralizedAlpha::new(&sys, GeneralizedAlphaParameters::default());
    let params = RunParameters { duration: 5.0, time_step: 0.01, output_interval: 5.0, limits: Default::default() };
    run(&sys, &mut state, &mut ga, &params, &mut |_, _| true).unwrap();
    let pose = motion.pose(state.time);
    let gaps: Vec<f64> = state.positions.iter().map(|x| surface.query(&pose.to_body(x)).distance - 0.005).collect();
    let touching: Vec<usize> = (1..gaps.len()).filter(|&i| gaps[i] < 1e-4).collect();
    eprintln!("nodes touching: {touching:?}; gap at s = 1 m: {:.4} m; end at {:?}", gaps[10], pose.to_body(&state.positions[60]));
    // It leaves the tow point on the hull's top tangentially: at most the first node rests on it.
    assert!(touching.iter().all(|&i| i <= 1), "touching {touching:?}");
    assert!(gaps[10] > 0.02 && gaps[60] > 0.1);
    let end = pose.to_body(&state.positions[60]);
    assert!(end.x < -7.0 && end.z > hull::R_MAX);
}
