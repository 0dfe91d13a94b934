//! Lines behind the sail (docs/flow.md "Lines behind the sail"): the velocity relative to the
//! body and its vorticity along straight lines aft of the sail at several heights above the hull
//! top, the numbers behind Gu & Wang's Fig. 11 (`towline flow lines`).

use crate::flow_query::RelativeFlow;
use std::fmt::Write as _;
use towline_core::Vec3;
use towline_io::output::{lines_svg, Line, FLOW_LINES_HEADER};
use towline_vehicle::geometry::suboff::{hull, sail};

/// Straight lines along −x in the centreplane (or at `y`), at heights above the hull's top.
#[derive(Debug, Clone, PartialEq)]
pub struct LineSet {
    /// Heights above the hull's top (z = R_max = 0.254 m), m.
    pub heights: Vec<f64>,
    /// Body-frame x where the lines start, m (default: the sail's trailing edge, −1.293 m).
    pub x_start: f64,
    /// Body-frame x where they end, m (default 1.5 m aft of the start).
    pub x_end: f64,
    /// Points per line (default 301: 5 mm apart over the default 1.5 m).
    pub points: usize,
    /// Body-frame y of the lines, m (default 0, the centreplane).
    pub y: f64,
    /// Half-width of the central differences of the vorticity, m (default 0.01: a third of the
    /// built-in model's 3 cm grid cell, so the differences see the gridded field's own slope).
    pub step: f64,
}

impl Default for LineSet {
    /// Six lines: five through the sail's span (3, 6, 10, 15 and 20 cm above the hull top; the
    /// sail stands 0.206 m tall) and one 10 cm above its top, from its trailing edge 1.5 m aft.
    fn default() -> Self {
        Self {
            heights: vec![0.03, 0.06, 0.10, 0.15, 0.20, 0.30],
            x_start: -sail::TRAILING_EDGE,
            x_end: -sail::TRAILING_EDGE - 1.5,
            points: 301,
            y: 0.0,
            step: 0.01,
        }
    }
}

/// Most points `flow lines` samples.
pub const MAX_LINE_POINTS: usize = 1_000_000;

impl LineSet {
    /// The default set with the parts given replaced — `heights` (m above the hull top),
    /// `from` (the start, keeping the default length), `to` (the end), `points` per line — and
    /// checked ([`Self::check`]).
    pub fn with(heights: Option<Vec<f64>>, from: Option<f64>, to: Option<f64>, points: Option<usize>) -> Result<Self, String> {
        let mut set = Self::default();
        if let Some(h) = heights {
            set.heights = h;
        }
        if let Some(x) = from {
            set.x_end = x + (set.x_end - set.x_start);
            set.x_start = x;
        }
        if let Some(x) = to {
            set.x_end = x;
        }
        if let Some(n) = points {
            set.points = n;
        }
        set.check()?;
        Ok(set)
    }

    /// Checks the set: at least one finite height, at least two points per line and at most
    /// [`MAX_LINE_POINTS`] in all, a positive step, finite ends that differ.
    pub fn check(&self) -> Result<(), String> {
        if self.heights.is_empty() || self.heights.iter().any(|h| !h.is_finite()) {
            return Err(format!("heights {:?}: give at least one finite height above the hull top, m", self.heights));
        }
        if self.points < 2 || self.points.saturating_mul(self.heights.len()) > MAX_LINE_POINTS {
            return Err(format!("{} points per line: at least 2, and at most {MAX_LINE_POINTS} in all", self.points));
        }
        if !(self.step.is_finite() && self.step > 0.0) {
            return Err(format!("step {}: must be a positive length, m", self.step));
        }
        if !(self.x_start.is_finite() && self.x_end.is_finite() && self.y.is_finite()) || self.x_start == self.x_end {
            return Err(format!("x from {} to {} at y = {}: finite, and the ends must differ", self.x_start, self.x_end, self.y));
        }
        Ok(())
    }

    /// The body-frame point `k` of line `line`.
    pub fn point(&self, line: usize, k: usize) -> Vec3 {
        let f = k as f64 / (self.points - 1) as f64;
        Vec3::new(self.x_start + f * (self.x_end - self.x_start), self.y, hull::R_MAX + self.heights[line])
    }
}

/// One point of a line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinePoint {
    /// Index of the line (in the order of the heights).
    pub line: usize,
    /// Its height above the hull top, m.
    pub height: f64,
    /// The point, body frame, m.
    pub point: Vec3,
    /// Velocity relative to the body, body frame, m/s.
    pub velocity: Vec3,
    /// Vorticity of the relative velocity, ∇ × u by central differences, 1/s (the absolute
    /// vorticity is this plus twice the body's angular velocity, docs/flow.md).
    pub vorticity: Vec3,
}

/// Samples `flow` along every line of `set` (checked first).
pub fn sample_lines(flow: &RelativeFlow, set: &LineSet) -> Result<Vec<LinePoint>, String> {
    set.check()?;
    let h = set.step;
    let u = |p: Vec3| flow.at(&p).0;
    let mut out = Vec::with_capacity(set.points * set.heights.len());
    for (line, &height) in set.heights.iter().enumerate() {
        for k in 0..set.points {
            let p = set.point(line, k);
            let d = |axis: usize| {
                let mut e = Vec3::zeros();
                e[axis] = h;
                (u(p + e) - u(p - e)) / (2.0 * h)
            };
            let (dx, dy, dz) = (d(0), d(1), d(2));
            let vorticity = Vec3::new(dy.z - dz.y, dz.x - dx.z, dx.y - dy.x);
            out.push(LinePoint { line, height, point: p, velocity: u(p), vorticity });
        }
    }
    Ok(out)
}

/// The CSV text of sampled lines (header [`FLOW_LINES_HEADER`]).
pub fn lines_csv(points: &[LinePoint]) -> String {
    let mut t = String::from(FLOW_LINES_HEADER);
    for q in points {
        let (p, u, w) = (q.point, q.velocity, q.vorticity);
        let _ = writeln!(t, "{},{},{},{},{},{},{},{},{},{},{},{}", q.line, q.height, p.x, p.y, p.z, u.x, u.y, u.z, w.x, w.y, w.z, w.norm());
    }
    t
}

/// The vorticity magnitude and the streamwise velocity deficit along each line, as SVG, against
/// the distance aft of the lines' start.
pub fn lines_plot(title: &str, points: &[LinePoint], speed: f64) -> Result<String, String> {
    let lines = points.iter().map(|p| p.line).max().map_or(0, |m| m + 1);
    let Some(start) = points.first().map(|p| p.point.x) else {
        return Err("nothing to plot".into());
    };
    let of = |f: &dyn Fn(&LinePoint) -> f64| -> Vec<Line> {
        (0..lines)
            .map(|l| {
                let pts: Vec<&LinePoint> = points.iter().filter(|p| p.line == l).collect();
                let label = pts.first().map_or(String::new(), |p| format!("{:.0} cm above the hull", 100.0 * p.height));
                (label, pts.iter().map(|p| ((start - p.point.x).abs(), f(p))).collect())
            })
            .collect()
    };
    let u = speed.max(1e-9);
    let panels = vec![
        ("vorticity magnitude (1/s)".to_string(), of(&|p| p.vorticity.norm())),
        ("streamwise speed |u|/U".to_string(), of(&|p| p.velocity.norm() / u)),
    ];
    lines_svg(title, "distance aft of the lines' start (m)", &panels)
}
