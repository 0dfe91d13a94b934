//! The source-panel solution for a body in any steady rigid motion.
//!
//! Hess & Smith (1967, Prog. Aerospace Sci. 8): the body's surface is covered by N plane
//! triangles of constant source density σ_j (m/s), whose potential satisfies Laplace's equation
//! and decays at infinity. The onset flow relative to the body, for body velocity V (m/s) and
//! angular velocity Ω (rad/s) about the body-frame origin, both in the body frame, is
//!
//! ```text
//!     u∞(r) = −V − Ω × r,
//! ```
//!
//! and the flow relative to the body is u(r) = u∞(r) + Σ_j σ_j w_j(r), w_j the velocity of a
//! unit-density panel ([`SourceTriangle::velocity`]).
//!
//! Boundary condition. Hess & Smith make the normal velocity vanish at each panel's centroid.
//! Here, for panels near panel i (centroids closer than `flux_within` panel diameters), the
//! condition is that the FLUX through panel i vanishes: the mean of n_i·w_j over panel i,
//! computed exactly enough from the bounded solid angle of panel i seen from panel j
//! ([`SourceTriangle::mean_normal_velocity`]). Farther away the centroid value is that mean to
//! second order. With centroid collocation the constant-strength sheet leaks through each panel
//! near its edges, and global quantities converge only to first order (a sphere's dipole
//! moment, hence its far field and surface potential, is 2% high at 2000 panels); with zero
//! net flux through every panel they converge to second order (0.3% at 2000 panels; see the
//! tests). The system is
//!
//! ```text
//!     Σ_j A_ij σ_j = −n_i · u∞(c_i),   A_ij = ⟨n_i · w_j⟩_i (near) or n_i · w_j(c_i) (far),   A_ii = 1/2,
//! ```
//!
//! (the right-hand side is linear over a flat panel, so its mean is its centroid value).
//!
//! The dense matrix A is assembled once (columns in parallel), LU-factorised once (faer, partial
//! pivoting, on rayon's threads; in single precision refined in double, [`super::dense`]), and
//! solved for the six unit motions: translations V = e_x, e_y, e_z (right-hand
//! side n_i·e_k) and rotations Ω = e_x, e_y, e_z (right-hand side n_i·(e_k × c_i)). The problem
//! is linear, so any steady state is their combination σ(V, Ω) = Σ_k V_k σ^(k) + Σ_k Ω_k σ^(3+k)
//! ([`PanelBody::solution`]). The matrix takes 8N² bytes (N = 2000: 32 MB) and the LU 2N³/3
//! flops; it is dropped once the six strengths are known.
//!
//! Surface velocity: from the perturbation potential at the mesh vertices, differentiated on
//! local quadratic patches ([`super::surface`]), for the six unit motions at build time.
//!
//! Pressure: for steady flow in the body frame with absolute flow irrotational, Bernoulli's
//! equation in the moving frame gives exactly p − p∞ = ½ρ(|u∞(r)|² − |u(r)|²), p∞ the
//! undisturbed pressure at that point (without the hydrostatic part). [`PanelSolution::cp`]
//! therefore refers the pressure to the LOCAL onset speed, Cp = 1 − |u|²/|u∞(r)|², which is the
//! usual 1 − |u|²/U∞² in pure translation; [`PanelSolution::pressure`] gives p − p∞ itself.

use super::dense::solve_dense;
use super::error::PanelError;
use super::influence::{InfluenceZones, SourceTriangle};
use super::surface::{PatchFit, Quadratic, SurfacePatch, VertexNeighbours};
use super::tree::{Moments, PanelTree};
use faer::Mat;
use rayon::prelude::*;
use std::sync::Arc;
use std::time::Instant;
use towline_core::Vec3;
use towline_vehicle::geometry::mesh::TriMesh;

/// Accuracy and size settings of the panel method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PanelOptions {
    /// Where panel influences switch from exact to quadrature to point source.
    pub zones: InfluenceZones,
    /// Zero-flux collocation for panel pairs whose centroids are closer than this many
    /// diameters (the larger of the two); centroid collocation beyond. Default 2. Set 0 for
    /// pure centroid collocation (Hess & Smith).
    pub flux_within: f64,
    /// Subdivision levels of the 7-point rule over the source panel in the flux integrals
    /// (7·4^levels points). Default 0 (within 0.1% on adjacent panels; see the tests).
    pub flux_levels: u32,
    /// Treecode acceptance parameter θ (node radius / distance), dimensionless. Default 0.35
    /// (see [`super::tree`] for the accuracy it buys).
    pub theta: f64,
    /// Panels per treecode leaf. Default 8.
    pub leaf_size: usize,
    /// The largest mesh accepted (the dense matrix needs 8N² bytes). Default 12 000.
    pub max_panels: usize,
    /// Thickness of the near-wall layer, in diameters of the nearest panel, inside which the
    /// field velocity is interpolated from the surface velocity and the field farther out
    /// (see [`PanelSolution::velocity`]). Default 1; 0 turns this off.
    pub near_wall: f64,
}

impl Default for PanelOptions {
    fn default() -> Self {
        Self {
            zones: InfluenceZones::default(),
            flux_within: 2.0,
            flux_levels: 0,
            theta: 0.35,
            leaf_size: 8,
            max_panels: 12_000,
            near_wall: 1.0,
        }
    }
}

/// Wall times of the build, s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BuildTimings {
    /// Assembling the influence matrix.
    pub assemble: f64,
    /// LU factorisation with the refined solves for the six right-hand sides ([`super::dense`]).
    pub factorise: f64,
    /// Checking the six solutions.
    pub solve: f64,
    /// Vertex potentials, surface patches and surface velocities of the six unit solutions.
    pub surface: f64,
}

impl BuildTimings {
    /// The total, s.
    pub fn total(&self) -> f64 {
        self.assemble + self.factorise + self.solve + self.surface
    }
}

/// Geometry shared by a body and its solutions.
#[derive(Debug)]
struct Geometry {
    panels: Vec<SourceTriangle>,
    /// Largest panel diameter, m.
    max_diameter: f64,
    patches: Vec<SurfacePatch>,
    tree: PanelTree,
    options: PanelOptions,
}

/// A body with its six unit-motion source solutions (see the module docs).
#[derive(Debug, Clone)]
pub struct PanelBody {
    geometry: Arc<Geometry>,
    /// σ for the unit motions, per panel: [Vx, Vy, Vz, Ωx, Ωy, Ωz].
    strengths: Vec<[f64; 6]>,
    /// Patch fits of the perturbation potential, per panel and unit motion.
    potential: Vec<[Quadratic; 6]>,
    /// Surface velocity relative to the body over the centroids, per unit motion.
    surface: Vec<[Vec3; 6]>,
    timings: BuildTimings,
}

/// The unit vector along axis k.
fn axis(k: usize) -> Vec3 {
    let mut e = Vec3::zeros();
    e[k] = 1.0;
    e
}

/// The onset flow of unit motion k (0–2 translations, 3–5 rotations) at `r`.
fn unit_onset(k: usize, r: Vec3) -> Vec3 {
    if k < 3 {
        -axis(k)
    } else {
        -axis(k - 3).cross(&r)
    }
}

impl PanelBody {
    /// Builds and solves with the default options.
    pub fn new(mesh: &TriMesh) -> Result<Self, PanelError> {
        Self::with_options(mesh, PanelOptions::default())
    }

    /// Builds the panels from a closed, outward-oriented `mesh` (body frame, m), assembles and
    /// factorises the influence matrix and solves for the six unit motions.
    pub fn with_options(mesh: &TriMesh, options: PanelOptions) -> Result<Self, PanelError> {
        let panels = panels_of(mesh, options.max_panels)?;
        let n = panels.len();
        let zones = options.zones;

        let t0 = Instant::now();
        // Columns are independent: assembled in parallel into one column-major buffer.
        let mut storage = vec![0.0f64; n * n];
        let flux2 = options.flux_within * options.flux_within;
        storage.par_chunks_mut(n).enumerate().for_each(|(j, col)| {
            let pj = &panels[j];
            let rule = pj.quadrature_points(options.flux_levels);
            for (i, pi) in panels.iter().enumerate() {
                let d = pi.diameter.max(pj.diameter);
                col[i] = if i == j {
                    0.5
                } else if (pi.centroid - pj.centroid).norm_squared() < flux2 * d * d {
                    pi.mean_normal_velocity(pj, &rule)
                } else {
                    pi.normal.dot(&pj.velocity(pi.centroid, &zones))
                };
            }
        });
        let mut b = Mat::<f64>::zeros(n, 6);
        for (i, p) in panels.iter().enumerate() {
            for k in 0..6 {
                b[(i, k)] = -p.normal.dot(&unit_onset(k, p.centroid));
            }
        }
        let t1 = Instant::now();
        let (b, _) = solve_dense(&storage, n, &b)?;
        drop(storage);
        let t2 = Instant::now();
        let strengths: Vec<[f64; 6]> = (0..n).map(|i| std::array::from_fn(|k| b[(i, k)])).collect();
        if let Some(pivot) = strengths.iter().position(|s| s.iter().any(|x| !x.is_finite())) {
            return Err(PanelError::Singular { pivot });
        }
        let t3 = Instant::now();

        // Perturbation potential of the unit solutions at the vertices (direct summation).
        let vertex_potential: Vec<[f64; 6]> = mesh
            .vertices
            .par_iter()
            .map(|&v| {
                let mut phi = [0.0; 6];
                for (pj, s) in panels.iter().zip(&strengths) {
                    let f = pj.influence(v, &zones).0;
                    for k in 0..6 {
                        phi[k] += f * s[k];
                    }
                }
                phi
            })
            .collect();
        let neighbours = VertexNeighbours::new(&mesh.triangles, mesh.vertices.len());
        let mut scratch = Vec::new();
        let mut values = Vec::new();
        let mut patches = Vec::with_capacity(n);
        let mut potential = Vec::with_capacity(n);
        let mut surface = Vec::with_capacity(n);
        for k in 0..n {
            let fit = PatchFit::new(&panels, &mesh.triangles, &mesh.vertices, &neighbours, k, &mut scratch);
            let patch = fit.patch;
            let q = patch.point(0.0, 0.0);
            let (_, _, normal) = patch.frame(0.0, 0.0);
            let fits: [Quadratic; 6] = std::array::from_fn(|b| {
                values.clear();
                values.extend(fit.vertices().iter().map(|&v| vertex_potential[v as usize][b]));
                fit.solve_values(&values)
            });
            let vel: [Vec3; 6] = std::array::from_fn(|b| {
                let onset = unit_onset(b, q);
                onset - normal * normal.dot(&onset) + patch.gradient(&fits[b], 0.0, 0.0)
            });
            patches.push(patch);
            potential.push(fits);
            surface.push(vel);
        }
        let t4 = Instant::now();

        let tree = PanelTree::build(&panels, options.leaf_size);
        let timings = BuildTimings {
            assemble: (t1 - t0).as_secs_f64(),
            factorise: (t2 - t1).as_secs_f64(),
            solve: (t3 - t2).as_secs_f64(),
            surface: (t4 - t3).as_secs_f64(),
        };
        let max_diameter = panels.iter().map(|p| p.diameter).fold(0.0, f64::max);
        Ok(Self { geometry: Arc::new(Geometry { panels, max_diameter, patches, tree, options }), strengths, potential, surface, timings })
    }

    /// Number of panels.
    pub fn len(&self) -> usize {
        self.geometry.panels.len()
    }

    /// Whether the body has no panels (never true for a built body).
    pub fn is_empty(&self) -> bool {
        self.geometry.panels.is_empty()
    }

    /// The panels.
    pub fn panels(&self) -> &[SourceTriangle] {
        &self.geometry.panels
    }

    /// The options it was built with.
    pub fn options(&self) -> &PanelOptions {
        &self.geometry.options
    }

    /// Wall times of the build, s.
    pub fn timings(&self) -> &BuildTimings {
        &self.timings
    }

    /// Source densities of the unit motions, m/s per (m/s) or per (rad/s), per panel, in the
    /// order [Vx, Vy, Vz, Ωx, Ωy, Ωz].
    pub fn unit_strengths(&self) -> &[[f64; 6]] {
        &self.strengths
    }

    /// The solution for body velocity `velocity` (m/s) and angular velocity `angular_velocity`
    /// (rad/s, about the body-frame origin), both in the body frame. O(N).
    pub fn solution(&self, velocity: Vec3, angular_velocity: Vec3) -> PanelSolution {
        let coef = [velocity.x, velocity.y, velocity.z, angular_velocity.x, angular_velocity.y, angular_velocity.z];
        let sigma: Vec<f64> = self.strengths.iter().map(|s| s.iter().zip(&coef).map(|(a, b)| a * b).sum()).collect();
        let surface: Vec<Vec3> = self.surface.iter().map(|u| u.iter().zip(&coef).map(|(a, b)| a * *b).sum()).collect();
        let potential: Vec<Quadratic> =
            self.potential.iter().map(|f| std::array::from_fn(|c| f.iter().zip(&coef).map(|(q, b)| q[c] * b).sum())).collect();
        let moments = self.geometry.tree.moments(&self.geometry.panels, &sigma);
        PanelSolution { geometry: Arc::clone(&self.geometry), velocity, angular_velocity, sigma, surface, potential, moments }
    }
}

/// Validates a mesh and builds its panels.
fn panels_of(mesh: &TriMesh, max_panels: usize) -> Result<Vec<SourceTriangle>, PanelError> {
    let n = mesh.triangles.len();
    if n == 0 {
        return Err(PanelError::EmptyMesh);
    }
    if n > max_panels {
        return Err(PanelError::TooManyPanels { panels: n, limit: max_panels, megabytes: 8.0 * (n as f64).powi(2) / 1e6 });
    }
    let nv = mesh.vertices.len();
    let mut panels = Vec::with_capacity(n);
    for (k, t) in mesh.triangles.iter().enumerate() {
        if let Some(&v) = t.iter().find(|&&v| v as usize >= nv) {
            return Err(PanelError::VertexOutOfRange { triangle: k, vertex: v, vertices: nv });
        }
        let [a, b, c] = t.map(|v| mesh.vertices[v as usize]);
        panels.push(SourceTriangle::new(a, b, c).ok_or(PanelError::DegenerateTriangle { triangle: k })?);
    }
    mesh.check_closed().map_err(|d| PanelError::NotClosed { defect: format!("{d:?}") })?;
    let volume = mesh.volume();
    if volume.is_nan() || volume <= 0.0 {
        return Err(PanelError::InwardFacing { volume });
    }
    Ok(panels)
}

/// The flow about the body for one steady motion. Velocities are relative to the body, in the
/// body frame, m/s; points in the body frame, m. Holds its own reference to the geometry.
#[derive(Debug, Clone)]
pub struct PanelSolution {
    geometry: Arc<Geometry>,
    velocity: Vec3,
    angular_velocity: Vec3,
    sigma: Vec<f64>,
    surface: Vec<Vec3>,
    potential: Vec<Quadratic>,
    moments: Vec<Moments>,
}

impl PanelSolution {
    /// The body's velocity, m/s.
    pub fn body_velocity(&self) -> Vec3 {
        self.velocity
    }

    /// The body's angular velocity, rad/s.
    pub fn angular_velocity(&self) -> Vec3 {
        self.angular_velocity
    }

    /// The panels.
    pub fn panels(&self) -> &[SourceTriangle] {
        &self.geometry.panels
    }

    /// Source densities, m/s, per panel.
    pub fn strengths(&self) -> &[f64] {
        &self.sigma
    }

    /// The onset flow relative to the body at `point`, u∞ = −V − Ω × r, m/s.
    pub fn onset(&self, point: Vec3) -> Vec3 {
        -self.velocity - self.angular_velocity.cross(&point)
    }

    /// Velocity relative to the body at `point`, m/s, by direct summation over all panels
    /// (O(N)), with the near-wall treatment below.
    ///
    /// Within about a panel size of the surface the induced velocity carries the panels' own
    /// pattern (on a 2000-panel sphere up to 5% of U at 0.05 panel diameters from the surface,
    /// 0.4% at 0.5). So inside a layer of thickness 2δ, δ = `near_wall`·D_k/2 over the nearest
    /// panel k, the velocity is interpolated, quadratically in the distance d from the fitted
    /// surface, through the surface velocity (d = 0) and the field velocities at d = δ and 2δ
    /// on the same normal; at points behind the surface (inside the body) it is the surface
    /// velocity at the nearest surface point, a continuous extension for grids that straddle
    /// the wall.
    pub fn velocity(&self, point: Vec3) -> Vec3 {
        self.near_wall(point, |p| self.velocity_raw(p))
    }

    /// Velocity relative to the body at `point`, m/s, by direct summation without the
    /// near-wall treatment (meaningless inside the body).
    pub fn velocity_raw(&self, point: Vec3) -> Vec3 {
        let zones = &self.geometry.options.zones;
        let induced: Vec3 = self.geometry.panels.iter().zip(&self.sigma).map(|(p, s)| p.velocity(point, zones) * *s).sum();
        self.onset(point) + induced
    }

    /// Velocity relative to the body at `point`, m/s, by the treecode (O(log N)), with the
    /// near-wall treatment of [`Self::velocity`].
    pub fn velocity_fast(&self, point: Vec3) -> Vec3 {
        let (mut stack, mut inner) = (Vec::with_capacity(64), Vec::with_capacity(64));
        self.fast(point, &mut stack, &mut inner)
    }

    fn fast(&self, point: Vec3, stack: &mut Vec<u32>, inner: &mut Vec<u32>) -> Vec3 {
        let g = &*self.geometry;
        self.near_wall_with(point, stack, |p| {
            g.tree.velocity(&g.panels, &self.sigma, &self.moments, &g.options.zones, g.options.theta, p, inner) + self.onset(p)
        })
    }

    fn near_wall(&self, point: Vec3, field: impl FnMut(Vec3) -> Vec3) -> Vec3 {
        let mut stack = Vec::with_capacity(64);
        self.near_wall_with(point, &mut stack, field)
    }

    fn near_wall_with(&self, point: Vec3, stack: &mut Vec<u32>, mut field: impl FnMut(Vec3) -> Vec3) -> Vec3 {
        let g = &*self.geometry;
        let factor = g.options.near_wall;
        if factor.is_nan() || factor <= 0.0 {
            return field(point);
        }
        let Some((k, q, _)) = g.tree.nearest(&g.panels, point, 1.5 * factor * g.max_diameter, stack) else {
            return field(point);
        };
        let patch = &g.patches[k];
        let delta = 0.5 * factor * patch.scale;
        let (x, y) = patch.coordinates(q);
        let s = patch.point(x, y);
        let (_, _, normal) = patch.frame(x, y);
        let offset = point - s;
        let d = offset.dot(&normal);
        // Beyond a panel's edge (past a fin's tip or trailing edge) the normal through the
        // nearest surface point misses the point, which may lie far from the surface at a small
        // or negative normal distance: points whose offset from that surface point leaves the
        // normal by more than δ (and are not clearly behind the surface) take the field itself.
        // Without this test, points 15 cm above the rudder's trailing edge read its surface
        // velocity.
        if d >= 2.0 * delta || ((offset - normal * d).norm() >= delta && d > -2.0 * delta) {
            return field(point);
        }
        let onset = self.onset(s);
        let u_s = onset - normal * normal.dot(&onset) + patch.gradient(&self.potential[k], x, y);
        if d <= 0.0 {
            return u_s;
        }
        // Quadratic in the distance through d = 0, δ and 2δ along the normal.
        let base = point - normal * d;
        let (u1, u2) = (field(base + normal * delta), field(base + normal * (2.0 * delta)));
        let t = d / delta;
        u_s * (0.5 * (t - 1.0) * (t - 2.0)) - u1 * (t * (t - 2.0)) + u2 * (0.5 * t * (t - 1.0))
    }

    /// Velocities relative to the body at many points, m/s, by the treecode (accuracy set by
    /// [`PanelOptions::theta`]) with the near-wall treatment of [`Self::velocity`]; `out` must
    /// be as long as `points`.
    pub fn velocities(&self, points: &[Vec3], out: &mut [Vec3]) -> Result<(), PanelError> {
        if points.len() != out.len() {
            return Err(PanelError::LengthMismatch { points: points.len(), outputs: out.len() });
        }
        let (mut stack, mut inner) = (Vec::with_capacity(64), Vec::with_capacity(64));
        for (p, o) in points.iter().zip(out.iter_mut()) {
            *o = self.fast(*p, &mut stack, &mut inner);
        }
        Ok(())
    }

    /// The surface point over panel `panel`'s centroid (on its fitted patch), m.
    pub fn surface_point(&self, panel: usize) -> Option<Vec3> {
        self.geometry.patches.get(panel).map(|p| p.point(0.0, 0.0))
    }

    /// The outward unit normal of the (fitted) surface there.
    pub fn surface_normal(&self, panel: usize) -> Option<Vec3> {
        self.geometry.patches.get(panel).map(|p| p.frame(0.0, 0.0).2)
    }

    /// Surface velocity relative to the body at [`Self::surface_point`] of panel `panel`, m/s
    /// (tangent to the fitted surface); `None` when out of range.
    pub fn surface_velocity(&self, panel: usize) -> Option<Vec3> {
        self.surface.get(panel).copied()
    }

    /// All surface velocities over the centroids, m/s.
    pub fn surface_velocities(&self) -> &[Vec3] {
        &self.surface
    }

    /// Pressure coefficient at [`Self::surface_point`] of panel `panel`, Cp = 1 − |u|²/|u∞|²
    /// with the local onset speed there (module docs); `None` when out of range or where the
    /// onset flow vanishes.
    pub fn cp(&self, panel: usize) -> Option<f64> {
        let q = self.surface_point(panel)?;
        cp_of(self.surface[panel], self.onset(q))
    }

    /// p − p∞ at [`Self::surface_point`] of panel `panel`, Pa, for fluid density `density`
    /// kg/m³: ½ρ(|u∞|² − |u|²).
    pub fn pressure(&self, panel: usize, density: f64) -> Option<f64> {
        let q = self.surface_point(panel)?;
        Some(0.5 * density * (self.onset(q).norm_squared() - self.surface[panel].norm_squared()))
    }

    /// The panel nearest to `point` and the closest point on it, m.
    pub fn nearest_panel(&self, point: Vec3) -> Option<(usize, Vec3)> {
        let mut stack = Vec::with_capacity(64);
        self.geometry.tree.nearest(&self.geometry.panels, point, f64::INFINITY, &mut stack).map(|(k, q, _)| (k, q))
    }

    /// The surface point nearest `point` (on the fitted patch of the nearest panel) and the
    /// surface velocity there, m and m/s.
    pub fn surface_velocity_at(&self, point: Vec3) -> Option<(Vec3, Vec3)> {
        let (k, q) = self.nearest_panel(point)?;
        let patch = &self.geometry.patches[k];
        let (x, y) = patch.coordinates(q);
        let s = patch.point(x, y);
        let (_, _, normal) = patch.frame(x, y);
        let onset = self.onset(s);
        Some((s, onset - normal * normal.dot(&onset) + patch.gradient(&self.potential[k], x, y)))
    }

    /// Pressure coefficient at the surface point nearest `point`, 1 − |u|²/|u∞|² with the local
    /// onset speed there.
    pub fn cp_at(&self, point: Vec3) -> Option<f64> {
        let (s, u) = self.surface_velocity_at(point)?;
        cp_of(u, self.onset(s))
    }

    /// Pressure coefficient at a field point off the body, 1 − |u|²/|u∞|² ([`Self::velocity`]).
    pub fn cp_field(&self, point: Vec3) -> Option<f64> {
        cp_of(self.velocity(point), self.onset(point))
    }
}

fn cp_of(u: Vec3, onset: Vec3) -> Option<f64> {
    let u2 = onset.norm_squared();
    (u2 > 0.0 && u2.is_finite()).then(|| 1.0 - u.norm_squared() / u2)
}
