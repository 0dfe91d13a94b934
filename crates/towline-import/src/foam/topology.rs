//! The files of a `polyMesh` checked against each other before they become a mesh, so that an
//! error names the file, the face (or patch) and the numbers that disagree:
//!
//! - `faces`: every point label names a point of `points`;
//! - `owner` and `neighbour`: one owner per face, the internal faces (those with a neighbour)
//!   first, every cell label in range. The range is `nCells` from the `note` OpenFOAM writes in
//!   their headers when it is there; otherwise it follows from the labels themselves: the
//!   largest label cannot exceed what the faces can close (four faces per cell at least), and
//!   labels above a run of cells that no face bounds are out of range. Every cell must then be
//!   bounded by at least four faces. The note's other counts (`nPoints`, `nFaces`,
//!   `nInternalFaces`) must agree with the files;
//! - `boundary`: the patches, in file order, cover the boundary faces exactly, as OpenFOAM's
//!   `polyBoundaryMesh::checkDefinition` demands: the first starts at the first face after the
//!   internal ones, each next one where the previous ends, and the last ends at the last face.

use super::lexer::Header;
use super::polymesh::Patch;
use crate::error::{ImportError, Result};
use crate::mesh::NO_CELL;
use std::path::Path;

/// The owner/neighbour labels of a polyMesh, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct CellLabels {
    /// The owner of each face.
    pub owner: Vec<u32>,
    /// The neighbour of each face ([`NO_CELL`] on the boundary).
    pub neighbour: Vec<u32>,
    /// The number of cells.
    pub n_cells: usize,
    /// The number of internal faces (the first faces).
    pub n_internal: usize,
}

fn range(n: usize) -> String {
    match n {
        0 => "no label is valid".into(),
        n => format!("the valid range is 0..={}", n - 1),
    }
}

/// The faces' point labels as indices, each checked to name one of `n_points` points.
pub fn face_points(path: &Path, offsets: &[usize], labels: &[i64], n_points: usize) -> Result<Vec<u32>> {
    let mut out = Vec::with_capacity(labels.len());
    for (f, w) in offsets.windows(2).enumerate() {
        for (k, &l) in labels.get(w[0]..w[1]).unwrap_or(&[]).iter().enumerate() {
            match usize::try_from(l) {
                Ok(p) if p < n_points => out.push(p as u32),
                _ => {
                    return Err(ImportError::invalid(
                        path,
                        format!(
                            "face {f}: point label {l} (its point {k}) is out of range: the points file has {n_points} points, {}",
                            range(n_points)
                        ),
                    ))
                }
            }
        }
    }
    Ok(out)
}

/// Checks the note's `nPoints`, `nFaces` and `nInternalFaces` (where it gives them) against the
/// mesh read.
pub fn note_counts(path: &Path, header: &Header, n_points: usize, n_faces: usize, n_internal: usize) -> Result<()> {
    for (key, have, what) in
        [("nPoints", n_points, "points"), ("nFaces", n_faces, "faces"), ("nInternalFaces", n_internal, "internal faces")]
    {
        if let Some(n) = header.note_count(key) {
            if n != have {
                return Err(ImportError::invalid(path, format!("the header's note says {key}:{n}, but the mesh has {have} {what}")));
            }
        }
    }
    Ok(())
}

/// The number of internal faces: `neighbour`'s entries, which must be labels (or −1, a face
/// without neighbour, accepted at the end of the list).
fn internal_faces(nei_path: &Path, nei: &[i64]) -> Result<usize> {
    let mut n_internal = 0usize;
    for (f, &n) in nei.iter().enumerate() {
        if n < -1 {
            return Err(ImportError::invalid(nei_path, format!("face {f}: neighbour {n} is negative: cell labels start at 0")));
        }
        if n >= 0 {
            if f != n_internal {
                return Err(ImportError::invalid(
                    nei_path,
                    format!("face {f}: neighbour {n} after face {n_internal} without one (-1): the internal faces must come first"),
                ));
            }
            n_internal += 1;
        }
    }
    Ok(n_internal)
}

/// Checks the `owner` and `neighbour` labels (see the module documentation) for `n_faces` faces;
/// `declared` is the `nCells` of the files' note, if any.
pub fn cell_labels(
    owner_path: &Path,
    owner: &[i64],
    nei_path: &Path,
    nei: &[i64],
    n_faces: usize,
    declared: Option<usize>,
) -> Result<CellLabels> {
    if owner.len() != n_faces {
        return Err(ImportError::invalid(owner_path, format!("{} owners for {n_faces} faces (the faces file has {n_faces})", owner.len())));
    }
    if nei.len() > n_faces {
        return Err(ImportError::invalid(nei_path, format!("{} neighbours for {n_faces} faces", nei.len())));
    }
    let n_internal = internal_faces(nei_path, nei)?;
    if let Some((f, &o)) = owner.iter().enumerate().find(|(_, &o)| o < 0) {
        return Err(ImportError::invalid(owner_path, format!("face {f}: owner {o} is negative: cell labels start at 0")));
    }
    // Each cell needs 4 faces; a boundary face bounds one cell, an internal face two.
    let most = (n_faces + n_internal) / 4;
    // Every label with its file and face, owners first.
    let labels = || {
        owner
            .iter()
            .enumerate()
            .map(move |(f, &c)| (owner_path, "owner", f, c))
            .chain(nei[..n_internal].iter().enumerate().map(move |(f, &c)| (nei_path, "neighbour", f, c)))
    };
    let out_of_range = |(path, which, f, c): (&Path, &str, usize, i64), why: String| {
        ImportError::invalid(path, format!("face {f}: {which} {c} is out of range: {why}"))
    };
    let n_cells = match declared {
        Some(n) => {
            if n > most {
                return Err(ImportError::invalid(
                    owner_path,
                    format!(
                        "the header's note says nCells:{n}, but {n_faces} faces ({n_internal} internal) can close at most {most} cells"
                    ),
                ));
            }
            if let Some(bad) = labels().find(|l| l.3 as usize >= n) {
                return Err(out_of_range(bad, format!("the header's note says nCells:{n}, so {}", range(n))));
            }
            n
        }
        None => {
            let Some(max) = labels().max_by_key(|l| l.3) else { return Ok(CellLabels::empty(n_faces)) };
            if max.3 as usize >= most {
                let bad = labels().find(|l| l.3 == max.3).unwrap_or(max);
                return Err(out_of_range(
                    bad,
                    format!("{n_faces} faces ({n_internal} internal) can close at most {most} cells (4 faces each), so {}", range(most)),
                ));
            }
            max.3 as usize + 1
        }
    };
    let mut count = vec![0u32; n_cells];
    for l in labels() {
        count[l.3 as usize] += 1;
    }
    if declared.is_none() {
        // Labels beyond cells that no face bounds are beyond the mesh.
        if let Some(gap) = count.iter().position(|&k| k == 0) {
            if let Some(bad) = labels().find(|l| l.3 as usize > gap) {
                return Err(out_of_range(
                    bad,
                    format!("no face bounds cells {gap}..={}, so the mesh has {gap} cells and {}", bad.3 - 1, range(gap)),
                ));
            }
        }
    }
    if let Some(c) = count.iter().position(|&k| k < 4) {
        let faces: Vec<String> = labels().filter(|l| l.3 as usize == c).map(|l| format!("face {} ({})", l.2, l.1)).collect();
        let named = if faces.is_empty() { "no owner or neighbour entry names it".to_string() } else { faces.join(", ") };
        return Err(ImportError::invalid(
            owner_path,
            format!("cell {c} is bounded by {} faces, fewer than the 4 of a closed cell: {named}", count[c]),
        ));
    }
    let mut neighbour = vec![NO_CELL; n_faces];
    for (slot, &n) in neighbour.iter_mut().zip(&nei[..n_internal]) {
        *slot = n as u32;
    }
    Ok(CellLabels { owner: owner.iter().map(|&o| o as u32).collect(), neighbour, n_cells, n_internal })
}

impl CellLabels {
    /// No cells (a mesh without faces).
    fn empty(n_faces: usize) -> Self {
        Self { owner: Vec::new(), neighbour: vec![NO_CELL; n_faces], n_cells: 0, n_internal: 0 }
    }
}

/// Checks that the `patches` of the `boundary` file `path` cover faces `n_internal..n_faces`
/// exactly, in order.
pub fn check_patches(path: &Path, patches: &[Patch], n_internal: usize, n_faces: usize) -> Result<()> {
    let mut next = n_internal;
    let mut previous: Option<&Patch> = None;
    for p in patches {
        let bad =
            |m: String| ImportError::invalid(path, format!("patch '{}' (startFace {}, nFaces {}): {m}", p.name, p.start_face, p.n_faces));
        if p.start_face > n_faces {
            return Err(bad(format!("startFace is beyond the {n_faces} faces of the faces file")));
        }
        let end = p.start_face.checked_add(p.n_faces).filter(|&e| e <= n_faces).ok_or_else(|| {
            bad(format!(
                "the patch runs past the {n_faces} faces of the faces file (its faces would end at {})",
                p.start_face as u128 + p.n_faces as u128
            ))
        })?;
        if p.start_face < next {
            return Err(bad(match previous {
                None => format!(
                    "starts among the {n_internal} internal faces (0..{n_internal}); the first patch must start at face {n_internal}"
                ),
                Some(q) => format!(
                    "overlaps patch '{}' (faces {}..{}); it must start at face {next}, where that one ends",
                    q.name, q.start_face, next
                ),
            }));
        }
        if p.start_face > next {
            return Err(bad(format!(
                "faces {next}..{} belong to no patch; it must start at face {next}, where the {} end",
                p.start_face,
                previous.map_or("internal faces".to_string(), |q| format!("faces of patch '{}'", q.name))
            )));
        }
        next = end;
        previous = Some(p);
    }
    if next != n_faces {
        let in_patches: usize = patches.iter().map(|p| p.n_faces).sum();
        return Err(ImportError::invalid(
            path,
            format!(
                "the {} patches cover faces {n_internal}..{next}, but the faces file has {n_faces} faces: {n_internal} internal + {in_patches} patch faces = {} ≠ {n_faces}; faces {next}..{n_faces} belong to no patch",
                patches.len(),
                n_internal + in_patches
            ),
        ));
    }
    Ok(())
}
