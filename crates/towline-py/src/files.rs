//! `towline.geometry` and `towline.flow_export`: the files of `towline geometry` and
//! `towline flow export`, written atomically under the results policy (docs/outputs.md).

use crate::errors::{input, to_py, RunError};
use crate::source::load;
use pyo3::prelude::*;
use std::path::PathBuf;
use towline_app::flow_query::{export_grid, sample_grid, RelativeFlow};
use towline_app::geometry::{check_resolution, stl, vehicle};
use towline_app::AppError;
use towline_io::output::{towline_stl, towline_vtk_xml, write_vti, write_vtu, GridData, OutputFile, VtkEncoding};

/// Writes the watertight surface of `vehicle` (`suboff-aff1`, `suboff-aff8`) as binary STL
/// at `stl_path`; returns (triangles, vertices, volume m³, area m²).
#[pyfunction]
#[pyo3(signature = (vehicle_name, stl_path, resolution=128, force=false))]
pub fn geometry(
    py: Python<'_>,
    vehicle_name: &str,
    stl_path: PathBuf,
    resolution: usize,
    force: bool,
) -> PyResult<(usize, usize, f64, f64)> {
    let model = vehicle(vehicle_name).map_err(to_py)?;
    check_resolution(resolution).map_err(to_py)?;
    let out = OutputFile::prepare(&stl_path, force, towline_stl, &[]).map_err(|e| to_py(e.into()))?;
    py.detach(|| {
        let (mesh, bytes) = stl(model, resolution)?;
        out.write_and_commit(&bytes)?;
        Ok::<_, AppError>((mesh.triangles.len(), mesh.vertices.len(), mesh.volume(), mesh.area()))
    })
    .map_err(to_py)
}

/// Samples the scenario's flow on the export grid of spacing `spacing` (m) and writes it as
/// VTK XML (`.vti` or `.vtu`, zlib-compressed unless `ascii`) at `out`; returns the grid's
/// (nx, ny, nz).
#[pyfunction]
#[pyo3(signature = (out, spacing=0.05, ascii=false, force=false, path=None, text=None, origin="<scenario built in Python>", set=Vec::new()))]
#[allow(clippy::too_many_arguments)]
pub fn flow_export(
    py: Python<'_>,
    out: PathBuf,
    spacing: f64,
    ascii: bool,
    force: bool,
    path: Option<String>,
    text: Option<String>,
    origin: &str,
    set: Vec<String>,
) -> PyResult<(usize, usize, usize)> {
    let scenario = load(path.as_deref(), text.as_deref(), origin, &set)?;
    let ext = out.extension().and_then(|e| e.to_str()).unwrap_or("").to_string();
    if ext != "vti" && ext != "vtu" {
        return Err(input(format!("out {}: must end in .vti (image data) or .vtu (unstructured grid)", out.display())));
    }
    let grid = export_grid(spacing).map_err(to_py)?;
    let inputs: Vec<(&str, &std::path::Path)> = path.as_deref().map(|p| ("scenario", std::path::Path::new(p))).into_iter().collect();
    let mut file = OutputFile::prepare(&out, force, towline_vtk_xml, &inputs).map_err(|e| to_py(e.into()))?;
    py.detach(|| {
        let flow = RelativeFlow::of(&scenario, &crate::cache::shared()).map_err(to_py)?;
        let (velocity, cp, inside) = sample_grid(&flow, &grid, &|_| {});
        let vorticity = grid.vorticity(&velocity);
        let data = GridData { velocity: &velocity, vorticity: &vorticity, cp: &cp, inside: &inside };
        let enc = if ascii { VtkEncoding::Ascii } else { VtkEncoding::Zlib };
        let written = if ext == "vti" { write_vti(file.writer(), &grid, &data, enc) } else { write_vtu(file.writer(), &grid, &data, enc) };
        written.map_err(|e| RunError::new_err(format!("cannot write {}: {e}", out.display())))?;
        file.commit().map_err(|e| to_py(e.into()))?;
        Ok((grid.nx, grid.ny, grid.nz))
    })
}
