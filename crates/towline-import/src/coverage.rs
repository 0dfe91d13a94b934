//! Whether data points can cover a volume at all. A velocity field is sampled in 3D; data that
//! are one point, a few points, or points on a line or a plane (a CSV of one probe, a slice
//! exported as a "volume", a grid whose spacing is zero along an axis) have every sample outside
//! them, so that the run would silently see the fallback free stream everywhere. Such data are
//! rejected on load, saying why:
//!
//! - fewer than four distinct points (`1 distinct point`, `all 50 points are the same`);
//! - a bounding box without extent in some direction, relative to the largest extent
//!   (`the points span no volume: extent in z is 0`);
//! - all points on one line or in one (possibly oblique) plane, from the principal axes of the
//!   points' spread.
//!
//! Coordinates beyond ±[`MAX_COORDINATE`] are rejected too: the geometry (areas, volumes,
//! squared distances) would overflow to infinity.

use nalgebra::{Matrix3, SymmetricEigen};
use towline_core::Vec3;

/// Relative size (to the largest extent) below which an extent is zero.
const FLAT: f64 = 1e-9;
/// Relative spread (to the largest principal spread) below which a principal spread is zero:
/// above the round-off of the eigenvalues (whose square roots these are), far below any real
/// domain's aspect ratio.
const THIN: f64 = 1e-6;

/// The largest coordinate magnitude accepted, m (in the file's units): cubes of coordinates stay
/// finite.
pub const MAX_COORDINATE: f64 = 1e100;

/// Checks that the finite `points` span a volume (see the module documentation); `what` names
/// them in the message (`"point cloud"`, `"mesh"`). Returns what is wrong.
pub fn check_volume(points: &[Vec3], what: &str) -> Result<(), String> {
    let n = points.len();
    if n == 0 {
        return Err(format!("{what}: no points"));
    }
    if let Some((i, p)) = points.iter().enumerate().find(|(_, p)| p.iter().any(|c| c.abs() > MAX_COORDINATE)) {
        return Err(format!(
            "{what}: point {i} at ({:e}, {:e}, {:e}) has a coordinate beyond ±{MAX_COORDINATE:e}: the geometry would overflow",
            p.x, p.y, p.z
        ));
    }
    // Up to four distinct points: enough to tell the degenerate cases apart.
    let same = |a: &Vec3, b: &Vec3| a.iter().zip(b.iter()).all(|(x, y)| x == y);
    let mut distinct: Vec<Vec3> = Vec::with_capacity(4);
    for p in points {
        if !distinct.iter().any(|q| same(p, q)) {
            distinct.push(*p);
            if distinct.len() == 4 {
                break;
            }
        }
    }
    let need = "a volume needs at least 4 points not in one plane";
    match distinct.len() {
        1 if n == 1 => {
            let p = points[0];
            return Err(format!("{what}: 1 distinct point ({}, {}, {}); {need}", p.x, p.y, p.z));
        }
        1 => {
            let p = points[0];
            return Err(format!("{what}: all {n} points are the same ({}, {}, {}): 1 distinct point; {need}", p.x, p.y, p.z));
        }
        k @ (2 | 3) => return Err(format!("{what}: the {n} points are only {k} distinct points; {need}")),
        _ => {}
    }
    let mut lo = points[0];
    let mut hi = points[0];
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let ext = hi - lo;
    let size = ext.max();
    let names = ["x", "y", "z"];
    if let Some(k) = (0..3).find(|&k| ext[k] <= FLAT * size) {
        let others: Vec<String> = (0..3).filter(|&j| j != k).map(|j| format!("{} {}", names[j], ext[j])).collect();
        return Err(format!(
            "{what}: the points span no volume: extent in {} is {} ({}; all {n} points)",
            names[k],
            ext[k],
            others.join(", ")
        ));
    }
    // The spread about the mean, in units of the largest extent (no overflow).
    let mean = points.iter().fold(Vec3::zeros(), |s, p| s + (p - lo) / size) / n as f64;
    let mut cov = Matrix3::zeros();
    for p in points {
        let d = (p - lo) / size - mean;
        cov += d * d.transpose();
    }
    cov /= n as f64;
    let eig = SymmetricEigen::new(cov);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let spread = |i: usize| eig.eigenvalues[order[i]].max(0.0).sqrt();
    let axis = |i: usize| {
        let v = eig.eigenvectors.column(order[i]);
        format!("({:.3}, {:.3}, {:.3})", v[0], v[1], v[2])
    };
    if spread(1) <= THIN * spread(2) {
        return Err(format!("{what}: the points span no volume: all {n} lie on one line (direction {})", axis(2)));
    }
    if spread(0) <= THIN * spread(2) {
        return Err(format!("{what}: the points span no volume: all {n} lie in one plane (normal {})", axis(0)));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> Vec<Vec3> {
        (0..8).map(|i| Vec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64)).collect()
    }

    #[test]
    fn degenerate_point_sets_are_told_apart() {
        assert!(check_volume(&cube(), "points").is_ok());
        let one = check_volume(&[Vec3::new(1.0, 2.0, 3.0)], "points").unwrap_err();
        assert!(one.contains("1 distinct point"), "{one}");
        let same = check_volume(&vec![Vec3::new(1.0, 2.0, 3.0); 50], "points").unwrap_err();
        assert!(same.contains("all 50 points are the same"), "{same}");
        let three: Vec<Vec3> = (0..30).map(|i| Vec3::new((i % 3) as f64, 0.0, 1.0)).collect();
        assert!(check_volume(&three, "points").unwrap_err().contains("only 3 distinct points"));
        let flat: Vec<Vec3> = cube().iter().map(|p| Vec3::new(p.x, p.y, 0.5)).chain([Vec3::new(0.5, 0.5, 0.5)]).collect();
        let e = check_volume(&flat, "points").unwrap_err();
        assert!(e.contains("the points span no volume: extent in z is 0"), "{e}");
        // An oblique plane and an oblique line.
        let plane: Vec<Vec3> =
            (0..25).map(|i| Vec3::new((i % 5) as f64, (i / 5) as f64, 0.0)).map(|p| Vec3::new(p.x, p.y, p.x + p.y)).collect();
        assert!(check_volume(&plane, "points").unwrap_err().contains("in one plane"));
        let line: Vec<Vec3> = (0..10).map(|i| Vec3::new(1.0, 2.0, 3.0) * i as f64).collect();
        assert!(check_volume(&line, "points").unwrap_err().contains("on one line"));
        let mut far = cube();
        far[3].x = 1e300;
        assert!(check_volume(&far, "points").unwrap_err().contains("point 3"));
    }
}
