//! Load and sampling speed of imported fields (a plain timing loop, no criterion).
//!
//! ```text
//! cargo run --release -p towline-import --example import_speed [-- CELLS_X]
//! ```
//!
//! Writes a binary OpenFOAM case of a skewed `nx × nx/2 × nx/2` hex block (default nx = 80:
//! 128,000 cells, the size of the SUBOFF check case in notes/openfoam-v1912.md) to a temporary
//! folder, loads it (with the default cellPoint scheme and with least squares), and samples one
//! million points in the mesh and around it (uniformly at
//! random, and along 1000 cable-like 3 m lines of 1000 nodes inside the mesh, which is the
//! cable's access pattern);
//! then the same
//! for point data on that mesh, a point cloud of its cell centres and a rectilinear grid. A
//! counting allocator checks that sampling allocates nothing.

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Instant;
use towline_core::Vec3;
use towline_flow::body_frame::{BodyField, Onset};
use towline_import::mesh::cells::structured_hex_mesh;
use towline_import::mesh::geometry::MeshGeometry;
use towline_import::mesh::{PolyMesh, NO_CELL};
use towline_import::{CellScheme, Dataset, ImportOptions, ImportedField, Loaded, Location, SourceInfo, TimeSelection};

struct Counting;
static ALLOCS: AtomicU64 = AtomicU64::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn mesh(nx: usize) -> PolyMesh {
    let n = [nx, nx / 2, nx / 2];
    let (lo, hi) = (Vec3::new(-4.4, -1.0, -1.0), Vec3::new(0.0, 1.0, 1.0));
    let h = (hi - lo).component_div(&Vec3::new(n[0] as f64, n[1] as f64, n[2] as f64));
    let mut pts = Vec::new();
    for k in 0..=n[2] {
        for j in 0..=n[1] {
            for i in 0..=n[0] {
                let interior = i > 0 && j > 0 && k > 0 && i < n[0] && j < n[1] && k < n[2];
                let s = if interior { ((i * 7 + j * 13 + k * 29) % 11) as f64 / 11.0 - 0.5 } else { 0.0 };
                pts.push(
                    lo + Vec3::new(i as f64 * h.x, j as f64 * h.y, k as f64 * h.z)
                        + Vec3::new(s, -0.6 * s, 0.8 * s).component_mul(&h) * 0.3,
                );
            }
        }
    }
    structured_hex_mesh(pts, [n[0] + 1, n[1] + 1, n[2] + 1]).unwrap()
}

fn field(x: &Vec3) -> Vec3 {
    Vec3::new(-4.0 + 0.3 * (2.0 * x.x).sin(), 0.1 * x.y * x.z, 0.2 * x.y)
}

/// Writes a binary OpenFOAM case (internal faces first, one `walls` patch).
fn write_case(case: &Path, m: &PolyMesh, u: &[Vec3]) {
    let dir = case.join("constant/polyMesh");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::create_dir_all(case.join("1")).unwrap();
    let head = |class: &str, object: &str| {
        format!("FoamFile\n{{\n    version 2.0;\n    format binary;\n    class {class};\n    arch \"LSB;label=32;scalar=64\";\n    object {object};\n}}\n\n")
    };
    let labels = |v: &[u32]| {
        let mut b = format!("{}\n(", v.len()).into_bytes();
        b.extend(v.iter().flat_map(|x| (*x as i32).to_le_bytes()));
        b.extend_from_slice(b")\n");
        b
    };
    let vectors = |v: &[Vec3]| {
        let mut b = format!("{}\n(", v.len()).into_bytes();
        b.extend(v.iter().flat_map(|p| [p.x, p.y, p.z]).flat_map(|c| c.to_le_bytes()));
        b.extend_from_slice(b")\n");
        b
    };
    let order: Vec<usize> =
        (0..m.n_faces()).filter(|&f| m.neighbour[f] != NO_CELL).chain((0..m.n_faces()).filter(|&f| m.neighbour[f] == NO_CELL)).collect();
    let n_internal = m.neighbour.iter().filter(|&&n| n != NO_CELL).count();
    let mut offsets = vec![0u32];
    let mut flat = Vec::new();
    for &f in &order {
        flat.extend_from_slice(m.face(f));
        offsets.push(flat.len() as u32);
    }
    let write = |name: &str, class: &str, body: Vec<u8>| {
        let mut b = head(class, name).into_bytes();
        b.extend(body);
        std::fs::write(dir.join(name), b).unwrap();
    };
    write("points", "vectorField", vectors(&m.points));
    write("faces", "faceCompactList", [labels(&offsets), labels(&flat)].concat());
    write("owner", "labelList", labels(&order.iter().map(|&f| m.owner[f]).collect::<Vec<_>>()));
    write("neighbour", "labelList", labels(&order[..n_internal].iter().map(|&f| m.neighbour[f]).collect::<Vec<_>>()));
    std::fs::write(
        dir.join("boundary"),
        format!(
            "{}1\n(\n walls\n {{\n type wall;\n nFaces {};\n startFace {n_internal};\n }}\n)\n",
            head("polyBoundaryMesh", "boundary"),
            order.len() - n_internal
        ),
    )
    .unwrap();
    let mut b = head("volVectorField", "U").into_bytes();
    b.extend_from_slice(b"dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector> ");
    b.extend(vectors(u));
    b.extend_from_slice(b";\nboundaryField { walls { type noSlip; } }\n");
    std::fs::write(case.join("1/U"), b).unwrap();
}

fn time_sampling(name: &str, f: &ImportedField, random: &[Vec3], lines: &[Vec3]) {
    time_one(&format!("{name}, random"), f, random);
    time_one(&format!("{name}, along lines"), f, lines);
}

fn time_one(name: &str, f: &ImportedField, points: &[Vec3]) {
    // Warm up, then time.
    let mut sink = Vec3::zeros();
    for p in &points[..points.len().min(10_000)] {
        sink += f.relative_velocity(p);
    }
    f.reset_outside_count();
    let before = ALLOCS.load(Ordering::Relaxed);
    let t = Instant::now();
    for p in points {
        sink += f.relative_velocity(p);
    }
    let dt = t.elapsed().as_secs_f64();
    let allocs = ALLOCS.load(Ordering::Relaxed) - before;
    println!(
        "{name:<50} {:>6.2} M points/s  ({:>6.0} ns/point, {:>5.1}% outside, {allocs} allocations while sampling) [{:.1e}]",
        points.len() as f64 / dt / 1e6,
        dt / points.len() as f64 * 1e9,
        100.0 * f.outside_count() as f64 / points.len() as f64,
        sink.norm()
    );
}

fn main() {
    let nx: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(80);
    let onset = Arc::new(Onset { velocity: Vec3::new(4.0, 0.0, 0.0), angular_velocity: Vec3::zeros() });
    let m = mesh(nx);
    let g = MeshGeometry::new(&m);
    let cell_u: Vec<Vec3> = g.cell_centres.iter().map(field).collect();
    println!("mesh: {} cells, {} faces, {} points", m.n_cells, m.n_faces(), m.points.len());

    // Sample points: a 1e6-point pseudo-random cloud over a box 10% larger than the mesh.
    let mut seed = 0x9E3779B97F4A7C15u64;
    let mut rnd = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let points: Vec<Vec3> = (0..1_000_000).map(|_| Vec3::new(-4.62 + 4.84 * rnd(), -1.1 + 2.2 * rnd(), -1.1 + 2.2 * rnd())).collect();
    // Cable-like: 1000 straight 3 m lines of 1000 nodes from random tow points, trailing aft
    // inside the mesh.
    let mut cables = Vec::with_capacity(1_000_000);
    for _ in 0..1000 {
        let a = Vec3::new(-1.3 * rnd(), -0.5 + rnd(), -0.5 + rnd());
        let d = Vec3::new(-1.0, 0.3 * (rnd() - 0.5), 0.3 * (rnd() - 0.5)).normalize() * 3.0;
        cables.extend((0..1000).map(|k| a + d * (k as f64 / 999.0)));
    }
    let points = (points, cables);

    let dir = std::env::temp_dir().join(format!("towline-import-speed-{}", std::process::id()));
    write_case(&dir, &m, &cell_u);
    let t = Instant::now();
    let foam = ImportedField::from_openfoam(&dir, TimeSelection::Latest, &ImportOptions::default(), onset.clone()).unwrap();
    println!("load OpenFOAM binary case + precompute (cellPoint, the default): {:.2} s", t.elapsed().as_secs_f64());
    time_sampling("OpenFOAM cell data, cellPoint", &foam, &points.0, &points.1);
    drop(foam);
    let t = Instant::now();
    let lsq = ImportOptions { cell_scheme: Some(CellScheme::LeastSquares), ..ImportOptions::default() };
    let foam = ImportedField::from_openfoam(&dir, TimeSelection::Latest, &lsq, onset.clone()).unwrap();
    println!("load OpenFOAM binary case + precompute (least squares): {:.2} s", t.elapsed().as_secs_f64());
    let _ = std::fs::remove_dir_all(&dir);
    time_sampling("OpenFOAM cell data, least squares", &foam, &points.0, &points.1);
    drop(foam);

    let info = SourceInfo::default();
    let t = Instant::now();
    let pd = ImportedField::from_loaded(
        Loaded {
            dataset: Dataset::Mesh { mesh: m.clone(), at: Location::Points, values: m.points.iter().map(field).collect(), boundary: None },
            info: info.clone(),
            pressure: None,
        },
        &ImportOptions::default(),
        onset.clone(),
    )
    .unwrap();
    println!("precompute point data: {:.2} s", t.elapsed().as_secs_f64());
    time_sampling("mesh point data", &pd, &points.0, &points.1);

    let t = Instant::now();
    let cloud = ImportedField::from_loaded(
        Loaded { dataset: Dataset::Cloud { points: g.cell_centres.clone(), values: cell_u.clone() }, info: info.clone(), pressure: None },
        &ImportOptions::default(),
        onset.clone(),
    )
    .unwrap();
    println!("precompute point cloud of {} points: {:.2} s", g.cell_centres.len(), t.elapsed().as_secs_f64());
    time_sampling("point cloud (k-d tree, linear blend)", &cloud, &points.0, &points.1);

    let l = |a: f64, b: f64, n: usize| (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect::<Vec<f64>>();
    let lines = [l(-4.4, 0.0, nx), l(-1.0, 1.0, nx / 2), l(-1.0, 1.0, nx / 2)];
    let mut gv = Vec::new();
    for &z in &lines[2] {
        for &y in &lines[1] {
            for &x in &lines[0] {
                gv.push(field(&Vec3::new(x, y, z)));
            }
        }
    }
    let grid = ImportedField::from_loaded(
        Loaded { dataset: Dataset::Rectilinear { lines, at: Location::Points, values: gv }, info, pressure: None },
        &ImportOptions::default(),
        onset,
    )
    .unwrap();
    time_sampling("rectilinear grid (trilinear)", &grid, &points.0, &points.1);
}
