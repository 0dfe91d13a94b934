//! The layout of a towline OpenFOAM case folder: which entries OpenFOAM's runs produce (and so
//! may be removed when a case is rewritten or rerun), and where the run keeps its markers.

/// The run's marker folder inside a case (done-markers of the steps).
pub const MARKERS_DIR: &str = ".towline";

/// Whether a folder entry name is an OpenFOAM time folder (a number).
pub fn is_time_dir(name: &str) -> bool {
    name.parse::<f64>().is_ok()
}

/// Whether `rel` (a path relative to the case) is what OpenFOAM's runs of a towline case write
/// under `towline foam run`: time folders, decomposition, post-processing, logs, the run markers
/// and the mesh.
pub fn is_run_output(rel: &str) -> bool {
    let top = rel.split('/').next().unwrap_or(rel);
    is_time_dir(top)
        || top.starts_with("processor")
        || top.starts_with("log.")
        || [MARKERS_DIR, "postProcessing", "0"].contains(&top)
        || ["constant/polyMesh", "constant/extendedFeatureEdgeMesh"].contains(&rel)
        || (rel.starts_with("constant/triSurface/") && rel.ends_with(".eMesh"))
}
