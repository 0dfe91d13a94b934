//! Straight vortex filaments: the velocity they induce by the Biot–Savart law (Katz & Plotkin,
//! *Low-Speed Aerodynamics*, 2nd ed., §2.11, eq. 2.72), with a viscous core so that points near a
//! filament see a finite velocity.
//!
//! The core uses the Scully factor h²/(h² + r_c²) on the distance h to the filament's line: the
//! velocity falls linearly to zero inside r_c and is exact potential flow (to 1%) beyond 10 r_c.

use std::f64::consts::PI;
use towline_core::Vec3;

/// A straight vortex filament from `a` to `b` of circulation `gamma` (m²/s, right-handed about
/// the direction a → b).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Start, m.
    pub a: Vec3,
    /// End, m.
    pub b: Vec3,
    /// Circulation, m²/s.
    pub gamma: f64,
    /// Core radius, m.
    pub core: f64,
}

impl Segment {
    /// Velocity induced at `p`, m/s.
    #[inline]
    pub fn velocity(&self, p: &Vec3) -> Vec3 {
        segment_velocity(&self.a, &self.b, self.gamma, self.core, p)
    }
}

/// A semi-infinite vortex filament starting at `a` and running to infinity along the unit vector
/// `direction`, of circulation `gamma` (m²/s, right-handed about `direction`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SemiInfinite {
    /// Start, m.
    pub a: Vec3,
    /// Unit direction.
    pub direction: Vec3,
    /// Circulation, m²/s.
    pub gamma: f64,
    /// Core radius, m.
    pub core: f64,
}

impl SemiInfinite {
    /// Velocity induced at `p`, m/s.
    #[inline]
    pub fn velocity(&self, p: &Vec3) -> Vec3 {
        semi_infinite_velocity(&self.a, &self.direction, self.gamma, self.core, p)
    }
}

/// Velocity at `p` induced by a unit-free segment a → b of circulation `gamma` with core `core`.
#[inline]
pub fn segment_velocity(a: &Vec3, b: &Vec3, gamma: f64, core: f64, p: &Vec3) -> Vec3 {
    let r1 = p - a;
    let r2 = p - b;
    let r0 = b - a;
    let cross = r1.cross(&r2);
    let (n1, n2) = (r1.norm(), r2.norm());
    let denom = cross.norm_squared() + core * core * r0.norm_squared();
    if n1 < 1e-12 || n2 < 1e-12 || denom < 1e-300 {
        return Vec3::zeros();
    }
    cross * (gamma / (4.0 * PI) * r0.dot(&(r1 / n1 - r2 / n2)) / denom)
}

/// Velocity at `p` induced by a semi-infinite filament from `a` along unit `d`.
#[inline]
pub fn semi_infinite_velocity(a: &Vec3, d: &Vec3, gamma: f64, core: f64, p: &Vec3) -> Vec3 {
    let r1 = p - a;
    let n1 = r1.norm();
    let c = d.cross(&r1);
    let denom = c.norm_squared() + core * core;
    if n1 < 1e-12 || denom < 1e-300 {
        return Vec3::zeros();
    }
    c * (gamma / (4.0 * PI) * (1.0 + d.dot(&r1) / n1) / denom)
}

/// Many straight filaments (finite segments and semi-infinite tails) of one core radius, laid
/// out for a fast sum: coordinates in separate arrays, padded to whole groups of [`LANES`] and
/// summed lane by lane without branches, which the compiler turns into vector instructions.
/// The same Biot–Savart law with the same core as [`segment_velocity`] and
/// [`semi_infinite_velocity`] (a point on a filament's line gets nothing from it), to rounding.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FilamentSet {
    /// Segments, [`LANES`] to a block: start a, b − a, c²|b − a|², Γ/4π (Γ = 0 in the padding).
    seg: Vec<[[f64; LANES]; 8]>,
    /// Tails, [`LANES`] to a block: start a, unit direction d, Γ/4π.
    tail: Vec<[[f64; LANES]; 7]>,
    core2: f64,
    count: usize,
}

/// Filaments summed side by side in [`FilamentSet::velocity`].
pub const LANES: usize = 4;

/// Blocks of `LANES` filaments' `K` numbers each from `rows`, the last padded with `pad`.
fn blocks<const K: usize>(rows: &[[f64; K]], pad: [f64; K]) -> Vec<[[f64; LANES]; K]> {
    rows.chunks(LANES)
        .map(|chunk| {
            let mut b = [[0.0; LANES]; K];
            for l in 0..LANES {
                let row = chunk.get(l).unwrap_or(&pad);
                for k in 0..K {
                    b[k][l] = row[k];
                }
            }
            b
        })
        .collect()
}

impl FilamentSet {
    /// The filaments of core radius `core` (m): each (a, Some(b), _, Γ) a segment a → b, each
    /// (a, None, d, Γ) a semi-infinite filament from a along unit d.
    pub fn new(filaments: impl IntoIterator<Item = (Vec3, Option<Vec3>, Vec3, f64)>, core: f64) -> Self {
        let core2 = core * core;
        let (mut seg, mut tail) = (Vec::new(), Vec::new());
        for (a, b, d, gamma) in filaments {
            let g = gamma / (4.0 * PI);
            match b {
                Some(b) => {
                    let r0 = b - a;
                    seg.push([a.x, a.y, a.z, r0.x, r0.y, r0.z, core2 * r0.norm_squared(), g]);
                }
                None => tail.push([a.x, a.y, a.z, d.x, d.y, d.z, g]),
            }
        }
        let count = seg.len() + tail.len();
        // Padding: zero circulation, far away, unit length, so every term stays finite.
        Self {
            seg: blocks(&seg, [1e3, 1e3, 1e3, 1.0, 0.0, 0.0, core2, 0.0]),
            tail: blocks(&tail, [1e3, 1e3, 1e3, 1.0, 0.0, 0.0, 0.0]),
            core2,
            count,
        }
    }

    /// How many filaments.
    pub fn len(&self) -> usize {
        self.count
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Velocity induced at `p`, m/s.
    pub fn velocity(&self, p: &Vec3) -> Vec3 {
        const TINY: f64 = 1e-300;
        let mut acc = [[0.0f64; LANES]; 3];
        for [ax, ay, az, dx, dy, dz, ct, g] in &self.seg {
            for l in 0..LANES {
                let (r1x, r1y, r1z) = (p.x - ax[l], p.y - ay[l], p.z - az[l]);
                let (r2x, r2y, r2z) = (r1x - dx[l], r1y - dy[l], r1z - dz[l]);
                let (cx, cy, cz) = (r1y * r2z - r1z * r2y, r1z * r2x - r1x * r2z, r1x * r2y - r1y * r2x);
                // r0·(r1/|r1| − r2/|r2|) / D = (r0·r1 |r2| − r0·r2 |r1|) / (|r1| |r2| D): one
                // division instead of three.
                let n1 = (r1x * r1x + r1y * r1y + r1z * r1z).sqrt().max(1e-12);
                let n2 = (r2x * r2x + r2y * r2y + r2z * r2z).sqrt().max(1e-12);
                let (d1, d2) = (dx[l] * r1x + dy[l] * r1y + dz[l] * r1z, dx[l] * r2x + dy[l] * r2y + dz[l] * r2z);
                let den = (cx * cx + cy * cy + cz * cz + ct[l]).max(TINY);
                let f = g[l] * (d1 * n2 - d2 * n1) / (n1 * n2 * den);
                acc[0][l] += cx * f;
                acc[1][l] += cy * f;
                acc[2][l] += cz * f;
            }
        }
        for [tx, ty, tz, ux, uy, uz, tg] in &self.tail {
            for l in 0..LANES {
                let (rx, ry, rz) = (p.x - tx[l], p.y - ty[l], p.z - tz[l]);
                let n = (rx * rx + ry * ry + rz * rz).sqrt().max(1e-12);
                let (cx, cy, cz) = (uy[l] * rz - uz[l] * ry, uz[l] * rx - ux[l] * rz, ux[l] * ry - uy[l] * rx);
                let den = (cx * cx + cy * cy + cz * cz + self.core2).max(TINY);
                let f = tg[l] * (n + ux[l] * rx + uy[l] * ry + uz[l] * rz) / (n * den);
                acc[0][l] += cx * f;
                acc[1][l] += cy * f;
                acc[2][l] += cz * f;
            }
        }
        Vec3::new(acc[0].iter().sum(), acc[1].iter().sum(), acc[2].iter().sum())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_segment_induces_the_two_dimensional_vortex_velocity() {
        // Γ/(2π h) about the line, right-handed: a filament along +z at the origin drives +y at +x.
        let s = Segment { a: Vec3::new(0.0, 0.0, -1e4), b: Vec3::new(0.0, 0.0, 1e4), gamma: 2.0, core: 0.0 };
        let u = s.velocity(&Vec3::new(0.5, 0.0, 3.0));
        assert!((u - Vec3::new(0.0, 2.0 / (2.0 * PI * 0.5), 0.0)).norm() < 1e-8, "{u}");
    }

    #[test]
    fn a_semi_infinite_filament_gives_half_the_line_at_its_start_and_joins_segments() {
        let d = Vec3::z();
        let s = SemiInfinite { a: Vec3::zeros(), direction: d, gamma: 1.0, core: 0.0 };
        let p = Vec3::new(0.3, 0.0, 0.0);
        let u = s.velocity(&p);
        assert!((u.y - 1.0 / (4.0 * PI * 0.3)).abs() < 1e-12);
        // A finite piece plus the semi-infinite rest equals the semi-infinite filament from the start.
        let q = Vec3::new(0.2, -0.4, 0.7);
        let whole = semi_infinite_velocity(&Vec3::new(0.0, 0.0, -1.0), &d, 1.3, 0.0, &q);
        let parts = segment_velocity(&Vec3::new(0.0, 0.0, -1.0), &Vec3::new(0.0, 0.0, 0.5), 1.3, 0.0, &q)
            + semi_infinite_velocity(&Vec3::new(0.0, 0.0, 0.5), &d, 1.3, 0.0, &q);
        assert!((whole - parts).norm() < 1e-12);
    }

    #[test]
    fn a_filament_set_sums_to_its_filaments_one_by_one() {
        // Two polylines, one with a tail, one closed off, and a lone tail; with a core.
        let v = |x: f64, y: f64, z: f64| Vec3::new(x, y, z);
        let d = v(-1.0, 0.1, 0.05).normalize();
        let pieces = [
            (v(0.0, 0.0, 0.0), Some(v(-0.3, 0.1, 0.0)), Vec3::zeros(), 1.2),
            (v(-0.3, 0.1, 0.0), Some(v(-0.6, 0.15, 0.02)), Vec3::zeros(), 1.2),
            (v(-0.6, 0.15, 0.02), None, d, 1.2),
            (v(0.0, 0.5, 0.0), Some(v(0.0, 0.2, 0.0)), Vec3::zeros(), -0.7),
            (v(0.0, 0.2, 0.0), Some(v(-0.2, 0.2, 0.1)), Vec3::zeros(), 0.4),
            (v(0.3, -0.2, 0.1), None, d, 0.9),
        ];
        let set = FilamentSet::new(pieces.iter().copied(), 0.03);
        assert_eq!(set.len(), 6);
        for p in [v(-0.2, 0.05, 0.1), v(-1.5, 0.3, -0.2), v(0.0, 0.2, 0.0), v(-0.45, 0.125, 0.01)] {
            let one_by_one = pieces.iter().fold(Vec3::zeros(), |acc, &(a, b, dir, g)| {
                acc + match b {
                    Some(b) => segment_velocity(&a, &b, g, 0.03, &p),
                    None => semi_infinite_velocity(&a, &dir, g, 0.03, &p),
                }
            });
            let u = set.velocity(&p);
            assert!((u - one_by_one).norm() <= 1e-12 * (1.0 + one_by_one.norm()), "{p:?}: {u} vs {one_by_one}");
        }
    }

    #[test]
    fn the_core_removes_the_singularity_and_fades_away_from_the_filament() {
        let a = Vec3::new(0.0, 0.0, -50.0);
        let b = Vec3::new(0.0, 0.0, 50.0);
        assert!(segment_velocity(&a, &b, 1.0, 0.1, &Vec3::zeros()).norm() < 1e-12);
        let far = Vec3::new(1.0, 0.0, 0.0);
        let ratio = segment_velocity(&a, &b, 1.0, 0.1, &far).norm() / segment_velocity(&a, &b, 1.0, 0.0, &far).norm();
        assert!((ratio - 1.0 / 1.01).abs() < 1e-6, "{ratio}");
    }
}
