//! Weight and buoyancy (docs/theory.md): each node gets `(ρ A − m') g l_i` upward, and node N the end
//! body's `(ρ V − m) g`. A positively buoyant cable rises.

use crate::cable::Cable;
use crate::environment::Environment;
use crate::Vec3;

/// The constant upward force of weight and buoyancy on node `i`, N.
pub fn node_force(cable: &Cable, env: &Environment, i: usize) -> f64 {
    let mut f = cable.net_buoyancy_per_length(env.density, env.gravity) * cable.node_length[i];
    if i == cable.segments && cable.has_end_body() {
        f += super::end_body::net_buoyancy(&cable.end_body, env.density, env.gravity);
    }
    f
}

/// Writes the weight-and-buoyancy force of every node, N (frame E).
pub fn nodal_forces(cable: &Cable, env: &Environment, out: &mut [Vec3]) {
    for (i, f) in out.iter_mut().enumerate() {
        *f = Vec3::new(0.0, 0.0, node_force(cable, env, i));
    }
}

/// Gravitational potential energy of weight minus buoyancy, J, with Z = 0 as the datum.
pub fn potential_energy(cable: &Cable, env: &Environment, positions: &[Vec3]) -> f64 {
    positions.iter().enumerate().map(|(i, x)| -node_force(cable, env, i) * x.z).sum()
}
