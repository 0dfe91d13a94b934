//! The validated scenario as typed data.

use towline_core::cable::{CableProperties, EndBody};
use towline_core::environment::Environment;
use towline_core::integrate::IntegratorKind;
use towline_core::Vec3;

/// A validated scenario (docs/scenario.md).
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// `name`: names the output folder `out/<name>`.
    pub name: String,
    /// Where the scenario came from (a path, or the bundled default).
    pub source: String,
    /// The `--set KEY=VALUE` overrides applied, in order.
    pub overrides: Vec<super::Override>,
    /// `[environment]` without the current.
    pub environment: Environment,
    /// `environment.current`: uniform current in frame E, m/s.
    pub current: Vec3,
    /// `[cable]` properties.
    pub cable: CableProperties,
    /// `cable.segments`.
    pub segments: usize,
    /// `[end_body]`.
    pub end_body: EndBody,
    /// `end_body.anchor`: when set, the far end is held at this frame-E point, m (no body).
    pub anchor: Option<Vec3>,
    /// `[vehicle]`.
    pub vehicle: VehicleSpec,
    /// `[flow]`.
    pub flow: FlowSpec,
    /// `initial.shape`.
    pub initial: InitialShape,
    /// `[simulation]`.
    pub simulation: SimulationSpec,
    /// `[contact]`: the contact law with the vehicle surface (used when the vehicle has one).
    pub contact: ContactSpec,
    /// The scenario as read: every key with its value, defaults and `--set` overrides included,
    /// paths made absolute (written as scenario.resolved.toml; reading it gives this scenario
    /// again).
    pub resolved: toml::Table,
}

/// `[contact]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSpec {
    /// `enabled`: contact with the vehicle surface on (default true).
    pub enabled: bool,
    /// The law (defaults of `towline_core::forces::contact::ContactParameters`).
    pub parameters: towline_core::forces::contact::ContactParameters,
}

/// The vehicle and its motion.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleSpec {
    /// `vehicle.model`.
    pub model: VehicleModel,
    /// `vehicle.speed`, m/s (≥ 0).
    pub speed: f64,
    /// `vehicle.tow_point` resolved to the body frame, m.
    pub tow_point: Vec3,
    /// How `tow_point` was written (`"paper-6"`, the coordinates, or station and angle).
    pub tow_point_label: String,
    /// How far a paper preset that lies inside the sail was lifted onto its top, m (0 when the
    /// point was used as written).
    pub tow_point_lift: f64,
    /// `vehicle.motion.type`.
    pub motion: MotionKind,
}

pub use towline_vehicle::vehicle::VehicleModel;

/// `[vehicle.motion]`: the prescribed manoeuvre, at `vehicle.speed`.
#[derive(Debug, Clone, PartialEq)]
pub enum MotionKind {
    /// `"fixed"`: held still at the origin.
    Fixed,
    /// `"straight"`: constant `speed` along +X.
    Straight,
    /// `"angle-of-attack"`: straight along +X, pitched bow up by `angle_of_attack_deg` and
    /// side-slipping at `drift_deg` (β = atan2(−v, u)).
    AngleOfAttack {
        /// Angle of attack, degrees (positive: flow from below).
        alpha_deg: f64,
        /// Drift angle, degrees.
        drift_deg: f64,
    },
    /// `"turn"`: a steady turn.
    Turn(TurnSpec),
    /// `"phases"`: a sequence of steady phases with smooth transitions.
    Phases {
        /// Blend time of each transition, s.
        blend_time: f64,
        /// The phases in order.
        phases: Vec<PhaseSpec>,
    },
    /// `"table"`: a CSV table of body velocities and rates, or of poses.
    Table {
        /// The table's path (resolved against the scenario's folder).
        path: std::path::PathBuf,
    },
}

impl MotionKind {
    /// The `vehicle.motion.type` name.
    pub fn name(&self) -> &'static str {
        match self {
            MotionKind::Fixed => "fixed",
            MotionKind::Straight => "straight",
            MotionKind::AngleOfAttack { .. } => "angle-of-attack",
            MotionKind::Turn(_) => "turn",
            MotionKind::Phases { .. } => "phases",
            MotionKind::Table { .. } => "table",
        }
    }
}

/// How a steady turn is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TurnSpec {
    /// `yaw_rate_deg_s` (positive to port) and `drift_deg`.
    YawRate {
        /// Yaw rate, deg/s.
        yaw_rate_deg_s: f64,
        /// Drift angle, degrees.
        drift_deg: f64,
    },
    /// `radius` (m, positive to port) and `drift_deg`.
    Radius {
        /// Turning radius, m.
        radius: f64,
        /// Drift angle, degrees.
        drift_deg: f64,
    },
    /// `rudder_deg` through the linear SUBOFF manoeuvring model.
    Rudder {
        /// Rudder angle, degrees (positive turns to port).
        rudder_deg: f64,
    },
}

/// One phase of `type = "phases"`.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseSpec {
    /// Duration, s.
    pub duration: f64,
    /// What the vehicle does in it.
    pub kind: PhaseKind,
    /// `flow = { case = "DIR" }` or `flow = { path = "FILE" }`: the imported field of this
    /// phase's state (`flow.model` an imported one); None uses `[flow]`'s.
    pub flow: Option<PhaseFlow>,
}

/// What a phase does (`type`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PhaseKind {
    /// `"straight"`.
    Straight,
    /// `"turn"`, with the turn keys.
    Turn(TurnSpec),
    /// `"angle-of-attack"`: `angle_of_attack_deg` and `drift_deg`; the blend into it pitches (and
    /// yaws) the body while the path keeps its direction.
    AngleOfAttack {
        /// Angle of attack, degrees.
        alpha_deg: f64,
        /// Drift angle, degrees.
        drift_deg: f64,
    },
}

/// An imported field of one phase: the source, with `[flow]`'s frame keys.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseFlow {
    /// The case folder or file, resolved against the scenario file's folder.
    pub path: std::path::PathBuf,
    /// Which OpenFOAM time (for `flow.model = "openfoam"`).
    pub time: FoamTime,
    /// The key it was given with (`"case"` or `"path"`).
    pub key: &'static str,
}

/// `[flow]`.
#[derive(Debug, Clone, PartialEq)]
pub struct FlowSpec {
    /// `flow.model`.
    pub model: FlowModel,
    /// `flow.propeller`: the actuator-disk propeller of the SUBOFF model (default true).
    pub propeller: bool,
    /// `flow.propeller_diameter`, m (default 0.262).
    pub propeller_diameter: f64,
    /// `flow.thrust_deduction` t for T = R/(1 − t) (default 0.15).
    pub thrust_deduction: f64,
    /// `flow.propeller_rps` and `flow.propeller_kt`: thrust T = ρ n² D⁴ K_T instead of
    /// self-propulsion, when both are given.
    pub propeller_rps_kt: Option<(f64, f64)>,
    /// `flow.grid_spacing`, m: the SUBOFF model's grid spacing near the hull (default 0.03).
    pub grid_spacing: f64,
    /// The imported CFD field for `openfoam`, `vtk` and `csv` models.
    pub import: Option<ImportSpec>,
    /// `flow.lagrange_stations` and `flow.lagrange_order`: the paper's §3 coupling, the flow
    /// evaluated at that many stations along the cable and carried to the nodes by Lagrange
    /// polynomials of that degree; None (stations = 0, the default) evaluates every node.
    pub lagrange: Option<(usize, usize)>,
}

/// Where an imported CFD field comes from and how its file's frame maps to the body frame.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportSpec {
    /// `flow.case` (OpenFOAM case folder) or `flow.path` (VTK or CSV file), resolved against the
    /// scenario file's folder.
    pub path: std::path::PathBuf,
    /// `flow.time`.
    pub time: FoamTime,
    /// `flow.field`: the velocity array's name (default `"U"`; for a turning case towline wrote,
    /// its `Urel`).
    pub field: String,
    /// `flow.frame`.
    pub frame: FrameName,
    /// `flow.length_scale`: metres per file length unit (default 1).
    pub length_scale: f64,
    /// `flow.velocity`.
    pub velocity: VelocityKind,
}

/// `flow.time`: which OpenFOAM time folder(s).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FoamTime {
    /// `"latest"` (default): the largest time.
    Latest,
    /// A time folder by name, e.g. `"500"`.
    Named(String),
    /// `"all"`: every time folder (but `0` when there are others) as a time series, linear in
    /// time between them (an unsteady result, e.g. pimpleFoam).
    All,
}

impl std::fmt::Display for FoamTime {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FoamTime::Latest => write!(f, "latest"),
            FoamTime::Named(t) => write!(f, "{t}"),
            FoamTime::All => write!(f, "all"),
        }
    }
}

/// `flow.frame`: the axes of an imported file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameName {
    /// `"body"` (default): towline's body frame (x forward, y to port, z up, origin at the nose).
    Body,
    /// `"suboff-report"`: x aft, y up, z to port, origin at the nose (the SUBOFF reports).
    SuboffReport,
}

impl FrameName {
    /// The key's value as written.
    pub fn name(&self) -> &'static str {
        match self {
            FrameName::Body => "body",
            FrameName::SuboffReport => "suboff-report",
        }
    }
}

/// `flow.velocity`: what an imported velocity is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VelocityKind {
    /// `"relative"` (default): relative to the body.
    Relative,
    /// `"absolute"`: the fluid's velocity in a non-rotating frame; the body's onset is added.
    Absolute,
}

/// `flow.model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlowModel {
    /// `"uniform"`: the uniform current, no disturbance by the vehicle.
    Uniform,
    /// `"suboff"`: the built-in SUBOFF flow model.
    Suboff,
    /// `"openfoam"`: an OpenFOAM case (`flow.case`, `flow.time`).
    OpenFoam,
    /// `"vtk"`: a VTK file (`flow.path`).
    Vtk,
    /// `"csv"`: a CSV point cloud x, y, z, u, v, w (`flow.path`).
    Csv,
}

impl FlowModel {
    /// The `flow.model` name, quoted as in the file.
    pub fn name(&self) -> &'static str {
        match self {
            FlowModel::Uniform => "\"uniform\"",
            FlowModel::Suboff => "\"suboff\"",
            FlowModel::OpenFoam => "\"openfoam\"",
            FlowModel::Vtk => "\"vtk\"",
            FlowModel::Csv => "\"csv\"",
        }
    }
}

/// `initial.shape`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InitialShape {
    /// `"straight"`: straight and unstretched along the stream relative to the tow point.
    Straight,
    /// `"steady"`: the static solution.
    Steady,
}

/// `simulation.time_step`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TimeStep {
    /// `"auto"`: the documented rule of `towline_core::integrate::step_size`.
    Auto,
    /// A fixed step, s.
    Fixed(f64),
}

/// `[simulation]`; [`SimulationSpec::default`] holds the documented defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationSpec {
    /// `duration`, s (> 0).
    pub duration: f64,
    /// `time_step`.
    pub time_step: TimeStep,
    /// `integrator`.
    pub integrator: IntegratorKind,
    /// `output_interval`, s (> 0).
    pub output_interval: f64,
    /// `rho_infinity`: high-frequency damping of the implicit integrator, in [0, 1].
    pub rho_infinity: f64,
    /// `tolerance`: the local position error allowed per adaptive implicit step, as a fraction
    /// of the cable length (`time_step = "auto"` with the implicit integrator).
    pub tolerance: f64,
    /// `steady_tolerance`: node speed relative to the vehicle below which the cable counts
    /// as steady, m/s.
    pub steady_tolerance: f64,
    /// `vtk`: whether to write `cable.pvd` and its `.vtp` frames.
    pub vtk: bool,
}

impl Default for SimulationSpec {
    /// 30 s with the automatic step of the implicit integrator, a frame every 0.05 s, the
    /// integrator's default ρ∞, steady below 1 mm/s, VTK frames on.
    fn default() -> Self {
        Self {
            duration: 30.0,
            time_step: TimeStep::Auto,
            integrator: IntegratorKind::Implicit,
            output_interval: 0.05,
            rho_infinity: towline_core::integrate::GeneralizedAlphaParameters::default().rho_infinity,
            tolerance: towline_core::integrate::adaptive::DEFAULT_TOLERANCE,
            steady_tolerance: 1e-3,
            vtk: true,
        }
    }
}
