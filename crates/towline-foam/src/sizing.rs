//! From a target cell count to a mesh: background cell size h₀, the vehicle's surface level s
//! and the refinement levels of [`crate::regions`].
//!
//! # The estimate
//!
//! snappyHexMesh's cell count is estimated as
//!
//! ```text
//! N ≈ ∫_fluid dV / h(ℓ(x))³  +  (c_surf + n_layers) · A / h_s²
//! ```
//!
//! with h(ℓ) = h₀/2^ℓ, ℓ(x) the refinement level at x (the highest region level, lowered by
//! one for every `nCellsBetweenLevels` cells of distance outside a region, as snappy's
//! buffer layers do), A the vehicle's wetted area and h_s = h₀/2ˢ the surface cell size. The
//! volume integral is sampled on a 96 × 48 × 48 lattice over the domain; the surface term
//! counts the band of surface-level cells around the vehicle and the prism layers.
//! [`C_SURF`] was fitted to snappyHexMesh runs on this machine (docs/openfoam.md lists them).
//!
//! # The choice
//!
//! For each surface level s = 1…8, h₀ is solved (bisection) so that N = target; the plan takes
//! the smallest s whose background (domain volume / h₀³) is at most [`MAX_BACKGROUND_SHARE`] of
//! the cells (and h₀ ≥ [`MIN_BACKGROUND_L`] · L): the far field stays coarse and the
//! refinement, where the flow and the cables are, gets the cells.

use crate::domain::Domain;
use crate::regions::{at_level, Region, RegionTemplate};
use towline_core::Vec3;
use towline_vehicle::geometry::suboff::hull;

/// Surface-band cells per (A / h_s²), from calibration runs.
pub const C_SURF: f64 = 6.0;
/// snappyHexMesh `nCellsBetweenLevels`.
pub const CELLS_BETWEEN_LEVELS: u32 = 3;
/// Smallest background cell, hull lengths.
pub const MIN_BACKGROUND_L: f64 = 0.05;
/// Largest share of the cells the unrefined background may take.
pub const MAX_BACKGROUND_SHARE: f64 = 0.15;

/// The mesh's sizes and levels.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshPlan {
    /// Background (blockMesh) cell counts along x, y, z.
    pub divisions: [usize; 3],
    /// Background cell size h₀ (mean over the three directions), m.
    pub background_size: f64,
    /// The vehicle surface's minimum refinement level s (cells of h₀/2ˢ).
    pub surface_level: u32,
    /// The level at sharp edges and high curvature (sail and fin edges): s + 1.
    pub feature_level: u32,
    /// Refinement regions with absolute levels.
    pub regions: Vec<Region>,
    /// Number of prism layers.
    pub layers: usize,
    /// The estimated number of cells.
    pub estimated_cells: usize,
}

impl MeshPlan {
    /// Surface cell size h₀/2ˢ, m.
    pub fn surface_cell(&self) -> f64 {
        self.background_size / f64::from(1u32 << self.surface_level)
    }

    /// Cell size at a level, m.
    pub fn cell_at(&self, level: u32) -> f64 {
        self.background_size / f64::from(1u32 << level)
    }
}

/// Precomputed samples of the fluid volume: for each distinct region offset, the distance of
/// every sample to the nearest region with that offset (regions of equal level merge).
struct Samples {
    weight: f64,
    /// (offset, distances by sample)
    groups: Vec<(i32, Vec<f32>)>,
    count: usize,
}

fn samples(domain: &Domain, templates: &[RegionTemplate]) -> Samples {
    let n = [96usize, 48, 48];
    let size = domain.size();
    let step = Vec3::new(size.x / n[0] as f64, size.y / n[1] as f64, size.z / n[2] as f64);
    let mut points = Vec::with_capacity(n[0] * n[1] * n[2]);
    for i in 0..n[0] {
        for j in 0..n[1] {
            for k in 0..n[2] {
                let p = domain.min + Vec3::new((i as f64 + 0.5) * step.x, (j as f64 + 0.5) * step.y, (k as f64 + 0.5) * step.z);
                let inside_hull = (p.y * p.y + p.z * p.z).sqrt() < hull::radius(-p.x);
                if !inside_hull {
                    points.push(p);
                }
            }
        }
    }
    let mut offsets: Vec<i32> = templates.iter().map(|t| t.offset).collect();
    offsets.sort_unstable();
    offsets.dedup();
    let groups = offsets
        .into_iter()
        .map(|o| {
            let members: Vec<&RegionTemplate> = templates.iter().filter(|t| t.offset == o).collect();
            let d = points.iter().map(|p| members.iter().map(|t| t.shape.distance(p)).fold(f64::INFINITY, f64::min) as f32).collect();
            (o, d)
        })
        .collect();
    Samples { weight: step.x * step.y * step.z, groups, count: points.len() }
}

/// The estimated cell count (module docs) for background size `h0` and surface level `s`.
fn estimate(s: &Samples, h0: f64, surface_level: u32, area: f64, layers: usize) -> f64 {
    let levels: Vec<i64> = s.groups.iter().map(|(o, _)| i64::from(surface_level) - i64::from(*o)).collect();
    let h = |l: i64| h0 / 2f64.powi(l as i32);
    let nb = f64::from(CELLS_BETWEEN_LEVELS);
    let mut counts = [0usize; 16];
    for i in 0..s.count {
        let mut best = 0i64;
        for (g, &lr) in levels.iter().enumerate() {
            if lr <= best {
                continue;
            }
            // Inside: the region's level; outside, one level less per nb cells of distance.
            let d = f64::from(s.groups[g].1[i]);
            let mut l = lr;
            let mut reach = 0.0;
            while l > best && d > reach {
                reach += nb * h(l - 1);
                l -= 1;
            }
            best = best.max(l);
        }
        counts[best.clamp(0, 15) as usize] += 1;
    }
    let volume_cells: f64 = counts.iter().enumerate().map(|(l, c)| *c as f64 * s.weight / h(l as i64).powi(3)).sum();
    let hs = h(i64::from(surface_level));
    volume_cells + (C_SURF + layers as f64) * area / (hs * hs)
}

/// Plans the mesh for `target` cells (module docs).
pub fn plan(domain: &Domain, templates: &[RegionTemplate], area: f64, layers: usize, target: usize) -> MeshPlan {
    let s_data = samples(domain, templates);
    let target = target as f64;
    let solve = |s: u32| {
        let (mut lo, mut hi) = (0.005f64.ln(), 20f64.ln());
        for _ in 0..24 {
            let mid = 0.5 * (lo + hi);
            if estimate(&s_data, mid.exp(), s, area, layers) > target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        (0.5 * (lo + hi)).exp()
    };
    let l = hull::LENGTH;
    let volume = domain.volume();
    let mut chosen = (8, solve(8));
    for s in 1..=8 {
        let h0 = solve(s);
        let share = volume / h0.powi(3) / target;
        if share <= MAX_BACKGROUND_SHARE && h0 >= MIN_BACKGROUND_L * l {
            chosen = (s, h0);
            break;
        }
    }
    let (s, h0) = chosen;
    let size = domain.size();
    let divisions = [0, 1, 2].map(|k| ((size[k] / h0).round() as usize).max(2));
    let mean = (0..3).map(|k| size[k] / divisions[k] as f64).sum::<f64>() / 3.0;
    let estimated = estimate(&s_data, mean, s, area, layers);
    MeshPlan {
        divisions,
        background_size: mean,
        surface_level: s,
        feature_level: s + 1,
        regions: at_level(templates, s),
        layers,
        estimated_cells: estimated.round() as usize,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regions::templates;
    use towline_core::onset::Onset;

    fn straight_plan(target: usize) -> MeshPlan {
        let o = Onset::new(Vec3::new(4.0, 0.0, 0.0), Vec3::zeros());
        let d = Domain::for_onset(&o);
        let t = templates(&o, towline_vehicle::vehicle::VehicleModel::SuboffAff8, d.min.x, Some((-4.26, 0.262)));
        plan(&d, &t, 6.3, 3, target)
    }

    #[test]
    fn plans_hit_their_target_and_refine_more_for_more_cells() {
        let small = straight_plan(20_000);
        let large = straight_plan(1_000_000);
        for (p, t) in [(&small, 20_000.0), (&large, 1e6)] {
            let ratio = p.estimated_cells as f64 / t;
            assert!((0.8..1.25).contains(&ratio), "{} for {t}", p.estimated_cells);
            assert!(p.background_size >= MIN_BACKGROUND_L * hull::LENGTH * 0.95);
        }
        assert!(large.surface_cell() < 0.5 * small.surface_cell());
        assert!(large.surface_level > small.surface_level);
    }
}
