//! A heavy elastic cable held at both ends in still water against the analytic elastic
//! catenary (Irvine, "Cable Structures", 1981, §2.2), for the static solver and for an
//! implicit run to rest.

use towline_core::cable::{Cable, CableProperties, CableState, EndBody, EndCondition};
use towline_core::environment::Environment;
use towline_core::flow::UniformFlow;
use towline_core::integrate::{GeneralizedAlpha, GeneralizedAlphaParameters};
use towline_core::kinematics::FixedMotion;
use towline_core::simulation::{is_steady, run, RunParameters};
use towline_core::statics::{seed, solve_steady, SteadyParameters};
use towline_core::system::CableSystem;
use towline_core::Vec3;

/// Elastic catenary from support A at the origin: with H the horizontal tension, V0 the
/// vertical tension component at A and w the weight per unstretched length,
/// `x(s) = H s/EA + (H/w)[asinh(V/H) − asinh(V0/H)]`,
/// `z(s) = (V0 s + w s²/2)/EA + (H/w)[√(1 + (V/H)²) − √(1 + (V0/H)²)]`, `V = V0 + w s`.
fn catenary_point(h: f64, v0: f64, w: f64, ea: f64, s: f64) -> (f64, f64) {
    let v = v0 + w * s;
    let x = h * s / ea + h / w * ((v / h).asinh() - (v0 / h).asinh());
    let z = (v0 * s + 0.5 * w * s * s) / ea + h / w * ((1.0 + (v / h).powi(2)).sqrt() - (1.0 + (v0 / h).powi(2)).sqrt());
    (x, z)
}

/// Solves for (H, V0) so that the end s = L lands at (span, rise), by Newton on 2 unknowns.
fn solve_catenary(w: f64, ea: f64, length: f64, span: f64, rise: f64) -> (f64, f64) {
    // Start from the inextensible catenary: √(L² − v²) = 2c sinh(span/2c), H = w c.
    let target = (length * length - rise * rise).sqrt();
    let (mut lo, mut hi) = (1e-3f64, 1e3f64);
    for _ in 0..200 {
        let c = (lo * hi).sqrt();
        if 2.0 * c * (span / (2.0 * c)).sinh() > target {
            lo = c;
        } else {
            hi = c;
        }
    }
    let c = (lo * hi).sqrt();
    let xm = span / 2.0 - c * (rise / length).atanh();
    let (mut h, mut v0) = (w * c, w * c * (-xm / c).sinh());
    for _ in 0..100 {
        let f = |h: f64, v0: f64| {
            let (x, z) = catenary_point(h, v0, w, ea, length);
            (x - span, z - rise)
        };
        let (fx, fz) = f(h, v0);
        if fx.abs() + fz.abs() < 1e-14 {
            break;
        }
        let e = 1e-7;
        let (ax, az) = f(h + e * h, v0);
        let (bx, bz) = f(h, v0 + e * h);
        let (j11, j21) = ((ax - fx) / (e * h), (az - fz) / (e * h));
        let (j12, j22) = ((bx - fx) / (e * h), (bz - fz) / (e * h));
        let det = j11 * j22 - j12 * j21;
        h -= (fx * j22 - fz * j12) / det;
        v0 -= (j11 * fz - j21 * fx) / det;
    }
    (h, v0)
}

fn heavy_cable(segments: usize, anchor: Vec3) -> Cable {
    // A chain-like heavy cable, soft enough for a visible elastic stretch (strain ~ 1e-3).
    let props = CableProperties { length: 3.0, diameter: 0.01, mass_per_length: 0.5, axial_stiffness: 5e3, ..Default::default() };
    Cable::new(props, EndBody::none(), segments, EndCondition::Anchored(anchor)).unwrap()
}

fn deviation(cable: &Cable, state: &CableState, env: &Environment, anchor: Vec3) -> f64 {
    let p = cable.properties;
    let w = -cable.net_buoyancy_per_length(env.density, env.gravity);
    let (h, v0) = solve_catenary(w, p.axial_stiffness, p.length, anchor.x, anchor.z);
    (0..cable.nodes())
        .map(|i| {
            let (x, z) = catenary_point(h, v0, w, p.axial_stiffness, i as f64 * cable.segment_length);
            (state.positions[i] - Vec3::new(x, 0.0, z)).norm()
        })
        .fold(0.0, f64::max)
}

#[test]
fn static_solution_matches_the_elastic_catenary() {
    let env = Environment::default();
    let anchor = Vec3::new(2.4, 0.0, 0.5);
    let mut devs = Vec::new();
    for n in [15, 60] {
        let cable = heavy_cable(n, anchor);
        let flow = UniformFlow::default();
        let sys = CableSystem::new(&cable, &flow, &FixedMotion).with_env(env);
        let mut state = seed::catenary(&sys, 0.0, &anchor);
        solve_steady(&sys, &mut state, SteadyParameters::default()).unwrap();
        let dev = deviation(&cable, &state, &env, anchor);
        eprintln!("catenary N={n}: max deviation {dev:.3e} m");
        devs.push(dev);
    }
    assert!(devs[1] < 1e-4 * 3.0, "N=60 deviation {:.3e} m", devs[1]);
    assert!(devs[1] < devs[0] / 8.0, "second-order convergence: {devs:?}");
}

#[test]
fn implicit_run_settles_onto_the_elastic_catenary() {
    let env = Environment::default();
    let anchor = Vec3::new(2.0, 0.0, -0.8);
    let cable = heavy_cable(60, anchor);
    let flow = UniformFlow::default();
    let sys = CableSystem::new(&cable, &flow, &FixedMotion).with_env(env);
    // Start from a straight chord, stretched to its full length: it falls and swings to rest.
    let mut state = seed::catenary(&sys, 0.0, &anchor);
    for (i, x) in state.positions.iter_mut().enumerate() {
        *x = anchor * (i as f64 / cable.segments as f64);
    }
    let mut ga = GeneralizedAlpha::new(&sys, GeneralizedAlphaParameters::default());
    let params = RunParameters { duration: 60.0, time_step: 0.01, output_interval: 40.0, limits: Default::default() };
    run(&sys, &mut state, &mut ga, &params, &mut |_, _| true).unwrap();
    let speed = state.velocities.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let dev = deviation(&cable, &state, &env, anchor);
    eprintln!("catenary implicit run N=60: max deviation {dev:.3e} m, max node speed {speed:.3e} m/s");
    // Quadratic drag in still water damps the last swing slowly (amplitude ~ 1/t).
    assert!(is_steady(&sys, &state, 1e-2));
    assert!(dev < 1e-3 * 3.0, "deviation {dev:.3e} m");
}
