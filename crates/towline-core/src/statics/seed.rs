//! Starting shapes for the static solver and for `initial.shape = "straight"`.

use crate::cable::{Cable, CableState};
use crate::forces::end_body;
use crate::system::CableSystem;
use crate::Vec3;

/// A straight, stretched line from the tow point along `direction` with the given strain.
pub fn straight_line(system: &CableSystem, t: f64, direction: &Vec3, strain: f64) -> CableState {
    let cable = system.cable;
    let (x0, v0) = system.tow_kinematics(t);
    let mut state = CableState::zeros(cable.nodes(), t);
    let step = cable.segment_length * (1.0 + strain);
    let d = direction.normalize();
    for i in 0..cable.nodes() {
        state.positions[i] = x0 + d * (step * i as f64);
        state.velocities[i] = v0;
    }
    system.apply_boundary(t, &mut state.positions, &mut state.velocities);
    state
}

/// The direction the cable streams in (unit vector): the fluid velocity relative to the tow
/// point at the tow point, or along the net buoyancy (up or down) in still water. This is how
/// `initial.shape = "straight"` lays out the cable (docs/scenario.md).
pub fn stream_direction(system: &CableSystem, t: f64) -> Vec3 {
    let (x0, v0) = system.tow_kinematics(t);
    let rel = stream_at_tow_point(system, t, &x0) - v0;
    if rel.norm() > 1e-9 {
        rel.normalize()
    } else {
        let pose = system.motion.pose(t);
        let aft = pose.rotation * Vec3::new(-1.0, 0.0, 0.0);
        let lift = net_lift(system.cable, system.env.density, system.env.gravity);
        if lift.abs() > 0.0 {
            Vec3::new(0.0, 0.0, lift.signum())
        } else {
            aft
        }
    }
}

/// The fluid velocity that streams past the tow point: the free stream where the field has
/// one (a tow point on the hull sits in the boundary layer, whose local flow says little about
/// where the cable goes), else the local flow.
fn stream_at_tow_point(system: &CableSystem, t: f64, x0: &Vec3) -> Vec3 {
    system.flow.free_stream(t).unwrap_or_else(|| {
        let mut u = [Vec3::zeros()];
        system.flow.velocities(t, &[*x0], &mut u);
        u[0]
    })
}

/// Net upward force of the whole cable and its end body in water, N.
fn net_lift(cable: &Cable, density: f64, gravity: f64) -> f64 {
    let mut f = cable.net_buoyancy_per_length(density, gravity) * cable.properties.length;
    if cable.has_end_body() {
        f += end_body::net_buoyancy(&cable.end_body, density, gravity);
    }
    f
}

/// The straight seed for a free-ended cable: the line of the resultant pull of drag and net
/// buoyancy on a cable lying along the stream, stretched by that pull.
pub fn straight(system: &CableSystem, t: f64) -> CableState {
    let cable = system.cable;
    let env = &system.env;
    let (x0, v0) = system.tow_kinematics(t);
    let rel = stream_at_tow_point(system, t, &x0) - v0;
    let dir = stream_direction(system, t);
    let p = &cable.properties;
    let rho = env.density;
    let mut pull = Vec3::new(0.0, 0.0, net_lift(cable, rho, env.gravity));
    // Tangential drag of a cable lying along the stream, plus the end body's drag.
    pull += rel * (0.5 * rho * p.tangential_drag * std::f64::consts::PI * p.diameter * p.length * rel.norm());
    if cable.has_end_body() {
        let rot = system.motion.pose(t).matrix();
        pull += end_body::drag(&cable.end_body, rho, &rot, &rel);
    }
    let direction = if pull.norm() > 1e-12 { pull.normalize() } else { dir };
    let strain = pull.norm() / p.axial_stiffness;
    straight_line(system, t, &direction, strain)
}

/// The inextensible catenary through the tow point and the anchor `b` (both frame E), sagging
/// down for a heavy cable and up for a buoyant one; a straight line when the span is taut.
pub fn catenary(system: &CableSystem, t: f64, b: &Vec3) -> CableState {
    let cable = system.cable;
    let (a, _) = system.tow_kinematics(t);
    let length = cable.properties.length;
    let chord = b - a;
    if chord.norm() >= length * (1.0 - 1e-9) {
        return straight_line(system, t, &chord, chord.norm() / length - 1.0);
    }
    let horizontal = Vec3::new(chord.x, chord.y, 0.0);
    let span = horizontal.norm();
    let rise = chord.z;
    let sag_sign = if cable.net_buoyancy_per_length(system.env.density, system.env.gravity) > 0.0 { -1.0 } else { 1.0 };
    let mut state = straight_line(system, t, &chord, 0.0);
    if span < 1e-6 * length {
        return state;
    }
    let hdir = horizontal / span;
    // Solve √(L² − v²) = 2c sinh(h / 2c) for the catenary parameter c by bisection on ln c.
    let target = (length * length - rise * rise).sqrt();
    let f = |c: f64| 2.0 * c * (span / (2.0 * c)).sinh() - target;
    let (mut lo, mut hi) = ((span * 1e-4).ln(), (span * 1e4).ln());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid.exp()) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let c = (0.5 * (lo + hi)).exp();
    // Shape z = s·(c cosh((x − x_m)/c) + z_0) with s = +1 for a sag; x_m from the end heights.
    let s = sag_sign;
    let xm = span / 2.0 - c * (s * rise / length).atanh();
    let z_of = |x: f64| s * c * ((x - xm) / c).cosh();
    let z0 = -z_of(0.0);
    let arc = |x: f64| c * (((x - xm) / c).sinh() - ((-xm) / c).sinh());
    let n = cable.segments;
    for i in 1..n {
        let target_s = length * i as f64 / n as f64;
        let (mut xl, mut xh) = (0.0, span);
        for _ in 0..100 {
            let xmid = 0.5 * (xl + xh);
            if arc(xmid) < target_s {
                xl = xmid;
            } else {
                xh = xmid;
            }
        }
        let x = 0.5 * (xl + xh);
        state.positions[i] = a + hdir * x + Vec3::new(0.0, 0.0, z_of(x) + z0);
    }
    state
}
