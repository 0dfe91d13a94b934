//! Viscous resistance of a body of revolution in axial flow from its boundary layer.
//!
//! - Friction drag: D_f = ∫ τ_w cos α 2π r ds over the attached layer (α the wall's angle to
//!   the axis, cos α = dx/ds), trapezoidal rule on the march stations.
//! - Total viscous drag: the Squire–Young relation for bodies of revolution (Young 1939;
//!   Granville 1953), D = ρ U∞² Θ (U_e/U∞)^((H + 5)/2), with the momentum area Θ = 2π r θ taken
//!   where the layer leaves the body. It carries the layer's momentum deficit into the far wake,
//!   where U_e → U∞ and H → 1, along the wake's approximate law d ln θ / d ln U_e = −(H + 2)
//!   with H relaxing linearly in ln U_e.
//! - Pressure (form) drag = total − friction.
//!
//! Closure at the stern ([`ClosureRule`]): Squire–Young is applied either at the last attached
//! station (separation, or the end of the meridian) or at a given axial station (or separation if
//! that comes first), and friction is integrated up to the same station, so that
//! pressure = total − friction refers to the same part of the body. On a closed body driven by its
//! potential flow the edge speed falls to the rear stagnation point, so the march always ends in
//! separation near the tail; on SUBOFF AFF-1 that is at x/L ≈ 0.999 on the stern cap, where the
//! layer is already far thicker than the local radius and the thin-layer values are not
//! meaningful. The AFF-1 model therefore closes at the aft perpendicular
//! ([`super::suboff::AFF1_CLOSURE`], with the reasons), where Θ (U_e/U∞)^((H+5)/2) has been
//! nearly stationary since x/L ≈ 0.93 (within ±1 %; printed by the resistance test).
//!
//! Limitations: no viscous–inviscid interaction (the potential-flow pressure recovery at the
//! stern is stronger than the real one), no trip-wire or appendage parasitic drag, thin-layer
//! equations on the thick stern layer.

use super::edge::EdgeVelocity;
use super::error::{positive, BoundaryLayerError};
use super::integral::{BoundaryLayerSolution, BoundaryLayerStation, Separation};

/// Water properties.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Water {
    /// Density ρ, kg/m³.
    pub density: f64,
    /// Kinematic viscosity ν, m²/s.
    pub kinematic_viscosity: f64,
}

impl Water {
    /// Fresh water at 15 °C (ITTC 2011, procedure 7.5-02-01-03): the ITTC reference condition
    /// of model basins, used for the DTMB tow-tank comparison whose water temperature is not
    /// recorded in the available transcription.
    pub const FRESH_15C: Water = Water { density: 999.10, kinematic_viscosity: 1.1386e-6 };
    /// Fresh water at 20 °C (ITTC 2011).
    pub const FRESH_20C: Water = Water { density: 998.20, kinematic_viscosity: 1.0034e-6 };
    /// The project's default sea water (docs/scenario.md: ρ = 1024 kg/m³, ν = 1.05e-6 m²/s).
    pub const SEA_WATER: Water = Water { density: 1024.0, kinematic_viscosity: 1.05e-6 };
}

/// Where the Squire–Young relation was applied.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Closure {
    /// Arc length, m.
    pub s: f64,
    /// Axial station, m aft of the nose.
    pub x: f64,
    /// Body radius, m.
    pub r: f64,
    /// Momentum thickness θ, m.
    pub theta: f64,
    /// Shape factor H.
    pub h: f64,
    /// U_e/U∞.
    pub ue_ratio: f64,
    /// Boundary-layer thickness δ there, m (where the stern wake starts).
    pub delta: f64,
}

/// A resistance estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resistance {
    /// Free-stream speed U∞, m/s.
    pub speed: f64,
    /// Friction drag, N.
    pub friction: f64,
    /// Pressure (form) drag = total − friction, N.
    pub pressure: f64,
    /// Total viscous drag, N: the Squire–Young relation's, or (1 + k) × friction where a form
    /// factor k replaces it ([`Resistance::with_form_factor`]).
    pub total: f64,
    /// The Squire–Young relation's total at the closure, N (kept when a form factor sets the
    /// total).
    pub squire_young: f64,
    /// Wetted area of the whole body, m².
    pub wetted_area: f64,
    /// Total drag coefficient D/(½ρU∞²S_wet).
    pub ct: f64,
    /// Friction coefficient D_f/(½ρU∞²S_wet).
    pub cf: f64,
    /// Where the Squire–Young relation was applied.
    pub closure: Closure,
    /// The layer's separation, if any.
    pub separation: Option<Separation>,
}

impl Resistance {
    /// The resistance with the pressure (form) drag set to `k` times the friction drag, the
    /// total to (1 + k) times it (the ITTC-1978 form-factor convention), the Squire–Young total
    /// kept in [`Resistance::squire_young`].
    pub fn with_form_factor(self, k: f64) -> Self {
        let pressure = k * self.friction;
        let total = self.friction + pressure;
        Self { pressure, total, ct: self.cf * (1.0 + k), ..self }
    }
}

/// The Squire–Young drag D = ρ U∞² 2π r θ (U_e/U∞)^((H + 5)/2), N, of the layer at `station`,
/// for free-stream speed `u_inf` (m/s) and density `rho` (kg/m³) (Young 1939; Granville 1953).
pub fn squire_young_drag(station: &BoundaryLayerStation, u_inf: f64, rho: f64) -> f64 {
    let ue_ratio = (station.ue / u_inf).max(0.0);
    rho * u_inf * u_inf * 2.0 * std::f64::consts::PI * station.r * station.theta * ue_ratio.powf(0.5 * (station.h + 5.0))
}

/// Where the Squire–Young relation is applied.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ClosureRule {
    /// At the last attached station: the separation station, or the end of the meridian.
    LastStation,
    /// At the meridian station this far aft of the nose, m, or at separation if that comes
    /// first. For SUBOFF the aft perpendicular ([`super::suboff`]).
    AtAxial(f64),
}

/// The resistance of the body described by `edge` from its solved boundary layer `bl`, with the
/// Squire–Young relation applied by `rule`; friction is integrated up to the same station.
pub fn resistance(edge: &EdgeVelocity, bl: &BoundaryLayerSolution, rule: ClosureRule) -> Result<Resistance, BoundaryLayerError> {
    let cfg = bl.config();
    let (u_inf, rho) = (positive("speed (m/s)", cfg.speed)?, positive("density (kg/m³)", cfg.density)?);
    let last = *bl.last().ok_or(BoundaryLayerError::Breakdown { s: 0.0, reason: "no boundary-layer stations".into() })?;
    let closure = match rule {
        ClosureRule::LastStation => last,
        ClosureRule::AtAxial(x) => {
            let sc = edge.arc_length_at_x(x).ok_or(BoundaryLayerError::InvalidParameter {
                name: "closure station x (m)",
                value: x,
                reason: "the meridian never reaches it",
            })?;
            if sc >= last.s {
                last
            } else {
                bl.state_at(sc)?
            }
        }
    };
    let mut friction = 0.0;
    let integrand = |st: &BoundaryLayerStation| st.tau_w * edge.cos_wall_angle(st.s) * st.r;
    for w in bl.stations().windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if b.s <= a.s || a.s >= closure.s {
            continue;
        }
        let (b, ds) = if b.s > closure.s { (&closure, closure.s - a.s) } else { (b, b.s - a.s) };
        friction += 0.5 * (integrand(a) + integrand(b)) * ds;
    }
    friction *= 2.0 * std::f64::consts::PI;
    let total = squire_young_drag(&closure, u_inf, rho);
    if !(total.is_finite() && friction.is_finite()) {
        return Err(BoundaryLayerError::Breakdown {
            s: closure.s,
            reason: format!("non-finite drag (total {total}, friction {friction})"),
        });
    }
    let wetted_area = edge.wetted_area();
    let q = 0.5 * rho * u_inf * u_inf * wetted_area;
    Ok(Resistance {
        speed: u_inf,
        friction,
        pressure: total - friction,
        total,
        squire_young: total,
        wetted_area,
        ct: total / q,
        cf: friction / q,
        closure: Closure {
            s: closure.s,
            x: closure.x,
            r: closure.r,
            theta: closure.theta,
            h: closure.h,
            ue_ratio: closure.ue / u_inf,
            delta: closure.delta,
        },
        separation: bl.separation().copied(),
    })
}
