//! `towline flow export`'s VTK XML files: a regular grid as image data (`.vti`) or as an
//! unstructured grid of hexahedra (`.vtu`), with velocity, vorticity, Cp and an inside flag at
//! the points. Each file carries towline's mark after the XML declaration
//! ([`super::VTK_XML_MARK`]) so a later export recognises it.

use super::VTK_XML_MARK;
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

fn head(w: &mut dyn Write) -> io::Result<()> {
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(w, "{VTK_XML_MARK} flow export {} -->", env!("CARGO_PKG_VERSION"))
}

fn point_data(w: &mut dyn Write, d: &GridData) -> io::Result<()> {
    w.write_all(b"      <PointData Vectors=\"velocity\" Scalars=\"cp\">\n        <DataArray type=\"Float32\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n")?;
    for u in d.velocity {
        writeln!(w, "{} {} {}", u.x as f32, u.y as f32, u.z as f32)?;
    }
    w.write_all(
        b"        </DataArray>\n        <DataArray type=\"Float32\" Name=\"vorticity\" NumberOfComponents=\"3\" format=\"ascii\">\n",
    )?;
    for o in d.vorticity {
        writeln!(w, "{} {} {}", o.x as f32, o.y as f32, o.z as f32)?;
    }
    w.write_all(b"        </DataArray>\n        <DataArray type=\"Float32\" Name=\"cp\" format=\"ascii\">\n")?;
    for c in d.cp {
        writeln!(w, "{}", *c as f32)?;
    }
    w.write_all(b"        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"inside\" format=\"ascii\">\n")?;
    for b in d.inside {
        writeln!(w, "{}", u8::from(*b))?;
    }
    w.write_all(b"        </DataArray>\n      </PointData>\n")
}

/// Writes the grid as VTK image data (`.vti`).
pub fn write_vti(w: &mut dyn Write, g: &Grid, d: &GridData) -> io::Result<()> {
    let (ex, ey, ez) = (g.nx - 1, g.ny - 1, g.nz - 1);
    let h = g.h;
    head(w)?;
    writeln!(w, "<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">")?;
    writeln!(
        w,
        "  <ImageData WholeExtent=\"0 {ex} 0 {ey} 0 {ez}\" Origin=\"{} {} {}\" Spacing=\"{h} {h} {h}\">",
        g.origin.x, g.origin.y, g.origin.z
    )?;
    writeln!(w, "    <Piece Extent=\"0 {ex} 0 {ey} 0 {ez}\">")?;
    point_data(w, d)?;
    w.write_all(b"    </Piece>\n  </ImageData>\n</VTKFile>\n")
}

/// Writes the grid as a VTK unstructured grid of hexahedra (`.vtu`).
pub fn write_vtu(w: &mut dyn Write, g: &Grid, d: &GridData) -> io::Result<()> {
    let (nx, ny, nz) = (g.nx, g.ny, g.nz);
    let cells = (nx - 1) * (ny - 1) * (nz - 1);
    head(w)?;
    writeln!(w, "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <UnstructuredGrid>")?;
    writeln!(w, "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{cells}\">", g.len())?;
    w.write_all(b"      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n")?;
    for p in g.points() {
        writeln!(w, "{} {} {}", p.x, p.y, p.z)?;
    }
    w.write_all(b"        </DataArray>\n      </Points>\n      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n")?;
    for k in 0..nz - 1 {
        for j in 0..ny - 1 {
            for i in 0..nx - 1 {
                writeln!(
                    w,
                    "{} {} {} {} {} {} {} {}",
                    g.idx(i, j, k),
                    g.idx(i + 1, j, k),
                    g.idx(i, j + 1, k),
                    g.idx(i + 1, j + 1, k),
                    g.idx(i, j, k + 1),
                    g.idx(i + 1, j, k + 1),
                    g.idx(i, j + 1, k + 1),
                    g.idx(i + 1, j + 1, k + 1)
                )?;
            }
        }
    }
    w.write_all(b"        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n")?;
    for c in 1..=cells {
        writeln!(w, "{}", 8 * c)?;
    }
    w.write_all(b"        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n")?;
    for _ in 0..cells {
        w.write_all(b"11\n")?;
    }
    w.write_all(b"        </DataArray>\n      </Cells>\n")?;
    point_data(w, d)?;
    w.write_all(b"    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n")
}
