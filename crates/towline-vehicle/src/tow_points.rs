//! The twelve tow points of the paper's Table 2 as presets `paper-1` … `paper-12` (docs/theory.md).
//!
//! The paper gives them in a frame with its origin at the sail's trailing edge where it meets
//! the hull top, x forward, z up. In the body frame S (origin at the nose, x forward) a paper
//! point (xp, yp, zp) is (xp − 1.293, yp, zp + 0.254). Point 11 is printed as (1.96, 0, 0),
//! ahead of the bow; docs/theory.md reads it as (−1.96, 0, 0), between points 10 and 12.

use towline_core::surface::Surface;
use towline_core::Vec3;

/// Offset from the paper's Table 2 frame to the body frame S, m.
pub const PAPER_FRAME_OFFSET: [f64; 3] = [-1.293, 0.0, 0.254];

/// The paper's Table 2 points in its own frame, m (point 11 corrected per docs/theory.md).
pub const PAPER_TABLE2: [[f64; 3]; 12] = [
    [0.3, 0.0, 0.2],
    [0.2, 0.0, 0.2],
    [0.1, 0.0, 0.2],
    [0.0, 0.0, 0.2],
    [0.0, 0.0, 0.1],
    [0.0, 0.0, 0.0],
    [-0.5, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [-1.5, 0.0, 0.0],
    [-1.9, 0.0, 0.0],
    [-1.96, 0.0, 0.0],
    [-2.0, 0.0, 0.0],
];

/// The body-frame position of preset `paper-<number>` (1 ≤ number ≤ 12), m.
pub fn paper_point(number: usize) -> Option<Vec3> {
    let p = PAPER_TABLE2.get(number.checked_sub(1)?)?;
    Some(Vec3::new(p[0] + PAPER_FRAME_OFFSET[0], p[1] + PAPER_FRAME_OFFSET[1], p[2] + PAPER_FRAME_OFFSET[2]))
}

/// Parses a preset name such as `"paper-6"`.
pub fn preset(name: &str) -> Option<Vec3> {
    name.strip_prefix("paper-")?.parse().ok().and_then(paper_point)
}

/// A tow point checked against the vehicle's surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Placement {
    /// The tow point used, body frame, m.
    pub point: Vec3,
    /// How far a paper preset inside the sail was lifted onto its top, m (0 otherwise).
    pub lifted: f64,
}

/// A tow point that lies inside the vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct InsideVehicle {
    /// How deep inside, m.
    pub depth: f64,
}

impl std::fmt::Display for InsideVehicle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "lies {:.4} m inside the vehicle surface; a tow point must be on or outside the vehicle", self.depth)
    }
}

/// Checks tow point `point` (written as `label`) against `surface`. A point outside or on the
/// surface (within 1 µm) is used as it is. The paper's points 1–3 lie 18–22 mm below the top
/// of the Groves sail (the paper's sail is evidently a little lower): a `paper-*` preset inside
/// the vehicle is lifted straight up onto its surface, and [`Placement::lifted`] says by how
/// much. Any other point inside is an error.
pub fn place(surface: &dyn Surface, label: &str, point: Vec3) -> Result<Placement, InsideVehicle> {
    let d = surface.query(&point).distance;
    // (A distance that overflowed belongs to a point far outside.)
    if d >= -1e-6 || !d.is_finite() {
        return Ok(Placement { point, lifted: 0.0 });
    }
    if !label.starts_with("paper-") {
        return Err(InsideVehicle { depth: -d });
    }
    // Bisection on the height: inside at `lo`, outside at `hi`.
    let (mut lo, mut hi) = (point.z, point.z + 0.1);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if surface.query(&Vec3::new(point.x, point.y, mid)).distance < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(Placement { point: Vec3::new(point.x, point.y, hi), lifted: hi - point.z })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_follow_the_spec_transform() {
        let p6 = preset("paper-6").unwrap();
        assert!((p6 - Vec3::new(-1.293, 0.0, 0.254)).norm() < 1e-12);
        let p11 = preset("paper-11").unwrap();
        assert!((p11 - Vec3::new(-3.253, 0.0, 0.254)).norm() < 1e-12);
        assert!(preset("paper-0").is_none() && preset("paper-13").is_none() && preset("bow").is_none());
    }

    #[test]
    fn paper_points_inside_the_sail_are_lifted_onto_it_and_others_inside_are_refused() {
        let sail = crate::vehicle::VehicleModel::SuboffAff8.surface().unwrap();
        for k in 1..=3 {
            let p = place(sail.as_ref(), &format!("paper-{k}"), paper_point(k).unwrap()).unwrap();
            assert!(p.lifted > 0.015 && p.lifted < 0.025, "paper-{k}: {}", p.lifted);
            assert!(sail.query(&p.point).distance.abs() < 1e-6);
        }
        let p6 = place(sail.as_ref(), "paper-6", paper_point(6).unwrap()).unwrap();
        assert_eq!(p6.lifted, 0.0);
        let e = place(sail.as_ref(), "[-1.0, 0, 0]", Vec3::new(-1.0, 0.0, 0.0)).unwrap_err();
        assert!((e.depth - 0.254).abs() < 0.01, "{e}");
    }
}
