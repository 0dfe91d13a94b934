//! Mechanical energy of the cable (docs/theory.md): kinetic (with added mass), elastic, bending and
//! gravitational potential (weight minus buoyancy).

use crate::cable::CableState;
use crate::forces::{axial, bending, weight};
use crate::system::{CableSystem, Workspace};

/// Energies of a cable state, J.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Energies {
    /// Σ ½ vᵀ M v over all nodes, with added mass, in frame E.
    pub kinetic: f64,
    /// Axial strain energy of the taut segments.
    pub elastic: f64,
    /// Bending energy.
    pub bending: f64,
    /// Potential energy of weight minus buoyancy, datum Z = 0.
    pub potential: f64,
}

impl Energies {
    /// Kinetic + elastic + bending + potential.
    pub fn total(&self) -> f64 {
        self.kinetic + self.elastic + self.bending + self.potential
    }
}

/// Energies of `state`; uses `ws` as scratch (evaluates forces at the state).
pub fn energies(system: &CableSystem, state: &CableState, ws: &mut Workspace) -> Energies {
    system.evaluate(state.time, &state.positions, &state.velocities, ws, false);
    let kinetic = state.velocities.iter().zip(&ws.masses).map(|(v, m)| 0.5 * v.dot(&m.apply(v))).sum();
    let cable = system.cable;
    Energies {
        kinetic,
        elastic: axial::elastic_energy(cable, &ws.segments),
        bending: bending::energy(cable.properties.bending_stiffness, cable.segment_length, &ws.segments),
        potential: weight::potential_energy(cable, &system.env, &state.positions),
    }
}
