//! Triangle meshes: storage, closedness checks, volume and area, and STL output.

use std::collections::HashMap;
use towline_core::Vec3;

/// A triangle mesh in the body frame, m. Triangles list vertex indices counter-clockwise seen
/// from outside (outward normals).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub vertices: Vec<Vec3>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
}

/// What is wrong with a mesh that should bound a solid.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MeshDefect {
    /// A triangle repeats a vertex.
    Degenerate {
        /// Triangle index.
        triangle: usize,
    },
    /// An edge is used by a number of triangles other than two.
    OpenOrNonManifoldEdge {
        /// The edge's vertices.
        edge: (u32, u32),
        /// How many triangles use it.
        uses: usize,
    },
    /// Two triangles traverse an edge in the same direction (inconsistent orientation).
    Misoriented {
        /// The edge's vertices.
        edge: (u32, u32),
    },
}

impl TriMesh {
    /// Adds a vertex and returns its index.
    pub fn push_vertex(&mut self, p: Vec3) -> u32 {
        self.vertices.push(p);
        (self.vertices.len() - 1) as u32
    }

    /// Adds a triangle unless it repeats a vertex (degenerate triangles of collapsed edges are
    /// dropped, which keeps the mesh manifold).
    pub fn push_triangle(&mut self, a: u32, b: u32, c: u32) {
        if a != b && b != c && a != c {
            self.triangles.push([a, b, c]);
        }
    }

    /// Appends another mesh.
    pub fn append(&mut self, other: &TriMesh) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.triangles.extend(other.triangles.iter().map(|t| [t[0] + base, t[1] + base, t[2] + base]));
    }

    /// Checks that the mesh is closed and consistently oriented: every edge is shared by exactly
    /// two triangles that traverse it in opposite directions.
    pub fn check_closed(&self) -> Result<(), MeshDefect> {
        // Each directed edge as its undirected key (low, high) and a direction bit, sorted: in a
        // closed, consistently oriented mesh every key occurs exactly twice, once each way.
        // (Sorting 3 × 7.5 M edges takes about a second; a hash map of them took most of the
        // 20 s that `towline geometry --resolution 1024` used to need.)
        let mut edges: Vec<u64> = Vec::with_capacity(self.triangles.len() * 3);
        for (k, t) in self.triangles.iter().enumerate() {
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                return Err(MeshDefect::Degenerate { triangle: k });
            }
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                let (lo, hi, forward) = if a < b { (a, b, 0) } else { (b, a, 1) };
                edges.push((u64::from(lo) << 33) | (u64::from(hi) << 1) | forward);
            }
        }
        edges.sort_unstable();
        let edge = |key: u64| ((key >> 33) as u32, ((key >> 1) & 0xffff_ffff) as u32);
        let mut i = 0;
        while i < edges.len() {
            let undirected = edges[i] >> 1;
            let mut j = i;
            while j < edges.len() && edges[j] >> 1 == undirected {
                j += 1;
            }
            let (lo, hi) = edge(edges[i]);
            let uses = j - i;
            if uses == 2 && edges[i] & 1 == edges[i + 1] & 1 {
                let (a, b) = if edges[i] & 1 == 0 { (lo, hi) } else { (hi, lo) };
                return Err(MeshDefect::Misoriented { edge: (a, b) });
            }
            if uses != 2 {
                return Err(MeshDefect::OpenOrNonManifoldEdge { edge: (lo, hi), uses });
            }
            i = j;
        }
        Ok(())
    }

    /// Enclosed volume, m³ (divergence theorem; positive for outward orientation).
    pub fn volume(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let (a, b, c) = (self.vertices[t[0] as usize], self.vertices[t[1] as usize], self.vertices[t[2] as usize]);
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum()
    }

    /// Surface area, m².
    pub fn area(&self) -> f64 {
        self.triangles.iter().map(|t| self.normal_area(t).norm()).sum()
    }

    fn normal_area(&self, t: &[u32; 3]) -> Vec3 {
        let (a, b, c) = (self.vertices[t[0] as usize], self.vertices[t[1] as usize], self.vertices[t[2] as usize]);
        0.5 * (b - a).cross(&(c - a))
    }

    /// Binary STL (little endian, 32-bit floats), the format snappyHexMesh and ParaView read.
    pub fn to_binary_stl(&self, header: &str) -> Vec<u8> {
        let mut out = Vec::with_capacity(84 + 50 * self.triangles.len());
        let mut h = [0u8; 80];
        for (d, s) in h.iter_mut().zip(header.bytes()) {
            *d = s;
        }
        out.extend_from_slice(&h);
        out.extend_from_slice(&(self.triangles.len() as u32).to_le_bytes());
        for t in &self.triangles {
            let n = self.normal_area(t);
            let n = if n.norm() > 0.0 { n.normalize() } else { n };
            for v in std::iter::once(n).chain(t.iter().map(|&i| self.vertices[i as usize])) {
                for c in [v.x, v.y, v.z] {
                    out.extend_from_slice(&(c as f32).to_le_bytes());
                }
            }
            out.extend_from_slice(&[0, 0]);
        }
        out
    }

    /// Reads a binary STL, merging vertices that coincide exactly (as written by
    /// [`Self::to_binary_stl`]).
    pub fn from_binary_stl(bytes: &[u8]) -> Option<TriMesh> {
        let n = u32::from_le_bytes(bytes.get(80..84)?.try_into().ok()?) as usize;
        if bytes.len() < 84 + 50 * n {
            return None;
        }
        let mut mesh = TriMesh::default();
        let mut index: HashMap<[u32; 3], u32> = HashMap::new();
        for k in 0..n {
            let rec = &bytes[84 + 50 * k..84 + 50 * (k + 1)];
            let mut tri = [0u32; 3];
            for (v, slot) in tri.iter_mut().enumerate() {
                let at = 12 + 12 * v;
                let bits: [u32; 3] = [0, 1, 2].map(|c| u32::from_le_bytes(rec[at + 4 * c..at + 4 * c + 4].try_into().unwrap()));
                *slot = *index.entry(bits).or_insert_with(|| {
                    mesh.vertices.push(Vec3::new(
                        f32::from_bits(bits[0]) as f64,
                        f32::from_bits(bits[1]) as f64,
                        f32::from_bits(bits[2]) as f64,
                    ));
                    (mesh.vertices.len() - 1) as u32
                });
            }
            mesh.triangles.push(tri);
        }
        Some(mesh)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetrahedron() -> TriMesh {
        let mut m = TriMesh::default();
        for p in [Vec3::zeros(), Vec3::x(), Vec3::y(), Vec3::z()] {
            m.push_vertex(p);
        }
        m.triangles = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        m
    }

    #[test]
    fn tetrahedron_is_closed_with_the_right_volume() {
        let m = tetrahedron();
        assert_eq!(m.check_closed(), Ok(()));
        assert!((m.volume() - 1.0 / 6.0).abs() < 1e-15);
        let mut open = m.clone();
        open.triangles.pop();
        assert!(matches!(open.check_closed(), Err(MeshDefect::OpenOrNonManifoldEdge { .. })));
        let mut flipped = m.clone();
        flipped.triangles[0] = [0, 1, 2];
        assert!(matches!(flipped.check_closed(), Err(MeshDefect::Misoriented { .. })));
    }

    #[test]
    fn stl_round_trip_keeps_the_topology() {
        let m = tetrahedron();
        let back = TriMesh::from_binary_stl(&m.to_binary_stl("test")).unwrap();
        assert_eq!(back.triangles.len(), 4);
        assert_eq!(back.vertices.len(), 4);
        assert_eq!(back.check_closed(), Ok(()));
    }
}
