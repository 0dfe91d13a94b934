//! `towline geometry`: the vehicle's surface as STL.

use crate::cli::GeometryArgs;
use crate::outputs::{failure, output_failure, say_notes};
use crate::Failure;
use towline_app::geometry::{check_resolution, stl, vehicle};
use towline_io::output::{towline_stl, OutputFile};

/// Runs the `geometry` command.
pub fn run(args: &GeometryArgs) -> Result<(), Failure> {
    let model = vehicle(&args.vehicle).map_err(failure)?;
    check_resolution(args.resolution).map_err(failure)?;
    let out = OutputFile::prepare(&args.stl, args.force, towline_stl, &[]).map_err(output_failure)?;
    say_notes(out.notes());
    let (mesh, bytes) = stl(model, args.resolution).map_err(failure)?;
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
