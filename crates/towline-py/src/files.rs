//! `towline.geometry` and `towline.flow_export`: the files of `towline geometry` and
//! `towline flow export`, written atomically under the results policy (docs/outputs.md).

use crate::errors::to_py;
use crate::source::load;
use pyo3::prelude::*;
use std::path::PathBuf;
use towline_app::flow_query::{Export, RelativeFlow};
use towline_app::geometry::write_stl;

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
    py.detach(|| write_stl(vehicle_name, &stl_path, resolution, force, &|_| {}))
        .map(|mesh| (mesh.triangles.len(), mesh.vertices.len(), mesh.volume(), mesh.area()))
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
    let inputs: Vec<(&str, &std::path::Path)> = path.as_deref().map(|p| ("scenario", std::path::Path::new(p))).into_iter().collect();
    let export = Export::prepare(&out, spacing, ascii, force, &inputs).map_err(to_py)?;
    let (nx, ny, nz) = (export.grid().nx, export.grid().ny, export.grid().nz);
    py.detach(|| {
        let flow = RelativeFlow::of(&scenario, &crate::cache::shared())?;
        export.write(&flow, &|_| {})
    })
    .map_err(to_py)?;
    Ok((nx, ny, nz))
}
