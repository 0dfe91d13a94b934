//! An OpenFOAM case directory: choosing the time directory and reading the mesh and a vector
//! field at it, from the reconstructed case or, when no reconstructed time holds the field but
//! `processor*` directories do, from every processor (merged, see [`super::decomposed`]).
//!
//! Time selection: `latest` is the largest numeric time directory other than `0` when there are
//! others (the converged solution rather than the initial condition), else `0`; an explicit time
//! matches a directory name exactly or, failing that, numerically (`"292"` finds `292.0`).
//! The mesh is `<time>/polyMesh` when that exists (moving meshes, snappyHexMesh without
//! `-overwrite`), else `constant/polyMesh`.

use super::boundary::face_conditions;
use super::decomposed::{merge_processors, ProcessorPart};
use super::field::{read_scalar_field, read_vector_field_file};
use super::polymesh::{read_polymesh, FoamMesh};
use crate::dataset::{BoundaryValue, Dataset, Loaded, Location, SourceInfo};
use crate::error::{ImportError, Result};
use std::path::{Path, PathBuf};

/// Which time directory to read.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum TimeSelection {
    /// The largest numeric time other than 0 (0 when it is the only one).
    #[default]
    Latest,
    /// A time directory by name (or numeric value).
    Named(String),
}

impl std::str::FromStr for TimeSelection {
    type Err = std::convert::Infallible;
    fn from_str(s: &str) -> std::result::Result<Self, Self::Err> {
        Ok(if s.trim().eq_ignore_ascii_case("latest") { TimeSelection::Latest } else { TimeSelection::Named(s.trim().to_string()) })
    }
}

impl std::fmt::Display for TimeSelection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TimeSelection::Latest => write!(f, "latest"),
            TimeSelection::Named(t) => write!(f, "{t}"),
        }
    }
}

/// The numeric time directories of `dir`, sorted by time.
pub fn time_directories(dir: &Path) -> Result<Vec<(f64, String)>> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| ImportError::io(dir, e))? {
        let entry = entry.map_err(|e| ImportError::io(dir, e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if let Ok(t) = name.parse::<f64>() {
            if t.is_finite() && entry.path().is_dir() {
                out.push((t, name));
            }
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(out)
}

/// The time directory chosen by `sel` among `times` (as [`time_directories`] returns them).
pub fn select_time(times: &[(f64, String)], sel: &TimeSelection) -> Option<String> {
    match sel {
        // Sorted by time, the last is the largest: 0 only when it is the only one.
        TimeSelection::Latest => times.last().map(|t| t.1.clone()),
        TimeSelection::Named(name) => {
            if let Some(t) = times.iter().find(|t| &t.1 == name) {
                return Some(t.1.clone());
            }
            let v: f64 = name.parse().ok()?;
            times.iter().find(|t| (t.0 - v).abs() <= 1e-9 * v.abs().max(1.0)).map(|t| t.1.clone())
        }
    }
}

fn processor_dirs(case: &Path) -> Result<Vec<(usize, PathBuf)>> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(case).map_err(|e| ImportError::io(case, e))? {
        let entry = entry.map_err(|e| ImportError::io(case, e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if let Some(n) = name.strip_prefix("processor").and_then(|n| n.parse::<usize>().ok()) {
            if entry.path().is_dir() {
                out.push((n, entry.path()));
            }
        }
    }
    out.sort();
    Ok(out)
}

fn mesh_dir(root: &Path, time: &str) -> PathBuf {
    let moving = root.join(time).join("polyMesh");
    if super::polymesh::file_exists(&moving.join("faces")) {
        moving
    } else {
        root.join("constant").join("polyMesh")
    }
}

type Part = (FoamMesh, Vec<towline_core::Vec3>, Vec<BoundaryValue>, Option<Vec<f64>>);

/// The kinematic pressure field read beside the velocity (simpleFoam's `p`, m²/s²).
pub const PRESSURE_FIELD: &str = "p";

fn read_part(root: &Path, time: &str, field: &str) -> Result<Part> {
    let mesh = read_polymesh(&mesh_dir(root, time))?;
    let path = root.join(time).join(field);
    let file = read_vector_field_file(&path)?;
    let values = file.internal.expand(mesh.mesh.n_cells, &path)?;
    let boundary = face_conditions(&mesh, &file.boundary, &path)?;
    // The pressure where the time directory has it; a file that is there but cannot be read is
    // an error like any other, naming it.
    let p_path = root.join(time).join(PRESSURE_FIELD);
    let pressure =
        if super::polymesh::file_exists(&p_path) { Some(read_scalar_field(&p_path)?.expand(mesh.mesh.n_cells, &p_path)?) } else { None };
    Ok((mesh, values, boundary, pressure))
}

fn listing(times: &[(f64, String)]) -> String {
    if times.is_empty() {
        "none".into()
    } else {
        times.iter().map(|t| t.1.as_str()).collect::<Vec<_>>().join(", ")
    }
}

/// Reads field `field` (normally `U`) of the case `case` at the time `sel`.
pub fn read_case(case: &Path, sel: &TimeSelection, field: &str) -> Result<Loaded> {
    if !case.is_dir() {
        return Err(ImportError::io(case, std::io::Error::new(std::io::ErrorKind::NotFound, "not a case directory")));
    }
    let times = time_directories(case)?;
    let with_field: Vec<(f64, String)> =
        times.iter().filter(|t| super::polymesh::file_exists(&case.join(&t.1).join(field))).cloned().collect();
    let procs = processor_dirs(case)?;
    let ptimes: Vec<(f64, String)> = match procs.first() {
        Some((_, p0)) => time_directories(p0)?.into_iter().filter(|t| super::polymesh::file_exists(&p0.join(&t.1).join(field))).collect(),
        None => Vec::new(),
    };
    // Reconstructed unless only the processors hold the chosen time (for `latest`: unless a
    // decomposed run went further than the last reconstruction).
    let reconstructed = match sel {
        TimeSelection::Latest => match (with_field.last(), ptimes.last()) {
            (Some(r), Some(p)) if p.0 > r.0 => None,
            (Some(r), _) => Some(r.1.clone()),
            (None, _) => None,
        },
        TimeSelection::Named(_) => select_time(&with_field, sel),
    };
    if let Some(time) = reconstructed {
        let (mesh, values, boundary, pressure) = read_part(case, &time, field)?;
        let format = format!("OpenFOAM case ({})", if mesh.binary { "binary" } else { "ascii" });
        return Ok(Loaded {
            dataset: Dataset::Mesh { mesh: mesh.mesh, at: Location::Cells, values, boundary: Some(boundary) },
            info: SourceInfo { path: case.to_path_buf(), format, field: field.into(), time: Some(time) },
            pressure,
        });
    }
    if procs.is_empty() {
        return Err(ImportError::invalid(
            case,
            format!(
                "no time directory holds '{field}' for time '{sel}' (time directories: {}) and there are no processor* directories",
                listing(&times)
            ),
        ));
    }
    let time = select_time(&ptimes, sel).ok_or_else(|| {
        ImportError::invalid(
            case,
            format!(
                "no time directory holds '{field}' for time '{sel}': reconstructed times {}, processor0 times {}",
                listing(&with_field),
                listing(&ptimes)
            ),
        )
    })?;
    let mut parts = Vec::with_capacity(procs.len());
    let mut pressures = Vec::with_capacity(procs.len());
    let mut binary = false;
    for (n, dir) in &procs {
        let (mesh, values, boundary, pressure) = read_part(dir, &time, field)?;
        binary |= mesh.binary;
        parts.push(ProcessorPart { proc: *n, mesh, values, boundary });
        pressures.push(pressure);
    }
    let (mesh, values, boundary) = merge_processors(case, &parts)?;
    // The merged mesh's cells are the processors' cells in processor order, so the pressure,
    // where every processor has it, is theirs concatenated.
    let pressure = pressures.into_iter().collect::<Option<Vec<Vec<f64>>>>().map(|v| v.concat());
    let format = format!("OpenFOAM decomposed case, {} processors ({})", parts.len(), if binary { "binary" } else { "ascii" });
    Ok(Loaded {
        dataset: Dataset::Mesh { mesh, at: Location::Cells, values, boundary: Some(boundary) },
        info: SourceInfo { path: case.to_path_buf(), format, field: field.into(), time: Some(time) },
        pressure,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn latest_skips_zero_and_named_matches_numerically() {
        let times = vec![(0.0, "0".to_string()), (100.0, "100".to_string()), (292.0, "292".to_string())];
        assert_eq!(select_time(&times, &TimeSelection::Latest).unwrap(), "292");
        assert_eq!(select_time(&times[..1], &TimeSelection::Latest).unwrap(), "0");
        assert_eq!(select_time(&times, &"100.0".parse().unwrap()).unwrap(), "100");
        assert_eq!(select_time(&times, &TimeSelection::Named("0".into())).unwrap(), "0");
        assert!(select_time(&times, &TimeSelection::Named("7".into())).is_none());
        assert_eq!("latest".parse::<TimeSelection>().unwrap(), TimeSelection::Latest);
    }
}
