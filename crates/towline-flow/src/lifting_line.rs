//! Lift of the sail and the stern fins at incidence (docs/flow.md, issue 4 item 1): Weissinger's
//! extended lifting line (Katz & Plotkin, *Low-Speed Aerodynamics*, §12.3; the "3/4-chord
//! rule"), one horseshoe vortex per spanwise strip on the surface's quarter-chord line, trailing
//! vortices shed downstream along the local onset flow, and the hull as a circular cylinder whose
//! image system keeps the vortices' flow out of it (slender-body theory: a streamwise vortex at
//! radius r has an image of opposite strength at a²/r on the same ray; Nielsen, *Missile
//! Aerodynamics*, 1960, ch. 5).
//!
//! The source panels ([`crate::panel`]) give the thickness and incidence flow of hull and
//! appendages without circulation; this module adds the circulation the Kutta condition asks
//! for, and with it the tip vortices that stream over the hull behind the sail and fins. The
//! strip strengths follow from zero normal velocity at each strip's 3/4-chord control point,
//! the onset there including the hull's cross-flow upwash ([`cylinder_onset`]). Deflected
//! control surfaces (all-moving rudders, as in docs/manoeuvring.md) rotate the control-point
//! normal about the span (the linearised thin-wing condition).
//!
//! Simplifications, stated: the trailing vortices are straight and frozen (no roll-up, no
//! decay); their images run along the hull axis and end at the stern, where the hull ends.

use crate::vortex::{segment_velocity, semi_infinite_velocity, FilamentSet};
use towline_core::Vec3;

/// A trapezoidal lifting surface in its mean plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Planform {
    /// A name for reports ("sail", "upper rudder", ...).
    pub name: &'static str,
    /// Leading and trailing edge at the root, m (body frame).
    pub root: (Vec3, Vec3),
    /// Leading and trailing edge at the tip, m.
    pub tip: (Vec3, Vec3),
    /// Unit normal of the undeflected mean plane.
    pub normal: Vec3,
    /// Deflection about the span axis (root → tip), rad, right-handed.
    pub deflection: f64,
    /// Spanwise strips.
    pub strips: usize,
}

impl Planform {
    /// Unit span direction, root to tip (along the quarter-chord line).
    pub fn span_direction(&self) -> Vec3 {
        (self.quarter_chord(1.0) - self.quarter_chord(0.0)).normalize()
    }

    /// Area of the planform, m².
    pub fn area(&self) -> f64 {
        let c0 = (self.root.1 - self.root.0).norm();
        let c1 = (self.tip.1 - self.tip.0).norm();
        0.5 * (c0 + c1) * (self.quarter_chord(1.0) - self.quarter_chord(0.0)).norm()
    }

    fn edge(&self, eta: f64) -> (Vec3, Vec3) {
        (self.root.0.lerp(&self.tip.0, eta), self.root.1.lerp(&self.tip.1, eta))
    }

    fn quarter_chord(&self, eta: f64) -> Vec3 {
        let (le, te) = self.edge(eta);
        le + 0.25 * (te - le)
    }

    /// Spanwise node positions η ∈ [0, 1], cosine-spaced (dense at root and tip).
    fn nodes(&self) -> Vec<f64> {
        let n = self.strips.max(1);
        (0..=n).map(|k| 0.5 * (1.0 - (std::f64::consts::PI * k as f64 / n as f64).cos())).collect()
    }

    /// The control-point normal, deflection included (Rodrigues' rotation about the span).
    fn deflected_normal(&self) -> Vec3 {
        let k = self.span_direction();
        let n = self.normal;
        n * self.deflection.cos() + k.cross(&n) * self.deflection.sin() + k * k.dot(&n) * (1.0 - self.deflection.cos())
    }
}

/// The hull as a body of revolution about the body x axis, for the image system.
#[derive(Debug, Clone, Copy)]
pub struct ImageBody {
    /// Hull radius at body-frame x, m (0 outside the hull).
    pub radius: fn(f64) -> f64,
    /// Body-frame x of the stern, where images end, m.
    pub stern_x: f64,
}

impl ImageBody {
    /// The image of `p` in the hull: the point at radius a²/r on the same ray from the axis.
    fn image(&self, p: &Vec3) -> Option<Vec3> {
        let a = (self.radius)(p.x);
        let r = (p.y * p.y + p.z * p.z).sqrt();
        // Points inside the hull (r < a) have no image: they are the hull's own business.
        (a > 0.0 && r >= a * (1.0 - 1e-9)).then(|| {
            let f = a * a / (r * r);
            Vec3::new(p.x, p.y * f, p.z * f)
        })
    }
}

/// The onset flow about an infinite circular cylinder of radius `a` on the x axis: `u` (the
/// undisturbed flow at `p`) with its cross-flow part, radial u_r and tangential u_t about the
/// axis, turned into u_r (1 − a²/r²) and u_t (1 + a²/r²) (the potential flow of a cylinder in
/// cross-flow).
pub fn cylinder_onset(u: &Vec3, p: &Vec3, a: f64) -> Vec3 {
    let r = (p.y * p.y + p.z * p.z).sqrt();
    if r < 1e-12 || a <= 0.0 {
        return *u;
    }
    let er = Vec3::new(0.0, p.y / r, p.z / r);
    let et = Vec3::x().cross(&er);
    // On or inside the surface, the surface value: no radial flow, twice the tangential one.
    let q = (a * a / (r * r)).min(1.0);
    Vec3::new(u.x, 0.0, 0.0) + er * (u.dot(&er) * (1.0 - q)) + et * (u.dot(&et) * (1.0 + q))
}

/// One spanwise strip's share of the surface load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripLoad {
    /// Circulation summed over the chordwise panels, m²/s.
    pub gamma: f64,
    /// Force on the strip (Kutta–Joukowski, ρ Γ u × l on each bound segment), N, body frame.
    pub force: Vec3,
}

/// A straight vortex filament, finite or running to infinity.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Filament {
    Segment(Vec3, Vec3, f64),
    SemiInfinite(Vec3, Vec3, f64),
}

impl Filament {
    #[inline]
    fn velocity(&self, core: f64, p: &Vec3) -> Vec3 {
        match self {
            Self::Segment(a, b, g) => segment_velocity(a, b, *g, core, p),
            Self::SemiInfinite(a, d, g) => semi_infinite_velocity(a, d, *g, core, p),
        }
    }
}

/// Core radius of the "ideal" filaments of the solve, m: far below any panel size, it only
/// makes a segment's own midpoint (on its line up to rounding) see no velocity from it.
const IDEAL_CORE: f64 = 1e-7;

/// Length of one piece of a trailing line over the hull, m.
const PIECE: f64 = 0.25;
/// Most pieces of one trailing line.
const MAX_PIECES: usize = 40;

/// Where a trailing vortex goes from a trailing-edge point: over the hull, a polyline along the
/// streamline of the hull's cross-flow (axial onset plus [`cylinder_onset`]), which keeps a
/// root vortex on the surface over its image; behind the stern (or for a wing alone), straight
/// along the onset.
#[derive(Debug, Clone)]
struct TrailingPath {
    points: Vec<Vec3>,
    direction: Vec3,
}

impl TrailingPath {
    fn trace(te: &Vec3, onset: &dyn Fn(&Vec3) -> Vec3, image: Option<&ImageBody>) -> Self {
        let unit = |u: Vec3| if u.norm() > 1e-12 { u.normalize() } else { -Vec3::x() };
        let mut points = vec![*te];
        if let Some(b) = image {
            let mut p = *te;
            while p.x > b.stern_x && points.len() <= MAX_PIECES {
                let a = (b.radius)(p.x);
                let v = unit(cylinder_onset(&onset(&p), &p, a));
                if v.x > -1e-3 {
                    break;
                }
                let mut next = p + v * PIECE;
                if next.x < b.stern_x {
                    next = p + v * ((p.x - b.stern_x) / -v.x);
                }
                points.push(next);
                p = next;
            }
        }
        let last = *points.last().unwrap_or(te);
        Self { points, direction: unit(onset(&last)) }
    }
}

/// The filaments of a lifting line through `nodes` with strip circulations `gamma` (one fewer
/// than nodes): bound segments, and trailing lines of strength Γ_{j−1} − Γ_j (Helmholtz) from
/// each node along the chord to its trailing-edge point, then along that point's
/// [`TrailingPath`] (so that a panel's legs never pass over the panels behind it); with a hull,
/// their images of opposite strength through the images of the lines' points, to the stern.
fn lifting_line_filaments(nodes: &[Vec3], paths: &[&TrailingPath], gamma: &[f64], image: Option<&ImageBody>, out: &mut Vec<Filament>) {
    let m = gamma.len();
    let img = |p: &Vec3| image.and_then(|b| b.image(p));
    for j in 0..m {
        out.push(Filament::Segment(nodes[j], nodes[j + 1], gamma[j]));
        if let (Some(a0), Some(a1)) = (img(&nodes[j]), img(&nodes[j + 1])) {
            out.push(Filament::Segment(a0, a1, -gamma[j]));
        }
    }
    for (j, (q, path)) in nodes.iter().zip(paths).enumerate() {
        let before = if j > 0 { gamma[j - 1] } else { 0.0 };
        let here = if j < m { gamma[j] } else { 0.0 };
        let strength = before - here;
        if strength == 0.0 {
            continue;
        }
        let mut prev = *q;
        for p in &path.points {
            if *p != prev {
                out.push(Filament::Segment(prev, *p, strength));
                if let (Some(a0), Some(a1)) = (img(&prev), img(p)) {
                    out.push(Filament::Segment(a0, a1, -strength));
                }
            }
            prev = *p;
        }
        out.push(Filament::SemiInfinite(prev, path.direction, strength));
    }
}

/// The solved lifting surfaces: vortex filaments whose flow is added to the potential flow.
#[derive(Debug, Clone)]
pub struct LiftingLines {
    /// The surfaces.
    pub planforms: Vec<Planform>,
    /// Strip loads, surface by surface.
    pub loads: Vec<Vec<StripLoad>>,
    /// The far field: each surface lumped into one lifting line on its quarter chord.
    filaments: FilamentSet,
}

impl LiftingLines {
    /// Solves for the circulations by the vortex-lattice method (Katz & Plotkin §12.3): each
    /// surface in `rows` chordwise × `strips` spanwise panels, a horseshoe on each panel's
    /// quarter chord, zero normal velocity at its three-quarter chord.
    ///
    /// `onset(p)` is the flow the surfaces would see without their own circulation (the onset
    /// −V − Ω × x with the hull's upwash, [`cylinder_onset`]), `image` the hull for the image
    /// system (None for a wing alone), `density` in kg/m³, `core` the vortex core radius in m
    /// of the flow field the filaments induce (the solve itself uses ideal filaments). For the flow field the chordwise panels are lumped into one line on the quarter chord
    /// (the same trailing vorticity).
    pub fn solve(
        planforms: Vec<Planform>,
        rows: usize,
        onset: &dyn Fn(&Vec3) -> Vec3,
        image: Option<ImageBody>,
        density: f64,
        core: f64,
    ) -> Self {
        let rows = rows.max(1);
        // Trailing paths from each span node's trailing-edge point, surface by surface.
        let paths: Vec<Vec<TrailingPath>> = planforms
            .iter()
            .map(|p| p.nodes().iter().map(|&e| TrailingPath::trace(&p.edge(e).1, onset, image.as_ref())).collect())
            .collect();
        // Panel (surface, row, strip) → its bound nodes, control point and normal.
        struct Panel<'a> {
            surface: usize,
            strip: usize,
            nodes: [Vec3; 2],
            paths: [&'a TrailingPath; 2],
            control: Vec3,
            normal: Vec3,
        }
        let mut panels = Vec::new();
        for (s, p) in planforms.iter().enumerate() {
            let eta = p.nodes();
            let normal = p.deflected_normal();
            for i in 0..rows {
                let at = |e: f64, f: f64| {
                    let (le, te) = p.edge(e);
                    le + (te - le) * ((i as f64 + f) / rows as f64)
                };
                for j in 0..eta.len() - 1 {
                    panels.push(Panel {
                        surface: s,
                        strip: j,
                        nodes: [at(eta[j], 0.25), at(eta[j + 1], 0.25)],
                        paths: [&paths[s][j], &paths[s][j + 1]],
                        control: at(0.5 * (eta[j] + eta[j + 1]), 0.75),
                        normal,
                    });
                }
            }
        }
        let n = panels.len();
        let mut a = nalgebra::DMatrix::<f64>::zeros(n, n);
        let mut rhs = nalgebra::DVector::<f64>::zeros(n);
        let mut scratch = Vec::new();
        for (k, pk) in panels.iter().enumerate() {
            scratch.clear();
            lifting_line_filaments(&pk.nodes, &pk.paths, &[1.0], image.as_ref(), &mut scratch);
            for (i, pi) in panels.iter().enumerate() {
                // Without the core: the lattice's own spacing near the tips is finer than a
                // vortex core, and a cored influence would under-count the induced downwash.
                a[(i, k)] = scratch.iter().fold(Vec3::zeros(), |acc, f| acc + f.velocity(IDEAL_CORE, &pi.control)).dot(&pi.normal);
            }
        }
        for (i, pi) in panels.iter().enumerate() {
            rhs[i] = -onset(&pi.control).dot(&pi.normal);
        }
        let gamma = a.lu().solve(&rhs).unwrap_or_else(|| nalgebra::DVector::zeros(n));
        // The whole lattice, for the loads.
        let mut lattice = Vec::new();
        for (k, pk) in panels.iter().enumerate() {
            lifting_line_filaments(&pk.nodes, &pk.paths, &[gamma[k]], image.as_ref(), &mut lattice);
        }
        let mut loads: Vec<Vec<StripLoad>> =
            planforms.iter().map(|p| vec![StripLoad { gamma: 0.0, force: Vec3::zeros() }; p.strips.max(1)]).collect();
        for (k, pk) in panels.iter().enumerate() {
            let mid = 0.5 * (pk.nodes[0] + pk.nodes[1]);
            let induced = lattice.iter().fold(Vec3::zeros(), |acc, f| acc + f.velocity(IDEAL_CORE, &mid));
            let u = onset(&mid) + induced;
            let load = &mut loads[pk.surface][pk.strip];
            load.gamma += gamma[k];
            load.force += u.cross(&(pk.nodes[1] - pk.nodes[0])) * (density * gamma[k]);
        }
        let mut filaments = Vec::new();
        let strongest = loads.iter().flatten().fold(0.0f64, |m, l| m.max(l.gamma.abs()));
        for (s, p) in planforms.iter().enumerate() {
            // A surface edge-on to the flow carries only round-off: leave its lines out.
            if loads[s].iter().all(|l| l.gamma.abs() <= 1e-6 * strongest) {
                continue;
            }
            let nodes: Vec<Vec3> = p.nodes().iter().map(|&e| p.quarter_chord(e)).collect();
            let surface_paths: Vec<&TrailingPath> = paths[s].iter().collect();
            let g: Vec<f64> = loads[s].iter().map(|l| l.gamma).collect();
            lifting_line_filaments(&nodes, &surface_paths, &g, image.as_ref(), &mut filaments);
        }
        let filaments = FilamentSet::new(
            filaments.iter().map(|f| match *f {
                Filament::Segment(a, b, g) => (a, Some(b), Vec3::zeros(), g),
                Filament::SemiInfinite(a, d, g) => (a, None, d, g),
            }),
            core,
        );
        Self { planforms, loads, filaments }
    }

    /// Total force on surface `s`, N, body frame.
    pub fn force(&self, s: usize) -> Vec3 {
        self.loads[s].iter().fold(Vec3::zeros(), |acc, l| acc + l.force)
    }

    /// Largest strip circulation magnitude, m²/s.
    pub fn max_circulation(&self) -> f64 {
        self.loads.iter().flatten().fold(0.0f64, |m, l| m.max(l.gamma.abs()))
    }

    /// Velocity induced at `p` by the lumped lines and their images, m/s.
    pub fn velocity(&self, p: &Vec3) -> Vec3 {
        self.filaments.velocity(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat rectangular wing of aspect ratio `ar` and unit chord in the x–y plane (span along
    /// y, centred), flow along −x at angle of attack `alpha` (rad): its lift coefficient.
    fn rectangular_wing_lift(ar: f64, alpha: f64, strips: usize) -> f64 {
        let half = 0.5 * ar;
        let wing = Planform {
            name: "wing",
            root: (Vec3::new(0.0, -half, 0.0), Vec3::new(-1.0, -half, 0.0)),
            tip: (Vec3::new(0.0, half, 0.0), Vec3::new(-1.0, half, 0.0)),
            normal: Vec3::z(),
            deflection: 0.0,
            strips,
        };
        let u = Vec3::new(-alpha.cos(), 0.0, alpha.sin());
        let s = wing.area();
        let sys = LiftingLines::solve(vec![wing], 8, &|_| u, None, 1.0, 0.0);
        sys.force(0).z / (0.5 * s)
    }

    /// Helmbold's low-aspect-ratio lift slope, 2πA / (2 + √(A² + 4)), per rad.
    fn helmbold(ar: f64) -> f64 {
        2.0 * std::f64::consts::PI * ar / (2.0 + (ar * ar + 4.0).sqrt())
    }

    #[test]
    fn rectangular_wing_lift_slope_matches_helmbold_at_low_aspect_ratio() {
        let alpha = 2f64.to_radians();
        for ar in [1.0, 2.0, 4.0] {
            let cla = rectangular_wing_lift(ar, alpha, 24) / alpha;
            let rel = cla / helmbold(ar) - 1.0;
            println!("AR {ar}: C_Lα {cla:.4} vs Helmbold {:.4} ({:+.2}%)", helmbold(ar), 100.0 * rel);
            assert!(rel.abs() < 0.05, "AR {ar}: {cla} vs {}", helmbold(ar));
        }
    }

    #[test]
    fn a_long_wing_tends_to_the_two_dimensional_lift_slope() {
        let alpha = 1f64.to_radians();
        let cla = rectangular_wing_lift(60.0, alpha, 80) / alpha;
        // Prandtl's lifting line: 2π A/(A + 2) for the elliptic load, which a rectangle of this
        // aspect ratio approaches within a few per cent (Glauert's τ).
        let prandtl = 2.0 * std::f64::consts::PI * 60.0 / 62.0;
        println!("AR 60: C_Lα {cla:.4} vs Prandtl {prandtl:.4}");
        assert!((cla / prandtl - 1.0).abs() < 0.03, "{cla} vs {prandtl}");
    }

    #[test]
    fn the_cylinder_onset_doubles_the_cross_flow_on_the_surface_and_stops_radial_flow() {
        let u = Vec3::new(-4.0, 0.3, 0.0);
        let top = cylinder_onset(&u, &Vec3::new(-1.0, 0.0, 0.25 + 1e-12), 0.25);
        assert!((top - Vec3::new(-4.0, 0.6, 0.0)).norm() < 1e-9, "{top}");
        let side = cylinder_onset(&u, &Vec3::new(-1.0, 0.25 + 1e-12, 0.0), 0.25);
        assert!(side.y.abs() < 1e-9 && side.z.abs() < 1e-12, "{side}");
    }

    #[test]
    fn the_image_system_keeps_the_vortex_flow_off_the_hull() {
        // A fin on a long cylinder of radius 0.25 at incidence: the filaments' normal velocity
        // on the cylinder surface far from the fin root is small against their tangential one.
        fn radius(x: f64) -> f64 {
            if (-6.0..=0.0).contains(&x) {
                0.25
            } else {
                0.0
            }
        }
        let fin = Planform {
            name: "fin",
            root: (Vec3::new(-2.0, 0.0, 0.25), Vec3::new(-2.4, 0.0, 0.25)),
            tip: (Vec3::new(-2.0, 0.0, 0.5), Vec3::new(-2.4, 0.0, 0.5)),
            normal: Vec3::y(),
            deflection: 0.0,
            strips: 12,
        };
        let u = Vec3::new(-4.0, 0.2, 0.0);
        let sys =
            LiftingLines::solve(vec![fin], 4, &|p| cylinder_onset(&u, p, 0.25), Some(ImageBody { radius, stern_x: -6.0 }), 1000.0, 0.0);
        let (mut radial, mut total) = (0.0f64, 0.0f64);
        for k in 0..36 {
            let th = std::f64::consts::TAU * (k as f64 + 0.5) / 36.0;
            let er = Vec3::new(0.0, th.sin(), th.cos());
            let p = Vec3::new(-4.0, 0.0, 0.0) + er * 0.25;
            let v = sys.velocity(&p);
            radial = radial.max(v.dot(&er).abs());
            total = total.max(v.norm());
        }
        println!("behind the fin on the hull: max radial {radial:.4} m/s, max speed {total:.4} m/s");
        assert!(total > 0.01 && radial < 0.02 * total, "{radial} vs {total}");
    }
}
