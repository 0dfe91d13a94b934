//! `towline-case.json`: the machine-readable description of a case written by
//! [`crate::write_case`], for the run driver and the importer. All vectors are body frame,
//! SI units; the velocity field in the case is relative to the body.

use crate::design::{patches, Design};
use crate::error::{FoamError, Result};
use crate::regions::Shape;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The manifest's file name in the case directory.
pub const FILE: &str = "towline-case.json";
/// `format` value.
pub const FORMAT: &str = "towline-foam-case";
/// `version` value.
pub const VERSION: u32 = 1;

/// The propeller as specified.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PropellerRecord {
    /// Disk centre x, m.
    pub centre_x: f64,
    /// Diameter, m.
    pub diameter: f64,
    /// Thrust, N.
    pub thrust: f64,
}

/// The specification as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpecRecord {
    /// Body velocity V, m/s.
    pub velocity: [f64; 3],
    /// Body angular velocity Ω, rad/s.
    pub angular_velocity: [f64; 3],
    /// ρ, kg/m³.
    pub density: f64,
    /// ν, m²/s.
    pub kinematic_viscosity: f64,
    /// Target cell count.
    pub cells: usize,
    /// Maximum iterations.
    pub iterations: usize,
    /// Write interval, iterations (`None`: at the end only).
    pub write_interval: Option<usize>,
    /// Residual targets (p, U, k/ω).
    pub residuals: [f64; 3],
    /// Turbulence intensity.
    pub turbulence_intensity: f64,
    /// Viscosity ratio.
    pub viscosity_ratio: f64,
    /// Prism layers.
    pub layers: usize,
    /// The propeller, if any.
    pub propeller: Option<PropellerRecord>,
}

/// The undisturbed flow.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FreeStream {
    /// Onset −V − Ω × x at the nose, m/s.
    pub velocity_at_origin: [f64; 3],
    /// |V|, m/s.
    pub speed: f64,
    /// Free-stream k, m²/s².
    pub k: f64,
    /// Free-stream ω, 1/s.
    pub omega: f64,
    /// Ω, rad/s.
    pub angular_velocity: [f64; 3],
    /// Turn centre (SRF origin), m; absent without rotation.
    pub rotation_centre: Option<[f64; 3]>,
}

/// Patch names.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Patches {
    /// The vehicle wall.
    pub vehicle: String,
    /// The far-field patches.
    pub far_field: Vec<String>,
}

/// A refinement region.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegionRecord {
    /// Name.
    pub name: String,
    /// Level.
    pub level: u32,
    /// `box` or `cylinder`.
    pub shape: String,
    /// Box min or cylinder point1, m.
    pub a: [f64; 3],
    /// Box max or cylinder point2, m.
    pub b: [f64; 3],
    /// Cylinder radius, m (0 for boxes).
    pub radius: f64,
}

/// The mesh plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeshRecord {
    /// Domain lower corner, m.
    pub domain_min: [f64; 3],
    /// Domain upper corner, m.
    pub domain_max: [f64; 3],
    /// Background divisions.
    pub divisions: [usize; 3],
    /// Background cell size, m.
    pub background_size: f64,
    /// Vehicle surface level.
    pub surface_level: u32,
    /// Feature level.
    pub feature_level: u32,
    /// Estimated cells.
    pub estimated_cells: usize,
    /// Refinement regions.
    pub regions: Vec<RegionRecord>,
}

/// The actuator disk as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DiskRecord {
    /// Centre, m.
    pub centre: [f64; 3],
    /// Diameter, m.
    pub diameter: f64,
    /// Cell-set thickness, m.
    pub thickness: f64,
    /// Ct.
    pub ct: f64,
    /// Cp.
    pub cp: f64,
    /// Axial induction a.
    pub induction: f64,
    /// Reference point, m.
    pub upstream_point: [f64; 3],
    /// Design thrust, N.
    pub thrust: f64,
}

/// A probe.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProbeRecord {
    /// Name.
    pub name: String,
    /// Position, m.
    pub point: [f64; 3],
}

/// A sample line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineRecord {
    /// Set name (file prefix in `postProcessing/wakeLines/<t>/`).
    pub name: String,
    /// Start, m.
    pub start: [f64; 3],
    /// End, m.
    pub end: [f64; 3],
    /// Number of points.
    pub points: usize,
}

/// `towline-case.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Always [`FORMAT`].
    pub format: String,
    /// Always [`VERSION`].
    pub version: u32,
    /// Case name.
    pub name: String,
    /// `suboff-aff1` or `suboff-aff8`.
    pub vehicle: String,
    /// Frame convention: always `body` (docs/theory.md: x forward, y port, z up, origin at the nose).
    pub frame: String,
    /// Solver application.
    pub solver: String,
    /// Solved velocity field (relative to the body): `U`, or `Urel` for turns.
    pub velocity_field: String,
    /// Whether potentialFoam initialises U.
    pub potential_init: bool,
    /// Whether the propeller disk needs topoSet.
    pub topo_set: bool,
    /// Whether the case holds the half y ≥ 0 of a mirror-symmetric flow, with the centreplane a
    /// symmetry plane (docs/openfoam.md "Symmetric states on the half domain"): its forces are
    /// the half vehicle's ([`crate::read_forces`] gives the whole vehicle's) and an importer
    /// mirrors its field. Absent (false) in cases meshed whole.
    #[serde(default)]
    pub half: bool,
    /// Ranks written to decomposeParDict.
    pub ranks: usize,
    /// The specification.
    pub spec: SpecRecord,
    /// The free stream.
    pub free_stream: FreeStream,
    /// Patch names.
    pub patches: Patches,
    /// Mesh plan.
    pub mesh: MeshRecord,
    /// Actuator disk.
    pub disk: Option<DiskRecord>,
    /// Probe points, in the order of the probe files' columns.
    pub probes: Vec<ProbeRecord>,
    /// Sample lines.
    pub lines: Vec<LineRecord>,
    /// Fields sampled by probes and lines.
    pub sampled_fields: Vec<String>,
    /// The run's steps for `ranks` (name and command line), as the case writer planned them
    /// (the same steps its `Allrun` runs).
    pub steps: Vec<(String, Vec<String>)>,
    /// The files [`crate::write_case`] wrote, relative to the case (the manifest aside): what a
    /// later `write_case` into the same folder may replace.
    #[serde(default)]
    pub files: Vec<String>,
}

/// Components, with −0 written as 0.
fn arr(v: &towline_core::Vec3) -> [f64; 3] {
    [v.x + 0.0, v.y + 0.0, v.z + 0.0]
}

impl Manifest {
    /// What the case's steps depend on.
    pub fn step_inputs(&self) -> crate::steps::StepInputs<'_> {
        crate::steps::StepInputs { solver: &self.solver, topo_set: self.topo_set, potential_init: self.potential_init }
    }

    /// The manifest of a design, without its steps and files (the case writer adds them).
    pub fn of(d: &Design) -> Self {
        let s = &d.spec;
        let regions = d
            .mesh
            .regions
            .iter()
            .map(|r| match r.shape {
                Shape::Box { min, max } => {
                    RegionRecord { name: r.name.clone(), level: r.level, shape: "box".into(), a: arr(&min), b: arr(&max), radius: 0.0 }
                }
                Shape::Cylinder { p1, p2, radius } => {
                    RegionRecord { name: r.name.clone(), level: r.level, shape: "cylinder".into(), a: arr(&p1), b: arr(&p2), radius }
                }
            })
            .collect();
        Self {
            format: FORMAT.into(),
            version: VERSION,
            name: s.name.clone(),
            vehicle: s.vehicle.name().into(),
            frame: "body".into(),
            solver: d.solver.application().into(),
            velocity_field: d.solver.velocity_field().into(),
            // On AFF-8 potentialFoam's flow round the sail's and fins' sharp edges started the
            // 500k-cell runs with forces of 1e8 N and left them unconverged after 500
            // iterations; the appended vehicle starts from the uniform onset instead.
            potential_init: d.solver.potential_init() && s.vehicle != towline_vehicle::vehicle::VehicleModel::SuboffAff8,
            topo_set: d.disk.is_some(),
            half: d.half,
            ranks: s.ranks,
            spec: SpecRecord {
                velocity: arr(&s.velocity),
                angular_velocity: arr(&s.angular_velocity),
                density: s.density,
                kinematic_viscosity: s.kinematic_viscosity,
                cells: s.cells,
                iterations: s.controls.iterations,
                write_interval: s.controls.write_interval,
                residuals: [s.controls.residual_p, s.controls.residual_u, s.controls.residual_turbulence],
                turbulence_intensity: s.turbulence.intensity,
                viscosity_ratio: s.turbulence.viscosity_ratio,
                layers: s.layers,
                propeller: s.propeller.map(|p| PropellerRecord { centre_x: p.centre_x, diameter: p.diameter, thrust: p.thrust }),
            },
            free_stream: FreeStream {
                velocity_at_origin: arr(&d.free_stream),
                speed: d.speed,
                k: d.k,
                omega: d.omega,
                angular_velocity: arr(&s.angular_velocity),
                rotation_centre: d.onset.rotation_centre().map(|c| arr(&c)),
            },
            patches: Patches { vehicle: patches::VEHICLE.into(), far_field: patches::FAR_FIELD.iter().map(|p| p.to_string()).collect() },
            mesh: MeshRecord {
                domain_min: arr(&d.domain.min),
                domain_max: arr(&d.domain.max),
                divisions: d.mesh.divisions,
                background_size: d.mesh.background_size,
                surface_level: d.mesh.surface_level,
                feature_level: d.mesh.feature_level,
                estimated_cells: d.mesh.estimated_cells,
                regions,
            },
            disk: d.disk.map(|k| DiskRecord {
                centre: arr(&k.centre),
                diameter: k.diameter,
                thickness: k.thickness,
                ct: k.ct,
                cp: k.cp,
                induction: k.induction,
                upstream_point: arr(&k.upstream_point),
                thrust: k.thrust,
            }),
            probes: d.probes.iter().map(|p| ProbeRecord { name: p.name.clone(), point: arr(&p.point) }).collect(),
            lines: crate::writers::functions::lines(d)
                .into_iter()
                .map(|(name, a, b, n)| LineRecord { name, start: arr(&a), end: arr(&b), points: n })
                .collect(),
            sampled_fields: crate::writers::functions::sampled_fields(d),
            steps: Vec::new(),
            files: Vec::new(),
        }
    }

    /// Reads `towline-case.json` from a case directory.
    pub fn read(dir: &Path) -> Result<Self> {
        let path = dir.join(FILE);
        let text = std::fs::read_to_string(&path).map_err(|e| FoamError::NotACase { dir: dir.to_path_buf(), reason: e.to_string() })?;
        let m: Manifest = serde_json::from_str(&text).map_err(|e| FoamError::NotACase { dir: dir.to_path_buf(), reason: e.to_string() })?;
        if m.format != FORMAT || m.version != VERSION {
            return Err(FoamError::NotACase {
                dir: dir.to_path_buf(),
                reason: format!("format {} version {} is not {FORMAT} {VERSION}", m.format, m.version),
            });
        }
        Ok(m)
    }

    /// The JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
