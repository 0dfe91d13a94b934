//! The vehicle models a scenario can name (`vehicle.model`, docs/scenario.md) and what each provides:
//! a surface for contact and clearance, and a triangulation for STL export.

use crate::geometry::mesh::TriMesh;
use crate::geometry::suboff::hull;
use crate::geometry::suboff::surface::SuboffSurface;
use crate::geometry::suboff::triangulate::{suboff_mesh, Resolution};
use towline_core::surface::Surface;
use towline_core::Vec3;

/// `vehicle.model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VehicleModel {
    /// `"none"`: a bare tow point, no surface.
    None,
    /// `"suboff-aff1"`: the SUBOFF bare hull.
    SuboffAff1,
    /// `"suboff-aff8"`: hull, sail and the four baseline stern appendages.
    SuboffAff8,
}

impl VehicleModel {
    /// The scenario names.
    pub const NAMES: [&'static str; 3] = ["none", "suboff-aff1", "suboff-aff8"];

    /// Parses a scenario name.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "none" => Some(Self::None),
            "suboff-aff1" => Some(Self::SuboffAff1),
            "suboff-aff8" => Some(Self::SuboffAff8),
            _ => None,
        }
    }

    /// The scenario name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::None => "none",
            Self::SuboffAff1 => "suboff-aff1",
            Self::SuboffAff8 => "suboff-aff8",
        }
    }

    /// Whether the model has a surface (every model but `"none"`).
    pub fn has_surface(&self) -> bool {
        !matches!(self, Self::None)
    }

    /// The surface for contact and clearance queries (body frame), if the model has one; one
    /// per process, shared ([`SuboffSurface::shared`]).
    pub fn surface(&self) -> Option<std::sync::Arc<dyn Surface>> {
        match self {
            Self::None => None,
            Self::SuboffAff1 => Some(SuboffSurface::shared(false)),
            Self::SuboffAff8 => Some(SuboffSurface::shared(true)),
        }
    }

    /// A watertight triangulation (body frame), if the model has a surface.
    pub fn mesh(&self, resolution: &Resolution) -> Option<TriMesh> {
        match self {
            Self::None => None,
            Self::SuboffAff1 => Some(suboff_mesh(false, resolution)),
            Self::SuboffAff8 => Some(suboff_mesh(true, resolution)),
        }
    }
}

/// A closed polyline in a view plane, m.
pub type Outline = Vec<[f64; 2]>;

/// The vehicle's outlines for plots.
#[derive(Debug, Clone, PartialEq)]
pub struct Outlines {
    /// Side view (x, z).
    pub side: Outline,
    /// Plan view (x, y).
    pub plan: Outline,
}

impl VehicleModel {
    /// Closed outlines for plots, body frame, m: the side view (x, z) and the plan view (x, y)
    /// of the hull, with the sail and the stern appendages for AFF-8.
    pub fn outlines(&self) -> Option<Outlines> {
        use crate::geometry::suboff::{fin, sail};
        if *self == Self::None {
            return None;
        }
        let appended = *self == Self::SuboffAff8;
        let fin_reach = |s: f64| {
            let (lo, hi) = (fin::root_leading_edge(), fin::TRAILING_EDGE);
            if appended && (lo..=hi).contains(&s) {
                let le = (0.88859 - (fin::TRAILING_EDGE - s) / 0.3048) / 0.466308 * 0.3048;
                le.min(fin::TIP_RADIUS)
            } else {
                0.0
            }
        };
        let sail_reach = |s: f64| {
            if appended && (sail::LEADING_EDGE..=sail::TRAILING_EDGE).contains(&s) {
                sail::UNIFORM_TOP + 0.5 * sail::half_thickness(s)
            } else {
                0.0
            }
        };
        let outline = |up: &dyn Fn(f64) -> f64, down: &dyn Fn(f64) -> f64| {
            let n = 400;
            let st = |k: usize| hull::LENGTH * k as f64 / n as f64;
            let mut pts: Vec<[f64; 2]> = (0..=n).map(|k| [-st(k), up(st(k))]).collect();
            pts.extend((0..=n).rev().map(|k| [-st(k), -down(st(k))]));
            pts
        };
        let body = |s: f64| hull::radius(s).max(fin_reach(s));
        let side = outline(&|s| body(s).max(sail_reach(s)), &body);
        let plan = outline(&body, &body);
        Some(Outlines { side, plan })
    }
}

/// The hull surface point at `station` (x/L from the nose, 0 … 1) and `angle_deg` from top dead
/// centre, positive toward port, in the body frame, m.
pub fn hull_point(station: f64, angle_deg: f64) -> Vec3 {
    let s = station * hull::LENGTH;
    let r = hull::radius(s);
    let a = angle_deg.to_radians();
    Vec3::new(-s, r * a.sin(), r * a.cos())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hull_points_lie_on_the_hull() {
        let s = SuboffSurface::aff1();
        for (st, a) in [(0.3, 0.0), (0.9, 45.0), (0.1, -120.0)] {
            let p = hull_point(st, a);
            assert!(s.query(&p).distance.abs() < 1e-9);
        }
        let top = hull_point(0.5, 0.0);
        assert!((top.z - hull::R_MAX).abs() < 1e-12 && top.y.abs() < 1e-12);
        assert!(hull_point(0.5, 90.0).y > 0.25);
    }
}
