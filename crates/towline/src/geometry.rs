//! `towline geometry`: the vehicle's surface as STL.

use crate::cli::GeometryArgs;
use crate::outputs::{output_failure, say_notes};
use crate::Failure;
use towline_io::output::{towline_stl, OutputFile};
use towline_vehicle::geometry::suboff::triangulate::Resolution;
use towline_vehicle::vehicle::VehicleModel;

/// The least `--resolution`.
pub const MIN_RESOLUTION: usize = 16;
/// The largest `--resolution` (about 7.5 million triangles, 375 MB, some 4 s).
pub const MAX_RESOLUTION: usize = 1024;

/// Runs the `geometry` command.
pub fn run(args: &GeometryArgs) -> Result<(), Failure> {
    let model = match VehicleModel::parse(&args.vehicle) {
        Some(VehicleModel::None) | None => {
            return Err(Failure::BadInput(format!(
                "VEHICLE = \"{}\": must be \"suboff-aff1\" or \"suboff-aff8\" (a vehicle with a surface)",
                args.vehicle
            )))
        }
        Some(m) => m,
    };
    let n = args.resolution;
    if !(MIN_RESOLUTION..=MAX_RESOLUTION).contains(&n) || !n.is_multiple_of(4) {
        return Err(Failure::BadInput(format!(
            "--resolution {n}: must be a multiple of 4 from {MIN_RESOLUTION} to {MAX_RESOLUTION} (vertices around the hull; {MAX_RESOLUTION} gives about 7.5 million triangles, a 375 MB file)"
        )));
    }
    let out = OutputFile::prepare(&args.stl, args.force, towline_stl, &[]).map_err(output_failure)?;
    say_notes(out.notes());
    let mesh = model.mesh(&Resolution::around(n)).ok_or_else(|| Failure::BadInput(format!("{}: has no surface", model.name())))?;
    mesh.check_closed().map_err(|e| Failure::RunFailed(format!("the triangulation is not closed ({e:?}); please report this")))?;
    let bytes = mesh.to_binary_stl(&format!("towline {} body frame, m", model.name()));
    out.write_and_commit(&bytes).map_err(output_failure)?;
    println!(
        "{}: {} triangles, {} vertices, volume {:.5} m3, area {:.4} m2, closed and outward-oriented; written to {}",
        model.name(),
        mesh.triangles.len(),
        mesh.vertices.len(),
        mesh.volume(),
        mesh.area(),
        args.stl.display()
    );
    Ok(())
}
