//! `summary.json` (docs/outputs.md).

use serde::Serialize;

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

/// The run's headline numbers. Field names are a contract (docs/outputs.md).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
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
}
