//! Property: the readers never panic (nor hang, nor allocate for sizes the data do not back) on
//! damaged input, and every error names the file. Small valid files of every format are written
//! here (OpenFOAM ASCII and binary cases, legacy VTK ASCII and BINARY, XML `.vtu` in every
//! encoding, `.vti`/`.vtr`/`.vts`, CSV), then damaged at random: bit flips, truncations at a
//! random offset, inserted and deleted bytes, numbers replaced by huge, negative, NaN or
//! infinite values, binary words overwritten with extreme values, or the whole file replaced by
//! random bytes. Each damaged case is read through the public entry points (the readers and
//! [`ImportedField::load`], so that the interpolation set-up runs, plus one sample), and each must
//! give `Ok` or an error whose message contains the file's path (for OpenFOAM, the case's).
//!
//! Cases per property: [`DEFAULT_CASES`] (half as many for the OpenFOAM cases, whose seven files
//! per case cost more to write), or `PROPTEST_CASES` from the environment for all.

mod common;
use common::*;
use proptest::prelude::*;
use proptest::sample::Index;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::{Duration, Instant};
use towline_core::Vec3;
use towline_flow::body_frame::BodyField;
use towline_import::{ImportOptions, ImportSource, ImportedField, Location, TimeSelection};

/// Cases per property unless `PROPTEST_CASES` says otherwise.
const DEFAULT_CASES: u32 = 256;

/// The longest one read may take: far beyond a small file's milliseconds, short of a hang.
const SLOW: Duration = Duration::from_secs(5);

fn config(default: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default);
    ProptestConfig { cases, failure_persistence: None, ..ProptestConfig::default() }
}

/// One way of damaging a file.
#[derive(Debug, Clone)]
enum Mutation {
    Flip(Index, u8),
    Truncate(Index),
    Insert(Index, Vec<u8>),
    Delete(Index, usize),
    /// Replace the n-th number written as text.
    Number(Index, &'static str),
    /// Overwrite bytes with a binary word (an extreme integer or float, either byte order).
    Word(Index, Vec<u8>),
    Random(Vec<u8>),
}

const NUMBERS: &[&str] = &[
    "999999999999",
    "2147483648",
    "4294967295",
    "4294967296",
    "18446744073709551616",
    "-1",
    "-2",
    "-999999",
    "0",
    "1",
    "7",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-320",
    "0.5",
    "",
];

fn words() -> Vec<Vec<u8>> {
    let mut w = Vec::new();
    for v in [-1i32, i32::MAX, i32::MIN, 1 << 30, 0] {
        w.push(v.to_le_bytes().to_vec());
        w.push(v.to_be_bytes().to_vec());
    }
    for v in [f64::NAN, f64::INFINITY, 1e308, -1e308, 4294967295.0] {
        w.push(v.to_le_bytes().to_vec());
        w.push(v.to_be_bytes().to_vec());
    }
    for v in [u64::MAX, 1 << 40] {
        w.push(v.to_le_bytes().to_vec());
    }
    w
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        3 => (any::<Index>(), 0u8..8).prop_map(|(i, b)| Mutation::Flip(i, b)),
        3 => any::<Index>().prop_map(Mutation::Truncate),
        2 => (any::<Index>(), proptest::collection::vec(any::<u8>(), 1..8)).prop_map(|(i, b)| Mutation::Insert(i, b)),
        2 => (any::<Index>(), 1usize..16).prop_map(|(i, n)| Mutation::Delete(i, n)),
        4 => (any::<Index>(), proptest::sample::select(NUMBERS)).prop_map(|(i, n)| Mutation::Number(i, n)),
        2 => (any::<Index>(), proptest::sample::select(words())).prop_map(|(i, w)| Mutation::Word(i, w)),
        1 => proptest::collection::vec(any::<u8>(), 0..512).prop_map(Mutation::Random),
    ]
}

/// Byte ranges of the numbers written as text in `b`.
fn numbers_in(b: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = b[i].is_ascii_digit() || (b[i] == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit));
        let after_word = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if starts && !after_word {
            let s = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_digit() || matches!(b[i], b'.' | b'e' | b'E' | b'+' | b'-')) {
                i += 1;
            }
            out.push((s, i));
        } else {
            i += 1;
        }
    }
    out
}

fn apply(mut b: Vec<u8>, m: &Mutation) -> Vec<u8> {
    let at = |i: &Index, len: usize| if len == 0 { 0 } else { i.index(len) };
    match m {
        Mutation::Flip(i, bit) => {
            if !b.is_empty() {
                let k = at(i, b.len());
                b[k] ^= 1 << bit;
            }
        }
        Mutation::Truncate(i) => {
            let k = at(i, b.len());
            b.truncate(k);
        }
        Mutation::Insert(i, bytes) => {
            let k = at(i, b.len() + 1);
            b.splice(k..k, bytes.iter().copied());
        }
        Mutation::Delete(i, n) => {
            if !b.is_empty() {
                let k = at(i, b.len());
                let end = (k + n).min(b.len());
                b.drain(k..end);
            }
        }
        Mutation::Number(i, with) => {
            let nums = numbers_in(&b);
            if !nums.is_empty() {
                let (s, e) = nums[at(i, nums.len())];
                b.splice(s..e, with.bytes());
            }
        }
        Mutation::Word(i, w) => {
            if b.len() >= w.len() {
                let k = at(i, b.len() - w.len() + 1);
                b[k..k + w.len()].copy_from_slice(w);
            }
        }
        Mutation::Random(r) => b = r.clone(),
    }
    b
}

fn damage(b: &[u8], ms: &[Mutation]) -> Vec<u8> {
    ms.iter().fold(b.to_vec(), apply)
}

/// Loads `source` twice (default options, then point data for VTK), samples the field once, and
/// checks that any error names `named`.
fn load_and_check(source: &ImportSource, named: &Path) -> Result<(), TestCaseError> {
    let name = named.display().to_string();
    let mut options = vec![ImportOptions::default()];
    if matches!(source, ImportSource::Vtk { .. }) {
        options.push(ImportOptions { location: Some(Location::Points), ..ImportOptions::default() });
    }
    for o in &options {
        let start = Instant::now();
        match ImportedField::load(source, o, onset()) {
            Ok(f) => {
                let (lo, hi) = f.info().bounds;
                let _ = f.relative_velocity(&((lo + hi) * 0.5));
            }
            Err(e) => {
                let e = e.to_string();
                prop_assert!(e.contains(&name), "the error does not name {name}: {e}");
            }
        }
        prop_assert!(start.elapsed() < SLOW, "{source:?} took {:?}", start.elapsed());
    }
    Ok(())
}

/// An error from a reader must name `named`.
fn names<T>(r: towline_import::Result<T>, named: &Path) -> Result<(), TestCaseError> {
    if let Err(e) = r {
        let e = e.to_string();
        prop_assert!(e.contains(&named.display().to_string()), "the error does not name {}: {e}", named.display());
    }
    Ok(())
}

/// A case's files: path relative to the case, bytes.
type Files = Vec<(PathBuf, Vec<u8>)>;

/// A small valid OpenFOAM case's files, written once.
fn foam_case(binary: bool) -> &'static Files {
    static CASES: [OnceLock<Files>; 2] = [OnceLock::new(), OnceLock::new()];
    CASES[binary as usize].get_or_init(|| write_foam_case(binary))
}

fn write_foam_case(binary: bool) -> Files {
    let dir = TempDir::new(&format!("prop-foam-template-{binary}"));
    let m = block([2, 2, 2], Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0), 0.2);
    let vals: Vec<Vec3> = centres(&m).iter().map(linear).collect();
    write_case(dir.path(), &m, &vals, binary, "1");
    [
        "constant/polyMesh/points",
        "constant/polyMesh/faces",
        "constant/polyMesh/owner",
        "constant/polyMesh/neighbour",
        "constant/polyMesh/boundary",
        "1/U",
        "0/U",
    ]
    .iter()
    .map(|f| (PathBuf::from(f), std::fs::read(dir.path().join(f)).unwrap()))
    .collect()
}

/// Damages one file of a small OpenFOAM case (chosen by `which`) and reads the case.
fn foam_property(test: &str, binary: bool, which: Index, ms: Vec<Mutation>) -> Result<(), TestCaseError> {
    let files = foam_case(binary);
    let dir = TempDir::new(test);
    let k = which.index(files.len() - 1); // 0/U stays as written
    for (i, (rel, bytes)) in files.iter().enumerate() {
        let path = dir.path().join(rel);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, if i == k { damage(bytes, &ms) } else { bytes.clone() }).unwrap();
    }
    let case = dir.path();
    names(towline_import::foam::polymesh::read_polymesh(&case.join("constant/polyMesh")), case)?;
    names(towline_import::foam::field::read_vector_field_file(&case.join("1/U")), case)?;
    load_and_check(&ImportSource::OpenFoam { case: case.to_path_buf(), time: TimeSelection::Latest }, case)
}

/// Small valid VTK files (file name, bytes), written once.
fn vtk_files() -> &'static [(String, Vec<u8>)] {
    static FILES: OnceLock<Vec<(String, Vec<u8>)>> = OnceLock::new();
    FILES.get_or_init(write_vtk_files)
}

fn write_vtk_files() -> Vec<(String, Vec<u8>)> {
    let dir = TempDir::new("prop-vtk-template");
    let n = [2, 2, 2];
    let pts = block_points(n, Vec3::new(-1.0, -0.5, -0.4), Vec3::new(0.0, 0.5, 0.4), 0.3);
    let cells = mixed_cells(n);
    let cu: Vec<Vec3> = vtk_cell_centres(&pts, &cells).iter().map(linear).collect();
    let pu: Vec<Vec3> = pts.iter().map(linear).collect();
    let mut out = Vec::new();
    for (binary, double) in [(false, true), (true, false), (true, true)] {
        let name = format!("legacy_{binary}_{double}.vtk");
        write_legacy_unstructured(&dir.path().join(&name), binary, &pts, &cells, &cu, Some(&pu), double);
        out.push(name);
    }
    for enc in [XmlEnc::Ascii, XmlEnc::Base64Separate, XmlEnc::Base64Joint, XmlEnc::AppendedRaw, XmlEnc::AppendedBase64, XmlEnc::Zlib] {
        let name = format!("{enc:?}.vtu");
        write_vtu(&dir.path().join(&name), enc, &pts, &cells, &cu, &pu);
        out.push(name);
    }
    let l = |a: f64, b: f64, n: usize| (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect::<Vec<f64>>();
    let lines = [l(-1.0, 0.0, 3), l(-0.5, 0.5, 2), l(-0.4, 0.4, 2)];
    for (kind, ext) in [("ImageData", "vti"), ("RectilinearGrid", "vtr"), ("StructuredGrid", "vts")] {
        for enc in [XmlEnc::Ascii, XmlEnc::AppendedRaw, XmlEnc::Zlib] {
            let name = format!("{enc:?}.{ext}");
            write_structured_xml(&dir.path().join(&name), kind, enc, &lines, &linear);
            out.push(name);
        }
    }
    let sp = "# vtk DataFile Version 3.0\ngrid\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 2\nORIGIN 0 0 0\nSPACING 0.5 1 1\nPOINT_DATA 12\nVECTORS U double\n1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0\n1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0\n";
    std::fs::write(dir.path().join("sp.vtk"), sp).unwrap();
    out.push("sp.vtk".into());
    let sg = "# vtk DataFile Version 3.0\ngrid\nASCII\nDATASET STRUCTURED_GRID\nDIMENSIONS 2 2 2\nPOINTS 8 float\n0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1\nCELL_DATA 1\nVECTORS U float\n1 2 3\n";
    std::fs::write(dir.path().join("sg.vtk"), sg).unwrap();
    out.push("sg.vtk".into());
    out.into_iter().map(|n| (n.clone(), std::fs::read(dir.path().join(&n)).unwrap())).collect()
}

/// Damages one of the VTK files whose names end in one of `exts` (chosen by `which`) and reads it.
fn vtk_property(test: &str, exts: &[&str], which: Index, ms: Vec<Mutation>) -> Result<(), TestCaseError> {
    let files: Vec<&(String, Vec<u8>)> = vtk_files().iter().filter(|(n, _)| exts.iter().any(|e| n.ends_with(e))).collect();
    let (name, bytes) = files[which.index(files.len())];
    let dir = TempDir::new(test);
    let path = dir.path().join(name);
    std::fs::write(&path, damage(bytes, &ms)).unwrap();
    names(towline_import::vtk::read_vtk(&path, "U", None), &path)?;
    load_and_check(&ImportSource::Vtk { path: path.clone() }, &path)
}

fn csv_text() -> Vec<u8> {
    let mut s = String::from("x,y,z,u,v,w\n");
    for k in 0..3 {
        for j in 0..3 {
            for i in 0..4 {
                let p = Vec3::new(i as f64 * 0.3, j as f64 * 0.4, k as f64 * 0.5);
                let u = linear(&p);
                s += &format!("{},{},{},{},{},{}\n", p.x, p.y, p.z, u.x, u.y, u.z);
            }
        }
    }
    s.into_bytes()
}

fn csv_property(test: &str, ms: Vec<Mutation>) -> Result<(), TestCaseError> {
    let dir = TempDir::new(test);
    let path = dir.path().join("cloud.csv");
    std::fs::write(&path, damage(&csv_text(), &ms)).unwrap();
    names(towline_import::csv::read_csv(&path), &path)?;
    load_and_check(&ImportSource::Csv { path: path.clone() }, &path)
}

proptest! {
    #![proptest_config(config(DEFAULT_CASES / 2))]

    #[test]
    fn openfoam_ascii_cases(which in any::<Index>(), ms in proptest::collection::vec(mutation(), 1..4)) {
        foam_property("prop-foam-ascii", false, which, ms)?;
    }

    #[test]
    fn openfoam_binary_cases(which in any::<Index>(), ms in proptest::collection::vec(mutation(), 1..4)) {
        foam_property("prop-foam-binary", true, which, ms)?;
    }

    #[test]
    fn random_bytes_in_every_format(bytes in proptest::collection::vec(any::<u8>(), 0..600), which in any::<Index>()) {
        let random = vec![Mutation::Random(bytes)];
        vtk_property("prop-random-vtk", &[".vtk", ".vtu", ".vti", ".vtr", ".vts"], which, random.clone())?;
        csv_property("prop-random-csv", random.clone())?;
        foam_property("prop-random-foam", which.index(2) == 1, which, random)?;
    }
}

proptest! {
    #![proptest_config(config(DEFAULT_CASES))]

    #[test]
    fn legacy_vtk_files(which in any::<Index>(), ms in proptest::collection::vec(mutation(), 1..4)) {
        vtk_property("prop-legacy", &[".vtk"], which, ms)?;
    }

    #[test]
    fn xml_unstructured_files(which in any::<Index>(), ms in proptest::collection::vec(mutation(), 1..4)) {
        vtk_property("prop-vtu", &[".vtu"], which, ms)?;
    }

    #[test]
    fn xml_structured_files(which in any::<Index>(), ms in proptest::collection::vec(mutation(), 1..4)) {
        vtk_property("prop-vti", &[".vti", ".vtr", ".vts"], which, ms)?;
    }

    #[test]
    fn csv_point_clouds(ms in proptest::collection::vec(mutation(), 1..4)) {
        csv_property("prop-csv", ms)?;
    }
}
