//! VTK files: legacy `.vtk` ([`legacy`]) and XML `.vtu`/`.vti`/`.vtr`/`.vts`/`.vtm` ([`xml`],
//! with the binary encodings in [`encoding`]), their cell connectivity checked entry by entry
//! ([`connectivity`]), turned into a [`Dataset`](crate::dataset::Dataset) through [`raw`].
//!
//! The velocity is the array named as asked (default `U`; exact name first, then ignoring case)
//! with three components, from `CELL_DATA` when the file has it both per cell and per point
//! (foamToVTK writes both; the cell values are the solver's own), unless point data are asked for.

pub mod connectivity;
pub mod encoding;
pub mod legacy;
pub mod raw;
pub mod xml;

use crate::dataset::{Loaded, Location, SourceInfo};
use crate::error::{ImportError, Location as At, Result};
use std::path::Path;

/// Reads the array `field` of the VTK file `path` (`location` forces cell or point data).
pub fn read_vtk(path: &Path, field: &str, location: Option<Location>) -> Result<Loaded> {
    let bytes = std::fs::read(path).map_err(|e| ImportError::io(path, e))?;
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    let is_xml = |b: &[u8]| b.windows(8).take(4096).any(|w| w == b"<VTKFile");
    if ext == "vtm" || (is_xml(&bytes) && bytes.windows(20).take(8192).any(|w| w == b"vtkMultiBlockDataSet")) {
        let target = xml::vtm_target(path, &bytes)?;
        let bytes = std::fs::read(&target).map_err(|e| ImportError::io(&target, e))?;
        return read_dataset(&target, &bytes, field, location);
    }
    read_dataset(path, &bytes, field, location)
}

/// Reads a (non-multiblock) VTK dataset file already in memory.
fn read_dataset(path: &Path, bytes: &[u8], field: &str, location: Option<Location>) -> Result<Loaded> {
    let is_xml = |b: &[u8]| b.windows(8).take(4096).any(|w| w == b"<VTKFile");
    let (geometry, arrays, format) = if bytes.starts_with(b"# vtk") || bytes.starts_with(b"# VTK") {
        legacy::read_legacy(path, bytes)?
    } else if is_xml(bytes) {
        xml::read_xml(path, bytes)?
    } else {
        return Err(ImportError::parse(
            path,
            At::Line(1),
            "neither a legacy VTK file ('# vtk DataFile Version ...') nor an XML VTK file (<VTKFile ...>)",
        ));
    };
    let array = raw::choose_array(path, &arrays, field, location)?;
    let at = array.at;
    let dataset = raw::assemble(path, geometry, array)?;
    let where_ = if at == Location::Cells { "cell" } else { "point" };
    Ok(Loaded {
        dataset,
        info: SourceInfo { path: path.to_path_buf(), format: format!("{format}, {where_} data"), field: array.name.clone(), time: None },
        pressure: None,
    })
}
