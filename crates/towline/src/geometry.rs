//! `towline geometry`: the vehicle's surface as STL.

use crate::cli::GeometryArgs;
use crate::outputs::{failure, say_notes};
use crate::Failure;
use towline_app::geometry::write_stl;

/// Runs the `geometry` command.
pub fn run(args: &GeometryArgs) -> Result<(), Failure> {
    let mesh = write_stl(&args.vehicle, &args.stl, args.resolution, args.force, &|n| say_notes(n)).map_err(failure)?;
    println!(
        "{}: {} triangles, {} vertices, volume {:.5} m3, area {:.4} m2, closed and outward-oriented; written to {}",
        towline_app::geometry::vehicle(&args.vehicle).map_err(failure)?.name(),
        mesh.triangles.len(),
        mesh.vertices.len(),
        mesh.volume(),
        mesh.area(),
        args.stl.display()
    );
    Ok(())
}
