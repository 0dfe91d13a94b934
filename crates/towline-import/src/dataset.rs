//! What a reader returns: velocity data in the file's own frame and units, in one of three
//! layouts, plus a note of where it came from.

use crate::mesh::PolyMesh;
use std::path::PathBuf;
use towline_core::Vec3;

/// The most points, cells or list entries a file may declare (2³¹): a guard against sizes that
/// would exhaust memory before the data prove them wrong.
pub const MAX_ITEMS: usize = 1 << 31;

/// Where the values of a mesh or grid sit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    /// One value per cell (at the cell centre).
    Cells,
    /// One value per point (mesh vertex or grid node).
    Points,
}

/// What a face of the mesh imposes on the field for interpolation to the mesh points: OpenFOAM's
/// boundary condition types, reduced to what `volPointInterpolation` makes of them (see
/// [`crate::interp::cell_point`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BoundaryValue {
    /// An internal face, or a boundary face that does not bound the field for point
    /// interpolation: `empty` and coupled patches (`cyclic`, `processorCyclic`, ...).
    Interior,
    /// A stored face value (m/s): `fixedValue`, `noSlip` (zero), and every type that writes a
    /// `value` entry (`calculated`, `inletOutlet`, `freestreamVelocity`, ...).
    Fixed(Vec3),
    /// The adjacent cell's value: `zeroGradient`, and types without a stored value.
    ZeroGradient,
    /// The tangential part of the adjacent cell's value: `slip` without a stored value.
    Slip,
    /// A constraint plane (`symmetryPlane`, `symmetry`, `wedge`), identified by its patch index:
    /// the face value is the tangential part of the cell value, and point values on the patch
    /// lose their normal component.
    Symmetry(u32),
}

/// Velocity data as read from a file (file frame, file length units, m/s).
#[derive(Debug, Clone, PartialEq)]
pub enum Dataset {
    /// A polyhedral mesh with cell or point values.
    Mesh {
        /// The mesh.
        mesh: PolyMesh,
        /// Whether `values` are per cell or per point.
        at: Location,
        /// The velocities.
        values: Vec<Vec3>,
        /// For cell data: what each face imposes (one entry per face; [`BoundaryValue::Interior`]
        /// for internal faces), when the source says (OpenFOAM's `boundaryField`). `None` (VTK
        /// cell data) makes every boundary face [`BoundaryValue::ZeroGradient`].
        boundary: Option<Vec<BoundaryValue>>,
    },
    /// A rectilinear grid: node lines along x, y and z (strictly increasing), values at nodes or
    /// cells, x fastest.
    Rectilinear {
        /// Node coordinates along each axis.
        lines: [Vec<f64>; 3],
        /// Whether `values` are per node or per cell.
        at: Location,
        /// The velocities.
        values: Vec<Vec3>,
    },
    /// Scattered points.
    Cloud {
        /// Point coordinates.
        points: Vec<Vec3>,
        /// The velocities, one per point.
        values: Vec<Vec3>,
    },
}

impl Dataset {
    /// Checks that the sizes agree, the values are finite and the data span a volume (see
    /// [`crate::coverage`]); says what is wrong.
    pub fn check(&self) -> Result<(), String> {
        let values = match self {
            Dataset::Mesh { mesh, at, values, boundary } => {
                mesh.validate()?;
                crate::coverage::check_volume(&mesh.points, "mesh")?;
                if let Some(b) = boundary {
                    if b.len() != mesh.n_faces() {
                        return Err(format!("{} boundary entries for {} faces", b.len(), mesh.n_faces()));
                    }
                    if let Some(f) = (0..b.len()).find(|&f| mesh.neighbour[f] != crate::mesh::NO_CELL && b[f] != BoundaryValue::Interior) {
                        return Err(format!("internal face {f} has a boundary condition"));
                    }
                    if let Some(f) = b.iter().position(|v| matches!(v, BoundaryValue::Fixed(u) if !u.iter().all(|c| c.is_finite()))) {
                        return Err(format!("the boundary value of face {f} is not finite"));
                    }
                }
                let want = match at {
                    Location::Cells => mesh.n_cells,
                    Location::Points => mesh.points.len(),
                };
                if values.len() != want {
                    return Err(format!(
                        "{} velocities for {want} {}",
                        values.len(),
                        if *at == Location::Cells { "cells" } else { "points" }
                    ));
                }
                values
            }
            Dataset::Rectilinear { lines, at, values } => {
                for (name, l) in ["x", "y", "z"].iter().zip(lines) {
                    if l.len() < 2 {
                        return Err(format!("the grid has {} point(s) along {name}; a volume field needs at least 2", l.len()));
                    }
                    if l.iter().any(|v| !v.is_finite()) || l.windows(2).any(|w| w[1] <= w[0]) {
                        return Err(format!("the grid coordinates along {name} are not finite and strictly increasing"));
                    }
                }
                let n = |d: usize| if *at == Location::Cells { lines[d].len() - 1 } else { lines[d].len() };
                let want = n(0) * n(1) * n(2);
                if values.len() != want {
                    return Err(format!(
                        "{} velocities for a grid of {want} {}",
                        values.len(),
                        if *at == Location::Cells { "cells" } else { "nodes" }
                    ));
                }
                values
            }
            Dataset::Cloud { points, values } => {
                if points.is_empty() {
                    return Err("the point cloud has no points".into());
                }
                if points.len() != values.len() {
                    return Err(format!("{} velocities for {} points", values.len(), points.len()));
                }
                if let Some(i) = points.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
                    return Err(format!("point {i} has a non-finite coordinate"));
                }
                crate::coverage::check_volume(points, "point cloud")?;
                values
            }
        };
        if let Some(i) = values.iter().position(|v| !v.iter().all(|c| c.is_finite())) {
            return Err(format!("velocity {i} is not finite: {:?}", values[i].as_slice()));
        }
        Ok(())
    }

    /// A one-line description (layout and size).
    pub fn describe(&self) -> String {
        match self {
            Dataset::Mesh { mesh, at: Location::Cells, .. } => format!("cell data on {} cells", mesh.n_cells),
            Dataset::Mesh { mesh, at: Location::Points, .. } => {
                format!("point data on {} points ({} cells)", mesh.points.len(), mesh.n_cells)
            }
            Dataset::Rectilinear { lines, at, .. } => format!(
                "{} data on a {}×{}×{} rectilinear grid",
                if *at == Location::Cells { "cell" } else { "node" },
                lines[0].len(),
                lines[1].len(),
                lines[2].len()
            ),
            Dataset::Cloud { points, .. } => format!("point cloud of {} points", points.len()),
        }
    }
}

/// Where a dataset came from.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SourceInfo {
    /// The file or case directory read.
    pub path: PathBuf,
    /// The format, e.g. `"OpenFOAM polyMesh (binary)"`, `"VTK legacy BINARY UNSTRUCTURED_GRID"`.
    pub format: String,
    /// The field or array read (e.g. `U`).
    pub field: String,
    /// The time directory read (OpenFOAM).
    pub time: Option<String>,
}

/// A reader's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Loaded {
    /// The data.
    pub dataset: Dataset,
    /// Where they came from.
    pub info: SourceInfo,
    /// The kinematic pressure p/ρ (m²/s², as incompressible OpenFOAM solvers write it) at the
    /// dataset's cells, where the source has it (an OpenFOAM case's `p` beside `U`).
    pub pressure: Option<Vec<f64>>,
}
