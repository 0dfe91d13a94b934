//! The vehicle's surface as a watertight binary STL (`towline geometry`), with the resolution
//! checked before any work (docs/outputs.md, "Limits").

use crate::error::{AppError, Result};
use std::path::Path;
use towline_io::output::{towline_stl, OutputFile};
use towline_vehicle::geometry::mesh::TriMesh;
use towline_vehicle::geometry::suboff::triangulate::Resolution;
use towline_vehicle::vehicle::VehicleModel;

/// The least resolution (vertices around the hull).
pub const MIN_RESOLUTION: usize = 16;
/// The largest resolution (about 7.5 million triangles, 375 MB, some 4 s).
pub const MAX_RESOLUTION: usize = 1024;

/// A vehicle model with a surface, by name.
pub fn vehicle(name: &str) -> Result<VehicleModel> {
    match VehicleModel::parse(name) {
        Some(VehicleModel::None) | None => {
            Err(AppError::Input(format!("VEHICLE = \"{name}\": must be \"suboff-aff1\" or \"suboff-aff8\" (a vehicle with a surface)")))
        }
        Some(m) => Ok(m),
    }
}

/// Checks a resolution against the limits: a multiple of 4 from [`MIN_RESOLUTION`] to
/// [`MAX_RESOLUTION`].
pub fn check_resolution(n: usize) -> Result<()> {
    if !(MIN_RESOLUTION..=MAX_RESOLUTION).contains(&n) || !n.is_multiple_of(4) {
        return Err(AppError::Input(format!(
            "--resolution {n}: must be a multiple of 4 from {MIN_RESOLUTION} to {MAX_RESOLUTION} (vertices around the hull; {MAX_RESOLUTION} gives about 7.5 million triangles, a 375 MB file)"
        )));
    }
    Ok(())
}

/// The closed, outward-oriented surface mesh of `model` at resolution `n`, and its binary STL.
pub fn stl(model: VehicleModel, n: usize) -> Result<(TriMesh, Vec<u8>)> {
    check_resolution(n)?;
    let mesh = model.mesh(&Resolution::around(n)).ok_or_else(|| AppError::Input(format!("{}: has no surface", model.name())))?;
    mesh.check_closed().map_err(|e| AppError::Failed(format!("the triangulation is not closed ({e:?}); please report this")))?;
    let bytes = mesh.to_binary_stl(&format!("towline {} body frame, m", model.name()));
    Ok((mesh, bytes))
}

/// Writes the surface of vehicle `name` at `resolution` as binary STL at `path`, atomically
/// and under the results policy (`force`: beside files towline did not write); `notes` hears
/// what the destination check has to say before the work. Returns the mesh.
pub fn write_stl(name: &str, path: &Path, resolution: usize, force: bool, notes: &dyn Fn(&[String])) -> Result<TriMesh> {
    let model = vehicle(name)?;
    check_resolution(resolution)?;
    let out = OutputFile::prepare(path, force, towline_stl, &[])?;
    notes(out.notes());
    let (mesh, bytes) = stl(model, resolution)?;
    out.write_and_commit(&bytes)?;
    Ok(mesh)
}
