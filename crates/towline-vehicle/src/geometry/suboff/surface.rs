//! Surface queries on SUBOFF: the exact axisymmetric hull united with closed meshes of the sail
//! and the four fins. Each appendage mesh continues 3 cm into the hull below its root, so the
//! union has no seam; outside the body the distance to the union is the least of the distances,
//! exactly for the hull and within the meshes' chordal error (well under 1 mm at the default
//! resolution) for the appendages.

use super::fin::Fin;
use super::sail::Sail;
use crate::geometry::appendage::{section_point, Appendage};
use crate::geometry::hull_surface::HullSurface;
use crate::geometry::mesh::TriMesh;
use crate::geometry::mesh_surface::MeshSurface;
use towline_core::surface::{Surface, SurfacePoint};
use towline_core::Vec3;

/// Depth to which an appendage's query mesh continues inside the hull, m.
pub const BURIED_ROOT: f64 = 0.03;

/// SUBOFF AFF-1 (hull only) or AFF-8 (hull, sail, four fins) as a queryable surface.
#[derive(Debug, Clone)]
pub struct SuboffSurface {
    hull: HullSurface,
    appendages: Vec<MeshSurface>,
}

impl SuboffSurface {
    /// The bare hull.
    pub fn aff1() -> Self {
        Self { hull: HullSurface, appendages: Vec::new() }
    }

    /// Hull, sail and the four baseline fins; `stations`, `side_levels` and `top_points` set the
    /// appendage meshes (defaults: [`Self::aff8`]).
    pub fn aff8_with(stations: usize, side_levels: usize, top_points: usize) -> Self {
        let mut appendages = vec![MeshSurface::new(&appendage_solid(&Sail, stations, side_levels, top_points))];
        for f in Fin::baseline() {
            appendages.push(MeshSurface::new(&appendage_solid(&f, stations, side_levels, top_points)));
        }
        Self { hull: HullSurface, appendages }
    }

    /// The bare hull (`appended` false) or AFF-8 at the default resolution, built once per
    /// process and shared: building the appendage meshes and their search trees takes a
    /// fifth of a second, which every scenario read and every case of a study would pay.
    pub fn shared(appended: bool) -> std::sync::Arc<SuboffSurface> {
        use std::sync::{Arc, OnceLock};
        static AFF1: OnceLock<Arc<SuboffSurface>> = OnceLock::new();
        static AFF8: OnceLock<Arc<SuboffSurface>> = OnceLock::new();
        if appended {
            AFF8.get_or_init(|| Arc::new(Self::aff8())).clone()
        } else {
            AFF1.get_or_init(|| Arc::new(Self::aff1())).clone()
        }
    }

    /// The nearest appendage surface point within `range` of `p` (inside points, at negative
    /// distance, included), with the appendage's index: 0 the sail, 1–4 the fins in the order
    /// of [`Fin::baseline`]. `None` for the bare hull or when no appendage is that near.
    pub fn appendage_within(&self, p: &Vec3, range: f64) -> Option<(usize, SurfacePoint)> {
        let mut best: Option<(usize, SurfacePoint)> = None;
        for (k, a) in self.appendages.iter().enumerate() {
            if let Some(q) = a.query_within(p, range) {
                if best.is_none_or(|(_, b)| q.distance < b.distance) {
                    best = Some((k, q));
                }
            }
        }
        best
    }

    /// Hull, sail and fins at the default query resolution (160 stations, 40 levels a side,
    /// 24 points across each top).
    pub fn aff8() -> Self {
        Self::aff8_with(160, 40, 24)
    }
}

impl Surface for SuboffSurface {
    fn query(&self, p: &Vec3) -> SurfacePoint {
        let mut best = self.hull.query(p);
        for a in &self.appendages {
            let q = a.query(p);
            if q.distance < best.distance {
                best = q;
            }
        }
        best
    }

    fn query_within(&self, p: &Vec3, range: f64) -> Option<SurfacePoint> {
        let mut best = self.hull.query_within(p, range);
        for a in &self.appendages {
            if let Some(q) = a.query_within(p, range) {
                if best.is_none_or(|b| q.distance < b.distance) {
                    best = Some(q);
                }
            }
        }
        best
    }
}

/// A closed mesh of one appendage whose root continues [`BURIED_ROOT`] into the hull: its
/// cross-section loops at cosine-spaced stations, closed across the bottom, collapsing to lines
/// at the leading and trailing edges.
pub fn appendage_solid(a: &dyn Appendage, stations: usize, side_levels: usize, top_points: usize) -> TriMesh {
    let phi = a.angle();
    let st = a.stations(stations);
    let mut mesh = TriMesh::default();
    let mut buf = Vec::new();
    let mut previous: Option<Vec<u32>> = None;
    for (k, &s) in st.iter().enumerate() {
        a.section(s, side_levels, top_points, BURIED_ROOT, &mut buf);
        let edge = k == 0 || k == st.len() - 1;
        let mut ids = Vec::with_capacity(buf.len());
        let mut seen: Vec<([f64; 2], u32)> = Vec::new();
        for &[rho, zeta] in &buf {
            let zeta = if edge { 0.0 } else { zeta };
            let id = match seen.iter().find(|(p, _)| (p[0] - rho).abs() < 1e-7 && (p[1] - zeta).abs() < 1e-7) {
                Some(&(_, id)) => id,
                None => {
                    let [y, z] = section_point(phi, rho, zeta);
                    let id = mesh.push_vertex(Vec3::new(-s, y, z));
                    seen.push(([rho, zeta], id));
                    id
                }
            };
            ids.push(id);
        }
        if let Some(prev) = &previous {
            let n = ids.len();
            for m in 0..n {
                let m1 = (m + 1) % n;
                let (a0, b0, c0, d0) = (prev[m], prev[m1], ids[m1], ids[m]);
                mesh.push_triangle(a0, d0, c0);
                mesh.push_triangle(a0, c0, b0);
            }
        }
        previous = Some(ids);
    }
    if mesh.volume() < 0.0 {
        for t in mesh.triangles.iter_mut() {
            t.swap(1, 2);
        }
    }
    mesh
}
