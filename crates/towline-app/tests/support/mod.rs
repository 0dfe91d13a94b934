//! Shared by the application tests: small OpenFOAM cases written by hand.

use std::fmt::Write;
use std::path::Path;
use towline_core::Vec3;
use towline_import::mesh::{cells::structured_hex_mesh, NO_CELL};

fn header(class: &str, object: &str, note: &str) -> String {
    format!("FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {class};\n    note \"{note}\";\n    object {object};\n}}\n")
}

/// A box of hexahedra over the hull, as a reconstructed ASCII OpenFOAM case, with a uniform
/// velocity `u` (m/s, relative to the body) in each time folder `(name, u)`.
pub fn write_case(dir: &Path, times: &[(&str, Vec3)]) {
    let n = [12usize, 4, 4];
    let (lo, hi) = (Vec3::new(-10.0, -1.5, -1.0), Vec3::new(1.0, 1.5, 1.5));
    let mut pts = Vec::new();
    for k in 0..=n[2] {
        for j in 0..=n[1] {
            for i in 0..=n[0] {
                let f = Vec3::new(i as f64 / n[0] as f64, j as f64 / n[1] as f64, k as f64 / n[2] as f64);
                pts.push(lo + (hi - lo).component_mul(&f));
            }
        }
    }
    let mesh = structured_hex_mesh(pts, [n[0] + 1, n[1] + 1, n[2] + 1]).unwrap();
    let mut internal: Vec<(Vec<u32>, u32, u32)> = Vec::new();
    let mut walls: Vec<(Vec<u32>, u32)> = Vec::new();
    for f in 0..mesh.n_faces() {
        let face = mesh.face(f).to_vec();
        if mesh.neighbour[f] == NO_CELL {
            walls.push((face, mesh.owner[f]));
        } else {
            internal.push((face, mesh.owner[f], mesh.neighbour[f]));
        }
    }
    internal.sort_by_key(|f| (f.1, f.2));
    let poly = dir.join("constant/polyMesh");
    std::fs::create_dir_all(&poly).unwrap();
    let nf = internal.len() + walls.len();
    let note = format!("nPoints:{} nCells:{} nFaces:{nf} nInternalFaces:{}", mesh.points.len(), mesh.n_cells, internal.len());
    let mut s = header("vectorField", "points", &note) + &format!("{}\n(\n", mesh.points.len());
    for p in &mesh.points {
        let _ = writeln!(s, "({} {} {})", p.x, p.y, p.z);
    }
    std::fs::write(poly.join("points"), s + ")\n").unwrap();
    let mut s = header("faceList", "faces", &note) + &format!("{nf}\n(\n");
    for f in internal.iter().map(|f| &f.0).chain(walls.iter().map(|w| &w.0)) {
        let v: Vec<String> = f.iter().map(|x| x.to_string()).collect();
        let _ = writeln!(s, "{}({})", f.len(), v.join(" "));
    }
    std::fs::write(poly.join("faces"), s + ")\n").unwrap();
    let mut s = header("labelList", "owner", &note) + &format!("{nf}\n(\n");
    for o in internal.iter().map(|f| f.1).chain(walls.iter().map(|w| w.1)) {
        let _ = writeln!(s, "{o}");
    }
    std::fs::write(poly.join("owner"), s + ")\n").unwrap();
    let mut s = header("labelList", "neighbour", &note) + &format!("{}\n(\n", internal.len());
    for f in &internal {
        let _ = writeln!(s, "{}", f.2);
    }
    std::fs::write(poly.join("neighbour"), s + ")\n").unwrap();
    let b = header("polyBoundaryMesh", "boundary", "")
        + &format!(
            "1\n(\n    farField\n    {{\n        type patch;\n        nFaces {};\n        startFace {};\n    }}\n)\n",
            walls.len(),
            internal.len()
        );
    std::fs::write(poly.join("boundary"), b).unwrap();
    for (t, u) in times {
        let u = header("volVectorField", "U", "")
            + &format!(
                "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform ({} {} {});\nboundaryField\n{{\n    farField\n    {{\n        type fixedValue;\n        value uniform ({} {} {});\n    }}\n}}\n",
                u.x, u.y, u.z, u.x, u.y, u.z
            );
        std::fs::create_dir_all(dir.join(t)).unwrap();
        std::fs::write(dir.join(t).join("U"), &u).unwrap();
    }
    std::fs::create_dir_all(dir.join("system")).unwrap();
}
