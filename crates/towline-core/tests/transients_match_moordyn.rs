//! Transients against MoorDyn 2.7 (docs/validation.md, "Transients against MoorDyn"): the
//! paper's Table 1 cable with its buoy, isotropic end-body drag, started from MoorDyn's own
//! initial line; the free end's path every 0.1 s and the tow force, against MoorDyn's RK4 at
//! dtM = 5e-5 s. The fixtures come from `scripts/moordyn_transient_fixture.py`.

use towline_core::cable::{Cable, CableProperties, CableState, DragLaw, EndBody, EndCondition};
use towline_core::environment::Environment;
use towline_core::flow::UniformFlow;
use towline_core::integrate::{step_size, AdaptiveParameters, GeneralizedAlpha, GeneralizedAlphaParameters, Integrator, Rk4, StepControl};
use towline_core::kinematics::{FixedMotion, Motion, Pose};
use towline_core::simulation::{run_controlled, RunParameters, RunReport};
use towline_core::system::CableSystem;
use towline_core::Vec3;

/// MoorDyn's line at t = 0 and its history.
struct Fixture {
    start: Vec<Vec3>,
    /// (t, end, force of the line on the tow point)
    rows: Vec<(f64, Vec3, Vec3)>,
}

fn fixture(name: &str) -> Fixture {
    let path = format!("{}/tests/fixtures/moordyn_{name}.csv", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let (mut start, mut rows) = (Vec::new(), Vec::new());
    let mut block = 0;
    for line in text.lines() {
        if line.starts_with('#') {
            continue;
        }
        if line.starts_with("node,") || line.starts_with("t,") {
            block += 1;
            continue;
        }
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        if block == 1 {
            start.push(Vec3::new(v[1], v[2], v[3]));
        } else {
            rows.push((v[0], Vec3::new(v[1], v[2], v[3]), Vec3::new(v[4], v[5], v[6])));
        }
    }
    Fixture { start, rows }
}

/// The tow point of the `circle` fixture: from rest, a smoothstep speed ramp to 2 m/s over 3 s
/// on a 10 m circle turning to port.
struct Circle;

impl Motion for Circle {
    fn pose(&self, t: f64) -> Pose {
        let (r, speed, ramp) = (10.0, 2.0, 3.0);
        let (s, v) = if t < ramp {
            let u = (t / ramp).max(0.0);
            (speed * ramp * (u.powi(3) - 0.5 * u.powi(4)), speed * u * u * (3.0 - 2.0 * u))
        } else {
            (speed * (t - 0.5 * ramp), speed)
        };
        let th = s / r;
        Pose {
            position: Vec3::new(r * th.sin(), r * (1.0 - th.cos()), 0.0),
            velocity: Vec3::new(v * th.cos(), v * th.sin(), 0.0),
            ..Pose::identity()
        }
    }

    fn is_steady(&self) -> bool {
        false
    }
}

fn paper_cable() -> Cable {
    Cable::new(CableProperties::default(), EndBody::default(), 60, EndCondition::Free).unwrap()
}

/// towline's free-end history every 0.1 s and its final tow force, from MoorDyn's start.
fn run(system: &CableSystem, fx: &Fixture, integrator: &mut dyn Integrator, control: StepControl) -> (Vec<(f64, Vec3)>, Vec3) {
    let mut state = CableState::zeros(system.cable.nodes(), 0.0);
    state.positions.copy_from_slice(&fx.start);
    let duration = fx.rows.last().unwrap().0;
    let params = RunParameters { duration, time_step: 1e-3, output_interval: 0.1, limits: Default::default() };
    let mut ends = Vec::new();
    let mut ws = system.workspace();
    let mut force = Vec3::zeros();
    let mut report = RunReport::default();
    run_controlled(
        system,
        &mut state,
        integrator,
        &params,
        &control,
        &mut |s, _| {
            ends.push((s.time, s.positions[60]));
            system.evaluate(s.time, &s.positions, &s.velocities, &mut ws, false);
            force = system.tow_force(&ws, &Vec3::zeros());
            true
        },
        &mut report,
    )
    .unwrap();
    (ends, force)
}

/// The largest distance of the end from MoorDyn's over the history, m, and when.
fn worst(fx: &Fixture, ends: &[(f64, Vec3)]) -> (f64, f64) {
    assert_eq!(ends.len(), fx.rows.len());
    let mut w = (0.0, 0.0);
    for ((t, e), (tm, em, _)) in ends.iter().zip(&fx.rows) {
        assert!((t - tm).abs() < 1e-6, "{t} vs {tm}");
        let d = (e - em).norm();
        if d > w.0 {
            w = (d, *t);
        }
    }
    w
}

fn integrators(system: &CableSystem) -> Vec<(&'static str, Box<dyn Integrator>, StepControl)> {
    // RK4 at its automatic step, rounded down to divide the 0.1 s output interval.
    let rk4 = 0.1 / (0.1 / step_size::rk4_auto_in_stream(system.cable, &system.env, None, 4.0)).ceil();
    vec![
        ("rk4", Box::new(Rk4::new(system)), StepControl::Fixed(rk4)),
        (
            "implicit adaptive",
            Box::new(GeneralizedAlpha::new(system, GeneralizedAlphaParameters::default())),
            StepControl::Adaptive(AdaptiveParameters { max_step: 0.1, ..AdaptiveParameters::default() }),
        ),
    ]
}

#[test]
fn a_sudden_start_in_a_stream_follows_moordyn_to_centimetres() {
    let fx = fixture("sudden_start");
    let cable = paper_cable();
    let flow = UniformFlow::new(Vec3::new(4.0, 0.0, 0.0));
    let system = CableSystem::new(&cable, &flow, &FixedMotion).with_env(Environment::default());
    for (name, mut integrator, control) in integrators(&system) {
        let (ends, force) = run(&system, &fx, integrator.as_mut(), control);
        let (d, t) = worst(&fx, &ends);
        assert!(d < 0.02, "{name}: the end is {d:.4} m from MoorDyn's at t = {t} s");
        // The steady tow force: towline's is what the tow point exerts on the cable, MoorDyn's
        // what the line exerts on the point.
        let f_md = fx.rows.last().unwrap().2;
        let rel = (force.norm() - f_md.norm()).abs() / f_md.norm();
        assert!(rel < 0.01, "{name}: tow force {force} vs MoorDyn {f_md} ({:.2}%)", 100.0 * rel);
        eprintln!(
            "sudden start, {name}: worst end distance {:.2} mm at t = {t} s; tow force {:.3} N vs {:.3} N",
            1e3 * d,
            force.norm(),
            f_md.norm()
        );
    }
    // The per-axis law is what made the buoy rise too fast: it misses MoorDyn by centimetres.
    let per_axis =
        Cable::new(CableProperties::default(), EndBody { drag_law: DragLaw::PerAxis, ..EndBody::default() }, 60, EndCondition::Free)
            .unwrap();
    let system = CableSystem::new(&per_axis, &flow, &FixedMotion);
    let (name, mut integrator, control) = integrators(&system).remove(0);
    let (ends, _) = run(&system, &fx, integrator.as_mut(), control);
    let (d, t) = worst(&fx, &ends);
    assert!(d > 0.03, "{name} with the per-axis law: {d:.4} m at t = {t} s");
    eprintln!("sudden start, per-axis law, {name}: worst end distance {:.1} mm at t = {t} s", 1e3 * d);
}

#[test]
fn a_tow_point_accelerated_onto_a_circle_follows_moordyn_to_centimetres() {
    let fx = fixture("circle");
    let cable = paper_cable();
    let flow = UniformFlow::default();
    let system = CableSystem::new(&cable, &flow, &Circle);
    for (name, mut integrator, control) in integrators(&system) {
        let (ends, _) = run(&system, &fx, integrator.as_mut(), control);
        let (d, t) = worst(&fx, &ends);
        assert!(d < 0.02, "{name}: the end is {d:.4} m from MoorDyn's at t = {t} s");
        eprintln!("circle, {name}: worst end distance {:.2} mm at t = {t} s", 1e3 * d);
    }
}
