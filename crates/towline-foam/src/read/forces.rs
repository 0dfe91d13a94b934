//! [`read_forces`]: the vehicle's force from the `forces` function object (for a half-domain
//! case, the whole vehicle's: [`Forces::whole_of_half`]),
//! `postProcessing/forces/<t0>/force.dat` (one folder per start time; a resumed solve adds
//! one), N, body frame.
//!
//! **Sign.** OpenFOAM reports the force the fluid exerts on the vehicle. The onset flows toward
//! −x, so drag points along −x and the **resistance is R = −Fx** (positive for a towed hull),
//! measured along the hull axis as a tow tank does. Its friction part is −Fx,viscous and its
//! pressure part −Fx,pressure. With a propeller disk the force is the hull's alone (the disk
//! acts on the fluid, not on the patch), so R then includes the thrust deduction.

use crate::error::{FoamError, Result};
use std::path::{Path, PathBuf};
use towline_core::Vec3;

/// Forces on the vehicle at one iteration, N, body frame; moments about the nose, N·m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forces {
    /// Iteration (time).
    pub iteration: f64,
    /// Total force.
    pub total: Vec3,
    /// Pressure force.
    pub pressure: Vec3,
    /// Viscous (friction) force.
    pub viscous: Vec3,
    /// Total moment about the body origin (when `moment.dat` is there).
    pub moment: Option<Vec3>,
}

impl Forces {
    /// The whole vehicle's forces from those on the half y ≥ 0 of a mirror-symmetric flow: the
    /// half and its mirror image, F + M F with M = diag(1, −1, 1) (the lateral force cancels),
    /// and for the moment, a pseudovector, M' = −M M (only the pitching moment remains).
    pub fn whole_of_half(&self) -> Forces {
        let f = |v: Vec3| Vec3::new(2.0 * v.x, 0.0, 2.0 * v.z);
        Forces {
            iteration: self.iteration,
            total: f(self.total),
            pressure: f(self.pressure),
            viscous: f(self.viscous),
            moment: self.moment.map(|m| Vec3::new(0.0, 2.0 * m.y, 0.0)),
        }
    }

    /// Resistance R = −Fx, N (module docs).
    pub fn resistance(&self) -> f64 {
        -self.total.x
    }

    /// Friction resistance −Fx,viscous, N.
    pub fn friction_resistance(&self) -> f64 {
        -self.viscous.x
    }

    /// Pressure resistance −Fx,pressure, N.
    pub fn pressure_resistance(&self) -> f64 {
        -self.pressure.x
    }

    /// Drag along a flow direction `onset` (any length): F · û, N; equals R for straight
    /// running.
    pub fn drag_along(&self, onset: &Vec3) -> f64 {
        self.total.dot(&onset.normalize())
    }
}

/// Every iteration's forces, in order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ForceHistory {
    /// One entry per iteration.
    pub rows: Vec<Forces>,
}

impl ForceHistory {
    /// Mean resistance over the last `n` iterations, N (averages out the last wiggles of a
    /// steady solve).
    pub fn mean_resistance(&self, n: usize) -> Option<f64> {
        let tail = &self.rows[self.rows.len().saturating_sub(n.max(1))..];
        (!tail.is_empty()).then(|| tail.iter().map(Forces::resistance).sum::<f64>() / tail.len() as f64)
    }
}

fn time_dirs(dir: &Path) -> Vec<(f64, PathBuf)> {
    let mut out: Vec<(f64, PathBuf)> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok())
        .filter_map(|e| e.file_name().to_str().and_then(|n| n.parse::<f64>().ok()).map(|t| (t, e.path())))
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Parses the rows of a v1912 `force.dat` or `moment.dat`: a header
/// `# Time (total_x total_y total_z) (pressure_x ...) (viscous_x ...)` and rows
/// `1 (fx fy fz) (px py pz) (vx vy vz)`, tab-separated (also the older headerless
/// `Time ((p) (v) (porous))` layout).
pub fn parse_vector_table(text: &str) -> Vec<(f64, [Vec3; 3])> {
    let mut names: Vec<String> = Vec::new();
    let mut out = Vec::new();
    for line in text.lines() {
        let t = line.trim();
        if let Some(h) = t.strip_prefix('#') {
            let h = h.trim();
            if h.starts_with("Time") {
                names = h.replace(['(', ')'], " ").split_whitespace().map(str::to_string).collect();
            }
            continue;
        }
        let cleaned = t.replace(['(', ')'], " ");
        let nums: Vec<f64> = match cleaned.split_whitespace().map(|v| v.parse::<f64>()).collect::<Result<Vec<_>, _>>() {
            Ok(n) if n.len() >= 7 => n,
            _ => continue,
        };
        let col = |name: &str| names.iter().position(|n| n == name).and_then(|i| nums.get(i).copied());
        let vec_of =
            |prefix: &str| Some(Vec3::new(col(&format!("{prefix}_x"))?, col(&format!("{prefix}_y"))?, col(&format!("{prefix}_z"))?));
        let v = |i: usize| Vec3::new(nums[i], nums[i + 1], nums[i + 2]);
        let row = match (vec_of("total"), vec_of("pressure"), vec_of("viscous")) {
            (Some(t), Some(p), Some(v)) => [t, p, v],
            _ => {
                // Older layout: pressure, viscous (and porous) triples after the time.
                let (p, vi) = (v(1), v(4));
                let porous = if nums.len() >= 10 { v(7) } else { Vec3::zeros() };
                [p + vi + porous, p, vi]
            }
        };
        out.push((nums[0], row));
    }
    out
}

/// Reads the whole force history of a case.
pub fn read_force_history(dir: &Path) -> Result<ForceHistory> {
    let base = dir.join("postProcessing").join(crate::writers::functions::names::FORCES);
    let dirs = time_dirs(&base);
    if dirs.is_empty() {
        return Err(FoamError::Output { path: base, reason: "no forces output (has the solver run?)".into() });
    }
    let mut rows: Vec<Forces> = Vec::new();
    for (_, d) in dirs {
        let fp = d.join("force.dat");
        let text = std::fs::read_to_string(&fp).map_err(|e| FoamError::io(&fp, e))?;
        let moments: Vec<(f64, [Vec3; 3])> =
            std::fs::read_to_string(d.join("moment.dat")).map(|t| parse_vector_table(&t)).unwrap_or_default();
        for (time, [total, pressure, viscous]) in parse_vector_table(&text) {
            let moment = moments.iter().find(|(t, _)| *t == time).map(|(_, m)| m[0]);
            // A restart repeats nothing, but keep times increasing if it did.
            rows.retain(|r| r.iteration < time);
            rows.push(Forces { iteration: time, total, pressure, viscous, moment });
        }
    }
    if rows.is_empty() {
        return Err(FoamError::Output { path: base, reason: "force.dat has no data rows".into() });
    }
    if crate::Manifest::read(dir).is_ok_and(|m| m.half) {
        rows = rows.iter().map(Forces::whole_of_half).collect();
    }
    Ok(ForceHistory { rows })
}

/// The forces at the last iteration (module docs for the sign convention).
pub fn read_forces(dir: &Path) -> Result<Forces> {
    let h = read_force_history(dir)?;
    h.rows.last().copied().ok_or_else(|| FoamError::Output { path: dir.to_path_buf(), reason: "no forces".into() })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The head and a row of a v1912 `force.dat` (tab-separated).
    const FORCE_DAT: &str = "# Force         \n# CofR          : (0.00000000e+00 0.00000000e+00 0.00000000e+00)\n#\n\
# Time          \t(total_x total_y total_z)\t(pressure_x pressure_y pressure_z)\t(viscous_x viscous_y viscous_z)\n\
1               \t(-2.38995210e+00 3.00517274e+00 -2.08981997e+01)\t(-1.77366226e+00 3.33206846e+00 -1.98777144e+01)\t(-6.16289837e-01 -3.26895720e-01 -1.02048523e+00)\n\
40              \t(-3.25192446e+02 -5.35832298e+00 -1.71587434e+01)\t(-1.89616804e+02 -5.37609700e+00 -1.68044833e+01)\t(-1.35575642e+02 1.77740227e-02 -3.54260065e-01)\n";

    #[test]
    fn parses_v1912_force_tables() {
        let rows = parse_vector_table(FORCE_DAT);
        assert_eq!(rows.len(), 2);
        let (t, [total, p, v]) = rows[1];
        assert_eq!(t, 40.0);
        assert_eq!(total.x, -325.192446);
        assert_eq!(p.x, -189.616804);
        assert_eq!(v.x, -135.575642);
        let f = Forces { iteration: t, total, pressure: p, viscous: v, moment: None };
        assert!((f.resistance() - 325.192446).abs() < 1e-9);
        assert!((f.pressure_resistance() + f.friction_resistance() - f.resistance()).abs() < 1e-6);
        assert!((f.drag_along(&Vec3::new(-4.0, 0.0, 0.0)) - f.resistance()).abs() < 1e-9);
        // The half vehicle and its mirror image: forces doubled in x and z, no side force; of
        // the moment (a pseudovector) only the pitching part remains, doubled.
        let half = Forces { moment: Some(Vec3::new(1.0, 2.0, 3.0)), ..f };
        let w = half.whole_of_half();
        assert_eq!(
            (w.total, w.pressure, w.viscous),
            (Vec3::new(2.0 * total.x, 0.0, 2.0 * total.z), Vec3::new(2.0 * p.x, 0.0, 2.0 * p.z), Vec3::new(2.0 * v.x, 0.0, 2.0 * v.z))
        );
        assert_eq!(w.moment, Some(Vec3::new(0.0, 4.0, 0.0)));
        assert_eq!(w.resistance(), 2.0 * f.resistance());
    }

    #[test]
    fn reads_the_newest_restart_and_keeps_the_history() {
        let dir = std::env::temp_dir().join(format!("towline-foam-forces-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let base = dir.join("postProcessing/forces");
        std::fs::create_dir_all(base.join("0")).unwrap();
        std::fs::create_dir_all(base.join("40")).unwrap();
        std::fs::write(base.join("0/force.dat"), FORCE_DAT).unwrap();
        let later = FORCE_DAT.replace("\n40 ", "\n41 ").replace("-3.25192446e+02", "-3.0e+02");
        std::fs::write(base.join("40/force.dat"), later.lines().filter(|l| !l.starts_with("1 ")).collect::<Vec<_>>().join("\n")).unwrap();
        let h = read_force_history(&dir).unwrap();
        assert_eq!(h.rows.iter().map(|r| r.iteration).collect::<Vec<_>>(), [1.0, 40.0, 41.0]);
        assert_eq!(read_forces(&dir).unwrap().resistance(), 300.0);
        assert!((h.mean_resistance(2).unwrap() - 0.5 * (300.0 + 325.192446)).abs() < 1e-9);
        assert!(matches!(read_forces(&dir.join("nothing")), Err(FoamError::Output { .. })));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
