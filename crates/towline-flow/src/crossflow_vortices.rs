//! The hull's cross-flow vortex pair at angle of attack, drift and in turns (docs/flow.md, issue 4
//! item 1).
//!
//! A body of revolution at incidence separates on its lee side and rolls the separated
//! cross-flow layer into a pair of counter-rotating streamwise vortices that lie over the
//! afterbody — where a cable from the sail or hull top streams. The model is the classical
//! slender-body one, station by station in the cross-flow plane (Allen & Perkins, NACA Report
//! 1048, 1951; Föppl 1913 for the vortex pair; Nielsen, *Missile Aerodynamics*, ch. 5):
//!
//! 1. The viscous cross-flow force per unit length is ½ ρ |u_c|² 2a η C_dc (Allen & Perkins),
//!    with u_c the local onset cross-flow, a the hull radius, C_dc the cross-flow drag
//!    coefficient of a circular cylinder and η the finite-length factor; it acts aft of a
//!    separation station x_s.
//! 2. That force is the rate at which the body puts impulse into the fluid: with the station
//!    swept at the axial speed U, U dP/dx = force, so the pair's impulse per unit length
//!    P(x) = ∫ force dx / U.
//! 3. The pair (strengths ∓Γ, with their images in the cylinder) sits on Föppl's line of
//!    stationary vortices behind the cylinder, r² − a² = 2 r y (y the half-spacing), at the
//!    point whose Föppl strength carries that impulse: P = 2 ρ Γ y (1 − a²/r²).
//!
//! Behind the stern the pair keeps its last strength and spacing and drifts with the cross-flow.
//! Simplifications, stated: one pair, no secondary vortices, no viscous decay, the vortex lines
//! run parallel to the body axis; x_s, C_dc and η are documented estimates (options below).

use std::f64::consts::PI;
use towline_core::Vec3;

/// Parameters of the vortex-pair model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossflowVortexOptions {
    /// Separation station as x/L measured aft of the nose where the lee-side vortices start.
    /// Default 0.6: RANS and oil-flow pictures of SUBOFF-like hulls at 4–10° show the pair
    /// forming over the parallel body's aft part and the afterbody.
    pub separation_station: f64,
    /// Cross-flow drag coefficient of the circular section, default 1.2 (subcritical cylinder).
    pub crossflow_drag: f64,
    /// Allen & Perkins' finite-length factor η, default 0.66 (fineness ratio 8.6).
    pub efficiency: f64,
    /// Vortex core radius as a fraction of the vortex's distance to the hull surface, default 0.3.
    pub core_fraction: f64,
}

impl Default for CrossflowVortexOptions {
    fn default() -> Self {
        Self { separation_station: 0.6, crossflow_drag: 1.2, efficiency: 0.66, core_fraction: 0.3 }
    }
}

/// Föppl's stationary vortex pair behind a circular cylinder of radius 1 in a unit cross-flow
/// along +ξ: for the upper vortex at radius `rho` (in radii) on Föppl's line, its position
/// (ξ, η) and the circulation magnitude Γ (in units of U_c a) that holds it still.
pub fn foppl_pair(rho: f64) -> (f64, f64, f64) {
    let sin = 0.5 * (1.0 - 1.0 / (rho * rho));
    let cos = (1.0 - sin * sin).sqrt();
    let (x, y) = (rho * cos, rho * sin);
    // The ξ velocity at the upper vortex (clockwise, −Γ) is linear in Γ: cylinder flow plus
    // Γ × (own image, the lower vortex and its image); zero for the Föppl strength.
    let (u0, _) = pair_velocity_at_upper(x, y, 0.0);
    let (u1, _) = pair_velocity_at_upper(x, y, 1.0);
    let gamma = -u0 / (u1 - u0);
    (x, y, gamma)
}

/// Velocity (ξ, η) at the upper vortex of a pair (upper −Γ at (x, y), lower +Γ at (x, −y)) with
/// images in the unit cylinder, in a unit cross-flow, excluding the vortex's own field.
fn pair_velocity_at_upper(x: f64, y: f64, gamma: f64) -> (f64, f64) {
    let r2 = x * x + y * y;
    // Cylinder in uniform flow: w' = 1 − 1/z².
    let (zr, zi) = (x, y);
    let z2 = (zr * zr - zi * zi, 2.0 * zr * zi);
    let inv = (z2.0 / (r2 * r2), -z2.1 / (r2 * r2));
    let (mut u, mut v) = (1.0 - inv.0, inv.1);
    let q = 1.0 / r2;
    for (px, py, g) in [(x * q, y * q, gamma), (x, -y, gamma), (x * q, -y * q, -gamma)] {
        let (du, dv) = point_vortex(g, px, py, 0.0, x, y);
        u += du;
        v += dv;
    }
    (u, v)
}

/// 2D velocity at (x, y) of a counter-clockwise vortex `g` at (px, py) with Scully core `core`.
#[inline]
fn point_vortex(g: f64, px: f64, py: f64, core: f64, x: f64, y: f64) -> (f64, f64) {
    let (dx, dy) = (x - px, y - py);
    let r2 = dx * dx + dy * dy + core * core;
    if r2 < 1e-300 {
        return (0.0, 0.0);
    }
    let k = g / (2.0 * PI * r2);
    (-k * dy, k * dx)
}

/// The pair at one station.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Station {
    /// Circulation magnitude, m²/s.
    gamma: f64,
    /// Upper vortex position in the cross-flow axes (ξ, η), m, about the pair's centre line.
    xi: f64,
    eta: f64,
    /// Cross-flow direction ĉ (unit, in the y–z plane).
    dir: Vec3,
    /// Hull radius for the images (0 behind the stern), m.
    radius: f64,
    /// Lateral offset of the pair's axis from the body axis (drift behind the stern), m.
    offset: Vec3,
    /// Core radius, m.
    core: f64,
}

/// The hull's lee-side vortex pair in one steady state.
#[derive(Debug, Clone)]
pub struct CrossflowVortices {
    x0: f64,
    dx: f64,
    stations: Vec<Station>,
    /// Total viscous cross-flow force on the hull (Allen & Perkins), N, body frame.
    pub force: Vec3,
    length: f64,
}

impl CrossflowVortices {
    /// Builds the pair for a body of length `length` and radius `radius(s)` (s aft of the nose,
    /// m) whose onset flow at body-frame point x is `onset(x)`; `density` in kg/m³. None when
    /// there is no cross-flow to speak of.
    pub fn new(
        length: f64,
        radius: &dyn Fn(f64) -> f64,
        onset: &dyn Fn(&Vec3) -> Vec3,
        density: f64,
        options: &CrossflowVortexOptions,
    ) -> Option<Self> {
        let n = 240;
        let s0 = options.separation_station * length;
        let ds = (length - s0) / n as f64;
        let kd = options.crossflow_drag * options.efficiency;
        let mut impulse = Vec3::zeros(); // per unit density, ∫ force dx / (ρ U), m³/s... per m
        let mut force = Vec3::zeros();
        let mut stations = Vec::with_capacity(n + 1);
        let mut max_cross: f64 = 0.0;
        for k in 0..=n {
            let s = s0 + ds * k as f64;
            let a = radius(s);
            let u = onset(&Vec3::new(-s, 0.0, 0.0));
            let axial = (-u.x).max(1e-9);
            let uc = Vec3::new(0.0, u.y, u.z);
            max_cross = max_cross.max(uc.norm() / u.norm().max(1e-12));
            if k > 0 {
                // Force on the body along the cross-flow, per unit length (trapezoid in the loop).
                let f = uc * (0.5 * uc.norm() * 2.0 * a * kd);
                impulse += f * (ds / axial);
                force += f * (density * ds);
            }
            let p = impulse.norm();
            let dir = if p > 1e-15 { impulse / p } else { Vec3::zeros() };
            // Föppl strength and position carrying impulse P = 2 Γ y (1 − a²/r²).
            let (xi, eta, gamma) = if p > 1e-15 && a > 1e-6 {
                let ucn = uc.norm().max(1e-9);
                let carried = |rho: f64| {
                    let (_, y, g) = foppl_pair(rho);
                    2.0 * g * ucn * a * y * a * (1.0 - 1.0 / (rho * rho))
                };
                let (mut lo, mut hi) = (1.0 + 1e-9, 1.0 + 1e-3);
                while carried(hi) < p && hi < 50.0 {
                    lo = hi;
                    hi = 1.0 + 2.0 * (hi - 1.0);
                }
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if carried(mid) < p {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let (x, y, g) = foppl_pair(0.5 * (lo + hi));
                (x * a, y * a, g * ucn * a)
            } else {
                (0.0, 0.0, 0.0)
            };
            let gap = ((xi * xi + eta * eta).sqrt() - a).max(0.0);
            stations.push(Station {
                gamma,
                xi,
                eta,
                dir,
                radius: a,
                offset: Vec3::zeros(),
                core: (options.core_fraction * gap).max(0.005),
            });
        }
        if max_cross < 1e-4 || force.norm() < 1e-9 {
            return None;
        }
        Some(Self { x0: s0, dx: ds, stations, force, length })
    }

    /// Largest circulation, m²/s.
    pub fn max_circulation(&self) -> f64 {
        self.stations.iter().fold(0.0f64, |m, s| m.max(s.gamma))
    }

    /// The pair's impulse per unit length at station s aft of the nose, per unit density, m²/s:
    /// 2 Γ y (1 − a²/r²) along −ĉ.
    pub fn impulse_at(&self, s: f64) -> f64 {
        let st = self.station(s, &Vec3::zeros());
        st.map_or(0.0, |st| {
            let r2 = st.xi * st.xi + st.eta * st.eta;
            let q = if st.radius > 0.0 { st.radius * st.radius / r2 } else { 0.0 };
            2.0 * st.gamma * st.eta * (1.0 - q)
        })
    }

    fn station(&self, s: f64, onset_stern: &Vec3) -> Option<Station> {
        if s < self.x0 || self.stations.is_empty() {
            return None;
        }
        let k = ((s - self.x0) / self.dx).round() as usize;
        if k < self.stations.len() {
            return Some(self.stations[k]);
        }
        // Behind the stern: the last pair, no images, drifting with the cross-flow.
        let mut st = *self.stations.last()?;
        st.radius = 0.0;
        let axial = (-onset_stern.x).max(1e-9);
        st.offset = Vec3::new(0.0, onset_stern.y, onset_stern.z) * ((s - self.length) / axial);
        Some(st)
    }

    /// Velocity induced at body-frame point `p`, m/s. `onset_stern` is the onset at the stern
    /// (for the pair's drift behind the body).
    pub fn velocity(&self, p: &Vec3, onset_stern: &Vec3) -> Vec3 {
        let Some(st) = self.station(-p.x, onset_stern) else { return Vec3::zeros() };
        if st.gamma == 0.0 {
            return Vec3::zeros();
        }
        let c = st.dir;
        let e = Vec3::x().cross(&c);
        let q = Vec3::new(0.0, p.y, p.z) - st.offset;
        let (x, y) = (q.dot(&c), q.dot(&e));
        let (mut u, mut v) = (0.0, 0.0);
        let mut add = |g: f64, px: f64, py: f64| {
            let (du, dv) = point_vortex(g, px, py, st.core, x, y);
            u += du;
            v += dv;
        };
        // Upper (η > 0) clockwise, lower counter-clockwise, images opposite at a²/r.
        add(-st.gamma, st.xi, st.eta);
        add(st.gamma, st.xi, -st.eta);
        if st.radius > 0.0 {
            let f = st.radius * st.radius / (st.xi * st.xi + st.eta * st.eta);
            add(st.gamma, st.xi * f, st.eta * f);
            add(-st.gamma, st.xi * f, -st.eta * f);
        }
        c * u + e * v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_foppl_strength_holds_the_vortex_still_in_both_directions() {
        for rho in [1.1, 1.5, 2.0, 3.0] {
            let (x, y, g) = foppl_pair(rho);
            // Föppl's line itself: r² − a² = 2 r y.
            assert!((rho * rho - 1.0 - 2.0 * rho * y).abs() < 1e-12);
            let (u, v) = pair_velocity_at_upper(x, y, g);
            assert!(u.abs() < 1e-10 && v.abs() < 1e-9, "ρ {rho}: ({u}, {v}) with Γ {g}");
            assert!(g > 0.0);
        }
    }

    #[test]
    fn the_far_field_is_a_doublet_carrying_the_pairs_impulse() {
        // A long cylinder at 8° drift: far from the station the pair and images look like a 2D
        // doublet of moment P (per unit density): |u| = P / (2π R²).
        let length = 40.0;
        let radius = |_s: f64| 0.25;
        let u = Vec3::new(-4.0, 4.0 * 8f64.to_radians().tan(), 0.0);
        let pair = CrossflowVortices::new(length, &radius, &|_| u, 1000.0, &CrossflowVortexOptions::default()).expect("cross-flow");
        let s = 30.0;
        let p_imp = pair.impulse_at(s);
        for (dy, dz) in [(0.0, 60.0), (60.0, 0.0), (42.0, 42.0)] {
            let far = Vec3::new(-s, dy, dz);
            let r = (dy * dy + dz * dz).sqrt();
            let speed = pair.velocity(&far, &u).norm();
            let expect = p_imp / (2.0 * PI * r * r);
            assert!((speed / expect - 1.0).abs() < 0.03, "{speed} vs {expect}");
        }
    }

    #[test]
    fn no_cross_flow_no_vortices() {
        let u = Vec3::new(-4.0, 0.0, 0.0);
        assert!(CrossflowVortices::new(4.356, &|_| 0.25, &|_| u, 1024.0, &CrossflowVortexOptions::default()).is_none());
    }
}
