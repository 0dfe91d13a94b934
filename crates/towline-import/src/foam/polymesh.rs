//! An OpenFOAM `polyMesh` directory: `points` (vectorField), `faces` (faceList in ASCII,
//! faceCompactList in binary: the offsets list then the flat point labels), `owner` and
//! `neighbour` (labelLists; `neighbour` covers the internal faces) and `boundary`
//! (polyBoundaryMesh: patch names, types, `nFaces`, `startFace`, and for processor patches
//! `myProcNo`/`neighbProcNo`). ASCII and binary files are both read; gzipped files are not.

use super::lexer::{show, FoamReader, Token};
use super::topology;
use crate::error::{ImportError, Location, Result};
use crate::mesh::PolyMesh;
use std::path::{Path, PathBuf};

/// One boundary patch.
#[derive(Debug, Clone, PartialEq)]
pub struct Patch {
    /// The patch name.
    pub name: String,
    /// Its `type` (`wall`, `patch`, `processor`, ...).
    pub kind: String,
    /// Number of faces.
    pub n_faces: usize,
    /// Index of its first face.
    pub start_face: usize,
    /// For processor patches: this processor.
    pub my_proc: Option<usize>,
    /// For processor patches: the processor across the patch.
    pub neighb_proc: Option<usize>,
    /// The patch groups it is in (`inGroups`, e.g. `wall`).
    pub groups: Vec<String>,
}

/// A polyMesh as read.
#[derive(Debug, Clone, PartialEq)]
pub struct FoamMesh {
    /// The mesh.
    pub mesh: PolyMesh,
    /// The boundary patches.
    pub patches: Vec<Patch>,
    /// Whether the files were binary.
    pub binary: bool,
    /// The directory read.
    pub dir: PathBuf,
}

/// `path` with `.gz` appended: where OpenFOAM writes a file under `writeCompression on`.
pub fn gz_twin(path: &Path) -> PathBuf {
    PathBuf::from(format!("{}.gz", path.display()))
}

/// Whether the file at `path` exists, plain or gzipped.
pub fn file_exists(path: &Path) -> bool {
    path.is_file() || gz_twin(path).is_file()
}

/// Reads a whole file, or its gzipped twin `path.gz` (`writeCompression on`), with an error that
/// names the file read.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>> {
    match std::fs::read(path) {
        Ok(b) => Ok(b),
        Err(e) => {
            let gz = gz_twin(path);
            if !gz.is_file() {
                return Err(ImportError::io(path, e));
            }
            let packed = std::fs::read(&gz).map_err(|e| ImportError::io(&gz, e))?;
            let mut out = Vec::new();
            std::io::Read::read_to_end(&mut flate2::read::GzDecoder::new(&packed[..]), &mut out).map_err(|e| {
                ImportError::unsupported(&gz, Location::File, format!("not a readable gzip file ({e}); gunzip it by hand to see why"))
            })?;
            Ok(out)
        }
    }
}

/// Reads the polyMesh in `dir` (e.g. `case/constant/polyMesh`). The files are checked against
/// each other as [`super::topology`] describes.
pub fn read_polymesh(dir: &Path) -> Result<FoamMesh> {
    let points_path = dir.join("points");
    let bytes = read_bytes(&points_path)?;
    let mut r = FoamReader::new(&points_path, &bytes);
    r.read_header()?;
    let binary = r.header.binary;
    let points = r.read_vector_list("points")?;

    let faces_path = dir.join("faces");
    let bytes = read_bytes(&faces_path)?;
    let mut r = FoamReader::new(&faces_path, &bytes);
    r.read_header()?;
    let (face_offsets, labels) =
        if r.header.class() == "faceCompactList" { r.read_face_compact_list("faces")? } else { r.read_face_list("faces")? };
    let face_points = topology::face_points(&faces_path, &face_offsets, &labels, points.len())?;
    let n_faces = face_offsets.len() - 1;

    let owner_path = dir.join("owner");
    let bytes = read_bytes(&owner_path)?;
    let mut r = FoamReader::new(&owner_path, &bytes);
    r.read_header()?;
    let owner = r.read_label_list("owner")?;
    let owner_header = r.header.clone();

    let nei_path = dir.join("neighbour");
    let bytes = read_bytes(&nei_path)?;
    let mut r = FoamReader::new(&nei_path, &bytes);
    r.read_header()?;
    let nei = r.read_label_list("neighbour")?;
    let declared = owner_header.note_count("nCells").or(r.header.note_count("nCells"));
    let labels = topology::cell_labels(&owner_path, &owner, &nei_path, &nei, n_faces, declared)?;
    topology::note_counts(&owner_path, &owner_header, points.len(), n_faces, labels.n_internal)?;
    topology::note_counts(&nei_path, &r.header, points.len(), n_faces, labels.n_internal)?;

    let boundary_path = dir.join("boundary");
    let patches = read_boundary(&boundary_path)?;
    topology::check_patches(&boundary_path, &patches, labels.n_internal, n_faces)?;
    let mesh = PolyMesh { points, face_offsets, face_points, owner: labels.owner, neighbour: labels.neighbour, n_cells: labels.n_cells };
    mesh.validate().map_err(|m| ImportError::invalid(dir, format!("invalid polyMesh: {m}")))?;
    Ok(FoamMesh { mesh, patches, binary, dir: dir.to_path_buf() })
}

/// Reads a `boundary` file.
pub fn read_boundary(path: &Path) -> Result<Vec<Patch>> {
    let bytes = read_bytes(path)?;
    let mut r = FoamReader::new(path, &bytes);
    r.read_header()?;
    // The list: optional size, then '(' patches ')'.
    let size = match r.expect_token("the patch list")? {
        Token::Punct(b'(') => None,
        Token::Word(w) => {
            let n = w.parse::<usize>().map_err(|_| r.error(format!("expected the number of patches, found '{w}'")))?;
            r.expect_punct(b'(', "opening the patch list")?;
            Some((n, r.position().1))
        }
        t => return Err(r.error(format!("expected the patch list, found {}", show(&t)))),
    };
    let mut patches = Vec::new();
    loop {
        let name = match r.expect_token("a patch name or ')'")? {
            Token::Punct(b')') => break,
            Token::Word(w) | Token::Str(w) => w.to_string(),
            t => return Err(r.error(format!("expected a patch name, found {}", show(&t)))),
        };
        r.expect_punct(b'{', &format!("opening patch '{name}'"))?;
        let mut p = Patch {
            name: name.clone(),
            kind: String::new(),
            n_faces: usize::MAX,
            start_face: usize::MAX,
            my_proc: None,
            neighb_proc: None,
            groups: Vec::new(),
        };
        loop {
            let key = match r.expect_token(&format!("an entry of patch '{name}'"))? {
                Token::Punct(b'}') => break,
                Token::Word(w) => w,
                t => return Err(r.error(format!("expected an entry of patch '{name}', found {}", show(&t)))),
            };
            let int = |r: &mut FoamReader<'_>| -> Result<usize> {
                let w = r.expect_word(key)?;
                let v = w.parse::<usize>().map_err(|_| {
                    ImportError::parse(
                        path,
                        Location::Key(format!("{name}.{key}")),
                        format!("expected a non-negative integer, found '{w}'"),
                    )
                })?;
                r.expect_punct(b';', &format!("after {name}.{key}"))?;
                Ok(v)
            };
            match key {
                "type" => {
                    p.kind = r.expect_word("the patch type")?.to_string();
                    r.expect_punct(b';', &format!("after {name}.type"))?;
                }
                "nFaces" => p.n_faces = int(&mut r)?,
                "startFace" => p.start_face = int(&mut r)?,
                "myProcNo" => p.my_proc = Some(int(&mut r)?),
                "neighbProcNo" => p.neighb_proc = Some(int(&mut r)?),
                "inGroups" => {
                    // `inGroups List<word> 2(wall motion);` (the type is optional).
                    let save = r.position();
                    if let Token::Word(w) = r.expect_token("inGroups")? {
                        if !w.starts_with("List<") {
                            r.set_position(save);
                        }
                    } else {
                        r.set_position(save);
                    }
                    loop {
                        match r.expect_token(&format!("the groups of patch '{name}'"))? {
                            Token::Punct(b';') => break,
                            Token::Word(w) if w.parse::<usize>().is_err() => p.groups.push(w.to_string()),
                            Token::Str(w) => p.groups.push(w.to_string()),
                            _ => {}
                        }
                    }
                }
                _ => r.skip_entry()?,
            }
        }
        for (v, k) in [(p.n_faces, "nFaces"), (p.start_face, "startFace")] {
            if v == usize::MAX {
                return Err(ImportError::parse(path, Location::Key(format!("{name}.{k}")), "missing"));
            }
        }
        patches.push(p);
    }
    if let Some((n, line)) = size {
        if n != patches.len() {
            return Err(ImportError::parse(
                path,
                Location::Line(line),
                format!("the patch list says {n} patches but holds {}", patches.len()),
            ));
        }
    }
    Ok(patches)
}
