//! The DARPA SUBOFF bare hull (AFF-1) as a body of revolution for this module: its meridian from
//! the exact Groves et al. (1989) radius r(x), the trip wire, and a one-call resistance estimate.

use towline_vehicle::geometry::suboff::hull;

use super::axisymmetric::{AxisymmetricFlow, Meridian};
use super::edge::EdgeVelocity;
use super::error::BoundaryLayerError;
use super::integral::{BoundaryLayer, BoundaryLayerConfig, BoundaryLayerSolution, Transition};
use super::resistance::{resistance, ClosureRule, Resistance, Water};

/// The trip wire (0.025 in diameter) at x = 8.5 in = 0.2159 m aft of the nose (Huang, Liu &
/// Groves 1989; Liu & Huang 1998).
pub const TRIP_WIRE_X: f64 = 0.2159;

/// Where the AFF-1 resistance applies the Squire–Young relation: the aft perpendicular
/// (x = 4.2608 m, x/L = 0.978), where the afterbody proper ends (Groves et al. 1989: the
/// afterbody equation holds "up to and including the aft perpendicular") and the stern cap
/// begins, a blunt fairing of radius ≤ 0.030 m and 0.095 m length (0.2 % of the wetted area).
///
/// Why not at the tail tip: on the cap the potential flow re-accelerates round the bulb and then
/// stagnates at the tip, while the layer arriving there is already several times thicker than
/// the local radius; the thin-layer march is meaningless there and stops (H = 2.4) at x/L ≈ 0.999,
/// and Squire–Young applied at that station swings by several per cent with its exact position.
/// Over the end of the afterbody's pressure recovery (x/L 0.93–0.98) Θ (U_e/U∞)^((H+5)/2) is
/// nearly stationary (within ±1 %); the aft perpendicular is the geometric end of that region.
/// The resistance test prints the value at separation as well.
pub const AFF1_CLOSURE: ClosureRule = ClosureRule::AtAxial(hull::AFT_PERPENDICULAR);

/// The SUBOFF bare hull's form factor k = R_pressure/R_friction, taken from the project's own
/// RANS (OpenFOAM v1912, k-ω SST with wall functions, the half domain of a 1 M-cell mesh, fresh
/// water at 15 °C; `scripts/openfoam_convergence.sh`, docs/validation.md "Resistance"): the mean
/// of its pressure-to-friction ratios at 3.05 and 5.14 m/s, 12.3/75.6 N and 33.7/198.4 N. The
/// thin-layer Squire–Young relation at the aft perpendicular gives k ≈ 0.07: without
/// viscous–inviscid interaction the potential flow's pressure recovery over the stern is too
/// strong, and the form drag of the thick stern layer is underestimated by more than half. No
/// tow-tank value enters k; the tank is the check (`tests/boundary_layer_resistance.rs`).
pub const AFF1_FORM_FACTOR: f64 = 0.166;

/// Default panel count for the AFF-1 meridian: U_e/U∞ differs from the 480-panel solution by
/// less than 2e-4 along the hull and 1e-3 at the cap junction, and the resistance by 1e-4
/// (`tests/boundary_layer_potential.rs`).
pub const DEFAULT_PANELS: usize = 240;

/// The AFF-1 meridian with `panels` ring-source panels, x aft of the nose in m.
pub fn aff1_meridian(panels: usize) -> Result<Meridian, BoundaryLayerError> {
    Meridian::from_radius_fn(&hull::radius, hull::LENGTH, panels)
}

/// The speed-independent part of the AFF-1 model: potential flow and edge velocity.
#[derive(Debug, Clone)]
pub struct Aff1 {
    /// The ring-source potential flow.
    pub flow: AxisymmetricFlow,
    /// Its edge-velocity table.
    pub edge: EdgeVelocity,
}

impl Aff1 {
    /// Solves the potential flow with `panels` panels.
    pub fn new(panels: usize) -> Result<Self, BoundaryLayerError> {
        let flow = AxisymmetricFlow::solve(&aff1_meridian(panels)?)?;
        let edge = flow.edge_velocity()?;
        Ok(Self { flow, edge })
    }

    /// The boundary-layer settings at speed `speed` (m/s) in `water`, tripped at the wire.
    pub fn config(&self, speed: f64, water: Water) -> BoundaryLayerConfig {
        BoundaryLayerConfig::new(speed, water.kinematic_viscosity, water.density, Transition::Axial(TRIP_WIRE_X))
    }

    /// The boundary layer at speed `speed` (m/s) in `water`.
    pub fn boundary_layer(&self, speed: f64, water: Water) -> Result<BoundaryLayerSolution, BoundaryLayerError> {
        BoundaryLayer::solve(&self.edge, &self.config(speed, water))
    }

    /// Resistance at speed `speed` (m/s) in `water`, with its boundary layer: the friction of the
    /// layer up to the aft perpendicular ([`AFF1_CLOSURE`]) and the form drag k × friction with
    /// the RANS form factor [`AFF1_FORM_FACTOR`] (the Squire–Young total is kept in
    /// [`Resistance::squire_young`]).
    pub fn resistance(&self, speed: f64, water: Water) -> Result<(Resistance, BoundaryLayerSolution), BoundaryLayerError> {
        let bl = self.boundary_layer(speed, water)?;
        Ok((resistance(&self.edge, &bl, AFF1_CLOSURE)?.with_form_factor(AFF1_FORM_FACTOR), bl))
    }
}
