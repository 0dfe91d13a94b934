//! XML VTK files: `.vtu` (UnstructuredGrid, polyhedra through `faces`/`faceoffsets`), `.vti`
//! (ImageData, with `Direction`), `.vtr` (RectilinearGrid) and `.vts` (StructuredGrid); one or
//! several pieces (structured pieces are placed by their `Extent`); `DataArray`s in `ascii`,
//! inline `binary` (base64) or `appended` (`raw` or `base64`) format, uncompressed or
//! `vtkZLibDataCompressor`; either byte order and header type. And `.vtm` multiblock files, from
//! which the block named `internal` (foamToVTK's volume mesh) or else the first volume dataset
//! is read.
//!
//! The XML before `<AppendedData>` is parsed with quick-xml; the appended section, which may hold
//! raw bytes no XML parser accepts, is located and read directly. A file that ends with elements
//! still open (or, with appended data, without `</AppendedData></VTKFile>` at its end) is
//! reported as truncated, with the line and byte where it ends and the elements open there.
//! Counts are checked against the data: `NumberOfPoints`/`NumberOfCells` and piece extents
//! against the arrays' lengths, the last cell offset against the connectivity's length, every
//! connectivity entry against the piece's points (see [`super::connectivity`]); sizes from the
//! headers are only allocated once the data behind them have been decoded.

use super::connectivity::push_cell;
use super::encoding::{decode_base64_block, decode_raw_block, to_numbers, BlockLayout};
use super::raw::{RawArray, RawCells, RawGeometry};
use crate::dataset::Location;
use crate::error::{ImportError, Location as At, Result};
use nalgebra::Matrix3;
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::path::{Path, PathBuf};
use towline_core::Vec3;

/// The most components a `DataArray` may declare.
const MAX_COMPONENTS: usize = 1 << 16;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Section {
    Points,
    Cells,
    PointData,
    CellData,
    Coordinates,
    Other,
}

#[derive(Debug, Clone)]
struct XmlArray {
    section: Section,
    piece: usize,
    name: String,
    ty: String,
    components: usize,
    format: String,
    offset: Option<usize>,
    text: Vec<u8>,
    line: usize,
}

#[derive(Debug, Clone, Default)]
struct Piece {
    n_points: usize,
    n_cells: usize,
    extent: Option<[i64; 6]>,
}

#[derive(Debug, Default)]
struct XmlFile {
    kind: String,
    layout: Option<BlockLayout>,
    whole_extent: Option<[i64; 6]>,
    origin: Vec3,
    spacing: Vec3,
    direction: Option<Matrix3<f64>>,
    pieces: Vec<Piece>,
    arrays: Vec<XmlArray>,
    /// (raw encoding, offset of the first byte after '_')
    appended: Option<(bool, usize)>,
}

fn line_of(bytes: &[u8], pos: usize) -> usize {
    1 + bytes[..pos.min(bytes.len())].iter().filter(|&&b| b == b'\n').count()
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

fn attr(e: &BytesStart<'_>, key: &str) -> Option<String> {
    e.attributes().flatten().find(|a| a.key.as_ref() == key.as_bytes()).and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
}

fn numbers<const N: usize>(path: &Path, s: &str, what: &str, line: usize) -> Result<[f64; N]> {
    let v: Vec<f64> = s
        .split_whitespace()
        .map(|w| w.parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| ImportError::parse(path, At::Line(line), format!("{what}='{s}' is not {N} numbers")))?;
    v.try_into().map_err(|_| ImportError::parse(path, At::Line(line), format!("{what}='{s}' is not {N} numbers")))
}

fn extent(path: &Path, s: &str, line: usize) -> Result<[i64; 6]> {
    let bad = || ImportError::parse(path, At::Line(line), format!("Extent='{s}' is not 6 integers"));
    let v: Vec<i64> = s.split_whitespace().map(|w| w.parse::<i64>()).collect::<std::result::Result<_, _>>().map_err(|_| bad())?;
    v.try_into().map_err(|_| bad())
}

/// An element open while parsing: its tag, its `Name` attribute and its line.
#[derive(Debug, Clone)]
struct Open {
    tag: String,
    name: Option<String>,
    line: usize,
}

/// The open elements, innermost last, as a message shows them.
fn show_open(stack: &[Open]) -> String {
    let Some((inner, outer)) = stack.split_last() else { return "no element open".into() };
    let name = |o: &Open| match &o.name {
        Some(n) => format!("<{} Name=\"{n}\">", o.tag),
        None => format!("<{}>", o.tag),
    };
    let mut s = format!("inside {} (opened at line {})", name(inner), inner.line);
    if !outer.is_empty() {
        s += &format!(", within {}", outer.iter().map(name).collect::<Vec<_>>().join(" "));
    }
    s
}

struct Parser<'a> {
    path: &'a Path,
    bytes: &'a [u8],
    file: XmlFile,
    section: Section,
    current: Option<XmlArray>,
    stack: Vec<Open>,
}

impl Parser<'_> {
    fn open(&mut self, e: &BytesStart<'_>, empty: bool, line: usize) -> Result<()> {
        let path = self.path;
        if !empty {
            self.stack.push(Open { tag: String::from_utf8_lossy(e.name().as_ref()).into_owned(), name: attr(e, "Name"), line });
        }
        match e.name().as_ref() {
            b"VTKFile" => {
                self.file.kind = attr(e, "type").unwrap_or_default();
                let big = attr(e, "byte_order").is_some_and(|b| b == "BigEndian");
                let header_u64 = attr(e, "header_type").is_some_and(|h| h == "UInt64");
                let zlib = match attr(e, "compressor").as_deref() {
                    None | Some("") => false,
                    Some("vtkZLibDataCompressor") => true,
                    Some(other) => {
                        return Err(ImportError::unsupported(
                            path,
                            At::Line(line),
                            format!("compressor '{other}' (only vtkZLibDataCompressor is read)"),
                        ))
                    }
                };
                self.file.layout = Some(BlockLayout { big_endian: big, header_u64, zlib });
            }
            b"ImageData" | b"RectilinearGrid" | b"StructuredGrid" | b"UnstructuredGrid" => {
                if let Some(w) = attr(e, "WholeExtent") {
                    self.file.whole_extent = Some(extent(path, &w, line)?);
                }
                if let Some(o) = attr(e, "Origin") {
                    let [x, y, z] = numbers::<3>(path, &o, "Origin", line)?;
                    self.file.origin = Vec3::new(x, y, z);
                }
                if let Some(s) = attr(e, "Spacing") {
                    let [x, y, z] = numbers::<3>(path, &s, "Spacing", line)?;
                    self.file.spacing = Vec3::new(x, y, z);
                }
                if let Some(d) = attr(e, "Direction") {
                    let m = numbers::<9>(path, &d, "Direction", line)?;
                    self.file.direction = Some(Matrix3::from_row_slice(&m));
                }
            }
            b"Piece" => {
                let count = |k: &str| -> Result<usize> {
                    match attr(e, k) {
                        Some(v) => v.trim().parse::<usize>().ok().filter(|&n| n <= crate::dataset::MAX_ITEMS).ok_or_else(|| {
                            ImportError::parse(
                                path,
                                At::Line(line),
                                format!("{k}='{v}' is not a count (0..={})", crate::dataset::MAX_ITEMS),
                            )
                        }),
                        None => Ok(0),
                    }
                };
                let ext = match attr(e, "Extent") {
                    Some(x) => Some(extent(path, &x, line)?),
                    None => None,
                };
                self.file.pieces.push(Piece { n_points: count("NumberOfPoints")?, n_cells: count("NumberOfCells")?, extent: ext });
            }
            b"Points" | b"Cells" | b"PointData" | b"CellData" | b"Coordinates" | b"FieldData" if !empty => {
                self.section = match e.name().as_ref() {
                    b"Points" => Section::Points,
                    b"Cells" => Section::Cells,
                    b"PointData" => Section::PointData,
                    b"CellData" => Section::CellData,
                    b"Coordinates" => Section::Coordinates,
                    _ => Section::Other,
                };
            }
            b"DataArray" => {
                let components = match attr(e, "NumberOfComponents") {
                    Some(v) => v.trim().parse::<usize>().ok().filter(|&n| (1..=MAX_COMPONENTS).contains(&n)).ok_or_else(|| {
                        ImportError::parse(path, At::Line(line), format!("NumberOfComponents='{v}' is not a count of 1..={MAX_COMPONENTS}"))
                    })?,
                    None => 1,
                };
                let offset = match attr(e, "offset") {
                    Some(v) => Some(
                        v.trim()
                            .parse()
                            .map_err(|_| ImportError::parse(path, At::Line(line), format!("offset='{v}' is not a byte offset")))?,
                    ),
                    None => None,
                };
                let a = XmlArray {
                    section: self.section,
                    piece: self.file.pieces.len().saturating_sub(1),
                    name: attr(e, "Name").unwrap_or_default(),
                    ty: attr(e, "type").unwrap_or_default(),
                    components,
                    format: attr(e, "format").unwrap_or_else(|| "ascii".into()),
                    offset,
                    text: Vec::new(),
                    line,
                };
                if empty {
                    self.file.arrays.push(a);
                } else {
                    self.current = Some(a);
                }
            }
            _ => {}
        }
        Ok(())
    }

    fn close(&mut self, name: &[u8]) {
        self.stack.pop();
        match name {
            b"DataArray" => {
                if let Some(a) = self.current.take() {
                    self.file.arrays.push(a);
                }
            }
            b"Points" | b"Cells" | b"PointData" | b"CellData" | b"Coordinates" | b"FieldData" => self.section = Section::Other,
            _ => {}
        }
    }
}

/// Parses the XML part of a VTK file and locates its appended data.
fn parse(path: &Path, bytes: &[u8]) -> Result<XmlFile> {
    let mut file = XmlFile::default();
    let xml_end = match find(bytes, b"<AppendedData") {
        Some(at) => {
            let gt = at
                + bytes[at..]
                    .iter()
                    .position(|&b| b == b'>')
                    .ok_or_else(|| ImportError::parse(path, At::Line(line_of(bytes, at)), "unterminated <AppendedData> tag"))?;
            let tag = String::from_utf8_lossy(&bytes[at..gt]).to_string();
            let raw = !tag.contains("base64");
            let us = gt
                + 1
                + bytes[gt + 1..]
                    .iter()
                    .position(|&b| b == b'_')
                    .ok_or_else(|| ImportError::parse(path, At::Line(line_of(bytes, gt)), "no '_' marker after <AppendedData>"))?;
            file.appended = Some((raw, us + 1));
            at
        }
        None => bytes.len(),
    };
    let mut p = Parser { path, bytes, file, section: Section::Other, current: None, stack: Vec::new() };
    let mut reader = Reader::from_reader(&bytes[..xml_end]);
    loop {
        let pos = reader.buffer_position() as usize;
        let ev = match reader.read_event() {
            Ok(ev) => ev,
            Err(quick_xml::Error::Syntax(e)) if !matches!(e, quick_xml::errors::SyntaxError::InvalidBangMarkup) => {
                // An unclosed tag, comment, declaration or CDATA: the input ended inside it.
                let end = reader.buffer_position() as usize;
                return Err(ImportError::truncated(
                    path,
                    At::Line(line_of(bytes, end)),
                    format!(
                        "the file ends at line {} (byte {end}) in a tag begun at line {} ({e}), {}",
                        line_of(bytes, end),
                        line_of(bytes, pos),
                        show_open(&p.stack)
                    ),
                ));
            }
            Err(e) => return Err(ImportError::parse(path, At::Line(line_of(p.bytes, pos)), format!("XML: {e}"))),
        };
        match ev {
            Event::Eof => break,
            Event::Start(e) => p.open(&e, false, line_of(p.bytes, pos))?,
            Event::Empty(e) => p.open(&e, true, line_of(p.bytes, pos))?,
            Event::Text(t) => {
                if let Some(a) = p.current.as_mut() {
                    a.text.extend_from_slice(&t);
                }
            }
            Event::End(e) => p.close(e.name().as_ref()),
            _ => {}
        }
    }
    if p.file.layout.is_none() {
        return Err(ImportError::parse(path, At::Line(1), "no <VTKFile> element: not an XML VTK file"));
    }
    match p.file.appended {
        None if !p.stack.is_empty() => {
            return Err(ImportError::truncated(
                path,
                At::Line(line_of(bytes, bytes.len())),
                format!("the file ends at line {} (byte {}) {}", line_of(bytes, bytes.len()), bytes.len(), show_open(&p.stack)),
            ));
        }
        Some(_) => {
            if p.stack.len() != 1 {
                return Err(ImportError::parse(
                    path,
                    At::Line(line_of(bytes, xml_end)),
                    format!(
                        "<AppendedData> must follow the dataset's elements directly inside <VTKFile>; it comes {}",
                        show_open(&p.stack)
                    ),
                ));
            }
            let tail: Vec<u8> = bytes[xml_end..].iter().rev().copied().filter(|b| !b.is_ascii_whitespace()).take(32).collect();
            let want: Vec<u8> = b"</AppendedData></VTKFile>".iter().rev().copied().collect();
            if !tail.starts_with(&want) {
                return Err(ImportError::truncated(
                    path,
                    At::Byte(bytes.len()),
                    format!(
                        "the file ends at byte {} (line {}) inside <AppendedData> (opened at line {}): it does not end with </AppendedData></VTKFile>",
                        bytes.len(),
                        line_of(bytes, bytes.len()),
                        line_of(bytes, xml_end)
                    ),
                ));
            }
        }
        None => {}
    }
    Ok(p.file)
}

impl XmlFile {
    fn layout(&self) -> BlockLayout {
        self.layout.unwrap_or(BlockLayout { big_endian: false, header_u64: false, zlib: false })
    }

    /// The values of array `a`, whatever their number.
    fn decode(&self, path: &Path, bytes: &[u8], a: &XmlArray) -> Result<Vec<f64>> {
        let err = |m: String| ImportError::parse(path, At::Line(a.line), format!("DataArray '{}': {m}", a.name));
        let layout = self.layout();
        Ok(match a.format.as_str() {
            "ascii" => {
                let text = std::str::from_utf8(&a.text).map_err(|_| err("ascii data are not text".into()))?;
                text.split_whitespace()
                    .map(|w| w.parse::<f64>().map_err(|_| err(format!("'{w}' is not a number"))))
                    .collect::<Result<Vec<f64>>>()?
            }
            "binary" => {
                let text: Vec<u8> = a.text.iter().copied().filter(|b| !b.is_ascii_whitespace()).collect();
                let raw = decode_base64_block(&text, &layout).map_err(err)?;
                to_numbers(&raw, &a.ty, layout.big_endian).map_err(err)?
            }
            "appended" => {
                let (raw_enc, start) = self.appended.ok_or_else(|| err("format='appended' but the file has no <AppendedData>".into()))?;
                let offset = a.offset.ok_or_else(|| err("format='appended' without an offset".into()))?;
                let block = start
                    .checked_add(offset)
                    .and_then(|at| bytes.get(at..))
                    .ok_or_else(|| err(format!("offset {offset} is past the end of the file")))?;
                let raw = if raw_enc { decode_raw_block(block, &layout) } else { decode_base64_block(block, &layout) }.map_err(err)?;
                to_numbers(&raw, &a.ty, layout.big_endian).map_err(err)?
            }
            other => return Err(err(format!("format '{other}' (expected ascii, binary or appended)"))),
        })
    }

    /// The values of array `a`, checked to hold `tuples` tuples.
    fn values(&self, path: &Path, bytes: &[u8], a: &XmlArray, tuples: usize) -> Result<Vec<f64>> {
        let values = self.decode(path, bytes, a)?;
        if tuples.checked_mul(a.components) != Some(values.len()) {
            return Err(ImportError::parse(
                path,
                At::Line(a.line),
                format!(
                    "DataArray '{}': {} values where {tuples} tuples of {} components were expected",
                    a.name,
                    values.len(),
                    a.components
                ),
            ));
        }
        Ok(values)
    }

    fn find(&self, piece: usize, section: Section, name: Option<&str>) -> Option<&XmlArray> {
        self.arrays.iter().find(|a| a.piece == piece && a.section == section && name.is_none_or(|n| a.name == n))
    }
}

fn to_index(path: &Path, v: f64, what: &str, line: usize) -> Result<u32> {
    if v >= 0.0 && v < u32::MAX as f64 && v.fract() == 0.0 {
        Ok(v as u32)
    } else {
        Err(ImportError::parse(path, At::Line(line), format!("{what}: {v} is not a valid index")))
    }
}

/// Node counts of a valid extent (`e[2k] ≤ e[2k+1]`, checked by the caller); 1 for an empty
/// range.
fn extent_dims(e: &[i64; 6]) -> [usize; 3] {
    std::array::from_fn(|k| usize::try_from(e[2 * k + 1].saturating_sub(e[2 * k]).saturating_add(1)).unwrap_or(1).max(1))
}

/// The extent's node counts, if its ranges are ordered and it holds at most
/// [`MAX_ITEMS`](crate::dataset::MAX_ITEMS) nodes.
fn checked_dims(e: &[i64; 6]) -> Option<[usize; 3]> {
    let mut d = [0usize; 3];
    for k in 0..3 {
        let n = e[2 * k + 1].checked_sub(e[2 * k])?.checked_add(1)?;
        d[k] = usize::try_from(n).ok().filter(|&n| n >= 1)?;
    }
    d[0].checked_mul(d[1])?.checked_mul(d[2]).filter(|&n| n <= crate::dataset::MAX_ITEMS)?;
    Some(d)
}

/// Copies a piece's tuples into the whole extent's array (extents checked by the caller: the
/// piece inside the whole, `src` holding the piece's tuples, `dst` the whole's).
fn scatter(whole: &[i64; 6], piece: &[i64; 6], cells: bool, comps: usize, src: &[f64], dst: &mut [f64]) {
    let wd = extent_dims(whole).map(|n| if cells { n.saturating_sub(1).max(1) } else { n });
    let pd = extent_dims(piece).map(|n| if cells { n.saturating_sub(1).max(1) } else { n });
    let shift: [usize; 3] = std::array::from_fn(|k| usize::try_from(piece[2 * k] - whole[2 * k]).unwrap_or(0));
    for k in 0..pd[2] {
        for j in 0..pd[1] {
            for i in 0..pd[0] {
                let (gi, gj, gk) = (i + shift[0], j + shift[1], k + shift[2]);
                if gi >= wd[0] || gj >= wd[1] || gk >= wd[2] {
                    continue;
                }
                let s = (i + pd[0] * (j + pd[1] * k)) * comps;
                let d = (gi + wd[0] * (gj + wd[1] * gk)) * comps;
                if let (Some(from), Some(to)) = (src.get(s..s + comps), dst.get_mut(d..d + comps)) {
                    to.copy_from_slice(from);
                }
            }
        }
    }
}

/// Reads an XML VTK dataset file into its geometry and arrays.
pub fn read_xml(path: &Path, bytes: &[u8]) -> Result<(RawGeometry, Vec<RawArray>, String)> {
    let file = parse(path, bytes)?;
    if file.pieces.is_empty() {
        return Err(ImportError::parse(path, At::Key("Piece".into()), format!("the {} has no <Piece>", file.kind)));
    }
    let enc = match file.appended {
        Some((true, _)) => "appended raw",
        Some((false, _)) => "appended base64",
        None if file.arrays.iter().any(|a| a.format == "binary") => "inline base64",
        None => "ascii",
    };
    let format = format!("VTK XML {} ({enc}{})", file.kind, if file.layout().zlib { ", zlib" } else { "" });
    let (geometry, arrays) = match file.kind.as_str() {
        "UnstructuredGrid" => unstructured(path, bytes, &file)?,
        "ImageData" | "RectilinearGrid" | "StructuredGrid" => structured(path, bytes, &file)?,
        other => {
            return Err(ImportError::unsupported(
                path,
                At::Key("VTKFile.type".into()),
                format!("'{other}' (a velocity field needs UnstructuredGrid, ImageData, RectilinearGrid or StructuredGrid)"),
            ))
        }
    };
    Ok((geometry, arrays, format))
}

/// Puts the pieces' values of an array (location, components, each piece's values) into one array.
type Placer<'a> = dyn Fn(Location, usize, &[Vec<f64>]) -> Vec<f64> + 'a;

/// Point and cell arrays of every piece, concatenated (names present in all pieces only). Every
/// piece is decoded (and its length checked against `count`) before `place` allocates the whole.
fn data_arrays(
    path: &Path,
    bytes: &[u8],
    file: &XmlFile,
    count: impl Fn(usize, Location) -> usize,
    place: Option<&Placer<'_>>,
) -> Result<Vec<RawArray>> {
    let mut out: Vec<RawArray> = Vec::new();
    for (section, at) in [(Section::CellData, Location::Cells), (Section::PointData, Location::Points)] {
        let names: Vec<(String, usize)> =
            file.arrays.iter().filter(|a| a.piece == 0 && a.section == section).map(|a| (a.name.clone(), a.components)).collect();
        'names: for (name, comps) in names {
            let mut pieces = Vec::with_capacity(file.pieces.len());
            for piece in 0..file.pieces.len() {
                let Some(a) = file.find(piece, section, Some(&name)).filter(|a| a.components == comps) else { continue 'names };
                pieces.push(file.values(path, bytes, a, count(piece, at))?);
            }
            let values = match place {
                Some(f) => f(at, comps, &pieces),
                None => pieces.concat(),
            };
            out.push(RawArray { name, components: comps, values, at });
        }
    }
    Ok(out)
}

/// The points array of piece `pi`, checked to have 3 components and `n` tuples.
fn piece_points(path: &Path, bytes: &[u8], file: &XmlFile, pi: usize, n: usize) -> Result<Vec<f64>> {
    let pa = file
        .find(pi, Section::Points, None)
        .ok_or_else(|| ImportError::parse(path, At::Key("Points".into()), format!("piece {pi} has no points")))?;
    if pa.components != 3 {
        return Err(ImportError::parse(
            path,
            At::Line(pa.line),
            format!("DataArray '{}': points have {} components, 3 expected", pa.name, pa.components),
        ));
    }
    file.values(path, bytes, pa, n)
}

fn unstructured(path: &Path, bytes: &[u8], file: &XmlFile) -> Result<(RawGeometry, Vec<RawArray>)> {
    let mut points = Vec::new();
    let mut cells = RawCells { offsets: vec![0], ..RawCells::default() };
    let several = file.pieces.len() > 1;
    for (pi, piece) in file.pieces.iter().enumerate() {
        let base = points.len();
        let pv = piece_points(path, bytes, file, pi, piece.n_points)?;
        points.extend(pv.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])));
        let get = |name: &str| -> Result<Option<(&XmlArray, Vec<f64>)>> {
            match file.find(pi, Section::Cells, Some(name)) {
                None => Ok(None),
                Some(a) => {
                    // offsets, types and faceoffsets have one entry per cell; connectivity and
                    // faces their own length.
                    let v = match name {
                        "offsets" | "types" | "faceoffsets" => file.values(path, bytes, a, piece.n_cells)?,
                        _ => file.decode(path, bytes, a)?,
                    };
                    Ok(Some((a, v)))
                }
            }
        };
        let missing = |n: &str| ImportError::parse(path, At::Key(n.into()), format!("piece {pi} has no Cells/{n} array"));
        let (ca, conn) = get("connectivity")?.ok_or_else(|| missing("connectivity"))?;
        let (oa, offs) = get("offsets")?.ok_or_else(|| missing("offsets"))?;
        let (ta, types) = get("types")?.ok_or_else(|| missing("types"))?;
        let faces = get("faces")?;
        let faceoffsets = get("faceoffsets")?;
        let mut start = 0usize;
        let mut face_start = 0usize;
        for i in 0..piece.n_cells {
            let cell = if several { format!("piece {pi}, cell {i}") } else { format!("cell {i}") };
            let end = to_index(path, offs[i], "offsets", oa.line)? as usize;
            if end < start || end > conn.len() {
                return Err(ImportError::parse(
                    path,
                    At::Line(oa.line),
                    format!("DataArray 'offsets' entry {i}: {cell} ends at {end}, outside {start}..={}", conn.len()),
                ));
            }
            let t = to_index(path, types[i], "types", ta.line)?;
            let t = u8::try_from(t)
                .map_err(|_| ImportError::parse(path, At::Line(ta.line), format!("DataArray 'types' entry {i}: {cell} has type {t}")))?;
            if t == crate::mesh::cells::VTK_POLYHEDRON {
                let (fa, fv) = faces.as_ref().ok_or_else(|| missing("faces"))?;
                let (foa, fov) = faceoffsets.as_ref().ok_or_else(|| missing("faceoffsets"))?;
                let fend = to_index(path, fov[i], "faceoffsets", foa.line)? as usize;
                let stream = fv.get(face_start..fend).ok_or_else(|| {
                    ImportError::parse(
                        path,
                        At::Line(foa.line),
                        format!(
                            "DataArray 'faceoffsets' entry {i}: {cell} spans faces {face_start}..{fend}, outside the {} entries of 'faces'",
                            fv.len()
                        ),
                    )
                })?;
                push_cell(&mut cells.data, &cell, stream, true, piece.n_points, base).map_err(|e| {
                    ImportError::parse(path, At::Line(fa.line), format!("DataArray 'faces' entry {}: {}", face_start + e.entry, e.message))
                })?;
                face_start = fend;
            } else {
                if let Some((_, fov)) = faceoffsets.as_ref() {
                    if fov[i] >= 0.0 && fov[i] <= crate::dataset::MAX_ITEMS as f64 {
                        face_start = fov[i] as usize;
                    }
                }
                push_cell(&mut cells.data, &cell, &conn[start..end], false, piece.n_points, base).map_err(|e| {
                    ImportError::parse(
                        path,
                        At::Line(ca.line),
                        format!("DataArray 'connectivity' entry {}: {}", start + e.entry, e.message),
                    )
                })?;
            }
            cells.types.push(t);
            cells.offsets.push(cells.data.len());
            start = end;
        }
        if start != conn.len() {
            return Err(ImportError::parse(
                path,
                At::Line(oa.line),
                format!(
                    "DataArray 'offsets'{}: the last cell ends at {start}, but 'connectivity' has {} entries",
                    if several { format!(" of piece {pi}") } else { String::new() },
                    conn.len()
                ),
            ));
        }
    }
    let counts: Vec<(usize, usize)> = file.pieces.iter().map(|p| (p.n_points, p.n_cells)).collect();
    let arrays = data_arrays(path, bytes, file, |p, at| if at == Location::Cells { counts[p].1 } else { counts[p].0 }, None)?;
    Ok((RawGeometry::Unstructured { points, cells }, arrays))
}

fn structured(path: &Path, bytes: &[u8], file: &XmlFile) -> Result<(RawGeometry, Vec<RawArray>)> {
    let whole =
        file.whole_extent.or(file.pieces[0].extent).ok_or_else(|| ImportError::parse(path, At::Key("WholeExtent".into()), "missing"))?;
    let dims = checked_dims(&whole)
        .ok_or_else(|| ImportError::parse(path, At::Key("WholeExtent".into()), format!("{whole:?} is empty or too large")))?;
    let exts: Vec<[i64; 6]> = file.pieces.iter().map(|p| p.extent.unwrap_or(whole)).collect();
    for (i, e) in exts.iter().enumerate() {
        if (0..3).any(|k| e[2 * k] < whole[2 * k] || e[2 * k + 1] > whole[2 * k + 1] || e[2 * k + 1] < e[2 * k]) {
            return Err(ImportError::parse(
                path,
                At::Key("Piece.Extent".into()),
                format!("piece {i} extent {e:?} is not inside the WholeExtent {whole:?}"),
            ));
        }
    }
    let n_points = |e: &[i64; 6]| extent_dims(e).iter().product::<usize>();
    let n_cells = |e: &[i64; 6]| extent_dims(e).iter().map(|&n| n.saturating_sub(1).max(1)).product::<usize>();
    // Pieces tile the whole extent (sharing their boundary nodes): fewer nodes leave holes.
    let covered: usize = exts.iter().map(n_points).sum();
    if covered < n_points(&whole) {
        return Err(ImportError::parse(
            path,
            At::Key("Piece.Extent".into()),
            format!("the {} pieces hold {covered} points, fewer than the {} of the WholeExtent {whole:?}", exts.len(), n_points(&whole)),
        ));
    }
    let whole_cells = n_cells(&whole);
    let geometry = match file.kind.as_str() {
        "ImageData" => {
            let direction = file.direction.unwrap_or_else(Matrix3::identity);
            let lo = Vec3::new(whole[0] as f64, whole[2] as f64, whole[4] as f64);
            RawGeometry::Image { dims, origin: file.origin + direction * file.spacing.component_mul(&lo), spacing: file.spacing, direction }
        }
        "RectilinearGrid" => {
            let mut decoded = Vec::with_capacity(exts.len());
            for (pi, e) in exts.iter().enumerate() {
                let coords: Vec<&XmlArray> = file.arrays.iter().filter(|a| a.piece == pi && a.section == Section::Coordinates).collect();
                if coords.len() != 3 {
                    return Err(ImportError::parse(
                        path,
                        At::Key("Coordinates".into()),
                        format!("piece {pi} has {} coordinate arrays, expected 3", coords.len()),
                    ));
                }
                let pd = extent_dims(e);
                let mut three = Vec::with_capacity(3);
                for k in 0..3 {
                    three.push(file.values(path, bytes, coords[k], pd[k])?);
                }
                decoded.push(three);
            }
            let mut lines: [Vec<f64>; 3] = std::array::from_fn(|k| vec![f64::NAN; dims[k]]);
            for (e, three) in exts.iter().zip(decoded) {
                for (k, v) in three.into_iter().enumerate() {
                    let shift = usize::try_from(e[2 * k] - whole[2 * k]).unwrap_or(0);
                    for (x, slot) in v.into_iter().zip(lines[k].iter_mut().skip(shift)) {
                        *slot = x;
                    }
                }
            }
            RawGeometry::Rectilinear { lines }
        }
        _ => {
            let mut decoded = Vec::with_capacity(exts.len());
            for (pi, e) in exts.iter().enumerate() {
                decoded.push(piece_points(path, bytes, file, pi, n_points(e))?);
            }
            let mut pts = vec![0.0; 3 * n_points(&whole)];
            for (e, v) in exts.iter().zip(&decoded) {
                scatter(&whole, e, false, 3, v, &mut pts);
            }
            RawGeometry::Structured { dims, points: pts.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])).collect() }
        }
    };
    let total = |at: Location| if at == Location::Cells { whole_cells } else { n_points(&whole) };
    let place = |at: Location, comps: usize, pieces: &[Vec<f64>]| {
        let mut acc = vec![f64::NAN; total(at) * comps];
        for (e, v) in exts.iter().zip(pieces) {
            scatter(&whole, e, at == Location::Cells, comps, v, &mut acc);
        }
        acc
    };
    let arrays = data_arrays(
        path,
        bytes,
        file,
        |pi, at| if at == Location::Cells { n_cells(&exts[pi]) } else { n_points(&exts[pi]) },
        Some(&place),
    )?;
    Ok((geometry, arrays))
}

/// The dataset file a `.vtm` multiblock file points to: the block named `internal`, else the
/// first `.vtu`/`.vti`/`.vtr`/`.vts` block. Relative to the `.vtm`'s folder.
pub fn vtm_target(path: &Path, bytes: &[u8]) -> Result<PathBuf> {
    let mut reader = Reader::from_reader(bytes);
    let mut found: Vec<(String, String)> = Vec::new();
    loop {
        let pos = reader.buffer_position() as usize;
        match reader.read_event().map_err(|e| ImportError::parse(path, At::Line(line_of(bytes, pos)), format!("XML: {e}")))? {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) if e.name().as_ref() == b"DataSet" => {
                if let Some(f) = attr(&e, "file") {
                    found.push((attr(&e, "name").unwrap_or_default(), f));
                }
            }
            _ => {}
        }
    }
    let volume = |f: &str| [".vtu", ".vti", ".vtr", ".vts"].iter().any(|x| f.to_ascii_lowercase().ends_with(x));
    let pick = found
        .iter()
        .find(|(n, f)| n == "internal" && volume(f))
        .or_else(|| found.iter().find(|(_, f)| f.ends_with("internal.vtu")))
        .or_else(|| found.iter().find(|(_, f)| volume(f)))
        .ok_or_else(|| {
            ImportError::parse(path, At::Key("DataSet".into()), format!("no volume dataset among the blocks ({} found)", found.len()))
        })?;
    Ok(path.parent().unwrap_or(Path::new(".")).join(&pick.1))
}
