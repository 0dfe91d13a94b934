//! [`ImportedField`]: an imported velocity field placed in the body frame, behind the same
//! [`BodyField`] interface as the built-in flow model.
//!
//! Loading reads the file, maps it into the body frame with the [`FrameConvention`] (positions and
//! velocities are transformed once, on load; absolute velocities become relative by adding the
//! fallback onset at each data point), and precomputes the interpolation (k-d trees, face planes,
//! gradients). A sample inside the data is interpolated; a sample outside it (outside the mesh
//! or grid, in the hull's hole, or beyond the reach of a point cloud) returns the fallback's
//! velocity, normally the undisturbed [`Onset`], and is counted: [`ImportedField::outside_count`]
//! is what a run reports in `summary.json`.
//!
//! [`Onset`]: towline_flow::body_frame::Onset

use crate::dataset::{BoundaryValue, Dataset, Loaded, Location, SourceInfo};
use crate::error::{ImportError, Result};
use crate::foam::case::TimeSelection;
use crate::frame::{FrameConvention, VelocityReference};
use crate::interp::cell_data::CellInterpolant;
use crate::interp::cell_point::CellPointInterpolant;
use crate::interp::cloud::{CloudInterpolant, CloudOptions};
use crate::interp::grid::GridInterpolant;
use crate::interp::point_data::PointInterpolant;
use crate::mesh::cells::structured_hex_mesh;
use crate::mesh::geometry::MeshGeometry;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use towline_core::Vec3;
use towline_flow::body_frame::BodyField;

/// Which file to import.
#[derive(Debug, Clone, PartialEq)]
pub enum ImportSource {
    /// An OpenFOAM case directory (reconstructed or decomposed) at a time.
    OpenFoam {
        /// The case directory (holding `constant/` and the time directories).
        case: PathBuf,
        /// Which time directory to read.
        time: TimeSelection,
    },
    /// A VTK file: legacy `.vtk`, or XML `.vtu`, `.vti`, `.vtr`, `.vts`, `.vtm`.
    Vtk {
        /// The file.
        path: PathBuf,
    },
    /// A CSV (or space/tab separated) point cloud with x, y, z, u, v, w columns.
    Csv {
        /// The file.
        path: PathBuf,
    },
}

/// How cell values on a polyhedral mesh are interpolated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellScheme {
    /// OpenFOAM's `cellPoint` (the scheme of its `probes` and `sets`): point values by inverse
    /// distance, with the boundary conditions at boundary points, and linear interpolation in the
    /// tetrahedra of each cell between the cell value and three point values. Reproduces
    /// OpenFOAM's own sampling; takes wall values at walls.
    CellPoint,
    /// `u_c + G_c (x − x_c)` with least-squares cell gradients: exact for linear fields
    /// everywhere, needs no boundary conditions, but jumps by O(h²) across faces.
    LeastSquares,
}

impl std::str::FromStr for CellScheme {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().replace(['-', '_', ' '], "").as_str() {
            "cellpoint" => Ok(CellScheme::CellPoint),
            "leastsquares" | "lsq" => Ok(CellScheme::LeastSquares),
            _ => Err(format!("unknown cell interpolation scheme '{s}' (cellPoint or leastSquares)")),
        }
    }
}

impl std::fmt::Display for CellScheme {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            CellScheme::CellPoint => "cellPoint",
            CellScheme::LeastSquares => "leastSquares",
        })
    }
}

/// How to read and place an imported field.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportOptions {
    /// The file's frame. Default: the body frame.
    pub frame: FrameConvention,
    /// The field (OpenFOAM) or array (VTK) to read. Default `"U"`.
    pub field: String,
    /// For VTK files holding the array both per cell and per point: which to use. Default
    /// `None`: cell data (the solver's own values; point data are interpolated from them).
    pub location: Option<Location>,
    /// Point-cloud interpolation parameters.
    pub cloud: CloudOptions,
    /// How cell values on a mesh are interpolated. Default `None`: [`CellScheme::CellPoint`]
    /// when the source gives the boundary conditions (OpenFOAM cases), so that samples agree with
    /// OpenFOAM's own probes; [`CellScheme::LeastSquares`] otherwise (VTK cell data).
    pub cell_scheme: Option<CellScheme>,
    /// The data hold the half y ≥ 0 (body frame) of a flow symmetric about the plane y = 0 (a
    /// half-domain OpenFOAM case towline wrote): a point at y < 0 takes the value at its mirror
    /// image, with the lateral velocity reversed. Default false.
    pub mirror_y: bool,
}

impl Default for ImportOptions {
    fn default() -> Self {
        Self {
            frame: FrameConvention::body(),
            field: "U".into(),
            location: None,
            cloud: CloudOptions::default(),
            cell_scheme: None,
            mirror_y: false,
        }
    }
}

/// What was imported, for logs and summaries.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldInfo {
    /// The file, format, field and time read.
    pub source: SourceInfo,
    /// The data layout and size, e.g. "cell data on 130374 cells".
    pub layout: String,
    /// The interpolation used.
    pub scheme: &'static str,
    /// Bounding box of the data in the body frame (min, max), m.
    pub bounds: (Vec3, Vec3),
    /// The frame convention applied on load.
    pub frame: FrameConvention,
}

enum Interpolant {
    CellPoint(CellPointInterpolant),
    Cells(CellInterpolant),
    Points(PointInterpolant),
    Grid(GridInterpolant),
    Cloud(CloudInterpolant),
}

impl Interpolant {
    #[inline]
    fn sample(&self, p: &Vec3) -> Option<Vec3> {
        match self {
            Interpolant::CellPoint(i) => i.sample(p),
            Interpolant::Cells(i) => i.sample(p),
            Interpolant::Points(i) => i.sample(p),
            Interpolant::Grid(i) => i.sample(p),
            Interpolant::Cloud(i) => i.sample(p),
        }
    }

    fn bounds(&self) -> (Vec3, Vec3) {
        match self {
            Interpolant::CellPoint(i) => i.bounds(),
            Interpolant::Cells(i) => i.bounds(),
            Interpolant::Points(i) => i.bounds(),
            Interpolant::Grid(i) => i.bounds(),
            Interpolant::Cloud(i) => i.bounds(),
        }
    }

    fn scheme(&self) -> &'static str {
        match self {
            Interpolant::CellPoint(_) => {
                "cellPoint (OpenFOAM's: inverse-distance point values with boundary conditions, linear in cell tetrahedra)"
            }
            Interpolant::Cells(_) => "cell-centred linear reconstruction (least-squares cell gradients)",
            Interpolant::Points(_) => "vertex linear expansions blended by inverse square distance",
            Interpolant::Grid(_) => "trilinear on the rectilinear grid",
            Interpolant::Cloud(_) => "k-d tree, local linear least-squares blend",
        }
    }
}

/// An imported velocity field in the body frame (m/s relative to the body), with a fallback free
/// stream outside its data and a count of the samples that needed it.
pub struct ImportedField {
    interp: Interpolant,
    /// The kinematic pressure's interpolant (least squares on the cells, the value in x), when
    /// the source has a pressure field.
    pressure: Option<Interpolant>,
    fallback: Arc<dyn BodyField>,
    outside: AtomicU64,
    info: FieldInfo,
    /// [`ImportOptions::mirror_y`].
    mirror_y: bool,
}

impl std::fmt::Debug for ImportedField {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ImportedField").field("info", &self.info).field("outside", &self.outside_count()).finish()
    }
}

impl ImportedField {
    /// Reads `source` and prepares it for sampling; `fallback` (normally the vehicle's
    /// [`Onset`](towline_flow::body_frame::Onset)) answers outside the data and converts absolute
    /// velocities.
    pub fn load(source: &ImportSource, options: &ImportOptions, fallback: Arc<dyn BodyField>) -> Result<Self> {
        let loaded = match source {
            ImportSource::OpenFoam { case, time } => crate::foam::case::read_case(case, time, &options.field)?,
            ImportSource::Vtk { path } => crate::vtk::read_vtk(path, &options.field, options.location)?,
            ImportSource::Csv { path } => crate::csv::read_csv(path)?,
        };
        Self::from_loaded(loaded, options, fallback)
    }

    /// An OpenFOAM case at `time` (see [`ImportSource::OpenFoam`]).
    pub fn from_openfoam(
        case: impl Into<PathBuf>,
        time: TimeSelection,
        options: &ImportOptions,
        fallback: Arc<dyn BodyField>,
    ) -> Result<Self> {
        Self::load(&ImportSource::OpenFoam { case: case.into(), time }, options, fallback)
    }

    /// A VTK file (see [`ImportSource::Vtk`]).
    pub fn from_vtk(path: impl Into<PathBuf>, options: &ImportOptions, fallback: Arc<dyn BodyField>) -> Result<Self> {
        Self::load(&ImportSource::Vtk { path: path.into() }, options, fallback)
    }

    /// A CSV point cloud (see [`ImportSource::Csv`]).
    pub fn from_csv(path: impl Into<PathBuf>, options: &ImportOptions, fallback: Arc<dyn BodyField>) -> Result<Self> {
        Self::load(&ImportSource::Csv { path: path.into() }, options, fallback)
    }

    /// Places data already read (by one of the readers, or built in code) in the body frame and
    /// prepares it for sampling.
    pub fn from_loaded(loaded: Loaded, options: &ImportOptions, fallback: Arc<dyn BodyField>) -> Result<Self> {
        let Loaded { dataset, info, pressure } = loaded;
        options.frame.validate()?;
        dataset.check().map_err(|m| ImportError::invalid(&info.path, m))?;
        let c = &options.cloud;
        if !(c.reach.is_finite() && c.reach > 0.0) || c.neighbours < 3 {
            return Err(ImportError::Interpolation(format!(
                "point-cloud reach must be positive and neighbours at least 3, got reach {} and {} neighbours",
                c.reach, c.neighbours
            )));
        }
        let layout = if options.mirror_y {
            format!("{}, the half y ≥ 0 of a flow symmetric about y = 0 (mirrored for y < 0)", dataset.describe())
        } else {
            dataset.describe()
        };
        let pressure = match (&dataset, pressure) {
            (Dataset::Mesh { mesh, at: Location::Cells, .. }, Some(p)) if p.len() == mesh.n_cells => {
                Some(place_pressure(mesh, &p, &options.frame).map_err(|m| ImportError::invalid(&info.path, m))?)
            }
            _ => None,
        };
        let interp = place(dataset, options, fallback.as_ref()).map_err(|m| ImportError::invalid(&info.path, m))?;
        let info = FieldInfo { source: info, layout, scheme: interp.scheme(), bounds: interp.bounds(), frame: options.frame };
        Ok(Self { interp, pressure, fallback, outside: AtomicU64::new(0), info, mirror_y: options.mirror_y })
    }

    /// The interpolated velocity at body-frame point `p` (m), or `None` outside the data. Does not
    /// count.
    #[inline]
    pub fn sample(&self, p: &Vec3) -> Option<Vec3> {
        if self.mirror_y && p.y < 0.0 {
            return self.interp.sample(&Vec3::new(p.x, -p.y, p.z)).map(|u| Vec3::new(u.x, -u.y, u.z));
        }
        self.interp.sample(p)
    }

    /// The kinematic pressure p/ρ (m²/s², the case's own reference) interpolated at body-frame
    /// point `x` (m), or `None` outside the data or when the source has no pressure field.
    #[inline]
    pub fn pressure(&self, x: &Vec3) -> Option<f64> {
        let x = if self.mirror_y && x.y < 0.0 { Vec3::new(x.x, -x.y, x.z) } else { *x };
        self.pressure.as_ref().and_then(|i| i.sample(&x)).map(|v| v.x)
    }

    /// Whether the source carried a pressure field.
    pub fn has_pressure(&self) -> bool {
        self.pressure.is_some()
    }

    /// Whether `p` lies inside the data.
    pub fn contains(&self, p: &Vec3) -> bool {
        self.sample(p).is_some()
    }

    /// How many [`BodyField::relative_velocity`] calls fell outside the data since construction or
    /// the last reset.
    pub fn outside_count(&self) -> u64 {
        self.outside.load(Ordering::Relaxed)
    }

    /// Sets the outside count back to zero.
    pub fn reset_outside_count(&self) {
        self.outside.store(0, Ordering::Relaxed);
    }

    /// What was imported.
    pub fn info(&self) -> &FieldInfo {
        &self.info
    }

    /// The field used outside the data.
    pub fn fallback(&self) -> &Arc<dyn BodyField> {
        &self.fallback
    }
}

impl BodyField for ImportedField {
    #[inline]
    fn relative_velocity(&self, p: &Vec3) -> Vec3 {
        match self.sample(p) {
            Some(u) => u,
            None => {
                self.outside.fetch_add(1, Ordering::Relaxed);
                self.fallback.relative_velocity(p)
            }
        }
    }
}

/// The pressure at the cells of `mesh` (in the file's frame) mapped into the body frame, with a
/// least-squares cell interpolant: a scalar needs no rotation, so it rides in the x component
/// of the vector interpolants. Boundaries take the adjacent cell's gradient (zero-gradient
/// walls, as simpleFoam's `p` has them).
fn place_pressure(mesh: &crate::mesh::PolyMesh, p: &[f64], frame: &FrameConvention) -> std::result::Result<Interpolant, String> {
    if let Some(k) = p.iter().position(|v| !v.is_finite()) {
        return Err(format!("p: cell {k} holds {}: every pressure must be a finite number", p[k]));
    }
    let mut mesh = mesh.clone();
    if !frame.is_identity() {
        mesh.map_points(|x| frame.position_to_body(x));
        if frame.rotation().determinant() < 0.0 {
            mesh.flip_faces();
        }
    }
    let geometry = MeshGeometry::new(&mesh);
    let values = p.iter().map(|&v| Vec3::new(v, 0.0, 0.0)).collect();
    Ok(Interpolant::Cells(CellInterpolant::new(&mesh, &geometry, values)))
}

/// Maps `dataset` into the body frame and builds its interpolant.
fn place(dataset: Dataset, options: &ImportOptions, fallback: &dyn BodyField) -> std::result::Result<Interpolant, String> {
    let frame = &options.frame;
    let absolute = frame.velocity == VelocityReference::Absolute;
    match dataset {
        Dataset::Mesh { mut mesh, at, mut values, mut boundary } => {
            if !frame.is_identity() {
                mesh.map_points(|p| frame.position_to_body(p));
                if frame.rotation().determinant() < 0.0 {
                    mesh.flip_faces();
                }
                for v in &mut values {
                    *v = frame.vector_to_body(v);
                }
                for b in boundary.iter_mut().flatten() {
                    if let BoundaryValue::Fixed(v) = b {
                        *v = frame.vector_to_body(v);
                    }
                }
            }
            let geometry = MeshGeometry::new(&mesh);
            match at {
                Location::Cells => {
                    if absolute {
                        for (v, c) in values.iter_mut().zip(&geometry.cell_centres) {
                            *v += fallback.relative_velocity(c);
                        }
                        for (b, x) in boundary.iter_mut().flatten().zip(&geometry.face_centres) {
                            if let BoundaryValue::Fixed(v) = b {
                                *v += fallback.relative_velocity(x);
                            }
                        }
                    }
                    let scheme =
                        options.cell_scheme.unwrap_or(if boundary.is_some() { CellScheme::CellPoint } else { CellScheme::LeastSquares });
                    Ok(match scheme {
                        CellScheme::CellPoint => {
                            Interpolant::CellPoint(CellPointInterpolant::new(&mesh, &geometry, values, boundary.as_deref()))
                        }
                        CellScheme::LeastSquares => Interpolant::Cells(CellInterpolant::new(&mesh, &geometry, values)),
                    })
                }
                Location::Points => {
                    if absolute {
                        for (v, p) in values.iter_mut().zip(&mesh.points) {
                            *v += fallback.relative_velocity(p);
                        }
                    }
                    Ok(Interpolant::Points(PointInterpolant::new(&mesh, &geometry, values)))
                }
            }
        }
        Dataset::Rectilinear { lines, at, values } => {
            let thin = at == Location::Cells && lines.iter().any(|l| l.len() < 3);
            match frame.axis_permutation() {
                Some(perm) if !thin => {
                    let (lines, values) = permute_grid(&lines, at, &values, frame, &perm);
                    let values = if absolute { shift_grid(&lines, at, values, fallback) } else { values };
                    Ok(Interpolant::Grid(match at {
                        Location::Points => GridInterpolant::from_nodes(lines, &values),
                        Location::Cells => GridInterpolant::from_cells(lines, &values),
                    }))
                }
                _ => {
                    // A rotated or one-cell-thick grid: as hexahedra.
                    let dims = [lines[0].len(), lines[1].len(), lines[2].len()];
                    let mut pts = Vec::with_capacity(dims[0] * dims[1] * dims[2]);
                    for &z in &lines[2] {
                        for &y in &lines[1] {
                            for &x in &lines[0] {
                                pts.push(Vec3::new(x, y, z));
                            }
                        }
                    }
                    let mesh = structured_hex_mesh(pts, dims)?;
                    place(Dataset::Mesh { mesh, at, values, boundary: None }, options, fallback)
                }
            }
        }
        Dataset::Cloud { mut points, mut values } => {
            for (p, v) in points.iter_mut().zip(values.iter_mut()) {
                *p = frame.position_to_body(p);
                *v = frame.vector_to_body(v);
                if absolute {
                    *v += fallback.relative_velocity(p);
                }
            }
            Ok(Interpolant::Cloud(CloudInterpolant::new(points, values, &options.cloud)))
        }
    }
}

/// A rectilinear grid whose file axes are body axes up to sign, re-indexed in the body frame.
fn permute_grid(
    lines: &[Vec<f64>; 3],
    at: Location,
    values: &[Vec3],
    frame: &FrameConvention,
    perm: &[(usize, f64); 3],
) -> ([Vec<f64>; 3], Vec<Vec3>) {
    // File axis feeding each body axis.
    let mut from = [0usize; 3];
    for (i, &(k, _)) in perm.iter().enumerate() {
        from[k] = i;
    }
    let body_lines: [Vec<f64>; 3] = std::array::from_fn(|k| {
        let i = from[k];
        let sign = perm[i].1;
        let mut l: Vec<f64> = lines[i].iter().map(|&f| frame.origin[k] + frame.length_scale * sign * f).collect();
        if sign < 0.0 {
            l.reverse();
        }
        l
    });
    let count = |l: &Vec<f64>| if at == Location::Cells { l.len() - 1 } else { l.len() };
    let nf = [count(&lines[0]), count(&lines[1]), count(&lines[2])];
    let nb = [nf[from[0]], nf[from[1]], nf[from[2]]];
    let mut out = Vec::with_capacity(values.len());
    for b2 in 0..nb[2] {
        for b1 in 0..nb[1] {
            for b0 in 0..nb[0] {
                let b = [b0, b1, b2];
                let f: [usize; 3] = std::array::from_fn(|i| {
                    let (k, sign) = perm[i];
                    if sign > 0.0 {
                        b[k]
                    } else {
                        nf[i] - 1 - b[k]
                    }
                });
                out.push(frame.vector_to_body(&values[f[0] + nf[0] * (f[1] + nf[1] * f[2])]));
            }
        }
    }
    (body_lines, out)
}

/// Adds the fallback onset at every node or cell centre of a body-frame grid.
fn shift_grid(lines: &[Vec<f64>; 3], at: Location, mut values: Vec<Vec3>, fallback: &dyn BodyField) -> Vec<Vec3> {
    let coords = |l: &Vec<f64>| -> Vec<f64> {
        match at {
            Location::Points => l.clone(),
            Location::Cells => l.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect(),
        }
    };
    let (x, y, z) = (coords(&lines[0]), coords(&lines[1]), coords(&lines[2]));
    let mut n = 0;
    for &zk in &z {
        for &yj in &y {
            for &xi in &x {
                values[n] += fallback.relative_velocity(&Vec3::new(xi, yj, zk));
                n += 1;
            }
        }
    }
    values
}
