//! The probe points every case samples each iteration (`probes` function object,
//! `interpolationScheme cellPoint`), body frame, m.
//!
//! | name | where |
//! |---|---|
//! | `sailWakeMid` | 0.5 m behind the sail trailing edge, at the sail's mid-height, along the onset |
//! | `sailWakeTop` | 0.3 m behind the sail's trailing edge just below its top, along the onset |
//! | `sailTop` | 0.1 m above the sail top at its trailing edge (a tow point region) |
//! | `hullTop050`, `hullTop075`, `hullTop083` | 0.05 m above the hull top at x/L = 0.5, 0.75, 0.83 (just ahead of the top fin) |
//! | `propellerPlane` | in the propeller plane at 0.35 D from the axis (in the disk) |
//! | `sternWake1D`, `sternWake05L`, `sternWake1L` | on the onset streamline from the tail, 1 D (0.508 m), 0.5 L and 1 L behind it |
//! | `farUpstream` | 0.8 L ahead of the nose |
//! | `farSide`, `farAbove` | 0.75 L to port of and above mid-hull |
//!
//! For AFF-1 (no sail) the sail probes sample the hull's outer flow at the same places. The
//! `far*` probes read the free stream to within about 1 %.

use crate::domain::{streamline, Domain};
use towline_core::onset::Onset;
use towline_core::Vec3;
use towline_vehicle::geometry::suboff::{hull, sail};

/// A named probe point.
#[derive(Debug, Clone, PartialEq)]
pub struct Probe {
    /// Name (docs above).
    pub name: String,
    /// Position, body frame, m.
    pub point: Vec3,
}

/// The point at path length `distance` along the onset streamline from `start`.
fn along(onset: &Onset, start: Vec3, distance: f64) -> Vec3 {
    let step = distance / 50.0;
    let path = streamline(onset, start, f64::NEG_INFINITY, step);
    path.get(50).copied().unwrap_or(*path.last().unwrap_or(&start))
}

/// The probe set for an onset (module docs). Points outside `domain` are dropped.
pub fn probe_set(onset: &Onset, domain: &Domain) -> Vec<Probe> {
    let l = hull::LENGTH;
    let r = hull::R_MAX;
    let te = -sail::TRAILING_EDGE;
    let top = |s: f64| Vec3::new(-s * l, 0.0, hull::radius(s * l) + 0.05);
    let tail = Vec3::new(-l, 0.0, 0.0);
    let pts = [
        ("sailWakeMid", along(onset, Vec3::new(te, 0.0, 0.5 * (r + sail::UNIFORM_TOP)), 0.5)),
        ("sailWakeTop", along(onset, Vec3::new(te, 0.0, sail::UNIFORM_TOP - 0.03), 0.3)),
        ("sailTop", Vec3::new(te, 0.0, sail::UNIFORM_TOP + 0.1)),
        ("hullTop050", top(0.5)),
        ("hullTop075", top(0.75)),
        ("hullTop083", top(0.83)),
        ("propellerPlane", Vec3::new(-hull::AFT_PERPENDICULAR, 0.0, 0.35 * 0.262)),
        ("sternWake1D", along(onset, tail, 2.0 * r)),
        ("sternWake05L", along(onset, tail, 0.5 * l)),
        ("sternWake1L", along(onset, tail, l)),
        ("farUpstream", Vec3::new(0.8 * l, 0.0, 0.0)),
        ("farSide", Vec3::new(-0.5 * l, 0.75 * l, 0.0)),
        ("farAbove", Vec3::new(-0.5 * l, 0.0, 0.75 * l)),
    ];
    pts.into_iter().filter(|(_, p)| domain.contains(p)).map(|(n, p)| Probe { name: n.to_string(), point: p }).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_running_probes_sit_where_documented() {
        let o = Onset::new(Vec3::new(4.0, 0.0, 0.0), Vec3::zeros());
        let d = Domain::for_onset(&o);
        let p = probe_set(&o, &d);
        assert_eq!(p.len(), 13);
        let get = |n: &str| p.iter().find(|q| q.name == n).unwrap().point;
        assert!((get("sternWake1D") - Vec3::new(-4.356 - 0.508, 0.0, 0.0)).norm() < 1e-3);
        assert!((get("sailWakeMid").x - (-sail::TRAILING_EDGE - 0.5)).abs() < 1e-9);
        assert!((get("hullTop050").z - (hull::R_MAX + 0.05)).abs() < 1e-9);
    }
}
