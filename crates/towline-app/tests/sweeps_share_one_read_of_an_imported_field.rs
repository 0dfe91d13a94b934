//! The flow cache: a sweep over the paper's twelve tow points with an imported OpenFOAM field
//! reads the case once, and every run sees the same field.

use std::fmt::Write;
use std::path::Path;
use towline_app::sweep::{paper_points, run_sweep, sweep_scenarios};
use towline_app::FlowCache;
use towline_core::Vec3;
use towline_import::mesh::{cells::structured_hex_mesh, NO_CELL};

fn header(class: &str, object: &str, note: &str) -> String {
    format!("FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {class};\n    note \"{note}\";\n    object {object};\n}}\n")
}

/// A box of hexahedra over the hull holding the free stream of a 4 m/s run, as a reconstructed
/// ASCII OpenFOAM case at time 100.
fn write_case(dir: &Path) {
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
    let u = header("volVectorField", "U", "")
        + "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (-4 0 0);\nboundaryField\n{\n    farField\n    {\n        type fixedValue;\n        value uniform (-4 0 0);\n    }\n}\n";
    for t in ["0", "100"] {
        std::fs::create_dir_all(dir.join(t)).unwrap();
        std::fs::write(dir.join(t).join("U"), &u).unwrap();
    }
    std::fs::create_dir_all(dir.join("system")).unwrap();
}

#[test]
fn a_sweep_over_twelve_tow_points_reads_the_openfoam_case_once() {
    let dir = std::env::temp_dir().join(format!("towline-app-sweep-case-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    write_case(&dir);
    let set: Vec<String> = [
        "vehicle.model=suboff-aff8",
        "vehicle.speed=4.0",
        "flow.model=openfoam",
        &format!("flow.case={}", dir.display()),
        "simulation.duration=0.5",
        "simulation.vtk=false",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let scenarios = sweep_scenarios(None, &set, &paper_points()).unwrap();
    let cache = FlowCache::new();
    let mut seen = 0;
    let runs = run_sweep(scenarios, &cache, &mut |_| seen += 1).unwrap();
    assert_eq!((runs.len(), seen), (12, 12));
    assert_eq!(cache.loads(), 1, "the case was read {} times", cache.loads());
    assert_eq!(cache.builds(), 0);
    for r in &runs {
        assert!(r.outcome.error.is_none(), "{}: {:?}", r.label, r.outcome.error);
        // The field is the free stream: the buoyant cable streams aft and slightly up.
        assert!(r.outcome.summary.cable_angle_deg < 5.0, "{}: {}", r.label, r.outcome.summary.cable_angle_deg);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
