//! `towline flow sample | export | forces` (SPEC §5, issue 4 item 6): the scenario's flow field
//! relative to the vehicle, in the body frame.

use crate::case;
use crate::cli::{FlowCommand, FlowExportArgs, FlowForcesArgs, FlowSampleArgs};
use crate::outputs::{load_scenario, output_failure, say_notes};
use crate::Failure;
use std::io::Write;
use std::path::Path;
use std::sync::Arc;
use towline_core::surface::Surface;
use towline_core::Vec3;
use towline_flow::body_frame::{BodyField, Onset};
use towline_io::output::{towline_flow_sample, towline_vtk_xml, OutputFile, FLOW_SAMPLE_HEADER, VTK_XML_MARK};
use towline_io::scenario::{FlowModel, Scenario};

/// The most grid points `towline flow export` writes (about 0.6 GB of VTK text at 5·10⁶).
pub const MAX_EXPORT_POINTS: usize = 5_000_000;

/// Runs a `flow` subcommand.
pub fn run(cmd: &FlowCommand) -> Result<(), Failure> {
    match cmd {
        FlowCommand::Sample(a) => sample(a),
        FlowCommand::Export(a) => export(a),
        FlowCommand::Forces(a) => forces(a),
    }
}

/// The scenario's flow relative to the body at t = 0, and the reference speed for Cp.
pub struct RelativeFlow {
    /// The field (body frame).
    pub field: Arc<dyn BodyField>,
    /// The vehicle surface, if any.
    pub surface: Option<Box<dyn Surface>>,
    /// Reference speed U∞ (the onset speed at the body origin), m/s.
    pub speed: f64,
    /// The imported CFD field, if the flow is one: which points lie outside its data.
    pub imported: Option<Arc<towline_import::ImportedField>>,
}

impl RelativeFlow {
    /// Velocity relative to the body, zero inside the vehicle; and whether `p` is inside.
    pub fn at(&self, p: &Vec3) -> (Vec3, bool) {
        let inside = self.surface.as_ref().is_some_and(|s| s.query_within(p, 0.0).is_some_and(|q| q.distance < 0.0));
        if inside {
            (Vec3::zeros(), true)
        } else {
            (self.field.relative_velocity(p), false)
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
}

fn load(path: &Path, set: &[String]) -> Result<Scenario, Failure> {
    load_scenario(Some(path), set)
}

/// Builds the relative flow of a scenario.
pub fn relative_flow(s: &Scenario) -> Result<RelativeFlow, Failure> {
    let c = case::build(s)?;
    let (velocity, angular_velocity) = case::body_state(s, c.motion.as_ref());
    let field: Arc<dyn BodyField> = match (&c.suboff, &c.imported) {
        (Some(m), _) => m.clone(),
        (_, Some(f)) => f.clone(),
        _ => Arc::new(Onset { velocity, angular_velocity }),
    };
    Ok(RelativeFlow { field, surface: c.surface, speed: velocity.norm(), imported: c.imported })
}

fn sample(a: &FlowSampleArgs) -> Result<(), Failure> {
    let s = load(&a.scenario, &a.set)?;
    let file = a.points.display().to_string();
    let bad = |m: String| Failure::BadInput(format!("{file}: {m}"));
    // The points are read, and the output checked, before the flow field is built.
    let mut reader =
        csv::ReaderBuilder::new().trim(csv::Trim::All).comment(Some(b'#')).from_path(&a.points).map_err(|e| bad(e.to_string()))?;
    let headers = reader.headers().map_err(|e| bad(e.to_string()))?.clone();
    let col = |name: &str| headers.iter().position(|h| h.eq_ignore_ascii_case(name));
    let (Some(ix), Some(iy), Some(iz)) = (col("x"), col("y"), col("z")) else {
        return Err(bad(format!("needs columns x,y,z (body frame, m); found {:?}", headers.iter().collect::<Vec<_>>())));
    };
    let mut points = Vec::new();
    for (row, rec) in reader.records().enumerate() {
        let rec = rec.map_err(|e| bad(e.to_string()))?;
        let line = rec.position().map_or(row + 2, |p| p.line() as usize);
        let get = |i: usize, name: &str| -> Result<f64, Failure> {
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
    let out = OutputFile::prepare(&a.out, a.force, towline_flow_sample, &[("--points", &a.points), ("SCENARIO", &a.scenario)])
        .map_err(output_failure)?;
    say_notes(out.notes());
    let flow = relative_flow(&s)?;
    // `outside`: 1 where an imported CFD field has no data and the free stream is given instead.
    let mut text = String::from(FLOW_SAMPLE_HEADER);
    let mut outside_count = 0usize;
    for p in &points {
        let (u, inside) = flow.at(p);
        let outside = flow.imported.as_ref().is_some_and(|f| !inside && !f.contains(p));
        outside_count += usize::from(outside);
        text.push_str(&format!(
            "{},{},{},{},{},{},{},{},{}\n",
            p.x,
            p.y,
            p.z,
            u.x,
            u.y,
            u.z,
            flow.cp(&u),
            u8::from(inside),
            u8::from(outside)
        ));
    }
    if let Some(f) = &flow.imported {
        let share = outside_count as f64 / points.len() as f64;
        if share > 0.01 {
            eprintln!(
                "towline: warning: {outside_count} of the {} points ({:.1}%) lie outside the imported field's data and got the undisturbed stream (column `outside`): {}",
                points.len(),
                100.0 * share,
                case::describe_import(f)
            );
        }
    }
    out.write_and_commit(text.as_bytes()).map_err(output_failure)?;
    Ok(())
}

fn export(a: &FlowExportArgs) -> Result<(), Failure> {
    let s = load(&a.scenario, &a.set)?;
    let ext = a.out.extension().and_then(|e| e.to_str()).unwrap_or("");
    if ext != "vti" && ext != "vtu" {
        return Err(Failure::BadInput(format!("--out {}: must end in .vti (image data) or .vtu (unstructured grid)", a.out.display())));
    }
    if !(a.spacing.is_finite() && a.spacing >= 0.005) {
        return Err(Failure::BadInput(format!("--spacing {}: must be at least 0.005 m", a.spacing)));
    }
    // A box from 0.5 m ahead of the nose to 3 m behind the tail, ±1 m across.
    let h = a.spacing;
    let (x0, x1) = (-4.356 - 3.0, 0.5);
    let (nx, ny, nz) = (((x1 - x0) / h).round() as usize + 1, (2.0 / h).round() as usize + 1, (2.0 / h).round() as usize + 1);
    let n = nx * ny * nz;
    if n > MAX_EXPORT_POINTS {
        return Err(Failure::BadInput(format!(
            "--spacing {h}: gives {nx} × {ny} × {nz} = {n} points; the limit is {MAX_EXPORT_POINTS} (a spacing of at least {:.3} m)",
            h * (n as f64 / MAX_EXPORT_POINTS as f64).cbrt()
        )));
    }
    let mut out = OutputFile::prepare(&a.out, a.force, towline_vtk_xml, &[("SCENARIO", &a.scenario)]).map_err(output_failure)?;
    say_notes(out.notes());
    let flow = relative_flow(&s)?;
    let origin = Vec3::new(x0, -1.0, -1.0);
    let point = |i: usize, j: usize, k: usize| origin + Vec3::new(i as f64, j as f64, k as f64) * h;
    let bar = crate::progress::Progress::count(n as u64, "sampling the flow", false);
    let mut vel = Vec::with_capacity(n);
    let mut inside = Vec::with_capacity(n);
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                let (u, ins) = flow.at(&point(i, j, k));
                vel.push(u);
                inside.push(ins);
            }
            bar.advance(nx as u64);
        }
    }
    bar.finish();
    let grid = ExportGrid { nx, ny, nz, h, origin };
    let vort = grid.vorticity(&vel);
    let write = |w: &mut dyn Write| -> std::io::Result<()> {
        if ext == "vti" {
            write_vti(w, &grid, &vel, &vort, &inside, &flow)
        } else {
            write_vtu(w, &grid, &vel, &vort, &inside, &flow)
        }
    };
    let io = |e: std::io::Error| Failure::RunFailed(format!("cannot write {}: {e}", a.out.display()));
    write(out.writer()).map_err(io)?;
    out.commit().map_err(output_failure)?;
    println!("{}: {nx} × {ny} × {nz} points at {h} m spacing", a.out.display());
    Ok(())
}

/// The export's regular grid: `nx × ny × nz` points `h` apart from `origin` (body frame, m).
struct ExportGrid {
    nx: usize,
    ny: usize,
    nz: usize,
    h: f64,
    origin: Vec3,
}

impl ExportGrid {
    fn idx(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.nx * (j + self.ny * k)
    }

    /// Vorticity by central differences on the grid (one-sided at the box faces), 1/s.
    fn vorticity(&self, vel: &[Vec3]) -> Vec<Vec3> {
        let diff = |i: usize, n: usize| {
            if i == 0 {
                (0, 1, 1.0)
            } else if i + 1 == n {
                (n - 2, n - 1, 1.0)
            } else {
                (i - 1, i + 1, 2.0)
            }
        };
        let h = self.h;
        let mut vort = Vec::with_capacity(vel.len());
        for k in 0..self.nz {
            for j in 0..self.ny {
                for i in 0..self.nx {
                    let (a0, a1, fa) = diff(i, self.nx);
                    let (b0, b1, fb) = diff(j, self.ny);
                    let (c0, c1, fc) = diff(k, self.nz);
                    let dx = (vel[self.idx(a1, j, k)] - vel[self.idx(a0, j, k)]) / (fa * h);
                    let dy = (vel[self.idx(i, b1, k)] - vel[self.idx(i, b0, k)]) / (fb * h);
                    let dz = (vel[self.idx(i, j, c1)] - vel[self.idx(i, j, c0)]) / (fc * h);
                    vort.push(Vec3::new(dy.z - dz.y, dz.x - dx.z, dx.y - dy.x));
                }
            }
        }
        vort
    }
}

/// The XML declaration and towline's mark (so a later export recognises the file as towline's).
fn vtk_head(w: &mut dyn Write) -> std::io::Result<()> {
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(w, "{VTK_XML_MARK} flow export {} -->", env!("CARGO_PKG_VERSION"))
}

fn point_data(w: &mut dyn Write, vel: &[Vec3], vort: &[Vec3], inside: &[bool], flow: &RelativeFlow) -> std::io::Result<()> {
    w.write_all(b"      <PointData Vectors=\"velocity\" Scalars=\"cp\">\n        <DataArray type=\"Float32\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n")?;
    for u in vel {
        writeln!(w, "{} {} {}", u.x as f32, u.y as f32, u.z as f32)?;
    }
    w.write_all(
        b"        </DataArray>\n        <DataArray type=\"Float32\" Name=\"vorticity\" NumberOfComponents=\"3\" format=\"ascii\">\n",
    )?;
    for o in vort {
        writeln!(w, "{} {} {}", o.x as f32, o.y as f32, o.z as f32)?;
    }
    w.write_all(b"        </DataArray>\n        <DataArray type=\"Float32\" Name=\"cp\" format=\"ascii\">\n")?;
    for u in vel {
        writeln!(w, "{}", flow.cp(u) as f32)?;
    }
    w.write_all(b"        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"inside\" format=\"ascii\">\n")?;
    for b in inside {
        writeln!(w, "{}", u8::from(*b))?;
    }
    w.write_all(b"        </DataArray>\n      </PointData>\n")
}

fn write_vti(w: &mut dyn Write, g: &ExportGrid, vel: &[Vec3], vort: &[Vec3], inside: &[bool], flow: &RelativeFlow) -> std::io::Result<()> {
    let (ex, ey, ez) = (g.nx - 1, g.ny - 1, g.nz - 1);
    let h = g.h;
    vtk_head(w)?;
    writeln!(w, "<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">")?;
    writeln!(
        w,
        "  <ImageData WholeExtent=\"0 {ex} 0 {ey} 0 {ez}\" Origin=\"{} {} {}\" Spacing=\"{h} {h} {h}\">",
        g.origin.x, g.origin.y, g.origin.z
    )?;
    writeln!(w, "    <Piece Extent=\"0 {ex} 0 {ey} 0 {ez}\">")?;
    point_data(w, vel, vort, inside, flow)?;
    w.write_all(b"    </Piece>\n  </ImageData>\n</VTKFile>\n")
}

fn write_vtu(w: &mut dyn Write, g: &ExportGrid, vel: &[Vec3], vort: &[Vec3], inside: &[bool], flow: &RelativeFlow) -> std::io::Result<()> {
    let (nx, ny, nz) = (g.nx, g.ny, g.nz);
    let n = nx * ny * nz;
    let cells = (nx - 1) * (ny - 1) * (nz - 1);
    vtk_head(w)?;
    writeln!(w, "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <UnstructuredGrid>")?;
    writeln!(w, "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{cells}\">")?;
    w.write_all(b"      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n")?;
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                let p = g.origin + Vec3::new(i as f64, j as f64, k as f64) * g.h;
                writeln!(w, "{} {} {}", p.x, p.y, p.z)?;
            }
        }
    }
    w.write_all(b"        </DataArray>\n      </Points>\n      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n")?;
    for k in 0..nz - 1 {
        for j in 0..ny - 1 {
            for i in 0..nx - 1 {
                writeln!(
                    w,
                    "{} {} {} {} {} {} {} {}",
                    g.idx(i, j, k),
                    g.idx(i + 1, j, k),
                    g.idx(i, j + 1, k),
                    g.idx(i + 1, j + 1, k),
                    g.idx(i, j, k + 1),
                    g.idx(i + 1, j, k + 1),
                    g.idx(i, j + 1, k + 1),
                    g.idx(i + 1, j + 1, k + 1)
                )?;
            }
        }
    }
    w.write_all(b"        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n")?;
    for c in 1..=cells {
        writeln!(w, "{}", 8 * c)?;
    }
    w.write_all(b"        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n")?;
    for _ in 0..cells {
        w.write_all(b"11\n")?;
    }
    w.write_all(b"        </DataArray>\n      </Cells>\n")?;
    point_data(w, vel, vort, inside, flow)?;
    w.write_all(b"    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n")
}

fn forces(a: &FlowForcesArgs) -> Result<(), Failure> {
    let s = load(&a.scenario, &a.set)?;
    if s.flow.model == FlowModel::Uniform {
        return Err(Failure::BadInput(format!(
            "{}",
            s.invalid(
                "flow.model",
                "\"uniform\"",
                "a uniform stream does not model the flow about the vehicle, so it has no resistance; use flow.model = \"suboff\""
            )
        )));
    }
    if s.flow.model == FlowModel::OpenFoam {
        let dir = s.flow.import.as_ref().map(|i| i.path.clone()).unwrap_or_default();
        let (f, thrust) = crate::foam::case_forces(&dir)?;
        let json = serde_json::json!({
            "vehicle": s.vehicle.model.name(),
            "source": format!("OpenFOAM case {} (forces function object, iteration {})", dir.display(), f.iteration),
            "resistance": f.resistance(),
            "friction": f.friction_resistance(),
            "pressure": f.pressure_resistance(),
            "force_body": [f.total.x, f.total.y, f.total.z],
            "propeller": thrust.is_some(),
            "thrust": thrust.unwrap_or(0.0),
        });
        println!("{}", serde_json::to_string_pretty(&json).map_err(|e| Failure::RunFailed(e.to_string()))?);
        return Ok(());
    }
    if matches!(s.flow.model, FlowModel::Vtk | FlowModel::Csv) {
        return Err(Failure::BadInput(format!(
            "{}",
            s.invalid(
                "flow.model",
                s.flow.model.name(),
                format!(
                    "a {} velocity field carries no vehicle forces; use \"openfoam\" (its forces function object) or \"suboff\"",
                    if s.flow.model == FlowModel::Vtk { "VTK" } else { "CSV" }
                )
            )
        )));
    }
    let motion = case::build_motion_for(&s)?;
    let mut s0 = s.clone();
    s0.flow.grid_spacing = f64::INFINITY;
    let model = case::suboff_flow(&s0, motion.as_ref())?;
    let f = model.forces();
    let (v, w) = case::body_state(&s, motion.as_ref());
    let json = serde_json::json!({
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
    });
    println!("{}", serde_json::to_string_pretty(&json).map_err(|e| Failure::RunFailed(e.to_string()))?);
    Ok(())
}
