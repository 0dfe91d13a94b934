//! The scenario's flow relative to the vehicle, in the body frame, for the vehicle's state at
//! t = 0: sampled at points (`flow sample`), on a grid with vorticity (`flow export`), and the
//! vehicle's forces (`flow forces`). The same disturbance fields as a run uses at t = 0.

use crate::case::Case;
use crate::error::{AppError, Result};
use crate::flow_cache::FlowCache;
use crate::manoeuvre::Manoeuvre;
use crate::state::VehicleState;
use crate::track::suboff_options;
use std::path::Path;
use std::sync::Arc;
use towline_core::surface::Surface;
use towline_core::Vec3;
use towline_flow::vehicle_flow::DisturbanceTrack;
use towline_import::ImportedField;
use towline_io::scenario::{FlowModel, Scenario};

/// The flow relative to the body, its pressure coefficient ([`RelativeFlow::pressure_coefficient`])
/// and whether each point is inside the vehicle, at every point of `grid` (x fastest), sampled in
/// parallel on rayon's threads one x row at a time; `progress` is called with the number of
/// points of each finished row.
pub fn sample_grid(
    flow: &RelativeFlow,
    grid: &towline_io::output::Grid,
    progress: &(dyn Fn(u64) + Sync),
) -> (Vec<Vec3>, Vec<f64>, Vec<bool>) {
    use rayon::prelude::*;
    let mut velocity = vec![Vec3::zeros(); grid.len()];
    let mut cp = vec![0.0; grid.len()];
    let mut inside = vec![false; grid.len()];
    let nx = grid.nx.max(1);
    velocity.par_chunks_mut(nx).zip(cp.par_chunks_mut(nx)).zip(inside.par_chunks_mut(nx)).enumerate().for_each(|(row, ((u, c), ins))| {
        let (j, k) = (row % grid.ny, row / grid.ny);
        for (i, ((ui, ci), inside_i)) in u.iter_mut().zip(c.iter_mut()).zip(ins.iter_mut()).enumerate() {
            let p = grid.point(i, j, k);
            (*ui, *inside_i) = flow.at(&p);
            *ci = flow.pressure_coefficient(&p, ui);
        }
        progress(u.len() as u64);
    });
    (velocity, cp, inside)
}

/// A `flow export` checked and its destination staged: the grid, the format (`.vti` image
/// data or `.vtu` unstructured grid, from the file name) and the encoding; nothing sampled yet.
pub struct Export {
    file: towline_io::output::OutputFile,
    path: std::path::PathBuf,
    grid: towline_io::output::Grid,
    image: bool,
    encoding: towline_io::output::VtkEncoding,
}

impl Export {
    /// Checks the file name, the spacing `h` (m) and the destination (`force`: beside files
    /// towline did not write; `inputs` are the files the export is made from, which it must not
    /// overwrite); `ascii` writes the arrays as text instead of zlib-compressed binary.
    pub fn prepare(out: &Path, h: f64, ascii: bool, force: bool, inputs: &[(&str, &Path)]) -> Result<Self> {
        let ext = out.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext != "vti" && ext != "vtu" {
            return Err(AppError::Input(format!("--out {}: must end in .vti (image data) or .vtu (unstructured grid)", out.display())));
        }
        let image = ext == "vti";
        let grid = export_grid(h)?;
        let file = towline_io::output::OutputFile::prepare(out, force, towline_io::output::towline_vtk_xml, inputs)?;
        let encoding = if ascii { towline_io::output::VtkEncoding::Ascii } else { towline_io::output::VtkEncoding::Zlib };
        Ok(Self { file, path: out.to_path_buf(), grid, image, encoding })
    }

    /// What the destination check has to say.
    pub fn notes(&self) -> &[String] {
        self.file.notes()
    }

    /// The grid to be sampled.
    pub fn grid(&self) -> &towline_io::output::Grid {
        &self.grid
    }

    /// Samples `flow` on the grid ([`sample_grid`], `progress` hears each row's points), adds
    /// the vorticity and writes the file.
    pub fn write(mut self, flow: &RelativeFlow, progress: &(dyn Fn(u64) + Sync)) -> Result<std::path::PathBuf> {
        use towline_io::output::{write_vti, write_vtu, GridData};
        let (velocity, cp, inside) = sample_grid(flow, &self.grid, progress);
        let vorticity = self.grid.vorticity(&velocity);
        let data = GridData { velocity: &velocity, vorticity: &vorticity, cp: &cp, inside: &inside };
        let written = if self.image {
            write_vti(self.file.writer(), &self.grid, &data, self.encoding)
        } else {
            write_vtu(self.file.writer(), &self.grid, &data, self.encoding)
        };
        written.map_err(|e| AppError::Failed(format!("cannot write {}: {e}", self.path.display())))?;
        Ok(self.file.commit()?)
    }
}

/// The most grid points `flow export` samples (about 0.6 GB of VTK text at 5·10⁶).
pub const MAX_EXPORT_POINTS: usize = 5_000_000;

/// The flow relative to the body at t = 0.
pub struct RelativeFlow {
    state: VehicleState,
    track: Option<DisturbanceTrack>,
    /// The vehicle surface, if any.
    pub surface: Option<std::sync::Arc<dyn Surface>>,
    /// Reference speed U∞ (the onset speed at the body origin), m/s.
    pub speed: f64,
    /// The imported CFD fields, if the flow is imported.
    pub imported: Vec<Arc<ImportedField>>,
    /// The built-in model's field at t = 0, whose static pressure gives Cp.
    suboff: Option<Arc<towline_flow::suboff_model::SuboffFlow>>,
}

/// One sampled point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// The point, body frame, m.
    pub point: Vec3,
    /// Velocity relative to the body, body frame, m/s (zero inside the vehicle).
    pub velocity: Vec3,
    /// Pressure coefficient: the built-in model's static pressure, an imported case's pressure
    /// field where it has one, else 1 − |u|²/U∞² (steady Bernoulli in the body frame) of the
    /// sampled velocity.
    pub cp: f64,
    /// Whether the point is inside the vehicle.
    pub inside: bool,
    /// Whether an imported field has no data there (the undisturbed stream is given).
    pub outside: bool,
}

impl RelativeFlow {
    /// The flow of scenario `s` at t = 0, with fields from `cache`.
    pub fn of(s: &Scenario, cache: &FlowCache) -> Result<Self> {
        let case = Case::build(s, cache)?;
        let state = VehicleState::of_pose(&case.motion.pose(0.0), &s.current, 0.0);
        let imported = case.imported().to_vec();
        let suboff = case.track.as_ref().and_then(|t| t.suboff.first().cloned());
        Ok(Self { state, track: case.track.map(|t| t.track), surface: case.surface, speed: state.velocity.norm(), imported, suboff })
    }

    /// Velocity relative to the body at `p` (zero inside the vehicle), and whether `p` is inside.
    pub fn at(&self, p: &Vec3) -> (Vec3, bool) {
        let inside = self.surface.as_ref().is_some_and(|s| s.query_within(p, 0.0).is_some_and(|q| q.distance < 0.0));
        if inside {
            return (Vec3::zeros(), true);
        }
        let onset = self.state.onset().at(p);
        let d = match &self.track {
            Some(t) => t.disturbance(&t.weights(0.0, &self.state.vector()), p),
            None => Vec3::zeros(),
        };
        (onset + d, false)
    }

    /// Pressure coefficient at `p` where the flow there is `u`: with the built-in model its static
    /// pressure ([`towline_flow::suboff_model::SuboffFlow::pressure_coefficient`]; meaningful in
    /// boundary layers and wakes); for an imported case with a pressure field, that field's
    /// kinematic pressure over ½U∞² (against the case's reference, p = 0 in the far field for
    /// the cases towline writes); otherwise from steady Bernoulli on `u` ([`Self::cp`]).
    pub fn pressure_coefficient(&self, p: &Vec3, u: &Vec3) -> f64 {
        if let Some(f) = &self.suboff {
            return f.pressure_coefficient(p);
        }
        match self.imported.iter().find_map(|f| f.pressure(p)) {
            Some(kinematic) if self.speed > 0.0 => kinematic / (0.5 * self.speed * self.speed),
            _ => self.cp(u),
        }
    }

    /// Pressure coefficient from steady Bernoulli in the body frame, 1 − |u|²/U∞².
    pub fn cp(&self, u: &Vec3) -> f64 {
        if self.speed > 0.0 {
            1.0 - u.norm_squared() / (self.speed * self.speed)
        } else {
            0.0
        }
    }

    /// The flow at one point.
    pub fn sample(&self, p: &Vec3) -> Sample {
        let (u, inside) = self.at(p);
        let outside = !inside && !self.imported.is_empty() && !self.imported.iter().any(|f| f.contains(p));
        Sample { point: *p, velocity: u, cp: self.pressure_coefficient(p, &u), inside, outside }
    }
}

/// The points of a CSV file with columns x, y, z (body frame, m); errors name the file, line and
/// column, and say "NaN" for NaN.
pub fn read_points(path: &Path) -> Result<Vec<Vec3>> {
    let file = path.display().to_string();
    let bad = |m: String| AppError::Input(format!("{file}: {m}"));
    let mut reader = csv_reader(path).map_err(|e| bad(e.to_string()))?;
    let headers = reader.headers().map_err(|e| bad(e.to_string()))?.clone();
    let col = |name: &str| headers.iter().position(|h| h.eq_ignore_ascii_case(name));
    let (Some(ix), Some(iy), Some(iz)) = (col("x"), col("y"), col("z")) else {
        return Err(bad(format!("needs columns x,y,z (body frame, m); found {:?}", headers.iter().collect::<Vec<_>>())));
    };
    let mut points = Vec::new();
    for (row, rec) in reader.records().enumerate() {
        let rec = rec.map_err(|e| bad(e.to_string()))?;
        let line = rec.position().map_or(row + 2, |p| p.line() as usize);
        let get = |i: usize, name: &str| -> Result<f64> {
            let v = rec.get(i).unwrap_or("");
            let x: f64 = v.parse().map_err(|_| bad(format!("line {line}, column `{name}`: `{v}` is not a number")))?;
            if x.is_nan() {
                Err(bad(format!("line {line}, column `{name}`: the value is NaN")))
            } else if x.is_finite() {
                Ok(x)
            } else {
                Err(bad(format!("line {line}, column `{name}`: {v} is not finite")))
            }
        };
        points.push(Vec3::new(get(ix, "x")?, get(iy, "y")?, get(iz, "z")?));
    }
    if points.is_empty() {
        return Err(bad("the header is followed by no points".to_string()));
    }
    Ok(points)
}

fn csv_reader(path: &Path) -> std::result::Result<csv::Reader<std::fs::File>, csv::Error> {
    csv::ReaderBuilder::new().trim(csv::Trim::All).comment(Some(b'#')).from_path(path)
}

/// The share of `samples` outside an imported field's data, when above 1%: a warning.
pub fn outside_warning(flow: &RelativeFlow, samples: &[Sample]) -> Option<String> {
    let f = flow.imported.first()?;
    let n = samples.iter().filter(|s| s.outside).count();
    let share = n as f64 / samples.len().max(1) as f64;
    (share > 0.01).then(|| {
        format!(
            "warning: {n} of the {} points ({:.1}%) lie outside the imported field's data and got the undisturbed stream (column `outside`): {}",
            samples.len(),
            100.0 * share,
            crate::case::describe_import(f)
        )
    })
}

/// The regular grid of `flow export` at spacing `h` (m): from 0.5 m ahead of the nose to 3 m
/// behind the tail, ±1 m across; refused beyond [`MAX_EXPORT_POINTS`].
pub fn export_grid(h: f64) -> Result<towline_io::output::Grid> {
    if !(h.is_finite() && h >= 0.005) {
        return Err(AppError::Input(format!("--spacing {h}: must be at least 0.005 m")));
    }
    let (x0, x1) = (-4.356 - 3.0, 0.5);
    let (nx, ny, nz) = (((x1 - x0) / h).round() as usize + 1, (2.0 / h).round() as usize + 1, (2.0 / h).round() as usize + 1);
    let n = nx * ny * nz;
    if n > MAX_EXPORT_POINTS {
        return Err(AppError::Input(format!(
            "--spacing {h}: gives {nx} × {ny} × {nz} = {n} points; the limit is {MAX_EXPORT_POINTS} (a spacing of at least {:.3} m)",
            h * (n as f64 / MAX_EXPORT_POINTS as f64).cbrt()
        )));
    }
    Ok(towline_io::output::Grid { nx, ny, nz, h, origin: Vec3::new(x0, -1.0, -1.0) })
}

/// The vehicle's resistance, friction and pressure parts and propeller thrust in the
/// scenario's state at t = 0, as the JSON `flow forces` prints.
pub fn forces(s: &Scenario, cache: &FlowCache) -> Result<serde_json::Value> {
    match s.flow.model {
        FlowModel::Uniform => Err(s
            .invalid(
                "flow.model",
                "\"uniform\"",
                "a uniform stream does not model the flow about the vehicle, so it has no resistance; use flow.model = \"suboff\"",
            )
            .into()),
        FlowModel::Vtk | FlowModel::Csv => Err(s
            .invalid(
                "flow.model",
                s.flow.model.name(),
                format!(
                    "a {} velocity field carries no vehicle forces; use \"openfoam\" (its forces function object) or \"suboff\"",
                    if s.flow.model == FlowModel::Vtk { "VTK" } else { "CSV" }
                ),
            )
            .into()),
        FlowModel::OpenFoam => {
            let dir = s.flow.import.as_ref().map(|i| i.path.clone()).unwrap_or_default();
            let f = towline_foam::read_forces(&dir).map_err(crate::foam::foam_error)?;
            let thrust = towline_foam::Manifest::read(&dir).ok().and_then(|m| m.spec.propeller.map(|p| p.thrust));
            Ok(serde_json::json!({
                "vehicle": s.vehicle.model.name(),
                "source": format!("OpenFOAM case {} (forces function object, iteration {})", dir.display(), f.iteration),
                "resistance": f.resistance(),
                "friction": f.friction_resistance(),
                "pressure": f.pressure_resistance(),
                "force_body": [f.total.x, f.total.y, f.total.z],
                "propeller": thrust.is_some(),
                "thrust": thrust.unwrap_or(0.0),
            }))
        }
        FlowModel::Suboff => {
            let m = Manoeuvre::of(s)?;
            let st = VehicleState::of_pose(&m.motion.pose(0.0), &s.current, m.stretches[0].rudder);
            let f = suboff_model_forces(s, &st, cache)?;
            let (v, w) = (st.velocity, st.rates);
            Ok(serde_json::json!({
                "vehicle": s.vehicle.model.name(),
                "speed": v.norm(),
                "angular_velocity_body": [w.x, w.y, w.z],
                "resistance": f.resistance,
                "friction": f.friction,
                "pressure": f.pressure,
                "propeller": s.flow.propeller,
                "thrust": f.thrust,
                "advance_speed": f.advance_speed,
                "appendage_lift_body": [f.appendage_lift.x, f.appendage_lift.y, f.appendage_lift.z],
                "hull_crossflow_force_body": [f.crossflow_force.x, f.crossflow_force.y, f.crossflow_force.z],
                "water": { "density": s.environment.density, "kinematic_viscosity": s.environment.kinematic_viscosity },
            }))
        }
    }
}

/// The built-in model's forces in state `st` (no grid: the forces need none).
pub fn suboff_model_forces(s: &Scenario, st: &VehicleState, cache: &FlowCache) -> Result<towline_flow::suboff_model::Forces> {
    let mut options = suboff_options(s, st.rudder)?;
    options.grid_spacing = f64::INFINITY;
    let model = cache.suboff(st.velocity, st.rates, &options, "its forces").map_err(|e| match e {
        AppError::Input(m) => AppError::from(s.invalid("vehicle.speed", s.vehicle.speed, m)),
        other => other,
    })?;
    Ok(model.forces())
}
