//! `towline flow export`'s VTK XML files: a regular grid as image data (`.vti`) or as an
//! unstructured grid of hexahedra (`.vtu`), with velocity, vorticity, Cp and an inside flag at
//! the points. Each file carries towline's mark after the XML declaration
//! ([`super::VTK_XML_MARK`]) so a later export recognises it. The arrays are written as binary
//! by default, zlib-compressed (VTK's `vtkZLibDataCompressor`, UInt64 headers, base64 inline),
//! which ParaView reads directly and which is some 5–10 times smaller; ASCII on request.

use super::VTK_XML_MARK;
use base64::Engine;
use std::io::{self, Write};
use towline_core::Vec3;

/// A regular grid of `nx × ny × nz` points `h` apart from `origin` (body frame, m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// Points along x.
    pub nx: usize,
    /// Points along y.
    pub ny: usize,
    /// Points along z.
    pub nz: usize,
    /// Spacing, m.
    pub h: f64,
    /// The first point, m.
    pub origin: Vec3,
}

impl Grid {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.nx * self.ny * self.nz
    }

    /// Whether the grid has no points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Index of point (i, j, k), x fastest.
    pub fn idx(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.nx * (j + self.ny * k)
    }

    /// Point (i, j, k), m.
    pub fn point(&self, i: usize, j: usize, k: usize) -> Vec3 {
        self.origin + Vec3::new(i as f64, j as f64, k as f64) * self.h
    }

    /// All points, x fastest.
    pub fn points(&self) -> impl Iterator<Item = Vec3> + '_ {
        (0..self.nz).flat_map(move |k| (0..self.ny).flat_map(move |j| (0..self.nx).map(move |i| self.point(i, j, k))))
    }

    /// Vorticity of `vel` (one vector per point) by central differences (one-sided at the box
    /// faces), 1/s.
    pub fn vorticity(&self, vel: &[Vec3]) -> Vec<Vec3> {
        let diff = |i: usize, n: usize| {
            if i == 0 {
                (0, 1, 1.0)
            } else if i + 1 == n {
                (n - 2, n - 1, 1.0)
            } else {
                (i - 1, i + 1, 2.0)
            }
        };
        let h = self.h;
        let mut vort = Vec::with_capacity(vel.len());
        for k in 0..self.nz {
            for j in 0..self.ny {
                for i in 0..self.nx {
                    let (a0, a1, fa) = diff(i, self.nx);
                    let (b0, b1, fb) = diff(j, self.ny);
                    let (c0, c1, fc) = diff(k, self.nz);
                    let dx = (vel[self.idx(a1, j, k)] - vel[self.idx(a0, j, k)]) / (fa * h);
                    let dy = (vel[self.idx(i, b1, k)] - vel[self.idx(i, b0, k)]) / (fb * h);
                    let dz = (vel[self.idx(i, j, c1)] - vel[self.idx(i, j, c0)]) / (fc * h);
                    vort.push(Vec3::new(dy.z - dz.y, dz.x - dx.z, dx.y - dy.x));
                }
            }
        }
        vort
    }
}

/// The point arrays of an export.
#[derive(Debug, Clone, Copy)]
pub struct GridData<'a> {
    /// Velocity relative to the body, m/s.
    pub velocity: &'a [Vec3],
    /// Vorticity, 1/s.
    pub vorticity: &'a [Vec3],
    /// Pressure coefficient.
    pub cp: &'a [f64],
    /// Inside the vehicle.
    pub inside: &'a [bool],
}

/// How the arrays are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VtkEncoding {
    /// Binary, zlib-compressed, base64 inline (`format="binary"`, `vtkZLibDataCompressor`).
    #[default]
    Zlib,
    /// Text (`format="ascii"`).
    Ascii,
}

/// Uncompressed bytes per zlib block (VTK's own default).
const BLOCK: usize = 32_768;

fn head(w: &mut dyn Write) -> io::Result<()> {
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(w, "{VTK_XML_MARK} flow export {} -->", env!("CARGO_PKG_VERSION"))
}

/// The attributes of the `<VTKFile>` element for `enc`.
fn file_attributes(enc: VtkEncoding) -> &'static str {
    match enc {
        VtkEncoding::Zlib => " header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"",
        VtkEncoding::Ascii => "",
    }
}

/// One array's values: as text for ASCII, as little-endian bytes for binary.
enum Values<'a> {
    F32(&'a mut dyn Iterator<Item = f32>),
    F64(&'a mut dyn Iterator<Item = f64>),
    I64(&'a mut dyn Iterator<Item = i64>),
    U8(&'a mut dyn Iterator<Item = u8>),
}

impl Values<'_> {
    fn type_name(&self) -> &'static str {
        match self {
            Values::F32(_) => "Float32",
            Values::F64(_) => "Float64",
            Values::I64(_) => "Int64",
            Values::U8(_) => "UInt8",
        }
    }
}

/// Writes one `<DataArray>` (`name` empty for none) of `components` per tuple.
fn data_array(w: &mut dyn Write, enc: VtkEncoding, name: &str, components: usize, values: Values, indent: &str) -> io::Result<()> {
    let ty = values.type_name();
    let name = if name.is_empty() { String::new() } else { format!(" Name=\"{name}\"") };
    let comps = if components > 1 { format!(" NumberOfComponents=\"{components}\"") } else { String::new() };
    match enc {
        VtkEncoding::Ascii => {
            writeln!(w, "{indent}<DataArray type=\"{ty}\"{name}{comps} format=\"ascii\">")?;
            let mut line = 0usize;
            let mut put = |w: &mut dyn Write, text: String| -> io::Result<()> {
                line += 1;
                let end = if line.is_multiple_of(components.max(1)) { "\n" } else { " " };
                write!(w, "{text}{end}")
            };
            match values {
                Values::F32(it) => {
                    for v in it {
                        put(w, v.to_string())?;
                    }
                }
                Values::F64(it) => {
                    for v in it {
                        put(w, v.to_string())?;
                    }
                }
                Values::I64(it) => {
                    for v in it {
                        put(w, v.to_string())?;
                    }
                }
                Values::U8(it) => {
                    for v in it {
                        put(w, v.to_string())?;
                    }
                }
            }
        }
        VtkEncoding::Zlib => {
            writeln!(w, "{indent}<DataArray type=\"{ty}\"{name}{comps} format=\"binary\">")?;
            let mut raw = Vec::new();
            match values {
                Values::F32(it) => {
                    for v in it {
                        raw.extend_from_slice(&v.to_le_bytes());
                    }
                }
                Values::F64(it) => {
                    for v in it {
                        raw.extend_from_slice(&v.to_le_bytes());
                    }
                }
                Values::I64(it) => {
                    for v in it {
                        raw.extend_from_slice(&v.to_le_bytes());
                    }
                }
                Values::U8(it) => raw.extend(it),
            }
            w.write_all(indent.as_bytes())?;
            w.write_all(&zlib_block(&raw)?)?;
            w.write_all(b"\n")?;
        }
    }
    writeln!(w, "{indent}</DataArray>")
}

/// VTK's compressed binary block for `raw`: base64 of the UInt64 header [blocks, block size,
/// last block's size, compressed sizes…] followed by base64 of the concatenated zlib streams.
fn zlib_block(raw: &[u8]) -> io::Result<Vec<u8>> {
    let chunks: Vec<&[u8]> = if raw.is_empty() { vec![&raw[..0]] } else { raw.chunks(BLOCK).collect() };
    let mut packed = Vec::with_capacity(chunks.len());
    for c in &chunks {
        let mut e = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        e.write_all(c)?;
        packed.push(e.finish()?);
    }
    let last = chunks.last().map_or(0, |c| c.len());
    let mut header = Vec::with_capacity(8 * (3 + packed.len()));
    for v in [chunks.len(), BLOCK, last].into_iter().chain(packed.iter().map(Vec::len)) {
        header.extend_from_slice(&(v as u64).to_le_bytes());
    }
    let b64 = base64::engine::general_purpose::STANDARD;
    let mut out = b64.encode(&header).into_bytes();
    out.extend(b64.encode(packed.concat()).into_bytes());
    Ok(out)
}

fn point_data(w: &mut dyn Write, d: &GridData, enc: VtkEncoding) -> io::Result<()> {
    const IN: &str = "        ";
    w.write_all(b"      <PointData Vectors=\"velocity\" Scalars=\"cp\">\n")?;
    let vec3 = |v: &'_ [Vec3]| v.iter().flat_map(|u| [u.x as f32, u.y as f32, u.z as f32]).collect::<Vec<f32>>();
    data_array(w, enc, "velocity", 3, Values::F32(&mut vec3(d.velocity).into_iter()), IN)?;
    data_array(w, enc, "vorticity", 3, Values::F32(&mut vec3(d.vorticity).into_iter()), IN)?;
    data_array(w, enc, "cp", 1, Values::F32(&mut d.cp.iter().map(|c| *c as f32)), IN)?;
    data_array(w, enc, "inside", 1, Values::U8(&mut d.inside.iter().map(|b| u8::from(*b))), IN)?;
    w.write_all(b"      </PointData>\n")
}

/// Writes the grid as VTK image data (`.vti`).
pub fn write_vti(w: &mut dyn Write, g: &Grid, d: &GridData, enc: VtkEncoding) -> io::Result<()> {
    let (ex, ey, ez) = (g.nx - 1, g.ny - 1, g.nz - 1);
    let h = g.h;
    head(w)?;
    writeln!(w, "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\"{}>", file_attributes(enc))?;
    writeln!(
        w,
        "  <ImageData WholeExtent=\"0 {ex} 0 {ey} 0 {ez}\" Origin=\"{} {} {}\" Spacing=\"{h} {h} {h}\">",
        g.origin.x, g.origin.y, g.origin.z
    )?;
    writeln!(w, "    <Piece Extent=\"0 {ex} 0 {ey} 0 {ez}\">")?;
    point_data(w, d, enc)?;
    w.write_all(b"    </Piece>\n  </ImageData>\n</VTKFile>\n")
}

/// Writes the grid as a VTK unstructured grid of hexahedra (`.vtu`).
pub fn write_vtu(w: &mut dyn Write, g: &Grid, d: &GridData, enc: VtkEncoding) -> io::Result<()> {
    const IN: &str = "        ";
    let (nx, ny, nz) = (g.nx, g.ny, g.nz);
    let cells = (nx - 1) * (ny - 1) * (nz - 1);
    head(w)?;
    writeln!(
        w,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\"{}>\n  <UnstructuredGrid>",
        file_attributes(enc)
    )?;
    writeln!(w, "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{cells}\">", g.len())?;
    w.write_all(b"      <Points>\n")?;
    data_array(w, enc, "", 3, Values::F64(&mut g.points().flat_map(|p| [p.x, p.y, p.z])), IN)?;
    w.write_all(b"      </Points>\n      <Cells>\n")?;
    let mut connectivity = (0..nz - 1).flat_map(move |k| {
        (0..ny - 1).flat_map(move |j| {
            (0..nx - 1).flat_map(move |i| {
                [
                    g.idx(i, j, k),
                    g.idx(i + 1, j, k),
                    g.idx(i, j + 1, k),
                    g.idx(i + 1, j + 1, k),
                    g.idx(i, j, k + 1),
                    g.idx(i + 1, j, k + 1),
                    g.idx(i, j + 1, k + 1),
                    g.idx(i + 1, j + 1, k + 1),
                ]
                .map(|n| n as i64)
            })
        })
    });
    // Written eight to a line in ASCII, as before: one hexahedron's points.
    data_array(w, enc, "connectivity", 8, Values::I64(&mut connectivity), IN)?;
    data_array(w, enc, "offsets", 1, Values::I64(&mut (1..=cells).map(|c| 8 * c as i64)), IN)?;
    // VTK_VOXEL (11): the points in the order above.
    data_array(w, enc, "types", 1, Values::U8(&mut std::iter::repeat_n(11u8, cells)), IN)?;
    w.write_all(b"      </Cells>\n")?;
    point_data(w, d, enc)?;
    w.write_all(b"    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n")
}
