//! A velocity field precomputed on a rectilinear grid (non-uniform spacing per axis, refined
//! near the body and in the wakes) and sampled by trilinear interpolation.
//!
//! Cell lookup is O(1): each axis keeps a table from uniform bins to the first grid line at or
//! below the bin, so a sample costs two table reads and a short forward scan per axis plus eight
//! corner reads: about 30 ns, which is the "precompute, then interpolate" that docs/flow.md calls for for the cable's
//! time loop.

use rayon::prelude::*;
use towline_core::Vec3;

/// Nodes per batch of a parallel grid fill: large enough that a batch's setup (the treecode's
/// stacks, the batch's own buffers) is negligible, small enough to balance two to sixteen threads.
pub const FILL_BATCH: usize = 4096;

/// One grid axis with O(1) cell lookup.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Grid coordinates, strictly increasing, m.
    pub lines: Vec<f64>,
    bins: Vec<u32>,
    origin: f64,
    inv_bin: f64,
}

impl Axis {
    /// An axis through the given strictly increasing coordinates (at least two).
    pub fn new(lines: Vec<f64>) -> Self {
        assert!(lines.len() >= 2 && lines.windows(2).all(|w| w[1] > w[0]), "grid lines must increase");
        let (lo, hi) = (lines[0], lines[lines.len() - 1]);
        let min_gap = lines.windows(2).map(|w| w[1] - w[0]).fold(f64::MAX, f64::min);
        let nbins = (((hi - lo) / min_gap).ceil() as usize).clamp(1, 1 << 20);
        let inv_bin = nbins as f64 / (hi - lo);
        let mut bins = Vec::with_capacity(nbins + 1);
        let mut k = 0usize;
        for b in 0..=nbins {
            let x = lo + b as f64 / inv_bin;
            while k + 2 < lines.len() && lines[k + 1] <= x {
                k += 1;
            }
            bins.push(k as u32);
        }
        Self { lines, bins, origin: lo, inv_bin }
    }

    /// Uniform lines from `lo` to `hi`, `n` cells.
    pub fn uniform(lo: f64, hi: f64, n: usize) -> Self {
        Self::new((0..=n).map(|k| lo + (hi - lo) * k as f64 / n as f64).collect())
    }

    /// Cell index and the fractional position in it, clamped to the axis.
    #[inline]
    pub fn locate(&self, x: f64) -> (usize, f64) {
        let n = self.lines.len();
        let b = ((x - self.origin) * self.inv_bin).clamp(0.0, (self.bins.len() - 1) as f64) as usize;
        let mut k = self.bins[b] as usize;
        while k + 2 < n && self.lines[k + 1] <= x {
            k += 1;
        }
        let (a, c) = (self.lines[k], self.lines[k + 1]);
        (k, ((x - a) / (c - a)).clamp(0.0, 1.0))
    }

    /// Whether `x` lies within the axis.
    #[inline]
    pub fn contains(&self, x: f64) -> bool {
        x >= self.lines[0] && x <= self.lines[self.lines.len() - 1]
    }
}

/// How a field behaves under the mirror y → −y (see [`GridField::from_fn_mirrored_y_with`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parity {
    /// u(x, −y, z) = M u(x, y, z), M = diag(1, −1, 1).
    Even,
    /// u(x, −y, z) = −M u(x, y, z).
    Odd,
}

/// Vectors on the nodes of a rectilinear grid, x fastest.
#[derive(Debug, Clone, PartialEq)]
pub struct GridField {
    /// The x axis.
    pub x: Axis,
    /// The y axis.
    pub y: Axis,
    /// The z axis.
    pub z: Axis,
    /// Values at the nodes, index `i + nx (j + ny k)`.
    pub values: Vec<[f32; 3]>,
}

impl GridField {
    /// Fills the grid by evaluating `f` at every node; `f` receives the nodes in batches (of
    /// [`FILL_BATCH`] points, a z–y slab of x lines), which rayon's threads fill in parallel.
    pub fn from_fn(x: Axis, y: Axis, z: Axis, f: impl Fn(&[Vec3], &mut [Vec3]) + Sync) -> Self {
        let (nx, ny, nz) = (x.lines.len(), y.lines.len(), z.lines.len());
        let mut points = Vec::with_capacity(nx * ny * nz);
        for k in 0..nz {
            for j in 0..ny {
                for i in 0..nx {
                    points.push(Vec3::new(x.lines[i], y.lines[j], z.lines[k]));
                }
            }
        }
        let mut out = vec![Vec3::zeros(); points.len()];
        points.par_chunks(FILL_BATCH).zip(out.par_chunks_mut(FILL_BATCH)).for_each(|(p, o)| f(p, o));
        let values = out.iter().map(|v| [v.x as f32, v.y as f32, v.z as f32]).collect();
        Self { x, y, z, values }
    }

    /// Fills the grid of a field mirror-symmetric about the plane y = 0, u(x, −y, z) =
    /// M u(x, y, z) with M = diag(1, −1, 1): `f` is evaluated on the nodes with y ≥ 0 only and the
    /// rest are their mirror images; on the plane the lateral component is set to 0, as symmetry
    /// requires. The y axis must be symmetric about 0 (checked; otherwise the whole grid is
    /// evaluated).
    pub fn from_fn_mirrored_y(x: Axis, y: Axis, z: Axis, f: impl Fn(&[Vec3], &mut [Vec3]) + Sync) -> Self {
        Self::from_fn_mirrored_y_with(Parity::Even, x, y, z, f)
    }

    /// [`Self::from_fn_mirrored_y`] for a field of either [`Parity`]: an even field is
    /// u(x, −y, z) = M u(x, y, z), an odd one u(x, −y, z) = −M u(x, y, z) (the flow of a body
    /// symmetric about y = 0 in a sideways, rolling or yawing motion). On the plane an even
    /// field has no lateral component and an odd one only a lateral component.
    pub fn from_fn_mirrored_y_with(parity: Parity, x: Axis, y: Axis, z: Axis, f: impl Fn(&[Vec3], &mut [Vec3]) + Sync) -> Self {
        let ny = y.lines.len();
        let symmetric = (0..ny).all(|j| (y.lines[j] + y.lines[ny - 1 - j]).abs() <= 1e-12 * (1.0 + y.lines[j].abs()));
        if !symmetric {
            return Self::from_fn(x, y, z, f);
        }
        let j0 = ny / 2;
        let half = Axis::new(y.lines[j0..].to_vec());
        let upper = Self::from_fn(x.clone(), half, z.clone(), f);
        let (nx, nz, nh) = (x.lines.len(), z.lines.len(), ny - j0);
        let odd = parity == Parity::Odd;
        let mut values = Vec::with_capacity(nx * ny * nz);
        for k in 0..nz {
            for j in 0..ny {
                let (jj, mirrored) = if j >= j0 { (j - j0, false) } else { (ny - 1 - j - j0, true) };
                let row = nx * (jj + nh * k);
                // On the plane itself symmetry fixes the components named above; `f` alone may
                // not give exactly that where the plane runs through a thin surface's edge (the
                // sail's trailing edge), whose one-sided near-wall value would otherwise stand on
                // the plane.
                let on_plane = j == j0;
                values.extend(upper.values[row..row + nx].iter().map(|v| match (on_plane, odd) {
                    (true, false) => [v[0], 0.0, v[2]],
                    (true, true) => [0.0, v[1], 0.0],
                    (false, false) if mirrored => [v[0], -v[1], v[2]],
                    (false, true) if mirrored => [-v[0], v[1], -v[2]],
                    _ => *v,
                }));
            }
        }
        Self { x, y, z, values }
    }

    /// The index into [`Self::values`] of the node nearest `p` (for `p` a node of the grid:
    /// that node), or None outside the box.
    #[inline]
    pub fn node_index(&self, p: &Vec3) -> Option<usize> {
        if !self.contains(p) {
            return None;
        }
        let near = |a: &Axis, v: f64| {
            let (i, t) = a.locate(v);
            if t > 0.5 {
                i + 1
            } else {
                i
            }
        };
        let (nx, ny) = (self.x.lines.len(), self.y.lines.len());
        Some(near(&self.x, p.x) + nx * (near(&self.y, p.y) + ny * near(&self.z, p.z)))
    }

    /// The value at node `index` (see [`Self::node_index`]).
    #[inline]
    pub fn node_value(&self, index: usize) -> Vec3 {
        let w = self.values[index];
        Vec3::new(w[0] as f64, w[1] as f64, w[2] as f64)
    }

    /// Whether `p` lies inside the grid's box.
    #[inline]
    pub fn contains(&self, p: &Vec3) -> bool {
        self.x.contains(p.x) && self.y.contains(p.y) && self.z.contains(p.z)
    }

    /// Trilinear interpolation at `p` (clamped to the box).
    #[inline]
    pub fn sample(&self, p: &Vec3) -> Vec3 {
        let (i, fx) = self.x.locate(p.x);
        let (j, fy) = self.y.locate(p.y);
        let (k, fz) = self.z.locate(p.z);
        let nx = self.x.lines.len();
        let ny = self.y.lines.len();
        let idx = |a: usize, b: usize, c: usize| a + nx * (b + ny * c);
        let v = |n: usize| {
            let w = self.values[n];
            Vec3::new(w[0] as f64, w[1] as f64, w[2] as f64)
        };
        let c00 = v(idx(i, j, k)) * (1.0 - fx) + v(idx(i + 1, j, k)) * fx;
        let c10 = v(idx(i, j + 1, k)) * (1.0 - fx) + v(idx(i + 1, j + 1, k)) * fx;
        let c01 = v(idx(i, j, k + 1)) * (1.0 - fx) + v(idx(i + 1, j, k + 1)) * fx;
        let c11 = v(idx(i, j + 1, k + 1)) * (1.0 - fx) + v(idx(i + 1, j + 1, k + 1)) * fx;
        let c0 = c00 * (1.0 - fy) + c10 * fy;
        let c1 = c01 * (1.0 - fy) + c11 * fy;
        c0 * (1.0 - fz) + c1 * fz
    }

    /// Number of nodes.
    pub fn nodes(&self) -> usize {
        self.values.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trilinear_is_exact_for_linear_fields_on_stretched_grids() {
        let stretched = |lo: f64, hi: f64, n: usize| Axis::new((0..=n).map(|k| lo + (hi - lo) * ((k as f64 / n as f64).powi(2))).collect());
        let f = |p: &Vec3| Vec3::new(1.0 + 2.0 * p.x - p.y, 0.5 * p.z, p.x + p.y + p.z);
        let g = GridField::from_fn(stretched(-1.0, 2.0, 17), Axis::uniform(-0.5, 0.5, 5), stretched(0.0, 1.0, 9), |pts, out| {
            for (p, o) in pts.iter().zip(out.iter_mut()) {
                *o = f(p);
            }
        });
        for p in [Vec3::new(0.3, 0.1, 0.7), Vec3::new(-0.99, -0.49, 0.01), Vec3::new(1.9, 0.4, 0.99), Vec3::new(2.0, 0.5, 1.0)] {
            assert!((g.sample(&p) - f(&p)).norm() < 1e-5, "{p:?}");
        }
        // A mirror-filled grid equals the whole one for a mirror-symmetric field.
        let m = |p: &Vec3| Vec3::new(p.x * p.y * p.y + p.z, p.y * (1.0 + p.x), p.y * p.y - p.z);
        let fill = |pts: &[Vec3], out: &mut [Vec3]| {
            for (p, o) in pts.iter().zip(out.iter_mut()) {
                *o = m(p);
            }
        };
        let ys = Axis::new(vec![-2.0, -0.5, -0.1, 0.0, 0.1, 0.5, 2.0]);
        let whole = GridField::from_fn(stretched(-1.0, 2.0, 11), ys.clone(), Axis::uniform(0.0, 1.0, 4), fill);
        let half = GridField::from_fn_mirrored_y(stretched(-1.0, 2.0, 11), ys, Axis::uniform(0.0, 1.0, 4), fill);
        assert_eq!(whole, half);
        // And for an odd field, whose mirror image is −M u.
        let o = |p: &Vec3| Vec3::new(p.y * (1.0 + p.x), p.x + p.y * p.y, p.y * p.z);
        let fill_odd = |pts: &[Vec3], out: &mut [Vec3]| {
            for (p, v) in pts.iter().zip(out.iter_mut()) {
                *v = o(p);
            }
        };
        let ys = Axis::new(vec![-2.0, -0.5, -0.1, 0.0, 0.1, 0.5, 2.0]);
        let whole = GridField::from_fn(stretched(-1.0, 2.0, 11), ys.clone(), Axis::uniform(0.0, 1.0, 4), fill_odd);
        let half = GridField::from_fn_mirrored_y_with(Parity::Odd, stretched(-1.0, 2.0, 11), ys, Axis::uniform(0.0, 1.0, 4), fill_odd);
        assert_eq!(whole, half);
        // Every node is found at its own index.
        for k in 0..whole.z.lines.len() {
            for j in 0..whole.y.lines.len() {
                for i in 0..whole.x.lines.len() {
                    let p = Vec3::new(whole.x.lines[i], whole.y.lines[j], whole.z.lines[k]);
                    let n = i + whole.x.lines.len() * (j + whole.y.lines.len() * k);
                    assert_eq!(whole.node_index(&p), Some(n));
                }
            }
        }
        // Every point of an axis maps to the cell containing it.
        let a = stretched(0.0, 1.0, 40);
        for k in 0..1000 {
            let x = k as f64 / 999.0;
            let (i, t) = a.locate(x);
            assert!(a.lines[i] <= x + 1e-15 && x <= a.lines[i + 1] + 1e-15 && (0.0..=1.0).contains(&t));
        }
    }
}
