//! Shared problems and independent references for the validation tests.
#![allow(dead_code)]

use towline_core::cable::{Cable, CableProperties, CableState, DragLaw, EndBody, EndCondition};
use towline_core::environment::Environment;
use towline_core::Vec3;

/// The paper's Table 1 cable (6 m) with its buoy.
pub fn paper_cable(segments: usize) -> Cable {
    Cable::new(CableProperties::default(), EndBody::default(), segments, EndCondition::Free).unwrap()
}

/// The towing-tank case of the paper's §3 (Guan): 3 m nylon cable with a 1 kg cuboid body.
pub fn tank_cable(segments: usize) -> Cable {
    let props = CableProperties {
        length: 3.0,
        diameter: 0.01,
        mass_per_length: 0.082,
        normal_drag: 1.2,
        tangential_drag: 0.025,
        ..CableProperties::default()
    };
    let body = EndBody {
        mass: 1.0,
        volume: 0.075 * 0.048 * 0.056,
        added_mass: 0.5,
        drag_coefficients: [1.05, 0.0, 0.1],
        drag_areas: [0.0036, 0.0036, 0.0036],
        drag_law: DragLaw::PerAxis,
    };
    Cable::new(props, body, segments, EndCondition::Free).unwrap()
}

/// Steady shape of the continuous cable in a uniform relative stream, integrated from the free
/// end with a fine fixed-step RK4 on the continuous equations (independent of the lumped
/// model's code):
///
/// `G(σ)` is the total external force on the piece between the free end and unstretched arc
/// length σ from it; the tension there balances it, `T t̂ = −G`, so `dG/dσ = f(t̂)` and
/// `dX/dσ = t̂ (1 + |G|/EA)` with `t̂ = −G/|G|`. Here `f` is net buoyancy plus the normal and
/// tangential drag per unit length on the relative velocity `u_rel`, and `G(0)` is the end
/// body's drag plus net buoyancy (drag per axis of E).
///
/// Returns positions relative to the tow point at arc lengths `s` measured from the tow point.
pub fn continuous_steady_shape(cable: &Cable, env: &Environment, u_rel: Vec3, s: &[f64]) -> Vec<Vec3> {
    let p = cable.properties;
    let rho = env.density;
    let area = std::f64::consts::PI * p.diameter * p.diameter / 4.0;
    let w = (rho * area - p.mass_per_length) * env.gravity;
    let kn = 0.5 * rho * p.normal_drag * p.diameter;
    let kt = 0.5 * rho * p.tangential_drag * std::f64::consts::PI * p.diameter;
    let force = |g: Vec3| -> Vec3 {
        let t = -g / g.norm();
        let vt = t * t.dot(&u_rel);
        let vn = u_rel - vt;
        Vec3::new(0.0, 0.0, w) + vn * (kn * vn.norm()) + vt * (kt * vt.norm())
    };
    let b = cable.end_body;
    let mut g0 = Vec3::new(0.0, 0.0, (rho * b.volume - b.mass) * env.gravity);
    for k in 0..3 {
        g0[k] += 0.5 * rho * b.drag_coefficients[k] * b.drag_areas[k] * u_rel[k].abs() * u_rel[k];
    }
    let ea = p.axial_stiffness;
    let rhs = |y: &(Vec3, Vec3)| -> (Vec3, Vec3) {
        let g = y.0;
        let t = -g / g.norm();
        (force(g), t * (1.0 + g.norm() / ea))
    };
    let steps = 40_000;
    let h = p.length / steps as f64;
    let mut y = (g0, Vec3::zeros());
    let mut xs = Vec::with_capacity(steps + 1);
    xs.push(y.1);
    for _ in 0..steps {
        let k1 = rhs(&y);
        let k2 = rhs(&(y.0 + k1.0 * (h / 2.0), y.1 + k1.1 * (h / 2.0)));
        let k3 = rhs(&(y.0 + k2.0 * (h / 2.0), y.1 + k2.1 * (h / 2.0)));
        let k4 = rhs(&(y.0 + k3.0 * h, y.1 + k3.1 * h));
        y.0 += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0);
        y.1 += (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0);
        xs.push(y.1);
    }
    let tow = xs[steps];
    s.iter()
        .map(|&si| {
            // σ = L − s, interpolated linearly between the fine steps (error ~ h², negligible).
            let sigma = (p.length - si) / h;
            let k = (sigma.floor() as usize).min(steps - 1);
            let frac = sigma - k as f64;
            xs[k] * (1.0 - frac) + xs[k + 1] * frac - tow
        })
        .collect()
}

/// Largest distance between the nodes of `state` (relative to node 0) and `reference`.
pub fn max_deviation(state: &CableState, reference: &[Vec3]) -> f64 {
    let x0 = state.positions[0];
    state.positions.iter().zip(reference).map(|(x, r)| ((x - x0) - r).norm()).fold(0.0, f64::max)
}

/// Unstretched arc lengths of the nodes from the tow point.
pub fn node_arc_lengths(cable: &Cable) -> Vec<f64> {
    (0..cable.nodes()).map(|i| i as f64 * cable.segment_length).collect()
}
