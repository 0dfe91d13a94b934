//! Merging a decomposed case (`processor0`, `processor1`, ...) into one mesh, without
//! `reconstructPar`: the processors' points and cells are concatenated, and each pair of
//! matching `processor` patches (`procBoundaryAtoB` on A with `neighbProcNo B`, and `BtoA` on B,
//! whose faces OpenFOAM keeps in the same order) becomes internal faces, owned by A's cells with
//! B's as neighbours (A the lower-numbered processor, which is the owner side in OpenFOAM too, so
//! the merged face keeps the point order OpenFOAM's tet decomposition uses). The points of each
//! such face pair are matched by position and merged into one point, so that point
//! interpolation (cellPoint) sees the cells of both sides, as OpenFOAM's parallel point
//! interpolation does. `processorCyclic` patches stay boundaries.

use super::polymesh::FoamMesh;
use crate::dataset::BoundaryValue;
use crate::error::{ImportError, Result};
use crate::mesh::{PolyMesh, NO_CELL};
use std::collections::HashMap;
use std::path::Path;
use towline_core::Vec3;

/// One processor's mesh and cell values; `proc` is its number (from `processorN`).
#[derive(Debug, Clone)]
pub struct ProcessorPart {
    /// The processor number.
    pub proc: usize,
    /// Its mesh and patches.
    pub mesh: FoamMesh,
    /// Its cell values.
    pub values: Vec<Vec3>,
    /// What each of its faces imposes on the field (see [`super::boundary::face_conditions`]).
    pub boundary: Vec<BoundaryValue>,
}

/// A merged decomposed case: the mesh, one value per cell and one boundary entry per face.
pub type Merged = (PolyMesh, Vec<Vec3>, Vec<BoundaryValue>);

/// Merges processor parts into one mesh with one value per cell. `case` names the case in errors.
pub fn merge_processors(case: &Path, parts: &[ProcessorPart]) -> Result<Merged> {
    let mut point_off = Vec::with_capacity(parts.len());
    let mut cell_off = Vec::with_capacity(parts.len());
    let (mut np, mut nc) = (0usize, 0usize);
    let index: HashMap<usize, usize> = parts.iter().enumerate().map(|(i, p)| (p.proc, i)).collect();
    for p in parts {
        point_off.push(np);
        cell_off.push(nc);
        np += p.mesh.mesh.points.len();
        nc += p.mesh.mesh.n_cells;
    }
    // (my, neighb) -> (part index, first face, face count)
    let mut proc_patches: HashMap<(usize, usize), (usize, usize, usize)> = HashMap::new();
    for (i, p) in parts.iter().enumerate() {
        for patch in &p.mesh.patches {
            if patch.kind == "processor" {
                let nb = patch
                    .neighb_proc
                    .ok_or_else(|| ImportError::invalid(&p.mesh.dir, format!("processor patch '{}' has no neighbProcNo", patch.name)))?;
                if proc_patches.insert((p.proc, nb), (i, patch.start_face, patch.n_faces)).is_some() {
                    return Err(ImportError::invalid(
                        &p.mesh.dir.join("boundary"),
                        format!("processor patch '{}' is a second patch to processor{nb}", patch.name),
                    ));
                }
            }
        }
    }
    let mut points = Vec::with_capacity(np);
    let mut values = Vec::with_capacity(nc);
    let mut face_offsets = vec![0usize];
    let mut face_points = Vec::new();
    let mut owner = Vec::new();
    let mut neighbour = Vec::new();
    let mut boundary = Vec::new();
    // Union-find over the concatenated points: processor faces' points are merged.
    let mut root: Vec<u32> = (0..np as u32).collect();
    for (i, p) in parts.iter().enumerate() {
        let m = &p.mesh.mesh;
        points.extend_from_slice(&m.points);
        values.extend_from_slice(&p.values);
        // Which processor (if any) each face looks into.
        let mut across = vec![usize::MAX; m.n_faces()];
        for patch in p.mesh.patches.iter().filter(|pt| pt.kind == "processor") {
            let nb = patch.neighb_proc.unwrap_or(usize::MAX);
            for f in patch.start_face..patch.start_face + patch.n_faces {
                across[f] = nb;
            }
        }
        let mut k_in_patch: HashMap<usize, usize> = HashMap::new();
        for f in 0..m.n_faces() {
            let nei = if across[f] == usize::MAX {
                if m.neighbour[f] == NO_CELL {
                    NO_CELL
                } else {
                    m.neighbour[f] + cell_off[i] as u32
                }
            } else {
                let q = across[f];
                let k = {
                    let e = k_in_patch.entry(q).or_insert(0);
                    *e += 1;
                    *e - 1
                };
                if q < p.proc {
                    continue; // added from the lower-numbered side
                }
                let Some(&(j, start, count)) = proc_patches.get(&(q, p.proc)) else {
                    if !index.contains_key(&q) {
                        return Err(ImportError::invalid(
                            case,
                            format!("processor{} has a patch to processor{q}, which was not read", p.proc),
                        ));
                    }
                    return Err(ImportError::invalid(case, format!("processor{q} has no processor patch back to processor{}", p.proc)));
                };
                let mine = proc_patches[&(p.proc, q)].2;
                if count != mine {
                    return Err(ImportError::invalid(
                        case,
                        format!("processor{}→{q} has {mine} faces but processor{q}→{} has {count}", p.proc, p.proc),
                    ));
                }
                let other = &parts[j].mesh.mesh;
                let theirs = other.face(start + k);
                let mine = m.face(f);
                if theirs.len() != mine.len() {
                    return Err(ImportError::invalid(
                        case,
                        format!(
                            "processor{}→{q} face {k} has {} points but its match on processor{q} has {}",
                            p.proc,
                            mine.len(),
                            theirs.len()
                        ),
                    ));
                }
                for &b in theirs {
                    let pb = other.points[b as usize];
                    let a = *mine
                        .iter()
                        .min_by(|&&x, &&y| {
                            (m.points[x as usize] - pb).norm_squared().total_cmp(&(m.points[y as usize] - pb).norm_squared())
                        })
                        .expect("a face has points");
                    union(&mut root, a + point_off[i] as u32, b + point_off[j] as u32);
                }
                other.owner[start + k] + cell_off[j] as u32
            };
            face_points.extend(m.face(f).iter().map(|&v| v + point_off[i] as u32));
            face_offsets.push(face_points.len());
            owner.push(m.owner[f] + cell_off[i] as u32);
            neighbour.push(nei);
            boundary.push(if nei == NO_CELL {
                p.boundary.get(f).copied().unwrap_or(BoundaryValue::ZeroGradient)
            } else {
                BoundaryValue::Interior
            });
        }
    }
    // Renumber: one point per merged set, in the order of first appearance.
    let mut index = vec![u32::MAX; np];
    let mut merged_points = Vec::with_capacity(np);
    for v in 0..np {
        let r = find(&mut root, v as u32) as usize;
        if index[r] == u32::MAX {
            index[r] = merged_points.len() as u32;
            merged_points.push(points[r]);
        }
        index[v] = index[r];
    }
    for v in &mut face_points {
        *v = index[*v as usize];
    }
    let mesh = PolyMesh { points: merged_points, face_offsets, face_points, owner, neighbour, n_cells: nc };
    mesh.validate().map_err(|m| ImportError::invalid(case, format!("merged processor meshes are invalid: {m}")))?;
    Ok((mesh, values, boundary))
}

fn find(root: &mut [u32], mut v: u32) -> u32 {
    while root[v as usize] != v {
        let up = root[root[v as usize] as usize];
        root[v as usize] = up;
        v = up;
    }
    v
}

/// Joins the sets of `a` and `b`, keeping the smaller index as the root.
fn union(root: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(root, a), find(root, b));
    if ra != rb {
        let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
        root[hi as usize] = lo;
    }
}
