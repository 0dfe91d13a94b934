//! Free, transition or attached: how a tow point's cable lives with the vehicle's flow
//! (docs/analysis.md "Regimes"), from physical evidence gathered over the run.

use std::fmt::Write;

/// The thresholds of the classification (docs/analysis.md "Regimes" justifies each).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegimeCriteria {
    /// Contact over at least this share of the cable's length makes it attached (with
    /// `persistent`). Default 0.05.
    pub attached_length: f64,
    /// Contact in at least this share of the frames of the run's second half is persistent;
    /// fewer (but some) is intermittent. Default 0.9.
    pub persistent: f64,
    /// A least clearance below this many local boundary-layer thicknesses is transition.
    /// Default 1.
    pub clearance_layers: f64,
    /// At least this share of the cable's length inside the wake (|u_rel| < 0.95 U) is
    /// transition. Default 0.5.
    pub wake_length: f64,
    /// At least this share of the drag work exchanged with the wake is transition.
    /// Default 0.1.
    pub wake_drag: f64,
}

impl Default for RegimeCriteria {
    fn default() -> Self {
        Self { attached_length: 0.05, persistent: 0.9, clearance_layers: 1.0, wake_length: 0.5, wake_drag: 0.1 }
    }
}

/// The class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Regime {
    /// The cable streams clear of the hull and its layer.
    Free,
    /// Between: in the layer or the wake, or touching now and then.
    Transition,
    /// Drawn onto the hull and held there.
    Attached,
}

impl Regime {
    /// Its name in summary.json and study.csv.
    pub fn name(&self) -> &'static str {
        match self {
            Regime::Free => "free",
            Regime::Transition => "transition",
            Regime::Attached => "attached",
        }
    }
}

/// What the run showed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RegimeEvidence {
    /// Cable length in contact at the end, as a share of the cable's length (all these leave
    /// out the first [`LEAVING`] of the cable).
    pub contact_length: f64,
    /// Share of the frames of the run's second half with any node in contact.
    pub contact_frames: f64,
    /// Least clearance at the end, m.
    pub min_clearance: f64,
    /// The local boundary-layer thickness where the clearance is least, m.
    pub layer_thickness: f64,
    /// Share of the cable's length inside the wake at the end.
    pub wake_length: f64,
    /// Share of the drag work exchanged with the wake over the run, |W_wake| / |W_drag|.
    pub wake_drag: f64,
}

/// The class of `e` by `c`, and the reason in words (with the numbers).
pub fn classify(e: &RegimeEvidence, c: &RegimeCriteria) -> (Regime, String) {
    let mut why = String::new();
    if e.contact_length >= c.attached_length && e.contact_frames >= c.persistent {
        let _ = write!(
            why,
            "{:.0}% of the cable on the hull at the end (≥ {:.0}%), in contact in {:.0}% of the second half's frames (≥ {:.0}%)",
            100.0 * e.contact_length,
            100.0 * c.attached_length,
            100.0 * e.contact_frames,
            100.0 * c.persistent
        );
        return (Regime::Attached, why);
    }
    let mut reasons = Vec::new();
    if e.contact_frames > 0.0 {
        reasons.push(format!(
            "touches the hull in {:.0}% of the second half's frames ({:.1}% of its length at the end)",
            100.0 * e.contact_frames,
            100.0 * e.contact_length
        ));
    }
    if e.layer_thickness > 0.0 && e.min_clearance < c.clearance_layers * e.layer_thickness {
        reasons.push(format!(
            "least clearance {:.1} mm is inside {:.1} boundary-layer thicknesses ({:.1} mm)",
            1e3 * e.min_clearance,
            c.clearance_layers,
            1e3 * e.layer_thickness
        ));
    }
    if e.wake_length >= c.wake_length {
        reasons.push(format!("{:.0}% of its length lies in the wake (≥ {:.0}%)", 100.0 * e.wake_length, 100.0 * c.wake_length));
    }
    if e.wake_drag >= c.wake_drag {
        reasons.push(format!("the wake takes {:.0}% of the drag work (≥ {:.0}%)", 100.0 * e.wake_drag, 100.0 * c.wake_drag));
    }
    if reasons.is_empty() {
        let _ = write!(
            why,
            "clear of the hull (least clearance {:.0} mm, {:.1} boundary-layer thicknesses), {:.0}% of its length in the wake, which takes {:.0}% of the drag work",
            1e3 * e.min_clearance,
            if e.layer_thickness > 0.0 { e.min_clearance / e.layer_thickness } else { f64::INFINITY },
            100.0 * e.wake_length,
            100.0 * e.wake_drag
        );
        (Regime::Free, why)
    } else {
        (Regime::Transition, reasons.join("; "))
    }
}

/// Gap (m) at or below which a node counts as on the hull (as `attached_length`).
pub const CONTACT_GAP: f64 = 1e-4;

/// The share of the cable next to the tow point that the evidence leaves out: from a tow point
/// on the hull or sail the cable necessarily starts on the surface and inside its layer, which
/// says nothing about where the wake takes it (the same 10% defines the cable angle).
pub const LEAVING: f64 = 0.1;

/// The evidence of a finished run of `case`: `state` its last state, `frames` its recorded
/// frames, `wake_drag` the wake's share of its drag work. `None` without a vehicle surface.
pub(crate) fn evidence(
    case: &crate::case::Case,
    state: &towline_core::cable::CableState,
    frames: &[towline_io::output::Frame],
    wake_drag: f64,
) -> Option<RegimeEvidence> {
    use towline_core::Vec3;
    let surface = case.surface.as_ref()?;
    let system = case.system();
    let radius = 0.5 * case.cable.properties.diameter;
    let length = case.cable.properties.length;
    let gap = |p: &Vec3| surface.query(p).distance - radius;
    // Whether a node touches: only the surface within the contact gap matters, a bounded query
    // that the surface's box tree answers at its root for the nodes far from it.
    let touches = |p: &Vec3| surface.query_within(p, radius + CONTACT_GAP).is_some_and(|q| q.distance - radius <= CONTACT_GAP);
    let first = ((LEAVING * case.cable.segments as f64).ceil() as usize).max(1);
    // Contact over the second half of the run.
    let (t0, t1) = (frames.first().map_or(0.0, |f| f.time), state.time);
    let late: Vec<_> = frames.iter().filter(|f| f.time >= t0 + 0.5 * (t1 - t0)).collect();
    let touching = late.iter().filter(|f| f.body_positions.iter().skip(first).any(touches)).count();
    let contact_frames = if late.is_empty() { 0.0 } else { touching as f64 / late.len() as f64 };
    // The end state: contact length, least clearance and where.
    let pose = system.motion.pose(state.time);
    let body: Vec<Vec3> = state.positions.iter().map(|x| pose.to_body(x)).collect();
    let mut contact = 0.0;
    let (mut least, mut at) = (f64::INFINITY, body[0]);
    for (i, p) in body.iter().enumerate().skip(first) {
        let g = gap(p);
        if g <= CONTACT_GAP {
            contact += case.cable.node_length[i];
        }
        if g < least {
            least = g;
            at = *p;
        }
    }
    let layer_thickness = case
        .track
        .as_ref()
        .and_then(|t| t.suboff.first())
        .and_then(|f| f.boundary_layer_thickness(&at))
        .unwrap_or_else(|| flat_plate_thickness(&at, case));
    // The wake: |u_rel| < 0.95 U, U the vehicle's speed through the water.
    let speed = (pose.velocity - case.scenario.current).norm();
    let mut wake = 0.0;
    if speed > 1e-9 {
        let mut u = vec![Vec3::zeros(); state.nodes()];
        system.flow.velocities(state.time, &state.positions, &mut u);
        for (i, (ui, b)) in u.iter().zip(&body).enumerate() {
            if (ui - pose.point_velocity(b)).norm() < 0.95 * speed {
                wake += case.cable.node_length[i];
            }
        }
    }
    Some(RegimeEvidence {
        contact_length: contact / length,
        contact_frames,
        min_clearance: least.max(0.0),
        layer_thickness,
        wake_length: wake / length,
        wake_drag,
    })
}

/// A turbulent flat plate's layer thickness, δ = 0.37 x Re_x^(−1/5), at the hull station under
/// body point `p` (x from the nose): for flows without a boundary-layer model of their own.
fn flat_plate_thickness(p: &towline_core::Vec3, case: &crate::case::Case) -> f64 {
    let x = (-p.x).max(0.01);
    let nu = case.scenario.environment.kinematic_viscosity;
    let u = case.scenario.vehicle.speed.max(0.1);
    0.37 * x * (u * x / nu).powf(-0.2)
}

impl From<RegimeEvidence> for towline_io::output::RegimeEvidenceSummary {
    fn from(e: RegimeEvidence) -> Self {
        Self {
            contact_length_fraction: e.contact_length,
            contact_frames_fraction: e.contact_frames,
            min_clearance: e.min_clearance,
            layer_thickness: e.layer_thickness,
            wake_length_fraction: e.wake_length,
            wake_drag_fraction: e.wake_drag,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_criterion_decides_at_its_threshold() {
        let c = RegimeCriteria::default();
        let free = RegimeEvidence { min_clearance: 0.2, layer_thickness: 0.05, wake_length: 0.2, wake_drag: 0.02, ..Default::default() };
        assert_eq!(classify(&free, &c).0, Regime::Free);
        let on = RegimeEvidence { contact_length: 0.2, contact_frames: 1.0, min_clearance: 0.0, ..free };
        assert_eq!(classify(&on, &c).0, Regime::Attached);
        let now_and_then = RegimeEvidence { contact_frames: 0.5, ..on };
        assert_eq!(classify(&now_and_then, &c).0, Regime::Transition);
        let in_layer = RegimeEvidence { min_clearance: 0.04, ..free };
        assert_eq!(classify(&in_layer, &c).0, Regime::Transition);
        let in_wake = RegimeEvidence { wake_length: 0.5, ..free };
        assert_eq!(classify(&in_wake, &c).0, Regime::Transition);
        let wake_drag = RegimeEvidence { wake_drag: 0.1, ..free };
        let (r, why) = classify(&wake_drag, &c);
        assert_eq!(r, Regime::Transition);
        assert!(why.contains("10% of the drag work"), "{why}");
    }
}
