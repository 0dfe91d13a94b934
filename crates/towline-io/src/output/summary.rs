//! `summary.json` (docs/outputs.md).

use serde::Serialize;
use towline_core::energy_budget::EnergyBudget;

/// Why a run stopped early.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunError {
    /// The message, with time, node and quantity.
    pub message: String,
    /// Simulated time of the failure, s, where known.
    pub time: Option<f64>,
    /// Node index, where known.
    pub node: Option<usize>,
    /// Quantity that went bad, where known.
    pub quantity: Option<String>,
}

/// The energy budget of the run, J (docs/theory.md "Energy budget"; changes over the run).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EnergySummary {
    /// Work done on the cable at the tow point.
    pub tow_work: f64,
    /// Work done on the cable by the moving hull through contact.
    pub hull_work: f64,
    /// Work of the added-mass reaction as the cable turns (docs/theory.md "Energy budget").
    pub added_mass_work: f64,
    /// Work done by the drag (the sum of the next three).
    pub drag_work: f64,
    /// Drag work exchanged with the undisturbed water (and dissipated relative to it).
    pub drag_work_stream: f64,
    /// Drag work exchanged with the vehicle's wake and boundary layer (positive: fed in).
    pub drag_work_wake: f64,
    /// Drag work exchanged with the propeller jet.
    pub drag_work_propeller: f64,
    /// Change of kinetic energy.
    pub kinetic: f64,
    /// Change of elastic energy (axial and bending).
    pub elastic: f64,
    /// Change of potential energy (weight minus buoyancy).
    pub potential: f64,
    /// Dissipated by internal damping.
    pub damping_loss: f64,
    /// Dissipated in contact (normal damping and friction).
    pub contact_loss: f64,
    /// Work in minus energy gained and lost.
    pub residual: f64,
    /// |residual| over the largest term (the tow work in a tow).
    pub residual_fraction: f64,
}

impl From<EnergyBudget> for EnergySummary {
    fn from(b: EnergyBudget) -> Self {
        Self {
            tow_work: b.tow_work,
            hull_work: b.hull_work,
            added_mass_work: b.added_mass_work,
            drag_work: b.drag_work,
            drag_work_stream: b.drag_work_stream,
            drag_work_wake: b.drag_work_wake,
            drag_work_propeller: b.drag_work_propeller,
            kinetic: b.kinetic,
            elastic: b.elastic,
            potential: b.potential,
            damping_loss: b.damping_loss,
            contact_loss: b.contact_loss,
            residual: b.residual,
            residual_fraction: b.residual_fraction,
        }
    }
}

/// The run's headline numbers. Field names are a contract (docs/outputs.md).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// The towline version that ran it.
    pub towline_version: String,
    /// The git commit it was built from, when built from a checkout.
    pub git_hash: Option<String>,
    /// The `--set KEY=VALUE` overrides given, in order (scenario.resolved.toml has them applied).
    pub overrides: Vec<String>,
    /// Scenario name.
    pub name: String,
    /// Scenario file.
    pub scenario: String,
    /// The tow point used, body frame, m.
    pub tow_point_body: [f64; 3],
    /// Tension at node 0 (segment 0's axial force) at the final time, N.
    pub tow_tension: f64,
    /// Force the tow point exerts on the cable at the final time, frame E, N.
    pub tow_force: [f64; 3],
    /// Free end position at the final time, frame E, m.
    pub end_position: [f64; 3],
    /// Free end position at the final time, body frame S, m.
    pub end_position_body: [f64; 3],
    /// Angle between the chord of the first 10% of the cable and the vehicle's aft axis (−x),
    /// degrees: 0 for a cable streaming straight aft.
    pub cable_angle_deg: f64,
    /// Lateral deviation of the free end: the angle of the tow-point-to-end chord out of the
    /// body's x–z plane, degrees (positive to port).
    pub lateral_deviation_deg: f64,
    /// Least gap between the cable (radius d/2) and the vehicle surface over the nodes after
    /// the tow point, m: 0 when in contact; `null` without a vehicle.
    pub min_clearance: Option<f64>,
    /// Length of cable whose nodes touch the vehicle (gap ≤ 0.1 mm), m; `null` without a vehicle.
    pub attached_length: Option<f64>,
    /// For an imported CFD field: how many velocity samples fell outside its data and got the
    /// free stream instead (docs/flow.md); `null` for other flows.
    pub flow_outside_samples: Option<u64>,
    /// For an imported CFD field: the share of the cable's node positions, over the recorded
    /// frames, that lay outside its data (a warning is printed above 1%); `null` for other flows.
    pub flow_outside_fraction: Option<f64>,
    /// For an imported CFD field: its source (format, file, field, time).
    pub flow_source: Option<String>,
    /// Stretched cable length at the final time, m.
    pub stretched_length: f64,
    /// Whether the cable was at rest relative to the vehicle at the end.
    pub steady: bool,
    /// Whether the run stopped early (diverged); the files then hold what was computed.
    pub partial: bool,
    /// Why it stopped, for a partial run.
    pub error: Option<RunError>,
    /// Time steps taken.
    pub steps: usize,
    /// Steps rejected by the adaptive error control and taken again smaller.
    pub rejected_steps: usize,
    /// Smallest step taken, s.
    pub smallest_step: f64,
    /// Largest step taken, s.
    pub largest_step: f64,
    /// Newton iterations in all (implicit integrator).
    pub newton_iterations: usize,
    /// Static-solver iterations for `initial.shape = "steady"`.
    pub static_iterations: usize,
    /// Wall-clock time of the computation (static solve and time loop, not file writing), s.
    pub wall_time_s: f64,
    /// Integrator name.
    pub integrator: String,
    /// Time step used, s: the fixed step, RK4's automatic one, or for adaptive implicit steps
    /// the first step tried (see `smallest_step`, `largest_step`).
    pub time_step: f64,
    /// How the step was chosen: `"fixed"`, `"rk4-rule"` or `"adaptive"`.
    pub step_control: String,
    /// Simulated time reached, s.
    pub final_time: f64,
    /// Number of segments.
    pub segments: usize,
    /// The energy budget over the run.
    pub energy: EnergySummary,
    /// Tension over the run (tow point and along the cable, from the recorded frames); `null`
    /// only for a run without frames.
    pub tension: Option<super::TensionStats>,
    /// `"free"`, `"transition"` or `"attached"` (docs/analysis.md "Regimes"); `null` without
    /// a vehicle.
    pub regime: Option<String>,
    /// Why: the criteria that decided it, with their values.
    pub regime_reason: Option<String>,
    /// The evidence the class was drawn from; `null` without a vehicle.
    pub regime_evidence: Option<RegimeEvidenceSummary>,
}

/// The numbers a regime is drawn from (docs/analysis.md "Regimes").
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RegimeEvidenceSummary {
    /// Share of the cable's length on the hull at the end.
    pub contact_length_fraction: f64,
    /// Share of the second half's frames with any contact.
    pub contact_frames_fraction: f64,
    /// Least clearance beyond the cable's first 10%, m (what the rules compare; summary's
    /// `min_clearance` is over every node after the tow point).
    pub min_clearance: f64,
    /// Local boundary-layer thickness where that clearance is least, m.
    pub layer_thickness: f64,
    /// Share of the cable's length in the wake (|u_rel| < 0.95 U) at the end.
    pub wake_length_fraction: f64,
    /// Share of the drag work exchanged with the wake.
    pub wake_drag_fraction: f64,
}
