//! Broken or unsupported inputs give errors (never panics) that name the file and the line, byte,
//! key or column, and say what was wrong.

mod common;
use common::*;
use std::path::Path;
use towline_core::Vec3;
use towline_import::{ImportOptions, ImportedField, TimeSelection};

fn vtk_err(path: &Path) -> String {
    ImportedField::from_vtk(path, &ImportOptions::default(), onset()).unwrap_err().to_string()
}

fn foam_err(case: &Path, time: &str) -> String {
    ImportedField::from_openfoam(case, time.parse().unwrap(), &ImportOptions::default(), onset()).unwrap_err().to_string()
}

fn has(e: &str, parts: &[&str]) {
    for p in parts {
        assert!(e.contains(p), "'{p}' missing from: {e}");
    }
}

#[test]
fn broken_openfoam_cases() {
    let m = block([3, 2, 2], Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0), 0.0);
    let vals = centres(&m).iter().map(linear).collect::<Vec<_>>();
    let dir = TempDir::new("bad-foam");
    let case = dir.path();
    write_case(case, &m, &vals, true, "5");

    // Truncated binary points.
    let points = case.join("constant/polyMesh/points");
    let good = std::fs::read(&points).unwrap();
    std::fs::write(&points, &good[..good.len() - 40]).unwrap();
    has(&foam_err(case, "latest"), &["points", "byte", "binary list of"]);
    std::fs::write(&points, &good).unwrap();

    // An owner list of the wrong length.
    let owner = case.join("constant/polyMesh/owner");
    let text = std::fs::read(&owner).unwrap();
    let mut bad = text.clone();
    let at = bad.windows(3).position(|w| w == b"\n(\x00" || w[0] == b'\n' && w[1] == b'(').unwrap();
    let n: String = String::from_utf8_lossy(&text[..at]).rsplit('\n').next().unwrap().to_string();
    let smaller = format!("{}", n.trim().parse::<usize>().unwrap() - 1);
    bad.splice(at - n.len()..at, smaller.bytes());
    std::fs::write(&owner, &bad).unwrap();
    let e = foam_err(case, "latest");
    has(&e, &["owner"]);
    std::fs::write(&owner, &text).unwrap();

    // A missing boundary file; a gzipped one.
    let boundary = case.join("constant/polyMesh/boundary");
    let b = std::fs::read(&boundary).unwrap();
    std::fs::remove_file(&boundary).unwrap();
    has(&foam_err(case, "latest"), &["boundary", "cannot read"]);
    std::fs::write(case.join("constant/polyMesh/boundary.gz"), b"x").unwrap();
    has(&foam_err(case, "latest"), &["boundary.gz", "not a readable gzip file"]);
    std::fs::remove_file(case.join("constant/polyMesh/boundary.gz")).unwrap();
    std::fs::write(&boundary, &b).unwrap();

    // A field of the wrong size and class; no such time.
    write_vector_field(&case.join("5/U"), false, "U", &vals[..vals.len() - 1]);
    has(&foam_err(case, "latest"), &["5/U", "values but the mesh has"]);
    std::fs::write(case.join("5/U"), "FoamFile { format ascii; class volScalarField; }\ninternalField uniform 1;\n").unwrap();
    has(&foam_err(case, "latest"), &["5/U", "FoamFile.class", "volScalarField"]);
    std::fs::write(case.join("5/U"), "FoamFile { format ascii; class volVectorField; }\ndimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector>\n2\n(\n(1 2 3)\n(1 2)\n);\n").unwrap();
    has(&foam_err(case, "latest"), &["5/U", "line 7", "has 2 components, 3 expected"]);
    has(&foam_err(case, "17"), &["no time directory holds 'U'", "0, 5"]);
    // Not a case at all.
    has(&foam_err(&case.join("nowhere"), "latest"), &["nowhere"]);
}

#[test]
fn broken_vtk_files() {
    let dir = TempDir::new("bad-vtk");
    let p = dir.path().join("a.vtk");
    std::fs::write(&p, "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 2 float\n0 0 0 1 1 1\nBOGUS 3\n").unwrap();
    has(&vtk_err(&p), &["a.vtk", "line 7", "BOGUS"]);
    std::fs::write(&p, "# vtk DataFile Version 2.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 1 float\n0 0 0\n").unwrap();
    has(&vtk_err(&p), &["a.vtk", "POLYDATA", "not supported"]);
    std::fs::write(&p, "# vtk DataFile Version 2.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 8\nSCALARS p float\nLOOKUP_TABLE default\n0 0 0 0 0 0 0 0\n").unwrap();
    has(&vtk_err(&p), &["a.vtk", "'U'", "no such array", "p (1 components, point data)"]);
    std::fs::write(&p, "# vtk DataFile Version 2.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 8\nSCALARS U float\nLOOKUP_TABLE default\n0 0 0 0 0 0 0 0\n").unwrap();
    has(&vtk_err(&p), &["'U'", "1 components"]);
    std::fs::write(&p, "# vtk DataFile Version 2.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 8\nVECTORS U float\n\x00\x00").unwrap();
    has(&vtk_err(&p), &["a.vtk", "byte", "need 96 bytes"]);
    std::fs::write(&p, "# vtk DataFile Version 2.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 1\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 4\nVECTORS U float\n0 0 0 0 0 0 0 0 0 0 0 0\n").unwrap();
    has(&vtk_err(&p), &["a.vtk", "1 point(s) along z"]);
    std::fs::write(&p, "not vtk\n").unwrap();
    has(&vtk_err(&p), &["a.vtk", "line 1", "neither a legacy VTK file"]);
    let x = dir.path().join("b.vtu");
    std::fs::write(&x, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"1\" NumberOfCells=\"0\">\n<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">\n@@@@\n</DataArray>\n</Points>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n").unwrap();
    has(&vtk_err(&x), &["b.vtu", "line 6", "base64"]);
    std::fs::write(
        &x,
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" byte_order=\"LittleEndian\">\n<PolyData>\n<Piece/>\n</PolyData>\n</VTKFile>\n",
    )
    .unwrap();
    has(&vtk_err(&x), &["b.vtu", "PolyData"]);
    has(&vtk_err(&dir.path().join("missing.vtk")), &["missing.vtk", "cannot read"]);
}

#[test]
fn broken_csv_files() {
    let dir = TempDir::new("bad-csv");
    let p = dir.path().join("c.csv");
    std::fs::write(&p, "x,y,z,u,v\n0,0,0,1,1\n").unwrap();
    let e = ImportedField::from_csv(&p, &ImportOptions::default(), onset()).unwrap_err().to_string();
    has(&e, &["c.csv", "line 1", "'w'", "z-velocity"]);
    std::fs::write(&p, "x,y,z,u,v,w\n0,0,0,1,1,1\n0,0,1,1,x1,1\n").unwrap();
    let e = ImportedField::from_csv(&p, &ImportOptions::default(), onset()).unwrap_err().to_string();
    has(&e, &["c.csv", "line 3", "'v'", "'x1'"]);
    let bad_frame = towline_import::FrameConvention { length_scale: -1.0, ..Default::default() };
    std::fs::write(&p, "x,y,z,u,v,w\n0,0,0,1,1,1\n").unwrap();
    let e = ImportedField::from_csv(&p, &ImportOptions { frame: bad_frame, ..Default::default() }, onset()).unwrap_err().to_string();
    has(&e, &["frame", "length scale"]);
    let _ = TimeSelection::Latest;
}

/// `e` has every part; printed for `--nocapture` readers.
fn shows(e: &str, parts: &[&str]) {
    eprintln!("{e}");
    has(e, parts);
}

fn csv_err(path: &Path) -> String {
    ImportedField::from_csv(path, &ImportOptions::default(), onset()).unwrap_err().to_string()
}

/// Replaces entry `k` of the first ASCII list (one entry per line after `N\n(\n`) of an OpenFOAM file.
fn set_list_entry(path: &Path, k: usize, with: &str) {
    let text = std::fs::read_to_string(path).unwrap();
    let start = text.find("\n(\n").unwrap() + 3;
    let mut lines: Vec<String> = text[start..].lines().map(str::to_string).collect();
    lines[k] = with.to_string();
    std::fs::write(path, format!("{}{}\n", &text[..start], lines.join("\n"))).unwrap();
}

/// A 2×2×2 block case (8 cells, 36 faces of which 12 internal, 27 points) written as ASCII.
fn small_case(dir: &Path, binary: bool) -> Vec<Vec3> {
    let m = block([2, 2, 2], Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0), 0.0);
    let vals = centres(&m).iter().map(linear).collect::<Vec<_>>();
    write_case(dir, &m, &vals, binary, "1");
    vals
}

const CUBE: &str = "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1";

#[test]
fn vtk_connectivity_out_of_range_names_the_cell_the_index_and_the_place() {
    let dir = TempDir::new("bad-conn");
    let p = dir.path().join("a.vtk");
    let legacy = |cells: &str| {
        format!("# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n{CUBE}\nCELLS 1 9\n{cells}\nCELL_TYPES 1\n12\nCELL_DATA 1\nVECTORS U float\n1 0 0\n")
    };
    std::fs::write(&p, legacy("8 0 1 2 3 4 5 6 8")).unwrap();
    shows(&vtk_err(&p), &["a.vtk", "line 8", "CELLS entry 8", "cell 0", "point index 8 is out of range", "8 points"]);
    std::fs::write(&p, legacy("8 0 1 2 3\n4 5 6 -1")).unwrap();
    shows(&vtk_err(&p), &["a.vtk", "line 9", "CELLS entry 8", "cell 0", "point index -1 is out of range", "valid indices are 0..=7"]);
    // Version 5.1: OFFSETS and CONNECTIVITY.
    let v5 = format!("# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n{CUBE}\nCELLS 2 8\nOFFSETS vtktypeint64\n0 8\nCONNECTIVITY vtktypeint64\n0 1 2 3\n4 5 6 4294967295\nCELL_TYPES 1\n12\nCELL_DATA 1\nVECTORS U float\n1 0 0\n");
    std::fs::write(&p, v5).unwrap();
    shows(&vtk_err(&p), &["a.vtk", "line 12", "CONNECTIVITY entry 7", "cell 0", "point index 4294967295", "8 points"]);

    // Binary legacy: the byte of the entry.
    let n = [2, 2, 2];
    let pts = block_points(n, Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0), 0.0);
    let cells = mixed_cells(n);
    let cu: Vec<Vec3> = vtk_cell_centres(&pts, &cells).iter().map(linear).collect();
    let b = dir.path().join("b.vtk");
    write_legacy_unstructured(&b, true, &pts, &cells, &cu, None, false);
    let mut bytes = std::fs::read(&b).unwrap();
    let at = bytes.windows(6).position(|w| w == b"CELLS ").unwrap();
    let data = at + bytes[at..].iter().position(|&c| c == b'\n').unwrap() + 1;
    // Cell 0 is a polyhedron: nLabels, nFaces, n0, then its first point.
    let entry = data + 3 * 4;
    bytes[entry..entry + 4].copy_from_slice(&(-1i32).to_be_bytes());
    std::fs::write(&b, &bytes).unwrap();
    shows(&vtk_err(&b), &["b.vtk", &format!("byte {entry}"), "CELLS entry 3", "cell 0", "point index -1", "27 points"]);

    // XML: the array and entry.
    let x = dir.path().join("c.vtu");
    let pu: Vec<Vec3> = pts.iter().map(linear).collect();
    write_vtu(&x, XmlEnc::Ascii, &pts, &cells, &cu, &pu);
    let text = std::fs::read_to_string(&x).unwrap();
    let replace_entry = |array: &str, k: usize, with: &str| {
        let open = text.find(&format!("Name=\"{array}\"")).unwrap();
        let start = open + text[open..].find('\n').unwrap() + 1;
        let end = start + text[start..].find('\n').unwrap();
        let mut v: Vec<&str> = text[start..end].split(' ').collect();
        v[k] = with;
        let line = 1 + text[..open].matches('\n').count();
        (format!("{}{}{}", &text[..start], v.join(" "), &text[end..]), line)
    };
    // Cell 0 is a polyhedron (its 8 points first in the connectivity), cell 1 a hexahedron.
    let (t, line) = replace_entry("connectivity", 8, "99999");
    std::fs::write(&x, t).unwrap();
    shows(
        &vtk_err(&x),
        &["c.vtu", &format!("line {line}"), "DataArray 'connectivity' entry 8", "cell 1", "point index 99999", "27 points"],
    );
    let (t, line) = replace_entry("faces", 2, "-1");
    std::fs::write(&x, t).unwrap();
    shows(&vtk_err(&x), &["c.vtu", &format!("line {line}"), "DataArray 'faces' entry 2", "cell 0", "point index -1"]);
}

#[test]
fn truncated_files_say_truncated_and_where_they_end() {
    let dir = TempDir::new("bad-truncated");
    let l = |a: f64, b: f64, n: usize| (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect::<Vec<f64>>();
    let lines = [l(0.0, 1.0, 3), l(0.0, 1.0, 2), l(0.0, 1.0, 2)];
    let cut_after = |path: &Path, marker: &str, extra: usize| {
        let b = std::fs::read(path).unwrap();
        let at = b.windows(marker.len()).position(|w| w == marker.as_bytes()).unwrap() + marker.len() + extra;
        std::fs::write(path, &b[..at]).unwrap();
        1 + b[..at].iter().filter(|&&c| c == b'\n').count()
    };
    // XML ImageData cut in the middle of a DataArray.
    let vti = dir.path().join("a.vti");
    write_structured_xml(&vti, "ImageData", XmlEnc::Ascii, &lines, &linear);
    let end = cut_after(&vti, "Name=\"U\"", 80);
    shows(&vtk_err(&vti), &["a.vti", &format!("line {end}"), "truncated", "byte", "inside <DataArray Name=\"U\">", "<Piece>"]);
    // In the middle of a tag.
    write_structured_xml(&vti, "ImageData", XmlEnc::Ascii, &lines, &linear);
    cut_after(&vti, "<DataArray type=\"Float64\" Na", 0);
    shows(&vtk_err(&vti), &["a.vti", "truncated", "in a tag", "<PointData>"]);
    // Appended raw data cut off.
    write_structured_xml(&vti, "ImageData", XmlEnc::AppendedRaw, &lines, &linear);
    cut_after(&vti, "<AppendedData encoding=\"raw\">\n_", 30);
    shows(&vtk_err(&vti), &["a.vti", "truncated", "byte", "inside <AppendedData>"]);
    // An unstructured grid cut in its connectivity.
    let n = [2, 2, 2];
    let pts = block_points(n, Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0), 0.0);
    let cells = mixed_cells(n);
    let cu: Vec<Vec3> = vtk_cell_centres(&pts, &cells).iter().map(linear).collect();
    let pu: Vec<Vec3> = pts.iter().map(linear).collect();
    let vtu = dir.path().join("b.vtu");
    write_vtu(&vtu, XmlEnc::Base64Joint, &pts, &cells, &cu, &pu);
    cut_after(&vtu, "Name=\"connectivity\"", 60);
    shows(&vtk_err(&vtu), &["b.vtu", "truncated", "inside <DataArray Name=\"connectivity\">", "<Cells>"]);
    // Legacy ASCII and BINARY.
    let vtk = dir.path().join("c.vtk");
    write_legacy_unstructured(&vtk, false, &pts, &cells, &cu, None, true);
    let end = cut_after(&vtk, "POINTS 27 double\n", 40);
    shows(&vtk_err(&vtk), &["c.vtk", &format!("line {end}"), "truncated: POINTS: the file ends at line", "of the 81 values"]);
    write_legacy_unstructured(&vtk, true, &pts, &cells, &cu, None, true);
    cut_after(&vtk, "POINTS 27 double\n", 40);
    shows(
        &vtk_err(&vtk),
        &["c.vtk", "byte", "truncated: POINTS: 81 double values need 648 bytes, the file has 40 left (it ends after 5 values)"],
    );
    // OpenFOAM ASCII and binary lists.
    let case = dir.path().join("case");
    small_case(&case, false);
    let points = case.join("constant/polyMesh/points");
    let text = std::fs::read_to_string(&points).unwrap();
    let start = text.find("\n(\n").unwrap() + 3;
    let ten: usize = text[start..].match_indices('\n').nth(9).unwrap().0 + 1;
    std::fs::write(&points, &text[..start + ten]).unwrap();
    shows(&foam_err(&case, "latest"), &["constant/polyMesh/points", "truncated: points: list of 27 entries ends after 10"]);
    small_case(&case, true);
    let u = case.join("1/U");
    let b = std::fs::read(&u).unwrap();
    std::fs::write(&u, &b[..b.len() - 200]).unwrap();
    shows(&foam_err(&case, "latest"), &["1/U", "byte", "truncated: internalField: binary list of 8 entries needs 192 bytes"]);
    // CSV cut in its last row.
    let csv = dir.path().join("d.csv");
    std::fs::write(&csv, "x,y,z,u,v,w\n0,0,0,1,1,1\n1,0,0,1,1,1\n0,1,0,1,1,1\n0,0,1,1,1,1\n1,1,1,1,").unwrap();
    shows(&csv_err(&csv), &["d.csv", "line 6", "truncated", "column 'v' is field 5"]);
}

#[test]
fn csv_nan_values_are_errors_naming_line_and_column() {
    let dir = TempDir::new("bad-csv-nan");
    let p = dir.path().join("nan.csv");
    std::fs::write(&p, "x,y,z,u,v,w\nnan,nan,nan,nan,nan,nan\nnan,nan,nan,nan,nan,nan\n").unwrap();
    shows(&csv_err(&p), &["nan.csv", "line 2", "column 'x' (field 1) is NaN"]);
    std::fs::write(&p, "x,y,z,u,v,w\n0,0,0,1,1,1\n1,0,0,1,1,1\n0,1,0,1,NaN,1\n0,0,1,1,1,1\n").unwrap();
    shows(&csv_err(&p), &["nan.csv", "line 4", "column 'v' (field 5) is NaN"]);
}

#[test]
fn openfoam_labels_out_of_range_name_the_file_face_value_and_range() {
    let dir = TempDir::new("bad-labels");
    let case = dir.path();
    small_case(case, false);
    let owner = case.join("constant/polyMesh/owner");
    let good = std::fs::read(&owner).unwrap();
    set_list_entry(&owner, 17, "40");
    shows(
        &foam_err(case, "latest"),
        &["constant/polyMesh/owner", "face 17", "owner 40 is out of range", "nCells:8", "the valid range is 0..=7"],
    );
    set_list_entry(&owner, 17, "-3");
    shows(&foam_err(case, "latest"), &["constant/polyMesh/owner", "face 17", "owner -3 is negative"]);
    // Without the header's note: the range follows from the faces and the labels.
    let no_note = String::from_utf8(good.clone()).unwrap().lines().filter(|l| !l.contains("note")).collect::<Vec<_>>().join("\n") + "\n";
    std::fs::write(&owner, &no_note).unwrap();
    std::fs::write(case.join("constant/polyMesh/neighbour"), {
        let t = std::fs::read_to_string(case.join("constant/polyMesh/neighbour")).unwrap();
        t.lines().filter(|l| !l.contains("note")).collect::<Vec<_>>().join("\n") + "\n"
    })
    .unwrap();
    set_list_entry(&owner, 17, "40");
    shows(
        &foam_err(case, "latest"),
        &["constant/polyMesh/owner", "face 17", "owner 40 is out of range", "can close at most 12 cells", "0..=11"],
    );
    set_list_entry(&owner, 17, "10");
    shows(
        &foam_err(case, "latest"),
        &["constant/polyMesh/owner", "face 17", "owner 10 is out of range", "no face bounds cells 8..=9", "0..=7"],
    );
    // A cell left with too few faces: its boundary faces given to cell 0 (a label in range, so
    // only the count of faces tells).
    std::fs::write(&owner, &no_note).unwrap();
    let labels: Vec<usize> = {
        let start = no_note.find("\n(\n").unwrap() + 3;
        no_note[start..].lines().take(36).map(|l| l.parse().unwrap()).collect()
    };
    let c = labels[35];
    for f in (12..36).filter(|&f| labels[f] == c) {
        set_list_entry(&owner, f, "0");
    }
    shows(&foam_err(case, "latest"), &["constant/polyMesh/owner", &format!("cell {c} is bounded by 3 faces"), "(neighbour)"]);
    std::fs::write(&owner, &good).unwrap();
    let nei = case.join("constant/polyMesh/neighbour");
    set_list_entry(&nei, 3, "-5");
    shows(&foam_err(case, "latest"), &["constant/polyMesh/neighbour", "face 3", "neighbour -5 is negative"]);
    small_case(case, false);
    set_list_entry(&nei, 3, "8");
    shows(&foam_err(case, "latest"), &["constant/polyMesh/neighbour", "face 3", "neighbour 8 is out of range", "0..=7"]);
    small_case(case, false);
    // A face's point label.
    let faces = case.join("constant/polyMesh/faces");
    set_list_entry(&faces, 5, "4(0 1 999 3)");
    shows(&foam_err(case, "latest"), &["constant/polyMesh/faces", "face 5", "point label 999", "27 points", "0..=26"]);
    set_list_entry(&faces, 5, "4(0 -1 2 3)");
    shows(&foam_err(case, "latest"), &["constant/polyMesh/faces", "face 5", "point label -1"]);
}

#[test]
fn data_without_volume_are_rejected_saying_why() {
    let dir = TempDir::new("bad-volume");
    let p = dir.path().join("one.csv");
    std::fs::write(&p, "x,y,z,u,v,w\n1,2,3,4,5,6\n").unwrap();
    shows(&csv_err(&p), &["one.csv", "1 distinct point"]);
    std::fs::write(&p, format!("x,y,z,u,v,w\n{}", "1,2,3,4,5,6\n".repeat(50))).unwrap();
    shows(&csv_err(&p), &["one.csv", "all 50 points are the same"]);
    let mut flat = String::from("x,y,z,u,v,w\n");
    let mut oblique = flat.clone();
    for i in 0..5 {
        for j in 0..5 {
            flat += &format!("{i},{j},0,1,0,0\n");
            oblique += &format!("{i},{j},{},1,0,0\n", i + j);
        }
    }
    std::fs::write(&p, flat).unwrap();
    shows(&csv_err(&p), &["one.csv", "the points span no volume: extent in z is 0"]);
    std::fs::write(&p, oblique).unwrap();
    shows(&csv_err(&p), &["one.csv", "the points span no volume", "all 25 lie in one plane"]);
    // A VTK grid whose points are all in one plane.
    let v = dir.path().join("flat.vtk");
    std::fs::write(&v, "# vtk DataFile Version 2.0\nt\nASCII\nDATASET STRUCTURED_GRID\nDIMENSIONS 2 2 2\nPOINTS 8 float\n0 0 0 1 0 0 0 1 0 1 1 0 0 0 0 1 0 0 0 1 0 1 1 0\nCELL_DATA 1\nVECTORS U float\n1 0 0\n").unwrap();
    shows(&vtk_err(&v), &["flat.vtk", "mesh: the points span no volume: extent in z is 0"]);
    // An OpenFOAM mesh squashed flat; one without cells.
    let case = dir.path().join("case");
    let m = block([2, 2, 2], Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 0.0), 0.0);
    write_case(&case, &m, &vec![Vec3::new(1.0, 0.0, 0.0); m.n_cells], false, "1");
    shows(&foam_err(&case, "latest"), &["case", "extent in z is 0"]);
    write_polymesh(&case.join("constant/polyMesh"), false, &m.points, &[], &[], 0);
    write_vector_field(&case.join("1/U"), false, "U", &[]);
    shows(&foam_err(&case, "latest"), &["constant/polyMesh", "the mesh has no cells"]);
}

#[test]
fn boundary_patches_that_disagree_with_the_faces_are_errors() {
    let dir = TempDir::new("bad-boundary");
    let case = dir.path();
    small_case(case, false);
    let boundary = case.join("constant/polyMesh/boundary");
    let good = std::fs::read_to_string(&boundary).unwrap();
    let with = |n: &str, s: &str| {
        let t = good
            .replace("nFaces          24;", &format!("nFaces          {n};"))
            .replace("startFace       12;", &format!("startFace       {s};"));
        std::fs::write(&boundary, t).unwrap();
    };
    with("23", "12");
    shows(
        &foam_err(case, "latest"),
        &["constant/polyMesh/boundary", "cover faces 12..35", "36 faces", "12 internal + 23 patch faces = 35 ≠ 36"],
    );
    with("24", "11");
    shows(&foam_err(case, "latest"), &["constant/polyMesh/boundary", "patch 'walls'", "startFace 11", "among the 12 internal faces"]);
    with("23", "13");
    shows(&foam_err(case, "latest"), &["constant/polyMesh/boundary", "patch 'walls'", "faces 12..13 belong to no patch"]);
    with("24", "99");
    shows(&foam_err(case, "latest"), &["constant/polyMesh/boundary", "patch 'walls'", "startFace 99", "beyond the 36 faces"]);
    with("25", "12");
    shows(&foam_err(case, "latest"), &["constant/polyMesh/boundary", "patch 'walls'", "runs past the 36 faces"]);
    // Two patches that overlap.
    let two = good
        .replace("1\n(\n", "2\n(\n")
        .replace("    walls\n", "    inlet\n    {\n        type patch;\n        nFaces 4;\n        startFace 12;\n    }\n    walls\n");
    std::fs::write(&boundary, two).unwrap();
    shows(
        &foam_err(case, "latest"),
        &["constant/polyMesh/boundary", "patch 'walls'", "overlaps patch 'inlet' (faces 12..16)", "start at face 16"],
    );
}

#[test]
fn header_counts_that_disagree_with_the_data_are_errors() {
    let dir = TempDir::new("bad-counts");
    let p = dir.path().join("a.vtk");
    let legacy = |points: &str, data: &str| {
        format!("# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n{points}\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n{data}")
    };
    std::fs::write(&p, legacy(&format!("POINTS 9 float\n{CUBE}"), "CELL_DATA 1\nVECTORS U float\n1 0 0\n")).unwrap();
    shows(&vtk_err(&p), &["a.vtk", "line 7", "POINTS: the header declares 27 values, but only 24 come before 'CELLS'"]);
    std::fs::write(&p, legacy(&format!("POINTS 7 float\n{CUBE}"), "CELL_DATA 1\nVECTORS U float\n1 0 0\n")).unwrap();
    shows(&vtk_err(&p), &["a.vtk", "line 6", "unexpected number '0'", "more values than their header declares"]);
    std::fs::write(
        &p,
        legacy(&format!("POINTS 8 float\n{CUBE}"), "POINT_DATA 7\nVECTORS U float\n1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0\n"),
    )
    .unwrap();
    shows(&vtk_err(&p), &["a.vtk", "line 11", "POINT_DATA 7, but the dataset has 8 points"]);
    std::fs::write(&p, "# vtk DataFile Version 2.0\nt\nASCII\nDATASET STRUCTURED_GRID\nDIMENSIONS 2 2 3\nPOINTS 8 float\n0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1\nCELL_DATA 1\nVECTORS U float\n1 0 0\n").unwrap();
    shows(&vtk_err(&p), &["a.vtk", "line 6", "POINTS 8, but DIMENSIONS 2 2 3 make 12 points"]);
    // XML: NumberOfPoints against the points array, the last offset against the connectivity.
    let x = dir.path().join("b.vtu");
    let vtu = |n_points: usize, offsets: &str| {
        format!("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"{n_points}\" NumberOfCells=\"1\">\n<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n{CUBE}\n</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n0 1 2 3 4 5 6 7 0\n</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n{offsets}\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n12\n</DataArray>\n</Cells>\n<CellData>\n<DataArray type=\"Float32\" Name=\"U\" NumberOfComponents=\"3\" format=\"ascii\">\n1 0 0\n</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")
    };
    std::fs::write(&x, vtu(9, "8")).unwrap();
    shows(&vtk_err(&x), &["b.vtu", "line 6", "24 values where 9 tuples of 3 components were expected"]);
    std::fs::write(&x, vtu(8, "8")).unwrap();
    shows(&vtk_err(&x), &["b.vtu", "DataArray 'offsets'", "the last cell ends at 8, but 'connectivity' has 9 entries"]);
    // OpenFOAM: the header's note and the boundary list's size.
    let case = dir.path().join("case");
    small_case(&case, false);
    let owner = case.join("constant/polyMesh/owner");
    let t = std::fs::read_to_string(&owner).unwrap();
    std::fs::write(&owner, t.replace("nFaces:36", "nFaces:37")).unwrap();
    shows(&foam_err(&case, "latest"), &["constant/polyMesh/owner", "the header's note says nFaces:37, but the mesh has 36 faces"]);
    std::fs::write(&owner, t).unwrap();
    let boundary = case.join("constant/polyMesh/boundary");
    let t = std::fs::read_to_string(&boundary).unwrap();
    std::fs::write(&boundary, t.replace("1\n(\n", "2\n(\n")).unwrap();
    shows(&foam_err(&case, "latest"), &["constant/polyMesh/boundary", "the patch list says 2 patches but holds 1"]);
}
