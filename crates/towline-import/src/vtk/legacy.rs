//! Legacy VTK files (`.vtk`), ASCII and BINARY (big-endian), versions 2.0–5.1.
//!
//! Datasets: `UNSTRUCTURED_GRID` (including `VTK_POLYHEDRON`, type 42, stored in `CELLS` as
//! foamToVTK writes it: `nLabels nFaces n0 p.. n1 p.. ...`; in version 5.1 files `CELLS` is
//! followed by `OFFSETS` and `CONNECTIVITY`), `STRUCTURED_POINTS`, `RECTILINEAR_GRID` and
//! `STRUCTURED_GRID`. Attributes under `POINT_DATA` / `CELL_DATA`: `SCALARS` (with its
//! `LOOKUP_TABLE`), `VECTORS`, `NORMALS`, `TENSORS`, `TEXTURE_COORDINATES`, `GLOBAL_IDS`,
//! `PEDIGREE_IDS`, `COLOR_SCALARS` and `FIELD` arrays; `METADATA` blocks are skipped.
//! Data types: `bit` is not supported; `float`, `double`, the (unsigned) `char`, `short`, `int`,
//! `long` (64-bit), `vtktypeint64`, `vtktypeuint64` and `vtkIdType` (32-bit) are.
//!
//! Counts are held to the data: a section with fewer values than its header declares is an
//! error naming where the next keyword came instead, one with more an error at the first extra
//! number; `POINT_DATA`/`CELL_DATA` must match the dataset; a file that ends early is reported
//! as truncated (line, or byte in BINARY files). Every cell entry is checked against the points
//! ([`super::connectivity`]) and an error gives its line (ASCII) or byte (BINARY).

use super::connectivity::push_cell;
use super::raw::{RawArray, RawCells, RawGeometry};
use crate::dataset::Location;
use crate::error::{ImportError, Location as At, Result};
use nalgebra::Matrix3;
use std::path::Path;
use towline_core::Vec3;

/// Where a run of values starts in the file, to say where its `k`-th value is.
#[derive(Debug, Clone, Copy)]
struct Block {
    /// Byte offset of the first value (binary) or of the text before it (ASCII).
    pos: usize,
    /// The line at `pos`.
    line: usize,
    /// Bytes per value for binary data; `None` for ASCII.
    size: Option<usize>,
}

impl Block {
    /// Where value `k` of the block is: its byte (binary) or line (ASCII; found by counting the
    /// words again, which only an error pays for).
    fn locate(&self, bytes: &[u8], k: usize) -> At {
        if let Some(size) = self.size {
            return At::Byte(self.pos.saturating_add(k.saturating_mul(size)));
        }
        let mut line = self.line;
        let mut words = 0usize;
        let mut in_word = false;
        for &b in bytes.get(self.pos..).unwrap_or(&[]) {
            if b.is_ascii_whitespace() {
                in_word = false;
                if b == b'\n' {
                    line += 1;
                }
            } else if !in_word {
                in_word = true;
                if words == k {
                    return At::Line(line);
                }
                words += 1;
            }
        }
        At::Line(line)
    }
}

struct Cursor<'a> {
    path: &'a Path,
    bytes: &'a [u8],
    pos: usize,
    line: usize,
    binary: bool,
}

impl<'a> Cursor<'a> {
    fn error(&self, message: impl Into<String>) -> ImportError {
        ImportError::parse(self.path, At::Line(self.line), message)
    }

    fn skip_space(&mut self) {
        while let Some(&b) = self.bytes.get(self.pos) {
            if b == b'\n' {
                self.line += 1;
            } else if !b.is_ascii_whitespace() {
                break;
            }
            self.pos += 1;
        }
    }

    fn word(&mut self) -> Result<Option<&'a str>> {
        self.skip_space();
        let start = self.pos;
        while self.pos < self.bytes.len() && !self.bytes[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        if start == self.pos {
            return Ok(None);
        }
        std::str::from_utf8(&self.bytes[start..self.pos])
            .map(Some)
            .map_err(|_| self.error("expected text, found binary bytes (a BINARY file whose sizes do not match its data?)"))
    }

    fn expect_word(&mut self, what: &str) -> Result<&'a str> {
        self.word()?.ok_or_else(|| {
            ImportError::truncated(self.path, At::Line(self.line), format!("the file ends at line {}, expected {what}", self.line))
        })
    }

    fn count(&mut self, what: &str) -> Result<usize> {
        let w = self.expect_word(what)?;
        let n: usize = w.parse().map_err(|_| self.error(format!("expected {what} (a non-negative integer), found '{w}'")))?;
        if n > crate::dataset::MAX_ITEMS {
            return Err(self.error(format!("{what} {n} is beyond the supported {}", crate::dataset::MAX_ITEMS)));
        }
        Ok(n)
    }

    /// `a · b`, or an error when it overflows.
    fn times(&self, a: usize, b: usize, what: &str) -> Result<usize> {
        a.checked_mul(b)
            .filter(|&n| n <= 4 * crate::dataset::MAX_ITEMS)
            .ok_or_else(|| self.error(format!("{what}: {a} × {b} values is too many")))
    }

    fn number(&mut self, what: &str) -> Result<f64> {
        let w = self.expect_word(what)?;
        w.parse().map_err(|_| self.error(format!("expected {what} (a number), found '{w}'")))
    }

    /// The rest of the current line, consumed with its newline.
    fn rest_of_line(&mut self) -> &'a str {
        let start = self.pos;
        while self.pos < self.bytes.len() && self.bytes[self.pos] != b'\n' {
            self.pos += 1;
        }
        let s = std::str::from_utf8(&self.bytes[start..self.pos]).unwrap_or("");
        if self.pos < self.bytes.len() {
            self.pos += 1;
            self.line += 1;
        }
        s
    }

    /// `n` values of type `ty`.
    fn values(&mut self, n: usize, ty: &str, what: &str) -> Result<Vec<f64>> {
        Ok(self.values_at(n, ty, what)?.0)
    }

    /// `n` values of type `ty`, and where they are.
    fn values_at(&mut self, n: usize, ty: &str, what: &str) -> Result<(Vec<f64>, Block)> {
        if self.binary {
            let size = type_size(ty).ok_or_else(|| self.unsupported_type(ty, what))?;
            // Binary data start after the header line's newline.
            let rest = self.rest_of_line();
            if !rest.trim().is_empty() {
                return Err(self.error(format!("{what}: unexpected '{}' before binary data", rest.trim())));
            }
            let len = n.checked_mul(size).ok_or_else(|| self.error(format!("{what}: {n} values overflow")))?;
            let left = self.bytes.len() - self.pos;
            let Some(block) = self.bytes.get(self.pos..self.pos + len) else {
                return Err(ImportError::truncated(
                    self.path,
                    At::Byte(self.pos),
                    format!("{what}: {n} {ty} values need {len} bytes, the file has {left} left (it ends after {} values)", left / size),
                ));
            };
            let at = Block { pos: self.pos, line: self.line, size: Some(size) };
            self.pos += len;
            Ok((block.chunks_exact(size).map(|c| decode_be(c, ty)).collect(), at))
        } else {
            if type_size(ty).is_none() {
                return Err(self.unsupported_type(ty, what));
            }
            let at = Block { pos: self.pos, line: self.line, size: None };
            let mut out = Vec::with_capacity(n.min(self.bytes.len() - self.pos));
            for i in 0..n {
                let Some(w) = self.word()? else {
                    return Err(ImportError::truncated(
                        self.path,
                        At::Line(self.line),
                        format!("{what}: the file ends at line {} after {i} of the {n} values", self.line),
                    ));
                };
                let x = w.parse::<f64>().map_err(|_| {
                    if w.starts_with(|c: char| c.is_ascii_alphabetic()) {
                        self.error(format!("{what}: the header declares {n} values, but only {i} come before '{w}'"))
                    } else {
                        self.error(format!("{what}: expected a number, found '{w}'"))
                    }
                })?;
                out.push(x);
            }
            Ok((out, at))
        }
    }

    fn unsupported_type(&self, ty: &str, what: &str) -> ImportError {
        ImportError::unsupported(self.path, At::Line(self.line), format!("{what}: data type '{ty}'"))
    }

    /// Skips a `METADATA` block (up to an empty line).
    fn skip_metadata(&mut self) {
        self.rest_of_line();
        loop {
            if self.pos >= self.bytes.len() || self.rest_of_line().trim().is_empty() {
                break;
            }
        }
    }
}

fn type_size(ty: &str) -> Option<usize> {
    Some(match ty.to_ascii_lowercase().as_str() {
        "char" | "unsigned_char" => 1,
        "short" | "unsigned_short" => 2,
        "int" | "unsigned_int" | "float" | "vtkidtype" => 4,
        "long" | "unsigned_long" | "double" | "vtktypeint64" | "vtktypeuint64" => 8,
        _ => return None,
    })
}

fn decode_be(c: &[u8], ty: &str) -> f64 {
    match ty.to_ascii_lowercase().as_str() {
        "char" => c[0] as i8 as f64,
        "unsigned_char" => c[0] as f64,
        "short" => i16::from_be_bytes([c[0], c[1]]) as f64,
        "unsigned_short" => u16::from_be_bytes([c[0], c[1]]) as f64,
        "int" | "vtkidtype" => i32::from_be_bytes(c.try_into().unwrap()) as f64,
        "unsigned_int" => u32::from_be_bytes(c.try_into().unwrap()) as f64,
        "float" => f32::from_be_bytes(c.try_into().unwrap()) as f64,
        "double" => f64::from_be_bytes(c.try_into().unwrap()),
        "unsigned_long" | "vtktypeuint64" => u64::from_be_bytes(c.try_into().unwrap()) as f64,
        _ => i64::from_be_bytes(c.try_into().unwrap()) as f64,
    }
}

fn to_vec3(v: &[f64]) -> Vec<Vec3> {
    v.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])).collect()
}

/// A non-negative integer entry (a count or an offset), or `None`.
fn as_count(v: f64) -> Option<usize> {
    (v >= 0.0 && v <= crate::dataset::MAX_ITEMS as f64 && v.fract() == 0.0).then_some(v as usize)
}

/// Cells as read: each cell's range of `list` (its points or polyhedron face stream), the list,
/// and where the list is in the file.
struct LegacyCells {
    ranges: Vec<(usize, usize)>,
    list: Vec<f64>,
    block: Block,
    /// The keyword of the list (`CELLS` or `CONNECTIVITY`) and its line.
    name: &'static str,
    line: usize,
}

/// The dataset-describing parts as they are read.
#[derive(Default)]
struct Parts {
    dataset: String,
    points: Option<(Vec<Vec3>, usize)>,
    cells: Option<LegacyCells>,
    types: Option<(Vec<f64>, Block, usize)>,
    dims: Option<[usize; 3]>,
    origin: Vec3,
    spacing: Option<Vec3>,
    coords: [Option<Vec<f64>>; 3],
}

/// Reads a legacy VTK file into its geometry and arrays.
pub fn read_legacy(path: &Path, bytes: &[u8]) -> Result<(RawGeometry, Vec<RawArray>, String)> {
    let mut c = Cursor { path, bytes, pos: 0, line: 1, binary: false };
    let first = c.rest_of_line().trim().to_string();
    let version = first.to_ascii_lowercase().strip_prefix("# vtk datafile version").map(|v| v.trim().to_string()).ok_or_else(|| {
        ImportError::parse(
            path,
            At::Line(1),
            format!("not a legacy VTK file: the first line is '{first}', expected '# vtk DataFile Version x.y'"),
        )
    })?;
    let new_cells = version.parse::<f64>().map(|v| v >= 5.0).unwrap_or(false);
    c.rest_of_line(); // title
    let mode = c.expect_word("ASCII or BINARY")?.to_ascii_uppercase();
    c.binary = match mode.as_str() {
        "ASCII" => false,
        "BINARY" => true,
        other => return Err(c.error(format!("expected ASCII or BINARY, found '{other}'"))),
    };
    let mut parts = Parts::default();
    let mut arrays = Vec::new();
    let mut section: Option<(Location, usize)> = None;
    // POINT_DATA / CELL_DATA headers: where, their count and line.
    let mut sections: Vec<(Location, usize, usize)> = Vec::new();
    while let Some(kw) = c.word()? {
        let kw_up = kw.to_ascii_uppercase();
        if kw.parse::<f64>().is_ok() {
            return Err(c.error(format!(
                "unexpected number '{kw}' where a keyword should be: the data before it have more values than their header declares"
            )));
        }
        match kw_up.as_str() {
            "DATASET" => {
                parts.dataset = c.expect_word("the dataset type")?.to_ascii_uppercase();
                if !matches!(parts.dataset.as_str(), "UNSTRUCTURED_GRID" | "STRUCTURED_POINTS" | "RECTILINEAR_GRID" | "STRUCTURED_GRID") {
                    return Err(ImportError::unsupported(
                        path,
                        At::Line(c.line),
                        format!("DATASET {} (a velocity field needs a volume dataset)", parts.dataset),
                    ));
                }
            }
            "POINTS" => {
                let line = c.line;
                let n = c.count("the point count")?;
                let ty = c.expect_word("the point data type")?;
                let len = c.times(3, n, "POINTS")?;
                parts.points = Some((to_vec3(&c.values(len, ty, "POINTS")?), line));
            }
            "CELLS" => {
                let line = c.line;
                let a = c.count("the cell count")?;
                let b = c.count("the cell list size")?;
                if new_cells {
                    // 5.1: OFFSETS (a values) then CONNECTIVITY (b values).
                    let mut offsets = None;
                    let mut conn = None;
                    for _ in 0..2 {
                        let which = c.expect_word("OFFSETS or CONNECTIVITY")?.to_ascii_uppercase();
                        let ty = c.expect_word("a data type")?;
                        match which.as_str() {
                            "OFFSETS" => offsets = Some(c.values_at(a, ty, "OFFSETS")?),
                            "CONNECTIVITY" => conn = Some(c.values_at(b, ty, "CONNECTIVITY")?),
                            other => return Err(c.error(format!("expected OFFSETS or CONNECTIVITY after CELLS, found '{other}'"))),
                        }
                    }
                    let (offsets, oblock) = offsets.ok_or_else(|| c.error("CELLS without OFFSETS"))?;
                    let (conn, cblock) = conn.ok_or_else(|| c.error("CELLS without CONNECTIVITY"))?;
                    // `a` offsets for a − 1 cells, the last one the connectivity's length.
                    let mut ranges = Vec::with_capacity(offsets.len().saturating_sub(1));
                    let mut last = 0usize;
                    for (i, &o) in offsets.iter().enumerate() {
                        let bad = |m: String| ImportError::parse(path, oblock.locate(bytes, i), format!("OFFSETS entry {i}: {m}"));
                        let o = as_count(o).ok_or_else(|| bad(format!("{o} is not an offset")))?;
                        if o > conn.len() || o < last || (i == 0 && o != 0) {
                            return Err(bad(format!(
                                "offset {o} is out of order or past the connectivity (the previous offset is {last}, CONNECTIVITY has {} entries)",
                                conn.len()
                            )));
                        }
                        if i > 0 {
                            ranges.push((last, o));
                        }
                        last = o;
                    }
                    if last != conn.len() {
                        return Err(ImportError::parse(
                            path,
                            oblock.locate(bytes, offsets.len().saturating_sub(1)),
                            format!("OFFSETS: the last offset is {last}, but CONNECTIVITY has {} entries", conn.len()),
                        ));
                    }
                    parts.cells = Some(LegacyCells { ranges, list: conn, block: cblock, name: "CONNECTIVITY", line });
                } else {
                    let (list, block) = c.values_at(b, "int", "CELLS")?;
                    // Each cell: count, then that many entries.
                    let mut ranges = Vec::with_capacity(a.min(list.len()));
                    let mut at = 0usize;
                    for i in 0..a {
                        let Some(&k) = list.get(at) else {
                            return Err(ImportError::parse(
                                path,
                                At::Line(line),
                                format!("CELLS {a} {b}: the list of {b} entries ends before cell {i}"),
                            ));
                        };
                        let k = as_count(k).filter(|&k| k < list.len() - at).ok_or_else(|| {
                            ImportError::parse(
                                path,
                                block.locate(bytes, at),
                                format!(
                                    "CELLS entry {at}: cell {i} has {k} entries, more than the {} left in the list",
                                    list.len() - at - 1
                                ),
                            )
                        })?;
                        ranges.push((at + 1, at + 1 + k));
                        at += 1 + k;
                    }
                    if at != list.len() {
                        return Err(ImportError::parse(
                            path,
                            At::Line(line),
                            format!("CELLS {a} {b}: the cells use {at} of {} list entries", list.len()),
                        ));
                    }
                    parts.cells = Some(LegacyCells { ranges, list, block, name: "CELLS", line });
                }
            }
            "CELL_TYPES" => {
                let line = c.line;
                let n = c.count("the cell type count")?;
                let (t, block) = c.values_at(n, "int", "CELL_TYPES")?;
                parts.types = Some((t, block, line));
            }
            "DIMENSIONS" => parts.dims = Some([c.count("nx")?, c.count("ny")?, c.count("nz")?]),
            "ORIGIN" => parts.origin = Vec3::new(c.number("ORIGIN x")?, c.number("ORIGIN y")?, c.number("ORIGIN z")?),
            "SPACING" | "ASPECT_RATIO" => {
                parts.spacing = Some(Vec3::new(c.number("SPACING x")?, c.number("SPACING y")?, c.number("SPACING z")?))
            }
            "X_COORDINATES" | "Y_COORDINATES" | "Z_COORDINATES" => {
                let k = (kw_up.as_bytes()[0] - b'X') as usize;
                let n = c.count("the coordinate count")?;
                let ty = c.expect_word("the coordinate data type")?;
                parts.coords[k] = Some(c.values(n, ty, kw)?);
            }
            "POINT_DATA" | "CELL_DATA" => {
                let line = c.line;
                let n = c.count("the attribute count")?;
                let at = if kw_up == "POINT_DATA" { Location::Points } else { Location::Cells };
                section = Some((at, n));
                sections.push((at, n, line));
            }
            "FIELD" => {
                let _name = c.expect_word("the field name")?;
                let k = c.count("the array count")?;
                for _ in 0..k {
                    let name = c.expect_word("an array name")?.to_string();
                    if name == "NULL_ARRAY" {
                        continue;
                    }
                    let comps = c.count("the component count")?;
                    let tuples = c.count("the tuple count")?;
                    let ty = c.expect_word("the array data type")?;
                    let len = c.times(comps, tuples, &name)?;
                    let values = c.values(len, ty, &name)?;
                    if let Some((at, n)) = section {
                        if tuples != n {
                            return Err(c.error(format!("array '{name}' has {tuples} tuples, the section has {n}")));
                        }
                        arrays.push(RawArray { name, components: comps, values, at });
                    }
                    // Arrays outside POINT_DATA/CELL_DATA (e.g. TimeValue) describe the dataset.
                    let save = (c.pos, c.line);
                    if c.word()?.is_some_and(|w| w.eq_ignore_ascii_case("METADATA")) {
                        c.skip_metadata();
                    } else {
                        (c.pos, c.line) = save;
                    }
                }
            }
            "SCALARS"
            | "VECTORS"
            | "NORMALS"
            | "TENSORS"
            | "TENSORS6"
            | "TEXTURE_COORDINATES"
            | "GLOBAL_IDS"
            | "PEDIGREE_IDS"
            | "COLOR_SCALARS" => {
                let (at, n) = section.ok_or_else(|| c.error(format!("{kw} outside POINT_DATA or CELL_DATA")))?;
                let name = c.expect_word("the attribute name")?.to_string();
                let (comps, ty) = match kw_up.as_str() {
                    "SCALARS" => {
                        let ty = c.expect_word("the data type")?.to_string();
                        // Optional component count, then LOOKUP_TABLE.
                        let w = c.expect_word("LOOKUP_TABLE")?;
                        let comps = if w.eq_ignore_ascii_case("LOOKUP_TABLE") {
                            1
                        } else {
                            let k = w.parse().map_err(|_| c.error(format!("expected a component count or LOOKUP_TABLE, found '{w}'")))?;
                            let lt = c.expect_word("LOOKUP_TABLE")?;
                            if !lt.eq_ignore_ascii_case("LOOKUP_TABLE") {
                                return Err(c.error(format!("expected LOOKUP_TABLE, found '{lt}'")));
                            }
                            k
                        };
                        c.expect_word("the lookup table name")?;
                        (comps, ty)
                    }
                    "VECTORS" | "NORMALS" => (3, c.expect_word("the data type")?.to_string()),
                    "TENSORS" => (9, c.expect_word("the data type")?.to_string()),
                    "TENSORS6" => (6, c.expect_word("the data type")?.to_string()),
                    "TEXTURE_COORDINATES" => (c.count("the dimension")?, c.expect_word("the data type")?.to_string()),
                    "COLOR_SCALARS" => {
                        let k = c.count("the component count")?;
                        (k, if c.binary { "unsigned_char".to_string() } else { "float".to_string() })
                    }
                    _ => (1, c.expect_word("the data type")?.to_string()),
                };
                let len = c.times(comps, n, &name)?;
                let values = c.values(len, &ty, &name)?;
                arrays.push(RawArray { name, components: comps, values, at });
            }
            "LOOKUP_TABLE" => {
                c.expect_word("the table name")?;
                let n = c.count("the table size")?;
                let len = c.times(4, n, "LOOKUP_TABLE")?;
                c.values(len, if c.binary { "unsigned_char" } else { "float" }, "LOOKUP_TABLE")?;
            }
            "METADATA" => c.skip_metadata(),
            "POLYGONS" | "LINES" | "VERTICES" | "TRIANGLE_STRIPS" => {
                return Err(ImportError::unsupported(path, At::Line(c.line), format!("{kw} (POLYDATA has no volume)")));
            }
            _ => return Err(c.error(format!("unexpected keyword '{kw}'"))),
        }
    }
    let geometry = geometry_of(path, bytes, parts)?;
    for (at, n, line) in sections {
        let (want, what) = match at {
            Location::Points => (geometry.n_points(), "points"),
            Location::Cells => (geometry.n_cells(), "cells"),
        };
        if n != want {
            let kw = if at == Location::Points { "POINT_DATA" } else { "CELL_DATA" };
            return Err(ImportError::parse(path, At::Line(line), format!("{kw} {n}, but the dataset has {want} {what}")));
        }
    }
    let format = format!("VTK legacy {} (version {version})", if c.binary { "BINARY" } else { "ASCII" });
    Ok((geometry, arrays, format))
}

fn check_dims(path: &Path, d: &[usize; 3]) -> Result<()> {
    match d[0].checked_mul(d[1]).and_then(|n| n.checked_mul(d[2])) {
        Some(n) if n <= crate::dataset::MAX_ITEMS => Ok(()),
        _ => Err(ImportError::parse(
            path,
            At::Key("DIMENSIONS".into()),
            format!("{}×{}×{} points is beyond the supported {}", d[0], d[1], d[2], crate::dataset::MAX_ITEMS),
        )),
    }
}

fn geometry_of(path: &Path, bytes: &[u8], p: Parts) -> Result<RawGeometry> {
    let missing = |what: &str| ImportError::parse(path, At::Key(what.into()), format!("missing for DATASET {}", p.dataset));
    match p.dataset.as_str() {
        "UNSTRUCTURED_GRID" => {
            let (points, _) = p.points.ok_or_else(|| missing("POINTS"))?;
            let cells = p.cells.ok_or_else(|| missing("CELLS"))?;
            let (raw_types, tblock, tline) = p.types.ok_or_else(|| missing("CELL_TYPES"))?;
            if raw_types.len() != cells.ranges.len() {
                return Err(ImportError::parse(
                    path,
                    At::Line(tline),
                    format!("CELL_TYPES {} for {} cells (CELLS at line {})", raw_types.len(), cells.ranges.len(), cells.line),
                ));
            }
            let mut types = Vec::with_capacity(raw_types.len());
            for (i, &t) in raw_types.iter().enumerate() {
                let t = as_count(t).and_then(|t| u8::try_from(t).ok()).ok_or_else(|| {
                    ImportError::parse(
                        path,
                        tblock.locate(bytes, i),
                        format!("CELL_TYPES: cell {i} has type {t}, not a VTK cell type (0..=255)"),
                    )
                })?;
                types.push(t);
            }
            let mut offsets = Vec::with_capacity(types.len() + 1);
            offsets.push(0);
            let mut data = Vec::with_capacity(cells.list.len());
            for (i, (&t, &(a, b))) in types.iter().zip(&cells.ranges).enumerate() {
                push_cell(&mut data, &format!("cell {i}"), &cells.list[a..b], t == crate::mesh::cells::VTK_POLYHEDRON, points.len(), 0)
                    .map_err(|e| {
                        let k = a + e.entry;
                        ImportError::parse(path, cells.block.locate(bytes, k), format!("{} entry {k}: {}", cells.name, e.message))
                    })?;
                offsets.push(data.len());
            }
            Ok(RawGeometry::Unstructured { points, cells: RawCells { types, offsets, data } })
        }
        "STRUCTURED_POINTS" => {
            let dims = p.dims.ok_or_else(|| missing("DIMENSIONS"))?;
            check_dims(path, &dims)?;
            let spacing = p.spacing.ok_or_else(|| missing("SPACING"))?;
            Ok(RawGeometry::Image { dims, origin: p.origin, spacing, direction: Matrix3::identity() })
        }
        "RECTILINEAR_GRID" => {
            let [x, y, z] = p.coords;
            let names = ["X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES"];
            let lines = [x.ok_or_else(|| missing(names[0]))?, y.ok_or_else(|| missing(names[1]))?, z.ok_or_else(|| missing(names[2]))?];
            if let Some(d) = p.dims {
                let counts = [lines[0].len(), lines[1].len(), lines[2].len()];
                if d != counts {
                    return Err(ImportError::parse(
                        path,
                        At::Key("DIMENSIONS".into()),
                        format!(
                            "DIMENSIONS {} {} {} do not match the coordinate counts {} {} {}",
                            d[0], d[1], d[2], counts[0], counts[1], counts[2]
                        ),
                    ));
                }
            }
            Ok(RawGeometry::Rectilinear { lines })
        }
        "STRUCTURED_GRID" => {
            let dims = p.dims.ok_or_else(|| missing("DIMENSIONS"))?;
            check_dims(path, &dims)?;
            let (points, line) = p.points.ok_or_else(|| missing("POINTS"))?;
            let want = dims.iter().product::<usize>();
            if points.len() != want {
                return Err(ImportError::parse(
                    path,
                    At::Line(line),
                    format!("POINTS {}, but DIMENSIONS {} {} {} make {want} points", points.len(), dims[0], dims[1], dims[2]),
                ));
            }
            Ok(RawGeometry::Structured { dims, points })
        }
        "" => Err(ImportError::parse(path, At::Key("DATASET".into()), "missing")),
        other => Err(ImportError::unsupported(path, At::Key("DATASET".into()), other.to_string())),
    }
}
