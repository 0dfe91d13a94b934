//! The discretised cable: N segments of unstretched length l0 = L/N between N+1 lumped nodes
//! (docs/theory.md). Node 0 is the tow point, node N the free end.

use super::{CableProperties, EndBody, InternalDamping};
use crate::error::TowlineError;
use crate::Vec3;

/// What holds the far end (node N).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum EndCondition {
    /// Free, carrying the end body (the towed-cable case).
    #[default]
    Free,
    /// Held at a fixed point in frame E, m (a cable between two anchors; the elastic catenary).
    Anchored(Vec3),
}

/// A cable discretised into lumped masses, ready for the force model.
#[derive(Debug, Clone, PartialEq)]
pub struct Cable {
    /// Continuous properties.
    pub properties: CableProperties,
    /// The body at node N (ignored when the end is anchored).
    pub end_body: EndBody,
    /// What holds node N.
    pub end: EndCondition,
    /// Number of segments N.
    pub segments: usize,
    /// Unstretched segment length l0 = L/N, m.
    pub segment_length: f64,
    /// Internal damping coefficient BA, N·s (force per unit strain rate).
    pub damping_coefficient: f64,
    /// Unstretched cable length each node represents, m: l0 inside, l0/2 at both ends. Weight,
    /// buoyancy, drag and added mass of the cable scale with it.
    pub node_length: Vec<f64>,
    /// Structural mass of each node, kg (cable share plus the end body at node N).
    pub node_mass: Vec<f64>,
}

/// Default number of segments (`cable.segments`).
pub const DEFAULT_SEGMENTS: usize = 60;

impl Cable {
    /// Discretises `properties` into `segments` segments with `end_body` at node N.
    pub fn new(properties: CableProperties, end_body: EndBody, segments: usize, end: EndCondition) -> Result<Self, TowlineError> {
        properties.validate()?;
        end_body.validate()?;
        if segments == 0 {
            return Err(TowlineError::InvalidParameter { name: "cable.segments", value: 0.0, rule: "must be an integer >= 1" });
        }
        let l0 = properties.length / segments as f64;
        let damping_coefficient = match properties.internal_damping {
            InternalDamping::Ratio(z) => z * l0 * (properties.axial_stiffness * properties.mass_per_length).sqrt(),
            InternalDamping::Coefficient(c) => c,
        };
        let n = segments;
        let node_length: Vec<f64> = (0..=n).map(|i| if i == 0 || i == n { 0.5 * l0 } else { l0 }).collect();
        let mut node_mass: Vec<f64> = node_length.iter().map(|li| properties.mass_per_length * li).collect();
        if matches!(end, EndCondition::Free) {
            node_mass[n] += end_body.mass;
        }
        Ok(Self { properties, end_body, end, segments, segment_length: l0, damping_coefficient, node_length, node_mass })
    }

    /// Number of nodes N + 1.
    pub fn nodes(&self) -> usize {
        self.segments + 1
    }

    /// Index of the last node whose motion is integrated (N when free, N − 1 when anchored).
    pub fn last_free_node(&self) -> usize {
        match self.end {
            EndCondition::Free => self.segments,
            EndCondition::Anchored(_) => self.segments - 1,
        }
    }

    /// Whether node N carries the end body.
    pub fn has_end_body(&self) -> bool {
        matches!(self.end, EndCondition::Free)
    }

    /// Axial stiffness of one segment k = EA/l0, N/m.
    pub fn segment_stiffness(&self) -> f64 {
        self.properties.axial_stiffness / self.segment_length
    }

    /// Net upward force per unit length in water, N/m: (ρA − m') g (positive: buoyant).
    pub fn net_buoyancy_per_length(&self, density: f64, gravity: f64) -> f64 {
        (density * self.properties.area() - self.properties.mass_per_length) * gravity
    }
}
