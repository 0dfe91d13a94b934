//! Writers of small synthetic OpenFOAM cases and VTK files for the integration tests, and a
//! linear test field.
#![allow(dead_code)]

use base64::Engine;
use flate2::write::ZlibEncoder;
use nalgebra::Matrix3;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use towline_core::Vec3;
use towline_flow::body_frame::{BodyField, Onset};
use towline_import::mesh::cells::structured_hex_mesh;
use towline_import::mesh::{PolyMesh, NO_CELL};

/// A scratch directory removed on drop.
pub struct TempDir(pub PathBuf);

impl TempDir {
    pub fn new(name: &str) -> Self {
        let p = std::env::temp_dir().join(format!("towline-import-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        Self(p)
    }
    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The linear test field u = a + B x (m/s).
pub fn linear(x: &Vec3) -> Vec3 {
    let a = Vec3::new(-4.0, 0.3, -0.1);
    let b = Matrix3::new(0.5, -1.0, 2.0, 0.0, 0.3, -0.7, 1.1, 0.2, -0.4);
    a + b * x
}

/// A fallback onset of a body moving at 4 m/s forward.
pub fn onset() -> Arc<Onset> {
    Arc::new(Onset { velocity: Vec3::new(4.0, 0.0, 0.0), angular_velocity: Vec3::new(0.0, 0.0, 0.1) })
}

pub fn onset_at(x: &Vec3) -> Vec3 {
    onset().relative_velocity(x)
}

/// Points of an `n` block over `lo..hi` with interior points displaced by `skew` spacings.
pub fn block_points(n: [usize; 3], lo: Vec3, hi: Vec3, skew: f64) -> Vec<Vec3> {
    let dims = [n[0] + 1, n[1] + 1, n[2] + 1];
    let h = (hi - lo).component_div(&Vec3::new(n[0] as f64, n[1] as f64, n[2] as f64));
    let mut pts = Vec::new();
    for k in 0..dims[2] {
        for j in 0..dims[1] {
            for i in 0..dims[0] {
                let interior = [i, j, k].iter().zip(&dims).all(|(&a, &d)| a > 0 && a + 1 < d);
                let s = if interior { ((i * 7 + j * 13 + k * 29) % 11) as f64 / 11.0 - 0.5 } else { 0.0 };
                pts.push(
                    lo + Vec3::new(i as f64 * h.x, j as f64 * h.y, k as f64 * h.z)
                        + Vec3::new(s, -0.6 * s, 0.8 * s).component_mul(&h) * skew,
                );
            }
        }
    }
    pts
}

/// A skewed hex block.
pub fn block(n: [usize; 3], lo: Vec3, hi: Vec3, skew: f64) -> PolyMesh {
    structured_hex_mesh(block_points(n, lo, hi, skew), [n[0] + 1, n[1] + 1, n[2] + 1]).unwrap()
}

/// Cell centres as the crate computes them.
pub fn centres(mesh: &PolyMesh) -> Vec<Vec3> {
    towline_import::mesh::geometry::MeshGeometry::new(mesh).cell_centres
}

fn header(binary: bool, class: &str, location: &str, object: &str, note: Option<&str>) -> String {
    format!(
        "/*--------------------------------*- C++ -*----------------------------------*\\\n  test writer\n\\*---------------------------------------------------------------------------*/\nFoamFile\n{{\n    version     2.0;\n    format      {};\n    class       {class};\n    arch        \"LSB;label=32;scalar=64\";\n{}    location    \"{location}\";\n    object      {object};\n}}\n// * * * * * * * * * * //\n\n",
        if binary { "binary" } else { "ascii" },
        note.map(|n| format!("    note        \"{n}\";\n")).unwrap_or_default()
    )
}

fn label_list(binary: bool, v: &[u32]) -> Vec<u8> {
    let mut out = format!("{}\n(", v.len()).into_bytes();
    if binary {
        for x in v {
            out.extend_from_slice(&(*x as i32).to_le_bytes());
        }
    } else {
        out.push(b'\n');
        for x in v {
            out.extend_from_slice(format!("{x}\n").as_bytes());
        }
    }
    out.extend_from_slice(b")\n");
    out
}

fn vector_list(binary: bool, v: &[Vec3]) -> Vec<u8> {
    let mut out = format!("{}\n(", v.len()).into_bytes();
    if binary {
        for p in v {
            for c in p.iter() {
                out.extend_from_slice(&c.to_le_bytes());
            }
        }
    } else {
        out.push(b'\n');
        for p in v {
            out.extend_from_slice(format!("({:e} {:e} {:e})\n", p.x, p.y, p.z).as_bytes());
        }
    }
    out.extend_from_slice(b")\n");
    out
}

/// A patch to write: name, type, face list (point loops), owner cells, processor numbers.
pub struct PatchOut {
    pub name: String,
    pub kind: String,
    pub faces: Vec<Vec<u32>>,
    pub owners: Vec<u32>,
    pub procs: Option<(usize, usize)>,
}

/// Writes a polyMesh directory from internal faces (owner, neighbour) and patches.
pub fn write_polymesh(dir: &Path, binary: bool, points: &[Vec3], internal: &[(Vec<u32>, u32, u32)], patches: &[PatchOut], n_cells: usize) {
    std::fs::create_dir_all(dir).unwrap();
    let mut faces: Vec<&Vec<u32>> = internal.iter().map(|f| &f.0).collect();
    let mut owner: Vec<u32> = internal.iter().map(|f| f.1).collect();
    let neighbour: Vec<u32> = internal.iter().map(|f| f.2).collect();
    for p in patches {
        faces.extend(p.faces.iter());
        owner.extend_from_slice(&p.owners);
    }
    let note = format!("nPoints:{} nCells:{n_cells} nFaces:{} nInternalFaces:{}", points.len(), faces.len(), internal.len());
    let mut b = header(binary, "vectorField", "constant/polyMesh", "points", None).into_bytes();
    b.extend(vector_list(binary, points));
    std::fs::write(dir.join("points"), b).unwrap();
    let mut b;
    if binary {
        b = header(true, "faceCompactList", "constant/polyMesh", "faces", None).into_bytes();
        let mut offsets = vec![0u32];
        let mut flat = Vec::new();
        for f in &faces {
            flat.extend_from_slice(f);
            offsets.push(flat.len() as u32);
        }
        b.extend(label_list(true, &offsets));
        b.extend(label_list(true, &flat));
    } else {
        b = header(false, "faceList", "constant/polyMesh", "faces", None).into_bytes();
        b.extend_from_slice(format!("{}\n(\n", faces.len()).as_bytes());
        for f in &faces {
            let s: Vec<String> = f.iter().map(|v| v.to_string()).collect();
            b.extend_from_slice(format!("{}({})\n", f.len(), s.join(" ")).as_bytes());
        }
        b.extend_from_slice(b")\n");
    }
    std::fs::write(dir.join("faces"), b).unwrap();
    let mut b = header(binary, "labelList", "constant/polyMesh", "owner", Some(&note)).into_bytes();
    b.extend(label_list(binary, &owner));
    std::fs::write(dir.join("owner"), b).unwrap();
    let mut b = header(binary, "labelList", "constant/polyMesh", "neighbour", Some(&note)).into_bytes();
    b.extend(label_list(binary, &neighbour));
    std::fs::write(dir.join("neighbour"), b).unwrap();
    let mut s = header(binary, "polyBoundaryMesh", "constant/polyMesh", "boundary", None);
    s.push_str(&format!("{}\n(\n", patches.len()));
    let mut start = internal.len();
    for p in patches {
        s.push_str(&format!("    {}\n    {{\n        type            {};\n        inGroups        1({});\n        nFaces          {};\n        startFace       {};\n", p.name, p.kind, p.kind, p.faces.len(), start));
        if let Some((me, nb)) = p.procs {
            s.push_str(&format!("        matchTolerance  0.0001;\n        transform       unknown;\n        myProcNo        {me};\n        neighbProcNo    {nb};\n"));
        }
        s.push_str("    }\n");
        start += p.faces.len();
    }
    s.push_str(")\n\n// ************************************************************************* //\n");
    std::fs::write(dir.join("boundary"), s).unwrap();
}

/// Writes a volVectorField file.
pub fn write_vector_field(path: &Path, binary: bool, name: &str, values: &[Vec3]) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let mut b = header(binary, "volVectorField", "1", name, None).into_bytes();
    b.extend_from_slice(b"dimensions      [0 1 -1 0 0 0 0];\n\ninternalField   nonuniform List<vector> ");
    b.extend(vector_list(binary, values));
    b.extend_from_slice(b";\n\nboundaryField\n{\n    #includeEtc \"caseDicts/setConstraintTypes\"\n    walls\n    {\n        type            noSlip;\n    }\n}\n");
    std::fs::write(path, b).unwrap();
}

/// Writes a volScalarField file (e.g. the kinematic pressure `p`), zero gradient on the walls.
#[allow(dead_code)]
pub fn write_scalar_field(path: &Path, binary: bool, name: &str, values: &[f64]) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let mut b = header(binary, "volScalarField", "1", name, None).into_bytes();
    b.extend_from_slice(b"dimensions      [0 2 -2 0 0 0 0];\n\ninternalField   nonuniform List<scalar> ");
    b.extend_from_slice(format!("{}\n(", values.len()).as_bytes());
    if binary {
        for v in values {
            b.extend_from_slice(&v.to_le_bytes());
        }
    } else {
        b.push(b'\n');
        for v in values {
            b.extend_from_slice(format!("{v:e}\n").as_bytes());
        }
    }
    b.extend_from_slice(b")\n;\n\nboundaryField\n{\n    walls\n    {\n        type            zeroGradient;\n    }\n}\n");
    std::fs::write(path, b).unwrap();
}

/// Splits a mesh into internal faces and one boundary patch `walls`.
fn split_faces(mesh: &PolyMesh) -> (Vec<(Vec<u32>, u32, u32)>, PatchOut) {
    let mut internal = Vec::new();
    let mut walls = PatchOut { name: "walls".into(), kind: "wall".into(), faces: vec![], owners: vec![], procs: None };
    for f in 0..mesh.n_faces() {
        let face = mesh.face(f).to_vec();
        if mesh.neighbour[f] == NO_CELL {
            walls.faces.push(face);
            walls.owners.push(mesh.owner[f]);
        } else {
            internal.push((face, mesh.owner[f], mesh.neighbour[f]));
        }
    }
    (internal, walls)
}

/// Writes a reconstructed case: `constant/polyMesh`, `0/U` (uniform zero) and `<time>/U`.
pub fn write_case(case: &Path, mesh: &PolyMesh, values: &[Vec3], binary: bool, time: &str) {
    let (internal, walls) = split_faces(mesh);
    write_polymesh(&case.join("constant/polyMesh"), binary, &mesh.points, &internal, &[walls], mesh.n_cells);
    write_uniform_u(&case.join("0/U"));
    write_vector_field(&case.join(time).join("U"), binary, "U", values);
    std::fs::create_dir_all(case.join("system")).unwrap();
}

/// A `0/U` with `internalField uniform (0 0 0)`.
pub fn write_uniform_u(path: &Path) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let mut s = header(false, "volVectorField", "0", "U", None);
    s.push_str("dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\nboundaryField { walls { type noSlip; } }\n");
    std::fs::write(path, s).unwrap();
}

/// Writes a decomposed case: cell c goes to processor `proc_of[c]`.
pub fn write_decomposed(case: &Path, mesh: &PolyMesh, values: &[Vec3], proc_of: &[usize], binary: bool, time: &str) {
    let nproc = proc_of.iter().max().unwrap() + 1;
    write_uniform_u(&case.join("0/U"));
    std::fs::create_dir_all(case.join("system")).unwrap();
    for p in 0..nproc {
        let cells: Vec<usize> = (0..mesh.n_cells).filter(|&c| proc_of[c] == p).collect();
        let mut local_cell = vec![u32::MAX; mesh.n_cells];
        for (i, &c) in cells.iter().enumerate() {
            local_cell[c] = i as u32;
        }
        let mut local_point = vec![u32::MAX; mesh.points.len()];
        let mut points = Vec::new();
        let mut map = |v: u32, points: &mut Vec<Vec3>| {
            if local_point[v as usize] == u32::MAX {
                local_point[v as usize] = points.len() as u32;
                points.push(mesh.points[v as usize]);
            }
            local_point[v as usize]
        };
        let mut internal = Vec::new();
        let mut walls = PatchOut { name: "walls".into(), kind: "wall".into(), faces: vec![], owners: vec![], procs: None };
        let mut proc_patches: Vec<PatchOut> = (0..nproc)
            .map(|q| PatchOut {
                name: format!("procBoundary{p}to{q}"),
                kind: "processor".into(),
                faces: vec![],
                owners: vec![],
                procs: Some((p, q)),
            })
            .collect();
        for f in 0..mesh.n_faces() {
            let (o, n) = (mesh.owner[f] as usize, mesh.neighbour[f]);
            let face: Vec<u32> = mesh.face(f).to_vec();
            if n == NO_CELL {
                if proc_of[o] == p {
                    let lf = face.iter().map(|&v| map(v, &mut points)).collect();
                    walls.faces.push(lf);
                    walls.owners.push(local_cell[o]);
                }
                continue;
            }
            let n = n as usize;
            match (proc_of[o] == p, proc_of[n] == p) {
                (true, true) => {
                    let lf = face.iter().map(|&v| map(v, &mut points)).collect();
                    internal.push((lf, local_cell[o], local_cell[n]));
                }
                (true, false) => {
                    let lf = face.iter().map(|&v| map(v, &mut points)).collect();
                    proc_patches[proc_of[n]].faces.push(lf);
                    proc_patches[proc_of[n]].owners.push(local_cell[o]);
                }
                (false, true) => {
                    // Turned round keeping its first point, as decomposePar does.
                    let mut rev = face.clone();
                    rev[1..].reverse();
                    let lf = rev.iter().map(|&v| map(v, &mut points)).collect();
                    proc_patches[proc_of[o]].faces.push(lf);
                    proc_patches[proc_of[o]].owners.push(local_cell[n]);
                }
                _ => {}
            }
        }
        let mut patches = vec![walls];
        patches.extend(proc_patches.into_iter().filter(|pp| !pp.faces.is_empty()));
        let dir = case.join(format!("processor{p}"));
        write_polymesh(&dir.join("constant/polyMesh"), binary, &points, &internal, &patches, cells.len());
        let vals: Vec<Vec3> = cells.iter().map(|&c| values[c]).collect();
        write_vector_field(&dir.join(time).join("U"), binary, "U", &vals);
        write_uniform_u(&dir.join("0/U"));
    }
}

/// Unstructured cells for VTK writers: types and point lists (polyhedra as face streams).
pub struct VtkCells {
    pub types: Vec<u8>,
    pub cells: Vec<Vec<u32>>,
}

/// A hex block as VTK cells: one column split into wedges, every fifth other cell a polyhedron.
pub fn mixed_cells(n: [usize; 3]) -> VtkCells {
    let (nx, ny) = (n[0] + 1, n[1] + 1);
    let id = |i: usize, j: usize, k: usize| (i + nx * (j + ny * k)) as u32;
    let mut out = VtkCells { types: vec![], cells: vec![] };
    let mut count = 0;
    for k in 0..n[2] {
        for j in 0..n[1] {
            for i in 0..n[0] {
                let h = [
                    id(i, j, k),
                    id(i + 1, j, k),
                    id(i + 1, j + 1, k),
                    id(i, j + 1, k),
                    id(i, j, k + 1),
                    id(i + 1, j, k + 1),
                    id(i + 1, j + 1, k + 1),
                    id(i, j + 1, k + 1),
                ];
                if i == 1 && j == 1 {
                    out.types.push(13);
                    out.cells.push(vec![h[0], h[1], h[2], h[4], h[5], h[6]]);
                    out.types.push(13);
                    out.cells.push(vec![h[0], h[2], h[3], h[4], h[6], h[7]]);
                } else if count % 5 == 0 {
                    let faces: [[usize; 4]; 6] = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]];
                    let mut s = vec![6u32];
                    for f in faces {
                        s.push(4);
                        s.extend(f.iter().map(|&q| h[q]));
                    }
                    out.types.push(42);
                    out.cells.push(s);
                } else {
                    out.types.push(12);
                    out.cells.push(h.to_vec());
                }
                count += 1;
            }
        }
    }
    out
}

/// The centres of VTK cells as the crate's mesh computes them, in file cell order.
pub fn vtk_cell_centres(points: &[Vec3], cells: &VtkCells) -> Vec<Vec3> {
    use towline_import::mesh::cells::{polymesh_from_cells, CellShape};
    let shapes = cells.types.iter().zip(&cells.cells).map(|(&t, c)| {
        if t == 42 {
            CellShape::Polyhedron(c)
        } else {
            CellShape::Standard { vtk_type: t, points: c }
        }
    });
    let m = polymesh_from_cells(points.to_vec(), shapes).unwrap();
    centres(&m.mesh)
}

fn be_f32(v: f64) -> [u8; 4] {
    (v as f32).to_be_bytes()
}

/// Writes a legacy UNSTRUCTURED_GRID with cell data `U` (and point data `U` if given), in the
/// layout foamToVTK uses (FIELD arrays; polyhedra as `nLabels nFaces ...`).
pub fn write_legacy_unstructured(
    path: &Path,
    binary: bool,
    points: &[Vec3],
    cells: &VtkCells,
    cell_u: &[Vec3],
    point_u: Option<&[Vec3]>,
    double: bool,
) {
    let ty = if double { "double" } else { "float" };
    let mut b: Vec<u8> = format!(
        "# vtk DataFile Version 2.0\ntest\n{}\nDATASET UNSTRUCTURED_GRID\nFIELD FieldData 1\nTimeValue 1 1 {ty}\n",
        if binary { "BINARY" } else { "ASCII" }
    )
    .into_bytes();
    let floats = |b: &mut Vec<u8>, v: &[f64]| {
        if binary {
            for &x in v {
                if double {
                    b.extend_from_slice(&x.to_be_bytes());
                } else {
                    b.extend_from_slice(&be_f32(x));
                }
            }
            b.push(b'\n');
        } else {
            for (i, x) in v.iter().enumerate() {
                b.extend_from_slice(format!("{x:e}{}", if i % 6 == 5 { "\n" } else { " " }).as_bytes());
            }
            b.push(b'\n');
        }
    };
    let ints = |b: &mut Vec<u8>, v: &[i64]| {
        if binary {
            for &x in v {
                b.extend_from_slice(&(x as i32).to_be_bytes());
            }
            b.push(b'\n');
        } else {
            for (i, x) in v.iter().enumerate() {
                b.extend_from_slice(format!("{x}{}", if i % 6 == 5 { "\n" } else { " " }).as_bytes());
            }
            b.push(b'\n');
        }
    };
    floats(&mut b, &[0.0]);
    b.extend_from_slice(format!("POINTS {} {ty}\n", points.len()).as_bytes());
    floats(&mut b, &points.iter().flat_map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>());
    let mut list = Vec::new();
    for c in &cells.cells {
        list.push(c.len() as i64);
        list.extend(c.iter().map(|&v| v as i64));
    }
    b.extend_from_slice(format!("CELLS {} {}\n", cells.cells.len(), list.len()).as_bytes());
    ints(&mut b, &list);
    b.extend_from_slice(format!("CELL_TYPES {}\n", cells.types.len()).as_bytes());
    ints(&mut b, &cells.types.iter().map(|&t| t as i64).collect::<Vec<_>>());
    b.extend_from_slice(format!("CELL_DATA {}\nFIELD attributes 2\np 1 {} {ty}\n", cell_u.len(), cell_u.len()).as_bytes());
    floats(&mut b, &vec![0.0; cell_u.len()]);
    b.extend_from_slice(format!("U 3 {} {ty}\n", cell_u.len()).as_bytes());
    floats(&mut b, &cell_u.iter().flat_map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>());
    if let Some(pu) = point_u {
        b.extend_from_slice(format!("POINT_DATA {}\nVECTORS U {ty}\n", pu.len()).as_bytes());
        floats(&mut b, &pu.iter().flat_map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>());
    }
    std::fs::write(path, b).unwrap();
}

/// How a writer encodes XML DataArrays.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum XmlEnc {
    Ascii,
    /// Inline base64, header and data encoded separately (as VTK does).
    Base64Separate,
    /// Inline base64, header and data as one stream (as foamToVTK does).
    Base64Joint,
    AppendedRaw,
    AppendedBase64,
    /// Inline base64, zlib-compressed.
    Zlib,
}

/// Collects XML DataArrays and the appended section.
pub struct XmlWriter {
    pub enc: XmlEnc,
    pub appended: Vec<u8>,
}

impl XmlWriter {
    pub fn new(enc: XmlEnc) -> Self {
        Self { enc, appended: vec![] }
    }

    fn b64(b: &[u8]) -> String {
        base64::engine::general_purpose::STANDARD.encode(b)
    }

    /// A DataArray element of Float64 (or Int64 when `int`) values.
    pub fn array(&mut self, name: &str, comps: usize, values: &[f64], int: bool) -> String {
        let ty = if int { "Int64" } else { "Float64" };
        let raw: Vec<u8> = values.iter().flat_map(|&v| if int { (v as i64).to_le_bytes() } else { v.to_le_bytes() }).collect();
        let head = (raw.len() as u64).to_le_bytes();
        let open = |fmt: &str, extra: &str| {
            format!("<DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"{comps}\" format=\"{fmt}\"{extra}")
        };
        match self.enc {
            XmlEnc::Ascii => {
                let s: Vec<String> = values.iter().map(|v| if int { format!("{}", *v as i64) } else { format!("{v:e}") }).collect();
                format!("{}>\n{}\n</DataArray>\n", open("ascii", ""), s.join(" "))
            }
            XmlEnc::Base64Separate => format!("{}>\n{}{}\n</DataArray>\n", open("binary", ""), Self::b64(&head), Self::b64(&raw)),
            XmlEnc::Base64Joint => format!("{}>\n{}\n</DataArray>\n", open("binary", ""), Self::b64(&[head.to_vec(), raw].concat())),
            XmlEnc::Zlib => {
                let mut e = ZlibEncoder::new(Vec::new(), flate2::Compression::default());
                e.write_all(&raw).unwrap();
                let c = e.finish().unwrap();
                let h: Vec<u8> = [1u64, raw.len() as u64, raw.len() as u64, c.len() as u64].iter().flat_map(|v| v.to_le_bytes()).collect();
                format!("{}>\n{}{}\n</DataArray>\n", open("binary", ""), Self::b64(&h), Self::b64(&c))
            }
            XmlEnc::AppendedRaw => {
                let off = self.appended.len();
                self.appended.extend_from_slice(&head);
                self.appended.extend_from_slice(&raw);
                format!("{}/>\n", open("appended", &format!(" offset=\"{off}\"")))
            }
            XmlEnc::AppendedBase64 => {
                let off = self.appended.len();
                let s = format!("{}{}", Self::b64(&head), Self::b64(&raw));
                self.appended.extend_from_slice(s.as_bytes());
                format!("{}/>\n", open("appended", &format!(" offset=\"{off}\"")))
            }
        }
    }

    /// The whole file around `body`.
    pub fn file(&self, kind: &str, body: &str) -> Vec<u8> {
        let comp = if self.enc == XmlEnc::Zlib { " compressor=\"vtkZLibDataCompressor\"" } else { "" };
        let mut out = format!("<?xml version=\"1.0\"?>\n<VTKFile type=\"{kind}\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"{comp}>\n{body}").into_bytes();
        if matches!(self.enc, XmlEnc::AppendedRaw | XmlEnc::AppendedBase64) {
            out.extend_from_slice(
                format!("<AppendedData encoding=\"{}\">\n_", if self.enc == XmlEnc::AppendedRaw { "raw" } else { "base64" }).as_bytes(),
            );
            out.extend_from_slice(&self.appended);
            out.extend_from_slice(b"\n</AppendedData>\n");
        }
        out.extend_from_slice(b"</VTKFile>\n");
        out
    }
}

fn flat(v: &[Vec3]) -> Vec<f64> {
    v.iter().flat_map(|p| [p.x, p.y, p.z]).collect()
}

/// Writes a `.vtu` with cell data `U` and point data `U`.
pub fn write_vtu(path: &Path, enc: XmlEnc, points: &[Vec3], cells: &VtkCells, cell_u: &[Vec3], point_u: &[Vec3]) {
    let mut w = XmlWriter::new(enc);
    let mut conn = Vec::new();
    let mut offsets = Vec::new();
    let mut faces = Vec::new();
    let mut faceoffsets = Vec::new();
    for (t, c) in cells.types.iter().zip(&cells.cells) {
        if *t == 42 {
            // connectivity: the cell's distinct points; faces: the stream.
            let mut pts: Vec<u32> = Vec::new();
            let mut at = 1;
            for _ in 0..c[0] {
                let k = c[at] as usize;
                for &v in &c[at + 1..at + 1 + k] {
                    if !pts.contains(&v) {
                        pts.push(v);
                    }
                }
                at += 1 + k;
            }
            conn.extend(pts.iter().map(|&v| v as f64));
            faces.extend(c.iter().map(|&v| v as f64));
            faceoffsets.push(faces.len() as f64);
        } else {
            conn.extend(c.iter().map(|&v| v as f64));
            faceoffsets.push(-1.0);
        }
        offsets.push(conn.len() as f64);
    }
    let mut body =
        format!("<UnstructuredGrid>\n<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n<Points>\n", points.len(), cells.types.len());
    body += &w.array("Points", 3, &flat(points), false);
    body += "</Points>\n<Cells>\n";
    body += &w.array("connectivity", 1, &conn, true);
    body += &w.array("offsets", 1, &offsets, true);
    body += &w.array("types", 1, &cells.types.iter().map(|&t| t as f64).collect::<Vec<_>>(), true);
    if cells.types.contains(&42) {
        body += &w.array("faces", 1, &faces, true);
        body += &w.array("faceoffsets", 1, &faceoffsets, true);
    }
    body += "</Cells>\n<CellData>\n";
    body += &w.array("U", 3, &flat(cell_u), false);
    body += "</CellData>\n<PointData>\n";
    body += &w.array("U", 3, &flat(point_u), false);
    body += "</PointData>\n</Piece>\n</UnstructuredGrid>\n";
    std::fs::write(path, w.file("UnstructuredGrid", &body)).unwrap();
}

/// Writes a structured XML file (`ImageData`, `RectilinearGrid` or `StructuredGrid`) with point
/// data `U`, split into two pieces along x.
pub fn write_structured_xml(path: &Path, kind: &str, enc: XmlEnc, lines: &[Vec<f64>; 3], node_u: &dyn Fn(&Vec3) -> Vec3) {
    let mut w = XmlWriter::new(enc);
    let d = [lines[0].len(), lines[1].len(), lines[2].len()];
    let whole = format!("0 {} 0 {} 0 {}", d[0] - 1, d[1] - 1, d[2] - 1);
    let h = lines[0][1] - lines[0][0];
    let attrs = if kind == "ImageData" {
        format!(
            " Origin=\"{} {} {}\" Spacing=\"{} {} {}\"",
            lines[0][0],
            lines[1][0],
            lines[2][0],
            h,
            lines[1][1] - lines[1][0],
            lines[2][1] - lines[2][0]
        )
    } else {
        String::new()
    };
    let mut body = format!("<{kind} WholeExtent=\"{whole}\"{attrs}>\n");
    let mid = (d[0] - 1) / 2;
    for (i0, i1) in [(0, mid), (mid, d[0] - 1)] {
        body += &format!("<Piece Extent=\"{i0} {i1} 0 {} 0 {}\">\n", d[1] - 1, d[2] - 1);
        let mut pts = Vec::new();
        for k in 0..d[2] {
            for j in 0..d[1] {
                for i in i0..=i1 {
                    pts.push(Vec3::new(lines[0][i], lines[1][j], lines[2][k]));
                }
            }
        }
        body += "<PointData>\n";
        body += &w.array("U", 3, &flat(&pts.iter().map(node_u).collect::<Vec<_>>()), false);
        body += "</PointData>\n";
        match kind {
            "RectilinearGrid" => {
                body += "<Coordinates>\n";
                body += &w.array("x", 1, &lines[0][i0..=i1], false);
                body += &w.array("y", 1, &lines[1], false);
                body += &w.array("z", 1, &lines[2], false);
                body += "</Coordinates>\n";
            }
            "StructuredGrid" => {
                body += "<Points>\n";
                body += &w.array("Points", 3, &flat(&pts), false);
                body += "</Points>\n";
            }
            _ => {}
        }
        body += "</Piece>\n";
    }
    body += &format!("</{kind}>\n");
    std::fs::write(path, w.file(kind, &body)).unwrap();
}

/// Runs an OpenFOAM utility in `case` (environment set up), panicking with its log on failure.
pub fn foam(case: &Path, args: &[&str]) {
    let out = std::process::Command::new(args[0])
        .args(&args[1..])
        .current_dir(case)
        .env("WM_PROJECT_DIR", "/usr/share/openfoam")
        .output()
        .unwrap();
    assert!(out.status.success(), "{args:?} failed:\n{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
}
