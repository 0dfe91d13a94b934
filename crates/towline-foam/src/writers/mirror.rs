//! `system/mirrorMeshDict`: the half mesh of a mirrored case ([`Design::mirrored`]) is
//! reflected about the centreplane y = 0. `mirrorMesh` merges the points within
//! `planeTolerance` of the plane; the background mesh puts that plane on cell faces, and
//! snappyHexMesh moves no point off it (the `centreplane` patch is a symmetry plane), so the
//! tolerance only needs to be far below the smallest cell: 1e-6 of the hull length.

use crate::design::Design;
use crate::dict::format::scalar;
use crate::dict::{system_file, Dict};
use towline_vehicle::geometry::suboff::hull;

/// The mirrorMeshDict text, or `None` when the case is meshed whole.
pub fn mirror_mesh_dict(d: &Design) -> Option<String> {
    if !d.mirrored {
        return None;
    }
    // The normal points out of the half that was meshed (toward −y, where the image goes).
    let plane = Dict::new().with("point", "(0 0 0)").with("normal", "(0 -1 0)");
    let body = Dict::new()
        .with("planeType", "pointAndNormal")
        .with("pointAndNormalDict", plane)
        .with("planeTolerance", scalar(1e-6 * hull::LENGTH));
    Some(system_file("mirrorMeshDict", &body))
}
